#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "core/scan_matcher.h"

namespace pnlidar::localization {
namespace {

using Xyz = std::array<float, 3>;

// A 30 x 20 m hall: four walls and eight round pillars, sampled every 5 cm from 1.3 to 2.5 m
// above the sensor (the structure above people's heads). Occlusion is ignored.
std::vector<Xyz> hall() {
  std::vector<Xyz> world;
  for (double z = 1.3; z <= 2.5; z += 0.1) {
    for (double t = -15; t <= 15; t += 0.05) {
      world.push_back({float(t), -10.f, float(z)});
      world.push_back({float(t), 10.f, float(z)});
    }
    for (double t = -10; t <= 10; t += 0.05) {
      world.push_back({-15.f, float(t), float(z)});
      world.push_back({15.f, float(t), float(z)});
    }
    const double pillars[8][2] = {{-9, -4}, {-3, -5}, {4, -4.5}, {10, -5}, {-8, 5}, {-1, 4}, {5, 5.5}, {11, 4}};
    for (const auto& c : pillars)
      for (double a = 0; a < 2 * M_PI; a += 0.1)
        world.push_back({float(c[0] + 0.3 * std::cos(a)), float(c[1] + 0.3 * std::sin(a)), float(z)});
  }
  return world;
}

// The hall as a sensor at `pose` sees it, within 40 m.
std::vector<Xyz> scan_from(const std::vector<Xyz>& world, const Pose2& pose) {
  std::vector<Xyz> out;
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  for (const Xyz& w : world) {
    const double dx = w[0] - pose.x, dy = w[1] - pose.y;
    if (std::hypot(dx, dy) > 40) continue;
    out.push_back({float(c * dx + s * dy), float(-s * dx + c * dy), w[2]});
  }
  return out;
}

PointsView view_of(const std::vector<Xyz>& points) {
  return {points.empty() ? nullptr : points[0].data(), points.size(), sizeof(Xyz)};
}

// The true path: a 16 x 8 m loop at 0.06 m a scan (0.6 m/s at 10 Hz), driven `loops` times.
std::vector<Pose2> loop_path(int loops) {
  std::vector<Pose2> path;
  const double corners[5][2] = {{-8, -2}, {8, -2}, {8, 2}, {-8, 2}, {-8, -2}};
  for (int l = 0; l < loops; ++l)
    for (int side = 0; side < 4; ++side) {
      const double x0 = corners[side][0], y0 = corners[side][1], x1 = corners[side + 1][0], y1 = corners[side + 1][1];
      const double length = std::hypot(x1 - x0, y1 - y0), yaw = std::atan2(y1 - y0, x1 - x0);
      for (double d = 0; d < length; d += 0.06) path.push_back({x0 + (x1 - x0) * d / length, y0 + (y1 - y0) * d / length, yaw});
    }
  return path;
}

// Odometry that over-reads distance by 2 % and drifts 0.004 rad to the left every metre.
std::vector<Pose2> drifting_odometry(const std::vector<Pose2>& truth) {
  std::vector<Pose2> odometry{truth[0]};
  for (std::size_t k = 1; k < truth.size(); ++k) {
    Pose2 step = between(truth[k - 1], truth[k]);
    const double metres = std::hypot(step.x, step.y);
    step.x *= 1.02, step.y *= 1.02, step.yaw += 0.004 * metres;
    odometry.push_back(compose(odometry.back(), step));
  }
  return odometry;
}

TEST(ScanMatcher, RemovesTheDriftOfOdometryOverTwoLoops) {
  const auto world = hall();
  const auto truth = loop_path(2);
  const auto odometry = drifting_odometry(truth);
  ScanMatcher matcher{MatchRules{}};
  double worst = 0;
  std::size_t after_first_loop = 0;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    if (k == truth.size() / 2) after_first_loop = matcher.map_points();
    const auto scan = scan_from(world, truth[k]);
    const MatchResult r = matcher.correct(view_of(scan), odometry[k]);
    EXPECT_EQ(r.outcome, k == 0 ? MatchOutcome::First : MatchOutcome::Matched) << k;
    worst = std::max(worst, distance(r.pose, truth[k]));
    EXPECT_LT(turn(r.pose, truth[k]), 0.01) << k;
  }
  EXPECT_LT(worst, 0.05);
  // The odometry alone ends far off; the matcher never does.
  EXPECT_GT(distance(odometry.back(), truth.back()), 1.0);
  const MatchCounters& c = matcher.counters();
  EXPECT_EQ(c.scans, truth.size());
  EXPECT_EQ(c.matched, truth.size() - 1);
  EXPECT_GT(c.keyframes, 10u);
  // The second loop sees what the first saw: the map barely grows.
  EXPECT_GT(after_first_loop, 1000u);
  EXPECT_LT(matcher.map_points(), after_first_loop + after_first_loop / 10);
}

TEST(ScanMatcher, TheFirstScanAnchorsTheMapAtItsOdometryPose) {
  const auto world = hall();
  ScanMatcher matcher{MatchRules{}};
  const Pose2 start{1.0, -2.0, 0.3};
  const auto scan = scan_from(world, {0, 0, 0});
  const MatchResult r = matcher.correct(view_of(scan), start);
  EXPECT_EQ(r.outcome, MatchOutcome::First);
  EXPECT_DOUBLE_EQ(r.pose.x, 1.0);
  EXPECT_DOUBLE_EQ(r.pose.yaw, 0.3);
  EXPECT_TRUE(r.keyframe);
  EXPECT_GT(matcher.map_points(), 500u);
  // The same scan again, odometry unmoved: matched where it was.
  const MatchResult again = matcher.correct(view_of(scan), start);
  EXPECT_EQ(again.outcome, MatchOutcome::Matched);
  EXPECT_NEAR(again.pose.x, 1.0, 0.01);
  EXPECT_NEAR(again.pose.y, -2.0, 0.01);
  EXPECT_FALSE(again.keyframe);
}

TEST(ScanMatcher, KeepsThePredictionWhenTooFewPointsAreAboveTheBand) {
  const auto world = hall();
  ScanMatcher matcher{MatchRules{}};
  matcher.correct(view_of(scan_from(world, {0, 0, 0})), {0, 0, 0});
  std::vector<Xyz> low;  // everything below min_z: people and furniture only
  for (int i = 0; i < 500; ++i) low.push_back({float(2 + 0.01 * i), 1.f, 0.5f});
  const MatchResult r = matcher.correct(view_of(low), {0.1, 0.0, 0.0});
  EXPECT_EQ(r.outcome, MatchOutcome::TooFew);
  EXPECT_EQ(r.points_used, 0u);
  EXPECT_NEAR(r.pose.x, 0.1, 1e-12);
  EXPECT_EQ(matcher.counters().too_few, 1u);
}

TEST(ScanMatcher, RefusesAMatchFartherThanTheLimitFromThePrediction) {
  const auto world = hall();
  MatchRules rules;
  rules.max_correction = 0.1;
  ScanMatcher matcher{rules};
  matcher.correct(view_of(scan_from(world, {0, 0, 0})), {0, 0, 0});
  // The robot moved 0.3 m, the odometry says it did not.
  const MatchResult r = matcher.correct(view_of(scan_from(world, {0.3, 0, 0})), {0, 0, 0});
  EXPECT_EQ(r.outcome, MatchOutcome::TooFar);
  EXPECT_NEAR(r.pose.x, 0.0, 1e-12);
  EXPECT_FALSE(r.keyframe);
  // With the default limit the same scan is matched where the robot is.
  ScanMatcher lenient{MatchRules{}};
  lenient.correct(view_of(scan_from(world, {0, 0, 0})), {0, 0, 0});
  const MatchResult ok = lenient.correct(view_of(scan_from(world, {0.3, 0, 0})), {0, 0, 0});
  EXPECT_EQ(ok.outcome, MatchOutcome::Matched);
  EXPECT_NEAR(ok.pose.x, 0.3, 0.02);
}

TEST(ScanMatcher, AScanOfAnotherPlaceFitsNothingAndExtendsTheMap) {
  const auto world = hall();
  ScanMatcher matcher{MatchRules{}};
  matcher.correct(view_of(scan_from(world, {0, 0, 0})), {0, 0, 0});
  const std::size_t before = matcher.map_points();
  std::vector<Xyz> elsewhere;  // a wall the map has never seen, 100 m away
  for (int i = 0; i < 400; ++i) elsewhere.push_back({float(-10 + 0.05 * i), 30.f, 1.5f});
  const MatchResult r = matcher.correct(view_of(elsewhere), {1.0, 0, 0});
  EXPECT_EQ(r.outcome, MatchOutcome::NoFit);
  EXPECT_LT(r.inlier_share, 0.3);
  EXPECT_TRUE(r.keyframe);
  EXPECT_GT(matcher.map_points(), before);
}

TEST(ScanMatcher, SkipsPointsThatAreNotFiniteAndAnEmptyScan) {
  const auto world = hall();
  auto scan = scan_from(world, {0, 0, 0});
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < scan.size(); i += 7) scan[i] = {nan, 1.f, inf};
  ScanMatcher matcher{MatchRules{}};
  matcher.correct(view_of(scan), {0, 0, 0});
  const MatchResult r = matcher.correct(view_of(scan), {0, 0, 0});
  EXPECT_EQ(r.outcome, MatchOutcome::Matched);
  EXPECT_NEAR(r.pose.x, 0.0, 0.01);
  const MatchResult empty = matcher.correct(PointsView{}, {0.05, 0, 0});
  EXPECT_EQ(empty.outcome, MatchOutcome::TooFew);
  EXPECT_NEAR(empty.pose.x, r.pose.x + 0.05, 1e-4);  // the last pose moved as the odometry moved
}

