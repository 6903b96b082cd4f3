// In-process cost of one figure, for bench/peer_figure.yaml (the figure
// ../shared/peers/mpl_figure.py draws, 51 x 51 arrows): the whole figure from the scenario file
// to PNG bytes, and rendering alone to PNG, SVG and PDF.
// Run: build/release/bench/figure_bench  (Release build); bench/figure_vs_matplotlib runs it.
#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "apfield/render2d/render2d.h"
#include "apfield/render3d/render3d.h"
#include "apfield/report/render_scenario.h"

namespace apfield {
namespace {

const std::filesystem::path kScenarioFile =
    std::filesystem::path(APFIELD_BENCH_DIR) / "peer_figure.yaml";

/// The figure in memory, as `apfield render` makes it; on failure, reports it to `state`.
std::optional<RenderedScenario> render_once(benchmark::State& state,
                                            const std::vector<ImageFormat>& formats) {
  auto rendered = render_scenario(kScenarioFile, ".", {.formats = formats});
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

/// The 3D view target: a 1024 x 1024 image of a 200 x 200 mesh (context creation included, as
/// every surface figure pays it).
void BM_Surface1024(benchmark::State& state) {
  Scene3d scene;
  SurfaceMesh& mesh = scene.surface;
  mesh.columns = mesh.rows = 200;
  for (int j = 0; j < 200; ++j) {
    for (int i = 0; i < 200; ++i) {
      const double x = i / 199.0 - 0.5, y = j / 199.0 - 0.5;
      mesh.heights.push_back(std::min(1.0, x * x + y * y + 0.02 / (0.01 + x * x + y * y)));
    }
  }
  mesh.z_max = 1.0;
  mesh.contour_levels = 12;
  for (auto _ : state) {
    const auto image = render_scene(scene, 1024, 1024);
    if (!image) {
      state.SkipWithError(image.error().message.c_str());
      return;
    }
    benchmark::DoNotOptimize(image.value().image.pixels.data());
  }
}
BENCHMARK(BM_Surface1024)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace apfield

BENCHMARK_MAIN();
