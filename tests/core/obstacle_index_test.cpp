#include "apfield/core/obstacle_index.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <span>
#include <variant>

#include <gtest/gtest.h>

#include "apfield/core/simulation.h"

namespace apfield {
namespace {

/// `count` discs scattered over [0, side]^2 with radii up to `largest_radius` (a few of them
/// points), from a fixed seed.
std::vector<Disc> scattered_discs(std::size_t count, double side, double largest_radius,
                                  std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> coordinate(0.0, side);
  std::uniform_real_distribution<double> radius(0.0, largest_radius);
  std::vector<Disc> discs;
  for (std::size_t i = 0; i < count; ++i) {
    discs.push_back({.center = {coordinate(random), coordinate(random)},
                     .radius = i % 7 == 0 ? 0.0 : radius(random)});
  }
  return discs;
}

/// The distance from p to the nearest point of the box, 0 inside it.
double distance_to(const Box& box, const Vec2& p) {
  const double dx = std::max({box.x_min - p.x(), 0.0, p.x() - box.x_max});
  const double dy = std::max({box.y_min - p.y(), 0.0, p.y() - box.y_max});
  return std::hypot(dx, dy);
}

TEST(ObstacleIndex, NeverMissesADiscWithinReachOfABox) {
  const std::vector<Disc> discs = scattered_discs(3000, 100.0, 2.0, 7);
  const ObstacleIndex index(discs);
  ASSERT_EQ(index.size(), discs.size());
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> coordinate(-10.0, 110.0);
  std::uniform_real_distribution<double> extent(0.0, 8.0);
  std::uniform_real_distribution<double> reach(0.0, 3.0);
  std::vector<std::uint32_t> near;
  std::size_t found = 0;
  for (int query = 0; query < 2000; ++query) {
    const double x = coordinate(random);
    const double y = coordinate(random);
    // A quarter of the boxes are points.
    const double width = query % 4 == 0 ? 0.0 : extent(random);
    const double height = query % 4 == 0 ? 0.0 : extent(random);
    const Box box{.x_min = x, .y_min = y, .x_max = x + width, .y_max = y + height};
    const double r = query % 5 == 0 ? 0.0 : reach(random);
    index.near(box, r, near);
    ASSERT_TRUE(std::is_sorted(near.begin(), near.end()));
    ASSERT_EQ(std::adjacent_find(near.begin(), near.end()), near.end()) << "a disc twice";
    for (std::size_t d = 0; d < discs.size(); ++d) {
      const double gap = distance_to(box, discs[d].center) - discs[d].radius;
      const bool listed = std::binary_search(near.begin(), near.end(), d);
      if (gap <= r) {
        EXPECT_TRUE(listed) << "disc " << d << " at " << gap << " of reach " << r;
      }
      if (gap > r + 1e-6) {
        EXPECT_FALSE(listed) << "disc " << d << " at " << gap;
      }
    }
    found += near.size();
  }
  EXPECT_GT(found, 2000u) << "the queries should find discs";
}

// The kernel's lanes ask at a point through the cell lists: the answer must be near()'s to the
// disc, for points in every part of a cell, on cell edges, outside the grid and not finite, and
// for reaches up to the lists' own and beyond it.
TEST(ObstacleIndex, CellListsAnswerAsNearDoes) {
  const std::vector<Disc> discs = scattered_discs(3000, 100.0, 2.0, 17);
  const ObstacleIndex index(discs);
  const ObstacleIndex::CellLists lists = index.cell_lists(1.5);
  ASSERT_EQ(lists.start.size(), index.cells() + 1);
  std::mt19937_64 random(23);
  std::uniform_real_distribution<double> coordinate(-5.0, 105.0);
  std::uniform_real_distribution<double> reach(0.0, 2.0);
  std::vector<Vec2> points;
  for (int i = 0; i < 3000; ++i) points.emplace_back(coordinate(random), coordinate(random));
  // Points on the lines of a grid of about a metre, and points that are not finite.
  for (int i = 0; i <= 100; ++i) points.emplace_back(static_cast<double>(i), 0.5 * i);
  points.emplace_back(std::numeric_limits<double>::quiet_NaN(), 1.0);
  points.emplace_back(1.0, std::numeric_limits<double>::infinity());
  std::vector<std::uint32_t> expected, answered;
  std::size_t found = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double r = i % 9 == 0 ? 0.0 : i % 10 == 0 ? 1.5 : reach(random);
    index.near(points[i], r, expected);
    index.near(lists, points[i], r, answered);
    ASSERT_EQ(answered, expected) << "at (" << points[i].x() << ", " << points[i].y() << "), reach "
                                  << r;
    found += answered.size();
  }
  EXPECT_GT(found, 3000u) << "the points should find discs";
}

TEST(ObstacleIndex, ListsEveryDiscForAnInfiniteReach) {
  const std::vector<Disc> discs = scattered_discs(50, 10.0, 0.5, 3);
  std::vector<std::uint32_t> near;
  ObstacleIndex(discs).near(Vec2{500.0, -500.0}, std::numeric_limits<double>::infinity(), near);
  EXPECT_EQ(near.size(), discs.size());
}

TEST(ObstacleIndex, TouchesWhatTheDiscsTouch) {
  std::vector<Disc> discs = scattered_discs(500, 20.0, 1.0, 5);
  const ObstacleIndex index(discs);
  std::mt19937_64 random(13);
  std::uniform_real_distribution<double> coordinate(-1.0, 21.0);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
  int touching = 0;
  for (int i = 0; i < 5000; ++i) {
    Vec2 p{coordinate(random), coordinate(random)};
    // Every other point on a rim, where the answer is a rounding tie.
    if (i % 2 == 0) {
      const Disc& disc = discs[static_cast<std::size_t>(i) % discs.size()];
      const double a = angle(random);
      p = disc.center + disc.radius * Vec2(std::cos(a), std::sin(a));
    }
    const bool expected = touches_any(discs, p);
    touching += expected ? 1 : 0;
    ASSERT_EQ(touches_any(index, discs, p), expected) << i;
  }
  EXPECT_GT(touching, 100);
  // Discs after the indexed ones (a run's virtual obstacles) are looked at one by one.
  discs.push_back({.center = {50, 50}, .radius = 1.0});
  EXPECT_TRUE(touches_any(index, discs, Vec2{50.5, 50.0}));
}

TEST(ObstacleIndex, HandlesNoDiscsAndOneDisc) {
  std::vector<std::uint32_t> near{4};
  ObstacleIndex().near(Vec2{0, 0}, 10.0, near);
  EXPECT_TRUE(near.empty());
  const std::vector<Disc> one{{.center = {1, 1}, .radius = 0.0}};
  ObstacleIndex(one).near(Vec2{1, 2}, 1.0, near);
  EXPECT_EQ(near, std::vector<std::uint32_t>{0});
  ObstacleIndex(one).near(Vec2{1, 2}, 0.5, near);
  EXPECT_TRUE(near.empty());
}

/// The definition: per disc, the least of dx * dx + dy * dy over every point, from infinity.
std::vector<double> least_squared_by_every_pair(const std::vector<Disc>& discs,
                                                const std::vector<Vec2>& points) {
  std::vector<double> least(discs.size(), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < discs.size(); ++i) {
    for (const Vec2& p : points) {
      const double dx = p.x() - discs[i].center.x();
      const double dy = p.y() - discs[i].center.y();
      const double squared = dx * dx + dy * dy;
      least[i] = squared < least[i] ? squared : least[i];
    }
  }
  return least;
}

/// A random walk of `count` points from `start` with steps up to `step` long.
std::vector<Vec2> random_path(std::size_t count, Vec2 start, double step, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<Vec2> path{start};
  Vec2 heading{1.0, 0.0};
  while (path.size() < count) {
    heading = (heading + 0.3 * Vec2(unit(random), unit(random))).normalized();
    path.push_back(path.back() + step * (0.5 + 0.5 * unit(random)) * heading);
  }
  return path;
}

/// Paths among `discs` that are hard to get right: none, one point, random walks near and far,
/// a stall, ties, overflowing squares and points that are not finite.
std::vector<std::vector<Vec2>> awkward_point_sets(const std::vector<Disc>& discs) {
  std::vector<std::vector<Vec2>> point_sets{
      {},
      {{50.0, 50.0}},
      random_path(300, {20, 30}, 0.02, 1),
      random_path(2000, {50, 50}, 0.5, 2),
      random_path(5000, {-40, 10}, 3.0, 3),
      std::vector<Vec2>(300, Vec2{33.3, 66.6}),    // a stall: the same point again and again
      random_path(300, discs[3].center, 0.02, 6),  // from inside a disc
      // a stall inside a disc, off its centre
      std::vector<Vec2>(300, discs[3].center + Vec2{0.5 * discs[3].radius, 0.0}),
  };
  // A path through a few discs' centres, and pairs of points mirrored about others: the least is
  // zero or a tie between two points.
  std::vector<Vec2> ties = random_path(500, {10, 10}, 0.1, 4);
  for (std::size_t i = 0; i < 40; ++i) {
    const Vec2& centre = discs[i * 50].center;
    const Vec2 offset{0.1 * static_cast<double>(i % 5), 0.3};
    if (i % 4 == 0) ties.push_back(centre);
    ties.push_back(centre + offset);
    ties.push_back(centre - offset);
  }
  point_sets.push_back(ties);
  // Points far off, whose squares overflow, and points that are not finite.
  std::vector<Vec2> extreme = random_path(200, {70, 20}, 0.05, 5);
  const double infinity = std::numeric_limits<double>::infinity();
  extreme.insert(extreme.begin() + 50, {{1e300, 5.0},
                                        {-1e300, -1e300},
                                        {std::nan(""), 5.0},
                                        {infinity, 0.0},
                                        {0.0, -infinity},
                                        {std::nan(""), std::nan("")}});
  point_sets.push_back(extreme);
  point_sets.push_back({{1e300, 1e300}, {std::nan(""), 0.0}});
  return point_sets;
}

TEST(ObstacleIndex, FindsEachDiscsLeastSquaredDistanceToTheBit) {
  const std::vector<Disc> discs = scattered_discs(3000, 100.0, 0.5, 23);
  const std::vector<std::vector<Vec2>> point_sets = awkward_point_sets(discs);
  const ObstacleIndex index(discs);
  for (std::size_t set = 0; set < point_sets.size(); ++set) {
    EXPECT_EQ(index.least_squared_distances(point_sets[set]),
              least_squared_by_every_pair(discs, point_sets[set]))
        << "point set " << set;
  }
  EXPECT_TRUE(ObstacleIndex().least_squared_distances(point_sets[2]).empty());
}

TEST(ObstacleIndex, FindsThePointsLeastClearanceToTheBit) {
  const std::vector<Disc> discs = scattered_discs(3000, 100.0, 0.5, 23);
  const ObstacleIndex index(discs);
  for (const double far : {0.0, 300.0}) {
    std::vector<std::vector<Vec2>> point_sets = awkward_point_sets(discs);
    // The same paths moved away from the discs, where every disc is about as far as the nearest.
    for (std::vector<Vec2>& points : point_sets) {
      for (Vec2& p : points) p += Vec2{far, -far};
    }
    for (std::size_t set = 0; set < point_sets.size(); ++set) {
      const std::vector<double> squared = least_squared_by_every_pair(discs, point_sets[set]);
      double expected = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < discs.size(); ++i) {
        expected = std::min(expected, std::sqrt(squared[i]) - discs[i].radius);
      }
      EXPECT_EQ(index.least_clearance(std::span<const Vec2>(point_sets[set])), expected)
          << "point set " << set << " moved by " << far;
    }
  }
  // Runs that start inside a disc and stop there: a negative least.
  for (std::size_t i = 1; i < 300; i += 7) {
    const Vec2 inside = discs[i].center + Vec2{0.6 * discs[i].radius, -0.5 * discs[i].radius};
    double expected = std::numeric_limits<double>::infinity();
    for (const Disc& disc : discs) expected = std::min(expected, clearance(disc, inside));
    ASSERT_LT(expected, 0.0) << i;
    EXPECT_EQ(index.least_clearance(std::span<const Vec2>(&inside, 1)), expected) << i;
  }
  EXPECT_EQ(ObstacleIndex().least_clearance(std::span<const Vec2>(awkward_point_sets(discs)[2])),
            std::numeric_limits<double>::infinity());
}

