#include "apfield/core/number_format.h"

#include <cstdlib>

#include <gtest/gtest.h>

namespace apfield {
namespace {

TEST(Shortest, ReadsBackToTheSameDouble) {
  for (double x : {0.1, 0.1 + 0.2, 1.0 / 3.0, 2.0, 1e-05, 123456789.0, -0.0005}) {
    EXPECT_EQ(std::strtod(shortest(x).c_str(), nullptr), x) << shortest(x);
  }
  EXPECT_EQ(shortest(0.1), "0.1");
  EXPECT_EQ(shortest(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(shortest(2.0), "2");
}

TEST(Readable, KeepsSixSignificantDigits) {
  EXPECT_EQ(readable(0.1 + 0.2), "0.3");
  EXPECT_EQ(readable(1.0 / 3.0), "0.333333");
  EXPECT_EQ(readable(20.0), "20");
  EXPECT_EQ(readable(0.0005), "0.0005");  // where shortest() writes 5e-04
  EXPECT_EQ(readable(1e6), "1e+06");
}

TEST(Tidy, RoundsAwayTheErrorOfDecimalArithmetic) {
  EXPECT_EQ(tidy(191 * 0.01), 1.91);
  EXPECT_NE(191 * 0.01, 1.91);
}

}  // namespace
}  // namespace apfield
