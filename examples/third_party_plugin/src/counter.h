#pragma once

// The plugin's core: plain C++ with no pnlidar dependency, so that it can be unit-tested
// and reused on its own. stages.cpp adapts it to the framework.

#include <cstdint>
#include <optional>

namespace example {

// Produces start, start + step, start + 2 * step, ... : `count` values in all.
class Ticker {
 public:
  Ticker() = default;
  // Throws std::invalid_argument when a value would not fit in 64 bits (see fits()).
  Ticker(std::int64_t start, std::int64_t step, std::uint64_t count);

  // True when every value of such a sequence fits in a std::int64_t.
  static bool fits(std::int64_t start, std::int64_t step, std::uint64_t count);

  // The next value, or nothing once `count` values were produced.
  std::optional<std::int64_t> next();
  std::uint64_t remaining() const { return count_ - produced_; }
  // Starts the sequence again from `start`.
  void rewind() { produced_ = 0; }

 private:
  std::int64_t start_ = 0;
  std::int64_t step_ = 1;
  std::uint64_t count_ = 0;
  std::uint64_t produced_ = 0;
};

// The sum and number of the values seen so far.
class RunningSum {
 public:
  // Throws std::overflow_error when the sum would leave the range of std::int64_t.
  void add(std::int64_t value);
  std::uint64_t count() const { return count_; }
  std::int64_t total() const { return total_; }
  void clear() { *this = RunningSum(); }

 private:
  std::uint64_t count_ = 0;
  std::int64_t total_ = 0;
};

}  // namespace example
