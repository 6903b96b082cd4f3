#include "apfield/core/robot.h"

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

namespace apfield {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Integrator, CommandsTheNegativeGradient) {
  const Control u = control(IntegratorRobot{}, {.position = {1, 1}}, {2, -3});
  EXPECT_EQ(u, Vec2(-2, 3));
}

TEST(Integrator, StepsAlongTheControl) {
  const RobotState next = step(IntegratorRobot{}, {.position = {1, 1}}, {-2, 3}, 0.1);
  EXPECT_DOUBLE_EQ(next.position.x(), 0.8);
  EXPECT_DOUBLE_EQ(next.position.y(), 1.3);
}

TEST(Unicycle, AlreadyOnTheReferenceNeedsNoCorrection) {
  const RobotState state{.position = {0, 0}, .speed = 2.0, .heading = kPi / 2};
  const Control u = control(UnicycleRobot{}, state, {0, -2});  // -grad U = (0, 2)
  EXPECT_NEAR(u.x(), 0.0, 1e-15);
  EXPECT_NEAR(u.y(), 0.0, 1e-15);
}

TEST(Unicycle, ControlFollowsTheLabsLaw) {
  const UnicycleRobot robot{.speed_gain = 1.5, .heading_gain = 10.0};
  const RobotState state{.position = {0, 0}, .speed = 1.0, .heading = 0.3};
  const Vec2 gradient{-3, -4};  // -grad U = (3, 4): vref = 5
  const double reference_heading = std::atan2(4.0, 3.0);
  const Control u = control(robot, state, gradient);
  EXPECT_DOUBLE_EQ(u.x(), -1.5 * (1.0 - 5.0));
  EXPECT_NEAR(u.y(), -10.0 * std::atan(std::tan(0.3 / 2 - reference_heading / 2)), 1e-15);
}

TEST(Unicycle, StepIsOneEulerStepFromTheCurrentState) {
  const RobotState state{.position = {1, 2}, .speed = 2.0, .heading = kPi / 3};
  const RobotState next = step(UnicycleRobot{}, state, {0.5, -1.0}, 0.1);
  EXPECT_DOUBLE_EQ(next.position.x(), 1 + 0.1 * 2.0 * std::cos(kPi / 3));
  EXPECT_DOUBLE_EQ(next.position.y(), 2 + 0.1 * 2.0 * std::sin(kPi / 3));
  EXPECT_DOUBLE_EQ(next.speed, 2.05);
  EXPECT_DOUBLE_EQ(next.heading, kPi / 3 - 0.1);
}

TEST(HalfHeadingError, EqualsAtanOfTanWhereThatIsWellDefined) {
  for (double heading = -20.0; heading <= 20.0; heading += 0.137) {
    for (double reference = -kPi; reference <= kPi; reference += 0.31) {
      const double half = heading / 2 - reference / 2;
      EXPECT_NEAR(half_heading_error(heading, reference), std::atan(std::tan(half)), 1e-12)
          << heading << " " << reference;
    }
  }
}

TEST(HalfHeadingError, StaysBoundedWhereTanOverflows) {
  const double quarter_turn = std::nextafter(kPi / 2, 0.0);
  for (double heading : {kPi, -kPi, 2 * quarter_turn, 1e6, -1e12}) {
    const double error = half_heading_error(heading, 0.0);
    EXPECT_TRUE(std::isfinite(error));
    EXPECT_LE(std::abs(error), kPi / 2);
  }
}

TEST(HalfHeadingError, IsPeriodicInFullTurnsOfTheHeading) {
  for (int turns : {-3, -1, 1, 7}) {
    EXPECT_NEAR(half_heading_error(0.4 + 2 * kPi * turns, 0.1), half_heading_error(0.4, 0.1),
                1e-12);
  }
}

TEST(IsFinite, RejectsAnyNonFiniteComponent) {
  EXPECT_TRUE(is_finite({.position = {1, 2}, .speed = 3, .heading = 4}));
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(is_finite({.position = {inf, 2}}));
  EXPECT_FALSE(is_finite({.position = {1, 2}, .speed = std::nan("")}));
  EXPECT_FALSE(is_finite({.position = {1, 2}, .heading = -inf}));
}

}  // namespace
}  // namespace apfield
