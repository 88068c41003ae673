#pragma once

// Synthetic scans for the refinement tests: objects sampled as a spinning LiDAR at the origin
// sees them (only the surfaces facing the sensor, rings every few centimetres), floor at
// z = -0.8 (the sensor 0.8 m up).

#include <cstdint>
#include <vector>

#include "pnlidar/clustering/types.h"

namespace pnlidar::refine::testing {

constexpr float kFloor = -0.8f;

struct Scene {
  std::vector<float> xyz;                 // x y z per point
  std::vector<std::int32_t> object;       // per point: which add_* call made it (0, 1, ...)
  std::int32_t objects = 0;

  clustering::CloudView view() const { return {xyz.data(), xyz.size() / 3, 3}; }
  std::size_t size() const { return object.size(); }
  // The points of the given objects, ascending: one input cluster.
  std::vector<std::uint32_t> points_of(std::initializer_list<std::int32_t> ids) const;

  // A person standing at (x, y): a body cylinder (radius 0.2) up to the shoulders and a head
  // (radius 0.1) for the last 0.25 m. Returns the object id.
  std::int32_t add_person(float x, float y, float height = 1.75f, float base = kFloor);
  // A vertical wall from (x0, y0) to (x1, y1), `height` tall from the floor.
  std::int32_t add_wall(float x0, float y0, float x1, float y1, float height);
  // An axis-aligned box's faces that the sensor sees (a trolley, a desk): centre, size.
  std::int32_t add_box(float cx, float cy, float sx, float sy, float height, float base = kFloor);
  // Floor returns in a disc around (x, y), `radius` m.
  std::int32_t add_floor(float x, float y, float radius);
};

// Clusters made of lists of point indices.
clustering::Clusters clusters_of(const std::vector<std::vector<std::uint32_t>>& lists);

// The output cluster holding most of `object`'s points, its share of them, and the share
// of that cluster which is the object (purity).
struct Match {
  std::size_t cluster = 0;
  double recall = 0, purity = 0;
};
Match best_match(const Scene& s, const clustering::Clusters& out, std::int32_t object);

}  // namespace pnlidar::refine::testing
