#include <gtest/gtest.h>

#include "core/person_identity.h"

namespace pnlidar::tracking {
namespace {

TEST(PersonIdentities, ANewTrackHasItsOwnIdentity) {
  PersonIdentities ids(RelinkRules{2.0, 1.0, 2.0});
  EXPECT_EQ(ids.identity(7, {0, 1, 2, 0, 0}, false), 7);
  EXPECT_EQ(ids.identity(7, {0.1, 1, 2, 0, 0}, false), 7);
  EXPECT_EQ(ids.relinked(), 0u);
}

TEST(PersonIdentities, APersonFoundAgainWhereTheLostOneWouldBeKeepsItsIdentity) {
  PersonIdentities ids(RelinkRules{2.0, 1.0, 2.0});
  ids.identity(3, {0, 0, 0, 1, 0}, false);
  EXPECT_EQ(ids.lost(3, {1.0, 1.0, 0, 1.0, 0}), 3);
  // 1.2 s later, 1.3 m further along its way (predicted 2.2 m): 0.9 m off, within 1 m.
  EXPECT_EQ(ids.identity(9, {2.2, 1.3, 0.0, 1, 0}, false), 3);
  EXPECT_EQ(ids.relinked(), 1u);
  // The identity was taken once: a second newcomer gets its own.
  EXPECT_EQ(ids.identity(10, {2.2, 2.2, 0, 0, 0}, false), 10);
  // And when 9 ends, it ends as 3.
  EXPECT_EQ(ids.lost(9, {2.3, 2.3, 0, 1, 0}), 3);
}

TEST(PersonIdentities, TooFarTooLateOrAnotherWayIsSomeoneElse) {
  PersonIdentities ids(RelinkRules{2.0, 1.0, 2.0});
  ids.identity(1, {0, 0, 0, 0, 0}, false);
  ids.lost(1, {0, 0, 0, 1, 0});
  EXPECT_EQ(ids.identity(2, {0.5, -1.0, 0, 0, 0}, false), 2);  // 1.1 m from where 1 would be
  EXPECT_EQ(ids.identity(3, {2.5, 2.5, 0, 0, 0}, false), 3);   // 2.5 s after 1 was last seen
}

TEST(PersonIdentities, TheNearestLostPersonIsTakenAndTheSpeedIsCapped) {
  PersonIdentities ids(RelinkRules{3.0, 1.0, 2.0});
  ids.identity(1, {0, 0, 0, 0, 0}, false);
  ids.identity(2, {0, 0, 1, 0, 0}, false);
  ids.lost(1, {0, 0, 0, 0, 0});
  ids.lost(2, {0, 0, 1, 0, 0});
  EXPECT_EQ(ids.identity(5, {0.5, 0, 0.8, 0, 0}, false), 2);
  // A lost track that flew off at 10 m/s is predicted at 2 m/s: 2 m after 1 s, not 10.
  ids.identity(6, {0, 10, 0, 0, 0}, false);
  ids.lost(6, {0, 10, 0, 10, 0});
  EXPECT_EQ(ids.identity(7, {1.0, 12.1, 0, 0, 0}, false), 6);
}

TEST(PersonIdentities, ACoastingPersonIsSupersededByTheNewTrackThatFoundIt) {
  PersonIdentities ids(RelinkRules{2.0, 1.0, 2.0});
  EXPECT_EQ(ids.identity(1, {0, 0, 0, 1, 0}, false), 1);
  EXPECT_EQ(ids.identity(1, {0, 0, 0, 1, 0}, true), 1);  // unobserved at 0.5 s
  EXPECT_EQ(ids.identity(2, {0.5, 0.6, 0, 1, 0}, false), 1);
  EXPECT_TRUE(ids.superseded(1));
  EXPECT_FALSE(ids.superseded(2));
  EXPECT_EQ(ids.lost(1, {0, 0, 0, 1, 0}), 1);  // it ends under the identity it gave away
  EXPECT_FALSE(ids.superseded(1));
  // An observed person is never taken over.
  EXPECT_EQ(ids.identity(3, {1.0, 5, 5, 0, 0}, false), 3);
  EXPECT_EQ(ids.identity(4, {1.1, 5.1, 5, 0, 0}, false), 4);
}

TEST(PersonIdentities, TheDistanceAllowedGrowsWithTheTimeLost) {
  // 1 m, plus 0.5 m for each second lost.
  PersonIdentities ids(RelinkRules{10.0, 1.0, 2.0, 0.5});
  ids.identity(1, {0, 0, 0, 0, 0}, false);
  ids.lost(1, {0, 0, 0, 0, 0});
  EXPECT_EQ(ids.identity(2, {0.5, 1.5, 0, 0, 0}, false), 2);  // 1.5 m after 0.5 s: 1.25 allowed
  EXPECT_EQ(ids.identity(3, {4.0, 2.9, 0, 0, 0}, false), 1);  // 2.9 m after 4 s: 3 allowed
  // Of two lost people, the one nearer for the distance allowed is taken: here the one lost
  // longer (4 m of 5 allowed) over the one lost a moment ago (1.05 of 1.1).
  PersonIdentities two(RelinkRules{10.0, 1.0, 2.0, 0.5});
  two.identity(1, {0, 0, 0, 0, 0}, false);
  two.lost(1, {0, 0, 0, 0, 0});
  two.identity(2, {7.8, 0, 5.05, 0, 0}, false);
  two.lost(2, {7.8, 0, 5.05, 0, 0});
  EXPECT_EQ(two.identity(3, {8.0, 0, 4.0, 0, 0}, false), 1);
  EXPECT_FALSE((RelinkRules{1, 1, 2, -0.1}.problems().empty()));
}

TEST(PersonIdentities, ZeroSecondsNeverRelinksAndBadRulesAreRefused) {
  PersonIdentities ids(RelinkRules{0.0, 1.0, 2.0});
  ids.identity(1, {0, 0, 0, 0, 0}, false);
  ids.lost(1, {0, 0, 0, 0, 0});
  EXPECT_EQ(ids.identity(2, {0, 0, 0, 0, 0}, false), 2);
  EXPECT_FALSE((RelinkRules{-1, 1, 2}.problems().empty()));
  EXPECT_FALSE((RelinkRules{1, 0, 2}.problems().empty()));
  EXPECT_THROW(PersonIdentities(RelinkRules{1, 0, 2}), std::invalid_argument);
}

}  // namespace
}  // namespace pnlidar::tracking
