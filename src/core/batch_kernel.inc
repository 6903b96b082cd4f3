// The batch kernel's body, compiled once per instruction set: batch_kernel_baseline.cpp and
// batch_kernel_avx2.cpp define APFIELD_KERNEL_NAME and include this file. Each loop over lanes is
// kept simple enough for GCC to vectorise, calling glibc's vector cos, sin and atan2 (libmvec).
// The formulas follow potential.cpp, robot.cpp and simulation.cpp operation for operation; only
// the compiler's fast-math reassociation tells the two apart, in the last bits.

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "batch_kernel.h"

#include "apfield/core/outcome_detection.h"

namespace apfield::detail {
namespace {

using Lanes = LaneBlock::Lanes;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// |p - g| as Eigen's norm computes it.
inline double distance_between(double x, double y, double gx, double gy) {
  const double dx = x - gx;
  const double dy = y - gy;
  return std::sqrt(dx * dx + dy * dy);
}

/// 1 when `value` is neither NaN nor infinite, else 0. Fast-math may assume away NaN and infinity
/// in arithmetic tests; the bits cannot lie.
inline unsigned finite_bit(double value) {
  constexpr std::uint64_t exponent = 0x7ff0000000000000ULL;
  return (std::bit_cast<std::uint64_t>(value) & exponent) != exponent ? 1u : 0u;
}

/// Whether every one of `values` is finite, their bits joined with a bitwise & (see below).
template <typename... Doubles>
inline bool all_finite_bits(Doubles... values) {
  return (... & finite_bit(values)) != 0u;
}

/// grad U, the least clearance and whether the point touches a disc, at every lane's position.
struct FieldAtLanes {
  Lanes gradient_x, gradient_y, repulsion_x, repulsion_y, least_clearance, touching;
};

void field_at_lanes(const KernelProblem& problem, const Lanes& x, const Lanes& y,
                    FieldAtLanes& out) {
  for (std::size_t i = 0; i < kLanes; ++i) {
    out.repulsion_x[i] = 0.0;
    out.repulsion_y[i] = 0.0;
    out.least_clearance[i] = kInfinity;
    out.touching[i] = 0.0;
  }
  const std::size_t discs = problem.disc_x.size();
  for (std::size_t d = 0; d < discs; ++d) {
    const double cx = problem.disc_x[d];
    const double cy = problem.disc_y[d];
    const double r = problem.disc_radius[d];
    for (std::size_t i = 0; i < kLanes; ++i) {
      const double vx = x[i] - cx;
      const double vy = y[i] - cy;
      const double squared = vx * vx + vy * vy;
      const double n = std::sqrt(squared);
      // The rim offset is (v/n)(n - r), of length n - r, so -offset/|offset|^3 is
      // -v / (n (n - r)^2): one square root and one division where potential.cpp, which follows
      // the lab's order of operations, takes two and four.
      const double clearance = n - r;
      const double scale = 1.0 / (n * clearance * clearance);
      out.repulsion_x[i] += -vx * scale;
      out.repulsion_y[i] += -vy * scale;
      out.least_clearance[i] = std::min(out.least_clearance[i], clearance);
      out.touching[i] = squared <= r * r ? 1.0 : out.touching[i];
    }
  }
  for (std::size_t i = 0; i < kLanes; ++i) {
    out.gradient_x[i] = 0.0;
    out.gradient_y[i] = 0.0;
  }
  for (const KernelTerm& term : problem.terms) {
    const double w = term.weight;
    switch (term.kind) {
      case KernelTerm::Kind::quadratic:
        for (std::size_t i = 0; i < kLanes; ++i) {
          out.gradient_x[i] += w * (2.0 * (x[i] - problem.goal_x));
          out.gradient_y[i] += w * (2.0 * (y[i] - problem.goal_y));
        }
        break;
      case KernelTerm::Kind::conic:
        for (std::size_t i = 0; i < kLanes; ++i) {
          const double dx = x[i] - problem.goal_x;
          const double dy = y[i] - problem.goal_y;
          const double distance = std::sqrt(dx * dx + dy * dy);
          out.gradient_x[i] += distance > 0.0 ? w * (dx / distance) : 0.0;
          out.gradient_y[i] += distance > 0.0 ? w * (dy / distance) : 0.0;
        }
        break;
      case KernelTerm::Kind::inverse:
        for (std::size_t i = 0; i < kLanes; ++i) {
          out.gradient_x[i] += w * out.repulsion_x[i];
          out.gradient_y[i] += w * out.repulsion_y[i];
        }
        break;
    }
  }
}

/// Every lane's state: the block's, or a Runge-Kutta stage's, with the direction it heads in.
struct StateAtLanes {
  Lanes x, y, speed, heading;
  Lanes cos_heading, sin_heading;  ///< unicycle only: filled by orient()
};

/// Every lane's command, as controller.cpp gives it: (ux, uy) for the integrator, (u1, u2) for
/// the unicycle; `valid` is 0 where the robot is inside a disc and cannot command.
struct ControlAtLanes {
  Lanes first, second, valid;
};

/// How fast every lane's state changes, as robot.cpp's rate().
struct RateAtLanes {
  Lanes velocity_x, velocity_y, acceleration, turn_rate;
};

/// Fills cos and sin of every lane's heading, once per state for its rate and the offset point's
/// controller. Each in a loop of its own: in one loop GCC fuses them into sincos, which has no
/// vector form, and the whole loop falls back to scalar code.
void orient(const KernelProblem& problem, StateAtLanes& state) {
  if (!problem.unicycle) return;
  for (std::size_t i = 0; i < kLanes; ++i) state.cos_heading[i] = std::cos(state.heading[i]);
  for (std::size_t i = 0; i < kLanes; ++i) state.sin_heading[i] = std::sin(state.heading[i]);
}

/// theta/2 - thetaref/2 wrapped into [-pi/2, pi/2], as robot.cpp's half_heading_error.
inline double wrapped_half_heading_error(double heading, double reference_heading) {
  constexpr double pi = std::numbers::pi;
  const double half_error = heading / 2.0 - reference_heading / 2.0;
  return half_error - pi * std::nearbyint(half_error / pi);
}

void integrator_control(const FieldAtLanes& field, ControlAtLanes& u) {
  for (std::size_t i = 0; i < kLanes; ++i) {
    u.first[i] = -field.gradient_x[i];
    u.second[i] = -field.gradient_y[i];
  }
}

/// The lab's law (robot.cpp), the reference speed capped at the speed limit.
void lab_control(const UnicycleRobot& robot, const StateAtLanes& state, const FieldAtLanes& field,
                 ControlAtLanes& u) {
  const double k1 = robot.speed_gain;
  const double k2 = robot.heading_gain;
  const double speed_limit = robot.limits.speed;
  for (std::size_t i = 0; i < kLanes; ++i) {
    const double rx = -field.gradient_x[i];
    const double ry = -field.gradient_y[i];
    const double reference_speed = std::min(std::sqrt(rx * rx + ry * ry), speed_limit);
    const double reference_heading = std::atan2(ry, rx);
    u.first[i] = -k1 * (state.speed[i] - reference_speed);
    u.second[i] = -k2 * wrapped_half_heading_error(state.heading[i], reference_heading);
  }
}

/// controller.cpp's saturated law: the reference speed falls with the heading error, and the
/// robot parks inside the dead band.
void saturated_control(const KernelProblem& problem, const UnicycleRobot& robot,
                       const StateAtLanes& state, const FieldAtLanes& field, ControlAtLanes& u) {
  const double k1 = robot.speed_gain;
  const double k2 = robot.heading_gain;
  const double speed_limit = robot.limits.speed;
  const double dead_band = robot.dead_band;
  Lanes reference_heading, alignment;
  for (std::size_t i = 0; i < kLanes; ++i) {
    reference_heading[i] = std::atan2(-field.gradient_y[i], -field.gradient_x[i]);
  }
  for (std::size_t i = 0; i < kLanes; ++i) {
    alignment[i] = std::cos(state.heading[i] - reference_heading[i]);
  }
  for (std::size_t i = 0; i < kLanes; ++i) {
    const double rx = -field.gradient_x[i];
    const double ry = -field.gradient_y[i];
    const bool parked =
        distance_between(state.x[i], state.y[i], problem.goal_x, problem.goal_y) <= dead_band;
    const double reference_speed =
        std::min(std::sqrt(rx * rx + ry * ry), speed_limit) * std::max(0.0, alignment[i]);
    const double turn = -k2 * wrapped_half_heading_error(state.heading[i], reference_heading[i]);
    u.first[i] = -k1 * (state.speed[i] - (parked ? 0.0 : reference_speed));
    u.second[i] = parked ? 0.0 : turn;
  }
}

/// controller.cpp's feedback linearisation of the point `offset` ahead of the axle, steered by
/// the field there, or by the field at the robot where that point is inside a disc.
void offset_point_control(const KernelProblem& problem, const UnicycleRobot& robot,
                          const StateAtLanes& state, const FieldAtLanes& field, ControlAtLanes& u) {
  const double k1 = robot.speed_gain;
  const double offset = robot.offset;
  const double speed_limit = robot.limits.speed;
  const Lanes& cos_heading = state.cos_heading;
  const Lanes& sin_heading = state.sin_heading;
  Lanes point_x, point_y;
  for (std::size_t i = 0; i < kLanes; ++i) {
    point_x[i] = state.x[i] + offset * cos_heading[i];
    point_y[i] = state.y[i] + offset * sin_heading[i];
  }
  FieldAtLanes ahead;
  field_at_lanes(problem, point_x, point_y, ahead);
  for (std::size_t i = 0; i < kLanes; ++i) {
    const bool blocked = ahead.touching[i] != 0.0;
    double wx = -(blocked ? field.gradient_x[i] : ahead.gradient_x[i]);
    double wy = -(blocked ? field.gradient_y[i] : ahead.gradient_y[i]);
    const double norm = std::sqrt(wx * wx + wy * wy);
    const double scale = norm > speed_limit ? speed_limit / norm : 1.0;
    wx = norm > speed_limit ? wx * scale : wx;
    wy = norm > speed_limit ? wy * scale : wy;
    const double speed = wx * cos_heading[i] + wy * sin_heading[i];
    const double turn = (wx * -sin_heading[i] + wy * cos_heading[i]) / offset;
    u.first[i] = -k1 * (state.speed[i] - speed);
    u.second[i] = turn;
  }
}

/// What every lane's robot commands in `state`, where the field is `field` (controller.cpp's
/// command()): its controller's law within its limits.
void command_at_lanes(const KernelProblem& problem, const StateAtLanes& state,
                      const FieldAtLanes& field, ControlAtLanes& u) {
  for (std::size_t i = 0; i < kLanes; ++i) u.valid[i] = field.touching[i] != 0.0 ? 0.0 : 1.0;
  if (!problem.unicycle) {
    integrator_control(field, u);
    return;
  }
  const UnicycleRobot& robot = *problem.unicycle;
  switch (robot.controller) {
    case UnicycleController::lab:
      lab_control(robot, state, field, u);
      break;
    case UnicycleController::saturated:
      saturated_control(problem, robot, state, field, u);
      break;
    case UnicycleController::offset_point:
      offset_point_control(problem, robot, state, field, u);
      break;
  }
  const double acceleration = robot.limits.acceleration;
  const double turn_rate = robot.limits.turn_rate;
  // Without limits (the lab's robot) clamping changes nothing: skip the loop.
  if (!std::isfinite(acceleration) && !std::isfinite(turn_rate)) return;
  for (std::size_t i = 0; i < kLanes; ++i) {
    u.first[i] = std::clamp(u.first[i], -acceleration, acceleration);
    u.second[i] = std::clamp(u.second[i], -turn_rate, turn_rate);
  }
}

/// The state's rate under `u`, as robot.cpp's rate().
void rate_at_lanes(const KernelProblem& problem, const StateAtLanes& state, const ControlAtLanes& u,
                   RateAtLanes& rate) {
  if (!problem.unicycle) {
    for (std::size_t i = 0; i < kLanes; ++i) {
      rate.velocity_x[i] = u.first[i];
      rate.velocity_y[i] = u.second[i];
      rate.acceleration[i] = 0.0;
      rate.turn_rate[i] = 0.0;
    }
    return;
  }
  for (std::size_t i = 0; i < kLanes; ++i) {
    rate.velocity_x[i] = state.speed[i] * state.cos_heading[i];
    rate.velocity_y[i] = state.speed[i] * state.sin_heading[i];
    rate.acceleration[i] = u.first[i];
    rate.turn_rate[i] = u.second[i];
  }
}

/// The state moved on by h seconds at a constant rate, as robot.cpp's advance().
void advance_lanes(const StateAtLanes& state, const RateAtLanes& rate, double h,
                   StateAtLanes& next) {
  for (std::size_t i = 0; i < kLanes; ++i) {
    next.x[i] = state.x[i] + h * rate.velocity_x[i];
    next.y[i] = state.y[i] + h * rate.velocity_y[i];
    next.speed[i] = state.speed[i] + h * rate.acceleration[i];
    next.heading[i] = state.heading[i] + h * rate.turn_rate[i];
  }
}

/// The candidate next state of every lane, the control that leads there, and why the step may
/// be refused.
struct StepAtLanes {
  ControlAtLanes control;  ///< at the state the step starts from: what the run records
  StateAtLanes next;
  Lanes stage_collided;  ///< 1 where a command failed, at the start or at a Runge-Kutta stage
  Lanes finite, hits;
};

void euler_step(const KernelProblem& problem, const StateAtLanes& state, StepAtLanes& s) {
  RateAtLanes rate;
  rate_at_lanes(problem, state, s.control, rate);
  advance_lanes(state, rate, problem.settings.dt, s.next);
  for (std::size_t i = 0; i < kLanes; ++i) s.stage_collided[i] = 1.0 - s.control.valid[i];
}

/// simulation.cpp's rk4_step: the controller re-evaluated at each stage, a stage inside a disc a
/// collision.
void rk4_step(const KernelProblem& problem, const StateAtLanes& state, StepAtLanes& s) {
  const double dt = problem.settings.dt;
  RateAtLanes k1, k2, k3, k4;
  rate_at_lanes(problem, state, s.control, k1);
  for (std::size_t i = 0; i < kLanes; ++i) s.stage_collided[i] = 1.0 - s.control.valid[i];
  auto stage = [&](const RateAtLanes& slope, double h, RateAtLanes& out) {
    StateAtLanes at;
    advance_lanes(state, slope, h, at);
    orient(problem, at);
    FieldAtLanes field;
    field_at_lanes(problem, at.x, at.y, field);
    ControlAtLanes u;
    command_at_lanes(problem, at, field, u);
    rate_at_lanes(problem, at, u, out);
    for (std::size_t i = 0; i < kLanes; ++i) {
      s.stage_collided[i] = u.valid[i] == 0.0 ? 1.0 : s.stage_collided[i];
    }
  };
  stage(k1, dt / 2, k2);
  stage(k2, dt / 2, k3);
  stage(k3, dt, k4);
  RateAtLanes mean;
  for (std::size_t i = 0; i < kLanes; ++i) {
    mean.velocity_x[i] =
        (k1.velocity_x[i] + 2.0 * k2.velocity_x[i] + 2.0 * k3.velocity_x[i] + k4.velocity_x[i]) /
        6.0;
    mean.velocity_y[i] =
        (k1.velocity_y[i] + 2.0 * k2.velocity_y[i] + 2.0 * k3.velocity_y[i] + k4.velocity_y[i]) /
        6.0;
    mean.acceleration[i] = (k1.acceleration[i] + 2.0 * k2.acceleration[i] +
                            2.0 * k3.acceleration[i] + k4.acceleration[i]) /
                           6.0;
    mean.turn_rate[i] =
        (k1.turn_rate[i] + 2.0 * k2.turn_rate[i] + 2.0 * k3.turn_rate[i] + k4.turn_rate[i]) / 6.0;
  }
  advance_lanes(state, mean, dt, s.next);
}

/// simulation.cpp's capped(): the step's displacement shortened to at most `fraction` of the
/// clearance it starts from.
void cap_step(double fraction, const StateAtLanes& state, const FieldAtLanes& field,
              StepAtLanes& s) {
  for (std::size_t i = 0; i < kLanes; ++i) {
    const double dx = s.next.x[i] - state.x[i];
    const double dy = s.next.y[i] - state.y[i];
    const double length = std::sqrt(dx * dx + dy * dy);
    const double allowed = fraction * field.least_clearance[i];
    const bool long_step = length > allowed;
    const double scale = allowed / length;
    s.next.x[i] = long_step ? state.x[i] + dx * scale : s.next.x[i];
    s.next.y[i] = long_step ? state.y[i] + dy * scale : s.next.y[i];
  }
}

/// Whether the end of each lane's step touches a disc.
void check_endpoints(const KernelProblem& problem, StepAtLanes& s) {
  const std::size_t discs = problem.disc_x.size();
  for (std::size_t d = 0; d < discs; ++d) {
    const double cx = problem.disc_x[d];
    const double cy = problem.disc_y[d];
    const double r2 = problem.disc_radius[d] * problem.disc_radius[d];
    for (std::size_t i = 0; i < kLanes; ++i) {
      const double vx = s.next.x[i] - cx;
      const double vy = s.next.y[i] - cy;
      s.hits[i] = vx * vx + vy * vy <= r2 ? 1.0 : s.hits[i];
    }
  }
}

/// Whether the segment each lane's step moves along touches a disc (simulation.cpp's
/// segment_touches_any): the disc's centre projected onto the segment, clamped to its ends.
void check_segments(const KernelProblem& problem, const StateAtLanes& state, StepAtLanes& s) {
  const std::size_t discs = problem.disc_x.size();
  for (std::size_t d = 0; d < discs; ++d) {
    const double cx = problem.disc_x[d];
    const double cy = problem.disc_y[d];
    const double r2 = problem.disc_radius[d] * problem.disc_radius[d];
    for (std::size_t i = 0; i < kLanes; ++i) {
      const double ax = state.x[i];
      const double ay = state.y[i];
      const double along_x = s.next.x[i] - ax;
      const double along_y = s.next.y[i] - ay;
      const double length_squared = along_x * along_x + along_y * along_y;
      const double projection = ((cx - ax) * along_x + (cy - ay) * along_y) / length_squared;
      const double t = length_squared > 0.0 ? std::clamp(projection, 0.0, 1.0) : 0.0;
      const double vx = (ax + t * along_x) - cx;
      const double vy = (ay + t * along_y) - cy;
      s.hits[i] = vx * vx + vy * vy <= r2 ? 1.0 : s.hits[i];
    }
  }
}

void check_step(const KernelProblem& problem, const StateAtLanes& state, StepAtLanes& s) {
  for (std::size_t i = 0; i < kLanes; ++i) {
    const bool finite = all_finite_bits(s.control.first[i], s.control.second[i], s.next.x[i],
                                        s.next.y[i], s.next.speed[i], s.next.heading[i]);
    s.finite[i] = finite ? 1.0 : 0.0;
    s.hits[i] = 0.0;
  }
  switch (problem.settings.collision) {
    case CollisionCheck::endpoint:
      check_endpoints(problem, s);
      break;
    case CollisionCheck::swept:
      check_segments(problem, state, s);
      break;
  }
}

// Conditions in the lane loops are joined with a bitwise &: with && GCC builds branches, and a
// loop with branches stays scalar or turns its selects into masked stores.

/// Takes step k where it is allowed, ends the lanes where it is not, and gathers the evidence.
void accept_step(const KernelProblem& problem, int k, const FieldAtLanes& field,
                 const StepAtLanes& s, Lanes& active, LaneBlock& b) {
  const SimulationSettings& settings = problem.settings;
  const double dt = settings.dt;
  const double tolerance = settings.goal_tolerance;
  const double still_length = settings.stall_speed * dt;
  const double safety = settings.safety_distance;
  const double turning = problem.unicycle ? 1.0 : 0.0;
  const double gx = problem.goal_x;
  const double gy = problem.goal_y;
  const auto step = static_cast<double>(k);
  Lanes at_goal{};
  if (settings.stop_at_goal) {
    for (std::size_t i = 0; i < kLanes; ++i) {
      at_goal[i] = distance_between(b.x[i], b.y[i], gx, gy) <= tolerance ? 1.0 : 0.0;
    }
  }
  Lanes take;
  for (std::size_t i = 0; i < kLanes; ++i) {
    const bool live = active[i] != 0.0;
    const bool stop = at_goal[i] != 0.0;
    const bool stage_collided = s.stage_collided[i] != 0.0;
    const bool finite = s.finite[i] != 0.0;
    const bool taken = live & !stop & !stage_collided & finite & (s.hits[i] == 0.0);
    const double status = stop ? 3.0 : (stage_collided | finite) ? 1.0 : 2.0;
    take[i] = taken ? 1.0 : 0.0;
    b.status[i] = (live & !taken) ? status : b.status[i];
    b.least_clearance[i] =
        live ? std::min(b.least_clearance[i], field.least_clearance[i]) : b.least_clearance[i];
    active[i] = take[i];
  }
  for (std::size_t i = 0; i < kLanes; ++i) {
    const bool taken = take[i] != 0.0;
    const double u1 = s.control.first[i];
    const double u2 = s.control.second[i];
    const double bx = b.x[i] - gx;
    const double by = b.y[i] - gy;
    const double ax = s.next.x[i] - gx;
    const double ay = s.next.y[i] - gy;
    b.crossings[i] += taken ? ray_crossing(bx, by, ax, ay) : 0.0;
    const double dx = s.next.x[i] - b.x[i];
    const double dy = s.next.y[i] - b.y[i];
    const double length = std::sqrt(dx * dx + dy * dy);
    const double effort = (u1 * u1 + u2 * u2) * dt;
    const bool inside = distance_between(s.next.x[i], s.next.y[i], gx, gy) <= tolerance;
    const bool still = length <= still_length;
    b.time_near[i] += (taken & (field.least_clearance[i] < safety)) ? dt : 0.0;
    b.path_length[i] += taken ? length : 0.0;
    b.still_from[i] = (taken & !still) ? step + 1.0 : b.still_from[i];
    b.still_steps[i] =
        taken ? ((still & !inside) ? b.still_steps[i] + 1.0 : 0.0) : b.still_steps[i];
    b.control_effort[i] += taken ? effort : 0.0;
    b.turn_effort[i] += taken ? turning * std::abs(u2) * dt : 0.0;
    b.first_inside[i] =
        (taken & inside & (b.first_inside[i] < 0.0)) ? step + 1.0 : b.first_inside[i];
    b.settled_from[i] = (taken & !inside) ? step + 2.0 : b.settled_from[i];
    b.steps[i] = taken ? step + 1.0 : b.steps[i];
    b.x[i] = taken ? s.next.x[i] : b.x[i];
    b.y[i] = taken ? s.next.y[i] : b.y[i];
    b.speed[i] = taken ? s.next.speed[i] : b.speed[i];
    b.heading[i] = taken ? s.next.heading[i] : b.heading[i];
  }
}

/// Ends the lanes whose run would escape a stall now, as simulation.cpp's watch_for_stall would
/// after step k, unless that was the last step: simulate() runs those starts instead.
void watch_for_stalls(const KernelProblem& problem, int k, Lanes& active, LaneBlock& b) {
  if (!problem.escapes || k + 1 >= problem.settings.steps) return;
  const auto window = static_cast<double>(window_steps(problem.settings));
  for (std::size_t i = 0; i < kLanes; ++i) {
    const bool escapes = (active[i] != 0.0) & (b.still_steps[i] >= window);
    b.needs_exact[i] = escapes ? 1.0 : b.needs_exact[i];
    active[i] = escapes ? 0.0 : active[i];
  }
}

/// Where the last outcome window closed: each lane's position, distance to the goal, path length
/// and winding then.
struct WindowAnchor {
  bool set = false;
  Lanes x{}, y{}, distance{}, path{}, winding{};

