// In-process cost of one figure, for bench/peer_figure.yaml (the figure
// ../shared/peers/mpl_figure.py draws, 51 x 51 arrows): the whole figure from the scenario file
// to PNG bytes, and rendering alone to PNG, SVG and PDF.
// Run: build/release/bench/figure_bench  (Release build); bench/figure_vs_matplotlib runs it.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "apfield/render2d.h"
#include "apfield/report.h"

namespace apfield {
namespace {

const std::filesystem::path kScenarioFile =
    std::filesystem::path(APFIELD_BENCH_DIR) / "peer_figure.yaml";

/// The figure in memory, as `apfield render` makes it; on failure, reports it to `state`.
std::optional<RenderedScenario> render_once(benchmark::State& state,
                                            const std::vector<ImageFormat>& formats) {
  auto rendered = render_scenario(kScenarioFile, ".", formats);
  if (!rendered) {
    state.SkipWithError(rendered.error().message.c_str());
    return std::nullopt;
  }
  return std::move(rendered).value();
}

/// Load, simulate, build and draw to PNG bytes: everything `apfield render` does but the write.
void BM_WholeFigurePng(benchmark::State& state) {
  for (auto _ : state) {
    const std::optional<RenderedScenario> rendered = render_once(state, {ImageFormat::png});
    if (!rendered) return;
    benchmark::DoNotOptimize(rendered->outputs.front().content.data());
  }
}
BENCHMARK(BM_WholeFigurePng)->Unit(benchmark::kMillisecond);

/// Renders a figure built once, outside the timed loop, so only drawing and encoding count.
void render_prebuilt(benchmark::State& state, ImageFormat format) {
  const std::optional<RenderedScenario> built = render_once(state, {});
  if (!built) return;
  std::size_t byte_count = 0;
  for (auto _ : state) {
    const auto bytes = render_figure(built->figure, format, built->dpi);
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
