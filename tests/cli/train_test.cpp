// Offline training from labelled data with the built-in plugins, run as a user would:
// `simulate`, then `run pipelines/classification/samples_pcd.yaml` (sinks.samples), then
// `train`, then a pipeline that loads the model and scores it.

#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>

#include "framework/test_support.h"

namespace pnlidar::test {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = PNLIDAR_SOURCE_DIR;
const fs::path kShared = kSource / ".." / "shared" / "data";

CommandResult cli(const std::string& args) { return run_command(std::string(PNLIDAR_CLI) + " " + args); }

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in, nullptr, false);
}

bool has(const std::string& text, const std::string& needle) { return text.find(needle) != std::string::npos; }

// The CLI with PCD_DIR set to `pcd_dir` (what the shipped samples_pcd.yaml reads).
CommandResult cli_on(const fs::path& pcd_dir, const std::string& args) {
  return run_command("PCD_DIR=" + pcd_dir.string() + " " + std::string(PNLIDAR_CLI) + " " + args);
}

const std::string kSamplesPipeline = (kSource / "pipelines/classification/samples_pcd.yaml").string();

// One simulated PCD folder and its samples, made once per test process (ctest runs each test
// in its own).
class TrainCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<TempDir>();
    // atrium_stationary, not two_people_crossing: the empty hall of the latter has no
    // background cluster of human size, so no negative to train on.
    sim_ = cli("simulate atrium_stationary --frames 20 -q -o " + (*dir_ / "sim").string());
    samples_ = cli_on(*dir_ / "sim", "run " + kSamplesPipeline + " -q -o " + (*dir_ / "samples").string());
  }
  static void TearDownTestSuite() { dir_.reset(); }
  void SetUp() override {
    ASSERT_EQ(sim_.code, 0) << sim_.out;
    ASSERT_EQ(samples_.code, 0) << samples_.out;
  }

  static fs::path samples_file() { return *dir_ / "samples" / "samples.libsvm"; }

  static std::unique_ptr<TempDir> dir_;
  static CommandResult sim_, samples_;
};

std::unique_ptr<TempDir> TrainCommand::dir_;
CommandResult TrainCommand::sim_, TrainCommand::samples_;

// Scores a model on the folder it was trained from: the shipped samples pipeline plus a
// classifier that loads it and eval.classification.
nlohmann::json score(const fs::path& dir, const std::string& type, const fs::path& model) {
  const fs::path pipeline = dir / ("detect_" + type + ".yaml");
  std::ofstream(pipeline) << "schema: pnlidar.pipeline/v1\n"
                          << "extends: " << kSamplesPipeline << "\n"
                          << "stages:\n"
                          << "  - {name: classify, type: " << type
                          << ", inputs: {features: features.features}, params: {model: " << model.string() << "}}\n"
                          << "  - name: classification\n"
                          << "    type: eval.classification\n"
                          << "    inputs: {detections: classify.detections, truth: source.truth}\n"
                          << "    params: {unclustered: ignored, plot: false}\n";
  const fs::path out = dir / ("detect_" + type);
  CommandResult r = cli_on(dir / "sim", "run " + pipeline.string() + " -q -o " + out.string());
  EXPECT_EQ(r.code, 0) << r.out;
  return read_json(out / "metrics.json");
}

TEST_F(TrainCommand, TheSamplesPipelineWritesWhatTheAnnotatorChoseAndNeedsAnOutputFolder) {
  const nlohmann::json m = read_json(*dir_ / "samples" / "metrics.json");
  const auto& written = m["samples"];
  EXPECT_EQ(written["kind"], "samples_written");
  EXPECT_EQ(written["positives"], m["annotator"]["positives"]);
  EXPECT_EQ(written["negatives"], m["annotator"]["negatives"]);
  EXPECT_GT(written["positives"].get<int>(), 50);
  EXPECT_GT(written["negatives"].get<int>(), 50);
  std::ifstream in(samples_file());
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) ++lines;
  EXPECT_EQ(lines, written["rows"].get<int>());
  const nlohmann::json sidecar = read_json(samples_file().string() + ".json");
  EXPECT_EQ(sidecar["signature"], "pnlidar.features/1:f1,f2,f3,f4,f8,f9,f10");
  EXPECT_EQ(sidecar["dimension"], 71);

  CommandResult r = cli_on(*dir_ / "sim", "run " + kSamplesPipeline);
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(has(r.out, "no output folder")) << r.out;
}

