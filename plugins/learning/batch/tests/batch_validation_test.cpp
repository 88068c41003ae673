// learning.batch's validation set: whole tracks held out of training, their samples with enough
// evidence and the hand labels given to the classifier's gate; a round the gate refused is not
// waited for; the held-out samples are recorded and read back by a resumed run.

#include <gtest/gtest.h>

#include "learner_harness.h"
#include "pnlidar/testing/scratch_dir.h"

namespace pnlidar {
namespace {

constexpr const char* kGated =
    "initial_positives: 1, initial_negatives: 1, round_positives: 2, round_negatives: 2, validation: true, "
    "validation_every: 2, validation_positive_evidence: 5, validation_negative_evidence: 60";

// Rows of one track, labelled `label`, each with `evidence` s behind it.
std::shared_ptr<SampleBatch> track_batch(std::uint64_t seq, std::int64_t track, std::int8_t label, int rows,
                                         float evidence) {
  auto b = batch(seq, std::vector<std::int8_t>(std::size_t(rows), label));
  for (auto& o : b->origins) o.track = track, o.evidence = evidence, o.expert = label > 0 ? "p" : "n";
  return b;
}

TEST(BatchValidation, EveryOtherTrackIsHeldOutAndOnlyItsWellEvidencedSamplesJudge) {
  Learner l(kGated);
  l.tick({{"initial", batch(1, {1, -1})}});
  // Track 4 is held out: 6 s of walking judges, 61 s of stillness judges, 30 s of stillness is
  // too little and is dropped. Track 3 is trained on and completes round 1.
  l.tick({{"positive", track_batch(2, 4, 1, 2, 6)}, {"negative", track_batch(2, 4, -1, 1, 61)}});
  l.tick({{"negative", track_batch(3, 4, -1, 3, 30)}});
  l.tick({{"positive", track_batch(4, 3, 1, 2, 1)}, {"negative", track_batch(4, 3, -1, 2, 1)}});
  const auto round1 = l.tick();
  ASSERT_TRUE(round1);
  ASSERT_EQ(round1->round, 1u);
  // Trained: the hand labels and track 3; never track 4.
  EXPECT_EQ(round1->positives(), 3u);
  EXPECT_EQ(round1->negatives(), 3u);
  for (const auto& o : round1->origins) EXPECT_NE(o.track, 4);
  // Judged by: the hand labels, then track 4's well-evidenced samples.
  EXPECT_EQ(round1->validation.positives(), 3u);
  EXPECT_EQ(round1->validation.negatives(), 2u);
  EXPECT_EQ(round1->validation.dimension, 2u);
  EXPECT_EQ(round1->validation.origins[0].track, -1);
  EXPECT_EQ(round1->validation.origins[2].track, 4);
  const auto m = l.metrics();
  EXPECT_EQ(m["validation"]["held_out_positives"], 2);
  EXPECT_EQ(m["validation"]["held_out_negatives"], 1);
  EXPECT_EQ(m["validation"]["dropped"], 3);
}

TEST(BatchValidation, OffEverySampleIsTrainedOnAndTheSetsCarryNoValidation) {
  Learner l("initial_positives: 1, initial_negatives: 1");
  l.tick({{"positive", track_batch(1, 4, 1, 1, 100)}, {"negative", track_batch(1, 4, -1, 1, 100)}});
  const auto round0 = l.tick();
  ASSERT_TRUE(round0);
  EXPECT_EQ(round0->rows(), 2u);
  EXPECT_EQ(round0->validation.rows(), 0u);
}

TEST(BatchValidation, ARoundTheGateRefusedIsNotWaitedFor) {
  // As ARoundWaitsUntilTheClassifierUsesTheModelOfTheRoundBefore, but round 1's model is refused:
  // its decision (frame 11) lets round 2 out as its model would have.
  auto frames = [](const std::string& refuse) {
    Learner l(std::string("initial_positives: 1, initial_negatives: 1, round_positives: 1, round_negatives: 1"), {},
              false, "  - {name: trainer, type: fixture.slow_trainer, params: {delay: 3, refuse_rounds: " + refuse +
                         "}}\n");
    std::vector<std::uint64_t> visible;
    for (std::uint64_t frame = 1; frame <= 16; ++frame) {
      Inputs in;
      if (frame == 1) in = {{"initial", batch(frame, {1, -1})}};
      if (frame == 6 || frame == 7) in = {{"positive", batch(frame, {1})}, {"negative", batch(frame, {-1})}};
      if (l.tick(in)) visible.push_back(frame);
    }
    return visible;
  };
  EXPECT_EQ(frames("[]"), (std::vector<std::uint64_t>{2, 7, 12}));
  EXPECT_EQ(frames("[1]"), (std::vector<std::uint64_t>{2, 7, 12}));
}

TEST(BatchValidation, AResumedRunReadsTheHeldOutSamplesBackIntoTheValidationSet) {
  testing::ScratchDir dir;
  {
    Learner l(kGated, dir.path());
    l.tick({{"initial", batch(1, {1, -1})}});
    l.tick({{"positive", track_batch(2, 4, 1, 2, 6)}, {"negative", track_batch(2, 4, -1, 1, 61)}});
    l.metrics();
  }
  Learner again(kGated, dir.path(), true);
  again.tick({{"positive", track_batch(3, 3, 1, 2, 1)}, {"negative", track_batch(3, 3, -1, 2, 1)}});
  std::shared_ptr<const TrainingSet> round1;
  for (int i = 0; i < 3 && !(round1 && round1->round == 1); ++i) round1 = again.tick();
  ASSERT_TRUE(round1);
  ASSERT_EQ(round1->round, 1u);
  EXPECT_EQ(round1->validation.positives(), 3u);
  EXPECT_EQ(round1->validation.negatives(), 2u);
  EXPECT_EQ(round1->validation.origins[2].evidence, 6.0f);
  for (const auto& o : round1->origins) EXPECT_NE(o.track, 4);
}

}  // namespace
}  // namespace pnlidar
