// The batch kernel's body, compiled once per instruction set: batch_kernel_baseline.cpp and
// batch_kernel_avx2.cpp define APFIELD_KERNEL_NAME and include this file. Each loop over lanes is
// kept simple enough for GCC to vectorise, calling glibc's vector cos, sin and atan2 (libmvec).
// The formulas follow potential.cpp, robot.cpp and simulation.cpp operation for operation; only
// the compiler's fast-math reassociation tells the two apart, in the last bits.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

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

/// The discs that the clearances and the terms of finite range look at this step, in ascending
/// order of their index in the problem, gathered into arrays of their own.
struct NearDiscs {
  std::vector<std::uint32_t> index;
  std::vector<double> x, y, radius;

  /// The discs of `problem` that `index` lists, or all of them without `index`.
  void gather(const KernelProblem& problem, const std::vector<std::uint32_t>* listed) {
    if (listed) {
      index = *listed;
    } else {
      index.clear();
      for (std::size_t d = 0; d < problem.disc_x.size(); ++d) {
        index.push_back(static_cast<std::uint32_t>(d));
      }
    }
    x.resize(index.size());
    y.resize(index.size());
    radius.resize(index.size());
    for (std::size_t d = 0; d < index.size(); ++d) {
      x[d] = problem.disc_x[index[d]];
      y[d] = problem.disc_y[index[d]];
      radius[d] = problem.disc_radius[index[d]];
    }
  }
};

/// Each lane's sense round each near disc on its current encounter, for one vortex term: +1
/// clockwise, -1 counterclockwise, 0 none chosen (simulation.cpp's FieldMemory). `discs` lists
/// the discs of the encounters in ascending order, `senses` holds their lanes: a disc that is not
/// near any lane has no sense chosen on any.
struct VortexMemory {
  std::vector<std::uint32_t> discs;
  std::vector<std::array<std::int8_t, kLanes>> senses;
};

/// grad U, the least clearance and whether the point touches a disc (or, with a navigation
/// function, lies outside its bound: U is infinite there too), at every lane's position.
struct FieldAtLanes {
  Lanes gradient_x, gradient_y, least_clearance, touching;
};

/// The clearance of every lane to every near disc: the least of them, and whether one is touched.
void clearances_at_lanes(const NearDiscs& near, const Lanes& x, const Lanes& y, FieldAtLanes& out) {
  for (std::size_t i = 0; i < kLanes; ++i) {
    out.least_clearance[i] = kInfinity;
    out.touching[i] = 0.0;
  }
  for (std::size_t d = 0; d < near.index.size(); ++d) {
    const double cx = near.x[d];
    const double cy = near.y[d];
    const double r = near.radius[d];
    for (std::size_t i = 0; i < kLanes; ++i) {
      const double vx = x[i] - cx;
      const double vy = y[i] - cy;
      const double squared = vx * vx + vy * vy;
      out.least_clearance[i] = std::min(out.least_clearance[i], std::sqrt(squared) - r);
      out.touching[i] = squared <= r * r ? 1.0 : out.touching[i];
    }
  }
}

/// The box round the lanes of `lanes` (nonzero), or an empty (NaN) box when there are none.
Box lanes_box(const Lanes& x, const Lanes& y, const Lanes& lanes) {
  double x_min = kInfinity, y_min = kInfinity, x_max = -kInfinity, y_max = -kInfinity;
  for (std::size_t i = 0; i < kLanes; ++i) {
    const bool in = lanes[i] != 0.0;
    x_min = in & (x[i] < x_min) ? x[i] : x_min;
    y_min = in & (y[i] < y_min) ? y[i] : y_min;
    x_max = in & (x[i] > x_max) ? x[i] : x_max;
    y_max = in & (y[i] > y_max) ? y[i] : y_max;
  }
  if (!(x_min <= x_max && y_min <= y_max)) {
    const double none = std::numeric_limits<double>::quiet_NaN();
    return {.x_min = none, .y_min = none, .x_max = none, .y_max = none};
  }
  return {.x_min = x_min, .y_min = y_min, .x_max = x_max, .y_max = y_max};
}

