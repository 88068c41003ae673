#pragma once

// The no-expert baseline's draw: k items of a list, uniformly without replacement. Framework-free.
// std::mt19937_64's output is fixed by the standard; std:: distributions are not (they differ
// between standard libraries), so the bounded draw is done here and a seed gives the same picks
// everywhere.

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

namespace pnlidar::trajectory_experts {

// Uniform in [0, n), n > 0, without modulo bias (draws in the short last stretch are redrawn).
inline std::uint64_t uniform_below(std::mt19937_64& rng, std::uint64_t n) {
  const std::uint64_t limit = std::mt19937_64::max() - (std::mt19937_64::max() % n);
  std::uint64_t x = rng();
  while (x >= limit) x = rng();
  return x % n;
}

// Moves k items chosen uniformly at random (without replacement) to the front of `items`, in
// the order drawn (a partial Fisher-Yates shuffle), and drops the rest. k >= size keeps all,
// shuffled the same way.
template <class T>
void keep_random(std::vector<T>& items, std::size_t k, std::mt19937_64& rng) {
  const std::size_t n = items.size();
  if (k > n) k = n;
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t j = i + std::size_t(uniform_below(rng, n - i));
    std::swap(items[i], items[j]);
  }
  items.resize(k);
}

}  // namespace pnlidar::trajectory_experts
