#include "apfield/core/outcome.h"

#include <set>
#include <string_view>

#include <gtest/gtest.h>

namespace apfield {
namespace {

TEST(Outcome, NamesRoundTrip) {
  for (Outcome outcome : kOutcomes) EXPECT_EQ(outcome_from_string(to_string(outcome)), outcome);
}

TEST(Outcome, EveryOutcomeHasItsOwnNameAndLabel) {
  std::set<std::string_view> names;
  std::set<std::string_view> labels;
  for (Outcome outcome : kOutcomes) {
    EXPECT_FALSE(to_string(outcome).empty());
    EXPECT_FALSE(outcome_label(outcome).empty());
    names.insert(to_string(outcome));
    labels.insert(outcome_label(outcome));
  }
  EXPECT_EQ(names.size(), kOutcomes.size());
  EXPECT_EQ(labels.size(), kOutcomes.size());
}

TEST(Outcome, ALabelSaysWhatTheShortNameAbbreviates) {
  EXPECT_EQ(outcome_label(Outcome::max_steps), "not reached in time");
  EXPECT_EQ(outcome_label(Outcome::stalled), "stalled");
}

TEST(Outcome, NamesAreTheDocumentedOnes) {
  EXPECT_EQ(to_string(Outcome::max_steps), "max_steps");
  EXPECT_EQ(to_string(Outcome::stalled), "stalled");
  EXPECT_EQ(outcome_from_string("trapped"), std::nullopt);
}

}  // namespace
}  // namespace apfield
