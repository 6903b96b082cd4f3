// The batch kernel's dynamics: every robot and controller with and without limits, both
// integrators, both collision checks and the step cap, checked start by start against
// simulate() in every instruction-set build; and escapes, which only the starts that stall take
// through simulate().
#include <array>
#include <atomic>
#include <cstddef>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "support/batch_expectations.h"
#include "support/lab_fixtures.h"
#include <gtest/gtest.h>

#include "apfield/core/batch_simulation.h"

namespace apfield {
namespace {

using testing::expect_every_build_matches_exact;
using testing::grid_starts;
using testing::lab_unicycle_two_disc_obstacles;
using testing::many_discs;

/// The robots the kernel steers: the integrator, and the unicycle under each controller.
enum class Steering { integrator, lab, saturated, offset_point };

/// Each Steering's name in the tests' names, in the enum's order.
constexpr std::array<std::string_view, 4> kSteeringNames{"integrator", "lab", "saturated",
                                                         "offset_point"};

std::string name_of(Steering steering) {
  return std::string(kSteeringNames.at(static_cast<std::size_t>(steering)));
}

/// One combination of robot, integrator, collision check, limits and step cap.
struct Dynamics {
  Steering steering;
  Integrator integrator;
  CollisionCheck collision;
  bool limited;
  bool capped;
};

/// The lab's two-disc workspace run with `dynamics` for the lab's 3 s, in steps of 0.05 s: long
/// enough for a fast robot to graze a disc between two states, which only the swept check sees.
/// The saturated controller parks within 0.3 m of the goal; the limits are those of the report's
/// Figure 5 plus an acceleration limit. The goal is off the grid's diagonal, which holds the disc
/// at (4, 4): a robot started on the diagonal with the lab's heading of 45 degrees would otherwise
/// drive through the goal, or park and coast through it, where its winding is a rounding tie, or
/// crawl head-on into that disc under the step cap until it stalls 3e-8 m from its rim, where
/// |grad U| is 1e15 and one ulp of position moves it by 1e-8.
SimulationInput two_disc_scenario(const Dynamics& dynamics) {
  SimulationInput input = lab_unicycle_two_disc_obstacles();
  input.field.environment.goal = {6.1, 5.9};
  if (dynamics.steering == Steering::integrator) {
    input.robot = IntegratorRobot{};
  } else {
    UnicycleRobot robot;
    robot.controller = dynamics.steering == Steering::lab ? UnicycleController::lab
                       : dynamics.steering == Steering::saturated
                           ? UnicycleController::saturated
                           : UnicycleController::offset_point;
    robot.dead_band = 0.3;
    robot.offset = 0.5;
    if (dynamics.limited) robot.limits = {.speed = 1.0, .turn_rate = 6.0, .acceleration = 1.5};
    input.robot = robot;
  }
  input.settings.dt = 0.05;
  input.settings.steps = 60;
  input.settings.integrator = dynamics.integrator;
  input.settings.collision = dynamics.collision;
  if (dynamics.capped) input.settings.max_step_fraction = 0.5;
  return input;
}

/// How many of `starts` simulate_batch runs through simulate() instead of the kernel.
std::size_t exact_runs_of(const SimulationInput& prototype, const std::vector<RobotState>& starts) {
  std::atomic<std::size_t> exact_runs{0};
  EXPECT_TRUE(simulate_batch(prototype, starts, {.exact_runs = &exact_runs}));
  return exact_runs.load();
}

class BatchDynamics : public ::testing::TestWithParam<Dynamics> {};

TEST_P(BatchDynamics, EveryKernelBuildMatchesTheExactRunAtEveryStart) {
  expect_every_build_matches_exact(two_disc_scenario(GetParam()), 16, 2);
}

TEST_P(BatchDynamics, NeverFallsBackToTheExactSimulator) {
  const SimulationInput prototype = two_disc_scenario(GetParam());
  EXPECT_EQ(exact_runs_of(prototype, grid_starts(prototype, 8)), 0u);
}

std::vector<Dynamics> every_combination() {
  std::vector<Dynamics> all;
  for (Steering steering :
       {Steering::integrator, Steering::lab, Steering::saturated, Steering::offset_point}) {
    for (Integrator integrator : {Integrator::euler, Integrator::rk4}) {
      for (CollisionCheck collision : {CollisionCheck::endpoint, CollisionCheck::swept}) {
        for (bool limited : {false, true}) {
          if (limited && steering == Steering::integrator) continue;  // it has no limits
          for (bool capped : {false, true}) {
            all.push_back({steering, integrator, collision, limited, capped});
          }
        }
      }
    }
  }
  return all;
}

INSTANTIATE_TEST_SUITE_P(EveryCombination, BatchDynamics, ::testing::ValuesIn(every_combination()),
                         [](const ::testing::TestParamInfo<Dynamics>& combination) {
                           const Dynamics& d = combination.param;
                           return name_of(d.steering) +
                                  (d.integrator == Integrator::rk4 ? "_rk4" : "_euler") +
                                  (d.collision == CollisionCheck::swept ? "_swept" : "_endpoint") +
                                  (d.limited ? "_limits" : "") + (d.capped ? "_capped" : "");
                         });

/// The fields the matrix below runs: every term of the kernel in at least one.
enum class Terms {
  conic_khatib,
  quadratic_ge_cui,
  hybrid_inverse,
  vortex,
  navigation,
  khatib_vortex
};

/// Each Terms' name in the tests' names, in the enum's order.
constexpr std::array<std::string_view, 6> kTermsNames{
    "conic_khatib", "ge_cui", "hybrid_inverse", "vortex", "navigation", "khatib_vortex"};

std::string name_of(Terms terms) {
  return std::string(kTermsNames.at(static_cast<std::size_t>(terms)));
}

/// The terms of `terms`. Among many discs the attraction and the repulsion are gentler: robots
/// that a strong attraction holds against a crowd of discs rattle between them in steps of 0.05 s,
/// and their runs turn on rounding.
std::vector<PotentialTerm> terms_of(Terms terms, bool many) {
  const double attraction = many ? 0.1 : 1.0;
  const double repulsion = many ? 0.1 : 1.0;
  const double influence = many ? 0.3 : 1.0;
  switch (terms) {
    case Terms::conic_khatib:
      return {ConicAttraction{many ? 0.5 : 1.0},
              KhatibRepulsion{.weight = repulsion, .influence = influence}};
    case Terms::quadratic_ge_cui:
      // |p - g|^2 multiplies the repulsion by up to 60 on the grid.
      return {
          QuadraticAttraction{attraction},
          GeCuiRepulsion{.weight = many ? 0.005 : 0.5, .influence = influence, .exponent = 2.0}};
    case Terms::hybrid_inverse:
      return {HybridAttraction{.weight = 2.0 * attraction, .threshold = 2.0},
              InverseRepulsion{0.5 * repulsion}};
    case Terms::vortex:
      // Without inverse repulsion among many discs: the vortex sends robots round the point discs
      // so close that the inverse term's gradient there is 1e38 and only its exponent is exact.
      // And a gentle vortex: twice as strong, it swings the integrator round a point disc with
      // commands of up to 60 m/s under RK4, a chaotic orbit that magnifies a last-bit difference
      // (Clang reassociates the kernel's slope * (vx / n), GCC does not) 1e7 times in 3 s.
      if (many) {
        return {QuadraticAttraction{attraction},
                VortexTerm{.weight = 0.1 * repulsion, .influence = 0.4}};
      }
      return {QuadraticAttraction{attraction}, InverseRepulsion{0.2},
              VortexTerm{.weight = 1.0, .influence = 1.0}};
    case Terms::navigation:
      return {NavigationFunction{.k = 4.0, .bound = {.center = {5, 5}, .radius = 6.0}}};
    case Terms::khatib_vortex:
      return {QuadraticAttraction{attraction},
              KhatibRepulsion{.weight = 0.2 * repulsion, .influence = 0.3},
              VortexTerm{.weight = 0.2 * repulsion, .influence = 0.4}};
  }
  return {};
}

/// One cell of the matrix: terms, robot, integrator, collision check, and few discs or many.
struct Combination {
  Terms terms;
  Steering steering;
  Integrator integrator;
  CollisionCheck collision;
  bool many;
};

/// The grid's side in the matrix: small, for 192 combinations to run in a few seconds.
constexpr int kMatrixGrid = 10;

/// `combination` in the terms tests' workspace (three discs, the goal off the grid's diagonal) or
/// among 100 discs looked up through the kernel's index; the unicycle with limits. Among many discs
/// the step is capped too: the cap needs each lane's nearest disc, which the index must find. Runs
/// stop at the goal: a robot on conic attraction steps straight through the goal, where its winding
/// is a rounding tie. Among many discs a few offset-point robots under Euler steps are steered
/// through a small disc by their point ahead, beyond it, and crawl into it under the cap until they
/// stall 1e-16 to 1e-9 m from its rim, where |grad U| is 1e17 to 1e45: those runs match only
/// because the kernel computes them to the bit as simulate() does. A shorter offset avoids that,
/// but then hardly a step is capped.
SimulationInput matrix_scenario(const Combination& c) {
  SimulationInput input = two_disc_scenario({c.steering, c.integrator, c.collision, true, c.many});
  input.field.environment.obstacles = {{.center = {4, 4}, .radius = 0.2},
                                       {.center = {6, 4}, .radius = 0.2},
                                       {.center = {3, 7}, .radius = 0.5}};
  if (c.many) input.field.environment.obstacles = many_discs(grid_starts(input, kMatrixGrid));
  input.field.terms = terms_of(c.terms, c.many);
  input.settings.stop_at_goal = true;
  return input;
}

class BatchMatrix : public ::testing::TestWithParam<Combination> {};

TEST_P(BatchMatrix, EveryKernelBuildMatchesTheExactRunAtEveryStart) {
  const SimulationInput prototype = matrix_scenario(GetParam());
  expect_every_build_matches_exact(prototype, kMatrixGrid, 1);
}

std::vector<Combination> every_cell() {
  std::vector<Combination> all;
  for (Terms terms : {Terms::conic_khatib, Terms::quadratic_ge_cui, Terms::hybrid_inverse,
                      Terms::vortex, Terms::navigation, Terms::khatib_vortex}) {
    for (Steering steering :
         {Steering::integrator, Steering::lab, Steering::saturated, Steering::offset_point}) {
      for (Integrator integrator : {Integrator::euler, Integrator::rk4}) {
        for (CollisionCheck collision : {CollisionCheck::endpoint, CollisionCheck::swept}) {
          for (bool many : {false, true})
            all.push_back({terms, steering, integrator, collision, many});
        }
      }
    }
  }
  return all;
}

INSTANTIATE_TEST_SUITE_P(TermsTimesDynamics, BatchMatrix, ::testing::ValuesIn(every_cell()),
                         [](const ::testing::TestParamInfo<Combination>& cell) {
                           const Combination& c = cell.param;
                           return name_of(c.terms) + "_" + name_of(c.steering) +
                                  (c.integrator == Integrator::rk4 ? "_rk4" : "_euler") +
                                  (c.collision == CollisionCheck::swept ? "_swept" : "_endpoint") +
                                  (c.many ? "_many" : "_few");
                         });

/// Steps of 0.1 s among 100 discs, capped at half the clearance, with no term of finite range and a
/// safety distance of 1 cm: the discs the field needs are then only those below each lane's least
/// clearance so far, while the cap needs each lane's nearest disc wherever it stands.
TEST(BatchStepCap, FindsEachLanesNearestDiscThroughTheIndex) {
  for (Integrator integrator : {Integrator::euler, Integrator::rk4}) {
    SCOPED_TRACE(integrator == Integrator::rk4 ? "rk4" : "euler");
    SimulationInput prototype =
        two_disc_scenario({Steering::integrator, integrator, CollisionCheck::swept, false, true});
    prototype.field.environment.obstacles = many_discs(grid_starts(prototype, kMatrixGrid));
    prototype.field.terms = {QuadraticAttraction{1.0}, InverseRepulsion{0.001}};
    prototype.settings.dt = 0.1;
    prototype.settings.steps = 30;
    prototype.settings.safety_distance = 0.01;
    prototype.settings.stop_at_goal = true;
    expect_every_build_matches_exact(prototype, kMatrixGrid, 2);
  }
}

/// A lattice of 24 small discs every 2 m round the goal, barely repulsive, run for 5 s in steps of
/// 0.1 s: robots fly past discs between two states, and the swept check ends runs the end-point
/// check lets through.
SimulationInput disc_lattice(Steering steering, Integrator integrator, CollisionCheck collision) {
  SimulationInput input = two_disc_scenario({steering, integrator, collision, false, false});
  std::vector<Disc>& discs = input.field.environment.obstacles;
  discs.clear();
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      if (i != 3 || j != 3) discs.push_back({{1.0 + 2.0 * i, 1.0 + 2.0 * j}, 0.15});
    }
  }
  input.field.terms = {QuadraticAttraction{1.0}, InverseRepulsion{0.001}};
  if (auto* unicycle = std::get_if<UnicycleRobot>(&input.robot)) unicycle->heading_gain = 4.0;
  // Not pi/4: a robot starting on the goal's diagonal would drive through the goal itself, where
  // whether it crossed the ray the revolutions are counted from is a rounding tie.
  input.start.heading = 1.0;
  input.settings.dt = 0.1;
  input.settings.steps = 50;
  return input;
}

