#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>

#include "pnlidar/testing/scratch_dir.h"
#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/detections.h"
#include "pnlidar/types/ground_truth.h"

namespace pnlidar {
namespace {

// A 0.5 x 0.5 x 1.7 m box at (x, y), moved along x by `shift`.
Box3 person_box(float x, float y, float shift = 0) {
  return {{x - 0.25f + shift, y - 0.25f, -0.8f}, {x + 0.25f + shift, y + 0.25f, 0.9f}};
}

struct Verdict {
  Box3 box;
  float p;
};

std::shared_ptr<Detections> detections(std::uint64_t seq, const std::vector<Verdict>& verdicts,
                                       std::int64_t round = 3) {
  auto clusters = std::make_shared<ClusterList>();
  clusters->header.sequence = seq;
  auto d = std::make_shared<Detections>();
  d->header.sequence = seq;
  d->threshold = 0.65f;
  d->classifier = "test";
  d->model_round = round;
  for (const Verdict& v : verdicts) {
    clusters->offsets.push_back(0);
    clusters->boxes.push_back(v.box);
    clusters->centroids.push_back({(v.box.min[0] + v.box.max[0]) / 2, (v.box.min[1] + v.box.max[1]) / 2, 0});
    d->probability.push_back(round >= 0 ? v.p : std::nanf(""));
    d->human.push_back(round >= 0 && v.p > d->threshold);
  }
  d->clusters = clusters;
  return d;
}

ObjectTruth object(const std::string& cls, float x, float y, int visibility = 0, std::uint32_t points = 40) {
  ObjectTruth o;
  o.cls = cls;
  o.box = person_box(x, y);
  o.centroid = {x, y, 0};
  o.visibility = visibility;
  o.point_count = points;
  return o;
}

std::shared_ptr<GroundTruth> truth(std::uint64_t seq, std::vector<ObjectTruth> objects) {
  auto t = std::make_shared<GroundTruth>();
  t->header.sequence = seq;
  t->objects = std::move(objects);
  return t;
}

// Scan 10: people A (4, 0) and B (6, 2), a group, a person not seen (visibility 2), one of 3
// points and a car. Ranked, not counting what is ignored: .9 on A (TP), .6 a second box on A
// (FP), .5 on B (TP), .4 on the car (FP). Scan 11: people C (3, -3), D (8, 4); .8 background
// (FP), .7 on C (TP); D is never reached. So TP .9, FP .8, TP .7, FP .6, TP .5, FP .4 with 4
// people: AP = 17/30. Above the threshold .65: .9 (TP), .8 (FP), .7 (TP), and .95 and .85 on
// ignored objects.
void push_two_scans(testing::StageHarness& h) {
  h.push("detections", detections(10, {{person_box(4, 0, 0.05f), 0.6f}, {person_box(4, 0), 0.9f},
                                       {person_box(6, 2, 0.1f), 0.5f}, {person_box(10, -5), 0.95f},
                                       {person_box(2, 7), 0.85f}, {person_box(5, -6), 0.4f}}));
  h.push("truth", truth(10, {object("pedestrian", 4, 0), object("pedestrian", 6, 2), object("group", 10, -5),
                             object("pedestrian", 9, 9, /*visibility=*/2), object("pedestrian", 2, 7, 0, /*points=*/3),
                             object("car", 5, -6)}));
  h.run();
  h.push("detections", detections(11, {{person_box(5, 5), 0.8f}, {person_box(3, -3), 0.7f}}));
  h.push("truth", truth(11, {object("pedestrian", 3, -3), object("pedestrian", 8, 4)}));
  h.run();
}

TEST(ClassificationEvaluator, CountsAndApOverTwoScans) {
  testing::StageHarness h("type: eval.classification");
  push_two_scans(h);
  nlohmann::json m = h.metrics()["stage"];
  EXPECT_EQ(m["kind"], "classification");
  EXPECT_EQ(m["frames"], 2);
  EXPECT_EQ(m["humans"], 4);
  EXPECT_EQ(m["tp"], 2);
  EXPECT_EQ(m["fp"], 1);
  EXPECT_EQ(m["fn"], 2);
  EXPECT_EQ(m["fn_unclustered"], 1);
  EXPECT_NEAR(m["precision"].get<double>(), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(m["recall"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(m["f1"].get<double>(), 4.0 / 7.0, 1e-12);
  EXPECT_NEAR(m["ap"].get<double>(), 17.0 / 30.0, 1e-9);
  EXPECT_FLOAT_EQ(m["threshold"].get<float>(), 0.65f);
  EXPECT_EQ(m["candidates"], 8);
  EXPECT_EQ(m["ignored_candidates"], 2);
  EXPECT_EQ(m["ignored_objects"], 3);  // the group, the unseen person, the 3-point person
  EXPECT_EQ(m["frames_without_model"], 0);
  // Everyone is within 10 m.
  EXPECT_EQ(m["bands"]["0-10"]["humans"], 4);
  EXPECT_NEAR(m["bands"]["0-10"]["ap"].get<double>(), 17.0 / 30.0, 1e-9);
  EXPECT_EQ(m["bands"]["10-20"]["humans"], 0);
  EXPECT_TRUE(m["bands"]["10-20"]["ap"].is_null());
  EXPECT_TRUE(m["bands"]["20+"]["precision"].is_null());
}

TEST(ClassificationEvaluator, ParametersChangeWhatIsScored) {
  // The 3-point person becomes scored, and found (.85 > .65); the group becomes a plain object,
  // so the box on it is a false positive.
  testing::StageHarness h("{type: eval.classification, params: {min_points: 1, ignore_classes: []}}");
  push_two_scans(h);
  nlohmann::json m = h.metrics()["stage"];
  EXPECT_EQ(m["humans"], 5);
  EXPECT_EQ(m["tp"], 3);
  EXPECT_EQ(m["fp"], 2);
  EXPECT_EQ(m["ignored_candidates"], 0);
}

TEST(ClassificationEvaluator, ScoresOnlyTheSequenceRange) {
  testing::StageHarness h("{type: eval.classification, params: {sequence_range: [11, -1]}}");
  push_two_scans(h);
  nlohmann::json m = h.metrics()["stage"];
  EXPECT_EQ(m["frames"], 1);
  EXPECT_EQ(m["frames_outside_sequence_range"], 1);
  EXPECT_EQ(m["humans"], 2);
  EXPECT_EQ(m["tp"], 1);
  EXPECT_EQ(m["fp"], 1);
  // FP .8 then TP .7 with 2 people: interpolated precision .5 over recall .5.
  EXPECT_NEAR(m["ap"].get<double>(), 0.25, 1e-12);
}

TEST(ClassificationEvaluator, FramesWithoutAModelAreSkippedOrScoredAsUnscored) {
  for (bool require : {true, false}) {
    testing::StageHarness h(std::string("{type: eval.classification, params: {require_model: ") +
                            (require ? "true" : "false") + "}}");
    h.push("detections", detections(5, {{person_box(4, 0), 0.9f}}, /*round=*/-1));
    h.push("truth", truth(5, {object("pedestrian", 4, 0)}));
    h.run();
    nlohmann::json m = h.metrics()["stage"];
    EXPECT_EQ(m["frames_without_model"], 1);
    EXPECT_EQ(m["frames"], require ? 0 : 1);
    EXPECT_EQ(m["humans"], require ? 0 : 1);
    EXPECT_EQ(m["unscored_candidates"], require ? 0 : 1);
    EXPECT_EQ(m["fn"], require ? 0 : 1);
    EXPECT_EQ(m["fn_unclustered"], 0);
  }
}

TEST(ClassificationEvaluator, WritesThePrCurveAsCsvAndPng) {
  testing::ScratchDir dir;
  {
    testing::StageHarness h("{name: cls, type: eval.classification}", testing::StageHarnessOptions{{}, dir.path(), {}});
    push_two_scans(h);
    h.close();
  }
  const std::string csv = testing::read_text(dir / "cls_pr.csv");
  EXPECT_EQ(csv.rfind("recall,precision,threshold\n", 0), 0u);
  EXPECT_NE(csv.find("0.250000,1.000000,0.9\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("0.750000,0.600000,0.5\n"), std::string::npos) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 7);  // header + 6 distinct scores
  cv::Mat png = cv::imread((dir / "cls_pr.png").string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(png.empty());
  EXPECT_EQ(png.cols, 720);
  EXPECT_EQ(png.rows, 560);
}

TEST(ClassificationEvaluator, PlotFalseWritesOnlyTheCsv) {
  testing::ScratchDir dir;
  {
    testing::StageHarness h("{name: cls, type: eval.classification, params: {plot: false}}",
                            testing::StageHarnessOptions{{}, dir.path(), {}});
    push_two_scans(h);
    h.close();
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "cls_pr.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "cls_pr.png"));
}

TEST(ClassificationEvaluator, RefusesTruthOfAnotherScanAndMalformedDetections) {
  {
    testing::StageHarness h("type: eval.classification");
    h.push("detections", detections(5, {{person_box(4, 0), 0.9f}}));
    h.push("truth", truth(6, {}));
    EXPECT_THROW(h.run(), RuntimeError);
  }
  {
    testing::StageHarness h("type: eval.classification");
    auto d = detections(5, {{person_box(4, 0), 0.9f}});
    d->human.clear();
    h.push("detections", d);
    h.push("truth", truth(5, {}));
    EXPECT_THROW(h.run(), RuntimeError);
  }
}

TEST(ClassificationEvaluator, ValidatesParametersTogether) {
  EXPECT_FALSE(testing::StageHarness::validate("{type: eval.classification, params: {range: [10, 5]}}").empty());
  EXPECT_FALSE(testing::StageHarness::validate("{type: eval.classification, params: {band_edges: [20, 10]}}").empty());
  EXPECT_FALSE(testing::StageHarness::validate("{type: eval.classification, params: {sequence_range: [8, 3]}}").empty());
  EXPECT_FALSE(testing::StageHarness::validate("{type: eval.classification, params: {ignore_classes: [pedestrian]}}").empty());
  EXPECT_FALSE(testing::StageHarness::validate("{type: eval.classification, params: {min_iou: 1.0}}").empty());
  EXPECT_TRUE(testing::StageHarness::validate("{type: eval.classification, params: {range: [0, 25]}}").empty());
}

}  // namespace
}  // namespace pnlidar
