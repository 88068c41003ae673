// sinks.pcd: writes each scan as a binary PCD and its ground truth as an L-CAS label file,
// in the layout sources.pcd reads back.

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "core/frame_names.h"
#include "core/lcas_labels.h"
#include "pnlidar/io/pcd_scan.h"
#include "pcd_stages.h"
#include "pnlidar/executor.h"
#include "pnlidar/types/ground_truth.h"
#include "pnlidar/types/point_cloud.h"

namespace pnlidar::plugins {

namespace fs = std::filesystem;

namespace {

pcd::Scan to_scan(const PointCloud& cloud, const GroundTruth* truth) {
  pcd::Scan scan;
  scan.has_ring = cloud.has_ring;
  scan.has_time = cloud.has_time;
  scan.points.resize(cloud.points.size());
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    const Point& p = cloud.points[i];
    scan.points[i] = pcd::ScanPoint{p.x, p.y, p.z, p.intensity, p.time, p.ring};
  }
  if (truth && !truth->point_instance.empty()) {
    const std::size_t n = cloud.points.size();
    if (truth->point_instance.size() != n || (!truth->point_class.empty() && truth->point_class.size() != n))
      throw std::runtime_error("the truth has per-point ids for " + std::to_string(truth->point_instance.size()) +
                               " points (classes for " + std::to_string(truth->point_class.size()) +
                               ") but the cloud has " + std::to_string(n) + " points");
    scan.instance = truth->point_instance;
    scan.label = truth->point_class.empty() ? std::vector<std::uint8_t>(n, 0) : truth->point_class;
  }
  return scan;
}

// A class name is one column of the label file.
std::string column_safe(std::string cls) {
  if (cls.empty()) return "unknown";
  std::replace_if(cls.begin(), cls.end(), [](unsigned char c) { return std::isspace(c); }, '_');
  return cls;
}

// The L-CAS tool labels clusters of points: objects with no point, or not seen at all
// (visibility 2), have no line.
std::string label_text(const GroundTruth& truth) {
  std::string text;
  for (const ObjectTruth& o : truth.objects) {
    if (o.point_count == 0 || o.visibility >= 2) continue;
    pcd::LcasLabel l{column_safe(o.cls), o.centroid, o.box.min, o.box.max, o.visibility == 0 ? 0 : 1};
    text += pcd::format_lcas_label(l) + "\n";
  }
  return text;
}

}  // namespace

void PcdSink::declare(Contract& c) {
  c.doc("Writes binary PCD files and L-CAS label files, readable by sources.pcd").category(Category::Sink);
  c.input<PointCloud>("cloud", "the scan to write");
  c.input<GroundTruth>("truth", "objects for label/<name>.txt; per-point ids as PCD fields").optional_port();
  c.param("dir", "pcd").doc("folder under the run's --output folder");
  c.param("naming", "sequence")
      .choices({"sequence", "stamp"})
      .doc("file names: the frame number (000042.pcd) or the stamp (1464001237.670017000.pcd)");
}

void PcdSink::open(StageContext& ctx, const Params& p) {
  by_stamp_ = p.get<std::string>("naming") == "stamp";
  written_.clear();
  if (ctx.output_dir().empty()) {
    dir_.clear();
    ctx.log().warn("no output folder (run with --output): writing nothing");
    return;
  }
  dir_ = ctx.output_dir() / p.get<std::string>("dir");
}

void PcdSink::process(FrameContext& f) {
  if (dir_.empty()) return;
  const PointCloud& cloud = f.in<PointCloud>("cloud");
  const auto truth = f.in_ptr<GroundTruth>("truth");
  const std::string name =
      by_stamp_ ? pcd::stamp_file_name(cloud.header.stamp) : pcd::sequence_file_name(cloud.header.sequence);
  // Two frames with one name would silently keep only the last.
  if (!written_.insert(name).second)
    throw std::runtime_error("two frames map to " + (dir_ / (name + ".pcd")).string() + " (naming: " +
                             (by_stamp_ ? "stamp" : "sequence") + "); choose the other naming");
  write_file_atomically(dir_ / (name + ".pcd"), pcd::encode_pcd_binary(to_scan(cloud, truth.get())));
  if (truth) write_file_atomically(dir_ / "label" / (name + ".txt"), label_text(*truth));
}

}  // namespace pnlidar::plugins
