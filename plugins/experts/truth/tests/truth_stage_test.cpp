// experts.truth as a stage: exact labels on hand-made boxes, the 1:1 stream, the uniform sample
// (exactly N, spread over the range, emitted once at the range's last frame), seeds, errors; and
// behind the real simulator with its announced segments.

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "pnlidar/executor.h"
#include "pnlidar/pipeline.h"
#include "pnlidar/registry.h"
#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/features.h"
#include "pnlidar/types/ground_truth.h"
#include "pnlidar/types/samples.h"

namespace pnlidar {
namespace {

Box3 box(float x0, float y0, float z0, float x1, float y1, float z1) { return {{x0, y0, z0}, {x1, y1, z1}}; }
Box3 at(float x, float y) { return box(x, y, -0.8f, x + 0.5f, y + 0.5f, 1.0f); }  // a person-sized box

struct Frame {
  std::shared_ptr<FeatureMatrix> features = std::make_shared<FeatureMatrix>();
  std::shared_ptr<GroundTruth> truth = std::make_shared<GroundTruth>();
};

// Clusters with the given boxes and point counts; row k of the features is [k, 10 k + sequence].
Frame frame(std::uint64_t sequence, const std::vector<Box3>& boxes, std::vector<std::uint32_t> points = {}) {
  Frame f;
  auto clusters = std::make_shared<ClusterList>();
  clusters->header.sequence = sequence;
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    std::uint32_t n = points.empty() ? 10 : points[k];
    for (std::uint32_t i = 0; i < n; ++i) clusters->indices.push_back(0);
    clusters->offsets.push_back(std::uint32_t(clusters->indices.size()));
    clusters->boxes.push_back(boxes[k]);
    clusters->centroids.push_back({0, 0, 0});
  }
  f.features->header.sequence = sequence;
  f.features->clusters = clusters;
  f.features->signature = "test/1:a,b";
  f.features->dimension = 2;
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    f.features->values.push_back(float(k));
    f.features->values.push_back(float(10 * k + sequence));
  }
  f.truth->header.sequence = sequence;
  return f;
}

ObjectTruth object(const std::string& cls, Box3 b, int visibility = 0) {
  ObjectTruth o;
  o.cls = cls;
  o.box = b;
  o.visibility = visibility;
  return o;
}

std::shared_ptr<const SampleBatch> feed(testing::StageHarness& h, const Frame& f) {
  h.push("features", f.features);
  h.push("truth", f.truth);
  h.run();
  return h.output<SampleBatch>("samples");
}

std::string stage(const std::string& params, const std::string& name = "annotator") {
  return "name: " + name + "\ntype: experts.truth\nparams: {" + params + "}\n";
}

// Frame `seq` of a steady scene: 2 people (clusters 0, 1) and 4 background clusters (2 to 5).
Frame steady(std::uint64_t seq) {
  Frame f = frame(seq, {at(2, 0), at(4, 0), at(10, 10), at(12, 10), at(14, 10), at(16, 10)});
  f.truth->objects = {object("pedestrian", at(2, 0)), object("pedestrian", at(4, 0))};
  return f;
}