TEST(ObstacleIndex, FindsTheLeastClearanceOfAllDiscsToTheBit) {
  const std::vector<Disc> discs = scattered_discs(2000, 100.0, 1.0, 29);
  const ObstacleIndex index(discs);
  std::mt19937_64 random(31);
  std::uniform_real_distribution<double> coordinate(-300.0, 400.0);
  for (int query = 0; query < 3000; ++query) {
    // Most queries among the discs, some far outside them, some on a rim.
    Vec2 p{coordinate(random), coordinate(random)};
    if (query % 3 != 0) p = 0.15 * p + Vec2{40.0, 40.0};
    if (query % 10 == 0) {
      const Disc& disc = discs[static_cast<std::size_t>(query) % discs.size()];
      p = disc.center + Vec2{disc.radius, 0.0};
    }
    double expected = std::numeric_limits<double>::infinity();
    for (const Disc& disc : discs) expected = std::min(expected, clearance(disc, p));
    ASSERT_EQ(index.least_clearance(p), expected) << query;
  }
  EXPECT_EQ(ObstacleIndex().least_clearance(Vec2{1, 2}), std::numeric_limits<double>::infinity());
  EXPECT_EQ(index.least_clearance(Vec2{std::nan(""), 2.0}),
            std::numeric_limits<double>::infinity());
}

