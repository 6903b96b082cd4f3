#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "apfield/core/obstacle_index.h"
#include "apfield/core/outcome.h"
#include "apfield/core/potential.h"
#include "apfield/core/robot.h"
#include "apfield/core/trajectory.h"

namespace apfield {

/// The largest number of steps one run may take: a stored run costs about 50 bytes a step, so this
/// bounds one trajectory at about 50 MB.
inline constexpr int kMaxSteps = 1'000'000;

/// How a run's state is advanced from step to step.
enum class Integrator {
  euler,  ///< explicit Euler, every term at the start of the step (the lab's)
  rk4,    ///< the classic fourth-order Runge-Kutta, the controller re-evaluated at each stage
};

/// How a step is checked against the obstacles.
enum class CollisionCheck {
  endpoint,  ///< the state the step ends in (the lab's)
  swept,     ///< the whole segment the step moves along, so a long step cannot jump a disc, a
             ///< polygon or a wall of the map (swept_collision.h)
};

/// What a run does when it stalls away from the goal.
enum class EscapeMethod {
  none,              ///< nothing: the stall is the run's outcome (the lab's)
  random_walk,       ///< drive in random directions for a while, then follow -grad U again
                     ///< (Barraquand and Latombe's randomised planner)
  virtual_obstacle,  ///< add a repulsive point beside the minimum, which lifts it and pushes the
                     ///< robot sideways
};

/// How a stalled run tries to get out.
struct EscapeSettings {
  EscapeMethod method = EscapeMethod::none;
  int max_escapes = 10;    ///< escapes tried before the stall is accepted
  double duration = 1.0;   ///< random walk: how long the first walk lasts, s (each next one
                           ///< twice as long)
  double speed = 1.0;      ///< random walk: its speed, m/s
  std::uint64_t seed = 1;  ///< random walk: the directions' seed (runs are reproducible)
  double offset = 0.1;     ///< virtual obstacle: how far beside the minimum (to the left of
                           ///< the way to the goal), m
};

/// How to integrate and how to judge a run. Defaults are the lab's; the outcome thresholds are
/// apfield's (docs/scenarios.md, "How a run ends").
struct SimulationSettings {
  double dt = 0.01;             ///< Euler step, s, > 0
  int steps = 299;              ///< steps to run (the lab's 300 iterations), 1..kMaxSteps
  double goal_tolerance = 0.1;  ///< distance to the goal that counts as reached, m, > 0
  bool stop_at_goal = false;    ///< end at the first step within the tolerance
  double stall_gradient =
      0.05;                     ///< |grad U| below which a still robot far from the goal is stalled
  double stall_speed = 0.05;    ///< speed below which a step counts as standing still, m/s
  double outcome_window = 1.0;  ///< the span over which stalls and oscillations are judged, s
  double oscillation_progress = 0.05;  ///< least approach to the goal per window that counts as
                                       ///< progress, m
  double safety_distance = 0.5;        ///< clearance under which time counts as near an obstacle, m
  Integrator integrator = Integrator::euler;
  CollisionCheck collision = CollisionCheck::endpoint;
  std::optional<double> max_step_fraction;  ///< caps a step's displacement at this fraction of
                                            ///< the clearance it starts from, (0, 1]
  EscapeSettings escape;
};

/// Everything a run needs: the field, the robot and where it starts.
struct SimulationInput {
  PotentialField field;
  Robot robot = IntegratorRobot{};
  RobotState start;
  SimulationSettings settings;
};

/// Numbers that summarise a run. Times are from the start, s.
struct RunMetrics {
  int steps = 0;                         ///< Euler steps taken
  double duration = 0.0;                 ///< steps * dt, s
  double final_distance = 0.0;           ///< distance from the last state to the goal, m
  double final_gradient_norm = 0.0;      ///< |grad U| at the last state
  double path_length = 0.0;              ///< m
  std::optional<double> path_ratio;      ///< path length over the start's distance to the goal;
                                         ///< empty when the robot starts on the goal
  std::optional<double> time_to_reach;   ///< first time within the goal tolerance
  std::optional<double> time_to_settle;  ///< time from which it stayed within the tolerance
  std::vector<double> min_clearance;     ///< per obstacle, numbered as the Environment numbers
                                         ///< them (discs, polygons, the map): the least distance
                                         ///< from the robot's rim to it, m (empty from
                                         ///< simulate_batch)
  double least_clearance = 0.0;          ///< the least of them, m; infinite without obstacles
  double time_near_obstacles = 0.0;      ///< time spent with the robot's rim closer than the
                                         ///< safety distance to an obstacle
  double control_effort = 0.0;           ///< integral of |u|^2 dt, u the control input
  std::optional<double> turn_effort;     ///< unicycle: integral of |omega| dt, rad
  double revolutions = 0.0;              ///< net turns of the robot around the goal, >= 0
};

/// How a run ended and what it measured: all a batch of runs keeps of each.
struct RunSummary {
  Outcome outcome = Outcome::max_steps;
  int outcome_step = 0;  ///< when the outcome happened: the settle step, the first still step
                         ///< of a stall, the start of the oscillation, the refused step
  RunMetrics metrics;
};

/// One escape from a stall.
struct Escape {
  int step = 0;                  ///< the step at which the stall was detected
  Vec2 position = Vec2::Zero();  ///< where the robot stood still
};

/// What a run produced: its summary, every state and the escapes it made.
struct SimulationResult : RunSummary {
  Trajectory trajectory;
  std::vector<Escape> escapes;
};

/// Runs explicit Euler steps of the robot following -grad U. Stops early at the first step that
/// would make the robot touch an obstacle (collided: touches_any(), or with CollisionCheck::swept
/// anywhere along the step) or make the state non-finite (diverged), and, with stop_at_goal, at
/// the first state within the goal tolerance. A start touching an obstacle is a collision at
/// step 0. Preconditions: dt > 0, 1 <= steps <= kMaxSteps.
SimulationResult simulate(const SimulationInput& input);

/// How much of the clearances a run reports.
enum class ClearanceDetail {
  per_obstacle,  ///< RunMetrics::min_clearance for every obstacle, and the least of them
  least_only,    ///< only RunMetrics::least_clearance (min_clearance stays empty): a run among
                 ///< many obstacles then looks only at those near its path
};

/// The same run, looking the discs up in `index`, which holds
/// grown_obstacles(input.field.environment) (built once per scenario and shared by its runs): the
/// same result to the bit, the clearances as `detail` asks.
SimulationResult simulate(const SimulationInput& input, const ObstacleIndex& index,
                          ClearanceDetail detail = ClearanceDetail::per_obstacle);

}  // namespace apfield
