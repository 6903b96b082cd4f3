#include "apfield/core/simulation.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <variant>
#include <vector>

#include "apfield/core/controller.h"
#include "apfield/core/outcome_detection.h"
#include "apfield/core/overloaded.h"
#include "apfield/core/swept_collision.h"

namespace apfield {
namespace {

double distance_to_goal(const SimulationInput& input, const RobotState& state) {
  return (state.position - input.field.environment.goal).norm();
}

/// Why a run stopped before its last step, if it did.
std::optional<Outcome> check_start(const SimulationInput& input, const ObstacleIndex& index) {
  if (!is_finite(input.start)) return Outcome::diverged;
  if (touches_any(input.field.environment, input.start.position, &index)) {
    return Outcome::collided;
  }
  return std::nullopt;
}

/// True when the segment from a to b passes through or touches any of the discs `index` holds
/// (grown by the robot's radius): only those within reach of the segment's box can. `near` is
/// scratch.
bool segment_touches_any_disc(const ObstacleIndex& index, const Vec2& a, const Vec2& b,
                              std::vector<std::uint32_t>& near) {
  const std::span<const Disc> obstacles = index.discs();
  const Vec2 along = b - a;
  const double length_squared = along.squaredNorm();
  index.near(Box{.x_min = std::min(a.x(), b.x()),
                 .y_min = std::min(a.y(), b.y()),
                 .x_max = std::max(a.x(), b.x()),
                 .y_max = std::max(a.y(), b.y())},
             0.0, near);
  return std::any_of(near.begin(), near.end(), [&](std::uint32_t i) {
    const Disc& disc = obstacles[i];
    const double t = length_squared > 0.0
                         ? std::clamp((disc.center - a).dot(along) / length_squared, 0.0, 1.0)
                         : 0.0;
    return touches(disc, a + t * along);
  });
}

/// True when a robot whose centre moves from a to b touches an obstacle of `environment` on the
/// way: a disc `index` holds, a polygon or the map (swept_collision.h).
bool segment_touches_any(const Environment& environment, const ObstacleIndex& index, const Vec2& a,
                         const Vec2& b, std::vector<std::uint32_t>& near) {
  const double r = environment.robot_radius;
  const auto touches_polygon = [&](const Polygon& polygon) {
    return segment_touches(polygon, a, b, r);
  };
  return segment_touches_any_disc(index, a, b, near) ||
         std::any_of(environment.polygons.begin(), environment.polygons.end(), touches_polygon) ||
         (environment.map && segment_touches(*environment.map, a, b, r));
}

/// The classic RK4 step: the controller is evaluated at the four stages, so the step follows the
/// closed loop. Empty when a stage lands inside an obstacle.
std::optional<RobotState> rk4_step(const Robot& robot, const PotentialField& field,
                                   const FieldMemory& memory, const RobotState& state,
                                   const Control& first, double dt) {
  const StateRate k1 = rate(robot, state, first);
  auto stage = [&](const RobotState& at) -> std::optional<StateRate> {
    const std::optional<Control> u = command(robot, at, field, memory);
    if (!u) return std::nullopt;
    return rate(robot, at, *u);
  };
  const auto k2 = stage(advance(state, k1, dt / 2));
  if (!k2) return std::nullopt;
  const auto k3 = stage(advance(state, *k2, dt / 2));
  if (!k3) return std::nullopt;
  const auto k4 = stage(advance(state, *k3, dt));
  if (!k4) return std::nullopt;
  const StateRate mean{
      .velocity = (k1.velocity + 2.0 * k2->velocity + 2.0 * k3->velocity + k4->velocity) / 6.0,
      .acceleration =
          (k1.acceleration + 2.0 * k2->acceleration + 2.0 * k3->acceleration + k4->acceleration) /
          6.0,
      .turn_rate =
          (k1.turn_rate + 2.0 * k2->turn_rate + 2.0 * k3->turn_rate + k4->turn_rate) / 6.0};
  return advance(state, mean, dt);
}

/// The step's displacement shortened to at most `fraction` of the clearance it starts from.
RobotState capped(const Environment& environment, const ObstacleIndex& index,
                  const RobotState& from, RobotState to, double fraction) {
  const Vec2 displacement = to.position - from.position;
  const double allowed = fraction * least_clearance(environment, from.position, &index);
  if (displacement.norm() > allowed) {
    to.position = from.position + displacement * (allowed / displacement.norm());
  }
  return to;
}

/// Runs the steps of one simulation, with its escapes from stalls.
class Integration {
 public:
  Integration(const SimulationInput& input, const ObstacleIndex& index)
      : input_(input),
        settings_(input.settings),
        environment_(input.field.environment),
        index_(index),
        random_(input.settings.escape.seed) {
    memory_.index = &index;
  }

