#include "apfield/report/render_scenario.h"

#include <algorithm>
#include <array>

#include "surface_figure.h"
#include <sha2.h>

#include "apfield/core/outcome.h"
#include "apfield/core/sweep_simulation.h"
#include "apfield/figure/figure_builder.h"
#include "apfield/figure/sweep_figure.h"
#include "apfield/io/atomic_file.h"
#include "apfield/io/input_error.h"
#include "apfield/io/run_output.h"
#include "apfield/io/scenario_file.h"
#include "apfield/io/study_output.h"
#include "apfield/render2d/render2d.h"
#include "apfield/report/scenario_animation.h"

namespace apfield {

std::string sha256_hex(const std::string& bytes) {
  SHA2_CTX context;
  SHA256Init(&context);
  SHA256Update(&context, reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  std::array<char, SHA256_DIGEST_STRING_LENGTH> hex{};
  SHA256End(&context, hex.data());
  return hex.data();
}

namespace {

RunRecord run_record(const std::string& label, const Scenario& scenario,
                     const std::filesystem::path& scenario_file, const SimulationResult& result) {
  return {label, result.outcome, result.outcome_step * scenario.simulation.settings.dt,
          result.metrics, run_json(scenario, scenario_file.string(), result)};
}

/// The runs as a figure draws them, each recorded for the gallery and manifest; `Run` is a
/// ScenarioRun or a SweepRun.
template <typename Run>
std::vector<FigureRun> record_runs(const std::vector<Run>& runs,
                                   const std::vector<SimulationResult>& results,
                                   const std::filesystem::path& scenario_file,
                                   RenderedScenario& rendered) {
  std::vector<FigureRun> figure_runs;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    figure_runs.push_back({runs[i].label, &runs[i].scenario, &results[i]});
    rendered.runs.push_back(run_record(runs[i].label, runs[i].scenario, scenario_file, results[i]));
  }
  rendered.parameters = common_parameter_line(figure_runs);
  return figure_runs;
}

/// The file's runs (one, or one per figure.vary value), drawn as a map or a surface, and with
/// `animate` the map's animation as a GIF into `animations`.
Result<Figure, RenderFailure> draw_runs(const ScenarioDocument& document,
                                        const std::filesystem::path& scenario_file,
                                        const std::filesystem::path& out_dir, bool animate,
                                        RenderedScenario& rendered,
                                        std::vector<FileContent>& animations) {
  std::vector<SimulationResult> results;
  results.reserve(document.runs.size());
  for (const ScenarioRun& run : document.runs) results.push_back(simulate(run.scenario.simulation));
  const std::vector<FigureRun> figure_runs =
      record_runs(document.runs, results, scenario_file, rendered);
  if (document.figure.kind == FigureKind::surface) {
    auto surface = detail::build_surface_figure(document.figure, figure_runs);
    if (!surface) return RenderFailure{false, scenario_file.string() + ": " + surface.error()};
    return std::move(surface).value();
  }
  if (animate && animates(document.figure)) {
    auto files = animation_files(document.figure, figure_runs, out_dir, rendered.stem, {});
    if (!files) {
      return RenderFailure{files.error().bad_input,
                           scenario_file.string() + ": " + files.error().message};
    }
    animations = std::move(files).value();
  }
  return build_figure(document.figure, figure_runs);
}

Figure draw_sweep(const ScenarioDocument& document, const std::filesystem::path& scenario_file,
                  RenderedScenario& rendered) {
  const SweepPlan& plan = *document.sweep;
  const std::vector<SimulationResult> results =
      *simulate_sweep(plan, sweep_draws_trajectories(plan));
  record_runs(plan.runs, results, scenario_file, rendered);
  rendered.outputs.push_back({{}, sweep_csv(plan, results)});
  return build_sweep_figure(document.figure, plan, results);
}

Figure draw_basin(const ScenarioDocument& document, RenderedScenario& rendered) {
  const BasinSpec& spec = *document.basin;
  const auto cells = static_cast<std::size_t>(spec.grid) * static_cast<std::size_t>(spec.grid);
  const std::vector<RunSummary> runs = *simulate_basin(document.scenario, spec, {0, cells});
  const BasinMap map = basin_map(spec.grid, runs);
  rendered.parameters = parameter_line(document.scenario);
  rendered.notes.push_back(outcome_shares(map));
  return build_basin_figure(document.figure, document.scenario, spec, map);
}

}  // namespace

BasinMap basin_map(int grid, const std::vector<RunSummary>& runs) {
  BasinMap map{.grid = grid};
  map.cells.reserve(runs.size());
  for (const RunSummary& run : runs) map.cells.push_back({run.outcome, run.metrics.time_to_reach});
  return map;
}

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

Result<std::vector<FileContent>, RenderFailure> render_figure_files(
    const Figure& figure, const std::filesystem::path& out_dir, const std::string& stem,
    const std::vector<ImageFormat>& formats, double dpi) {
  std::vector<FileContent> files;
  for (ImageFormat format : formats) {
    auto bytes = render_figure(figure, format, dpi);
    if (!bytes) return RenderFailure{false, stem + ": " + bytes.error().message};
    files.push_back(
        {out_dir / (stem + "." + std::string(to_string(format))), std::move(bytes).value()});
  }
  return files;
}

Result<RenderedScenario, RenderFailure> render_scenario(
    const std::filesystem::path& scenario_file, const std::filesystem::path& out_dir,
    const std::optional<std::vector<ImageFormat>>& formats, bool animate) {
  const auto loaded = load_scenario_document(scenario_file);
  if (!loaded) return RenderFailure{true, to_string(loaded.error())};
  const ScenarioDocument& document = loaded.value();

  RenderedScenario rendered;
  std::vector<FileContent> animations;
  rendered.stem = scenario_file.stem().string();
  rendered.scenario_file = scenario_file;
  rendered.scenario_sha256 = sha256_hex(document.text);
  rendered.caption = document.figure.caption;
  rendered.varied_key = document.varied_key;
  if (document.basin) {
    rendered.figure = draw_basin(document, rendered);
  } else if (document.sweep) {
    rendered.figure = draw_sweep(document, scenario_file, rendered);
  } else {
    auto figure = draw_runs(document, scenario_file, out_dir, animate, rendered, animations);
    if (!figure) return figure.error();
    rendered.figure = std::move(figure).value();
  }
  for (FileContent& table : rendered.outputs) table.path = out_dir / (rendered.stem + ".csv");
  // A figure that leaves its parameter line out (figure.parameters: false) does so everywhere.
  if (!document.figure.parameters) rendered.parameters.clear();
  rendered.title = rendered.figure.title;
  rendered.dpi = document.figure.dpi;

  auto files = render_figure_files(rendered.figure, out_dir, rendered.stem,
                                   formats.value_or(document.figure.formats), document.figure.dpi);
  if (!files) return RenderFailure{false, scenario_file.string() + ": " + files.error().message};
  for (FileContent& file : std::move(files).value()) rendered.outputs.push_back(std::move(file));
  for (FileContent& file : animations) rendered.outputs.push_back(std::move(file));
  return rendered;
}

Result<RenderedScenario, RenderFailure> render_scenario_file(
    const std::filesystem::path& scenario_file, const std::filesystem::path& out_dir,
    const std::optional<std::vector<ImageFormat>>& formats) {
  auto rendered = render_scenario(scenario_file, out_dir, formats);
  if (!rendered) return rendered;
  if (const auto error = write_files_atomically(rendered.value().outputs)) {
    return RenderFailure{false, *error};
  }
  return rendered;
}

}  // namespace apfield
