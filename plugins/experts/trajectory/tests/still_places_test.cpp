// Still places (core/still_places.h) on hand-made footprints, one frame every 0.1 s.

#include "core/still_places.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace pnlidar::trajectory_experts {
namespace {

constexpr double kDt = 0.1;

Footprint box(double x, double y, double w = 0.5, double d = 0.5) { return {x, y, x + w, y + d}; }

PlaceRules quick_rules() {
  PlaceRules r;
  r.min_still_time = 2.0;
  r.extent_margin = 0.05;
  r.forget_after = 1.0;
  return r;
}

// Feeds `frames` frames from `t0`, footprints from `at(frame)`; returns the last verdicts.
template <class At>
std::vector<PlaceVerdict> run(StillPlaces& places, double t0, int frames, At at) {
  std::vector<PlaceVerdict> out;
  for (int i = 0; i < frames; ++i) {
    const std::vector<Footprint> fp = at(i);
    places.observe(t0 + i * kDt, fp, out);
  }
  return out;
}

TEST(StillPlaces, AnUnchangedObjectIsStillOnceSeenForTheMinimumTime) {
  StillPlaces places(quick_rules());
  std::vector<PlaceVerdict> out;
  places.observe(0.0, std::vector{box(1, 1)}, out);
  const std::int64_t id = out[0].place;
  EXPECT_GE(id, 1);
  EXPECT_FALSE(out[0].still);
  auto last = run(places, kDt, 19, [](int) { return std::vector{box(1, 1)}; });  // up to 1.9 s
  EXPECT_EQ(last[0].place, id);
  EXPECT_FALSE(last[0].still);
  EXPECT_NEAR(last[0].seen_for, 1.9, 1e-9);
  places.observe(2.0, std::vector{box(1, 1)}, out);
  EXPECT_TRUE(out[0].still);
  EXPECT_EQ(out[0].place, id);
  EXPECT_EQ(places.counters().places_begun, 1u);
}

TEST(StillPlaces, PartlyHiddenViewsInsideTheFullViewKeepItStill) {
  StillPlaces places(quick_rules());
  // Every other scan a walker hides the left half; what is left lies inside the full view.
  auto last = run(places, 0.0, 25, [](int i) { return std::vector{i % 2 ? box(1.25, 1, 0.25, 0.5) : box(1, 1)}; });
  EXPECT_TRUE(last[0].still);
}

TEST(StillPlaces, APersonWhoStepsIsNeverStillAgain) {
  StillPlaces places(quick_rules());
  // Still for a second, one 0.1 m step (beyond the 0.05 m margin), then still for minutes.
  auto last = run(places, 0.0, 600, [](int i) { return std::vector{box(i < 10 ? 1.0 : 1.1, 1)}; });
  EXPECT_FALSE(last[0].still);
  EXPECT_EQ(places.counters().places_begun, 1u) << "the step continues the place, it does not begin another";
  // A weight shift within the margin does not spoil it.
  StillPlaces shifting(quick_rules());
  last = run(shifting, 0.0, 30, [](int i) { return std::vector{box(i < 10 ? 1.0 : 1.03, 1)}; });
  EXPECT_TRUE(last[0].still);
}

TEST(StillPlaces, AWalkerDragsItsPlaceAlongAndNeverMakesItStill) {
  StillPlaces places(quick_rules());
  std::int64_t id = -1;
  std::vector<PlaceVerdict> out;
  for (int i = 0; i < 100; ++i) {  // 1 m/s for 10 s, then standing for 10 s
    const double x = i < 50 ? 0.1 * i : 5.0;
    places.observe(i * kDt, std::vector{box(x, 0)}, out);
    if (i == 0) id = out[0].place;
    EXPECT_EQ(out[0].place, id) << "frame " << i;
    EXPECT_FALSE(out[0].still) << "frame " << i;
  }
}

TEST(StillPlaces, AViewMergedWithAPasserByNeitherJoinsNorSpoilsThePlace) {
  StillPlaces places(quick_rules());
  std::vector<PlaceVerdict> out;
  run(places, 0.0, 10, [](int) { return std::vector{box(1, 1)}; });
  places.observe(1.0, std::vector{box(1, 1, 1.0, 0.5)}, out);  // twice the area: a walker beside it
  EXPECT_EQ(out[0].place, -1);
  EXPECT_FALSE(out[0].still);
  EXPECT_EQ(places.counters().merged_views, 1u);
  auto last = run(places, 1.1, 11, [](int) { return std::vector{box(1, 1)}; });  // to 2.1 s
  EXPECT_TRUE(last[0].still) << "the merged view did not grow the union";
}

TEST(StillPlaces, APlaceHiddenForAWhileKeepsItsHistoryAndOneUnseenTooLongIsForgotten) {
  StillPlaces places(quick_rules());
  std::vector<PlaceVerdict> out;
  places.observe(0.0, std::vector{box(1, 1)}, out);
  const std::int64_t id = out[0].place;
  places.observe(0.9, std::vector<Footprint>{}, out);  // hidden: nothing seen there
  places.observe(1.0, std::vector{box(1, 1)}, out);   // 1.0 s unseen: still within forget_after
  EXPECT_EQ(out[0].place, id);
  places.observe(2.1, std::vector{box(1, 1)}, out);  // 1.1 s unseen: gone, a new place begins
  EXPECT_NE(out[0].place, id);
  EXPECT_EQ(out[0].seen_for, 0.0);
  EXPECT_EQ(places.counters().places_forgotten, 1u);
  EXPECT_EQ(places.places(), 1u);
}

// A person's footprint seen from the sensor's side: the near half of their 0.45 m wide body.
Footprint seen_from_west(double cx) { return {cx - 0.225, -0.225, cx - 0.025, 0.225}; }
Footprint seen_from_south(double cx) { return {cx - 0.225, -0.225, cx + 0.225, -0.025}; }
constexpr Viewpoint kWest{0, 0}, kSouth{5, -5};

PlaceRules sector_rules() {
  PlaceRules r = quick_rules();
  r.forget_after = 5.0;
  r.match_iou = 0.1;  // a view from another side overlaps the last one less
  r.view_sector = 15;
  return r;
}

// West for a second, south for a second, west again after a 0.1 m step: the south views are
// as wide as the step's, so only the views from one side show it.
PlaceVerdict walk_round_a_step(StillPlaces& places) {
  std::vector<PlaceVerdict> out;
  for (int i = 0; i <= 30; ++i) {
    const double t = i * kDt;
    const bool south = i >= 10 && i < 20;
    const double cx = i < 20 ? 5.0 : 5.1;
    places.observe(t, south ? kSouth : kWest, std::vector{south ? seen_from_south(cx) : seen_from_west(cx)}, out);
  }
  return out[0];
}

TEST(StillPlaces, ASectorsViewsShowAStepThatTheWidestViewFromAnotherSideHides) {
  PlaceRules no_sectors = sector_rules();
  no_sectors.view_sector = 0;
  StillPlaces without(no_sectors), with(sector_rules());
  EXPECT_TRUE(walk_round_a_step(without).still) << "the whole-place test alone misses the step";
  EXPECT_FALSE(walk_round_a_step(with).still);
}

TEST(StillPlaces, WithSectorsAPlaceIsStillOnceSeenFromAboutTheSameBearingTheMinimumTimeApart) {
  StillPlaces places(sector_rules());
  std::vector<PlaceVerdict> out;
  for (int i = 0; i < 10; ++i) places.observe(i * kDt, kWest, std::vector{seen_from_west(5)}, out);
  for (int i = 10; i <= 25; ++i) places.observe(i * kDt, kSouth, std::vector{seen_from_south(5)}, out);
  EXPECT_GE(out[0].seen_for, 2.0);
  EXPECT_FALSE(out[0].still) << "seen from the south for 1.5 s only";
  for (int i = 26; i <= 30; ++i) places.observe(i * kDt, kSouth, std::vector{seen_from_south(5)}, out);
  EXPECT_TRUE(out[0].still) << "seen from the south for 2 s";
  places.observe(3.1, kWest, std::vector{seen_from_west(5)}, out);
  EXPECT_TRUE(out[0].still) << "seen from the west 3.1 s apart";
}

TEST(StillPlaces, ASensorThatStandsGetsTheSameVerdictsWithSectorsAsWithout) {
  StillPlaces with(sector_rules());
  PlaceRules r = sector_rules();
  r.view_sector = 0;
  StillPlaces plain(r);
  std::vector<PlaceVerdict> a, b;
  std::uint64_t state = 12345;
  const auto uniform = [&state] {  // a small LCG: the same numbers on every platform
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(state >> 11) / double(1ULL << 53);
  };
  int still = 0;
  for (int i = 0; i < 600; ++i) {
    // Two objects 20 degrees apart; jitter, half-hidden views, and a step now and then.
    std::vector<Footprint> fp;
    for (double bearing : {0.1, 0.45}) {
      const double step = i > 300 && bearing > 0.2 ? 0.12 : 0.0;
      const double cx = 6 * std::cos(bearing) + step + 0.02 * uniform(), cy = 6 * std::sin(bearing) + 0.02 * uniform();
      fp.push_back(uniform() < 0.2 ? box(cx + 0.2, cy, 0.2, 0.4) : box(cx, cy, 0.4, 0.4));
    }
    plain.observe(i * kDt, kWest, fp, a);
    with.observe(i * kDt, kWest, fp, b);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a[k].place, b[k].place) << "frame " << i;
      EXPECT_EQ(a[k].still, b[k].still) << "frame " << i;
      still += a[k].still;
    }
  }
  EXPECT_GT(still, 100) << "the check compares still verdicts too, not only moving ones";
}

