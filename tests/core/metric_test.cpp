#include "apfield/core/metric.h"

#include <set>
#include <string>

#include <gtest/gtest.h>

namespace apfield {
namespace {

TEST(Metric, NamesAreUniqueAndReadBack) {
  std::set<std::string> names;
  for (Metric metric : all_metrics()) {
    const std::string name(to_string(metric));
    EXPECT_TRUE(names.insert(name).second) << name;
    EXPECT_EQ(metric_from_string(name), metric);
  }
  EXPECT_EQ(names.size(), 13u);
  EXPECT_FALSE(metric_from_string("path length"));
}

TEST(Metric, ValuesComeFromTheSummaryAndAreEmptyWhereTheRunHasNone) {
  RunSummary run;
  run.outcome_step = 150;
  run.metrics.path_length = 7.5;
  run.metrics.least_clearance = std::numeric_limits<double>::infinity();
  EXPECT_DOUBLE_EQ(*metric_value(run, 0.01, Metric::outcome_time), 1.5);
  EXPECT_EQ(metric_value(run, 0.01, Metric::path_length), 7.5);
  EXPECT_FALSE(metric_value(run, 0.01, Metric::time_to_reach));
  EXPECT_FALSE(metric_value(run, 0.01, Metric::least_clearance));
  EXPECT_FALSE(metric_value(run, 0.01, Metric::turn_effort));
}

}  // namespace
}  // namespace apfield
