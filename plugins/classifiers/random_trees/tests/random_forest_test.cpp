// The random forest core: training, votes, its text form.

#include <fstream>
#include <iterator>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/forest_text.h"
#include "pnlidar/classifiers/random_forest.h"
#include "synthetic_samples.h"

namespace pnlidar::classify {
namespace {

using testing::Samples;

double accuracy(const RandomForest& f, const Samples& test) {
  std::vector<float> p(test.rows());
  f.predict(test.values, p);
  return testing::accuracy(p, test.labels);
}

TEST(RandomForest, SeparatesGaussianBlobsIn10D) {
  const Samples train = testing::gaussian_blobs(150, 150, 10, 5.0, 1);
  const Samples test = testing::gaussian_blobs(300, 300, 10, 5.0, 2);
  const RandomForest f = RandomForest::train(train.values, train.labels, 10, {});
  EXPECT_EQ(f.trees(), 100);
  EXPECT_GT(accuracy(f, test), 0.95);
}

TEST(RandomForest, ProbabilityIsTheFractionOfTreesVotingHuman) {
  const Samples train = testing::gaussian_blobs(80, 80, 4, 2.0, 3);
  ForestParams params;
  params.trees = 7;
  const RandomForest f = RandomForest::train(train.values, train.labels, 4, params);
  const Samples test = testing::gaussian_blobs(30, 30, 4, 2.0, 4);
  std::vector<float> p(test.rows());
  f.predict(test.values, p);
  bool some_between = false;
  for (float v : p) {
    // k / 7 for a whole number of trees k.
    EXPECT_NEAR(v * 7, std::round(v * 7), 1e-5) << v;
    some_between = some_between || (v > 0 && v < 1);
  }
  EXPECT_TRUE(some_between);
  // Probabilities order the classes: the positive centre scores higher than the negative.
  std::vector<float> centres = {1, 1, 1, 1, -1, -1, -1, -1};
  std::vector<float> pc(2);
  f.predict(centres, pc);
  EXPECT_GT(pc[0], 0.9f);
  EXPECT_LT(pc[1], 0.1f);
}

TEST(RandomForest, VotesExactlyAsOpenCVsGetVotes) {
  const Samples train = testing::realistic_features(300, 300, 13);
  const RandomForest f = RandomForest::train(train.values, train.labels, 71, {}, 3);
  const Samples test = testing::realistic_features(200, 200, 14);
  std::vector<float> flat(test.rows()), opencv(test.rows());
  f.predict(test.values, flat);
  f.predict_opencv(test.values, opencv);
  EXPECT_EQ(flat, opencv);
  // Rows right on the thresholds go left in both.
  std::vector<float> on(71 * 8, 0.0f);
  std::vector<float> a(8), b(8);
  for (std::size_t i = 0; i < on.size(); ++i) on[i] = train.values[i * 37 % train.values.size()];
  f.predict(on, a);
  f.predict_opencv(on, b);
  EXPECT_EQ(a, b);
  // A value OpenCV reads as missing is left to OpenCV.
  on[5] = cv::ml::TrainData::missingValue();
  f.predict(on, a);
  f.predict_opencv(on, b);
  EXPECT_EQ(a, b);
}

TEST(RandomForest, TrainingIsSeededAndTheTextFormRoundTrips) {
  const Samples train = testing::realistic_features(100, 100, 5);
  const RandomForest a = RandomForest::train(train.values, train.labels, 71, {}, 9);
  const RandomForest b = RandomForest::train(train.values, train.labels, 71, {}, 9);
  const RandomForest c = RandomForest::train(train.values, train.labels, 71, {}, 10);
  EXPECT_EQ(a.to_text(), b.to_text());
  EXPECT_NE(a.to_text(), c.to_text());
  const RandomForest back = RandomForest::from_text(a.to_text(), 71);
  const Samples test = testing::realistic_features(50, 50, 6);
  std::vector<float> pa(test.rows()), pb(test.rows());
  a.predict(test.values, pa);
  back.predict(test.values, pb);
  EXPECT_EQ(pa, pb);
  EXPECT_EQ(back.trees(), a.trees());
}

TEST(RandomForest, ParametersReachOpenCV) {
  const Samples train = testing::gaussian_blobs(40, 40, 9, 2.0, 7);
  ForestParams params;
  params.trees = 5;
  params.max_depth = 3;
  params.min_sample_count = 4;
  params.active_vars = 2;
  const RandomForest f = RandomForest::train(train.values, train.labels, 9, params);
  EXPECT_EQ(f.trees(), 5);
  EXPECT_EQ(f.opencv().getMaxDepth(), 3);
  EXPECT_EQ(f.opencv().getMinSampleCount(), 4);
  EXPECT_EQ(f.opencv().getActiveVarCount(), 2);
}

TEST(RandomForest, RefusesBadInput) {
  const Samples train = testing::gaussian_blobs(10, 10, 3, 2.0, 8);
  std::vector<std::int8_t> one_class(train.rows(), 1);
  EXPECT_THROW(RandomForest::train(train.values, one_class, 3, {}), std::invalid_argument);
  EXPECT_THROW(RandomForest::train(train.values, train.labels, 4, {}), std::invalid_argument);
  const RandomForest f = RandomForest::train(train.values, train.labels, 3, {});
  EXPECT_THROW(RandomForest::from_text(f.to_text(), 4), std::invalid_argument);
  EXPECT_THROW(RandomForest::from_text("%YAML:1.0\nnot: a forest\n", 3), std::invalid_argument);
  EXPECT_THROW(RandomForest::from_text("{{{", 3), std::invalid_argument);
}

// Found by fuzzing: OpenCV reads this forest (a node's depth edited) into trees whose child
// indices are -1, which flatten() followed before anything checked them. The fuzzer's edit,
// "depth:           depth: 1", is no longer of the form OpenCV writes and stops at the text
// check; a depth that is a word is of that form, and the structure check refuses it.
TEST(RandomForest, RefusesAForestWhoseTreesLinkOutsideTheirNodes) {
  std::ifstream in(PNLIDAR_FUZZ_REGRESSIONS_DIR "/model_json/forest_node_index_out_of_range.json");
  ASSERT_TRUE(in) << "missing fuzz regression input";
  const auto model = nlohmann::json::parse(std::string(std::istreambuf_iterator<char>(in), {}));
  std::string text = model.at("random_trees").at("opencv_yaml").get<std::string>();
  const std::size_t dimension = model.at("dimension").get<std::size_t>();
  EXPECT_THROW((void)RandomForest::from_text(text, dimension), std::invalid_argument);
  const std::string edit = "depth:           depth: 1";
  const std::size_t at = text.find(edit);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, edit.size(), "depth: x");
  try {
    (void)RandomForest::from_text(text, dimension);
    FAIL() << "the forest was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("random trees: a tree links to node -1"), std::string::npos) << e.what();
  }
}

// Found by the plain fuzz driver under TSan, confirmed with valgrind: Debian's OpenCV 4.6
// reads one byte before its buffer on an empty mapping key. Only the YAML OpenCV's writer
// emits reaches its reader; everything this class writes is of that form.
TEST(RandomForest, OnlyYamlOfTheFormOpenCvWritesReachesOpenCv) {
  const Samples train = testing::gaussian_blobs(10, 10, 3, 2.0, 8);
  const RandomForest f = RandomForest::train(train.values, train.labels, 3, {});
  EXPECT_NO_THROW(check_forest_text(f.to_text()));
  const auto refusal = [](const std::string& text) {
    try {
      check_forest_text(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(refusal("%YAML:1.0\n---\nopencv_ml_rtrees:\n   format: 3\n   : 1\n"),
            "random trees: line 5 of the forest text has an unexpected ':' (not a forest as OpenCV writes it)");
  EXPECT_NE(refusal("%YAML:1.0\n---\na:\n   - { var:1, :2 }\n").find("line 4"), std::string::npos);
  EXPECT_NE(refusal("%YAML:1.0\n---\na: \"quoted\"\n").find("line 3"), std::string::npos);
  EXPECT_NE(refusal("%YAML:1.0\na: 1\n").find("line 2 of the forest text is not '---'"), std::string::npos);
  EXPECT_EQ(refusal("%YAML:1.0\n---\na: [ 1, -2.5e-01,\n     3 ]\nb:\n   -\n      c: -1.\n   - { d:1, e:[ 1 ] }\n"),
            "(accepted)");

  // Found by libFuzzer: a forest of format 1 (OpenCV 2's) made OpenCV 4.6 dereference null.
  std::ifstream old_format(PNLIDAR_FUZZ_REGRESSIONS_DIR "/model_json/forest_format_1.json");
  ASSERT_TRUE(old_format) << "missing fuzz regression input";
  const auto format_1 = nlohmann::json::parse(std::string(std::istreambuf_iterator<char>(old_format), {}));
  try {
    (void)RandomForest::from_text(format_1.at("random_trees").at("opencv_yaml").get<std::string>(), 14);
    FAIL() << "the forest was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the forest is of format 1; only format 3"), std::string::npos) << e.what();
  }

  std::ifstream in(PNLIDAR_FUZZ_REGRESSIONS_DIR "/model_json/forest_yaml_empty_key.json");
  ASSERT_TRUE(in) << "missing fuzz regression input";
  const auto model = nlohmann::json::parse(std::string(std::istreambuf_iterator<char>(in), {}));
  EXPECT_THROW((void)RandomForest::from_text(model.at("random_trees").at("opencv_yaml").get<std::string>(), 10),
               std::invalid_argument);
}

}  // namespace
}  // namespace pnlidar::classify
