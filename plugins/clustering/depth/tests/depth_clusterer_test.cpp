#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "pnlidar/clustering/depth_clusterer.h"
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

TEST(DepthClusterer, BetaTestIsThePapersFormula) {
  DepthClusterer d(DepthClusterParams{.angle_deg = 10.0});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> range(0.5, 60.0), angle(0.001, 0.08), dir(-kPi, kPi);
  int checked = 0;
  for (int i = 0; i < 20000; ++i) {
    const double az = dir(rng), el = 0.2 * dir(rng) / kPi, alpha = angle(rng), turn = dir(rng);
    const double ra = range(rng), rb = range(rng);
    // b's beam is alpha away from a's, in a random direction around it.
    const double ax = std::cos(el) * std::cos(az), ay = std::cos(el) * std::sin(az), az_ = std::sin(el);
    // Two unit vectors perpendicular to a.
    double ux = -ay, uy = ax, uz = 0;
    const double un = std::hypot(ux, uy);
    ux /= un;
    uy /= un;
    const double vx = ay * uz - az_ * uy, vy = az_ * ux - ax * uz, vz = ax * uy - ay * ux;
    const double c = std::cos(alpha), s = std::sin(alpha);
    const double bx = c * ax + s * (std::cos(turn) * ux + std::sin(turn) * vx);
    const double by = c * ay + s * (std::cos(turn) * uy + std::sin(turn) * vy);
    const double bz = c * az_ + s * (std::cos(turn) * uz + std::sin(turn) * vz);
    const double d1 = std::max(ra, rb), d2 = std::min(ra, rb);
    const double beta = std::atan2(d2 * std::sin(alpha), d1 - d2 * std::cos(alpha));
    if (std::fabs(beta - 10.0 * kPi / 180) < 1e-3) continue;  // too close to call in float
    const bool expected = beta > 10.0 * kPi / 180;
    const bool got = d.same_object(float(ra * ax), float(ra * ay), float(ra * az_), float(ra), float(rb * bx),
                                   float(rb * by), float(rb * bz), float(rb));
    ASSERT_EQ(got, expected) << "ra " << ra << " rb " << rb << " alpha " << alpha << " beta " << beta;
    ++checked;
  }
  EXPECT_GT(checked, 19000);
}

TEST(DepthClusterer, RefusesParametersOutsideTheirDomain) {
  EXPECT_THROW(DepthClusterer(DepthClusterParams{.angle_deg = 0}), std::invalid_argument);
  EXPECT_THROW(DepthClusterer(DepthClusterParams{.angle_deg = 90}), std::invalid_argument);
  EXPECT_THROW(DepthClusterer(DepthClusterParams{.neighbour_rows = 0}), std::invalid_argument);
}

// Points on ring 0 at 0.2 degree steps: a row of the range image.
std::vector<P> row(int first_col, const std::vector<float>& ranges, int cols = 1800, std::uint16_t ring = 0) {
  std::vector<P> pts;
  for (std::size_t k = 0; k < ranges.size(); ++k) {
    const double a = kPi - 2 * kPi * (first_col + int(k) + 0.5) / cols;
    if (ranges[k] > 0) pts.push_back({float(ranges[k] * std::cos(a)), float(ranges[k] * std::sin(a)), 0.0f, ring});
  }
  return pts;
}

TEST(DepthClusterer, SplitsAtDepthJumpsAndWrapsAroundTheSeam) {
  DepthClusterer d(DepthClusterParams{.min_points = 1});
  // 5 m, 5 m, 5 m, then 9 m (a jump: beta ~0.2 deg), 9 m, 9 m.
  auto pts = row(100, {5, 5, 5, 9, 9, 9});
  d.segment(std::span<const P>(pts), 1800);
  ASSERT_EQ(d.clusters().size(), 2u);
  EXPECT_EQ(d.clusters().cluster(0).size(), 3u);
  // A wall straight behind the sensor spans the first and last columns: one cluster.
  pts = row(1795, {4, 4, 4, 4, 4, 4, 4, 4, 4, 4});  // columns 1795..1804 = 1795..1799, 0..4
  d.segment(std::span<const P>(pts), 1800);
  ASSERT_EQ(d.clusters().size(), 1u);
  EXPECT_EQ(d.clusters().cluster(0).size(), 10u);
}

