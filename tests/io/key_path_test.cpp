#include "key_path.h"

#include <gtest/gtest.h>

namespace apfield::detail {
namespace {

TEST(SetAtPath, SetsACopyOfTheValueAndCreatesMissingSections) {
  YAML::Node root = YAML::Load("robot: {model: integrator}");
  const YAML::Node values = YAML::Load("[1, 5]");
  ASSERT_FALSE(set_at_path(root, parse_key_path("potential.repulsive.weight"), values[1],
                           "potential.repulsive.weight"));
  const YAML::Node set = root["potential"]["repulsive"]["weight"];
  EXPECT_EQ(set.as<double>(), 5.0);
  // The same node would tie the two documents' memory together for as long as either lives: a
  // sweep setting one value into thousands of copies then holds every copy at once.
  EXPECT_FALSE(set.is(values[1]));
}

TEST(SetAtPath, NamesAPathThatLeadsNowhere) {
  YAML::Node root = YAML::Load("obstacles: [{center: [1, 1], radius: 0}]");
  const YAML::Node value = YAML::Load("2");
  EXPECT_EQ(set_at_path(root, parse_key_path("obstacles[1].radius"), value, "obstacles[1].radius"),
            "'obstacles[1].radius' indexes past the end of its list (1 items)");
  EXPECT_EQ(set_at_path(root, parse_key_path("obstacles.radius"), value, "obstacles.radius"),
            "'obstacles.radius' does not name a value in this scenario");
}

}  // namespace
}  // namespace apfield::detail