/// Gathers into `near` the discs that may be within `reach` of the lanes of `lanes`; every disc
/// without an index. Lanes close together ask the index once, for the box round them all; lanes
/// spread wide (some flung far off by a steep field) ask once each, or the box would hold most
/// of the discs.
void gather_near(const KernelProblem& problem, const Lanes& x, const Lanes& y, const Lanes& lanes,
                 double reach, std::vector<std::uint32_t>& scratch, NearDiscs& near) {
  if (!problem.index) {
    if (near.index.size() != problem.disc_x.size()) near.gather(problem, nullptr);
    return;
  }
  const ObstacleIndex& index = *problem.index;
  const Box box = lanes_box(x, y, lanes);
  if (index.cells_near(box, reach) <= kLanes) {
    index.near(box, reach, scratch);
  } else {
    std::vector<std::uint32_t>& lane_discs = near.index;  // refilled by gather() below
    scratch.clear();
    for (std::size_t i = 0; i < kLanes; ++i) {
      if (lanes[i] == 0.0) continue;
      index.near(Vec2{x[i], y[i]}, reach, lane_discs);
      scratch.insert(scratch.end(), lane_discs.begin(), lane_discs.end());
    }
    std::sort(scratch.begin(), scratch.end());
    scratch.erase(std::unique(scratch.begin(), scratch.end()), scratch.end());
  }
  near.gather(problem, &scratch);
}

/// Gathers into `near` every disc that the field at the lanes of `lanes` (nonzero) needs: those
/// within the reach of the terms of finite range, and those that can be the least clearance where
/// it still counts: below the lane's `least` clearance so far or below the safety distance. A disc
/// left out is farther than all of that from every lane, so it changes no sum and no least
/// clearance that is kept. Where `least` is infinite (a lane's first state) the reach doubles
/// until each such lane has a disc within it. Returns the reach gathered.
double gather_field_discs(const KernelProblem& problem, const Lanes& x, const Lanes& y,
                          const Lanes& lanes, const Lanes& least,
                          std::vector<std::uint32_t>& scratch, NearDiscs& near) {
  double needed = 0.0;
  for (std::size_t i = 0; i < kLanes; ++i) {
    needed = (lanes[i] != 0.0) & (least[i] > needed) ? least[i] : needed;
  }
  double reach = std::max(problem.finite_reach, problem.settings.safety_distance);
  if (needed < kInfinity) reach = std::max(reach, needed);
  for (;;) {
    gather_near(problem, x, y, lanes, reach, scratch, near);
    if (needed < kInfinity || near.index.size() == problem.disc_x.size()) return reach;
    FieldAtLanes field;
    clearances_at_lanes(near, x, y, field);
    bool resolved = true;
    for (std::size_t i = 0; i < kLanes; ++i) {
      resolved = resolved &
                 !((lanes[i] != 0.0) & (least[i] > reach) & !(field.least_clearance[i] <= reach));
    }
    if (resolved) return reach;
    reach = 2.0 * reach + 1.0;
  }
}

/// The sense a vortex sends a robot at (x, y) round the disc at (cx, cy) when none is recorded,
/// as vortex_sense() chooses it.
inline double side_sense(const KernelProblem& problem, double cx, double cy, double x, double y) {
  const double to_goal_x = problem.goal_x - cx;
  const double to_goal_y = problem.goal_y - cy;
  return to_goal_x * (y - cy) - to_goal_y * (x - cx) >= 0.0 ? 1.0 : -1.0;
}

void add_inverse(const KernelProblem& problem, const KernelTerm& term, const Lanes& x,
                 const Lanes& y, FieldAtLanes& out) {
  Lanes sum_x{}, sum_y{};
  const std::size_t discs = problem.disc_x.size();
  for (std::size_t d = 0; d < discs; ++d) {
    const double cx = problem.disc_x[d];
    const double cy = problem.disc_y[d];
    const double r = problem.disc_radius[d];
    for (std::size_t i = 0; i < kLanes; ++i) {
      const double vx = x[i] - cx;
      const double vy = y[i] - cy;
      const double n = std::sqrt(vx * vx + vy * vy);
      // The rim offset is (v/n)(n - r), of length n - r, so -offset/|offset|^3 is
      // -v / (n (n - r)^2): one square root and one division where potential.cpp, which follows
      // the lab's order of operations, takes two and four.
      const double clearance = n - r;
      const double scale = 1.0 / (n * clearance * clearance);
      sum_x[i] += -vx * scale;
      sum_y[i] += -vy * scale;
    }
  }
  for (std::size_t i = 0; i < kLanes; ++i) {
    out.gradient_x[i] += term.weight * sum_x[i];
    out.gradient_y[i] += term.weight * sum_y[i];
  }
}

