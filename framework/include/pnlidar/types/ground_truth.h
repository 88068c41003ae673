#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "pnlidar/payload.h"
#include "pnlidar/types/frame_header.h"

namespace pnlidar {

// An axis-aligned box in the sensor frame, as the L-CAS labels are.
struct Box3 {
  std::array<float, 3> min{0, 0, 0};
  std::array<float, 3> max{0, 0, 0};
};

// One labelled object in one frame.
struct ObjectTruth {
  std::int32_t id = 0;        // stable over a sequence when the source knows it (else 0)
  std::string cls;            // "pedestrian", "group", "cyclist", "car", "trolley", ...
  Box3 box;                   // around the object's points (the labelled box)
  std::array<float, 3> centroid{0, 0, 0};
  int visibility = 0;         // 0 visible, 1 partially visible, 2 not seen at all
  std::uint32_t point_count = 0;
  // World-frame position and velocity on the floor, where the source knows them.
  std::array<double, 2> world_position{0, 0};
  std::array<double, 2> world_velocity{0, 0};
  bool has_world_state = false;
};

// Ground truth of one scan.
struct PNLIDAR_API GroundTruth : Payload {
  PNLIDAR_PAYLOAD("pnlidar.GroundTruth");
  nlohmann::json to_json() const override;
  FrameHeader header;
  std::vector<ObjectTruth> objects;
  // Per point of the matching PointCloud, when known (else empty): the object id (0 for
  // the static scene) and a class code (the source documents its codes).
  std::vector<std::int32_t> point_instance;
  std::vector<std::uint8_t> point_class;
};

}  // namespace pnlidar
