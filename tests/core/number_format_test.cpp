#include "apfield/core/number_format.h"

#include <array>
#include <cmath>
#include <cstdlib>
#include <random>
#include <string>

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

std::string tidy_text(double x) {
  std::array<char, kMaxTidyChars> text{};
  return {text.data(), to_chars_tidy(text.data(), x)};
}

TEST(ToCharsTidy, WritesWhatShortestOfTidyWrites) {
  for (double x : {0.0,
                   -0.0,
                   1.0,
                   299.0,
                   100000.0,
                   1e-05,
                   0.0005,
                   191 * 0.01,
                   0.1 + 0.2,
                   1.0 / 3.0,
                   -2.0 / 3.0,
                   9.9999999999995,
                   0.99999999999951,
                   123456789012345.0,
                   1e22,
                   1e-300,
                   5e-324,
                   HUGE_VAL,
                   -HUGE_VAL,
                   std::nan("")}) {
    EXPECT_EQ(tidy_text(x), shortest(tidy(x))) << shortest(x);
  }
  std::mt19937_64 random(16);
  std::uniform_real_distribution<double> mantissa(1.0, 10.0);
  std::uniform_int_distribution<int> exponent(-300, 17);
  for (int i = 0; i < 200'000; ++i) {
    const double x = (i % 2 ? 1 : -1) * mantissa(random) * std::pow(10.0, exponent(random));
    ASSERT_EQ(tidy_text(x), shortest(tidy(x))) << shortest(x);
    const double steps = std::floor(mantissa(random) * 1000) * 0.01;  // decimal arithmetic
    ASSERT_EQ(tidy_text(steps), shortest(tidy(steps))) << shortest(steps);
  }
}

TEST(ToCharsTidy, RoundsTailsNearAHalfTheExactWay) {
  // 12 digits, then a tail of about a half: the exact value decides, as snprintf's does.
  for (const char* text : {"1.234567890125", "1.23456789012500001", "1.23456789012499999",
                           "9.999999999995", "0.0001234567890125", "2.000000000005e-7"}) {
    const double x = std::strtod(text, nullptr);
    EXPECT_EQ(tidy_text(x), shortest(tidy(x))) << text;
  }
  std::mt19937_64 random(5);
  std::uniform_int_distribution<long long> digits(100'000'000'000, 999'999'999'999);
  std::uniform_int_distribution<int> exponent(-20, 20);
  for (int i = 0; i < 20'000; ++i) {
    const std::string half =
        std::to_string(digits(random)) + "5e" + std::to_string(exponent(random));
    const double x = std::strtod(half.c_str(), nullptr);
    for (double near : {std::nextafter(x, 0.0), x, std::nextafter(x, HUGE_VAL)}) {
      ASSERT_EQ(tidy_text(near), shortest(tidy(near))) << half;
    }
  }
}

}  // namespace
}  // namespace apfield
