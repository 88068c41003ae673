#include "pnlidar/filters/patch_ground.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "synthetic_scan.h"

namespace pnlidar::seg {
namespace {

using test::ScanPoint;
using test::Scene;

struct Score {
  std::size_t terrain = 0, terrain_removed = 0, obstacle = 0, obstacle_kept = 0;
  double removed_pct() const { return 100.0 * double(terrain_removed) / double(terrain); }
  double kept_pct() const { return 100.0 * double(obstacle_kept) / double(obstacle); }
};

// Terrain: points on a walkable surface (not a kerb face). Obstacles: points more than 10 cm
// above the terrain (the lowest row of an obstacle can be pulled into a bin's plane).
Score score(const std::vector<ScanPoint>& scan, PatchGround& ground) {
  ground.classify(std::span<const ScanPoint>(scan));
  Score s;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const bool is_ground = ground.labels()[i] == PatchGround::kGround;
    if (scan[i].terrain && scan[i].height > -0.02f) {
      ++s.terrain;
      s.terrain_removed += is_ground;
    } else if (!scan[i].terrain && scan[i].height > 0.1f) {
      ++s.obstacle;
      s.obstacle_kept += !is_ground;
    }
  }
  return s;
}

// People and poles around the sensor, near and far, and a block.
Scene furnished(double mount_height) {
  Scene s;
  s.mount_height = mount_height;
  s.max_range = 40;
  s.cylinders = {{4, 1, 0.25, 1.7}, {-3, -2, 0.25, 1.6}, {8, -4, 0.3, 1.8}, {1.2, 0.4, 0.2, 1.7},
                 {15, 3, 0.25, 1.7}, {-12, 6, 0.15, 3.0}};
  s.boxes = {{-6, -4.5, 2, 3.5, 0.45}};
  return s;
}

struct Case {
  std::string name;
  Scene scene;
  double min_removed = 97, min_kept = 97;  // % of terrain removed, of obstacle points kept
};

std::vector<Case> cases() {
  const double tan10 = std::tan(10 * 3.14159265358979 / 180);
  std::vector<Case> c;
  for (double h : {0.5, 0.8, 1.5, 2.0}) c.push_back({"flat, sensor at " + std::to_string(h) + " m", furnished(h)});
  Scene up = furnished(0.8);
  up.terrain = [tan10](double x, double) { return tan10 * x; };  // the whole ground at +-10 deg
  // The block's level top on the slope looks like a terrace.
  c.push_back({"10 deg slope", up, 97, 94});
  Scene ramp = furnished(0.8);
  ramp.terrain = [tan10](double x, double) { return x > 5 ? tan10 * (x - 5) : x < -5 ? tan10 * (-5 - x) : 0.0; };
  // Where the ramp starts across a bin diagonally, one plane cannot follow both parts.
  c.push_back({"flat, then ramps up 10 deg", ramp, 80});
  Scene down = furnished(0.8);
  down.terrain = [tan10](double x, double) { return x > 5 ? -tan10 * (x - 5) : 0.0; };
  c.push_back({"flat, then ramps down 10 deg", down, 97, 95});
  Scene pitched = furnished(0.8);
  pitched.pitch_deg = 8;
  pitched.roll_deg = -5;
  c.push_back({"sensor pitched 8, rolled -5 deg", pitched});
  Scene both = furnished(1.5);
  both.pitch_deg = -10;
  both.terrain = [tan10](double, double y) { return -tan10 * y; };
  c.push_back({"sensor pitched -10 deg on a 10 deg cross slope", both});
  Scene kerb = furnished(0.8);
  kerb.terrain = [](double, double y) { return y > 3 ? 0.15 : 0.0; };
  // The bins the kerb line crosses hold two levels: the upper part of them stays.
  c.push_back({"a 15 cm kerb at y = 3 m", kerb, 94});
  return c;
}

TEST(PatchGround, HoldsOnSlopesStepsTiltAndUnknownHeights) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    const auto scan = test::cast(c.scene);
    PatchGround ground;  // no sensor height given
    const Score s = score(scan, ground);
    std::printf("[ patch    ] %-48s terrain removed %6.2f%%  obstacles kept %6.2f%%  height %.3f\n", c.name.c_str(),
                s.removed_pct(), s.kept_pct(), ground.sensor_height_estimate());
    EXPECT_TRUE(ground.has_reference());
    EXPECT_GE(s.removed_pct(), c.min_removed);
    EXPECT_GE(s.kept_pct(), c.min_kept);
  }
}

