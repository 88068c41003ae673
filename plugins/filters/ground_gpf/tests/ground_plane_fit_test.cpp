#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "pnlidar/filters/ground_plane_fit.h"

namespace pnlidar::seg {
namespace {

struct P {
  float x, y, z;
};

// A floor at z = -0.8 (1 cm noise) on a grid over x, y in [-r, r].
std::vector<P> floor_grid(float r, float step, std::uint32_t seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.0f, 0.01f);
  std::vector<P> pts;
  for (float x = -r; x <= r; x += step)
    for (float y = -r; y <= r; y += step) pts.push_back({x, y, -0.8f + noise(rng)});
  return pts;
}

std::size_t ground_in(const GroundPlaneFit& fit, std::size_t begin, std::size_t end) {
  std::size_t n = 0;
  for (std::size_t i = begin; i < end; ++i) n += fit.ground()[i];
  return n;
}

TEST(GroundPlaneFit, FindsTheFloorAndLeavesWhatStandsOnIt) {
  std::vector<P> pts = floor_grid(10, 0.25f);
  const std::size_t floor = pts.size();
  // A box 0.3 .. 1.5 m above the floor, and a low kerb 5 .. 15 cm up.
  for (float z = -0.5f; z <= 0.7f; z += 0.05f)
    for (float y = -1; y <= 1; y += 0.1f) pts.push_back({4.0f, y, z});
  const std::size_t box_end = pts.size();
  for (float y = -1; y <= 1; y += 0.1f) pts.push_back({-6.0f, y, -0.7f});
  GroundPlaneFit fit;  // the paper's parameters
  fit.classify(std::span<const P>(pts));
  EXPECT_EQ(ground_in(fit, 0, floor), floor);
  EXPECT_EQ(ground_in(fit, floor, box_end), 0u);
  EXPECT_EQ(ground_in(fit, box_end, pts.size()), pts.size() - box_end);  // 10 cm < Th_dist 0.2
  ASSERT_EQ(fit.planes().size(), 3u);
  for (const GroundPlane& plane : fit.planes()) {
    EXPECT_TRUE(plane.valid);
    EXPECT_FALSE(plane.fallback);
    EXPECT_GT(plane.nz, 0.999);  // pointing up
    EXPECT_NEAR(plane.d, 0.8, 0.01);
    EXPECT_GT(plane.support, 100u);
  }
  EXPECT_EQ(fit.ground_count(), floor + (pts.size() - box_end));
}

TEST(GroundPlaneFit, TheNormalAlwaysPointsUpSoNothingAboveThePlaneIsGround) {
  // Whatever sign the eigen solver gives, points well above the floor stay non-ground and
  // points below it are ground, for many random floors.
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    std::vector<P> pts = floor_grid(6, 0.4f, seed);
    const std::size_t floor = pts.size();
    pts.push_back({1, 1, 0.5f});
    pts.push_back({-2, 3, -0.3f});
    pts.push_back({2, -1, -1.1f});  // below the floor (above the mirror cut at -1.2)
    GroundPlaneFit fit;
    fit.classify(std::span<const P>(pts));
    EXPECT_EQ(ground_in(fit, 0, floor), floor) << seed;
    EXPECT_FALSE(fit.ground()[floor]) << seed;
    EXPECT_FALSE(fit.ground()[floor + 1]) << seed;
    EXPECT_TRUE(fit.ground()[floor + 2]) << seed;
    for (const GroundPlane& plane : fit.planes()) EXPECT_GT(plane.nz, 0) << seed;
  }
}

