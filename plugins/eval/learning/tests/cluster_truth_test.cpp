#include "cluster_truth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace pnlidar::eval {
namespace {

// The unit cube moved by (x, 0, 0), cut to height h.
AxisBox cube(float x, float h = 1) { return {{x, 0, 0}, {x + 1, 1, h}}; }

TEST(TrueLabel, IsHumanOnlyAboveTheOverlapThreshold) {
  const std::vector<LabelledObject> person{{cube(0), true}};
  EXPECT_EQ(true_label(cube(0), person, 0.5), TrueLabel::Human);
  EXPECT_EQ(true_label(cube(0, 0.51f), person, 0.5), TrueLabel::Human);
  EXPECT_EQ(true_label(cube(0, 0.5f), person, 0.5), TrueLabel::NonHuman);  // IoU exactly 0.5
  EXPECT_EQ(true_label(cube(0.5f), person, 0.5), TrueLabel::NonHuman);     // IoU 1/3
  EXPECT_EQ(true_label(cube(0), {}, 0.5), TrueLabel::NonHuman);
}

TEST(TrueLabel, AnIgnoredObjectMakesItAmbiguousUnlessAPersonOverlapsMore) {
  const std::vector<LabelledObject> scene{{cube(0), false}, {cube(0.5f), true}};
  EXPECT_EQ(true_label(cube(0), scene, 0.5), TrueLabel::Ambiguous);  // IoU 1 with the group, 1/3 with the person
  EXPECT_EQ(true_label(cube(0.5f), scene, 0.5), TrueLabel::Human);   // the reverse
  EXPECT_EQ(true_label(cube(0.25f), scene, 0.5), TrueLabel::Human);  // 0.6 with both: the person wins
  EXPECT_EQ(true_label(cube(5), scene, 0.5), TrueLabel::NonHuman);
}

TEST(RowFingerprint, TellsRowsApartByTheirBits) {
  const std::vector<float> a{1.0f, 2.0f, 3.0f}, same{1.0f, 2.0f, 3.0f}, swapped{2.0f, 1.0f, 3.0f};
  std::vector<float> nudged = a;
  nudged[2] = std::nextafter(3.0f, 4.0f);
  EXPECT_EQ(row_fingerprint(a), row_fingerprint(same));
  EXPECT_NE(row_fingerprint(a), row_fingerprint(swapped));
  EXPECT_NE(row_fingerprint(a), row_fingerprint(nudged));
}

std::vector<ClusterMemo> memos(std::initializer_list<TrueLabel> labels) {
  std::vector<ClusterMemo> out;
  for (TrueLabel l : labels) out.push_back({l, false, false, 0});
  return out;
}

TEST(LabelHistory, ForgetsTheOldestFrameOnceFull) {
  LabelHistory h(3);
  for (std::uint64_t seq : {10, 11, 12, 13}) h.record(seq) = memos({TrueLabel::Human, TrueLabel(seq % 2)});
  EXPECT_EQ(h.size(), 3u);
  EXPECT_EQ(h.find(10), nullptr);
  for (std::uint64_t seq : {11, 12, 13}) {
    ASSERT_NE(h.find(seq), nullptr) << seq;
    EXPECT_EQ((*h.find(seq))[1].label, TrueLabel(seq % 2));
  }
  EXPECT_EQ(h.find(99), nullptr);
}

TEST(LabelHistory, AFrameSeenAgainReplacesItsRecordAndIsForgottenWithTheNewOne) {
  LabelHistory h(3);
  h.record(1) = memos({TrueLabel::Human});
  h.record(2) = memos({TrueLabel::Human});
  h.record(3) = memos({TrueLabel::Human});
  h.record(2) = memos({TrueLabel::NonHuman, TrueLabel::NonHuman});  // reuses the slot of 1
  ASSERT_NE(h.find(2), nullptr);
  EXPECT_EQ(h.find(2)->size(), 2u);
  h.record(4);  // overwrites the stale slot of 2, which must not forget the new 2
  ASSERT_NE(h.find(2), nullptr);
  EXPECT_EQ(h.find(2)->size(), 2u);
  h.record(5);  // the slot of 3
  h.record(6);  // the new slot of 2
  EXPECT_EQ(h.find(2), nullptr);
  EXPECT_EQ(h.size(), 3u);
  h.clear();
  EXPECT_EQ(h.find(6), nullptr);
  EXPECT_EQ(h.size(), 0u);
}

TEST(LabelHistory, RefusesZeroCapacity) { EXPECT_THROW(LabelHistory(0), std::invalid_argument); }

TEST(CheckSample, JudgesTheClaimAgainstTheRememberedCluster) {
  LabelHistory h(4);
  // Frame 7: a person the classifier missed, a person it found, background it called human,
  // background it left, a group.
  h.record(7) = {{TrueLabel::Human, false, true, 11},
                 {TrueLabel::Human, true, true, 12},
                 {TrueLabel::NonHuman, true, true, 13},
                 {TrueLabel::NonHuman, false, true, 14},
                 {TrueLabel::Ambiguous, true, true, 15}};
  auto check = [&](std::int32_t cluster, int label) { return check_sample(h, 7, cluster, label, nullptr); };
  EXPECT_EQ(check(0, +1).check, SampleCheck::True);
  EXPECT_TRUE(check(0, +1).correction);
  EXPECT_EQ(check(1, +1).check, SampleCheck::True);
  EXPECT_FALSE(check(1, +1).correction);
  EXPECT_EQ(check(2, +1).check, SampleCheck::False);
  EXPECT_EQ(check(2, -1).check, SampleCheck::True);
  EXPECT_TRUE(check(2, -1).correction);
  EXPECT_FALSE(check(3, -1).correction);
  EXPECT_EQ(check(0, -1).check, SampleCheck::False);
  EXPECT_EQ(check(4, +1).check, SampleCheck::Ambiguous);
  EXPECT_EQ(check(5, +1).check, SampleCheck::NoCluster);
  EXPECT_EQ(check(-1, +1).check, SampleCheck::NoCluster);
  EXPECT_EQ(check_sample(h, 8, 0, +1, nullptr).check, SampleCheck::Forgotten);
  EXPECT_FALSE(check_sample(h, 8, 0, +1, nullptr).verifiable());

  const std::uint32_t right = 12, wrong = 99;
  EXPECT_EQ(check_sample(h, 7, 1, +1, &right).check, SampleCheck::True);
  EXPECT_EQ(check_sample(h, 7, 1, +1, &wrong).check, SampleCheck::RowMismatch);
  // Frames that carried no rows cannot be compared: the claim is judged.
  h.record(9) = {{TrueLabel::Human, false, false, 0}};
  EXPECT_EQ(check_sample(h, 9, 0, +1, &wrong).check, SampleCheck::True);
}

}  // namespace
}  // namespace pnlidar::eval
