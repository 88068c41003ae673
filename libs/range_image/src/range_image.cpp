#include "pnlidar/range_image/range_image.h"

#include <algorithm>
#include <limits>
#include <cctype>

namespace pnlidar::seg {

int columns_for_sensor(std::string_view sensor) {
  std::string key;
  for (char ch : sensor)
    if (ch != '-' && ch != '_' && ch != ' ') key.push_back(char(std::tolower(static_cast<unsigned char>(ch))));
  struct Known {
    std::string_view name;
    int columns;
  };
  static constexpr Known kKnown[] = {
      {"vlp16", 1800}, {"puck", 1800},   {"vlp32c", 2160}, {"vlp32", 2160}, {"hdl32e", 2160},
      {"hdl32", 2160}, {"hdl64e", 2083}, {"hdl64", 2083},  {"os164", 1024}, {"os1128", 2048},
  };
  for (const Known& k : kKnown)
    if (key == k.name) return k.columns;
  return 0;
}

int resolve_columns(int configured, std::string_view sensor, int fallback) {
  if (configured > 0) return configured;
  const int known = columns_for_sensor(sensor);
  return known > 0 ? known : fallback;
}

// The rows of the image: one past the largest ring a point may have; points beyond it are
// left out (their coordinates made NaN, so the projection skips them).
int RangeImage::plausible_rows(std::size_t n) {
  ring_counts_.assign(std::size_t(kMaxRows), 0);
  for (std::int32_t r : rings_)
    if (r >= 0 && r < kMaxRows) ++ring_counts_[std::size_t(r)];
  const std::uint32_t populated_at = std::uint32_t(std::max<std::size_t>(2, n / 2000));
  int populated = 0, present = 0;
  for (int r = 0; r < kMaxRows; ++r) {
    if (ring_counts_[std::size_t(r)] >= populated_at) populated = r + 1;
    if (ring_counts_[std::size_t(r)] > 0) present = r + 1;
  }
  if (populated == 0) populated = present;  // a handful of points: every ring counts
  const int limit = std::min(kMaxRows, std::max(2 * populated, populated + 16));
  drop_impossible(limit);
  int rows = 0;
  for (std::int32_t r : rings_) rows = std::max(rows, r + 1);
  return rows;  // 0 for an empty scan; a dropped point's ring became 0
}

void RangeImage::drop_impossible(int limit) {
  impossible_ = 0;
  largest_impossible_ = -1;
  for (std::size_t i = 0; i < rings_.size(); ++i) {
    if (rings_[i] >= 0 && rings_[i] < limit) continue;
    ++impossible_;
    largest_impossible_ = std::max(largest_impossible_, rings_[i]);
    rings_[i] = 0;
    xs_[i] = std::numeric_limits<float>::quiet_NaN();
  }
}

void RangeImage::begin(int rows, int columns, std::size_t n) {
  rows_ = rows;
  cols_ = columns;
  col_scale_ = float(double(columns) / (2.0 * 3.14159265358979323846));
  collisions_ = 0;
  pixel_.resize(n);
  range_.resize(n);
  const std::size_t pixels = std::size_t(rows) * std::size_t(columns);
  rep_.assign(pixels, -1);
  xyz_.resize(pixels);  // only occupied pixels are read: no need to clear
}

void RangeImage::project() {
  const std::size_t n = xs_.size();
  const float* xs = xs_.data();
  const float* ys = ys_.data();
  const float* zs = zs_.data();
  const std::int32_t* rings = rings_.data();
  std::int32_t* pixel = pixel_.data();
  float* range = range_.data();
  const int rows = rows_, cols = cols_;
  const float scale = col_scale_;
  // Per point: range and pixel, branch-free so that the compiler vectorises it (this file is
  // built with -fno-math-errno -fno-trapping-math: sqrt is one instruction, and selects need
  // no branches). A point at the origin or not finite gets range 0, then pixel -1.
  for (std::size_t i = 0; i < n; ++i) {
    const float x = xs[i], y = ys[i], z = zs[i];
    const float r2 = x * x + y * y + z * z;
    const bool valid = (r2 > 1e-12f) & (r2 < 3.0e38f);  // false for NaN and infinity
    const float ax = std::fabs(x), ay = std::fabs(y);
    const float mx = ax > ay ? ax : ay, mn = ax > ay ? ay : ax;
    const float a = mn / (mx > 1e-30f ? mx : 1e-30f);
    const float s = a * a;
    float t = 0.0028662257f;  // fast_atan2, inlined
    t = t * s - 0.0161657367f;
    t = t * s + 0.0429096138f;
    t = t * s - 0.0752896400f;
    t = t * s + 0.1065626393f;
    t = t * s - 0.1420889944f;
    t = t * s + 0.1999355085f;
    t = t * s - 0.3333314528f;
    t = t * s * a + a;
    t = ay > ax ? 1.57079637f - t : t;
    t = x < 0.0f ? 3.14159274f - t : t;
    t = y < 0.0f ? -t : t;
    const float az = valid ? t : 0.0f;
    int c = int((3.14159265f - az) * scale);
    c = c >= cols ? c - cols : c;
    c = c < 0 ? 0 : c;
    const float r = std::sqrt(r2);
    range[i] = valid ? r : 0.0f;
    pixel[i] = c * rows + rings[i];
  }
  // Each pixel keeps its nearest point.
  for (std::size_t i = 0; i < n; ++i) {
    if (!(range[i] > 0.0f)) {
      pixel[i] = -1;
      continue;
    }
    const std::int32_t pix = pixel[i];
    std::int32_t& slot = rep_[std::size_t(pix)];
    if (slot >= 0) {
      ++collisions_;
      if (!(range[i] < range[std::size_t(slot)])) continue;
    }
    slot = std::int32_t(i);
    xyz_[std::size_t(pix)] = PixelPoint{xs[i], ys[i], zs[i], range[i]};
  }
}

}  // namespace pnlidar::seg