TEST(PatchGround, EstimatesTheSensorHeight) {
  for (double h : {0.5, 0.8, 1.5, 2.0}) {
    PatchGround ground;
    ground.classify(std::span<const ScanPoint>(test::cast(furnished(h))));
    EXPECT_NEAR(ground.sensor_height_estimate(), h, 0.03) << h;
    EXPECT_NEAR(ground.reference().nz, 1.0, 1e-3) << h;
  }
  // Pitched by 8 deg: the ground under the sensor is tilted by as much in the sensor frame.
  Scene pitched = furnished(0.8);
  pitched.pitch_deg = 8;
  PatchGround ground;
  ground.classify(std::span<const ScanPoint>(test::cast(pitched)));
  EXPECT_NEAR(std::acos(ground.reference().nz) * 180 / 3.14159265, 8.0, 0.5);
}

// The distance threshold is only the fit's inlier gate and the widest band: the band itself
// comes from the plane's residuals, so the result barely moves between 5 and 20 cm.
TEST(PatchGround, ResultsAreStableAcrossDistanceThresholds) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    const auto scan = test::cast(c.scene);
    double lo_removed = 100, hi_removed = 0, lo_kept = 100, hi_kept = 0;
    for (double th : {0.05, 0.08, 0.125, 0.2}) {
      PatchParams p;
      p.distance_threshold = th;
      PatchGround ground(p);
      const Score s = score(scan, ground);
      lo_removed = std::min(lo_removed, s.removed_pct()), hi_removed = std::max(hi_removed, s.removed_pct());
      lo_kept = std::min(lo_kept, s.kept_pct()), hi_kept = std::max(hi_kept, s.kept_pct());
    }
    std::printf("[ stable   ] %-48s removed %.2f..%.2f%%  kept %.2f..%.2f%%\n", c.name.c_str(), lo_removed, hi_removed,
                lo_kept, hi_kept);
    EXPECT_GE(lo_removed, c.min_removed - 1);
    EXPECT_LE(hi_removed - lo_removed, 1.0);
    EXPECT_GE(lo_kept, c.min_kept - 1);
    EXPECT_LE(hi_kept - lo_kept, 2.0);
  }
}

TEST(PatchGround, ARaisedFlatTopIsNotGround) {
  Scene s = furnished(0.8);
  s.boxes.push_back({5.5, 9, -1.5, 1.5, 0.7});  // a platform 0.7 m high, wider than a bin
  const auto scan = test::cast(s);
  PatchGround ground;
  ground.classify(std::span<const ScanPoint>(scan));
  std::size_t top = 0, top_kept = 0;
  for (std::size_t i = 0; i < scan.size(); ++i)
    if (!scan[i].terrain && scan[i].height > 0.65f && scan[i].x > 5.6f && std::fabs(scan[i].y) < 1.4f) {
      ++top;
      top_kept += ground.labels()[i] == PatchGround::kNonGround;
    }
  ASSERT_GT(top, 50u);
  EXPECT_EQ(top_kept, top);
}

TEST(PatchGround, AHintNarrowsTheEstimateAndAWrongOneRemovesNothing) {
  const auto scan = test::cast(furnished(0.8));
  PatchParams p;
  p.sensor_height = 0.6;  // within the 0.5 m tolerance: the estimate wins
  PatchGround near(p);
  near.classify(std::span<const ScanPoint>(scan));
  EXPECT_NEAR(near.sensor_height_estimate(), 0.8, 0.03);
  // No vote within 0.5 m of 2.5 m: the hint is taken. The floor 1.7 m above it is no
  // ground where max_step + tan(max_slope) x range is below 1.7 m (within 7 m).
  p.sensor_height = 2.5;
  PatchGround wrong(p);
  wrong.classify(std::span<const ScanPoint>(scan));
  EXPECT_NEAR(wrong.sensor_height_estimate(), 2.5, 1e-9);
  std::size_t near_floor = 0, near_ground = 0;
  for (std::size_t i = 0; i < scan.size(); ++i)
    if (std::hypot(scan[i].x, scan[i].y) < 6.5f && scan[i].terrain) {
      ++near_floor;
      near_ground += wrong.labels()[i] == PatchGround::kGround;
    }
  EXPECT_GT(near_floor, 500u);
  EXPECT_EQ(near_ground, 0u);
}

