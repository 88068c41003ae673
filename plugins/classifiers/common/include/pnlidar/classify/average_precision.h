#pragma once

// A ranking's average precision: what the online learner is judged by on held-out scans, and
// what its gate and the SVM's grid search can judge models by. Framework-free.

#include <cstdint>
#include <span>

namespace pnlidar::classify {

// Average precision of `scores` against `labels` (> 0: positive): the mean, over the positives,
// of the precision among the samples ranked at or above each. Samples of equal score are ranked
// together (each positive among them gets the precision after all of them), so the order of
// the rows never matters. NaN without a positive.
double average_precision(std::span<const float> scores, std::span<const std::int8_t> labels);

}  // namespace pnlidar::classify
