#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "pnlidar/clustering/cluster_refiner.h"
#include "refine_scenes.h"

namespace pnlidar::refine {
namespace {

using testing::best_match;
using testing::clusters_of;
using testing::Scene;

clustering::Clusters run(const Scene& s, const clustering::Clusters& in, RefineConfig config = {}) {
  ClusterRefiner refiner(config);
  clustering::Clusters out;
  refiner.refine(s.view(), in, out);
  return out;
}

std::multiset<std::uint32_t> points(const clustering::Clusters& c) { return {c.indices.begin(), c.indices.end()}; }

TEST(ClusterRefiner, LeavesALonePersonAsItIs) {
  Scene s;
  s.add_person(5, 1);
  const auto in = clusters_of({s.points_of({0})});
  EXPECT_EQ(run(s, in), in);
}

TEST(ClusterRefiner, SplitsPeopleWalkingSideBySide) {
  for (float spacing : {0.5f, 0.65f, 0.9f}) {
    Scene s;
    s.add_person(6, 0, 1.75f);
    s.add_person(6, spacing, 1.62f);
    const auto out = run(s, clusters_of({s.points_of({0, 1})}));
    ASSERT_EQ(out.size(), 2u) << "spacing " << spacing;
    for (int person : {0, 1}) {
      const auto m = best_match(s, out, person);
      EXPECT_GT(m.recall, 0.95) << "spacing " << spacing << " person " << person;
      EXPECT_GT(m.purity, 0.95) << "spacing " << spacing << " person " << person;
    }
    EXPECT_EQ(points(out), points(clusters_of({s.points_of({0, 1})})));  // nothing lost
  }
}

TEST(ClusterRefiner, SplitsAnAdultFromAChild) {
  Scene s;
  s.add_person(4, -1, 1.80f);
  s.add_person(4.1f, -0.4f, 1.12f);
  const auto out = run(s, clusters_of({s.points_of({0, 1})}));
  for (int person : {0, 1}) {
    const auto m = best_match(s, out, person);
    EXPECT_GT(m.recall, 0.9) << person;
    EXPECT_GT(m.purity, 0.9) << person;
  }
}

TEST(ClusterRefiner, SplitsAPersonFromATallWall) {
  Scene s;
  s.add_person(5, 0.35f);
  s.add_wall(4, 0.05f, 7, 0.05f, 3.0f);  // 10 cm behind the person's side
  const auto out = run(s, clusters_of({s.points_of({0, 1})}));
  const auto m = best_match(s, out, 0);
  EXPECT_GT(m.recall, 0.9);
  EXPECT_GT(m.purity, 0.9);
}

TEST(ClusterRefiner, CutsAPersonFromTheTrolleyTheyPush) {
  Scene s;
  s.add_person(5, 0);
  s.add_box(5, 0.75f, 0.6f, 1.0f, 1.0f);  // touching the person's side
  const auto out = run(s, clusters_of({s.points_of({0, 1})}));
  const auto person = best_match(s, out, 0), trolley = best_match(s, out, 1);
  EXPECT_NE(person.cluster, trolley.cluster);
  EXPECT_GT(person.recall, 0.85);
  EXPECT_GT(person.purity, 0.8);
}

TEST(ClusterRefiner, DoesNotCutAWallIntoPersonSizedPieces) {
  Scene s;
  s.add_wall(3, -2, 3, 2, 2.5f);
  s.add_box(6, 3, 3.0f, 0.8f, 1.1f);  // a desk: flat top, no head
  const auto in = clusters_of({s.points_of({0}), s.points_of({1})});
  EXPECT_EQ(run(s, in).size(), 2u);
}

TEST(ClusterRefiner, TakesFloorResidueOutOfAPerson) {
  Scene s;
  s.add_person(6, 0);
  s.add_floor(6, 0, 1.2f);
  const auto in = clusters_of({s.points_of({0, 1})});
  RefineConfig split;
  split.ground_residue = ResidueMode::kSplit;
  const auto out = run(s, in, split);
  const auto m = best_match(s, out, 0);
  EXPECT_GT(m.recall, 0.95);
  EXPECT_GT(m.purity, 0.9);  // the floor right under the feet stays: it has legs above it
  EXPECT_EQ(points(out), points(in));

  RefineConfig drop;
  drop.ground_residue = ResidueMode::kDrop;
  const auto dropped = run(s, in, drop);
  EXPECT_LT(dropped.indices.size(), in.indices.size());
  EXPECT_GT(best_match(s, dropped, 0).purity, 0.9);

  RefineConfig off;
  off.ground_residue = ResidueMode::kOff;
  off.split = false;
  EXPECT_EQ(run(s, in, off), in);
}

TEST(ClusterRefiner, KeepsAFlatObjectThatIsAllLow) {
  Scene s;
  s.add_floor(4, 4, 0.5f);  // a mat, or floor the ground filter left: nothing above it
  const auto in = clusters_of({s.points_of({0})});
  EXPECT_EQ(run(s, in), in);
}

TEST(ClusterRefiner, JoinsATorsoCutFromItsLegs) {
  Scene s;
  s.add_person(7, 2);
  std::vector<std::uint32_t> legs, torso;
  for (std::uint32_t i : s.points_of({0})) {
    const float z = s.xyz[3 * i + 2];
    if (z < -0.1f) legs.push_back(i);
    else if (z > 0.15f) torso.push_back(i);  // a 0.25 m band of missing returns
  }
  const auto out = run(s, clusters_of({legs, torso}));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out.members(0).size(), legs.size() + torso.size());
}

TEST(ClusterRefiner, JoinsPiecesWhereverTheyLie) {
  // Join candidates are found through a grid of buckets: pieces on either side of a bucket
  // border, at negative coordinates too, are still found, and so are pieces among many others.
  // Every 2 cm along a line in each quadrant: some of the pairs straddle a border in x, in y
  // or in both.
  std::vector<std::pair<float, float>> at;
  for (int k = 0; k < 75; ++k) {
    const float d = 0.02f * float(k);
    at.insert(at.end(), {{6 + d, 2 + 0.7f * d}, {-6 - d, -2 + d}, {0.5f - d, -7 + 0.3f * d}, {-6 + 0.5f * d, 2 - d}});
  }
  for (const auto [x, y] : at) {
    Scene s;
    s.add_person(x, y);
    std::vector<std::uint32_t> legs, torso;
    for (std::uint32_t i : s.points_of({0})) {
      const float z = s.xyz[3 * i + 2];
      if (z < -0.1f) legs.push_back(i);
      else if (z > 0.15f) torso.push_back(i);
    }
    const auto out = run(s, clusters_of({legs, torso}));
    ASSERT_EQ(out.size(), 1u) << x << ", " << y;
    EXPECT_EQ(out.members(0).size(), legs.size() + torso.size());
  }
}

TEST(ClusterRefiner, JoinsTheTwoSidesOfARingBorder) {
  Scene s;
  s.add_person(8.6f, 0);
  std::vector<std::uint32_t> near_side, far_side;
  for (std::uint32_t i : s.points_of({0})) (std::hypot(s.xyz[3 * i], s.xyz[3 * i + 1]) < 8.5f ? near_side : far_side).push_back(i);
  ASSERT_FALSE(near_side.empty());
  ASSERT_FALSE(far_side.empty());
  EXPECT_EQ(run(s, clusters_of({near_side, far_side})).size(), 1u);
}

TEST(ClusterRefiner, NeverJoinsTwoPeople) {
  Scene s;
  s.add_person(5, 0);
  s.add_person(5, 0.6f);
  const auto in = clusters_of({s.points_of({0}), s.points_of({1})});
  EXPECT_EQ(run(s, in), in);
}

TEST(ClusterRefiner, WorksFarAwayWhereRingsAreSparse) {
  // At 20 m a VLP-16 puts about 0.7 m between rings: keep only three of the rings.
  Scene dense;
  dense.add_person(20, 0, 1.8f);
  dense.add_person(20, 0.7f, 1.7f);
  Scene s;
  for (std::size_t i = 0; i < dense.size(); ++i) {
    const float z = dense.xyz[3 * i + 2];
    for (float ring : {-0.55f, 0.15f, 0.85f})
      if (std::abs(z - ring) < 0.026f) {
        s.xyz.insert(s.xyz.end(), {dense.xyz[3 * i], dense.xyz[3 * i + 1], z});
        s.object.push_back(dense.object[i]);
      }
  }
  s.objects = 2;
  const auto out = run(s, clusters_of({s.points_of({0, 1})}));
  EXPECT_EQ(points(out), points(clusters_of({s.points_of({0, 1})})));
  for (int person : {0, 1}) EXPECT_GT(best_match(s, out, person).purity, 0.9) << person;
}

TEST(ClusterRefiner, DefinedOnBadInput) {
  Scene s;
  s.add_person(3, 0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  s.xyz.insert(s.xyz.end(), {nan, 1, 0, 3, std::numeric_limits<float>::infinity(), 0, 9, 9, 9});
  s.object.insert(s.object.end(), {-1, -1, 5});
  const auto n = std::uint32_t(s.size());
  auto person = s.points_of({0});
  person.push_back(n - 3);  // the NaN point
  const auto in = clusters_of({{}, person, {n - 2}, {n - 1}});
  ClusterRefiner refiner;
  clustering::Clusters out;
  refiner.refine(s.view(), in, out);
  // The empty and the all-NaN clusters are gone, the one-point cluster stays, the NaN
  // point is dropped from the person.
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(std::vector<std::uint32_t>(out.members(0).begin(), out.members(0).end()), s.points_of({0}));
  EXPECT_EQ(std::vector<std::uint32_t>(out.members(1).begin(), out.members(1).end()), std::vector<std::uint32_t>{n - 1});
  EXPECT_EQ(refiner.last_stats().non_finite_points, 2u);

  EXPECT_THROW(refiner.refine(s.view(), clusters_of({{n + 4}}), out), std::out_of_range);
  refiner.refine(s.view(), clustering::Clusters{}, out);
  EXPECT_EQ(out.size(), 0u);
}

TEST(ClusterRefiner, IsDeterministicAndIndependentOfClusterOrder) {
  Scene s;
  s.add_person(6, 0);
  s.add_person(6, 0.6f);
  s.add_box(6, 1.35f, 0.6f, 1.0f, 1.0f);
  s.add_floor(6, 0.5f, 1.5f);
  s.add_person(9, -3);
  RefineConfig keep;  // every point stays, so the comparison below sees all of them
  keep.ground_residue = ResidueMode::kSplit;
  const auto a = clusters_of({s.points_of({0, 1, 2, 3}), s.points_of({4})});
  const auto b = clusters_of({s.points_of({4}), s.points_of({0, 1, 2, 3})});
  const auto first = run(s, a, keep);
  EXPECT_EQ(run(s, a, keep), first);
  EXPECT_EQ(run(s, b, keep), first);
  EXPECT_EQ(run(s, b), run(s, a));
  EXPECT_GE(first.size(), 4u);
}

TEST(RefineConfig, NamesTheFirstBrokenRule) {
  EXPECT_EQ(RefineConfig{}.problem(), "");
  RefineConfig c;
  c.join_max_width = 1.2f;
  EXPECT_TRUE(c.problem().starts_with("join_max_width:"));
  c = {};
  c.head_max_height = 0.5f;
  EXPECT_TRUE(c.problem().starts_with("head_max_height:"));
  c = {};
  c.body_radius = 0.01f;
  EXPECT_TRUE(c.problem().starts_with("body_radius:"));
  EXPECT_THROW(ClusterRefiner{c}, std::invalid_argument);
}

}  // namespace
}  // namespace pnlidar::refine
