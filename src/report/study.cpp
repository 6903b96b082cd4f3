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
#include "apfield/io/basin_shards.h"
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

RunRecord run_record(const std::string& label, const FigureRun& run, const StudyOptions& options) {
  const SimulationResult& result = *run.result;
  RunRecord record{label,
                   result.outcome,
                   result.outcome_step * run.scenario->simulation.settings.dt,
                   result.metrics,
                   {}};
  if (options.run_json) {
    record.json =
        run_json(*run.scenario, options.scenario_file.string(), result, critical_points_of(run));
  }
  return record;
}

/// The runs as a figure draws them, with the critical points of each run's scenario, found once
/// for its record and its figures when there is a record's JSON to write.
struct RecordedRuns {
  std::vector<std::vector<CriticalPoint>> critical_points;
  std::vector<FigureRun> figure_runs;  ///< pointing into critical_points
};

/// The runs, each recorded in `output`; `Run` is a ScenarioRun or a SweepRun. The result is not
/// to be copied (its runs point into it).
template <typename Run>
std::unique_ptr<RecordedRuns> record_runs(const std::vector<Run>& runs,
                                          const std::vector<SimulationResult>& results,
                                          const StudyOptions& options, StudyOutput& output) {
  auto recorded = std::make_unique<RecordedRuns>();
  // Only a run record's JSON needs the points for certain; a figure that shows them finds them
  // itself (critical_points_of) when they were not found here.
  if (options.run_json) {
    for (const Run& run : runs) {
      recorded->critical_points.push_back(
          find_critical_points(run.scenario.simulation.field, run.scenario.workspace));
    }
  }
  for (std::size_t i = 0; i < runs.size(); ++i) {
    recorded->figure_runs.push_back({runs[i].label, &runs[i].scenario, &results[i],
                                     options.run_json ? &recorded->critical_points[i] : nullptr});
    output.runs.push_back(run_record(runs[i].label, recorded->figure_runs.back(), options));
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
  const std::unique_ptr<RecordedRuns> recorded = record_runs(runs, results, options, output);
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
  record_runs(plan.runs, *results, options, output);
  if (options.table) output.table = FileContent{*options.table, sweep_csv(plan, *results)};
  output.summary = sweep_summary(*results);
  return drawn(build_sweep_figure(document.figure, plan, *results), document, options,
               std::move(output));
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

/// The most runs simulated at once: a map's cells go through the batch in slices of about this
/// many, so that a 2000 x 2000 map holds 46 MB of run summaries at a time rather than 700 MB.
constexpr std::size_t kRunsPerSlice = std::size_t{1} << 18;

/// Simulates the cells of a whole map, or of one shard (then only its CSV rows are made, with
/// the sidecar that says which shard they are), a slice of cells at a time, the CSV written as
/// each slice is done.
StudyResult simulate_basin_cells(const ScenarioDocument& document, const BasinSpec& spec,
                                 const SimulatedCells& simulated, const StudyOptions& options) {
  const auto total = static_cast<std::size_t>(spec.grid) * static_cast<std::size_t>(spec.grid);
  const Shard shard = simulated.shard.value_or(Shard{});
  const IndexRange cells = shard_range(total, shard);
  const Scenario& scenario = document.scenario;
  std::optional<BasinCsvWriter> csv;
  if (options.table) {
    auto created = BasinCsvWriter::create(*options.table);
    if (!created) return created.error();
    csv.emplace(std::move(created).value());
  }
  const auto headings = static_cast<std::size_t>(std::max(spec.headings, 1));
  const std::size_t slice = std::max<std::size_t>(kRunsPerSlice / headings, 64);
  BasinMap map{.grid = spec.grid};
  if (!simulated.shard) map.cells.reserve(total);
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t begin = cells.begin; begin < cells.end; begin += slice) {
    const IndexRange part{begin, std::min(begin + slice, cells.end)};
    BatchOptions batch{.stop = options.stop};
    if (options.progress) {
      batch.progress = [&](std::size_t done, std::size_t) {
        options.progress((part.begin - cells.begin) * headings + done, cells.size() * headings);
      };
    }
    const auto runs = simulate_basin(scenario, spec, part, batch);
    if (!runs) return std::optional<StudyOutput>();
    if (csv) {
      if (auto error = csv->append_rows(scenario.workspace, spec.grid, part.begin, *runs,
                                        scenario.simulation.settings.dt)) {
        return *error;
      }
    }
    if (simulated.shard) continue;
    for (const RunSummary& run : *runs) {
      map.cells.push_back({run.outcome, run.metrics.time_to_reach});
    }
  }
  StudyOutput output;
  output.throughput = Throughput{
      .runs = cells.size(),
      .robot_steps =
          static_cast<double>(cells.size() * headings) * scenario.simulation.settings.steps,
      .seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
  if (!simulated.shard) {
    if (csv) output.basin_table = std::move(*csv).release();
    return draw_basin_map(document, spec, map, options, std::move(output));
  }
  assert(csv && "a shard makes only its CSV rows");
  const ShardIdentity identity{.scenario_sha256 = scenario_sha256(document),
                               .grid = spec.grid,
                               .heading = spec.heading,
                               .headings = spec.headings,
                               .shard = shard,
                               .rows = csv->rows(),
                               .bytes = csv->bytes(),
                               .crc32 = csv->crc32()};
  output.shard_identity =
      FileContent{shard_sidecar_path(*options.table), shard_sidecar_json(identity)};
  output.basin_table = std::move(*csv).release();
  output.summary = "shard " + std::to_string(shard.index + 1) + "/" + std::to_string(shard.count) +
                   ": cells " + std::to_string(cells.begin) + " to " + std::to_string(cells.end) +
                   " of " + std::to_string(total) + " -> " + options.table->string();
  return std::optional<StudyOutput>(std::move(output));
}

/// Checks the shards against each other and the document without reading their rows, then reads
/// them in cell order into the map (and the CSV, when asked for).
StudyResult merge_basin_cells(const ScenarioDocument& document, const BasinSpec& spec,
                              const MergedCells& merged, const StudyOptions& options) {
  const auto set =
      check_shard_set(merged.shard_files, {.scenario_file = options.scenario_file.string(),
                                           .scenario_sha256 = scenario_sha256(document),
                                           .heading = spec.heading,
                                           .headings = spec.headings,
                                           .grid = merged.grid});
  if (!set) return set.error();
  std::optional<StagedFile> csv;
  if (options.table) {
    auto created = StagedFile::create(*options.table);
    if (!created) return created.error();
    csv.emplace(std::move(created).value());
  }
  const auto map = merge_shards(set.value(), csv ? &*csv : nullptr);
  if (!map) return map.error();
  StudyOutput output;
  output.basin_table = std::move(csv);
  BasinSpec merged_spec = spec;
  merged_spec.grid = set.value().grid;
  return draw_basin_map(document, merged_spec, map.value(), options, std::move(output));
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
