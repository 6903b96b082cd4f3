// In-process cost of one figure, for bench/peer_figure.yaml (the figure
// ../shared/peers/mpl_figure.py draws, 51 x 51 arrows): the whole figure from the scenario file
// to PNG bytes, and rendering alone to PNG, SVG and PDF.
// Run: build/release/bench/figure_bench  (Release build); bench/figure_vs_matplotlib runs it.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "apfield/figure_spec.h"
#include "apfield/input_error.h"
#include "apfield/render2d.h"
#include "apfield/scenario_file.h"
#include "apfield/simulation.h"

namespace apfield {
namespace {

const std::filesystem::path kScenarioFile =
    std::filesystem::path(APFIELD_BENCH_DIR) / "peer_figure.yaml";

/// A scenario file with its runs simulated and its figure built, as `apfield render` does it.
struct BuiltFigure {
  FigureSpec spec;
  Figure figure;
};

/// Loads, simulates and builds the figure; on a bad file, reports it to `state` and returns empty.
std::optional<BuiltFigure> build_from_file(benchmark::State& state) {
  auto loaded = load_scenario_document(kScenarioFile);
  if (!loaded) {
    state.SkipWithError(to_string(loaded.error()).c_str());
    return std::nullopt;
  }
  const ScenarioDocument& document = loaded.value();
  std::vector<SimulationResult> results;
  results.reserve(document.runs.size());
  for (const ScenarioRun& run : document.runs) results.push_back(simulate(run.scenario.simulation));
  std::vector<FigureRun> figure_runs;
  for (std::size_t i = 0; i < document.runs.size(); ++i) {
    figure_runs.push_back({document.runs[i].label, &document.runs[i].scenario, &results[i]});
  }
  return BuiltFigure{document.figure, build_figure(document.figure, figure_runs)};
}

void BM_WholeFigurePng(benchmark::State& state) {
  for (auto _ : state) {
    const std::optional<BuiltFigure> built = build_from_file(state);
    if (!built) return;
    const auto bytes = render_figure(built->figure, ImageFormat::png, built->spec.dpi);
    if (!bytes) {
      state.SkipWithError(bytes.error().message.c_str());
      return;
    }
    benchmark::DoNotOptimize(bytes.value().data());
  }
}
BENCHMARK(BM_WholeFigurePng)->Unit(benchmark::kMillisecond);

/// Renders a figure built once, outside the timed loop, so only drawing and encoding count.
void render_prebuilt(benchmark::State& state, ImageFormat format) {
  const std::optional<BuiltFigure> built = build_from_file(state);
  if (!built) return;
  std::size_t byte_count = 0;
  for (auto _ : state) {
    const auto bytes = render_figure(built->figure, format, built->spec.dpi);
    if (!bytes) {
      state.SkipWithError(bytes.error().message.c_str());
      return;
    }
    byte_count = bytes.value().size();
    benchmark::DoNotOptimize(bytes.value().data());
  }
  state.counters["bytes"] = static_cast<double>(byte_count);
}
BENCHMARK_CAPTURE(render_prebuilt, png, ImageFormat::png)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(render_prebuilt, svg, ImageFormat::svg)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(render_prebuilt, pdf, ImageFormat::pdf)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace apfield

BENCHMARK_MAIN();
