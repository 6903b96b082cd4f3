#include "apfield/core/potential.h"

#include <cmath>
#include <vector>

#include "support/field_checks.h"
#include <gtest/gtest.h>

namespace apfield {
namespace {

const Environment kTwoDiscs{
    .goal = {6, 6},
    .obstacles = {{.center = {4, 4}, .radius = 0.2}, {.center = {6, 4}, .radius = 0.5}}};
const Environment kPointObstacle{.goal = {6, 6}, .obstacles = {{.center = {4, 4}, .radius = 0}}};

/// Points on a grid over [0, 10]^2 that keep at least `margin` from every obstacle's rim.
std::vector<Vec2> sample_points(const Environment& environment, double margin) {
  std::vector<Vec2> points;
  for (int i = 0; i <= 40; ++i) {
    for (int j = 0; j <= 40; ++j) {
      const Vec2 p{0.013 + 0.25 * i, 0.007 + 0.25 * j};
      bool clear = true;
      for (const Disc& disc : environment.obstacles) clear = clear && clearance(disc, p) > margin;
      if (clear) points.push_back(p);
    }
  }
  return points;
}

void expect_gradient_matches_finite_differences(const PotentialField& field) {
  const std::vector<Vec2> points = sample_points(field.environment, 0.05);
  ASSERT_GT(points.size(), 1500u);
  for (const Vec2& p : points) testing::expect_gradient_matches_central_differences(field, p, 1e-6);
}

TEST(Gradient, QuadraticAttractionMatchesFiniteDifferences) {
  expect_gradient_matches_finite_differences({kTwoDiscs, {QuadraticAttraction{1.7}}});
}

TEST(Gradient, ConicAttractionMatchesFiniteDifferences) {
  expect_gradient_matches_finite_differences({kTwoDiscs, {ConicAttraction{2.5}}});
}

TEST(Gradient, InverseRepulsionFromDiscsMatchesFiniteDifferences) {
  expect_gradient_matches_finite_differences({kTwoDiscs, {InverseRepulsion{3.0}}});
}

TEST(Gradient, InverseRepulsionFromAPointMatchesFiniteDifferences) {
  expect_gradient_matches_finite_differences({kPointObstacle, {InverseRepulsion{1.0}}});
}

TEST(Gradient, TheLabsSumMatchesFiniteDifferences) {
  expect_gradient_matches_finite_differences(
      {kTwoDiscs, {QuadraticAttraction{1.0}, InverseRepulsion{20.0}}});
}

TEST(Gradient, HybridAttractionMatchesFiniteDifferencesOnBothSidesOfTheThreshold) {
  expect_gradient_matches_finite_differences({kTwoDiscs, {HybridAttraction{1.5, 2.0}}});
}

TEST(Gradient, KhatibRepulsionMatchesFiniteDifferences) {
  expect_gradient_matches_finite_differences({kTwoDiscs, {KhatibRepulsion{2.0, 1.5}}});
  expect_gradient_matches_finite_differences({kPointObstacle, {KhatibRepulsion{1.0, 3.0}}});
}

TEST(Gradient, GeCuiRepulsionMatchesFiniteDifferences) {
  for (double n : {0.5, 1.0, 2.0, 3.0}) {
    expect_gradient_matches_finite_differences({kTwoDiscs, {GeCuiRepulsion{2.0, 1.5, n}}});
  }
}

TEST(Gradient, NavigationFunctionMatchesFiniteDifferences) {
  const NavigationFunction nf{.k = 3.0, .bound = {.center = {5, 5}, .radius = 7.5}};
  expect_gradient_matches_finite_differences({kTwoDiscs, {nf}});
}

TEST(Sample, HybridAttractionIsContinuousWithItsGradientAtTheThreshold) {
  const PotentialField field{kPointObstacle, {HybridAttraction{2.0, 1.0}}};
  const FieldSample inside = sample(field, {6, 5.0 + 1e-9}).value();
  const FieldSample outside = sample(field, {6, 5.0 - 1e-9}).value();
  EXPECT_NEAR(inside.value, 1.0, 1e-8);
  EXPECT_NEAR(outside.value, 1.0, 1e-8);
  EXPECT_NEAR((inside.gradient - outside.gradient).norm(), 0.0, 1e-8);
  // Far away the pull is capped at zeta d*.
  EXPECT_NEAR(sample(field, {6, -94}).value().gradient.norm(), 2.0, 1e-12);
}

TEST(Sample, FirasVanishesBeyondItsInfluence) {
  const PotentialField khatib{kTwoDiscs, {KhatibRepulsion{5.0, 1.0}}};
  const FieldSample far = sample(khatib, {9, 9}).value();
  EXPECT_EQ(far.value, 0.0);
  EXPECT_EQ(far.gradient, Vec2::Zero());
  const FieldSample near = sample(khatib, {4, 3.5}).value();  // 0.3 m from the first rim
  EXPECT_NEAR(near.value, 0.5 * 5.0 * std::pow(1 / 0.3 - 1.0, 2), 1e-9);
}

/// Ge and Cui's factor makes the goal a zero of the repulsion, whatever the obstacle's distance.
TEST(Sample, GeCuiRepulsionVanishesAtTheGoal) {
  const Environment close{.goal = {6, 6}, .obstacles = {{.center = {5, 5}, .radius = 0}}};
  const FieldSample at_goal = sample({close, {GeCuiRepulsion{20.0, 2.0, 2.0}}}, {6, 6}).value();
  EXPECT_EQ(at_goal.value, 0.0);
  EXPECT_EQ(at_goal.gradient, Vec2::Zero());
  EXPECT_GT(sample({close, {KhatibRepulsion{20.0, 2.0}}}, {6, 6}).value().gradient.norm(), 1.0);
}

TEST(Sample, NavigationFunctionRunsFromZeroAtTheGoalToOneOnTheBoundary) {
  const NavigationFunction nf{.k = 4.0, .bound = {.center = {5, 5}, .radius = 7.5}};
  const PotentialField field{kTwoDiscs, {nf}};
  EXPECT_EQ(sample(field, {6, 6}).value().value, 0.0);
  EXPECT_NEAR(sample(field, {5, 12.5 - 1e-9}).value().value, 1.0, 1e-6);
  EXPECT_FALSE(sample(field, {5, 12.6}));                                 // outside the world
  EXPECT_NEAR(sample(field, {4, 4.2 + 1e-10}).value().value, 1.0, 1e-6);  // on a rim
}

TEST(Vortex, IsTheFirasGradientTurnedAQuarterTowardsTheGoal) {
  const Environment one{.goal = {6, 6}, .obstacles = {{.center = {4, 4}, .radius = 0.2}}};
  for (const Vec2& p : {Vec2(3.5, 3.8), Vec2(4.3, 3.2), Vec2(3.2, 4.5), Vec2(4.6, 4.7)}) {
    const Vec2 firas = gradient({one, {KhatibRepulsion{2.0, 1.5}}}, p).value();
    const Vec2 vortex = gradient({one, {VortexTerm{2.0, 1.5}}}, p).value();
    EXPECT_NEAR(vortex.norm(), firas.norm(), 1e-12);
    EXPECT_NEAR(vortex.dot(firas), 0.0, 1e-12);
  }
  // Below the line from the obstacle to the goal, -grad sends the robot counterclockwise, round
  // the obstacle's lower right towards the goal.
  const Vec2 below = -gradient({one, {VortexTerm{2.0, 1.5}}}, {4.0, 3.5}).value();
  EXPECT_GT(below.x(), 0.0);
  EXPECT_EQ(gradient({one, {VortexTerm{2.0, 1.5}}}, {9, 9}).value(), Vec2::Zero());
}

TEST(Sample, QuadraticAttractionHasTheLabsValueAndGradient) {
  const PotentialField field{kPointObstacle, {QuadraticAttraction{2.0}}};
  const FieldSample at = sample(field, {2, 1}).value();
  EXPECT_DOUBLE_EQ(at.value, 2.0 * (16 + 25));
  EXPECT_DOUBLE_EQ(at.gradient.x(), 2.0 * 2 * -4);
  EXPECT_DOUBLE_EQ(at.gradient.y(), 2.0 * 2 * -5);
}

TEST(Sample, ConicAttractionIsTheDistanceAndZeroGradientAtTheGoal) {
  const PotentialField field{{.goal = {1, 1}, .obstacles = {}}, {ConicAttraction{1.0}}};
  EXPECT_DOUBLE_EQ(sample(field, {4, 5})->value, 5.0);
  EXPECT_NEAR(sample(field, {4, 5})->gradient.norm(), 1.0, 1e-15);
  const FieldSample at_goal = sample(field, {1, 1}).value();
  EXPECT_EQ(at_goal.value, 0.0);
  EXPECT_EQ(at_goal.gradient, Vec2::Zero());
}

TEST(Sample, InverseRepulsionIsOneOverTheRimDistance) {
  const PotentialField field{kTwoDiscs, {InverseRepulsion{1.0}}};
  const Vec2 p{4, 3};  // 0.8 from the first rim, sqrt(5) - 0.5 from the second
  EXPECT_NEAR(sample(field, p)->value, 1 / 0.8 + 1 / (std::sqrt(5.0) - 0.5), 1e-14);
}

TEST(Sample, WeightsScaleEachTerm) {
  const Vec2 p{1, 2};
  const PotentialField unit{kTwoDiscs, {QuadraticAttraction{1.0}, InverseRepulsion{1.0}}};
  const PotentialField weighted{kTwoDiscs, {QuadraticAttraction{1.0}, InverseRepulsion{20.0}}};
  const double attraction = sample({kTwoDiscs, {QuadraticAttraction{1.0}}}, p)->value;
  EXPECT_NEAR(sample(weighted, p)->value - attraction, 20.0 * (sample(unit, p)->value - attraction),
              1e-12);
}

TEST(Sample, HasNoValueInsideOrOnAnObstacle) {
  const PotentialField field{kTwoDiscs, {QuadraticAttraction{1.0}, InverseRepulsion{1.0}}};
  EXPECT_FALSE(sample(field, {4, 4}).has_value());
  EXPECT_FALSE(sample(field, {4.1, 4}).has_value());
  EXPECT_FALSE(sample(field, {6.5, 4}).has_value());
  EXPECT_FALSE(gradient(field, {6, 3.6}).has_value());
  EXPECT_TRUE(sample(field, {6.5001, 4}).has_value());
}

TEST(Sample, HasNoValueInsideAnObstacleEvenWithoutRepulsion) {
  const PotentialField field{kTwoDiscs, {QuadraticAttraction{1.0}}};
  EXPECT_FALSE(sample(field, {4, 4}).has_value());
}

TEST(Sample, APointObstacleHasNoValueOnlyAtItsCentre) {
  const PotentialField field{kPointObstacle, {InverseRepulsion{1.0}}};
  EXPECT_FALSE(sample(field, {4, 4}).has_value());
  const std::optional<FieldSample> near = sample(field, {4 + 1e-9, 4});
  ASSERT_TRUE(near.has_value());
  EXPECT_TRUE(std::isfinite(near->value));
}

TEST(SampleTerm, SumsToTheFieldSample) {
  const PotentialField field{kTwoDiscs, {QuadraticAttraction{1.0}, InverseRepulsion{2.0}}};
  const Vec2 p{7, 2};
  const FieldSample attraction = sample_term(field.terms[0], field.environment, p).value();
  const FieldSample repulsion = sample_term(field.terms[1], field.environment, p).value();
  EXPECT_DOUBLE_EQ(sample(field, p)->value, attraction.value + repulsion.value);
  EXPECT_TRUE(sample(field, p)->gradient.isApprox(attraction.gradient + repulsion.gradient));
}

}  // namespace
}  // namespace apfield