  /// Runs the steps into `trajectory`; returns the outcome when a step was refused.
  std::optional<Outcome> run(Trajectory& trajectory) {
    for (int k = 0; k < settings_.steps; ++k) {
      const RobotState& current = trajectory.states.back();
      if (settings_.stop_at_goal && distance_to_goal(input_, current) <= settings_.goal_tolerance) {
        return std::nullopt;
      }
      record_vortex_senses(current.position);
      std::optional<Control> command_here =
          walking_ > 0 ? walk_command(current) : command(input_.robot, current, field(), memory_);
      if (!command_here) return Outcome::collided;
      std::optional<RobotState> next = step(input_.robot, current, *command_here, settings_.dt);
      if (settings_.integrator == Integrator::rk4 && walking_ == 0) {
        next = rk4_step(input_.robot, field(), memory_, current, *command_here, settings_.dt);
        if (!next) return Outcome::collided;
      }
      if (settings_.max_step_fraction) {
        *next = capped(environment_, index_, current, *next, *settings_.max_step_fraction);
      }
      if (!command_here->allFinite() || !is_finite(*next)) return Outcome::diverged;
      const bool hits = settings_.collision == CollisionCheck::swept
                            ? segment_touches_any(environment_, index_, current.position,
                                                  next->position, near_segment_)
                            : touches_any(environment_, next->position, &index_);
      if (hits && walking_ > 0) {
        // A random step into an obstacle is not taken (Barraquand and Latombe check every random
        // motion): the robot waits this step out and draws a new direction.
        walk_step_ = 0;
        *next = current;
        next->speed = 0.0;
      } else if (hits) {
        return Outcome::collided;
      }
      trajectory.controls.push_back(*command_here);
      trajectory.states.push_back(*next);
      watch_for_stall(k + 1, current, trajectory.states.back());
    }
    return std::nullopt;
  }

  std::vector<Escape> escapes() && { return std::move(escapes_); }

 private:
  /// Fixes each vortex's sense round an obstacle when the robot comes within its influence, and
  /// frees it when the robot leaves: one sense per encounter. Only the discs near the robot (and
  /// the virtual ones, which the index does not hold) are looked at: a sense is only ever set on
  /// a disc that was near at the last step, and freed once it is not. Polygons and the map are
  /// looked at every step.
  void record_vortex_senses(const Vec2& p) {
    const PotentialField& followed = field();
    const Environment& environment = followed.environment;
    memory_.vortex_senses.resize(followed.terms.size());
    near_vortex_.resize(followed.terms.size());
    for (std::size_t t = 0; t < followed.terms.size(); ++t) {
      const auto* vortex = std::get_if<VortexTerm>(&followed.terms[t]);
      if (!vortex) continue;
      std::vector<int>& senses = memory_.vortex_senses[t];
      senses.resize(
          environment.obstacles.size() + environment.polygons.size() + (environment.map ? 1 : 0),
          0);
      std::vector<std::uint32_t>& near = near_vortex_[t];
      const std::vector<std::uint32_t> before = std::move(near);
      index_.near(p, vortex->influence, near);
      for (std::size_t i = index_.size(); i < environment.obstacles.size(); ++i) {
        near.push_back(static_cast<std::uint32_t>(i));
      }
      for (const std::uint32_t i : before) {
        if (!std::binary_search(near.begin(), near.end(), i)) senses[i] = 0;
      }
      for (const std::uint32_t i : near) {
        const Disc disc = grown(environment.obstacles[i], environment.robot_radius);
        if (clearance(disc, p) > vortex->influence) {
          senses[i] = 0;
        } else if (senses[i] == 0) {
          senses[i] = vortex_sense(disc, environment.goal, p);
        }
      }
      record_polygon_and_map_senses(environment, vortex->influence, p, senses);
    }
  }

  /// The same for the polygons and the map, numbered after the discs, the sense taken from the
  /// nearest point as the potential takes it (potential.h).
  static void record_polygon_and_map_senses(const Environment& environment, double influence,
                                            const Vec2& p, std::vector<int>& senses) {
    std::size_t i = environment.obstacles.size();
    const auto record = [&](const Vec2& nearest, double distance) {
      if (distance - environment.robot_radius > influence) {
        senses[i] = 0;
      } else if (senses[i] == 0) {
        senses[i] = vortex_sense(nearest, environment.goal, p);
      }
      ++i;
    };
    for (const Polygon& polygon : environment.polygons) {
      const Vec2 nearest = nearest_boundary_point(polygon, p);
      record(nearest, (p - nearest).norm());
    }
    if (!environment.map) return;
    if (const std::optional<NearestOccupied> nearest = environment.map->distances.nearest(p)) {
      record(nearest->point, nearest->clearance);
    }
  }

