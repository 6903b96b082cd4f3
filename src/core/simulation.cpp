#include "apfield/simulation.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>

#include "apfield/outcome_detection.h"

namespace apfield {
namespace {

double distance_to_goal(const SimulationInput& input, const RobotState& state) {
  return (state.position - input.field.environment.goal).norm();
}

/// Why a run stopped before its last step, if it did.
std::optional<Outcome> check_start(const SimulationInput& input) {
  if (!is_finite(input.start)) return Outcome::diverged;
  if (touches_any(input.field.environment.obstacles, input.start.position)) {
    return Outcome::collided;
  }
  return std::nullopt;
}

/// Runs the Euler steps into `trajectory`; returns the outcome when a step was refused.
std::optional<Outcome> integrate(const SimulationInput& input, Trajectory& trajectory) {
  const SimulationSettings& settings = input.settings;
  const std::span<const Disc> obstacles = input.field.environment.obstacles;
  for (int k = 0; k < settings.steps; ++k) {
    const RobotState& current = trajectory.states.back();
    if (settings.stop_at_goal && distance_to_goal(input, current) <= settings.goal_tolerance) {
      return std::nullopt;
    }
    const std::optional<Vec2> gradient_here = gradient(input.field, current.position);
    if (!gradient_here) return Outcome::collided;
    const Control command = control(input.robot, current, *gradient_here);
    const RobotState next = step(input.robot, current, command, settings.dt);
    if (!command.allFinite() || !is_finite(next)) return Outcome::diverged;
    if (touches_any(obstacles, next.position)) return Outcome::collided;
    trajectory.controls.push_back(command);
    trajectory.states.push_back(next);
  }
  return std::nullopt;
}

/// Walks a finished trajectory once, gathering its metrics and the evidence for its outcome.
class RunMeasurer {
 public:
  explicit RunMeasurer(const SimulationInput& input)
      : input_(input),
        settings_(input.settings),
        obstacles_(input.field.environment.obstacles),
        goal_(input.field.environment.goal) {}

  SimulationResult measure(Trajectory trajectory, std::optional<Outcome> stopped) {
    SimulationResult result;
    RunMetrics& m = result.metrics;
    const std::vector<RobotState>& states = trajectory.states;
    m.steps = static_cast<int>(trajectory.controls.size());
    m.duration = m.steps * settings_.dt;
    m.min_clearance.assign(obstacles_.size(), std::numeric_limits<double>::infinity());
    m.least_clearance = std::numeric_limits<double>::infinity();
    OutcomeEvidence evidence{.stopped = stopped, .steps = m.steps};
    const Vec2 start_offset = states.front().position - goal_;
    start_angle_ = std::atan2(start_offset.y(), start_offset.x());
    for (int k = 0; k <= m.steps; ++k) {
      const Vec2& p = states[static_cast<std::size_t>(k)].position;
      const double least = observe_clearance(p, m);
      const double distance = (p - goal_).norm();
      if (distance <= settings_.goal_tolerance) {
        if (!m.time_to_reach) m.time_to_reach = k * settings_.dt;
      } else {
        evidence.settled_from = k + 1;
      }
      if (k > 0) observe_step(trajectory, k, m, evidence);
      if (k < m.steps && least < settings_.safety_distance) m.time_near_obstacles += settings_.dt;
      if (closes_window(k, settings_)) close_window(k, p, distance, m.path_length, evidence);
    }
    const RobotState& last = states.back();
    m.final_distance = (last.position - goal_).norm();
    const std::optional<Vec2> final_gradient = gradient(input_.field, last.position);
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
  double observe_clearance(const Vec2& p, RunMetrics& m) const {
    double least = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < obstacles_.size(); ++i) {
      const double c = clearance(obstacles_[i], p);
      m.min_clearance[i] = std::min(m.min_clearance[i], c);
      least = std::min(least, c);
    }
    m.least_clearance = std::min(m.least_clearance, least);
    return least;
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
  const std::vector<Disc>& obstacles_;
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
  assert(input.settings.dt > 0.0);
  assert(input.settings.steps >= 1 && input.settings.steps <= kMaxSteps);
  Trajectory trajectory;
  const auto capacity = static_cast<std::size_t>(input.settings.steps);
  trajectory.states.reserve(capacity + 1);
  trajectory.controls.reserve(capacity);
  trajectory.states.push_back(input.start);

  std::optional<Outcome> stopped = check_start(input);
  if (!stopped) stopped = integrate(input, trajectory);
  return RunMeasurer(input).measure(std::move(trajectory), stopped);
}

}  // namespace apfield
