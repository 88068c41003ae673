// sources.kitti: KITTI object benchmark frames (velodyne/, label_2/, calib/) as LiDAR scans
// with LiDAR-frame ground truth.

#include <algorithm>
#include <cctype>
#include <charconv>
#include <stdexcept>

#include "core/kitti_truth.h"
#include "kitti_stages.h"
#include "pnlidar/types/ground_truth.h"
#include "pnlidar/types/point_cloud.h"

namespace pnlidar::plugins {

namespace fs = std::filesystem;

namespace {

constexpr int kHdl64Lasers = 64;

std::optional<std::uint64_t> frame_id(const std::string& text) {
  std::uint64_t v = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

void fill_cloud(const kitti::VeloScan& scan, const std::vector<std::uint16_t>& rings, PointCloud& cloud) {
  cloud.has_ring = !rings.empty();
  cloud.has_time = false;
  cloud.points.resize(scan.points.size());
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    const kitti::VeloPoint& p = scan.points[i];
    // KITTI reflectance is 0..1; PointCloud intensities are 0..255.
    const float intensity = std::clamp(p.reflectance, 0.0f, 1.0f) * 255.0f;
    cloud.points[i] = Point{p.x, p.y, p.z, intensity, 0.0f, rings.empty() ? std::uint16_t(0) : rings[i], 0};
  }
}

void fill_truth(const kitti::LidarTruth& t, GroundTruth& truth) {
  truth.point_instance = t.point_instance;
  truth.point_class = t.point_class;
  truth.objects.reserve(t.objects.size());
  for (std::size_t k = 0; k < t.objects.size(); ++k) {
    const kitti::LidarObject& o = t.objects[k];
    ObjectTruth ot;
    ot.id = std::int32_t(k + 1);  // KITTI object frames are independent: ids number one frame
    ot.cls = o.cls;
    ot.box = Box3{o.min, o.max};
    ot.centroid = o.centroid;
    ot.visibility = o.visibility;
    ot.point_count = o.point_count;
    truth.objects.push_back(std::move(ot));
  }
}

}  // namespace

void KittiSource::declare(Contract& c) {
  c.doc("KITTI object benchmark frames: HDL-64E scans with labels converted to the LiDAR frame")
      .category(Category::Source);
  c.output<PointCloud>("cloud", "the scan (intensity = reflectance x 255; rings from the scan order)");
  c.output<GroundTruth>("truth", "LiDAR-frame objects and per-point ids; for frames with a label_2 file");
  c.required_path("root").doc("folder with velodyne/, label_2/ and calib/ (e.g. .../training)");
  c.param("frames", std::vector<std::string>{}).doc("frame ids to read, e.g. [0, 5] or [000005] (empty: all)");
  c.param("classes", std::vector<std::string>{})
      .choices(std::vector<std::string>(kitti::kClassCodes.begin(), kitti::kClassCodes.end()))
      .doc("classes to keep (empty: all); Person_sitting counts as pedestrian");
}

void KittiSource::validate(const Params& p, std::vector<ParamIssue>& issues) {
  for (const auto& id : p.get<std::vector<std::string>>("frames"))
    if (!frame_id(id)) issues.push_back({"frames", "'" + id + "' is not a frame id (a non-negative integer)"});
}

void KittiSource::open(StageContext& ctx, const Params& p) {
  root_ = p.get<std::string>("root");
  const fs::path velodyne = root_ / "velodyne";
  if (!fs::is_directory(velodyne)) throw ParamError("root", "no velodyne/ folder in " + root_.string());
  frames_.clear();
  const auto wanted = p.get<std::vector<std::string>>("frames");
  if (wanted.empty()) {
    for (const auto& entry : fs::directory_iterator(velodyne))
      if (entry.path().extension() == ".bin")
        if (auto id = frame_id(entry.path().stem().string())) frames_.push_back(*id);
    std::sort(frames_.begin(), frames_.end());
    if (frames_.empty()) throw ParamError("root", velodyne.string() + " holds no NNNNNN.bin scan");
  } else {
    for (const auto& text : wanted) {
      const std::uint64_t id = *frame_id(text);
      const fs::path bin = velodyne / (kitti_frame_stem(id) + ".bin");
      if (!fs::is_regular_file(bin)) throw ParamError("frames", "frame " + text + ": no " + bin.string());
      frames_.push_back(id);
    }
  }
  classes_ = p.get<std::vector<std::string>>("classes");
  has_labels_ = fs::is_directory(root_ / "label_2");
  next_ = 0;
  ctx.set_expected_frames(frames_.size());
}

void KittiSource::process(FrameContext& f) {
  if (next_ >= frames_.size()) return f.end_of_stream();
  const std::uint64_t id = frames_[next_++];
  const std::string stem = kitti_frame_stem(id);
  const fs::path bin = root_ / "velodyne" / (stem + ".bin");
  const kitti::VeloScan scan = kitti::read_velodyne_bin(bin);
  const Logger& log = f.stage().log();
  if (scan.dropped_non_finite > 0) {
    if (files_with_drops_++ == 0)
      log.warn("{}: dropped {} points with a NaN or infinite coordinate (said for the first file only; the "
               "total comes at the end)", bin.string(), scan.dropped_non_finite);
    dropped_points_ += scan.dropped_non_finite;
  }
  std::vector<std::uint16_t> rings;
  if (!kitti::rings_from_scan_order(scan.points, kHdl64Lasers, rings) && frames_without_rings_++ == 0)
    log.warn("{}: the point order does not show {} laser revolutions, so this scan has no ring numbers "
             "(said for the first such frame only)", bin.string(), kHdl64Lasers);

  FrameHeader header;
  header.sequence = id;
  header.sensor = "hdl64e";
  auto& cloud = f.emplace<PointCloud>("cloud");
  cloud.header = header;
  fill_cloud(scan, rings, cloud);

  const fs::path label_file = root_ / "label_2" / (stem + ".txt");
  if (!has_labels_ || !fs::is_regular_file(label_file)) return;
  const fs::path calib_file = root_ / "calib" / (stem + ".txt");
  if (!fs::is_regular_file(calib_file))
    throw std::runtime_error(calib_file.string() + ": no calibration file, needed to bring " +
                             label_file.string() + " into the LiDAR frame");
  const kitti::LidarTruth t = kitti::lidar_truth(kitti::read_kitti_labels(label_file),
                                                 kitti::read_kitti_calib(calib_file), scan.points, classes_);
  auto& truth = f.emplace<GroundTruth>("truth");
  truth.header = header;
  fill_truth(t, truth);
}

void KittiSource::close(StageContext& ctx) {
  if (dropped_points_ > 0)
    ctx.log().warn("dropped {} points with a NaN or infinite coordinate in {} files", dropped_points_,
                   files_with_drops_);
  if (frames_without_rings_ > 0) ctx.log().warn("{} scans had no ring numbers", frames_without_rings_);
}

}  // namespace pnlidar::plugins
