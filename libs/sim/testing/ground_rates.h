#pragma once

// Ground-removal rates on simulated scans, from the simulator's per-point ground truth: the
// share of pedestrian points a ground stage keeps and of floor points it removes, found
// through the output cloud's source_index.

#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "pnlidar/sim/simulator.hpp"
#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/point_cloud.h"

namespace pnlidar::testing {

inline std::shared_ptr<PointCloud> to_cloud(const sim::Frame& frame, const std::string& sensor) {
  auto cloud = std::make_shared<PointCloud>();
  cloud->header.sequence = frame.sequence;
  cloud->header.stamp = frame.stamp;
  cloud->header.sensor = sensor;
  cloud->has_time = true;
  cloud->points.resize(frame.points.size());
  static_assert(sizeof(sim::SimPoint) == sizeof(Point));
  if (!frame.points.empty()) std::memcpy(cloud->points.data(), frame.points.data(), frame.points.size() * sizeof(Point));
  return cloud;
}

struct GroundRates {
  std::size_t frames = 0, pedestrian = 0, pedestrian_kept = 0, floor = 0, floor_removed = 0;
  double pedestrian_kept_pct() const { return 100.0 * double(pedestrian_kept) / double(pedestrian); }
  double floor_removed_pct() const { return 100.0 * double(floor_removed) / double(floor); }
};

// Runs the stage of `stage_yaml` on every `step`-th frame of a shipped scenario.
inline GroundRates ground_rates(const std::string& stage_yaml, const std::string& scenario_file,
                                std::size_t step = 300, const std::string& sensor = "vlp16") {
  sim::Scenario scenario = sim::load_scenario(std::string(PNLIDAR_SCENARIO_DIR) + "/" + scenario_file);
  scenario.sensor = sim::sensor_by_name(sensor);
  sim::Simulator simulator(std::move(scenario), 1);
  StageHarness h(stage_yaml);
  GroundRates rates;
  sim::Frame frame;
  std::vector<std::uint8_t> kept;
  for (std::size_t k = 0; k < simulator.frame_count(); k += step) {
    simulator.render(k, frame);
    h.push("cloud", to_cloud(frame, sensor));
    h.run();
    auto out = h.output<PointCloud>("cloud");
    kept.assign(frame.points.size(), 0);
    for (std::size_t i = 0; i < out->points.size(); ++i) kept.at(out->original_index(i)) = 1;
    for (std::size_t i = 0; i < frame.points.size(); ++i) {
      const auto cls = sim::PointClass(frame.point_class[i]);
      if (cls == sim::PointClass::pedestrian) {
        ++rates.pedestrian;
        rates.pedestrian_kept += kept[i];
      } else if (cls == sim::PointClass::floor) {
        ++rates.floor;
        rates.floor_removed += !kept[i];
      }
    }
    ++rates.frames;
  }
  return rates;
}

}  // namespace pnlidar::testing
