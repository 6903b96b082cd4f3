#include "apfield/core/batch_simulation.h"

#include <algorithm>
#include <atomic>
#include <span>
#include <variant>
#include <vector>

#include "support/batch_expectations.h"
#include "support/lab_fixtures.h"
#include <gtest/gtest.h>

namespace apfield {
namespace {

using testing::expect_batch_matches_exact;
using testing::expect_every_build_matches_exact;
using testing::grid_starts;
using testing::lab_integrator_one_point_obstacle;
using testing::lab_unicycle_two_disc_obstacles;
using testing::many_discs;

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
    SCOPED_TRACE(unicycle ? "unicycle" : "integrator");
    expect_every_build_matches_exact(with_terms(terms, unicycle), 14, least_outcomes);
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

// The kernel takes a whole k's power by products and a power of two's root by square roots: k = 2
// takes one square root, k = 3 its root by std::pow, k = 2.5 both by std::pow, and k = 1 keeps
// gamma and s as they are.
TEST(SimulateBatch, MatchesANavigationFunctionOfEveryKindOfExponent) {
  for (const double k : {1.0, 2.0, 3.0, 2.5}) {
    SCOPED_TRACE("k = " + std::to_string(k));
    expect_every_build_matches(
        {NavigationFunction{.k = k, .bound = {.center = {5, 5}, .radius = 6.0}}}, 2);
  }
}

/// Every build, with `terms` among 100 discs. The attraction is weak, so that the robots that it
/// holds against a disc rest where the repulsion is gentle: nearer the rim, explicit Euler steps of
/// 0.01 s overshoot, the robot rattles between discs, and its run turns on rounding. The lab's
/// unicycle is left out for that reason: at its speed it comes close to rims among so many discs
/// and is flung off (ResultsAmongManyDiscsDoNotDependOnTheOtherStarts runs it through the index).
void expect_every_build_matches_among_many_discs(const std::vector<PotentialTerm>& terms) {
  SimulationInput prototype = with_terms(terms, false);
  prototype.field.environment.obstacles = many_discs(grid_starts(prototype, 12));
  expect_every_build_matches_exact(prototype, 12, 2);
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

/// Expects the two batches to give every start the same outcome and metrics, to the bit.
void expect_identical_summaries(std::span<const RunSummary> a, std::span<const RunSummary> b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].outcome, b[i].outcome) << i;
    ASSERT_EQ(a[i].outcome_step, b[i].outcome_step) << i;
    ASSERT_EQ(a[i].metrics.path_length, b[i].metrics.path_length) << i;
    ASSERT_EQ(a[i].metrics.control_effort, b[i].metrics.control_effort) << i;
    ASSERT_EQ(a[i].metrics.revolutions, b[i].metrics.revolutions) << i;
    ASSERT_EQ(a[i].metrics.least_clearance, b[i].metrics.least_clearance) << i;
    ASSERT_EQ(a[i].metrics.final_gradient_norm, b[i].metrics.final_gradient_norm) << i;
  }
}

/// Expects the starts from the 38th on to give the same bits in a batch of all `starts` as in one
/// without the first 37, where each lands in another lane of its block beside other robots.
void expect_results_independent_of_the_other_starts(const SimulationInput& prototype,
                                                    const std::vector<RobotState>& starts) {
  constexpr std::size_t kLeftOut = 37;
  const auto all = simulate_batch(prototype, starts);
  const auto shifted = simulate_batch(
      prototype, std::span<const RobotState>(starts.begin() + kLeftOut, starts.end()));
  ASSERT_TRUE(all && shifted);
  expect_identical_summaries(std::span<const RunSummary>(*all).subspan(kLeftOut), *shifted);
}

/// The discs a block looks at depend on where its other lanes are; the results must not.
TEST(SimulateBatch, ResultsAmongManyDiscsDoNotDependOnTheOtherStarts) {
  SimulationInput prototype =
      with_terms({QuadraticAttraction{1.0}, KhatibRepulsion{.weight = 0.2, .influence = 0.3},
                  VortexTerm{.weight = 0.2, .influence = 0.4}},
                 true);
  const std::vector<RobotState> starts = grid_starts(prototype, 12);
  prototype.field.environment.obstacles = many_discs(starts);
  expect_results_independent_of_the_other_starts(prototype, starts);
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
  expect_identical_summaries(*one, *three);
}

/// A robot's result depends on it alone, not on where in a block of lanes it lands.
TEST(SimulateBatch, ResultsDoNotDependOnTheOtherStartsInTheBatch) {
  const SimulationInput prototype = lab_unicycle_two_disc_obstacles();
  expect_results_independent_of_the_other_starts(prototype, grid_starts(prototype, 10));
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
