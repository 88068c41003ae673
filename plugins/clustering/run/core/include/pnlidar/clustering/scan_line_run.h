#pragma once

// Scan Line Run clustering (Zermas, Izzat & Papanikolopoulos, ICRA 2017) on a range image
// of the non-ground points. Framework-free.
//
// Each scan line (ring) is walked in azimuth order: consecutive points closer than
// run_threshold form a run, and the ring closes on itself. A point whose neighbour in the
// scan line below (the nearest within +-merge_window columns of its azimuth) is closer than
// merge_threshold joins that point's run. Runs are merged by union-find, so one pass over
// the image gives the final labels.

#include <cstdint>
#include <span>
#include <vector>

#include "pnlidar/range_image/cluster_assembly.h"
#include "pnlidar/range_image/range_image.h"

namespace pnlidar::seg {

struct RunClusterParams {
  double run_threshold = 0.5;     // Th_run, m
  double merge_threshold = 1.0;   // Th_merge, m
  std::size_t min_points = 2;
  std::size_t max_points = 30000;
  int merge_window = 2;           // columns either side searched in the scan line below
};

class ScanLineRun {
 public:
  explicit ScanLineRun(RunClusterParams params = {});

  template <class P>
  void segment(std::span<const P> points, int columns);

  const ClusterAssembler& clusters() const { return clusters_; }
  const RangeImage& image() const { return image_; }
  std::size_t runs() const { return sets_.size(); }

 private:
  void label_pixels();
  float dist2(std::size_t p, std::size_t q) const {
    const PixelPoint &a = image_.at(p), &b = image_.at(q);
    const float dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
    return dx * dx + dy * dy + dz * dz;
  }

  RunClusterParams params_;
  float run2_ = 0, merge2_ = 0;
  RangeImage image_;
  UnionFind sets_;                  // over runs
  std::vector<std::int32_t> run_;   // per pixel: its run (occupied pixels only)
  std::vector<std::int64_t> prev_, first_;  // per scan line, while walking it
  std::vector<std::int32_t> label_;
  ClusterAssembler clusters_;
};

template <class P>
void ScanLineRun::segment(std::span<const P> points, int columns) {
  image_.build(points, columns);
  label_pixels();
  // A second point in an occupied pixel continues the pixel's run when it is close enough
  // to the pixel's point, as the next point of the scan line would.
  label_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::int32_t pix = image_.pixel_of(i);
    if (pix < 0) {
      label_[i] = -1;
      continue;
    }
    const std::size_t q = std::size_t(pix);
    bool joins = image_.point_at(q) == std::int32_t(i);
    if (!joins) {
      const float dx = points[i].x - image_.x_at(q), dy = points[i].y - image_.y_at(q),
                  dz = points[i].z - image_.z_at(q);
      joins = dx * dx + dy * dy + dz * dz < run2_;
    }
    label_[i] = joins ? sets_.find(run_[q]) : -1;
  }
  clusters_.assemble(label_, sets_.size(), params_.min_points, params_.max_points);
}

}  // namespace pnlidar::seg
