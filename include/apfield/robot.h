#pragma once

#include <variant>

#include "apfield/vec2.h"

namespace apfield {

/// A robot whose velocity is commanded directly: p' = u, with u = -grad U.
struct IntegratorRobot {};

/// A unicycle with state (x, y, v, theta) tracking the speed and heading of -grad U.
struct UnicycleRobot {
  double speed_gain = 1.0;     ///< K1, 1/s: u1 = -K1 (v - vref)
  double heading_gain = 10.0;  ///< K2, 1/s: u2 = -K2 atan(tan(theta/2 - thetaref/2))
};

/// The robot's dynamics model.
using Robot = std::variant<IntegratorRobot, UnicycleRobot>;

/// The robot's state. The integrator uses the position only.
struct RobotState {
  Vec2 position = Vec2::Zero();  ///< m
  double speed = 0.0;            ///< v, m/s (unicycle)
  double heading = 0.0;          ///< theta, rad, from the x axis (unicycle)
};

/// The control input: (ux, uy) in m/s for the integrator; (u1 in m/s^2, u2 in rad/s) for the
/// unicycle.
using Control = Vec2;

/// The control law: what the robot commands in `state` when the field's gradient there is
/// `gradient`.
Control control(const Robot& robot, const RobotState& state, const Vec2& gradient);

/// One explicit Euler step of the robot's dynamics over dt seconds, all terms taken at `state`.
RobotState step(const Robot& robot, const RobotState& state, const Control& control, double dt);

/// theta/2 - thetaref/2 wrapped into [-pi/2, pi/2]: the value of atan(tan(theta/2 - thetaref/2))
/// without tan's overflow near +-pi/2, rad.
double half_heading_error(double heading, double reference_heading);

/// True when every component of the state is a finite number.
bool is_finite(const RobotState& state);

}  // namespace apfield
