#pragma once

// Checks every filter's output cloud must pass, and the scan the ground filters' stage tests
// share, for stage tests. Header-only, for test executables that link GoogleTest.

#include <cstddef>
#include <cstring>
#include <memory>

#include <gtest/gtest.h>

#include "pnlidar/types/point_cloud.h"

namespace pnlidar::testing {

// A floor at z = -0.8 m over [-half_width, half_width]² every `step` m (rippled by ±`ripple`
// m, point after point), and a pole from -0.7 to 1.0 m standing on it at (3, 1), ring 3.
inline std::shared_ptr<PointCloud> floor_and_pole(float half_width, float step, float ripple = 0.0f) {
  auto cloud = std::make_shared<PointCloud>();
  cloud->header.sequence = 9;
  cloud->header.sensor = "vlp16";
  int k = 0;
  for (float x = -half_width; x <= half_width; x += step)
    for (float y = -half_width; y <= half_width; y += step)
      cloud->points.push_back({x, y, -0.8f + ripple * float((k++ % 3) - 1), 1.0f, 0.0f, 0, 0});
  for (float z = -0.7f; z <= 1.0f; z += 0.05f) cloud->points.push_back({3.0f, 1.0f, z, 2.0f, 0.0f, 3, 0});
  return cloud;
}

// Every point of `out` maps through source_index to the point of the original scan `scan`
// it was copied from, unchanged. Returns false (after reporting the first bad point) when
// one does not.
inline bool expect_maps_to_original(const PointCloud& out, const PointCloud& scan) {
  for (std::size_t i = 0; i < out.points.size(); ++i) {
    const std::uint32_t original = out.original_index(i);
    if (original >= scan.points.size()) {
      ADD_FAILURE() << "point " << i << " maps to " << original << " of a " << scan.points.size() << "-point scan";
      return false;
    }
    if (std::memcmp(&out.points[i], &scan.points[original], sizeof(Point)) != 0) {
      ADD_FAILURE() << "point " << i << " differs from point " << original << " of the scan it maps to";
      return false;
    }
  }
  return true;
}

}  // namespace pnlidar::testing
