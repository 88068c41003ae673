#include "held_out_set.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace pnlidar::eval {
namespace {

AxisBox person(float x, float y) { return {{x - 0.25f, y - 0.25f, -0.8f}, {x + 0.25f, y + 0.25f, 0.9f}}; }

Candidate at(float x, float y) { return {person(x, y), std::hypot(x, y)}; }

// Frame A: a person at (4, 0) with its cluster, background at (2, 7). Frame B: a person at
// (6, 2) with its cluster, background at (5, -6), a person at (9, 9) no cluster reached and a
// group at (10, -5) with a cluster on it. Rows are [f0, f1]: f0 ranks the people first, f1 last.
HeldOutSet two_frames(bool unclustered_missed = false) {
  HeldOutSet set({0.5, {}, unclustered_missed});
  const std::vector<Candidate> a{at(4, 0), at(2, 7)};
  const std::vector<float> rows_a{0.9f, 0.1f, 0.2f, 0.8f};
  const std::vector<TruthBox> truth_a{{person(4, 0), 4, false}};
  set.add_frame(a, rows_a, 2, truth_a);
  const std::vector<Candidate> b{at(6, 2), at(5, -6), at(10, -5)};
  const std::vector<float> rows_b{0.7f, 0.3f, 0.4f, 0.6f, 0.95f, 0.95f};
  const std::vector<TruthBox> truth_b{
      {person(6, 2), 6.3, false}, {person(9, 9), 12.7, false}, {person(10, -5), 11.2, true}};
  set.add_frame(b, rows_b, 2, truth_b);
  return set;
}

HeldOutSet::Predict feature(std::size_t j) {
  return [j](std::span<const float> rows, std::span<float> out) {
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = rows[i * 2 + j];
  };
}

TEST(HeldOutSet, CountsWhatItHoldsWithoutAModel) {
  const HeldOutSet set = two_frames();
  EXPECT_EQ(set.frames(), 2u);
  EXPECT_EQ(set.candidates(), 5u);
  EXPECT_EQ(set.dimension(), 2u);
  EXPECT_EQ(set.census().humans, 2u);  // the unreached person is left out, as in the paper
  EXPECT_EQ(set.census().fn_unclustered, 1u);
  EXPECT_EQ(set.ignored_objects(), 1u);
  EXPECT_EQ(two_frames(true).census().humans, 3u);
}

TEST(HeldOutSet, ScoresEachModelOnTheSameFrames) {
  HeldOutSet set = two_frames();
  // f0: .9 TP, .7 TP, .4 FP, .2 FP (.95 on the group is ignored): AP 1; at 0.5 two TPs.
  const HeldOutSet::Score good = set.score(feature(0), 0.5f);
  EXPECT_DOUBLE_EQ(good.curve.ap, 1.0);
  EXPECT_EQ(good.counts.tp, 2u);
  EXPECT_EQ(good.counts.fp, 0u);
  EXPECT_DOUBLE_EQ(good.counts.f1(), 1.0);
  // f1: .8 FP, .6 FP, .3 TP, .1 TP: precision 1/3 at recall 1/2, 1/2 at recall 1, so AP =
  // 0.5 * 0.5 + 0.5 * 0.5 = 0.5; at 0.5 two FPs and no TP.
  const HeldOutSet::Score bad = set.score(feature(1), 0.5f);
  EXPECT_DOUBLE_EQ(bad.curve.ap, 0.5);
  EXPECT_EQ(bad.counts.tp, 0u);
  EXPECT_EQ(bad.counts.fp, 2u);
  EXPECT_DOUBLE_EQ(bad.counts.f1(), 0.0);
  EXPECT_EQ(bad.curve.points.size(), 4u);
  // Scoring again gives the same: nothing accumulates between models.
  EXPECT_DOUBLE_EQ(set.score(feature(0), 0.5f).curve.ap, 1.0);
  // The threshold moves only the counts: at 0.75 only .9 is called human.
  const HeldOutSet::Score strict = set.score(feature(0), 0.75f);
  EXPECT_EQ(strict.counts.tp, 1u);
  EXPECT_DOUBLE_EQ(strict.curve.ap, 1.0);
}

TEST(HeldOutSet, NaNPredictionsAreUnscored) {
  HeldOutSet set = two_frames();
  const HeldOutSet::Score s = set.score(
      [](std::span<const float>, std::span<float> out) {
        for (float& p : out) p = std::nanf("");
      },
      0.5f);
  EXPECT_EQ(s.unscored, 5u);
  EXPECT_EQ(s.counts.tp, 0u);
  EXPECT_DOUBLE_EQ(s.curve.ap, 0.0);
}

TEST(HeldOutSet, RefusesRowsThatDoNotFit) {
  HeldOutSet set({});
  const std::vector<Candidate> one{at(4, 0)};
  const std::vector<TruthBox> none;
  EXPECT_THROW(set.add_frame(one, std::vector<float>{1, 2, 3}, 2, none), std::invalid_argument);
  set.add_frame(one, std::vector<float>{1, 2}, 2, none);
  EXPECT_THROW(set.add_frame(one, std::vector<float>{1, 2, 3}, 3, none), std::invalid_argument);
  set.add_frame({}, {}, 0, none);  // a frame without clusters fits any dimension
  EXPECT_EQ(set.frames(), 2u);
  set.clear();
  EXPECT_EQ(set.frames(), 0u);
  set.add_frame(one, std::vector<float>{1, 2, 3}, 3, none);
  EXPECT_EQ(set.dimension(), 3u);
}

}  // namespace
}  // namespace pnlidar::eval