TEST(DepthClusterer, AWiderNeighbourhoodBridgesAMissingColumn) {
  auto pts = row(100, {5, 5, 5, 0, 5, 5});  // column 103 has no return
  DepthClusterer paper(DepthClusterParams{.min_points = 1});
  paper.segment(std::span<const P>(pts), 1800);
  EXPECT_EQ(paper.clusters().size(), 2u);
  DepthClusterer wide(DepthClusterParams{.min_points = 1, .neighbour_cols = 2});
  wide.segment(std::span<const P>(pts), 1800);
  EXPECT_EQ(wide.clusters().size(), 1u);
}

TEST(DepthClusterer, ASecondReturnFarBehindInTheSamePixelStaysOut) {
  auto pts = row(100, {5, 5, 5, 5, 5});
  auto far = row(102, {12});  // a dual return through the edge of the object, same pixel as pts[2]
  pts.push_back(far[0]);
  auto near = row(102, {5.004f});  // a second return on the same surface
  pts.push_back(near[0]);
  DepthClusterer d(DepthClusterParams{.min_points = 1});
  d.segment(std::span<const P>(pts), 1800);
  ASSERT_EQ(d.clusters().size(), 1u);
  const auto c = d.clusters().cluster(0);
  EXPECT_EQ(c.size(), 6u);
  EXPECT_EQ(std::count(c.begin(), c.end(), 5u), 0);  // the far one
  EXPECT_EQ(std::count(c.begin(), c.end(), 6u), 1);  // the near one
}

TEST(DepthClusterer, KeepsOnlyClustersWithinTheSizeLimits) {
  auto pts = row(100, {5, 5, 9, 9, 9, 9, 14, 14, 14});
  DepthClusterer d(DepthClusterParams{.min_points = 3, .max_points = 3});
  d.segment(std::span<const P>(pts), 1800);
  ASSERT_EQ(d.clusters().size(), 1u);
  EXPECT_EQ(d.clusters().cluster(0)[0], 6u);
  EXPECT_EQ(d.clusters().rejected_small(), 1u);
  EXPECT_EQ(d.clusters().rejected_large(), 1u);
}

TEST(DepthClusterer, EmptyInputGivesNoClusters) {
  DepthClusterer d;
  d.segment(std::span<const P>(), 1800);
  EXPECT_EQ(d.clusters().size(), 0u);
}

TEST(DepthClusterer, SeparatesTwoPeopleOneMetreApartAtFiveMetres) {
  const Scene s = render_without_floor(two_people(5.0, 1.0));
  DepthClusterer d;
  d.segment(s.span(), 1800);
  expect_people_apart(s, ids_per_cluster(d.clusters(), s));
}

TEST(DepthClusterer, AFlatWallIsOneCluster) {
  const Scene s = render_without_floor(flat_wall());
  ASSERT_GT(s.points.size(), 1000u);
  DepthClusterer d;
  d.segment(s.span(), 1800);
  ASSERT_EQ(d.clusters().size(), 1u);
  EXPECT_EQ(d.clusters().cluster(0).size(), s.points.size());
}

TEST(DepthClusterer, GivesTheSameClustersWhenAFrameIsSegmentedAgain) {
  sim::Simulator simulator(sim::load_scenario(std::string(PNLIDAR_SCENARIO_DIR) + "/atrium_stationary.yaml"), 1);
  const Scene a = render_without_floor(simulator, 100), b = render_without_floor(simulator, 900);
  DepthClusterer d;
  d.segment(a.span(), 1800);
  const auto first = d.clusters().indices();
  const auto first_offsets = d.clusters().offsets();
  EXPECT_GT(d.clusters().size(), 20u);
  d.segment(b.span(), 1800);
  d.segment(a.span(), 1800);
  EXPECT_EQ(d.clusters().indices(), first);
  EXPECT_EQ(d.clusters().offsets(), first_offsets);
}

TEST(DepthClusterer, WorksOnA64BeamScan) {
  sim::Scenario scenario = sim::load_scenario(std::string(PNLIDAR_SCENARIO_DIR) + "/atrium_stationary.yaml");
  scenario.sensor = sim::sensor_by_name("hdl64e");
  sim::Simulator simulator(std::move(scenario), 1);
  const Scene s = render_without_floor(simulator, 0);
  ASSERT_GT(s.points.size(), 20000u);  // of ~130k: most of its beams point at the floor
  DepthClusterer d;
  d.segment(s.span(), columns_for_sensor("hdl64e"));
  EXPECT_EQ(d.image().rows(), 64);
  EXPECT_EQ(d.image().collisions(), 0u);  // one return per pixel, as the simulator casts them
  // The people near the sensor are found whole: the cluster with most of a well-seen
  // person's points has nearly all of them.
  const auto ids = ids_per_cluster(d.clusters(), s);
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
