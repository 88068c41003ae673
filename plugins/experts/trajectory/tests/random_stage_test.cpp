// experts.random: unchecked random negatives, seeded, away from human-like tracks.

#include <gtest/gtest.h>

#include <map>

#include "pnlidar/diagnostics.h"
#include "stage_test_support.h"

namespace pnlidar {
namespace {

using namespace trajectory_testing;

// 6 clusters a frame: track 2 stands on cluster 0, track 7 walks at 1 m/s on cluster 1 (human-like
// from frame 30: 3 s, 3 m); the others are on no track.
Frame scene(std::uint64_t k) {
  Frame f = frame(k, 6);
  f.tracks->tracks = {target(2, k, 0, 0, 0, 0.004, 3, 3), target(7, k, 1, 1.0, 0.0)};
  return f;
}

Collected run(testing::StageHarness& h, std::uint64_t from, std::uint64_t to, bool with_tracks = true) {
  Collected c;
  for (std::uint64_t k = from; k < to; ++k)
    if (auto b = feed(h, scene(k), with_tracks)) c.batches.push_back(b);
  return c;
}

std::vector<std::pair<std::uint64_t, std::int32_t>> picks(const Collected& c) {
  std::vector<std::pair<std::uint64_t, std::int32_t>> out;
  for (const auto& o : c.origins()) out.emplace_back(o.sequence, o.cluster);
  return out;
}

TEST(RandomExpertStage, IsFixedByTheSeedAndDiffersBetweenInstances) {
  testing::StageHarness a(stage("experts.random", "per_frame: 2", "background"));
  testing::StageHarness b(stage("experts.random", "per_frame: 2", "background"));
  testing::StageHarness c(stage("experts.random", "per_frame: 2", "other"));
  const auto pa = picks(run(a, 0, 20)), pb = picks(run(b, 0, 20)), pc = picks(run(c, 0, 20));
  EXPECT_EQ(pa.size(), 40u);
  EXPECT_EQ(pa, pb);
  EXPECT_NE(pa, pc);  // another instance name, another seed
  // reset() starts the same random stream again.
  a.reset();
  EXPECT_EQ(picks(run(a, 0, 20)), pb);
}

TEST(RandomExpertStage, DrawsDistinctNegativesAndNeverFromAHumanLikeTrack) {
  testing::StageHarness h(stage("experts.random", "per_frame: 5"));
  const Collected early = run(h, 0, 30), late = run(h, 30, 60);
  std::map<std::int32_t, int> early_count;
  for (const auto& b : early.batches) {
    EXPECT_EQ(b->rows(), 5u);
    EXPECT_EQ(b->negatives(), 5u);
    std::set<std::int32_t> distinct;
    for (std::size_t r = 0; r < b->rows(); ++r) {
      const SampleOrigin& o = b->origins[r];
      EXPECT_EQ(o.sequence, b->header.sequence);
      EXPECT_EQ(o.expert, "random");
      EXPECT_EQ(o.track, o.cluster == 0 ? 2 : o.cluster == 1 ? 7 : -1);
      EXPECT_EQ(b->row(r)[1], float(100 * o.sequence + std::uint64_t(o.cluster)));
      distinct.insert(o.cluster);
      ++early_count[o.cluster];
    }
    EXPECT_EQ(distinct.size(), 5u);
  }
  EXPECT_GT(early_count[1], 0);  // the walker is not human-like yet
  for (const auto& b : late.batches) {
    EXPECT_EQ(b->rows(), 5u);  // the 5 clusters left
    for (const auto& o : b->origins) EXPECT_NE(o.cluster, 1);
  }
  const auto m = h.metrics()["expert"];
  EXPECT_EQ(m["kind"], "expert");
  EXPECT_EQ(m["expert"], "random");
  EXPECT_EQ(m["samples"], 300);
  EXPECT_EQ(m["excluded_human_like"], 30);
}

TEST(RandomExpertStage, TakesAnyClusterWithExcludeNoneAndStopsAtTheTotal) {
  testing::StageHarness any(stage("experts.random", "per_frame: 6, exclude: none"));
  for (const auto& b : run(any, 30, 40).batches) EXPECT_EQ(b->rows(), 6u);
  testing::StageHarness capped(stage("experts.random", "per_frame: 2, total: 7"));
  const Collected c = run(capped, 0, 10);
  ASSERT_EQ(c.batches.size(), 4u);
  EXPECT_EQ(c.batches.back()->rows(), 1u);
  EXPECT_EQ(c.rows(), 7u);
}

TEST(RandomExpertStage, NeedsTracksToExcludeHumanLikeOnes) {
  testing::StageHarness h(stage("experts.random"));
  try {
    feed(h, scene(3), false);
    FAIL() << "expected a RuntimeError";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("frame 3: exclude: human_like needs the tracks input"), std::string::npos)
        << e.what();
  }
  testing::StageHarness untracked(stage("experts.random", "exclude: none, per_frame: 3"));
  const Collected c = run(untracked, 0, 5, false);
  EXPECT_EQ(c.rows(), 15u);
  for (const auto& o : c.origins()) EXPECT_EQ(o.track, -1);
  testing::StageHarness mismatched(stage("experts.random"));
  Frame f = scene(4);
  f.tracks->header.sequence = 5;
  EXPECT_THROW(feed(mismatched, f), RuntimeError);
}

}  // namespace
}  // namespace pnlidar
