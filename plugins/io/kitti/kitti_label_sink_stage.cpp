// sinks.kitti_labels: ground truth, or a classifier's detections with their scores, as KITTI
// label files. With a calibration the boxes go to the camera frame in the official format (a
// detection's P(human) in the 16th column, as KITTI's evaluation reads results); without one,
// to the LiDAR-frame variant of derived_label_lidar/ (box centre, l w h, yaw).

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/kitti_boxes.h"
#include "kitti_stages.h"
#include "pnlidar/executor.h"
#include "pnlidar/types/detections.h"
#include "pnlidar/types/ground_truth.h"

namespace pnlidar::plugins {

namespace fs = std::filesystem;

namespace {

constexpr const char* kLidarHeader =
    "# type truncated occluded x y z l w h yaw num_points_in_box   (LiDAR frame; x,y,z = box CENTER; yaw about "
    "+z from +x)\n";
constexpr const char* kLidarDetectionHeader =
    "# type truncated occluded x y z l w h yaw num_points_in_box score   (LiDAR frame; x,y,z = box CENTER; yaw "
    "about +z from +x; score = P(human))\n";

// Our boxes are axis-aligned: yaw 0, length along x.
kitti::LidarBox box_of(const Box3& box) {
  kitti::LidarBox b;
  for (std::size_t a = 0; a < 3; ++a) b.centre[a] = 0.5 * (double(box.min[a]) + double(box.max[a]));
  b.length = double(box.max[0]) - box.min[0];
  b.width = double(box.max[1]) - box.min[1];
  b.height = double(box.max[2]) - box.min[2];
  return b;
}

// What one line says, from a labelled object or from a detection.
struct LabelLine {
  std::string type;
  int occluded = 0;
  Box3 box;
  std::uint32_t points = 0;
  std::optional<float> score;
};

// Visibility 0 / 1 / 2 (not seen at all) as KITTI occlusion 0 / 1 / 2 (largely occluded).
int occlusion_of(int visibility) { return visibility <= 0 ? 0 : visibility == 1 ? 1 : 2; }

std::string camera_line(const LabelLine& l, const kitti::KittiCalib& calib) {
  kitti::KittiObject k;
  k.type = l.type;
  k.occluded = l.occluded;
  k.score = l.score;
  kitti::lidar_to_camera(box_of(l.box), calib, k);
  return kitti::format_kitti_label(k);
}

std::string lidar_line(const LabelLine& l) {
  const kitti::LidarBox b = box_of(l.box);
  char buf[512];
  std::snprintf(buf, sizeof buf, "%s 0.00 %d %.3f %.3f %.3f %.2f %.2f %.2f %.4f %u", l.type.c_str(), l.occluded,
                b.centre[0], b.centre[1], b.centre[2], b.length, b.width, b.height, b.yaw, l.points);
  std::string line = buf;
  if (l.score) {
    std::snprintf(buf, sizeof buf, " %.4f", double(*l.score));
    line += buf;
  }
  return line;
}

std::vector<LabelLine> lines_of(const GroundTruth& truth) {
  std::vector<LabelLine> out;
  for (const ObjectTruth& o : truth.objects)
    out.push_back({kitti::kitti_type_of_class(o.cls.empty() ? "unknown" : o.cls), occlusion_of(o.visibility), o.box,
                   o.point_count, std::nullopt});
  return out;
}

// Every cluster the classifier scored, as `type` with its P(human): results for KITTI's
// evaluation, which sweeps the score itself (so the clusters below the threshold are written too).
std::vector<LabelLine> lines_of(const Detections& d, const std::string& type, double min_score) {
  std::vector<LabelLine> out;
  if (!d.clusters) return out;
  for (std::size_t k = 0; k < d.size() && k < d.clusters->boxes.size(); ++k) {
    const float p = d.probability[k];
    if (!std::isfinite(p) || p < min_score) continue;
    out.push_back({type, 0, d.clusters->boxes[k], std::uint32_t(d.clusters->points_of(k).size()), p});
  }
  return out;
}

}  // namespace

void KittiLabelSink::declare(Contract& c) {
  c.doc("Writes KITTI label files: camera frame with a calibration, else the LiDAR-frame variant")
      .category(Category::Sink);
  c.input<GroundTruth>("truth", "labelled objects to write, one file per frame (<sequence as 6 digits>.txt)")
      .optional_port();
  c.input<Detections>("detections", "or a classifier's verdicts: every scored cluster, with P(human) as the score")
      .optional_port();
  c.param("dir", "label_2").doc("folder under the run's --output folder");
  c.param("type", "Pedestrian").doc("the KITTI type detections are written as");
  c.param<double>("min_score", 0.0).range(0, 1).doc("detections with a lower P(human) are not written");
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
  type_ = p.get<std::string>("type");
  min_score_ = p.get<double>("min_score");
}

void KittiLabelSink::process(FrameContext& f) {
  if (dir_.empty()) return;
  const auto truth = f.in_ptr<GroundTruth>("truth");
  const auto detections = f.in_ptr<Detections>("detections");
  if (truth && detections)
    throw std::runtime_error("both truth and detections arrived: one instance writes one of them (use two, each "
                             "with its own dir)");
  if (!truth && !detections) return;
  const std::uint64_t sequence = truth ? truth->header.sequence : detections->header.sequence;
  const std::vector<LabelLine> lines = truth ? lines_of(*truth) : lines_of(*detections, type_, min_score_);
  const std::string stem = kitti_frame_stem(sequence);
  std::optional<kitti::KittiCalib> frame_calib = calib_;
  if (!calib_dir_.empty()) frame_calib = kitti::read_kitti_calib(calib_dir_ / (stem + ".txt"));
  std::string text = frame_calib ? "" : (detections ? kLidarDetectionHeader : kLidarHeader);
  for (const LabelLine& l : lines) text += (frame_calib ? camera_line(l, *frame_calib) : lidar_line(l)) + "\n";
  write_file_atomically(dir_ / (stem + ".txt"), text);
}

}  // namespace pnlidar::plugins
