// The no-expert baseline's draw: k distinct items, uniformly, the same for the same seed.

#include "core/random_pick.h"

#include <gtest/gtest.h>

#include <numeric>
#include <set>

namespace pnlidar::trajectory_experts {
namespace {

std::vector<int> zero_to(int n) {
  std::vector<int> v(std::size_t(n), 0);
  std::iota(v.begin(), v.end(), 0);
  return v;
}

TEST(RandomPick, KeepsKDistinctItemsOfTheList) {
  std::mt19937_64 rng(5);
  std::vector<int> v = zero_to(20);
  keep_random(v, 6, rng);
  ASSERT_EQ(v.size(), 6u);
  const std::set<int> distinct(v.begin(), v.end());
  EXPECT_EQ(distinct.size(), 6u);
  for (int x : v) EXPECT_TRUE(x >= 0 && x < 20);
  std::vector<int> few = zero_to(3);
  keep_random(few, 10, rng);  // asks for more than there are: all of them
  EXPECT_EQ(std::set<int>(few.begin(), few.end()), (std::set<int>{0, 1, 2}));
  std::vector<int> none;
  keep_random(none, 2, rng);
  EXPECT_TRUE(none.empty());
}

TEST(RandomPick, IsFixedBySeedAndDiffersBetweenSeeds) {
  auto draw = [](std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::vector<int> all;
    for (int frame = 0; frame < 10; ++frame) {
      std::vector<int> v = zero_to(50);
      keep_random(v, 3, rng);
      all.insert(all.end(), v.begin(), v.end());
    }
    return all;
  };
  EXPECT_EQ(draw(42), draw(42));
  EXPECT_NE(draw(42), draw(43));
}

TEST(RandomPick, GivesEveryItemTheSameChance) {
  // 20,000 draws of 2 of 10: each item is expected 4,000 times (sd 57); 5 sd either way.
  std::mt19937_64 rng(7);
  std::vector<int> counts(10, 0);
  for (int i = 0; i < 20000; ++i) {
    std::vector<int> v = zero_to(10);
    keep_random(v, 2, rng);
    for (int x : v) ++counts[std::size_t(x)];
  }
  for (int c : counts) {
    EXPECT_GT(c, 4000 - 285);
    EXPECT_LT(c, 4000 + 285);
  }
}

TEST(RandomPick, DrawsBelowTheBound) {
  std::mt19937_64 rng(1);
  std::set<std::uint64_t> seen;
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t x = uniform_below(rng, 3);
    EXPECT_LT(x, 3u);
    seen.insert(x);
  }
  EXPECT_EQ(seen.size(), 3u);
  EXPECT_EQ(uniform_below(rng, 1), 0u);
}

}  // namespace
}  // namespace pnlidar::trajectory_experts
