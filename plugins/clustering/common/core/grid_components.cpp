#include "pnlidar/clustering/grid_components.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numeric>

namespace pnlidar::clustering {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// Thresholds in this range keep every float bound below free of underflow and overflow
// (tolerances from about 1e-15 m to 1e15 m); outside it every part is swept pairwise.
constexpr float kGridMinThreshold = 1e-30f;
constexpr float kGridMaxThreshold = 1e30f;

}  // namespace

void GridComponents::run(const CloudView& cloud, double tolerance) {
  if (all_.size() < cloud.size) {
    const std::size_t old = all_.size();
    all_.resize(cloud.size);
    std::iota(all_.begin() + std::ptrdiff_t(old), all_.end(), std::uint32_t(old));
  }
  run(cloud, std::span<const std::uint32_t>(all_.data(), cloud.size), tolerance);
}

void GridComponents::run(const CloudView& cloud, std::span<const std::uint32_t> subset, double tolerance) {
  const std::size_t m = subset.size();
  lx_.resize(m);
  ly_.resize(m);
  lz_.resize(m);
  for (std::size_t j = 0; j < m; ++j) {
    const std::size_t p = subset[j];
    lx_[j] = cloud.x(p);
    ly_[j] = cloud.y(p);
    lz_[j] = cloud.z(p);
  }
  thr_ = squared_threshold(tolerance);
  run_positions(m);
}

void GridComponents::run_positions(std::size_t m) {
  stats_ = {};
  cell_of_.resize(m);
  sx_.resize(m);
  sy_.resize(m);
  sz_.resize(m);
  cell_begin_.clear();
  cell_size_.clear();
  cell_key_.clear();
  box_.clear();
  parent_.clear();
  if (m == 0) return;

  // Any neighbour pair differs by less than link_bound_ along every axis (the float distance
  // may round below the exact one by a few ulps: the 1e-5 margin covers that, and the 1e-44
  // covers underflow). A cell of edge cell_ holds only mutual neighbours.
  link_bound_ = std::sqrt(double(thr_) + 1e-44) * (1.0 + 1e-5);
  cell_ = std::sqrt(double(thr_) / 3.0) * (1.0 - 1e-6);
  thr_reject_ = float(double(thr_) * (1.0 + 1e-5));
  thr_accept_ = float(double(thr_) * (1.0 - 1e-5));

  work_.resize(m);
  std::iota(work_.begin(), work_.end(), 0u);
  parts_.clear();
  parts_.emplace_back(0u, std::uint32_t(m));
  while (!parts_.empty()) {
    const auto [b, e] = parts_.back();
    parts_.pop_back();
    process_part(b, e);
  }
  stats_.cells = parent_.size();
}

std::uint32_t GridComponents::new_cell(std::uint32_t first_soa) {
  const auto c = std::uint32_t(parent_.size());
  parent_.push_back(c);
  cell_begin_.push_back(first_soa);
  cell_size_.push_back(0);
  box_.push_back(Box{{kInf, kInf, kInf}, {-kInf, -kInf, -kInf}});
  return c;
}

// Hot: called for every candidate cell pair. Cheapest test first: already joined (about
// half of the candidates on LiDAR scans), then the box gap, then the point pairs.
std::uint32_t GridComponents::try_link(std::uint32_t c, std::uint32_t rc, std::uint32_t d) {
  const std::uint32_t rd = find(d);
  if (rc == rd) return rc;
  const Box& p = box_[c];
  const Box& q = box_[d];
  float gap2 = 0, span2 = 0;
  for (int a = 0; a < 3; ++a) {
    const float g = std::max(p.lo[a] - q.hi[a], q.lo[a] - p.hi[a]);
    if (g > 0) gap2 += g * g;
    const float w = std::max(p.hi[a], q.hi[a]) - std::min(p.lo[a], q.lo[a]);
    span2 += w * w;
  }
  if (gap2 >= thr_reject_) return rc;
  if (span2 < thr_accept_ || cells_linked(c, d)) {
    unite_roots(rc, rd);
    return std::min(rc, rd);
  }
  return rc;
}