TEST(StillPlaces, EachPlaceTakesOneFootprintBestOverlapFirstWhateverTheOrder) {
  StillPlaces a(quick_rules()), b(quick_rules());
  std::vector<PlaceVerdict> va, vb;
  a.observe(0.0, std::vector{box(0, 0), box(3, 0)}, va);
  b.observe(0.0, std::vector{box(0, 0), box(3, 0)}, vb);
  // Two footprints overlap the first place; the better one continues it, the other begins one.
  const std::vector<Footprint> now{box(0.2, 0), box(0.05, 0), box(3, 0)};
  const std::vector<Footprint> swapped{box(3, 0), box(0.05, 0), box(0.2, 0)};
  a.observe(kDt, now, va);
  b.observe(kDt, swapped, vb);
  EXPECT_EQ(va[1].place, vb[1].place);  // box(0.05, 0) in both
  EXPECT_EQ(va[0].place, vb[2].place);  // box(0.2, 0)
  EXPECT_EQ(va[2].place, vb[0].place);  // box(3, 0)
  EXPECT_EQ(va[1].place, 1);
  EXPECT_EQ(va[2].place, 2);
  EXPECT_EQ(va[0].place, 3);
}

TEST(StillPlaces, NonFiniteFootprintsAreSkippedAndDisturbNothing) {
  StillPlaces places(quick_rules());
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  auto last = run(places, 0.0, 25, [&](int) {
    return std::vector{Footprint{nan, 0, 1, 1}, box(1, 1), Footprint{-inf, 0, inf, 1}, Footprint{1, 1, 0, 0}};
  });
  EXPECT_EQ(last[0].place, -1);
  EXPECT_EQ(last[2].place, -1);
  EXPECT_EQ(last[3].place, -1) << "a box whose max lies below its min";
  EXPECT_TRUE(last[1].still);
  EXPECT_EQ(places.counters().skipped_views, 75u);
  EXPECT_EQ(places.places(), 1u);
}

