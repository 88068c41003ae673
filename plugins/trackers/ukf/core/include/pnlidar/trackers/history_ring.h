#pragma once

// A track's most recent samples, at most `capacity` of them. Storage grows to the capacity
// once and is then overwritten in a circle, so a long-lived track costs no allocation and no
// shifting per frame.

#include <cstddef>
#include <vector>

#include "pnlidar/trackers/tracking_types.h"

namespace pnlidar::tracking {

class HistoryRing {
 public:
  explicit HistoryRing(std::size_t capacity = 600) : capacity_(capacity == 0 ? 1 : capacity) {}

  void push(const TrackSample& s) {
    if (ring_.size() < capacity_) {
      ring_.push_back(s);
      return;
    }
    ring_[head_] = s;
    head_ = (head_ + 1) % capacity_;
  }
  std::size_t size() const { return ring_.size(); }
  bool empty() const { return ring_.empty(); }
  std::size_t capacity() const { return capacity_; }
  // i = 0 is the oldest sample kept.
  const TrackSample& operator[](std::size_t i) const { return ring_[(head_ + i) % ring_.size()]; }
  const TrackSample& back() const { return (*this)[ring_.size() - 1]; }
  TrackSample& back() { return ring_[(head_ + ring_.size() - 1) % ring_.size()]; }

  // Oldest first.
  template <class Out>
  void copy_to(Out& out) const {
    out.reserve(out.size() + ring_.size());
    for (std::size_t i = 0; i < ring_.size(); ++i) out.push_back((*this)[i]);
  }

 private:
  std::size_t capacity_;
  std::size_t head_ = 0;  // index of the oldest sample once the ring is full
  std::vector<TrackSample> ring_;
};

}  // namespace pnlidar::tracking