TEST(PatchGround, DegenerateInput) {
  PatchGround ground;
  std::vector<ScanPoint> none;
  ground.classify(std::span<const ScanPoint>(none));
  EXPECT_TRUE(ground.labels().empty());
  EXPECT_EQ(ground.ground_count(), 0u);
  EXPECT_FALSE(ground.has_reference());

  std::vector<ScanPoint> one{{3, 0, -0.8f, true, 0}};
  ground.classify(std::span<const ScanPoint>(one));
  ASSERT_EQ(ground.labels().size(), 1u);
  EXPECT_EQ(ground.labels()[0], PatchGround::kNonGround);  // one point fixes no plane

  // A scan with non-finite coordinates: they are dropped, the rest is classified as without them.
  auto scan = test::cast(furnished(0.8));
  PatchGround clean;
  clean.classify(std::span<const ScanPoint>(scan));
  const std::vector<std::uint8_t> expected = clean.labels();
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  std::vector<ScanPoint> dirty = scan;
  dirty.insert(dirty.begin() + 10, {nan, 1, -0.8f, true, 0});
  dirty.push_back({1, inf, 0, false, 0});
  dirty.push_back({1, 1, -inf, false, 0});
  ground.classify(std::span<const ScanPoint>(dirty));
  EXPECT_EQ(ground.dropped_count(), 3u);
  EXPECT_EQ(ground.labels()[10], PatchGround::kDropped);
  EXPECT_EQ(ground.labels()[dirty.size() - 1], PatchGround::kDropped);
  std::vector<std::uint8_t> rest(ground.labels().begin(), ground.labels().end() - 2);
  rest.erase(rest.begin() + 10);
  EXPECT_EQ(rest, expected);
}

TEST(PatchGround, NoGroundAtAllMeansNothingIsGround) {
  // A wall and a pole in the air: vertical or unsupported, nothing upright and flat to vouch for a ground.
  std::vector<ScanPoint> wall;
  for (float y = -6; y <= 6; y += 0.05f)
    for (float z = -1; z <= 2; z += 0.05f) wall.push_back({5, y, z, false, 1});
  for (float z = -0.5f; z <= 1.5f; z += 0.02f) wall.push_back({2, 1, z, false, 1});
  PatchGround ground;
  ground.classify(std::span<const ScanPoint>(wall));
  EXPECT_FALSE(ground.has_reference());
  EXPECT_EQ(ground.ground_count(), 0u);
  // Every point beyond the zones (here: closer than 0.5 m) is kept too.
  std::vector<ScanPoint> close{{0.1f, 0, -0.8f, true, 0}, {0.2f, 0.1f, -0.8f, true, 0}, {0, 0.3f, -0.8f, true, 0}};
  ground.classify(std::span<const ScanPoint>(close));
  EXPECT_EQ(ground.ground_count(), 0u);
}

TEST(PatchGround, IsDeterministicAndReusesItsBuffers) {
  const auto a = test::cast(furnished(0.8));
  Scene other = furnished(1.5);
  other.pitch_deg = 5;
  const auto b = test::cast(other);
  PatchGround one, two;
  one.classify(std::span<const ScanPoint>(a));
  const std::vector<std::uint8_t> first = one.labels();
  one.classify(std::span<const ScanPoint>(b));  // a different scan in between
  one.classify(std::span<const ScanPoint>(a));
  two.classify(std::span<const ScanPoint>(a));
  EXPECT_EQ(one.labels(), first);
  EXPECT_EQ(two.labels(), first);
}

TEST(PatchGround, RefusesBadParameters) {
  PatchParams p;
  p.zone_edges = {0.5, 4, 3, 25, 80};
  EXPECT_THROW(PatchGround{p}, std::invalid_argument);
  p = {};
  p.zone_sectors[2] = 0;
  EXPECT_THROW(PatchGround{p}, std::invalid_argument);
  p = {};
  p.min_band = 0.2;
  p.distance_threshold = 0.1;
  EXPECT_THROW(PatchGround{p}, std::invalid_argument);
}

TEST(FastAtan2, MatchesTheLibrary) {
  for (float a = -3.14f; a <= 3.14f; a += 0.001f)
    for (float r : {0.01f, 1.0f, 70.0f})
      EXPECT_NEAR(fast_atan2(r * std::sin(a), r * std::cos(a)), std::atan2(r * std::sin(a), r * std::cos(a)), 2e-5);
  EXPECT_EQ(fast_atan2(0, 0), 0.0f);
}

}  // namespace
}  // namespace pnlidar::seg
