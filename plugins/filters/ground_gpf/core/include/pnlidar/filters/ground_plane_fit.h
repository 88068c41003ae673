#pragma once

// Ground Plane Fitting (Zermas, Izzat & Papanikolopoulos, ICRA 2017, Algorithm 1).
// Framework-free.
//
// The cloud is cut into `segments` equal slices along x. In each, the lowest points give the
// "lowest point representative" (LPR: the mean height of the lpr_points lowest), the points
// below LPR + seed_threshold seed a plane, and `iterations` times a plane is fitted (least
// squares: the normal is the eigenvector of the smallest eigenvalue of the covariance) to
// the current ground points, and every point of the slice closer than distance_threshold to
// it, or below it, becomes ground. Points lower than -1.5 * sensor_height (mirror
// reflections) take no part in seeding or fitting, and are ground (they are below the plane).

#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

namespace pnlidar::seg {

struct GpfParams {
  int segments = 3;               // N_segs
  int iterations = 3;             // N_iter
  std::size_t lpr_points = 20;    // N_LPR
  double seed_threshold = 0.4;    // Th_seeds, m
  double distance_threshold = 0.2;  // Th_dist, m
  double sensor_height = 0.8;     // m above the floor; the mirror cut is at -1.5 times this
};

// A fitted plane n.p + d = 0 with n.z >= 0 (unit normal pointing up).
struct GroundPlane {
  double nx = 0, ny = 0, nz = 1, d = 0;
  bool valid = false;
  bool fallback = false;     // the slice had too few points: a neighbouring slice's plane
  std::size_t support = 0;   // points it was fitted to, in the last iteration
  double x_min = 0, x_max = 0;  // the slice
};

class GroundPlaneFit {
 public:
  explicit GroundPlaneFit(GpfParams params = {});

  // Classifies `points` (any type with float x, y, z). Results stay valid until the next call.
  template <class P>
  void classify(std::span<const P> points);

  // Per point: 1 when ground.
  const std::vector<std::uint8_t>& ground() const { return ground_; }
  std::size_t ground_count() const { return ground_count_; }
  const std::vector<GroundPlane>& planes() const { return planes_; }
  const GpfParams& params() const { return params_; }

 private:
  void begin(std::size_t n, float lo, float hi);
  void run();
  void fit_slice(std::size_t begin, std::size_t end, GroundPlane& plane);
  void apply(std::size_t begin, std::size_t end, const GroundPlane& plane);
  std::size_t slice_of(float x) const {
    const float f = (x - lo_) * inv_width_;
    if (!(f > 0)) return 0;
    const std::size_t s = std::size_t(f);
    return s < slices_ ? s : slices_ - 1;
  }

  GpfParams params_;
  std::size_t slices_ = 1;
  float cut_ = 0;  // the mirror cut, -1.5 x sensor height
  float lo_ = 0, inv_width_ = 0;
  // The points sorted by slice (a counting sort), as a struct of arrays.
  std::vector<float> x_, y_, z_;
  std::vector<std::uint32_t> order_;  // sorted position -> input index
  std::vector<std::uint8_t> sorted_ground_;
  std::vector<std::uint32_t> slice_begin_, fill_;
  std::vector<float> zbuf_;
  std::vector<std::uint8_t> ground_;
  std::vector<GroundPlane> planes_;
  std::size_t ground_count_ = 0;
};

template <class P>
void GroundPlaneFit::classify(std::span<const P> points) {
  // Slices: equal widths over the x extent of the points above the mirror cut.
  float lo = INFINITY, hi = -INFINITY;
  for (const P& p : points)
    if (p.z >= cut_) {
      lo = p.x < lo ? p.x : lo;
      hi = p.x > hi ? p.x : hi;
    }
  begin(points.size(), lo, hi);
  if (!(lo <= hi)) return;  // nothing above the cut: no plane, no ground
  for (const P& p : points) ++slice_begin_[slice_of(p.x) + 1];
  for (std::size_t s = 0; s < slices_; ++s) slice_begin_[s + 1] += slice_begin_[s];
  fill_.assign(slice_begin_.begin(), slice_begin_.end() - 1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const P& p = points[i];
    const std::uint32_t at = fill_[slice_of(p.x)]++;
    x_[at] = p.x;
    y_[at] = p.y;
    z_[at] = p.z;
    order_[at] = std::uint32_t(i);
  }
  run();
}

}  // namespace pnlidar::seg
