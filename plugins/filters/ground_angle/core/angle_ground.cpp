#include "pnlidar/filters/angle_ground.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pnlidar::seg {

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr float kHalfPi = 1.57079633f;
}

std::vector<float> AngleGroundRemover::savitzky_golay(int window) {
  // Quadratic/cubic smoothing coefficients, as in depth_clustering's GetSavitskyGolayKernel.
  switch (window) {
    case 1: return {1.0f};
    case 5: return {-3 / 35.f, 12 / 35.f, 17 / 35.f, 12 / 35.f, -3 / 35.f};
    case 7: return {-2 / 21.f, 3 / 21.f, 6 / 21.f, 7 / 21.f, 6 / 21.f, 3 / 21.f, -2 / 21.f};
    case 9:
      return {-21 / 231.f, 14 / 231.f, 39 / 231.f, 54 / 231.f, 59 / 231.f,
              54 / 231.f,  39 / 231.f, 14 / 231.f, -21 / 231.f};
    case 11:
      return {-36 / 429.f, 9 / 429.f,  44 / 429.f, 69 / 429.f, 84 / 429.f, 89 / 429.f,
              84 / 429.f,  69 / 429.f, 44 / 429.f, 9 / 429.f,  -36 / 429.f};
    default: return {};
  }
}

AngleGroundRemover::AngleGroundRemover(AngleGroundParams params) : params_(params) {
  kernel_ = savitzky_golay(params.smooth_window);
  if (kernel_.empty())
    throw std::invalid_argument("ground angle: smooth_window must be 1, 5, 7, 9 or 11, not " +
                                std::to_string(params.smooth_window));
  if (!(params.angle_deg > 0) || !(params.start_angle_deg > 0))
    throw std::invalid_argument("ground angle: angles must be > 0");
  if (params.dilate_rows < 0) throw std::invalid_argument("ground angle: dilate_rows must be >= 0");
  threshold_ = float(params.angle_deg * kDeg);
  start_threshold_ = float(params.start_angle_deg * kDeg);
}

void AngleGroundRemover::label_image() {
  angle_.resize(image_.pixels());
  pixel_ground_.assign(image_.pixels(), 0);
  compute_angles();
  grow_ground();
  if (params_.dilate_rows > 0) dilate();
}

void AngleGroundRemover::compute_angles() {
  const int rows = image_.rows(), cols = image_.cols();
  col_rows_.resize(std::size_t(rows));
  col_raw_.resize(std::size_t(rows));
  col_xy_.resize(std::size_t(rows));
  col_z_.resize(std::size_t(rows));
  const int half = int(kernel_.size() / 2);
  for (int c = 0; c < cols; ++c) {
    // The column's occupied pixels, lowest ring first.
    int m = 0;
    for (int r = 0; r < rows; ++r) {
      const std::size_t p = image_.index(r, c);
      if (image_.point_at(p) < 0) continue;
      col_rows_[std::size_t(m)] = r;
      const PixelPoint& q = image_.at(p);
      col_xy_[std::size_t(m)] = std::sqrt(q.x * q.x + q.y * q.y);
      col_z_[std::size_t(m)] = q.z;
      ++m;
    }
    if (m == 0) continue;
    // Inclination of the segment from each pixel down to the previous one; the lowest pixel
    // takes the segment up to the next. A pixel alone in its column gets the inclination of
    // its own beam, as depth_clustering gives a pixel whose neighbour is empty.
    // Going up a column, the ground only ever recedes from the sensor: a pixel nearer than
    // the one below it is an occlusion edge (the silhouette of an object against the floor
    // behind it), and its segment counts as vertical.
    if (m == 1) {
      col_raw_[0] = fast_atan2(std::fabs(col_z_[0]), col_xy_[0]);
    } else {
      for (int k = 1; k < m; ++k) {
        const float dxy = col_xy_[std::size_t(k)] - col_xy_[std::size_t(k - 1)];
        const float dz = std::fabs(col_z_[std::size_t(k)] - col_z_[std::size_t(k - 1)]);
        col_raw_[std::size_t(k)] = dxy > 0 ? fast_atan2(dz, dxy) : kHalfPi;
      }
      col_raw_[0] = col_raw_[1];
    }
    // Savitzky-Golay along the column, mirrored at its ends (BORDER_REFLECT_101).
    const std::size_t base = image_.index(0, c);
    if (half == 0 || m < 3) {
      for (int k = 0; k < m; ++k) angle_[base + std::size_t(col_rows_[std::size_t(k)])] = col_raw_[std::size_t(k)];
      continue;
    }
    for (int k = 0; k < m; ++k) {
      float s = 0;
      if (k >= half && k + half < m) {
        for (int j = -half; j <= half; ++j) s += kernel_[std::size_t(j + half)] * col_raw_[std::size_t(k + j)];
      } else {
        for (int j = -half; j <= half; ++j) {
          int t = k + j;
          while (t < 0 || t >= m) t = t < 0 ? -t : 2 * (m - 1) - t;
          s += kernel_[std::size_t(j + half)] * col_raw_[std::size_t(t)];
        }
      }
      angle_[base + std::size_t(col_rows_[std::size_t(k)])] = s;
    }
  }
}

