#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "apfield/core/outcome.h"
#include "apfield/core/simulation.h"

namespace apfield {

// How a run's outcome is decided. The exact simulator and the batch kernel gather the same
// evidence while they run, each in its own layout, and both decide with these functions, so that a
// basin map and a single run of the same start always agree on the rules.
//
// Stalls and oscillations are judged over windows of `outcome_window` seconds laid back from the
// run's last planned step, so that the final window always ends where the run ends.

/// The number of steps in one outcome window, at least 1.
inline int window_steps(const SimulationSettings& settings) {
  return std::max(1, static_cast<int>(std::lround(settings.outcome_window / settings.dt)));
}

/// True when state `state_index` closes an outcome window (and opens the next one).
inline bool closes_window(int state_index, const SimulationSettings& settings) {
  return (settings.steps - state_index) % window_steps(settings) == 0;
}

/// True when a step of length `step_length` counts as standing still.
inline bool is_still(double step_length, const SimulationSettings& settings) {
  return step_length <= settings.stall_speed * settings.dt;
}

/// What happened over one outcome window.
struct WindowMotion {
  double distance_before = 0.0;  ///< to the goal when the window opened, m
  double distance_after = 0.0;   ///< to the goal when it closed, m
  double path = 0.0;             ///< travelled in the window, m
  double displacement = 0.0;     ///< from where the window opened to where it closed, m
  double winding = 0.0;          ///< turned around the goal in the window, rad
};

/// True when the window shows motion without progress: the robot moved (faster than the stall
/// speed on average), came less than oscillation_progress closer to the goal, and went nowhere:
/// it came back on itself (displacement under half its path) or went round the goal (a quarter
/// turn or more). A robot still creeping one way towards a resting point off the goal does not
/// count: it is progressing, towards a minimum.
inline bool moves_without_progress(const WindowMotion& w, const SimulationSettings& settings) {
  const double still_path = settings.stall_speed * settings.dt * window_steps(settings);
  const bool moved = w.path > still_path;
  const bool no_approach = w.distance_before - w.distance_after < settings.oscillation_progress;
  const bool came_back = w.displacement < 0.5 * w.path;
  const bool went_round = std::abs(w.winding) >= std::numbers::pi / 2;
  return moved && no_approach && (came_back || went_round);
}

// The winding around the goal is counted without an angle per step: the polar angle of the
// robot's offset from the goal, unwrapped by counting the steps that cross the ray behind the goal
// (negative x). A straight step sweeps less than a half turn, so this is the sum of the steps'
// angles, at the cost of one comparison a step instead of an atan2.

/// +1 when the step from offset (x0, y0) to (x1, y1), both relative to the goal, crosses the ray
/// behind the goal counterclockwise, -1 clockwise, 0 otherwise.
inline double ray_crossing(double x0, double y0, double x1, double y1) {
  const double cross = x0 * y1 - y0 * x1;
  const bool down = (y0 >= 0.0) & (y1 < 0.0) & (cross > 0.0);
  const bool up = (y0 < 0.0) & (y1 >= 0.0) & (cross < 0.0);
  return down ? 1.0 : up ? -1.0 : 0.0;
}

/// The angle turned around the goal from a start offset at polar angle `start_angle` to offset
/// (x, y) after `crossings` net crossings of the ray behind the goal, rad.
inline double unwrapped_angle(double x, double y, double start_angle, double crossings) {
  return std::atan2(y, x) - start_angle + 2.0 * std::numbers::pi * crossings;
}

/// What a run's outcome is decided from, gathered while it ran.
struct OutcomeEvidence {
  std::optional<Outcome> stopped;  ///< collided or diverged: why the run stopped early
  int steps = 0;                   ///< steps taken
  double final_distance = 0.0;     ///< m
  double final_gradient_norm = 0.0;
  int settled_from = 0;  ///< the first state from which every later state is within tolerance
  int still_from = 0;    ///< the first state from which every step stood still
  std::optional<int> oscillating_from;  ///< the first state of the trailing windows that moved
                                        ///< without progress
};

/// An outcome and the step at which it happened.
struct OutcomeDecision {
  Outcome outcome = Outcome::max_steps;
  int step = 0;
};

/// The rules, in order: a run that stopped early is collided or diverged (at the refused step);
/// one that ends within the goal tolerance is reached (at its settle step); one that stood still
/// for the last window, or ends still where |grad U| is below stall_gradient, is stalled (at its
/// first still step); one whose trailing windows all moved without progress is oscillating (from
/// the first of them); anything else ran out of steps while still progressing.
OutcomeDecision decide_outcome(const OutcomeEvidence& evidence, const SimulationSettings& settings);

}  // namespace apfield
