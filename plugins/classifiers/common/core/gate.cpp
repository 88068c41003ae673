#include "pnlidar/classify/gate.h"

#include <cmath>

namespace pnlidar::classify {

GateDecision decide(double score_old, double score_new, double tolerance) {
  if (std::isnan(score_new)) return {true, "no validation samples of both classes"};
  if (std::isnan(score_old)) return {true, "no model in use"};
  if (score_new + tolerance >= score_old) return {true, "scores no worse"};
  return {false, "scores worse"};
}

}  // namespace pnlidar::classify
