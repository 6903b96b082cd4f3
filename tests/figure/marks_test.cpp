#include "apfield/figure/marks.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "support/color_vision.h"
#include "support/lab_fixtures.h"
#include <gtest/gtest.h>

#include "apfield/figure/animation_builder.h"
#include "apfield/figure/figure_builder.h"

namespace apfield {
namespace {

using testing::kDeuteranopia;
using testing::kProtanopia;
using testing::least_difference;

TEST(MarkStyles, RowsFollowTheEnumOrder) {
  for (std::size_t k = 0; k < kMarkStyles.size(); ++k) {
    EXPECT_EQ(static_cast<std::size_t>(kMarkStyles[k].mark), k);
  }
  EXPECT_EQ(mark_style(Mark::saddle).label, "saddle");
}

TEST(MarkStyles, EveryMarkHasItsOwnShapeAndColour) {
  for (std::size_t a = 0; a < kMarkStyles.size(); ++a) {
    for (std::size_t b = a + 1; b < kMarkStyles.size(); ++b) {
      EXPECT_NE(kMarkStyles[a].shape, kMarkStyles[b].shape)
          << kMarkStyles[a].label << " and " << kMarkStyles[b].label;
      EXPECT_NE(kMarkStyles[a].fill, kMarkStyles[b].fill)
          << kMarkStyles[a].label << " and " << kMarkStyles[b].label;
    }
  }
}

const Markers& markers_labelled(const Axes& axes, const std::string& label) {
  for (const Layer& layer : axes.layers) {
    const auto* markers = std::get_if<Markers>(&layer);
    if (markers && markers->label == label) return *markers;
  }
  ADD_FAILURE() << "no markers labelled " << label;
  static const Markers none;
  return none;
}

// What a greyscale print keeps: the start, goal and end of a built figure and the robot of its
// animation each have a shape of their own, the table's.
TEST(BuiltFigures, DrawStartGoalEndAndRobotInFourDifferentShapes) {
  const Scenario scenario{
      .title = "Lab", .workspace = {}, .simulation = testing::lab_integrator_one_point_obstacle()};
  const SimulationResult result = simulate(scenario.simulation);
  const Figure figure = build_figure(FigureSpec{}, {{"", &scenario, &result}});
  const Axes& axes = figure.panels.front();
  const auto animation = build_animation(FigureSpec{}, {{"", &scenario, &result}}, {});
  ASSERT_TRUE(animation) << animation.error().message;
  const Lines& robot = animation.value().tracks.front().robot;
  ASSERT_EQ(robot.legend_outline, OutlineKind::triangle);
  ASSERT_EQ(robot.polylines.front().size(), 3u);  // a triangle, not the start's ring
  EXPECT_EQ(robot.fill, mark_style(Mark::robot).fill);

  const std::array shapes{markers_labelled(axes, "start").shape,
                          markers_labelled(axes, "goal").shape, markers_labelled(axes, "end").shape,
                          MarkerShape::triangle};
  for (std::size_t a = 0; a < shapes.size(); ++a) {
    for (std::size_t b = a + 1; b < shapes.size(); ++b) EXPECT_NE(shapes[a], shapes[b]);
  }
  EXPECT_EQ(markers_labelled(axes, "start").fill, mark_style(Mark::start).fill);
  EXPECT_EQ(markers_labelled(axes, "goal").fill, mark_style(Mark::goal).fill);
  EXPECT_EQ(markers_labelled(axes, "end").fill, mark_style(Mark::end).fill);
}

// --- colour vision deficiency --------------------------------------------------------------

// The least CIE76 ΔE asked of any two marks' colours: 2.3 is just noticeable, and 15 keeps marks a
// few points across apart at a glance. The closest pair of the four is the goal and the robot for
// a deuteranope, at 17.9 (the old start and goal: 6.9).
constexpr double kLeastDeltaE = 15.0;

TEST(MarkColours, StayApartUnderDeuteranopiaAndProtanopia) {
  const std::vector<Color> marks{mark_style(Mark::start).fill, mark_style(Mark::goal).fill,
                                 mark_style(Mark::end).fill, mark_style(Mark::robot).fill};
  EXPECT_GE(least_difference(marks, kDeuteranopia), kLeastDeltaE);
  EXPECT_GE(least_difference(marks, kProtanopia), kLeastDeltaE);
}

TEST(MarkColours, TheOldRedGreenAndOrangeFailTheSameTest) {
  const std::vector<Color> old{{0.84, 0.15, 0.16}, {0.17, 0.63, 0.17}, {1.0, 0.50, 0.05}};
  EXPECT_LT(least_difference(old, kDeuteranopia), kLeastDeltaE);  // start and goal: 6.9
  EXPECT_LT(least_difference(old, kProtanopia), kLeastDeltaE);    // goal and end: 4.2
}

}  // namespace
}  // namespace apfield