/// Khatib's FIRAS round every near disc, each times the lane's `factor`, plus its value times
/// `factor_x`, `factor_y` (the factor's gradient): Khatib's own with 1 and 0, Ge and Cui's with
/// |p - g|^n.
void add_firas(const NearDiscs& near, const KernelTerm& term, const Lanes& x, const Lanes& y,
               const Lanes& factor, const Lanes& factor_x, const Lanes& factor_y,
               FieldAtLanes& out) {
  const double eta = term.weight;
  const double influence = term.influence;
  for (std::size_t d = 0; d < near.index.size(); ++d) {
    const double cx = near.x[d];
    const double cy = near.y[d];
    const double r = near.radius[d];
    for (std::size_t i = 0; i < kLanes; ++i) {
      const double vx = x[i] - cx;
      const double vy = y[i] - cy;
      const double n = std::sqrt(vx * vx + vy * vy);
      const double rho = n - r;
      const double excess = 1.0 / rho - 1.0 / influence;
      const double firas = 0.5 * eta * excess * excess;
      const double slope = -eta * excess / (rho * rho);
      const bool within = rho <= influence;
      out.gradient_x[i] += within ? slope * (vx / n) * factor[i] + firas * factor_x[i] : 0.0;
      out.gradient_y[i] += within ? slope * (vy / n) * factor[i] + firas * factor_y[i] : 0.0;
    }
  }
}

void add_khatib(const NearDiscs& near, const KernelTerm& term, const Lanes& x, const Lanes& y,
                FieldAtLanes& out) {
  Lanes one, zero;
  one.fill(1.0);
  zero.fill(0.0);
  add_firas(near, term, x, y, one, zero, zero, out);
}

void add_ge_cui(const KernelProblem& problem, const NearDiscs& near, const KernelTerm& term,
                const Lanes& x, const Lanes& y, FieldAtLanes& out) {
  const double n = term.exponent;
  Lanes factor, factor_x, factor_y;
  for (std::size_t i = 0; i < kLanes; ++i) {
    const double dx = x[i] - problem.goal_x;
    const double dy = y[i] - problem.goal_y;
    const double distance = std::sqrt(dx * dx + dy * dy);
    factor[i] = std::pow(distance, n);
    // d/dp |p - g|^n = n |p - g|^(n - 2) (p - g), taken as zero at the goal (potential.cpp).
    const double slope = n * std::pow(distance, n - 2.0);
    factor_x[i] = distance > 0.0 ? slope * dx : 0.0;
    factor_y[i] = distance > 0.0 ? slope * dy : 0.0;
  }
  add_firas(near, term, x, y, factor, factor_x, factor_y, out);
}

/// FIRAS's gradient round every near disc turned by 90 degrees, in the lane's recorded sense or,
/// with none (or without `memory`), the sense of the side of the line to the goal it is on.
void add_vortex(const KernelProblem& problem, const NearDiscs& near, const VortexMemory* memory,
                const KernelTerm& term, const Lanes& x, const Lanes& y, FieldAtLanes& out) {
  const double eta = term.weight;
  const double influence = term.influence;
  std::array<std::int8_t, kLanes> none{};
  for (std::size_t d = 0; d < near.index.size(); ++d) {
    const double cx = near.x[d];
    const double cy = near.y[d];
    const double r = near.radius[d];
    const std::array<std::int8_t, kLanes>& recorded = memory ? memory->senses[d] : none;
    for (std::size_t i = 0; i < kLanes; ++i) {
      const double vx = x[i] - cx;
      const double vy = y[i] - cy;
      const double n = std::sqrt(vx * vx + vy * vy);
      const double rho = n - r;
      const double excess = 1.0 / rho - 1.0 / influence;
      const double slope = -eta * excess / (rho * rho);
      const double firas_x = slope * (vx / n);
      const double firas_y = slope * (vy / n);
      const double sense = recorded[i] != 0 ? static_cast<double>(recorded[i])
                                            : side_sense(problem, cx, cy, x[i], y[i]);
      // The gradient turned by -90 degrees sends the robot (along minus it) clockwise.
      const bool within = rho <= influence;
      out.gradient_x[i] += within ? sense * firas_y : 0.0;
      out.gradient_y[i] += within ? -sense * firas_x : 0.0;
    }
  }
}

