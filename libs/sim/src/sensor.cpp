#include "pnlidar/sim/sensor.hpp"

#include <array>
#include <cctype>
#include <stdexcept>

namespace pnlidar::sim {
namespace {

constexpr std::array<std::string_view, 5> kKnownNames = {"vlp16", "hdl32e", "hdl64e", "os1-64",
                                                         "os1-128"};

std::string normalised(std::string_view name) {
  std::string key;
  for (char c : name) {
    if (c == '-' || c == '_' || c == ' ') continue;
    key.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  }
  return key;
}

std::vector<float> evenly_spaced(float lowest, float highest, int count) {
  std::vector<float> elevations(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    elevations[static_cast<std::size_t>(i)] =
        lowest + (highest - lowest) * static_cast<float>(i) / static_cast<float>(count - 1);
  }
  return elevations;
}

// HDL-64E S2 nominal layout (Velodyne manual; KITTI's sensor): 26.8 deg of field, an upper
// block of 32 lasers from +2.0 to -8.33 deg in 1/3 deg steps and a lower block of 32 from
// -8.83 to -24.8 deg (~0.52 deg steps). Real units differ by a few tenths per laser.
std::vector<float> hdl64e_elevations() {
  std::vector<float> elevations = evenly_spaced(-24.8f, -8.83f, 32);
  for (int i = 31; i >= 0; --i) elevations.push_back(2.0f - static_cast<float>(i) / 3.0f);
  return elevations;
}

}  // namespace

std::span<const std::string_view> known_sensor_names() { return kKnownNames; }

SensorModel sensor_by_name(std::string_view name) {
  const std::string key = normalised(name);
  SensorModel model;
  if (key == "vlp16") {
    // 0.2 deg azimuth steps at 10 Hz; 3 cm accuracy (spec) ~ 1.5 cm sigma.
    model = {"vlp16", evenly_spaced(-15.0f, 15.0f, 16), 1800, 10.0, 0.4, 100.0, 0.015, 0.005};
  } else if (key == "hdl32e") {
    model = {"hdl32e", evenly_spaced(-30.67f, 10.67f, 32), 2160, 10.0, 0.5, 100.0, 0.01, 0.005};
  } else if (key == "hdl64e") {
    // ~1.33 M points/s over 64 beams at 10 Hz gives ~2083 columns (0.173 deg).
    model = {"hdl64e", hdl64e_elevations(), 2083, 10.0, 0.9, 120.0, 0.01, 0.005};
  } else if (key == "os164") {
    model = {"os1-64", evenly_spaced(-22.5f, 22.5f, 64), 1024, 10.0, 0.3, 120.0, 0.015, 0.005};
  } else if (key == "os1128") {
    model = {"os1-128", evenly_spaced(-22.5f, 22.5f, 128), 2048, 10.0, 0.3, 120.0, 0.015, 0.005};
  } else {
    std::string message = "unknown sensor '" + std::string(name) + "'; known sensors:";
    for (std::string_view known : kKnownNames) message.append(" ").append(known);
    throw std::invalid_argument(message);
  }
  return model;
}

}  // namespace pnlidar::sim
