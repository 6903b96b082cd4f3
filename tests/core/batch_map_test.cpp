// The batch kernel among polygons and on an occupancy map, with a robot of some size: every
// repulsive shape, both robots, both integrators and both collision checks, checked start by start
// against simulate() in every instruction-set build.
#include <atomic>
#include <memory>
#include <utility>
#include <variant>
#include <vector>

#include "support/batch_expectations.h"
#include "support/lab_fixtures.h"
#include <gtest/gtest.h>

#include "apfield/core/batch_simulation.h"
#include "apfield/core/obstacle_map.h"

namespace apfield {
namespace {

using testing::expect_every_build_matches_exact;
using testing::grid_starts;
using testing::lab_integrator_one_point_obstacle;
using testing::lab_unicycle_two_disc_obstacles;
using testing::many_discs;

/// A 40 x 40 map of 0.25 m cells over [0, 10]^2: a wall along the bottom, a block of 4 x 4 cells
/// round (8, 7), a single cell at (2, 8) and an unknown cell beside it, which counts as occupied.
std::shared_ptr<const ObstacleMap> hand_made_map() {
  OccupancyGrid grid{.width = 40,
                     .height = 40,
                     .resolution = 0.25,
                     .origin = {0.0, 0.0},
                     .cells = std::vector<Cell>(40 * 40, Cell::free)};
  const auto set = [&](int column, int row, Cell cell) {
    grid.cells[static_cast<std::size_t>(row * grid.width + column)] = cell;
  };
  for (int column = 0; column < grid.width; ++column) set(column, 0, Cell::occupied);
  for (int row = 26; row < 30; ++row) {
    for (int column = 30; column < 34; ++column) set(column, row, Cell::occupied);
  }
  set(8, 32, Cell::occupied);
  set(9, 32, Cell::unknown);
  return make_obstacle_map(std::move(grid), UnknownCells::occupied);
}

/// A triangle counterclockwise and a square clockwise.
std::vector<Polygon> two_polygons() {
  return {Polygon{{{6.5, 2.5}, {8.0, 2.5}, {7.2, 3.8}}},
          Polygon{{{1.5, 4.5}, {1.5, 5.5}, {2.5, 5.5}, {2.5, 4.5}}}};
}

/// Two discs, two polygons and the hand-made map round a goal off the grid's diagonal, for a
/// robot of radius 0.15 m (the integrator or the lab's unicycle) following `terms`. A conic pull
/// keeps its strength at the goal, where the robot steps to and fro: such runs stop there.
SimulationInput among_outlines(std::vector<PotentialTerm> terms, bool unicycle) {
  SimulationInput prototype =
      unicycle ? lab_unicycle_two_disc_obstacles() : lab_integrator_one_point_obstacle();
  Environment& environment = prototype.field.environment;
  environment.goal = {6.1, 5.9};
  environment.obstacles = {{.center = {4, 4}, .radius = 0.2}, {.center = {3, 7}, .radius = 0.5}};
  environment.polygons = two_polygons();
  environment.map = hand_made_map();
  environment.robot_radius = 0.15;
  prototype.settings.stop_at_goal = std::holds_alternative<ConicAttraction>(terms.front());
  prototype.field.terms = std::move(terms);
  return prototype;
}

/// Both robots with `terms` among the outlines, in every build of the kernel.
void expect_every_build_matches_among_outlines(const std::vector<PotentialTerm>& terms) {
  for (const bool unicycle : {false, true}) {
    SCOPED_TRACE(unicycle ? "unicycle" : "integrator");
    expect_every_build_matches_exact(among_outlines(terms, unicycle), 14, 2);
  }
}

TEST(SimulateBatchOnMaps, MatchesInverseRepulsion) {
  expect_every_build_matches_among_outlines(
      {HybridAttraction{.weight = 2.0, .threshold = 2.0}, InverseRepulsion{0.05}});
}

TEST(SimulateBatchOnMaps, MatchesKhatibRepulsion) {
  expect_every_build_matches_among_outlines(
      {ConicAttraction{1.0}, KhatibRepulsion{.weight = 0.2, .influence = 0.6}});
}

TEST(SimulateBatchOnMaps, MatchesGeCuiRepulsion) {
  expect_every_build_matches_among_outlines(
      {QuadraticAttraction{1.0}, GeCuiRepulsion{.weight = 0.1, .influence = 0.6, .exponent = 2.0}});
}

TEST(SimulateBatchOnMaps, MatchesAVortexWithItsSensePerEncounter) {
  expect_every_build_matches_among_outlines({QuadraticAttraction{1.0}, InverseRepulsion{0.02},
                                             VortexTerm{.weight = 0.2, .influence = 0.6}});
}

/// Among 100 discs, which the kernel looks up in its index, beside the polygons and the map; a
/// gentle pull, as among many discs in batch_simulation_test.cpp, and the step cap, which needs
/// each lane's nearest obstacle wherever it is. The starts are those more than 0.3 m from every
/// obstacle's rim: one by the wall would be flung into a pocket, rattle there, and its run turn
/// on rounding.
TEST(SimulateBatchOnMaps, MatchesKhatibRepulsionAmongManyDiscsPolygonsAndAMap) {
  for (const bool capped : {false, true}) {
    SCOPED_TRACE(capped ? "capped" : "uncapped");
    SimulationInput prototype = among_outlines(
        {QuadraticAttraction{0.1}, KhatibRepulsion{.weight = 0.1, .influence = 0.3}}, false);
    std::vector<RobotState> starts = grid_starts(prototype, 12);
    prototype.field.environment.obstacles = many_discs(starts);
    std::erase_if(starts, [&](const RobotState& start) {
      return least_clearance(prototype.field.environment, start.position) <= 0.3;
    });
    if (capped) prototype.settings.max_step_fraction = 0.5;
    expect_every_build_matches_exact(prototype, starts, 2);
  }
}

/// A point robot on the map alone: the distance is the map's own, not less a radius.
TEST(SimulateBatchOnMaps, MatchesAPointRobotOnTheMapAlone) {
  SimulationInput prototype = among_outlines(
      {QuadraticAttraction{1.0}, KhatibRepulsion{.weight = 0.2, .influence = 0.6}}, false);
  prototype.field.environment.obstacles.clear();
  prototype.field.environment.polygons.clear();
  prototype.field.environment.robot_radius = 0.0;
  expect_every_build_matches_exact(prototype, 14, 2);
}

/// The navigation function, defined among discs only, over the discs grown by the robot's radius.
TEST(SimulateBatchOnMaps, MatchesANavigationFunctionAmongGrownDiscs) {
  for (const bool unicycle : {false, true}) {
    SCOPED_TRACE(unicycle ? "unicycle" : "integrator");
    SimulationInput prototype = among_outlines(
        {NavigationFunction{.k = 4.0, .bound = {.center = {5, 5}, .radius = 6.0}}}, unicycle);
    prototype.field.environment.polygons.clear();
    prototype.field.environment.map = nullptr;
    expect_every_build_matches_exact(prototype, 14, 2);
  }
}

/// The unicycle's other controllers with limits, the Runge-Kutta integrator, the swept check and
/// the step cap, in steps long enough for the swept check to matter.
TEST(SimulateBatchOnMaps, MatchesEveryDynamicsAmongOutlines) {
  for (const CollisionCheck collision : {CollisionCheck::endpoint, CollisionCheck::swept}) {
    for (const UnicycleController controller :
         {UnicycleController::saturated, UnicycleController::offset_point}) {
      SCOPED_TRACE(::testing::Message() << "collision " << static_cast<int>(collision)
                                        << " controller " << static_cast<int>(controller));
      SimulationInput prototype = among_outlines(
          {QuadraticAttraction{1.0}, KhatibRepulsion{.weight = 0.2, .influence = 0.6}}, true);
      prototype.robot = UnicycleRobot{
          .controller = controller,
          .limits = {.speed = 1.0, .turn_rate = 6.0, .acceleration = 1.5},
          .dead_band = 0.3,
          .offset = 0.5,
      };
      prototype.settings.dt = 0.05;
      prototype.settings.steps = 60;
      prototype.settings.integrator = Integrator::rk4;
      prototype.settings.collision = collision;
      prototype.settings.max_step_fraction = 0.5;
      expect_every_build_matches_exact(prototype, 12, 2);
    }
  }
}

/// A robot of radius 0.2 m drawn through a door 0.6 m wide in a wall one cell (0.1 m) thick, in
/// steps of up to a tenth of the wall: every start runs through the kernel, none through
/// simulate(), with the swept check and without.
TEST(SimulateBatchOnMaps, RunsEveryStartThroughTheKernel) {
  OccupancyGrid grid{
      .width = 60, .height = 40, .resolution = 0.1, .cells = std::vector<Cell>(2400, Cell::free)};
  for (int row = 0; row < 40; ++row) {
    if (row < 17 || row > 22) grid.cells[static_cast<std::size_t>(row * 60 + 30)] = Cell::occupied;
  }
  SimulationInput prototype;
  prototype.field = {
      .environment = {.goal = {5, 2},
                      .map = make_obstacle_map(std::move(grid), UnknownCells::occupied),
                      .robot_radius = 0.2},
      .terms = {QuadraticAttraction{1.0}, KhatibRepulsion{.weight = 0.5, .influence = 0.6}}};
  prototype.settings.steps = 200;
  std::vector<RobotState> starts;
  for (int k = 0; k < 70; ++k) starts.push_back({.position = {0.5 + 0.03 * k, 0.4 + 0.045 * k}});
  for (const CollisionCheck collision : {CollisionCheck::endpoint, CollisionCheck::swept}) {
    prototype.settings.collision = collision;
    std::atomic<std::size_t> exact{0};
    ASSERT_TRUE(simulate_batch(prototype, starts, {.exact_runs = &exact}));
    EXPECT_EQ(exact.load(), 0u);
    expect_every_build_matches_exact(prototype, starts, 2);
  }
}

/// A map whose cells are all free is no obstacle, as simulate() has it.
TEST(SimulateBatchOnMaps, MatchesAMapWithoutObstacleCells) {
  SimulationInput prototype =
      among_outlines({QuadraticAttraction{1.0}, InverseRepulsion{0.05}}, false);
  prototype.field.environment.map = make_obstacle_map(
      OccupancyGrid{.width = 4, .height = 4, .cells = std::vector<Cell>(16, Cell::free)},
      UnknownCells::occupied);
  expect_every_build_matches_exact(prototype, 10, 2);
}

}  // namespace
}  // namespace apfield
