#include "study_commands.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <variant>

#include "command.h"
#include "exit_codes.h"
#include "long_run.h"

#include "apfield/core/basin.h"
#include "apfield/core/sweep_simulation.h"
#include "apfield/figure/basin_figure.h"
#include "apfield/figure/sweep_figure.h"
#include "apfield/io/atomic_file.h"
#include "apfield/io/scenario_file.h"
#include "apfield/io/study_output.h"
#include "apfield/report/render_scenario.h"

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

/// The scenario file and the basin map it asks for, the command line's options applied.
struct BasinJob {
  ScenarioDocument document;
  BasinSpec spec;
  std::vector<ImageFormat> formats;
};

std::optional<Error> check_heading_options(const BasinOptions& options, const Scenario& scenario) {
  const bool unicycle = std::holds_alternative<UnicycleRobot>(scenario.simulation.robot);
  if ((options.heading || options.headings) && !unicycle) {
    return Error{ErrorKind::bad_input, options.scenario +
                                           ": --heading and --headings are for a unicycle; this "
                                           "scenario's robot is an integrator"};
  }
  if (options.heading && options.headings) {
    return Error{ErrorKind::bad_input, "give --heading or --headings, not both"};
  }
  const Workspace& w = scenario.workspace;
  if (w.x_max - w.x_min != w.y_max - w.y_min) {
    return Error{ErrorKind::bad_input,
                 options.scenario +
                     ": a basin map needs a square workspace (its N x N cells "
                     "are square)"};
  }
  return std::nullopt;
}

/// `grid_known`: the grid comes from elsewhere (the shards being merged), so none is required.
std::variant<BasinJob, Error> prepare_basin(const BasinOptions& options, bool grid_known) {
  auto loaded = load_scenario_document(options.scenario);
  if (!loaded) return loaded.error();
  BasinJob job{std::move(loaded).value(), {}, {}};
  if (job.document.sweep || job.document.varied_key.size() > 0) {
    return Error{ErrorKind::bad_input, options.scenario +
                                           ": a basin map draws one scenario; this file is a sweep "
                                           "or varies a key"};
  }
  if (auto failure = check_heading_options(options, job.document.scenario)) return *failure;
  job.spec = job.document.basin.value_or(BasinSpec{});
  if (options.grid) {
    job.spec.grid = *options.grid;
  } else if (!job.document.basin && !grid_known) {
    return Error{ErrorKind::bad_input,
                 "--grid N is required: " + options.scenario + " has no basin: section"};
  }
  if (options.heading) {
    job.spec.heading = *options.heading;
    job.spec.headings = 1;
  }
  if (options.headings) {
    job.spec.headings = *options.headings;
    job.spec.heading.reset();
  }
  if (options.color) {
    job.spec.coloring = *options.color == "time" ? BasinColoring::time : BasinColoring::outcome;
  }
  job.formats = job.document.figure.formats;
  if (!options.formats.empty()) {
    auto formats = parse_formats(options.formats);
    if (!formats) return formats.error();
    job.formats = std::move(formats).value();
  }
  return job;
}

std::optional<Error> check_out_dir(const std::string& out_dir) {
  if (std::filesystem::is_directory(out_dir)) return std::nullopt;
  return Error{ErrorKind::runtime_failure, "--out: '" + out_dir + "' is not a directory"};
}

std::string stem_of(const std::string& scenario) {
  return std::filesystem::path(scenario).stem().string();
}

/// Draws the whole map into files (figure formats, and the CSV when asked) and writes them all or
/// none.
int write_basin(const BasinOptions& options, const BasinJob& job, const BasinMap& map,
                std::string csv) {
  const Figure figure =
      build_basin_figure(job.document.figure, job.document.scenario, job.spec, map);
  auto files = render_figure_files(figure, options.out_dir, stem_of(options.scenario), job.formats,
                                   job.document.figure.dpi);
  if (!files) return fail(files.error());
  std::vector<FileContent> outputs = std::move(files).value();
  if (!options.csv.empty()) outputs.push_back({options.csv, std::move(csv)});
  if (const auto error = write_files_atomically(outputs)) {
    return fail(*error);
  }
  std::cout << outcome_shares(map) << '\n';
  for (const FileContent& file : outputs) {
    std::cout << file.path.string() << " (" << file.content.size() << " bytes)\n";
  }
  return kExitOk;
}

/// The field of a basin CSV row under the header's column `name`.
std::string field(const std::string& row, std::string_view name) {
  std::istringstream header(basin_csv_header());
  std::istringstream cells(row);
  std::string column;
  std::string cell;
  while (std::getline(header, column, ',') && std::getline(cells, cell, ',')) {
    if (column == name) return cell;
  }
  return "";
}

