// Robot-steps per second of the batch kernel on the reference report's two-disc unicycle scenario
// (the basin-map workload), per instruction-set build and thread count; a 400 x 400 map of every
// robot, integrator and collision check beside the lab's combination; and of the exact scalar
// simulator for comparison. Run: build/release/bench/batch_bench
#include <atomic>
#include <numbers>
#include <vector>

#include <benchmark/benchmark.h>

#include "apfield/core/batch_simulation.h"

namespace apfield {
namespace {

SimulationInput two_disc_unicycle() {
  SimulationInput input;
  input.field = {.environment = {.goal = {6, 6},
                                 .obstacles = {{.center = {4, 4}, .radius = 0.2},
                                               {.center = {6, 4}, .radius = 0.2}}},
                 .terms = {QuadraticAttraction{1.0}, InverseRepulsion{1.0}}};
  input.robot = UnicycleRobot{};
  input.start = {.position = {2, 1}, .speed = 1.0, .heading = std::numbers::pi / 4};
  return input;
}

std::vector<RobotState> grid(int n) {
  std::vector<RobotState> starts;
  for (int row = 0; row < n; ++row) {
    for (int column = 0; column < n; ++column) {
      starts.push_back({.position = {(column + 0.5) * 10.0 / n, (row + 0.5) * 10.0 / n},
                        .speed = 1.0,
                        .heading = std::numbers::pi / 4});
    }
  }
  return starts;
}

/// Arguments: grid side, threads, kernel build (0 automatic, 1 AVX2, 2 baseline).
void BM_BasinBatch(benchmark::State& state) {
  const SimulationInput input = two_disc_unicycle();
  const std::vector<RobotState> starts = grid(static_cast<int>(state.range(0)));
  const BatchOptions options{.threads = static_cast<int>(state.range(1)),
                             .kernel = static_cast<BatchKernel>(state.range(2))};
  for (auto _ : state) benchmark::DoNotOptimize(simulate_batch(input, starts, options));
  const double robot_steps = static_cast<double>(starts.size()) * input.settings.steps;
  state.counters["robot_steps_per_s"] =
      benchmark::Counter(robot_steps, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_BasinBatch)
    ->Args({400, 2, 0})
    ->Args({400, 1, 0})
    ->Args({400, 1, 1})
    ->Args({200, 1, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

/// Arguments: steering (0 integrator, 1 lab, 2 saturated, 3 offset_point unicycle), integrator
/// (0 Euler, 1 RK4), collision check (0 end point, 1 swept). The lab's combination is (1, 0, 0).
/// One thread, one map per repetition: bench/every_dynamics interleaves repetitions at random and
/// compares medians, so that the load of a shared machine falls on every combination alike.
void BM_EveryDynamics(benchmark::State& state) {
  SimulationInput input = two_disc_unicycle();
  const auto steering = state.range(0);
  if (steering == 0) {
    input.robot = IntegratorRobot{};
  } else {
    UnicycleRobot robot;
    robot.controller = steering == 1   ? UnicycleController::lab
                       : steering == 2 ? UnicycleController::saturated
                                       : UnicycleController::offset_point;
    robot.dead_band = 0.1;
    input.robot = robot;
  }
  input.settings.integrator = state.range(1) == 0 ? Integrator::euler : Integrator::rk4;
  input.settings.collision = state.range(2) == 0 ? CollisionCheck::endpoint : CollisionCheck::swept;
  const std::vector<RobotState> starts = grid(400);
  std::atomic<std::size_t> exact_runs{0};
  const BatchOptions options{.threads = 1, .exact_runs = &exact_runs};
  for (auto _ : state) benchmark::DoNotOptimize(simulate_batch(input, starts, options));
  const double robot_steps = static_cast<double>(starts.size()) * input.settings.steps;
  state.counters["robot_steps_per_s"] =
      benchmark::Counter(robot_steps, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["exact_runs"] = static_cast<double>(exact_runs.load());
}
BENCHMARK(BM_EveryDynamics)
    ->ArgsProduct({{0, 1, 2, 3}, {0, 1}, {0, 1}})
    ->ArgNames({"steering", "rk4", "swept"})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_ExactRuns(benchmark::State& state) {
  SimulationInput input = two_disc_unicycle();
  const std::vector<RobotState> starts = grid(40);
  for (auto _ : state) {
    for (const RobotState& start : starts) {
      input.start = start;
      benchmark::DoNotOptimize(simulate(input));
    }
  }
  const double robot_steps = static_cast<double>(starts.size()) * input.settings.steps;
  state.counters["robot_steps_per_s"] =
      benchmark::Counter(robot_steps, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ExactRuns)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace apfield

BENCHMARK_MAIN();
