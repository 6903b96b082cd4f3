#include "apfield/core/simulation.h"

#include <array>
#include <cmath>
#include <numbers>

#include "support/lab_fixtures.h"
#include <gtest/gtest.h>

namespace apfield {
namespace {

using testing::lab_integrator_one_point_obstacle;
using testing::lab_unicycle_two_disc_obstacles;
using testing::read_csv;
using testing::test_data_dir;

/// Checks every state against the lab's file (columns k, x, y[, v, theta]) to `tolerance`.
void expect_matches_lab_file(const SimulationResult& result, const std::string& file,
                             double tolerance) {
  const testing::CsvTable lab = read_csv(test_data_dir() / "lab-trajectories" / file);
  ASSERT_EQ(result.trajectory.states.size(), lab.rows.size());
  for (std::size_t k = 0; k < lab.rows.size(); ++k) {
    const std::vector<double>& row = lab.rows[k];
    const RobotState& state = result.trajectory.states[k];
    ASSERT_NEAR(state.position.x(), row[1], tolerance) << "step " << k;
    ASSERT_NEAR(state.position.y(), row[2], tolerance) << "step " << k;
    if (row.size() == 5) {
      ASSERT_NEAR(state.speed, row[3], tolerance) << "step " << k;
      ASSERT_NEAR(state.heading, row[4], tolerance) << "step " << k;
    }
  }
}

TEST(Simulate, ReproducesTheLabsIntegratorTrajectory) {
  const SimulationResult result = simulate(lab_integrator_one_point_obstacle());
  expect_matches_lab_file(result, "integrator_one_point_obstacle.csv", 1e-12);
}

TEST(Simulate, ReproducesTheLabsUnicycleTrajectory) {
  const SimulationResult result = simulate(lab_unicycle_two_disc_obstacles());
  expect_matches_lab_file(result, "unicycle_two_disc_obstacles.csv", 1e-12);
}

TEST(Simulate, IntegratorWithoutObstaclesFollowsTheClosedForm) {
  for (double alpha : {0.5, 1.0, 3.0}) {
    SimulationInput input;
    input.field = {.environment = {.goal = {6, 6}, .obstacles = {}},
                   .terms = {QuadraticAttraction{alpha}}};
    input.start.position = {2, 1};
    input.settings = {.dt = 0.01, .steps = 299};
    const SimulationResult result = simulate(input);
    ASSERT_EQ(result.trajectory.states.size(), 300u);
    const Vec2 goal{6, 6};
    for (int k = 0; k < 300; ++k) {
      const Vec2 expected = goal + std::pow(1 - 2 * alpha * 0.01, k) * (Vec2{2, 1} - goal);
      EXPECT_NEAR(
          (result.trajectory.states[static_cast<std::size_t>(k)].position - expected).norm(), 0.0,
          1e-12)
          << "alpha " << alpha << " step " << k;
    }
  }
}

TEST(Simulate, RecordsOneControlPerStep) {
  const SimulationResult result = simulate(lab_unicycle_two_disc_obstacles());
  EXPECT_EQ(result.trajectory.controls.size() + 1, result.trajectory.states.size());
  EXPECT_EQ(result.metrics.steps, 299);
  EXPECT_DOUBLE_EQ(result.metrics.duration, 2.99);
}

TEST(Simulate, StopsBeforeEnteringAnObstacle) {
  SimulationInput input = lab_integrator_one_point_obstacle();
  input.field.environment.obstacles = {{.center = {4, 4}, .radius = 0.5}};
  input.field.terms = {QuadraticAttraction{1.0}};  // nothing pushes it away
  input.start.position = {2, 2};
  const SimulationResult result = simulate(input);
  EXPECT_EQ(result.outcome, Outcome::collided);
  EXPECT_LT(result.metrics.steps, 299);
  for (const RobotState& state : result.trajectory.states) {
    EXPECT_GT(clearance(input.field.environment.obstacles[0], state.position), 0.0);
  }
  const RobotState& last = result.trajectory.states.back();
  const Control next_control = control(input.robot, last, *gradient(input.field, last.position));
  const RobotState refused = step(input.robot, last, next_control, input.settings.dt);
  EXPECT_LE(clearance(input.field.environment.obstacles[0], refused.position), 0.0);
}

TEST(Simulate, AStartInsideAnObstacleIsACollisionAtStepZero) {
  SimulationInput input = lab_integrator_one_point_obstacle();
  input.start.position = {4, 4};
  const SimulationResult result = simulate(input);
  EXPECT_EQ(result.outcome, Outcome::collided);
  EXPECT_EQ(result.metrics.steps, 0);
  EXPECT_EQ(result.trajectory.states.size(), 1u);
}

TEST(Simulate, StopsBeforeTheStateBecomesNonFinite) {
  SimulationInput input = lab_integrator_one_point_obstacle();
  input.settings.dt = 10.0;  // each step multiplies the distance to the goal by 19
  const SimulationResult result = simulate(input);
  EXPECT_EQ(result.outcome, Outcome::diverged);
  EXPECT_LT(result.metrics.steps, 299);
  for (const RobotState& state : result.trajectory.states) EXPECT_TRUE(is_finite(state));
}

TEST(Simulate, StopAtGoalEndsAtTheFirstStateWithinTolerance) {
  SimulationInput input = lab_integrator_one_point_obstacle();
  input.settings.stop_at_goal = true;
  const SimulationResult result = simulate(input);
  EXPECT_EQ(result.outcome, Outcome::reached);
  const std::vector<RobotState>& states = result.trajectory.states;
  const Vec2 goal = input.field.environment.goal;
  EXPECT_LE((states.back().position - goal).norm(), 0.1);
  EXPECT_GT((states[states.size() - 2].position - goal).norm(), 0.1);
  EXPECT_DOUBLE_EQ(*result.metrics.time_to_reach, result.metrics.duration);
}

TEST(Simulate, ByDefaultRunsEveryStepLikeTheLab) {
  const SimulationResult result = simulate(lab_integrator_one_point_obstacle());
  EXPECT_EQ(result.outcome, Outcome::reached);
  EXPECT_EQ(result.metrics.steps, 299);
  EXPECT_LT(*result.metrics.time_to_reach, result.metrics.duration);
}

/// The report's beta = 20 alpha case: the only minimum lies on the line from the obstacle
/// through the goal, at distance s from the obstacle where 2 (s - |g - c|) = 20 / s^2.
TEST(Simulate, StallsAtTheLocalMinimumWhenRepulsionDominates) {
  SimulationInput input = lab_unicycle_two_disc_obstacles();
  input.field.environment.obstacles = {{.center = {5, 5}, .radius = 0}};
  input.field.terms = {QuadraticAttraction{1.0}, InverseRepulsion{20.0}};
  input.settings.steps = 3000;
  const SimulationResult result = simulate(input);
  EXPECT_EQ(result.outcome, Outcome::stalled);

  const double goal_distance = std::sqrt(2.0);
  double s = 3.0;
  for (int i = 0; i < 50; ++i) {  // Newton on f(s) = s^2 (s - |g - c|) - 10
    s -= (s * s * (s - goal_distance) - 10) / (3 * s * s - 2 * s * goal_distance);
  }
  const Vec2 minimum = Vec2{5, 5} + s * Vec2{1, 1}.normalized();
  EXPECT_NEAR((result.trajectory.states.back().position - minimum).norm(), 0.0, 1e-4);
  EXPECT_GT(result.metrics.final_distance, 1.0);
}

TEST(Simulate, MeasuresClearanceAndPathLength) {
  const SimulationInput input = lab_unicycle_two_disc_obstacles();
  const SimulationResult result = simulate(input);
  const std::vector<Disc>& obstacles = input.field.environment.obstacles;
  ASSERT_EQ(result.metrics.min_clearance.size(), obstacles.size());
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    double least = 1e300;
    for (const RobotState& state : result.trajectory.states) {
      least = std::min(least, clearance(obstacles[i], state.position));
    }
    EXPECT_EQ(result.metrics.min_clearance[i], least);
    EXPECT_GT(least, 0.0);
  }
  EXPECT_DOUBLE_EQ(result.metrics.path_length, path_length(result.trajectory));
  EXPECT_GT(result.metrics.path_length, (Vec2{6, 6} - Vec2{2, 1}).norm());
}

TEST(Simulate, IsDeterministic) {
  const SimulationResult first = simulate(lab_unicycle_two_disc_obstacles());
  const SimulationResult second = simulate(lab_unicycle_two_disc_obstacles());
  ASSERT_EQ(first.trajectory.states.size(), second.trajectory.states.size());
  for (std::size_t k = 0; k < first.trajectory.states.size(); ++k) {
    EXPECT_EQ(first.trajectory.states[k].position, second.trajectory.states[k].position);
    EXPECT_EQ(first.trajectory.states[k].heading, second.trajectory.states[k].heading);
  }
}

TEST(Simulate, ReportsTheFirstStillStepOfAStall) {
  SimulationInput input = lab_unicycle_two_disc_obstacles();
  input.robot = IntegratorRobot{};
  input.field.environment.obstacles = {{.center = {5, 5}, .radius = 0}};
  input.field.terms = {QuadraticAttraction{1.0}, InverseRepulsion{20.0}};
  input.settings.steps = 3000;
  const SimulationResult result = simulate(input);
  ASSERT_EQ(result.outcome, Outcome::stalled);
  const std::vector<RobotState>& states = result.trajectory.states;
  const auto first_still = static_cast<std::size_t>(result.outcome_step);
  ASSERT_GT(first_still, 0u);
  const double still_step = input.settings.stall_speed * input.settings.dt;
  EXPECT_GT((states[first_still].position - states[first_still - 1].position).norm(), still_step);
  for (std::size_t k = first_still + 1; k < states.size(); ++k) {
    ASSERT_LE((states[k].position - states[k - 1].position).norm(), still_step) << k;
  }
}

/// With dt = 1/alpha an Euler step of the quadratic attraction mirrors the robot through the
/// goal: p -> 2g - p, forever at the same distance.
TEST(Simulate, DetectsMotionWithoutProgressAsOscillating) {
  SimulationInput input;
  input.field = {.environment = {.goal = {5, 5}, .obstacles = {}},
                 .terms = {QuadraticAttraction{1.0}}};
  input.start.position = {7, 5};
  input.settings = {.dt = 1.0, .steps = 20, .outcome_window = 2.0};
  const SimulationResult result = simulate(input);
  EXPECT_EQ(result.outcome, Outcome::oscillating);
  EXPECT_EQ(result.outcome_step, 0);
  EXPECT_DOUBLE_EQ(result.metrics.final_distance, 2.0);
  EXPECT_DOUBLE_EQ(result.metrics.path_length, 20 * 4.0);
}

TEST(Simulate, ReportsTheSettleStepOfAReachedRun) {
  const SimulationInput input = lab_integrator_one_point_obstacle();
  const SimulationResult result = simulate(input);
  ASSERT_EQ(result.outcome, Outcome::reached);
  const std::vector<RobotState>& states = result.trajectory.states;
  const Vec2 goal = input.field.environment.goal;
  const auto settle = static_cast<std::size_t>(result.outcome_step);
  EXPECT_GT((states[settle - 1].position - goal).norm(), 0.1);
  for (std::size_t k = settle; k < states.size(); ++k) {
    ASSERT_LE((states[k].position - goal).norm(), 0.1) << k;
  }
  EXPECT_DOUBLE_EQ(*result.metrics.time_to_settle, static_cast<double>(settle) * 0.01);
}

/// Without obstacles the integrator moves straight at the goal: p_k - g = r^k (p0 - g) with
/// r = 1 - 2 alpha dt, u_k = -2 alpha (p_k - g), so the effort is a geometric sum.
TEST(Simulate, MeasuresTheStraightRunAgainstItsClosedForm) {
  const double alpha = 1.0;
  const double dt = 0.01;
  const int steps = 299;
  SimulationInput input;
  input.field = {.environment = {.goal = {6, 6}, .obstacles = {}},
                 .terms = {QuadraticAttraction{alpha}}};
  input.start.position = {2, 3};
  input.settings = {.dt = dt, .steps = steps};
  const RunMetrics m = simulate(input).metrics;
  const double r = 1 - 2 * alpha * dt;
  const double d0 = 5.0;
  EXPECT_NEAR(m.path_length, d0 * (1 - std::pow(r, steps)), 1e-12);
  EXPECT_NEAR(*m.path_ratio, 1 - std::pow(r, steps), 1e-12);
  const double effort =
      4 * alpha * alpha * d0 * d0 * dt * (1 - std::pow(r, 2 * steps)) / (1 - r * r);
  EXPECT_NEAR(m.control_effort, effort, 1e-9);
  EXPECT_NEAR(m.revolutions, 0.0, 1e-12);
  EXPECT_FALSE(m.turn_effort);
  EXPECT_TRUE(std::isinf(m.least_clearance));
  EXPECT_EQ(m.time_near_obstacles, 0.0);
}

TEST(Simulate, MeasuresTimeNearObstaclesAndTurning) {
  SimulationInput input = lab_unicycle_two_disc_obstacles();
  input.settings.safety_distance = 1.0;
  const SimulationResult result = simulate(input);
  const std::vector<RobotState>& states = result.trajectory.states;
  const std::vector<Disc>& obstacles = input.field.environment.obstacles;
  int near = 0;
  double turning = 0.0;
  for (std::size_t k = 0; k + 1 < states.size(); ++k) {
    const double least = std::min(clearance(obstacles[0], states[k].position),
                                  clearance(obstacles[1], states[k].position));
    if (least < 1.0) ++near;
    turning += std::abs(states[k + 1].heading - states[k].heading);
  }
  EXPECT_GT(near, 0);
  EXPECT_DOUBLE_EQ(result.metrics.time_near_obstacles, near * 0.01);
  EXPECT_NEAR(*result.metrics.turn_effort, turning, 1e-9);
  EXPECT_EQ(result.metrics.least_clearance,
            std::min(result.metrics.min_clearance[0], result.metrics.min_clearance[1]));
}

/// The lab's unicycle ends circling the goal: its angle around the goal, unwrapped, is the count.
TEST(Simulate, CountsTurnsAroundTheGoal) {
  const SimulationInput input = lab_unicycle_two_disc_obstacles();
  const SimulationResult result = simulate(input);
  const Vec2 goal = input.field.environment.goal;
  double unwrapped = 0.0;
  const std::vector<RobotState>& states = result.trajectory.states;
  for (std::size_t k = 1; k < states.size(); ++k) {
    const Vec2 a = states[k - 1].position - goal;
    const Vec2 b = states[k].position - goal;
    unwrapped +=
        std::remainder(std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x()), 2 * std::numbers::pi);
  }
  EXPECT_GT(result.metrics.revolutions, 1.0);
  EXPECT_NEAR(result.metrics.revolutions, std::abs(unwrapped) / (2 * std::numbers::pi), 1e-9);
}

