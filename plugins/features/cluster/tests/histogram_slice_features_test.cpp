// f6-f8 and f10 on clusters laid out by hand so that every point's bin is known.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "feature_test_support.h"

namespace pnlidar::features {
namespace {

using namespace testing;

constexpr float kTol = 1e-5f;
const float kYs[4] = {-0.275f, -0.175f, 0.125f, 0.325f};
const float kZs[4] = {0.0f, 0.4f, 1.1f, 1.5f};

// A 4 x 4 grid of points 8 m ahead, wide across the line of sight (y: 0.6 m), 1.5 m tall
// and 0.1 m deep: x alternates by row between 8.05 (z = 0, 1.1) and 7.95 (z = 0.4, 1.5).
// Its major horizontal axis is y_r, its minor x_r.
std::vector<P> grid(float mirror = 1.0f) {
  std::vector<P> out;
  for (int r = 0; r < 4; ++r)
    for (float y : kYs) out.push_back({r % 2 == 0 ? 8.05f : 7.95f, mirror * y, kZs[r], 0});
  return out;
}

std::vector<float> cells(std::size_t size, std::initializer_list<std::pair<std::size_t, float>> filled) {
  std::vector<float> v(size, 0.0f);
  for (const auto& [i, value] : filled) v.at(i) = value;
  return v;
}

void expect_near(const std::vector<float>& got, const std::vector<float>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], kTol) << "value " << i;
}

TEST(PlaneHistograms, F6BinsHeightAgainstTheMajorHorizontalAxis) {
  // Rows (14 over 1.5 m): z 0, 0.4, 1.1, 1.5 -> 0, 3, 10, 13 (the top edge in the last row).
  // Columns (7 over 0.6 m, from the right): y -0.275, -0.175, 0.125, 0.325 -> 0, 1, 4, 6.
  std::vector<float> want(98, 0.0f);
  for (int row : {0, 3, 10, 13})
    for (int col : {0, 1, 4, 6}) want[std::size_t(row * 7 + col)] = 1.0f / 16;
  expect_near(feature_of(6, grid()), want);
}

TEST(PlaneHistograms, F6KeepsLeftAndRightApart) {
  // The mirror image (y -> -y) has its columns mirrored, c -> 6 - c: the major axis is
  // oriented by the line of sight, not by the eigen-solver.
  std::vector<float> want(98, 0.0f);
  for (int row : {0, 3, 10, 13})
    for (int col : {6, 5, 2, 0}) want[std::size_t(row * 7 + col)] = 1.0f / 16;
  expect_near(feature_of(6, grid(-1.0f)), want);
}

TEST(PlaneHistograms, F7BinsHeightAgainstTheMinorAxis) {
  // Rows (9 over 1.5 m): 0, 2, 6, 8. Columns (5 over the 0.1 m depth, from the sensor):
  // x 7.95 -> 0, 8.05 -> 4. Four points in each occupied cell.
  expect_near(feature_of(7, grid()), cells(45, {{0 * 5 + 4, 0.25f}, {2 * 5 + 0, 0.25f}, {6 * 5 + 4, 0.25f},
                                                {8 * 5 + 0, 0.25f}}));
}

TEST(PlaneHistograms, AZeroExtentPutsEveryPointInTheFirstBin) {
  std::vector<P> pole;
  for (int k = 0; k < 5; ++k) pole.push_back({6, 1, 0.25f * float(k), 0});
  // Rows 0, 3, 7, 10, 13 (z / 1 m * 14), all in column 0.
  expect_near(feature_of(6, pole), cells(98, {{0, 0.2f}, {3 * 7, 0.2f}, {7 * 7, 0.2f}, {10 * 7, 0.2f},
                                              {13 * 7, 0.2f}}));
  const std::vector<P> flat = {{6, 1, 0, 0}, {6.1f, 1.2f, 0, 0}};
  const auto f7 = feature_of(7, flat);
  EXPECT_NEAR(f7[0] + f7[4], 1.0f, kTol);  // both in row 0
}

// Layer k of a stack: the 4 corners of a length x width rectangle turned by `angle`, centred
// at (cx, cy, z).
void add_layer(std::vector<P>& out, float cx, float cy, float z, float length, float width, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  for (int i : {-1, 1})
    for (int j : {-1, 1}) {
      const double u = 0.5 * i * length, v = 0.5 * j * width;
      out.push_back({float(cx + c * u - s * v), float(cy + s * u + c * v), z, 0});
    }
}

TEST(Slices, F8IsEachSlicesLengthAndWidthAlongItsOwnAxes) {
  // 10 layers at z = 0.05 + 0.1 k: slices are 0.09 m high, layer k falls in slice k. Each
  // layer is turned differently: the extents are along its own principal axes.
  std::vector<P> stack;
  for (int k = 0; k < 10; ++k)
    add_layer(stack, 6.0f + 0.01f * float(k), 0.5f, 0.05f + 0.1f * float(k), 0.2f + 0.03f * float(k),
              0.1f + 0.005f * float(k), 0.3 * k);
  const auto f8 = feature_of(8, stack);
  ASSERT_EQ(f8.size(), 20u);
  for (int k = 0; k < 10; ++k) {
    EXPECT_NEAR(f8[std::size_t(2 * k)], 0.2f + 0.03f * float(k), kTol) << "length of slice " << k;
    EXPECT_NEAR(f8[std::size_t(2 * k + 1)], 0.1f + 0.005f * float(k), kTol) << "width of slice " << k;
  }
  const auto f10 = feature_of(10, stack);
  for (int k = 0; k < 10; ++k) {
    const double x = 6.0 + 0.01 * k, z = 0.05 + 0.1 * k;
    EXPECT_NEAR(f10[std::size_t(k)], std::sqrt(x * x + 0.25 + z * z), kTol) << "distance of slice " << k;
  }
}

TEST(Slices, EmptyAndSinglePointSlicesGiveZeroExtent) {
  std::vector<P> pts;
  add_layer(pts, 3, 4, 0.0f, 0.4f, 0.2f, 0.0);
  add_layer(pts, 3, 4, 1.0f, 0.3f, 0.1f, 1.0);
  pts.push_back({3, 4, 0.55f, 0});  // alone in slice 5
  const auto f8 = feature_of(8, pts);
  const auto f10 = feature_of(10, pts);
  std::vector<float> want8(20, 0.0f), want10(10, 0.0f);
  want8[0] = 0.4f, want8[1] = 0.2f, want8[18] = 0.3f, want8[19] = 0.1f;
  want10[0] = 5.0f;                              // the norm, not its square (25)
  want10[5] = std::sqrt(25.0f + 0.55f * 0.55f);  // one point has a centroid but no extent
  want10[9] = std::sqrt(26.0f);
  expect_near(f8, want8);
  expect_near(f10, want10);
}

TEST(Slices, AClusterWithoutHeightIsOneSliceTheFirst) {
  std::vector<P> pts;
  add_layer(pts, 3, 4, 0.3f, 0.5f, 0.2f, 0.7);
  pts.push_back({3, 4, 0.3f, 0});
  const auto f8 = feature_of(8, pts);
  EXPECT_NEAR(f8[0], 0.5f, kTol);
  EXPECT_NEAR(f8[1], 0.2f, kTol);
  EXPECT_FLOAT_EQ(sum(f8), f8[0] + f8[1]);
  const auto f10 = feature_of(10, pts);
  EXPECT_NEAR(f10[0], std::sqrt(25.0f + 0.09f), kTol);
  EXPECT_FLOAT_EQ(sum(f10), f10[0]);
}

}  // namespace
}  // namespace pnlidar::features
