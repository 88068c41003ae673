#pragma once

// The acceptance gate of online learning: a retrained model replaces the one in use only if it
// ranks the samples the learner trusts no worse. The score is the average precision of P(human)
// on those samples, the measure the learner is judged by on held-out scans. Framework-free.

#include <string>

#include "pnlidar/classify/average_precision.h"

namespace pnlidar::classify {


struct GateDecision {
  bool accepted = true;
  std::string reason;
};

// `score_old`: the model in use, NaN when there is none; `score_new`: the new model's; both
// NaN when there were no validation samples of both classes. A model is refused only when it
// scores below the one in use by more than `tolerance`.
GateDecision decide(double score_old, double score_new, double tolerance);

}  // namespace pnlidar::classify