/// The report's beta = 20 alpha case (GNRON: goal nonreachable with obstacles nearby): with the
/// lab's repulsion and with Khatib's FIRAS the minimum of U lies off the goal and the robot stalls
/// there; Ge and Cui's factor |p - g|^2 puts the minimum back on the goal.
TEST(Simulate, GeCuiRepulsionReachesTheGoalWhereInverseAndFirasStall) {
  SimulationInput input = lab_integrator_one_point_obstacle();
  input.field.environment.obstacles = {{.center = {5, 5}, .radius = 0}};
  input.settings.steps = 3000;
  const auto run = [&](PotentialTerm repulsion) {
    input.field.terms = {QuadraticAttraction{1.0}, repulsion};
    return simulate(input);
  };
  const SimulationResult inverse = run(InverseRepulsion{20.0});
  const SimulationResult firas = run(KhatibRepulsion{20.0, 2.0});
  const SimulationResult ge_cui = run(GeCuiRepulsion{20.0, 2.0, 2.0});
  EXPECT_EQ(inverse.outcome, Outcome::stalled);
  EXPECT_EQ(firas.outcome, Outcome::stalled);
  EXPECT_GT(firas.metrics.final_distance, 0.25);
  EXPECT_EQ(ge_cui.outcome, Outcome::reached);
  EXPECT_LT(ge_cui.metrics.final_distance, 1e-3);
}

