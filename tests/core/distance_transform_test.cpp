#include "apfield/core/distance_transform.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace apfield {
namespace {

/// A width × height mask with each cell occupied with probability `density`, from a fixed seed.
std::vector<std::uint8_t> random_mask(int width, int height, double density, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::bernoulli_distribution occupied(density);
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(width * height));
  for (std::uint8_t& cell : mask) cell = occupied(random) ? 1 : 0;
  return mask;
}

/// The transform by looking at every occupied cell from every cell, ties to the least column and
/// then the least row, as distance_transform() promises.
CellDistances brute_force(int width, int height, const std::vector<std::uint8_t>& mask) {
  CellDistances out{.width = width, .height = height};
  for (int row = 0; row < height; ++row) {
    for (int column = 0; column < width; ++column) {
      std::int32_t best = kNoSquaredDistance;
      std::int32_t best_cell = kNoOccupiedCell;
      for (int c = 0; c < width; ++c) {
        for (int r = 0; r < height; ++r) {
          if (mask[static_cast<std::size_t>(r * width + c)] == 0) continue;
          const std::int32_t squared = (c - column) * (c - column) + (r - row) * (r - row);
          if (squared < best) {
            best = squared;
            best_cell = r * width + c;
          }
        }
      }
      out.squared_distance.push_back(best);
      out.nearest.push_back(best_cell);
    }
  }
  return out;
}

void expect_as_brute_force(int width, int height, const std::vector<std::uint8_t>& mask) {
  const CellDistances fast = distance_transform(width, height, mask);
  const CellDistances slow = brute_force(width, height, mask);
  EXPECT_EQ(fast.width, width);
  EXPECT_EQ(fast.height, height);
  ASSERT_EQ(fast.squared_distance, slow.squared_distance) << width << " x " << height;
  ASSERT_EQ(fast.nearest, slow.nearest) << width << " x " << height;
}

TEST(DistanceTransform, EqualsBruteForceOnRandomGrids) {
  const double densities[] = {0.01, 0.05, 0.1, 0.3, 0.7, 1.0};
  std::uint64_t seed = 1;
  for (int width = 1; width <= 13; width += 3) {
    for (int height = 1; height <= 13; height += 2) {
      for (const double density : densities) {
        for (int repeat = 0; repeat < 6; ++repeat) {
          expect_as_brute_force(width, height, random_mask(width, height, density, seed++));
        }
      }
    }
  }
}

TEST(DistanceTransform, EqualsBruteForceWhereTiesAbound) {
  // A lattice of occupied cells every 4 cells makes many cells equidistant from 2 or 4 of them.
  const int width = 17, height = 13;
  std::vector<std::uint8_t> lattice(static_cast<std::size_t>(width * height), 0);
  for (int row = 1; row < height; row += 4) {
    for (int column = 2; column < width; column += 4) {
      lattice[static_cast<std::size_t>(row * width + column)] = 1;
    }
  }
  expect_as_brute_force(width, height, lattice);
  // Two cells only, whose distances cross in the middle of the grid.
  std::vector<std::uint8_t> pair(static_cast<std::size_t>(width * height), 0);
  pair[static_cast<std::size_t>(0 * width + 3)] = 1;
  pair[static_cast<std::size_t>(12 * width + 14)] = 1;
  expect_as_brute_force(width, height, pair);
}

TEST(DistanceTransform, BreaksATieByTheLeastColumnThenTheLeastRow) {
  // From the centre (1, 1) of a 3 × 3 grid: cell (column 1, row 0) and cell (column 0, row 1)
  // are both 1 away; the least column wins although the other has the lesser index.
  std::vector<std::uint8_t> mask(9, 0);
  mask[0 * 3 + 1] = 1;
  mask[1 * 3 + 0] = 1;
  EXPECT_EQ(distance_transform(3, 3, mask).nearest[1 * 3 + 1], 1 * 3 + 0);
  // Cells (1, 0) and (1, 2), one column: the least row.
  std::vector<std::uint8_t> column(9, 0);
  column[0 * 3 + 1] = 1;
  column[2 * 3 + 1] = 1;
  EXPECT_EQ(distance_transform(3, 3, column).nearest[1 * 3 + 1], 0 * 3 + 1);
}

TEST(DistanceTransform, OccupiedCellsAreTheirOwnNearestAtDistanceZero) {
  const int width = 30, height = 20;
  const std::vector<std::uint8_t> mask = random_mask(width, height, 0.2, 99);
  const CellDistances cells = distance_transform(width, height, mask);
  for (std::size_t i = 0; i < mask.size(); ++i) {
    if (mask[i] == 0) continue;
    EXPECT_EQ(cells.squared_distance[i], 0);
    EXPECT_EQ(cells.nearest[i], static_cast<std::int32_t>(i));
  }
}

