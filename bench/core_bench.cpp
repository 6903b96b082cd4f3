// Gradient evaluations and simulation steps per second for 1, 2 and 16 obstacles and on a map,
// and the distance transform of a map.
// Run: build/release/bench/core_bench  (Release build; numbers in docs/speed.md).
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "apfield/core/distance_transform.h"
#include "apfield/core/obstacle_map.h"
#include "apfield/core/simulation.h"

namespace apfield {
namespace {

/// 1: the lab's point obstacle; 2: the lab's two discs; otherwise a ring of discs round the goal.
std::vector<Disc> obstacles(int count) {
  if (count == 1) return {{.center = {4, 4}, .radius = 0}};
  if (count == 2) return {{.center = {4, 4}, .radius = 0.2}, {.center = {6, 4}, .radius = 0.2}};
  std::vector<Disc> ring;
  for (int i = 0; i < count; ++i) {
    const double angle = 2 * std::numbers::pi * i / count;
    ring.push_back(
        {.center = {5 + 4.5 * std::cos(angle), 5 + 4.5 * std::sin(angle)}, .radius = 0.2});
  }
  return ring;
}

SimulationInput lab_input(int obstacle_count, Robot robot) {
  SimulationInput input;
  input.field = {.environment = {.goal = {6, 6}, .obstacles = obstacles(obstacle_count)},
                 .terms = {QuadraticAttraction{1.0}, InverseRepulsion{1.0}}};
  input.robot = robot;
  input.start = {.position = {2, 1}, .speed = 1.0, .heading = std::numbers::pi / 4};
  return input;
}

void BM_Gradient(benchmark::State& state) {
  const SimulationInput input = lab_input(static_cast<int>(state.range(0)), IntegratorRobot{});
  std::vector<Vec2> points;
  for (int i = 0; i < 32; ++i) {
    for (int j = 0; j < 32; ++j) points.push_back({0.05 + 0.31 * i, 0.07 + 0.31 * j});
  }
  for (auto _ : state) {
    for (const Vec2& p : points) benchmark::DoNotOptimize(gradient(input.field, p));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(points.size()));
}
BENCHMARK(BM_Gradient)->ArgName("obstacles")->Arg(1)->Arg(2)->Arg(16);

/// Runs `input` over and over, counting its steps.
void count_steps(benchmark::State& state, const SimulationInput& input) {
  std::int64_t steps = 0;
  for (auto _ : state) {
    const SimulationResult result = simulate(input);
    steps += result.metrics.steps;
    benchmark::DoNotOptimize(result.trajectory.states.back());
  }
  state.SetItemsProcessed(steps);
}

void simulate_steps(benchmark::State& state, Robot robot) {
  count_steps(state, lab_input(static_cast<int>(state.range(0)), robot));
}

void BM_SimulateIntegrator(benchmark::State& state) { simulate_steps(state, IntegratorRobot{}); }
BENCHMARK(BM_SimulateIntegrator)->ArgName("obstacles")->Arg(1)->Arg(2)->Arg(16);

void BM_SimulateUnicycle(benchmark::State& state) { simulate_steps(state, UnicycleRobot{}); }
BENCHMARK(BM_SimulateUnicycle)->ArgName("obstacles")->Arg(1)->Arg(2)->Arg(16);

/// A width × height map: kind 0 is random obstacles over 10 % of the cells; kind 1 is a building,
/// its outer walls and inner ones every 100 cells, each with a door 20 cells wide.
std::vector<std::uint8_t> map_mask(int width, int height, int kind) {
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(width) *
                                 static_cast<std::size_t>(height));
  const auto cell = [&](int column, int row) -> std::uint8_t& {
    return mask[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
                static_cast<std::size_t>(column)];
  };
  if (kind == 0) {
    std::mt19937_64 random(42);
    std::bernoulli_distribution occupied(0.1);
    for (std::uint8_t& c : mask) c = occupied(random) ? 1 : 0;
    return mask;
  }
  for (int row = 0; row < height; ++row) {
    for (int column = 0; column < width; ++column) {
      const bool wall =
          row % 100 == 0 || column % 100 == 0 || row == height - 1 || column == width - 1;
      const bool door =
          row % 100 >= 40 && row % 100 < 60 && column % 100 >= 40 && column % 100 < 60;
      cell(column, row) = wall && !door ? 1 : 0;
    }
  }
  return mask;
}

void BM_DistanceTransform(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0));
  const int height = static_cast<int>(state.range(1));
  const std::vector<std::uint8_t> mask = map_mask(width, height, static_cast<int>(state.range(2)));
  for (auto _ : state) {
    const CellDistances cells = distance_transform(width, height, mask);
    benchmark::DoNotOptimize(cells.nearest.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(mask.size()));
}
BENCHMARK(BM_DistanceTransform)
    ->ArgNames({"width", "height", "walls"})
    ->Args({1000, 1700, 0})
    ->Args({1000, 1700, 1})
    ->Args({1700, 1000, 0})
    ->Args({1700, 1000, 1})
    ->Unit(benchmark::kMillisecond);

/// A robot of radius 0.2 m crossing a room, 5 m wide, of the building map, 300 × 300 cells of
/// 0.05 m: the steps per second of simulate() on a map, with the endpoint (0) or the swept (1)
/// collision check.
void BM_SimulateOnAMap(benchmark::State& state) {
  const std::vector<std::uint8_t> mask = map_mask(300, 300, 1);
  OccupancyGrid grid{.width = 300, .height = 300, .resolution = 0.05};
  for (const std::uint8_t obstacle : mask)
    grid.cells.push_back(obstacle ? Cell::occupied : Cell::free);
  SimulationInput input;
  input.field = {.environment = {.goal = {4.0, 3.5},
                                 .map = make_obstacle_map(std::move(grid), UnknownCells::occupied),
                                 .robot_radius = 0.2},
                 .terms = {QuadraticAttraction{0.2}, KhatibRepulsion{0.05, 0.6}}};
  input.start.position = {1.0, 1.0};
  input.settings = {.dt = 0.01, .steps = 2000};
  if (state.range(0) == 1) input.settings.collision = CollisionCheck::swept;
  count_steps(state, input);
}
BENCHMARK(BM_SimulateOnAMap)->ArgName("swept")->Arg(0)->Arg(1);

}  // namespace
}  // namespace apfield

BENCHMARK_MAIN();
