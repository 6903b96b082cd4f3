#pragma once

#include <utility>

#include "apfield/core/obstacle_map.h"
#include "apfield/core/potential.h"
#include "apfield/core/robot.h"
#include "apfield/core/scenario.h"

namespace apfield::testing {

/// A hand-made map over the default workspace [0, 10] x [0, 10], one 1 m cell per metre: an
/// occupied block of cells (4, 4) to (5, 5), the square [4, 6] x [4, 6], and column 9, the
/// strip x in [9, 10], unknown; every other cell free.
inline OccupancyGrid hand_made_grid() {
  OccupancyGrid grid{.width = 10, .height = 10, .resolution = 1.0, .origin = {0, 0}};
  grid.cells.assign(100, Cell::free);
  for (int row = 0; row < 10; ++row) {
    for (int column = 0; column < 10; ++column) {
      const bool block = column >= 4 && column <= 5 && row >= 4 && row <= 5;
      Cell& cell = grid.cells[static_cast<std::size_t>(row * 10 + column)];
      if (block) cell = Cell::occupied;
      if (column == 9) cell = Cell::unknown;
    }
  }
  return grid;
}

/// A point robot from (2, 1) to the goal (7, 8) over hand_made_grid(), a robot of `radius` m.
inline Scenario hand_made_map_scenario(double radius = 0.0) {
  Scenario scenario{.title = "Hand-made map"};
  SimulationInput& input = scenario.simulation;
  input.field.environment = {.goal = {7, 8},
                             .map = make_obstacle_map(hand_made_grid(), UnknownCells::occupied),
                             .robot_radius = radius};
  input.field.terms = {QuadraticAttraction{1.0}};
  input.robot = IntegratorRobot{};
  input.start.position = {2, 1};
  input.settings = {.dt = 0.01, .steps = 200};
  return scenario;
}

}  // namespace apfield::testing