/// An independent Euler run that looks at every disc, as simulate() did before the index: the
/// integrator, each vortex's sense chosen on the encounter, stopped at the first step into a disc.
std::vector<Vec2> every_disc_run(const SimulationInput& input) {
  const std::vector<Disc>& discs = input.field.environment.obstacles;
  FieldMemory memory;
  memory.vortex_senses.resize(input.field.terms.size());
  std::vector<Vec2> states{input.start.position};
  for (int k = 0; k < input.settings.steps; ++k) {
    const Vec2 p = states.back();
    for (std::size_t t = 0; t < input.field.terms.size(); ++t) {
      const auto* vortex = std::get_if<VortexTerm>(&input.field.terms[t]);
      if (!vortex) continue;
      std::vector<int>& senses = memory.vortex_senses[t];
      senses.resize(discs.size(), 0);
      for (std::size_t i = 0; i < discs.size(); ++i) {
        if (clearance(discs[i], p) > vortex->influence) {
          senses[i] = 0;
        } else if (senses[i] == 0) {
          senses[i] = vortex_sense(discs[i], input.field.environment.goal, p);
        }
      }
    }
    const std::optional<Vec2> g = gradient(input.field, p, memory);
    if (!g) break;
    const Vec2 next = p + input.settings.dt * -*g;
    if (touches_any(discs, next)) break;
    states.push_back(next);
  }
  return states;
}

