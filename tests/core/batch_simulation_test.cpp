#include "apfield/core/batch_simulation.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <numbers>
#include <variant>

#include "support/lab_fixtures.h"
#include <gtest/gtest.h>

namespace apfield {
namespace {

using testing::lab_integrator_one_point_obstacle;
using testing::lab_unicycle_two_disc_obstacles;

/// Starts at the centres of an n x n grid over [0, 10]^2, with the prototype's speed and heading.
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

void expect_near_optional(const std::optional<double>& a, const std::optional<double>& b,
                          double tolerance, const char* what, std::size_t i) {
  ASSERT_EQ(a.has_value(), b.has_value()) << what << " at start " << i;
  if (a) {
    EXPECT_NEAR(*a, *b, tolerance) << what << " at start " << i;
  }
}

/// The batch must give what simulate() gives for every start: the same outcome at the same step,
/// and metrics equal up to the rounding that vectorised maths and reassociation bring. Starts
/// whose outcome flips on such rounding would be a threshold tie; none occur on these grids.
void expect_batch_matches_exact(const SimulationInput& prototype, int n, BatchKernel kernel,
                                std::size_t least_outcomes = 3) {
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
    const RunMetrics& a = fast.metrics;
    const RunMetrics& b = exact.metrics;
    EXPECT_EQ(a.steps, b.steps) << i;
    EXPECT_NEAR(a.final_distance, b.final_distance, 1e-9) << i;
    EXPECT_NEAR(a.path_length, b.path_length, 1e-9) << i;
    EXPECT_NEAR(a.control_effort, b.control_effort, 1e-6 * (1 + b.control_effort)) << i;
    EXPECT_NEAR(a.time_near_obstacles, b.time_near_obstacles, 1e-12) << i;
    EXPECT_NEAR(a.revolutions, b.revolutions, 1e-9) << i;
    EXPECT_NEAR(a.least_clearance, b.least_clearance, 1e-9) << i;
    if (std::isfinite(b.final_gradient_norm)) {
      EXPECT_NEAR(a.final_gradient_norm, b.final_gradient_norm, 1e-9 * (1 + b.final_gradient_norm))
          << i;
    }
    expect_near_optional(a.path_ratio, b.path_ratio, 1e-9, "path_ratio", i);
    expect_near_optional(a.time_to_reach, b.time_to_reach, 1e-12, "time_to_reach", i);
    expect_near_optional(a.time_to_settle, b.time_to_settle, 1e-12, "time_to_settle", i);
    expect_near_optional(a.turn_effort, b.turn_effort, 1e-6, "turn_effort", i);
    EXPECT_TRUE(a.min_clearance.empty());
  }
  EXPECT_GE(seen.size(), least_outcomes) << "the grid should exercise several outcomes";
}

TEST(SimulateBatch, MatchesTheExactUnicycleRunAtEveryStart) {
  expect_batch_matches_exact(lab_unicycle_two_disc_obstacles(), 24, BatchKernel::automatic);
}

TEST(SimulateBatch, EveryKernelBuildMatchesTheExactUnicycleRun) {
  for (BatchKernel kernel : {BatchKernel::avx2, BatchKernel::baseline}) {
    expect_batch_matches_exact(lab_unicycle_two_disc_obstacles(), 12, kernel);
  }
}

TEST(SimulateBatch, MatchesTheExactIntegratorRunWithAStall) {
  SimulationInput prototype = lab_integrator_one_point_obstacle();
  prototype.field.environment.obstacles = {{.center = {5, 5}, .radius = 0.0},
                                           {.center = {3, 7}, .radius = 0.5}};
  prototype.field.terms = {QuadraticAttraction{1.0}, InverseRepulsion{20.0}};
  prototype.settings.steps = 600;
  expect_batch_matches_exact(prototype, 20, BatchKernel::automatic);
}

TEST(SimulateBatch, MatchesConicAttractionAndStopAtGoal) {
  SimulationInput prototype = lab_unicycle_two_disc_obstacles();
  prototype.field.terms = {ConicAttraction{2.0}, InverseRepulsion{0.5}};
  prototype.settings.stop_at_goal = true;
  prototype.settings.steps = 800;
  expect_batch_matches_exact(prototype, 16, BatchKernel::automatic, 2);
}

/// The lab's two discs and a third with `terms`, for the integrator or the lab's unicycle. The goal
/// is off the grid's diagonal: a unicycle started on the diagonal with the lab's heading of 45
/// degrees would drive through the goal, where its winding is a rounding tie.
SimulationInput with_terms(std::vector<PotentialTerm> terms, bool unicycle) {
  SimulationInput prototype =
      unicycle ? lab_unicycle_two_disc_obstacles() : lab_integrator_one_point_obstacle();
  prototype.field.environment.goal = {6.1, 5.9};
  prototype.field.environment.obstacles = {{.center = {4, 4}, .radius = 0.2},
                                           {.center = {6, 4}, .radius = 0.2},
                                           {.center = {3, 7}, .radius = 0.5}};
  // A conic pull keeps its strength at the goal, so the robot steps to and fro across it, where
  // its winding is a rounding tie (one build counts a crossing another does not): such runs stop
  // at the goal.
  prototype.settings.stop_at_goal = std::any_of(
      terms.begin(), terms.end(),
      [](const PotentialTerm& term) { return std::holds_alternative<ConicAttraction>(term); });
  prototype.field.terms = std::move(terms);
  return prototype;
}

/// Every combination of terms, for both robots, in every build of the kernel.
void expect_every_build_matches(const std::vector<PotentialTerm>& terms,
                                std::size_t least_outcomes) {
  for (const bool unicycle : {false, true}) {
    for (BatchKernel kernel : {BatchKernel::automatic, BatchKernel::avx2, BatchKernel::baseline}) {
      SCOPED_TRACE(::testing::Message() << (unicycle ? "unicycle" : "integrator") << ", kernel "
                                        << static_cast<int>(kernel));
      expect_batch_matches_exact(with_terms(terms, unicycle), 14, kernel, least_outcomes);
    }
  }
}

TEST(SimulateBatch, MatchesConicAttractionWithKhatibRepulsion) {
  expect_every_build_matches(
      {ConicAttraction{1.0}, KhatibRepulsion{.weight = 1.0, .influence = 1.0}}, 2);
}

TEST(SimulateBatch, MatchesGeCuiRepulsionOfASquareExponent) {
  expect_every_build_matches(
      {QuadraticAttraction{1.0}, GeCuiRepulsion{.weight = 0.5, .influence = 1.0, .exponent = 2.0}},
      2);
}

TEST(SimulateBatch, MatchesGeCuiRepulsionOfAFractionalExponent) {
  expect_every_build_matches(
      {QuadraticAttraction{1.0}, GeCuiRepulsion{.weight = 0.05, .influence = 1.0, .exponent = 3.5}},
      2);
}

TEST(SimulateBatch, MatchesHybridAttractionWithInverseRepulsion) {
  expect_every_build_matches(
      {HybridAttraction{.weight = 2.0, .threshold = 2.0}, InverseRepulsion{0.5}}, 2);
}

TEST(SimulateBatch, MatchesAVortexWithItsSensePerEncounter) {
  expect_every_build_matches({QuadraticAttraction{1.0}, InverseRepulsion{0.2},
                              VortexTerm{.weight = 1.0, .influence = 1.0}},
                             2);
}

TEST(SimulateBatch, MatchesANavigationFunctionOutsideItsBoundToo) {
  expect_every_build_matches(
      {NavigationFunction{.k = 4.0, .bound = {.center = {5, 5}, .radius = 6.0}}}, 2);
}

/// Many small discs over the grid, enough for the kernel to look them up in its index, none within
/// 0.3 m of a start: a start on a rim is flung away by a steep field, and its run then turns on
/// rounding.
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

/// Every build, with `terms` among 100 discs. The attraction is weak, so that the robots that it
/// holds against a disc rest where the repulsion is gentle: nearer the rim, explicit Euler steps of
/// 0.01 s overshoot, the robot rattles between discs, and its run turns on rounding. The lab's
/// unicycle is left out for that reason: at its speed it comes close to rims among so many discs
/// and is flung off (ResultsAmongManyDiscsDoNotDependOnTheOtherStarts runs it through the index).
void expect_every_build_matches_among_many_discs(const std::vector<PotentialTerm>& terms) {
  SimulationInput prototype = with_terms(terms, false);
  prototype.field.environment.obstacles = many_discs(grid_starts(prototype, 12));
  for (BatchKernel kernel : {BatchKernel::automatic, BatchKernel::avx2, BatchKernel::baseline}) {
    SCOPED_TRACE(::testing::Message() << "kernel " << static_cast<int>(kernel));
    expect_batch_matches_exact(prototype, 12, kernel, 2);
  }
}

TEST(SimulateBatch, MatchesKhatibRepulsionAmongManyDiscs) {
  expect_every_build_matches_among_many_discs(
      {QuadraticAttraction{0.1}, KhatibRepulsion{.weight = 0.1, .influence = 0.3}});
}

TEST(SimulateBatch, MatchesGeCuiRepulsionAndAVortexAmongManyDiscs) {
  expect_every_build_matches_among_many_discs(
      {ConicAttraction{0.5}, GeCuiRepulsion{.weight = 0.005, .influence = 0.3, .exponent = 2.0},
       VortexTerm{.weight = 0.05, .influence = 0.4}});
}

TEST(SimulateBatch, MatchesInverseRepulsionAmongManyDiscs) {
  expect_every_build_matches_among_many_discs({QuadraticAttraction{0.1}, InverseRepulsion{0.01},
                                               KhatibRepulsion{.weight = 0.1, .influence = 0.3}});
}

/// The discs a block looks at depend on where its other lanes are; the results must not.
TEST(SimulateBatch, ResultsAmongManyDiscsDoNotDependOnTheOtherStarts) {
  SimulationInput prototype =
      with_terms({QuadraticAttraction{1.0}, KhatibRepulsion{.weight = 0.2, .influence = 0.3},
                  VortexTerm{.weight = 0.2, .influence = 0.4}},
                 true);
  const std::vector<RobotState> starts = grid_starts(prototype, 12);
  prototype.field.environment.obstacles = many_discs(starts);
  const auto all = simulate_batch(prototype, starts);
  const std::span<const RobotState> tail(starts.begin() + 37, starts.end());
  const auto shifted = simulate_batch(prototype, tail);
  ASSERT_TRUE(all && shifted);
  for (std::size_t i = 0; i < tail.size(); ++i) {
    ASSERT_EQ((*all)[i + 37].metrics.path_length, (*shifted)[i].metrics.path_length) << i;
    ASSERT_EQ((*all)[i + 37].metrics.least_clearance, (*shifted)[i].metrics.least_clearance) << i;
    ASSERT_EQ((*all)[i + 37].metrics.final_gradient_norm, (*shifted)[i].metrics.final_gradient_norm)
        << i;
  }
}

TEST(SimulateBatch, EndsDivergingRunsBeforeTheirStateIsNotFinite) {
  SimulationInput prototype = lab_integrator_one_point_obstacle();
  prototype.field.terms = {QuadraticAttraction{1e200}};
  prototype.field.environment.obstacles.clear();
  const std::vector<RobotState> starts = grid_starts(prototype, 3);
  const auto batch = simulate_batch(prototype, starts);
  ASSERT_TRUE(batch);
  for (std::size_t i = 0; i < starts.size(); ++i) {
    SimulationInput input = prototype;
    input.start = starts[i];
    const SimulationResult exact = simulate(input);
    EXPECT_EQ((*batch)[i].outcome, exact.outcome) << i;
    EXPECT_EQ((*batch)[i].metrics.steps, exact.metrics.steps) << i;
    EXPECT_EQ((*batch)[i].metrics.final_distance, exact.metrics.final_distance) << i;
  }
  EXPECT_EQ((*batch)[0].outcome, Outcome::diverged);
}

TEST(SimulateBatch, ResultsDoNotDependOnTheThreadCount) {
  const SimulationInput prototype = lab_unicycle_two_disc_obstacles();
  const std::vector<RobotState> starts = grid_starts(prototype, 30);
  const auto one = simulate_batch(prototype, starts, {.threads = 1});
  const auto three = simulate_batch(prototype, starts, {.threads = 3});
  ASSERT_TRUE(one && three);
  for (std::size_t i = 0; i < starts.size(); ++i) {
    ASSERT_EQ((*one)[i].outcome, (*three)[i].outcome);
    ASSERT_EQ((*one)[i].metrics.path_length, (*three)[i].metrics.path_length);
    ASSERT_EQ((*one)[i].metrics.control_effort, (*three)[i].metrics.control_effort);
  }
}

/// A robot's result depends on it alone, not on where in a block of lanes it lands.
TEST(SimulateBatch, ResultsDoNotDependOnTheOtherStartsInTheBatch) {
  const SimulationInput prototype = lab_unicycle_two_disc_obstacles();
  const std::vector<RobotState> starts = grid_starts(prototype, 10);
  const auto all = simulate_batch(prototype, starts);
  const std::span<const RobotState> tail(starts.begin() + 37, starts.end());
  const auto shifted = simulate_batch(prototype, tail);
  ASSERT_TRUE(all && shifted);
  for (std::size_t i = 0; i < tail.size(); ++i) {
    ASSERT_EQ((*all)[i + 37].metrics.path_length, (*shifted)[i].metrics.path_length) << i;
    ASSERT_EQ((*all)[i + 37].metrics.revolutions, (*shifted)[i].metrics.revolutions) << i;
  }
}

TEST(SimulateBatch, StopsWhenAskedAndReportsProgress) {
  const SimulationInput prototype = lab_unicycle_two_disc_obstacles();
  const std::vector<RobotState> starts = grid_starts(prototype, 20);
  const std::atomic<bool> stop{true};
  EXPECT_FALSE(simulate_batch(prototype, starts, {.stop = &stop}));
  std::size_t last_done = 0;
  const auto done =
      simulate_batch(prototype, starts, {.progress = [&](std::size_t d, std::size_t total) {
                       EXPECT_EQ(total, starts.size());
                       EXPECT_GE(d, last_done);
                       last_done = d;
                     }});
  ASSERT_TRUE(done);
  EXPECT_EQ(last_done, starts.size());
}

TEST(SimulateBatch, HandlesAnEmptyBatch) {
  const auto none = simulate_batch(lab_unicycle_two_disc_obstacles(), {});
  ASSERT_TRUE(none);
  EXPECT_TRUE(none->empty());
}

}  // namespace
}  // namespace apfield
