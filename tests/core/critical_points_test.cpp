#include "apfield/core/critical_points.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

namespace apfield {
namespace {

const Workspace kLabWorkspace{0, 10, 0, 10};

/// The real roots of t^3 + a t^2 + b t + c, by Cardano's formula or, with three real roots, by
/// Viète's trigonometric form.
std::vector<double> cubic_roots(double a, double b, double c) {
  const double p = b - a * a / 3.0;
  const double q = 2.0 * a * a * a / 27.0 - a * b / 3.0 + c;
  const double shift = -a / 3.0;
  const double discriminant = q * q / 4.0 + p * p * p / 27.0;
  if (discriminant > 0.0) {
    const double root = std::sqrt(discriminant);
    return {std::cbrt(-q / 2.0 + root) + std::cbrt(-q / 2.0 - root) + shift};
  }
  const double amplitude = 2.0 * std::sqrt(-p / 3.0);
  const double phase = std::acos(3.0 * q / (p * amplitude)) / 3.0;
  std::vector<double> roots;
  for (int k = 0; k < 3; ++k) {
    roots.push_back(amplitude * std::cos(phase - 2.0 * std::numbers::pi * k / 3.0) + shift);
  }
  return roots;
}

/// The lab's U = alpha |p - g|^2 + beta / |p - o| for one point obstacle o: both critical points
/// lie on the line p = o + t u through the obstacle and the goal (u towards the goal, g = o + D u),
/// where dU/dt = 2 alpha (t - D) - beta sign(t) / t^2 = 0, that is the cubic
/// t^3 - D t^2 - sign(t) beta / (2 alpha) = 0. For t > 0 its one root lies beyond the goal
/// (t > D): a minimum. For t < 0, behind the obstacle: a saddle, since across the line U curves as
/// 2 alpha - beta / |t|^3 < 0 there.
struct ClosedForm {
  Vec2 minimum;
  Vec2 saddle;
};

ClosedForm lab_closed_form(double alpha, double beta, const Vec2& obstacle, const Vec2& goal) {
  const double distance = (goal - obstacle).norm();
  const Vec2 towards_goal = (goal - obstacle) / distance;
  double beyond = 0.0;
  for (double t : cubic_roots(-distance, 0.0, -beta / (2.0 * alpha))) beyond = std::max(beyond, t);
  double behind = 0.0;
  for (double t : cubic_roots(-distance, 0.0, beta / (2.0 * alpha))) behind = std::min(behind, t);
  return {obstacle + beyond * towards_goal, obstacle + behind * towards_goal};
}

PotentialField lab_field(double alpha, double beta, const Vec2& obstacle, const Vec2& goal) {
  return {{.goal = goal, .obstacles = {{.center = obstacle, .radius = 0.0}}},
          {QuadraticAttraction{alpha}, InverseRepulsion{beta}}};
}

double lab_potential(double alpha, double beta, const Vec2& obstacle, const Vec2& goal,
                     const Vec2& p) {
  return alpha * (p - goal).squaredNorm() + beta / (p - obstacle).norm();
}

struct LabCase {
  double alpha;
  double beta;
  Vec2 obstacle;
  Vec2 goal;
};

class LabClosedForm : public ::testing::TestWithParam<LabCase> {};

TEST_P(LabClosedForm, MinimumAndSaddleSolveTheCubicAlongTheLine) {
  const LabCase c = GetParam();
  const ClosedForm expected = lab_closed_form(c.alpha, c.beta, c.obstacle, c.goal);
  const std::vector<CriticalPoint> points =
      find_critical_points(lab_field(c.alpha, c.beta, c.obstacle, c.goal), kLabWorkspace);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].kind, CriticalKind::minimum);
  EXPECT_EQ(points[1].kind, CriticalKind::saddle);
  EXPECT_NEAR(points[0].position.x(), expected.minimum.x(), 1e-9);
  EXPECT_NEAR(points[0].position.y(), expected.minimum.y(), 1e-9);
  EXPECT_NEAR(points[1].position.x(), expected.saddle.x(), 1e-9);
  EXPECT_NEAR(points[1].position.y(), expected.saddle.y(), 1e-9);
  for (const CriticalPoint& point : points) {
    const double u = lab_potential(c.alpha, c.beta, c.obstacle, c.goal, point.position);
    EXPECT_NEAR(point.potential, u, 1e-12 * u);
  }
}

