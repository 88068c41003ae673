#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "path.hpp"

namespace pnlidar::sim::detail {
namespace {

const std::vector<Vec2> kL = {{0, 0}, {4, 0}, {4, 3}};  // 7 m long, a corner at (4, 0)

TEST(PathFollower, NoneStopsAtTheLastWaypoint) {
  const PathFollower path(kL, Repeat::none);
  EXPECT_DOUBLE_EQ(path.length(), 7.0);
  const auto middle = path.at(2.0);
  EXPECT_DOUBLE_EQ(middle.position.x, 2.0);
  EXPECT_DOUBLE_EQ(middle.direction.x, 1.0);
  EXPECT_FALSE(middle.stopped);
  const auto end = path.at(50.0);
  EXPECT_TRUE(end.stopped);
  EXPECT_DOUBLE_EQ(end.position.x, 4.0);
  EXPECT_DOUBLE_EQ(end.position.y, 3.0);
  EXPECT_DOUBLE_EQ(end.direction.x, 0.0);
  EXPECT_NEAR(end.heading, std::numbers::pi / 2, 1e-9);
}

TEST(PathFollower, LoopClosesThePolygon) {
  const PathFollower path(kL, Repeat::loop);
  EXPECT_DOUBLE_EQ(path.length(), 12.0);
  const auto back = path.at(12.0 + 9.5);  // 2.5 m along the closing 5 m edge from (4, 3)
  EXPECT_NEAR(back.position.x, 2.0, 1e-12);
  EXPECT_NEAR(back.position.y, 1.5, 1e-12);
}

TEST(PathFollower, PingpongWalksBackTheSameWay) {
  const PathFollower path(kL, Repeat::pingpong);
  const auto returning = path.at(7.0 + 1.0);
  EXPECT_NEAR(returning.position.x, 4.0, 1e-12);
  EXPECT_NEAR(returning.position.y, 2.0, 1e-12);
  EXPECT_NEAR(returning.direction.y, -1.0, 1e-12);
  EXPECT_NEAR(returning.heading, -std::numbers::pi / 2, 1e-9);
  const auto home = path.at(14.0);
  EXPECT_NEAR(home.position.x, 0.0, 1e-12);
}

TEST(PathFollower, RestartJumpsBackToTheFirstWaypoint) {
  const PathFollower path(kL, Repeat::restart);
  const auto again = path.at(7.0 + 1.0);
  EXPECT_NEAR(again.position.x, 1.0, 1e-12);
  EXPECT_NEAR(again.position.y, 0.0, 1e-12);
  EXPECT_NEAR(again.heading, 0.0, 1e-9);
}

TEST(PathFollower, HeadingTurnsGraduallyThroughACorner) {
  const PathFollower path(kL, Repeat::none);
  EXPECT_NEAR(path.at(3.0).heading, 0.0, 1e-9);
  EXPECT_NEAR(path.at(4.0).heading, std::numbers::pi / 4, 1e-9);  // half way round
  EXPECT_NEAR(path.at(5.0).heading, std::numbers::pi / 2, 1e-9);
}

}  // namespace
}  // namespace pnlidar::sim::detail
