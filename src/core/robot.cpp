#include "apfield/core/robot.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <variant>

#include "apfield/core/overloaded.h"

namespace apfield {
namespace {

Control unicycle_control(const UnicycleRobot& robot, const RobotState& state,
                         const Vec2& gradient) {
  const Vec2 reference = -gradient;
  const double reference_speed = std::min(reference.norm(), robot.limits.speed);
  const double reference_heading = std::atan2(reference.y(), reference.x());
  const double acceleration = -robot.speed_gain * (state.speed - reference_speed);
  const double turn_rate =
      -robot.heading_gain * half_heading_error(state.heading, reference_heading);
  return {acceleration, turn_rate};
}

}  // namespace

double half_heading_error(double heading, double reference_heading) {
  return std::remainder(heading / 2.0 - reference_heading / 2.0, std::numbers::pi);
}

Control control(const Robot& robot, const RobotState& state, const Vec2& gradient) {
  return std::visit(overloaded{
                        [&](const IntegratorRobot&) -> Control { return -gradient; },
                        [&](const UnicycleRobot& unicycle) {
                          return unicycle_control(unicycle, state, gradient);
                        },
                    },
                    robot);
}

StateRate rate(const Robot& robot, const RobotState& state, const Control& control) {
  return std::visit(overloaded{
                        [&](const IntegratorRobot&) { return StateRate{.velocity = control}; },
                        [&](const UnicycleRobot&) {
                          return StateRate{.velocity = {state.speed * std::cos(state.heading),
                                                        state.speed * std::sin(state.heading)},
                                           .acceleration = control.x(),
                                           .turn_rate = control.y()};
                        },
                    },
                    robot);
}

RobotState advance(const RobotState& state, const StateRate& rate, double h) {
  RobotState next;
  next.position.x() = state.position.x() + h * rate.velocity.x();
  next.position.y() = state.position.y() + h * rate.velocity.y();
  next.speed = state.speed + h * rate.acceleration;
  next.heading = state.heading + h * rate.turn_rate;
  return next;
}

RobotState step(const Robot& robot, const RobotState& state, const Control& control, double dt) {
  return advance(state, rate(robot, state, control), dt);
}

bool is_finite(const RobotState& state) {
  return state.position.allFinite() && std::isfinite(state.speed) && std::isfinite(state.heading);
}

}  // namespace apfield
