#include <gtest/gtest.h>

#include <cmath>

#include "core/clear_mot.h"

namespace pnlidar::eval {
namespace {

// Object 1 walks along x at 0.1 m a frame; object 2 stands at (0, 5).
TruthObject walker(int frame) { return {1, 0.1 * frame, 0, true}; }
TruthObject stander() { return {2, 0, 5, true}; }
Hypothesis on(const TruthObject& o, std::int64_t track, double dx = 0) { return {track, o.x + dx, o.y}; }

MotCounts frame(ClearMot& m, std::vector<TruthObject> objects, std::vector<Hypothesis> hypotheses) {
  return m.add_frame(objects, hypotheses);
}

TEST(ClearMot, PerfectTracksScoreMotaOneAndMotpZero) {
  ClearMot m;
  for (int f = 0; f < 10; ++f) frame(m, {walker(f), stander()}, {on(walker(f), 7), on(stander(), 8)});
  MotSummary s = m.summary();
  EXPECT_DOUBLE_EQ(s.mota(), 1.0);
  EXPECT_DOUBLE_EQ(s.motp(), 0.0);
  EXPECT_EQ(s.counts.objects, 20u);
  EXPECT_EQ(s.counts.matches, 20u);
  EXPECT_EQ(s.counts.id_switches + s.counts.false_positives + s.counts.misses + s.counts.fragmentations, 0u);
  EXPECT_EQ(s.trajectories, 2u);
  EXPECT_EQ(s.mostly_tracked, 2u);
  EXPECT_EQ(s.frames, 10u);
}

TEST(ClearMot, MotpIsTheMeanDistanceOfTheMatchedPairs) {
  ClearMot m;
  frame(m, {walker(0), stander()}, {on(walker(0), 7, 0.1), on(stander(), 8, 0.3)});
  frame(m, {walker(1), stander()}, {on(walker(1), 7, 0.2), on(stander(), 8, 0.2)});
  EXPECT_NEAR(m.summary().motp(), (0.1 + 0.3 + 0.2 + 0.2) / 4, 1e-12);
}

TEST(ClearMot, ATrackReplacedByAnotherIsOneIdentitySwitch) {
  ClearMot m;
  for (int f = 0; f < 10; ++f) frame(m, {walker(f)}, {on(walker(f), f < 5 ? 7 : 9)});
  MotSummary s = m.summary();
  EXPECT_EQ(s.counts.id_switches, 1u);
  EXPECT_EQ(s.counts.fragmentations, 0u);
  EXPECT_DOUBLE_EQ(s.mota(), 1.0 - 1.0 / 10.0);
}

TEST(ClearMot, TwoTracksTradingTheirPeopleAreTwoSwitches) {
  // Two people walking 1 m apart; at frame 3 the tracks jump to the other person (farther
  // than max_distance from their own, so the old correspondences cannot stand).
  ClearMot m;
  for (int f = 0; f < 6; ++f) {
    TruthObject a{1, 0.1 * f, 0, true}, b{2, 0.1 * f, 1.0, true};
    const bool traded = f >= 3;
    frame(m, {a, b}, {on(traded ? b : a, 7), on(traded ? a : b, 8)});
  }
  EXPECT_EQ(m.summary().counts.id_switches, 2u);
}

TEST(ClearMot, KeepsLastFramesCorrespondenceWhileItIsWithinTheThreshold) {
  // Track 8 passes closer to the walker than its own track 7 is, but 7 stays within 0.5 m:
  // no switch. When 7 drifts beyond the threshold, 8 takes over: one switch.
  ClearMot m;
  frame(m, {walker(0)}, {on(walker(0), 7)});
  frame(m, {walker(1)}, {on(walker(1), 7, 0.45), on(walker(1), 8, 0.05)});
  EXPECT_EQ(m.matches().at(0).hypothesis, 0u);
  EXPECT_EQ(m.summary().counts.id_switches, 0u);
  EXPECT_EQ(m.summary().counts.false_positives, 1u);
  frame(m, {walker(2)}, {on(walker(2), 7, 0.55), on(walker(2), 8, 0.05)});
  EXPECT_EQ(m.matches().at(0).hypothesis, 1u);
  EXPECT_TRUE(m.matches().at(0).id_switch);
  EXPECT_EQ(m.summary().counts.id_switches, 1u);
}

TEST(ClearMot, MatchesAsManyPairsAsPossibleNotGreedily) {
  // A at 0, B at 0.5; track 7 at 0.1 (0.1 from A, 0.4 from B), track 8 at -0.45 (A only).
  // Nearest first gives 7 to A and leaves B and 8 unmatched, as does the least total
  // distance if a pair beyond the threshold were cheap; the optimum matches both.
  ClearMot m;
  MotCounts c = frame(m, {{1, 0, 0, true}, {2, 0.5, 0, true}}, {{7, 0.1, 0}, {8, -0.45, 0}});
  EXPECT_EQ(c.matches, 2u);
  EXPECT_EQ(c.misses + c.false_positives, 0u);
  ASSERT_EQ(m.matches().size(), 2u);
  EXPECT_EQ(m.matches()[0].hypothesis, 1u);  // A with 8
  EXPECT_EQ(m.matches()[1].hypothesis, 0u);  // B with 7
}

TEST(ClearMot, PrefersTheCloserPairsAmongEquallyManyMatches) {
  ClearMot m;
  frame(m, {{1, 0, 0, true}, {2, 0.3, 0, true}}, {{7, 0.29, 0}, {8, 0.01, 0}});
  EXPECT_EQ(m.matches()[0].hypothesis, 1u);
  EXPECT_EQ(m.matches()[1].hypothesis, 0u);
  EXPECT_NEAR(m.summary().motp(), (0.01 + 0.01) / 2, 1e-12);
}

TEST(ClearMot, TheDistanceThresholdIsInclusive) {
  ClearMot m(ClearMotRules{.max_distance = 0.5});
  EXPECT_EQ(frame(m, {{1, 0, 0, true}}, {{7, 0.5, 0}}).matches, 1u);
  MotCounts c = frame(m, {{1, 0, 0, true}}, {{7, 0.5000001, 0}});
  EXPECT_EQ(c.matches, 0u);
  EXPECT_EQ(c.misses, 1u);
  EXPECT_EQ(c.false_positives, 1u);
}

TEST(ClearMot, AnInterruptionThatResumesIsOneFragmentation) {
  // Tracked in frames 0-2, lost in 3-4, tracked again (same track) in 5-9, lost in 10-11.
  ClearMot m;
  for (int f = 0; f < 12; ++f) {
    const bool tracked = f <= 2 || (f >= 5 && f <= 9);
    frame(m, {walker(f)}, tracked ? std::vector<Hypothesis>{on(walker(f), 7)} : std::vector<Hypothesis>{});
  }
  MotSummary s = m.summary();
  EXPECT_EQ(s.counts.fragmentations, 1u);  // the loss at the end never resumes
  EXPECT_EQ(s.counts.id_switches, 0u);     // the same track after the gap
  EXPECT_EQ(s.counts.misses, 4u);
  EXPECT_EQ(s.counts.matches, 8u);
}

TEST(ClearMot, ATrackResumingUnderANewIdIsAFragmentAndASwitch) {
  ClearMot m;
  frame(m, {walker(0)}, {on(walker(0), 7)});
  frame(m, {walker(1)}, {});
  frame(m, {walker(2)}, {on(walker(2), 9)});
  MotSummary s = m.summary();
  EXPECT_EQ(s.counts.fragmentations, 1u);
  EXPECT_EQ(s.counts.id_switches, 1u);  // compared with the last track it had, across the gap
}

TEST(ClearMot, CountsFalsePositivesAndMissesIntoMota) {
  // 3 frames of two people. Frame 0: both tracked. Frame 1: the stander missed, plus a ghost
  // track far away. Frame 2: both tracked, two ghosts.
  ClearMot m;
  frame(m, {walker(0), stander()}, {on(walker(0), 7), on(stander(), 8)});
  frame(m, {walker(1), stander()}, {on(walker(1), 7), {20, 9, 9}});
  frame(m, {walker(2), stander()}, {on(walker(2), 7), on(stander(), 8), {21, -9, 9}, {22, 9, -9}});
  MotSummary s = m.summary();
  EXPECT_EQ(s.counts.objects, 6u);
  EXPECT_EQ(s.counts.misses, 1u);
  EXPECT_EQ(s.counts.false_positives, 3u);
  EXPECT_EQ(s.counts.matches, 5u);
  EXPECT_DOUBLE_EQ(s.mota(), 1.0 - (1.0 + 3.0) / 6.0);
}

TEST(ClearMot, SortsTrajectoriesIntoMostlyTrackedPartlyTrackedAndMostlyLost) {
  // Ten frames each; objects 1..4 are matched in 8, 7, 3 and 2 of them.
  ClearMot m;
  const int matched[] = {8, 7, 3, 2};
  for (int f = 0; f < 10; ++f) {
    std::vector<TruthObject> objects;
    std::vector<Hypothesis> tracks;
    for (int k = 0; k < 4; ++k) {
      objects.push_back({k + 1, 0, 3.0 * k, true});
      if (f < matched[k]) tracks.push_back({100 + k, 0, 3.0 * k});
    }
    frame(m, objects, tracks);
  }
  MotSummary s = m.summary();
  EXPECT_EQ(s.trajectories, 4u);
  EXPECT_EQ(s.mostly_tracked, 1u);     // 80 % is enough
  EXPECT_EQ(s.partially_tracked, 2u);  // 70 % and 30 %
  EXPECT_EQ(s.mostly_lost, 1u);        // 20 % is lost
}

TEST(ClearMot, ExcusesTracksOnDontCareObjectsAndNeverMissesThem) {
  ClearMot m;
  TruthObject hidden{3, 4, 4, false};
  MotCounts c = frame(m, {walker(0), hidden}, {on(walker(0), 7), {8, 4.2, 4}});
  EXPECT_EQ(c.objects, 1u);
  EXPECT_EQ(c.false_positives, 0u);
  EXPECT_EQ(c.excused, 1u);
  EXPECT_EQ(c.misses, 0u);
  // Without the excuse the same track is a false positive.
  ClearMot strict(ClearMotRules{.excuse_near_unscored = false});
  c = frame(strict, {walker(0), hidden}, {on(walker(0), 7), {8, 4.2, 4}});
  EXPECT_EQ(c.false_positives, 1u);
  EXPECT_EQ(c.excused, 0u);
  // A scored person nearby takes precedence over the don't-care one.
  ClearMot both;
  c = frame(both, {{1, 0, 0, true}, {3, 0.3, 0, false}}, {{7, 0.2, 0}});
  EXPECT_EQ(c.matches, 1u);
  EXPECT_EQ(c.excused, 0u);
}

TEST(ClearMot, FramesNotScoredDoNotBreakATrajectory) {
  // Hidden (not scored) in frames 2-3 while its track coasts: no miss, no fragment.
  ClearMot m;
  for (int f = 0; f < 6; ++f) {
    TruthObject o = walker(f);
    o.scored = f < 2 || f > 3;
    frame(m, {o}, {on(o, 7)});
  }
  MotSummary s = m.summary();
  EXPECT_EQ(s.counts.objects, 4u);
  EXPECT_EQ(s.counts.misses + s.counts.false_positives + s.counts.fragmentations + s.counts.id_switches, 0u);
  EXPECT_EQ(s.counts.excused, 2u);
  EXPECT_EQ(s.mostly_tracked, 1u);
}

TEST(ClearMot, EndingASequenceForgetsIdsButKeepsTotals) {
  ClearMot m;
  frame(m, {walker(0)}, {on(walker(0), 7)});
  m.end_sequence();
  // The same object id in a new sequence, with another track id: a new trajectory, no switch.
  frame(m, {walker(0)}, {on(walker(0), 1)});
  MotSummary s = m.summary();
  EXPECT_EQ(s.counts.id_switches, 0u);
  EXPECT_EQ(s.trajectories, 2u);
  EXPECT_EQ(s.counts.matches, 2u);
  EXPECT_EQ(s.frames, 2u);
}

TEST(ClearMot, UndefinedScoresAreNaN) {
  ClearMot m;
  frame(m, {}, {{7, 0, 0}});
  EXPECT_TRUE(std::isnan(m.summary().mota()));
  EXPECT_TRUE(std::isnan(m.summary().motp()));
  EXPECT_EQ(m.summary().counts.false_positives, 1u);
}

TEST(ClearMot, RefusesRepeatedIdsAndBadRules) {
  ClearMot m;
  EXPECT_THROW(frame(m, {walker(0), {1, 3, 3, true}}, {}), std::invalid_argument);
  EXPECT_THROW(frame(m, {}, {{7, 0, 0}, {7, 1, 1}}), std::invalid_argument);
  // Don't-care objects may repeat ids (or have none).
  EXPECT_NO_THROW(frame(m, {{0, 1, 1, false}, {0, 2, 2, false}}, {}));
  EXPECT_THROW(ClearMot(ClearMotRules{.max_distance = 0}), std::invalid_argument);
  EXPECT_THROW(ClearMot(ClearMotRules{.mostly_tracked = 0.2, .mostly_lost = 0.3}), std::invalid_argument);
}

}  // namespace
}  // namespace pnlidar::eval
