#pragma once

#include <bit>
#include <cstdint>

namespace pnlidar::refine {

// A float's bits as an unsigned integer in the same order as the floats (finite values), so
// that a value and an index packed into one 64-bit key sort by value, then index, without a
// comparator that reads through the index.
inline std::uint32_t ordered_bits(float v) {
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(v == 0.0f ? 0.0f : v);  // -0 sorts as 0
  return bits & 0x80000000u ? ~bits : bits | 0x80000000u;
}

}  // namespace pnlidar::refine
