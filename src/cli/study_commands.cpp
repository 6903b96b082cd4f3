#include "study_commands.h"

#include <charconv>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <variant>

#include "command.h"
#include "exit_codes.h"
#include "long_run.h"

#include "apfield/core/basin.h"
#include "apfield/figure/figure_builder.h"
#include "apfield/io/atomic_file.h"
#include "apfield/io/scenario_file.h"
#include "apfield/io/study_output.h"
#include "apfield/report/study.h"

namespace apfield::cli {
namespace {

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

/// The formats the command line names; unset when it names none.
std::variant<std::optional<std::vector<ImageFormat>>, Error> chosen_formats(
    const std::vector<std::string>& names) {
  if (names.empty()) return std::nullopt;
  auto formats = parse_formats(names);
  if (!formats) return formats.error();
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
std::variant<BasinJob, Error> prepare_basin(const BasinOptions& options, bool grid_known) {
  auto loaded = load_scenario_document(options.scenario);
  if (!loaded) return loaded.error();
  std::optional<BasinColoring> coloring;
  if (options.color) {
    coloring = *options.color == "time" ? BasinColoring::time : BasinColoring::outcome;
  }
  auto document =
      basin_document(std::move(loaded).value(), options.scenario,
                     {options.grid, options.heading, options.headings, coloring}, grid_known);
  if (!document) return document.error();
  auto formats = chosen_formats(options.formats);
  if (auto* failure = std::get_if<Error>(&formats)) return *failure;
  return BasinJob{std::move(document).value(),
                  std::get<std::optional<std::vector<ImageFormat>>>(std::move(formats))};
}

/// Runs the study, Ctrl-C stopping it (under the caller's InterruptGuard) and a progress bar
/// named `what` showing it.
Result<std::optional<StudyOutput>, Error> run_with_progress(const ScenarioDocument& document,
                                                            StudyOptions study,
                                                            const std::string& what, bool quiet) {
  ProgressBar bar(what, quiet);
  study.stop = &interrupted();
  study.progress = [&bar](std::size_t done, std::size_t total) { bar.update(done, total); };
  return run_study(document, study);
}

/// Writes the study's files, all or none; prints its summary and, with `list_files`, each file.
int write_study(StudyOutput output, bool list_files) {
  std::vector<FileContent> outputs = output.figures;
  if (output.table) outputs.push_back(*output.table);
  if (output.shard_identity) outputs.push_back(*output.shard_identity);
  std::vector<std::filesystem::path> written;
  for (const FileContent& file : outputs) written.push_back(file.path);
  for (const FileContent& figure : output.figures) {
    if (const auto error = create_folder(figure.path.parent_path())) return fail(*error);
  }
  std::vector<StagedFile> staged;
  if (output.basin_table) {
    written.push_back(output.basin_table->target());
    staged.push_back(std::move(*output.basin_table));
  }
  if (const auto error = write_files_atomically(outputs, std::move(staged))) {
    return fail(*error);
  }
  std::cout << output.summary << '\n';
  if (!list_files) return kExitOk;
  for (const std::filesystem::path& file : written) {
    std::cout << file.string() << " (" << std::filesystem::file_size(file) << " bytes)\n";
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
  if (auto* failure = std::get_if<Error>(&prepared)) return fail(*failure);
  const BasinJob& job = std::get<BasinJob>(prepared);
  std::optional<Shard> shard;
  if (!options.shard.empty()) {
    shard = parse_shard(options.shard);
    if (!shard) {
      return fail({ErrorKind::bad_input,
                   "--shard: expected K/N with 1 <= K <= N, got '" + options.shard + "'"});
    }
    if (options.csv.empty()) {
      return fail({ErrorKind::bad_input, "--shard writes only its CSV rows: give --csv FILE"});
    }
  } else if (auto failure = check_out_folder(options.out_dir, "--out")) {
    return fail(*failure);
  }
  const InterruptGuard guard;
  auto study = run_with_progress(job.document,
                                 {.scenario_file = options.scenario,
                                  .out_dir = options.out_dir,
                                  .formats = job.formats,
                                  .table = csv_file(options.csv),
                                  .cells = SimulatedCells{shard}},
                                 "basin", options.quiet);
  if (!study) return fail(study.error());
  if (!study.value()) return fail({ErrorKind::interrupted, kInterruptedMessage});
  StudyOutput output = *std::move(study).value();
  if (!options.quiet) print_throughput(*output.throughput);
  return write_study(std::move(output), !shard);
}

int run_merge(const BasinOptions& options) {
  auto prepared = prepare_basin(options, true);
  if (auto* failure = std::get_if<Error>(&prepared)) return fail(*failure);
  const BasinJob& job = std::get<BasinJob>(prepared);
  if (auto failure = check_out_folder(options.out_dir, "--out")) return fail(*failure);
  MergedCells merged{.shard_files = {options.shard_files.begin(), options.shard_files.end()},
                     .grid = options.grid};
  auto study = run_study(job.document, {.scenario_file = options.scenario,
                                        .out_dir = options.out_dir,
                                        .formats = job.formats,
                                        .table = csv_file(options.csv),
                                        .cells = std::move(merged)});
  if (!study) return fail(study.error());
  return write_study(*std::move(study).value(), true);
}

int run_sweep(const SweepOptions& options) {
  const SweepRequest request{options.sets, options.metric};
  auto loaded = load_scenario_document(options.scenario, request);
  if (!loaded) return fail(loaded.error());
  const auto document = sweep_document(std::move(loaded).value(), options.scenario);
  if (!document) return fail(document.error());
  auto formats = chosen_formats(options.formats);
  if (auto* failure = std::get_if<Error>(&formats)) return fail(*failure);
  if (auto failure = check_out_folder(options.out_dir, "--out")) return fail(*failure);
  const InterruptGuard guard;
  auto study = run_with_progress(
      document.value(),
      {.scenario_file = options.scenario,
       .out_dir = options.out_dir,
       .formats = std::get<std::optional<std::vector<ImageFormat>>>(std::move(formats)),
       .table = csv_file(options.csv),
       .run_json = false},
      "sweep", options.quiet);
  if (!study) return fail(study.error());
  if (!study.value()) return fail({ErrorKind::interrupted, kInterruptedMessage});
  return write_study(*std::move(study).value(), true);
}

namespace {

/// The output options of the commands that simulate many runs: basin, merge and sweep.
void add_output_options(CLI::App& command, std::string& out_dir, std::string& csv,
                        std::vector<std::string>& formats, bool& quiet,
                        const std::string& csv_help) {
  command.add_option("--out", out_dir, "output directory for the figure (default: .)")
      ->option_text("DIR");
  command.add_option("--csv", csv, csv_help)->option_text("FILE");
  command
      .add_option("--format", formats,
                  "figure formats, e.g. png,svg,pdf (default: the figure section's)")
      ->delimiter(',')
      ->option_text("LIST");
  command.add_flag("--quiet", quiet, "no progress bar or timing on stderr");
  command.footer(kExitCodesHelp);
}

/// The options basin and merge share: how the map is drawn and where it goes.
void add_basin_options(CLI::App& command, BasinOptions& basin) {
  command.add_option("--heading", basin.heading, "unicycle start heading, rad")->option_text("RAD");
  command
      .add_option("--headings", basin.headings,
                  "the worst case over H evenly spaced headings (unicycle)")
      ->check(CLI::Range(2, kMaxBasinHeadings))
      ->option_text("H");
  command.add_option("--color", basin.color, "colour cells by outcome or by time to the goal")
      ->check(CLI::IsMember({"outcome", "time"}))
      ->option_text("outcome|time");
  add_output_options(command, basin.out_dir, basin.csv, basin.formats, basin.quiet,
                     "write one row per start: x,y,outcome, the metrics");
}

}  // namespace

void add_basin_command(CLI::App& app) {
  auto options = std::make_shared<BasinOptions>();
  CLI::App* command = app.add_subcommand(
      "basin",
      "Simulate from the centre of every cell of an N x N grid and draw which starts reach the "
      "goal.");
  command->add_option("SCENARIO", options->scenario, "scenario file (YAML)")
      ->required()
      ->option_text("FILE");
  command
      ->add_option("--grid", options->grid, "cells along each side (default: the basin: section's)")
      ->check(CLI::Range(2, kMaxBasinGrid))
      ->option_text("N");
  command
      ->add_option("--shard", options->shard,
                   "compute only slice K of N (1-based) into --csv; combine with apfield merge")
      ->option_text("K/N");
  add_basin_options(*command, *options);
  on_run(*command, [options] { return run_basin(*options); });
}

void add_merge_command(CLI::App& app) {
  auto options = std::make_shared<BasinOptions>();
  CLI::App* command = app.add_subcommand(
      "merge", "Combine the CSV files of apfield basin --shard runs into one CSV and figure.");
  command->add_option("SCENARIO", options->scenario, "the scenario file the shards ran")
      ->required()
      ->option_text("FILE");
  command->add_option("SHARDS", options->shard_files, "the shards' CSV files, in any order")
      ->required()
      ->option_text("CSV...");
  command->add_option("--grid", options->grid, "check that the shards hold an N x N map")
      ->check(CLI::Range(2, kMaxBasinGrid))
      ->option_text("N");
  add_basin_options(*command, *options);
  on_run(*command, [options] { return run_merge(*options); });
}

void add_sweep_command(CLI::App& app) {
  auto options = std::make_shared<SweepOptions>();
  CLI::App* command = app.add_subcommand(
      "sweep", "Run a scenario for every combination of values and plot a metric against them.");
  command->add_option("SCENARIO", options->scenario, "scenario file (YAML)")
      ->required()
      ->option_text("FILE");
  command
      ->add_option("--set", options->sets,
                   "vary a value by its key path: potential.repulsive.weight=1,5,20 or "
                   "obstacles[0].center=[3,3]:[7,7]:9 (FROM:TO:COUNT); several form a grid")
      ->option_text("PATH=VALUES");
  command->add_option("--metric", options->metric, "the metric to plot (default: path_length)")
      ->option_text("NAME");
  add_output_options(*command, options->out_dir, options->csv, options->formats, options->quiet,
                     "write one row per run: the values, the metrics");
  on_run(*command, [options] { return run_sweep(*options); });
}

}  // namespace apfield::cli
