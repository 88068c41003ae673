#include "counter.h"

#include <stdexcept>
#include <string>

namespace example {

bool Ticker::fits(std::int64_t start, std::int64_t step, std::uint64_t count) {
  if (count == 0) return true;
  // The values are monotonic, so checking the last one is enough.
  if (count - 1 > std::uint64_t(INT64_MAX)) return false;
  std::int64_t span = 0, last = 0;
  return !__builtin_mul_overflow(step, std::int64_t(count - 1), &span) &&
         !__builtin_add_overflow(start, span, &last);
}

Ticker::Ticker(std::int64_t start, std::int64_t step, std::uint64_t count)
    : start_(start), step_(step), count_(count) {
  if (!fits(start, step, count))
    throw std::invalid_argument("start + step * (count - 1) does not fit in a 64-bit integer");
}

std::optional<std::int64_t> Ticker::next() {
  if (produced_ >= count_) return std::nullopt;
  // fits() guarantees no overflow here.
  return start_ + step_ * std::int64_t(produced_++);
}

void RunningSum::add(std::int64_t value) {
  std::int64_t sum = 0;
  if (__builtin_add_overflow(total_, value, &sum))
    throw std::overflow_error("the sum leaves the range of a 64-bit integer after " +
                              std::to_string(count_) + " values");
  total_ = sum;
  ++count_;
}

}  // namespace example