TEST(StillPlaces, RulesOutsideTheirRangeAreRefusedByName) {
  auto refused = [](void (*edit)(PlaceRules&)) {
    PlaceRules r;
    edit(r);
    return r.problem().value_or("");
  };
  EXPECT_EQ(refused([](PlaceRules& r) { r.min_still_time = -1; }), "min_still_time must be >= 0");
  EXPECT_EQ(refused([](PlaceRules& r) { r.extent_margin = std::nan(""); }), "extent_margin must be >= 0");
  EXPECT_EQ(refused([](PlaceRules& r) { r.match_iou = 0; }), "match_iou must be in (0, 1]");
  EXPECT_EQ(refused([](PlaceRules& r) { r.merged_area_ratio = 1; }), "merged_area_ratio must be > 1");
  EXPECT_EQ(refused([](PlaceRules& r) { r.forget_after = 0; }), "forget_after must be > 0");
  EXPECT_EQ(refused([](PlaceRules& r) { r.view_sector = 5; }), "view_sector must be 0 (no sectors) or in [10, 180] degrees");
  EXPECT_EQ(refused([](PlaceRules& r) { r.view_sector = std::nan(""); }), "view_sector must be 0 (no sectors) or in [10, 180] degrees");
  EXPECT_FALSE(PlaceRules{}.problem());
  EXPECT_THROW(StillPlaces(PlaceRules{.min_still_time = -1}), std::invalid_argument);
}

}  // namespace
}  // namespace pnlidar::trajectory_experts