/// The report's Figure 5 scenario (the unicycle, point obstacle at (4, 4)), run for 10 s.
SimulationInput figure5_unicycle(UnicycleController controller) {
  SimulationInput input = lab_unicycle_two_disc_obstacles();
  input.field.environment.obstacles = {{.center = {4, 4}, .radius = 0}};
  input.settings.steps = 1000;
  UnicycleRobot robot;
  robot.controller = controller;
  robot.limits.speed = 1.0;
  robot.limits.turn_rate = 6.0;
  robot.dead_band = 0.1;
  robot.offset = 0.05;
  input.robot = robot;
  return input;
}

/// The lab's unicycle circles the goal before it stops; the remedies do not.
TEST(Controllers, SaturatedAndOffsetPointStopWithoutCirclingTheGoal) {
  SimulationInput lab = lab_unicycle_two_disc_obstacles();
  lab.field.environment.obstacles = {{.center = {4, 4}, .radius = 0}};
  lab.settings.steps = 1000;
  const SimulationResult circling = simulate(lab);
  EXPECT_GT(circling.metrics.revolutions, 4.0);
  for (UnicycleController controller :
       {UnicycleController::saturated, UnicycleController::offset_point}) {
    const SimulationResult result = simulate(figure5_unicycle(controller));
    EXPECT_EQ(result.outcome, Outcome::reached) << static_cast<int>(controller);
    EXPECT_LT(result.metrics.revolutions, 1.0) << static_cast<int>(controller);
    EXPECT_LT(result.metrics.final_distance, 0.1) << static_cast<int>(controller);
  }
}

