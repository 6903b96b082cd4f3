#include "apfield/simulation.h"

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <limits>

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

RunMetrics measure(const SimulationInput& input, const Trajectory& trajectory) {
  const std::vector<Disc>& obstacles = input.field.environment.obstacles;
  const RobotState& last = trajectory.states.back();
  RunMetrics metrics;
  metrics.steps = static_cast<int>(trajectory.controls.size());
  metrics.duration = metrics.steps * input.settings.dt;
  metrics.final_distance = distance_to_goal(input, last);
  const std::optional<Vec2> final_gradient = gradient(input.field, last.position);
  metrics.final_gradient_norm =
      final_gradient ? final_gradient->norm() : std::numeric_limits<double>::infinity();
  metrics.path_length = path_length(trajectory);
  metrics.min_clearance.assign(obstacles.size(), std::numeric_limits<double>::infinity());
  for (std::size_t k = 0; k < trajectory.states.size(); ++k) {
    const RobotState& state = trajectory.states[k];
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      metrics.min_clearance[i] =
          std::min(metrics.min_clearance[i], clearance(obstacles[i], state.position));
    }
    if (!metrics.time_within_tolerance &&
        distance_to_goal(input, state) <= input.settings.goal_tolerance) {
      metrics.time_within_tolerance = static_cast<double>(k) * input.settings.dt;
    }
  }
  return metrics;
}

Outcome classify(const SimulationSettings& settings, const RunMetrics& metrics) {
  if (metrics.final_distance <= settings.goal_tolerance) return Outcome::reached;
  if (metrics.final_gradient_norm <= settings.stall_gradient) return Outcome::stalled;
  return Outcome::max_steps;
}

}  // namespace

SimulationResult simulate(const SimulationInput& input) {
  assert(input.settings.dt > 0.0);
  assert(input.settings.steps >= 1 && input.settings.steps <= kMaxSteps);
  SimulationResult result;
  Trajectory& trajectory = result.trajectory;
  const auto capacity = static_cast<std::size_t>(input.settings.steps);
  trajectory.states.reserve(capacity + 1);
  trajectory.controls.reserve(capacity);
  trajectory.states.push_back(input.start);

  std::optional<Outcome> stopped = check_start(input);
  if (!stopped) stopped = integrate(input, trajectory);
  result.metrics = measure(input, trajectory);
  result.outcome = stopped.value_or(classify(input.settings, result.metrics));
  return result;
}

}  // namespace apfield
