// Picking samples: the 1:1 stream with its carried shortfall and totals, and the reservoir's
// uniform sample; fixed seeds, so every statistical check below has one possible outcome.

#include "core/sample_picker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <vector>

namespace pnlidar::experts {
namespace {

using Ids = std::vector<std::uint32_t>;

Ids range(std::uint32_t from, std::uint32_t to) {
  Ids v(to - from);
  std::iota(v.begin(), v.end(), from);
  return v;
}

TEST(StreamPicker, MatchesEveryPositiveWithANegativeCarryingTheShortfall) {
  StreamPicker picker({}, 1);
  Ids pos, neg;
  picker.pick(range(0, 3), range(10, 11), pos, neg);  // 3 positives, only 1 negative
  EXPECT_EQ(pos, range(0, 3));
  EXPECT_EQ(neg, Ids{10});
  picker.pick({}, range(20, 25), pos, neg);  // the 2 missing negatives come from here
  EXPECT_TRUE(pos.empty());
  EXPECT_EQ(neg.size(), 2u);
  for (auto k : neg) EXPECT_TRUE(k >= 20 && k < 25);
  EXPECT_LT(neg[0], neg[1]);                 // distinct, in cluster order
  picker.pick({}, range(30, 40), pos, neg);  // no debt left
  EXPECT_TRUE(neg.empty());
  EXPECT_EQ(picker.positives_taken(), 3u);
  EXPECT_EQ(picker.negatives_taken(), 3u);
}

TEST(StreamPicker, StopsAtTheTotalsAndLetsNegativesFinishAlone) {
  StreamPicker picker({2, 5, 1.0}, 1);
  Ids pos, neg;
  picker.pick(range(0, 3), range(10, 20), pos, neg);
  EXPECT_EQ(pos, range(0, 2));  // the positive total is 2
  EXPECT_EQ(neg.size(), 5u);    // done with positives: negatives go on to their own total
  EXPECT_TRUE(picker.done());
  picker.pick(range(0, 3), range(10, 20), pos, neg);
  EXPECT_TRUE(pos.empty() && neg.empty());

  StreamPicker unlimited_negatives({2, 0, 1.0}, 1);
  unlimited_negatives.pick(range(0, 3), range(10, 20), pos, neg);
  EXPECT_EQ(neg.size(), 2u);  // still one per positive
  EXPECT_FALSE(unlimited_negatives.done());
}

TEST(StreamPicker, KeepsPositivesWithTheGivenProbability) {
  StreamPicker picker({0, 0, 0.25}, 7);
  Ids pos, neg;
  std::size_t kept = 0;
  for (int frame = 0; frame < 1000; ++frame) {
    picker.pick(range(0, 10), range(10, 30), pos, neg);
    kept += pos.size();
    ASSERT_EQ(picker.negatives_taken(), picker.positives_taken());
  }
  EXPECT_NEAR(double(kept) / 10000.0, 0.25, 0.02);  // binomial sd 0.004
}

TEST(StreamPicker, DrawsNegativesUniformlyAndRepeatsForASeed) {
  StreamPicker a({}, 3), b({}, 3), c({}, 4);
  Ids pa, na, pb, nb, pc, nc;
  std::vector<int> hits(10, 0);
  bool differs = false;
  for (int frame = 0; frame < 3000; ++frame) {
    a.pick(range(0, 1), range(100, 110), pa, na);
    b.pick(range(0, 1), range(100, 110), pb, nb);
    c.pick(range(0, 1), range(100, 110), pc, nc);
    ASSERT_EQ(na, nb);
    differs = differs || na != nc;
    ++hits[na.at(0) - 100];
  }
  EXPECT_TRUE(differs);
  for (int h : hits) EXPECT_NEAR(h, 300, 60);  // sd about 16
  a.reset();
  StreamPicker fresh({}, 3);
  a.pick(range(0, 1), range(100, 110), pa, na);
  fresh.pick(range(0, 1), range(100, 110), pb, nb);
  EXPECT_EQ(na, nb);
}

TEST(RowReservoir, HoldsTheFirstRowsExactlyUntilFull) {
  RowReservoir r(3, 2);
  SplitMix64 rng(1);
  r.offer(std::vector<float>{1, 2}, {5, 0}, rng);
  r.offer(std::vector<float>{3, 4}, {6, 1}, rng);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r.row(1)[0], 3);
  EXPECT_EQ(r.row(1)[1], 4);
  EXPECT_EQ(r.tag(1).sequence, 6u);
  EXPECT_EQ(r.tag(1).cluster, 1);
  EXPECT_THROW(r.offer(std::vector<float>{1, 2, 3}, {}, rng), std::invalid_argument);
}

TEST(RowReservoir, KeepsEveryRowWithTheSameProbability) {
  // 100 rows offered, 10 kept: each should be kept in about 10 % of the trials, early or late.
  const int trials = 4000;
  std::vector<int> kept(100, 0);
  for (int t = 0; t < trials; ++t) {
    RowReservoir r(10, 1);
    SplitMix64 rng(std::uint64_t(t) + 1);
    for (int i = 0; i < 100; ++i) r.offer(std::vector<float>{float(i)}, {std::uint64_t(i), i}, rng);
    ASSERT_EQ(r.size(), 10u);
    ASSERT_EQ(r.offered(), 100u);
    for (std::size_t k = 0; k < r.size(); ++k) {
      ASSERT_EQ(r.row(k)[0], float(r.tag(k).sequence));  // rows and tags stay together
      ++kept[std::size_t(r.tag(k).cluster)];
    }
  }
  int first = 0, last = 0;
  for (int i = 0; i < 10; ++i) first += kept[std::size_t(i)], last += kept[std::size_t(90 + i)];
  EXPECT_NEAR(first / double(10 * trials), 0.1, 0.01);  // sd 0.0015
  EXPECT_NEAR(last / double(10 * trials), 0.1, 0.01);
  for (int k : kept) EXPECT_NEAR(k / double(trials), 0.1, 0.03);
}

}  // namespace
}  // namespace pnlidar::experts
