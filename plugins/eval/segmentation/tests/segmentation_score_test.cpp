#include <gtest/gtest.h>

#include "segmentation_score.h"

namespace pnlidar::eval {
namespace {

using O = HumanOutcome;

// Ten points of person 7 (ids 0..9), then background points; clusters given per point.
struct Frame {
  std::vector<std::int32_t> ids = std::vector<std::int32_t>(10, 7);
  std::vector<std::int32_t> cluster;
  std::vector<std::uint32_t> sizes;
  Frame& background(int n, std::int32_t c) {
    for (int i = 0; i < n; ++i) ids.push_back(0), cluster.push_back(c);
    return *this;
  }
};

O score_one(std::vector<std::int32_t> person_clusters, std::vector<std::uint32_t> sizes, double range = 5.0) {
  SegmentationScore s;
  std::vector<std::int32_t> ids(person_clusters.size(), 7);
  HumanToScore h{7, range, std::uint32_t(person_clusters.size())};
  return s.add_frame(ids, person_clusters, sizes, std::span(&h, 1))[0];
}

TEST(SegmentationScore, APersonInOneClusterOfTheirOwnIsCorrect) {
  EXPECT_EQ(score_one(std::vector<std::int32_t>(10, 0), {10}), O::Correct);
}

TEST(SegmentationScore, APersonNoClusterHoldsIsMissed) {
  EXPECT_EQ(score_one(std::vector<std::int32_t>(10, -1), {}), O::Missed);
}

TEST(SegmentationScore, TwoClustersWithAFifthEachAreOverSegmentation) {
  EXPECT_EQ(score_one({0, 0, 0, 0, 0, 0, 0, 0, 1, 1}, {8, 2}), O::OverSegmented);  // 2 of 10 = 20%
  EXPECT_EQ(score_one({0, 0, 0, 0, 0, 0, 0, 0, 0, 1}, {9, 1}), O::Correct);        // 10% is not a part
}

TEST(SegmentationScore, AMajorityClusterMoreThanThirtyPercentLargerIsUnderSegmentation) {
  EXPECT_EQ(score_one(std::vector<std::int32_t>(10, 0), {13}), O::Correct);  // exactly 30% larger
  EXPECT_EQ(score_one(std::vector<std::int32_t>(10, 0), {14}), O::UnderSegmented);
}

TEST(SegmentationScore, CountsEveryPersonOnceAndByRangeBand) {
  SegmentationScore s;
  // Person 1 (4 points, cluster 0 alone) at 5 m; person 2 (4 points, missed) at 15 m;
  // person 3 (2 points, merged into background cluster 1 of 10) at 25 m.
  std::vector<std::int32_t> ids = {1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 0, 0};
  std::vector<std::int32_t> cl = {0, 0, 0, 0, -1, -1, -1, -1, 1, 1, 1, 1};
  std::vector<std::uint32_t> sizes = {4, 10};
  std::vector<HumanToScore> people = {{1, 5.0, 4}, {2, 15.0, 4}, {3, 25.0, 2}};
  auto out = s.add_frame(ids, cl, sizes, people);
  EXPECT_EQ(out, (std::vector<O>{O::Correct, O::Missed, O::UnderSegmented}));
  EXPECT_EQ(s.total().humans, 3u);
  EXPECT_DOUBLE_EQ(s.total().precision(), 1.0 / 3.0);
  EXPECT_EQ(s.band(0).correct, 1u);
  EXPECT_EQ(s.band(1).missed, 1u);
  EXPECT_EQ(s.band(2).under, 1u);
  EXPECT_EQ(SegmentationScore::band_of(10.0), 1u);
}

}  // namespace
}  // namespace pnlidar::eval
