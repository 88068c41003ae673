#pragma once

// Checks every filter's output cloud must pass, for stage tests. Header-only, for test
// executables that link GoogleTest.

#include <cstddef>
#include <cstring>

#include <gtest/gtest.h>

#include "pnlidar/types/point_cloud.h"

namespace pnlidar::testing {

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
