#include "apfield/core/trajectory.h"

#include <gtest/gtest.h>

namespace apfield {
namespace {

TEST(PathLength, SumsTheSegments) {
  Trajectory trajectory;
  for (const Vec2& p : {Vec2{0, 0}, Vec2{3, 4}, Vec2{3, 6}}) {
    trajectory.states.push_back({.position = p});
  }
  EXPECT_DOUBLE_EQ(path_length(trajectory), 7.0);
}

TEST(PathLength, IsZeroForASingleState) {
  Trajectory trajectory;
  trajectory.states.push_back({.position = {1, 1}});
  EXPECT_EQ(path_length(trajectory), 0.0);
}

}  // namespace
}  // namespace apfield
