#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "tracker_test_support.h"

namespace pnlidar::tracking {
namespace {

using test::cartesian_config;
using test::Feeder;

TEST(Birth, AfterBirthHitsConsistentObservations) {
  Feeder f(cartesian_config());  // birth_hits 4
  for (int k = 1; k <= 3; ++k) {
    const StepResult& r = f.frame({{5.0 + 0.1 * k, 1.0}});
    EXPECT_EQ(r.born, 0u);
    EXPECT_TRUE(f.tracker.tracks().empty()) << "frame " << k;
    EXPECT_EQ(f.tracker.candidates(), 1u);
  }
  const StepResult& r = f.frame({{5.4, 1.0}});
  EXPECT_EQ(r.born, 1u);
  ASSERT_EQ(f.tracker.tracks().size(), 1u);
  const Track& t = f.tracker.tracks()[0];
  EXPECT_EQ(t.id, 1);
  EXPECT_EQ(t.hits, 4u);
  EXPECT_EQ(t.age, 0u);
  EXPECT_EQ(t.misses, 0u);
  // At the last observation, moving at (last - first) / (t_last - t_first) = 0.3 m / 0.3 s.
  EXPECT_DOUBLE_EQ(t.x(0), 5.4);
  EXPECT_DOUBLE_EQ(t.x(2), 1.0);
  EXPECT_NEAR(t.x(1), 1.0, 1e-9);
  EXPECT_NEAR(t.x(3), 0.0, 1e-12);
  EXPECT_EQ(t.P, default_initial_covariance(ObservationKind::Cartesian));
  ASSERT_EQ(t.history.size(), 1u);
  EXPECT_EQ(t.history.back().cluster, 0);
  EXPECT_EQ(t.history.back().sequence, 4u);
  EXPECT_EQ(f.tracker.candidates(), 0u);

  TrackerConfig one = cartesian_config();
  one.birth_hits = 1;
  Feeder g(one);
  g.frame({{2, 2}, {6, 6}});
  ASSERT_EQ(g.tracker.tracks().size(), 2u);
  EXPECT_EQ(g.tracker.tracks()[1].id, 2);
  EXPECT_EQ(g.tracker.tracks()[1].x, State(6, 0, 6, 0));
}

TEST(Birth, ObservationsThatJumpNeverMakeATrack) {
  Feeder f(cartesian_config());
  for (int k = 0; k < 10; ++k) f.frame({{5.0 + 2.0 * k, 1.0}});  // 2 m a frame: outside the static gate
  EXPECT_TRUE(f.tracker.tracks().empty());
  EXPECT_EQ(f.tracker.counters().tracks_born, 0u);
  // Only the candidates still within birth_max_gap of their last observation are kept.
  EXPECT_EQ(f.tracker.candidates(), 4u);
}

TEST(Birth, SuccessiveObservationsMayBeAtMostBirthMaxGapFramesApart) {
  auto run = [](int max_gap) {
    TrackerConfig c = cartesian_config();
    c.birth_max_gap = max_gap;
    Feeder f(c);
    int born_at = 0;
    for (int k = 1; k <= 8; ++k) {
      const bool seen = k != 3;  // frame 3 has no observation
      const StepResult& r = seen ? f.frame({{5, 1}}) : f.frame({});
      if (r.born > 0 && born_at == 0) born_at = k;
    }
    return born_at;
  };
  EXPECT_EQ(run(2), 5);  // frames 1, 2, 4, 5
  EXPECT_EQ(run(1), 7);  // frames 1-2 forgotten at frame 4; then 4, 5, 6, 7
}

// A static track at (5, 1) after `frames` exact observations.
Feeder established(TrackerConfig c, int frames = 12) {
  Feeder f(std::move(c));
  for (int k = 0; k < frames; ++k) f.frame({{5, 1}});
  return f;
}

// The squared Mahalanobis distance per metre^2 of an x offset for the track's next frame.
double d2_per_m2_along_x(const Feeder& f) {
  const Track& t = f.tracker.tracks().at(0);
  State x = t.x;
  StateCov P = t.P;
  cv_predict(x, P, f.dt, f.tracker.config().process);
  const MeasurementPrediction m = predict_measurement_linear(x, P, f.tracker.config().observation);
  return m.S_inv(0, 0);
}

TEST(Gating, ChiSquareQuantileForTwoDegreesOfFreedom) {
  EXPECT_NEAR(chi_square_2dof_quantile(0.99), 9.2103404, 1e-6);  // -2 ln 0.01
  EXPECT_NEAR(chi_square_2dof_quantile(0.95), 5.9914645, 1e-6);
  // The CDF of chi2(2) is 1 - exp(-x/2): the quantile inverts it.
  for (double p : {0.1, 0.5, 0.9, 0.999}) EXPECT_NEAR(1 - std::exp(-chi_square_2dof_quantile(p) / 2), p, 1e-12);
}

TEST(Gating, ChiSquareQuantileOnTheSquaredMahalanobisDistance) {
  for (double target_d2 : {9.0, 9.4}) {
    Feeder f = established(cartesian_config());
    ASSERT_EQ(f.tracker.tracks().size(), 1u);
    EXPECT_NEAR(f.tracker.gate(), 9.2103, 1e-4);
    const double offset = std::sqrt(target_d2 / d2_per_m2_along_x(f));
    f.frame({{5 + offset, 1}});
    ASSERT_EQ(f.tracker.tracks().size(), 1u);
    const Track& t = f.tracker.tracks()[0];
    if (target_d2 < 9.21) {
      EXPECT_EQ(t.history.back().cluster, 0) << "d^2 = " << target_d2 << " is inside the gate";
      EXPECT_EQ(t.misses, 0u);
      EXPECT_EQ(f.tracker.candidates(), 0u);
    } else {
      EXPECT_EQ(t.history.back().cluster, -1) << "d^2 = " << target_d2 << " is outside the gate";
      EXPECT_EQ(t.misses, 1u);
      EXPECT_EQ(f.tracker.candidates(), 1u);  // the observation went to track birth
    }
  }
}

// Two people walking side by side along +x, 0.6 m apart; at frame 31 noise puts A's
// observation 0.27 m to A's right and B's 0.24 m to A's left, between the two.
struct Crossing {
  std::int64_t id_a = 0, id_b = 0;
  std::int32_t cluster_a = -2, cluster_b = -2;  // who updated A and B at frame 31
  double final_y_a = 0;
};

Crossing side_by_side(AssociationKind association) {
  TrackerConfig c = cartesian_config();
  c.observation = ObservationModel::cartesian(0.3, 0.3);
  c.association = association;
  Feeder f(c);
  auto at = [](int k, double y) { return std::pair<double, double>{0.1 * k, y}; };
  for (int k = 1; k <= 30; ++k) f.frame({at(k, 0.0), at(k, 0.6)});
  Crossing out;
  for (const Track& t : f.tracker.tracks()) (std::abs(t.x(2)) < 0.1 ? out.id_a : out.id_b) = t.id;
  // Greedy's swap needs B's pair with A's observation inside the gate: check it is.
  const Track& b = *f.find(out.id_b);
  State xb = b.x;
  StateCov Pb = b.P;
  cv_predict(xb, Pb, f.dt, c.process);
  const MeasurementPrediction mb = predict_measurement_linear(xb, Pb, c.observation);
  const Measurement nu(0.1 * 31 - xb(0), -0.27 - xb(2));
  EXPECT_LT(mb.distance2(nu), f.tracker.gate());
  f.frame({at(31, -0.27), at(31, 0.24)});
  out.cluster_a = f.find(out.id_a)->history.back().cluster;
  out.cluster_b = f.find(out.id_b)->history.back().cluster;
  for (int k = 32; k <= 45; ++k) f.frame({at(k, 0.0), at(k, 0.6)});
  out.final_y_a = f.find(out.id_a)->x(2);
  return out;
}

TEST(Association, HungarianKeepsIdentitiesWhereGreedySwapsThem) {
  const Crossing h = side_by_side(AssociationKind::Hungarian);
  ASSERT_NE(h.id_a, 0);
  ASSERT_NE(h.id_b, 0);
  // Costs at frame 31 (equal S for both tracks): kept 0.27^2 + 0.36^2 = 0.20, swapped
  // 0.24^2 + 0.87^2 = 0.81. Greedy takes A's smallest entry, 0.24^2, first.
  EXPECT_EQ(h.cluster_a, 0);
  EXPECT_EQ(h.cluster_b, 1);
  EXPECT_NEAR(h.final_y_a, 0.0, 0.05);

  const Crossing g = side_by_side(AssociationKind::Greedy);
  EXPECT_EQ(g.cluster_a, 1) << "greedy gives A the observation of B";
  EXPECT_EQ(g.cluster_b, 0);
}

// A track that coasted `unseen` frames, then one observation `offset` metres along x from
// its (static) prediction: whether that observation updated it.
bool takes_after_coasting(double reach, double growth, int unseen, double offset) {
  TrackerConfig c = cartesian_config();
  c.max_misses = 0;
  c.max_position_variance = 100;
  c.reach = reach;
  c.reach_growth = growth;
  Feeder f = established(c);
  for (int k = 0; k < unseen; ++k) f.frame({});
  f.frame({{5 + offset, 1}});
  return f.tracker.tracks().at(0).history.back().cluster == 0;
}

TEST(Gating, ReachBoundsWhatACoastingTrackMayTake) {
  // After 2 s unseen the covariance gate spans metres (S_xx grows with dt^3): 1.5 m is inside.
  EXPECT_TRUE(takes_after_coasting(0, 0, 20, 1.5)) << "the chi-square gate alone";
  EXPECT_FALSE(takes_after_coasting(0.5, 0, 20, 1.5)) << "beyond a reach of 0.5 m";
  EXPECT_TRUE(takes_after_coasting(0.5, 0, 20, 0.45));
  // The reach grows by reach_growth for every second since the last observation: the last
  // frame comes 2.1 s after it, so 0.5 + 0.5 * 2.1 = 1.55 m.
  EXPECT_TRUE(takes_after_coasting(0.5, 0.5, 20, 1.5));
  EXPECT_FALSE(takes_after_coasting(0.5, 0.5, 20, 1.6));
  EXPECT_FALSE(takes_after_coasting(0.5, 0.5, 2, 1.5)) << "0.5 + 0.5 * 0.3 = 0.65 m after 2 frames unseen";
}

TEST(Gating, AnObservationBeyondReachGoesToBirthAndTheNeighbourKeepsItsTrack) {
  // A neighbour 0.8 m away appears while the track coasts: with the gate alone the coasting
  // track takes it; with a 0.5 m reach it stays unobserved and the neighbour is a candidate.
  for (double reach : {0.0, 0.5}) {
    TrackerConfig c = cartesian_config();
    c.max_misses = 0;
    c.max_position_variance = 100;
    c.reach = reach;
    Feeder f = established(c);
    for (int k = 0; k < 10; ++k) f.frame({});
    f.frame({{5.8, 1}});
    const Track& t = f.tracker.tracks().at(0);
    if (reach == 0) {
      EXPECT_EQ(t.history.back().cluster, 0);
      EXPECT_EQ(t.misses, 0u);
    } else {
      EXPECT_EQ(t.history.back().cluster, -1);
      EXPECT_EQ(t.misses, 11u);
      EXPECT_EQ(f.tracker.candidates(), 1u);
    }
  }
}

TEST(Deletion, AfterMaxMissesConsecutiveFramesUnseen) {
  TrackerConfig c = cartesian_config();
  c.max_misses = 5;
  c.max_position_variance = 1e6;  // only the miss rule can act
  Feeder f = established(c, 10);   // born at frame 4, updated at 5..10
  for (int k = 1; k <= 4; ++k) {
    const StepResult& r = f.frame({});
    EXPECT_TRUE(r.ended.empty());
    ASSERT_EQ(f.tracker.tracks().size(), 1u);
    EXPECT_EQ(f.tracker.tracks()[0].misses, std::uint32_t(k));
  }
  const StepResult& r = f.frame({});
  ASSERT_EQ(r.ended.size(), 1u);
  EXPECT_EQ(r.end_reasons[0], EndReason::Misses);
  EXPECT_TRUE(f.tracker.tracks().empty());
  const HistoryRing& h = r.ended[0].history;
  ASSERT_EQ(h.size(), 12u);  // frames 4 to 15
  for (std::size_t i = 0; i < h.size(); ++i) {
    EXPECT_EQ(h[i].sequence, 4 + i);
    EXPECT_EQ(h[i].cluster, i < 7 ? 0 : -1) << "sample " << i;
  }
  EXPECT_EQ(f.tracker.counters().ended_by_misses, 1u);
  EXPECT_EQ(f.tracker.counters().tracks_ended, 1u);
}

TEST(Deletion, WhenThePositionVarianceExceedsTheLimit) {
  TrackerConfig c = cartesian_config();
  c.max_misses = 0;  // only the variance rule can act
  Feeder f = established(c, 20);
  // How many predictions it takes, worked out from the track's covariance now.
  StateCov P = f.tracker.tracks().at(0).P;
  int expected = 0;
  do {
    State unused = State::Zero();
    cv_predict(unused, P, f.dt, c.process);
    ++expected;
  } while (P(0, 0) + P(2, 2) <= 1.0);
  int frames = 0;
  const StepResult* r = nullptr;
  do {
    r = &f.frame({});
    ++frames;
    ASSERT_LT(frames, 100) << "the track never became uncertain enough";
  } while (r->ended.empty());
  EXPECT_EQ(frames, expected);
  EXPECT_EQ(r->end_reasons[0], EndReason::Variance);
  const HistoryRing& h = r->ended[0].history;
  const TrackSample& last = h.back();
  const TrackSample& before = h[h.size() - 2];
  EXPECT_GT(last.var_x + last.var_y, 1.0);
  EXPECT_LE(before.var_x + before.var_y, 1.0);
  // With sigma_a = 1.4 m/s^2 a well-observed track at 10 Hz coasts for 1.7 s.
  EXPECT_EQ(frames, 17);
}

TEST(History, KeepsTheNewestHistoryLengthSamples) {
  TrackerConfig c = cartesian_config();
  c.history_length = 5;
  c.max_misses = 1;
  Feeder f = established(c, 20);
  const StepResult& r = f.frame({});  // frame 21 ends it
  ASSERT_EQ(r.ended.size(), 1u);
  const HistoryRing& h = r.ended[0].history;
  ASSERT_EQ(h.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(h[i].sequence, 17 + i);
  EXPECT_EQ(h.back().cluster, -1);
}

TEST(Tracker, ResetStartsANewSequence) {
  Feeder f = established(cartesian_config());
  ASSERT_EQ(f.tracker.tracks().size(), 1u);
  f.tracker.reset();
  EXPECT_TRUE(f.tracker.tracks().empty());
  EXPECT_EQ(f.tracker.candidates(), 0u);
  f.stamp = 0;  // time may start again after a reset
  for (int k = 0; k < 4; ++k) EXPECT_EQ(f.frame({{1, 1}}).verdict, FrameVerdict::Accepted);
  ASSERT_EQ(f.tracker.tracks().size(), 1u);
  EXPECT_EQ(f.tracker.tracks()[0].id, 1);
  EXPECT_EQ(f.tracker.counters().tracks_born, 2u);  // counters describe the whole run
}

TEST(Tracker, ConfigurationProblemsAreNamed) {
  TrackerConfig c;
  c.filter = FilterKind::Kalman;  // with the default polar model
  c.max_position_variance = 0.4;  // below the polar P0's 0.5 m^2
  c.reach = -1;
  c.reach_growth = std::nan("");
  const auto problems = c.problems();
  ASSERT_EQ(problems.size(), 4u);
  EXPECT_EQ(problems[0].field, "filter");
  EXPECT_EQ(problems[1].field, "reach");
  EXPECT_EQ(problems[2].field, "reach_growth");
  EXPECT_EQ(problems[3].field, "max_position_variance");
  EXPECT_THROW(MultiTargetTracker{c}, std::invalid_argument);
  EXPECT_TRUE(TrackerConfig{}.problems().empty());
}

}  // namespace
}  // namespace pnlidar::tracking
