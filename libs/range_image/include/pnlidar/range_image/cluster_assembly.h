#pragma once

// Labels to clusters, and the union-find both range-image clusterers use. Framework-free.

#include <cstdint>
#include <span>
#include <vector>

namespace pnlidar::seg {

// Disjoint sets over 0..n-1 with path halving; reused from frame to frame.
class UnionFind {
 public:
  void reset(std::size_t n);
  // Adds one more set and returns its id.
  std::int32_t add() {
    parent_.push_back(std::int32_t(parent_.size()));
    return parent_.back();
  }
  std::int32_t find(std::int32_t a) {
    while (parent_[std::size_t(a)] != a) {
      parent_[std::size_t(a)] = parent_[std::size_t(parent_[std::size_t(a)])];
      a = parent_[std::size_t(a)];
    }
    return a;
  }
  // Joins the sets of a and b; the smaller root survives, so labels follow scan order.
  void unite(std::int32_t a, std::int32_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (a < b) parent_[std::size_t(b)] = a;
    else parent_[std::size_t(a)] = b;
  }
  std::size_t size() const { return parent_.size(); }

 private:
  std::vector<std::int32_t> parent_;
};

// Groups points by label (labels in [0, keys), -1 = in no cluster) and keeps the groups of
// min_points..max_points points. Clusters come in the order of their first point; the
// indices of a cluster are ascending.
class ClusterAssembler {
 public:
  void assemble(std::span<const std::int32_t> label_of_point, std::size_t keys,
                std::size_t min_points, std::size_t max_points);

  std::size_t size() const { return offsets_.size() - 1; }
  std::span<const std::uint32_t> cluster(std::size_t k) const {
    return {indices_.data() + offsets_[k], offsets_[k + 1] - offsets_[k]};
  }
  const std::vector<std::uint32_t>& indices() const { return indices_; }
  const std::vector<std::uint32_t>& offsets() const { return offsets_; }
  // Groups dropped by the size limits, this frame.
  std::size_t rejected_small() const { return rejected_small_; }
  std::size_t rejected_large() const { return rejected_large_; }

 private:
  std::vector<std::uint32_t> count_;
  std::vector<std::int32_t> id_;
  std::vector<std::uint32_t> indices_, offsets_{0}, cursor_;
  std::size_t rejected_small_ = 0, rejected_large_ = 0;
};

}  // namespace pnlidar::seg
