#include <cmath>
#include <vector>

#include "support/field_checks.h"
#include <gtest/gtest.h>

#include "apfield/core/obstacle_map.h"
#include "apfield/core/potential.h"

namespace apfield {
namespace {

/// A grid of `width` x `height` free cells of side `resolution` with its corner at `origin`.
OccupancyGrid free_grid(int width, int height, double resolution, const Vec2& origin) {
  return {.width = width,
          .height = height,
          .resolution = resolution,
          .origin = origin,
          .cells = std::vector<Cell>(static_cast<std::size_t>(width * height), Cell::free)};
}

void set_cell(OccupancyGrid& grid, int column, int row, Cell cell) {
  grid.cells[static_cast<std::size_t>(row * grid.width + column)] = cell;
}

/// A 40 x 30 map of 0.1 m cells from (-1, -1): a wall along row 12 from column 5 to 24, a block
/// of 3 x 3 cells at columns 30-32, rows 20-22, and an unknown cell at (8, 25).
OccupancyGrid walls_grid() {
  OccupancyGrid grid = free_grid(40, 30, 0.1, {-1.0, -1.0});
  for (int column = 5; column <= 24; ++column) set_cell(grid, column, 12, Cell::occupied);
  for (int column = 30; column <= 32; ++column) {
    for (int row = 20; row <= 22; ++row) set_cell(grid, column, row, Cell::occupied);
  }
  set_cell(grid, 8, 25, Cell::unknown);
  return grid;
}

std::vector<PotentialTerm> repulsive_terms() {
  return {InverseRepulsion{1.3}, KhatibRepulsion{0.8, 0.7}, GeCuiRepulsion{0.8, 0.7, 2.0},
          VortexTerm{0.6, 0.7}};
}

TEST(MapPotential, AMapOfOneCellSamplesAsTheSquarePolygonOfThatCell) {
  OccupancyGrid grid = free_grid(20, 20, 0.25, {0.0, 0.0});
  set_cell(grid, 7, 11, Cell::occupied);  // the square [1.75, 2] x [2.75, 3]
  const Polygon square{{{1.75, 2.75}, {2.0, 2.75}, {2.0, 3.0}, {1.75, 3.0}}};
  for (const double robot_radius : {0.0, 0.2}) {
    const Environment as_map{.goal = {4, 1},
                             .map = make_obstacle_map(grid, UnknownCells::occupied),
                             .robot_radius = robot_radius};
    const Environment as_polygon{
        .goal = {4, 1}, .polygons = {square}, .robot_radius = robot_radius};
    int compared = 0;
    for (int i = 0; i < 25; ++i) {
      for (int j = 0; j < 25; ++j) {
        const Vec2 p{0.5 + 0.121 * i, 1.5 + 0.117 * j};
        ASSERT_EQ(touches_any(as_map, p), touches_any(as_polygon, p)) << p.transpose();
        if (touches_any(as_map, p)) continue;
        for (const PotentialTerm& term : repulsive_terms()) {
          const FieldSample expected = sample({as_polygon, {term}}, p).value();
          const FieldSample actual = sample({as_map, {term}}, p).value();
          EXPECT_NEAR(actual.value, expected.value, 1e-12 * std::max(1.0, expected.value));
          EXPECT_LE((actual.gradient - expected.gradient).norm(),
                    1e-12 * std::max(1.0, expected.gradient.norm()));
          ++compared;
        }
      }
    }
    EXPECT_GT(compared, 2000);
  }
}

TEST(MapPotential, IsInfiniteInAnObstacleCellAndWithinTheRobotsRadius) {
  const Environment environment{.goal = {2, 2},
                                .map = make_obstacle_map(walls_grid(), UnknownCells::occupied),
                                .robot_radius = 0.15};
  const PotentialField field{environment, {QuadraticAttraction{1.0}, KhatibRepulsion{1.0, 1.0}}};
  // The wall covers y in [0.2, 0.3] for x in [-0.5, 1.5].
  EXPECT_FALSE(sample(field, {0.0, 0.25}));  // in a wall cell
  EXPECT_FALSE(sample(field, {0.0, 0.44}));  // 0.14 above it
  EXPECT_TRUE(sample(field, {0.0, 0.46}));
  EXPECT_NEAR(least_clearance(environment, {0.0, 0.5}), 0.05, 1e-12);
  EXPECT_EQ(least_clearance(environment, {0.0, 0.25}), -0.15);
  // The unknown cell at x in [-0.2, -0.1], y in [1.5, 1.6] is an obstacle unless unknown is free.
  EXPECT_FALSE(sample(field, {-0.15, 1.55}));
  const Environment unknown_free{.goal = {2, 2},
                                 .map = make_obstacle_map(walls_grid(), UnknownCells::free),
                                 .robot_radius = 0.15};
  EXPECT_TRUE(sample({unknown_free, field.terms}, {-0.15, 1.55}));
}

TEST(MapPotential, InverseAddsOneTermForTheNearestOccupiedPoint) {
  const Environment environment{.goal = {2, 2},
                                .map = make_obstacle_map(walls_grid(), UnknownCells::occupied),
                                .robot_radius = 0.1};
  const Vec2 p{0.33, 0.9};  // 0.6 above the wall, farther from the block and the unknown cell
  const NearestOccupied nearest = environment.map->distances.nearest(p).value();
  EXPECT_NEAR(nearest.point.x(), 0.33, 1e-15);
  EXPECT_NEAR(nearest.point.y(), 0.3, 1e-15);
  const FieldSample inverse = sample_term(InverseRepulsion{2.0}, environment, p).value();
  EXPECT_NEAR(inverse.value, 2.0 / 0.5, 1e-12);
  EXPECT_NEAR(inverse.gradient.x(), 0.0, 1e-12);
  EXPECT_NEAR(inverse.gradient.y(), -2.0 / (0.5 * 0.5), 1e-12);
}

TEST(MapPotential, GradientMatchesCentralDifferencesOffTheMedialAxis) {
  const Environment environment{.goal = {1.0, 1.2},
                                .map = make_obstacle_map(walls_grid(), UnknownCells::occupied),
                                .robot_radius = 0.05};
  const DistanceMap& distances = environment.map->distances;
  const double h = 1e-6;
  int compared = 0;
  for (const PotentialTerm& term :
       {PotentialTerm{InverseRepulsion{1.0}}, PotentialTerm{KhatibRepulsion{1.0, 0.8}},
        PotentialTerm{GeCuiRepulsion{1.0, 0.8, 2.0}}}) {
    const PotentialField field{environment, {QuadraticAttraction{0.5}, term}};
    for (int i = 0; i < 40; ++i) {
      for (int j = 0; j < 30; ++j) {
        const Vec2 p{-1.0 + 0.1 * i + 0.0137, -1.0 + 0.1 * j + 0.0071};
        if (least_clearance(environment, p) < 0.03) continue;
        // Off the medial axis: the same occupied square is nearest under the step.
        const std::int32_t cell = distances.nearest(p)->cell;
        bool off_axis = true;
        for (const Vec2& d : {Vec2(4 * h, 0), Vec2(-4 * h, 0), Vec2(0, 4 * h), Vec2(0, -4 * h)}) {
          off_axis = off_axis && distances.nearest(p + d)->cell == cell;
        }
        if (!off_axis) continue;
        testing::expect_gradient_matches_central_differences(field, p, 1e-5);
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 2000);
}

TEST(MapPotential, VortexTurnsRoundTheNearestOccupiedPoint) {
  const Environment environment{.goal = {1.0, 1.2},
                                .polygons = {{{{-0.9, -0.9}, {-0.8, -0.9}, {-0.8, -0.8}}}},
                                .map = make_obstacle_map(walls_grid(), UnknownCells::occupied)};
  const PotentialField field{environment, {VortexTerm{1.0, 0.5}}};
  for (const Vec2& p : {Vec2(0.5, 0.55), Vec2(0.5, -0.1), Vec2(1.7, 0.25)}) {
    const Vec2 q = environment.map->distances.nearest(p)->point;
    const int sense = vortex_sense(q, environment.goal, p);
    const Vec2 away = (p - q).normalized();
    const Vec2 turned = gradient(field, p).value();
    EXPECT_NEAR(turned.dot(away), 0.0, 1e-12);
    EXPECT_GT(-turned.dot(Vec2(away.y(), -away.x())) * sense, 0.0) << p.transpose();
    // The map is obstacle 1, after the polygon.
    EXPECT_EQ(gradient(field, p, {.vortex_senses = {{0, -sense}}}).value(), -turned);
    EXPECT_EQ(gradient(field, p, {.vortex_senses = {{-sense}}}).value(), turned);
  }
}

TEST(RobotRadius, OnADiscIsTheDiscGrownByIt) {
  const Disc disc{{4, 4}, 0.5};
  const double robot_radius = 0.3;
  const Environment robot{.goal = {6, 6}, .obstacles = {disc}, .robot_radius = robot_radius};
  const Environment grown_disc{.goal = {6, 6}, .obstacles = {{{4, 4}, 0.5 + robot_radius}}};
  std::vector<PotentialTerm> terms = repulsive_terms();
  terms.push_back(NavigationFunction{.k = 3.0, .bound = {{5, 5}, 6.0}});
  for (const PotentialTerm& term : terms) {
    for (int k = 0; k < 200; ++k) {
      const Vec2 p{0.05 * k, 4.3 + 0.01 * k};
      const std::optional<FieldSample> expected = sample({grown_disc, {term}}, p);
      const std::optional<FieldSample> actual = sample({robot, {term}}, p);
      ASSERT_EQ(actual.has_value(), expected.has_value()) << k;
      if (!expected) continue;
      EXPECT_EQ(actual->value, expected->value) << k;
      EXPECT_EQ(actual->gradient, expected->gradient) << k;
    }
  }
  EXPECT_EQ(grown_obstacles(robot)[0].radius, 0.5 + robot_radius);
  EXPECT_EQ(least_clearance(robot, {4, 5}), 1.0 - 0.8);
  EXPECT_TRUE(touches_any(robot, {4, 4.8}));
  EXPECT_FALSE(touches_any(robot, {4, 4.81}));
}

}  // namespace
}  // namespace apfield