TEST(ObstacleIndex, LeavesEverySimulatedBitAsItWasAmongManyDiscs) {
  SimulationInput input;
  input.field.environment.goal = {50, 50};
  input.field.environment.obstacles = scattered_discs(2000, 100.0, 0.4, 17);
  input.field.terms = {QuadraticAttraction{0.05}, KhatibRepulsion{.weight = 1.0, .influence = 0.8},
                       GeCuiRepulsion{.weight = 1e-4, .influence = 0.5, .exponent = 2.0},
                       VortexTerm{.weight = 0.5, .influence = 0.6}};
  input.settings.steps = 400;
  input.settings.dt = 0.05;
  const ObstacleIndex index(input.field.environment.obstacles);
  std::mt19937_64 random(19);
  std::uniform_real_distribution<double> coordinate(20.0, 80.0);
  int collided = 0;
  for (int run = 0; run < 24; ++run) {
    input.start.position = {coordinate(random), coordinate(random)};
    const SimulationResult result = simulate(input, index);
    const std::vector<Vec2> expected = every_disc_run(input);
    ASSERT_EQ(result.trajectory.states.size(), expected.size()) << run;
    for (std::size_t k = 0; k < expected.size(); ++k) {
      ASSERT_EQ(result.trajectory.states[k].position, expected[k]) << run << " step " << k;
    }
    collided += result.outcome == Outcome::collided ? 1 : 0;
    const std::vector<Disc>& discs = input.field.environment.obstacles;
    std::vector<double> least_of_disc(discs.size(), std::numeric_limits<double>::infinity());
    double least = std::numeric_limits<double>::infinity();
    double near_time = 0.0;
    for (std::size_t k = 0; k < expected.size(); ++k) {
      double least_here = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < discs.size(); ++i) {
        const double c = clearance(discs[i], expected[k]);
        least_of_disc[i] = std::min(least_of_disc[i], c);
        least_here = std::min(least_here, c);
      }
      least = std::min(least, least_here);
      if (k + 1 < expected.size() && least_here < input.settings.safety_distance) {
        near_time += input.settings.dt;
      }
    }
    EXPECT_EQ(result.metrics.min_clearance, least_of_disc) << run;
    EXPECT_EQ(result.metrics.least_clearance, least) << run;
    const SimulationResult summary = simulate(input, index, ClearanceDetail::least_only);
    EXPECT_TRUE(summary.metrics.min_clearance.empty()) << run;
    EXPECT_EQ(summary.metrics.least_clearance, least) << run;
    EXPECT_EQ(result.metrics.time_near_obstacles, near_time) << run;
    const std::optional<Vec2> g = gradient(input.field, expected.back());
    EXPECT_EQ(result.metrics.final_gradient_norm,
              g ? g->norm() : std::numeric_limits<double>::infinity());
  }
  EXPECT_GT(collided, 0) << "some runs should meet a disc";
  EXPECT_LT(collided, 24) << "some runs should not";
}

}  // namespace
}  // namespace apfield
