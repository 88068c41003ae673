#pragma once

// Ground removal on a range image after Bogoslavskyi & Stachniss (IROS 2016 / PFG 2017, the
// DepthGroundRemover of depth_clustering). Framework-free.
//
// In every column of the image (one azimuth, rings from the lowest up), the inclination
// alpha = atan2(|dz|, |dxy|) of the segment joining each pixel to the next pixel below is
// computed, and each column's angles are smoothed with a Savitzky-Golay filter. Then, from
// the lowest pixel of every column whose angle is below start_angle, a breadth-first search
// over the 4-neighbourhood (wrapping in azimuth) labels as ground every pixel whose smoothed
// angle differs from its neighbour's by less than angle_deg.

#include <cstdint>
#include <span>
#include <vector>

#include "pnlidar/range_image/cluster_assembly.h"
#include "pnlidar/range_image/range_image.h"

namespace pnlidar::seg {

struct AngleGroundParams {
  double angle_deg = 7.0;         // max |difference| of smoothed angles within the ground
  double start_angle_deg = 30.0;  // a column's lowest pixel seeds the ground below this angle
  int smooth_window = 5;          // Savitzky-Golay window: 5, 7, 9 or 11; 1 = no smoothing
  int dilate_rows = 0;            // afterwards, pixels this many rows above/below a ground pixel become ground
};

class AngleGroundRemover {
 public:
  explicit AngleGroundRemover(AngleGroundParams params = {});

  template <class P>
  void classify(std::span<const P> points, int columns) {
    image_.build(points, columns);
    label_image();
    ground_.resize(points.size());
    ground_count_ = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const std::int32_t pix = image_.pixel_of(i);
      // Every point of a ground pixel is ground (a second return in it too).
      const std::uint8_t g = pix >= 0 && pixel_ground_[std::size_t(pix)] == 1;
      ground_[i] = g;
      ground_count_ += g;
    }
  }

  // Per point: 1 when ground.
  const std::vector<std::uint8_t>& ground() const { return ground_; }
  std::size_t ground_count() const { return ground_count_; }
  const RangeImage& image() const { return image_; }
  // Per pixel: the smoothed angle in radians (occupied pixels only).
  float angle_at(std::size_t pixel) const { return angle_[pixel]; }

  // The Savitzky-Golay smoothing coefficients (quadratic fit) for an odd window, or empty.
  static std::vector<float> savitzky_golay(int window);

 private:
  void label_image();
  void compute_angles();
  void grow_ground();
  void dilate();

  AngleGroundParams params_;
  float threshold_ = 0, start_threshold_ = 0;
  std::vector<float> kernel_;
  RangeImage image_;
  std::vector<float> angle_;             // per pixel
  std::vector<std::uint8_t> pixel_ground_;  // per pixel: 0 unvisited, 1 ground
  std::vector<std::int32_t> queue_;
  UnionFind sets_;
  std::vector<std::uint8_t> root_mark_;
  std::vector<int> col_rows_;
  std::vector<float> col_raw_, col_xy_, col_z_;
  std::vector<std::uint8_t> ground_;
  std::size_t ground_count_ = 0;
};

}  // namespace pnlidar::seg
