#include <gtest/gtest.h>

#include <cmath>

#include "pnlidar/scoring/classification_score.h"

namespace pnlidar::eval {
namespace {

// A 0.5 x 0.5 x 1.7 m person-sized box at (x, y), moved along x by `shift`. Two such boxes
// shifted by d overlap with IoU (0.5 - d) / (0.5 + d).
AxisBox person_box(float x, float y, float shift = 0) {
  return {{x - 0.25f + shift, y - 0.25f, -0.8f}, {x + 0.25f + shift, y + 0.25f, 0.9f}};
}
TruthBox human(float x, float y, bool ignored = false) { return {person_box(x, y), std::hypot(x, y), ignored}; }
Candidate candidate(AxisBox box, float score, bool positive, double range = 5) { return {box, range, score, positive}; }

TEST(BoxIou, IsIntersectionOverUnionOfVolumes) {
  AxisBox unit{{0, 0, 0}, {1, 1, 1}};
  EXPECT_DOUBLE_EQ(box_iou(unit, unit), 1.0);
  EXPECT_DOUBLE_EQ(box_iou(unit, {{0.5f, 0, 0}, {1.5f, 1, 1}}), 0.5 / 1.5);
  EXPECT_DOUBLE_EQ(box_iou(unit, {{0, 0, 0}, {2, 2, 2}}), 1.0 / 8.0);
  EXPECT_DOUBLE_EQ(box_iou({{0, 0, 0}, {2, 1, 1}}, {{1, 0, 0}, {3, 2, 1}}), 1.0 / 5.0);
  EXPECT_DOUBLE_EQ(box_iou(unit, {{1, 0, 0}, {2, 1, 1}}), 0.0);  // touching faces
  EXPECT_DOUBLE_EQ(box_iou(unit, {{3, 3, 3}, {4, 4, 4}}), 0.0);
  EXPECT_DOUBLE_EQ(box_iou({{1, 1, 1}, {1, 1, 1}}, {{1, 1, 1}, {1, 1, 1}}), 0.0);  // empty union
  EXPECT_NEAR(box_iou(person_box(0, 0), person_box(0, 0, 0.1f)), 0.4 / 0.6, 1e-6);
}

TEST(ClassificationScore, APerfectDetectorHasApOneAndNoErrors) {
  ClassificationScore s;
  for (int frame = 0; frame < 2; ++frame) {
    std::vector<TruthBox> truths = {human(4, 0), human(12, 3)};
    std::vector<Candidate> cands = {candidate(person_box(4, 0), 0.9f, true), candidate(person_box(12, 3), 0.8f, true),
                                    candidate(person_box(7, -2), 0.2f, false), candidate(person_box(9, 9), 0.1f, false)};
    auto r = s.add_frame(cands, truths);
    EXPECT_EQ(r[0].ranked, Verdict::TruePositive);
    EXPECT_EQ(r[0].truth, 0);
    EXPECT_EQ(r[1].truth, 1);
    EXPECT_EQ(r[2].ranked, Verdict::FalsePositive);
    EXPECT_EQ(r[2].decided, Verdict::Negative);
  }
  EXPECT_DOUBLE_EQ(s.curve().ap, 1.0);
  const DecisionCounts& c = s.counts();
  EXPECT_EQ(c.humans, 4u);
  EXPECT_EQ(c.tp, 4u);
  EXPECT_EQ(c.fp, 0u);
  EXPECT_EQ(c.fn(), 0u);
  EXPECT_DOUBLE_EQ(c.precision(), 1.0);
  EXPECT_DOUBLE_EQ(c.recall(), 1.0);
  EXPECT_DOUBLE_EQ(c.f1(), 1.0);
  EXPECT_EQ(s.frames(), 2u);
  EXPECT_EQ(s.candidates(), 8u);
}

TEST(ClassificationScore, AKnownRankingOverTwoFramesGivesTheHandComputedAp) {
  ClassificationScore s;
  // Frame 1: humans A, B. Ranked there: .9 on A (TP), .6 a second box on A (FP: A is taken),
  // .5 on B (TP). Frame 2: humans C, D. .8 background (FP), .7 on C (TP); D is never reached.
  // Over both: TP .9, FP .8, TP .7, FP .6, TP .5 with 4 humans: AP = 17/30.
  // The classifier calls human what scores above .65: .9, .8 and .7.
  std::vector<TruthBox> f1 = {human(4, 0), human(6, 2)};
  std::vector<Candidate> c1 = {candidate(person_box(4, 0, 0.05f), 0.6f, false), candidate(person_box(4, 0), 0.9f, true),
                               candidate(person_box(6, 2, 0.1f), 0.5f, false)};
  auto r1 = s.add_frame(c1, f1);
  EXPECT_EQ(r1[0].ranked, Verdict::FalsePositive);
  EXPECT_EQ(r1[1].ranked, Verdict::TruePositive);
  EXPECT_EQ(r1[2].ranked, Verdict::TruePositive);
  std::vector<TruthBox> f2 = {human(3, -3), human(8, 4)};
  std::vector<Candidate> c2 = {candidate(person_box(5, 5), 0.8f, true), candidate(person_box(3, -3), 0.7f, true)};
  s.add_frame(c2, f2);

  EXPECT_NEAR(s.curve().ap, 17.0 / 30.0, 1e-9);
  const DecisionCounts& c = s.counts();
  EXPECT_EQ(c.humans, 4u);
  EXPECT_EQ(c.tp, 2u);
  EXPECT_EQ(c.fp, 1u);
  EXPECT_EQ(c.fn(), 2u);
  EXPECT_EQ(c.fn_unclustered, 1u);  // D
  EXPECT_DOUBLE_EQ(c.precision(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(c.recall(), 0.5);
  EXPECT_DOUBLE_EQ(c.f1(), 4.0 / 7.0);
}

TEST(ClassificationScore, ACandidateTakesTheUnmatchedHumanItOverlapsMost) {
  ClassificationScore s;
  // Two people 0.05 m apart along x: each candidate box overlaps both above 0.5.
  std::vector<TruthBox> truths = {human(4, 0), {person_box(4, 0, 0.05f), 4.05, false}};
  std::vector<Candidate> cands = {candidate(person_box(4, 0, 0.04f), 0.9f, true),
                                  candidate(person_box(4, 0, 0.01f), 0.8f, true)};
  auto r = s.add_frame(cands, truths);
  EXPECT_EQ(r[0].truth, 1);  // closer to the second
  EXPECT_EQ(r[1].truth, 0);  // the second is taken: the first is still free
  EXPECT_EQ(s.counts().tp, 2u);
}

TEST(ClassificationScore, ThresholdCountsMatchOnlyWhatTheClassifierCalledHuman) {
  ClassificationScore s;
  std::vector<TruthBox> truths = {human(4, 0)};
  // A classifier whose decisions disagree with its scores: the ranking matches the .9 box,
  // the decision counts match the .3 box it did call human.
  std::vector<Candidate> cands = {candidate(person_box(4, 0), 0.9f, false),
                                  candidate(person_box(4, 0, 0.05f), 0.3f, true)};
  auto r = s.add_frame(cands, truths);
  EXPECT_EQ(r[0].ranked, Verdict::TruePositive);
  EXPECT_EQ(r[1].ranked, Verdict::FalsePositive);
  EXPECT_EQ(r[0].decided, Verdict::Negative);
  EXPECT_EQ(r[1].decided, Verdict::TruePositive);
  EXPECT_EQ(s.counts().tp, 1u);
  EXPECT_EQ(s.counts().fp, 0u);
}

TEST(ClassificationScore, OverlapAtOrBelowMinIouIsNoMatch) {
  ClassificationScore s;
  std::vector<TruthBox> truths = {human(4, 0)};
  // Shifted by 0.2: IoU 0.3 / 0.7 = 0.43 <= 0.5.
  std::vector<Candidate> cands = {candidate(person_box(4, 0, 0.2f), 0.9f, true)};
  EXPECT_EQ(s.add_frame(cands, truths)[0].ranked, Verdict::FalsePositive);
  EXPECT_EQ(s.counts().fn_unclustered, 1u);

  ClassificationScore loose({0.4, {10, 20}});
  EXPECT_EQ(loose.add_frame(cands, truths)[0].ranked, Verdict::TruePositive);
}

TEST(ClassificationScore, UnclusteredHumansCanBeLeftOutOfTheScoredSet) {
  // One person a cluster matches, one nobody reached.
  std::vector<TruthBox> truths = {human(4, 0), human(9, 3)};
  std::vector<Candidate> cands = {candidate(person_box(4, 0), 0.9f, true)};
  ClassificationScore missed;
  missed.add_frame(cands, truths);
  EXPECT_EQ(missed.counts().humans, 2u);
  EXPECT_EQ(missed.counts().fn(), 1u);
  EXPECT_DOUBLE_EQ(missed.curve().ap, 0.5);

  ClassificationScore ignored({0.5, {10, 20}, /*unclustered_missed=*/false});
  ignored.add_frame(cands, truths);
  EXPECT_EQ(ignored.counts().humans, 1u);
  EXPECT_EQ(ignored.counts().fn(), 0u);
  EXPECT_EQ(ignored.counts().fn_unclustered, 1u);
  EXPECT_DOUBLE_EQ(ignored.curve().ap, 1.0);
  EXPECT_DOUBLE_EQ(ignored.counts().recall(), 1.0);
}

TEST(ClassificationScore, CandidatesOnIgnoredObjectsCountAsNothing) {
  ClassificationScore s;
  // A group (ignored), a person outside the scored limits (ignored) and a scored person
  // standing 0.05 m from the group, so a box on the group overlaps the person at 0.82 too.
  TruthBox group{person_box(8, 0, 0.05f), 8.05, true};
  std::vector<TruthBox> truths = {group, human(15, 0, /*ignored=*/true), human(8, 0)};
  std::vector<Candidate> cands = {
      candidate(group.box, 0.9f, true),              // best overlap is the group: ignored
      candidate(person_box(15, 0), 0.8f, true),      // on the ignored person
      candidate(person_box(8, 0, 0.3f), 0.7f, true),  // IoU 1/3 with the group, 1/4 with the person: FP
      candidate(group.box, 0.6f, true),              // a second box on the group: still ignored
  };
  auto r = s.add_frame(cands, truths);
  EXPECT_EQ(r[0].ranked, Verdict::Ignored);
  EXPECT_EQ(r[1].ranked, Verdict::Ignored);
  EXPECT_EQ(r[2].ranked, Verdict::FalsePositive);
  EXPECT_EQ(r[3].ranked, Verdict::Ignored);
  EXPECT_EQ(r[0].decided, Verdict::Ignored);
  const DecisionCounts& c = s.counts();
  EXPECT_EQ(c.humans, 1u);
  EXPECT_EQ(c.tp, 0u);
  EXPECT_EQ(c.fp, 1u);
  EXPECT_EQ(c.fn(), 1u);
  EXPECT_EQ(c.fn_unclustered, 0u);  // the group's box reached the person
  EXPECT_EQ(s.ignored_candidates(), 3u);
  EXPECT_EQ(s.ignored_truths(), 2u);
  EXPECT_DOUBLE_EQ(s.curve().ap, 0.0);
}

TEST(ClassificationScore, CountsByRangeBandOfTheTruthOrOfTheFalsePositive) {
  ClassificationScore s;
  std::vector<TruthBox> truths = {human(5, 0), human(15, 0), human(0, 25)};
  std::vector<Candidate> cands = {
      candidate(person_box(5, 0), 0.9f, true, /*range=*/5),
      // A TP whose own centroid lies in another band (as a cluster's may) goes by its truth.
      candidate(person_box(0, 25), 0.8f, true, /*range=*/19),
      candidate(person_box(0, 12), 0.7f, true, /*range=*/12),  // FP at 12 m
  };
  s.add_frame(cands, truths);
  ASSERT_EQ(s.band_count(), 3u);
  EXPECT_EQ(s.band_name(0), "0-10");
  EXPECT_EQ(s.band_name(1), "10-20");
  EXPECT_EQ(s.band_name(2), "20+");
  EXPECT_EQ(s.band_counts(0).tp, 1u);
  EXPECT_EQ(s.band_counts(1).humans, 1u);
  EXPECT_EQ(s.band_counts(1).tp, 0u);
  EXPECT_EQ(s.band_counts(1).fp, 1u);
  EXPECT_EQ(s.band_counts(1).fn_unclustered, 1u);
  EXPECT_EQ(s.band_counts(2).tp, 1u);
  EXPECT_DOUBLE_EQ(s.band_curve(0).ap, 1.0);
  EXPECT_DOUBLE_EQ(s.band_curve(1).ap, 0.0);
  EXPECT_DOUBLE_EQ(s.band_curve(2).ap, 1.0);
  // Over all: TP, TP, FP with 3 humans: AP = 2/3.
  EXPECT_NEAR(s.curve().ap, 2.0 / 3.0, 1e-12);
}

TEST(ClassificationScore, BandEdgesAreParametersAndBelongToTheBandAbove) {
  ClassificationScore s({0.5, {7.5}});
  ASSERT_EQ(s.band_count(), 2u);
  EXPECT_EQ(s.band_name(0), "0-7.5");
  EXPECT_EQ(s.band_name(1), "7.5+");
  EXPECT_EQ(s.band_of(7.4999), 0u);
  EXPECT_EQ(s.band_of(7.5), 1u);
  ClassificationScore one({0.5, {}});
  EXPECT_EQ(one.band_name(0), "0+");
  EXPECT_THROW(ClassificationScore({0.5, {20, 10}}), std::invalid_argument);
  EXPECT_THROW(ClassificationScore({1.0, {10}}), std::invalid_argument);
}

TEST(ClassificationScore, CandidatesWithoutAScoreAreSkippedAndCounted) {
  ClassificationScore s;
  std::vector<TruthBox> truths = {human(4, 0), human(6, 0)};
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<Candidate> cands = {candidate(person_box(4, 0), nan, true), candidate(person_box(6, 0), 0.7f, true)};
  auto r = s.add_frame(cands, truths);
  EXPECT_EQ(r[0].ranked, Verdict::Unscored);
  EXPECT_EQ(r[0].decided, Verdict::Unscored);
  EXPECT_EQ(s.unscored(), 1u);
  EXPECT_EQ(s.counts().tp, 1u);
  EXPECT_EQ(s.counts().fn(), 1u);
  EXPECT_EQ(s.counts().fn_unclustered, 0u);  // a cluster was there, only its score was not
  EXPECT_DOUBLE_EQ(s.curve().ap, 0.5);
}

TEST(ClassificationScore, EmptyFramesLeaveRatiosUndefined) {
  ClassificationScore s;
  s.add_frame({}, {});
  EXPECT_EQ(s.frames(), 1u);
  EXPECT_TRUE(std::isnan(s.counts().precision()));
  EXPECT_TRUE(std::isnan(s.counts().recall()));
  EXPECT_TRUE(std::isnan(s.counts().f1()));
  EXPECT_TRUE(std::isnan(s.curve().ap));

  // People and no candidates: every one missed by the segmentation, AP 0.
  std::vector<TruthBox> truths = {human(4, 0), human(6, 0)};
  s.add_frame({}, truths);
  EXPECT_EQ(s.counts().fn(), 2u);
  EXPECT_EQ(s.counts().fn_unclustered, 2u);
  EXPECT_DOUBLE_EQ(s.counts().f1(), 0.0);
  EXPECT_DOUBLE_EQ(s.curve().ap, 0.0);

  s.reset();
  EXPECT_EQ(s.frames(), 0u);
  EXPECT_EQ(s.counts().humans, 0u);
}

}  // namespace
}  // namespace pnlidar::eval