TEST(GroundPlaneFit, SlicesAlongXFollowAChangeOfSlopeThatOnePlaneCannot) {
  // Flat for x < 10, then a ramp rising 15 % up to x = 30.
  std::vector<P> pts;
  for (float x = -30; x <= 30; x += 0.25f)
    for (float y = -5; y <= 5; y += 0.5f) pts.push_back({x, y, x < 10 ? -0.8f : -0.8f + 0.15f * (x - 10)});
  std::size_t ramp = 0, ramp_ground_3 = 0, ramp_ground_1 = 0;
  GroundPlaneFit three;  // N_segs = 3: slices [-30, -10), [-10, 10), [10, 30]
  three.classify(std::span<const P>(pts));
  GroundPlaneFit one(GpfParams{.segments = 1});  // the reference code, which ignores num_seg
  one.classify(std::span<const P>(pts));
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (pts[i].x > 12) {
      ++ramp;
      ramp_ground_3 += three.ground()[i];
      ramp_ground_1 += one.ground()[i];
    }
  EXPECT_GE(double(ramp_ground_3), 0.99 * double(ramp));
  EXPECT_LT(double(ramp_ground_1), 0.5 * double(ramp));
  EXPECT_NEAR(three.planes()[2].x_min, 10.0, 0.01);
  EXPECT_NEAR(three.planes()[2].x_max, 30.0, 0.01);
}

TEST(GroundPlaneFit, MirrorReflectionsBelowTheCutNeverSeedThePlane) {
  std::vector<P> pts = floor_grid(8, 0.25f);
  const std::size_t floor = pts.size();
  // 200 returns mirrored 1.5 m under the floor: the 20 lowest points would all be these.
  for (int i = 0; i < 200; ++i) pts.push_back({-8.0f + 0.08f * float(i), 1.0f, -2.3f});
  pts.push_back({0.5f, 0.5f, 0.0f});  // and something 0.8 m up
  GroundPlaneFit fit;
  fit.classify(std::span<const P>(pts));
  EXPECT_EQ(ground_in(fit, 0, floor), floor);
  EXPECT_EQ(ground_in(fit, floor, floor + 200), 200u);  // below the plane: ground
  EXPECT_FALSE(fit.ground().back());
  for (const GroundPlane& plane : fit.planes()) EXPECT_NEAR(plane.d, 0.8, 0.01);
}

TEST(GroundPlaneFit, ASliceWithTooFewPointsBorrowsItsNeighboursPlane) {
  std::vector<P> pts;
  for (float x = -10; x <= 2; x += 0.2f)
    for (float y = -3; y <= 3; y += 0.3f) pts.push_back({x, y, -0.8f});
  pts.push_back({20.0f, 0.0f, -0.8f});  // the only point of slice 3 (x in [10, 20])
  pts.push_back({19.0f, 0.0f, 0.5f});
  GroundPlaneFit fit;
  fit.classify(std::span<const P>(pts));
  ASSERT_EQ(fit.planes().size(), 3u);
  EXPECT_TRUE(fit.planes()[1].valid);
  EXPECT_FALSE(fit.planes()[1].fallback);
  EXPECT_TRUE(fit.planes()[2].fallback);
  EXPECT_TRUE(fit.ground()[pts.size() - 2]);
  EXPECT_FALSE(fit.ground()[pts.size() - 1]);
}

TEST(GroundPlaneFit, DegenerateInputsGiveNoGroundAndNoCrash) {
  GroundPlaneFit fit;
  fit.classify(std::span<const P>());
  EXPECT_EQ(fit.ground_count(), 0u);
  std::vector<P> two = {{1, 1, -0.8f}, {2, 2, -0.8f}};
  fit.classify(std::span<const P>(two));
  EXPECT_EQ(fit.ground_count(), 0u);  // no plane through two points
  std::vector<P> low = {{1, 1, -5}, {2, 2, -5}, {3, 1, -5}, {1, 3, -5}};
  fit.classify(std::span<const P>(low));  // everything below the mirror cut
  EXPECT_EQ(fit.ground_count(), 0u);
  std::vector<P> same(50, P{3, 3, -0.8f});  // one point fifty times: no x extent, no plane
  EXPECT_NO_THROW(fit.classify(std::span<const P>(same)));
  EXPECT_THROW(GroundPlaneFit(GpfParams{.segments = 0}), std::invalid_argument);
  EXPECT_THROW(GroundPlaneFit(GpfParams{.distance_threshold = 0}), std::invalid_argument);
}

}  // namespace
}  // namespace pnlidar::seg
