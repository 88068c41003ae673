// sinks.kitti_labels: ground truth (or detections) as KITTI label files. With a calibration
// the boxes go to the camera frame in the official format; without one, to the LiDAR-frame
// variant of derived_label_lidar/ (box centre, l w h, yaw).

#include <cstdio>
#include <stdexcept>

#include "core/kitti_boxes.h"
#include "kitti_stages.h"
#include "pnlidar/executor.h"
#include "pnlidar/types/ground_truth.h"

namespace pnlidar::plugins {

namespace fs = std::filesystem;

namespace {

constexpr const char* kLidarHeader =
    "# type truncated occluded x y z l w h yaw num_points_in_box   (LiDAR frame; x,y,z = box CENTER; yaw about "
    "+z from +x)\n";

// Our boxes are axis-aligned: yaw 0, length along x.
kitti::LidarBox box_of(const ObjectTruth& o) {
  kitti::LidarBox b;
  for (std::size_t a = 0; a < 3; ++a) b.centre[a] = 0.5 * (double(o.box.min[a]) + double(o.box.max[a]));
  b.length = double(o.box.max[0]) - o.box.min[0];
  b.width = double(o.box.max[1]) - o.box.min[1];
  b.height = double(o.box.max[2]) - o.box.min[2];
  return b;
}

// Visibility 0 / 1 / 2 (not seen at all) as KITTI occlusion 0 / 1 / 2 (largely occluded).
int occlusion_of(int visibility) { return visibility <= 0 ? 0 : visibility == 1 ? 1 : 2; }

std::string camera_line(const ObjectTruth& o, const kitti::KittiCalib& calib) {
  kitti::KittiObject k;
  k.type = kitti::kitti_type_of_class(o.cls.empty() ? "unknown" : o.cls);
  k.occluded = occlusion_of(o.visibility);
  kitti::lidar_to_camera(box_of(o), calib, k);
  return kitti::format_kitti_label(k);
}

std::string lidar_line(const ObjectTruth& o) {
  const kitti::LidarBox b = box_of(o);
  char buf[512];
  std::snprintf(buf, sizeof buf, "%s 0.00 %d %.3f %.3f %.3f %.2f %.2f %.2f %.4f %u",
                kitti::kitti_type_of_class(o.cls.empty() ? "unknown" : o.cls).c_str(), occlusion_of(o.visibility),
                b.centre[0], b.centre[1], b.centre[2], b.length, b.width, b.height, b.yaw, o.point_count);
  return buf;
}

}  // namespace

void KittiLabelSink::declare(Contract& c) {
  c.doc("Writes KITTI label files: camera frame with a calibration, else the LiDAR-frame variant")
      .category(Category::Sink);
  c.input<GroundTruth>("truth", "objects to write, one file per frame (<sequence as 6 digits>.txt)");
  c.param("dir", "label_2").doc("folder under the run's --output folder");
  c.path("calib").doc("a KITTI calib file for every frame, or a folder of NNNNNN.txt (empty: LiDAR frame)");
}

void KittiLabelSink::open(StageContext& ctx, const Params& p) {
  calib_.reset();
  calib_dir_.clear();
  const fs::path calib = p.get<std::string>("calib");
  if (!calib.empty()) {
    if (fs::is_directory(calib)) {
      calib_dir_ = calib;
    } else {
      try {
        calib_ = kitti::read_kitti_calib(calib);
      } catch (const std::exception& e) {
        throw ParamError("calib", e.what());
      }
    }
  }
  if (ctx.output_dir().empty()) {
    dir_.clear();
    ctx.log().warn("no output folder (run with --output): writing nothing");
    return;
  }
  dir_ = ctx.output_dir() / p.get<std::string>("dir");
}

void KittiLabelSink::process(FrameContext& f) {
  if (dir_.empty()) return;
  const GroundTruth& truth = f.in<GroundTruth>("truth");
  const std::string stem = kitti_frame_stem(truth.header.sequence);
  std::optional<kitti::KittiCalib> frame_calib = calib_;
  if (!calib_dir_.empty()) frame_calib = kitti::read_kitti_calib(calib_dir_ / (stem + ".txt"));
  std::string text = frame_calib ? "" : kLidarHeader;
  for (const ObjectTruth& o : truth.objects) text += (frame_calib ? camera_line(o, *frame_calib) : lidar_line(o)) + "\n";
  write_file_atomically(dir_ / (stem + ".txt"), text);
}

}  // namespace pnlidar::plugins
