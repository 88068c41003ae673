#include <cstring>

#include <gtest/gtest.h>

#include "pnlidar/testing/scratch_dir.h"
#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/clusters.h"

namespace pnlidar {
namespace {

TEST(ClustersSink, WritesIdsAlignedWithTheOriginalScanAndTheBoxes) {
  testing::ScratchDir dir;
  auto scan = std::make_shared<PointCloud>();
  for (int i = 0; i < 5; ++i) scan->points.push_back({float(i), 0, 0, 1, 0, 0, 0});
  scan->header.sequence = 42;
  // The clusterer saw points 1, 3 and 4 only.
  auto sub = std::make_shared<PointCloud>();
  for (std::uint32_t i : {1u, 3u, 4u}) sub->points.push_back(scan->points[i]), sub->source_index.push_back(i);
  auto clusters = std::make_shared<ClusterList>();
  clusters->header = scan->header;
  clusters->cloud = sub;
  clusters->add(std::vector<std::uint32_t>{1, 2});  // scan points 3 and 4
  clusters->add(std::vector<std::uint32_t>{0});     // scan point 1
  {
    testing::StageHarness h("type: sinks.clusters", {}, dir.path());
    h.push("clusters", clusters);
    h.push("scan", scan);
    h.run();
    h.close();
  }
  std::string bytes = testing::read_text(dir / "clusters/000042.label");
  ASSERT_EQ(bytes.size(), 5 * sizeof(std::int32_t));
  std::int32_t ids[5];
  std::memcpy(ids, bytes.data(), bytes.size());
  EXPECT_EQ(std::vector<std::int32_t>(ids, ids + 5), (std::vector<std::int32_t>{-1, 1, -1, 0, 0}));
  auto meta = nlohmann::json::parse(testing::read_text(dir / "clusters/000042.json"));
  EXPECT_EQ(meta["points"], 5);
  EXPECT_EQ(meta["clusters"][0]["points"], 2);
  EXPECT_EQ(meta["clusters"][0]["box"]["min"][0], 3.0);
  EXPECT_EQ(meta["clusters"][0]["box"]["max"][0], 4.0);
}

TEST(ClustersSink, AsksForTheScanWhenTheClustersComeFromASubset) {
  testing::ScratchDir dir;
  auto sub = std::make_shared<PointCloud>();
  sub->points.push_back({0, 0, 0, 1, 0, 0, 0});
  sub->source_index.push_back(7);
  auto clusters = std::make_shared<ClusterList>();
  clusters->cloud = sub;
  clusters->add(std::vector<std::uint32_t>{0});
  testing::StageHarness h("type: sinks.clusters", {}, dir.path());
  h.push("clusters", clusters);
  try {
    h.run();
    FAIL() << "expected an error";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("connect input 'scan'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pnlidar
