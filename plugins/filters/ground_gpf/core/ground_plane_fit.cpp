#include "pnlidar/filters/ground_plane_fit.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace pnlidar::seg {

namespace {

// Sums for a least-squares plane, about a fixed centre (which keeps them precise).
struct Moments {
  double n = 0, x = 0, y = 0, z = 0, xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
  double cx = 0, cy = 0, cz = 0;
};

// The plane through the centroid whose normal is the direction of least variance.
bool fit_plane(const Moments& m, GroundPlane& plane) {
  if (m.n < 3) return false;
  const double mx = m.x / m.n, my = m.y / m.n, mz = m.z / m.n;  // about the centre
  Eigen::Matrix3d cov;
  cov(0, 0) = m.xx / m.n - mx * mx;
  cov(0, 1) = cov(1, 0) = m.xy / m.n - mx * my;
  cov(0, 2) = cov(2, 0) = m.xz / m.n - mx * mz;
  cov(1, 1) = m.yy / m.n - my * my;
  cov(1, 2) = cov(2, 1) = m.yz / m.n - my * mz;
  cov(2, 2) = m.zz / m.n - mz * mz;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
  if (solver.info() != Eigen::Success) return false;
  Eigen::Vector3d n = solver.eigenvectors().col(0);  // eigenvalues ascending
  if (!n.allFinite() || n.norm() < 0.5) return false;
  n.normalize();
  // The sign of an eigenvector is arbitrary; with the normal pointing down, "closer than
  // Th_dist or below" would take everything above the floor as ground.
  if (n.z() < 0) n = -n;
  plane.nx = n.x();
  plane.ny = n.y();
  plane.nz = n.z();
  plane.d = -(n.x() * (mx + m.cx) + n.y() * (my + m.cy) + n.z() * (mz + m.cz));
  plane.valid = true;
  plane.support = std::size_t(m.n);
  return true;
}

// Moments of the points i in [0, n) with weight w(i) in {0, 1}, about (cx, cy, cz). Single
// precision in independent lanes (so the compiler can vectorise without reordering sums),
// folded into double every block.
template <class Weight>
Moments moments(const float* xs, const float* ys, const float* zs, std::size_t n, double cx, double cy, double cz,
                Weight&& weight) {
  constexpr std::size_t L = 8, kBlock = 1024;
  Moments m;
  m.cx = cx;
  m.cy = cy;
  m.cz = cz;
  const float fx = float(cx), fy = float(cy), fz = float(cz);
  for (std::size_t b = 0; b < n; b += kBlock) {
    const std::size_t e = std::min(n, b + kBlock);
    float sn[L] = {}, sx[L] = {}, sy[L] = {}, sz[L] = {}, sxx[L] = {}, sxy[L] = {}, sxz[L] = {}, syy[L] = {},
          syz[L] = {}, szz[L] = {};
    std::size_t i = b;
    for (; i + L <= e; i += L) {
      for (std::size_t j = 0; j < L; ++j) {
        const float w = weight(i + j);
        const float x = xs[i + j] - fx, y = ys[i + j] - fy, z = zs[i + j] - fz;
        const float wx = w * x, wy = w * y, wz = w * z;
        sn[j] += w;
        sx[j] += wx;
        sy[j] += wy;
        sz[j] += wz;
        sxx[j] += wx * x;
        sxy[j] += wx * y;
        sxz[j] += wx * z;
        syy[j] += wy * y;
        syz[j] += wy * z;
        szz[j] += wz * z;
      }
    }
    for (; i < e; ++i) {
      const float w = weight(i);
      const float x = xs[i] - fx, y = ys[i] - fy, z = zs[i] - fz;
      sn[0] += w;
      sx[0] += w * x;
      sy[0] += w * y;
      sz[0] += w * z;
      sxx[0] += w * x * x;
      sxy[0] += w * x * y;
      sxz[0] += w * x * z;
      syy[0] += w * y * y;
      syz[0] += w * y * z;
      szz[0] += w * z * z;
    }
    for (std::size_t j = 0; j < L; ++j) {
      m.n += sn[j];
      m.x += sx[j];
      m.y += sy[j];
      m.z += sz[j];
      m.xx += sxx[j];
      m.xy += sxy[j];
      m.xz += sxz[j];
      m.yy += syy[j];
      m.yz += syz[j];
      m.zz += szz[j];
    }
  }
  return m;
}

}  // namespace

GroundPlaneFit::GroundPlaneFit(GpfParams params) : params_(params) {
  if (params.segments < 1) throw std::invalid_argument("ground plane fit: segments must be >= 1");
  if (params.iterations < 1) throw std::invalid_argument("ground plane fit: iterations must be >= 1");
  if (params.lpr_points < 1) throw std::invalid_argument("ground plane fit: lpr_points must be >= 1");
  if (!(params.distance_threshold > 0) || !(params.seed_threshold >= 0) || !(params.sensor_height > 0))
    throw std::invalid_argument("ground plane fit: thresholds and sensor height must be positive");
  slices_ = std::size_t(params.segments);
  cut_ = float(-1.5 * params.sensor_height);
}

