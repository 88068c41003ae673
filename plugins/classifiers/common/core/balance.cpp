#include "pnlidar/classify/balance.h"

#include <algorithm>
#include <random>
#include <stdexcept>
#include <string>

namespace pnlidar::classify {

Balance parse_balance(std::string_view text) {
  if (text == "none") return Balance::None;
  if (text == "subsample") return Balance::Subsample;
  throw std::invalid_argument("balance '" + std::string(text) + "': expected none or subsample");
}

const char* to_string(Balance b) { return b == Balance::None ? "none" : "subsample"; }

std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t value) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ull * (value + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

std::vector<std::uint32_t> balanced_rows(std::span<const std::int8_t> labels, Balance mode, std::uint64_t seed) {
  std::vector<std::uint32_t> positives, negatives;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] != 1 && labels[i] != -1)
      throw std::invalid_argument("row " + std::to_string(i) + " has label " + std::to_string(int(labels[i])) +
                                  "; labels are +1 or -1");
    (labels[i] > 0 ? positives : negatives).push_back(std::uint32_t(i));
  }
  std::vector<std::uint32_t> rows;
  if (mode == Balance::None || positives.size() == negatives.size()) {
    rows.resize(labels.size());
    for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = std::uint32_t(i);
    return rows;
  }
  std::vector<std::uint32_t>& larger = positives.size() > negatives.size() ? positives : negatives;
  const std::vector<std::uint32_t>& smaller = positives.size() > negatives.size() ? negatives : positives;
  // Partial Fisher-Yates: the first smaller.size() entries become a uniform random subset.
  std::mt19937_64 rng(seed);
  for (std::size_t i = 0; i < smaller.size(); ++i) {
    const std::size_t j = i + std::size_t(uniform_below(rng, larger.size() - i));
    std::swap(larger[i], larger[j]);
  }
  rows = smaller;
  rows.insert(rows.end(), larger.begin(), larger.begin() + std::ptrdiff_t(smaller.size()));
  std::sort(rows.begin(), rows.end());
  return rows;
}

}  // namespace pnlidar::classify
