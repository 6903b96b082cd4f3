#include "study_commands.h"

#include <charconv>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <variant>

#include "exit_codes.h"
#include "long_run.h"

#include "apfield/io/atomic_file.h"
#include "apfield/io/scenario_file.h"
#include "apfield/io/study_output.h"
#include "apfield/report/study.h"

namespace apfield::cli {
namespace {

/// A command's failure: the message and the exit code it ends with.
struct Failure {
  int exit_code = kExitBadInput;
  std::string message;
};

int report(const Failure& failure) {
  std::cerr << "apfield: " << failure.message << '\n';
  return failure.exit_code;
}

std::optional<Shard> parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) return std::nullopt;
  int k = 0;
  int n = 0;
  const char* first = text.data();
  const char* middle = first + slash;
  const char* last = first + text.size();
  if (std::from_chars(first, middle, k).ptr != middle) return std::nullopt;
  if (std::from_chars(middle + 1, last, n).ptr != last) return std::nullopt;
  if (n < 1 || n > 100'000 || k < 1 || k > n) return std::nullopt;
  return Shard{k - 1, n};
}

Failure failure_of(const RenderFailure& failure) {
  return {failure.bad_input ? kExitBadInput : kExitRuntimeFailure, failure.message};
}

/// The formats the command line names; unset when it names none.
std::variant<std::optional<std::vector<ImageFormat>>, Failure> chosen_formats(
    const std::vector<std::string>& names) {
  if (names.empty()) return std::nullopt;
  auto formats = parse_formats(names);
  if (!formats) return Failure{kExitBadInput, formats.error()};
  return std::move(formats).value();
}

std::optional<std::filesystem::path> csv_file(const std::string& csv) {
  if (csv.empty()) return std::nullopt;
  return csv;
}

/// The scenario file as the basin map it asks for, and the formats to draw it in, the command
/// line's options applied.
struct BasinJob {
  ScenarioDocument document;
  std::optional<std::vector<ImageFormat>> formats;
};

/// `grid_known`: the grid comes from elsewhere (the shards being merged), so none is required.
std::variant<BasinJob, Failure> prepare_basin(const BasinOptions& options, bool grid_known) {
  auto loaded = load_scenario_document(options.scenario);
  if (!loaded) return Failure{kExitBadInput, to_string(loaded.error())};
  std::optional<BasinColoring> coloring;
  if (options.color) {
    coloring = *options.color == "time" ? BasinColoring::time : BasinColoring::outcome;
  }
  auto document =
      basin_document(std::move(loaded).value(), options.scenario,
                     {options.grid, options.heading, options.headings, coloring}, grid_known);
  if (!document) return failure_of(document.error());
  auto formats = chosen_formats(options.formats);
  if (auto* failure = std::get_if<Failure>(&formats)) return *failure;
  return BasinJob{std::move(document).value(),
                  std::get<std::optional<std::vector<ImageFormat>>>(std::move(formats))};
}

std::optional<Failure> check_out_dir(const std::string& out_dir) {
  if (std::filesystem::is_directory(out_dir)) return std::nullopt;
  return Failure{kExitRuntimeFailure, "--out: '" + out_dir + "' is not a directory"};
}

/// Runs the study, Ctrl-C stopping it (under the caller's InterruptGuard) and a progress bar
/// named `what` showing it.
Result<std::optional<StudyOutput>, RenderFailure> run_with_progress(
    const ScenarioDocument& document, StudyOptions study, const std::string& what, bool quiet) {
  ProgressBar bar(what, quiet);
  study.stop = &interrupted();
  study.progress = [&bar](std::size_t done, std::size_t total) { bar.update(done, total); };
  return run_study(document, study);
}

/// Writes the study's files, all or none; prints its summary and, with `list_files`, each file.
int write_study(const StudyOutput& output, bool list_files) {
  std::vector<FileContent> outputs = output.figures;
  if (output.table) outputs.push_back(*output.table);
  if (const auto error = write_files_atomically(outputs)) {
    return report({kExitRuntimeFailure, *error});
  }
  std::cout << output.summary << '\n';
  if (!list_files) return kExitOk;
  for (const FileContent& file : outputs) {
    std::cout << file.path.string() << " (" << file.content.size() << " bytes)\n";
  }
  return kExitOk;
}

void print_throughput(const Throughput& throughput) {
  std::ostringstream timing;
  timing.precision(3);
  timing << "apfield: " << throughput.runs << " starts simulated in " << throughput.seconds
         << " s (" << throughput.robot_steps / throughput.seconds / 1e6 << " M robot-steps/s)\n";
  std::cerr << timing.str();
}

}  // namespace

