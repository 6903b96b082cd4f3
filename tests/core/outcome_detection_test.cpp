#include "apfield/core/outcome_detection.h"

#include <gtest/gtest.h>

namespace apfield {
namespace {

SimulationSettings lab_settings() { return {.dt = 0.01, .steps = 299}; }

TEST(OutcomeWindows, AreLaidBackFromTheLastPlannedStep) {
  const SimulationSettings settings = lab_settings();
  EXPECT_EQ(window_steps(settings), 100);
  for (int k : {299, 199, 99}) EXPECT_TRUE(closes_window(k, settings)) << k;
  for (int k : {0, 100, 200, 298}) EXPECT_FALSE(closes_window(k, settings)) << k;
}

TEST(OutcomeWindows, AreAtLeastOneStep) {
  EXPECT_EQ(window_steps({.dt = 5.0, .outcome_window = 1.0}), 1);
}

TEST(OutcomeWindows, MotionWithoutProgressMeansMovingYetGoingNowhere) {
  const SimulationSettings s = lab_settings();  // still path per window: 0.05 m/s * 1 s
  auto window = [](double before, double after, double path, double displacement, double winding) {
    return WindowMotion{before, after, path, displacement, winding};
  };
  EXPECT_TRUE(moves_without_progress(window(1.0, 0.99, 0.5, 0.1, 0.0), s));    // back and forth
  EXPECT_TRUE(moves_without_progress(window(1.0, 1.2, 0.5, 0.1, 0.0), s));     // and away
  EXPECT_TRUE(moves_without_progress(window(0.3, 0.3, 0.5, 0.4, 2.0), s));     // round the goal
  EXPECT_FALSE(moves_without_progress(window(1.0, 0.9, 0.5, 0.1, 0.0), s));    // approaching
  EXPECT_FALSE(moves_without_progress(window(1.0, 1.0, 0.04, 0.0, 0.0), s));   // standing still
  EXPECT_FALSE(moves_without_progress(window(0.2, 0.19, 0.3, 0.29, 0.3), s));  // creeping one way
}

TEST(Winding, CountsCrossingsOfTheRayBehindTheGoal) {
  EXPECT_EQ(ray_crossing(-1, 0.5, -1, -0.5), 1.0);   // counterclockwise past pi
  EXPECT_EQ(ray_crossing(-1, -0.5, -1, 0.5), -1.0);  // clockwise
  EXPECT_EQ(ray_crossing(1, 0.5, 1, -0.5), 0.0);     // in front of the goal
  EXPECT_EQ(ray_crossing(-1, 0.5, -1, 0.25), 0.0);
}

/// Four quarter turns counterclockwise around the goal, and one and a half back.
TEST(Winding, UnwrapsTheAngleOverWholeTurns) {
  const double pi = std::numbers::pi;
  double crossings = 0.0;
  double x = 1.0;
  double y = 0.0;
  const double start = std::atan2(y, x);
  auto step = [&](double angle) {
    const double nx = std::cos(angle);
    const double ny = std::sin(angle);
    crossings += ray_crossing(x, y, nx, ny);
    x = nx;
    y = ny;
  };
  for (int k = 1; k <= 8; ++k) step(k * pi / 2);
  EXPECT_NEAR(unwrapped_angle(x, y, start, crossings), 4 * pi, 1e-12);
  for (int k = 7; k >= 5; --k) step(k * pi / 2);
  EXPECT_NEAR(unwrapped_angle(x, y, start, crossings), 2.5 * pi, 1e-12);
}

struct DecisionCase {
  const char* name;
  OutcomeEvidence evidence;
  Outcome outcome;
  int step;
};

/// Names the case in test output rather than the struct's bytes.
void PrintTo(const DecisionCase& c, std::ostream* os) { *os << c.name; }

class DecideOutcome : public ::testing::TestWithParam<DecisionCase> {};

TEST_P(DecideOutcome, FollowsTheRulesInOrder) {
  const DecisionCase& c = GetParam();
  const OutcomeDecision decision = decide_outcome(c.evidence, lab_settings());
  EXPECT_EQ(decision.outcome, c.outcome);
  EXPECT_EQ(decision.step, c.step);
}

// Evidence of a 299-step run, tolerance 0.1, window 100 steps.
INSTANTIATE_TEST_SUITE_P(
    Rules, DecideOutcome,
    ::testing::Values(
        DecisionCase{"collided_wins",
                     {.stopped = Outcome::collided, .steps = 40, .final_distance = 0.01},
                     Outcome::collided,
                     40},
        DecisionCase{"reached_at_settle_step",
                     {.steps = 299, .final_distance = 0.05, .settled_from = 150, .still_from = 299},
                     Outcome::reached,
                     150},
        DecisionCase{
            "still_for_a_window",
            {.steps = 299, .final_distance = 2, .final_gradient_norm = 1, .still_from = 199},
            Outcome::stalled,
            199},
        DecisionCase{
            "still_at_a_minimum",
            {.steps = 299, .final_distance = 2, .final_gradient_norm = 0.01, .still_from = 290},
            Outcome::stalled,
            290},
        DecisionCase{
            "small_gradient_but_moving",
            {.steps = 299, .final_distance = 2, .final_gradient_norm = 0.01, .still_from = 299},
            Outcome::max_steps,
            299},
        DecisionCase{
            "still_too_briefly",
            {.steps = 299, .final_distance = 2, .final_gradient_norm = 1, .still_from = 250},
            Outcome::max_steps,
            299},
        DecisionCase{"oscillating_from_its_first_window",
                     {.steps = 299,
                      .final_distance = 2,
                      .final_gradient_norm = 1,
                      .still_from = 299,
                      .oscillating_from = 99},
                     Outcome::oscillating,
                     99}),
    [](const ::testing::TestParamInfo<DecisionCase>& param) { return param.param.name; });

}  // namespace
}  // namespace apfield
