#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "pnlidar/range_image/cluster_assembly.h"
#include "pnlidar/range_image/range_image.h"

namespace pnlidar::seg {
namespace {

struct P {
  float x, y, z;
  std::uint16_t ring;
};

constexpr double kPi = 3.14159265358979323846;

// A point at range r in the middle of column c of n, on ring `ring` (elevation 0).
P at_column(int c, int n, float r, std::uint16_t ring) {
  const double az = kPi - 2 * kPi * (c + 0.5) / n;
  return P{float(r * std::cos(az)), float(r * std::sin(az)), 0.0f, ring};
}

TEST(FastAtan2, MatchesStdAtan2EverywhereToFloatPrecision) {
  double worst = 0;
  for (int i = 0; i <= 100000; ++i) {
    const double t = -kPi + 2 * kPi * i / 100000.0;
    for (float r : {0.01f, 1.0f, 120.0f}) {
      const float x = float(r * std::cos(t)), y = float(r * std::sin(t));
      double e = std::fabs(double(fast_atan2(y, x)) - std::atan2(double(y), double(x)));
      if (e > kPi) e = 2 * kPi - e;  // +pi and -pi are the same direction
      worst = std::max(worst, e);
    }
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_EQ(fast_atan2(0.0f, 0.0f), 0.0f);
  EXPECT_NEAR(fast_atan2(1.0f, 0.0f), kPi / 2, 1e-6);
  EXPECT_NEAR(fast_atan2(-1.0f, 0.0f), -kPi / 2, 1e-6);
}

TEST(ColumnsForSensor, KnowsTheSimulatorsSensorsWhateverTheSpelling) {
  EXPECT_EQ(columns_for_sensor("vlp16"), 1800);
  EXPECT_EQ(columns_for_sensor("VLP-16"), 1800);
  EXPECT_EQ(columns_for_sensor("hdl64e"), 2083);
  EXPECT_EQ(columns_for_sensor("HDL_64E"), 2083);
  EXPECT_EQ(columns_for_sensor("hdl32e"), 2160);
  EXPECT_EQ(columns_for_sensor("os1-128"), 2048);
  EXPECT_EQ(columns_for_sensor("os1-64"), 1024);
  EXPECT_EQ(columns_for_sensor("lidar of mystery"), 0);
  EXPECT_EQ(columns_for_sensor(""), 0);
  EXPECT_EQ(resolve_columns(0, "hdl64e"), 2083);
  EXPECT_EQ(resolve_columns(900, "hdl64e"), 900);
  EXPECT_EQ(resolve_columns(0, "unknown"), 1800);
  EXPECT_EQ(resolve_columns(0, "unknown", 512), 512);
}

TEST(RangeImage, RowsAreRingsAndColumnsFollowTheSimulatorsConvention) {
  // The simulator's column c of n looks along pi - 2 pi (c + 1/2) / n.
  std::vector<P> pts;
  for (int c : {0, 1, 449, 450, 899, 900, 1799}) pts.push_back(at_column(c, 1800, 5.0f, std::uint16_t(c % 3)));
  RangeImage image;
  image.build(std::span<const P>(pts), 1800);
  EXPECT_EQ(image.rows(), 3);
  EXPECT_EQ(image.cols(), 1800);
  const int expected[] = {0, 1, 449, 450, 899, 900, 1799};
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_EQ(image.pixel_of(i), std::int32_t(image.index(pts[i].ring, expected[i]))) << i;
    EXPECT_EQ(image.row_of(std::size_t(image.pixel_of(i))), pts[i].ring);
    EXPECT_EQ(image.col_of(std::size_t(image.pixel_of(i))), expected[i]);
    EXPECT_NEAR(image.range_of(i), 5.0f, 1e-5f);
    EXPECT_EQ(image.point_at(std::size_t(image.pixel_of(i))), std::int32_t(i));
  }
  // Straight behind is the seam: just left of it is column 0, just right the last column.
  // Left (+y, column 450) comes before forward (900): the beam turns clockwise.
  EXPECT_EQ(image.column_of(-1.0f, 1e-4f), 0);
  EXPECT_EQ(image.column_of(-1.0f, -1e-4f), 1799);
  EXPECT_EQ(image.column_of(-1.0f, 0.0f), 0);
  EXPECT_EQ(image.column_of(0.1f, 1.0f), 478);
  EXPECT_EQ(image.column_of(1.0f, -0.1f), 928);
}

TEST(RangeImage, APixelKeepsItsNearestPointAndCountsTheOthers) {
  std::vector<P> pts = {at_column(10, 100, 8.0f, 0), at_column(10, 100, 3.0f, 0), at_column(10, 100, 5.0f, 0)};
  RangeImage image;
  image.build(std::span<const P>(pts), 100);
  EXPECT_EQ(image.point_at(0, 10), 1);
  EXPECT_EQ(image.collisions(), 2u);
  EXPECT_NEAR(image.range_at(10), 3.0f, 1e-5f);
  EXPECT_NEAR(image.x_at(10), pts[1].x, 1e-6f);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(image.pixel_of(i), 10);
}

TEST(RangeImage, SkipsPointsAtTheOriginOrNotFiniteAndIsReusable) {
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<P> pts = {{0, 0, 0, 1}, {inf, 0, 0, 0}, {std::nanf(""), 1, 1, 0}, at_column(3, 10, 2.0f, 0)};
  RangeImage image;
  image.build(std::span<const P>(pts), 10);
  EXPECT_EQ(image.pixel_of(0), -1);
  EXPECT_EQ(image.pixel_of(1), -1);
  EXPECT_EQ(image.pixel_of(2), -1);
  EXPECT_EQ(image.pixel_of(3), std::int32_t(image.index(0, 3)));
  EXPECT_EQ(image.rows(), 2);
  // A smaller frame afterwards leaves nothing of the first behind.
  std::vector<P> next = {at_column(7, 10, 1.0f, 0)};
  image.build(std::span<const P>(next), 10);
  EXPECT_EQ(image.rows(), 1);
  for (int c = 0; c < 10; ++c) EXPECT_EQ(image.point_at(0, c), c == 7 ? 0 : -1) << c;
  // And an empty one is an empty image.
  image.build(std::span<const P>(), 10);
  EXPECT_EQ(image.rows(), 0);
  EXPECT_EQ(image.pixels(), 0u);
}

TEST(RangeImage, RefusesColumnsItCannotHoldAndLeavesOutRingsBeyondIt) {
  RangeImage image;
  std::vector<P> pts = {{1, 0, 0, std::uint16_t(RangeImage::kMaxRows)}};
  EXPECT_NO_THROW(image.build(std::span<const P>(pts), 100));
  EXPECT_EQ(image.impossible_rings(), 1u);
  EXPECT_EQ(image.pixel_of(0), -1);
  pts[0].ring = 0;
  EXPECT_THROW(image.build(std::span<const P>(pts), 1), RangeImageError);
  EXPECT_THROW(image.build(std::span<const P>(pts), RangeImage::kMaxColumns + 1), RangeImageError);
  EXPECT_NO_THROW(image.build(std::span<const P>(pts), 2));
  pts[0].ring = 1000;  // a bogus ring on a 20000-column image: 20 M pixels
  EXPECT_THROW(image.build(std::span<const P>(pts), 20000), RangeImageError);
  EXPECT_NO_THROW(image.build(std::span<const P>(pts), 1800));
}

// One bit flipped in a file gives a VLP-16 point ring 2058: that point is left out and counted,
// the scan is imaged as the 16 rings it has. A ring just past them (a sensor with more rings
// than most points show) is kept.
TEST(RangeImage, LeavesOutAPointWhoseRingCannotBeTheScans) {
  std::vector<P> pts;
  for (int ring = 0; ring < 16; ++ring)
    for (int c = 0; c < 100; ++c) pts.push_back(at_column(c, 100, 5.0f, std::uint16_t(ring)));
  pts.push_back(at_column(3, 100, 4.0f, 2058));
  pts.push_back(at_column(4, 100, 4.0f, 20));
  RangeImage image;
  image.build(std::span<const P>(pts), 100);
  EXPECT_EQ(image.impossible_rings(), 1u);
  EXPECT_EQ(image.largest_impossible_ring(), 2058);
  EXPECT_EQ(image.rows(), 21);
  EXPECT_EQ(image.pixel_of(pts.size() - 2), -1);
  EXPECT_GE(image.pixel_of(pts.size() - 1), 0);
  image.build(std::span<const P>(pts.data(), pts.size() - 2), 100);  // a clean scan: nothing left out
  EXPECT_EQ(image.impossible_rings(), 0u);
  EXPECT_EQ(image.rows(), 16);
}

TEST(UnionFind, JoinsSetsAndKeepsTheSmallestRoot) {
  UnionFind sets;
  sets.reset(6);
  sets.unite(4, 5);
  sets.unite(5, 2);
  sets.unite(0, 1);
  EXPECT_EQ(sets.find(4), 2);
  EXPECT_EQ(sets.find(5), 2);
  EXPECT_EQ(sets.find(1), 0);
  EXPECT_EQ(sets.find(3), 3);
  EXPECT_EQ(sets.add(), 6);
  sets.unite(6, 1);
  EXPECT_EQ(sets.find(6), 0);
}

TEST(ClusterAssembler, GroupsByLabelInOrderOfFirstPointAndFiltersBySize) {
  //                               0  1  2   3  4  5  6  7  8  9
  const std::vector<std::int32_t> labels = {7, 3, 7, -1, 3, 9, 7, 3, 1, 1};
  ClusterAssembler a;
  a.assemble(labels, 10, 2, 3);
  ASSERT_EQ(a.size(), 3u);  // label 9 has one point: too small
  EXPECT_EQ(std::vector<std::uint32_t>(a.cluster(0).begin(), a.cluster(0).end()), (std::vector<std::uint32_t>{0, 2, 6}));
  EXPECT_EQ(std::vector<std::uint32_t>(a.cluster(1).begin(), a.cluster(1).end()), (std::vector<std::uint32_t>{1, 4, 7}));
  EXPECT_EQ(std::vector<std::uint32_t>(a.cluster(2).begin(), a.cluster(2).end()), (std::vector<std::uint32_t>{8, 9}));
  EXPECT_EQ(a.rejected_small(), 1u);
  EXPECT_EQ(a.rejected_large(), 0u);
  a.assemble(labels, 10, 1, 2);  // now 7 and 3 are too large
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a.cluster(0)[0], 5u);
  EXPECT_EQ(a.cluster(1)[0], 8u);
  EXPECT_EQ(a.rejected_large(), 2u);
  a.assemble({}, 0, 1, 10);
  EXPECT_EQ(a.size(), 0u);
}

}  // namespace
}  // namespace pnlidar::seg
