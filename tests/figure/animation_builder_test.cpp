#include "apfield/figure/animation_builder.h"

#include <cmath>
#include <limits>
#include <numeric>

#include "support/lab_fixtures.h"
#include <gtest/gtest.h>

namespace apfield {
namespace {

using testing::lab_scenario;

double total_duration(const std::vector<AnimationFrame>& frames) {
  return std::accumulate(
      frames.begin(), frames.end(), 0.0,
      [](double sum, const AnimationFrame& frame) { return sum + frame.duration; });
}

TEST(PlanFrames, PlaysTheLabsThreeSecondsInTheShortestDefaultDuration) {
  // 299 steps of 0.01 s are 2.99 s, played in 4 s at 25 fps: 100 frames wanted, 3 steps a frame.
  const auto frames = plan_frames(299, 0.01, AnimationTiming{});
  ASSERT_TRUE(frames) << frames.error().message;
  ASSERT_EQ(frames.value().size(), 101u);
  EXPECT_EQ(frames.value()[0].step, 0u);
  EXPECT_EQ(frames.value()[1].step, 3u);
  EXPECT_EQ(frames.value()[99].step, 297u);
  EXPECT_EQ(frames.value()[100].step, 299u);  // the last step is always shown
  EXPECT_DOUBLE_EQ(frames.value()[0].duration, 0.04);
  EXPECT_DOUBLE_EQ(frames.value()[100].duration, 0.04 + 2.0);  // the hold
}

TEST(PlanFrames, APlainRunPlaysInSimulatedTimeWithinBounds) {
  // 8 s of simulated time: real time, 200 frames of one step of 0.04 s each.
  const auto real_time = plan_frames(200, 0.04, AnimationTiming{});
  ASSERT_TRUE(real_time);
  EXPECT_EQ(real_time.value().size(), 201u);
  // 100 s is played in about 12 s: 300 frames wanted, so 34 whole steps a frame, 295 frames.
  const auto long_run = plan_frames(10'000, 0.01, AnimationTiming{});
  ASSERT_TRUE(long_run);
  EXPECT_EQ(long_run.value()[1].step, 34u);
  EXPECT_NEAR(total_duration(long_run.value()) - 2.0, 12.0, 0.25);
}

TEST(PlanFrames, AStrideOverridesTheDuration) {
  AnimationTiming timing{.fps = 10, .duration = 100.0, .stride = 50, .hold = 0.5};
  const auto frames = plan_frames(120, 0.01, timing);
  ASSERT_TRUE(frames);
  ASSERT_EQ(frames.value().size(), 4u);  // steps 0, 50, 100, 120
  EXPECT_EQ(frames.value()[2].step, 100u);
  EXPECT_EQ(frames.value()[3].step, 120u);
  EXPECT_DOUBLE_EQ(total_duration(frames.value()), 4 * 0.1 + 0.5);
}

TEST(PlanFrames, AGivenDurationSetsTheFrameCount) {
  const auto frames = plan_frames(1000, 0.01, {.fps = 20, .duration = 2.0});
  ASSERT_TRUE(frames);
  EXPECT_EQ(frames.value().size(), 41u);  // 40 frames of 25 steps, and the last step
}

TEST(PlanFrames, ARunWithoutStepsIsOneFrame) {
  const auto frames = plan_frames(0, 0.01, AnimationTiming{});
  ASSERT_TRUE(frames);
  ASSERT_EQ(frames.value().size(), 1u);
  EXPECT_DOUBLE_EQ(frames.value()[0].duration, 2.04);
}

TEST(PlanFrames, RefusesTimingsOutsideTheLimits) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::pair<AnimationTiming, std::string>> bad{
      {{.fps = 0}, "frame rate"},
      {{.fps = 60}, "frame rate"},
      {{.fps = nan}, "frame rate"},
      {{.duration = 0.0}, "duration"},
      {{.duration = nan}, "duration"},
      {{.duration = 1e9}, "duration"},
      {{.stride = 0}, "stride"},
      {{.hold = -1}, "hold"},
      {{.hold = std::numeric_limits<double>::infinity()}, "hold"},
  };
  for (const auto& [timing, words] : bad) {
    const auto frames = plan_frames(100, 0.01, timing);
    ASSERT_FALSE(frames) << words;
    EXPECT_NE(frames.error().message.find(words), std::string::npos) << frames.error().message;
  }
  const auto too_many = plan_frames(1'000'000, 0.01, {.stride = 1});
  ASSERT_FALSE(too_many);
  EXPECT_NE(too_many.error().message.find("1000001 frames is more than the 5000"),
            std::string::npos)
      << too_many.error().message;
}

TEST(BuildAnimation, OneRunMovesItsRobotAlongItsTrailAndEndsWithTheOutcome) {
  const Scenario scenario = lab_scenario(testing::lab_unicycle_two_disc_obstacles());
  const SimulationResult result = simulate(scenario.simulation);
  FigureSpec spec;
  spec.show.push_back(FigureElement::pose);
  const auto animation = build_animation(spec, {{"", &scenario, &result}}, AnimationTiming{});
  ASSERT_TRUE(animation) << animation.error().message;
  const Animation& a = animation.value();
  ASSERT_EQ(a.scene.panels.size(), 1u);
  ASSERT_EQ(a.tracks.size(), 1u);
  const Track& track = a.tracks[0];
  EXPECT_EQ(track.trail.points.size(), result.trajectory.states.size());
  EXPECT_EQ(track.robot.polylines.size(), result.trajectory.states.size());
  EXPECT_EQ(track.trail.points.back(), result.trajectory.states.back().position);
  // The scene moves nothing: no path in it.
  for (const Layer& layer : a.scene.panels[0].layers)
    EXPECT_FALSE(std::holds_alternative<Path>(layer));
  // Start pose, start, goal, end (last frame only) and the goal's tolerance, in the static
  // figure's order.
  ASSERT_EQ(a.overlays.size(), 1u);
  ASSERT_EQ(a.overlays[0].size(), 5u);
  EXPECT_TRUE(std::holds_alternative<Lines>(a.overlays[0][0].layer));
  EXPECT_FALSE(a.overlays[0][1].last_frame_only);
  EXPECT_EQ(std::get<Markers>(a.overlays[0][2].layer).label, "goal");
  EXPECT_TRUE(a.overlays[0][3].last_frame_only);
  EXPECT_EQ(std::get<Lines>(a.overlays[0][4].layer).label, "goal tolerance (0.1 m)");
  EXPECT_EQ(a.frames.front().headings, std::vector<std::string>{"t = 0.00 s"});
  EXPECT_EQ(a.frames[1].headings, std::vector<std::string>{"t = 0.03 s"});
  EXPECT_EQ(
      a.frames.back().headings,
      std::vector<std::string>{"t = 2.99 s · " + std::string(result.outcome == Outcome::reached
                                                                 ? "reached"
                                                                 : "not reached in time")});
}

TEST(BuildAnimation, PanelsAnimateEachRunWithItsLabelAndOutcome) {
  Scenario slow = lab_scenario(testing::lab_integrator_one_point_obstacle());
  Scenario fast = slow;
  fast.simulation.settings.steps = 100;
  const SimulationResult slow_result = simulate(slow.simulation);
  const SimulationResult fast_result = simulate(fast.simulation);
  FigureSpec spec;
  spec.layout = VariationLayout::panels;
  const auto animation = build_animation(
      spec, {{"long", &slow, &slow_result}, {"short", &fast, &fast_result}}, AnimationTiming{});
  ASSERT_TRUE(animation);
  const Animation& a = animation.value();
  ASSERT_EQ(a.scene.panels.size(), 2u);
  EXPECT_TRUE(a.scene.panel_letters);
  ASSERT_EQ(a.tracks.size(), 2u);
  EXPECT_EQ(a.tracks[1].panel, 1u);
  EXPECT_EQ(a.tracks[1].robot.polylines.size(), 101u);  // it stops at its own end
  EXPECT_EQ(a.frames.back().step, 299u);                // while the longer run goes on
  EXPECT_EQ(a.frames[1].headings[0], "long: t = 0.03 s");
  EXPECT_EQ(a.frames.back().headings[1].rfind("short: t = 2.99 s · ", 0), 0u);
}

TEST(BuildAnimation, OverlaidRunsShareAPanelAndTheOutcomesAreCounted) {
  Scenario one = lab_scenario(testing::lab_integrator_one_point_obstacle());
  Scenario two = one;
  two.simulation.settings.steps = 10;
  const SimulationResult a_result = simulate(one.simulation);
  const SimulationResult b_result = simulate(two.simulation);
  const auto animation = build_animation(
      FigureSpec{}, {{"a", &one, &a_result}, {"b", &two, &b_result}}, AnimationTiming{});
  ASSERT_TRUE(animation);
  ASSERT_EQ(animation.value().scene.panels.size(), 1u);
  ASSERT_EQ(animation.value().tracks.size(), 2u);
  EXPECT_EQ(animation.value().tracks[1].trail.label, "b");
  EXPECT_NE(animation.value().tracks[0].trail.stroke.color.red,
            animation.value().tracks[1].trail.stroke.color.red);
  EXPECT_EQ(animation.value().frames.back().headings[0],
            "t = 2.99 s · 1 reached, 1 not reached in time");
}

TEST(BuildAnimation, ADivergedRunIsDrawnUpToItsLastFinitePosition) {
  Scenario scenario = lab_scenario(testing::lab_integrator_one_point_obstacle());
  SimulationResult result = simulate(scenario.simulation);
  result.trajectory.states.resize(20);
  result.trajectory.states.back().position = {std::numeric_limits<double>::infinity(), 1.0};
  result.outcome = Outcome::diverged;
  const auto animation = build_animation(FigureSpec{}, {{"", &scenario, &result}}, {});
  ASSERT_TRUE(animation);
  EXPECT_EQ(animation.value().tracks[0].trail.points.size(), 19u);
  EXPECT_EQ(animation.value().frames.back().step, 18u);
  EXPECT_EQ(animation.value().frames.back().headings[0], "t = 0.18 s · diverged");
}

TEST(Animates, TrajectoryMapsOnly) {
  FigureSpec map;
  EXPECT_TRUE(animates(map));
  FigureSpec field_only;
  field_only.show = {FigureElement::field, FigureElement::start};
  EXPECT_FALSE(animates(field_only));
  FigureSpec surface;
  surface.kind = FigureKind::surface;
  EXPECT_FALSE(animates(surface));
}

}  // namespace
}  // namespace apfield
