// Features of simulated people and wall patches (the built-in VLP-16 simulator, tiny scene):
// a person has depth and mixed reflectance, a wall patch is flat and of one material.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "pnlidar/features/cluster_features.h"
#include "pnlidar/sim/simulator.hpp"

namespace pnlidar::features {
namespace {

struct Cluster {
  std::vector<std::uint32_t> members;
  double range = 0;  // of the true centroid (people only)
};

struct Scan {
  sim::Frame frame;
  std::vector<Cluster> people, walls;
};

// Frames 0, 5, 10, 15: each visible pedestrian above the floor with at least 20 points, and
// up to 3 wall patches: the wall points within 0.3 m (horizontally) of a wall point 3-10 m
// away, between the floor and 0.9 m above the sensor, as tall as a person.
std::vector<Scan> scans() {
  sim::Simulator simulator(sim::load_scenario(std::string(PNLIDAR_SCENARIO_DIR) + "/tiny.yaml"), 1);
  std::vector<Scan> out;
  for (std::size_t k : {0u, 5u, 10u, 15u}) {
    Scan s;
    simulator.render(k, s.frame);
    const auto& f = s.frame;
    std::map<int, Cluster> people;
    for (std::uint32_t i = 0; i < f.points.size(); ++i)
      if (f.point_class[i] == std::uint8_t(sim::PointClass::pedestrian) && f.points[i].z > -0.75f)
        people[f.instance[i]].members.push_back(i);
    for (const auto& o : f.objects) {
      auto it = people.find(o.id);
      if (it == people.end() || it->second.members.size() < 20) continue;
      it->second.range = std::sqrt(o.centroid[0] * o.centroid[0] + o.centroid[1] * o.centroid[1] +
                                   o.centroid[2] * o.centroid[2]);
      s.people.push_back(it->second);
    }
    auto is_wall = [&](std::uint32_t i) {
      return f.point_class[i] == std::uint8_t(sim::PointClass::wall) && f.points[i].z > -0.75f &&
             f.points[i].z < 0.9f;
    };
    for (std::uint32_t seed = 0; seed < f.points.size() && s.walls.size() < 3; seed += 211) {
      const auto& p = f.points[seed];
      if (!is_wall(seed) || std::hypot(p.x, p.y) < 3 || std::hypot(p.x, p.y) > 10) continue;
      Cluster patch;
      for (std::uint32_t j = 0; j < f.points.size(); ++j)
        if (is_wall(j) && std::hypot(f.points[j].x - p.x, f.points[j].y - p.y) < 0.3) patch.members.push_back(j);
      if (patch.members.size() >= 50) s.walls.push_back(patch);
    }
    out.push_back(std::move(s));
  }
  return out;
}

struct Row {
  std::vector<float> v;
  const FeatureSet& set;
  std::span<const float> f(int k) const {
    return std::span<const float>(v).subspan(set.offset(k), kFeatureDimension[std::size_t(k - 1)]);
  }
  // Minor over major eigenvalue of the horizontal covariance (f3's xx, xy, yy): 0 for a
  // vertical plane, 1 for a round cross-section.
  double flatness() const {
    const auto c = f(3);
    const double mean = 0.5 * (c[0] + c[3]), r = std::hypot(0.5 * (c[0] - c[3]), double(c[1]));
    return (mean - r) / (mean + r);
  }
};

class SimulatedClusters : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { scans_ = new std::vector<Scan>(scans()); }
  static void TearDownTestSuite() { delete scans_; }
  Row row(const Scan& s, const Cluster& c) {
    Row r{std::vector<float>(all_.dimension()), all_};
    compute(all_, view_of(std::span<const sim::SimPoint>(s.frame.points)), c.members, r.v, scratch_);
    return r;
  }
  static std::vector<Scan>* scans_;
  const FeatureSet all_ = FeatureSet::all();
  FeatureScratch scratch_;
};
std::vector<Scan>* SimulatedClusters::scans_ = nullptr;

TEST_F(SimulatedClusters, ThereAreEnoughOfEach) {
  std::size_t people = 0, walls = 0;
  for (const auto& s : *scans_) people += s.people.size(), walls += s.walls.size();
  EXPECT_GE(people, 6u);
  EXPECT_GE(walls, 6u);
}

TEST_F(SimulatedClusters, APersonHasDepthAWallPatchHasNone) {
  for (const auto& s : *scans_) {
    for (const auto& p : s.people) EXPECT_GT(row(s, p).flatness(), 0.03) << "person, frame " << s.frame.sequence;
    for (const auto& w : s.walls) EXPECT_LT(row(s, w).flatness(), 0.03) << "wall, frame " << s.frame.sequence;
  }
}

TEST_F(SimulatedClusters, AWallIsOneMaterialAPersonIsNot) {
  for (const auto& s : *scans_) {
    for (const auto& p : s.people) EXPECT_GT(row(s, p).f(9)[1], 8.0f) << "person, frame " << s.frame.sequence;
    for (const auto& w : s.walls) EXPECT_LT(row(s, w).f(9)[1], 3.0f) << "wall, frame " << s.frame.sequence;
  }
}

TEST_F(SimulatedClusters, APersonsSlicesAreAtItsRangeAndItsHistogramsSumToOne) {
  for (const auto& s : *scans_)
    for (const auto& p : s.people) {
      const Row r = row(s, p);
      EXPECT_LE(r.f(2)[0], p.range);
      int occupied = 0;
      for (float d : r.f(10)) {
        if (d == 0.0f) continue;
        ++occupied;
        EXPECT_NEAR(d, p.range, 0.5) << "frame " << s.frame.sequence;
      }
      EXPECT_GE(occupied, 2);
      float h6 = 0, h7 = 0;
      for (float v : r.f(6)) h6 += v;
      for (float v : r.f(7)) h7 += v;
      EXPECT_NEAR(h6, 1.0f, 1e-5f);
      EXPECT_NEAR(h7, 1.0f, 1e-5f);
    }
}

}  // namespace
}  // namespace pnlidar::features