  /// Counts the still steps away from the goal; after a window of them, escapes if it may.
  void watch_for_stall(int k, const RobotState& before, const RobotState& after) {
    if (walking_ > 0) {
      --walking_;
      return;
    }
    const bool still = is_still((after.position - before.position).norm(), settings_);
    const bool away = distance_to_goal(input_, after) > settings_.goal_tolerance;
    still_steps_ = still && away ? still_steps_ + 1 : 0;
    const EscapeSettings& escape = settings_.escape;
    if (escape.method == EscapeMethod::none || still_steps_ < window_steps(settings_) ||
        static_cast<int>(escapes_.size()) >= escape.max_escapes) {
      return;
    }
    escapes_.push_back({k, after.position});
    still_steps_ = 0;
    if (escape.method == EscapeMethod::random_walk) {
      // Each walk lasts twice as long as the one before, as in Barraquand and Latombe's planner:
      // a deep trap needs a long walk, a shallow one no more than a short one.
      const double duration =
          escape.duration * std::ldexp(1.0, static_cast<int>(escapes_.size()) - 1);
      walking_ = std::max(1, static_cast<int>(std::lround(duration / settings_.dt)));
      walk_step_ = 0;
      return;
    }
    // A repulsive point beside the minimum, to the left of the way to the goal: it lifts the
    // minimum and pushes the robot sideways, off the line of symmetry that held it, so that it
    // goes round the trap on the right. It repels but is not solid.
    const Vec2 to_goal = (input_.field.environment.goal - after.position).normalized();
    const Vec2 left{-to_goal.y(), to_goal.x()};
    if (!with_virtual_obstacles_) with_virtual_obstacles_ = input_.field;
    std::vector<Disc>& discs = with_virtual_obstacles_->environment.obstacles;
    // The point repels the robot's centre, not its rim (it lies within a robot wider than the
    // offset): its radius is minus the robot's, so that grown by the robot's radius, as every
    // disc of the field is, it is the point itself.
    discs.push_back({after.position + escape.offset * left, -environment_.robot_radius});
    // It is numbered after the discs, before the polygons and the map, whose senses move up one.
    for (std::vector<int>& senses : memory_.vortex_senses) {
      if (!senses.empty()) senses.insert(senses.begin() + std::ssize(discs) - 1, 0);
    }
  }

  /// The field the robot follows: the scenario's, with the virtual obstacles once there are any.
  const PotentialField& field() const {
    return with_virtual_obstacles_ ? *with_virtual_obstacles_ : input_.field;
  }

  /// A walk step: a heading drawn afresh every half second, at the walk's speed.
  std::optional<Control> walk_command(const RobotState& state) {
    const int redraw = std::max(1, static_cast<int>(std::lround(0.5 / settings_.dt)));
    if (walk_step_++ % redraw == 0) {
      // The top 53 bits as a fraction of a turn: std::mt19937_64's output is the same everywhere,
      // unlike the standard distributions'.
      walk_heading_ = 2.0 * std::numbers::pi * static_cast<double>(random_() >> 11) * 0x1p-53;
    }
    const double speed = settings_.escape.speed;
    return std::visit(
        overloaded{
            [&](const IntegratorRobot&) {
              return Control{speed * std::cos(walk_heading_), speed * std::sin(walk_heading_)};
            },
            [&](const UnicycleRobot& unicycle) {
              return Control{
                  -unicycle.speed_gain * (state.speed - speed),
                  -unicycle.heading_gain * half_heading_error(state.heading, walk_heading_)};
            },
        },
        input_.robot);
  }

  const SimulationInput& input_;
  const SimulationSettings& settings_;
  const Environment& environment_;  ///< the real obstacles, for collisions
  const ObstacleIndex& index_;      ///< the real discs, grown by the robot's radius, bucketed
  /// the field followed once a virtual obstacle is added: a copy of the scenario's, made then
  std::optional<PotentialField> with_virtual_obstacles_;
  FieldMemory memory_;                       ///< the vortices' senses on this encounter
  std::vector<std::uint32_t> near_segment_;  ///< scratch for swept collision checks
  /// per term, for vortices: the obstacles near the robot at the last step, ascending
  std::vector<std::vector<std::uint32_t>> near_vortex_;
  std::mt19937_64 random_;
  std::vector<Escape> escapes_;
  int still_steps_ = 0;
  int walking_ = 0;
  int walk_step_ = 0;
  double walk_heading_ = 0.0;
};

/// Walks a finished trajectory once, gathering its metrics and the evidence for its outcome.
class RunMeasurer {
 public:
  RunMeasurer(const SimulationInput& input, const ObstacleIndex& index, ClearanceDetail detail)
      : input_(input),
        settings_(input.settings),
        environment_(input.field.environment),
        index_(index),
        detail_(detail),
        goal_(input.field.environment.goal) {}

