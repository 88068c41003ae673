// The clustering cores alone: ring layout, hand-made clouds, size limits, degenerate input,
// and both implementations against a brute-force check of every pair.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "pnlidar/clustering/clusterers.h"
#include "pnlidar/clustering/pcl_clusterers.h"
#include "pnlidar/clustering/rings.h"
#include "test_clouds.h"

namespace pnlidar::clustering::test {
namespace {

using ::testing::ElementsAre;
using ::testing::ElementsAreArray;
using ::testing::HasSubstr;

// ---------------------------------------------------------------------------------------------
// Rings

std::vector<double> radii(const RingLayout& l) { return {l.outer_radii().begin(), l.outer_radii().end()}; }

TEST(RingLayout, Vlp16RadiiAreTheAuthorsWidths) {
  const RingLayout l(2.0, 0.1, 40.0);
  EXPECT_THAT(radii(l), ElementsAre(2, 5, 8, 11, 14, 17, 20, 22, 25, 28, 31, 34, 37, 40));
  std::vector<double> widths;
  for (std::size_t i = 0; i < l.size(); ++i) widths.push_back(l.outer_radius(i) - l.inner_radius(i));
  EXPECT_THAT(widths, ElementsAre(2, 3, 3, 3, 3, 3, 3, 2, 3, 3, 3, 3, 3, 3));
  for (std::size_t i = 0; i < l.size(); ++i) EXPECT_DOUBLE_EQ(l.tolerance(i), 0.1 * double(i + 1)) << i;
}

TEST(RingLayout, OtherSensors) {
  // HDL-64E: the authors' widths 14, 14, 14, 15, 14.
  EXPECT_THAT(radii(RingLayout(0.4, 0.1, 40.0)), ElementsAre(14, 28));
  EXPECT_THAT(radii(RingLayout(0.4, 0.1, 80.0)), ElementsAre(14, 28, 42, 57, 71));
  // HDL-32E at its real 1.33°; the authors' table 4,5,4,5,4,5,5,4,5,4,5,5,4,5 is Θ = 1.25°.
  EXPECT_THAT(radii(RingLayout(1.33, 0.1, 40.0)), ElementsAre(4, 8, 12, 17, 21, 25, 30, 34, 38));
  EXPECT_THAT(radii(RingLayout(1.25, 0.1, 64.0)), ElementsAre(4, 9, 13, 18, 22, 27, 32, 36, 41, 45, 50, 55, 59, 64));
  // A max_range between radii drops the ring that crosses it.
  EXPECT_THAT(radii(RingLayout(2.0, 0.1, 30.0)), ElementsAre(2, 5, 8, 11, 14, 17, 20, 22, 25, 28));
}

TEST(RingLayout, MembershipIsOpenInsideClosedOutside) {
  const RingLayout l(2.0, 0.1, 40.0);
  EXPECT_EQ(l.ring_of(0.0), -1);
  EXPECT_EQ(l.ring_of(1e-12), 0);
  EXPECT_EQ(l.ring_of(4.0), 0);  // r = 2 exactly: ring (0, 2]
  EXPECT_EQ(l.ring_of(std::nextafter(4.0, 5.0)), 1);
  EXPECT_EQ(l.ring_of(25.0), 1);
  EXPECT_EQ(l.ring_of(1600.0), 13);
  EXPECT_EQ(l.ring_of(std::nextafter(1600.0, 2000.0)), -1);
}

TEST(RingLayout, RejectsUnusableValues) {
  EXPECT_THAT(RingLayout::problem(0.0, 0.1, 40), HasSubstr("vertical_resolution_deg"));
  EXPECT_THAT(RingLayout::problem(2.0, -1, 40), HasSubstr("delta_d"));
  EXPECT_THAT(RingLayout::problem(2.0, 0.1, 1.5), HasSubstr("beyond max_range"));
  EXPECT_THAT(RingLayout::problem(89.0, 1e-6, 1000), HasSubstr("rings"));
  EXPECT_EQ(RingLayout::problem(2.0, 0.1, 40), "");
  EXPECT_THROW(RingLayout(2.0, 0.1, 1.0), std::invalid_argument);
}

TEST(RingAssignment, ThreeDimensionalAndHorizontalRange) {
  const std::vector<Xyz> pts{{4.9f, 0, 1.5f}, {0, 0, 0}, {50, 0, 0}, {1, 1, 0}};
  RingAssignment a;
  const RingLayout l(2.0, 0.1, 40.0);
  a.assign(view(pts), l, RangeMode::k3d);
  EXPECT_THAT(a.ring_of_point, ElementsAre(2, -1, -1, 0));  // sqrt(4.9² + 1.5²) = 5.12
  a.assign(view(pts), l, RangeMode::k2d);
  EXPECT_THAT(a.ring_of_point, ElementsAre(1, -1, -1, 0));
  EXPECT_THAT(std::vector<std::uint32_t>(a.ring(1).begin(), a.ring(1).end()), ElementsAre(0u));
}

// ---------------------------------------------------------------------------------------------
// Both implementations

enum class Impl { kFast, kPcl };

struct Runner {
  explicit Runner(Impl i) : impl(i) {}
  Impl impl;
  FastEuclidean fe;
  FastAdaptive fa;
  PclEuclidean pe;
  PclAdaptive pa;
  Clusters euclidean(const std::vector<Xyz>& pts, double tol, SizeLimits lim = {1, 1u << 30}) {
    Clusters out;
    if (impl == Impl::kFast) fe.cluster(view_or_empty(pts), tol, lim, out);
    else pe.cluster(view_or_empty(pts), tol, lim, out);
    return out;
  }
  Clusters adaptive(const std::vector<Xyz>& pts, const AdaptiveConfig& c) {
    Clusters out;
    if (impl == Impl::kFast) fa.cluster(view_or_empty(pts), c, out);
    else pa.cluster(view_or_empty(pts), c, out);
    return out;
  }
};

class BothImplementations : public ::testing::TestWithParam<Impl> {
 protected:
  Runner run{GetParam()};
};

INSTANTIATE_TEST_SUITE_P(Clustering, BothImplementations, ::testing::Values(Impl::kFast, Impl::kPcl),
                         [](const auto& info) { return info.param == Impl::kFast ? "fast" : "pcl"; });

// A 3 x 3 x 3 block of points 0.1 apart with its lowest x at x0.
void add_block(std::vector<Xyz>& pts, float x0) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) pts.push_back({x0 + 0.1f * float(i), 0.1f * float(j), 0.1f * float(k)});
}