INSTANTIATE_TEST_SUITE_P(OnePointObstacle, LabClosedForm,
                         ::testing::Values(LabCase{1, 1, {4, 4}, {6, 6}},
                                           LabCase{1, 20, {5, 5}, {6, 6}},
                                           LabCase{2.5, 3, {3, 5}, {6, 7}},
                                           LabCase{0.5, 4, {6, 4}, {5, 5}}));

TEST(CriticalPoints, TheBeta20MinimumLiesAbout1Point3MetresBeyondTheGoal) {
  const Vec2 obstacle{5, 5};
  const Vec2 goal{6, 6};
  const std::vector<CriticalPoint> points =
      find_critical_points(lab_field(1, 20, obstacle, goal), kLabWorkspace);
  ASSERT_FALSE(points.empty());
  ASSERT_EQ(points[0].kind, CriticalKind::minimum);
  EXPECT_NEAR((points[0].position - goal).norm(), 1.33, 0.005);
  // Beyond the goal: on the side away from the obstacle.
  EXPECT_GT((points[0].position - obstacle).norm(), (goal - obstacle).norm());
}

TEST(Classify, SignsOfTheEigenvaluesGiveTheKind) {
  const double angle = 0.3;
  Eigen::Matrix2d rotation;
  rotation << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  const auto turned = [&](double a, double b) {
    return Eigen::Matrix2d(rotation * Eigen::Vector2d(a, b).asDiagonal() * rotation.transpose());
  };
  EXPECT_EQ(classify(turned(1, 2)), CriticalKind::minimum);
  EXPECT_EQ(classify(turned(-1, 2)), CriticalKind::saddle);
  EXPECT_EQ(classify(turned(3, -0.5)), CriticalKind::saddle);
  EXPECT_EQ(classify(turned(-1, -2)), CriticalKind::maximum);
  // Off the diagonal alone: eigenvalues +-1.
  Eigen::Matrix2d off_diagonal;
  off_diagonal << 0, 1, 1, 0;
  EXPECT_EQ(classify(off_diagonal), CriticalKind::saddle);
}

TEST(Classify, DegenerateHessiansHaveNoKind) {
  EXPECT_EQ(classify(Eigen::Matrix2d::Zero()), std::nullopt);
  EXPECT_EQ(classify(Eigen::Vector2d(1, 0).asDiagonal()), std::nullopt);
  EXPECT_EQ(classify(Eigen::Vector2d(1, 1e-9).asDiagonal()), std::nullopt);
  EXPECT_EQ(classify(Eigen::Vector2d(-2, 0).asDiagonal()), std::nullopt);
}

TEST(PotentialHessian, MatchesTheLabPotentialsClosedForm) {
  const double alpha = 1.5;
  const double beta = 4.0;
  const Vec2 obstacle{4, 4};
  const PotentialField field = lab_field(alpha, beta, obstacle, {6, 6});
  for (const Vec2& p : {Vec2(1, 2), Vec2(4.3, 3.9), Vec2(8, 2.5), Vec2(5, 9)}) {
    const Vec2 x = p - obstacle;
    const double r = x.norm();
    // Hessian of 1/r: (3 x x^T - r^2 I) / r^5.
    const Eigen::Matrix2d expected =
        2 * alpha * Eigen::Matrix2d::Identity() +
        beta * (3 * x * x.transpose() - r * r * Eigen::Matrix2d::Identity()) / std::pow(r, 5);
    const Eigen::Matrix2d hessian = potential_hessian(field, p, 10.0).value();
    EXPECT_LE((hessian - expected).norm(), 1e-6 * expected.norm()) << p.transpose();
  }
}

