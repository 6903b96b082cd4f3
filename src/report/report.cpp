#include "apfield/report/report.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <future>
#include <iterator>
#include <mutex>
#include <numeric>
#include <thread>
#include <utility>

#include "gallery.h"
#include "manifest.h"
#include "sections.h"

#include "apfield/core/overloaded.h"
#include "apfield/figure/animation_builder.h"
#include "apfield/io/scenario_file.h"
#include "apfield/render2d/render2d.h"

namespace apfield {
namespace {

std::vector<std::filesystem::path> scenario_files(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  std::error_code status;
  for (const auto& entry : std::filesystem::directory_iterator(dir, status)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end(), [](const auto& a, const auto& b) {
    const detail::ReportSection section_a = detail::report_section(a.stem().string());
    const detail::ReportSection section_b = detail::report_section(b.stem().string());
    if (section_a.rank != section_b.rank) return section_a.rank < section_b.rank;
    return section_a.order != section_b.order ? section_a.order < section_b.order : a < b;
  });
  return files;
}

/// When to start a document, as a rank and a rough cost, the highest first. Files drawn on one
/// core go first, the costliest first (3D surfaces, then animated figures by robot-steps, then
/// the rest), so that none of them is left running alone at the end; basin maps go last, the
/// costliest first: their simulation, most of their cost, runs on every core, so they keep both
/// cores busy to the end. Only the order of the work depends on it, never what is drawn.
std::pair<int, double> cost(const ScenarioDocument& document) {
  const double steps = document.scenario.simulation.settings.steps;
  const auto drawn_runs = [&](std::size_t runs) {
    const int rank = document.figure.kind == FigureKind::surface ? 3
                     : animates(document.figure)                 ? 2
                                                                 : 1;
    return std::pair{rank, static_cast<double>(runs) * steps};
  };
  return std::visit(
      overloaded{[&](const SingleRun&) { return drawn_runs(1); },
                 [&](const VariedRuns& varied) { return drawn_runs(varied.runs.size()); },
                 [&](const SweepPlan& plan) {
                   return std::pair{1, static_cast<double>(plan.runs.size()) * steps};
                 },
                 [&](const BasinSpec& spec) {
                   const double cells = static_cast<double>(spec.grid) * spec.grid;
                   return std::pair{0, cells * std::max(spec.headings, 1) * steps};
                 }},
      document.study);
}

WrittenFile describe(const FileContent& file) {
  return {file.path, sha256_hex(file.content), file.content.size()};
}

/// A rendered file's entry, its outputs moved out of it and described (their SHA-256 found) on
/// the worker that drew them, so that the hashing is spread over the workers, not done after.
struct DescribedFigure {
  ReportEntry entry;
  std::vector<FileContent> outputs;
};

Result<DescribedFigure, Error> described(Result<RenderedScenario, Error> rendered) {
  if (!rendered) return rendered.error();
  DescribedFigure figure{{std::move(rendered).value(), {}}, {}};
  for (FileContent& output : figure.entry.figure.outputs) {
    figure.entry.files.push_back(describe(output));
    figure.outputs.push_back(std::move(output));
  }
  figure.entry.figure.outputs.clear();
  return figure;
}

/// The rendered files, put in their slots by the workers in any order, and read in the files'
/// order by whoever draws the document.
class RenderedSlots {
 public:
  explicit RenderedSlots(std::size_t count) : slots_(count), pages_(count) {}

  void put(std::size_t index, Result<DescribedFigure, Error> rendered) {
    std::optional<DocumentPage> page;
    if (rendered) {
      const RenderedScenario& figure = rendered.value().entry.figure;
      page = DocumentPage{figure.figure, figure.caption};
    }
    {
      const std::lock_guard lock(mutex_);
      slots_[index] = std::move(rendered);
      pages_[index] = std::move(page);
    }
    ready_.notify_all();
  }

  /// The page of file `index`, once it is rendered; null when it failed.
  const DocumentPage* page(std::size_t index) {
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [&] { return slots_[index].has_value(); });
    return pages_[index] ? &*pages_[index] : nullptr;
  }