void GroundPlaneFit::begin(std::size_t n, float lo, float hi) {
  ground_.assign(n, 0);
  ground_count_ = 0;
  planes_.assign(slices_, GroundPlane{});
  slice_begin_.assign(slices_ + 1, 0);
  if (!(lo <= hi)) return;
  x_.resize(n);
  y_.resize(n);
  z_.resize(n);
  order_.resize(n);
  sorted_ground_.resize(n);
  const float width = (hi - lo) / float(slices_);
  lo_ = lo;
  inv_width_ = width > 0 ? 1.0f / width : 0.0f;
  for (std::size_t s = 0; s < slices_; ++s) {
    planes_[s].x_min = lo + float(s) * width;
    planes_[s].x_max = s + 1 == slices_ ? hi : lo + float(s + 1) * width;
  }
}

void GroundPlaneFit::run() {
  for (std::size_t s = 0; s < slices_; ++s) fit_slice(slice_begin_[s], slice_begin_[s + 1], planes_[s]);
  // A slice that could not be fitted uses the plane of the nearest slice that could.
  for (std::size_t s = 0; s < slices_; ++s) {
    if (planes_[s].valid) continue;
    for (std::size_t k = 1; k < slices_; ++k) {
      const GroundPlane* other = nullptr;
      if (s >= k && planes_[s - k].valid && !planes_[s - k].fallback) other = &planes_[s - k];
      else if (s + k < slices_ && planes_[s + k].valid && !planes_[s + k].fallback) other = &planes_[s + k];
      if (other) {
        GroundPlane p = *other;
        p.fallback = true;
        p.support = 0;
        p.x_min = planes_[s].x_min;
        p.x_max = planes_[s].x_max;
        planes_[s] = p;
        apply(slice_begin_[s], slice_begin_[s + 1], planes_[s]);
        break;
      }
    }
  }
  // Back to the input's order (slices without a plane have no ground).
  ground_count_ = 0;
  for (std::size_t s = 0; s < slices_; ++s) {
    if (!planes_[s].valid) continue;
    for (std::size_t i = slice_begin_[s]; i < slice_begin_[s + 1]; ++i) {
      ground_[order_[i]] = sorted_ground_[i];
      ground_count_ += sorted_ground_[i];
    }
  }
}

void GroundPlaneFit::fit_slice(std::size_t begin, std::size_t end, GroundPlane& plane) {
  const std::size_t n = end - begin;
  const float* xs = x_.data() + begin;
  const float* ys = y_.data() + begin;
  const float* zs = z_.data() + begin;
  std::uint8_t* ground = sorted_ground_.data() + begin;
  // LPR: mean height of the N_LPR lowest points (a selection, not a sort).
  zbuf_.resize(n);
  std::size_t m = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (zs[i] >= cut_) zbuf_[m++] = zs[i];
  if (m == 0) return;
  const std::size_t k = std::min(params_.lpr_points, m);
  std::nth_element(zbuf_.begin(), zbuf_.begin() + std::ptrdiff_t(k - 1), zbuf_.begin() + std::ptrdiff_t(m));
  double lpr = 0;
  for (std::size_t i = 0; i < k; ++i) lpr += zbuf_[i];
  lpr /= double(k);
  const float seed_z = float(lpr + params_.seed_threshold);
  const float cut = cut_;

  // Moments about the slice's middle (x), the sensor (y) and the LPR (z).
  const double cx = 0.5 * (plane.x_min + plane.x_max), cy = 0.0, cz = lpr;
  Moments mom = moments(xs, ys, zs, n, cx, cy, cz,
                        [&](std::size_t i) { return zs[i] >= cut && zs[i] < seed_z ? 1.0f : 0.0f; });
  const float th = float(params_.distance_threshold);
  for (int it = 0; it < params_.iterations; ++it) {
    if (!fit_plane(mom, plane)) {
      plane.valid = false;
      return;
    }
    const float nx = float(plane.nx), ny = float(plane.ny), nz = float(plane.nz), d = float(plane.d);
    for (std::size_t i = 0; i < n; ++i) ground[i] = nx * xs[i] + ny * ys[i] + nz * zs[i] + d < th;
    if (it + 1 == params_.iterations) break;
    mom = moments(xs, ys, zs, n, cx, cy, cz,
                  [&](std::size_t i) { return ground[i] && zs[i] >= cut ? 1.0f : 0.0f; });
  }
}

void GroundPlaneFit::apply(std::size_t begin, std::size_t end, const GroundPlane& plane) {
  const float nx = float(plane.nx), ny = float(plane.ny), nz = float(plane.nz), d = float(plane.d);
  const float th = float(params_.distance_threshold);
  for (std::size_t i = begin; i < end; ++i) sorted_ground_[i] = nx * x_[i] + ny * y_[i] + nz * z_[i] + d < th;
}

}  // namespace pnlidar::seg
