#include "bev_grid.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace pnlidar::refine {

void BevGrid::fill_neighbours() const {
  neighbours_.resize(8 * cells());
  for (std::size_t c = 0; c < cells(); ++c)
    for (int d = 0; d < 8; ++d) neighbours_[8 * c + std::size_t(d)] = neighbour(c, kOffsets[d][0], kOffsets[d][1]);
  neighbours_ready_ = true;
}

void BevGrid::build(const clustering::CloudView& cloud, std::span<const std::uint32_t> members, float cell, const Box& box) {
  cell_ = cell;
  neighbours_ready_ = false;
  x0_ = box.lo[0], y0_ = box.lo[1], min_z_ = box.lo[2];
  const float x1 = box.hi[0], y1 = box.hi[1];
  const float inverse = 1.0f / cell_;
  // A dense index when the box needs at most a few cells per point, else a hash table at
  // most half full (probes stay short).
  const double box_cells = members.empty() ? 0 : (double((x1 - x0_) * inverse) + 1) * (double((y1 - y0_) * inverse) + 1);
  if (box_cells <= 4.0 * double(members.size()) + 64) {
    width_ = members.empty() ? 0 : int((x1 - x0_) * inverse) + 1;
    height_ = members.empty() ? 0 : int((y1 - y0_) * inverse) + 1;
    dense_.assign(std::size_t(width_) * std::size_t(height_), kNone);
  } else {
    dense_.clear();
    const std::size_t capacity = std::bit_ceil(std::max<std::size_t>(16, 2 * members.size()));
    shift_ = 64 - std::countr_zero(capacity);
    table_keys_.assign(capacity, kEmptyKey);
    table_ids_.resize(capacity);
  }
  column_.clear(), row_.clear(), zmax_.clear();
  count_.clear();
  cell_of_.resize(members.size());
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
  if (ids_.size() < column_.size()) {
    const std::size_t old = ids_.size();
    ids_.resize(column_.size());
    for (std::size_t c = old; c < ids_.size(); ++c) ids_[c] = std::uint32_t(c);
  }
}

std::uint32_t BevGrid::find_or_add(int col, int row, float z) {
  std::int32_t* id = nullptr;
  if (!dense_.empty()) {
    id = &dense_[std::size_t(row) * std::size_t(width_) + std::size_t(col)];
  } else {
    const std::uint64_t k = key(col, row);
    const std::size_t mask = table_keys_.size() - 1;
    std::size_t s = slot_of(k);
    while (table_keys_[s] != k && table_keys_[s] != kEmptyKey) s = (s + 1) & mask;
    if (table_keys_[s] == kEmptyKey) table_keys_[s] = k, table_ids_[s] = kNone;
    id = &table_ids_[s];
  }
  if (*id == kNone) {
    *id = std::int32_t(column_.size());
    column_.push_back(col), row_.push_back(row), zmax_.push_back(z), count_.push_back(0);
  }
  return std::uint32_t(*id);
}

float BevGrid::distance(std::size_t a, std::size_t b) const {
  const float dx = float(column_[a] - column_[b]), dy = float(row_[a] - row_[b]);
  return cell_ * std::sqrt(dx * dx + dy * dy);
}

}  // namespace pnlidar::refine
