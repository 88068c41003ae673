// learning.batch continuing a run in the same output folder (`run --resume`): the pool and the
// rounds read back, replayed frames skipped, no round given out twice, a round that fell due just
// before the stop given out at once, a write cut short repaired and learned again, and a run
// without --resume starting afresh.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "learner_harness.h"
#include "pnlidar/learning/sample_files.h"
#include "pnlidar/testing/scratch_dir.h"

namespace pnlidar {
namespace {

using testing::read_text;
using testing::ScratchDir;

const std::string kRules = "initial_positives: 2, initial_negatives: 2, round_positives: 3, round_negatives: 3";

// Frames 1-3 of the first run: round 0 at frame 2, two positives waiting after frame 3.
const std::vector<Inputs> kFirstRun = {
    {{"initial", batch(1, {1, -1, 1})}}, {{"negative", batch(2, {-1})}}, {{"positive", batch(3, {1, 1})}}};

nlohmann::json run_first(const ScratchDir& dir) {
  Learner l(kRules, dir.path());
  for (const Inputs& in : kFirstRun) l.tick(in);
  return l.metrics();
}

std::size_t lines(const std::string& text) { return std::size_t(std::count(text.begin(), text.end(), '\n')); }

TEST(BatchLearnerResume, ContinuesThePoolAndTheRoundsAndSkipsReplayedFrames) {
  ScratchDir dir;
  run_first(dir);
  const auto samples = dir / "samples/learner.libsvm";
  const std::string first_samples = read_text(samples), first_origins = read_text(dir / "samples/learner.origins.csv");
  ASSERT_EQ(lines(first_samples), 6u);

  Learner l(kRules, dir.path(), true);
  // The last round is given out once more at open, for a classifier killed before training it.
  // The source replays frames 1-3: nothing from them is taken again, and no new round is given out.
  for (std::size_t k = 0; k < kFirstRun.size(); ++k) {
    auto set = l.tick(kFirstRun[k]);
    if (k > 0) {
      EXPECT_FALSE(set);
      continue;
    }
    ASSERT_TRUE(set);
    EXPECT_EQ(set->round, 0u);
  }
  // Frame 4 brings the 3 new of each class round 1 needs (the 2 waiting positives count).
  EXPECT_FALSE(l.tick({{"positive", batch(4, {1, -1, -1, -1})}}));
  auto round1 = l.tick();
  ASSERT_TRUE(round1);
  EXPECT_EQ(round1->round, 1u);  // numbering continues: round 0 is not given out again
  EXPECT_EQ(round1->sequence, 4u);
  EXPECT_EQ(round1->positives(), 5u);
  EXPECT_EQ(round1->negatives(), 5u);
  EXPECT_EQ(round1->values[0], 1.0f);  // the first run's first sample comes first
  EXPECT_EQ(round1->origins[0].expert, "hand");
  EXPECT_EQ(round1->origins[0].sequence, 1u);

  const auto m = l.metrics();
  EXPECT_EQ(m["skipped_replayed"], 6);
  EXPECT_EQ(m["resumed"], nlohmann::json::parse(R"({"samples": 6, "rounds": 1, "after_frame": 3})"));
  EXPECT_EQ(m["rounds"].size(), 2u);
  EXPECT_EQ(m["rounds"][0]["sequence"], 2);
  EXPECT_EQ(m["totals"]["initial"], nlohmann::json::parse(R"({"batches": 1, "positives": 2, "negatives": 1})"));
  EXPECT_EQ(m["totals"]["positive"], nlohmann::json::parse(R"({"batches": 2, "positives": 3, "negatives": 3})"));
  // The files were appended to: the first run's lines, then only the new ones.
  const std::string all_samples = read_text(samples), all_origins = read_text(dir / "samples/learner.origins.csv");
  EXPECT_EQ(all_samples.substr(0, first_samples.size()), first_samples);
  EXPECT_EQ(all_origins.substr(0, first_origins.size()), first_origins);
  EXPECT_EQ(lines(all_samples), 10u);
  EXPECT_EQ(lines(all_origins), 11u);
  EXPECT_EQ(nlohmann::json::parse(read_text(dir / "samples/learner_rounds.json")), m["rounds"]);
  EXPECT_EQ(sample_files::read(samples).rows(), 10u);
}

// The rows of a set as (frame, cluster) pairs.
std::vector<std::pair<std::uint64_t, std::int32_t>> origins_of(const TrainingSet& set) {
  std::vector<std::pair<std::uint64_t, std::int32_t>> out;
  for (const SampleOrigin& o : set.origins) out.emplace_back(o.sequence, o.cluster);
  return out;
}

TEST(BatchLearnerResume, ASpreadRoundIsTheSameSetAfterAResume) {
  const std::string rules = kRules + ", round_pick: spread";
  // Round 0 at frame 2; then a burst of 8 positives and 3 negatives make round 1 at frame 4.
  const std::vector<Inputs> frames = {{{"initial", batch(1, {1, -1, 1})}},
                                      {{"negative", batch(2, {-1})}},
                                      {{"positive", batch(3, {1, 1, 1, 1, 1, 1, 1, 1})}},
                                      {{"negative", batch(4, {-1, -1, -1})}}};
  ScratchDir alone, cut;
  std::shared_ptr<const TrainingSet> uninterrupted;
  {
    Learner l(rules, alone.path());
    for (const Inputs& in : frames) l.tick(in);
    uninterrupted = l.tick();
  }
  ASSERT_TRUE(uninterrupted);
  EXPECT_EQ(uninterrupted->round, 1u);
  // Round 1's 3 new positives are spread over frame 3's eight (clusters 1, 4 and 6), not its
  // first three.
  const auto rows = origins_of(*uninterrupted);
  std::vector<std::int32_t> from_frame3;
  for (const auto& [frame, cluster] : rows)
    if (frame == 3) from_frame3.push_back(cluster);
  EXPECT_EQ(from_frame3, (std::vector<std::int32_t>{1, 4, 6}));
  {
    Learner l(rules, cut.path());
    for (const Inputs& in : frames) l.tick(in);
    l.tick();
  }
  Learner resumed(rules, cut.path(), true);
  auto again = resumed.tick(frames[0]);  // the last round is given out once more at open
  ASSERT_TRUE(again);
  EXPECT_EQ(again->round, 1u);
  EXPECT_EQ(origins_of(*again), rows);
}

TEST(BatchLearnerResume, GivesOutARoundThatFellDueJustBeforeTheStop) {
  ScratchDir dir;
  run_first(dir);
  // As if killed after frame 2's samples were flushed but before its round was recorded.
  dir.write("samples/learner_rounds.json", "[]\n");
  Learner l(kRules, dir.path(), true);
  auto round0 = l.tick();  // given out at open: visible in the first frame
  ASSERT_TRUE(round0);
  EXPECT_EQ(round0->round, 0u);
  EXPECT_EQ(round0->rows(), 4u);
  EXPECT_EQ(l.metrics()["rounds"].size(), 1u);
}

TEST(BatchLearnerResume, RepairsAWriteCutShortAndLearnsThatFrameAgain) {
  ScratchDir dir;
  run_first(dir);
  const auto origins = dir / "samples/learner.origins.csv";
  const std::string whole_samples = read_text(dir / "samples/learner.libsvm"), whole_origins = read_text(origins);
  // Killed while writing frame 3's origins: its second line is cut short.
  dir.write("samples/learner.origins.csv", whole_origins.substr(0, whole_origins.size() - 4));
  Learner l(kRules, dir.path(), true);
  l.tick(kFirstRun[0]);
  l.tick(kFirstRun[1]);
  l.tick(kFirstRun[2]);  // frame 3 was dropped whole at open, so its replay is taken
  const auto m = l.metrics();
  EXPECT_EQ(m["resumed"]["samples"], 4);
  EXPECT_EQ(m["resumed"]["after_frame"], 2);
  EXPECT_EQ(m["skipped_replayed"], 4);
  // Nothing lost and nothing twice: the files are what the first run would have left.
  EXPECT_EQ(read_text(dir / "samples/learner.libsvm"), whole_samples);
  EXPECT_EQ(read_text(origins), whole_origins);
}

TEST(BatchLearnerResume, KeepsTheSeedFileRowsOnceAndSkipsNoFrameForThem) {
  ScratchDir dir;
  std::string rows;
  sample_files::append_row(rows, 1, std::vector<float>{7, 7});
  sample_files::append_row(rows, -1, std::vector<float>{8, 8});
  dir.write("seed.libsvm.json", R"({"signature": "test/1:a,b", "dimension": 2})");
  const std::string params = kRules + ", samples: " + dir.write("seed.libsvm", rows).string();
  {
    Learner l(params, dir.path() / "out", true);  // nothing to resume yet: starts afresh
    l.tick();
    l.metrics();
  }
  Learner l(params, dir.path() / "out", true);
  l.tick({{"initial", batch(0, {1})}});  // not a replay: the seed rows came from no frame
  const auto m = l.metrics();
  EXPECT_EQ(m["skipped_replayed"], 0);
  EXPECT_EQ(m["resumed"]["samples"], 2);
  EXPECT_TRUE(m["resumed"]["after_frame"].is_null());
  EXPECT_EQ(m["totals"]["file"], nlohmann::json::parse(R"({"batches": 1, "positives": 1, "negatives": 1})"));
  const auto table = sample_files::read(dir / "out/samples/learner.libsvm");
  EXPECT_EQ(table.labels, (std::vector<std::int8_t>{1, -1, 1}));
  EXPECT_EQ(table.values[0], 7.0f);
}

TEST(BatchLearnerResume, ARunWithoutResumeStartsAfresh) {
  ScratchDir dir;
  run_first(dir);
  Learner l(kRules, dir.path());
  l.tick({{"positive", batch(1, {1})}});
  const auto m = l.metrics();
  EXPECT_TRUE(m["resumed"].is_null());
  EXPECT_EQ(read_text(dir / "samples/learner.libsvm"), "+1 1:1 2:0\n");
  EXPECT_EQ(read_text(dir / "samples/learner.origins.csv"),
            "frame,port,sequence,cluster,track,evidence,expert\n1,positive,1,0,-1,0,hand\n");
  EXPECT_EQ(read_text(dir / "samples/learner_rounds.json"), "[]\n");
}

TEST(BatchLearnerResume, ResumingAnEmptyFolderStartsAfreshAndBadRoundsAreRefused) {
  ScratchDir dir;
  {
    Learner l(kRules, dir.path(), true);
    l.tick(kFirstRun[0]);
    EXPECT_EQ(l.metrics()["skipped_replayed"], 0);
  }
  EXPECT_EQ(sample_files::read(dir / "samples/learner.libsvm").rows(), 3u);
  // A rounds file that used more samples than were recorded cannot be continued.
  dir.write("samples/learner_rounds.json",
            R"([{"round": 0, "sequence": 1, "positives": 9, "negatives": 9, "rows": 18}])");
  const auto open_error = [&] {
    Learner l(kRules, dir.path(), true);
    try {
      l.executor->open();
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("(opened)");
  };
  EXPECT_NE(open_error().find((dir / "samples/learner_rounds.json").string() + " does not fit " +
                              (dir / "samples/learner.libsvm").string() + ": the last round used 9 samples"),
            std::string::npos)
      << open_error();
  // Every field of a round is checked when the file is read, naming the file and the entry
  // (a missing sequence once surfaced later as a JSON library error naming nothing).
  dir.write("samples/learner_rounds.json", R"([{"round": 0, "positives": 1, "negatives": 1, "rows": 2}])");
  EXPECT_NE(open_error().find((dir / "samples/learner_rounds.json").string() +
                              ": entry 0 has no unsigned integer 'sequence'"),
            std::string::npos)
      << open_error();
}

}  // namespace
}  // namespace pnlidar
