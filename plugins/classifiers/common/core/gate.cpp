#include "pnlidar/classify/gate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace pnlidar::classify {

double mean_log_likelihood(std::span<const float> p_human, std::span<const std::int8_t> labels) {
  if (p_human.size() != labels.size())
    throw std::invalid_argument("mean_log_likelihood: " + std::to_string(p_human.size()) + " probabilities for " +
                                std::to_string(labels.size()) + " labels");
  if (p_human.empty()) return std::numeric_limits<double>::quiet_NaN();
  constexpr double kFloor = 1e-6;
  double sum = 0;
  for (std::size_t k = 0; k < p_human.size(); ++k) {
    const double p = std::isnan(p_human[k]) ? (labels[k] > 0 ? 0.0 : 1.0) : double(p_human[k]);
    const double human = std::clamp(p, kFloor, 1 - kFloor);
    sum += std::log(labels[k] > 0 ? human : 1 - human);
  }
  return sum / double(p_human.size());
}

GateDecision decide(double score_old, double score_new, double tolerance) {
  if (std::isnan(score_new)) return {true, "no validation samples of both classes"};
  if (std::isnan(score_old)) return {true, "no model in use"};
  if (score_new + tolerance >= score_old) return {true, "scores no worse"};
  return {false, "scores worse"};
}

}  // namespace pnlidar::classify