TEST_P(BothImplementations, TwoBlobsJoinAt049AndSplitAt051) {
  for (const float gap : {0.49f, 0.51f}) {
    std::vector<Xyz> pts;
    add_block(pts, 0.0f);
    add_block(pts, 0.2f + gap);  // first block ends at x = 0.2
    const Clusters c = run.euclidean(pts, 0.5);
    EXPECT_EQ(c.size(), gap < 0.5f ? 1u : 2u) << "gap " << gap;
    EXPECT_EQ(c.indices.size(), 54u);
  }
}

TEST_P(BothImplementations, PointsExactlyAtTheToleranceAreNotNeighbours) {
  // 0.5 is exact in float: squared distance 0.25 == threshold 0.25, and the rule is "<".
  EXPECT_EQ(run.euclidean({{0, 0, 0}, {0.5f, 0, 0}}, 0.5).size(), 2u);
  EXPECT_EQ(run.euclidean({{0, 0, 0}, {0, 0, -0.5f}}, 0.5).size(), 2u);
  EXPECT_EQ(run.euclidean({{0, 0, 0}, {std::nextafter(0.5f, 0.0f), 0, 0}}, 0.5).size(), 1u);
  // 0.1 is not exact: the threshold is float(double(0.1f)²) = 0.0100000007 and 0.1f·0.1f
  // rounds to the same float, so points 0.1f apart are not neighbours at tolerance 0.1...
  EXPECT_EQ(squared_threshold(0.1), 0.1f * 0.1f);
  EXPECT_EQ(run.euclidean({{0, 0, 0}, {0.1f, 0, 0}}, 0.1).size(), 2u);
  // ... and one float step closer they are.
  EXPECT_EQ(run.euclidean({{0, 0, 0}, {std::nextafter(0.1f, 0.0f), 0, 0}}, 0.1).size(), 1u);
  // A 3-4-5 triangle: the float sum 0.3f² + 0.4f² lands on whichever side it lands; both
  // implementations must agree with the rule.
  const std::vector<Xyz> tri{{0, 0, 0}, {0.3f, 0.4f, 0}};
  EXPECT_EQ(run.euclidean(tri, 0.5), brute_force(view(tri), 0.5, {1, 10}));
}

