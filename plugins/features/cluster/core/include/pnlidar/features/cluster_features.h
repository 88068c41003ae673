#pragma once

// The cluster features f1..f10 of Yan, Duckett & Bellotto (2020), Table 1, after
// Navarro-Serment et al. (f1-f7) and Kidono et al. (f8, f9), computed from a cluster's
// points. Framework-free. The definitions, and every choice they needed, are in the README.
//
// Geometry (f3-f8) is expressed in the cluster's radial frame: origin at the centroid, x_r
// along the horizontal line of sight from the sensor to the centroid, y_r across it (to the
// left), z up. So a cluster seen at another bearing, at the same range, gives the same
// values; f2 and f10 measure the range on purpose.

#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

#include "pnlidar/features/feature_set.h"

namespace pnlidar::features {

// Points as floats x, y, z, intensity at the start of every `stride` floats (pnlidar::Point
// and the simulator's SimPoint: 6; plain x y z i: 4).
struct PointView {
  const float* data = nullptr;
  std::size_t size = 0;
  std::size_t stride = 4;

  float x(std::size_t i) const { return data[i * stride]; }
  float y(std::size_t i) const { return data[i * stride + 1]; }
  float z(std::size_t i) const { return data[i * stride + 2]; }
  float intensity(std::size_t i) const { return data[i * stride + 3]; }
};

// A view of any standard-layout point type whose first four members are float x, y, z,
// intensity, in that order.
template <class P>
PointView view_of(std::span<const P> points) {
  static_assert(std::is_standard_layout_v<P> && sizeof(P) % sizeof(float) == 0);
  static_assert(offsetof(P, x) == 0 && offsetof(P, y) == sizeof(float) && offsetof(P, z) == 2 * sizeof(float) &&
                    offsetof(P, intensity) == 3 * sizeof(float),
                "the point type must start with float x, y, z, intensity");
  if (points.empty()) return {};
  return {&points.data()->x, points.size(), sizeof(P) / sizeof(float)};
}

struct FeatureOptions {
  // f9's histogram covers this fixed range of intensities in 25 equal bins; values outside
  // count in the end bins. Must be finite with min < max.
  double intensity_min = 0.0;
  double intensity_max = 255.0;
};

// Buffers reused from cluster to cluster: once they have grown to the largest cluster seen,
// compute() allocates nothing. One per thread.
struct FeatureScratch {
  std::vector<double> xr, yr, zr;           // radial-frame coordinates of the members
  std::vector<double> main, secondary;      // horizontal coordinates on the PC planes (f6, f7)
  std::vector<std::uint32_t> by_slice;      // member positions grouped by slice (f8)
};

// Writes the features of `set` for the cluster made of points[members[0..]] into `out`
// (size set.dimension(), canonical order). Throws std::invalid_argument for an empty
// cluster, a member index outside `points`, a point with a non-finite coordinate or
// intensity (naming its index), a wrong output size or bad options.
void compute(const FeatureSet& set, const PointView& points, std::span<const std::uint32_t> members,
             std::span<float> out, FeatureScratch& scratch, const FeatureOptions& options = {});

// The number of bins of the 2-D histograms and of the slices, for readers of a row.
inline constexpr int kMainPlaneRows = 14, kMainPlaneCols = 7;       // f6: 14 vertical x 7 horizontal
inline constexpr int kSecondaryPlaneRows = 9, kSecondaryPlaneCols = 5;  // f7: 9 x 5
inline constexpr int kSlices = 10;                                  // f8, f10
inline constexpr int kIntensityBins = 25;                           // f9

}  // namespace pnlidar::features