/// Rimon and Koditschek's navigation function over every disc; a lane outside the bound touches.
void add_navigation(const KernelProblem& problem, const KernelTerm& term, const Lanes& x,
                    const Lanes& y, FieldAtLanes& out) {
  Lanes beta, beta_x, beta_y;
  for (std::size_t i = 0; i < kLanes; ++i) {
    const double bx = x[i] - term.bound_x;
    const double by = y[i] - term.bound_y;
    beta[i] = term.bound_radius * term.bound_radius - (bx * bx + by * by);
    beta_x[i] = -2.0 * bx;
    beta_y[i] = -2.0 * by;
    out.touching[i] = beta[i] <= 0.0 ? 1.0 : out.touching[i];
  }
  const std::size_t discs = problem.disc_x.size();
  for (std::size_t d = 0; d < discs; ++d) {
    const double cx = problem.disc_x[d];
    const double cy = problem.disc_y[d];
    const double r = problem.disc_radius[d];
    for (std::size_t i = 0; i < kLanes; ++i) {
      // beta and its gradient as a running product: (f g)' = f' g + f g'.
      const double vx = x[i] - cx;
      const double vy = y[i] - cy;
      const double beta_i = (vx * vx + vy * vy) - r * r;
      beta_x[i] = beta_x[i] * beta_i + beta[i] * (2.0 * vx);
      beta_y[i] = beta_y[i] * beta_i + beta[i] * (2.0 * vy);
      beta[i] *= beta_i;
    }
  }
  const double k = term.exponent;
  // gamma^(k - 1) is gamma^k / gamma, one power fewer per lane; at the goal it is what std::pow
  // gives.
  const double slope_at_goal = k * std::pow(0.0, k - 1.0);
  for (std::size_t i = 0; i < kLanes; ++i) {
    const double dx = x[i] - problem.goal_x;
    const double dy = y[i] - problem.goal_y;
    const double gamma = dx * dx + dy * dy;
    const double gamma_k = std::pow(gamma, k);
    const double s = gamma_k + beta[i];
    const double root = std::pow(s, 1.0 / k);
    const double gamma_slope = gamma > 0.0 ? k * (gamma_k / gamma) : slope_at_goal;
    const double phi = gamma / root;
    const double s_x = gamma_slope * (2.0 * dx) + beta_x[i];
    const double s_y = gamma_slope * (2.0 * dy) + beta_y[i];
    out.gradient_x[i] += (2.0 * dx) / root - phi / (k * s) * s_x;
    out.gradient_y[i] += (2.0 * dy) / root - phi / (k * s) * s_y;
  }
}

/// grad U at every lane's position (x, y), which may be any point (a Runge-Kutta stage, an offset
/// point), as a robot feels it with the vortices' senses `memories` recorded for `near` (see
/// record_vortex_senses), or as a field sampled without memory when `memories` is null.
void field_at_lanes(const KernelProblem& problem, const NearDiscs& near,
                    const std::vector<VortexMemory>* memories, const Lanes& x, const Lanes& y,
                    FieldAtLanes& out) {
  clearances_at_lanes(near, x, y, out);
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
      case KernelTerm::Kind::hybrid:
        for (std::size_t i = 0; i < kLanes; ++i) {
          const double dx = x[i] - problem.goal_x;
          const double dy = y[i] - problem.goal_y;
          const double distance = std::sqrt(dx * dx + dy * dy);
          const bool quadratic = distance <= term.threshold;
          const double far = term.threshold * w;
          out.gradient_x[i] += quadratic ? w * dx : far * (dx / distance);
          out.gradient_y[i] += quadratic ? w * dy : far * (dy / distance);
        }
        break;
      case KernelTerm::Kind::inverse:
        add_inverse(problem, term, x, y, out);
        break;
      case KernelTerm::Kind::khatib:
        add_khatib(near, term, x, y, out);
        break;
      case KernelTerm::Kind::ge_cui:
        add_ge_cui(problem, near, term, x, y, out);
        break;
      case KernelTerm::Kind::vortex:
        add_vortex(problem, near, memories ? &(*memories)[term.vortex] : nullptr, term, x, y, out);
        break;
      case KernelTerm::Kind::navigation:
        add_navigation(problem, term, x, y, out);
        break;
    }
  }
}

