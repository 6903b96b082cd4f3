#include "apfield/core/scenario.h"

#include <gtest/gtest.h>

namespace apfield {
namespace {

TEST(Workspace, ContainsItsEdgesAndNothingBeyond) {
  const Workspace workspace{.x_min = 0, .x_max = 10, .y_min = -1, .y_max = 1};
  EXPECT_TRUE(contains(workspace, {0, -1}));
  EXPECT_TRUE(contains(workspace, {10, 1}));
  EXPECT_TRUE(contains(workspace, {5, 0}));
  EXPECT_FALSE(contains(workspace, {10.001, 0}));
  EXPECT_FALSE(contains(workspace, {5, -1.5}));
}

}  // namespace
}  // namespace apfield