int run_basin(const BasinOptions& options) {
  auto prepared = prepare_basin(options, false);
  if (auto* failure = std::get_if<Failure>(&prepared)) return report(*failure);
  const BasinJob& job = std::get<BasinJob>(prepared);
  std::optional<Shard> shard;
  if (!options.shard.empty()) {
    shard = parse_shard(options.shard);
    if (!shard) {
      return report(
          {kExitBadInput, "--shard: expected K/N with 1 <= K <= N, got '" + options.shard + "'"});
    }
    if (options.csv.empty()) {
      return report({kExitBadInput, "--shard writes only its CSV rows: give --csv FILE"});
    }
  } else if (auto failure = check_out_dir(options.out_dir)) {
    return report(*failure);
  }
  const InterruptGuard guard;
  const auto study = run_with_progress(job.document,
                                       {.scenario_file = options.scenario,
                                        .out_dir = options.out_dir,
                                        .formats = job.formats,
                                        .table = csv_file(options.csv),
                                        .cells = SimulatedCells{shard}},
                                       "basin", options.quiet);
  if (!study) return report(failure_of(study.error()));
  if (!study.value()) return report({kExitInterrupted, kInterruptedMessage});
  const StudyOutput& output = *study.value();
  if (!options.quiet) print_throughput(*output.throughput);
  return write_study(output, !shard);
}

int run_merge(const BasinOptions& options) {
  auto prepared = prepare_basin(options, true);
  if (auto* failure = std::get_if<Failure>(&prepared)) return report(*failure);
  const BasinJob& job = std::get<BasinJob>(prepared);
  if (auto failure = check_out_dir(options.out_dir)) return report(*failure);
  MergedCells merged{.shards = {}, .grid = options.grid};
  for (const std::string& file : options.shard_files) {
    auto rows = load_basin_csv(file);
    if (!rows) return report({kExitBadInput, to_string(rows.error())});
    merged.shards.push_back(std::move(rows).value());
  }
  const auto study = run_study(job.document, {.scenario_file = options.scenario,
                                              .out_dir = options.out_dir,
                                              .formats = job.formats,
                                              .table = csv_file(options.csv),
                                              .cells = std::move(merged)});
  if (!study) return report(failure_of(study.error()));
  return write_study(*study.value(), true);
}

int run_sweep(const SweepOptions& options) {
  const SweepRequest request{options.sets, options.metric};
  auto loaded = load_scenario_document(options.scenario, request);
  if (!loaded) return report({kExitBadInput, to_string(loaded.error())});
  const auto document = sweep_document(std::move(loaded).value(), options.scenario);
  if (!document) return report(failure_of(document.error()));
  auto formats = chosen_formats(options.formats);
  if (auto* failure = std::get_if<Failure>(&formats)) return report(*failure);
  if (auto failure = check_out_dir(options.out_dir)) return report(*failure);
  const InterruptGuard guard;
  const auto study = run_with_progress(
      document.value(),
      {.scenario_file = options.scenario,
       .out_dir = options.out_dir,
       .formats = std::get<std::optional<std::vector<ImageFormat>>>(std::move(formats)),
       .table = csv_file(options.csv)},
      "sweep", options.quiet);
  if (!study) return report(failure_of(study.error()));
  if (!study.value()) return report({kExitInterrupted, kInterruptedMessage});
  return write_study(*study.value(), true);
}

}  // namespace apfield::cli
