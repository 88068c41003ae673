#pragma once

// Lines of the two text formats that multi-object-tracking tools read. Framework-free.
//
// MOTChallenge (MOT16/17 .txt; py-motmetrics, TrackEval):
//   frame,id,bb_left,bb_top,bb_width,bb_height,conf,x,y,z
// written on the ground plane of the world frame, in metres: the box is the track's footprint
// (a square of `footprint` m around it), x y its position, z 0; frames count from 1.
//
// KITTI tracking (devkit_tracking, TrackEval's KITTI 2D box):
//   frame track_id type truncated occluded alpha left top right bottom h w l x y z rotation_y [score]
// without a camera: the LiDAR-frame variant pnlidar's KITTI labels use, the position in the
// sensor frame at that scan (x y of the track, z at the box centre), l w h the person size,
// rotation_y the heading of its velocity; frames count from 0.

#include <cstdint>
#include <string>

namespace pnlidar::track_formats {

struct TrackRow {
  std::uint64_t frame = 0;  // 0-based
  std::int64_t id = 0;
  double x = 0, y = 0;      // MOT: world; KITTI: sensor frame
  double z = 0;             // KITTI: the box centre's height, sensor frame
  double heading = 0;       // rad, about +z from +x
  float score = 1;
};

struct PersonSize {
  double footprint = 0.6;  // m: MOT's square box
  double length = 0.6, width = 0.6, height = 1.7;  // m: KITTI's box
};

std::string mot_line(const TrackRow& r, const PersonSize& size);
std::string kitti_line(const TrackRow& r, const PersonSize& size, const std::string& type);

}  // namespace pnlidar::track_formats