  /// Every file's result, in the files' order; call once every file is put.
  std::vector<Result<DescribedFigure, Error>> take() {
    std::vector<Result<DescribedFigure, Error>> results;
    for (auto& slot : slots_) results.push_back(std::move(*slot));
    return results;
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::vector<std::optional<Result<DescribedFigure, Error>>> slots_;
  std::vector<std::optional<DocumentPage>> pages_;
};

/// Every file rendered on `threads` workers in the order of their cost(), and report.pdf drawn a
/// page at a time as the files come in; the results keep the files' order whatever the timing.
struct RenderedSet {
  std::vector<Result<DescribedFigure, Error>> figures;
  Result<std::string, Error> document;
};

RenderedSet render_all(std::vector<ScenarioDocument> documents,
                       const std::vector<std::filesystem::path>& files,
                       const ReportOptions& options, unsigned threads) {
  std::vector<std::size_t> order(files.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::vector<std::pair<int, double>> costs;
  for (const ScenarioDocument& document : documents) costs.push_back(cost(document));
  std::stable_sort(order.begin(), order.end(),
                   [&costs](std::size_t a, std::size_t b) { return costs[a] > costs[b]; });
  RenderedSlots slots(files.size());
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t k = next++; k < order.size(); k = next++) {
      const std::size_t i = order[k];
      slots.put(i, described(render_scenario(std::move(documents[i]), files[i], options.out_dir,
                                             {.style = options.style, .animate = true})));
    }
  };
  auto draw_document = [&] {
    return render_document(
        files.size(), [&slots](std::size_t index) { return slots.page(index); },
        "apfield figure set", options.paper);
  };
  std::vector<std::thread> workers;
  for (unsigned t = 1; t < threads; ++t) workers.emplace_back(work);
  // With one thread the document waits for every file; with more it is drawn alongside them.
  std::future<Result<std::string, Error>> document =
      std::async(threads > 1 ? std::launch::async : std::launch::deferred, draw_document);
  work();
  for (std::thread& worker : workers) worker.join();
  Result<std::string, Error> pdf = document.get();
  return {slots.take(), std::move(pdf)};
}

}  // namespace

Result<Report, Error> build_report(const ReportOptions& options) {
  if (!std::filesystem::is_directory(options.figures_dir)) {
    return input_error({options.figures_dir.string()}, "not a directory of scenario files");
  }
  const std::vector<std::filesystem::path> files = scenario_files(options.figures_dir);
  if (files.empty()) {
    return input_error({options.figures_dir.string()}, "holds no .yaml scenario files");
  }
  if (auto error = check_out_folder(options.out_dir, "--out")) return *error;
  const unsigned threads =
      options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());

  std::vector<ScenarioDocument> documents;
  for (const std::filesystem::path& file : files) {
    auto loaded = load_scenario_document(file);
    if (!loaded) return loaded.error();
    documents.push_back(std::move(loaded).value());
  }

  Report report;
  std::vector<FileContent> outputs;
  RenderedSet rendered_set = render_all(std::move(documents), files, options, threads);
  for (auto& rendered : rendered_set.figures) {
    if (!rendered) return rendered.error();
    DescribedFigure figure = std::move(rendered).value();
    std::move(figure.outputs.begin(), figure.outputs.end(), std::back_inserter(outputs));
    report.entries.push_back(std::move(figure.entry));
  }

  auto& document = rendered_set.document;
  if (!document)
    return Error{ErrorKind::runtime_failure, "report.pdf: " + document.error().message};
  for (const ReportEntry& entry : report.entries) {
    report.files.insert(report.files.end(), entry.files.begin(), entry.files.end());
  }
  outputs.push_back({options.out_dir / "report.pdf", std::move(document).value()});
  report.files.push_back(describe(outputs.back()));
  outputs.push_back({options.out_dir / "index.html", detail::gallery_html(report.entries)});
  report.files.push_back(describe(outputs.back()));
  outputs.push_back(
      {options.out_dir / "manifest.json", detail::manifest_json(report, options.out_dir)});
  report.files.push_back(describe(outputs.back()));

  if (auto error = create_folder(options.out_dir)) return *error;
  if (auto error = write_files_atomically(outputs)) return *error;
  return report;
}

}  // namespace apfield
