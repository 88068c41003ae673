#pragma once

// Checks every clusterer's output must pass, for stage tests. Header-only, for test
// executables that link GoogleTest.

#include <cstddef>
#include <vector>

#include <gtest/gtest.h>

#include "pnlidar/types/clusters.h"

namespace pnlidar::testing {

// Every cluster holds valid indices into its cloud, within [min_points, max_points], and no
// point is in two clusters. Returns how many points the clusters cover.
inline std::size_t expect_disjoint_clusters(const ClusterList& clusters, std::size_t min_points,
                                            std::size_t max_points) {
  const std::size_t n = clusters.cloud ? clusters.cloud->points.size() : 0;
  std::vector<bool> seen(n, false);
  std::size_t covered = 0;
  for (std::size_t k = 0; k < clusters.size(); ++k) {
    const auto members = clusters.points_of(k);
    EXPECT_GE(members.size(), min_points) << "cluster " << k;
    EXPECT_LE(members.size(), max_points) << "cluster " << k;
    for (std::uint32_t i : members) {
      if (i >= n) {
        ADD_FAILURE() << "cluster " << k << " holds point " << i << " of a " << n << "-point cloud";
        continue;
      }
      EXPECT_FALSE(seen[i]) << "point " << i << " in two clusters";
      seen[i] = true;
      ++covered;
    }
  }
  return covered;
}

}  // namespace pnlidar::testing
