// The batch kernel on a real map, the TurtleBot3 world of Nav2 (figures/maps), read as a
// scenario reads it: checked start by start against simulate() in every instruction-set build.
#include <utility>
#include <vector>

#include "support/batch_expectations.h"
#include "support/lab_fixtures.h"
#include <gtest/gtest.h>

#include "apfield/core/batch_simulation.h"
#include "apfield/core/obstacle_map.h"
#include "apfield/io/occupancy_map.h"

namespace apfield {
namespace {

using testing::expect_every_build_matches_exact;
using testing::test_data_dir;

/// A TurtleBot3 (radius 0.105 m) drawn to a goal by the arena's east wall, among the arena's walls
/// and nine pillars, unknown cells counting as walls.
SimulationInput turtlebot_world(std::vector<PotentialTerm> terms, const Robot& robot) {
  Result<OccupancyGrid, Error> grid =
      load_occupancy_map(testing::figures_dir() / "maps/tb3_sandbox.yaml");
  EXPECT_TRUE(grid);
  SimulationInput input;
  input.field.environment.goal = {2.0, 0.0};
  input.field.environment.map = make_obstacle_map(std::move(grid).value(), UnknownCells::occupied);
  input.field.environment.robot_radius = 0.105;
  input.field.terms = std::move(terms);
  input.robot = robot;
  input.settings.dt = 0.02;
  input.settings.steps = 400;
  input.settings.stop_at_goal = true;
  return input;
}

/// Starts on an n x n grid over the arena, [-2.7, 2.5] x [-2.5, 2.4], heading east.
std::vector<RobotState> arena_starts(int n) {
  std::vector<RobotState> starts;
  for (int row = 0; row < n; ++row) {
    for (int column = 0; column < n; ++column) {
      starts.push_back({.position = {-2.7 + (column + 0.5) * 5.2 / n, -2.5 + (row + 0.5) * 4.9 / n},
                        .speed = 0.0,
                        .heading = 0.0});
    }
  }
  return starts;
}

TEST(SimulateBatchOnTheTurtleBot3World, MatchesKhatibRepulsionForTheIntegrator) {
  expect_every_build_matches_exact(
      turtlebot_world({ConicAttraction{1.0}, KhatibRepulsion{.weight = 0.05, .influence = 0.5}},
                      IntegratorRobot{}),
      arena_starts(16), 3);
}

TEST(SimulateBatchOnTheTurtleBot3World, MatchesAVortexForTheUnicycle) {
  expect_every_build_matches_exact(
      turtlebot_world({QuadraticAttraction{0.5}, KhatibRepulsion{.weight = 0.02, .influence = 0.4},
                       VortexTerm{.weight = 0.02, .influence = 0.4}},
                      UnicycleRobot{.limits = {.speed = 0.5, .turn_rate = 3.0}}),
      arena_starts(12), 3);
}

}  // namespace
}  // namespace apfield
