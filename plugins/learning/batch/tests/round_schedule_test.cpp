// When rounds fall due and how large their balanced sets are.

#include "core/round_schedule.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace pnlidar::learning {
namespace {

void arrive(RoundSchedule& s, int positives, int negatives) {
  for (int i = 0; i < positives; ++i) s.arrived(+1);
  for (int i = 0; i < negatives; ++i) s.arrived(-1);
}

TEST(RoundSchedule, RoundZeroNeedsTheInitialQuotaOfBothClasses) {
  RoundSchedule s;  // 5 / 5, then 100 / 100
  arrive(s, 4, 50);
  EXPECT_FALSE(s.next());
  arrive(s, 1, 0);
  auto r = s.next();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->number, 0u);
  EXPECT_EQ(r->per_class, 5u);  // 1:1: the 45 extra negatives wait
  EXPECT_FALSE(s.next());       // at most one round per quota met
}

TEST(RoundSchedule, LaterRoundsNeedTheRoundQuotaOfNewSamplesAndTheSurplusCounts) {
  RoundSchedule s;
  arrive(s, 5, 30);
  ASSERT_EQ(s.next()->per_class, 5u);
  // 25 negatives wait from round 0: 75 more make the 100 new ones round 1 needs.
  arrive(s, 100, 74);
  EXPECT_FALSE(s.next());
  arrive(s, 0, 1);
  auto r = s.next();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->number, 1u);
  EXPECT_EQ(r->per_class, 105u);
  EXPECT_EQ(s.used_per_class(), 105u);
}

TEST(RoundSchedule, ABurstFillsLaterRoundsOneQuotaAtATimeUnlessGrowthIsUnbounded) {
  for (const bool by_quota : {true, false}) {
    RoundRules rules;
    rules.grow_by_quota = by_quota;
    RoundSchedule s(rules);
    arrive(s, 40, 40);  // round 0 takes every labelled sample there is, either way
    ASSERT_EQ(s.next()->per_class, 40u);
    arrive(s, 350, 400);  // a slow training: the experts' samples pile up meanwhile
    std::vector<std::uint64_t> sizes;
    while (auto r = s.next()) sizes.push_back(r->per_class);
    if (by_quota)
      EXPECT_EQ(sizes, (std::vector<std::uint64_t>{140, 240, 340})) << "the last 50 positives wait";
    else
      EXPECT_EQ(sizes, (std::vector<std::uint64_t>{390}));
  }
}

TEST(RoundSchedule, FollowsThePapersScheduleAndStopsAfterMaxRounds) {
  RoundSchedule s;                                    // 11 rounds: 5 + 10 x 100 = 1005 of each class in the last
  std::vector<std::pair<int, std::uint64_t>> rounds;  // (step, per class)
  for (int step = 1; step <= 1200; ++step) {
    arrive(s, 1, 1);
    if (auto r = s.next()) {
      EXPECT_EQ(r->number, rounds.size());
      rounds.emplace_back(step, r->per_class);
    }
  }
  ASSERT_EQ(rounds.size(), 11u);
  for (std::size_t r = 0; r < rounds.size(); ++r) {
    EXPECT_EQ(rounds[r].first, int(5 + 100 * r));
    EXPECT_EQ(rounds[r].second, 5 + 100 * r);
  }
  EXPECT_FALSE(s.collecting());
  EXPECT_EQ(s.arrived_positives(), 1005u);  // nothing counted after the last round
}

TEST(RoundSchedule, OneRoundOnlyWhenMaxRoundsIsOne) {
  RoundSchedule s({1000, 1000, 100, 100, 1});
  arrive(s, 1200, 1000);
  auto r = s.next();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->per_class, 1000u);
  EXPECT_FALSE(s.collecting());
  arrive(s, 500, 500);
  EXPECT_FALSE(s.next());
}