TEST(PotentialHessian, IsEmptyInsideAnObstacle) {
  const PotentialField field{{.goal = {6, 6}, .obstacles = {{.center = {4, 4}, .radius = 0.5}}},
                             {QuadraticAttraction{1}, InverseRepulsion{1}}};
  EXPECT_EQ(potential_hessian(field, {4.2, 4.1}, 10.0), std::nullopt);
}

TEST(CriticalPoints, AttractionAloneHasOnlyTheGoal) {
  const Environment open{.goal = {6.5, 3.25}, .obstacles = {}};
  for (const PotentialTerm& attraction :
       {PotentialTerm(QuadraticAttraction{1.3}), PotentialTerm(ConicAttraction{2}),
        PotentialTerm(HybridAttraction{1, 1.5})}) {
    const std::vector<CriticalPoint> points =
        find_critical_points({open, {attraction}}, kLabWorkspace);
    ASSERT_EQ(points.size(), 1u) << attraction.index();
    EXPECT_EQ(points[0].kind, CriticalKind::minimum);
    EXPECT_NEAR((points[0].position - open.goal).norm(), 0.0, 1e-9) << attraction.index();
    EXPECT_NEAR(points[0].potential, 0.0, 1e-12);
  }
}

TEST(CriticalPoints, AConicAttractionsKinkAtTheGoalIsAMinimum) {
  // The FIRAS of the obstacle ends 1 m from its rim, far from the goal: the goal, where the cone
  // has no gradient, is the minimum, and behind the obstacle the two pulls balance in a saddle.
  const PotentialField field{{.goal = {7, 7}, .obstacles = {{.center = {3, 3}, .radius = 0.3}}},
                             {ConicAttraction{1}, KhatibRepulsion{1, 1}}};
  const std::vector<CriticalPoint> points = find_critical_points(field, kLabWorkspace);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].kind, CriticalKind::minimum);
  EXPECT_EQ(points[0].position, Vec2(7, 7));
  EXPECT_EQ(points[1].kind, CriticalKind::saddle);
  // On the diagonal behind the obstacle, within FIRAS's reach.
  EXPECT_NEAR(points[1].position.x(), points[1].position.y(), 1e-9);
  EXPECT_LT(points[1].position.x(), 3.0);
  EXPECT_GT((points[1].position - Vec2(3, 3)).norm(), 0.3);
  EXPECT_LT((points[1].position - Vec2(3, 3)).norm(), 1.3);
}

TEST(CriticalPoints, AFlatPotentialHasNoneReported) {
  // FIRAS alone is zero beyond its reach: every point there has grad U = 0 and a zero Hessian,
  // none isolated, and within its reach grad U never vanishes.
  const PotentialField field{{.goal = {6, 6}, .obstacles = {{.center = {5, 5}, .radius = 0.5}}},
                             {KhatibRepulsion{1, 2}}};
  EXPECT_TRUE(find_critical_points(field, kLabWorkspace).empty());
}

TEST(CriticalPoints, EachPointIsReportedOnceAndSymmetriesAreKept) {
  // Four point obstacles round the goal: a pattern that turns into itself by quarter turns about
  // the goal, so the critical points must too, each reached from many seeds and reported once.
  const Vec2 goal{5, 5};
  PotentialField field{{.goal = goal, .obstacles = {}},
                       {QuadraticAttraction{1}, InverseRepulsion{0.5}}};
  for (const Vec2& offset : {Vec2(2, 0.5), Vec2(-0.5, 2), Vec2(-2, -0.5), Vec2(0.5, -2)}) {
    field.environment.obstacles.push_back({.center = goal + offset, .radius = 0.0});
  }
  const std::vector<CriticalPoint> points = find_critical_points(field, kLabWorkspace);
  ASSERT_GE(points.size(), 5u);
  ASSERT_EQ(points.size() % 4, 1u);  // the goal, fixed by the turns, and orbits of four
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t j = i + 1; j < points.size(); ++j) {
      EXPECT_GT((points[i].position - points[j].position).norm(), 1e-3);
    }
    const Vec2 from_goal = points[i].position - goal;
    const Vec2 turned = goal + Vec2(-from_goal.y(), from_goal.x());
    const auto image = std::find_if(points.begin(), points.end(), [&](const CriticalPoint& p) {
      return (p.position - turned).norm() < 1e-8;
    });
    ASSERT_NE(image, points.end()) << points[i].position.transpose();
    EXPECT_EQ(image->kind, points[i].kind);
  }
}

