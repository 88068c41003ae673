#pragma once

// Test helpers: small clouds, an O(n²) brute-force clusterer that applies the distance rule
// literally, and a readable description of how two partitions differ.

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "pnlidar/clustering/clusterers.h"
#include "pnlidar/clustering/types.h"

namespace pnlidar::clustering::test {

struct Xyz {
  float x, y, z;
};

inline CloudView view(const std::vector<Xyz>& pts) { return {&pts[0].x, pts.size(), 3}; }
inline CloudView view_or_empty(const std::vector<Xyz>& pts) {
  return pts.empty() ? CloudView{nullptr, 0, 3} : view(pts);
}

// Every pair tested with squared_distance < squared_threshold, union-find, canonical output.
Clusters brute_force(const CloudView& cloud, double tolerance, const SizeLimits& limits);
// Adaptive clustering by brute force: pairs within one ring at the ring's tolerance and,
// with merging, pairs across rings at the inner ring's tolerance.
Clusters brute_force_adaptive(const CloudView& cloud, const AdaptiveConfig& config);

// "" when equal, else what differs (cluster counts, first differing clusters).
std::string describe_difference(const Clusters& expected, const Clusters& actual);

// Points scattered in a box: uniform, plus clumps (dense blobs), plus a lattice with spacing
// exactly `lattice` (distances that hit the tolerance exactly when lattice == tolerance).
std::vector<Xyz> random_cloud(std::mt19937& rng, std::size_t uniform, std::size_t clumps, float box, float lattice);

// A vertical cylinder of points (a person), rings of points every dz, every da radians.
void add_person(std::vector<Xyz>& pts, float cx, float cy, float radius = 0.25f, float z0 = -0.7f,
                float height = 1.7f, float step = 0.05f);

}  // namespace pnlidar::clustering::test