TEST_P(BothImplementations, TwoPointsOnADiagonalJustBeyondTheTolerance) {
  // Alone, the pair fixes the grid's origin at the first point: a grid whose cells were wider
  // than tolerance / sqrt(3) would put both in one cell and call them neighbours.
  for (const double tol : {0.5, 0.3, 0.1, 1.4}) {
    const float a = float(tol * 0.5775);  // distance 1.00026 · tol
    EXPECT_EQ(run.euclidean({{0, 0, 0}, {a, a, a}}, tol).size(), 2u) << tol;
    EXPECT_EQ(run.euclidean({{5, -2, 1}, {5 + a, -2 + a, 1 + a}}, tol).size(), 2u) << tol;
    const float b = float(tol * 0.577);  // 0.99937 · tol
    EXPECT_EQ(run.euclidean({{0, 0, 0}, {b, b, b}}, tol).size(), 1u) << tol;
  }
}

TEST_P(BothImplementations, LatticeAtExactlyTheTolerance) {
  // Every axis neighbour exactly at the tolerance: nothing links; a hair larger tolerance
  // links all of them.
  std::vector<Xyz> pts;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 4; ++k) pts.push_back({0.25f * float(i), 0.25f * float(j), 0.25f * float(k)});
  EXPECT_EQ(run.euclidean(pts, 0.25).size(), pts.size());
  EXPECT_EQ(run.euclidean(pts, std::nextafter(0.25f, 1.0f)).size(), 1u);
}

TEST_P(BothImplementations, SizeLimits) {
  std::vector<Xyz> pts;
  auto line = [&](float y, int n) {
    for (int i = 0; i < n; ++i) pts.push_back({0.1f * float(i), y, 0});
  };
  line(0, 3);
  line(5, 5);
  line(10, 10);
  EXPECT_EQ(run.euclidean(pts, 0.5, {5, 9}).size(), 1u);
  EXPECT_THAT(run.euclidean(pts, 0.5, {5, 9}).indices, ElementsAre(3, 4, 5, 6, 7));
  EXPECT_EQ(run.euclidean(pts, 0.5, {3, 10}).size(), 3u);
  EXPECT_EQ(run.euclidean(pts, 0.5, {4, 10}).size(), 2u);
  EXPECT_EQ(run.euclidean(pts, 0.5, {11, 100}).size(), 0u);
  EXPECT_EQ(run.euclidean(pts, 0.5, {1, 4}).size(), 1u);
}

TEST_P(BothImplementations, EmptyOneAndAll) {
  EXPECT_EQ(run.euclidean({}, 0.5).size(), 0u);
  EXPECT_EQ(run.adaptive({}, AdaptiveConfig{}).size(), 0u);
  const Clusters one = run.euclidean({{1, 2, 3}}, 0.5);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_THAT(one.indices, ElementsAre(0));
  EXPECT_EQ(run.euclidean({{1, 2, 3}}, 0.5, {5, 30000}).size(), 0u);
  AdaptiveConfig single;
  single.limits = {1, 30000};
  EXPECT_EQ(run.adaptive({{1, 2, 0}}, single).size(), 1u);
  // A dense block: one cluster with every index, in order.
  std::vector<Xyz> block;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 10; ++k) block.push_back({3 + 0.04f * float(i), 0.04f * float(j), 0.04f * float(k)});
  const Clusters all = run.euclidean(block, 0.5);
  ASSERT_EQ(all.size(), 1u);
  std::vector<std::uint32_t> every(block.size());
  std::iota(every.begin(), every.end(), 0u);
  EXPECT_EQ(all.indices, every);
}

