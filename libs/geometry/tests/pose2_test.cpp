#include <gtest/gtest.h>

#include <numbers>

#include "pnlidar/geometry/pose2.h"

namespace pnlidar::geometry {
namespace {

TEST(Pose2, ComposeAndBetweenAreInverse) {
  const Pose2 a{1.0, 2.0, 2.5}, b{-3.0, 0.5, -2.9};
  const Pose2 back = compose(a, between(a, b));
  EXPECT_NEAR(back.x, b.x, 1e-12);
  EXPECT_NEAR(back.y, b.y, 1e-12);
  EXPECT_NEAR(back.yaw, b.yaw, 1e-12);
  EXPECT_NEAR(turn({0, 0, 3.1}, {0, 0, -3.1}), 2 * std::numbers::pi - 6.2, 1e-12);
}

TEST(Pose2, AMotionIsExpressedInTheBasesFrame) {
  // Facing +y, one metre forward is one metre along +y.
  const Pose2 moved = compose({2.0, 1.0, std::numbers::pi / 2}, {1.0, 0.0, 0.0});
  EXPECT_NEAR(moved.x, 2.0, 1e-12);
  EXPECT_NEAR(moved.y, 2.0, 1e-12);
  EXPECT_NEAR(distance(moved, {2.0, 1.0, 0.0}), 1.0, 1e-12);
}

}  // namespace
}  // namespace pnlidar::geometry
