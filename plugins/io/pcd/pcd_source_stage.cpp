// sources.pcd: a folder of PCD files (the L-CAS layout) or one file, with optional labels.

#include <algorithm>
#include <stdexcept>

#include "core/frame_names.h"
#include "core/label_points.h"
#include "core/lcas_labels.h"
#include "pnlidar/io/pcd_scan.h"
#include "pcd_stages.h"
#include "pnlidar/types/ground_truth.h"
#include "pnlidar/types/point_cloud.h"

namespace pnlidar::plugins {

namespace fs = std::filesystem;

namespace {

void fill_cloud(const pcd::Scan& scan, PointCloud& cloud) {
  cloud.has_ring = scan.has_ring;
  cloud.has_time = scan.has_time;
  cloud.points.resize(scan.points.size());
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    const pcd::ScanPoint& s = scan.points[i];
    cloud.points[i] = Point{s.x, s.y, s.z, s.intensity, s.time, s.ring, 0};
  }
}

ObjectTruth to_object(const pcd::LcasLabel& l, const pcd::LabelMatch& m) {
  ObjectTruth o;
  o.id = m.instance;
  o.cls = l.cls;
  o.box = Box3{l.min, l.max};
  o.centroid = l.centroid;
  o.visibility = l.visibility;
  o.point_count = m.point_count;
  return o;
}

}  // namespace

void PcdSource::declare(Contract& c) {
  c.doc("PCD files (a folder sorted by name, L-CAS layout, or one file) with optional L-CAS labels")
      .category(Category::Source);
  c.output<PointCloud>("cloud", "the scan, in the sensor frame");
  c.output<GroundTruth>("truth", "labelled objects (and per-point ids if the PCD has them); only for labelled frames");
  c.required_path("path").doc("a .pcd file, or a folder of them (numeric names in numeric order)");
  c.param("labels", "auto")
      .choices({"auto", "required", "none"})
      .doc("L-CAS label files: read when present, demand one per frame, or ignore");
  c.path("label_dir").doc("folder of <basename>.txt label files (default: <path>/label)");
  c.param("loop", false).doc("start again at `first` after the last frame");
  c.param<std::int64_t>("first", 0).at_least(0).doc("index of the first file, in sorted order");
  c.param<std::int64_t>("frames", 0).at_least(0).doc("number of files from `first` (0: to the end)");
  c.param("sensor", "").doc("sensor name put in every frame header, e.g. vlp16");
}

void PcdSource::open(StageContext& ctx, const Params& p) {
  const fs::path path = p.get<std::string>("path");
  std::vector<fs::path> all;
  try {
    all = pcd::list_pcd_files(path);
  } catch (const std::exception& e) {
    throw ParamError("path", e.what());
  }
  const auto first = std::size_t(p.get<std::int64_t>("first"));
  if (first >= all.size())
    throw ParamError("first", "first is " + std::to_string(first) + " but " + path.string() + " holds " +
                                  std::to_string(all.size()) + " PCD files");
  const auto wanted = std::size_t(p.get<std::int64_t>("frames"));
  const std::size_t end = wanted == 0 ? all.size() : std::min(all.size(), first + wanted);

  files_.clear();
  for (std::size_t i = first; i < end; ++i) {
    const pcd::FrameName n = pcd::parse_frame_name(all[i].stem().string());
    files_.push_back({all[i], n.has_sequence ? n.sequence : std::uint64_t(i), n.has_stamp ? n.stamp : 0.0});
  }

  const std::string mode = p.get<std::string>("labels");
  labels_ = mode == "required" ? Labels::Required : mode == "none" ? Labels::None : Labels::Auto;
  label_dir_ = p.get<std::string>("label_dir");
  if (label_dir_.empty()) label_dir_ = (fs::is_directory(path) ? path : path.parent_path()) / "label";
  if (labels_ == Labels::Required && !fs::is_directory(label_dir_))
    throw ParamError("labels", "labels are required but the label folder " + label_dir_.string() + " does not exist");

  loop_ = p.get<bool>("loop");
  sensor_ = p.get<std::string>("sensor");
  plan_passes();
  reset();
  ctx.set_expected_frames(loop_ ? 0 : files_.size());
}

void PcdSource::plan_passes() {
  std::uint64_t lo_seq = files_.front().sequence, hi_seq = lo_seq;
  double lo_stamp = files_.front().stamp, hi_stamp = lo_stamp;
  for (const auto& f : files_) {
    lo_seq = std::min(lo_seq, f.sequence), hi_seq = std::max(hi_seq, f.sequence);
    lo_stamp = std::min(lo_stamp, f.stamp), hi_stamp = std::max(hi_stamp, f.stamp);
  }
  sequence_step_ = hi_seq - lo_seq + 1;
  // One mean frame period after the last frame, the first comes again.
  const double span = hi_stamp - lo_stamp;
  stamp_step_ = files_.size() > 1 ? span + span / double(files_.size() - 1) : 0.0;
}

void PcdSource::reset() {
  next_ = 0;
  pass_ = 0;
}

void PcdSource::process(FrameContext& f) {
  if (next_ >= files_.size()) {
    if (!loop_) return f.end_of_stream();
    next_ = 0;
    ++pass_;
  }
  const FrameFile& file = files_[next_++];
  const pcd::Scan scan = pcd::read_pcd(file.path);
  if (scan.dropped_non_finite > 0) {
    if (files_with_drops_ == 0)
      f.stage().log().warn("{}: dropped {} points with a NaN or infinite coordinate (said once; the total "
                           "comes at the end)", file.path.string(), scan.dropped_non_finite);
    ++files_with_drops_;
    dropped_points_ += scan.dropped_non_finite;
  }

  FrameHeader header;
  header.sequence = file.sequence + pass_ * sequence_step_;
  header.stamp = file.stamp + double(pass_) * stamp_step_;
  header.sensor = sensor_;

  auto& cloud = f.emplace<PointCloud>("cloud");
  cloud.header = header;
  fill_cloud(scan, cloud);

  if (labels_ == Labels::None) return;
  const fs::path label_file = label_dir_ / (file.path.stem().string() + ".txt");
  const bool labelled = fs::is_regular_file(label_file);
  if (!labelled && labels_ == Labels::Required)
    throw std::runtime_error(label_file.string() + ": no label file for " + file.path.filename().string() +
                             " (labels: required)");
  if (!labelled && scan.instance.empty()) return;

  auto& truth = f.emplace<GroundTruth>("truth");
  truth.header = header;
  truth.point_instance = scan.instance;
  truth.point_class = scan.label;
  if (!labelled) return;
  const std::vector<pcd::LcasLabel> labels = pcd::read_lcas_labels(label_file);
  const std::vector<pcd::LabelMatch> matches = pcd::match_labels_to_points(scan, labels);
  truth.objects.reserve(labels.size());
  for (std::size_t k = 0; k < labels.size(); ++k) truth.objects.push_back(to_object(labels[k], matches[k]));
}

void PcdSource::close(StageContext& ctx) {
  if (dropped_points_ > 0)
    ctx.log().warn("dropped {} points with a NaN or infinite coordinate in {} files", dropped_points_,
                   files_with_drops_);
}

}  // namespace pnlidar::plugins