TEST_P(BothImplementations, DuplicatePoints) {
  std::vector<Xyz> pts(10, Xyz{1, 1, 1});
  pts.push_back({5, 5, 5});
  pts.push_back({5, 5, 5});
  const Clusters c = run.euclidean(pts, 0.5);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.members(0).size(), 10u);
  EXPECT_THAT(std::vector<std::uint32_t>(c.members(1).begin(), c.members(1).end()), ElementsAre(10, 11));
}

TEST_P(BothImplementations, RandomCloudsMatchBruteForce) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 12; ++trial) {
    const double tol = std::vector<double>{0.5, 0.1, 0.3, 0.25, 1.0, 0.05}[std::size_t(trial) % 6];
    const auto pts = random_cloud(rng, 300, 6, 3.0f, float(tol));
    const SizeLimits lim{std::size_t(1 + trial % 3), 1u << 30};
    EXPECT_EQ(describe_difference(brute_force(view(pts), tol, lim), run.euclidean(pts, tol, lim)), "")
        << "trial " << trial << " tolerance " << tol;
  }
}

// Near the percolation threshold (about 1.5 neighbours per point) every single edge changes
// the partition: in a volume, on a plane (a LiDAR surface) and on a line.
TEST_P(BothImplementations, SparseCloudsWhereEveryEdgeCounts) {
  std::mt19937 rng(17);
  for (int trial = 0; trial < 9; ++trial) {
    const double tol = std::vector<double>{0.3, 0.5, 0.13}[std::size_t(trial) % 3];
    const int shape = trial / 3;  // 0 volume, 1 plane, 2 line
    const std::size_t n = 1500;
    const double per_point = shape == 0 ? 4.0 / 3.0 * 3.14159 * tol * tol * tol / 1.5
                           : shape == 1 ? 3.14159 * tol * tol / 1.5
                                        : 2.0 * tol / 1.5;
    const float side = float(std::pow(double(n) * per_point, 1.0 / (3 - shape)));
    std::uniform_real_distribution<float> u(-side / 2, side / 2);
    std::vector<Xyz> pts;
    for (std::size_t i = 0; i < n; ++i) {
      const float a = u(rng), b = shape < 2 ? u(rng) : 0.3f, c = shape < 1 ? u(rng) : -0.7f;
      pts.push_back({a + 7.0f, b, c});
    }
    const SizeLimits lim{1, 1u << 30};
    EXPECT_EQ(describe_difference(brute_force(view(pts), tol, lim), run.euclidean(pts, tol, lim)), "")
        << "trial " << trial << " tolerance " << tol << " shape " << shape;
  }
}

// Pairs of points just beyond (or just within) the tolerance, in random directions and at
// random places: a grid whose cells were not cliques, or that looked too few cells away,
// would get some of them wrong.
TEST_P(BothImplementations, PairsJustBeyondAndJustWithinTheTolerance) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const double tol : {0.5, 0.3, 0.1}) {
    for (const bool beyond : {true, false}) {
      std::vector<Xyz> pts;
      for (int k = 0; k < 300; ++k) {
        double d[3];
        double len2;
        do {
          for (double& c : d) c = u(rng);
          len2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        } while (len2 < 0.01 || len2 > 1.0);
        const double scale = tol * (beyond ? 1.0 + 1e-4 + 0.01 * (u(rng) + 1) / 2 : 1.0 - 1e-4 - 0.01 * (u(rng) + 1) / 2) /
                             std::sqrt(len2);
        // Pairs 10 tolerances apart, each at a random offset from its lattice site.
        const double ox = 10 * tol * (k % 17) + tol * u(rng), oy = 10 * tol * (k / 17) + tol * u(rng), oz = tol * u(rng);
        pts.push_back({float(ox), float(oy), float(oz)});
        pts.push_back({float(ox + d[0] * scale), float(oy + d[1] * scale), float(oz + d[2] * scale)});
      }
      const Clusters c = run.euclidean(pts, tol);
      EXPECT_EQ(c.size(), beyond ? pts.size() : pts.size() / 2) << tol;
      EXPECT_EQ(describe_difference(brute_force(view(pts), tol, {1, 1u << 30}), c), "") << tol;
    }
  }
}

