#pragma once

// fast == pcl on whole scans: every variant clusters the scan both ways and the partitions
// must be equal. Shared by the equivalence test binaries.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "pnlidar/clustering/clusterers.h"
#include "pnlidar/clustering/pcl_clusterers.h"
#include "test_clouds.h"

namespace pnlidar::clustering::test {

inline double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// What each scan is clustered with; every variant runs fast and pcl.
struct Variant {
  std::string name;
  bool adaptive;
  AdaptiveConfig config;
  double tolerance = 0.5;
  SizeLimits limits{5, 30000};
};

inline std::vector<Variant> vlp16_variants() {
  std::vector<Variant> v;
  v.push_back({"adaptive", true, {}});
  AdaptiveConfig merged;
  merged.merge_ring_borders = true;
  v.push_back({"adaptive+merge", true, merged});
  AdaptiveConfig flat;
  flat.range_mode = RangeMode::k2d;
  flat.limits = {1, 30000};
  v.push_back({"adaptive 2d min1", true, flat});
  v.push_back({"euclidean 0.5", false, {}, 0.5, {5, 30000}});
  v.push_back({"euclidean 0.2 min1", false, {}, 0.2, {1, 1u << 30}});
  return v;
}

struct Tally {
  int scans = 0, comparisons = 0;
};
inline Tally tally;

// Clusters `cloud` with every variant both ways and checks the partitions are equal.
inline void compare(const std::string& what, const CloudView& cloud, const std::vector<Variant>& variants) {
  static FastEuclidean fe;
  static FastAdaptive fa;
  static PclEuclidean pe;
  static PclAdaptive pa;
  ++tally.scans;
  for (const Variant& v : variants) {
    Clusters fast, ref;
    auto t0 = std::chrono::steady_clock::now();
    if (v.adaptive) fa.cluster(cloud, v.config, fast);
    else fe.cluster(cloud, v.tolerance, v.limits, fast);
    const double fast_ms = ms_since(t0);
    t0 = std::chrono::steady_clock::now();
    if (v.adaptive) pa.cluster(cloud, v.config, ref);
    else pe.cluster(cloud, v.tolerance, v.limits, ref);
    const double pcl_ms = ms_since(t0);
    ++tally.comparisons;
    EXPECT_EQ(describe_difference(ref, fast), "") << what << ", " << v.name;
    std::printf("  %-34s %-20s %7zu pts %5zu clusters %7zu in clusters  fast %7.2f ms  pcl %8.1f ms\n",
                what.c_str(), v.name.c_str(), cloud.size, ref.size(), ref.indices.size(), fast_ms, pcl_ms);
  }
}

// Prints how many scans and comparisons the binary made.
class Summary : public ::testing::Environment {
 public:
  void TearDown() override { std::printf("fast == pcl: %d scans, %d comparisons\n", tally.scans, tally.comparisons); }
};

inline std::vector<Xyz> above(const std::vector<Xyz>& pts, float z_min) {
  std::vector<Xyz> out;
  for (const auto& p : pts)
    if (p.z > z_min) out.push_back(p);
  return out;
}

}  // namespace pnlidar::clustering::test
