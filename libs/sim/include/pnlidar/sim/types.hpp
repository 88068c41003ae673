#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace pnlidar::sim {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

// A pose on the flat floor, lifted to the sensor height: the sensor never rolls or pitches.
struct Pose {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double yaw = 0.0;  // radians, counter-clockwise from the world x axis
};

// One return in the sensor frame (x forward, y left, z up, origin at the optical centre).
// Layout is fixed (24 bytes, no padding) so that adapters can copy it in bulk.
struct SimPoint {
  float x;
  float y;
  float z;
  float intensity;  // 0..255, integer-valued
  float time;       // seconds since the start of the sweep
  std::uint16_t ring;  // 0 = lowest beam
  std::uint16_t reserved;
};
static_assert(sizeof(SimPoint) == 24, "SimPoint must stay 24 bytes");

// What surface a point came from. Values are stable: they are written to files.
enum class PointClass : std::uint8_t {
  background = 0,  // static scene not covered below
  floor = 1,
  ceiling = 2,
  wall = 3,
  pillar = 4,
  glass = 5,
  furniture = 6,  // tables, chairs, benches, bins, counters
  plant = 7,
  trolley = 8,
  pedestrian = 9,
};
inline constexpr int kPointClassCount = 10;

std::string_view to_string(PointClass point_class);

struct Box3f {
  std::array<float, 3> min{0.0f, 0.0f, 0.0f};
  std::array<float, 3> max{0.0f, 0.0f, 0.0f};
};

}  // namespace pnlidar::sim