TEST_P(BothImplementations, AdaptiveRandomCloudsMatchBruteForce) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 8; ++trial) {
    AdaptiveConfig c;
    c.rings = RingLayout({1.0, 2.0, 2.5, 4.0}, {0.1, 0.2, 0.3, 0.4});
    c.range_mode = trial % 2 ? RangeMode::k2d : RangeMode::k3d;
    c.merge_ring_borders = trial % 4 >= 2;
    c.limits = {1 + std::size_t(trial % 3), 1u << 30};
    const auto pts = random_cloud(rng, 500, 8, 3.5f, 0.2f);
    EXPECT_EQ(describe_difference(brute_force_adaptive(view(pts), c), run.adaptive(pts, c)), "") << "trial " << trial;
  }
}

// A person 4.65 .. 5.15 m away straddles the border R = 5 between ring 2 (2, 5] (0.2 m) and
// ring 3 (5, 8] (0.3 m).
TEST_P(BothImplementations, PersonOnARingBorderIsSplitUnlessMerged) {
  std::vector<Xyz> pts;
  add_person(pts, 4.9f, 0.0f, 0.25f, -0.7f, 1.4f);
  AdaptiveConfig c;
  c.merge_ring_borders = false;
  const Clusters split = run.adaptive(pts, c);
  ASSERT_EQ(split.size(), 2u);
  EXPECT_EQ(split.indices.size(), pts.size());
  c.merge_ring_borders = true;
  const Clusters merged = run.adaptive(pts, c);
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_EQ(merged.indices.size(), pts.size());
  EXPECT_EQ(merged, brute_force_adaptive(view(pts), c));
}

TEST_P(BothImplementations, BorderMergeUsesTheInnerTolerance) {
  // Two short vertical lines `gap` apart, facing each other across R = 5 on the x axis.
  for (const float gap : {0.15f, 0.25f}) {
    std::vector<Xyz> pts;
    for (int k = 0; k < 6; ++k) pts.push_back({5.0f - gap / 2, 0.0f, 0.02f * float(k)});
    for (int k = 0; k < 6; ++k) pts.push_back({5.0f + gap / 2, 0.0f, 0.02f * float(k)});
    AdaptiveConfig c;
    c.merge_ring_borders = true;
    // 0.15 < 0.2 (the inner ring's tolerance): merged; 0.25 is within the outer ring's 0.3
    // but not the inner 0.2: kept apart.
    EXPECT_EQ(run.adaptive(pts, c).size(), gap < 0.2f ? 1u : 2u) << gap;
  }
}

TEST_P(BothImplementations, BorderMergeLooksAtAllPoints) {
  // The inner piece is an arc along the border, then a spoke inwards, so its last point (by
  // index) is 0.9 m from the outer piece: the authors' devel branch, which queried only that
  // point, would not merge them.
  std::vector<Xyz> pts;
  auto polar = [&](float r, float a) { pts.push_back({r * std::cos(a), r * std::sin(a), 0.0f}); };
  for (int k = 0; k < 5; ++k) polar(5.05f, 0.1f / 5.05f * float(k));   // outer piece, ring 3
  for (int k = 0; k < 20; ++k) polar(4.95f, 0.1f / 4.95f * float(k));  // inner arc, ring 2
  for (int k = 1; k < 10; ++k) polar(4.95f - 0.1f * float(k), 0.1f / 4.95f * 19.0f);  // spoke
  AdaptiveConfig c;
  c.range_mode = RangeMode::k2d;
  c.merge_ring_borders = false;
  EXPECT_EQ(run.adaptive(pts, c).size(), 2u);
  c.merge_ring_borders = true;
  const Clusters m = run.adaptive(pts, c);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m.indices.size(), pts.size());
}

TEST_P(BothImplementations, AdaptiveDropsTheOriginAndPointsBeyondMaxRange) {
  std::vector<Xyz> pts{{0, 0, 0}};
  for (int k = 0; k < 5; ++k) pts.push_back({41.0f, 0.1f * float(k), 0});
  for (int k = 0; k < 5; ++k) pts.push_back({39.0f, 0.1f * float(k), 0});
  AdaptiveConfig c;
  c.limits = {1, 100};
  const Clusters out = run.adaptive(pts, c);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_THAT(out.indices, ElementsAre(6, 7, 8, 9, 10));
}