class BatchSweptCollisions : public ::testing::TestWithParam<std::tuple<Steering, Integrator>> {};

TEST_P(BatchSweptCollisions, MatchTheExactRunWhereStepsFlyPastDiscs) {
  const auto [steering, integrator] = GetParam();
  const SimulationInput swept = disc_lattice(steering, integrator, CollisionCheck::swept);
  const SimulationInput endpoint = disc_lattice(steering, integrator, CollisionCheck::endpoint);
  int caught = 0;
  for (const RobotState& start : grid_starts(swept, 16)) {
    SimulationInput a = swept;
    SimulationInput b = endpoint;
    a.start = b.start = start;
    if (simulate(a).metrics.steps != simulate(b).metrics.steps) ++caught;
  }
  EXPECT_GT(caught, 0) << "the swept check should end some runs the end-point check does not";
  expect_every_build_matches_exact(swept, 16, 2);
}

INSTANTIATE_TEST_SUITE_P(
    EveryRobot, BatchSweptCollisions,
    ::testing::Combine(::testing::Values(Steering::integrator, Steering::lab, Steering::saturated,
                                         Steering::offset_point),
                       ::testing::Values(Integrator::euler, Integrator::rk4)),
    [](const ::testing::TestParamInfo<std::tuple<Steering, Integrator>>& combination) {
      return name_of(std::get<0>(combination.param)) +
             (std::get<1>(combination.param) == Integrator::rk4 ? "_rk4" : "_euler");
    });

