// Properties over many clusters: the bearing does not change any feature, the range changes
// only f2 and f10, histograms are distributions, degenerate clusters stay finite, and a warm
// scratch allocates nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "feature_test_support.h"
#include "pnlidar/testing/allocation_counter.h"


namespace pnlidar::features {
namespace {

using namespace testing;

// A rough person: points on the front half of an elliptic cylinder 0.5 m wide, 0.25 m deep
// and 1.7 m tall, facing the sensor from `range` metres at bearing `bearing`, with varied
// intensities. Deterministic for a seed.
std::vector<P> person(unsigned seed, double range, double bearing, int n = 180) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<P> local;
  for (int i = 0; i < n; ++i) {
    const double a = M_PI * (0.5 + u(rng));  // the side facing the sensor (x < 0)
    const double z = -0.8 + 1.7 * u(rng);
    local.push_back({float(range + 0.125 * std::cos(a) + 0.01 * u(rng)), float(0.25 * std::sin(a)), float(z),
                     float(20 + 60 * u(rng))});
  }
  // Centred on the x axis, so the centroid's bearing is `bearing` whatever the range.
  double mean_y = 0;
  for (const P& p : local) mean_y += p.y;
  mean_y /= n;
  for (P& p : local) p.y = float(p.y - mean_y);
  return turned(local, bearing);
}

void expect_rows_near(const std::vector<float>& a, const std::vector<float>& b, int first, int last, float tol,
                      const char* what) {
  const FeatureSet all = FeatureSet::all();
  for (int k = first; k <= last; ++k) {
    const auto fa = feature(a, all, k), fb = feature(b, all, k);
    for (std::size_t i = 0; i < fa.size(); ++i)
      EXPECT_NEAR(fa[i], fb[i], tol * std::max(1.0f, std::abs(fa[i]))) << what << ": f" << k << "[" << i << "]";
  }
}

TEST(Invariance, TurningAClusterAboutTheSensorChangesNoFeature) {
  const FeatureSet all = FeatureSet::all();
  for (unsigned seed : {1u, 2u, 3u}) {
    const auto ref = row_of(all, person(seed, 7.0, 0.35));
    for (double turn : {0.6, M_PI / 2, M_PI, -2.1, 3.0}) {
      const auto other = row_of(all, turned(person(seed, 7.0, 0.35), turn));
      // Histograms: a point moving bin would change a value by 1/180, far above 1e-6.
      expect_rows_near(ref, other, 1, 10, 1e-4f, "turned");
    }
  }
}

TEST(Invariance, MovingAlongTheLineOfSightChangesOnlyTheRangeFeatures) {
  const FeatureSet all = FeatureSet::all();
  const auto near = row_of(all, person(4, 4.0, -0.8)), far = row_of(all, person(4, 11.0, -0.8));
  expect_rows_near(near, far, 3, 8, 1e-4f, "moved");
  expect_rows_near(near, far, 9, 9, 1e-4f, "moved");
  EXPECT_NEAR(feature(far, all, 2)[0] - feature(near, all, 2)[0], 7.0f, 0.02f);
  for (std::size_t j = 0; j < 10; ++j) EXPECT_NEAR(feature(far, all, 10)[j] - feature(near, all, 10)[j], 7.0f, 0.2f);
}

TEST(Histograms, F6F7AndF9AreDistributions) {
  for (unsigned seed = 10; seed < 20; ++seed) {
    const auto pts = person(seed, 3.0 + seed, 0.4 * seed, 20 + int(seed) * 7);
    EXPECT_NEAR(sum(feature_of(6, pts)), 1.0f, 1e-5f);
    EXPECT_NEAR(sum(feature_of(7, pts)), 1.0f, 1e-5f);
    const auto f9 = feature_of(9, pts);
    EXPECT_NEAR(sum(std::vector<float>(f9.begin() + 2, f9.end())), 1.0f, 1e-5f);
    for (float v : feature_of(6, pts)) EXPECT_GE(v, 0.0f);
  }
}

TEST(Degenerate, OnePointEqualPointsAndLinesGiveFiniteValues) {
  const std::vector<std::vector<P>> clusters = {
      {{4, 3, 0.5f, 10}},                                                                     // one point
      {{4, 3, 0.5f, 10}, {4, 3, 0.5f, 10}, {4, 3, 0.5f, 10}},                                 // all equal
      {{4, 3, -0.5f, 10}, {4, 3, 0.0f, 10}, {4, 3, 0.5f, 10}},                                // vertical line
      {{4, 3, 0.5f, 10}, {4.2f, 3.1f, 0.5f, 10}, {4.4f, 3.2f, 0.5f, 10}},                     // horizontal line
      {{0, 0, -0.5f, 10}, {0, 0, 0.5f, 10}},                                                  // on the sensor's axis
      {{0, 0, 0, 0}, {0.1f, 0, 0, 0}},                                                        // at the sensor
      {{1e-20f, 0, 0, 0}, {0, 1e-20f, 0, 0}, {-1e-20f, 0, 1e-20f, 0}},                        // tiny
  };
  const FeatureSet all = FeatureSet::all();
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    const auto row = row_of(all, clusters[c]);
    for (std::size_t i = 0; i < row.size(); ++i) EXPECT_TRUE(std::isfinite(row[i])) << "cluster " << c << " value " << i;
    EXPECT_NEAR(sum(feature(row, all, 6)), 1.0f, 1e-6f) << "cluster " << c;
  }
  // One point: no spread, no shape, one cell, one slice at its range.
  const auto one = row_of(all, clusters[0]);
  for (int k : {3, 4, 5, 8})
    for (float v : feature(one, all, k)) EXPECT_EQ(v, 0.0f) << "f" << k;
  EXPECT_EQ(feature(one, all, 6)[0], 1.0f);
  EXPECT_NEAR(feature(one, all, 10)[0], std::sqrt(25.25f), 1e-5f);
  EXPECT_EQ(feature(one, all, 9)[1], 0.0f);
}

TEST(Allocation, AWarmScratchAllocatesNothing) {
  const FeatureSet all = FeatureSet::all();
  const auto big = person(30, 6.0, 1.0, 400), small = person(31, 9.0, -2.0, 50);
  std::vector<std::uint32_t> members(400);
  for (std::uint32_t i = 0; i < 400; ++i) members[i] = i;
  std::vector<float> out(all.dimension());
  FeatureScratch scratch;
  compute(all, view_of(std::span<const P>(big)), members, out, scratch);
  const std::size_t before = pnlidar::testing::heap_allocations.load();
  compute(all, view_of(std::span<const P>(small)), std::span(members).first(50), out, scratch);
  compute(all, view_of(std::span<const P>(big)), members, out, scratch);
  compute(all, view_of(std::span<const P>(big)), std::span(members).subspan(100, 200), out, scratch);
  EXPECT_EQ(pnlidar::testing::heap_allocations.load() - before, 0u);
}

}  // namespace
}  // namespace pnlidar::features