// Trains `family` on the samples, checks what it says and writes, and scores its model.
void train_and_score(const fs::path& dir, const fs::path& samples_file, const std::string& family) {
  const nlohmann::json samples = read_json(dir / "samples" / "metrics.json")["samples"];
  const fs::path out = dir / ("model_" + family);
  CommandResult r = cli("train " + samples_file.string() + " --classifier " + family + " -o " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const int positives = samples["positives"], negatives = samples["negatives"];
  EXPECT_TRUE(has(r.out, std::to_string(positives + negatives) + " samples (" + std::to_string(positives) +
                             " positives, " + std::to_string(negatives) + " negatives)"))
      << r.out;
  EXPECT_TRUE(has(r.out, family == "svm" ? " support vectors" : " trees")) << r.out;
  const fs::path model = out / "models" / "classify" / "latest.json";
  EXPECT_TRUE(has(r.out, "--set classify.model=" + fs::absolute(model).string())) << r.out;
  EXPECT_TRUE(fs::exists(out / "models" / "classify" / "round_0.json"));
  EXPECT_TRUE(fs::exists(out / "run.json"));
  const nlohmann::json trained = read_json(out / "metrics.json")["classify"];
  EXPECT_EQ(trained["family"], family);
  EXPECT_EQ(trained["rounds"][0]["available_positives"], positives);
  EXPECT_EQ(read_json(model)["family"], family);

  // On the scans it was trained from: a plumbing check, not a measure of generalisation.
  const nlohmann::json scored = score(dir, "classifiers." + family, model);
  EXPECT_EQ(scored["classify"]["model_source"], "file:" + model.string());
  EXPECT_EQ(scored["classification"]["frames_without_model"], 0);
  EXPECT_GT(scored["classification"]["ap"].get<double>(), 0.5);
}

TEST_F(TrainCommand, AnSvmModelLoadsAndDetectsThePeople) { train_and_score(dir_->path(), samples_file(), "svm"); }

TEST_F(TrainCommand, ARandomTreesModelLoadsAndDetectsThePeople) {
  train_and_score(dir_->path(), samples_file(), "random_trees");
}

// A two-row sample file with its sidecar, in `dir`.
fs::path tiny_samples(const TempDir& dir, const std::string& rows = "+1 1:0.5\n-1 1:0.2\n") {
  const fs::path file = dir.write("tiny.libsvm", rows);
  dir.write("tiny.libsvm.json", R"({"signature": "x", "dimension": 1})");
  return file;
}

TEST(TrainCommandRefuses, AMissingSampleFileNamingIt) {
  TempDir tmp;
  CommandResult r = cli("train " + (tmp / "nowhere.libsvm").string() + " -o " + (tmp / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(has(r.out, "nowhere.libsvm: no such sample file")) << r.out;
}

TEST(TrainCommandRefuses, ASampleFileWithoutItsSidecar) {
  TempDir tmp;
  const fs::path lone = tmp.write("lone.libsvm", "+1 1:0.5\n-1 1:0.2\n");
  CommandResult r = cli("train " + lone.string() + " -o " + (tmp / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(has(r.out, "no sidecar " + lone.string() + ".json")) << r.out;
}

TEST(TrainCommandRefuses, ABadRowNamingItsFileAndLine) {
  TempDir tmp;
  const fs::path bad = tiny_samples(tmp, "+1 1:0.5\n-1 1:abc\n");
  CommandResult r = cli("train " + bad.string() + " -o " + (tmp / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(has(r.out, bad.string() + ":2: value 'abc' of feature 1 is not a finite number")) << r.out;
}

TEST(TrainCommandRefuses, AnUnknownClassifierNamingTheKnownOnes) {
  TempDir tmp;
  const fs::path file = tiny_samples(tmp);
  CommandResult r = cli("train " + file.string() + " --classifier svn -o " + (tmp / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(has(r.out, "no classifier 'svn'; did you mean 'svm'?")) << r.out;
  EXPECT_TRUE(has(r.out, "random_trees")) << r.out;
  r = cli("train " + file.string() + " --classifier filters.ground_z -o " + (tmp / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(has(r.out, "'filters.ground_z' is not a classifier")) << r.out;
  EXPECT_FALSE(fs::exists(tmp / "out" / "models")) << "nothing may be trained";
}

TEST(TrainCommandSets, ReachTheClassifierWithOrWithoutTheStageName) {
  TempDir tmp;
  std::string rows;
  for (int k = 0; k < 20; ++k) rows += (k % 2 ? "+1 1:" : "-1 1:") + std::to_string(k % 2 + 0.01 * k) + "\n";
  const fs::path file = tiny_samples(tmp, rows);
  const fs::path out = tmp / "out";
  CommandResult r = cli("train " + file.string() + " --set classify.C=2 --set gamma=0.5 -q -o " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out, "");  // --quiet
  const nlohmann::json model = read_json(out / "models" / "classify" / "latest.json");
  EXPECT_EQ(model["training"]["C"], 2.0);
  EXPECT_EQ(model["training"]["gamma"], 0.5);
}

TEST(TrainFromKitti, TheKittiSamplesPipelineFindsPedestrians) {
  const fs::path kitti = kShared / "kitti_object" / "training";
  if (!fs::exists(kitti)) GTEST_SKIP() << "KITTI frames not found at " << kitti << " (../shared/data is optional)";
  TempDir tmp;
  CommandResult r = run_command("KITTI_ROOT=" + kitti.string() + " " + std::string(PNLIDAR_CLI) + " run " +
                                (kSource / "pipelines/classification/samples_kitti.yaml").string() + " -q -o " +
                                tmp.path().string());
  ASSERT_EQ(r.code, 0) << r.out;
  const nlohmann::json written = read_json(tmp / "metrics.json")["samples"];
  EXPECT_GT(written["positives"].get<int>(), 0);
  EXPECT_EQ(written["negatives"], written["positives"]);  // 1:1
  EXPECT_EQ(read_json(tmp.path() / "samples.libsvm.json")["dimension"], 71);
}

}  // namespace
}  // namespace pnlidar::test
