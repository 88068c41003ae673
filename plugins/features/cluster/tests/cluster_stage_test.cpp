#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "pnlidar/executor.h"
#include "pnlidar/pipeline.h"
#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/clusters.h"
#include "pnlidar/types/features.h"

namespace pnlidar {
namespace {

using ::testing::HasSubstr;

// Cluster 0: the 8 corners of a 0.2 x 0.6 x 1.6 m box at 5 m straight ahead. Cluster 1: a
// vertical pair at (3, 4), intensities 40 and 60. One more point belongs to no cluster.
struct Scene {
  std::shared_ptr<PointCloud> cloud = std::make_shared<PointCloud>();
  std::vector<std::vector<std::uint32_t>> members{{}, {}};
  Scene() {
    for (float dx : {-0.1f, 0.1f})
      for (float dy : {-0.3f, 0.3f})
        for (float dz : {-0.8f, 0.8f}) {
          members[0].push_back(std::uint32_t(cloud->points.size()));
          cloud->points.push_back({5 + dx, dy, dz, 50, 0, 0, 0});
        }
    cloud->points.push_back({20, 20, 0, 1, 0, 0, 0});
    members[1] = {9, 10};
    cloud->points.push_back({3, 4, 0, 40, 0, 0, 0});
    cloud->points.push_back({3, 4, 1, 60, 0, 0, 0});
  }
  std::shared_ptr<ClusterList> list() const {
    auto l = std::make_shared<ClusterList>();
    l->header.sequence = 31;
    l->header.sensor = "vlp16";
    l->cloud = cloud;
    for (const auto& m : members) l->add(m);
    return l;
  }
};

std::shared_ptr<const FeatureMatrix> run(const std::string& params, std::shared_ptr<const ClusterList> list) {
  testing::StageHarness h("type: features.cluster\nparams: {" + params + "}");
  h.push("clusters", list);
  h.run();
  return h.output<FeatureMatrix>("features");
}

TEST(ClusterFeatureStage, OneRowPerClusterInTheInputsOrder) {
  const Scene s;
  auto in = s.list();
  auto out = run("set: [f3, f1, f10]", in);
  ASSERT_TRUE(out);
  EXPECT_EQ(out->clusters.get(), in.get());
  EXPECT_EQ(out->header.sequence, 31u);
  EXPECT_EQ(out->header.sensor, "vlp16");
  EXPECT_EQ(out->signature, "pnlidar.features/1:f1,f3,f10");
  EXPECT_EQ(out->dimension, 17u);
  ASSERT_EQ(out->layout.size(), 3u);
  EXPECT_EQ(out->layout[1].name, "f3");
  EXPECT_EQ(out->layout[1].offset, 1u);
  EXPECT_EQ(out->layout[2].offset, 7u);
  ASSERT_EQ(out->rows(), 2u);
  const auto box = out->row(0), pair = out->row(1);
  EXPECT_EQ(box[0], 8.0f);
  EXPECT_NEAR(box[1], 0.01f, 1e-5f);   // var along the line of sight
  EXPECT_NEAR(box[4], 0.09f, 1e-5f);   // across it
  EXPECT_NEAR(box[6], 0.64f, 1e-5f);   // vertical
  EXPECT_NEAR(box[7], std::sqrt(25.64f), 1e-5f);  // slice 0: its centroid (5, 0, -0.8)
  EXPECT_EQ(pair[0], 2.0f);
  EXPECT_NEAR(pair[6], 0.25f, 1e-6f);  // z at 0 and 1
  EXPECT_NEAR(pair[7], 5.0f, 1e-5f);   // the lower point, slice 0: |(3, 4, 0)|
  EXPECT_NEAR(pair[16], std::sqrt(26.0f), 1e-5f);  // the upper one, slice 9
  for (int j = 8; j < 16; ++j) EXPECT_EQ(pair[std::size_t(j)], 0.0f) << "empty slice " << j - 7;
}

TEST(ClusterFeatureStage, DefaultsToThePapersSet) {
  const Scene s;
  auto out = run("", s.list());
  EXPECT_EQ(out->signature, "pnlidar.features/1:f1,f2,f3,f4,f8,f9,f10");
  EXPECT_EQ(out->dimension, 71u);
  EXPECT_EQ(out->values.size(), 142u);
  const auto pair = out->row(1);
  EXPECT_NEAR(pair[34], 50.0f, 1e-5f);  // f9 mean intensity
  EXPECT_NEAR(pair[35], 10.0f, 1e-5f);  // and standard deviation
}

TEST(ClusterFeatureStage, IntensityRangeIsAParameter) {
  const Scene s;
  // Over [0, 80], 3.2 per bin: 40 -> bin 12, 60 -> bin 18.
  const auto out = run("set: [f9], intensity_range: [0, 80]", s.list());  // row() views into it
  const auto row = out->row(1);
  EXPECT_FLOAT_EQ(row[2 + 12], 0.5f);
  EXPECT_FLOAT_EQ(row[2 + 18], 0.5f);
}

TEST(ClusterFeatureStage, AnEmptyListGivesNoRows) {
  auto empty = std::make_shared<ClusterList>();
  auto out = run("", empty);
  ASSERT_TRUE(out);
  EXPECT_EQ(out->rows(), 0u);
  EXPECT_EQ(out->dimension, 71u);
}

TEST(ClusterFeatureStage, ABadClusterIsAnErrorNamingClusterAndPoint) {
  Scene s;
  s.cloud->points[10].z = std::numeric_limits<float>::quiet_NaN();
  testing::StageHarness h("type: features.cluster");
  h.push("clusters", s.list());
  try {
    h.run();
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_THAT(e.what(), HasSubstr("cluster 1 of 2 (scan 31): point 10 has a non-finite"));
  }
  auto malformed = Scene().list();
  malformed->offsets.back() += 3;
  h.push("clusters", malformed);
  EXPECT_THROW(h.run(), std::exception);
  auto outside = Scene().list();
  outside->indices[2] = 99;
  h.push("clusters", outside);
  try {
    h.run();
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_THAT(e.what(), HasSubstr("cluster 0 of 2 (scan 31): member index 99 is outside the cloud (11 points)"));
  }
}

TEST(ClusterFeatureStage, BadParametersAreNamed) {
  auto problems = [](const std::string& params) {
    return testing::StageHarness::validate("type: features.cluster\nparams: {" + params + "}").str();
  };
  EXPECT_EQ(problems(""), "");
  EXPECT_EQ(problems("set: [f10, f5, f6, f7, f1], intensity_range: [0, 100]"), "");
  EXPECT_THAT(problems("set: [f1, f11]"), HasSubstr("params.set"));
  EXPECT_THAT(problems("set: [f1, f11]"), HasSubstr("f11"));
  EXPECT_THAT(problems("set: [f3, f1, f3]"), HasSubstr("params.set"));
  EXPECT_THAT(problems("set: [f3, f1, f3]"), HasSubstr("'f3' is listed twice"));
  EXPECT_THAT(problems("set: []"), HasSubstr("params.set"));
  EXPECT_THAT(problems("set: []"), HasSubstr("empty"));
  EXPECT_THAT(problems("intensity_range: [255, 0]"), HasSubstr("params.intensity_range"));
  EXPECT_THAT(problems("intensity_range: [10, 10]"), HasSubstr("below the maximum"));
  EXPECT_THAT(problems("intensity_range: [0]"), HasSubstr("params.intensity_range"));
  EXPECT_THAT(problems("features: [f1]"), HasSubstr("unknown parameter 'features'"));
}

TEST(ClusterFeatureStage, AnnouncesSignatureDimensionAndLayoutAtOpen) {
  pnlidar::testing::StageHarness h("type: features.cluster\nparams: {set: [f9, f2]}");
  const auto& d = h.output_description("features");
  ASSERT_TRUE(d.is_object()) << d.dump();
  EXPECT_EQ(d["signature"], "pnlidar.features/1:f2,f9");
  EXPECT_EQ(d["dimension"], 28);
  EXPECT_EQ(d["layout"], nlohmann::json::parse(R"([{"name": "f2", "offset": 0, "size": 1},
                                                   {"name": "f9", "offset": 1, "size": 27}])"));
}

}  // namespace
}  // namespace pnlidar
