#include "apfield/figure/ticks.h"

#include <gtest/gtest.h>

namespace apfield {
namespace {

TEST(NiceStep, RoundsUpToOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(nice_step(0.9), 1.0);
  EXPECT_DOUBLE_EQ(nice_step(1.0), 1.0);
  EXPECT_DOUBLE_EQ(nice_step(1.1), 2.0);
  EXPECT_DOUBLE_EQ(nice_step(2.5), 5.0);
  EXPECT_DOUBLE_EQ(nice_step(6.0), 10.0);
  EXPECT_DOUBLE_EQ(nice_step(0.013), 0.02);
  EXPECT_DOUBLE_EQ(nice_step(0.2 / 0.1 * 0.1), 0.2);
  EXPECT_DOUBLE_EQ(nice_step(3e6), 5e6);
}

TEST(NiceTicks, CoverTheLabsWorkspace) {
  const Ticks ticks = nice_ticks(0, 10, 6);
  EXPECT_EQ(ticks.values, (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(ticks.labels, (std::vector<std::string>{"0", "2", "4", "6", "8", "10"}));
}

TEST(NiceTicks, NeverExceedTheBudgetAndStayInRange) {
  for (double max : {1.0, 3.7, 10.0, 123.0, 0.05}) {
    for (int budget = 2; budget <= 11; ++budget) {
      const Ticks ticks = nice_ticks(-max / 3, max, budget);
      EXPECT_LE(static_cast<int>(ticks.values.size()), budget) << max << " " << budget;
      EXPECT_GE(ticks.values.size(), 2u) << max << " " << budget;
      for (double v : ticks.values) {
        EXPECT_GE(v, -max / 3 - 1e-12);
        EXPECT_LE(v, max + 1e-12);
      }
    }
  }
}

TEST(NiceTicks, FindAtLeastTwoTicksInANarrowRange) {
  // Steps of 1 and 0.5 leave [0.3, 0.9] with fewer than two ticks; 0.2 gives three.
  const Ticks ticks = nice_ticks(0.3, 0.9, 2);
  EXPECT_EQ(ticks.labels, (std::vector<std::string>{"0.4", "0.6", "0.8"}));
}

TEST(NiceTicks, LabelsCarryJustEnoughDecimals) {
  EXPECT_EQ(nice_ticks(0, 1, 6).labels,
            (std::vector<std::string>{"0.0", "0.2", "0.4", "0.6", "0.8", "1.0"}));
  EXPECT_EQ(nice_ticks(-2, 2, 5).labels.front(), "\u22122");
}

TEST(FormatTick, UsesTheMinusSignAndNeverPrintsMinusZero) {
  EXPECT_EQ(format_tick(-1.5, 1), "\u22121.5");
  EXPECT_EQ(format_tick(-0.0, 0), "0");
  EXPECT_EQ(format_tick(-1e-17, 2), "0.00");
  EXPECT_EQ(format_tick(3, 0), "3");
}

}  // namespace
}  // namespace apfield
