// compute(): the shared passes over a cluster, and f1-f5 and f9; f6/f7 and f8/f10 are in
// plane_histograms.cpp and slices.cpp.

#include "pnlidar/features/cluster_features.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "cluster_frame.h"

namespace pnlidar::features {

namespace {

std::span<float> block(const FeatureSet& set, std::span<float> out, int number) {
  if (!set.has(number)) return {};
  return out.subspan(set.offset(number), kFeatureDimension[std::size_t(number - 1)]);
}

[[noreturn]] void bad_point(std::uint32_t index, float x, float y, float z, float intensity) {
  throw std::invalid_argument("point " + std::to_string(index) +
                              " has a non-finite coordinate or intensity (x, y, z, intensity = " + std::to_string(x) +
                              ", " + std::to_string(y) + ", " + std::to_string(z) + ", " +
                              std::to_string(intensity) + ")");
}

// f3: the covariance (/ n) about the centroid, radial frame.
void covariance(const detail::ClusterFrame& c, std::span<float> f) {
  const double n = double(c.n);
  const double v[6] = {c.sxx / n, c.sxy / n, c.sxz / n, c.syy / n, c.syz / n, c.szz / n};
  for (int k = 0; k < 6; ++k) f[std::size_t(k)] = float(v[k]);
}

// f4: the inertia tensor of unit masses about the centroid, divided by its trace. Dividing by
// n as well would change nothing (the trace is proportional to n): the result is free of
// the cluster's size and point count, its diagonal sums to 1. No spread at all: zeros.
void inertia(const detail::ClusterFrame& c, std::span<float> f) {
  const double trace = 2.0 * (c.sxx + c.syy + c.szz);
  if (!(trace > 0)) {
    std::fill(f.begin(), f.end(), 0.0f);
    return;
  }
  const double v[6] = {(c.syy + c.szz) / trace, -c.sxy / trace, -c.sxz / trace,
                       (c.sxx + c.szz) / trace, -c.syz / trace, (c.sxx + c.syy) / trace};
  for (int k = 0; k < 6; ++k) f[std::size_t(k)] = float(v[k]);
}

// f5: the 2-D covariance (x_r, y_r; / the zone's n, about the zone's centroid) of the upper
// half (z above the middle of the cluster's height), the lower left (y_r >= 0) and the lower
// right. An empty zone gives zeros.
void zone_covariances(const detail::ClusterFrame& c, std::span<float> f) {
  struct Zone {
    double n = 0, x = 0, y = 0, xx = 0, xy = 0, yy = 0;
  } zone[3];
  const double middle = 0.5 * (c.zr_min + c.zr_max);
  for (std::size_t i = 0; i < c.n; ++i) {
    const double x = c.xr[i], y = c.yr[i];
    Zone& z = zone[c.zr[i] > middle ? 0 : y >= 0 ? 1 : 2];
    z.n += 1, z.x += x, z.y += y, z.xx += x * x, z.xy += x * y, z.yy += y * y;
  }
  // One pass is exact enough here: coordinates are already relative to the cluster's
  // centroid (metres at most), and the sums are in double.
  for (int k = 0; k < 3; ++k) {
    const Zone& z = zone[k];
    float* out = f.data() + 3 * k;
    if (z.n == 0) {
      out[0] = out[1] = out[2] = 0.0f;
      continue;
    }
    const double mx = z.x / z.n, my = z.y / z.n;
    out[0] = float(std::max(0.0, z.xx / z.n - mx * mx));
    out[1] = float(z.xy / z.n - mx * my);
    out[2] = float(std::max(0.0, z.yy / z.n - my * my));
  }
}

// f9: mean, population standard deviation, then the fraction of points in each of 25 equal
// bins over the fixed range; values outside it count in the end bins.
void intensity(const PointView& points, std::span<const std::uint32_t> members, const FeatureOptions& o,
               std::span<float> f) {
  const double n = double(members.size());
  double sum = 0;
  for (std::uint32_t i : members) sum += points.intensity(i);
  const double mean = sum / n;
  double squares = 0;
  std::fill(f.begin(), f.end(), 0.0f);
  std::uint32_t counts[kIntensityBins] = {};
  const double range = o.intensity_max - o.intensity_min;
  for (std::uint32_t i : members) {
    const double v = points.intensity(i);
    squares += (v - mean) * (v - mean);
    ++counts[detail::bin_of(v - o.intensity_min, range, kIntensityBins)];
  }
  f[0] = float(mean);
  f[1] = float(std::sqrt(squares / n));
  for (int b = 0; b < kIntensityBins; ++b) f[std::size_t(2 + b)] = float(double(counts[b]) / n);
}

}  // namespace

void compute(const FeatureSet& set, const PointView& points, std::span<const std::uint32_t> members,
             std::span<float> out, FeatureScratch& scratch, const FeatureOptions& options) {
  if (out.size() != set.dimension())
    throw std::invalid_argument("the output row has " + std::to_string(out.size()) + " values; " + set.signature() +
                                " needs " + std::to_string(set.dimension()));
  if (members.empty()) throw std::invalid_argument("the cluster has no points");
  if (!(std::isfinite(options.intensity_min) && std::isfinite(options.intensity_max) &&
        options.intensity_min < options.intensity_max))
    throw std::invalid_argument("the intensity range [" + std::to_string(options.intensity_min) + ", " +
                                std::to_string(options.intensity_max) + "] must be finite with min < max");
  const std::size_t n = members.size();

  // Pass 1: check every member, centroid, nearest range.
  double sx = 0, sy = 0, sz = 0, nearest2 = std::numeric_limits<double>::infinity();
  for (std::uint32_t i : members) {
    if (i >= points.size)
      throw std::invalid_argument("member index " + std::to_string(i) + " is outside the cloud (" +
                                  std::to_string(points.size) + " points)");
    const float x = points.x(i), y = points.y(i), z = points.z(i), v = points.intensity(i);
    if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z) && std::isfinite(v))) bad_point(i, x, y, z, v);
    sx += x, sy += y, sz += z;
    nearest2 = std::min(nearest2, double(x) * x + double(y) * y + double(z) * z);
  }
  const double cx = sx / double(n), cy = sy / double(n), cz = sz / double(n);

  // The line of sight's bearing; a cluster centred on the sensor's axis keeps the sensor's.
  const double horizontal = std::hypot(cx, cy);
  const double cb = horizontal > 0 ? cx / horizontal : 1.0, sb = horizontal > 0 ? cy / horizontal : 0.0;

  // Pass 2: radial-frame coordinates and their second moments about the centroid.
  scratch.xr.resize(n), scratch.yr.resize(n), scratch.zr.resize(n);
  detail::ClusterFrame c;
  c.n = n;
  c.zr_min = std::numeric_limits<double>::infinity();
  c.zr_max = -c.zr_min;
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = members[k];
    const double dx = points.x(i) - cx, dy = points.y(i) - cy, dz = points.z(i) - cz;
    const double x = cb * dx + sb * dy, y = cb * dy - sb * dx;
    scratch.xr[k] = x, scratch.yr[k] = y, scratch.zr[k] = dz;
    c.sxx += x * x, c.sxy += x * y, c.sxz += x * dz, c.syy += y * y, c.syz += y * dz, c.szz += dz * dz;
    c.zr_min = std::min(c.zr_min, dz), c.zr_max = std::max(c.zr_max, dz);
  }
  c.xr = scratch.xr, c.yr = scratch.yr, c.zr = scratch.zr;

  if (set.has(1)) out[set.offset(1)] = float(n);
  if (set.has(2)) out[set.offset(2)] = float(std::sqrt(nearest2));
  if (set.has(3)) covariance(c, block(set, out, 3));
  if (set.has(4)) inertia(c, block(set, out, 4));
  if (set.has(5)) zone_covariances(c, block(set, out, 5));
  if (set.has(6) || set.has(7)) detail::plane_histograms(c, block(set, out, 6), block(set, out, 7), scratch);
  if (set.has(8) || set.has(10))
    detail::slice_features(c, points, members, block(set, out, 8), block(set, out, 10), scratch);
  if (set.has(9)) intensity(points, members, options, block(set, out, 9));
}

}  // namespace pnlidar::features
