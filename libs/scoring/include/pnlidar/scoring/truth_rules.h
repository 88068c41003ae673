#pragma once

// Which labelled objects a human classifier is scored against: the classes that are humans,
// the classes a candidate may overlap without counting, and the humans too hard to count
// (too few points, hardly seen, out of range), which are ignored rather than missed.
// Framework-free: a truth object is handed over as a plain view.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pnlidar/scoring/classification_score.h"

namespace pnlidar::eval {

struct TruthRules {
  std::vector<std::string> classes{"pedestrian"};    // truth classes that are humans
  std::vector<std::string> ignore_classes{"group"};  // overlapping them counts as nothing (VOC "difficult")
  std::uint32_t min_points = 5;                      // humans with fewer points are ignored
  int max_visibility = 1;                            // humans with a higher code (2 = not seen) are ignored
  double min_range_m = 0, max_range_m = 0;           // horizontal range of the humans scored; max 0 = no limit
};

enum class TruthRole : std::uint8_t {
  Human,    // one of `classes` (checked first)
  Ignored,  // one of `ignore_classes`
  Other,    // neither: a candidate overlapping it is a false positive
};

TruthRole truth_role(std::string_view cls, const TruthRules& rules);

// One labelled object of a scan, as the scoring sees it (sensor frame).
struct TruthObject {
  std::string_view cls;
  AxisBox box;
  std::array<float, 3> centroid{0, 0, 0};
  int visibility = 0;  // 0 visible, 1 partially visible, 2 not seen
  std::uint32_t point_count = 0;
};

// The box candidates are matched against, with the horizontal range of the object's centroid:
// ignored unless it is a human that passes every rule. Nothing for an object of another class.
std::optional<TruthBox> truth_box(const TruthObject& object, const TruthRules& rules);

}  // namespace pnlidar::eval
