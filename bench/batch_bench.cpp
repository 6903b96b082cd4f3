// Robot-steps per second of the batch kernel on the reference report's two-disc unicycle scenario
// (the basin-map workload), per instruction-set build and thread count, and of the exact scalar
// simulator for comparison; a 400 x 400 map of every combination of terms and every combination
// of robot, integrator and collision check beside the lab's; and runs among 10 and 10,000 Khatib
// discs, exact and batched. Run: build/release/bench/batch_bench
#include <atomic>
#include <cstdint>
#include <numbers>
#include <random>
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

/// The two-disc unicycle scenario's terms replaced by combination `which` (0 keeps the lab's).
void set_terms(std::int64_t which, SimulationInput& input) {
  const KhatibRepulsion khatib{.weight = 1.0, .influence = 1.0};
  switch (which) {
    case 0:
      break;
    case 1:
      input.field.terms = {ConicAttraction{1.0}, khatib};
      break;
    case 2:
      input.field.terms = {QuadraticAttraction{1.0},
                           GeCuiRepulsion{.weight = 0.5, .influence = 1.0, .exponent = 2.0}};
      break;
    case 3:
      input.field.terms = {QuadraticAttraction{1.0},
                           GeCuiRepulsion{.weight = 0.05, .influence = 1.0, .exponent = 3.5}};
      break;
    case 4:
      input.field.terms = {HybridAttraction{.weight = 2.0, .threshold = 2.0},
                           InverseRepulsion{0.5}};
      break;
    case 5:
      input.field.terms = {QuadraticAttraction{1.0}, InverseRepulsion{0.2},
                           VortexTerm{.weight = 1.0, .influence = 1.0}};
      break;
    default:
      input.field.terms = {
          NavigationFunction{.k = 4.0, .bound = {.center = {5, 5}, .radius = 7.5}}};
      break;
  }
}

/// The two-disc scenario's robot replaced by `steering` (0 the integrator, 1 the lab's unicycle,
/// 2 saturated, 3 offset_point), with `integrator` (0 Euler, 1 RK4) and `collision` (0 end point,
/// 1 swept).
void set_dynamics(std::int64_t steering, std::int64_t integrator, std::int64_t collision,
                  SimulationInput& input) {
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
  input.settings.integrator = integrator == 0 ? Integrator::euler : Integrator::rk4;
  input.settings.collision = collision == 0 ? CollisionCheck::endpoint : CollisionCheck::swept;
}

