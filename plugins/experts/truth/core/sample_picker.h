#pragma once

// Which labelled clusters become training samples: a 1:1 stream of positives and negatives
// frame by frame, or a uniform random sample of fixed size over a whole range of frames.
// Framework-free; every random choice comes from one seeded SplitMix64, so a seed fixes the
// samples on every platform (no std:: distribution, whose output differs between libraries).

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace pnlidar::experts {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed = 0) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1), 53 random bits.
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }
  // Uniform in [0, n), n > 0, without modulo bias (rejection of the short last stretch).
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t limit = ~std::uint64_t(0) - (~std::uint64_t(0) % n);
    std::uint64_t x;
    do x = next();
    while (x >= limit);
    return x % n;
  }

 private:
  std::uint64_t state_;
};

// Stream mode. Each eligible positive is taken with probability keep_probability, and as many
// random negatives of the same frame are taken to match; when a frame has too few negatives the
// shortfall is carried to later frames. Once a finite positive total is complete, negatives go on
// alone up to their own total. 0 means no limit.
class StreamPicker {
 public:
  struct Quota {
    std::uint64_t positives = 0, negatives = 0;  // totals over the run; 0 = unlimited
    double keep_probability = 1.0;
  };
  StreamPicker(const Quota& quota, std::uint64_t seed);

  // From one frame's eligible cluster indices, the ones to take (each list keeps the input order).
  void pick(std::span<const std::uint32_t> positives, std::span<const std::uint32_t> negatives,
            std::vector<std::uint32_t>& take_positives, std::vector<std::uint32_t>& take_negatives);
  std::uint64_t positives_taken() const { return positives_taken_; }
  std::uint64_t negatives_taken() const { return negatives_taken_; }
  // Both totals reached (never, when one is unlimited).
  bool done() const;
  void reset();

 private:
  bool positives_open() const { return quota_.positives == 0 || positives_taken_ < quota_.positives; }
  std::uint64_t negatives_wanted() const;

  Quota quota_;
  std::uint64_t seed_;
  SplitMix64 rng_;
  std::uint64_t positives_taken_ = 0, negatives_taken_ = 0;
  std::vector<std::uint32_t> shuffle_;  // reused
};

// Where a sampled row came from.
struct RowTag {
  std::uint64_t sequence = 0;
  std::int32_t cluster = -1;
};

// A uniform random sample of `capacity` rows from a stream of unknown length (Vitter's
// algorithm R): after n offers each row is held with probability capacity / n, whatever its
// position in the stream, so a sample over a range is spread over the whole range.
class RowReservoir {
 public:
  RowReservoir() = default;
  RowReservoir(std::size_t capacity, std::uint32_t dimension);

  void offer(std::span<const float> row, RowTag tag, SplitMix64& rng);
  std::size_t size() const { return tags_.size(); }
  std::size_t capacity() const { return capacity_; }
  std::uint64_t offered() const { return offered_; }
  std::uint32_t dimension() const { return dimension_; }
  std::span<const float> row(std::size_t k) const { return {values_.data() + k * dimension_, dimension_}; }
  const RowTag& tag(std::size_t k) const { return tags_[k]; }
  void clear();

 private:
  std::size_t capacity_ = 0;
  std::uint32_t dimension_ = 0;
  std::uint64_t offered_ = 0;
  std::vector<float> values_;  // capacity * dimension, reserved once
  std::vector<RowTag> tags_;
};

}  // namespace pnlidar::experts
