#include "apfield/figure/metric_label.h"

#include <set>
#include <string>

#include <gtest/gtest.h>

namespace apfield {
namespace {

TEST(MetricLabel, EveryMetricHasItsOwnAxisLabel) {
  std::set<std::string> labels;
  for (Metric metric : all_metrics()) {
    const std::string label(metric_axis_label(metric));
    EXPECT_FALSE(label.empty()) << to_string(metric);
    EXPECT_TRUE(labels.insert(label).second) << label;
  }
  EXPECT_EQ(metric_axis_label(Metric::path_length), "path length [m]");
}

}  // namespace
}  // namespace apfield