TEST(DistanceTransform, AGridWithoutOccupiedCellsHasNoDistances) {
  const CellDistances cells = distance_transform(4, 3, std::vector<std::uint8_t>(12, 0));
  EXPECT_EQ(cells.squared_distance, std::vector<std::int32_t>(12, kNoSquaredDistance));
  EXPECT_EQ(cells.nearest, std::vector<std::int32_t>(12, kNoOccupiedCell));
  EXPECT_TRUE(distance_transform(0, 5, {}).nearest.empty());
  EXPECT_TRUE(distance_transform(5, 0, {}).nearest.empty());
}

TEST(DistanceTransform, CountsAnyNonZeroValueAsOccupied) {
  const std::vector<std::uint8_t> mask = {0, 255, 0, 7};
  const CellDistances cells = distance_transform(2, 2, mask);
  EXPECT_EQ(cells.nearest, (std::vector<std::int32_t>{1, 1, 3, 3}));
}

TEST(DistanceTransform, ReachesAcrossALongGrid) {
  // One occupied cell in the corner of a 1 × 3000 and a 3000 × 1 grid.
  std::vector<std::uint8_t> mask(3000, 0);
  mask.back() = 1;
  for (const bool tall : {false, true}) {
    const CellDistances cells = distance_transform(tall ? 1 : 3000, tall ? 3000 : 1, mask);
    EXPECT_EQ(cells.squared_distance.front(), 2999 * 2999);
    EXPECT_EQ(cells.nearest.front(), 2999);
  }
}

/// A map for the world-space tests: cells of 0.05 m, off the origin.
const CellFrame kFrame{.origin = Vec2(-1.3, 2.7), .resolution = 0.05};

/// The distance from p to the square of cell (column, row) under kFrame, computed as a clamp of p
/// into the square.
double distance_to_square(const Vec2& p, int column, int row) {
  const double r = kFrame.resolution;
  const Vec2 low = kFrame.origin + Vec2(column * r, row * r);
  const Vec2 high = kFrame.origin + Vec2((column + 1) * r, (row + 1) * r);
  const Vec2 q(std::clamp(p.x(), low.x(), high.x()), std::clamp(p.y(), low.y(), high.y()));
  return (p - q).norm();
}

/// The true distance from p to the union of the occupied squares.
double distance_to_occupied(const Vec2& p, int width, int height,
                            const std::vector<std::uint8_t>& mask) {
  double least = std::numeric_limits<double>::infinity();
  for (int row = 0; row < height; ++row) {
    for (int column = 0; column < width; ++column) {
      if (mask[static_cast<std::size_t>(row * width + column)] == 0) continue;
      least = std::min(least, distance_to_square(p, column, row));
    }
  }
  return least;
}

/// Of the occupied cells the transform gives for the cell p lies in (clamped to the grid) and its
/// neighbours, the one whose square is nearest p (the least index on a tie) and that distance.
std::pair<std::int32_t, double> nearest_of_neighbourhood(const Vec2& p,
                                                         const CellDistances& cells) {
  const double r = kFrame.resolution;
  const int column =
      std::clamp(static_cast<int>(std::floor((p.x() - kFrame.origin.x()) / r)), 0, cells.width - 1);
  const int row = std::clamp(static_cast<int>(std::floor((p.y() - kFrame.origin.y()) / r)), 0,
                             cells.height - 1);
  double least = std::numeric_limits<double>::infinity();
  std::int32_t chosen = kNoOccupiedCell;
  for (int c = std::max(column - 1, 0); c <= std::min(column + 1, cells.width - 1); ++c) {
    for (int w = std::max(row - 1, 0); w <= std::min(row + 1, cells.height - 1); ++w) {
      const std::int32_t candidate = cells.nearest[static_cast<std::size_t>(w * cells.width + c)];
      const double distance =
          distance_to_square(p, candidate % cells.width, candidate / cells.width);
      const bool tied_lower = distance == least && candidate < chosen;
      if (distance < least || tied_lower) {
        least = distance;
        chosen = candidate;
      }
    }
  }
  return {chosen, least};
}

TEST(DistanceMap, MeasuresFromTheNearestPointOfTheOccupiedSquare) {
  // One occupied cell, column 2 and row 1 of a 4 × 3 grid: the square [1, 1.5] × [0.5, 1].
  std::vector<std::uint8_t> mask(12, 0);
  mask[1 * 4 + 2] = 1;
  const DistanceMap map(4, 3, mask, {.origin = Vec2::Zero(), .resolution = 0.5});
  const std::optional<NearestOccupied> found = map.nearest({0.25, 0.25});
  ASSERT_TRUE(found);
  EXPECT_EQ(found->cell, 1 * 4 + 2);
  EXPECT_EQ(found->point, Vec2(1.0, 0.5));
  EXPECT_EQ(found->offset, Vec2(-0.75, -0.25));
  EXPECT_EQ(found->clearance, std::hypot(0.75, 0.25));
  EXPECT_EQ(map.clearance({1.25, 1.75}), 0.75);
  EXPECT_EQ(map.away({1.25, 1.75}), Vec2(0, 1));
  // Inside the occupied square, and on its edge: no clearance and no direction.
  EXPECT_EQ(map.clearance({1.2, 0.7}), 0.0);
  EXPECT_FALSE(map.away({1.2, 0.7}));
  EXPECT_EQ(map.clearance({1.5, 0.7}), 0.0);
  // Outside the grid the nearest cell of the grid stands in for p's.
  EXPECT_EQ(map.clearance({-10.0, 0.75}), 11.0);
}

