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

/// The candidate next state of every lane and the control that leads there.
struct StepAtLanes {
  Lanes control_x, control_y, next_x, next_y, next_speed, next_heading, cos_heading, sin_heading,
      finite, hits;
};

void integrator_step(const KernelProblem& problem, const LaneBlock& b, const FieldAtLanes& field,
                     StepAtLanes& s) {
  const double dt = problem.settings.dt;
  for (std::size_t i = 0; i < kLanes; ++i) {
    s.control_x[i] = -field.gradient_x[i];
    s.control_y[i] = -field.gradient_y[i];
    s.next_x[i] = b.x[i] + dt * s.control_x[i];
    s.next_y[i] = b.y[i] + dt * s.control_y[i];
    s.next_speed[i] = b.speed[i];
    s.next_heading[i] = b.heading[i];
  }
}

void unicycle_step(const KernelProblem& problem, const LaneBlock& b, const FieldAtLanes& field,
                   StepAtLanes& s) {
  const double dt = problem.settings.dt;
  const double k1 = problem.speed_gain;
  const double k2 = problem.heading_gain;
  constexpr double pi = std::numbers::pi;
  for (std::size_t i = 0; i < kLanes; ++i) {
    const double rx = -field.gradient_x[i];
    const double ry = -field.gradient_y[i];
    const double reference_speed = std::sqrt(rx * rx + ry * ry);
    const double reference_heading = std::atan2(ry, rx);
    const double half_error = b.heading[i] / 2.0 - reference_heading / 2.0;
    const double wrapped = half_error - pi * std::nearbyint(half_error / pi);
    s.control_x[i] = -k1 * (b.speed[i] - reference_speed);
    s.control_y[i] = -k2 * wrapped;
  }
  // cos and sin in loops of their own: in one loop GCC fuses them into sincos, which has no
  // vector form, and the whole loop falls back to scalar code.
  for (std::size_t i = 0; i < kLanes; ++i) s.cos_heading[i] = std::cos(b.heading[i]);
  for (std::size_t i = 0; i < kLanes; ++i) s.sin_heading[i] = std::sin(b.heading[i]);
  for (std::size_t i = 0; i < kLanes; ++i) {
    s.next_x[i] = b.x[i] + dt * (b.speed[i] * s.cos_heading[i]);
    s.next_y[i] = b.y[i] + dt * (b.speed[i] * s.sin_heading[i]);
    s.next_speed[i] = b.speed[i] + dt * s.control_x[i];
    s.next_heading[i] = b.heading[i] + dt * s.control_y[i];
  }
}

void check_step(const KernelProblem& problem, StepAtLanes& s) {
  for (std::size_t i = 0; i < kLanes; ++i) {
    const bool finite = all_finite_bits(s.control_x[i], s.control_y[i], s.next_x[i], s.next_y[i],
                                        s.next_speed[i], s.next_heading[i]);
    s.finite[i] = finite ? 1.0 : 0.0;
    s.hits[i] = 0.0;
  }
  const std::size_t discs = problem.disc_x.size();
  for (std::size_t d = 0; d < discs; ++d) {
    const double cx = problem.disc_x[d];
    const double cy = problem.disc_y[d];
    const double r2 = problem.disc_radius[d] * problem.disc_radius[d];
    for (std::size_t i = 0; i < kLanes; ++i) {
      const double vx = s.next_x[i] - cx;
      const double vy = s.next_y[i] - cy;
      s.hits[i] = vx * vx + vy * vy <= r2 ? 1.0 : s.hits[i];
    }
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
    const bool finite = s.finite[i] != 0.0;
    const bool taken = live & !stop & finite & (s.hits[i] == 0.0);
    const double status = stop ? 3.0 : finite ? 1.0 : 2.0;
    take[i] = taken ? 1.0 : 0.0;
    b.status[i] = (live & !taken) ? status : b.status[i];
    b.least_clearance[i] =
        live ? std::min(b.least_clearance[i], field.least_clearance[i]) : b.least_clearance[i];
    active[i] = take[i];
  }
  for (std::size_t i = 0; i < kLanes; ++i) {
    const bool taken = take[i] != 0.0;
    const double bx = b.x[i] - gx;
    const double by = b.y[i] - gy;
    const double ax = s.next_x[i] - gx;
    const double ay = s.next_y[i] - gy;
    b.crossings[i] += taken ? ray_crossing(bx, by, ax, ay) : 0.0;
    const double dx = s.next_x[i] - b.x[i];
    const double dy = s.next_y[i] - b.y[i];
    const double length = std::sqrt(dx * dx + dy * dy);
    const double effort = (s.control_x[i] * s.control_x[i] + s.control_y[i] * s.control_y[i]) * dt;
    const bool inside = distance_between(s.next_x[i], s.next_y[i], gx, gy) <= tolerance;
    b.time_near[i] += (taken & (field.least_clearance[i] < safety)) ? dt : 0.0;
    b.path_length[i] += taken ? length : 0.0;
    b.still_from[i] = (taken & (length > still_length)) ? step + 1.0 : b.still_from[i];
    b.control_effort[i] += taken ? effort : 0.0;
    b.turn_effort[i] += taken ? turning * std::abs(s.control_y[i]) * dt : 0.0;
    b.first_inside[i] =
        (taken & inside & (b.first_inside[i] < 0.0)) ? step + 1.0 : b.first_inside[i];
    b.settled_from[i] = (taken & !inside) ? step + 2.0 : b.settled_from[i];
    b.steps[i] = taken ? step + 1.0 : b.steps[i];
    b.x[i] = taken ? s.next_x[i] : b.x[i];
    b.y[i] = taken ? s.next_y[i] : b.y[i];
    b.speed[i] = taken ? s.next_speed[i] : b.speed[i];
    b.heading[i] = taken ? s.next_heading[i] : b.heading[i];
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
  FieldAtLanes field;
  StepAtLanes step;
  for (int k = 0; k < problem.settings.steps; ++k) {
    if (std::none_of(active.begin(), active.end(), [](double a) { return a != 0.0; })) break;
    field_at_lanes(problem, block.x, block.y, field);
    if (problem.unicycle) {
      unicycle_step(problem, block, field, step);
    } else {
      integrator_step(problem, block, field, step);
    }
    check_step(problem, step);
    accept_step(problem, k, field, step, active, block);
    if (closes_window(k + 1, problem.settings)) {
      close_window(problem, k + 1, active, anchor, block);
    }
  }
  finish_lanes(problem, block);
}

}  // namespace apfield::detail
