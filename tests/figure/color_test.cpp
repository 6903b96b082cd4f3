#include "apfield/figure/color.h"

#include <cmath>

#include <gtest/gtest.h>

namespace apfield {
namespace {

void expect_color(const Color& c, double r, double g, double b) {
  EXPECT_NEAR(c.red, r, 1e-6);
  EXPECT_NEAR(c.green, g, 1e-6);
  EXPECT_NEAR(c.blue, b, 1e-6);
}

/// Relative luminance (WCAG) of an sRGB colour.
double luminance(const Color& c) {
  auto linear = [](double x) {
    return x <= 0.04045 ? x / 12.92 : std::pow((x + 0.055) / 1.055, 2.4);
  };
  return 0.2126 * linear(c.red) + 0.7152 * linear(c.green) + 0.0722 * linear(c.blue);
}

TEST(ColorAt, ViridisMatchesMatplotlibsTable) {
  expect_color(color_at(ColorMap::viridis, 0.0), 0.267004, 0.004874, 0.329415);
  expect_color(color_at(ColorMap::viridis, 1.0), 0.993248, 0.906157, 0.143936);
  expect_color(color_at(ColorMap::viridis, 128.0 / 255.0), 0.127568, 0.566949, 0.550556);
}

TEST(ColorAt, ViridisGetsLighterAllTheWay) {
  double previous = -1.0;
  for (int k = 0; k <= 100; ++k) {
    const double l = luminance(color_at(ColorMap::viridis, k / 100.0));
    EXPECT_GT(l, previous) << k;
    previous = l;
  }
}

TEST(ColorAt, CoolWarmRunsFromBlueThroughGreyToRed) {
  const Color cool = color_at(ColorMap::coolwarm, 0.0);
  const Color middle = color_at(ColorMap::coolwarm, 128.0 / 255.0);
  const Color warm = color_at(ColorMap::coolwarm, 1.0);
  EXPECT_GT(cool.blue, cool.red);
  EXPECT_GT(warm.red, warm.blue);
  expect_color(middle, 0.867428, 0.864377, 0.862602);
}

TEST(ColorAt, ClampsOutOfRangeAndNonFiniteInput) {
  EXPECT_EQ(color_at(ColorMap::viridis, -3.0), color_at(ColorMap::viridis, 0.0));
  EXPECT_EQ(color_at(ColorMap::viridis, 7.0), color_at(ColorMap::viridis, 1.0));
  EXPECT_EQ(color_at(ColorMap::viridis, std::nan("")), color_at(ColorMap::viridis, 0.0));
}

TEST(ToHex, WritesSixDigits) {
  EXPECT_EQ(to_hex({1, 0.5, 0}), "#ff8000");
  EXPECT_EQ(to_hex({0, 0, 0, 0.2}), "#000000");
}

}  // namespace
}  // namespace apfield
