#include "apfield/figure/marks.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "support/lab_fixtures.h"
#include <gtest/gtest.h>

#include "apfield/figure/animation_builder.h"
#include "apfield/figure/figure_builder.h"

namespace apfield {
namespace {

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

using Matrix = std::array<std::array<double, 3>, 3>;

/// Machado, Oliveira and Fernandes (2009), severity 1, applied to linear RGB.
constexpr Matrix kDeuteranopia{{{0.367322, 0.860646, -0.227968},
                                {0.280085, 0.672501, 0.047413},
                                {-0.011820, 0.042940, 0.968881}}};
constexpr Matrix kProtanopia{{{0.152286, 1.052583, -0.204868},
                              {0.114503, 0.786281, 0.099216},
                              {-0.003882, -0.048116, 1.051998}}};

double to_linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

/// CIELAB (D65) of a linear RGB colour.
std::array<double, 3> lab(const std::array<double, 3>& rgb) {
  const double x = 0.4124564 * rgb[0] + 0.3575761 * rgb[1] + 0.1804375 * rgb[2];
  const double y = 0.2126729 * rgb[0] + 0.7151522 * rgb[1] + 0.0721750 * rgb[2];
  const double z = 0.0193339 * rgb[0] + 0.1191920 * rgb[1] + 0.9503041 * rgb[2];
  auto f = [](double t) {
    constexpr double d = 6.0 / 29.0;
    return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29.0;
  };
  const double fx = f(x / 0.95047), fy = f(y), fz = f(z / 1.08883);
  return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
}

/// The colour as a dichromat of `deficiency` sees it, in CIELAB.
std::array<double, 3> seen(const Color& color, const Matrix& deficiency) {
  const std::array<double, 3> linear{to_linear(color.red), to_linear(color.green),
                                     to_linear(color.blue)};
  std::array<double, 3> simulated{};
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) simulated[i] += deficiency[i][j] * linear[j];
    simulated[i] = std::clamp(simulated[i], 0.0, 1.0);
  }
  return lab(simulated);
}

/// The least CIE76 ΔE between any two of the colours as a dichromat of `deficiency` sees them.
double least_difference(const std::vector<Color>& colors, const Matrix& deficiency) {
  double least = INFINITY;
  for (std::size_t a = 0; a < colors.size(); ++a) {
    for (std::size_t b = a + 1; b < colors.size(); ++b) {
      const auto p = seen(colors[a], deficiency);
      const auto q = seen(colors[b], deficiency);
      least = std::min(least, std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]));
    }
  }
  return least;
}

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
