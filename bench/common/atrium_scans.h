#pragma once

// The simulated scans the ground and segmentation benchmarks time: atrium_stationary seen by
// `sensor`, VLP-16 frames 0, 100, ..., 2400 and other sensors 10 frames 250 apart, rendered
// once per sensor. Needs pnlidar::simulator_core and pnlidar::simulator_testing.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ground_rates.h"  // pnlidar::testing::to_cloud
#include "pnlidar/sim/simulator.hpp"
#include "pnlidar/types/point_cloud.h"

namespace pnlidar::bench {

inline const std::vector<std::shared_ptr<PointCloud>>& atrium_scans(const std::string& sensor) {
  static std::map<std::string, std::vector<std::shared_ptr<PointCloud>>> cache;
  if (auto it = cache.find(sensor); it != cache.end()) return it->second;
  sim::Scenario scenario = sim::load_scenario(std::string(PNLIDAR_SIM_SCENARIO_DIR) + "/atrium_stationary.yaml");
  scenario.sensor = sim::sensor_by_name(sensor);
  sim::Simulator simulator(std::move(scenario), 1);
  const std::size_t count = sensor == "vlp16" ? 25 : 10, step = sensor == "vlp16" ? 100 : 250;
  std::vector<std::shared_ptr<PointCloud>> out;
  sim::Frame frame;
  for (std::size_t k = 0; k < count; ++k) {
    simulator.render(k * step, frame);
    out.push_back(testing::to_cloud(frame, sensor));
  }
  return cache.emplace(sensor, std::move(out)).first->second;
}

}  // namespace pnlidar::bench
