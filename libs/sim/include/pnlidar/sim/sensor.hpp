#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace pnlidar::sim {

// A spinning multi-beam LiDAR: one ray per (column, ring) per sweep.
struct SensorModel {
  std::string name;
  std::vector<float> elevation_deg;  // ascending; ring r fires at elevation_deg[r]
  int columns = 0;                   // azimuth steps per revolution
  double rate_hz = 10.0;             // revolutions per second
  double min_range = 0.0;            // metres; nearer surfaces block the beam but give no point
  double max_range = 0.0;            // metres; nothing is returned from beyond
  double range_noise_sigma = 0.0;    // metres, Gaussian along the beam
  double dropout_prob = 0.0;         // chance that a beam which hits something returns nothing

  int rings() const { return static_cast<int>(elevation_deg.size()); }
  std::size_t rays_per_sweep() const {
    return static_cast<std::size_t>(columns) * elevation_deg.size();
  }
};

// "vlp16", "hdl32e", "hdl64e", "os1-64", "os1-128" (case, '-' and '_' are ignored).
// Throws std::invalid_argument listing the known names.
SensorModel sensor_by_name(std::string_view name);

std::span<const std::string_view> known_sensor_names();

}  // namespace pnlidar::sim
