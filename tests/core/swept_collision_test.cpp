#include "apfield/core/swept_collision.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace apfield {
namespace {

TEST(SegmentDistance, IsZeroWhereTheSegmentsCrossAndTheGapElsewhere) {
  EXPECT_EQ(segment_distance({0, 0}, {2, 2}, {0, 2}, {2, 0}), 0.0);
  EXPECT_DOUBLE_EQ(segment_distance({0, 0}, {2, 0}, {0, 1}, {2, 1}), 1.0);    // parallel
  EXPECT_DOUBLE_EQ(segment_distance({0, 0}, {1, 0}, {3, 1}, {3, -1}), 2.0);   // beyond an end
  EXPECT_DOUBLE_EQ(segment_distance({1, 1}, {1, 1}, {0, 0}, {2, 0}), 1.0);    // a point
  EXPECT_DOUBLE_EQ(segment_distance({0, 0}, {2, 0}, {1, 0.5}, {1, 3}), 0.5);  // a T short of
  EXPECT_EQ(segment_distance({0, 0}, {2, 0}, {1, 0}, {1, 3}), 0.0);           // a T touching
}

const Polygon kSquareObstacle{{{0, 0}, {2, 0}, {2, 2}, {0, 2}}};

TEST(PolygonSweep, FindsACrossingWhoseEndsAreBothOutside) {
  EXPECT_TRUE(segment_touches(kSquareObstacle, {-1, 1}, {3, 1.5}, 0.0));
  EXPECT_FALSE(segment_touches(kSquareObstacle, {-1, 2.3}, {3, 2.3}, 0.25));
  EXPECT_TRUE(segment_touches(kSquareObstacle, {-1, 2.3}, {3, 2.3}, 0.35));
  EXPECT_TRUE(segment_touches(kSquareObstacle, {1, 1}, {1.5, 1.5}, 0.0));  // wholly inside
  EXPECT_TRUE(
      segment_touches(kSquareObstacle, {2.2, 3}, {2.2, 2.2}, 0.3));  // the corner within reach
  EXPECT_FALSE(segment_touches(kSquareObstacle, {2.3, 3}, {2.3, 2.3}, 0.3));
}

/// A map of 100 x 60 cells of 0.05 m from the origin with a wall one cell thick along column 50
/// (x in [2.5, 2.55]), open between rows 30 and 31 (y in [1.5, 1.6]).
std::shared_ptr<const ObstacleMap> wall_map() {
  OccupancyGrid grid{
      .width = 100, .height = 60, .resolution = 0.05, .cells = std::vector<Cell>(6000, Cell::free)};
  for (int row = 0; row < 60; ++row) {
    if (row != 30 && row != 31)
      grid.cells[static_cast<std::size_t>(row * 100 + 50)] = Cell::occupied;
  }
  return make_obstacle_map(std::move(grid), UnknownCells::occupied);
}

TEST(MapSweep, DoesNotJumpAOneCellWallWithAHugeStep) {
  const auto map = wall_map();
  EXPECT_TRUE(segment_touches(*map, {0.1, 0.4}, {4.9, 2.9}, 0.0));
  EXPECT_TRUE(segment_touches(*map, {-40.0, 0.5}, {45.0, 0.7}, 0.0));  // from far off the grid
  EXPECT_TRUE(segment_touches(*map, {2.51, 0.5}, {2.51, 0.5}, 0.0));   // a point in the wall
  EXPECT_FALSE(segment_touches(*map, {0.1, 0.4}, {2.3, 2.9}, 0.0));    // stops short
  EXPECT_FALSE(segment_touches(*map, {0.1, 0.4}, {2.3, 2.9}, 0.15));
  EXPECT_TRUE(segment_touches(*map, {0.1, 0.4}, {2.3, 2.9}, 0.21));
  // Through the middle of the gap, 0.1 m wide: a robot of radius 0.04 passes, one of 0.06 not.
  EXPECT_FALSE(segment_touches(*map, {0.2, 1.55}, {4.8, 1.55}, 0.0));
  EXPECT_FALSE(segment_touches(*map, {0.2, 1.55}, {4.8, 1.55}, 0.04));
  EXPECT_TRUE(segment_touches(*map, {0.2, 1.55}, {4.8, 1.55}, 0.06));
  EXPECT_FALSE(segment_touches(*map, {-9.0, -9.0}, {-1.0, 9.0}, 0.5));  // off the grid
}

/// The exact distance from the segment to the square from `low` to `high`: 0 where they meet,
/// else the least of the ends' distances to the square and the corners' to the segment.
double distance_to_square(const Vec2& a, const Vec2& b, const Vec2& low, const Vec2& high) {
  const auto to_square = [&](const Vec2& p) {
    const Vec2 clamped(std::clamp(p.x(), low.x(), high.x()), std::clamp(p.y(), low.y(), high.y()));
    return (p - clamped).norm();
  };
  double least = std::min(to_square(a), to_square(b));
  for (const Vec2& corner : {low, high, Vec2(low.x(), high.y()), Vec2(high.x(), low.y())}) {
    const Vec2 along = b - a;
    const double t = std::clamp((corner - a).dot(along) / along.squaredNorm(), 0.0, 1.0);
    least = std::min(least, (corner - (a + t * along)).norm());
  }
  // A segment through the square passes within half a diagonal of a corner; then some point of
  // it is in the square, which fine samples find.
  if (least > (high - low).norm() / 2) return least;
  for (int k = 0; k <= 4000; ++k) {
    if (to_square(a + (b - a) * (k / 4000.0)) == 0.0) return 0.0;
  }
  return least;
}

TEST(MapSweep, AgreesWithTheExactDistanceToEveryObstacleCell) {
  std::mt19937_64 random(18);
  OccupancyGrid grid{.width = 40,
                     .height = 30,
                     .resolution = 0.1,
                     .origin = {-1.0, 0.5},
                     .cells = std::vector<Cell>(1200, Cell::free)};
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (Cell& cell : grid.cells) {
    const double draw = unit(random);
    cell = draw < 0.015 ? Cell::occupied : (draw < 0.02 ? Cell::unknown : Cell::free);
  }
  const auto map = make_obstacle_map(grid, UnknownCells::occupied);
  std::vector<std::pair<Vec2, Vec2>> squares;
  for (int row = 0; row < grid.height; ++row) {
    for (int column = 0; column < grid.width; ++column) {
      if (grid.cells[static_cast<std::size_t>(row * grid.width + column)] == Cell::free) continue;
      const Vec2 low = grid.origin + Vec2(column * 0.1, row * 0.1);
      squares.emplace_back(low, low + Vec2(0.1, 0.1));
    }
  }
  ASSERT_GT(squares.size(), 10u);
  int hits = 0, misses = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Vec2 a{-1.5 + 5.0 * unit(random), 0.0 + 4.0 * unit(random)};
    // Long steps make the march skip far; short ones test the pieces near the cells.
    const double length = trial % 2 == 0 ? 3.0 * unit(random) : 0.3 * unit(random);
    const double angle = 6.283 * unit(random);
    const Vec2 b = a + length * Vec2(std::cos(angle), std::sin(angle));
    const double robot_radius = 0.3 * unit(random);
    double least = std::numeric_limits<double>::infinity();
    for (const auto& [low, high] : squares)
      least = std::min(least, distance_to_square(a, b, low, high));
    if (std::abs(least - robot_radius) < 1e-6) continue;
    const bool expected = least < robot_radius;
    ASSERT_EQ(segment_touches(*map, a, b, robot_radius), expected)
        << trial << ": " << a.transpose() << " to " << b.transpose() << ", r " << robot_radius;
    (expected ? hits : misses) += 1;
  }
  EXPECT_GT(hits, 500);
  EXPECT_GT(misses, 500);
}

}  // namespace
}  // namespace apfield
