#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "pnlidar/testing/cluster_checks.h"
#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/clusters.h"
#include "pnlidar/types/point_cloud.h"

namespace pnlidar {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Points on ring 0 at `range` metres, one per column of a `cols`-column image (at the
// centres of columns 100, 101, ...).
std::shared_ptr<PointCloud> arc(int count, int cols, double range, const std::string& sensor = "") {
  auto cloud = std::make_shared<PointCloud>();
  cloud->header.sequence = 17;
  cloud->header.stamp = 4.5;
  cloud->header.sensor = sensor;
  for (int k = 0; k < count; ++k) {
    const double a = kPi - 2 * kPi * (100 + k + 0.5) / cols;
    cloud->points.push_back({float(range * std::cos(a)), float(range * std::sin(a)), 0.1f, 10.0f, 0.0f, 0, 0});
  }
  return cloud;
}

std::string error_of(testing::StageHarness& h) {
  try {
    h.run();
  } catch (const std::exception& e) {
    return e.what();
  }
  return {};
}

TEST(DepthStage, ClustersIntoAListOverTheSameCloudWithItsHeader) {
  testing::StageHarness h("type: clustering.depth\nparams: {min_points: 3}");
  auto cloud = arc(60, 1800, 6.0);
  // The last 20 points are a second object 3 m behind the first, next to it in azimuth.
  for (std::size_t i = 40; i < 60; ++i) {
    cloud->points[i].x *= 1.5f;
    cloud->points[i].y *= 1.5f;
  }
  h.push("cloud", cloud);
  h.run();
  auto out = h.output<ClusterList>("clusters");
  ASSERT_TRUE(out);
  EXPECT_EQ(out->cloud.get(), cloud.get());
  EXPECT_EQ(out->header.sequence, 17u);
  EXPECT_EQ(out->header.stamp, 4.5);
  ASSERT_EQ(out->size(), 2u);
  EXPECT_EQ(out->points_of(0).size(), 40u);
  EXPECT_EQ(out->points_of(1).size(), 20u);
  EXPECT_NEAR(out->boxes[1].min[0], std::min(cloud->points[40].x, cloud->points[59].x), 1e-6);
  ASSERT_EQ(out->centroids.size(), 2u);
}

TEST(DepthStage, ColumnsComeFromTheParameterElseFromTheSensorName) {
  // One point per column of a 1024-column image (os1-64): one arc there, broken into pieces
  // on the default 1800-column image, where they are 1.76 columns apart.
  auto run = [](const std::string& params, const std::string& sensor) {
    testing::StageHarness h("type: clustering.depth\nparams: {min_points: 1" + params + "}");
    h.push("cloud", arc(30, 1024, 5.0, sensor));
    h.run();
    return h.output<ClusterList>("clusters")->size();
  };
  EXPECT_EQ(run("", "os1-64"), 1u);
  EXPECT_EQ(run("", "OS1-64"), 1u);
  EXPECT_GT(run("", ""), 5u);
  EXPECT_GT(run("", "vlp16"), 5u);
  EXPECT_EQ(run(", columns: 1024", ""), 1u);
  EXPECT_GT(run(", columns: 1800", "os1-64"), 5u);
  EXPECT_EQ(run(", neighbour_cols: 2", "vlp16"), 1u);
}

TEST(DepthStage, EmptyCloudGivesAnEmptyList) {
  testing::StageHarness h("type: clustering.depth");
  auto cloud = std::make_shared<PointCloud>();
  cloud->has_ring = false;  // an empty cloud needs no rings
  h.push("cloud", cloud);
  ASSERT_NO_THROW(h.run());
  auto out = h.output<ClusterList>("clusters");
  ASSERT_TRUE(out);
  EXPECT_EQ(out->size(), 0u);
  EXPECT_EQ(out->cloud.get(), cloud.get());
}

TEST(DepthStage, ACloudWithoutRingsIsAClearError) {
  testing::StageHarness h("type: clustering.depth");
  auto cloud = arc(10, 1800, 5.0);
  cloud->has_ring = false;
  h.push("cloud", cloud);
  const std::string error = error_of(h);
  EXPECT_NE(error.find("ring"), std::string::npos) << error;
  EXPECT_NE(error.find("has_ring"), std::string::npos) << error;
}

// A ring no scan has (a corrupt file) costs that point, not the frame (issue 16).
TEST(DepthStage, ARingTooLargeIsLeftOutNotAnError) {
  testing::StageHarness h("type: clustering.depth");
  auto cloud = arc(10, 1800, 5.0);
  cloud->points[3].ring = 60000;
  h.push("cloud", cloud);
  EXPECT_EQ(error_of(h), "");
  auto out = h.output<ClusterList>("clusters");
  ASSERT_TRUE(out);
  for (std::size_t k = 0; k < out->size(); ++k)
    for (std::uint32_t i : out->points_of(k)) EXPECT_NE(i, 3u);
}

TEST(DepthStage, ParameterErrorsAreCaughtBeforeRunning) {
  auto problems = [](const std::string& params) {
    return testing::StageHarness::validate("type: clustering.depth\nparams: {" + params + "}").str();
  };
  EXPECT_EQ(problems(""), "");
  EXPECT_EQ(problems("angle_deg: 12, min_points: 2, max_points: 100, columns: 870"), "");
  EXPECT_NE(problems("angle_deg: 90").find("angle_deg"), std::string::npos);
  EXPECT_NE(problems("angle_deg: 0").find("angle_deg"), std::string::npos);
  EXPECT_NE(problems("min_points: 0").find("min_points"), std::string::npos);
  EXPECT_NE(problems("min_points: 50, max_points: 10").find("min_points"), std::string::npos);
  EXPECT_NE(problems("columns: 1").find("columns"), std::string::npos);
  EXPECT_NE(problems("columns: -5").find("columns"), std::string::npos);
  EXPECT_NE(problems("neighbour_rows: 0").find("neighbour_rows"), std::string::npos);
  EXPECT_NE(problems("angle: 10").find("angle_deg"), std::string::npos);  // did you mean
  EXPECT_NE(problems("angle_deg: ten").find("angle_deg"), std::string::npos);
}

// A real VLP-16 scan (Tier IV's nebula decoder fixture, indoor, dual return), read by the
// project's own sources.pcd: its `channel` field is the ring.
std::shared_ptr<const PointCloud> nebula_vlp16() {
  const std::filesystem::path file =
      std::filesystem::path(PNLIDAR_SHARED_DATA_DIR) / "nebula_velodyne/vlp16/1673400472138016708.pcd";
  if (!std::filesystem::exists(file)) return nullptr;
  testing::StageHarness source("type: sources.pcd\nparams: {path: '" + file.string() + "', sensor: vlp16, labels: none}");
  source.run();
  return source.output<PointCloud>("cloud");
}

TEST(DepthStage, RealVlp16ScanSmokeTest) {
  auto cloud = nebula_vlp16();
  if (!cloud) GTEST_SKIP() << "real data not found: " << PNLIDAR_SHARED_DATA_DIR << "/nebula_velodyne/vlp16/ (see ../shared/README.md)";
  ASSERT_TRUE(cloud->has_ring);
  ASSERT_EQ(cloud->points.size(), 14831u);
  testing::StageHarness h("type: clustering.depth");
  h.push("cloud", cloud);
  h.run();
  auto out = h.output<ClusterList>("clusters");
  ASSERT_TRUE(out);
  EXPECT_GT(out->size(), 3u);
  const std::size_t covered = testing::expect_disjoint_clusters(*out, 5, 30000);
  // An indoor scan is mostly walls and floor: most points end up in some cluster.
  EXPECT_GT(covered, cloud->points.size() / 2);
}

}  // namespace
}  // namespace pnlidar
