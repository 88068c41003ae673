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

// Points on `ring` at horizontal range `range`, height z, one per column of a `cols`-column
// image starting at column `first`.
void add_arc(PointCloud& cloud, int first, int count, int cols, double range, double z, std::uint16_t ring) {
  for (int k = 0; k < count; ++k) {
    const double a = kPi - 2 * kPi * (first + k + 0.5) / cols;
    cloud.points.push_back({float(range * std::cos(a)), float(range * std::sin(a)), float(z), 10.0f, 0.0f, ring, 0});
  }
}

std::string error_of(testing::StageHarness& h) {
  try {
    h.run();
  } catch (const std::exception& e) {
    return e.what();
  }
  return {};
}

TEST(RunStage, ClustersIntoAListOverTheSameCloudWithItsHeader) {
  testing::StageHarness h("type: clustering.run");
  auto cloud = std::make_shared<PointCloud>();
  cloud->header.sequence = 5;
  cloud->header.sensor = "vlp16";
  add_arc(*cloud, 100, 20, 1800, 8.0, 0.0, 3);   // one object on rings 3 and 4
  add_arc(*cloud, 100, 20, 1800, 8.0, 0.28, 4);
  add_arc(*cloud, 300, 10, 1800, 8.0, 0.0, 3);   // another, 7 m away along the ring
  h.push("cloud", cloud);
  h.run();
  auto out = h.output<ClusterList>("clusters");
  ASSERT_TRUE(out);
  EXPECT_EQ(out->cloud.get(), cloud.get());
  EXPECT_EQ(out->header.sequence, 5u);
  ASSERT_EQ(out->size(), 2u);
  EXPECT_EQ(out->points_of(0).size(), 40u);
  EXPECT_EQ(out->points_of(1).size(), 10u);
  EXPECT_NEAR(out->boxes[0].max[2], 0.28, 1e-6);
}

// A bit flipped in a file gave one point ring 2058 (issue 16): the frame is clustered without
// it, as if it were not there, and the run goes on.
TEST(RunStage, APointWithAnImpossibleRingIsLeftOutNotTheFrame) {
  testing::StageHarness h("type: clustering.run");
  auto cloud = std::make_shared<PointCloud>();
  cloud->header.sensor = "vlp16";
  add_arc(*cloud, 100, 20, 1800, 8.0, 0.0, 3);
  add_arc(*cloud, 100, 20, 1800, 8.0, 0.28, 4);
  add_arc(*cloud, 300, 10, 1800, 8.0, 0.0, 3);
  cloud->points[5].ring = 2058;
  h.push("cloud", cloud);
  ASSERT_EQ(error_of(h), "");
  auto out = h.output<ClusterList>("clusters");
  ASSERT_TRUE(out);
  ASSERT_EQ(out->size(), 2u);
  EXPECT_EQ(out->points_of(0).size(), 39u);  // the object, without the corrupt point
  for (std::uint32_t i : out->points_of(0)) EXPECT_NE(i, 5u);
}

TEST(RunStage, DefaultsAreThePapersAndThresholdsAreParameters) {
  auto cloud = std::make_shared<PointCloud>();
  add_arc(*cloud, 100, 10, 1800, 8.0, 0.0, 0);
  add_arc(*cloud, 120, 10, 1800, 8.0, 0.0, 0);  // 10 columns (0.28 m) after the first ends
  auto clusters = [&](const std::string& params) {
    testing::StageHarness h("type: clustering.run\nparams: {" + params + "}");
    h.push("cloud", cloud);
    h.run();
    return h.output<ClusterList>("clusters")->size();
  };
  EXPECT_EQ(clusters(""), 1u);                      // Th_run 0.5 m
  EXPECT_EQ(clusters("run_threshold: 0.2"), 2u);
  EXPECT_EQ(clusters("min_points: 20"), 1u);
  EXPECT_EQ(clusters("min_points: 21"), 0u);
  EXPECT_EQ(clusters("run_threshold: 0.2, max_points: 9"), 0u);
}

TEST(RunStage, EmptyCloudGivesAnEmptyList) {
  testing::StageHarness h("type: clustering.run");
  auto cloud = std::make_shared<PointCloud>();
  cloud->has_ring = false;
  h.push("cloud", cloud);
  ASSERT_NO_THROW(h.run());
  EXPECT_EQ(h.output<ClusterList>("clusters")->size(), 0u);
}

TEST(RunStage, ACloudWithoutRingsIsAClearError) {
  testing::StageHarness h("type: clustering.run");
  auto cloud = std::make_shared<PointCloud>();
  add_arc(*cloud, 0, 10, 1800, 3.0, 0.0, 0);
  cloud->has_ring = false;
  h.push("cloud", cloud);
  const std::string error = error_of(h);
  EXPECT_NE(error.find("has_ring"), std::string::npos) << error;
}

TEST(RunStage, ParameterErrorsAreCaughtBeforeRunning) {
  auto problems = [](const std::string& params) {
    return testing::StageHarness::validate("type: clustering.run\nparams: {" + params + "}").str();
  };
  EXPECT_EQ(problems(""), "");
  EXPECT_EQ(problems("run_threshold: 0.15, merge_threshold: 0.5, min_points: 5, columns: 2251"), "");
  EXPECT_NE(problems("run_threshold: 0").find("run_threshold"), std::string::npos);
  EXPECT_NE(problems("merge_threshold: -1").find("merge_threshold"), std::string::npos);
  EXPECT_NE(problems("min_points: 10, max_points: 5").find("min_points"), std::string::npos);
  EXPECT_NE(problems("merge_window: -1").find("merge_window"), std::string::npos);
  EXPECT_NE(problems("columns: 1").find("columns"), std::string::npos);
  EXPECT_NE(problems("th_run: 0.5").find("th_run"), std::string::npos);
}

std::shared_ptr<const PointCloud> nebula_vlp16() {
  const std::filesystem::path file =
      std::filesystem::path(PNLIDAR_SHARED_DATA_DIR) / "nebula_velodyne/vlp16/1673400472138016708.pcd";
  if (!std::filesystem::exists(file)) return nullptr;
  testing::StageHarness source("type: sources.pcd\nparams: {path: '" + file.string() + "', sensor: vlp16, labels: none}");
  source.run();
  return source.output<PointCloud>("cloud");
}

TEST(RunStage, RealVlp16ScanSmokeTest) {
  auto cloud = nebula_vlp16();
  if (!cloud) GTEST_SKIP() << "real data not found: " << PNLIDAR_SHARED_DATA_DIR << "/nebula_velodyne/vlp16/ (see ../shared/README.md)";
  testing::StageHarness h("type: clustering.run");
  h.push("cloud", cloud);
  h.run();
  auto out = h.output<ClusterList>("clusters");
  ASSERT_TRUE(out);
  EXPECT_GT(out->size(), 1u);
  const std::size_t covered = testing::expect_disjoint_clusters(*out, 2, 30000);
  EXPECT_GT(covered, cloud->points.size() / 2);
}

}  // namespace
}  // namespace pnlidar
