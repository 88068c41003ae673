// The labelling rule alone: 3-D IoU by hand, the thresholds at their exact values, who counts.

#include "core/truth_labels.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace pnlidar::experts {
namespace {

AxisBox box(float x0, float y0, float z0, float x1, float y1, float z1) { return {{x0, y0, z0}, {x1, y1, z1}}; }
const AxisBox kUnit = box(0, 0, 0, 1, 1, 1);

TEST(Iou3d, MatchesHandComputedOverlaps) {
  EXPECT_DOUBLE_EQ(iou_3d(kUnit, kUnit), 1.0);
  EXPECT_DOUBLE_EQ(iou_3d(kUnit, box(2, 0, 0, 3, 1, 1)), 0.0);
  EXPECT_DOUBLE_EQ(iou_3d(box(0, 0, 0, 2, 1, 1), box(1, 0, 0, 3, 1, 1)), 1.0 / 3.0);  // 1 / (2 + 2 - 1)
  EXPECT_DOUBLE_EQ(iou_3d(kUnit, box(0, 0, 0, 2, 1, 1)), 0.5);                        // nested: 1 / 2
  // Overlap on all three axes: 0.5^3 / (1 + 1 - 0.125).
  EXPECT_DOUBLE_EQ(iou_3d(kUnit, box(0.5f, 0.5f, 0.5f, 1.5f, 1.5f, 1.5f)), 0.125 / 1.875);
  EXPECT_DOUBLE_EQ(iou_3d(box(1, 0, 0, 3, 1, 1), box(0, 0, 0, 2, 1, 1)),
                   iou_3d(box(0, 0, 0, 2, 1, 1), box(1, 0, 0, 3, 1, 1)));
}

TEST(Iou3d, GrowsFlatBoxesSoAOneRingPersonStillOverlapsItsLabel) {
  // A far person hit by a single ring: zero height in the cluster's and in the label's box.
  const AxisBox cluster = box(0, 0, 0, 1, 1, 0), label = box(0, 0, 0.005f, 1, 1, 0.005f);
  // Heights grow to 0.02 m about their centres: [-0.01, 0.01] and [-0.005, 0.015] overlap by 0.015.
  EXPECT_NEAR(iou_3d(cluster, label), 0.015 / (0.02 + 0.02 - 0.015), 1e-6);
  EXPECT_DOUBLE_EQ(iou_3d(cluster, cluster), 1.0);
}

TEST(Iou3d, IsZeroForEmptyOrNanBoxes) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(iou_3d(kUnit, box(nan, 0, 0, 1, 1, 1)), 0.0);
  EXPECT_EQ(iou_3d(kUnit, box(1, 1, 1, 0, 0, 0)), 0.0);  // max below min
}

TEST(LabelCluster, PositiveAboveMinIouNegativeAtOrBelowTheBackgroundLimit) {
  const LabelRules rules;  // 0.5, 0.1, 3 points
  const TruthObject person{kUnit, true};
  EXPECT_EQ(label_cluster(kUnit, 10, {&person, 1}, rules), Verdict::kPositive);
  // IoU exactly 0.5 is not "more than 50 %", and too much overlap for background.
  EXPECT_EQ(label_cluster(box(0, 0, 0, 2, 1, 1), 10, {&person, 1}, rules), Verdict::kUnused);
  // IoU exactly 0.1 (1 / 10) is still background.
  EXPECT_EQ(label_cluster(box(0, 0, 0, 10, 1, 1), 10, {&person, 1}, rules), Verdict::kNegative);
  EXPECT_EQ(label_cluster(box(0, 0, 0, 11, 1, 1), 10, {&person, 1}, rules), Verdict::kNegative);
  EXPECT_EQ(label_cluster(box(0, 0, 0, 9, 1, 1), 10, {&person, 1}, rules), Verdict::kUnused);
  EXPECT_EQ(label_cluster(box(5, 5, 5, 6, 6, 6), 10, {&person, 1}, rules), Verdict::kNegative);
  EXPECT_EQ(label_cluster(box(5, 5, 5, 6, 6, 6), 10, {}, rules), Verdict::kNegative);  // nobody in the frame
}

TEST(LabelCluster, OtherObjectsBlockNegativesButNeverMakePositives) {
  const LabelRules rules;
  const TruthObject trolley{kUnit, false};  // not a target class, or a hidden person
  EXPECT_EQ(label_cluster(kUnit, 10, {&trolley, 1}, rules), Verdict::kUnused);
  const TruthObject both[] = {{box(5, 5, 5, 6, 6, 6), true}, {kUnit, false}};
  EXPECT_EQ(label_cluster(kUnit, 10, both, rules), Verdict::kUnused);
  EXPECT_EQ(label_cluster(box(5, 5, 5, 6, 6, 6), 10, both, rules), Verdict::kPositive);
}

TEST(LabelCluster, NeverLabelsTinyOrBrokenClusters) {
  const LabelRules rules;
  const TruthObject person{kUnit, true};
  EXPECT_EQ(label_cluster(kUnit, 2, {&person, 1}, rules), Verdict::kUnused);
  EXPECT_EQ(label_cluster(kUnit, 3, {&person, 1}, rules), Verdict::kPositive);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(label_cluster(box(nan, 9, 9, 10, 10, 10), 10, {&person, 1}, rules), Verdict::kUnused);
}

}  // namespace
}  // namespace pnlidar::experts
