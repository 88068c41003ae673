#include "truth_labels.h"

#include <algorithm>
#include <cmath>

namespace pnlidar::experts {

namespace {

struct Interval {
  double lo, hi;
};

// The box's extent along one axis, grown to kMinBoxExtent; an empty interval when unusable.
Interval axis(const AxisBox& b, int a) {
  const double lo = b.min[a], hi = b.max[a];
  if (!(hi >= lo)) return {0, -1};  // NaN or an empty box
  if (hi - lo >= kMinBoxExtent) return {lo, hi};
  const double mid = 0.5 * (lo + hi);
  return {mid - 0.5 * kMinBoxExtent, mid + 0.5 * kMinBoxExtent};
}

bool usable(const AxisBox& b) {
  for (int a = 0; a < 3; ++a)
    if (!(b.max[a] >= b.min[a]) || !std::isfinite(b.min[a]) || !std::isfinite(b.max[a])) return false;
  return true;
}

}  // namespace

double iou_3d(const AxisBox& a, const AxisBox& b) {
  if (!usable(a) || !usable(b)) return 0;
  double overlap = 1, va = 1, vb = 1;
  for (int k = 0; k < 3; ++k) {
    const Interval ia = axis(a, k), ib = axis(b, k);
    va *= ia.hi - ia.lo;
    vb *= ib.hi - ib.lo;
    const double lo = std::max(ia.lo, ib.lo), hi = std::min(ia.hi, ib.hi);
    overlap *= hi > lo ? hi - lo : 0.0;
  }
  return overlap / (va + vb - overlap);
}

Verdict label_cluster(const AxisBox& cluster, std::uint32_t points, std::span<const TruthObject> truth,
                      const LabelRules& rules) {
  if (points < rules.min_points || !usable(cluster)) return Verdict::kUnused;
  double best_target = 0, best_any = 0;
  for (const TruthObject& o : truth) {
    const double iou = iou_3d(cluster, o.box);
    best_any = std::max(best_any, iou);
    if (o.target) best_target = std::max(best_target, iou);
  }
  if (best_target > rules.min_iou) return Verdict::kPositive;
  if (best_any <= rules.negative_max_iou) return Verdict::kNegative;
  return Verdict::kUnused;
}

}  // namespace pnlidar::experts
