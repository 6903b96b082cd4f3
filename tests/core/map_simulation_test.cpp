#include <algorithm>
#include <cmath>
#include <vector>

#include "support/lab_fixtures.h"
#include <gtest/gtest.h>

#include "apfield/core/obstacle_map.h"
#include "apfield/core/simulation.h"

namespace apfield {
namespace {

/// A map of 60 x 40 cells of 0.1 m from the origin (x in [0, 6], y in [0, 4]) with a wall one
/// cell thick along column 30 (x in [3, 3.1]), whole or open in rows 17 to 22 (y in [1.7, 2.3]).
std::shared_ptr<const ObstacleMap> wall_map(bool open) {
  OccupancyGrid grid{
      .width = 60, .height = 40, .resolution = 0.1, .cells = std::vector<Cell>(2400, Cell::free)};
  for (int row = 0; row < 40; ++row) {
    if (!open || row < 17 || row > 22)
      grid.cells[static_cast<std::size_t>(row * 60 + 30)] = Cell::occupied;
  }
  return make_obstacle_map(std::move(grid), UnknownCells::occupied);
}

SimulationInput towards_the_wall(bool open) {
  SimulationInput input;
  input.field = {.environment = {.goal = {5, 2}, .map = wall_map(open), .robot_radius = 0.2},
                 .terms = {QuadraticAttraction{1.0}}};
  input.start.position = {1, 2};
  input.settings = {.dt = 0.01, .steps = 400};
  return input;
}

TEST(MapSimulation, StopsBeforeTheRobotsRimTouchesTheWall) {
  const SimulationResult result = simulate(towards_the_wall(false));
  EXPECT_EQ(result.outcome, Outcome::collided);
  const Vec2 last = result.trajectory.states.back().position;
  const double rim_clearance = 3.0 - last.x() - 0.2;
  EXPECT_GT(rim_clearance, 0.0);
  EXPECT_LT(rim_clearance, 0.05);                      // the refused step was shorter than that
  ASSERT_EQ(result.metrics.min_clearance.size(), 1u);  // the map is the one obstacle
  EXPECT_NEAR(result.metrics.min_clearance[0], rim_clearance, 1e-12);
  EXPECT_EQ(result.metrics.least_clearance, result.metrics.min_clearance[0]);
  // Near the wall (a rim within 0.5 m of it) from x = 2.3 on.
  double near = 0.0;
  for (std::size_t k = 0; k + 1 < result.trajectory.states.size(); ++k) {
    if (3.0 - result.trajectory.states[k].position.x() - 0.2 < 0.5) near += 0.01;
  }
  EXPECT_GT(near, 0.0);
  EXPECT_NEAR(result.metrics.time_near_obstacles, near, 1e-9);
}

TEST(MapSimulation, ASweptCheckCatchesAHugeStepOverAOneCellWall) {
  SimulationInput input = towards_the_wall(false);
  input.settings.dt = 0.4;  // the first step goes from x = 1 to x = 4.2, over the wall
  input.settings.steps = 5;
  const SimulationResult jumped = simulate(input);
  EXPECT_NE(jumped.outcome, Outcome::collided);
  EXPECT_GT(jumped.trajectory.states[1].position.x(), 4.0);
  input.settings.collision = CollisionCheck::swept;
  const SimulationResult caught = simulate(input);
  EXPECT_EQ(caught.outcome, Outcome::collided);
  EXPECT_EQ(caught.metrics.steps, 0);
}

TEST(MapSimulation, PassesAGapWiderThanTheRobot) {
  SimulationInput input = towards_the_wall(true);
  input.settings.collision = CollisionCheck::swept;
  const SimulationResult result = simulate(input);
  EXPECT_NE(result.outcome, Outcome::collided);
  EXPECT_GT(result.trajectory.states.back().position.x(), 4.5);
  // In the gap (states 35 and 36 are in it) the rim is 0.3 - 0.2 from both sides.
  EXPECT_NEAR(result.metrics.least_clearance, 0.1, 1e-9);
}

TEST(MapSimulation, AStartWithinTheRadiusOfAnObstacleIsACollision) {
  SimulationInput input = towards_the_wall(false);
  input.start.position = {2.85, 1.0};
  EXPECT_EQ(simulate(input).outcome, Outcome::collided);
  EXPECT_EQ(simulate(input).metrics.steps, 0);
  input.start.position = {2.75, 1.0};
  EXPECT_GT(simulate(input).metrics.steps, 0);
}

TEST(MapSimulation, AStepCapKeepsToAFractionOfTheClearanceFromTheRim) {
  SimulationInput input = towards_the_wall(false);
  input.field.environment.polygons = {{{{1.5, 0.5}, {2.0, 0.5}, {2.0, 1.0}}}};
  input.settings.dt = 0.2;
  input.settings.steps = 30;  // the clearance halves each step: 1.8 m / 2^30 is still far above
                              // the rounding of the positions
  input.settings.max_step_fraction = 0.5;
  const SimulationResult result = simulate(input);
  const std::vector<RobotState>& states = result.trajectory.states;
  ASSERT_GT(states.size(), 5u);
  for (std::size_t k = 1; k < states.size(); ++k) {
    const double before = least_clearance(input.field.environment, states[k - 1].position);
    ASSERT_LE((states[k].position - states[k - 1].position).norm(), 0.5 * before + 1e-12) << k;
  }
  EXPECT_NE(result.outcome, Outcome::collided);
}

/// A square polygon on the line from the start to the goal, with a disc far off, so that the
/// polygon is obstacle 1.
SimulationInput square_on_the_line() {
  SimulationInput input;
  input.field = {.environment = {.goal = {6.5, 3.5},
                                 .obstacles = {{{0.5, 6.5}, 0.2}},
                                 .polygons = {{{{3.6, 3.1}, {4.4, 3.1}, {4.4, 3.9}, {3.6, 3.9}}}},
                                 .robot_radius = 0.1},
                 .terms = {QuadraticAttraction{1.0}, KhatibRepulsion{2.0, 1.5}}};
  input.start.position = {1, 3.5};
  input.settings = {.dt = 0.01, .steps = 600};
  return input;
}

TEST(PolygonSimulation, AVortexSlidesTheRobotRoundASquareOnTheLine) {
  SimulationInput input = square_on_the_line();
  const SimulationResult held = simulate(input);
  EXPECT_NE(held.outcome, Outcome::reached);
  input.field.terms.push_back(VortexTerm{2.0, 1.5});
  const SimulationResult slid = simulate(input);
  EXPECT_EQ(slid.outcome, Outcome::reached);
  ASSERT_EQ(slid.metrics.min_clearance.size(), 2u);  // the disc, then the square
  EXPECT_GT(slid.metrics.min_clearance[1], 0.0);
  EXPECT_LT(slid.metrics.min_clearance[1], slid.metrics.min_clearance[0]);
  // On the line the sense is clockwise: the robot goes round above the square, and keeps that
  // sense behind it, where a sense taken by side would flip.
  const auto highest = std::max_element(
      slid.trajectory.states.begin(), slid.trajectory.states.end(),
      [](const RobotState& a, const RobotState& b) { return a.position.y() < b.position.y(); });
  EXPECT_GT(highest->position.y(), 3.9 + 0.1);
  for (const RobotState& state : slid.trajectory.states) {
    ASSERT_FALSE(touches_any(input.field.environment, state.position));
  }
}

TEST(RobotRadiusSimulation, RunsAsAPointRobotAmongTheDiscsGrownByIt) {
  for (const EscapeMethod method : {EscapeMethod::none, EscapeMethod::virtual_obstacle}) {
    SimulationInput with_radius = testing::disc_trap();
    with_radius.start.position = {1.5, 5.05};
    with_radius.settings.steps = 1500;
    with_radius.settings.collision = CollisionCheck::swept;
    with_radius.settings.max_step_fraction = 0.9;
    with_radius.settings.escape = {.method = method, .max_escapes = 2};
    with_radius.field.terms.push_back(VortexTerm{0.5, 0.8});
    with_radius.field.environment.robot_radius = 0.05;
    SimulationInput grown_discs = with_radius;
    grown_discs.field.environment.robot_radius = 0.0;
    grown_discs.field.environment.obstacles = grown_obstacles(with_radius.field.environment);
    const SimulationResult expected = simulate(grown_discs);
    const SimulationResult actual = simulate(with_radius);
    ASSERT_EQ(actual.trajectory.states.size(), expected.trajectory.states.size());
    for (std::size_t k = 0; k < actual.trajectory.states.size(); ++k) {
      ASSERT_EQ(actual.trajectory.states[k].position, expected.trajectory.states[k].position) << k;
    }
    EXPECT_EQ(actual.outcome, expected.outcome);
    EXPECT_EQ(actual.escapes.size(), expected.escapes.size());
    EXPECT_EQ(actual.metrics.min_clearance, expected.metrics.min_clearance);
    EXPECT_EQ(actual.metrics.time_near_obstacles, expected.metrics.time_near_obstacles);
  }
}

}  // namespace
}  // namespace apfield
