// A basin map over the TurtleBot3 world (figures/maps/tb3_sandbox.yaml, issue 18's target: a
// 200 x 200 map in under 2 s on two cores): the batch kernel on an occupancy map, with the map
// loaded and its distance map built once outside the timing, as a study does before its runs.
// Run: build/release/bench/map_bench (bench/map_targets runs it with the distance transform's).
#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <utility>

#include <benchmark/benchmark.h>

#include "apfield/core/basin.h"
#include "apfield/core/obstacle_map.h"
#include "apfield/io/occupancy_map.h"

namespace apfield {
namespace {

/// The box round the map's free cells: the arena, without the unknown space round it.
Workspace free_extent(const OccupancyGrid& grid) {
  const double inf = std::numeric_limits<double>::infinity();
  Workspace box{.x_min = inf, .x_max = -inf, .y_min = inf, .y_max = -inf};
  for (int row = 0; row < grid.height; ++row) {
    for (int column = 0; column < grid.width; ++column) {
      if (cell_at(grid, {column, row}) != Cell::free) continue;
      const Vec2 centre = cell_centre(grid, {column, row});
      box.x_min = std::min(box.x_min, centre.x());
      box.x_max = std::max(box.x_max, centre.x());
      box.y_min = std::min(box.y_min, centre.y());
      box.y_max = std::max(box.y_max, centre.y());
    }
  }
  return box;
}

/// A TurtleBot3 (radius 0.105 m) drawn by a conic pull to a goal by the arena's east wall and kept
/// off the walls and the nine pillars by Khatib's FIRAS, 10 s in steps of 0.02 s, stopping at the
/// goal; unknown cells count as walls.
Scenario tb3_basin_scenario() {
  Result<OccupancyGrid, Error> grid = load_occupancy_map(APFIELD_BENCH_MAP_DIR "/tb3_sandbox.yaml");
  if (!grid) {
    std::cerr << "map_bench: " << grid.error().message << '\n';
    std::exit(2);
  }
  Scenario scenario;
  scenario.title = "TurtleBot3 world";
  scenario.workspace = free_extent(grid.value());
  SimulationInput& input = scenario.simulation;
  Environment& environment = input.field.environment;
  environment.goal = {2.0, 0.0};
  environment.map = make_obstacle_map(std::move(grid).value(), UnknownCells::occupied);
  environment.robot_radius = 0.105;
  input.field.terms = {ConicAttraction{1.0}, KhatibRepulsion{.weight = 0.05, .influence = 0.5}};
  input.settings.dt = 0.02;
  input.settings.steps = 500;
  input.settings.stop_at_goal = true;
  return scenario;
}

/// Arguments: grid side, threads.
void BM_TurtleBot3Basin(benchmark::State& state) {
  const Scenario scenario = tb3_basin_scenario();
  const BasinSpec spec{.grid = static_cast<int>(state.range(0))};
  const std::size_t cells =
      static_cast<std::size_t>(spec.grid) * static_cast<std::size_t>(spec.grid);
  const BatchOptions options{.threads = static_cast<int>(state.range(1))};
  for (auto _ : state) {
    benchmark::DoNotOptimize(simulate_basin(scenario, spec, {0, cells}, options));
  }
}
BENCHMARK(BM_TurtleBot3Basin)
    ->ArgNames({"grid", "threads"})
    ->Args({200, 2})
    ->Args({200, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

/// The same scenario's starts of a grid of the given side, each through simulate() on one thread:
/// what the kernel is measured against (per start, the basin map's 200 x 200 taking 25 times as
/// long as a 40 x 40 one).
void BM_TurtleBot3Exact(benchmark::State& state) {
  const Scenario scenario = tb3_basin_scenario();
  const auto side = static_cast<int>(state.range(0));
  const ObstacleIndex index(grown_obstacles(scenario.simulation.field.environment));
  for (auto _ : state) {
    SimulationInput input = scenario.simulation;
    for (std::size_t cell = 0; cell < static_cast<std::size_t>(side * side); ++cell) {
      input.start.position = cell_center(scenario.workspace, side, cell);
      benchmark::DoNotOptimize(simulate(input, index, ClearanceDetail::least_only));
    }
  }
}
BENCHMARK(BM_TurtleBot3Exact)->ArgName("grid")->Arg(40)->Unit(benchmark::kMillisecond);

/// The kernel on the same 40 x 40 starts, one thread.
BENCHMARK(BM_TurtleBot3Basin)
    ->ArgNames({"grid", "threads"})
    ->Args({40, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace apfield

BENCHMARK_MAIN();
