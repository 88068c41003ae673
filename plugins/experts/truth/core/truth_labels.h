#pragma once

// Labels clusters from ground-truth boxes, as an annotator would: the rule of the paper's
// evaluation (Sec. 7.3.1: a cluster is a person when its box overlaps a labelled person's box by
// more than 50 %), read as 3-D intersection over union of axis-aligned boxes. Framework-free.

#include <array>
#include <cstdint>
#include <span>

namespace pnlidar::experts {

struct AxisBox {
  std::array<float, 3> min{0, 0, 0};
  std::array<float, 3> max{0, 0, 0};
};

// Every box is first grown to at least this extent along each axis, about its centre: a far
// person hit by one ring is a flat box, and flat boxes would otherwise never overlap anything
// (so such a person would pass for background).
inline constexpr double kMinBoxExtent = 0.02;  // m

// Volume of the intersection over volume of the union, after growing both boxes to
// kMinBoxExtent; 0 when either box has a NaN corner or a negative extent (an empty box).
double iou_3d(const AxisBox& a, const AxisBox& b);

struct TruthObject {
  AxisBox box;
  bool target = false;  // one of the positive classes and seen well enough (visibility <= 1)
};

enum class Verdict : std::int8_t { kNegative = -1, kUnused = 0, kPositive = 1 };

struct LabelRules {
  double min_iou = 0.5;           // positive: IoU with a target object above this
  double negative_max_iou = 0.1;  // negative: IoU with every object (target or not) at most this
  std::uint32_t min_points = 3;   // smaller clusters are never labelled
};

// A cluster's label against every object of its frame. A cluster that is neither clearly a target
// nor clearly background (a person cut in two, a person with a trolley) is not used, and neither is
// one with a NaN corner.
Verdict label_cluster(const AxisBox& cluster, std::uint32_t points, std::span<const TruthObject> truth,
                      const LabelRules& rules);

}  // namespace pnlidar::experts