TEST(RoundSchedule, AResumedScheduleContinuesWhereTheEarlierRunStopped) {
  RoundSchedule first({2, 2, 3, 3, 5});
  arrive(first, 4, 2);
  ASSERT_EQ(first.next()->per_class, 2u);
  arrive(first, 1, 2);  // 5 positives, 4 negatives: round 1 needs 3 new of each, has 3 and 2
  RoundSchedule again = RoundSchedule::resumed({2, 2, 3, 3, 5}, 5, 4, 1, 2);
  EXPECT_FALSE(again.next());
  EXPECT_EQ(again.rounds_done(), 1u);
  arrive(first, 0, 1);
  arrive(again, 0, 1);
  const auto a = first.next(), b = again.next();
  ASSERT_TRUE(a && b);
  EXPECT_EQ(b->number, a->number);
  EXPECT_EQ(b->per_class, a->per_class);
  EXPECT_EQ(b->per_class, 5u);
  // A state no schedule can reach is refused.
  EXPECT_THROW(RoundSchedule::resumed({}, 5, 4, 1, 6), std::invalid_argument);
  EXPECT_THROW(RoundSchedule::resumed({}, 5, 4, 0, 3), std::invalid_argument);
  EXPECT_THROW(RoundSchedule::resumed({}, 5, 4, 2, 0), std::invalid_argument);
  // Past the last round nothing more is collected.
  EXPECT_FALSE(RoundSchedule::resumed({1, 1, 1, 1, 2}, 3, 3, 2, 3).collecting());
}

TEST(BalancedRows, TakesTheOldestOfEachClassInArrivalOrder) {
  const std::vector<std::int8_t> labels = {1, -1, -1, 1, -1, 1, 1};
  std::vector<std::uint32_t> rows{99};
  balanced_rows(labels, 2, rows);
  EXPECT_EQ(rows, (std::vector<std::uint32_t>{0, 1, 2, 3}));
  balanced_rows(labels, 3, rows);
  EXPECT_EQ(rows, (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5}));
  balanced_rows(labels, 0, rows);
  EXPECT_TRUE(rows.empty());
}

RoundArrivals arrivals(std::uint64_t per_class, std::uint64_t negatives, std::uint64_t positives) {
  RoundArrivals a;
  a.per_class = per_class;
  a.arrived[0] = negatives;
  a.arrived[1] = positives;
  return a;
}

TEST(SpreadRows, ARoundTakesItsNewSamplesEvenlyOverWhatArrivedSinceTheRoundBefore) {
  // Positives come in a burst (rows 0-1 and 4-13), negatives one at a time (rows 2, 3, 14, 15).
  const std::vector<std::int8_t> labels = {1, 1, -1, -1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, -1, -1};
  std::vector<std::uint32_t> rows{99};
  // Round 0: 2 of each, when 2 positives and 2 negatives had arrived.
  const std::vector<RoundArrivals> first = {arrivals(2, 2, 2)};
  spread_rows(labels, first, rows);
  EXPECT_EQ(rows, (std::vector<std::uint32_t>{0, 1, 2, 3}));
  // Round 1 adds 2 of each, when 4 negatives and all 12 positives had arrived: the positives
  // from the ten since round 0 (rows 4-13), at 2.5 and 7.5 of 10, so rows 6 and 11; the
  // negatives are the only two new ones.
  const std::vector<RoundArrivals> second = {arrivals(2, 2, 2), arrivals(4, 4, 12)};
  spread_rows(labels, second, rows);
  EXPECT_EQ(rows, (std::vector<std::uint32_t>{0, 1, 2, 3, 6, 11, 14, 15}));
  // The oldest pick takes the first of the burst instead.
  balanced_rows(labels, 4, rows);
  EXPECT_EQ(rows, (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5, 14, 15}));
}

TEST(SpreadRows, TheScarcerClassTakesAllItsNewOnesThenTheOldestWaiting) {
  const std::vector<std::int8_t> labels = {1, -1, 1, -1, -1, 1, 1, 1, -1};
  std::vector<std::uint32_t> rows;
  // Round 0 takes 1 of each: the middle of the 3 negatives arrived (rows 1, 3, 4: row 3) and
  // the second of the 2 positives (rows 0, 2: row 2). Round 1 needs 2 more of each. Positives:
  // 2 of the 3 arrived since (rows 5, 6, 7: rows 5 and 7). Negatives: only row 8 arrived since,
  // so row 8, then the oldest waiting, row 1.
  const std::vector<RoundArrivals> rounds = {arrivals(1, 3, 2), arrivals(3, 4, 5)};
  spread_rows(labels, rounds, rows);
  EXPECT_EQ(rows, (std::vector<std::uint32_t>{1, 2, 3, 5, 7, 8}));
  spread_rows(labels, std::span<const RoundArrivals>{}, rows);
  EXPECT_TRUE(rows.empty());
}

}  // namespace
}  // namespace pnlidar::learning
