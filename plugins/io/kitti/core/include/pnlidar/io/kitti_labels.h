#pragma once

// KITTI object labels (label_2/NNNNNN.txt), one object per line in the rectified camera frame:
//   type truncated occluded alpha left top right bottom h w l x y z ry [score]
// (x, y, z) is the bottom centre of the box; ry the rotation about the camera's y axis.

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pnlidar::kitti {

struct KittiObject {
  std::string type;        // Car, Van, Truck, Pedestrian, Person_sitting, Cyclist, Tram, Misc, DontCare
  float truncated = 0;     // 0..1: how much leaves the image
  int occluded = 0;        // 0 visible, 1 partly, 2 largely occluded, 3 unknown
  float alpha = 0;         // observation angle, radians
  std::array<float, 4> bbox{0, 0, 0, 0};  // image box, pixels: left top right bottom
  float h = 0, w = 0, l = 0;              // metres
  float x = 0, y = 0, z = 0;              // bottom centre, rectified camera frame
  float ry = 0;                           // radians
  std::optional<float> score;             // a detector's confidence: the 16th column of results
};

// 15 columns (16 with a detector's score, read into `score`). Throws std::runtime_error
// "<file>:<line>: ..." on a malformed line.
std::vector<KittiObject> parse_kitti_labels(std::string_view text, const std::string& file);
std::vector<KittiObject> read_kitti_labels(const std::filesystem::path& file);

// A line as the KITTI devkit writes it (2 decimals; the score, when set, with 4), without the newline.
std::string format_kitti_label(const KittiObject& o);

// pnlidar's class for a KITTI type: lower case, Person_sitting -> "pedestrian", DontCare
// (regions nobody labelled) -> nothing.
std::optional<std::string> class_of_kitti_type(std::string_view type);
// And back: "pedestrian" -> "Pedestrian", ...; other classes are capitalised ("trolley" ->
// "Trolley"), which KITTI tools ignore as they do unknown types.
std::string kitti_type_of_class(std::string_view cls);

// Per-point class codes for GroundTruth::point_class: 0 background, then the classes in
// this order; anything else is kOtherClassCode.
inline constexpr std::array<const char*, 7> kClassCodes{"pedestrian", "cyclist", "car", "van", "truck", "tram", "misc"};
inline constexpr std::uint8_t kOtherClassCode = 8;
std::uint8_t class_code(std::string_view cls);

}  // namespace pnlidar::kitti
