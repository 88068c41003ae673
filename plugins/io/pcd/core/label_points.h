#pragma once

// Ties L-CAS labels to the points of their scan: how many points each label holds and,
// when the scan carries per-point instance ids, which id each label is.

#include <cstdint>
#include <vector>

#include "lcas_labels.h"
#include "pnlidar/io/pcd_scan.h"

namespace pnlidar::pcd {

struct LabelMatch {
  std::uint32_t point_count = 0;
  std::int32_t instance = 0;  // 0 when the scan has no ids or no id fits
};

// Without per-point ids: the points inside each label's box. The boxes are widened by half
// a unit of the 6th significant digit, the rounding of the label files, so the points on
// the box faces (which define it) stay inside.
// With per-point ids: each label takes the non-zero id most of its in-box points carry, the
// largest overlaps first, each id at most once; its count is then that id's point count.
std::vector<LabelMatch> match_labels_to_points(const Scan& scan, const std::vector<LcasLabel>& labels);

// True when p lies in the label's box widened as above.
bool inside_label_box(const LcasLabel& label, float x, float y, float z);

}  // namespace pnlidar::pcd