TEST(ScanMatcher, IsDeterministic) {
  const auto world = hall();
  const auto truth = loop_path(1);
  const auto odometry = drifting_odometry(truth);
  ScanMatcher a{MatchRules{}}, b{MatchRules{}};
  for (std::size_t k = 0; k < truth.size(); k += 5) {
    const auto scan = scan_from(world, truth[k]);
    const MatchResult ra = a.correct(view_of(scan), odometry[k]), rb = b.correct(view_of(scan), odometry[k]);
    ASSERT_EQ(ra.pose.x, rb.pose.x);
    ASSERT_EQ(ra.pose.y, rb.pose.y);
    ASSERT_EQ(ra.pose.yaw, rb.pose.yaw);
  }
}

TEST(MatchRules, NamesTheFirstRuleBroken) {
  EXPECT_FALSE(MatchRules{}.problem());
  struct Case {
    void (*change)(MatchRules&);
    const char* message;
  };
  const Case cases[] = {
      {[](MatchRules& r) { r.min_z = 3, r.max_z = 2; }, "min_z must be below max_z"},
      {[](MatchRules& r) { r.min_range = 50; }, "min_range must be >= 0 and below max_range"},
      {[](MatchRules& r) { r.cell = 0; }, "cell must be > 0"},
      {[](MatchRules& r) { r.inlier_distance = 0.6; }, "inlier_distance must be > 0 and at most max_correspondence"},
      {[](MatchRules& r) { r.min_inlier_share = 1.5; }, "min_inlier_share must be in [0, 1]"},
      {[](MatchRules& r) { r.max_turn_correction = 0; }, "max_turn_correction must be > 0"},
      // 40 m of 1 cm cells: a lookup table of 8,300 x 8,300 cells.
      {[](MatchRules& r) { r.cell = 0.01; },
       "max_range must be at most 2000 cells, with max_correspondence twice and max_correction"},
  };
  for (const Case& c : cases) {
    MatchRules r;
    c.change(r);
    EXPECT_EQ(r.problem().value_or(""), c.message);
  }
}

}  // namespace
}  // namespace pnlidar::localization