TEST(TruthExpert, LabelsHandMadeClustersExactly) {
  testing::StageHarness h(stage(""));
  // 0 a visible person, 1 half of a person (IoU 1/3: unused), 2 background, 3 a trolley (not a
  // class: unused), 4 a hidden person (unused), 5 a person of 2 points (too small), 6 a
  // partially visible person, 7 a second background cluster.
  Frame f = frame(
      7,
      {at(2, 0), box(4, 0, -0.8f, 4.25f, 0.5f, 1.0f), at(10, 10), at(6, 0), at(8, 0), at(3, 3), at(5, 5), at(20, 20)},
      {10, 10, 10, 10, 10, 2, 10, 10});
  f.truth->objects = {object("pedestrian", at(2, 0)), object("pedestrian", box(4, 0, -0.8f, 4.5f, 0.75f, 1.0f)),
                      object("trolley", at(6, 0)),    object("pedestrian", at(8, 0), 2),
                      object("pedestrian", at(3, 3)), object("pedestrian", at(5, 5), 1)};
  auto batch = feed(h, f);
  ASSERT_TRUE(batch);
  EXPECT_EQ(batch->signature, "test/1:a,b");
  EXPECT_EQ(batch->dimension, 2u);
  EXPECT_EQ(batch->header.sequence, 7u);
  ASSERT_EQ(batch->rows(), 4u);  // 2 positives, then 2 negatives to match
  EXPECT_EQ(batch->labels, (std::vector<std::int8_t>{1, 1, -1, -1}));
  std::vector<std::int32_t> clusters;
  for (const auto& o : batch->origins) {
    clusters.push_back(o.cluster);
    EXPECT_EQ(o.sequence, 7u);
    EXPECT_EQ(o.track, -1);
    EXPECT_EQ(o.expert, "truth");
  }
  EXPECT_EQ(clusters, (std::vector<std::int32_t>{0, 6, 2, 7}));
  EXPECT_EQ(batch->row(1)[0], 6.0f);  // the row of cluster 6 travels with its label
  EXPECT_EQ(batch->row(1)[1], 67.0f);
  auto m = h.metrics()["annotator"];
  EXPECT_EQ(m["kind"], "samples");
  EXPECT_EQ(m["eligible_positives"], 2);
  EXPECT_EQ(m["eligible_negatives"], 2);
}

TEST(TruthExpert, TakesItsPositiveClassesFromTheParameter) {
  testing::StageHarness h(stage("classes: [pedestrian, trolley]"));
  Frame f = frame(0, {at(6, 0), at(10, 10)});
  f.truth->objects = {object("trolley", at(6, 0))};
  auto batch = feed(h, f);
  ASSERT_TRUE(batch);
  EXPECT_EQ(batch->labels, (std::vector<std::int8_t>{1, -1}));
}

TEST(TruthExpert, StreamsOneNegativePerPositiveAndCarriesTheShortfall) {
  testing::StageHarness h(stage(""));
  // Frame 0: two people and no background; frame 1: background only.
  Frame crowded = frame(0, {at(2, 0), at(4, 0)});
  crowded.truth->objects = {object("pedestrian", at(2, 0)), object("pedestrian", at(4, 0))};
  auto first = feed(h, crowded);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->positives(), 2u);
  EXPECT_EQ(first->negatives(), 0u);
  auto second = feed(h, frame(1, {at(10, 10), at(12, 10), at(14, 10)}));
  ASSERT_TRUE(second);
  EXPECT_EQ(second->positives(), 0u);
  EXPECT_EQ(second->negatives(), 2u);
  EXPECT_FALSE(feed(h, frame(2, {at(10, 10), at(12, 10)})));  // nothing owed: no batch
  std::size_t pos = 0, neg = 0;
  for (std::uint64_t s = 3; s < 40; ++s) {
    auto b = feed(h, steady(s));
    ASSERT_TRUE(b);
    ASSERT_EQ(b->positives(), 2u);
    ASSERT_EQ(b->negatives(), 2u);
    pos += b->positives(), neg += b->negatives();
  }
  auto m = h.metrics()["annotator"];
  EXPECT_EQ(m["positives"], 2 + pos);
  EXPECT_EQ(m["negatives"], 2 + neg);
}

TEST(TruthExpert, StopsStreamingAtTheTotals) {
  testing::StageHarness h(stage("positives: 5, negatives: 5"));
  std::size_t pos = 0, neg = 0;
  for (std::uint64_t s = 0; s < 10; ++s)
    if (auto b = feed(h, steady(s))) pos += b->positives(), neg += b->negatives();
  EXPECT_EQ(pos, 5u);
  EXPECT_EQ(neg, 5u);
}

