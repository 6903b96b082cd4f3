#include "apfield/figure/basin_figure.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "support/color_vision.h"
#include <gtest/gtest.h>

#include "apfield/core/outcome.h"

namespace apfield {
namespace {

using testing::difference;
using testing::kDeuteranopia;
using testing::kGreyscale;
using testing::kProtanopia;
using testing::least_difference;

// ΔE asked of outcome colours: 20 keeps two categories apart at a glance under deuteranopia and
// protanopia, for one another and for the viridis of a time map; a greyscale print has only
// lightness to tell them by, and keeps 12 between any two.
constexpr double kLeastColourDeltaE = 20.0;
constexpr double kLeastGreyDeltaE = 12.0;

std::vector<Color> outcome_colors() {
  std::vector<Color> colors;
  for (Outcome outcome : kOutcomes) colors.push_back(outcome_color(outcome));
  return colors;
}

/// The least ΔE between `color` and any of viridis' 256 entries, as a reader with `deficiency`
/// sees them.
double least_difference_from_viridis(const Color& color, const testing::Matrix& deficiency) {
  double least = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 256; ++k) {
    least = std::min(least, difference(color, color_at(ColorMap::viridis, k / 255.0), deficiency));
  }
  return least;
}

TEST(OutcomeColours, StayApartUnderDeuteranopiaProtanopiaAndInGrey) {
  EXPECT_GE(least_difference(outcome_colors(), kDeuteranopia), kLeastColourDeltaE);
  EXPECT_GE(least_difference(outcome_colors(), kProtanopia), kLeastColourDeltaE);
  EXPECT_GE(least_difference(outcome_colors(), kGreyscale), kLeastGreyDeltaE);
}

// A time map colours reached cells by viridis and every other outcome by its category.
TEST(OutcomeColours, StandApartFromViridisUnderDeuteranopiaAndProtanopia) {
  for (Outcome outcome : kOutcomes) {
    if (outcome == Outcome::reached) continue;
    EXPECT_GE(least_difference_from_viridis(outcome_color(outcome), kDeuteranopia),
              kLeastColourDeltaE)
        << outcome_label(outcome);
    EXPECT_GE(least_difference_from_viridis(outcome_color(outcome), kProtanopia),
              kLeastColourDeltaE)
        << outcome_label(outcome);
  }
}

// The reddish purple collided cells had read, to a deuteranope, as viridis at about 1.2 s.
TEST(OutcomeColours, TheOldCollidedColourFailsTheSameTest) {
  EXPECT_LT(least_difference_from_viridis({0.80, 0.47, 0.65}, kDeuteranopia), kLeastColourDeltaE);
}

}  // namespace
}  // namespace apfield
