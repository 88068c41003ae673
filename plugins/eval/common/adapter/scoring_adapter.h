#pragma once

// What the stages that score detections against labelled boxes (eval.classification,
// eval.learning) share on the framework side: the checks of the Detections they score and
// the framework's boxes in the core's terms.

#include <cstddef>
#include <stdexcept>

#include <fmt/format.h>

#include "pnlidar/scoring/classification_score.h"
#include "pnlidar/types/detections.h"
#include "pnlidar/types/ground_truth.h"

namespace pnlidar::plugins::scoring_adapter {

inline eval::AxisBox axis_box(const Box3& b) { return {b.min, b.max}; }

// One decision per probability and, when there is any verdict, the clusters whose boxes are
// matched. False when there are no verdicts (nothing more to check).
inline bool check_verdicts(const Detections& det) {
  const std::size_t n = det.size();
  if (det.human.size() != n)
    throw std::runtime_error(fmt::format("detections of scan {}: {} probabilities but {} decisions",
                                         det.header.sequence, n, det.human.size()));
  if (n == 0) return false;
  if (!det.clusters)
    throw std::runtime_error(fmt::format("detections of scan {} carry no clusters: their boxes are needed",
                                         det.header.sequence));
  return true;
}

}  // namespace pnlidar::plugins::scoring_adapter
