#pragma once

// The acceptance gate of online learning: a retrained model replaces the one in use only if it
// scores the samples the learner trusts no worse. The score is the average precision of P(human)
// on those samples, the measure the learner is judged by on held-out scans, or their mean
// log-likelihood, which still tells apart two models that both rank them perfectly.
// Framework-free.

#include <cstdint>
#include <span>
#include <string>

#include "pnlidar/classify/average_precision.h"

namespace pnlidar::classify {

// Mean log P(true label) of `p_human` against `labels` (> 0: human): ≤ 0, higher is better.
// Each P is clamped to [1e-6, 1 - 1e-6] first, so one confident mistake costs at most
// log(1e-6) ≈ -13.8 nats instead of making the mean -inf. NaN without rows; a NaN P counts as
// the worst. Throws std::invalid_argument when the sizes differ.
double mean_log_likelihood(std::span<const float> p_human, std::span<const std::int8_t> labels);

struct GateDecision {
  bool accepted = true;
  std::string reason;
};

// `score_old`: the model in use, NaN when there is none; `score_new`: the new model's; both
// NaN when there were no validation samples of both classes. A model is refused only when it
// scores below the one in use by more than `tolerance`.
GateDecision decide(double score_old, double score_new, double tolerance);

}  // namespace pnlidar::classify
