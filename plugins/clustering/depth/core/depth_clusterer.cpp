#include "pnlidar/clustering/depth_clusterer.h"

#include <stdexcept>

namespace pnlidar::seg {

DepthClusterer::DepthClusterer(DepthClusterParams params) : params_(params) {
  if (!(params.angle_deg > 0.0 && params.angle_deg < 90.0))
    throw std::invalid_argument("depth clustering: angle must be in (0, 90) degrees");
  if (params.neighbour_rows < 1 || params.neighbour_cols < 1)
    throw std::invalid_argument("depth clustering: the neighbourhood must reach at least 1 pixel");
  const double t = std::tan(params.angle_deg * 3.14159265358979323846 / 180.0);
  tan2_ = t * t;
}

void DepthClusterer::link_pixels() {
  const int rows = image_.rows(), cols = image_.cols();
  sets_.reset(image_.pixels());
  const int reach_cols = params_.neighbour_cols < cols ? params_.neighbour_cols : cols - 1;
  // Column by column, as the image is stored. Each pair of neighbours is seen once: from
  // its right-hand pixel (wrapping around in azimuth), or from its upper pixel.
  for (int c = 0; c < cols; ++c) {
    for (int r = 0; r < rows; ++r) {
      const std::size_t p = image_.index(r, c);
      if (image_.point_at(p) < 0) continue;
      for (int k = 1; k <= reach_cols; ++k) {
        const std::size_t q = image_.index(r, c - k < 0 ? c - k + cols : c - k);
        if (image_.point_at(q) < 0) continue;
        if (pixels_join(p, q)) sets_.unite(std::int32_t(p), std::int32_t(q));
        break;
      }
      for (int k = 1; k <= params_.neighbour_rows && r - k >= 0; ++k) {
        const std::size_t q = p - std::size_t(k);
        if (image_.point_at(q) < 0) continue;
        if (pixels_join(p, q)) sets_.unite(std::int32_t(p), std::int32_t(q));
        break;
      }
    }
  }
}

}  // namespace pnlidar::seg