void GridComponents::process_part(std::uint32_t b, std::uint32_t e) {
  float lo[3] = {kInf, kInf, kInf}, hi[3] = {-kInf, -kInf, -kInf};
  for (std::uint32_t k = b; k < e; ++k) {
    const std::uint32_t p = work_[k];
    const float v[3] = {lx_[p], ly_[p], lz_[p]};
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], v[a]);
      hi[a] = std::max(hi[a], v[a]);
    }
  }
  double spread[3], extent_cells[3];
  bool fits = thr_ >= kGridMinThreshold && thr_ <= kGridMaxThreshold;
  for (int a = 0; a < 3; ++a) {
    spread[a] = double(hi[a]) - double(lo[a]);
    extent_cells[a] = spread[a] / cell_;
    fits = fits && extent_cells[a] < double(grid_limit_);
  }
  if (fits) {
    ++stats_.grid_parts;
    grid_pass(b, e, lo, extent_cells);
    return;
  }
  // Cut at gaps no neighbour pair can bridge, along the widest axis that has one.
  int axes[3] = {0, 1, 2};
  std::sort(axes, axes + 3, [&](int a, int c) { return spread[a] > spread[c]; });
  for (int a : axes) {
    if (!(spread[a] > link_bound_)) break;
    sort_part(b, e, a);
    const float* c = coord(a);
    const std::size_t before = parts_.size();
    std::uint32_t start = b;
    for (std::uint32_t k = b + 1; k < e; ++k) {
      if (double(c[work_[k]]) - double(c[work_[k - 1]]) > link_bound_) {
        parts_.emplace_back(start, k);
        start = k;
      }
    }
    if (parts_.size() != before) {
      parts_.emplace_back(start, e);
      return;
    }
  }
  ++stats_.swept_parts;
  sort_part(b, e, axes[0]);
  sweep_pass(b, e, axes[0]);
}

void GridComponents::sort_part(std::uint32_t b, std::uint32_t e, int axis) {
  const float* c = coord(axis);
  std::sort(work_.begin() + b, work_.begin() + e,
            [c](std::uint32_t p, std::uint32_t q) { return c[p] < c[q] || (c[p] == c[q] && p < q); });
}

void GridComponents::radix_sort(std::size_t n, int bits) {
  std::uint64_t* keys = keys_.data();
  std::uint32_t* perm = perm_.data();
  if (n < 64) {
    for (std::size_t i = 1; i < n; ++i) {
      const std::uint64_t k = keys[i];
      const std::uint32_t v = perm[i];
      std::size_t j = i;
      for (; j > 0 && keys[j - 1] > k; --j) {
        keys[j] = keys[j - 1];
        perm[j] = perm[j - 1];
      }
      keys[j] = k;
      perm[j] = v;
    }
    return;
  }
  const int passes = std::max(1, (bits + 10) / 11);
  const int digit = (bits + passes - 1) / passes;
  const std::size_t buckets = std::size_t(1) << digit;
  const std::uint64_t mask = buckets - 1;
  histogram_.resize(buckets);
  for (int pass = 0; pass < passes; ++pass) {
    const int shift = pass * digit;
    std::fill(histogram_.begin(), histogram_.end(), 0u);
    const std::uint64_t* src = keys_.data();
    for (std::size_t k = 0; k < n; ++k) ++histogram_[(src[k] >> shift) & mask];
    if (histogram_[(src[0] >> shift) & mask] == n) continue;  // one digit value: nothing to do
    std::uint32_t sum = 0;
    for (auto& h : histogram_) {
      const std::uint32_t c = h;
      h = sum;
      sum += c;
    }
    const std::uint32_t* psrc = perm_.data();
    std::uint64_t* dst = keys_tmp_.data();
    std::uint32_t* pdst = perm_tmp_.data();
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t at = histogram_[(src[k] >> shift) & mask]++;
      dst[at] = src[k];
      pdst[at] = psrc[k];
    }
    keys_.swap(keys_tmp_);
    perm_.swap(perm_tmp_);
  }
}

void GridComponents::grid_pass(std::uint32_t b, std::uint32_t e, const float lo[3], const double extent_cells[3]) {
  const std::uint32_t n = e - b;
  // Cell coordinates are offset by 2 and each field has room for coordinate + 2, so the key
  // of a neighbour column (cx + dx, cy + dy) never aliases another real column.
  CellKeyLayout layout;
  for (int a = 0; a < 3; ++a) {
    const auto top = std::uint32_t(extent_cells[a]) + 1;  // >= every floor((v - lo) / cell)
    layout.bits[a] = std::bit_width(top + 5u);
  }
  sort_into_cells(b, n, lo, layout);
  const auto first_cell = std::uint32_t(parent_.size());
  make_cells(b, n);
  make_columns(first_cell, std::uint32_t(parent_.size()), layout.shift_y());
  link_neighbour_columns(layout);
}