TEST(DistanceMap, WithoutOccupiedCellsHasNoNearestPoint) {
  const DistanceMap map(4, 3, std::vector<std::uint8_t>(12, 0), {});
  EXPECT_FALSE(map.nearest({1, 1}));
  EXPECT_EQ(map.clearance({1, 1}), std::numeric_limits<double>::infinity());
  EXPECT_FALSE(map.away({1, 1}));
  EXPECT_FALSE(DistanceMap().nearest({0, 0}));
}

TEST(DistanceMap, IsBoundedByTheTrueDistanceToTheOccupiedSquares) {
  const int width = 23, height = 17;
  const double r = kFrame.resolution;
  const double bound = (3 * std::sqrt(2.0) - 1) / 2 * r;
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> x(kFrame.origin.x() - 2 * r,
                                           kFrame.origin.x() + (width + 2) * r);
  std::uniform_real_distribution<double> y(kFrame.origin.y() - 2 * r,
                                           kFrame.origin.y() + (height + 2) * r);
  int exact = 0, inside_points = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const std::vector<std::uint8_t> mask =
        random_mask(width, height, 0.04 * static_cast<double>(seed % 5 + 1), seed);
    const DistanceMap map(width, height, mask, kFrame);
    const CellDistances cells = distance_transform(width, height, mask);
    for (int i = 0; i < 200; ++i) {
      const Vec2 p(x(random), y(random));
      const std::optional<NearestOccupied> found = map.nearest(p);
      if (!found) {
        ASSERT_EQ(std::count(mask.begin(), mask.end(), 1), 0);
        continue;
      }
      const auto [chosen, least] = nearest_of_neighbourhood(p, cells);
      ASSERT_EQ(found->cell, chosen);
      ASSERT_EQ(found->clearance, least);
      ASSERT_EQ(found->offset, p - found->point);
      const double truth = distance_to_occupied(p, width, height, mask);
      ASSERT_GE(found->clearance, truth);
      ASSERT_EQ(found->clearance == 0.0, truth == 0.0) << p.transpose();
      // Outside the grid the cell standing in for p's may be far from p: no bound there.
      const bool inside = p.x() >= kFrame.origin.x() && p.x() < kFrame.origin.x() + width * r &&
                          p.y() >= kFrame.origin.y() && p.y() < kFrame.origin.y() + height * r;
      if (!inside) continue;
      ++inside_points;
      ASSERT_LT(found->clearance, truth + bound) << p.transpose();
      exact += found->clearance == truth ? 1 : 0;
    }
  }
  // The lookup through p's cell and its neighbours finds a truly nearest square for all but about
  // 4 points in 100,000 (37 of 865,200 on 3,000 random maps, at most 0.18 cells farther); through
  // p's cell alone it missed 13 in 100.
  EXPECT_GE(exact, inside_points - inside_points / 1000);
}

TEST(DistanceMap, AwayIsTheGradientOfTheClearanceOffTheMedialAxis) {
  const int width = 40, height = 30;
  const double r = kFrame.resolution;
  const double h = 1e-4 * r;
  std::mt19937_64 random(17);
  std::uniform_real_distribution<double> x(kFrame.origin.x(), kFrame.origin.x() + width * r);
  std::uniform_real_distribution<double> y(kFrame.origin.y(), kFrame.origin.y() + height * r);
  int checked = 0, tried = 0;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const DistanceMap map(width, height, random_mask(width, height, 0.03, 100 + seed), kFrame);
    for (int i = 0; i < 300; ++i, ++tried) {
      const Vec2 p(x(random), y(random));
      const std::optional<NearestOccupied> found = map.nearest(p);
      ASSERT_TRUE(found);
      if (found->clearance < 2 * h) continue;
      // Off the medial axis: the same occupied cell all round p at the step.
      const Vec2 steps[] = {{h, 0}, {-h, 0}, {0, h}, {0, -h}};
      const bool stable = std::all_of(std::begin(steps), std::end(steps), [&](const Vec2& step) {
        return map.nearest(p + step)->cell == found->cell;
      });
      if (!stable) continue;
      ++checked;
      const Vec2 central((map.clearance(p + steps[0]) - map.clearance(p + steps[1])) / (2 * h),
                         (map.clearance(p + steps[2]) - map.clearance(p + steps[3])) / (2 * h));
      const std::optional<Vec2> away = map.away(p);
      ASSERT_TRUE(away);
      EXPECT_NEAR(away->norm(), 1.0, 1e-12);
      EXPECT_NEAR((*away - central).norm(), 0.0, 1e-6) << p.transpose();
    }
  }
  EXPECT_GT(checked, tried * 3 / 4);
}

}  // namespace
}  // namespace apfield