TEST_P(BothImplementations, FarStrayPointsNeitherCrashNorChangeAnything) {
  std::mt19937 rng(3);
  auto pts = random_cloud(rng, 400, 5, 3.0f, 0.5f);
  pts.push_back({1e20f, 0, 0});
  pts.push_back({1e20f, 0.2f, 0});  // 1e20 - 1e20 == 0 in x: neighbours
  pts.push_back({0, -3e9f, 0});
  pts.push_back({0, 0, 1e30f});
  pts.push_back({-std::numeric_limits<float>::max(), 0, 0});
  pts.push_back({std::numeric_limits<float>::max(), 1, 0});
  EXPECT_EQ(describe_difference(brute_force(view(pts), 0.5, {1, 1u << 30}), run.euclidean(pts, 0.5)), "");
}

// ---------------------------------------------------------------------------------------------
// The engine's own paths

TEST(GridComponents, CutAndSweepPathsAreExact) {
  std::mt19937 rng(5);
  FastEuclidean fast;
  for (std::uint32_t limit : {1u, 3u, 8u}) {
    fast.engine().set_grid_limit(limit);
    for (int trial = 0; trial < 4; ++trial) {
      auto pts = random_cloud(rng, 300, 4, 3.0f, 0.25f);
      for (int k = 0; k < 30; ++k) pts.push_back({20.0f + 0.3f * float(k), 0, 0});  // a chain far off
      Clusters out;
      fast.cluster(view(pts), 0.25, {1, 1u << 30}, out);
      EXPECT_EQ(describe_difference(brute_force(view(pts), 0.25, {1, 1u << 30}), out), "") << limit;
    }
    EXPECT_GT(fast.engine().stats().swept_parts + fast.engine().stats().grid_parts, 1u);
  }
  fast.engine().set_grid_limit(1);
  std::vector<Xyz> chain;
  for (int k = 0; k < 50; ++k) chain.push_back({0.2f * float(k), 0, 0});
  Clusters out;
  fast.cluster(view(chain), 0.25, {1, 100}, out);
  EXPECT_EQ(out.size(), 1u);
  EXPECT_GT(fast.engine().stats().swept_parts, 0u);
}

TEST(GridComponents, ExtremeTolerances) {
  std::vector<Xyz> pts{{0, 0, 0}, {0, 0, 0}, {1e-20f, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  FastEuclidean fast;
  Clusters out;
  fast.cluster(view(pts), 1e-30, {1, 100}, out);  // threshold rounds to 0: nothing links
  EXPECT_EQ(out.size(), 5u);
  fast.cluster(view(pts), 1e-19, {1, 100}, out);  // links only the coincident pair and 1e-20
  EXPECT_EQ(describe_difference(brute_force(view(pts), 1e-19, {1, 100}), out), "");
  fast.cluster(view(pts), 1e20, {1, 100}, out);  // threshold overflows to infinity
  EXPECT_EQ(describe_difference(brute_force(view(pts), 1e20, {1, 100}), out), "");
  EXPECT_EQ(out.size(), 1u);
}

TEST(GridComponents, BuffersAreReusedAcrossCalls) {
  std::mt19937 rng(9);
  const auto big = random_cloud(rng, 3000, 30, 10.0f, 0.5f);
  const auto small = random_cloud(rng, 50, 1, 2.0f, 0.0f);
  FastEuclidean fast;
  Clusters a, b, c;
  fast.cluster(view(big), 0.5, {1, 1u << 30}, a);
  fast.cluster(view(small), 0.5, {1, 1u << 30}, b);
  fast.cluster(view(big), 0.5, {1, 1u << 30}, c);
  EXPECT_EQ(a, c);
  EXPECT_EQ(describe_difference(brute_force(view(small), 0.5, {1, 1u << 30}), b), "");
  EXPECT_EQ(describe_difference(brute_force(view(big), 0.5, {1, 1u << 30}), a), "");
}

}  // namespace
}  // namespace pnlidar::clustering::test
