#include "apfield/simulation.h"

#include <cmath>
#include <numbers>

#include "support/lab_fixtures.h"
#include <gtest/gtest.h>

namespace apfield {
namespace {

using testing::lab_integrator_one_point_obstacle;
using testing::lab_unicycle_two_disc_obstacles;
using testing::read_csv;
using testing::test_data_dir;

/// Checks every state against the lab's file (columns k, x, y[, v, theta]) to `tolerance`.
void expect_matches_lab_file(const SimulationResult& result, const std::string& file,
                             double tolerance) {
  const testing::CsvTable lab = read_csv(test_data_dir() / "lab-trajectories" / file);
  ASSERT_EQ(result.trajectory.states.size(), lab.rows.size());
  for (std::size_t k = 0; k < lab.rows.size(); ++k) {
    const std::vector<double>& row = lab.rows[k];
    const RobotState& state = result.trajectory.states[k];
    ASSERT_NEAR(state.position.x(), row[1], tolerance) << "step " << k;
    ASSERT_NEAR(state.position.y(), row[2], tolerance) << "step " << k;
    if (row.size() == 5) {
      ASSERT_NEAR(state.speed, row[3], tolerance) << "step " << k;
      ASSERT_NEAR(state.heading, row[4], tolerance) << "step " << k;
    }
  }
}

TEST(Simulate, ReproducesTheLabsIntegratorTrajectory) {
  const SimulationResult result = simulate(lab_integrator_one_point_obstacle());
  expect_matches_lab_file(result, "integrator_one_point_obstacle.csv", 1e-12);
}

TEST(Simulate, ReproducesTheLabsUnicycleTrajectory) {
  const SimulationResult result = simulate(lab_unicycle_two_disc_obstacles());
  expect_matches_lab_file(result, "unicycle_two_disc_obstacles.csv", 1e-12);
}

TEST(Simulate, IntegratorWithoutObstaclesFollowsTheClosedForm) {
  for (double alpha : {0.5, 1.0, 3.0}) {
    SimulationInput input;
    input.field = {.environment = {.goal = {6, 6}, .obstacles = {}},
                   .terms = {QuadraticAttraction{alpha}}};
    input.start.position = {2, 1};
    input.settings = {.dt = 0.01, .steps = 299};
    const SimulationResult result = simulate(input);
    ASSERT_EQ(result.trajectory.states.size(), 300u);
    const Vec2 goal{6, 6};
    for (int k = 0; k < 300; ++k) {
      const Vec2 expected = goal + std::pow(1 - 2 * alpha * 0.01, k) * (Vec2{2, 1} - goal);
      EXPECT_NEAR(
          (result.trajectory.states[static_cast<std::size_t>(k)].position - expected).norm(), 0.0,
          1e-12)
          << "alpha " << alpha << " step " << k;
    }
  }
}

TEST(Simulate, RecordsOneControlPerStep) {
  const SimulationResult result = simulate(lab_unicycle_two_disc_obstacles());
  EXPECT_EQ(result.trajectory.controls.size() + 1, result.trajectory.states.size());
  EXPECT_EQ(result.metrics.steps, 299);
  EXPECT_DOUBLE_EQ(result.metrics.duration, 2.99);
}

TEST(Simulate, StopsBeforeEnteringAnObstacle) {
  SimulationInput input = lab_integrator_one_point_obstacle();
  input.field.environment.obstacles = {{.center = {4, 4}, .radius = 0.5}};
  input.field.terms = {QuadraticAttraction{1.0}};  // nothing pushes it away
  input.start.position = {2, 2};
  const SimulationResult result = simulate(input);
  EXPECT_EQ(result.outcome, Outcome::collided);
  EXPECT_LT(result.metrics.steps, 299);
  for (const RobotState& state : result.trajectory.states) {
    EXPECT_GT(clearance(input.field.environment.obstacles[0], state.position), 0.0);
  }
  const RobotState& last = result.trajectory.states.back();
  const Control next_control = control(input.robot, last, *gradient(input.field, last.position));
  const RobotState refused = step(input.robot, last, next_control, input.settings.dt);
  EXPECT_LE(clearance(input.field.environment.obstacles[0], refused.position), 0.0);
}

TEST(Simulate, AStartInsideAnObstacleIsACollisionAtStepZero) {
  SimulationInput input = lab_integrator_one_point_obstacle();
  input.start.position = {4, 4};
  const SimulationResult result = simulate(input);
  EXPECT_EQ(result.outcome, Outcome::collided);
  EXPECT_EQ(result.metrics.steps, 0);
  EXPECT_EQ(result.trajectory.states.size(), 1u);
}

TEST(Simulate, StopsBeforeTheStateBecomesNonFinite) {
  SimulationInput input = lab_integrator_one_point_obstacle();
  input.settings.dt = 10.0;  // each step multiplies the distance to the goal by 19
  const SimulationResult result = simulate(input);
  EXPECT_EQ(result.outcome, Outcome::diverged);
  EXPECT_LT(result.metrics.steps, 299);
  for (const RobotState& state : result.trajectory.states) EXPECT_TRUE(is_finite(state));
}

TEST(Simulate, StopAtGoalEndsAtTheFirstStateWithinTolerance) {
  SimulationInput input = lab_integrator_one_point_obstacle();
  input.settings.stop_at_goal = true;
  const SimulationResult result = simulate(input);
  EXPECT_EQ(result.outcome, Outcome::reached);
  const std::vector<RobotState>& states = result.trajectory.states;
  const Vec2 goal = input.field.environment.goal;
  EXPECT_LE((states.back().position - goal).norm(), 0.1);
  EXPECT_GT((states[states.size() - 2].position - goal).norm(), 0.1);
  EXPECT_DOUBLE_EQ(*result.metrics.time_within_tolerance, result.metrics.duration);
}

TEST(Simulate, ByDefaultRunsEveryStepLikeTheLab) {
  const SimulationResult result = simulate(lab_integrator_one_point_obstacle());
  EXPECT_EQ(result.outcome, Outcome::reached);
  EXPECT_EQ(result.metrics.steps, 299);
  EXPECT_LT(*result.metrics.time_within_tolerance, result.metrics.duration);
}

/// The report's beta = 20 alpha case: the only minimum lies on the line from the obstacle
/// through the goal, at distance s from the obstacle where 2 (s - |g - c|) = 20 / s^2.
TEST(Simulate, StallsAtTheLocalMinimumWhenRepulsionDominates) {
  SimulationInput input = lab_unicycle_two_disc_obstacles();
  input.field.environment.obstacles = {{.center = {5, 5}, .radius = 0}};
  input.field.terms = {QuadraticAttraction{1.0}, InverseRepulsion{20.0}};
  input.settings.steps = 3000;
  const SimulationResult result = simulate(input);
  EXPECT_EQ(result.outcome, Outcome::stalled);

  const double goal_distance = std::sqrt(2.0);
  double s = 3.0;
  for (int i = 0; i < 50; ++i) {  // Newton on f(s) = s^2 (s - |g - c|) - 10
    s -= (s * s * (s - goal_distance) - 10) / (3 * s * s - 2 * s * goal_distance);
  }
  const Vec2 minimum = Vec2{5, 5} + s * Vec2{1, 1}.normalized();
  EXPECT_NEAR((result.trajectory.states.back().position - minimum).norm(), 0.0, 1e-4);
  EXPECT_GT(result.metrics.final_distance, 1.0);
}

TEST(Simulate, MeasuresClearanceAndPathLength) {
  const SimulationInput input = lab_unicycle_two_disc_obstacles();
  const SimulationResult result = simulate(input);
  const std::vector<Disc>& obstacles = input.field.environment.obstacles;
  ASSERT_EQ(result.metrics.min_clearance.size(), obstacles.size());
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    double least = 1e300;
    for (const RobotState& state : result.trajectory.states) {
      least = std::min(least, clearance(obstacles[i], state.position));
    }
    EXPECT_EQ(result.metrics.min_clearance[i], least);
    EXPECT_GT(least, 0.0);
  }
  EXPECT_DOUBLE_EQ(result.metrics.path_length, path_length(result.trajectory));
  EXPECT_GT(result.metrics.path_length, (Vec2{6, 6} - Vec2{2, 1}).norm());
}

TEST(Simulate, IsDeterministic) {
  const SimulationResult first = simulate(lab_unicycle_two_disc_obstacles());
  const SimulationResult second = simulate(lab_unicycle_two_disc_obstacles());
  ASSERT_EQ(first.trajectory.states.size(), second.trajectory.states.size());
  for (std::size_t k = 0; k < first.trajectory.states.size(); ++k) {
    EXPECT_EQ(first.trajectory.states[k].position, second.trajectory.states[k].position);
    EXPECT_EQ(first.trajectory.states[k].heading, second.trajectory.states[k].heading);
  }
}

}  // namespace
}  // namespace apfield