TEST(Controllers, KeepTheirCommandsWithinTheLimits) {
  for (UnicycleController controller :
       {UnicycleController::lab, UnicycleController::saturated, UnicycleController::offset_point}) {
    SimulationInput input = figure5_unicycle(controller);
    auto& robot = std::get<UnicycleRobot>(input.robot);
    robot.limits.acceleration = 1.5;
    const SimulationResult result = simulate(input);
    for (const Control& u : result.trajectory.controls) {
      ASSERT_LE(std::abs(u.x()), 1.5);
      ASSERT_LE(std::abs(u.y()), 6.0);
    }
  }
}

/// RK4 on p' = -2 alpha (p - g), whose solution is g + exp(-2 alpha t) (p0 - g): halving dt
/// divides the error at t = 2 s by 2^4.
TEST(Integrators, RungeKuttaConvergesAtFourthOrder) {
  auto error_at_two_seconds = [](double dt) {
    SimulationInput input;
    input.field = {.environment = {.goal = {6, 6}, .obstacles = {}},
                   .terms = {QuadraticAttraction{1.0}}};
    input.start.position = {2, 1};
    input.settings = {
        .dt = dt, .steps = static_cast<int>(std::lround(2.0 / dt)), .integrator = Integrator::rk4};
    const Vec2 exact = Vec2{6, 6} + std::exp(-4.0) * (Vec2{2, 1} - Vec2{6, 6});
    return (simulate(input).trajectory.states.back().position - exact).norm();
  };
  const double coarse = error_at_two_seconds(0.1);
  const double fine = error_at_two_seconds(0.05);
  const double finer = error_at_two_seconds(0.025);
  EXPECT_NEAR(std::log2(coarse / fine), 4.0, 0.15);
  EXPECT_NEAR(std::log2(fine / finer), 4.0, 0.15);
  EXPECT_GT(coarse, 1e-9);  // the ratios are of errors, not of rounding noise
}

