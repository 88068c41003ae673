#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "pnlidar/sim/types.hpp"

namespace pnlidar::sim {

enum class ObjectClass : std::uint8_t { pedestrian, trolley };

std::string_view to_string(ObjectClass object_class);  // "pedestrian", "trolley"

// 0 and 1 follow the L-CAS annotation tool; `hidden` marks objects with no points at all.
enum class Visibility : std::uint8_t { visible = 0, partial = 1, hidden = 2 };

// Ground truth for one dynamic object (person or trolley) in one frame.
struct ObjectTruth {
  std::int32_t id = 0;  // >= 1, equals the `instance` of its points, stable over the run
  ObjectClass object_class = ObjectClass::pedestrian;
  std::int32_t group = 0;  // people walking together share a group number; 0 = alone
  Box3f hit_box;           // sensor frame, around the object's points (zero when it has none)
  Box3f body_box;          // sensor frame, around the whole body, seen or not
  std::array<float, 3> centroid{0.0f, 0.0f, 0.0f};  // sensor frame, mean of its points
  std::uint32_t num_points = 0;
  // Beams whose ray meets the object when every other object is taken away, inside the
  // sensor's range. Visibility compares num_points with this.
  std::uint32_t unoccluded_rays = 0;
  Visibility visibility = Visibility::hidden;
  Vec2 position;  // world frame, on the floor under the body centre
  Vec2 velocity;  // world frame, m/s
  double heading = 0.0;  // world frame, radians
  double height = 0.0;   // metres
};

struct Frame {
  std::uint64_t sequence = 0;
  double stamp = 0.0;  // seconds since the start of the scenario
  Pose true_pose;      // sensor in the world frame
  Pose odom_pose;      // the same as integrated from noisy odometry (equal at frame 0)

  std::vector<SimPoint> points;        // sensor frame; beams with no return are left out
  std::vector<std::int32_t> instance;  // per point: 0 = static scene, else ObjectTruth::id
  std::vector<std::uint8_t> point_class;  // per point: a PointClass value
  // Per point: 1-based index into Simulator::static_objects(), 0 for dynamic objects.
  std::vector<std::uint16_t> static_object;
  std::vector<ObjectTruth> objects;  // every person and trolley present at this time, by id
};

}  // namespace pnlidar::sim
