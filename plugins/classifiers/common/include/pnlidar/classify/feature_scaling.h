#pragma once

// Min-max scaling of feature attributes to [-1, 1] (LIBSVM's svm-scale), with the ranges
// learned from the training rows and kept in the model. Framework-free.

#include <cstddef>
#include <span>
#include <vector>

namespace pnlidar::classify {

class MinMaxScaling {
 public:
  MinMaxScaling() = default;
  // Throws std::invalid_argument when the sizes differ, a bound is not finite or min > max.
  MinMaxScaling(std::vector<double> min, std::vector<double> max);

  // The range of every attribute over `rows` (row-major, `dimension` values a row).
  // Throws std::invalid_argument naming the row and attribute of a non-finite value.
  static MinMaxScaling fit(std::span<const float> rows, std::size_t dimension);

  std::size_t dimension() const { return min_.size(); }
  const std::vector<double>& min() const { return min_; }
  const std::vector<double>& max() const { return max_; }

  // -1 + 2 (x - min) / (max - min): the minimum maps to exactly -1 and the maximum to
  // exactly +1. Values outside the training range land outside [-1, 1] (no clipping, as
  // svm-scale with a range file); an attribute with min == max maps to 0.
  double apply(std::size_t attribute, double value) const {
    const double span = max_[attribute] - min_[attribute];
    return span > 0 ? -1.0 + 2.0 * (value - min_[attribute]) / span : 0.0;
  }
  // Scales whole rows: `out` has the size of `rows`, a multiple of dimension().
  void apply(std::span<const float> rows, std::span<float> out) const;

 private:
  std::vector<double> min_, max_;
};

}  // namespace pnlidar::classify
