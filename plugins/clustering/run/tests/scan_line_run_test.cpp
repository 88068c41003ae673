#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "pnlidar/clustering/scan_line_run.h"
#include "sim_scenes.h"

namespace pnlidar::seg {
namespace {

using testing::flat_wall;
using testing::ids_per_cluster;
using testing::points_of;
using testing::render_without_floor;
using testing::Scene;
using testing::two_people;

struct P {
  float x, y, z;
  std::uint16_t ring;
};

constexpr double kPi = 3.14159265358979323846;

// A point in the middle of column c of a 1800-column image, at horizontal range r, height z.
P at(int c, double r, double z, std::uint16_t ring) {
  const double a = kPi - 2 * kPi * (c + 0.5) / 1800;
  return {float(r * std::cos(a)), float(r * std::sin(a)), float(z), ring};
}

RunClusterParams single_points() {
  RunClusterParams p;
  p.min_points = 1;
  return p;
}

TEST(ScanLineRun, ARunEndsWhereConsecutivePointsAreFartherThanThRun) {
  // At 10 m a column is 3.5 cm wide: columns 100..109, then 130..139 (a 1 m gap).
  std::vector<P> pts;
  for (int c = 100; c < 110; ++c) pts.push_back(at(c, 10, 0, 0));
  for (int c = 130; c < 140; ++c) pts.push_back(at(c, 10, 0, 0));
  ScanLineRun slr(single_points());
  slr.segment(std::span<const P>(pts), 1800);
  ASSERT_EQ(slr.clusters().size(), 2u);
  EXPECT_EQ(slr.clusters().cluster(0).size(), 10u);
  // Empty columns are skipped, not gaps: 12 columns (0.42 m) apart is still one run.
  pts.clear();
  for (int c = 100; c < 110; ++c) pts.push_back(at(c, 10, 0, 0));
  for (int c = 121; c < 131; ++c) pts.push_back(at(c, 10, 0, 0));
  slr.segment(std::span<const P>(pts), 1800);
  EXPECT_EQ(slr.clusters().size(), 1u);
}

TEST(ScanLineRun, TheScanLineClosesOnItself) {
  std::vector<P> pts;
  for (int c = 1795; c < 1805; ++c) pts.push_back(at(c % 1800, 3, 0, 0));  // across the seam behind
  pts.push_back(at(900, 3, 0, 0));                                         // and one alone in front
  ScanLineRun slr(single_points());
  slr.segment(std::span<const P>(pts), 1800);
  ASSERT_EQ(slr.clusters().size(), 2u);
  EXPECT_EQ(slr.clusters().cluster(0).size() + slr.clusters().cluster(1).size(), 11u);
  EXPECT_TRUE(slr.clusters().cluster(0).size() == 10u || slr.clusters().cluster(1).size() == 10u);
}

TEST(ScanLineRun, RunsMergeWithTheScanLineBelowWithinThMerge) {
  ScanLineRun slr(single_points());
  // Ring 1 is 0.9 m above ring 0 (closer than Th_merge = 1 m): one cluster.
  std::vector<P> pts;
  for (int c = 100; c < 110; ++c) pts.push_back(at(c, 10, 0.0, 0));
  for (int c = 100; c < 110; ++c) pts.push_back(at(c, 10, 0.9, 1));
  slr.segment(std::span<const P>(pts), 1800);
  EXPECT_EQ(slr.clusters().size(), 1u);
  // 1.1 m above: two.
  for (std::size_t i = 10; i < 20; ++i) pts[i].z = 1.1f;
  slr.segment(std::span<const P>(pts), 1800);
  EXPECT_EQ(slr.clusters().size(), 2u);
  // Two runs of ring 0 bridged by one run of ring 1 become one cluster.
  pts.clear();
  for (int c = 100; c < 110; ++c) pts.push_back(at(c, 10, 0.0, 0));
  for (int c = 130; c < 140; ++c) pts.push_back(at(c, 10, 0.0, 0));
  for (int c = 100; c < 140; ++c) pts.push_back(at(c, 10, 0.5, 1));
  slr.segment(std::span<const P>(pts), 1800);
  EXPECT_EQ(slr.clusters().size(), 1u);
  // Only the line directly below counts: ring 2 over ring 0 with ring 1 empty stays apart.
  for (std::size_t i = 20; i < pts.size(); ++i) pts[i].ring = 2;
  slr.segment(std::span<const P>(pts), 1800);
  EXPECT_EQ(slr.clusters().size(), 3u);
}

TEST(ScanLineRun, TheLineBelowIsSearchedWithinTheMergeWindow) {
  auto clusters = [](int offset, int window) {
    RunClusterParams p = single_points();
    p.merge_window = window;
    std::vector<P> pts = {at(500, 5, 0, 0), at(500 + offset, 5, 0.3, 1)};
    ScanLineRun slr(p);
    slr.segment(std::span<const P>(pts), 1800);
    return slr.clusters().size();
  };
  EXPECT_EQ(clusters(0, 0), 1u);
  EXPECT_EQ(clusters(1, 0), 2u);
  EXPECT_EQ(clusters(2, 2), 1u);
  EXPECT_EQ(clusters(-2, 2), 1u);
  EXPECT_EQ(clusters(3, 2), 2u);
}

TEST(ScanLineRun, ASecondPointInAPixelJoinsOnlyWhenItContinuesTheRun) {
  std::vector<P> pts;
  for (int c = 100; c < 105; ++c) pts.push_back(at(c, 5, 0, 0));
  pts.push_back(at(102, 9, 0, 0));     // far behind, in the pixel of pts[2]
  pts.push_back(at(102, 5.05, 0, 0));  // on the same surface
  ScanLineRun slr(single_points());
  slr.segment(std::span<const P>(pts), 1800);
  ASSERT_EQ(slr.clusters().size(), 1u);
  EXPECT_EQ(slr.clusters().cluster(0).size(), 6u);
}

TEST(ScanLineRun, SizeLimitsAndEmptyInput) {
  std::vector<P> pts;
  for (int c = 100; c < 101; ++c) pts.push_back(at(c, 5, 0, 0));  // 1 point
  for (int c = 200; c < 203; ++c) pts.push_back(at(c, 5, 0, 0));  // 3 points
  ScanLineRun slr;  // min_points 2 (Table 4)
  slr.segment(std::span<const P>(pts), 1800);
  ASSERT_EQ(slr.clusters().size(), 1u);
  EXPECT_EQ(slr.clusters().cluster(0).size(), 3u);
  slr.segment(std::span<const P>(), 1800);
  EXPECT_EQ(slr.clusters().size(), 0u);
  EXPECT_THROW(ScanLineRun(RunClusterParams{.run_threshold = 0}), std::invalid_argument);
}

TEST(ScanLineRun, SeparatesTwoPeopleOneMetreApartAtFiveMetres) {
  const Scene s = render_without_floor(two_people(5.0, 1.0));
  ScanLineRun slr;
  slr.segment(s.span(), 1800);
  expect_people_apart(s, ids_per_cluster(slr.clusters(), s));
}

TEST(ScanLineRun, MergesTwoPeopleCloserThanThRun) {
  // The other side of the same coin: 0.7 m apart, their arms are within 0.5 m.
  const Scene s = render_without_floor(two_people(5.0, 0.7));
  ScanLineRun slr;
  slr.segment(s.span(), 1800);
  bool shared = false;
  for (const auto& m : ids_per_cluster(slr.clusters(), s)) shared = shared || (m.count(1) && m.count(2));
  EXPECT_TRUE(shared);
}

TEST(ScanLineRun, AFlatWallIsOneCluster) {
  const Scene s = render_without_floor(flat_wall());
  ASSERT_GT(s.points.size(), 1000u);
  ScanLineRun slr;
  slr.segment(s.span(), 1800);
  ASSERT_EQ(slr.clusters().size(), 1u);
  EXPECT_EQ(slr.clusters().cluster(0).size(), s.points.size());
}

TEST(ScanLineRun, GivesTheSameClustersWhenAFrameIsSegmentedAgain) {
  sim::Simulator simulator(sim::load_scenario(std::string(PNLIDAR_SCENARIO_DIR) + "/atrium_stationary.yaml"), 1);
  const Scene a = render_without_floor(simulator, 100), b = render_without_floor(simulator, 900);
  ScanLineRun slr;
  slr.segment(a.span(), 1800);
  const auto first = slr.clusters().indices();
  EXPECT_GT(slr.clusters().size(), 20u);
  slr.segment(b.span(), 1800);
  slr.segment(a.span(), 1800);
  EXPECT_EQ(slr.clusters().indices(), first);
}

TEST(ScanLineRun, WorksOnA64BeamScan) {
  sim::Scenario scenario = sim::load_scenario(std::string(PNLIDAR_SCENARIO_DIR) + "/atrium_stationary.yaml");
  scenario.sensor = sim::sensor_by_name("hdl64e");
  sim::Simulator simulator(std::move(scenario), 1);
  const Scene s = render_without_floor(simulator, 0);
  ScanLineRun slr;
  slr.segment(s.span(), columns_for_sensor("hdl64e"));
  EXPECT_EQ(slr.image().rows(), 64);
  const auto ids = ids_per_cluster(slr.clusters(), s);
  int well_seen = 0;
  for (const auto& o : s.frame.objects) {
    if (o.object_class != sim::ObjectClass::pedestrian || o.num_points < 300) continue;
    ++well_seen;
    std::size_t best = 0;
    for (const auto& m : ids)
      if (m.count(o.id)) best = std::max(best, m.at(o.id));
    EXPECT_GE(double(best), 0.5 * o.num_points) << "person " << o.id;
  }
  EXPECT_GT(well_seen, 5);
}

}  // namespace
}  // namespace pnlidar::seg