TEST(TruthExpert, LabelsOnlyFramesInsideTheSequenceRange) {
  testing::StageHarness h(stage("sequence_range: [5, 7]"));
  std::vector<std::uint64_t> seen;
  for (std::uint64_t s = 0; s < 10; ++s)
    if (auto b = feed(h, steady(s))) seen.push_back(b->header.sequence);
  EXPECT_EQ(seen, (std::vector<std::uint64_t>{5, 6, 7}));
  EXPECT_EQ(h.metrics()["annotator"]["frames"], 3);
}

// Runs frames 0..49 of the steady scene through a uniform sampler; returns the one batch and the
// sequence of the frame that emitted it.
std::pair<std::shared_ptr<const SampleBatch>, std::uint64_t> uniform_run(const std::string& name = "annotator") {
  testing::StageHarness h(stage("mode: uniform, positives: 10, negatives: 12, sequence_range: [0, 39]", name));
  std::shared_ptr<const SampleBatch> batch;
  std::uint64_t when = 0;
  int batches = 0;
  for (std::uint64_t s = 0; s < 50; ++s)
    if (auto b = feed(h, steady(s))) batch = b, when = s, ++batches;
  EXPECT_EQ(batches, 1);
  return {batch, when};
}

TEST(TruthExpert, UniformModeEmitsExactlyNSpreadOverTheRangeOnceAtItsEnd) {
  auto [batch, when] = uniform_run();
  ASSERT_TRUE(batch);
  EXPECT_EQ(when, 39u);  // the range's last frame, not the first one past it
  EXPECT_EQ(batch->header.sequence, 39u);
  EXPECT_EQ(batch->positives(), 10u);
  EXPECT_EQ(batch->negatives(), 12u);
  // 80 eligible positives and 160 negatives came from frames 0-39: the sample holds rows from
  // both halves of the range, and its mean frame is near the middle (19.5).
  for (int label : {1, -1}) {
    double sum = 0, n = 0;
    std::uint64_t lo = 99, hi = 0;
    for (std::size_t k = 0; k < batch->rows(); ++k) {
      if (batch->labels[k] != label) continue;
      const auto s = batch->origins[k].sequence;
      EXPECT_LE(s, 39u);
      EXPECT_EQ(batch->row(k)[1], float(10 * batch->origins[k].cluster + std::int64_t(s)));  // its own row
      sum += double(s), ++n, lo = std::min(lo, s), hi = std::max(hi, s);
    }
    EXPECT_LT(lo, 15u);
    EXPECT_GT(hi, 25u);
    EXPECT_NEAR(sum / n, 19.5, 8.0);
  }
}

TEST(TruthExpert, UniformModeIsFixedByTheSeed) {
  auto a = uniform_run().first, b = uniform_run().first, c = uniform_run("other_name").first;
  ASSERT_TRUE(a && b && c);
  EXPECT_EQ(a->values, b->values);
  EXPECT_NE(a->values, c->values);  // another instance name, another seed
}

TEST(TruthExpert, UniformModeEmitsAtTheLastFrameTheSourceAnnouncedInTheRange) {
  testing::StageHarnessOptions options;
  // Frames 0-9, then 100-109: with the range [0, 50] the sample is due at frame 9, so it can reach
  // the learner before frame 100.
  options.input_descriptions = {{"truth", {{"segments", {{0, 10, 1}, {100, 10, 1}}}}}};
  testing::StageHarness h(stage("mode: uniform, positives: 4, negatives: 4, sequence_range: [0, 50]"), options);
  for (std::uint64_t s = 0; s < 9; ++s) EXPECT_FALSE(feed(h, steady(s))) << s;
  auto batch = feed(h, steady(9));
  ASSERT_TRUE(batch);
  EXPECT_EQ(batch->rows(), 8u);
  EXPECT_FALSE(feed(h, steady(100)));
}

