#include "apfield/robot.h"

#include <cmath>
#include <numbers>

namespace apfield {
namespace {

Control unicycle_control(const UnicycleRobot& robot, const RobotState& state,
                         const Vec2& gradient) {
  const Vec2 reference = -gradient;
  const double reference_speed = reference.norm();
  const double reference_heading = std::atan2(reference.y(), reference.x());
  const double acceleration = -robot.speed_gain * (state.speed - reference_speed);
  const double turn_rate =
      -robot.heading_gain * half_heading_error(state.heading, reference_heading);
  return {acceleration, turn_rate};
}

RobotState unicycle_step(const RobotState& state, const Control& control, double dt) {
  RobotState next;
  next.position.x() = state.position.x() + dt * (state.speed * std::cos(state.heading));
  next.position.y() = state.position.y() + dt * (state.speed * std::sin(state.heading));
  next.speed = state.speed + dt * control.x();
  next.heading = state.heading + dt * control.y();
  return next;
}

}  // namespace

double half_heading_error(double heading, double reference_heading) {
  return std::remainder(heading / 2.0 - reference_heading / 2.0, std::numbers::pi);
}

Control control(const Robot& robot, const RobotState& state, const Vec2& gradient) {
  if (const auto* unicycle = std::get_if<UnicycleRobot>(&robot)) {
    return unicycle_control(*unicycle, state, gradient);
  }
  return -gradient;
}

RobotState step(const Robot& robot, const RobotState& state, const Control& control, double dt) {
  if (std::holds_alternative<UnicycleRobot>(robot)) return unicycle_step(state, control, dt);
  RobotState next = state;
  next.position = state.position + dt * control;
  return next;
}

bool is_finite(const RobotState& state) {
  return state.position.allFinite() && std::isfinite(state.speed) && std::isfinite(state.heading);
}

}  // namespace apfield
