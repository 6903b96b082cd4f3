#include "apfield/core/controller.h"

#include <algorithm>
#include <cmath>
#include <variant>

#include "apfield/core/overloaded.h"

namespace apfield {
namespace {

Control within_limits(const UnicycleLimits& limits, const Control& u) {
  return {std::clamp(u.x(), -limits.acceleration, limits.acceleration),
          std::clamp(u.y(), -limits.turn_rate, limits.turn_rate)};
}

/// The lab's law, but the reference speed also falls with the heading error (a robot facing away
/// from -grad U turns on the spot instead of driving a loop), and inside the dead band round the
/// goal the robot brakes to a stop and stops turning: it parks instead of circling.
Control saturated_law(const UnicycleRobot& robot, const RobotState& state, const Vec2& gradient,
                      const Vec2& goal) {
  const Vec2 reference = -gradient;
  const double reference_heading = std::atan2(reference.y(), reference.x());
  const double heading_error = state.heading - reference_heading;
  double reference_speed =
      std::min(reference.norm(), robot.limits.speed) * std::max(0.0, std::cos(heading_error));
  double turn = -robot.heading_gain * half_heading_error(state.heading, reference_heading);
  if ((state.position - goal).norm() <= robot.dead_band) {
    reference_speed = 0.0;
    turn = 0.0;
  }
  return {-robot.speed_gain * (state.speed - reference_speed), turn};
}

/// Feedback linearisation of the point P at `offset` ahead of the axle: P's velocity is
/// (v cos theta - l omega sin theta, v sin theta + l omega cos theta), so the v and omega that give
/// it the velocity w = -grad U(P) are v = w . (cos, sin) and omega = w . (-sin, cos) / l. The speed
/// v is a state, tracked with gain K1.
std::optional<Control> offset_point_law(const UnicycleRobot& robot, const RobotState& state,
                                        const PotentialField& field, const FieldMemory& memory) {
  const Vec2 along{std::cos(state.heading), std::sin(state.heading)};
  const Vec2 point = state.position + robot.offset * along;
  std::optional<Vec2> gradient_there = gradient(field, point, memory);
  // A point ahead inside an obstacle is steered by the field at the robot itself.
  if (!gradient_there) gradient_there = gradient(field, state.position, memory);
  if (!gradient_there) return std::nullopt;
  Vec2 wanted = -*gradient_there;
  if (wanted.norm() > robot.limits.speed) wanted *= robot.limits.speed / wanted.norm();
  const double speed = wanted.dot(along);
  const double turn = wanted.dot(Vec2(-along.y(), along.x())) / robot.offset;
  return Control{-robot.speed_gain * (state.speed - speed), turn};
}

/// The unicycle's commands under its own controller, within its limits; `robot` holds `unicycle`.
std::optional<Control> unicycle_command(const Robot& robot, const UnicycleRobot& unicycle,
                                        const RobotState& state, const PotentialField& field,
                                        const FieldMemory& memory) {
  switch (unicycle.controller) {
    case UnicycleController::lab: {
      const std::optional<Vec2> gradient_here = gradient(field, state.position, memory);
      if (!gradient_here) return std::nullopt;
      return within_limits(unicycle.limits, control(robot, state, *gradient_here));
    }
    case UnicycleController::saturated: {
      const std::optional<Vec2> gradient_here = gradient(field, state.position, memory);
      if (!gradient_here) return std::nullopt;
      return within_limits(unicycle.limits,
                           saturated_law(unicycle, state, *gradient_here, field.environment.goal));
    }
    case UnicycleController::offset_point: {
      if (touches_any(field.environment, state.position, memory.index)) return std::nullopt;
      const std::optional<Control> u = offset_point_law(unicycle, state, field, memory);
      if (!u) return std::nullopt;
      return within_limits(unicycle.limits, *u);
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<Control> command(const Robot& robot, const RobotState& state,
                               const PotentialField& field, const FieldMemory& memory) {
  return std::visit(overloaded{
                        [&](const IntegratorRobot&) -> std::optional<Control> {
                          const std::optional<Vec2> gradient_here =
                              gradient(field, state.position, memory);
                          if (!gradient_here) return std::nullopt;
                          return control(robot, state, *gradient_here);
                        },
                        [&](const UnicycleRobot& unicycle) {
                          return unicycle_command(robot, unicycle, state, field, memory);
                        },
                    },
                    robot);
}

}  // namespace apfield