std::optional<double> number(const std::string& text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

/// Recomputes the first cell of every shard and compares it with the shard's row, so that shards
/// of another scenario, or of other options, are refused rather than drawn over this one. The
/// comparison allows for rounding, as the shards may come from machines with other vector units.
std::optional<Error> check_sample(const BasinJob& job, const std::vector<const BasinRow*>& ordered,
                                  const std::vector<std::size_t>& cells) {
  const double dt = job.document.scenario.simulation.settings.dt;
  for (std::size_t cell : cells) {
    const auto again = simulate_basin(job.document.scenario, job.spec, {cell, cell + 1});
    const std::string expected = basin_csv_row(
        cell_center(job.document.scenario.workspace, job.spec.grid, cell), again->front(), dt);
    const std::string& stored = ordered[cell]->text;
    const auto expected_length = number(field(expected, "path_length"));
    const auto stored_length = number(field(stored, "path_length"));
    const bool same_length =
        expected_length && stored_length
            ? std::abs(*stored_length - *expected_length) <= 1e-9 * (1.0 + *expected_length)
            : expected_length == stored_length;
    const bool same = field(expected, "outcome") == field(stored, "outcome") && same_length;
    if (!same) {
      return Error{ErrorKind::bad_input,
                   "the shard row for the start at " + field(stored, "x") + ", " +
                       field(stored, "y") + " is not what " + job.document.scenario.title +
                       " gives there: were the shards made from another scenario, or with "
                       "other --heading, --headings options?"};
    }
  }
  return std::nullopt;
}

}  // namespace

int run_basin(const BasinOptions& options) {
  auto prepared = prepare_basin(options, false);
  if (auto* failure = std::get_if<Error>(&prepared)) return fail(*failure);
  const BasinJob& job = std::get<BasinJob>(prepared);
  Shard shard;
  if (!options.shard.empty()) {
    const auto parsed = parse_shard(options.shard);
    if (!parsed) {
      return fail({ErrorKind::bad_input,
                   "--shard: expected K/N with 1 <= K <= N, got '" + options.shard + "'"});
    }
    if (options.csv.empty()) {
      return fail({ErrorKind::bad_input, "--shard writes only its CSV rows: give --csv FILE"});
    }
    shard = *parsed;
  } else if (auto failure = check_out_dir(options.out_dir)) {
    return fail(*failure);
  }

  const auto grid = static_cast<std::size_t>(job.spec.grid);
  const IndexRange cells = shard_range(grid * grid, shard);
  const InterruptGuard guard;
  const auto start = std::chrono::steady_clock::now();
  std::optional<std::vector<RunSummary>> runs;
  {
    ProgressBar bar("basin", options.quiet);
    runs = simulate_basin(
        job.document.scenario, job.spec, cells,
        {.stop = &interrupted(),
         .progress = [&](std::size_t done, std::size_t total) { bar.update(done, total); }});
  }
  if (!runs) return fail({ErrorKind::interrupted, kInterruptedMessage});
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double dt = job.document.scenario.simulation.settings.dt;
  std::string csv;
  if (!options.csv.empty()) csv = basin_csv_header() + '\n';
  for (std::size_t i = 0; i < runs->size() && !options.csv.empty(); ++i) {
    csv +=
        basin_csv_row(cell_center(job.document.scenario.workspace, job.spec.grid, cells.begin + i),
                      (*runs)[i], dt);
  }
  if (!options.quiet) {
    const double robot_steps = static_cast<double>(runs->size()) * std::max(job.spec.headings, 1) *
                               job.document.scenario.simulation.settings.steps;
    std::ostringstream timing;
    timing.precision(3);
    timing << "apfield: " << runs->size() << " starts simulated in " << seconds << " s ("
           << robot_steps / seconds / 1e6 << " M robot-steps/s)\n";
    std::cerr << timing.str();
  }
  if (!options.shard.empty()) {
    if (const auto error = write_files_atomically({{options.csv, std::move(csv)}})) {
      return fail(*error);
    }
    std::cout << "shard " << options.shard << ": cells " << cells.begin << " to " << cells.end
              << " of " << grid * grid << " -> " << options.csv << '\n';
    return kExitOk;
  }
  return write_basin(options, job, basin_map(job.spec.grid, *runs), std::move(csv));
}

