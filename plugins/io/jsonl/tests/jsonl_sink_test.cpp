#include <gtest/gtest.h>

#include <sstream>

#include "pnlidar/testing/scratch_dir.h"
#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/clusters.h"
#include "pnlidar/types/ground_truth.h"

namespace pnlidar {
namespace {

TEST(JsonLinesSink, WritesOneLinePerFrameFromThePayloadsJson) {
  testing::ScratchDir dir;
  {
    testing::StageHarness h("type: sinks.jsonl\nname: truth\n", {}, dir.path());
    for (int i = 0; i < 3; ++i) {
      auto t = std::make_shared<GroundTruth>();
      t->header.sequence = std::uint64_t(10 + i);
      ObjectTruth o;
      o.id = 7;
      o.cls = "pedestrian";
      o.point_count = std::uint32_t(100 * i);
      t->objects.push_back(o);
      h.push("in", t);
      h.run();
    }
    h.close();
  }
  std::stringstream ss(testing::read_text(dir / "truth.jsonl"));
  std::string line;
  int n = 0;
  while (std::getline(ss, line)) {
    auto j = nlohmann::json::parse(line);
    EXPECT_EQ(j["type"], "pnlidar.GroundTruth");
    EXPECT_EQ(j["frame"], n);
    EXPECT_EQ(j["header"]["sequence"], 10 + n);
    EXPECT_EQ(j["objects"][0]["class"], "pedestrian");
    EXPECT_EQ(j["objects"][0]["points"], 100 * n);
    ++n;
  }
  EXPECT_EQ(n, 3);
}

TEST(JsonLinesSink, DescribesClustersByTheirBoxesAndSizes) {
  testing::ScratchDir dir;
  auto cloud = std::make_shared<PointCloud>();
  cloud->points = {{0, 0, 0, 1, 0, 0, 0}, {1, 0, 0, 1, 0, 0, 0}, {5, 5, 1, 1, 0, 0, 0}};
  auto clusters = std::make_shared<ClusterList>();
  clusters->cloud = cloud;
  std::vector<std::uint32_t> a{0, 1}, b{2};
  clusters->add(a);
  clusters->add(b);
  {
    testing::StageHarness h("{type: sinks.jsonl, params: {file: c/out.jsonl}}", {}, dir.path());
    h.push("in", clusters);
    h.run();
    h.close();
  }
  auto j = nlohmann::json::parse(testing::read_text(dir / "c/out.jsonl"));
  ASSERT_EQ(j["clusters"].size(), 2u);
  EXPECT_EQ(j["clusters"][0]["points"], 2);
  EXPECT_EQ(j["clusters"][0]["box"]["max"][0], 1.0);
  EXPECT_EQ(j["clusters"][1]["centroid"][1], 5.0);
}

}  // namespace
}  // namespace pnlidar
