#include "apfield/core/occupancy_grid.h"

#include <gtest/gtest.h>

namespace apfield {
namespace {

/// 3 columns, 2 rows at 0.5 m from (1, 2): the bottom row free, free, occupied; the top row
/// unknown, occupied, free.
OccupancyGrid small_grid() {
  return {
      .width = 3,
      .height = 2,
      .resolution = 0.5,
      .origin = Vec2(1.0, 2.0),
      .cells = {Cell::free, Cell::free, Cell::occupied, Cell::unknown, Cell::occupied, Cell::free}};
}

TEST(OccupancyGrid, RowZeroIsTheBottomRow) {
  const OccupancyGrid grid = small_grid();
  EXPECT_EQ(cell_at(grid, {.column = 2, .row = 0}), Cell::occupied);
  EXPECT_EQ(cell_at(grid, {.column = 0, .row = 1}), Cell::unknown);
}

TEST(OccupancyGrid, CellCentresGrowWithColumnAndRow) {
  const OccupancyGrid grid = small_grid();
  EXPECT_EQ(cell_centre(grid, {.column = 0, .row = 0}), Vec2(1.25, 2.25));
  EXPECT_EQ(cell_centre(grid, {.column = 2, .row = 1}), Vec2(2.25, 2.75));
}

TEST(OccupancyGrid, CellOfAPointInvertsCellCentre) {
  const OccupancyGrid grid = small_grid();
  for (int row = 0; row < grid.height; ++row) {
    for (int column = 0; column < grid.width; ++column) {
      const auto index = cell_of(grid, cell_centre(grid, {column, row}));
      ASSERT_TRUE(index.has_value());
      EXPECT_EQ(index->column, column);
      EXPECT_EQ(index->row, row);
    }
  }
}

TEST(OccupancyGrid, EdgesBelongToTheCellAboveAndRightAndTheFarEdgesToNone) {
  const OccupancyGrid grid = small_grid();
  const auto inner_edge = cell_of(grid, Vec2(1.5, 2.5));
  ASSERT_TRUE(inner_edge.has_value());
  EXPECT_EQ(inner_edge->column, 1);
  EXPECT_EQ(inner_edge->row, 1);
  EXPECT_FALSE(cell_of(grid, Vec2(2.5, 2.25)).has_value());
  EXPECT_FALSE(cell_of(grid, Vec2(1.25, 3.0)).has_value());
  EXPECT_FALSE(cell_of(grid, Vec2(0.99, 2.25)).has_value());
  EXPECT_FALSE(cell_of(grid, Vec2(1.25, 1.99)).has_value());
}

TEST(OccupancyGrid, ExtentSpansEveryCell) {
  const Workspace extent = grid_extent(small_grid());
  EXPECT_EQ(extent.x_min, 1.0);
  EXPECT_EQ(extent.x_max, 2.5);
  EXPECT_EQ(extent.y_min, 2.0);
  EXPECT_EQ(extent.y_max, 3.0);
}

TEST(OccupancyGrid, MaskMarksUnknownCellsAsAsked) {
  const OccupancyGrid grid = small_grid();
  EXPECT_EQ(occupied_mask(grid, UnknownCells::occupied),
            (std::vector<std::uint8_t>{0, 0, 1, 1, 1, 0}));
  EXPECT_EQ(occupied_mask(grid, UnknownCells::free), (std::vector<std::uint8_t>{0, 0, 1, 0, 1, 0}));
}

}  // namespace
}  // namespace apfield
