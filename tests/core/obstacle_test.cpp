#include "apfield/core/obstacle.h"

#include <gtest/gtest.h>

namespace apfield {
namespace {

TEST(Clearance, IsTheSignedDistanceToTheRim) {
  const Disc disc{.center = {1, 2}, .radius = 0.5};
  EXPECT_DOUBLE_EQ(clearance(disc, {4, 6}), 4.5);
  EXPECT_DOUBLE_EQ(clearance(disc, {1.5, 2}), 0.0);
  EXPECT_DOUBLE_EQ(clearance(disc, {1, 2}), -0.5);
}

TEST(Touches, CountsTheRimAsInside) {
  const Disc disc{.center = {0, 0}, .radius = 1};
  EXPECT_TRUE(touches(disc, {0, 0}));
  EXPECT_TRUE(touches(disc, {1, 0}));
  EXPECT_FALSE(touches(disc, {1.0000001, 0}));
}

TEST(Touches, APointObstacleIsOnlyItsCentre) {
  const Disc point{.center = {4, 4}, .radius = 0};
  EXPECT_TRUE(touches(point, {4, 4}));
  EXPECT_FALSE(touches(point, {4, 4.000001}));
}

TEST(RimOffset, PointsFromTheNearestRimPointToTheRobot) {
  const Disc disc{.center = {1, 1}, .radius = 1};
  const Vec2 offset = rim_offset(disc, {4, 5});
  EXPECT_NEAR(offset.x(), 0.6 * 4, 1e-15);
  EXPECT_NEAR(offset.y(), 0.8 * 4, 1e-15);
}

TEST(RimOffset, ForAPointObstacleIsTheVectorFromTheCentre) {
  const Disc point{.center = {4, 4}, .radius = 0};
  const Vec2 offset = rim_offset(point, {2, 1});
  EXPECT_NEAR(offset.x(), -2, 1e-15);
  EXPECT_NEAR(offset.y(), -3, 1e-15);
}

}  // namespace
}  // namespace apfield