/// The lab's two-disc unicycle for its first 0.9 s under `controller`, without limits or dead
/// band: its heading stays within a right angle of -grad U, its offset point away from the discs
/// and its path far from them, so the closed loop is smooth and each integrator shows its order.
SimulationInput smooth_unicycle(UnicycleController controller, Integrator integrator, double dt) {
  SimulationInput input = lab_unicycle_two_disc_obstacles();
  std::get<UnicycleRobot>(input.robot).controller = controller;
  input.settings.dt = dt;
  input.settings.steps = static_cast<int>(std::lround(0.9 / dt));
  input.settings.integrator = integrator;
  return input;
}

/// The state's components (x, y, v, theta) at the end of the run.
std::array<double, 4> final_components(const SimulationInput& input) {
  const SimulationResult result = simulate(input);
  EXPECT_EQ(result.metrics.steps, input.settings.steps) << "the run must not stop early";
  const RobotState& last = result.trajectory.states.back();
  return {last.position.x(), last.position.y(), last.speed, last.heading};
}

/// log2 of the ratio of successive errors at t = 0.9 s for dt = 0.005, 0.0025 and 0.00125, against
/// an RK4 run at dt = 0.005 / 256, component by component: the integrator's observed orders. (The
/// time and steps are chosen so that no component's leading error term nearly cancels.)
std::array<std::array<double, 4>, 2> observed_orders(UnicycleController controller,
                                                     Integrator integrator) {
  const std::array<double, 4> reference =
      final_components(smooth_unicycle(controller, Integrator::rk4, 0.005 / 256));
  std::array<std::array<double, 4>, 3> errors{};
  for (std::size_t level = 0; level < 3; ++level) {
    const std::array<double, 4> coarse = final_components(
        smooth_unicycle(controller, integrator, 0.005 / static_cast<double>(1 << level)));
    for (std::size_t c = 0; c < 4; ++c) {
      errors[level][c] = std::abs(coarse[c] - reference[c]);
      EXPECT_GT(errors[level][c], 1e-11) << "component " << c << ": an error, not rounding";
    }
  }
  std::array<std::array<double, 4>, 2> orders{};
  for (std::size_t level = 0; level < 2; ++level) {
    for (std::size_t c = 0; c < 4; ++c)
      orders[level][c] = std::log2(errors[level][c] / errors[level + 1][c]);
  }
  return orders;
}