  SimulationResult measure(Trajectory trajectory, std::optional<Outcome> stopped) {
    SimulationResult result;
    RunMetrics& m = result.metrics;
    const std::vector<RobotState>& states = trajectory.states;
    m.steps = static_cast<int>(trajectory.controls.size());
    m.duration = m.steps * settings_.dt;
    observe_clearances(states, m);
    OutcomeEvidence evidence{.stopped = stopped, .steps = m.steps};
    const Vec2 start_offset = states.front().position - goal_;
    start_angle_ = std::atan2(start_offset.y(), start_offset.x());
    for (int k = 0; k <= m.steps; ++k) {
      const Vec2& p = states[static_cast<std::size_t>(k)].position;
      const double distance = (p - goal_).norm();
      if (distance <= settings_.goal_tolerance) {
        if (!m.time_to_reach) m.time_to_reach = k * settings_.dt;
      } else {
        evidence.settled_from = k + 1;
      }
      if (k > 0) observe_step(trajectory, k, m, evidence);
      if (k < m.steps && near_obstacles(p)) m.time_near_obstacles += settings_.dt;
      if (closes_window(k, settings_)) close_window(k, p, distance, m.path_length, evidence);
    }
    const RobotState& last = states.back();
    m.final_distance = (last.position - goal_).norm();
    const std::optional<Vec2> final_gradient =
        gradient(input_.field, last.position, {.index = &index_});
    m.final_gradient_norm =
        final_gradient ? final_gradient->norm() : std::numeric_limits<double>::infinity();
    const double straight = (states.front().position - goal_).norm();
    if (straight > 0.0) m.path_ratio = m.path_length / straight;
    const Vec2 offset = last.position - goal_;
    m.revolutions = std::abs(unwrapped_angle(offset.x(), offset.y(), start_angle_, crossings_)) /
                    (2.0 * std::numbers::pi);
    if (std::holds_alternative<UnicycleRobot>(input_.robot)) m.turn_effort = turn_effort_;
    evidence.final_distance = m.final_distance;
    evidence.final_gradient_norm = m.final_gradient_norm;
    const OutcomeDecision decision = decide_outcome(evidence, settings_);
    result.outcome = decision.outcome;
    result.outcome_step = decision.step;
    if (decision.outcome == Outcome::reached) m.time_to_settle = decision.step * settings_.dt;
    result.trajectory = std::move(trajectory);
    return result;
  }

 private:
  /// The least clearance from the states, and with ClearanceDetail::per_obstacle each obstacle's,
  /// in the environment's numbering. For the discs, square roots and the subtraction of the radius
  /// keep the order of what they round, so the least squared distance gives the least clearance
  /// to the bit; the index finds it without pairing every state with every disc. Polygons and
  /// the map are measured at every state.
  void observe_clearances(const std::vector<RobotState>& states, RunMetrics& m) const {
    std::vector<Vec2> positions(states.size());
    std::transform(states.begin(), states.end(), positions.begin(),
                   [](const RobotState& state) { return state.position; });
    const std::vector<double> others = polygon_and_map_clearances(positions);
    if (detail_ == ClearanceDetail::least_only) {
      m.least_clearance = index_.least_clearance(positions);
      for (const double other : others) m.least_clearance = std::min(m.least_clearance, other);
      return;
    }
    m.min_clearance = index_.least_squared_distances(positions);
    m.least_clearance = std::numeric_limits<double>::infinity();
    const std::span<const Disc> discs = index_.discs();
    for (std::size_t i = 0; i < m.min_clearance.size(); ++i) {
      m.min_clearance[i] = std::sqrt(m.min_clearance[i]) - discs[i].radius;
      m.least_clearance = std::min(m.least_clearance, m.min_clearance[i]);
    }
    for (const double other : others) {
      m.min_clearance.push_back(other);
      m.least_clearance = std::min(m.least_clearance, other);
    }
  }

