#include "sample_picker.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace pnlidar::experts {

StreamPicker::StreamPicker(const Quota& quota, std::uint64_t seed) : quota_(quota), seed_(seed), rng_(seed) {}

void StreamPicker::reset() {
  rng_ = SplitMix64(seed_);
  positives_taken_ = negatives_taken_ = 0;
}

bool StreamPicker::done() const {
  return quota_.positives != 0 && quota_.negatives != 0 && positives_taken_ >= quota_.positives &&
         negatives_taken_ >= quota_.negatives;
}

std::uint64_t StreamPicker::negatives_wanted() const {
  // One negative per positive taken so far; after a finite positive total, the negative total.
  std::uint64_t target = positives_taken_;
  if (!positives_open() && quota_.negatives != 0) target = std::max(target, quota_.negatives);
  if (quota_.negatives != 0) target = std::min(target, quota_.negatives);
  return target > negatives_taken_ ? target - negatives_taken_ : 0;
}

void StreamPicker::pick(std::span<const std::uint32_t> positives, std::span<const std::uint32_t> negatives,
                        std::vector<std::uint32_t>& take_positives, std::vector<std::uint32_t>& take_negatives) {
  take_positives.clear();
  take_negatives.clear();
  for (std::uint32_t k : positives) {
    if (!positives_open()) break;
    // keep_probability 1 takes every one without a draw, as an annotator labelling everything.
    if (quota_.keep_probability < 1.0 && !(rng_.uniform() < quota_.keep_probability)) continue;
    take_positives.push_back(k);
    ++positives_taken_;
  }
  const std::uint64_t wanted = std::min<std::uint64_t>(negatives_wanted(), negatives.size());
  if (wanted == 0) return;
  // A partial Fisher-Yates shuffle picks `wanted` of them uniformly without replacement.
  shuffle_.assign(negatives.begin(), negatives.end());
  for (std::size_t i = 0; i < wanted; ++i) std::swap(shuffle_[i], shuffle_[i + rng_.below(shuffle_.size() - i)]);
  take_negatives.assign(shuffle_.begin(), shuffle_.begin() + std::ptrdiff_t(wanted));
  std::sort(take_negatives.begin(), take_negatives.end());
  negatives_taken_ += wanted;
}

RowReservoir::RowReservoir(std::size_t capacity, std::uint32_t dimension) : capacity_(capacity), dimension_(dimension) {
  values_.reserve(capacity * dimension);
  tags_.reserve(capacity);
}

void RowReservoir::offer(std::span<const float> row, RowTag tag, SplitMix64& rng) {
  if (row.size() != dimension_)
    throw std::invalid_argument("RowReservoir: a row of " + std::to_string(row.size()) +
                                " values offered to a sample of "
                                "dimension " +
                                std::to_string(dimension_));
  ++offered_;
  if (tags_.size() < capacity_) {
    values_.insert(values_.end(), row.begin(), row.end());
    tags_.push_back(tag);
    return;
  }
  if (capacity_ == 0) return;
  const std::uint64_t slot = rng.below(offered_);
  if (slot >= capacity_) return;
  std::copy(row.begin(), row.end(), values_.begin() + std::ptrdiff_t(slot * dimension_));
  tags_[slot] = tag;
}

void RowReservoir::clear() {
  values_.clear();
  tags_.clear();
  offered_ = 0;
}

}  // namespace pnlidar::experts
