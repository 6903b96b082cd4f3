#include "apfield/report/report.h"

#include <algorithm>
#include <atomic>
#include <thread>

#include "gallery.h"
#include "manifest.h"
#include "sections.h"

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

/// Renders every file on `threads` workers; results keep the files' order whatever the timing.
std::vector<Result<RenderedScenario, Error>> render_all(
    const std::vector<std::filesystem::path>& files, const std::filesystem::path& out_dir,
    unsigned threads, std::optional<StyleName> style) {
  std::vector<std::optional<Result<RenderedScenario, Error>>> slots(files.size());
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next++; i < files.size(); i = next++) {
      slots[i] = render_scenario(files[i], out_dir, {.style = style, .animate = true});
    }
  };
  std::vector<std::thread> workers;
  for (unsigned t = 1; t < threads; ++t) workers.emplace_back(work);
  work();
  for (std::thread& worker : workers) worker.join();
  std::vector<Result<RenderedScenario, Error>> results;
  for (auto& slot : slots) results.push_back(std::move(*slot));
  return results;
}

WrittenFile describe(const FileContent& file) {
  return {file.path, sha256_hex(file.content), file.content.size()};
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
  const unsigned threads =
      options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());

  Report report;
  std::vector<FileContent> outputs;
  for (auto& rendered : render_all(files, options.out_dir, threads, options.style)) {
    if (!rendered) return rendered.error();
    ReportEntry entry{std::move(rendered).value(), {}};
    for (FileContent& output : entry.figure.outputs) {
      entry.files.push_back(describe(output));
      outputs.push_back(std::move(output));
    }
    entry.figure.outputs.clear();
    report.entries.push_back(std::move(entry));
  }

  std::vector<DocumentPage> pages;
  for (const ReportEntry& entry : report.entries) {
    pages.push_back({entry.figure.figure, entry.figure.caption});
  }
  auto document = render_document(pages, "apfield figure set", options.paper);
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

  std::error_code status;
  std::filesystem::create_directories(options.out_dir, status);
  if (status) {
    return Error{ErrorKind::runtime_failure,
                 options.out_dir.string() + ": cannot create: " + status.message()};
  }
  if (auto error = write_files_atomically(outputs)) return *error;
  return report;
}

}  // namespace apfield
