#include "support/batch_expectations.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <map>
#include <optional>

#include <gtest/gtest.h>

namespace apfield::testing {
namespace {

/// The metrics' tolerance: 1e-9, relative to the size of values larger than 1.
double tolerance_for(double exact) { return 1e-9 * (1.0 + std::abs(exact)); }

void expect_near_optional(const std::optional<double>& a, const std::optional<double>& b,
                          const char* what, std::size_t i) {
  ASSERT_EQ(a.has_value(), b.has_value()) << what << " at start " << i;
  if (a) {
    EXPECT_NEAR(*a, *b, tolerance_for(*b)) << what << " at start " << i;
  }
}

void expect_metrics_match(const RunMetrics& a, const RunMetrics& b, std::size_t i) {
  EXPECT_EQ(a.steps, b.steps) << i;
  EXPECT_NEAR(a.final_distance, b.final_distance, tolerance_for(b.final_distance)) << i;
  EXPECT_NEAR(a.path_length, b.path_length, tolerance_for(b.path_length)) << i;
  EXPECT_NEAR(a.control_effort, b.control_effort, tolerance_for(b.control_effort)) << i;
  EXPECT_NEAR(a.time_near_obstacles, b.time_near_obstacles, 1e-12) << i;
  EXPECT_NEAR(a.revolutions, b.revolutions, tolerance_for(b.revolutions)) << i;
  if (std::isfinite(b.least_clearance)) {
    EXPECT_NEAR(a.least_clearance, b.least_clearance, tolerance_for(b.least_clearance)) << i;
  } else {
    EXPECT_EQ(a.least_clearance, b.least_clearance) << i;
  }
  if (std::isfinite(b.final_gradient_norm)) {
    EXPECT_NEAR(a.final_gradient_norm, b.final_gradient_norm, tolerance_for(b.final_gradient_norm))
        << i;
  } else {
    EXPECT_EQ(a.final_gradient_norm, b.final_gradient_norm) << i;
  }
  expect_near_optional(a.path_ratio, b.path_ratio, "path_ratio", i);
  expect_near_optional(a.time_to_reach, b.time_to_reach, "time_to_reach", i);
  expect_near_optional(a.time_to_settle, b.time_to_settle, "time_to_settle", i);
  expect_near_optional(a.turn_effort, b.turn_effort, "turn_effort", i);
  EXPECT_TRUE(a.min_clearance.empty());
}

}  // namespace

std::vector<RobotState> grid_starts(const SimulationInput& prototype, int n) {
  std::vector<RobotState> starts;
  for (int row = 0; row < n; ++row) {
    for (int column = 0; column < n; ++column) {
      RobotState start = prototype.start;
      start.position = {(column + 0.5) * 10.0 / n, (row + 0.5) * 10.0 / n};
      starts.push_back(start);
    }
  }
  return starts;
}

std::vector<Disc> many_discs(const std::vector<RobotState>& starts) {
  std::vector<Disc> discs;
  for (int i = 0; i < 400 && discs.size() < 100; ++i) {
    // A fixed scatter: the fractional parts of multiples of irrational numbers.
    const Vec2 center{10.0 * std::fmod(0.5 + i * 0.6180339887498949, 1.0),
                      10.0 * std::fmod(0.25 + i * 0.7548776662466927, 1.0)};
    const bool clear = std::all_of(starts.begin(), starts.end(), [&](const RobotState& start) {
      return (start.position - center).norm() > 0.3;
    });
    if (clear) discs.push_back({.center = center, .radius = i % 5 == 0 ? 0.0 : 0.05});
  }
  return discs;
}

namespace {

// Starts whose outcome flips on the rounding that vectorised maths and reassociation bring would
// be a threshold tie; none occur on the grids the tests use.
void expect_every_match(const SimulationInput& prototype, const std::vector<RobotState>& starts,
                        std::initializer_list<BatchKernel> kernels, std::size_t least_outcomes) {
  std::vector<SimulationResult> exact;
  std::map<Outcome, int> seen;
  for (const RobotState& start : starts) {
    SimulationInput input = prototype;
    input.start = start;
    exact.push_back(simulate(input));
    ++seen[exact.back().outcome];
  }
  EXPECT_GE(seen.size(), least_outcomes) << "the grid should exercise several outcomes";
  for (const BatchKernel kernel : kernels) {
    SCOPED_TRACE(::testing::Message() << "kernel " << static_cast<int>(kernel));
    const std::optional<std::vector<RunSummary>> batch =
        simulate_batch(prototype, starts, {.kernel = kernel});
    ASSERT_TRUE(batch);
    ASSERT_EQ(batch->size(), starts.size());
    for (std::size_t i = 0; i < starts.size(); ++i) {
      const RunSummary& fast = (*batch)[i];
      ASSERT_EQ(fast.outcome, exact[i].outcome) << "start " << i;
      ASSERT_EQ(fast.outcome_step, exact[i].outcome_step) << "start " << i;
      expect_metrics_match(fast.metrics, exact[i].metrics, i);
    }
  }
}

}  // namespace

void expect_batch_matches_exact(const SimulationInput& prototype, int n, BatchKernel kernel,
                                std::size_t least_outcomes) {
  expect_every_match(prototype, grid_starts(prototype, n), {kernel}, least_outcomes);
}

void expect_every_build_matches_exact(const SimulationInput& prototype, int n,
                                      std::size_t least_outcomes) {
  expect_every_build_matches_exact(prototype, grid_starts(prototype, n), least_outcomes);
}

void expect_every_build_matches_exact(const SimulationInput& prototype,
                                      const std::vector<RobotState>& starts,
                                      std::size_t least_outcomes) {
  expect_every_match(prototype, starts,
                     {BatchKernel::automatic, BatchKernel::avx2, BatchKernel::baseline},
                     least_outcomes);
}

}  // namespace apfield::testing
