#pragma once

// One KITTI frame's labels as LiDAR-frame ground truth: boxes, the points in them,
// visibility, and per-point object ids.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "kitti_boxes.h"
#include "pnlidar/io/kitti_calib.h"
#include "pnlidar/io/kitti_labels.h"
#include "pnlidar/io/kitti_velodyne.h"

namespace pnlidar::kitti {

struct LidarObject {
  std::string cls;                 // pnlidar class (class_of_kitti_type)
  KittiObject label;               // as read
  LidarBox box;                    // oriented
  std::array<float, 3> min{}, max{};  // axis-aligned around `box`
  std::array<float, 3> centroid{};    // mean of its points (the box centre when it has none)
  std::uint32_t point_count = 0;      // points inside `box`
  int visibility = 0;
};

struct LidarTruth {
  std::vector<LidarObject> objects;
  // Per point: 1 + the index in `objects` of the first box holding it, 0 for none; and the
  // class code of that object (class_code), 0 for none.
  std::vector<std::int32_t> point_instance;
  std::vector<std::uint8_t> point_class;
};

// The L-CAS scale from KITTI's: occluded 0 and truncated at most 0.15 (KITTI's "easy")
// -> 0 visible; any occlusion (1 partly, 2 largely, 3 unknown) or more truncation -> 1
// partly visible; no LiDAR point at all -> 2 not seen.
int visibility_of(const KittiObject& label, std::uint32_t point_count);

// DontCare regions are skipped; with `classes` non-empty only those pnlidar classes are kept.
LidarTruth lidar_truth(const std::vector<KittiObject>& labels, const KittiCalib& calib,
                       const std::vector<VeloPoint>& points, const std::vector<std::string>& classes);

}  // namespace pnlidar::kitti