TEST(CriticalPoints, PointsOutsideTheWorkspaceAreLeftOut) {
  // The lab's saddle behind an obstacle at (4, 4) lies at about (3.7, 3.7): out of a workspace
  // that starts at x = 3.8.
  const Workspace right_part{3.8, 10, 0, 10};
  const std::vector<CriticalPoint> points =
      find_critical_points(lab_field(1, 1, {4, 4}, {6, 6}), right_part);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].kind, CriticalKind::minimum);
}

TEST(CriticalPoints, AVortexIsLeftOutOfU) {
  const PotentialField plain = lab_field(1, 20, {5, 5}, {6, 6});
  PotentialField with_vortex = plain;
  with_vortex.terms.push_back(VortexTerm{5, 3});
  const std::vector<CriticalPoint> expected = find_critical_points(plain, kLabWorkspace);
  const std::vector<CriticalPoint> points = find_critical_points(with_vortex, kLabWorkspace);
  ASSERT_EQ(points.size(), expected.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(points[i].kind, expected[i].kind);
    EXPECT_EQ(points[i].position, expected[i].position);
  }
}

TEST(CriticalPoints, ANavigationFunctionHasTheGoalAndOneSaddlePerObstacle) {
  const PotentialField field{{.goal = {6, 6}, .obstacles = {{.center = {4, 4}, .radius = 0.5}}},
                             {NavigationFunction{.k = 6, .bound = {{5, 5}, 4.9}}}};
  const std::vector<CriticalPoint> points = find_critical_points(field, kLabWorkspace);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].kind, CriticalKind::minimum);
  EXPECT_NEAR((points[0].position - Vec2(6, 6)).norm(), 0.0, 1e-9);
  EXPECT_EQ(points[1].kind, CriticalKind::saddle);
  EXPECT_NEAR(points[1].position.x(), points[1].position.y(), 1e-9);
  EXPECT_LT(points[1].position.x(), 4.0);
}

TEST(CriticalKind, NamesAreTheJsonOnes) {
  EXPECT_EQ(to_string(CriticalKind::minimum), "minimum");
  EXPECT_EQ(to_string(CriticalKind::saddle), "saddle");
  EXPECT_EQ(to_string(CriticalKind::maximum), "maximum");
}

TEST(CriticalPoints, FindTheMinimumInFrontOfASquareFaceAndNoneWhereTheRobotTouchesIt) {
  // In front of a flat face the repulsion does not change along the face, so the attraction makes
  // the point where they balance a minimum, not the saddle a disc has there.
  const Environment environment{.goal = {6.5, 3.5},
                                .polygons = {{{{3.6, 3.1}, {4.4, 3.1}, {4.4, 3.9}, {3.6, 3.9}}}},
                                .robot_radius = 0.1};
  const PotentialField field{environment, {QuadraticAttraction{1.0}, KhatibRepulsion{2.0, 1.5}}};
  const std::vector<CriticalPoint> points = find_critical_points(field, kLabWorkspace);
  int in_front = 0;
  for (const CriticalPoint& point : points) {
    EXPECT_FALSE(touches_any(environment, point.position));
    const bool on_the_line = std::abs(point.position.y() - 3.5) < 1e-6;
    if (point.kind == CriticalKind::minimum && on_the_line && point.position.x() < 3.5) ++in_front;
  }
  EXPECT_EQ(in_front, 1);
}

}  // namespace
}  // namespace apfield
