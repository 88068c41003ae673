// The trajectory statistics and the tests of eqs. 10-13 on hand-made tracks.

#include "core/trajectory_rules.h"

#include <gtest/gtest.h>

#include <cmath>

#include "trajectory_test_support.h"

namespace pnlidar::trajectory_experts {
namespace {

using testing::ring_of;
using testing::walk;

PositiveRules walking_rules() {
  PositiveRules r;
  r.min_duration = 3.0, r.min_path = 3.0, r.min_speed = 0.3, r.max_speed = 1.4, r.max_variance = 0.1;
  return r;
}

TEST(TrajectoryStats, AreTheHandComputedPathDurationSpeedAndVariance) {
  std::vector<TrackEntry> entries(3);
  entries[0].x = 0, entries[0].y = 0, entries[0].stamp = 10.0;
  entries[1].x = 3, entries[1].y = 4, entries[1].stamp = 10.5;    // a 5 m step
  entries[2].x = 3, entries[2].y = 6, entries[2].stamp = 12.0;    // then 2 m
  entries[0].vx = 3, entries[0].vy = 4;                            // |v| = 5
  entries[1].vx = 0, entries[1].vy = 1;                            // 1
  entries[2].vx = 0, entries[2].vy = 0;                            // 0
  entries[0].var_x = 0.1, entries[0].var_y = 0.2;
  entries[1].var_x = 0.3, entries[1].var_y = 0.0;
  entries[2].var_x = 0.0, entries[2].var_y = 0.3;
  for (std::size_t k = 0; k < 3; ++k) entries[k].sequence = k;
  const EntryRing ring = ring_of(entries);
  const TrajectoryStats s = trajectory_stats(ring, 0, 3);
  EXPECT_DOUBLE_EQ(s.path, 7.0);
  EXPECT_DOUBLE_EQ(s.duration, 2.0);
  EXPECT_DOUBLE_EQ(s.mean_speed, 2.0);
  EXPECT_DOUBLE_EQ(s.mean_variance, 0.3);
  const TrajectoryStats tail = trajectory_stats(ring, 1, 2);
  EXPECT_DOUBLE_EQ(tail.path, 2.0);
  EXPECT_DOUBLE_EQ(tail.duration, 1.5);
  EXPECT_DOUBLE_EQ(tail.mean_speed, 0.5);
}

TEST(TrajectoryStats, SpeedIsTheNormOfTheVelocityNotTheSumOfItsComponents) {
  // Diagonal walk with vx = 1, vy = -1: the speed is sqrt(2); the authors' |vx + vy| gives 0.
  const EntryRing ring = ring_of(walk(10, 1.0, -1.0));
  EXPECT_NEAR(trajectory_stats(ring, 0, 10).mean_speed, std::sqrt(2.0), 1e-12);
  // Which puts it above a v_max of 1.4 m/s: too fast for the P-expert, and not "static".
  const Verdict v = judge_positive(ring_of(walk(51, 1.0, -1.0)), true, walking_rules());
  EXPECT_TRUE(v.judged);
  EXPECT_EQ(v.failures, kSpeed);
}

TEST(PositiveRules, AcceptAWalkerAtOneMetrePerSecondThatWasOnceClassifiedHuman) {
  const EntryRing ring = ring_of(walk(51, 0.6, 0.8));  // 1 m/s for 5 s: 5 m
  const Verdict v = judge_positive(ring, true, walking_rules());
  EXPECT_TRUE(v.judged);
  EXPECT_TRUE(v.accepted);
  EXPECT_NEAR(v.stats.path, 5.0, 1e-9);
  EXPECT_NEAR(v.stats.duration, 5.0, 1e-9);
  EXPECT_EQ(v.stats.entries, 51u);
  // Never classified human: refused, unless the gate is off (the no-expert baseline).
  EXPECT_EQ(judge_positive(ring, false, walking_rules()).failures, kNeverHuman);
  PositiveRules no_gate = walking_rules();
  no_gate.require_human = false;
  EXPECT_TRUE(judge_positive(ring, false, no_gate).accepted);
}

TEST(PositiveRules, RefuseTooFastTooShortTooUncertainAndNotYetLongEnough) {
  const PositiveRules rules = walking_rules();
  EXPECT_EQ(judge_positive(ring_of(walk(51, 2.0, 0.0)), true, rules).failures, kSpeed);       // 2 m/s
  EXPECT_EQ(judge_positive(ring_of(walk(51, 0.5, 0.0)), true, rules).failures, kPath);        // 2.5 m in 5 s
  EXPECT_EQ(judge_positive(ring_of(walk(51, 0.1, 0.0)), true, rules).failures, kPath | kSpeed);
  EXPECT_EQ(judge_positive(ring_of(walk(51, 1.0, 0.0, 0.3)), true, rules).failures, kVariance);
  // 1.3 m/s for 2.9 s covers 3.77 m, but is not yet tracked for K dt = 3 s: not judged at all.
  const Verdict young = judge_positive(ring_of(walk(30, 1.3, 0.0)), true, rules);
  EXPECT_FALSE(young.judged);
  EXPECT_EQ(young.failures, kTooShort);
  EXPECT_FALSE(judge_positive(ring_of(walk(1, 1.0, 0.0)), true, rules).judged);
}

TEST(PositiveRules, BoundsAreInclusive) {
  PositiveRules rules = walking_rules();
  const EntryRing ring = ring_of(walk(41, 1.0, 0.0, 0.08));  // 4 m in 4 s, variance 0.08
  const TrajectoryStats s = trajectory_stats(ring, 0, ring.size());
  rules.min_path = s.path, rules.min_duration = s.duration;
  rules.min_speed = rules.max_speed = s.mean_speed;
  rules.max_variance = s.mean_variance;
  EXPECT_TRUE(judge_positive(ring, true, rules).accepted);
  rules.max_variance = s.mean_variance * 0.999;
  EXPECT_EQ(judge_positive(ring, true, rules).failures, kVariance);
}

TEST(PositiveRules, ChooseTheClustersToCorrect) {
  PositiveRules rules = walking_rules();
  TrackEntry e = testing::walking_entry(3, 1, 0, 0.05);
  EXPECT_TRUE(positive_sample(e, rules));
  e.human = true;  // already classified human: no false negative to correct
  EXPECT_FALSE(positive_sample(e, rules));
  rules.require_human = false;  // the baseline takes every cluster
  EXPECT_TRUE(positive_sample(e, rules));
  e.var_x = e.var_y = 0.06;  // 0.12 > 0.1: too uncertain on its own (Fig. 7)
  EXPECT_FALSE(positive_sample(e, rules));
  rules.per_cluster_variance = false;
  EXPECT_TRUE(positive_sample(e, rules));
  e.emitted = true;
  EXPECT_FALSE(positive_sample(e, rules));
  EXPECT_TRUE(PositiveRules{}.problem() == std::nullopt);
  rules.min_speed = 2.0;
  EXPECT_TRUE(rules.problem().has_value());
}

std::vector<TrackEntry> swaying(std::size_t frames, double sway) {
  std::vector<TrackEntry> out;
  for (std::size_t k = 0; k < frames; ++k) out.push_back(testing::swaying_entry(k, sway));
  return out;
}

TEST(NegativeRules, JudgeTheLatestStretchThatIsJustLongEnough) {
  NegativeRules rules;  // 3 s or 31 entries
  const EntryRing ring = ring_of(swaying(50, 0.001));
  const Verdict v = judge_negative(ring, rules);
  EXPECT_TRUE(v.judged);
  EXPECT_EQ(v.stats.first + v.stats.entries, 50u);
  EXPECT_EQ(v.stats.entries, 31u);  // 3 s at 10 Hz, and the authors' "more than 30"
  rules.min_entries = 10, rules.min_duration = 100;  // the count comes first
  EXPECT_EQ(judge_negative(ring, rules).stats.entries, 10u);
  rules.min_entries = 1000, rules.min_duration = 0.45;  // the span comes first: 0.5 s, 6 entries
  EXPECT_EQ(judge_negative(ring, rules).stats.entries, 6u);
  rules.min_duration = 100;  // neither is reached: not judged
  EXPECT_FALSE(judge_negative(ring, rules).judged);
  EXPECT_FALSE(judge_negative(ring_of(swaying(1, 0)), NegativeRules{}).judged);
}

TEST(NegativeRules, AcceptAStillObjectAndRefuseMovingOrUncertainOnes) {
  NegativeRules rules;
  rules.min_entries = 31, rules.min_duration = 100;
  const Verdict still = judge_negative(ring_of(swaying(40, 0.002)), rules);  // 2 mm of centroid noise
  EXPECT_TRUE(still.accepted);
  EXPECT_NEAR(still.stats.path, 30 * 0.002, 1e-12);
  // A walker at 0.5 m/s: 5 cm steps (each within eq. 13's r_max), but too fast; and 1.5 m in
  // the judged 3 s, which the authors' total path also refuses.
  EXPECT_EQ(judge_negative(ring_of(walk(40, 0.5, 0.0)), rules).failures, kSpeed);
  NegativeRules total = rules;
  total.per_step = false;
  EXPECT_EQ(judge_negative(ring_of(walk(40, 0.5, 0.0)), total).failures, kPath | kSpeed);
  // A jump of 0.3 m in one step fails eq. 13's per-step bound.
  std::vector<TrackEntry> jump = swaying(40, 0.002);
  for (std::size_t k = 30; k < jump.size(); ++k) jump[k].x += 0.3;
  EXPECT_EQ(judge_negative(ring_of(jump), rules).failures, kPath);
  // Still but uncertain (a track coasting between rare observations).
  std::vector<TrackEntry> vague = swaying(40, 0.0);
  for (auto& e : vague) e.var_x = e.var_y = 0.05;
  EXPECT_EQ(judge_negative(ring_of(vague), rules).failures, kVariance);
  // A moving start does not matter once the latest stretch is still.
  std::vector<TrackEntry> stops = walk(20, 1.0, 0.0);
  for (std::size_t k = 20; k < 60; ++k) {
    TrackEntry e = testing::walking_entry(k, 0, 0, 0.004);
    e.x = 1.9;
    stops.push_back(e);
  }
  EXPECT_TRUE(judge_negative(ring_of(stops), rules).accepted);
}

TEST(NegativeRules, AStandingPersonSwayingThreeCentimetresPassesEq13ButNotTheTotalPath) {
  NegativeRules rules;
  rules.min_entries = 31, rules.min_duration = 100;
  const EntryRing ring = ring_of(swaying(31, 0.03));
  const Verdict v = judge_negative(ring, rules);
  EXPECT_NEAR(v.stats.path, 30 * 0.03, 1e-9);  // 0.9 m of sway in 3 s
  EXPECT_NEAR(v.stats.max_step, 0.03, 1e-9);
  EXPECT_TRUE(v.accepted);                      // every step within 0.2 m: static by eq. 13
  rules.per_step = false;
  EXPECT_EQ(judge_negative(ring, rules).failures, kPath);  // the authors' sum: > 0.2 m
  rules.max_path = 1.0;
  EXPECT_TRUE(judge_negative(ring, rules).accepted);
  rules.max_variance = 0.003;  // the swaying track's 0.004 m^2 is then too uncertain
  EXPECT_EQ(judge_negative(ring, rules).failures, kVariance);
}

TEST(NegativeRules, ASpreadBoundRefusesAPersonWhoIsNotCompletelyStill) {
  NegativeRules rules;
  const EntryRing ring = ring_of(swaying(31, 0.03));
  // 15 of the 31 positions are 3 cm off: the mean is 15/31 of the way, the far side 16/31.
  const Verdict v = judge_negative(ring, rules);
  EXPECT_NEAR(v.stats.spread, 0.03 * 16.0 / 31.0, 1e-9);
  EXPECT_TRUE(v.accepted);  // no bound by default: eq. 13 alone
  rules.max_spread = 0.02;
  EXPECT_TRUE(judge_negative(ring, rules).accepted);
  rules.max_spread = 0.015;
  EXPECT_EQ(judge_negative(ring, rules).failures, kSpread);
  EXPECT_TRUE(judge_negative(ring_of(swaying(31, 0.001)), rules).accepted);  // a still object
}

TEST(NegativeRules, TakeOnlyClustersClassifiedHumanUnlessToldOtherwise) {
  const NegativeRules paper;
  TrackEntry e = testing::swaying_entry(0, 0, true);
  EXPECT_TRUE(negative_sample(e, paper));
  e.emitted = true;
  EXPECT_FALSE(negative_sample(e, paper));
  EXPECT_FALSE(negative_sample(testing::swaying_entry(0, 0, false), paper));
  NegativeRules every;
  every.require_human = false;
  EXPECT_TRUE(negative_sample(testing::swaying_entry(0, 0, false), every));
  EXPECT_FALSE(negative_sample(e, every));  // given out already
  NegativeRules r;
  r.min_entries = 1;
  EXPECT_TRUE(r.problem().has_value());
}

}  // namespace
}  // namespace pnlidar::trajectory_experts