TEST(TruthExpert, RefusesAUniformRangeItCannotSeeTheEndOf) {
  EXPECT_NE(testing::StageHarness::validate(stage("mode: uniform, positives: 4"))
                .str()
                .find("params.negatives = 0; uniform mode draws a fixed number"),
            std::string::npos);
  try {
    testing::StageHarness h(stage("mode: uniform, positives: 4, negatives: 4"));
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(
        std::string(e.what()).find("params.sequence_range = [0, -1]: uniform mode must know where the range ends"),
        std::string::npos)
        << e.what();
  }
  testing::StageHarnessOptions options;
  options.input_descriptions = {{"truth", {{"segments", {{0, 10, 1}}}}}};
  EXPECT_THROW(
      testing::StageHarness(stage("mode: uniform, positives: 4, negatives: 4, sequence_range: [20, 30]"), options),
      ConfigError);  // none of frames 0-9 is in the range
  EXPECT_FALSE(testing::StageHarness::validate(stage("min_iou: 0.3, negative_max_iou: 0.4")).empty());
  EXPECT_FALSE(testing::StageHarness::validate(stage("sequence_range: [9, 3]")).empty());
}

TEST(TruthExpert, RefusesFeaturesOtherThanAnnouncedAndTruthOfAnotherFrame) {
  testing::StageHarnessOptions options;
  options.input_descriptions = {{"features", {{"signature", "test/1:x"}, {"dimension", 2}}}};
  testing::StageHarness h(stage(""), options);
  try {
    feed(h, steady(0));
    FAIL() << "expected a RuntimeError";
  } catch (const RuntimeError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("features 'test/1:a,b' (dimension 2) differ from 'test/1:x' (dimension 2) of the features "
                       "input's announcement"),
              std::string::npos)
        << msg;
  }
  testing::StageHarness other(stage(""));
  Frame f = steady(3);
  f.truth->header.sequence = 4;
  EXPECT_THROW(feed(other, f), RuntimeError);
}

// Behind sources.simulator: frames 0-4 and 10-14 of the tiny room, clusters cut from its truth.
TEST(TruthExpert, SamplesTheSimulatorsPeopleAndEmitsWhereItsSegmentEnds) {
  StageRegistry registry;
  LoadOptions options;
  options.plugin_paths = {PNLIDAR_TRUTH_FIXTURE_DIR};
  ValidatedPipeline vp = load_pipeline_text(
      "schema: pnlidar.pipeline/v1\nname: t\nstages:\n"
      "  - {name: source, type: sources.simulator, params: {scenario: " +
          std::string(PNLIDAR_SCENARIO_DIR) +
          "/tiny.yaml, segments: [[0, 5, 1], [10, 5, 1]]}}\n"
          "  - {name: cut, type: fixture.truth_clusters, inputs: {cloud: source.cloud, truth: source.truth}}\n"
          "  - {name: annotator, type: experts.truth, inputs: {features: cut.features, truth: source.truth},\n"
          "     params: {mode: uniform, positives: 6, negatives: 6, sequence_range: [0, 9]}}\n",
      "t.yaml", options, registry);
  Executor ex(std::move(vp));
  std::vector<std::uint64_t> emitted_at;
  std::shared_ptr<const SampleBatch> batch;
  while (ex.tick())
    if (auto b = payload_cast<SampleBatch>(ex.stream("annotator.samples")))
      batch = b, emitted_at.push_back(b->header.sequence);
  EXPECT_EQ(emitted_at, std::vector<std::uint64_t>{4});  // the last frame of the range the source renders
  ASSERT_TRUE(batch);
  EXPECT_EQ(batch->signature, "fixture/1:points,range");
  EXPECT_EQ(batch->positives(), 6u);  // three people a frame, each its own cluster (IoU 1)
  EXPECT_EQ(batch->negatives(), 6u);
  for (std::size_t k = 0; k < batch->rows(); ++k) {
    EXPECT_LE(batch->origins[k].sequence, 4u);
    if (batch->labels[k] > 0) {
      EXPECT_LT(batch->row(k)[1], 8.0f);  // people stand within the room
    }
  }
}

}  // namespace
}  // namespace pnlidar