// Every point's cell key, and the points' order sorted by it.
void GridComponents::sort_into_cells(std::uint32_t b, std::uint32_t n, const float lo[3], const CellKeyLayout& layout) {
  if (keys_.size() < n) {
    keys_.resize(n);
    keys_tmp_.resize(n);
    perm_.resize(n);
    perm_tmp_.resize(n);
  }
  // (v - lo) * inv never exceeds extent_cells by more than rounding, so floor() <= top.
  const double inv = 1.0 / cell_;
  const double lox = lo[0], loy = lo[1], loz = lo[2];
  const int shift_x = layout.shift_x(), shift_y = layout.shift_y();
  const float *X = lx_.data(), *Y = ly_.data(), *Z = lz_.data();
  const std::uint32_t* work = work_.data() + b;
  std::uint64_t* keys = keys_.data();
  std::uint32_t* perm = perm_.data();
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::uint32_t p = work[k];
    const auto cx = std::uint64_t(std::int64_t((double(X[p]) - lox) * inv)) + 2;
    const auto cy = std::uint64_t(std::int64_t((double(Y[p]) - loy) * inv)) + 2;
    const auto cz = std::uint64_t(std::int64_t((double(Z[p]) - loz) * inv)) + 2;
    keys[k] = (cx << shift_x) | (cy << shift_y) | cz;
    perm[k] = k;
  }
  radix_sort(n, layout.bits[0] + layout.bits[1] + layout.bits[2]);
}

// Cells, with their points copied in cell order and their bounding boxes.
void GridComponents::make_cells(std::uint32_t b, std::uint32_t n) {
  const auto first_cell = std::uint32_t(parent_.size());
  std::uint32_t soa = first_cell ? cell_begin_.back() + cell_size_.back() : 0;
  std::uint64_t prev = ~std::uint64_t(0);
  std::uint32_t c = 0;
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::uint32_t p = work_[b + perm_[k]];
    if (keys_[k] != prev) {
      prev = keys_[k];
      c = new_cell(soa);
      cell_key_.push_back(prev);
    }
    const float x = lx_[p], y = ly_[p], z = lz_[p];
    sx_[soa] = x;
    sy_[soa] = y;
    sz_[soa] = z;
    ++soa;
    ++cell_size_[c];
    cell_of_[p] = c;
    Box& bx = box_[c];
    bx.lo[0] = std::min(bx.lo[0], x);
    bx.lo[1] = std::min(bx.lo[1], y);
    bx.lo[2] = std::min(bx.lo[2], z);
    bx.hi[0] = std::max(bx.hi[0], x);
    bx.hi[1] = std::max(bx.hi[1], y);
    bx.hi[2] = std::max(bx.hi[2], z);
  }
}

// Columns: runs of cells with equal (x, y).
void GridComponents::make_columns(std::uint32_t first_cell, std::uint32_t end_cell, int shift_y) {
  col_key_.clear();
  col_begin_.clear();
  for (std::uint32_t d = first_cell; d < end_cell; ++d) {
    const std::uint64_t ck = cell_key_[d] >> shift_y;
    if (col_key_.empty() || col_key_.back() != ck) {
      col_key_.push_back(ck);
      col_begin_.push_back(d);
    }
  }
  col_begin_.push_back(end_cell);
}

// Neighbour columns: (x, y+1), (x, y+2) follow the column directly in key order; the rows
// x+1 and x+2 are each one window of at most five keys (y-2 .. y+2), found with a cursor
// per row that only moves forward.
void GridComponents::link_neighbour_columns(const CellKeyLayout& layout) {
  const std::size_t columns = col_key_.size();
  const std::uint64_t row = std::uint64_t(1) << layout.bits[1];
  const std::uint64_t zmask = (std::uint64_t(1) << layout.bits[2]) - 1;
  std::size_t cursor[3] = {0, 0, 0};
  for (std::size_t col = 0; col < columns; ++col) {
    const std::uint32_t c0 = col_begin_[col], c1 = col_begin_[col + 1];
    const std::uint64_t key = col_key_[col];
    // Within the column: cells up to two above.
    for (std::uint32_t a = c0; a < c1; ++a) {
      const std::uint64_t za = cell_key_[a] & zmask;
      std::uint32_t ra = find(a);
      for (std::uint32_t d = a + 1; d < c1 && (cell_key_[d] & zmask) <= za + 2; ++d) ra = try_link(a, ra, d);
    }
    for (std::size_t n = col + 1; n < columns && col_key_[n] <= key + 2; ++n)
      link_columns(c0, c1, col_begin_[n], col_begin_[n + 1], zmask);
    for (std::uint64_t dx = 1; dx <= 2; ++dx) {
      const std::uint64_t lo = key + dx * row - 2, hi = key + dx * row + 2;
      std::size_t cur = cursor[dx];
      while (cur < columns && col_key_[cur] < lo) ++cur;
      cursor[dx] = cur;
      for (std::size_t n = cur; n < columns && col_key_[n] <= hi; ++n)
        link_columns(c0, c1, col_begin_[n], col_begin_[n + 1], zmask);
    }
  }
}

