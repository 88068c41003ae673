#pragma once

// Precision-recall curve and average precision of a ranked list of detections, PASCAL VOC
// 2010+ style (all-point interpolation). Framework-free.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace pnlidar::eval {

// One scored detection that was judged against the truth.
struct RankedDetection {
  float score = 0;         // higher is more confident; must be finite
  bool true_positive = false;
};

// The curve after every distinct score: detections scoring >= threshold are called human.
struct PrPoint {
  double recall = 0;
  double precision = 0;
  float threshold = 0;
};

struct PrCurve {
  std::vector<PrPoint> points;  // threshold descending, recall non-decreasing
  double ap = 0;                // NaN when there are no positives to find
  std::uint64_t positives = 0;  // the truths recall is measured against
};

// `positives` is the number of truths to be found, including those no detection reached.
// Detections with equal scores enter the curve together (one point per distinct score), so
// the result does not depend on the order in which ties were listed.
PrCurve precision_recall(std::span<const RankedDetection> detections, std::uint64_t positives);

// Area under the curve with precision made monotone from the right (VOC 2010+):
// sum over recall steps of the step times the best precision at that recall or beyond.
double average_precision(std::span<const PrPoint> points);

// The curve as CSV: a "recall,precision,threshold" header, then one row per point in order.
std::string pr_csv(const PrCurve& curve);

}  // namespace pnlidar::eval
