#include "apfield/figure/contours.h"

#include <cmath>

#include <gtest/gtest.h>

namespace apfield {
namespace {

ScalarGrid radial_grid() {
  ScalarGrid grid{.origin = {-2, -2}, .spacing = 0.05, .columns = 81, .rows = 81, .values = {}};
  for (int j = 0; j < grid.rows; ++j) {
    for (int i = 0; i < grid.columns; ++i) {
      const Vec2 p = grid.origin + grid.spacing * Vec2(i, j);
      grid.values.push_back(p.squaredNorm());
    }
  }
  return grid;
}

TEST(ContourSegments, TraceACircleForARadialField) {
  const auto segments = contour_segments(radial_grid(), 1.0);
  ASSERT_GT(segments.size(), 100u);
  double length = 0.0;
  for (const auto& segment : segments) {
    ASSERT_EQ(segment.size(), 2u);
    for (const Vec2& p : segment) EXPECT_NEAR(p.norm(), 1.0, 2e-3);
    length += (segment[1] - segment[0]).norm();
  }
  EXPECT_NEAR(length, 2 * M_PI, 0.01);
}

TEST(ContourSegments, SkipCellsWithoutValues) {
  ScalarGrid grid = radial_grid();
  for (double& v : grid.values) {
    if (v < 0.25) v = std::nan("");
  }
  EXPECT_TRUE(contour_segments(grid, 0.1).empty());
  EXPECT_FALSE(contour_segments(grid, 1.0).empty());
}

TEST(ContourSegments, SplitASaddleCellIntoTwoSegments) {
  // Corners (counter-clockwise from bottom left): high, low, high, low.
  const ScalarGrid saddle{
      .origin = {0, 0}, .spacing = 1, .columns = 2, .rows = 2, .values = {1.0, 0.0, 0.0, 1.0}};
  // values are row-major from the bottom: (0,0)=1, (1,0)=0, (0,1)=0, (1,1)=1
  const auto segments = contour_segments(saddle, 0.5);
  ASSERT_EQ(segments.size(), 2u);
  for (const auto& segment : segments) {
    // Each segment cuts off one corner, so it never spans the cell's diagonal.
    EXPECT_LT((segment[1] - segment[0]).norm(), 1.0);
  }
}

}  // namespace
}  // namespace apfield