void AngleGroundRemover::grow_ground() {
  // The breadth-first search of depth_clustering, as connected components: the ground is
  // every component, under "neighbouring angles differ by less than angle_deg", holding the
  // lowest pixel of a column whose angle is below start_angle_deg. Neighbours are the pixels
  // left and right, and the next occupied pixels below and above in the column.
  const int rows = image_.rows(), cols = image_.cols();
  sets_.reset(image_.pixels());
  for (int c = 0; c < cols; ++c) {
    const int left = c == 0 ? cols - 1 : c - 1;
    std::int64_t below = -1;
    for (int r = 0; r < rows; ++r) {
      const std::size_t p = image_.index(r, c);
      if (image_.point_at(p) < 0) continue;
      const float a = angle_[p];
      if (below >= 0 && std::fabs(angle_[std::size_t(below)] - a) < threshold_)
        sets_.unite(std::int32_t(p), std::int32_t(below));
      const std::size_t q = image_.index(r, left);
      if (image_.point_at(q) >= 0 && std::fabs(angle_[q] - a) < threshold_) sets_.unite(std::int32_t(p), std::int32_t(q));
      below = std::int64_t(p);
    }
  }
  root_mark_.assign(image_.pixels(), 0);
  for (int c = 0; c < cols; ++c) {
    int r = 0;
    while (r < rows && image_.point_at(r, c) < 0) ++r;
    if (r == rows) continue;
    const std::size_t start = image_.index(r, c);
    if (angle_[start] <= start_threshold_) root_mark_[std::size_t(sets_.find(std::int32_t(start)))] = 1;
  }
  for (std::size_t p = 0; p < image_.pixels(); ++p)
    if (image_.point_at(p) >= 0) pixel_ground_[p] = root_mark_[std::size_t(sets_.find(std::int32_t(p)))];
}

void AngleGroundRemover::dilate() {
  // Vertical dilation of the ground label by dilate_rows pixels (depth_clustering dilates
  // by one row with a 3-pixel vertical kernel).
  const int rows = image_.rows();
  queue_.clear();
  for (std::size_t p = 0; p < image_.pixels(); ++p)
    if (pixel_ground_[p] == 1) queue_.push_back(std::int32_t(p));
  for (std::int32_t p : queue_) {
    const int pr = image_.row_of(std::size_t(p));
    for (int k = 1; k <= params_.dilate_rows; ++k) {
      if (pr - k >= 0) pixel_ground_[std::size_t(p - k)] = 1;
      if (pr + k < rows) pixel_ground_[std::size_t(p + k)] = 1;
    }
  }
  queue_.clear();
}

}  // namespace pnlidar::seg
