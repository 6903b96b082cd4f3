#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "support/field_checks.h"
#include <gtest/gtest.h>

#include "apfield/core/obstacle.h"
#include "apfield/core/potential.h"

namespace apfield {
namespace {

const Polygon kSquare{{{0, 0}, {2, 0}, {2, 2}, {0, 2}}};  // counterclockwise
/// An L: the square [0, 2]^2 without its top right quarter [1, 2]^2, clockwise.
const Polygon kClockwiseL{{{0, 0}, {0, 2}, {1, 2}, {1, 1}, {2, 1}, {2, 0}}};

Polygon reversed(Polygon polygon) {
  std::reverse(polygon.vertices.begin(), polygon.vertices.end());
  return polygon;
}

/// A regular polygon of `sides` vertices on the circle of `radius` round `center`.
Polygon regular_polygon(const Vec2& center, double radius, int sides) {
  Polygon polygon;
  for (int k = 0; k < sides; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / sides;
    polygon.vertices.push_back(center + radius * Vec2(std::cos(angle), std::sin(angle)));
  }
  return polygon;
}

TEST(Polygon, NearestBoundaryPointIsOnTheNearestEdgeOrVertex) {
  for (const Polygon& square : {kSquare, reversed(kSquare)}) {
    EXPECT_EQ(nearest_boundary_point(square, {1.0, -3.0}), Vec2(1.0, 0.0));
    EXPECT_EQ(nearest_boundary_point(square, {3.0, 3.0}), Vec2(2.0, 2.0));
    EXPECT_EQ(nearest_boundary_point(square, {1.0, 1.5}), Vec2(1.0, 2.0));  // from inside
  }
  // In the L's missing quarter the two edges of the reflex corner compete.
  EXPECT_EQ(nearest_boundary_point(kClockwiseL, {1.5, 1.2}), Vec2(1.5, 1.0));
  EXPECT_EQ(nearest_boundary_point(kClockwiseL, {1.25, 1.375}), Vec2(1.0, 1.375));
  // A tie goes to the edge that starts at the lower vertex index: (1, 2) to (1, 1) here, (2, 1)
  // to (1, 1) reversed.
  EXPECT_EQ(nearest_boundary_point(kClockwiseL, {1.25, 1.25}), Vec2(1.0, 1.25));
  EXPECT_EQ(nearest_boundary_point(reversed(kClockwiseL), {1.25, 1.25}), Vec2(1.25, 1.0));
}

TEST(Polygon, EnclosesItsInsideAndBoundaryInEitherOrientation) {
  for (const Polygon& l : {kClockwiseL, reversed(kClockwiseL)}) {
    EXPECT_TRUE(encloses(l, {0.5, 0.5}));
    EXPECT_TRUE(encloses(l, {0.5, 1.5}));
    EXPECT_TRUE(encloses(l, {1.5, 0.5}));
    EXPECT_FALSE(encloses(l, {1.5, 1.5}));  // the missing quarter
    EXPECT_FALSE(encloses(l, {-0.5, 0.5}));
    EXPECT_FALSE(encloses(l, {2.5, 0.5}));
    EXPECT_TRUE(encloses(l, {1.0, 1.5}));  // on an edge
    EXPECT_TRUE(encloses(l, {1.0, 1.0}));  // on the reflex vertex
    EXPECT_TRUE(encloses(l, {2.0, 0.0}));  // on a convex vertex
  }
}

TEST(Polygon, CountsAVertexOnTheRayOnce) {
  // A diamond: the ray towards +x from points at y = 0 passes through its vertices (-1, 0) and
  // (1, 0), and from y = 1 through its top vertex only.
  const Polygon diamond{{{-1, 0}, {0, -1}, {1, 0}, {0, 1}}};
  for (const Polygon& d : {diamond, reversed(diamond)}) {
    EXPECT_TRUE(encloses(d, {0.0, 0.0}));
    EXPECT_TRUE(encloses(d, {-0.9, 0.0}));
    EXPECT_FALSE(encloses(d, {-2.0, 0.0}));
    EXPECT_FALSE(encloses(d, {2.0, 0.0}));
    EXPECT_FALSE(encloses(d, {-2.0, 1.0}));
    EXPECT_FALSE(encloses(d, {-2.0, -1.0}));
  }
  // A concave polygon with a vertex at the ray's height that the boundary touches and leaves on
  // the same side: (2, 1) is a local top of the lower edges.
  const Polygon notched{{{0, 0}, {4, 0}, {4, 3}, {3, 3}, {2, 1}, {1, 3}, {0, 3}}};
  for (const Polygon& n : {notched, reversed(notched)}) {
    EXPECT_TRUE(encloses(n, {0.5, 1.0}));
    EXPECT_TRUE(encloses(n, {3.5, 1.0}));
    EXPECT_FALSE(encloses(n, {-1.0, 1.0}));
    EXPECT_FALSE(encloses(n, {2.0, 2.0}));  // in the notch
  }
}

TEST(Polygon, ClearanceIsSignedByInside) {
  EXPECT_DOUBLE_EQ(clearance(kSquare, {1.0, -3.0}), 3.0);
  EXPECT_DOUBLE_EQ(clearance(kSquare, {1.0, 1.5}), -0.5);
  EXPECT_DOUBLE_EQ(clearance(kClockwiseL, {1.5, 1.5}), 0.5);
  EXPECT_EQ(clearance(kSquare, {2.0, 1.0}), 0.0);
}

/// The repulsive terms whose value and gradient are compared between shapes.
std::vector<PotentialTerm> repulsive_terms() {
  return {InverseRepulsion{1.3}, KhatibRepulsion{0.8, 1.5}, GeCuiRepulsion{0.8, 1.5, 2.0},
          VortexTerm{0.6, 1.5}};
}

TEST(PolygonPotential, AFineRegularPolygonSamplesAsTheDiscItApproximates) {
  // 8000 sides on a circle of radius 1 stay within 1 - cos(pi/8000) < 7.8e-8 of it, and each
  // edge is turned from the circle's tangent by at most pi/8000 < 4e-4.
  const Disc disc{{5, 5}, 1.0};
  for (const double robot_radius : {0.0, 0.3}) {
    const Environment as_disc{.goal = {9, 8}, .obstacles = {disc}, .robot_radius = robot_radius};
    const Environment as_polygon{.goal = {9, 8},
                                 .polygons = {regular_polygon(disc.center, disc.radius, 8000)},
                                 .robot_radius = robot_radius};
    int compared = 0;
    for (int k = 0; k < 40; ++k) {
      const double angle = 0.37 + 2.0 * std::numbers::pi * k / 40;
      for (const double distance : {robot_radius + 0.05, robot_radius + 0.4, robot_radius + 1.2}) {
        const Vec2 p =
            disc.center + (disc.radius + distance) * Vec2(std::cos(angle), std::sin(angle));
        for (const PotentialTerm& term : repulsive_terms()) {
          const FieldSample expected = sample({as_disc, {term}}, p).value();
          const FieldSample actual = sample({as_polygon, {term}}, p).value();
          const double scale = std::max(1.0, expected.gradient.norm());
          EXPECT_NEAR(actual.value, expected.value, 1e-3 * std::max(1.0, expected.value));
          EXPECT_LE((actual.gradient - expected.gradient).norm(), 1e-3 * scale) << k;
          ++compared;
        }
      }
    }
    EXPECT_EQ(compared, 40 * 3 * 4);
  }
}

TEST(PolygonPotential, IsInfiniteInsideAndWithinTheRobotsRadius) {
  const Environment environment{.goal = {5, 5}, .polygons = {kClockwiseL}, .robot_radius = 0.25};
  const PotentialField field{environment, {QuadraticAttraction{1.0}, KhatibRepulsion{1.0, 1.0}}};
  EXPECT_FALSE(sample(field, {0.5, 0.5}));   // inside
  EXPECT_FALSE(sample(field, {1.5, 1.2}));   // 0.2 from the L, within the radius
  EXPECT_FALSE(sample(field, {2.25, 0.5}));  // on the grown rim
  EXPECT_TRUE(sample(field, {1.5, 1.3}));
  EXPECT_TRUE(touches_any(environment, {1.5, 1.2}));
  EXPECT_FALSE(touches_any(environment, {1.5, 1.3}));
  EXPECT_FALSE(sample_term(field.terms[0], environment, {0.5, 0.5}));
  EXPECT_NEAR(least_clearance(environment, {1.5, 1.5}), 0.25, 1e-15);
  EXPECT_NEAR(least_clearance(environment, {0.5, 0.5}), -0.75, 1e-15);
}

TEST(PolygonPotential, RimVectorIsFromTheNearestPointShortenedByTheRadius) {
  const Environment environment{.goal = {9, 9}, .polygons = {kSquare}, .robot_radius = 0.5};
  const Vec2 p{3.0, 1.0};  // 1 m right of the edge x = 2: the rim vector is (0.5, 0)
  const FieldSample inverse = sample_term(InverseRepulsion{2.0}, environment, p).value();
  EXPECT_DOUBLE_EQ(inverse.value, 2.0 / 0.5);
  EXPECT_DOUBLE_EQ(inverse.gradient.x(), -2.0 / (0.5 * 0.5));
  EXPECT_EQ(inverse.gradient.y(), 0.0);
  const FieldSample khatib = sample_term(KhatibRepulsion{1.0, 1.0}, environment, p).value();
  EXPECT_DOUBLE_EQ(khatib.value, 0.5 * (1.0 / 0.5 - 1.0) * (1.0 / 0.5 - 1.0));
}

TEST(PolygonPotential, GradientMatchesCentralDifferencesOffTheMedialAxis) {
  const Environment environment{.goal = {4.5, 4.0},
                                .polygons = {kClockwiseL, regular_polygon({4, 1}, 0.6, 7)},
                                .robot_radius = 0.1};
  int compared = 0;
  for (const PotentialTerm& term :
       {PotentialTerm{InverseRepulsion{1.0}}, PotentialTerm{KhatibRepulsion{1.0, 1.2}},
        PotentialTerm{GeCuiRepulsion{1.0, 1.2, 2.0}}}) {
    const PotentialField field{environment, {QuadraticAttraction{0.5}, term}};
    for (int i = 0; i < 30; ++i) {
      for (int j = 0; j < 30; ++j) {
        const Vec2 p{-1.0 + 0.2 * i + 0.013, -1.0 + 0.2 * j + 0.007};
        if (least_clearance(environment, p) < 0.05) continue;
        // Off the medial axis: the nearest points stay on one edge or vertex under the step.
        const double h = 1e-6;
        bool off_axis = true;
        for (const Polygon& polygon : environment.polygons) {
          const Vec2 q = nearest_boundary_point(polygon, p);
          for (const Vec2& d : {Vec2(4 * h, 0), Vec2(-4 * h, 0), Vec2(0, 4 * h), Vec2(0, -4 * h)}) {
            const Vec2 moved = nearest_boundary_point(polygon, p + d);
            const Vec2 expected_direction = (p - q).normalized();
            const Vec2 moved_direction = (p + d - moved).normalized();
            off_axis = off_axis && (moved_direction - expected_direction).norm() < 1e-3;
          }
        }
        if (!off_axis) continue;
        testing::expect_gradient_matches_central_differences(field, p, 1e-5);
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 1500);
}

TEST(PolygonPotential, VortexTurnsRoundTheNearestPointAndKeepsARecordedSense) {
  const Environment environment{
      .goal = {6, 1}, .obstacles = {{{-5, -5}, 0.1}}, .polygons = {kSquare}};
  const VortexTerm vortex{1.0, 2.0};
  const PotentialField field{environment, {vortex}};
  for (const Vec2& p : {Vec2(-0.5, 1.3), Vec2(-0.5, 0.7), Vec2(1.0, 2.5), Vec2(1.0, -0.5)}) {
    const Vec2 q = nearest_boundary_point(kSquare, p);
    const int sense = vortex_sense(q, environment.goal, p);
    const Vec2 away = (p - q).normalized();
    const Vec2 turned = gradient(field, p).value();
    EXPECT_NEAR(turned.dot(away), 0.0, 1e-12);
    // -grad U along clockwise (away turned by -90 degrees) for a sense of +1.
    const Vec2 clockwise{away.y(), -away.x()};
    EXPECT_GT(-turned.dot(clockwise) * sense, 0.0) << p.transpose();
    // The polygon is obstacle 1, after the disc: a recorded sense there wins.
    const FieldMemory opposite{.vortex_senses = {{0, -sense}}};
    EXPECT_EQ(gradient(field, p, opposite).value(), -turned) << p.transpose();
    const FieldMemory on_the_disc{.vortex_senses = {{-sense, 0}}};
    EXPECT_EQ(gradient(field, p, on_the_disc).value(), turned) << p.transpose();
  }
  // Left of the square, above and below the line from its nearest point to the goal.
  EXPECT_EQ(vortex_sense(Vec2(0, 1.3), environment.goal, {-0.5, 1.3}), -1);
  EXPECT_EQ(vortex_sense(Vec2(0, 0.7), environment.goal, {-0.5, 0.7}), 1);
}

}  // namespace
}  // namespace apfield
