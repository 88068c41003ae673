#pragma once

// Which training rows to use so that positives and negatives are 1:1 (the paper's Sec. 5.1).
// Framework-free.

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace pnlidar::classify {

enum class Balance {
  None,       // every row
  Subsample,  // every row of the smaller class, a seeded random subset of the larger one
};

// "none" | "subsample"; throws std::invalid_argument otherwise.
Balance parse_balance(std::string_view text);
const char* to_string(Balance b);

// Indices of the rows to train on, ascending. Labels are +1 / -1. Subsample keeps
// min(#pos, #neg) rows of each class; the same seed and labels give the same rows.
std::vector<std::uint32_t> balanced_rows(std::span<const std::int8_t> labels, Balance mode, std::uint64_t seed);

// A 64-bit mix of a seed and a value (splitmix64), for per-round and per-fold seeds.
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t value);

// Uniform integer in [0, n) from a 64-bit generator, by rejection (no modulo bias, and
// the same on every standard library, unlike std::uniform_int_distribution).
template <class Engine>
std::uint64_t uniform_below(Engine& rng, std::uint64_t n) {
  const std::uint64_t limit = ~std::uint64_t(0) - (~std::uint64_t(0) % n);
  for (;;) {
    const std::uint64_t x = rng();
    if (x < limit) return x % n;
  }
}

}  // namespace pnlidar::classify