  /// Each lane's angle turned around the goal so far, rad.
  static double winding_of(const KernelProblem& problem, const LaneBlock& b, std::size_t i) {
    return unwrapped_angle(b.x[i] - problem.goal_x, b.y[i] - problem.goal_y, b.start_angle[i],
                           b.crossings[i]);
  }
};

void close_window(const KernelProblem& problem, int state_index, const Lanes& active,
                  WindowAnchor& anchor, LaneBlock& b) {
  const SimulationSettings& settings = problem.settings;
  const int window = window_steps(settings);
  for (std::size_t i = 0; i < kLanes; ++i) {
    if (active[i] == 0.0) continue;
    const double distance = distance_between(b.x[i], b.y[i], problem.goal_x, problem.goal_y);
    if (anchor.set) {
      const WindowMotion motion{
          .distance_before = anchor.distance[i],
          .distance_after = distance,
          .path = b.path_length[i] - anchor.path[i],
          .displacement = distance_between(b.x[i], b.y[i], anchor.x[i], anchor.y[i]),
          .winding = WindowAnchor::winding_of(problem, b, i) - anchor.winding[i]};
      if (moves_without_progress(motion, settings)) {
        if (b.oscillating_from[i] < 0.0) b.oscillating_from[i] = state_index - window;
      } else {
        b.oscillating_from[i] = -1.0;
      }
    }
    anchor.x[i] = b.x[i];
    anchor.y[i] = b.y[i];
    anchor.distance[i] = distance;
    anchor.path[i] = b.path_length[i];
    anchor.winding[i] = WindowAnchor::winding_of(problem, b, i);
  }
  anchor.set = true;
}

/// The lanes' state 0: a start inside a disc is a collision, a non-finite one a divergence.
void start_lanes(const KernelProblem& problem, LaneBlock& b, Lanes& active) {
  FieldAtLanes field;
  field_at_lanes(problem, b.x, b.y, field);
  const double tolerance = problem.settings.goal_tolerance;
  for (std::size_t i = 0; i < kLanes; ++i) {
    const bool finite = all_finite_bits(b.x[i], b.y[i], b.speed[i], b.heading[i]);
    const bool touching = field.touching[i] != 0.0;
    b.status[i] = !finite ? 2.0 : touching ? 1.0 : 0.0;
    active[i] = b.status[i] == 0.0 ? 1.0 : 0.0;
    const double distance = distance_between(b.x[i], b.y[i], problem.goal_x, problem.goal_y);
    b.steps[i] = 0.0;
    b.path_length[i] = 0.0;
    b.control_effort[i] = 0.0;
    b.turn_effort[i] = 0.0;
    b.crossings[i] = 0.0;
    b.start_angle[i] = std::atan2(b.y[i] - problem.goal_y, b.x[i] - problem.goal_x);
    b.least_clearance[i] = kInfinity;
    b.time_near[i] = 0.0;
    b.first_inside[i] = distance <= tolerance ? 0.0 : -1.0;
    b.settled_from[i] = distance <= tolerance ? 0.0 : 1.0;
    b.still_from[i] = 0.0;
    b.oscillating_from[i] = -1.0;
    b.still_steps[i] = 0.0;
    b.needs_exact[i] = 0.0;
  }
}

void finish_lanes(const KernelProblem& problem, LaneBlock& b) {
  FieldAtLanes field;
  field_at_lanes(problem, b.x, b.y, field);
  for (std::size_t i = 0; i < kLanes; ++i) {
    const double gx = field.gradient_x[i];
    const double gy = field.gradient_y[i];
    b.final_gradient_norm[i] = field.touching[i] != 0.0 ? kInfinity : std::sqrt(gx * gx + gy * gy);
    b.least_clearance[i] = std::min(b.least_clearance[i], field.least_clearance[i]);
    b.final_distance[i] = distance_between(b.x[i], b.y[i], problem.goal_x, problem.goal_y);
  }
}

}  // namespace

void APFIELD_KERNEL_NAME(const KernelProblem& problem, LaneBlock& block) {
  Lanes active{};
  start_lanes(problem, block, active);
  WindowAnchor anchor;
  if (closes_window(0, problem.settings)) close_window(problem, 0, active, anchor, block);
  StateAtLanes state;
  FieldAtLanes field;
  StepAtLanes step;
  for (int k = 0; k < problem.settings.steps; ++k) {
    if (std::none_of(active.begin(), active.end(), [](double a) { return a != 0.0; })) break;
    state.x = block.x;
    state.y = block.y;
    state.speed = block.speed;
    state.heading = block.heading;
    orient(problem, state);
    field_at_lanes(problem, state.x, state.y, field);
    command_at_lanes(problem, state, field, step.control);
    switch (problem.settings.integrator) {
      case Integrator::euler:
        euler_step(problem, state, step);
        break;
      case Integrator::rk4:
        rk4_step(problem, state, step);
        break;
    }
    if (problem.settings.max_step_fraction) {
      cap_step(*problem.settings.max_step_fraction, state, field, step);
    }
    check_step(problem, state, step);
    accept_step(problem, k, field, step, active, block);
    watch_for_stalls(problem, k, active, block);
    if (closes_window(k + 1, problem.settings)) {
      close_window(problem, k + 1, active, anchor, block);
    }
  }
  finish_lanes(problem, block);
}

}  // namespace apfield::detail