void GridComponents::link_columns(std::uint32_t c0, std::uint32_t c1, std::uint32_t d0, std::uint32_t d1,
                                  std::uint64_t zmask) {
  std::uint32_t lo = d0;
  for (std::uint32_t c = c0; c < c1; ++c) {
    const std::uint64_t z = cell_key_[c] & zmask;
    while (lo < d1 && (cell_key_[lo] & zmask) + 2 < z) ++lo;
    std::uint32_t rc = find(c);
    for (std::uint32_t d = lo; d < d1 && (cell_key_[d] & zmask) <= z + 2; ++d) rc = try_link(c, rc, d);
  }
}

bool GridComponents::cells_linked(std::uint32_t c, std::uint32_t d) {
  if (cell_size_[c] > cell_size_[d]) std::swap(c, d);
  const Box& q = box_[d];
  const float* qx = sx_.data() + cell_begin_[d];
  const float* qy = sy_.data() + cell_begin_[d];
  const float* qz = sz_.data() + cell_begin_[d];
  const std::uint32_t nq = cell_size_[d];
  const std::uint32_t b = cell_begin_[c], e = b + cell_size_[c];
  const float thr = thr_;
  for (std::uint32_t i = b; i < e; ++i) {
    const float px = sx_[i], py = sy_[i], pz = sz_[i];
    // Distance from this point to the other cell's box first.
    const float gx = std::max(q.lo[0] - px, px - q.hi[0]);
    const float gy = std::max(q.lo[1] - py, py - q.hi[1]);
    const float gz = std::max(q.lo[2] - pz, pz - q.hi[2]);
    float g2 = 0;
    if (gx > 0) g2 += gx * gx;
    if (gy > 0) g2 += gy * gy;
    if (gz > 0) g2 += gz * gz;
    if (g2 >= thr_reject_) continue;
    stats_.pair_tests += nq;
    unsigned hit = 0;
    for (std::uint32_t j = 0; j < nq; ++j) hit |= unsigned(squared_distance(px, py, pz, qx[j], qy[j], qz[j]) < thr);
    if (hit) return true;
  }
  return false;
}

void GridComponents::sweep_pass(std::uint32_t b, std::uint32_t e, int axis) {
  const auto first = std::uint32_t(parent_.size());
  std::uint32_t soa = first ? cell_begin_.back() + cell_size_.back() : 0;
  for (std::uint32_t k = b; k < e; ++k) {
    const std::uint32_t p = work_[k];
    const std::uint32_t c = new_cell(soa);
    cell_key_.push_back(0);
    sx_[soa] = lx_[p];
    sy_[soa] = ly_[p];
    sz_[soa] = lz_[p];
    ++soa;
    cell_size_[c] = 1;
    box_[c] = Box{{lx_[p], ly_[p], lz_[p]}, {lx_[p], ly_[p], lz_[p]}};
    cell_of_[p] = c;
  }
  const std::uint32_t n = e - b;
  const float* a = axis == 0 ? sx_.data() : axis == 1 ? sy_.data() : sz_.data();
  const std::uint32_t s0 = cell_begin_[first];
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t si = s0 + i;
    for (std::uint32_t j = i + 1; j < n; ++j) {
      const std::uint32_t sj = s0 + j;
      if (double(a[sj]) - double(a[si]) > link_bound_) break;
      ++stats_.pair_tests;
      if (squared_distance(sx_[si], sy_[si], sz_[si], sx_[sj], sy_[sj], sz_[sj]) < thr_) {
        const std::uint32_t ri = find(first + i), rj = find(first + j);
        if (ri != rj) unite_roots(ri, rj);
      }
    }
  }
}

}  // namespace pnlidar::clustering
