#include "apfield/core/outcome.h"

#include <gtest/gtest.h>

namespace apfield {
namespace {

TEST(Outcome, NamesRoundTrip) {
  for (Outcome outcome : {Outcome::reached, Outcome::stalled, Outcome::max_steps, Outcome::collided,
                          Outcome::diverged}) {
    EXPECT_EQ(outcome_from_string(to_string(outcome)), outcome);
  }
}

TEST(Outcome, NamesAreTheDocumentedOnes) {
  EXPECT_EQ(to_string(Outcome::max_steps), "max_steps");
  EXPECT_EQ(to_string(Outcome::stalled), "stalled");
  EXPECT_EQ(outcome_from_string("trapped"), std::nullopt);
}

}  // namespace
}  // namespace apfield