/// A pocket of discs between much of the grid and the goal, open towards the left: starts there
/// stall in it, the others reach the goal or stop at a disc.
SimulationInput escaping_trap(EscapeMethod method) {
  SimulationInput input = testing::disc_trap();
  input.settings.steps = 1500;
  input.settings.escape.method = method;
  return input;
}

class BatchEscapes : public ::testing::TestWithParam<EscapeMethod> {};

TEST_P(BatchEscapes, EveryKernelBuildMatchesTheExactRunAtEveryStart) {
  expect_every_build_matches_exact(escaping_trap(GetParam()), 16, 2);
}

/// simulate() runs again exactly the starts whose runs escape a stall before their last step.
TEST_P(BatchEscapes, RunsOnlyTheStallingStartsExactly) {
  const SimulationInput prototype = escaping_trap(GetParam());
  const std::vector<RobotState> starts = grid_starts(prototype, 16);
  std::size_t escaping = 0;
  for (const RobotState& start : starts) {
    SimulationInput input = prototype;
    input.start = start;
    const SimulationResult exact = simulate(input);
    if (!exact.escapes.empty() && exact.escapes.front().step < prototype.settings.steps) ++escaping;
  }
  EXPECT_EQ(exact_runs_of(prototype, starts), escaping);
  EXPECT_GT(escaping, 0u) << "some starts should stall in the trap";
  EXPECT_LT(escaping, starts.size() / 4) << "most starts should not stall";
}

INSTANTIATE_TEST_SUITE_P(BothMethods, BatchEscapes,
                         ::testing::Values(EscapeMethod::random_walk,
                                           EscapeMethod::virtual_obstacle),
                         [](const ::testing::TestParamInfo<EscapeMethod>& method) {
                           return std::string(method.param == EscapeMethod::random_walk
                                                  ? "random_walk"
                                                  : "virtual_obstacle");
                         });

}  // namespace
}  // namespace apfield
