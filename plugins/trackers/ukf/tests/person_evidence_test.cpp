// The people rule: log-odds votes of the classifier, clamped, with hysteresis.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/person_evidence.h"

namespace pnlidar::tracking {
namespace {

double logit(double p) { return std::log(p / (1 - p)); }

TEST(PersonEvidence, ATrackBecomesAPersonAtTheUpperThresholdAfterTheMinimumVotes) {
  PersonEvidence e(PersonRules{});  // confirm 4, release 0, 3 votes
  EXPECT_TRUE(e.vote(7, 0.9));
  EXPECT_NEAR(e.state(7).log_odds, logit(0.9), 1e-12);
  EXPECT_TRUE(e.vote(7, 0.9));
  // 4.39 is above the threshold, but two votes are not enough.
  EXPECT_GT(e.state(7).log_odds, 4.0);
  EXPECT_FALSE(e.is_person(7));
  EXPECT_TRUE(e.vote(7, 0.9));
  EXPECT_TRUE(e.is_person(7));
  EXPECT_EQ(e.state(7).votes, 3u);
  // Another track's votes are its own.
  EXPECT_FALSE(e.is_person(8));
  EXPECT_EQ(e.state(8).votes, 0u);
}

TEST(PersonEvidence, BetweenTheThresholdsATrackStaysWhatItWas) {
  PersonEvidence e(PersonRules{});
  for (int i = 0; i < 3; ++i) e.vote(1, 0.9);  // L = 6.59: a person
  ASSERT_TRUE(e.is_person(1));
  e.vote(1, 0.1);  // 4.39
  e.vote(1, 0.1);  // 2.20: below confirm, above release: still a person
  EXPECT_NEAR(e.state(1).log_odds, logit(0.9), 1e-9);
  EXPECT_TRUE(e.is_person(1));
  e.vote(1, 0.2);  // 0.81: not below release yet
  EXPECT_TRUE(e.is_person(1));
  e.vote(1, 0.2);  // -0.58 < 0: given up
  EXPECT_FALSE(e.is_person(1));
  EXPECT_TRUE(e.state(1).ever_person);
  // And from below, it needs the upper threshold again, not just the lower one.
  e.vote(1, 0.9);  // 1.62
  EXPECT_FALSE(e.is_person(1));
  e.vote(1, 0.9);  // 3.82
  EXPECT_FALSE(e.is_person(1));
  e.vote(1, 0.9);  // 6.02
  EXPECT_TRUE(e.is_person(1));
}

TEST(PersonEvidence, WithoutAModelThereIsNoVote) {
  PersonEvidence e(PersonRules{});
  EXPECT_FALSE(e.vote(3, std::numeric_limits<double>::quiet_NaN()));
  EXPECT_EQ(e.state(3).votes, 0u);
  EXPECT_EQ(e.state(3).log_odds, 0.0);
}

TEST(PersonEvidence, OneScanAndALongHistoryAreBothBounded) {
  PersonRules r;
  r.min_votes = 1;
  PersonEvidence e(r);
  // P = 1 weighs as 0.99 (4.6), P = 0 as 0.01: finite, whatever the classifier says.
  e.vote(1, 1.0);
  EXPECT_NEAR(e.state(1).log_odds, logit(0.99), 1e-9);
  EXPECT_TRUE(e.is_person(1));
  e.vote(2, 0.0);
  EXPECT_NEAR(e.state(2).log_odds, logit(0.01), 1e-9);
  // A hundred confident scans stop at max_evidence 10, so three confident "no"s give it up.
  for (int i = 0; i < 100; ++i) e.vote(1, 0.99);
  EXPECT_DOUBLE_EQ(e.state(1).log_odds, 10.0);
  e.vote(1, 0.01);
  e.vote(1, 0.01);
  EXPECT_TRUE(e.is_person(1));  // 10 - 9.19 = 0.81
  e.vote(1, 0.01);
  EXPECT_FALSE(e.is_person(1));
  EXPECT_NEAR(e.state(1).log_odds, 10.0 - 3 * logit(0.99), 1e-9);
}

TEST(PersonEvidence, ForgetAndResetDropTracks) {
  PersonEvidence e(PersonRules{});
  for (int i = 0; i < 3; ++i) e.vote(1, 0.95), e.vote(2, 0.95);
  ASSERT_TRUE(e.is_person(1));
  e.forget(1);
  EXPECT_FALSE(e.is_person(1));
  EXPECT_TRUE(e.is_person(2));
  e.reset();
  EXPECT_EQ(e.size(), 0u);
}

TEST(PersonEvidence, RulesThatCannotWorkAreRefused) {
  EXPECT_TRUE(PersonRules{}.problems().empty());
  PersonRules inverted;
  inverted.release = 5;
  ASSERT_EQ(inverted.problems().size(), 1u);
  EXPECT_EQ(inverted.problems()[0].field, "person_release");
  PersonRules unreachable;
  unreachable.confirm = 12;
  ASSERT_EQ(unreachable.problems().size(), 1u);
  EXPECT_EQ(unreachable.problems()[0].field, "person_confirm");
  PersonRules floor;
  floor.probability_floor = 0.5;
  EXPECT_EQ(floor.problems().at(0).field, "person_probability_floor");
  EXPECT_THROW(PersonEvidence{inverted}, std::invalid_argument);
}

}  // namespace
}  // namespace pnlidar::tracking