/// Arguments: the terms (0 the lab's quadratic + inverse, 1 conic + khatib, 2 quadratic + ge_cui
/// n = 2, 3 quadratic + ge_cui n = 3.5, 4 hybrid + inverse, 5 quadratic + inverse + vortex,
/// 6 navigation function), then the robot, integrator and collision check as set_dynamics() takes
/// them. A 400 x 400 map on one thread, one map per repetition: bench/every_combination interleaves
/// repetitions at random and compares medians, so that the load of a shared machine falls on every
/// combination alike. The lab's combination is (0, 1, 0, 0).
void BM_Combination(benchmark::State& state) {
  SimulationInput input = two_disc_unicycle();
  set_terms(state.range(0), input);
  set_dynamics(state.range(1), state.range(2), state.range(3), input);
  const std::vector<RobotState> starts = grid(400);
  std::atomic<std::size_t> exact_runs{0};
  const BatchOptions options{.threads = 1, .exact_runs = &exact_runs};
  for (auto _ : state) benchmark::DoNotOptimize(simulate_batch(input, starts, options));
  const double robot_steps = static_cast<double>(starts.size()) * input.settings.steps;
  state.counters["robot_steps_per_s"] =
      benchmark::Counter(robot_steps, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["exact_runs"] = static_cast<double>(exact_runs.load());
}

/// The lab's combination, then every other combination of terms with the lab's robot, and every
/// other robot, integrator and collision check with the lab's terms.
void lab_and_every_other_combination(benchmark::internal::Benchmark* benchmark) {
  for (std::int64_t terms = 0; terms <= 6; ++terms) benchmark->Args({terms, 1, 0, 0});
  for (std::int64_t steering = 0; steering <= 3; ++steering) {
    for (std::int64_t integrator = 0; integrator <= 1; ++integrator) {
      for (std::int64_t collision = 0; collision <= 1; ++collision) {
        if (steering == 1 && integrator == 0 && collision == 0) continue;
        benchmark->Args({0, steering, integrator, collision});
      }
    }
  }
}
BENCHMARK(BM_Combination)
    ->Apply(lab_and_every_other_combination)
    ->ArgNames({"terms", "steering", "rk4", "swept"})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

/// The integrator among `count` Khatib discs (rho0 = 0.3 m, radius 0.1 m) scattered over a 100 m
/// square, drawn to its centre.
SimulationInput khatib_discs(std::int64_t count) {
  SimulationInput input;
  std::mt19937_64 random(42);
  auto coordinate = [&random] { return 100.0 * static_cast<double>(random() >> 11) * 0x1p-53; };
  input.field.environment.goal = {50, 50};
  for (std::int64_t i = 0; i < count; ++i) {
    input.field.environment.obstacles.push_back(
        {.center = {coordinate(), coordinate()}, .radius = 0.1});
  }
  input.field.terms = {QuadraticAttraction{0.02},
                       KhatibRepulsion{.weight = 0.05, .influence = 0.3}};
  return input;
}

/// Starts on an n x n grid over the 100 m square.
std::vector<RobotState> square_grid(int n) {
  std::vector<RobotState> starts;
  for (int row = 0; row < n; ++row) {
    for (int column = 0; column < n; ++column) {
      starts.push_back({.position = {(column + 0.5) * 100.0 / n, (row + 0.5) * 100.0 / n}});
    }
  }
  return starts;
}

/// 100 exact runs among `state.range(0)` discs with the index built once for all of them, their
/// clearances as `detail` asks.
void run_among_khatib_discs(benchmark::State& state, ClearanceDetail detail) {
  SimulationInput input = khatib_discs(state.range(0));
  const ObstacleIndex index(input.field.environment.obstacles);
  const std::vector<RobotState> starts = square_grid(10);
  for (auto _ : state) {
    for (const RobotState& start : starts) {
      input.start = start;
      benchmark::DoNotOptimize(simulate(input, index, detail));
    }
  }
  state.counters["runs_per_s"] = benchmark::Counter(static_cast<double>(starts.size()),
                                                    benchmark::Counter::kIsIterationInvariantRate);
}

/// Argument: the number of discs. Runs that report every disc's clearance, as `apfield simulate`.
void BM_KhatibDiscsExact(benchmark::State& state) {
  run_among_khatib_discs(state, ClearanceDetail::per_obstacle);
}
BENCHMARK(BM_KhatibDiscsExact)->Arg(10)->Arg(10'000)->Unit(benchmark::kMillisecond);

/// Argument: the number of discs. Runs that report the least clearance only, as a basin map's
/// starts that stall are run.
void BM_KhatibDiscsExactLeast(benchmark::State& state) {
  run_among_khatib_discs(state, ClearanceDetail::least_only);
}
BENCHMARK(BM_KhatibDiscsExactLeast)->Arg(10)->Arg(10'000)->Unit(benchmark::kMillisecond);

/// Argument: the number of discs. A 200 x 200 map over the square on one thread.
void BM_KhatibDiscsBatch(benchmark::State& state) {
  const SimulationInput input = khatib_discs(state.range(0));
  const std::vector<RobotState> starts = square_grid(200);
  for (auto _ : state) benchmark::DoNotOptimize(simulate_batch(input, starts, {.threads = 1}));
  const double robot_steps = static_cast<double>(starts.size()) * input.settings.steps;
  state.counters["robot_steps_per_s"] =
      benchmark::Counter(robot_steps, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_KhatibDiscsBatch)->Arg(10)->Arg(10'000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace apfield

BENCHMARK_MAIN();