class UnicycleIntegratorOrder : public ::testing::TestWithParam<UnicycleController> {};

/// RK4 re-evaluates the controller at each stage and averages every rate, the turn rate
/// included, with the weights 1, 2, 2, 1: each of x, y, v and theta converges at fourth order.
TEST_P(UnicycleIntegratorOrder, RungeKuttaIsFourthOrderInEveryComponent) {
  const auto orders = observed_orders(GetParam(), Integrator::rk4);
  constexpr std::array<const char*, 4> names{"x", "y", "v", "theta"};
  for (std::size_t level = 0; level < 2; ++level) {
    for (std::size_t c = 0; c < 4; ++c)
      EXPECT_NEAR(orders[level][c], 4.0, 0.3) << names[c] << " " << level;
  }
}

TEST_P(UnicycleIntegratorOrder, EulerIsFirstOrderInEveryComponent) {
  const auto orders = observed_orders(GetParam(), Integrator::euler);
  constexpr std::array<const char*, 4> names{"x", "y", "v", "theta"};
  for (std::size_t level = 0; level < 2; ++level) {
    for (std::size_t c = 0; c < 4; ++c)
      EXPECT_NEAR(orders[level][c], 1.0, 0.2) << names[c] << " " << level;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryController, UnicycleIntegratorOrder,
                         ::testing::Values(UnicycleController::lab, UnicycleController::saturated,
                                           UnicycleController::offset_point),
                         [](const ::testing::TestParamInfo<UnicycleController>& controller) {
                           switch (controller.param) {
                             case UnicycleController::lab:
                               return std::string("lab");
                             case UnicycleController::saturated:
                               return std::string("saturated");
                             case UnicycleController::offset_point:
                               return std::string("offset_point");
                           }
                           return std::string();
                         });

/// With dt = 0.4 one Euler step takes the robot from (2, 2) to (5.2, 5.2), straight through the
/// disc at (4, 4): the end-point check misses it, the swept check does not.
TEST(Collisions, SweptChecksCatchAStepThatJumpsAnObstacle) {
  SimulationInput input;
  input.field = {.environment = {.goal = {6, 6}, .obstacles = {{.center = {4, 4}, .radius = 0.3}}},
                 .terms = {QuadraticAttraction{1.0}}};
  input.start.position = {2, 2};
  input.settings = {.dt = 0.4, .steps = 5};
  const SimulationResult jumped = simulate(input);
  EXPECT_NE(jumped.outcome, Outcome::collided);
  EXPECT_GT(jumped.trajectory.states[1].position.x(), 4.3);
  input.settings.collision = CollisionCheck::swept;
  const SimulationResult caught = simulate(input);
  EXPECT_EQ(caught.outcome, Outcome::collided);
  EXPECT_EQ(caught.metrics.steps, 0);
}

TEST(Collisions, AStepCapKeepsTheRobotOffTheRim) {
  SimulationInput input;
  input.field = {.environment = {.goal = {6, 6}, .obstacles = {{.center = {4, 4}, .radius = 0.3}}},
                 .terms = {QuadraticAttraction{1.0}}};
  input.start.position = {2, 2};
  input.settings = {.dt = 0.4, .steps = 50, .max_step_fraction = 0.5};
  const SimulationResult result = simulate(input);
  const std::vector<RobotState>& states = result.trajectory.states;
  for (std::size_t k = 1; k < states.size(); ++k) {
    const double before = clearance(input.field.environment.obstacles[0], states[k - 1].position);
    ASSERT_LE((states[k].position - states[k - 1].position).norm(), 0.5 * before + 1e-12) << k;
  }
  EXPECT_NE(result.outcome, Outcome::collided);
}

/// The trap of discs with a start in front of its opening.
SimulationInput trapped_start() {
  SimulationInput input = testing::disc_trap();
  input.start.position = {1.5, 5.05};
  input.settings.steps = 3000;
  return input;
}

TEST(Escapes, ARandomWalkGetsOutOfATrapOfDiscs) {
  SimulationInput input = trapped_start();
  const SimulationResult trapped = simulate(input);
  EXPECT_EQ(trapped.outcome, Outcome::stalled);
  EXPECT_TRUE(trapped.escapes.empty());
  input.settings.escape = {.method = EscapeMethod::random_walk, .speed = 2.0};
  const SimulationResult escaped = simulate(input);
  EXPECT_EQ(escaped.outcome, Outcome::reached);
  ASSERT_FALSE(escaped.escapes.empty());
  EXPECT_LE(static_cast<int>(escaped.escapes.size()), input.settings.escape.max_escapes);
  // The first escape starts where the plain run stalled, and the walk never enters a disc.
  EXPECT_LT((escaped.escapes[0].position - trapped.trajectory.states.back().position).norm(), 0.05);
  for (const RobotState& state : escaped.trajectory.states) {
    ASSERT_FALSE(touches_any(input.field.environment.obstacles, state.position));
  }
  // The same seed, the same run; another seed, another walk.
  EXPECT_EQ(simulate(input).trajectory.states.back().position,
            escaped.trajectory.states.back().position);
  input.settings.escape.seed = 7;
  EXPECT_NE(simulate(input).trajectory.states.back().position,
            escaped.trajectory.states.back().position);
}

TEST(Escapes, AVirtualObstacleLiftsTheMinimumTheRobotStalledIn) {
  SimulationInput input = trapped_start();
  input.settings.escape = {.method = EscapeMethod::virtual_obstacle, .max_escapes = 1};
  const SimulationResult result = simulate(input);
  ASSERT_EQ(result.escapes.size(), 1u);
  const Escape& escape = result.escapes.front();
  const RobotState& at_escape = result.trajectory.states[static_cast<std::size_t>(escape.step)];
  EXPECT_EQ(at_escape.position, escape.position);
  double farthest = 0.0;
  for (std::size_t k = static_cast<std::size_t>(escape.step); k < result.trajectory.states.size();
       ++k) {
    farthest = std::max(farthest, (result.trajectory.states[k].position - escape.position).norm());
  }
  EXPECT_GT(farthest, 0.1);  // pushed off the minimum
}

/// The collinear saddle (report, Question 2.4): with the obstacle on the start-goal line the robot
/// is held in front of it; the vortex slides it round.
TEST(Vortex, SlidesTheRobotPastTheSaddleOnTheStartGoalLine) {
  SimulationInput input = lab_integrator_one_point_obstacle();
  input.field.environment.obstacles = {{.center = {4, 3.5}, .radius = 0.3}};
  input.settings.steps = 600;
  input.field.terms = {QuadraticAttraction{1.0}, KhatibRepulsion{2.0, 1.5}};
  const SimulationResult held = simulate(input);
  EXPECT_NE(held.outcome, Outcome::reached);
  input.field.terms.push_back(VortexTerm{2.0, 1.5});
  const SimulationResult slid = simulate(input);
  EXPECT_EQ(slid.outcome, Outcome::reached);
}

/// Behind the obstacle the robot crosses the line from the obstacle to the goal; a sense chosen
/// by side would flip there, the encounter's sense does not.
TEST(Vortex, KeepsItsSenseForTheWholeEncounter) {
  const Disc disc{.center = {4, 4}, .radius = 0.3};
  const Vec2 goal{6, 6};
  EXPECT_EQ(vortex_sense(disc, goal, {3.9, 3.5}), -1);  // below the line: counterclockwise
  EXPECT_EQ(vortex_sense(disc, goal, {3.5, 3.9}), 1);   // above it: clockwise
  const Environment environment{.goal = goal, .obstacles = {disc}};
  const PotentialField field{environment, {VortexTerm{2.0, 1.5}}};
  const FieldMemory recorded{.vortex_senses = {{-1}}};
  const Vec2 above{3.5, 4.2};
  const Vec2 by_side = gradient(field, above).value();
  const Vec2 kept = gradient(field, above, recorded).value();
  EXPECT_NEAR((kept + by_side).norm(), 0.0, 1e-12);  // the recorded sense wins
}

}  // namespace
}  // namespace apfield