  /// Per polygon, then the map, the least over `positions` of the clearance from the robot's rim.
  std::vector<double> polygon_and_map_clearances(std::span<const Vec2> positions) const {
    const double r = environment_.robot_radius;
    std::vector<double> least;
    const auto least_over = [&](auto clearance_at) {
      double smallest = std::numeric_limits<double>::infinity();
      for (const Vec2& p : positions) smallest = std::min(smallest, clearance_at(p) - r);
      least.push_back(smallest);
    };
    for (const Polygon& polygon : environment_.polygons) {
      least_over([&](const Vec2& p) { return clearance(polygon, p); });
    }
    if (environment_.map) {
      least_over([&](const Vec2& p) { return environment_.map->distances.clearance(p); });
    }
    return least;
  }

  /// Whether p is closer than the safety distance to an obstacle: only the discs near p can be.
  bool near_obstacles(const Vec2& p) {
    const double safety = settings_.safety_distance;
    index_.near(p, safety, near_);
    const std::span<const Disc> discs = index_.discs();
    const bool near_disc = std::any_of(near_.begin(), near_.end(), [&](std::uint32_t i) {
      return clearance(discs[i], p) < safety;
    });
    if (near_disc || (environment_.polygons.empty() && !environment_.map)) return near_disc;
    return least_clearance(environment_, p, &index_) < safety;
  }

  /// The step that ended in state k.
  void observe_step(const Trajectory& trajectory, int k, RunMetrics& m, OutcomeEvidence& evidence) {
    const auto index = static_cast<std::size_t>(k);
    const Vec2 before = trajectory.states[index - 1].position - goal_;
    const Vec2 after = trajectory.states[index].position - goal_;
    const double length = (after - before).norm();
    m.path_length += length;
    if (!is_still(length, settings_)) evidence.still_from = k;
    const Control& u = trajectory.controls[index - 1];
    m.control_effort += u.squaredNorm() * settings_.dt;
    turn_effort_ += std::abs(u.y()) * settings_.dt;
    crossings_ += ray_crossing(before.x(), before.y(), after.x(), after.y());
  }

  /// The angle turned around the goal by the time the robot is at p, rad.
  double winding(const Vec2& p) const {
    return unwrapped_angle(p.x() - goal_.x(), p.y() - goal_.y(), start_angle_, crossings_);
  }

  void close_window(int k, const Vec2& p, double distance, double path_length,
                    OutcomeEvidence& evidence) {
    if (window_open_) {
      const WindowMotion motion{.distance_before = window_distance_,
                                .distance_after = distance,
                                .path = path_length - window_path_,
                                .displacement = (p - window_position_).norm(),
                                .winding = winding(p) - window_winding_};
      if (moves_without_progress(motion, settings_)) {
        if (!evidence.oscillating_from) evidence.oscillating_from = k - window_steps(settings_);
      } else {
        evidence.oscillating_from.reset();
      }
    }
    window_open_ = true;
    window_position_ = p;
    window_distance_ = distance;
    window_path_ = path_length;
    window_winding_ = winding(p);
  }

  const SimulationInput& input_;
  const SimulationSettings& settings_;
  const Environment& environment_;
  const ObstacleIndex& index_;  ///< the discs grown by the robot's radius
  ClearanceDetail detail_;
  std::vector<std::uint32_t> near_;  ///< scratch for near_obstacles()
  Vec2 goal_;
  double start_angle_ = 0.0;
  double crossings_ = 0.0;
  double turn_effort_ = 0.0;
  bool window_open_ = false;
  Vec2 window_position_ = Vec2::Zero();
  double window_distance_ = 0.0;
  double window_path_ = 0.0;
  double window_winding_ = 0.0;
};

}  // namespace

SimulationResult simulate(const SimulationInput& input) {
  return simulate(input, ObstacleIndex(grown_obstacles(input.field.environment)));
}

SimulationResult simulate(const SimulationInput& input, const ObstacleIndex& index,
                          ClearanceDetail detail) {
  assert(input.settings.dt > 0.0);
  assert(input.settings.steps >= 1 && input.settings.steps <= kMaxSteps);
  assert(index.size() == input.field.environment.obstacles.size());
  Trajectory trajectory;
  const auto capacity = static_cast<std::size_t>(input.settings.steps);
  trajectory.states.reserve(capacity + 1);
  trajectory.controls.reserve(capacity);
  trajectory.states.push_back(input.start);

  std::optional<Outcome> stopped = check_start(input, index);
  Integration integration(input, index);
  if (!stopped) stopped = integration.run(trajectory);
  SimulationResult result =
      RunMeasurer(input, index, detail).measure(std::move(trajectory), stopped);
  result.escapes = std::move(integration).escapes();
  return result;
}

}  // namespace apfield
