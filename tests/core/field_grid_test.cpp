#include "apfield/core/field_grid.h"

#include "support/lab_fixtures.h"
#include <gtest/gtest.h>

namespace apfield {
namespace {

TEST(SampleField, MatchesTheLabsMeshgrid) {
  const SimulationInput input = testing::lab_integrator_one_point_obstacle();
  const FieldGrid grid = sample_field(input.field, Workspace{}, 0.2);
  EXPECT_EQ(grid.columns, 51);
  EXPECT_EQ(grid.rows, 51);
  EXPECT_NEAR(grid.point(50, 50).x(), 10.0, 1e-12);
  EXPECT_NEAR(grid.point(20, 20).y(), 4.0, 1e-12);
}

TEST(SampleField, LeavesPointsInsideObstaclesEmpty) {
  const SimulationInput input = testing::lab_unicycle_two_disc_obstacles();
  const FieldGrid grid = sample_field(input.field, Workspace{}, 0.1);
  int empty = 0;
  for (int j = 0; j < grid.rows; ++j) {
    for (int i = 0; i < grid.columns; ++i) {
      const bool inside = touches_any(input.field.environment.obstacles, grid.point(i, j));
      EXPECT_EQ(grid.at(i, j).has_value(), !inside);
      empty += inside ? 1 : 0;
    }
  }
  EXPECT_GT(empty, 10);
  EXPECT_EQ(grid.at(10, 30)->gradient, gradient(input.field, grid.point(10, 30)).value());
}

TEST(SampleFieldCells, CoversTheWorkspaceWithSquareCells) {
  const SimulationInput input = testing::lab_integrator_one_point_obstacle();
  const FieldGrid cells =
      sample_field_cells(input.field, {.x_min = 0, .x_max = 10, .y_min = 0, .y_max = 5}, 100);
  EXPECT_EQ(cells.columns, 100);
  EXPECT_EQ(cells.rows, 50);
  EXPECT_NEAR(cells.point(0, 0).x(), 0.05, 1e-12);
  EXPECT_NEAR(cells.point(99, 49).y(), 4.95, 1e-12);
}

}  // namespace
}  // namespace apfield
