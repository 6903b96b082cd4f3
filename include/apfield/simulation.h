#pragma once

#include <optional>
#include <vector>

#include "apfield/outcome.h"
#include "apfield/potential.h"
#include "apfield/robot.h"
#include "apfield/trajectory.h"

namespace apfield {

/// The largest number of steps one run may take: a stored run costs about 50 bytes a step, so this
/// bounds one trajectory at about 50 MB.
inline constexpr int kMaxSteps = 1'000'000;

/// How to integrate and when to call a run finished. Defaults are the lab's.
struct SimulationSettings {
  double dt = 0.01;              ///< Euler step, s, > 0
  int steps = 299;               ///< steps to run (the lab's 300 iterations), 1..kMaxSteps
  double goal_tolerance = 0.1;   ///< distance to the goal that counts as reached, m, > 0
  bool stop_at_goal = false;     ///< end at the first step within the tolerance
  double stall_gradient = 0.05;  ///< |grad U| below which a run ended far from the goal is stalled
};

/// Everything a run needs: the field, the robot and where it starts.
struct SimulationInput {
  PotentialField field;
  Robot robot = IntegratorRobot{};
  RobotState start;
  SimulationSettings settings;
};

/// Numbers that summarise a run.
struct RunMetrics {
  int steps = 0;                                ///< Euler steps taken
  double duration = 0.0;                        ///< steps * dt, s
  double final_distance = 0.0;                  ///< distance from the last state to the goal, m
  double final_gradient_norm = 0.0;             ///< |grad U| at the last state
  double path_length = 0.0;                     ///< m
  std::vector<double> min_clearance;            ///< per obstacle: least distance to its rim, m
  std::optional<double> time_within_tolerance;  ///< first t within the goal tolerance, s
};

/// What a run produced.
struct SimulationResult {
  Trajectory trajectory;
  Outcome outcome = Outcome::max_steps;
  RunMetrics metrics;
};

/// Runs explicit Euler steps of the robot following -grad U. Stops early at the first step that
/// would enter an obstacle (collided) or make the state non-finite (diverged), and, with
/// stop_at_goal, at the first state within the goal tolerance. A start inside an obstacle is a
/// collision at step 0. Preconditions: dt > 0, 1 <= steps <= kMaxSteps.
SimulationResult simulate(const SimulationInput& input);

}  // namespace apfield
