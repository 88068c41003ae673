#pragma once

// Simulated test scenes for the range-image clusterers: rendered with the built-in simulator,
// the floor taken out by its per-point ground truth, so a test sees the clusterer alone.

#include <algorithm>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "pnlidar/sim/simulator.hpp"

namespace pnlidar::seg::testing {

struct Scene {
  sim::Frame frame;
  std::vector<sim::SimPoint> points;   // the non-floor points
  std::vector<std::uint32_t> source;   // their index in frame.points
  std::span<const sim::SimPoint> span() const { return points; }
};

inline Scene render_without_floor(sim::Simulator& simulator, std::size_t frame_index) {
  Scene s;
  simulator.render(frame_index, s.frame);
  for (std::size_t i = 0; i < s.frame.points.size(); ++i)
    if (s.frame.point_class[i] != std::uint8_t(sim::PointClass::floor)) {
      s.points.push_back(s.frame.points[i]);
      s.source.push_back(std::uint32_t(i));
    }
  return s;
}

inline Scene render_without_floor(const std::string& scenario_yaml) {
  sim::Simulator simulator(sim::parse_scenario(scenario_yaml, "test scene"), 1);
  return render_without_floor(simulator, 0);
}

// A VLP-16 0.8 m above the floor at the origin, in a hall whose walls are far behind.
inline std::string hall(const std::string& body) {
  return "name: scene\nframes: 1\nsensor: {model: vlp16, mount_height: 0.8}\nrobot: {pose: [0, 0, 0]}\n" + body;
}

// Two people standing side by side facing the sensor, `gap` metres apart (centre to
// centre), `range` metres ahead: ids 1 (y < 0) and 2.
inline std::string two_people(double range, double gap) {
  return hall("room: {bounds: [-10, -10, 20, 10], wall_height: 4}\npeople:\n"
              "  - {kind: standing, at: [" + std::to_string(range) + ", " + std::to_string(-gap / 2) +
              "], heading: 180, height: 1.75}\n"
              "  - {kind: standing, at: [" + std::to_string(range) + ", " + std::to_string(gap / 2) +
              "], heading: 180, height: 1.70}\n");
}

// A 6 m wide, 3 m high flat wall 5 m ahead, and nothing else but the floor.
inline std::string flat_wall() {
  return hall("objects:\n  - {type: wall, from: [5, -3], to: [5, 3], height: 3}\n");
}

// For each cluster: how many of its points are on each object id (0 = static scene).
template <class Clusters>
std::vector<std::map<std::int32_t, std::size_t>> ids_per_cluster(const Clusters& clusters, const Scene& s) {
  std::vector<std::map<std::int32_t, std::size_t>> out(clusters.size());
  for (std::size_t k = 0; k < clusters.size(); ++k)
    for (std::uint32_t i : clusters.cluster(k)) ++out[k][s.frame.instance[s.source[i]]];
  return out;
}

inline std::size_t points_of(const Scene& s, std::int32_t id) {
  std::size_t n = 0;
  for (std::uint32_t i : s.source) n += s.frame.instance[i] == id;
  return n;
}

// People 1 and 2 each lie (95% or more) in one cluster, and no cluster holds both.
inline void expect_people_apart(const Scene& s, const std::vector<std::map<std::int32_t, std::size_t>>& ids) {
  for (std::int32_t person : {1, 2}) {
    const std::size_t total = points_of(s, person);
    ASSERT_GT(total, 50u) << "person " << person << " barely seen";
    std::size_t best = 0;
    for (const auto& m : ids)
      if (m.count(person)) best = std::max(best, m.at(person));
    EXPECT_GE(double(best), 0.95 * double(total)) << "person " << person << " is split";
  }
  for (const auto& m : ids) EXPECT_FALSE(m.count(1) && m.count(2)) << "the two people share a cluster";
}

}  // namespace pnlidar::seg::testing
