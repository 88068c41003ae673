#include "pnlidar/classify/average_precision.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace pnlidar::classify {

double average_precision(std::span<const float> scores, std::span<const std::int8_t> labels) {
  if (scores.size() != labels.size())
    throw std::invalid_argument("average_precision: " + std::to_string(scores.size()) + " scores for " +
                                std::to_string(labels.size()) + " labels");
  std::vector<std::uint32_t> order(scores.size());
  std::iota(order.begin(), order.end(), 0u);
  // NaN ranks last: a model that cannot score a row has not found it.
  auto key = [&](std::uint32_t i) { return std::isnan(scores[i]) ? -std::numeric_limits<float>::infinity() : scores[i]; };
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key(a) > key(b); });
  double sum = 0;
  std::size_t ranked = 0, hits = 0;
  for (std::size_t first = 0; first < order.size();) {
    std::size_t last = first, group_hits = 0;
    while (last < order.size() && key(order[last]) == key(order[first])) group_hits += labels[order[last++]] > 0;
    ranked += last - first;
    hits += group_hits;
    sum += double(group_hits) * double(hits) / double(ranked);
    first = last;
  }
  return hits == 0 ? std::numeric_limits<double>::quiet_NaN() : sum / double(hits);
}

}  // namespace pnlidar::classify
