#pragma once

#include <limits>
#include <variant>

#include "apfield/core/vec2.h"

namespace apfield {

/// A robot whose velocity is commanded directly: p' = u, with u = -grad U.
struct IntegratorRobot {};

/// How a unicycle turns -grad U into its commands (controller.h).
enum class UnicycleController {
  lab,           ///< track the speed and heading of -grad U (the lab's law)
  saturated,     ///< the same with the speed capped, scaled down while the heading is off, and a
                 ///< dead band round the goal where the robot stops
  offset_point,  ///< feedback linearisation of a point ahead of the axle along -grad U there
};

/// Limits on the unicycle's commands; infinite (none) by default, as in the lab. A scenario file
/// that names the saturated controller without a speed limit gets kSaturatedSpeedLimit.
struct UnicycleLimits {
  double speed = std::numeric_limits<double>::infinity();         ///< on the reference speed, m/s
  double turn_rate = std::numeric_limits<double>::infinity();     ///< on |u2|, rad/s
  double acceleration = std::numeric_limits<double>::infinity();  ///< on |u1|, m/s^2
};

/// The saturated controller's cap on the reference speed when a scenario sets none, m/s: the
/// speed the lab's unicycle starts at. Without a cap the quadratic field's pull, and the speed,
/// grow with the distance to the goal.
inline constexpr double kSaturatedSpeedLimit = 1.0;

/// A unicycle with state (x, y, v, theta) tracking the speed and heading of -grad U.
struct UnicycleRobot {
  double speed_gain = 1.0;     ///< K1, 1/s: u1 = -K1 (v - vref)
  double heading_gain = 10.0;  ///< K2, 1/s: u2 = -K2 atan(tan(theta/2 - thetaref/2))
  UnicycleController controller = UnicycleController::lab;
  UnicycleLimits limits;
  double dead_band = 0.0;  ///< saturated: distance to the goal within which the robot stops, m
                           ///< (a scenario file without one gets its goal tolerance)
  double offset = 0.2;     ///< offset_point: distance of the controlled point ahead of the axle, m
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

/// The lab's control law, the reference speed capped at the robot's speed limit: what the robot
/// commands in `state` when the field's gradient there is `gradient` (controller.h has the
/// others, and the other limits).
Control control(const Robot& robot, const RobotState& state, const Vec2& gradient);

/// How fast each component of the state changes under `control`: (x', y', v', theta').
struct StateRate {
  Vec2 velocity = Vec2::Zero();
  double acceleration = 0.0;
  double turn_rate = 0.0;
};

/// The dynamics: the state's rate of change in `state` under `control`.
StateRate rate(const Robot& robot, const RobotState& state, const Control& control);

/// The state moved on by `h` seconds at a constant `rate`.
RobotState advance(const RobotState& state, const StateRate& rate, double h);

/// One explicit Euler step of the robot's dynamics over dt seconds, all terms taken at `state`.
RobotState step(const Robot& robot, const RobotState& state, const Control& control, double dt);

/// theta/2 - thetaref/2 wrapped into [-pi/2, pi/2]: the value of atan(tan(theta/2 - thetaref/2))
/// without tan's overflow near +-pi/2, rad.
double half_heading_error(double heading, double reference_heading);

/// True when every component of the state is a finite number.
bool is_finite(const RobotState& state);

}  // namespace apfield
