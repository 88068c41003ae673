#include "pnlidar/classify/feature_scaling.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pnlidar::classify {

MinMaxScaling::MinMaxScaling(std::vector<double> min, std::vector<double> max)
    : min_(std::move(min)), max_(std::move(max)) {
  if (min_.size() != max_.size())
    throw std::invalid_argument("scaling: " + std::to_string(min_.size()) + " minima but " +
                                std::to_string(max_.size()) + " maxima");
  for (std::size_t j = 0; j < min_.size(); ++j) {
    if (!std::isfinite(min_[j]) || !std::isfinite(max_[j]))
      throw std::invalid_argument("scaling: the range of attribute " + std::to_string(j) + " is not finite");
    if (min_[j] > max_[j])
      throw std::invalid_argument("scaling: attribute " + std::to_string(j) + " has min " +
                                  std::to_string(min_[j]) + " above max " + std::to_string(max_[j]));
  }
}

MinMaxScaling MinMaxScaling::fit(std::span<const float> rows, std::size_t dimension) {
  if (dimension == 0) throw std::invalid_argument("scaling: the dimension is 0");
  if (rows.size() % dimension != 0)
    throw std::invalid_argument("scaling: " + std::to_string(rows.size()) + " values are not whole rows of " +
                                std::to_string(dimension));
  if (rows.empty()) throw std::invalid_argument("scaling: no rows to learn the ranges from");
  std::vector<double> lo(dimension, 0.0), hi(dimension, 0.0);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::size_t j = i % dimension;
    const double v = rows[i];
    if (!std::isfinite(v))
      throw std::invalid_argument("scaling: row " + std::to_string(i / dimension) + ", attribute " +
                                  std::to_string(j) + " is not finite");
    if (i < dimension) {
      lo[j] = hi[j] = v;
    } else {
      lo[j] = std::min(lo[j], v);
      hi[j] = std::max(hi[j], v);
    }
  }
  return MinMaxScaling(std::move(lo), std::move(hi));
}

void MinMaxScaling::apply(std::span<const float> rows, std::span<float> out) const {
  const std::size_t d = dimension();
  if (d == 0 || rows.size() % d != 0 || out.size() != rows.size())
    throw std::invalid_argument("scaling: " + std::to_string(rows.size()) + " values do not make rows of " +
                                std::to_string(d) + " (or the output has another size)");
  for (std::size_t i = 0; i < rows.size(); ++i) out[i] = float(apply(i % d, rows[i]));
}

}  // namespace pnlidar::classify