/// Fixes each vortex's sense round each near disc on every lane that comes within its influence,
/// and frees it on the lanes that leave (Integration::record_vortex_senses in simulation.cpp): a
/// disc that is not near any more is left by every lane. Afterwards `memories` follows `near`.
void record_vortex_senses(const KernelProblem& problem, const NearDiscs& near, const Lanes& x,
                          const Lanes& y, std::vector<VortexMemory>& memories) {
  for (const KernelTerm& term : problem.terms) {
    if (term.kind != KernelTerm::Kind::vortex) continue;
    VortexMemory& memory = memories[term.vortex];
    std::vector<std::array<std::int8_t, kLanes>> senses(near.index.size());
    std::size_t old = 0;
    for (std::size_t d = 0; d < near.index.size(); ++d) {
      while (old < memory.discs.size() && memory.discs[old] < near.index[d]) ++old;
      const bool known = old < memory.discs.size() && memory.discs[old] == near.index[d];
      std::array<std::int8_t, kLanes> lanes{};
      if (known) lanes = memory.senses[old];
      for (std::size_t i = 0; i < kLanes; ++i) {
        const double vx = x[i] - near.x[d];
        const double vy = y[i] - near.y[d];
        const bool leaves = std::sqrt(vx * vx + vy * vy) - near.radius[d] > term.influence;
        const auto side =
            static_cast<std::int8_t>(side_sense(problem, near.x[d], near.y[d], x[i], y[i]));
        lanes[i] = leaves ? std::int8_t{0} : lanes[i] != 0 ? lanes[i] : side;
      }
      senses[d] = lanes;
    }
    memory.discs = near.index;
    memory.senses = std::move(senses);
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

void check_step(const NearDiscs& reachable, StepAtLanes& s) {
  for (std::size_t i = 0; i < kLanes; ++i) {
    const bool finite = all_finite_bits(s.control_x[i], s.control_y[i], s.next_x[i], s.next_y[i],
                                        s.next_speed[i], s.next_heading[i]);
    s.finite[i] = finite ? 1.0 : 0.0;
    s.hits[i] = 0.0;
  }
  for (std::size_t d = 0; d < reachable.index.size(); ++d) {
    const double cx = reachable.x[d];
    const double cy = reachable.y[d];
    const double r2 = reachable.radius[d] * reachable.radius[d];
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
    // Where U is infinite (outside a navigation function's bound) there is no command.
    const bool refused = field.touching[i] != 0.0;
    const bool taken = live & !stop & !refused & finite & (s.hits[i] == 0.0);
    const double status = stop ? 3.0 : (refused | finite) ? 1.0 : 2.0;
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
void start_lanes(const KernelProblem& problem, const NearDiscs& near, LaneBlock& b, Lanes& active) {
  FieldAtLanes field;
  clearances_at_lanes(near, b.x, b.y, field);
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

void finish_lanes(const KernelProblem& problem, const NearDiscs& near, LaneBlock& b) {
  FieldAtLanes field;
  field_at_lanes(problem, near, nullptr, b.x, b.y, field);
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
  NearDiscs near;       // the discs the field at the lanes needs
  NearDiscs reachable;  // the discs the lanes' next states may touch
  std::vector<std::uint32_t> scratch;
  std::vector<VortexMemory> memories(problem.vortices);
  Lanes every;
  every.fill(1.0);
  gather_near(problem, block.x, block.y, every, 0.0, scratch, near);
  Lanes active{};
  start_lanes(problem, near, block, active);
  WindowAnchor anchor;
  if (closes_window(0, problem.settings)) close_window(problem, 0, active, anchor, block);
  FieldAtLanes field;
  StepAtLanes step;
  for (int k = 0; k < problem.settings.steps; ++k) {
    if (std::none_of(active.begin(), active.end(), [](double a) { return a != 0.0; })) break;
    const double reach =
        gather_field_discs(problem, block.x, block.y, active, block.least_clearance, scratch, near);
    record_vortex_senses(problem, near, block.x, block.y, memories);
    field_at_lanes(problem, near, &memories, block.x, block.y, field);
    if (problem.unicycle) {
      unicycle_step(problem, block, field, step);
    } else {
      integrator_step(problem, block, field, step);
    }
    // A disc that a next state touches is at most a step from the lane, so when every step is
    // well within the reach gathered, the field's discs are enough.
    double longest = 0.0;
    for (std::size_t i = 0; i < kLanes; ++i) {
      const double dx = step.next_x[i] - block.x[i];
      const double dy = step.next_y[i] - block.y[i];
      const double length = std::sqrt(dx * dx + dy * dy);
      longest = (active[i] != 0.0) & (length > longest) ? length : longest;
    }
    if (longest < 0.5 * reach) {
      check_step(near, step);
    } else {
      gather_near(problem, step.next_x, step.next_y, active, 0.0, scratch, reachable);
      check_step(reachable, step);
    }
    accept_step(problem, k, field, step, active, block);
    if (closes_window(k + 1, problem.settings)) {
      close_window(problem, k + 1, active, anchor, block);
    }
  }
  gather_field_discs(problem, block.x, block.y, every, block.least_clearance, scratch, near);
  finish_lanes(problem, near, block);
}

}  // namespace apfield::detail