int run_merge(const BasinOptions& options) {
  auto prepared = prepare_basin(options, true);
  if (auto* failure = std::get_if<Error>(&prepared)) return fail(*failure);
  BasinJob& job = std::get<BasinJob>(prepared);
  if (auto failure = check_out_dir(options.out_dir)) return fail(*failure);
  std::vector<BasinRow> rows;
  std::vector<std::size_t> first_rows;  // where each file's rows begin in `rows`
  for (const std::string& file : options.shard_files) {
    first_rows.push_back(rows.size());
    std::ifstream in(file, std::ios::binary);
    if (!in) return fail({ErrorKind::bad_input, file + ": cannot read the file"});
    std::ostringstream text;
    text << in.rdbuf();
    auto parsed = parse_basin_csv(text.str(), file);
    if (!parsed) return fail(parsed.error());
    for (BasinRow& row : std::move(parsed).value()) rows.push_back(std::move(row));
  }
  const auto grid = static_cast<int>(std::lround(std::sqrt(static_cast<double>(rows.size()))));
  if (grid < 2 || static_cast<std::size_t>(grid) * static_cast<std::size_t>(grid) != rows.size()) {
    return fail({ErrorKind::bad_input, "the shards hold " + std::to_string(rows.size()) +
                                           " rows, not the N x N cells of a whole map: a shard is "
                                           "missing or given twice"});
  }
  if (options.grid && *options.grid != grid) {
    return fail({ErrorKind::bad_input, "the shards hold a " + std::to_string(grid) + " x " +
                                           std::to_string(grid) + " map, not --grid " +
                                           std::to_string(*options.grid)});
  }
  job.spec.grid = grid;
  const Workspace& w = job.document.scenario.workspace;
  const auto cells = static_cast<std::size_t>(grid) * static_cast<std::size_t>(grid);
  std::vector<const BasinRow*> ordered(cells, nullptr);
  for (const BasinRow& row : rows) {
    const double column = std::floor((row.start.x() - w.x_min) / (w.x_max - w.x_min) * grid);
    const double line = std::floor((row.start.y() - w.y_min) / (w.y_max - w.y_min) * grid);
    const bool inside = column >= 0 && column < grid && line >= 0 && line < grid;
    const std::size_t index =
        inside ? static_cast<std::size_t>(line) * static_cast<std::size_t>(grid) +
                     static_cast<std::size_t>(column)
               : 0;
    if (!inside || cell_center(w, grid, index) != row.start) {
      return fail({ErrorKind::bad_input, "a row starts at (" + std::to_string(row.start.x()) +
                                             ", " + std::to_string(row.start.y()) +
                                             "), which is no cell centre of this scenario's map: "
                                             "were the shards made from another scenario?"});
    }
    if (ordered[index]) {
      return fail({ErrorKind::bad_input, "the cell at (" + std::to_string(row.start.x()) + ", " +
                                             std::to_string(row.start.y()) +
                                             ") is in two shards: a shard is given twice"});
    }
    ordered[index] = &row;
  }
  std::vector<std::size_t> sample_cells;
  for (std::size_t first : first_rows) {
    if (first < rows.size()) {
      sample_cells.push_back(static_cast<std::size_t>(
          std::find(ordered.begin(), ordered.end(), &rows[first]) - ordered.begin()));
    }
  }
  if (auto failure = check_sample(job, ordered, sample_cells)) return fail(*failure);
  std::string csv = basin_csv_header() + '\n';
  BasinMap map{.grid = grid};
  for (const BasinRow* row : ordered) {
    csv += row->text;
    map.cells.push_back(row->cell);
  }
  return write_basin(options, job, map, std::move(csv));
}

int run_sweep(const SweepOptions& options) {
  const SweepRequest request{options.sets, options.metric};
  const auto loaded = load_scenario_document(options.scenario, request);
  if (!loaded) return fail(loaded.error());
  const ScenarioDocument& document = loaded.value();
  if (!document.sweep) {
    return fail({ErrorKind::bad_input, options.scenario +
                                           ": nothing to sweep: give --set PATH=VALUES or a sweep: "
                                           "section"});
  }
  std::vector<ImageFormat> formats = document.figure.formats;
  if (!options.formats.empty()) {
    auto parsed = parse_formats(options.formats);
    if (!parsed) return fail(parsed.error());
    formats = std::move(parsed).value();
  }
  if (auto failure = check_out_dir(options.out_dir)) return fail(*failure);
  const SweepPlan& plan = *document.sweep;
  const InterruptGuard guard;
  std::optional<std::vector<SimulationResult>> results;
  {
    ProgressBar bar("sweep", options.quiet);
    results = simulate_sweep(
        plan, sweep_draws_trajectories(plan),
        {.stop = &interrupted(),
         .progress = [&](std::size_t done, std::size_t total) { bar.update(done, total); }});
  }
  if (!results) return fail({ErrorKind::interrupted, kInterruptedMessage});
  const Figure figure = build_sweep_figure(document.figure, plan, *results);
  auto files = render_figure_files(figure, options.out_dir, stem_of(options.scenario), formats,
                                   document.figure.dpi);
  if (!files) return fail(files.error());
  std::vector<FileContent> outputs = std::move(files).value();
  if (!options.csv.empty()) outputs.push_back({options.csv, sweep_csv(plan, *results)});
  if (const auto error = write_files_atomically(outputs)) {
    return fail(*error);
  }
  std::map<Outcome, std::size_t> counts;
  for (const SimulationResult& result : *results) ++counts[result.outcome];
  std::cout << plan.runs.size() << " runs:";
  for (const auto& [outcome, count] : counts)
    std::cout << ' ' << to_string(outcome) << ' ' << count;
  std::cout << '\n';
  for (const FileContent& file : outputs) {
    std::cout << file.path.string() << " (" << file.content.size() << " bytes)\n";
  }
  return kExitOk;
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
