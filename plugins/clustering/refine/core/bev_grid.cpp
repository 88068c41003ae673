#include "pnlidar/clustering/bev_grid.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace pnlidar::refine {

void BevGrid::fill_adjacency() const {
  grow(adjacent_begin_, cells() + 1);
  grow(adjacent_, 8 * cells());
  std::uint32_t end = 0;
  for (std::size_t c = 0; c < cells(); ++c) {
    adjacent_begin_[c] = end;
    if (dense_mode_) {  // the frame of empty cells makes every neighbour readable
      const std::int32_t* centre = dense_.data() + dense_position(column_[c], row_[c]);
      const std::ptrdiff_t w = stride_;
      const std::int32_t around[8] = {centre[-w - 1], centre[-w], centre[-w + 1], centre[-1],
                                      centre[1],      centre[w - 1], centre[w], centre[w + 1]};
      for (const std::int32_t n : around) {
        adjacent_[end] = std::uint32_t(n);
        end += n != kNone;  // written always, kept only when occupied: no branch to mispredict
      }
    } else {
      for (const auto& d : kOffsets)
        if (const std::int32_t n = neighbour(c, d[0], d[1]); n != kNone) adjacent_[end++] = std::uint32_t(n);
    }
  }
  adjacent_begin_[cells()] = end;
  adjacency_ready_ = true;
}

void BevGrid::build(const clustering::CloudView& cloud, std::span<const std::uint32_t> members, float cell, const Box& box) {
  cell_ = cell;
  adjacency_ready_ = false;
  x0_ = box.lo[0], y0_ = box.lo[1], min_z_ = box.lo[2];
  const float inverse = 1.0f / cell_;
  clear_dense();
  cells_ = 0;
  if (members.empty()) return;
  // At most one cell per member: sized once, so that binning appends with no test.
  grow(cell_of_, members.size());
  grow(column_, members.size()), grow(row_, members.size()), grow(zmax_, members.size()), grow(count_, members.size());
  const double framed_cells = (double((box.hi[0] - x0_) * inverse) + 3) * (double((box.hi[1] - y0_) * inverse) + 3);
  dense_mode_ = framed_cells <= double(kMaxDenseCells);
  if (dense_mode_) {
    columns_ = int((box.hi[0] - x0_) * inverse) + 1;
    rows_ = int((box.hi[1] - y0_) * inverse) + 1;
    stride_ = columns_ + 2;
    const std::size_t needed = std::size_t(stride_) * std::size_t(rows_ + 2);
    if (dense_.size() < needed) dense_.resize(needed, kNone);  // the rest is kNone already
    bin_dense(cloud, members, inverse);
  } else {  // a hash table at most half full: probes stay short
    const std::size_t capacity = std::bit_ceil(std::max<std::size_t>(16, 2 * members.size()));
    shift_ = 64 - std::countr_zero(capacity);
    table_keys_.assign(capacity, kEmptyKey);
    table_ids_.resize(capacity);
    bin_hashed(cloud, members, inverse);
  }
  if (ids_.size() < cells_) {
    const std::size_t old = ids_.size();
    ids_.resize(cells_);
    for (std::size_t c = old; c < ids_.size(); ++c) ids_[c] = std::uint32_t(c);
  }
}

// One read of the index per point and no branch: whether a point opens a new cell is as
// good as random in a wide cluster, so a mispredicted jump would cost more than the stores.
// The next free cell is written for every point and kept only when the point opened it;
// `cells` never passes the point count, so that slot always exists. Locals, not members, in
// the loop: the stores could otherwise alias them and force a reload per point.
void BevGrid::bin_dense(const clustering::CloudView& cloud, std::span<const std::uint32_t> members, float inverse) {
  const std::size_t n = members.size();
  const float* data = cloud.data;
  const std::size_t stride = cloud.stride;
  const float ox = x0_, oy = y0_;
  // The index seen from the frame's corner: cell (col, row) is at row * width + col.
  std::int32_t* index = dense_.data() + dense_position(0, 0);
  const std::size_t width = std::size_t(stride_);
  std::uint32_t* cell_of = cell_of_.data();
  int* columns = column_.data();
  int* rows = row_.data();
  float* zmax = zmax_.data();
  std::uint32_t* count = count_.data();
  std::int32_t cells = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const float* p = data + std::size_t(members[k]) * stride;
    const float z = p[2];
    const int col = int((p[0] - ox) * inverse), row = int((p[1] - oy) * inverse);
    std::int32_t& slot = index[std::size_t(row) * width + std::size_t(col)];
    const std::int32_t seen = slot;
    const bool fresh = seen == kNone;
    const std::int32_t id = fresh ? cells : seen;
    slot = id;
    columns[cells] = col, rows[cells] = row, zmax[cells] = z, count[cells] = 0;
    cells += fresh;
    cell_of[k] = std::uint32_t(id);
    ++count[id];
    zmax[id] = std::max(zmax[id], z);
  }
  cells_ = std::size_t(cells);
}

void BevGrid::bin_hashed(const clustering::CloudView& cloud, std::span<const std::uint32_t> members, float inverse) {
  std::uint64_t last_key = kEmptyKey;
  std::uint32_t last_cell = 0;
  for (std::size_t k = 0; k < members.size(); ++k) {
    const std::uint32_t i = members[k];
    const int col = int((cloud.x(i) - x0_) * inverse), row = int((cloud.y(i) - y0_) * inverse);
    const std::uint64_t key_k = key(col, row);
    if (key_k != last_key) {  // neighbouring returns of one ring often share a cell
      last_key = key_k;
      last_cell = find_or_add(col, row, cloud.z(i));
    }
    cell_of_[k] = last_cell;
    ++count_[last_cell];
    zmax_[last_cell] = std::max(zmax_[last_cell], cloud.z(i));
  }
}

// The dense index holds kNone everywhere between builds: only the cells of the last build are
// reset, which costs its cells, not its box.
void BevGrid::clear_dense() {
  if (dense_mode_)
    for (std::size_t c = 0; c < cells_; ++c) dense_[dense_position(column_[c], row_[c])] = kNone;
  dense_mode_ = false;
}

std::uint32_t BevGrid::find_or_add(int col, int row, float z) {
  const std::uint64_t k = key(col, row);
  const std::size_t mask = table_keys_.size() - 1;
  std::size_t s = slot_of(k);
  while (table_keys_[s] != k && table_keys_[s] != kEmptyKey) s = (s + 1) & mask;
  if (table_keys_[s] == kEmptyKey) table_keys_[s] = k, table_ids_[s] = kNone;
  std::int32_t& id = table_ids_[s];
  if (id == kNone) {
    id = std::int32_t(cells_++);
    column_[std::size_t(id)] = col, row_[std::size_t(id)] = row, zmax_[std::size_t(id)] = z, count_[std::size_t(id)] = 0;
  }
  return std::uint32_t(id);
}

float BevGrid::distance(std::size_t a, std::size_t b) const {
  const float dx = float(column_[a] - column_[b]), dy = float(row_[a] - row_[b]);
  return cell_ * std::sqrt(dx * dx + dy * dy);
}

}  // namespace pnlidar::refine
