#pragma once

// Internal: what the feature computations share about one cluster once its points are in
// the radial frame, and the small pieces of 2-D geometry they all use.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>

#include "pnlidar/features/cluster_features.h"

namespace pnlidar::features::detail {

struct ClusterFrame {
  std::size_t n = 0;
  std::span<const double> xr, yr, zr;  // per member, radial frame (centroid at the origin)
  double zr_min = 0, zr_max = 0;
  // Sums over the members of the products of radial coordinates (second moments, not / n).
  double sxx = 0, sxy = 0, sxz = 0, syy = 0, syz = 0, szz = 0;
};

// A unit vector along the major axis of the 2-D scatter [[a, b], [b, c]] (a = Σx², b = Σxy,
// c = Σy², any common scale). An isotropic scatter has no major axis: it gives (1, 0).
struct Axis2 {
  double x = 1, y = 0;
};
inline Axis2 major_axis(double a, double b, double c) {
  const double half_diff = 0.5 * (a - c);
  const double r = std::hypot(half_diff, b);  // half the eigenvalue gap
  if (!(r > 0)) return {};
  // (lambda1 - c, b) and (b, lambda1 - a) are both eigenvectors of lambda1 = (a+c)/2 + r;
  // take the one whose large component is r + |half_diff|, never a difference of near equals.
  double ux, uy;
  if (half_diff >= 0) ux = r + half_diff, uy = b;
  else ux = b, uy = r - half_diff;
  const double norm = std::hypot(ux, uy);
  return {ux / norm, uy / norm};
}

// Bin of `offset` (value minus the range's minimum) among `bins` equal bins spanning
// `extent`. The maximum falls in the last bin; a zero extent puts everything in bin 0.
inline int bin_of(double offset, double extent, int bins) {
  if (!(extent > 0)) return 0;
  const double t = offset / extent * double(bins);
  if (!(t > 0)) return 0;
  return std::min(bins - 1, int(t));
}

// f6, f7 into the two blocks (either may be empty when the set lacks it).
void plane_histograms(const ClusterFrame& c, std::span<float> main_plane, std::span<float> secondary_plane,
                      FeatureScratch& scratch);

// f8, f10 into the two blocks (either may be empty). `points` and `members` give the
// sensor-frame coordinates that the slice centroids' distances (f10) are measured in.
void slice_features(const ClusterFrame& c, const PointView& points, std::span<const std::uint32_t> members,
                    std::span<float> slices, std::span<float> slice_distance, FeatureScratch& scratch);

}  // namespace pnlidar::features::detail
