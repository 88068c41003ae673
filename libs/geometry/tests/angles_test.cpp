#include <gtest/gtest.h>

#include <numbers>

#include "pnlidar/geometry/angles.h"

namespace pnlidar::geometry {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Angles, WrapIntoMinusPiPi) {
  EXPECT_DOUBLE_EQ(wrap_angle(0.5), 0.5);
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), kPi);
  EXPECT_NEAR(wrap_angle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(-7.0), -7.0 + 2 * kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(100.0), 100.0 - 16 * 2 * kPi, 1e-9);
  EXPECT_NEAR(wrap_angle(-100.0), -100.0 + 16 * 2 * kPi, 1e-9);
}

TEST(Angles, TheBranchesAgreeWithTheRemainderEverywhere) {
  for (double a = -12.0; a <= 12.0; a += 0.001) {
    double expected = std::remainder(a, 2 * kPi);
    if (expected <= -kPi) expected += 2 * kPi;
    ASSERT_EQ(wrap_angle(a), expected) << a;
  }
}

TEST(Angles, AngleBetweenIsTheShorterWayRound) {
  EXPECT_NEAR(angle_between(3.1, -3.1), 2 * kPi - 6.2, 1e-12);
  EXPECT_NEAR(angle_between(-0.25, 0.5), 0.75, 1e-12);
  EXPECT_DOUBLE_EQ(angle_between(1.0, 1.0), 0.0);
}

}  // namespace
}  // namespace pnlidar::geometry
