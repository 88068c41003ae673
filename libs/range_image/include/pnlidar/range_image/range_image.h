#pragma once

// A spinning LiDAR scan organised as a range image: row = ring (laser index, 0 = lowest
// beam), column = azimuth bin. Framework-free. Shared by clustering.depth, clustering.run and
// filters.ground_angle (CMake target pnlidar::range_image).
//
// Column c of C covers the azimuths (pi - 2 pi (c + 1) / C, pi - 2 pi c / C]: the beam turns
// clockwise seen from above and column 0 starts behind the sensor, as on a Velodyne and in
// the built-in simulator (whose rays sit at the centres of these bins).

#include <cmath>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace pnlidar::seg {

// atan2 to within 3e-7 rad (float precision), several times cheaper than std::atan2. Written
// with selects rather than branches.
inline float fast_atan2(float y, float x) {
  const float ax = std::fabs(x), ay = std::fabs(y);
  const float mx = ax > ay ? ax : ay, mn = ax > ay ? ay : ax;
  const float a = mn / (mx > 1e-30f ? mx : 1e-30f);
  const float s = a * a;
  // Abramowitz & Stegun 4.4.49 on [0, 1].
  float r = 0.0028662257f;
  r = r * s - 0.0161657367f;
  r = r * s + 0.0429096138f;
  r = r * s - 0.0752896400f;
  r = r * s + 0.1065626393f;
  r = r * s - 0.1420889944f;
  r = r * s + 0.1999355085f;
  r = r * s - 0.3333314528f;
  r = r * s * a + a;
  r = ay > ax ? 1.57079637f - r : r;
  r = x < 0.0f ? 3.14159274f - r : r;
  return y < 0.0f ? -r : r;
}

// Azimuth steps per revolution of a known sensor at 10 Hz (the built-in simulator's
// values), or 0 when the name is unknown. Case, '-' and '_' are ignored: "VLP-16" = "vlp16".
//   vlp16 1800 (0.2 deg), vlp32c / hdl32e 2160 (1/6 deg), hdl64e 2083 (0.1728 deg),
//   os1-64 1024, os1-128 2048.
int columns_for_sensor(std::string_view sensor);

// The column count to use: `configured` when > 0, else the sensor's, else `fallback`.
int resolve_columns(int configured, std::string_view sensor, int fallback = 1800);

// Raised for input a range image cannot be made of (a ring index out of range, ...).
class RangeImageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// The coordinates of the point a pixel holds.
struct PixelPoint {
  float x, y, z;
  float range;  // |p|
};

// The projection of one scan, reused from frame to frame (no allocation once grown).
//
// Pixels are stored column by column (index = col * rows + row): the order in which a
// spinning LiDAR fires, so projecting a scan in its natural order writes memory in order,
// and a column's pixels are contiguous.
class RangeImage {
 public:
  static constexpr int kMaxRows = 1024;
  static constexpr int kMaxColumns = 100000;
  static constexpr std::size_t kMaxPixels = std::size_t(1) << 24;  // 16.8 M pixels, 340 MB

  // Projects `points` (any type with float x, y, z and an integer ring): rows are
  // max(ring) + 1, columns as given (>= 2). Each occupied pixel's representative is its
  // nearest point. Points at the origin or not finite are left out (pixel -1), and so are
  // points whose ring is impossible for the scan (impossible_rings()). Throws
  // RangeImageError beyond kMaxColumns columns or kMaxPixels pixels.
  template <class P>
  void build(std::span<const P> points, int columns);

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  std::size_t pixels() const { return std::size_t(rows_) * std::size_t(cols_); }
  std::size_t size() const { return pixel_.size(); }  // points projected (= input size)

  std::size_t index(int row, int col) const { return std::size_t(col) * std::size_t(rows_) + std::size_t(row); }
  int row_of(std::size_t pixel) const { return int(pixel % std::size_t(rows_)); }
  int col_of(std::size_t pixel) const { return int(pixel / std::size_t(rows_)); }

  // Per point: its pixel, or -1; its range |p| in metres.
  std::int32_t pixel_of(std::size_t i) const { return pixel_[i]; }
  float range_of(std::size_t i) const { return range_[i]; }
  // Per pixel: the index of its nearest point, or -1 when nothing fell into it.
  std::int32_t point_at(std::size_t pixel) const { return rep_[pixel]; }
  std::int32_t point_at(int row, int col) const { return rep_[index(row, col)]; }
  // The coordinates of a pixel's point (occupied pixels only).
  const PixelPoint& at(std::size_t pixel) const { return xyz_[pixel]; }
  float x_at(std::size_t pixel) const { return xyz_[pixel].x; }
  float y_at(std::size_t pixel) const { return xyz_[pixel].y; }
  float z_at(std::size_t pixel) const { return xyz_[pixel].z; }
  float range_at(std::size_t pixel) const { return xyz_[pixel].range; }
  // Points that fell into an occupied pixel (each pixel keeps its nearest point).
  std::size_t collisions() const { return collisions_; }
  // Points left out of the last build because their ring cannot be the scan's (a bit flip in
  // a file: ring 2058 in a VLP-16 scan): at or beyond kMaxRows, or beyond both twice the
  // scan's populated rings and 16 more than them. A ring is populated when it holds at least
  // max(2, n / 2000) of the n points. The largest such ring, for messages.
  std::size_t impossible_rings() const { return impossible_; }
  int largest_impossible_ring() const { return largest_impossible_; }

  int column_of(float x, float y) const {
    int c = int((3.14159265f - fast_atan2(y, x)) * col_scale_);
    if (c >= cols_) c -= cols_;
    return c < 0 ? 0 : c;
  }

 private:
  void begin(int rows, int columns, std::size_t n);
  void project();

  int rows_ = 0, cols_ = 0;
  float col_scale_ = 0;
  std::size_t collisions_ = 0;
  std::vector<std::int32_t> pixel_;
  std::vector<float> range_;
  std::vector<std::int32_t> rep_;
  std::vector<PixelPoint> xyz_;  // per pixel, valid where rep_ >= 0
  std::vector<float> xs_, ys_, zs_;  // the input, gathered
  std::vector<std::int32_t> rings_;
  std::vector<std::uint32_t> ring_counts_;
  std::size_t impossible_ = 0;
  int largest_impossible_ = -1;
  int plausible_rows(std::size_t n);
  void drop_impossible(int rows);
};

template <class P>
void RangeImage::build(std::span<const P> points, int columns) {
  if (columns < 2 || columns > kMaxColumns)
    throw RangeImageError("range image: " + std::to_string(columns) + " columns; must be in [2, " +
                          std::to_string(kMaxColumns) + "]");
  // Gather into arrays, so that the projection (not a template) is compiled once, vectorised.
  xs_.resize(points.size());
  ys_.resize(points.size());
  zs_.resize(points.size());
  rings_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const P& p = points[i];
    xs_[i] = p.x;
    ys_[i] = p.y;
    zs_[i] = p.z;
    rings_[i] = int(p.ring);
  }
  const int max_ring = plausible_rows(points.size()) - 1;
  if (std::size_t(max_ring + 1) * std::size_t(columns) > kMaxPixels)
    throw RangeImageError("range image: " + std::to_string(max_ring + 1) + " rings x " + std::to_string(columns) +
                          " columns is more than " + std::to_string(kMaxPixels) + " pixels");
  begin(max_ring + 1, columns, points.size());
  project();
}

}  // namespace pnlidar::seg
