// f1-f5 and f9 on clusters small enough to work out by hand, and the core's errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "feature_test_support.h"

namespace pnlidar::features {
namespace {

using namespace testing;
using ::testing::ElementsAre;
using ::testing::FloatNear;
using ::testing::HasSubstr;

constexpr float kTol = 1e-5f;

// A 0.2 x 0.6 x 1.6 m box (x, y, z) at 5 m straight ahead: the radial frame is the sensor's,
// moved to the centroid (5, 0, 0).
std::vector<P> box() { return box_corners(5, 0, 0, 0.1f, 0.3f, 0.8f); }

TEST(CountAndDistance, F1CountsPointsAndF2IsTheTrueNearestRange) {
  EXPECT_THAT(feature_of(1, box()), ElementsAre(8.0f));
  // Nearest corners: (4.9, +-0.3, +-0.8). The distance, not its square (24.74).
  EXPECT_THAT(feature_of(2, box()), ElementsAre(FloatNear(std::sqrt(24.74f), kTol)));
  const std::vector<P> two = {{3, 4, 0, 0}, {0, 0, 12, 0}};
  EXPECT_THAT(feature_of(2, two), ElementsAre(FloatNear(5.0f, kTol)));
}

TEST(Covariance, F3OfABoxIsItsHalfSizesSquared) {
  // Corners at +-h on each axis: variance h^2, no correlation.
  EXPECT_THAT(feature_of(3, box()), ElementsAre(FloatNear(0.01f, kTol), FloatNear(0, kTol), FloatNear(0, kTol),
                                                FloatNear(0.09f, kTol), FloatNear(0, kTol), FloatNear(0.64f, kTol)));
}

TEST(Covariance, F3IsInTheRadialFrameNotTheSensorFrame) {
  // Two points at a bearing of 90 deg: c = (0, 5.1, 0), deviations -+(0.1, 0.1, 0). In the
  // sensor frame cov_xy = +0.01; along the line of sight (x_r = sensor y) and across it
  // (y_r = -sensor x) the far point is to the right, so cov_xy = -0.01.
  const std::vector<P> pair = {{-0.1f, 5.0f, 0, 0}, {0.1f, 5.2f, 0, 0}};
  EXPECT_THAT(feature_of(3, pair), ElementsAre(FloatNear(0.01f, kTol), FloatNear(-0.01f, kTol), FloatNear(0, kTol),
                                               FloatNear(0.01f, kTol), FloatNear(0, kTol), FloatNear(0, kTol)));
}

TEST(Covariance, F3AndF4CarryTheTiltInTheVerticalPlane) {
  // (-0.1, 0, -0.2) and (+0.1, 0, +0.2) about (5, 0, 0): sums xx 0.02, zz 0.08, xz 0.04.
  const std::vector<P> tilted = {{4.9f, 0, -0.2f, 0}, {5.1f, 0, 0.2f, 0}};
  EXPECT_THAT(feature_of(3, tilted), ElementsAre(FloatNear(0.01f, kTol), FloatNear(0, kTol), FloatNear(0.02f, kTol),
                                                 FloatNear(0, kTol), FloatNear(0, kTol), FloatNear(0.04f, kTol)));
  // Inertia / trace (trace 0.2): xx 0.08, yy 0.1, zz 0.02, xz -0.04.
  EXPECT_THAT(feature_of(4, tilted), ElementsAre(FloatNear(0.4f, kTol), FloatNear(0, kTol), FloatNear(-0.2f, kTol),
                                                 FloatNear(0.5f, kTol), FloatNear(0, kTol), FloatNear(0.1f, kTol)));
}

TEST(Inertia, F4IsTheInertiaTensorOverItsTrace) {
  // Sums of squares: x 0.08, y 0.72, z 5.12; trace = 2 * 5.92 = 11.84.
  const auto f4 = feature_of(4, box());
  EXPECT_THAT(f4, ElementsAre(FloatNear(5.84f / 11.84f, kTol), FloatNear(0, kTol), FloatNear(0, kTol),
                              FloatNear(5.2f / 11.84f, kTol), FloatNear(0, kTol), FloatNear(0.8f / 11.84f, kTol)));
  EXPECT_NEAR(f4[0] + f4[3] + f4[5], 1.0f, kTol);
}

TEST(Inertia, F4DoesNotDependOnSizeOrCount) {
  auto big = box_corners(5, 0, 0, 0.3f, 0.9f, 2.4f);  // 3 times larger
  auto doubled = box();
  for (const P& p : box()) doubled.push_back(p);  // twice the points
  const auto ref = feature_of(4, box());
  for (const auto& other : {feature_of(4, big), feature_of(4, doubled)})
    for (std::size_t i = 0; i < 6; ++i) EXPECT_NEAR(other[i], ref[i], kTol) << i;
}

TEST(Zones, F5SplitsUpperHalfAndLowerLeftAndRight) {
  // Upper half: the 4 corners at z = +0.8, var x 0.01, var y 0.09. Lower left (y_r >= 0):
  // (+-0.1, 0.3, -0.8), var x 0.01, no spread in y; lower right the same at y = -0.3.
  EXPECT_THAT(feature_of(5, box()),
              ElementsAre(FloatNear(0.01f, kTol), FloatNear(0, kTol), FloatNear(0.09f, kTol),  //
                          FloatNear(0.01f, kTol), FloatNear(0, kTol), FloatNear(0, kTol),      //
                          FloatNear(0.01f, kTol), FloatNear(0, kTol), FloatNear(0, kTol)));
}

TEST(Zones, F5ComputesEachZoneAboutItsOwnCentroidAndLeavesEmptyZonesZero) {
  // Centroid (5.1, 0, 0.25), the middle of the height at z = 0.5: one point on top. Below,
  // (5.2, 0.1) and (5.1, 0) are left (y_r >= 0), (5.0, -0.1) is alone on the right.
  const std::vector<P> pts = {{5.0f, -0.1f, 0, 0}, {5.2f, 0.1f, 0, 0}, {5.1f, 0, 1.0f, 0}, {5.1f, 0, 0, 0}};
  // Left zone: (0.1, 0.1) and (0, 0) about their own mean (0.05, 0.05).
  EXPECT_THAT(feature_of(5, pts), ElementsAre(FloatNear(0, kTol), FloatNear(0, kTol), FloatNear(0, kTol),
                                              FloatNear(0.0025f, kTol), FloatNear(0.0025f, kTol),
                                              FloatNear(0.0025f, kTol), FloatNear(0, kTol), FloatNear(0, kTol),
                                              FloatNear(0, kTol)));
  const std::vector<P> on_the_axis = {{5.0f, 0, 0, 0}, {5.2f, 0, 0, 0}};  // y_r = 0 counts as left
  EXPECT_THAT(feature_of(5, on_the_axis), ElementsAre(0, 0, 0, FloatNear(0.01f, kTol), FloatNear(0, kTol),
                                                      FloatNear(0, kTol), 0, 0, 0));
}

TEST(Intensity, F9IsMeanStdAndFractionsOverTheFixedRange) {
  std::vector<P> pts = {{5, 0, 0, 10}, {5, 0.1f, 0, 20}, {5, 0.2f, 0, 30}, {5, 0.3f, 0, 40}};
  const auto f9 = feature_of(9, pts);
  ASSERT_EQ(f9.size(), 27u);
  EXPECT_NEAR(f9[0], 25.0f, kTol);
  EXPECT_NEAR(f9[1], std::sqrt(125.0f), kTol);  // population standard deviation
  // Bins of 255/25 = 10.2: 10 -> 0, 20 -> 1, 30 -> 2, 40 -> 3.
  std::vector<float> hist(f9.begin() + 2, f9.end());
  std::vector<float> expected(25, 0.0f);
  expected[0] = expected[1] = expected[2] = expected[3] = 0.25f;
  EXPECT_EQ(hist, expected);
  // Over [0, 80] the bins are 3.2 wide: 10 -> 3, 20 -> 6, 30 -> 9, 40 -> 12.
  const auto narrow = feature_of(9, pts, FeatureOptions{0, 80});
  expected.assign(25, 0.0f);
  expected[3] = expected[6] = expected[9] = expected[12] = 0.25f;
  EXPECT_EQ(std::vector<float>(narrow.begin() + 2, narrow.end()), expected);
  EXPECT_NEAR(narrow[0], 25.0f, kTol);  // mean and std do not depend on the range
}

TEST(Intensity, F9ClampsValuesOutsideTheRangeIntoTheEndBins) {
  std::vector<P> pts = {{5, 0, 0, -5}, {5, 0.1f, 0, 0}, {5, 0.2f, 0, 255}, {5, 0.3f, 0, 300}};
  const auto f9 = feature_of(9, pts);
  EXPECT_FLOAT_EQ(f9[2], 0.5f);
  EXPECT_FLOAT_EQ(f9[26], 0.5f);
  EXPECT_FLOAT_EQ(sum(std::vector<float>(f9.begin() + 2, f9.end())), 1.0f);
  // A uniform material keeps its absolute level (not stretched over its own min..max).
  std::vector<P> grey = {{5, 0, 0, 128}, {5, 0.1f, 0, 128}};
  const auto g = feature_of(9, grey);
  EXPECT_FLOAT_EQ(g[0], 128.0f);
  EXPECT_FLOAT_EQ(g[1], 0.0f);
  EXPECT_FLOAT_EQ(g[2 + 12], 1.0f);  // 128 / 10.2 = 12.5
}

TEST(Errors, BadInputIsAnErrorThatNamesIt) {
  FeatureScratch scratch;
  const FeatureSet set = FeatureSet::paper();
  std::vector<float> out(set.dimension());
  std::vector<P> pts = box();
  auto message = [&](std::vector<std::uint32_t> members, std::span<float> row, FeatureOptions o = {}) {
    try {
      compute(set, view_of(std::span<const P>(pts)), members, row, scratch, o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  pts[3].z = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THAT(message({0, 1, 2, 3}, out), HasSubstr("point 3 has a non-finite"));
  pts[3].z = 0;
  pts[5].intensity = std::numeric_limits<float>::infinity();
  EXPECT_THAT(message({5, 6}, out), HasSubstr("point 5 has a non-finite"));
  EXPECT_THAT(message({0, 8}, out), HasSubstr("member index 8 is outside the cloud (8 points)"));
  EXPECT_THAT(message({}, out), HasSubstr("no points"));
  std::vector<float> short_row(70);
  EXPECT_THAT(message({0, 1}, short_row), HasSubstr("has 70 values"));
  EXPECT_THAT(message({0, 1}, out, FeatureOptions{255, 0}), HasSubstr("intensity range"));
}

}  // namespace
}  // namespace pnlidar::features
