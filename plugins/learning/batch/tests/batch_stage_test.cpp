// learning.batch as a stage: round timing and quotas with hand-made batches, the 1:1 cap and its
// carry-over, max_rounds, the sample and rounds files, the seed file, and refused mismatches. The
// published sets are read back through a probe stage that puts the resource on a stream.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "learner_harness.h"
#include "pnlidar/learning/sample_files.h"
#include "pnlidar/testing/scratch_dir.h"
#include "pnlidar/testing/stage_harness.h"

namespace pnlidar {
namespace {

TEST(BatchLearner, PublishesRoundZeroAtTheInitialQuotaThenARoundPerRoundQuota) {
  Learner l("initial_positives: 2, initial_negatives: 2, round_positives: 3, round_negatives: 3");
  EXPECT_FALSE(l.tick({{"initial", batch(10, {1, -1, 1})}}));
  EXPECT_FALSE(l.tick({{"positive", batch(11, {1})}}));
  EXPECT_FALSE(l.tick({{"negative", batch(12, {-1})}}));  // round 0 completed here ...
  auto round0 = l.tick();                                 // ... and visible from the next frame
  ASSERT_TRUE(round0);
  EXPECT_EQ(round0->round, 0u);
  EXPECT_EQ(round0->sequence, 12u);
  EXPECT_EQ(round0->signature, "test/1:a,b");
  EXPECT_EQ(round0->dimension, 2u);
  // 1:1: of the 3 positives only the 2 oldest; in arrival order.
  EXPECT_EQ(round0->labels, (std::vector<std::int8_t>{1, -1, 1, -1}));
  EXPECT_EQ(round0->values, (std::vector<float>{10, 0, 10, 1, 10, 2, 12, 0}));
  EXPECT_EQ(round0->origins[3].sequence, 12u);
  EXPECT_EQ(round0->origins[3].expert, "hand");

  // Round 1 needs 3 new of each: the waiting positive counts, so 2 more positives and 3 negatives.
  EXPECT_FALSE(l.tick({{"positive", batch(20, {1, 1})}, {"negative", batch(20, {-1, -1})}}));
  EXPECT_FALSE(l.tick());
  EXPECT_FALSE(l.tick({{"initial", batch(21, {-1})}}));
  auto round1 = l.tick();
  ASSERT_TRUE(round1);
  EXPECT_EQ(round1->round, 1u);
  EXPECT_EQ(round1->sequence, 21u);
  EXPECT_EQ(round1->positives(), 5u);  // everything so far: the paper retrains from all samples
  EXPECT_EQ(round1->negatives(), 5u);

  auto m = l.metrics();
  EXPECT_EQ(m["kind"], "learning_batches");
  EXPECT_EQ(m["rounds"], nlohmann::json::parse(R"([
      {"round": 0, "sequence": 12, "positives": 2, "negatives": 2, "rows": 4,
       "arrived_positives": 3, "arrived_negatives": 2},
      {"round": 1, "sequence": 21, "positives": 5, "negatives": 5, "rows": 10,
       "arrived_positives": 5, "arrived_negatives": 5}])"));
  EXPECT_EQ(m["totals"]["initial"], nlohmann::json::parse(R"({"batches": 2, "positives": 2, "negatives": 2})"));
  EXPECT_EQ(m["totals"]["positive"]["positives"], 3);
  EXPECT_EQ(m["totals"]["negative"]["negatives"], 3);
}

// The frames at which rounds 0, 1 and 2 became visible. A slow trainer publishes each round's
// model 3 frames after it sees the set; round 2's quota is met while round 1's trains.
std::vector<std::uint64_t> round_frames(bool await_model) {
  Learner l(std::string("initial_positives: 1, initial_negatives: 1, round_positives: 1, round_negatives: 1, "
                        "await_model: ") + (await_model ? "true" : "false"),
            {}, false, "  - {name: trainer, type: fixture.slow_trainer, params: {delay: 3}}\n");
  std::vector<std::uint64_t> visible;
  for (std::uint64_t frame = 1; frame <= 16; ++frame) {
    Inputs in;
    if (frame == 1) in = {{"initial", batch(frame, {1, -1})}};
    // Round 1's quota once round 0's model is in use (visible from frame 6), round 2's at once.
    if (frame == 6 || frame == 7) in = {{"positive", batch(frame, {1})}, {"negative", batch(frame, {-1})}};
    if (auto set = l.tick(in)) visible.push_back(frame);
  }
  return visible;
}

TEST(BatchLearner, ARoundWaitsUntilTheClassifierUsesTheModelOfTheRoundBefore) {
  // Round 1 is given out at frame 6 and its model is in use from frame 11 (3 frames after the
  // trainer saw it at 7, visible a frame later): round 2, due at frame 7, waits until then.
  EXPECT_EQ(round_frames(true), (std::vector<std::uint64_t>{2, 7, 12}));
  EXPECT_EQ(round_frames(false), (std::vector<std::uint64_t>{2, 7, 8}));
}

TEST(BatchLearner, KeepsTheSurplusOfTheFullerClassForTheNextRound) {
  Learner l("initial_positives: 2, initial_negatives: 2, round_positives: 2, round_negatives: 2");
  l.tick({{"initial", batch(1, {1, 1, 1, 1, 1, 1, -1, -1})}});
  auto round0 = l.tick();
  ASSERT_TRUE(round0);
  EXPECT_EQ(round0->positives(), 2u);
  EXPECT_EQ(round0->negatives(), 2u);
  l.tick({{"negative", batch(3, {-1, -1})}});  // the 4 waiting positives are new for round 1
  auto round1 = l.tick();
  ASSERT_TRUE(round1);
  EXPECT_EQ(round1->round, 1u);
  EXPECT_EQ(round1->positives(), 4u);
  EXPECT_EQ(round1->negatives(), 4u);
  EXPECT_EQ(round1->values[6], 1.0f);  // the 4th row is the 4th positive of frame 1: [1, 3]
  EXPECT_EQ(round1->values[7], 3.0f);
  auto m = l.metrics();
  EXPECT_EQ(m["waiting"]["positives"], 2);
  EXPECT_EQ(m["waiting"]["negatives"], 0);
}

TEST(BatchLearner, StopsCollectingAfterMaxRounds) {
  Learner l("initial_positives: 1, initial_negatives: 1, round_positives: 1, round_negatives: 1, max_rounds: 2");
  int sets = 0;
  for (std::uint64_t s = 0; s < 10; ++s)
    if (l.tick({{"positive", batch(s, {1, -1})}})) ++sets;
  EXPECT_EQ(sets, 2);
  auto m = l.metrics();
  EXPECT_EQ(m["rounds"].size(), 2u);
  EXPECT_FALSE(m["collecting"].get<bool>());
  EXPECT_EQ(m["ignored"], 16);  // frames 2-9
  EXPECT_EQ(m["totals"]["positive"]["positives"], 2);
}

// Samples cut from frames outside sequence_range (the held-out scans of an evaluation) never
// reach a round, however long the rounds take to fill; the check is on the cluster's own frame,
// so a P-expert's late batch of earlier frames still counts.
TEST(BatchLearner, LearnsOnlyFromFramesInsideItsSequenceRange) {
  Learner l("initial_positives: 1, initial_negatives: 1, round_positives: 2, round_negatives: 2, "
            "sequence_range: [0, 99]");
  EXPECT_FALSE(l.tick({{"positive", batch(5, {1, -1})}}));
  ASSERT_TRUE(l.tick());  // round 0
  auto late = batch(120, {1, 1, -1, -1});
  late->origins[0].sequence = 90, late->origins[2].sequence = 95;  // cut from frames 90 and 95, given at 120
  EXPECT_FALSE(l.tick({{"positive", late}}));
  EXPECT_FALSE(l.tick({{"negative", batch(130, {1, -1, -1})}}));  // held-out frames: none of these counts
  EXPECT_FALSE(l.tick());  // 1 + 1 in the range wait: not yet round 1's 2 + 2
  EXPECT_FALSE(l.tick({{"positive", batch(50, {1, -1})}}));
  auto round1 = l.tick();
  ASSERT_TRUE(round1);
  for (const SampleOrigin& o : round1->origins) EXPECT_LE(o.sequence, 99u);
  EXPECT_EQ(round1->positives(), 3u);  // frames 5, 90 and 50
  EXPECT_EQ(round1->negatives(), 3u);  // frames 5, 95 and 50
  auto m = l.metrics();
  EXPECT_EQ(m["outside_range"], 5);
  EXPECT_EQ(m["totals"]["positive"]["positives"], 4);  // what arrived, in or out of the range
  EXPECT_EQ(m["rounds"].size(), 2u);
}

TEST(BatchLearner, RefusesASequenceRangeThatEndsBeforeItBegins) {
  const auto d = testing::StageHarness::validate("type: learning.batch\nparams: {sequence_range: [100, 50]}");
  EXPECT_NE(d.str().find("params.sequence_range"), std::string::npos) << d.str();
  EXPECT_NE(d.str().find("the last sequence, 50, is before the first, 100"), std::string::npos) << d.str();
  EXPECT_TRUE(testing::StageHarness::validate("type: learning.batch\nparams: {sequence_range: [0, -1]}").empty());
}

TEST(BatchLearner, RecordsEverySampleAndEveryRoundInItsOutputFolder) {
  testing::ScratchDir dir;
  Learner l("initial_positives: 2, initial_negatives: 2", dir.path());
  l.tick({{"initial", batch(1, {1, 1, 1, -1})}});
  // Flushed every frame: a run cut short keeps what it gathered.
  const auto file = dir / "samples/learner.libsvm";
  EXPECT_EQ(testing::read_text(file), "+1 1:1 2:0\n+1 1:1 2:1\n+1 1:1 2:2\n-1 1:1 2:3\n");
  l.tick({{"negative", batch(2, {-1})}});
  l.tick({{"positive", batch(3, {1})}});
  auto m = l.metrics();
  const auto table = sample_files::read(file);
  EXPECT_EQ(table.about.signature, "test/1:a,b");
  EXPECT_EQ(table.rows(), 6u);  // the 2 waiting positives too
  EXPECT_EQ(table.labels, (std::vector<std::int8_t>{1, 1, 1, -1, -1, 1}));
  EXPECT_EQ(table.values[10], 3.0f);
  EXPECT_EQ(nlohmann::json::parse(testing::read_text(dir / "samples/learner_rounds.json")), m["rounds"]);
  EXPECT_EQ(m["rounds"].size(), 1u);
  // Line for line, where each sample came from: the frame and input it arrived on, then its origin.
  EXPECT_EQ(testing::read_text(dir / "samples/learner.origins.csv"),
            "frame,port,sequence,cluster,track,evidence,expert\n1,initial,1,0,-1,0,hand\n1,initial,1,1,-1,0,hand\n"
            "1,initial,1,2,-1,0,hand\n1,initial,1,3,-1,0,hand\n2,negative,2,0,-1,0,hand\n3,positive,3,0,-1,0,hand\n");
}

// Writes a seed file of `positives` and `negatives` rows of dimension 2.
std::filesystem::path seed_file(const testing::ScratchDir& dir, int positives, int negatives,
                                const std::string& sidecar = R"({"signature": "test/1:a,b", "dimension": 2})") {
  std::string rows;
  for (int i = 0; i < positives + negatives; ++i)
    sample_files::append_row(rows, i < positives ? 1 : -1, std::vector<float>{float(i), 0.5f});
  dir.write("seed.libsvm.json", sidecar);
  return dir.write("seed.libsvm", rows);
}

TEST(BatchLearner, ASeedFileThatFillsRoundZeroGivesASetBeforeTheFirstFrame) {
  testing::ScratchDir dir;
  const auto file = seed_file(dir, 3, 4);
  Learner l("initial_positives: 3, initial_negatives: 3, samples: " + file.string());
  auto round0 = l.tick();  // visible in the very first frame
  ASSERT_TRUE(round0);
  EXPECT_EQ(round0->round, 0u);
  EXPECT_EQ(round0->sequence, 0u);
  EXPECT_EQ(round0->rows(), 6u);
  EXPECT_EQ(round0->origins[0].expert, "file");
  EXPECT_EQ(round0->values[2], 1.0f);
  // A batch of another feature set is refused, naming both.
  try {
    l.tick({{"positive", batch(5, {1}, "test/2:other")}});
    FAIL() << "expected a RuntimeError";
  } catch (const RuntimeError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("input 'positive' (frame 5) has features 'test/2:other' (dimension 2), but samples file " +
                       file.string() + " has 'test/1:a,b' (dimension 2)"),
              std::string::npos)
        << msg;
  }
}

TEST(BatchLearner, CountsASeedFileThatFallsShortTowardRoundZero) {
  testing::ScratchDir dir;
  Learner l("initial_positives: 3, initial_negatives: 3, samples: " + seed_file(dir, 1, 3).string());
  EXPECT_FALSE(l.tick({{"positive", batch(7, {1})}}));
  EXPECT_FALSE(l.tick({{"positive", batch(8, {1})}}));
  auto round0 = l.tick();
  ASSERT_TRUE(round0);
  EXPECT_EQ(round0->sequence, 8u);
  EXPECT_EQ(round0->positives(), 3u);
  EXPECT_EQ(l.metrics()["totals"]["file"], nlohmann::json::parse(R"({"batches": 1, "positives": 1, "negatives": 3})"));
}

std::string open_error(const std::string& yaml, testing::StageHarnessOptions options = {}) {
  try {
    testing::StageHarness h(yaml, std::move(options));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(BatchLearner, RefusesABadSidecarOrOneOfAnotherFeatureSet) {
  testing::ScratchDir dir;
  const std::string yaml = "type: learning.batch\nparams: {samples: " + (dir / "seed.libsvm").string() + "}\n";
  seed_file(dir, 2, 2, R"({"signature": "test/1:a,b", "dimension": "two"})");
  EXPECT_NE(open_error(yaml).find("params.samples = " + (dir / "seed.libsvm").string() + ": " +
                                  (dir / "seed.libsvm.json").string() + ": the sidecar needs a positive integer"),
            std::string::npos)
      << open_error(yaml);
  seed_file(dir, 2, 2, R"({"signature": "test/1:a", "dimension": 1})");  // rows of 2 in a file of dimension 1
  EXPECT_NE(open_error(yaml).find("seed.libsvm:1: feature index 2 is outside 1..1"), std::string::npos)
      << open_error(yaml);
  seed_file(dir, 2, 2);
  testing::StageHarnessOptions announced;
  announced.input_descriptions = {{"initial", {{"signature", "test/9:z"}, {"dimension", 2}}}};
  const std::string msg = open_error(yaml, announced);
  EXPECT_NE(msg.find("has features 'test/1:a,b' (dimension 2), but the announcement of input 'initial' has 'test/9:z'"),
            std::string::npos)
      << msg;
  EXPECT_NE(open_error("type: learning.batch\nparams: {samples: /no/such.libsvm}\n")
                .find("/no/such.libsvm.json: cannot open"),
            std::string::npos);
}

TEST(BatchLearner, RefusesInputsAnnouncingDifferentFeatureSets) {
  testing::StageHarnessOptions announced;
  announced.input_descriptions = {{"initial", {{"signature", "test/1:a,b"}, {"dimension", 2}}},
                                  {"negative", {{"signature", "test/1:a,b,c"}, {"dimension", 3}}}};
  EXPECT_NE(open_error("type: learning.batch\n", announced)
                .find("the announcement of input 'negative' has features 'test/1:a,b,c' (dimension 3), but the "
                      "announcement of input 'initial' has 'test/1:a,b' (dimension 2)"),
            std::string::npos);
}

TEST(BatchLearner, RefusesRowsThatCannotTrainAModel) {
  testing::StageHarness h("type: learning.batch\n");
  auto bad = batch(4, {1, 0});
  h.push("positive", bad);
  EXPECT_THROW(h.run(), RuntimeError);
  testing::StageHarness h2("type: learning.batch\n");
  auto nan = batch(4, {1});
  nan->values[1] = std::nanf("");
  h2.push("initial", nan);
  EXPECT_THROW(h2.run(), RuntimeError);
}

}  // namespace
}  // namespace pnlidar
