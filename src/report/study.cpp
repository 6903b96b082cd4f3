#include "apfield/report/study.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <map>
#include <memory>

#include "surface_figure.h"

#include "apfield/core/outcome.h"
#include "apfield/core/overloaded.h"
#include "apfield/core/sweep_simulation.h"
#include "apfield/figure/basin_figure.h"
#include "apfield/figure/figure_builder.h"
#include "apfield/figure/sweep_figure.h"
#include "apfield/io/run_output.h"
#include "apfield/render2d/render2d.h"
#include "apfield/report/scenario_animation.h"

namespace apfield {
namespace {

using StudyResult = Result<std::optional<StudyOutput>, Error>;

Error bad_input(std::string message) { return {ErrorKind::bad_input, std::move(message)}; }

/// Why the command line's basin options do not fit the scenario, worded for the command line.
std::optional<Error> refused_overrides(const Scenario& scenario, const std::string& scenario_file,
                                       const BasinOverrides& overrides) {
  const auto rule =
      broken_basin_rule(scenario, overrides.heading.has_value(), overrides.headings.has_value());
  if (!rule) return std::nullopt;
  switch (*rule) {
    case BasinRule::square_workspace:
      return bad_input(scenario_file +
                       ": a basin map needs a square workspace (its N x N cells are square)");
    case BasinRule::heading_needs_unicycle:
      return bad_input(scenario_file +
                       ": --heading and --headings are for a unicycle; this scenario's robot is "
                       "an integrator");
    case BasinRule::one_heading_option:
      return bad_input("give --heading or --headings, not both");
  }
  return std::nullopt;
}

RunRecord run_record(const std::string& label, const FigureRun& run,
                     const std::filesystem::path& scenario_file) {
  const SimulationResult& result = *run.result;
  return {label, result.outcome, result.outcome_step * run.scenario->simulation.settings.dt,
          result.metrics,
          run_json(*run.scenario, scenario_file.string(), result, *run.critical_points)};
}

/// The runs as a figure draws them, with the critical points of each run's scenario, found once
/// for its record and its figures.
struct RecordedRuns {
  std::vector<std::vector<CriticalPoint>> critical_points;
  std::vector<FigureRun> figure_runs;  ///< pointing into critical_points
};

/// The runs, each recorded in `output`; `Run` is a ScenarioRun or a SweepRun. The result is not
/// to be copied (its runs point into it).
template <typename Run>
std::unique_ptr<RecordedRuns> record_runs(const std::vector<Run>& runs,
                                          const std::vector<SimulationResult>& results,
                                          const std::filesystem::path& scenario_file,
                                          StudyOutput& output) {
  auto recorded = std::make_unique<RecordedRuns>();
  for (const Run& run : runs) {
    recorded->critical_points.push_back(
        find_critical_points(run.scenario.simulation.field, run.scenario.workspace));
  }
  for (std::size_t i = 0; i < runs.size(); ++i) {
    recorded->figure_runs.push_back(
        {runs[i].label, &runs[i].scenario, &results[i], &recorded->critical_points[i]});
    output.runs.push_back(run_record(runs[i].label, recorded->figure_runs.back(), scenario_file));
  }
  output.parameters = common_parameter_line(recorded->figure_runs);
  return recorded;
}

/// The figure in each format as out_dir/STEM.EXT, put before the output's other figure files
/// (an animation), and the output finished.
StudyResult drawn(Figure figure, const ScenarioDocument& document, const StudyOptions& options,
                  StudyOutput output) {
  const std::string stem = options.scenario_file.stem().string();
  std::vector<FileContent> files;
  for (ImageFormat format : options.formats.value_or(document.figure.formats)) {
    auto bytes = render_figure(figure, format, document.figure.raster_dpi());
    if (!bytes) return Error{ErrorKind::runtime_failure, stem + ": " + bytes.error().message};
    files.push_back({options.out_dir / (stem + "." + std::string(to_string(format))),
                     std::move(bytes).value()});
  }
  for (FileContent& file : output.figures) files.push_back(std::move(file));
  output.figures = std::move(files);
  output.figure = std::move(figure);
  // A figure that leaves its parameter line out (figure.parameters: false) does so everywhere.
  if (!document.figure.parameters) output.parameters.clear();
  return std::optional<StudyOutput>(std::move(output));
}

/// The file's runs (one, or one per figure.vary value), drawn as a map or a surface, and with
/// `animate` the map's animation.
StudyResult draw_runs(const ScenarioDocument& document, const std::vector<ScenarioRun>& runs,
                      const StudyOptions& options, StudyOutput output) {
  std::vector<SimulationResult> results;
  results.reserve(runs.size());
  for (const ScenarioRun& run : runs) results.push_back(simulate(run.scenario.simulation));
  const std::unique_ptr<RecordedRuns> recorded =
      record_runs(runs, results, options.scenario_file, output);
  const std::vector<FigureRun>& figure_runs = recorded->figure_runs;
  if (document.figure.kind == FigureKind::surface) {
    auto surface = detail::build_surface_figure(document.figure, figure_runs);
    if (!surface) return Error{ErrorKind::runtime_failure, surface.error()};
    return drawn(std::move(surface).value(), document, options, std::move(output));
  }
  if (options.animate && animates(document.figure)) {
    auto files = animation_files(document.figure, figure_runs, options.out_dir,
                                 options.scenario_file.stem().string(), {});
    if (!files) return files.error();
    output.figures = std::move(files).value();
  }
  return drawn(build_figure(document.figure, figure_runs), document, options, std::move(output));
}

/// "6 runs: reached 4 collided 2".
std::string sweep_summary(const std::vector<SimulationResult>& results) {
  std::map<Outcome, std::size_t> counts;
  for (const SimulationResult& result : results) ++counts[result.outcome];
  std::string summary = std::to_string(results.size()) + " runs:";
  for (const auto& [outcome, count] : counts) {
    summary += ' ' + std::string(to_string(outcome)) + ' ' + std::to_string(count);
  }
  return summary;
}

StudyResult draw_sweep(const ScenarioDocument& document, const SweepPlan& plan,
                       const StudyOptions& options) {
  const auto results = simulate_sweep(
      plan.runs.size(),
      [&plan](std::size_t r) -> const SimulationInput& { return plan.runs[r].scenario.simulation; },
      sweep_draws_trajectories(plan), {.stop = options.stop, .progress = options.progress});
  if (!results) return std::optional<StudyOutput>();
  StudyOutput output;
  record_runs(plan.runs, *results, options.scenario_file, output);
  if (options.table) output.table = FileContent{*options.table, sweep_csv(plan, *results)};
  output.summary = sweep_summary(*results);
  return drawn(build_sweep_figure(document.figure, plan, *results), document, options,
               std::move(output));
}

/// What a basin map draws of each run, cells in the runs' order.
BasinMap basin_map(int grid, const std::vector<RunSummary>& runs) {
  BasinMap map{.grid = grid};
  map.cells.reserve(runs.size());
  for (const RunSummary& run : runs) map.cells.push_back({run.outcome, run.metrics.time_to_reach});
  return map;
}

/// "Of 160000 starts: reached 27355, max_steps 131287, collided 1358."
std::string outcome_shares(const BasinMap& map) {
  std::string text;
  for (Outcome outcome : kOutcomes) {
    const auto count = static_cast<std::size_t>(
        std::count_if(map.cells.begin(), map.cells.end(),
                      [outcome](const BasinCell& cell) { return cell.outcome == outcome; }));
    if (count == 0) continue;
    text +=
        (text.empty() ? "" : ", ") + std::string(to_string(outcome)) + " " + std::to_string(count);
  }
  return "Of " + std::to_string(map.cells.size()) + " starts: " + text + ".";
}

StudyResult draw_basin_map(const ScenarioDocument& document, const BasinSpec& spec,
                           const BasinMap& map, const StudyOptions& options, StudyOutput output) {
  output.parameters = parameter_line(document.scenario);
  output.summary = outcome_shares(map);
  output.notes.push_back(output.summary);
  return drawn(build_basin_figure(document.figure, document.scenario, spec, map), document, options,
               std::move(output));
}

/// Simulates the cells of a whole map, or of one shard (then only its CSV rows are made).
StudyResult simulate_basin_cells(const ScenarioDocument& document, const BasinSpec& spec,
                                 const SimulatedCells& simulated, const StudyOptions& options) {
  const auto total = static_cast<std::size_t>(spec.grid) * static_cast<std::size_t>(spec.grid);
  const IndexRange cells = shard_range(total, simulated.shard.value_or(Shard{}));
  const Scenario& scenario = document.scenario;
  const auto start = std::chrono::steady_clock::now();
  const auto runs =
      simulate_basin(scenario, spec, cells, {.stop = options.stop, .progress = options.progress});
  if (!runs) return std::optional<StudyOutput>();
  StudyOutput output;
  output.throughput = Throughput{
      .runs = runs->size(),
      .robot_steps = static_cast<double>(runs->size()) * std::max(spec.headings, 1) *
                     scenario.simulation.settings.steps,
      .seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
  if (options.table) {
    std::string csv = basin_csv_header() + '\n';
    for (std::size_t i = 0; i < runs->size(); ++i) {
      csv += basin_csv_row(cell_center(scenario.workspace, spec.grid, cells.begin + i), (*runs)[i],
                           scenario.simulation.settings.dt);
    }
    output.table = FileContent{*options.table, std::move(csv)};
  }
  if (!simulated.shard) {
    return draw_basin_map(document, spec, basin_map(spec.grid, *runs), options, std::move(output));
  }
  assert(options.table && "a shard makes only its CSV rows");
  output.summary = "shard " + std::to_string(simulated.shard->index + 1) + "/" +
                   std::to_string(simulated.shard->count) + ": cells " +
                   std::to_string(cells.begin) + " to " + std::to_string(cells.end) + " of " +
                   std::to_string(total) + " -> " + options.table->string();
  return std::optional<StudyOutput>(std::move(output));
}

StudyResult merge_basin_cells(const ScenarioDocument& document, const BasinSpec& spec,
                              const MergedCells& merged, const StudyOptions& options) {
  auto whole = merge_basin_shards(document.scenario, spec, merged.shards, merged.grid);
  if (!whole) return bad_input(whole.error());
  MergedBasin map = std::move(whole).value();
  StudyOutput output;
  if (options.table) output.table = FileContent{*options.table, std::move(map.csv)};
  BasinSpec merged_spec = spec;
  merged_spec.grid = map.map.grid;
  return draw_basin_map(document, merged_spec, map.map, options, std::move(output));
}

}  // namespace

Result<ScenarioDocument, Error> basin_document(ScenarioDocument document,
                                               const std::string& scenario_file,
                                               const BasinOverrides& overrides, bool grid_known) {
  using Written = Result<std::optional<BasinSpec>, Error>;
  const auto not_one = [&scenario_file] {
    return bad_input(scenario_file +
                     ": a basin map draws one scenario; this file is a sweep or varies a key");
  };
  const Written written = std::visit(
      overloaded{[](const SingleRun&) -> Written { return std::optional<BasinSpec>(); },
                 [&](const VariedRuns&) -> Written { return not_one(); },
                 [&](const SweepPlan&) -> Written { return not_one(); },
                 [](const BasinSpec& spec) -> Written { return std::optional<BasinSpec>(spec); }},
      document.study);
  if (!written) return written.error();
  if (auto failure = refused_overrides(document.scenario, scenario_file, overrides)) {
    return *failure;
  }
  if (!written.value() && !overrides.grid && !grid_known) {
    return bad_input("--grid N is required: " + scenario_file + " has no basin: section");
  }
  BasinSpec spec = written.value().value_or(BasinSpec{});
  if (overrides.grid) spec.grid = *overrides.grid;
  if (overrides.heading) {
    spec.heading = *overrides.heading;
    spec.headings = 1;
  }
  if (overrides.headings) {
    spec.headings = *overrides.headings;
    spec.heading.reset();
  }
  if (overrides.coloring) document.figure.basin_coloring = *overrides.coloring;
  document.study = spec;
  return document;
}

Result<ScenarioDocument, Error> sweep_document(ScenarioDocument document,
                                               const std::string& scenario_file) {
  if (std::holds_alternative<SweepPlan>(document.study)) return document;
  return bad_input(scenario_file +
                   ": nothing to sweep: give --set PATH=VALUES or a sweep: section");
}

Result<std::optional<StudyOutput>, Error> run_study(const ScenarioDocument& document,
                                                    const StudyOptions& options) {
  return std::visit(
      overloaded{[&](const SingleRun&) {
                   return draw_runs(document, {{"", document.scenario}}, options, {});
                 },
                 [&](const VariedRuns& varied) {
                   StudyOutput output;
                   output.varied_key = varied.varied_key;
                   return draw_runs(document, varied.runs, options, std::move(output));
                 },
                 [&](const SweepPlan& plan) { return draw_sweep(document, plan, options); },
                 [&](const BasinSpec& spec) {
                   return std::visit(
                       overloaded{[&](const SimulatedCells& simulated) {
                                    return simulate_basin_cells(document, spec, simulated, options);
                                  },
                                  [&](const MergedCells& merged) {
                                    return merge_basin_cells(document, spec, merged, options);
                                  }},
                       options.cells);
                 }},
      document.study);
}

}  // namespace apfield
