#include "pnlidar/range_image/cluster_assembly.h"

namespace pnlidar::seg {

void UnionFind::reset(std::size_t n) {
  parent_.resize(n);
  for (std::size_t i = 0; i < n; ++i) parent_[i] = std::int32_t(i);
}

void ClusterAssembler::assemble(std::span<const std::int32_t> label_of_point, std::size_t keys,
                                std::size_t min_points, std::size_t max_points) {
  count_.assign(keys, 0);
  for (std::int32_t l : label_of_point)
    if (l >= 0) ++count_[std::size_t(l)];
  // Cluster ids in the order of each label's first point.
  id_.assign(keys, -1);
  offsets_.clear();
  offsets_.push_back(0);
  rejected_small_ = rejected_large_ = 0;
  std::uint32_t total = 0;
  std::int32_t next = 0;
  for (std::int32_t l : label_of_point) {
    if (l < 0) continue;
    const std::uint32_t c = count_[std::size_t(l)];
    if (c == 0) continue;  // already seen (counted once, below)
    count_[std::size_t(l)] = 0;
    if (c < min_points) {
      ++rejected_small_;
      continue;
    }
    if (c > max_points) {
      ++rejected_large_;
      continue;
    }
    id_[std::size_t(l)] = next++;
    total += c;
    offsets_.push_back(total);
  }
  indices_.resize(total);
  cursor_.assign(offsets_.begin(), offsets_.end() - 1);
  for (std::size_t i = 0; i < label_of_point.size(); ++i) {
    const std::int32_t l = label_of_point[i];
    if (l < 0) continue;
    const std::int32_t k = id_[std::size_t(l)];
    if (k >= 0) indices_[cursor_[std::size_t(k)]++] = std::uint32_t(i);
  }
}

}  // namespace pnlidar::seg
