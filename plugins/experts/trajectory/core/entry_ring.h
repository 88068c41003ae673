#pragma once

// The buffered observations of one track: the frames in which a cluster updated it, each with
// the filter's estimate, the classifier's verdict and a copy of the cluster's feature row (the
// frame's feature matrix is not kept). Framework-free.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace pnlidar::trajectory_experts {

// One frame of a track in which a cluster updated it.
struct TrackEntry {
  std::uint64_t sequence = 0;  // frame of the cluster
  double stamp = 0;            // s
  double x = 0, y = 0;         // world position estimate, m
  double vx = 0, vy = 0;       // velocity estimate, m/s
  double var_x = 0, var_y = 0;  // position variances, m^2
  std::int32_t cluster = -1;   // index in that frame's cluster list
  float probability = std::numeric_limits<float>::quiet_NaN();  // P(human); NaN without a model
  float height = 0;            // m: the cluster's box height (0: unknown)
  float width = 0;             // m: the horizontal diagonal of the cluster's box (0: unknown)
  // The cluster's box on the floor, in the world frame (axis-aligned there), when known.
  bool has_footprint = false;
  double min_x = 0, max_x = 0, min_y = 0, max_y = 0;  // m
  bool human = false;          // the classifier's decision
  bool emitted = false;        // already given out as a sample by this expert
  bool held_back = false;      // refused for good: the classifier contradicted the label

  double variance() const { return var_x + var_y; }
};

// At most `capacity` entries, oldest first; a full ring drops its oldest entry on push. Storage
// grows to the capacity once and is then reused, also by the next track given the ring.
class EntryRing {
 public:
  EntryRing() = default;
  EntryRing(std::size_t capacity, std::uint32_t dimension) { clear(capacity, dimension); }

  // Empties the ring for rows of `dimension` floats, keeping its storage.
  void clear(std::size_t capacity, std::uint32_t dimension) {
    capacity_ = capacity < 1 ? 1 : capacity;
    dimension_ = dimension;
    head_ = size_ = 0;
    entries_.clear();
    rows_.clear();
  }

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  std::size_t capacity() const { return capacity_; }
  std::uint32_t dimension() const { return dimension_; }

  // i = 0 is the oldest entry.
  TrackEntry& operator[](std::size_t i) { return entries_[slot(i)]; }
  const TrackEntry& operator[](std::size_t i) const { return entries_[slot(i)]; }
  const TrackEntry& back() const { return (*this)[size_ - 1]; }
  std::span<const float> row(std::size_t i) const { return {rows_.data() + slot(i) * dimension_, dimension_}; }

  // Appends an entry and its row (row.size() must be dimension()). Returns true when the oldest
  // entry was dropped to make room.
  bool push(const TrackEntry& e, std::span<const float> row) {
    if (entries_.size() < capacity_) {  // still growing: slots are in order
      entries_.push_back(e);
      rows_.insert(rows_.end(), row.begin(), row.end());
      ++size_;
      return false;
    }
    // Full: the oldest slot takes the new entry and the next one becomes the oldest.
    entries_[head_] = e;
    std::copy(row.begin(), row.end(), rows_.begin() + std::ptrdiff_t(head_ * dimension_));
    head_ = (head_ + 1) % capacity_;
    return true;
  }

 private:
  std::size_t slot(std::size_t i) const { return (head_ + i) % capacity_; }

  std::size_t capacity_ = 1, head_ = 0, size_ = 0;
  std::uint32_t dimension_ = 0;
  std::vector<TrackEntry> entries_;
  std::vector<float> rows_;  // entries_.size() * dimension_, slot by slot
};

}  // namespace pnlidar::trajectory_experts
