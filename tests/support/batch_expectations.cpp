#include "support/batch_expectations.h"

#include <cmath>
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

// Starts whose outcome flips on the rounding that vectorised maths and reassociation bring would
// be a threshold tie; none occur on the grids the tests use.
void expect_batch_matches_exact(const SimulationInput& prototype, int n, BatchKernel kernel,
                                std::size_t least_outcomes) {
  const std::vector<RobotState> starts = grid_starts(prototype, n);
  const std::optional<std::vector<RunSummary>> batch =
      simulate_batch(prototype, starts, {.kernel = kernel});
  ASSERT_TRUE(batch);
  ASSERT_EQ(batch->size(), starts.size());
  std::map<Outcome, int> seen;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    SimulationInput input = prototype;
    input.start = starts[i];
    const SimulationResult exact = simulate(input);
    const RunSummary& fast = (*batch)[i];
    ++seen[exact.outcome];
    ASSERT_EQ(fast.outcome, exact.outcome) << "start " << i;
    ASSERT_EQ(fast.outcome_step, exact.outcome_step) << "start " << i;
    expect_metrics_match(fast.metrics, exact.metrics, i);
  }
  EXPECT_GE(seen.size(), least_outcomes) << "the grid should exercise several outcomes";
}

}  // namespace apfield::testing
