#pragma once

// Depth clustering (Bogoslavskyi & Stachniss, IROS 2016 / PFG 2017) on a range image.
// Framework-free.
//
// Two neighbouring pixels belong to one object when the angle beta between the farther
// beam and the line joining the two points is large:
//   beta = atan2(d2 sin(alpha), d1 - d2 cos(alpha)) > theta
// with d1 >= d2 their ranges and alpha the angle between the two beams. Connected
// components of that relation, over the 4-neighbourhood (with wrap-around in azimuth), are
// the clusters.

#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "pnlidar/range_image/cluster_assembly.h"
#include "pnlidar/range_image/range_image.h"

namespace pnlidar::seg {

struct DepthClusterParams {
  double angle_deg = 10.0;       // theta
  std::size_t min_points = 5;    // clusters with fewer points are dropped
  std::size_t max_points = 30000;
  // A pixel's neighbour is the nearest occupied pixel within this many rows below/above
  // and columns left/right (1 and 1: the paper's 4-neighbourhood of adjacent pixels).
  int neighbour_rows = 1;
  int neighbour_cols = 1;
};

class DepthClusterer {
 public:
  explicit DepthClusterer(DepthClusterParams params = {});

  // Clusters `points` (float x, y, z and an integer ring) on a range image of `columns`
  // azimuth bins. Results stay valid until the next call.
  template <class P>
  void segment(std::span<const P> points, int columns);

  const ClusterAssembler& clusters() const { return clusters_; }
  const RangeImage& image() const { return image_; }
  const DepthClusterParams& params() const { return params_; }

  // The beta test for two ranges whose beams are one column step apart.
  bool same_object_at_step(float ra, float rb) const {
    const double d1 = ra > rb ? ra : rb, d2 = ra > rb ? rb : ra;
    const double num = d2 * step_sin_, den = d1 - d2 * step_cos_;
    return den <= 0.0 || num * num > tan2_ * den * den;
  }

  // The beta test for two points given by their coordinates and ranges.
  bool same_object(float ax, float ay, float az, float ra, float bx, float by, float bz, float rb) const {
    const double dot = double(ax) * bx + double(ay) * by + double(az) * bz;
    const double cx = double(ay) * bz - double(az) * by;
    const double cy = double(az) * bx - double(ax) * bz;
    const double cz = double(ax) * by - double(ay) * bx;
    const double d1 = ra > rb ? ra : rb;
    // tan(beta) = |a x b| / (d1^2 - a.b); beta >= 90 deg when the denominator is <= 0.
    const double den = d1 * d1 - dot;
    if (den <= 0.0) return true;
    return cx * cx + cy * cy + cz * cz > tan2_ * den * den;
  }

 private:
  void link_pixels();
  bool pixels_join(std::size_t p, std::size_t q) const {
    const PixelPoint &a = image_.at(p), &b = image_.at(q);
    return same_object(a.x, a.y, a.z, a.range, b.x, b.y, b.z, b.range);
  }

  DepthClusterParams params_;
  double tan2_ = 0;
  double step_sin_ = 0, step_cos_ = 1;  // of the current image's column step
  RangeImage image_;
  UnionFind sets_;
  std::vector<std::int32_t> label_;
  ClusterAssembler clusters_;
};

template <class P>
void DepthClusterer::segment(std::span<const P> points, int columns) {
  image_.build(points, columns);
  step_sin_ = std::sin(2 * 3.14159265358979323846 / image_.cols());
  step_cos_ = std::cos(2 * 3.14159265358979323846 / image_.cols());
  link_pixels();
  // Every point takes its pixel's label. A second point in an occupied pixel (a collision,
  // a dual return) joins only if it passes the test against the pixel's point as if it sat
  // one column away (alpha = the column step): the two beams are too close to tell apart.
  label_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::int32_t pix = image_.pixel_of(i);
    if (pix < 0) {
      label_[i] = -1;
      continue;
    }
    const std::size_t q = std::size_t(pix);
    const bool joins = image_.point_at(q) == std::int32_t(i) ||
                       same_object_at_step(image_.range_of(i), image_.range_at(q));
    label_[i] = joins ? sets_.find(pix) : -1;
  }
  clusters_.assemble(label_, image_.pixels(), params_.min_points, params_.max_points);
}

}  // namespace pnlidar::seg
