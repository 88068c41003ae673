#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "pnlidar/filters/angle_ground.h"

namespace pnlidar::seg {
namespace {

struct P {
  float x, y, z;
  std::uint16_t ring;
};

constexpr double kPi = 3.14159265358979323846;
constexpr int kCols = 1800;

// A VLP-16 (rings at -15 .. +15 deg) 0.8 m above a flat floor, inside a round room of
// radius `wall` metres; `is_floor` tells which points hit the floor.
struct Synthetic {
  std::vector<P> points;
  std::vector<bool> is_floor;

  void add(double az, double elevation_deg, std::uint16_t ring, double wall, double box_range = 0) {
    const double el = elevation_deg * kPi / 180;
    double horizontal = wall;
    bool floor = false;
    if (el < 0 && 0.8 / std::tan(-el) < wall) {
      horizontal = 0.8 / std::tan(-el);
      floor = true;
    }
    // An optional box face (0.5 m high) at box_range in front of the floor hit.
    if (box_range > 0 && box_range < horizontal && box_range * std::tan(el) < -0.3) {
      horizontal = box_range;
      floor = false;
    }
    const double z = floor ? -0.8 : horizontal * std::tan(el);
    points.push_back({float(horizontal * std::cos(az)), float(horizontal * std::sin(az)), float(z), ring});
    is_floor.push_back(floor);
  }
};

Synthetic round_room(double wall, int box_from = -1, int box_to = -1, double box_range = 0) {
  Synthetic s;
  for (int c = 0; c < kCols; ++c) {
    const double az = kPi - 2 * kPi * (c + 0.5) / kCols;
    const bool box = c >= box_from && c < box_to;
    for (int r = 0; r < 16; ++r) s.add(az, -15.0 + 2.0 * r, std::uint16_t(r), wall, box ? box_range : 0);
  }
  return s;
}

void expect_exact(const AngleGroundRemover& g, const Synthetic& s) {
  std::size_t wrong_floor = 0, wrong_other = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    if (s.is_floor[i] && !g.ground()[i]) ++wrong_floor;
    if (!s.is_floor[i] && g.ground()[i]) ++wrong_other;
  }
  EXPECT_EQ(wrong_floor, 0u);
  EXPECT_EQ(wrong_other, 0u);
}

TEST(AngleGround, SavitzkyGolayKernelsAreTheReferenceOnes) {
  for (int w : {1, 5, 7, 9, 11}) {
    const auto k = AngleGroundRemover::savitzky_golay(w);
    ASSERT_EQ(k.size(), std::size_t(w));
    EXPECT_NEAR(std::accumulate(k.begin(), k.end(), 0.0f), 1.0f, 1e-6f) << w;
    for (int i = 0; i < w; ++i) EXPECT_FLOAT_EQ(k[std::size_t(i)], k[std::size_t(w - 1 - i)]);  // symmetric
  }
  EXPECT_FLOAT_EQ(AngleGroundRemover::savitzky_golay(5)[0], -3.0f / 35.0f);
  EXPECT_FLOAT_EQ(AngleGroundRemover::savitzky_golay(5)[2], 17.0f / 35.0f);
  EXPECT_TRUE(AngleGroundRemover::savitzky_golay(3).empty());
  EXPECT_THROW(AngleGroundRemover(AngleGroundParams{.smooth_window = 4}), std::invalid_argument);
  EXPECT_THROW(AngleGroundRemover(AngleGroundParams{.angle_deg = 0}), std::invalid_argument);
}

TEST(AngleGround, SeparatesAFlatFloorFromTheWallsAroundIt) {
  const Synthetic s = round_room(12.0);
  AngleGroundRemover g;
  g.classify(std::span<const P>(s.points), kCols);
  expect_exact(g, s);
  EXPECT_EQ(g.ground_count(), 6u * kCols);  // rings -15 .. -5 deg reach the floor inside 12 m
}

TEST(AngleGround, ABoxOnTheFloorIsNotGroundAndTheFloorInFrontOfItIs) {
  const Synthetic s = round_room(12.0, 800, 900, 4.0);
  AngleGroundRemover g;
  g.classify(std::span<const P>(s.points), kCols);
  expect_exact(g, s);
}

std::size_t false_ground(const AngleGroundRemover& g, const Synthetic& s) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i) n += !s.is_floor[i] && g.ground()[i];
  return n;
}

TEST(AngleGround, SmoothingWindowsAndDilationAreHonoured) {
  const Synthetic s = round_room(12.0, 800, 900, 4.0);
  // Without smoothing, the foot of the wall (ring -3 deg, 17 cm up, 2.9 m behind the last
  // floor return) lies on a 3 deg slope and passes for floor; the smoothing is what tells.
  AngleGroundRemover raw(AngleGroundParams{.smooth_window = 1});
  raw.classify(std::span<const P>(s.points), kCols);
  EXPECT_GE(false_ground(raw, s), std::size_t(kCols));
  // Longer windows smear the wall's 90 deg into the last floor rings: no false ground, less
  // floor (the nearest ring always, the second nearly always).
  for (int w : {7, 9, 11}) {
    AngleGroundRemover g(AngleGroundParams{.smooth_window = w});
    g.classify(std::span<const P>(s.points), kCols);
    EXPECT_EQ(false_ground(g, s), 0u) << w;
    EXPECT_GE(g.ground_count(), std::size_t(kCols) * 3 / 2) << w;
    EXPECT_LT(g.ground_count(), 6u * kCols) << w;
  }
  // Dilation by a row takes the pixel just above the floor in every column: more ground.
  AngleGroundRemover plain, dilated(AngleGroundParams{.dilate_rows = 1});
  plain.classify(std::span<const P>(s.points), kCols);
  dilated.classify(std::span<const P>(s.points), kCols);
  EXPECT_GE(dilated.ground_count(), plain.ground_count() + kCols);
}

TEST(AngleGround, NothingStartsTheGroundWhenEveryColumnBeginsOnAWall) {
  // Only the rings above the horizon: walls everywhere, no floor.
  Synthetic s;
  for (int c = 0; c < kCols; ++c)
    for (int r = 8; r < 16; ++r) s.add(kPi - 2 * kPi * (c + 0.5) / kCols, -15.0 + 2.0 * r, std::uint16_t(r), 8.0);
  AngleGroundRemover g;
  g.classify(std::span<const P>(s.points), kCols);
  EXPECT_EQ(g.ground_count(), 0u);
}

TEST(AngleGround, SparseAndEmptyInputsDoNotCrash) {
  AngleGroundRemover g;
  g.classify(std::span<const P>(), kCols);
  EXPECT_EQ(g.ground_count(), 0u);
  // One floor point per column, and a few lone points: no segments to measure.
  std::vector<P> lone = {{3, 0, -0.8f, 0}, {-3, 0, -0.8f, 0}, {0, 5, 1.0f, 9}, {0, 0, 0, 2}};
  EXPECT_NO_THROW(g.classify(std::span<const P>(lone), kCols));
  EXPECT_EQ(g.ground().size(), lone.size());
  EXPECT_FALSE(g.ground()[3]);  // at the origin: not projected, kept
  // Reuse after a bigger frame.
  const Synthetic s = round_room(12.0);
  g.classify(std::span<const P>(s.points), kCols);
  expect_exact(g, s);
}

}  // namespace
}  // namespace pnlidar::seg
