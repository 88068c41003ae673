// fast == pcl, cluster for cluster, on simulated VLP-16 frames of atrium_stationary and
// two_people_crossing and one HDL-64E atrium frame (ground removed at z > -0.8 m in the
// sensor frame, the authors' z threshold), and on a real VLP-16 scan (nebula PCD, read with
// pcl::io::loadPCDFile; skipped when the shared data is absent).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include "equivalence.h"
#include "pnlidar/sim/simulator.hpp"

namespace pnlidar::clustering::test {
namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// Simulated scans

std::vector<sim::SimPoint> ground_removed(const sim::Frame& f, float z_min) {
  std::vector<sim::SimPoint> out;
  for (const auto& p : f.points)
    if (p.z > z_min) out.push_back(p);
  return out;
}

CloudView sim_view(const std::vector<sim::SimPoint>& pts) { return {&pts[0].x, pts.size(), 6}; }

void compare_scenario(const char* file, std::initializer_list<std::size_t> frames, const char* sensor = nullptr,
                      std::vector<Variant> variants = vlp16_variants()) {
  sim::Scenario scenario = sim::load_scenario(std::string(PNLIDAR_SCENARIO_DIR) + "/" + file);
  if (sensor) scenario.sensor = sim::sensor_by_name(sensor);
  sim::Simulator simulator(std::move(scenario), 1);
  sim::Frame frame;
  for (std::size_t k : frames) {
    simulator.render(k, frame);
    const auto pts = ground_removed(frame, -0.8f);
    ASSERT_GT(pts.size(), 1000u);
    compare(std::string(file) + (sensor ? std::string(" ") + sensor : "") + " #" + std::to_string(k), sim_view(pts),
            variants);
  }
}

TEST(SimulatedScans, AtriumStationaryVlp16) { compare_scenario("atrium_stationary.yaml", {0, 1500, 3000, 6000, 9000}); }

TEST(SimulatedScans, TwoPeopleCrossingVlp16) { compare_scenario("two_people_crossing.yaml", {0, 45, 90, 135, 171}); }

TEST(SimulatedScans, AtriumStationaryHdl64e) {
  AdaptiveConfig hdl;  // the HDL-64E layout: Θ = 0.4°, rings 14, 28, 42, 57, 71 m
  hdl.rings = RingLayout(0.4, 0.1, 80.0);
  hdl.merge_ring_borders = true;
  compare_scenario("atrium_stationary.yaml", {500}, "hdl64e",
                   {{"adaptive", true, {}}, {"adaptive 0.4deg+merge", true, hdl}});
}

TEST(RealScans, NebulaVlp16Pcd) {
  const fs::path file = fs::path(PNLIDAR_SHARED_DATA_DIR) / "nebula_velodyne/vlp16/1673400472138016708.pcd";
  if (!fs::exists(file)) GTEST_SKIP() << file << " not found (shared data not present)";
  pcl::PointCloud<pcl::PointXYZ> cloud;
  ASSERT_EQ(pcl::io::loadPCDFile(file.string(), cloud), 0);
  std::vector<Xyz> pts;
  for (const auto& p : cloud)
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) pts.push_back({p.x, p.y, p.z});
  ASSERT_GT(pts.size(), 10000u);
  // Every return, floor included (big, dense clusters).
  compare("nebula vlp16 (all returns)", view(pts), vlp16_variants());
}

const auto* const summary = ::testing::AddGlobalTestEnvironment(new Summary);

}  // namespace
}  // namespace pnlidar::clustering::test
