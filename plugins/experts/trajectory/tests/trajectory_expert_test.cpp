// The experts' bookkeeping, frame by frame: when tracks are judged, which clusters come out and
// that each comes out once.

#include "core/trajectory_expert.h"

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "trajectory_test_support.h"

namespace pnlidar::trajectory_experts {
namespace {

using testing::row_of;
using testing::walking_entry;

struct Report {
  std::int64_t id;
  std::optional<TrackEntry> entry;  // none: the track coasted
  bool ended = false;
};

struct Emitted {
  std::uint64_t frame;  // when it came out
  ExpertSample sample;
  std::vector<float> row;
};

// Runs one frame and returns what came out.
std::vector<Emitted> step(TrajectoryExpert& x, std::uint64_t frame, const std::vector<Report>& reports) {
  x.begin_frame(2);
  for (const Report& r : reports) {
    const std::vector<float> row = r.entry ? row_of(r.entry->sequence) : std::vector<float>{};
    x.track(r.id, r.entry ? &*r.entry : nullptr, row, r.ended);
  }
  x.end_frame();
  std::vector<Emitted> out;
  for (std::size_t k = 0; k < x.samples().size(); ++k) {
    const auto row = x.sample_row(k);
    out.push_back({frame, x.samples()[k], {row.begin(), row.end()}});
  }
  return out;
}

PositiveRules walking_rules(bool require_human = true) {
  PositiveRules r;
  r.min_duration = 3.0, r.min_path = 2.9, r.min_speed = 0.3, r.max_speed = 1.4, r.max_variance = 0.1;
  r.require_human = require_human;
  return r;
}

// Track 7 walking at 1 m/s for `frames` scans; human at the frames listed.
std::vector<Emitted> run_walker(TrajectoryExpert& x, std::size_t frames, const std::set<std::size_t>& human) {
  std::vector<Emitted> all;
  for (std::size_t k = 0; k < frames; ++k) {
    const auto out = step(x, k, {{7, walking_entry(k, 1.0, 0.0, 0.01, human.count(k) > 0)}});
    all.insert(all.end(), out.begin(), out.end());
  }
  return all;
}

// The frame of the last sample that came out (0 if none).
std::uint64_t x_last(const std::vector<Emitted>& e) { return e.empty() ? 0 : e.back().frame; }

std::set<std::uint64_t> sequences(const std::vector<Emitted>& e) {
  std::set<std::uint64_t> s;
  for (const auto& x : e) s.insert(x.sample.sequence);
  return s;
}

TEST(PositiveExpert, TurnsTheNonHumanClustersOfAHumanLikeWalkIntoPositivesOnce) {
  TrajectoryExpert x(walking_rules(), 600);
  const auto out = run_walker(x, 60, {10});
  ASSERT_EQ(out.size(), 59u);  // every frame but the one classified human
  const auto seqs = sequences(out);
  EXPECT_EQ(seqs.size(), 59u);  // each once
  EXPECT_EQ(seqs.count(10), 0u);
  // Judged first at frame 30 (3 s tracked, 3 m walked): the 30 earlier non-human clusters come
  // out at once, then one a frame.
  EXPECT_EQ(out.front().frame, 30u);
  std::size_t at_30 = 0;
  for (const auto& e : out) at_30 += e.frame == 30;
  EXPECT_EQ(at_30, 30u);
  for (const auto& e : out) {
    EXPECT_EQ(e.sample.track, 7);
    EXPECT_EQ(e.sample.cluster, std::int32_t(e.sample.sequence % 7));
    EXPECT_EQ(e.row, row_of(e.sample.sequence));  // the row buffered with the cluster
  }
  const ExpertCounters& c = x.counters();
  EXPECT_EQ(c.trajectories_judged, 1u);
  EXPECT_EQ(c.trajectories_accepted, 1u);
  EXPECT_EQ(c.judgements, 30u);  // frames 30 to 59
  EXPECT_EQ(c.samples, 59u);
}

TEST(PositiveExpert, ATrackClassifiedHumanLateGivesItsEarlierClustersThen) {
  TrajectoryExpert x(walking_rules(), 600);
  const auto out = run_walker(x, 60, {50});
  ASSERT_EQ(out.size(), 59u);
  EXPECT_EQ(out.front().frame, 50u);  // refused (never human) until frame 50
  EXPECT_EQ(x.counters().failed_never_human, 20u);
}

TEST(PositiveExpert, WithoutAHumanClusterGivesNothingUnlessTheGateIsOff) {
  TrajectoryExpert gated(walking_rules(true), 600);
  EXPECT_TRUE(run_walker(gated, 60, {}).empty());
  TrajectoryExpert open(walking_rules(false), 600);
  EXPECT_EQ(run_walker(open, 60, {}).size(), 60u);
  TrajectoryExpert open_with_human(walking_rules(false), 600);
  EXPECT_EQ(run_walker(open_with_human, 60, {3, 4}).size(), 60u);  // human ones too
}

TEST(PositiveExpert, SkipsAClusterTooUncertainOnItsOwn) {
  TrajectoryExpert x(walking_rules(), 600);
  std::vector<Emitted> all;
  for (std::size_t k = 0; k < 40; ++k) {
    TrackEntry e = walking_entry(k, 1.0, 0.0, k == 35 ? 0.5 : 0.01, k == 0);
    const auto out = step(x, k, {{7, e}});
    all.insert(all.end(), out.begin(), out.end());
  }
  EXPECT_EQ(all.size(), 38u);  // not 0 (human) nor 35 (0.5 m^2)
  EXPECT_EQ(sequences(all).count(35), 0u);
}

// Track 7 walks at 1 m/s for 5 s, then stands where it stopped for `standing` scans (human at frame 10).
std::vector<Emitted> walk_then_stand(TrajectoryExpert& x, std::size_t standing) {
  std::vector<Emitted> all;
  for (std::size_t k = 0; k < 50 + standing; ++k) {
    TrackEntry e = walking_entry(k, 1.0, 0.0, 0.01, k == 10);
    if (k >= 50) e.x = 5.0, e.vx = 0;
    const auto out = step(x, k, {{7, e}});
    all.insert(all.end(), out.begin(), out.end());
  }
  return all;
}

TEST(PositiveExpert, CarryTimeKeepsAPersonWhoStoppedAPositiveForThatLong) {
  // Without carry_time the window stops being a walk once the mean speed falls below 0.3 m/s
  // (50 of the k + 1 entries walking: accepted up to k = 165), and the standing clusters after
  // that are no samples.
  TrajectoryExpert paper(walking_rules(), 600);
  const auto plain = walk_then_stand(paper, 300);
  EXPECT_EQ(x_last(plain), 165u);
  EXPECT_EQ(paper.counters().carried, 0u);
  // With 10 s: 100 scans more.
  PositiveRules rules = walking_rules();
  rules.carry_time = 10.0;
  TrajectoryExpert carrying(rules, 600);
  const auto carried = walk_then_stand(carrying, 300);
  EXPECT_EQ(x_last(carried), 265u);
  EXPECT_EQ(carrying.counters().carried, 100u);
  EXPECT_EQ(carried.size(), plain.size() + 100u);
}

TEST(PositiveExpert, MaxHeightChangeRefusesAClusterUnlikeTheRestOfItsTrack) {
  // A 1.7 m walker whose cluster is only its legs (0.8 m) at frames 40 to 44.
  auto run = [](double max_change) {
    PositiveRules rules = walking_rules();
    rules.max_height_change = max_change;
    TrajectoryExpert x(rules, 600);
    std::vector<Emitted> all;
    for (std::size_t k = 0; k < 60; ++k) {
      TrackEntry e = walking_entry(k, 1.0, 0.0, 0.01, k == 10);
      e.height = k >= 40 && k < 45 ? 0.8f : 1.7f;
      const auto out = step(x, k, {{7, e}});
      all.insert(all.end(), out.begin(), out.end());
    }
    return std::make_pair(sequences(all), x.counters().inconsistent_height);
  };
  const auto [plain, none] = run(0);
  EXPECT_EQ(plain.size(), 59u);
  EXPECT_EQ(none, 0u);
  const auto [checked, refused] = run(0.3);
  EXPECT_EQ(checked.size(), 54u);
  for (std::uint64_t k = 40; k < 45; ++k) EXPECT_EQ(checked.count(k), 0u) << k;
  EXPECT_GE(refused, 5u);  // offered again at each judgement, as the median may change
}

TEST(PositiveExpert, MaxWidthRatioRefusesAClusterMergedWithANeighbourOrASliver) {
  // A walker 0.6 m across whose cluster is merged with a passer-by (1.3 m) at frames 40 to 44
  // and is a sliver (0.25 m) at frames 50 and 51.
  auto run = [](double ratio) {
    PositiveRules rules = walking_rules();
    rules.max_width_ratio = ratio;
    TrajectoryExpert x(rules, 600);
    std::vector<Emitted> all;
    for (std::size_t k = 0; k < 60; ++k) {
      TrackEntry e = walking_entry(k, 1.0, 0.0, 0.01, k == 10);
      e.width = k >= 40 && k < 45 ? 1.3f : k == 50 || k == 51 ? 0.25f : 0.6f;
      const auto out = step(x, k, {{7, e}});
      all.insert(all.end(), out.begin(), out.end());
    }
    return std::make_pair(sequences(all), x.counters().inconsistent_width);
  };
  const auto [plain, none] = run(0);
  EXPECT_EQ(plain.size(), 59u);
  EXPECT_EQ(none, 0u);
  const auto [checked, refused] = run(1.5);
  EXPECT_EQ(checked.size(), 52u);
  for (std::uint64_t k : {40, 41, 42, 43, 44, 50, 51}) EXPECT_EQ(checked.count(k), 0u) << k;
  EXPECT_GE(refused, 7u);
  // Within the ratio both ways: a cluster 1.4 times as wide, or 1/1.4, stays a sample.
  const auto [loose, kept] = run(2.5);
  EXPECT_EQ(loose.size(), 59u);
  EXPECT_EQ(kept, 0u);
  PositiveRules bad = walking_rules();
  bad.max_width_ratio = 0.5;
  EXPECT_THROW(TrajectoryExpert(bad, 600), std::invalid_argument);
}

// Track 7, `own_height` tall, walks at 1 m/s for `frames` scans beside track 8, whose entry at
// scan k is other(k) (none: it coasts); both classified human at frame 10. Returns the frames
// track 7 gave.
std::set<std::uint64_t> walk_beside(TrajectoryExpert& x, std::size_t frames, float own_height,
                                    const std::function<std::optional<TrackEntry>(std::size_t)>& other) {
  std::set<std::uint64_t> own;
  for (std::size_t k = 0; k < frames; ++k) {
    TrackEntry e = walking_entry(k, 1.0, 0.0, 0.01, k == 10);
    e.height = own_height;
    for (const Emitted& out : step(x, k, {{7, e}, {8, other(k)}}))
      if (out.sample.track == 7) own.insert(out.sample.sequence);
  }
  return own;
}

// Track 7 (0.9 m tall) walks dx behind / dy beside track 8 (`companion_height` tall) for 60
// scans.
std::set<std::uint64_t> walk_with_companion(double escort_distance, double companion_height, double dx,
                                            double dy, std::uint64_t* refusals = nullptr) {
  PositiveRules rules = walking_rules();
  rules.escort_distance = escort_distance;
  TrajectoryExpert x(rules, 600);
  const auto own = walk_beside(x, 60, 0.9f, [&](std::size_t k) {
    TrackEntry companion = walking_entry(k, 1.0, 0.0, 0.01, k == 10);
    companion.x -= dx, companion.y -= dy;
    companion.height = float(companion_height);
    return std::optional<TrackEntry>(companion);
  });
  if (refusals) *refusals = x.counters().failed_escorted;
  return own;
}

TEST(PositiveExpert, EscortDistanceRefusesWhatAPersonPushesButNotTwoAdultsSideBySide) {
  EXPECT_EQ(walk_with_companion(0, 1.7, 1.0, 0).size(), 59u) << "the test off: the trolley is a walker";
  std::uint64_t refusals = 0;
  EXPECT_TRUE(walk_with_companion(1.5, 1.7, 1.0, 0, &refusals).empty()) << "a trolley 1 m ahead of its pusher";
  EXPECT_GT(refusals, 0u);
  EXPECT_EQ(walk_with_companion(1.5, 1.1, 0, 0.6).size(), 59u) << "beside someone 0.2 m taller: two people";
  EXPECT_EQ(walk_with_companion(1.5, 1.7, 0, 3.0).size(), 59u) << "3 m from the taller walker: on its own";
}

TEST(PositiveExpert, EscortDistanceRefusesATrackForGoodOnceFoundBesideATallerOne) {
  // Track 7 (1.0 m) walks alone for 6 s, then 0.8 m beside track 8 (1.75 m) for 4 s, then alone
  // again; track 8 coasts (no entry) every other frame, as when the two are one cluster.
  PositiveRules rules = walking_rules();
  rules.escort_distance = 1.5;
  TrajectoryExpert x(rules, 600);
  const auto small = walk_beside(x, 120, 1.0f, [](std::size_t k) -> std::optional<TrackEntry> {
    if (k % 2) return std::nullopt;
    TrackEntry adult = walking_entry(k, 1.0, 0.0, 0.01, k == 10);
    adult.y = k >= 60 && k < 100 ? 0.8 : 6.0;
    adult.height = 1.75f;
    return adult;
  });
  ASSERT_FALSE(small.empty());
  EXPECT_EQ(*small.begin(), 0u) << "alone it is a walker";
  EXPECT_LT(*small.rbegin(), 100u) << "nothing once it has walked beside the taller track, nor after";
  PositiveRules bad = walking_rules();
  bad.escort_distance = -1;
  EXPECT_THROW(TrajectoryExpert(bad, 600), std::invalid_argument);
}

TEST(PositiveExpert, MaxMedianWidthRefusesAGroupWalkingAsOneCluster) {
  // Track 7: two people side by side, one cluster 1.0 m across, except 10 scans where they
  // came apart (0.55 m); track 8: one person, 0.6 m, 0.85 m once (arms out).
  auto run = [](double max_width) {
    PositiveRules rules = walking_rules();
    rules.max_median_width = max_width;
    TrajectoryExpert x(rules, 600);
    std::map<std::int64_t, std::size_t> given;
    for (std::size_t k = 0; k < 60; ++k) {
      TrackEntry pair = walking_entry(k, 1.0, 0.0, 0.01, k == 10);
      pair.width = k >= 20 && k < 30 ? 0.55f : 1.0f;
      TrackEntry one = walking_entry(k, 1.0, 0.0, 0.01, k == 10);
      one.y = 5;
      one.width = k == 40 ? 0.85f : 0.6f;
      for (const Emitted& e : step(x, k, {{7, pair}, {8, one}})) ++given[e.sample.track];
    }
    return std::make_pair(given, x.counters().failed_too_wide);
  };
  const auto [plain, none] = run(0);
  EXPECT_EQ(plain.at(7), 59u);
  EXPECT_EQ(none, 0u);
  const auto [checked, refused] = run(0.85);
  EXPECT_EQ(checked.count(7), 0u) << "the pair's median is 1.0 m";
  EXPECT_EQ(checked.at(8), 59u) << "one wide cluster does not move the median";
  EXPECT_GT(refused, 0u);
}

TEST(TrajectoryExpert, EvidenceIsTheUnbrokenWalkForPositivesAndTheStillnessSinceBirthForNegatives) {
  TrajectoryExpert p(walking_rules(), 600);
  const auto walked = run_walker(p, 60, {10});
  // Accepted from frame 30 on, over the window from frame 0: the sample of frame 59 has 5.9 s.
  ASSERT_FALSE(walked.empty());
  EXPECT_NEAR(walked.back().sample.evidence, 5.9, 1e-9);
  EXPECT_NEAR(p.evidence(7), 5.9, 1e-9);
  EXPECT_EQ(p.evidence(99), 0.0);
  NegativeRules rules;
  rules.still_radius = 0.1;
  TrajectoryExpert n(rules, 600);
  std::vector<Emitted> still;
  for (std::size_t k = 0; k < 80; ++k) {
    const auto out = step(n, k, {{4, testing::swaying_entry(k, 0.001)}});
    still.insert(still.end(), out.begin(), out.end());
  }
  ASSERT_FALSE(still.empty());
  EXPECT_NEAR(still.back().sample.evidence, 7.9, 1e-9);  // watched still since its birth at frame 0
  TrajectoryExpert strayed(rules, 600);
  for (std::size_t k = 0; k < 80; ++k) {
    TrackEntry e = testing::swaying_entry(k, 0.001);
    if (k < 5) e.x -= 0.5;  // came from half a metre away
    step(strayed, k, {{4, e}});
  }
  EXPECT_EQ(strayed.evidence(4), 0.0);
}

TEST(TrajectoryExpert, CoastingAddsNothingAndATrackThatEndsOrVanishesIsForgotten) {
  TrajectoryExpert x(walking_rules(false), 600);
  // Observed on even frames only, coasting on odd ones: 20 entries over 3.8 s.
  std::vector<Emitted> all;
  for (std::size_t k = 0; k < 40; ++k) {
    std::vector<Report> r = {{7, std::nullopt}};
    if (k % 2 == 0) r[0].entry = walking_entry(k, 1.0, 0.0);
    const auto out = step(x, k, r);
    all.insert(all.end(), out.begin(), out.end());
  }
  EXPECT_EQ(all.size(), 20u);
  for (const auto& e : all) EXPECT_EQ(e.sample.sequence % 2, 0u);
  EXPECT_EQ(x.live_tracks(), 1u);
  // The track ends with a last observation in its deleting frame: that one is judged too.
  const auto last = step(x, 40, {{7, walking_entry(40, 1.0, 0.0), true}});
  ASSERT_EQ(last.size(), 1u);
  EXPECT_EQ(last[0].sample.sequence, 40u);
  EXPECT_EQ(x.live_tracks(), 0u);
  // The same id later is a new track: nothing is judged before it is 3 s long again.
  for (std::size_t k = 41; k < 60; ++k) EXPECT_TRUE(step(x, k, {{7, walking_entry(k, 1.0, 0.0)}}).empty());
  // Not reported in a frame: vanished, forgotten.
  step(x, 60, {});
  EXPECT_EQ(x.live_tracks(), 0u);
  EXPECT_EQ(x.counters().tracks, 2u);
}

TEST(TrajectoryExpert, IgnoreAnEntryNotNewerThanTheLastAndKeepOnlyTheNewestEntries) {
  TrajectoryExpert x(walking_rules(false), 10);
  for (std::size_t k = 0; k < 25; ++k) step(x, k, {{7, walking_entry(k, 1.0, 0.0)}});
  EXPECT_EQ(x.counters().dropped_entries, 15u);
  step(x, 25, {{7, walking_entry(24, 1.0, 0.0)}});  // frame 24 again: ignored
  EXPECT_EQ(x.counters().dropped_entries, 15u);
  // 10 entries span 0.9 s: never judged.
  EXPECT_EQ(x.counters().judgements, 0u);
}

TEST(TrajectoryExpert, SamplesComeOutInTrackIdOrder) {
  TrajectoryExpert x(walking_rules(false), 600);
  std::vector<Emitted> last;
  for (std::size_t k = 0; k < 31; ++k) {
    TrackEntry a = walking_entry(k, 1.0, 0.0), b = walking_entry(k, 0.0, 1.0);
    b.cluster = 100;
    last = step(x, k, {{9, b}, {3, a}});
  }
  ASSERT_EQ(last.size(), 62u);
  EXPECT_EQ(last.front().sample.track, 3);
  EXPECT_EQ(last.back().sample.track, 9);
  EXPECT_TRUE(x.accepted_now(3));
  EXPECT_TRUE(x.accepted_now(9));
  EXPECT_FALSE(x.accepted_now(4));
}

TEST(NegativeExpert, TurnsTheHumanClustersOfAStaticObjectIntoNegativesOnce) {
  TrajectoryExpert x(NegativeRules{}, 600);
  std::vector<Emitted> all;
  for (std::size_t k = 0; k < 60; ++k) {
    const auto out = step(x, k, {{4, testing::swaying_entry(k, 0.001, k != 45)}});
    all.insert(all.end(), out.begin(), out.end());
  }
  ASSERT_EQ(all.size(), 59u);
  EXPECT_EQ(sequences(all).size(), 59u);
  EXPECT_EQ(sequences(all).count(45), 0u);  // classified non-human: nothing to correct
  EXPECT_EQ(all.front().frame, 30u);        // 31 entries
  // Not classified human at all: nothing.
  TrajectoryExpert y(NegativeRules{}, 600);
  for (std::size_t k = 0; k < 60; ++k) EXPECT_TRUE(step(y, k, {{4, testing::swaying_entry(k, 0.001, false)}}).empty());
  EXPECT_EQ(y.counters().trajectories_accepted, 1u);
}

TEST(NegativeExpert, MaxProbabilityHoldsBackClustersTheClassifierIsSureArePeople) {
  // A static track classified human throughout; at frames 40-49 the model was sure (0.97).
  auto run = [](double max_probability) {
    NegativeRules rules;
    rules.max_probability = max_probability;
    TrajectoryExpert x(rules, 600);
    std::vector<Emitted> all;
    for (std::size_t k = 0; k < 60; ++k) {
      TrackEntry e = testing::swaying_entry(k, 0.001);
      e.probability = k >= 40 && k < 50 ? 0.97f : 0.7f;
      if (k == 55) e.probability = std::numeric_limits<float>::quiet_NaN();  // seen without a model
      const auto out = step(x, k, {{4, e}});
      all.insert(all.end(), out.begin(), out.end());
    }
    return std::make_pair(sequences(all), x.counters().contradicted);
  };
  const auto [plain, none] = run(1.0);
  EXPECT_EQ(plain.size(), 60u);
  EXPECT_EQ(none, 0u);
  const auto [agreed, held] = run(0.9);
  EXPECT_EQ(agreed.size(), 50u);
  for (std::uint64_t k = 40; k < 50; ++k) EXPECT_EQ(agreed.count(k), 0u) << k;
  EXPECT_EQ(agreed.count(55), 1u);
  EXPECT_EQ(held, 10u);  // each held-back cluster counted once, though offered at every judgement
}

TEST(PositiveExpert, MinProbabilityHoldsBackClustersTheClassifierIsSureAreNotPeople) {
  PositiveRules rules = walking_rules();
  rules.min_probability = 0.05;
  TrajectoryExpert x(rules, 600);
  std::vector<Emitted> all;
  for (std::size_t k = 0; k < 60; ++k) {
    TrackEntry e = walking_entry(k, 1.0, 0.0, 0.01, k == 10);
    if (k >= 20 && k < 26) e.probability = 0.01f;  // a trolley's cluster on the walker's track
    const auto out = step(x, k, {{7, e}});
    all.insert(all.end(), out.begin(), out.end());
  }
  const auto got = sequences(all);
  EXPECT_EQ(got.size(), 53u);  // 59 non-human clusters, 6 held back
  for (std::uint64_t k = 20; k < 26; ++k) EXPECT_EQ(got.count(k), 0u) << k;
  EXPECT_EQ(x.counters().contradicted, 6u);
  PositiveRules broken = walking_rules();
  broken.min_probability = 1.0;
  EXPECT_TRUE(broken.problem().has_value());
  NegativeRules broken_n;
  broken_n.max_probability = 0;
  EXPECT_TRUE(broken_n.problem().has_value());
}

TEST(NegativeExpert, APersonSwayingThreeCentimetresIsStaticByEq13ButNotByTheTotalPath) {
  // Eq. 13 bounds each step: 3 cm steps pass, so the person's human clusters become negatives.
  TrajectoryExpert per_step(NegativeRules{}, 600);
  std::size_t samples = 0;
  for (std::size_t k = 0; k < 60; ++k) samples += step(per_step, k, {{4, testing::swaying_entry(k, 0.03)}}).size();
  EXPECT_EQ(samples, 60u);  // the first judgement (31 entries) takes the whole window, then one a frame
  // The authors' sum of the steps (0.9 m over 31 entries) refuses every window.
  NegativeRules total;
  total.per_step = false;
  TrajectoryExpert x(total, 600);
  for (std::size_t k = 0; k < 60; ++k) EXPECT_TRUE(step(x, k, {{4, testing::swaying_entry(k, 0.03)}}).empty());
  EXPECT_EQ(x.counters().failed_path, 30u);
}

TEST(NegativeExpert, ATrackGivesAtMostMaxTrackSamples) {
  TrajectoryExpert x(NegativeRules{}, 600, SampleLimits{40, 0});
  std::vector<Emitted> all;
  for (std::size_t k = 0; k < 100; ++k) {
    const auto out = step(x, k, {{4, testing::swaying_entry(k, 0.001)}, {5, testing::swaying_entry(k, 0.001)}});
    all.insert(all.end(), out.begin(), out.end());
  }
  std::map<std::int64_t, std::size_t> per_track;
  for (const Emitted& e : all) ++per_track[e.sample.track];
  EXPECT_EQ(per_track, (std::map<std::int64_t, std::size_t>{{4, 40}, {5, 40}}));  // 100 each without the cap
  // The window's 31 clusters first, then one a frame: frames 0-39.
  EXPECT_EQ(*sequences(all).rbegin(), 39u);
}

TEST(NegativeExpert, StillSinceBirthWaitsForTheLifetimeAndRefusesATrackThatEverMoved) {
  NegativeRules rules;
  rules.still_lifetime = 5.0, rules.still_radius = 0.1;
  // Furniture: still from its first scan. Its first samples come once it has been watched 5 s.
  TrajectoryExpert still(rules, 600);
  std::vector<Emitted> all;
  for (std::size_t k = 0; k < 80; ++k) {
    const auto out = step(still, k, {{4, testing::swaying_entry(k, 0.001)}});
    all.insert(all.end(), out.begin(), out.end());
  }
  ASSERT_FALSE(all.empty());
  EXPECT_EQ(all.front().frame, 50u);   // 5.0 s after its birth at frame 0
  EXPECT_EQ(all.size(), 80u - 50u + 31u - 1u);  // the window of 31 at frame 50, then one a frame
  EXPECT_GT(still.counters().failed_too_young, 0u);
  // A person who walked in and stopped: eq. 13 accepts its standing, the rule never does.
  TrajectoryExpert walked_in(rules, 600);
  for (std::size_t k = 0; k < 150; ++k) {
    TrackEntry e = k < 20 ? walking_entry(k, 1.0, 0.0, 0.004, true) : testing::swaying_entry(k, 0.001);
    if (k >= 20) e.x = 2.0 + (k % 2 ? 0.001 : 0.0), e.y = 0;  // stands where its walk ended
    EXPECT_TRUE(step(walked_in, k, {{5, e}}).empty()) << "frame " << k;
  }
  EXPECT_GT(walked_in.counters().failed_moved_since_birth, 0u);
  EXPECT_EQ(walked_in.counters().accepted_judgements, 0u);
}

namespace {

// A 0.6 x 0.5 m box at (5, 2); `hidden` m of its left side hidden, `shift` m moved along x.
TrackEntry boxed_entry(std::size_t k, double hidden, double shift) {
  TrackEntry e = testing::swaying_entry(k, 0.0);
  e.has_footprint = true;
  e.min_x = 4.7 + hidden + shift, e.max_x = 5.3 + shift, e.min_y = 1.75, e.max_y = 2.25;
  e.x = (e.min_x + e.max_x) / 2;  // the centroid moves with what is seen
  return e;
}

}  // namespace

TEST(NegativeExpert, StillByItsViewsAPartlyHiddenObjectPassesWhereTheRadiusRefusesIt) {
  NegativeRules rules;
  rules.still_lifetime = 5.0, rules.still_radius = 0, rules.still_extent_margin = 0.05;
  NegativeRules by_radius;
  by_radius.still_lifetime = 5.0, by_radius.still_radius = 0.1;
  TrajectoryExpert views(rules, 600), radius(by_radius, 600);
  std::size_t from_views = 0, from_radius = 0;
  for (std::size_t k = 0; k < 120; ++k) {
    // Walkers hide up to 0.3 m of it now and then: its centroid moves by up to 0.15 m.
    const TrackEntry e = boxed_entry(k, (k / 10) % 3 == 1 ? 0.3 : 0.0, 0.0);
    from_views += step(views, k, {{4, e}}).size();
    from_radius += step(radius, k, {{4, e}}).size();
  }
  EXPECT_GT(from_views, 0u);
  EXPECT_EQ(views.counters().failed_grown_since_birth, 0u);
  EXPECT_GT(views.evidence(4), 5.0);
  EXPECT_EQ(from_radius, 0u);  // the hidden views moved its centroid 0.15 m
  EXPECT_GT(radius.counters().failed_moved_since_birth, 0u);
}

TEST(NegativeExpert, StillByItsViewsRefusesAPersonWhoShiftsTheirWeightOnce) {
  NegativeRules rules;
  rules.still_lifetime = 5.0, rules.still_radius = 0, rules.still_extent_margin = 0.05;
  TrajectoryExpert x(rules, 600);
  std::size_t samples = 0;
  for (std::size_t k = 0; k < 150; ++k)  // a 0.1 m step at 3 s, then still for 12 s
    samples += step(x, k, {{4, boxed_entry(k, 0.0, k >= 30 ? 0.1 : 0.0)}}).size();
  EXPECT_EQ(samples, 0u);
  EXPECT_GT(x.counters().failed_grown_since_birth, 0u);
  EXPECT_EQ(x.evidence(4), 0.0);
  // Without boxes the views cannot show it still: never a negative.
  TrajectoryExpert blind(rules, 600);
  for (std::size_t k = 0; k < 100; ++k) EXPECT_TRUE(step(blind, k, {{4, testing::swaying_entry(k, 0.0)}}).empty());
}

TEST(NegativeExpert, StillSinceBirthNeedsARadiusOrAnExtentMargin) {
  NegativeRules rules;
  rules.still_lifetime = 5.0, rules.still_radius = 0;
  EXPECT_THROW(TrajectoryExpert(rules, 600), std::invalid_argument);
  rules.still_extent_margin = -0.1;
  EXPECT_THROW(TrajectoryExpert(rules, 600), std::invalid_argument);
  rules.still_extent_margin = 0.05;
  EXPECT_NO_THROW(TrajectoryExpert(rules, 600));
}

TEST(NegativeExpert, MinSampleIntervalSpacesATracksSamples) {
  TrajectoryExpert x(NegativeRules{}, 600, SampleLimits{0, 1.0});
  std::vector<Emitted> all;
  for (std::size_t k = 0; k < 100; ++k) {
    const auto out = step(x, k, {{4, testing::swaying_entry(k, 0.001)}});
    all.insert(all.end(), out.begin(), out.end());
  }
  // One cluster a second (every 10th scan), from the first judged window at frame 30 on.
  const std::set<std::uint64_t> got = sequences(all);
  EXPECT_EQ(got, (std::set<std::uint64_t>{0, 10, 20, 30, 40, 50, 60, 70, 80, 90}));
  EXPECT_GT(x.counters().spaced_out, 0u);
  EXPECT_THROW(TrajectoryExpert(NegativeRules{}, 600, SampleLimits{0, -1.0}), std::invalid_argument);
}

TEST(TrajectoryExpert, RefuseBrokenRules) {
  EXPECT_THROW(TrajectoryExpert(walking_rules(), 1), std::invalid_argument);
  PositiveRules p = walking_rules();
  p.min_speed = 3;
  EXPECT_THROW(TrajectoryExpert(p, 10), std::invalid_argument);
  TrajectoryExpert x(walking_rules(), 10);
  x.begin_frame(2);
  const TrackEntry e = walking_entry(0, 1, 0);
  const std::vector<float> three = {1, 2, 3};
  EXPECT_THROW(x.track(1, &e, three, false), std::invalid_argument);
}

}  // namespace
}  // namespace pnlidar::trajectory_experts
