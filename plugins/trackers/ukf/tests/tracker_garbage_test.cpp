// Bad input (non-finite values, clocks going backwards or standing still) and the polar
// model seen from a moving sensor.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "tracker_test_support.h"

namespace pnlidar::tracking {
namespace {

using test::cartesian_config;
using test::Feeder;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

Feeder established(TrackerConfig c = cartesian_config()) {
  Feeder f(std::move(c));
  for (int k = 0; k < 12; ++k) f.frame({{5, 1}, {8, -2}});
  return f;
}

TEST(Garbage, ANonFiniteObservationIsDroppedAndTheRestAreUsed) {
  Feeder f = established();
  ASSERT_EQ(f.tracker.tracks().size(), 2u);
  const StepResult& r = f.frame({{kNaN, 1}, {8, -2}, {5, kInf}});
  EXPECT_EQ(r.verdict, FrameVerdict::Accepted);
  EXPECT_EQ(r.rejected_observations, 2u);
  EXPECT_EQ(f.tracker.counters().rejected_observations, 2u);
  EXPECT_EQ(f.tracker.counters().rejected_frames, 0u);
  ASSERT_EQ(f.tracker.tracks().size(), 2u);
  EXPECT_EQ(f.tracker.tracks()[0].history.back().cluster, -1);  // (5, 1) had only bad observations
  EXPECT_EQ(f.tracker.tracks()[1].history.back().cluster, 1);
  EXPECT_TRUE(f.tracker.tracks()[0].x.allFinite());
  EXPECT_EQ(f.tracker.candidates(), 0u);
}

// A rejected frame leaves every track exactly as it was, and counts.
void expect_rejected(Feeder& f, FrameInput in, FrameVerdict expected) {
  const std::vector<Track> before = f.tracker.tracks();
  const auto counters = f.tracker.counters();
  const StepResult& r = f.tracker.step(in);
  EXPECT_EQ(r.verdict, expected);
  EXPECT_EQ(r.rejected_observations, in.observations.size());
  ASSERT_EQ(f.tracker.tracks().size(), before.size());
  for (std::size_t i = 0; i < before.size(); ++i) {
    EXPECT_EQ(f.tracker.tracks()[i].x, before[i].x);
    EXPECT_EQ(f.tracker.tracks()[i].P, before[i].P);
    EXPECT_EQ(f.tracker.tracks()[i].history.size(), before[i].history.size());
    EXPECT_EQ(f.tracker.tracks()[i].age, before[i].age);
  }
  EXPECT_EQ(f.tracker.counters().rejected_frames, counters.rejected_frames + 1);
  EXPECT_EQ(f.tracker.counters().rejected_observations, counters.rejected_observations + in.observations.size());
  EXPECT_EQ(f.tracker.counters().frames, counters.frames);
}

TEST(Garbage, BadStampsAndPosesRejectTheFrame) {
  Feeder f = established();
  const std::vector<Observation> obs = {{5, 1, 0}, {8, -2, 1}};
  expect_rejected(f, {99, f.stamp - 0.05, {}, obs}, FrameVerdict::TimeWentBackwards);
  expect_rejected(f, {99, f.stamp, {}, obs}, FrameVerdict::DuplicateStamp);
  expect_rejected(f, {99, kNaN, {}, obs}, FrameVerdict::BadStamp);
  expect_rejected(f, {99, kInf, {}, obs}, FrameVerdict::BadStamp);
  expect_rejected(f, {99, f.stamp + 0.1, {0, kNaN, 0}, obs}, FrameVerdict::BadPose);
  // The tracker goes on from the last accepted stamp: the next good frame predicts over
  // the whole interval since then.
  const Track before = f.tracker.tracks()[0];
  f.stamp += 0.1;  // Feeder adds another 0.1: 0.2 s since the last accepted frame
  const StepResult& r = f.frame({{5, 1}, {8, -2}});
  EXPECT_EQ(r.verdict, FrameVerdict::Accepted);
  State x = before.x;
  StateCov P = before.P;
  cv_predict(x, P, 0.2, f.tracker.config().process);
  EXPECT_EQ(f.tracker.tracks()[0].history.back().cluster, 0);
  const MeasurementPrediction m = predict_measurement_linear(x, P, f.tracker.config().observation);
  State expected = x + m.K * Measurement(5 - x(0), 1 - x(2));
  EXPECT_LT((f.tracker.tracks()[0].x - expected).norm(), 1e-12);
}

TEST(Garbage, AfterAHugeGapTracksEndOrTakeAnObservationWithoutNonFiniteValues) {
  Feeder f = established();
  f.stamp += 1e6;
  // Eleven days of prediction: either track could be anywhere, so the one observation is
  // inside both gates; ln|S| is equal, the nearer track (5, 1) takes it and is certain again.
  const StepResult& r = f.frame({{5, 1}});
  EXPECT_EQ(r.verdict, FrameVerdict::Accepted);
  ASSERT_EQ(r.ended.size(), 1u);
  EXPECT_EQ(r.ended[0].id, 2);
  EXPECT_EQ(r.end_reasons[0], EndReason::Variance);
  ASSERT_EQ(f.tracker.tracks().size(), 1u);
  EXPECT_NEAR(f.tracker.tracks()[0].x(0), 5.0, 0.01);
  for (const Track& t : r.ended) EXPECT_TRUE(t.x.allFinite() && t.P.allFinite());
  for (const Track& t : f.tracker.tracks()) EXPECT_TRUE(t.x.allFinite() && t.P.allFinite());
  f.stamp += 1e6;
  EXPECT_EQ(f.frame({}).ended.size(), 1u);
  EXPECT_TRUE(f.tracker.tracks().empty());
}

TEST(Garbage, AnObservationOnTheSensorItselfIsHarmless) {
  TrackerConfig c;  // UKF, polar
  c.birth_hits = 1;
  Feeder f(c);
  f.frame({{0, 0}});
  for (int k = 0; k < 5; ++k) f.frame({{0, 0}, {0.001, 0}});
  for (const Track& t : f.tracker.tracks()) {
    EXPECT_TRUE(t.x.allFinite());
    EXPECT_TRUE(t.P.allFinite());
  }
}

// --- the polar model from a moving sensor ---

struct PolarRun {
  std::uint64_t born = 0, matched = 0;
  double rmse = 0, raw_rmse = 0;  // position, over frames with a confirmed track
  std::size_t scored = 0;
};

// A person walks at (0.5, 0.3) m/s; the robot drives past at 0.6 m/s along x, turning its
// sensor to and fro. Range noise is large (0.3 m) and bearing noise small (5 mrad): the
// noise ellipse points along the line of sight from the *sensor*. The tracker is told the
// sensor's real pose, or (the authors' bug) that the sensor sits at the world origin.
PolarRun polar_from_moving_sensor(bool real_pose) {
  TrackerConfig c;  // UKF
  c.observation = ObservationModel::polar(0.005, 0.3);
  c.process = {0.5, 0.5};
  c.max_misses = 3;
  c.max_position_variance = 2.0;
  Feeder f(c);
  std::mt19937_64 rng(99);
  std::normal_distribution<double> n01(0, 1);
  PolarRun out;
  double sq = 0, raw_sq = 0;
  for (int k = 0; k < 150; ++k) {
    const double t = 0.1 * (k + 1);
    const double tx = 12 + 0.5 * t, ty = 1 + 0.3 * t;
    const SensorPose2 sensor{0.6 * t, -10, 0.9 + 0.3 * std::sin(t)};
    // What the sensor measures, turned into the world point the stage would hand over.
    const double bearing = std::atan2(ty - sensor.y, tx - sensor.x) - sensor.yaw + 0.005 * n01(rng);
    const double range = std::hypot(tx - sensor.x, ty - sensor.y) + 0.3 * n01(rng);
    const double ox = sensor.x + range * std::cos(bearing + sensor.yaw);
    const double oy = sensor.y + range * std::sin(bearing + sensor.yaw);
    f.pose = real_pose ? sensor : SensorPose2{};
    f.frame({{ox, oy}});
    if (f.tracker.tracks().size() == 1 && k >= 20) {
      const Track& trk = f.tracker.tracks()[0];
      sq += std::pow(trk.x(0) - tx, 2) + std::pow(trk.x(2) - ty, 2);
      raw_sq += std::pow(ox - tx, 2) + std::pow(oy - ty, 2);
      ++out.scored;
    }
  }
  out.born = f.tracker.counters().tracks_born;
  out.matched = f.tracker.counters().matched;
  out.rmse = out.scored ? std::sqrt(sq / double(out.scored)) : 0;
  out.raw_rmse = out.scored ? std::sqrt(raw_sq / double(out.scored)) : 0;
  return out;
}

TEST(PolarModel, UsesTheSensorsRealPoseInTheWorld) {
  const PolarRun real = polar_from_moving_sensor(true);
  EXPECT_EQ(real.born, 1u) << "one person, one track";
  EXPECT_GE(real.matched, 140u);  // every frame after birth (frames 4 to 150: 147)
  EXPECT_EQ(real.scored, 130u);
  EXPECT_LT(real.rmse, 0.6 * real.raw_rmse) << "rmse " << real.rmse << " m, raw " << real.raw_rmse << " m";
  // Believing the sensor is at the origin turns the noise ellipse the wrong way: true
  // observations fall outside the gate, the track is lost and born again.
  const PolarRun origin = polar_from_moving_sensor(false);
  EXPECT_GT(origin.born, 1u);
  EXPECT_LT(origin.matched, 120u);
}

}  // namespace
}  // namespace pnlidar::tracking
