// sinks.bev: a bird's-eye view of any pipeline, as a PNG per frame or an MP4 of the run.

#include <deque>
#include <map>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#ifdef PNLIDAR_BEV_VIDEO
#include <opencv2/videoio.hpp>
#endif

#include "bev_scene_payload.h"
#include "bev_stages.h"
#include "core/bev_renderer.h"
#include "core/placement.h"
#include "core/scene_file.h"
#include "pnlidar/plugin.h"
#include "pnlidar/types/detections.h"
#include "pnlidar/types/ground_truth.h"
#include "pnlidar/types/point_cloud.h"
#include "pnlidar/types/tracks.h"
#include "pnlidar/sequence_range.h"

namespace pnlidar::plugins {

namespace {

bev::Placement placement_of(const FrameHeader& h) {
  if (!h.has_pose) return {};
  const Pose3& p = h.sensor_pose;
  return {p.x, p.y, p.z, p.roll, p.pitch, p.yaw};
}

bool is_target(const std::string& cls, const std::vector<std::string>& classes) {
  return std::find(classes.begin(), classes.end(), cls) != classes.end();
}

}  // namespace

class BevSink : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Bird's-eye view of a pipeline: points by height, clusters, detections (true and false when truth is "
          "given), labelled people, tracks with ids and trails, the sensor and its path; PNG per frame or MP4")
        .category(Category::Sink);
    c.input<PointCloud>("cloud", "points to draw (a scan or the non-ground cloud), coloured by height").optional_port();
    c.input<ClusterList>("clusters", "clusters, drawn as grey boxes").optional_port();
    c.input<Detections>("detections", "the classifier's verdicts: clusters called human are drawn by P(human), "
                                      "or as true or false positives when truth is given")
        .optional_port();
    c.input<GroundTruth>("truth", "labelled objects: people of `classes` drawn, and detections checked").optional_port();
    c.input<TrackList>("tracks", "tracks (e.g. trackers.ukf's people): id, trail, velocity").optional_port();
    c.input<BevScenePayload>("scene", "a frame saved earlier (sources.bev_scenes): drawn as it is, the other inputs "
                                      "unused")
        .optional_port();
    c.param("dir", "bev").doc("folder under the run's output folder");
    c.param("format", "png").choices({"png", "mp4", "both"}).doc("a PNG per drawn frame, one MP4 of the run, or both");
    c.param<std::int64_t>("every", 1).range(1, 1000000).doc("draw every n-th frame (trails and paths follow every frame)");
    declare_sequence_range(c, "sequence_range")
        .doc("[first, last] header.sequence of the frames drawn, inclusive; -1: no end");
    c.param<std::int64_t>("size", 800).range(64, 8192).unit("px").doc("the image's side");
    c.param<double>("range", 25.0).above(0).unit("m").doc("from the sensor to the image's edge");
    c.param<double>("fps", 10.0).above(0).unit("Hz").doc("MP4 frame rate");
    c.param<double>("z_low", -1.0).unit("m").doc("height (sensor frame) at the bottom of the colour scale");
    c.param<double>("z_high", 1.5).unit("m").doc("height at its top");
    c.param<double>("trail", 5.0).at_least(0).unit("s").doc("how much of each track's and the sensor's past is drawn");
    c.param<std::vector<std::string>>("classes", {"pedestrian"}).doc("ground-truth classes that are people");
    c.param<double>("min_iou", 0.5).range(0, 1).doc("a detection is a true positive above this 3-D IoU with a person");
    c.param<bool>("legend", true).doc("draw the legend");
    c.param("title", "").doc("text before the frame number (default: none)");
    c.param<bool>("save_scenes", false)
        .doc("also keep each drawn frame in <dir>/scenes/<frame>.bev, for `pnlidar view` (about 12 bytes a point)");
    c.param<bool>("saved_style", true).doc("a saved scene is drawn with the size, range and colours it was drawn with");
  }

  static void validate(const Params& p, std::vector<ParamIssue>& issues) {
    if (p.get<double>("z_low") >= p.get<double>("z_high")) issues.push_back({"z_high", "must be above z_low"});
    check_sequence_range(p, "sequence_range", issues);
#ifndef PNLIDAR_BEV_VIDEO
    if (p.get<std::string>("format") != "png")
      issues.push_back({"format", "this build has no video writer (OpenCV videoio was not found): use png"});
#endif
  }

  void open(StageContext& ctx, const Params& p) override {
    bev::Style style;
    style.size_px = int(p.get<std::int64_t>("size"));
    style.range_m = p.get<double>("range");
    style.z_low = float(p.get<double>("z_low"));
    style.z_high = float(p.get<double>("z_high"));
    style.legend = p.get<bool>("legend");
    renderer_.emplace(style);
    save_scenes_ = p.get<bool>("save_scenes");
    saved_style_ = p.get<bool>("saved_style");
    const std::string format = p.get<std::string>("format");
    png_ = format != "mp4";
    mp4_ = format != "png";
    every_ = std::uint64_t(p.get<std::int64_t>("every"));
    fps_ = p.get<double>("fps");
    trail_s_ = p.get<double>("trail");
    classes_ = p.get<std::vector<std::string>>("classes");
    min_iou_ = p.get<double>("min_iou");
    title_ = p.get<std::string>("title");
    const SequenceRange range = *sequence_range_of(p, "sequence_range");
    first_ = range.first;
    last_ = range.last;
    if (ctx.output_dir().empty()) {
      ctx.log().warn("no --output folder: nothing is drawn");
      return;
    }
    dir_ = ctx.output_dir() / p.get<std::string>("dir");
    std::filesystem::create_directories(dir_);
    if (save_scenes_) std::filesystem::create_directories(dir_ / "scenes");
  }

  void process(FrameContext& f) override {
    if (const auto saved = f.in_ptr<BevScenePayload>("scene")) return redraw(*saved);
    const auto cloud = f.in_ptr<PointCloud>("cloud");
    const auto clusters = f.in_ptr<ClusterList>("clusters");
    const auto detections = f.in_ptr<Detections>("detections");
    const auto truth = f.in_ptr<GroundTruth>("truth");
    const auto tracks = f.in_ptr<TrackList>("tracks");
    const FrameHeader* header = cloud        ? &cloud->header
                                : clusters   ? &clusters->header
                                : detections ? &detections->header
                                : tracks     ? &tracks->header
                                : truth      ? &truth->header
                                             : nullptr;
    if (!header) return;  // nothing arrived this frame
    const bev::Placement at = placement_of(*header);
    follow(*header, at, tracks.get());
    if (dir_.empty() || header->sequence < first_ || (last_ && header->sequence > *last_)) return;
    if (frames_seen_++ % every_ != 0) return;
    bev::Scene scene;
    scene.sequence = header->sequence;
    scene.stamp = header->stamp;
    scene.sensor = at.position();
    scene.sensor_yaw = header->has_pose ? header->sensor_pose.yaw : 0.0;
    scene.title = title_;
    scene.sensor_path.assign(path_.begin(), path_.end());
    if (cloud) add_points(*cloud, at, scene);
    if (clusters) add_clusters(*clusters, at, scene);
    if (detections) add_detections(*detections, truth.get(), at, scene);
    if (truth) add_truth(*truth, at, scene);
    if (tracks) add_tracks(*tracks, scene);
    write(scene);
  }

  void close(StageContext& ctx) override {
#ifdef PNLIDAR_BEV_VIDEO
    if (video_) video_->release();
#endif
    if (!dir_.empty())
      ctx.log().info("{} frame{} drawn into {}{}", drawn_, drawn_ == 1 ? "" : "s", dir_.string(),
                     mp4_ ? " (bev.mp4)" : "");
  }

  nlohmann::json metrics() const override {
    return {{"kind", "sink"}, {"frames_drawn", drawn_}, {"dir", dir_.string()}};
  }

 private:
  // Trails and the sensor's path follow every frame, drawn or not.
  void follow(const FrameHeader& h, const bev::Placement& at, const TrackList* tracks) {
    path_.push_back(at.position());
    path_stamps_.push_back(h.stamp);
    while (!path_stamps_.empty() && path_stamps_.front() < h.stamp - trail_s_) path_.pop_front(), path_stamps_.pop_front();
    if (!tracks) return;
    std::map<std::int64_t, std::deque<std::pair<double, bev::Xy>>> live;
    for (const TrackState& t : tracks->tracks) {
      auto& trail = trails_[t.id];
      trail.push_back({t.now.stamp, {t.now.x, t.now.y}});
      while (!trail.empty() && trail.front().first < t.now.stamp - trail_s_) trail.pop_front();
      live[t.id] = std::move(trail);
    }
    trails_ = std::move(live);  // ended and vanished tracks are forgotten
  }

  void add_points(const PointCloud& cloud, const bev::Placement& at, bev::Scene& s) const {
    s.points.reserve(cloud.points.size());
    for (const Point& p : cloud.points) {
      const bev::Xy w = at.apply(p.x, p.y, p.z);
      s.points.push_back({float(w.x), float(w.y), p.z});
    }
  }

  void add_clusters(const ClusterList& c, const bev::Placement& at, bev::Scene& s) const {
    for (const Box3& b : c.boxes) s.boxes.push_back({at.footprint(b.min.data(), b.max.data()), bev::BoxKind::Cluster});
  }

  void add_detections(const Detections& d, const GroundTruth* truth, const bev::Placement& at, bev::Scene& s) const {
    if (!d.clusters) return;
    for (std::size_t k = 0; k < d.size() && k < d.clusters->boxes.size(); ++k) {
      if (!d.human[k]) continue;
      const Box3& b = d.clusters->boxes[k];
      bev::BoxKind kind = bev::BoxKind::Detection;
      if (truth) kind = overlaps_person(b, *truth) ? bev::BoxKind::TruePositive : bev::BoxKind::FalsePositive;
      s.boxes.push_back({at.footprint(b.min.data(), b.max.data()), kind, d.probability[k]});
    }
  }

  bool overlaps_person(const Box3& b, const GroundTruth& truth) const {
    for (const ObjectTruth& o : truth.objects)
      if (is_target(o.cls, classes_) &&
          bev::box_iou(b.min.data(), b.max.data(), o.box.min.data(), o.box.max.data()) > min_iou_)
        return true;
    return false;
  }

  void add_truth(const GroundTruth& truth, const bev::Placement& at, bev::Scene& s) const {
    s.truth_known = true;
    for (const ObjectTruth& o : truth.objects)
      if (is_target(o.cls, classes_) && o.visibility < 2)
        s.boxes.push_back({at.footprint(o.box.min.data(), o.box.max.data()), bev::BoxKind::Truth});
  }

  void add_tracks(const TrackList& tracks, bev::Scene& s) const {
    for (const TrackState& t : tracks.tracks) {
      bev::SceneTrack st;
      st.id = t.id;
      st.velocity = {t.now.vx, t.now.vy};
      st.observed = t.now.cluster >= 0;
      if (const auto it = trails_.find(t.id); it != trails_.end())
        for (const auto& [stamp, p] : it->second) st.trail.push_back(p);
      s.tracks.push_back(std::move(st));
    }
  }

  void redraw(const BevScenePayload& saved) {
    if (dir_.empty()) return;
    if (saved_style_) {
      const bev::Style& now = renderer_->style();
      const bev::Style& then = saved.style;
      if (now.size_px != then.size_px || now.range_m != then.range_m || now.z_low != then.z_low ||
          now.z_high != then.z_high || now.legend != then.legend || now.ring_step_m != then.ring_step_m ||
          now.max_trail_step_m != then.max_trail_step_m)
        renderer_.emplace(then);
    }
    write(saved.scene, false);
  }

  void write(const bev::Scene& scene, bool save = true) {
    renderer_->render(scene, image_);
    if (save && save_scenes_)
      bev::write_scene_file(dir_ / "scenes" / fmt::format("{:06d}.bev", scene.sequence), scene, renderer_->style());
    if (png_) {
      const std::filesystem::path file = dir_ / fmt::format("{:06d}.png", scene.sequence);
      if (!cv::imwrite(file.string(), image_)) throw std::runtime_error(fmt::format("{}: cannot write", file.string()));
    }
#ifdef PNLIDAR_BEV_VIDEO
    if (mp4_) {
      if (!video_) {
        const std::filesystem::path file = dir_ / "bev.mp4";
        video_ = std::make_unique<cv::VideoWriter>(file.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps_,
                                                   image_.size());
        if (!video_->isOpened())
          throw std::runtime_error(fmt::format("{}: cannot write an MP4 (OpenCV has no FFmpeg backend here?)", file.string()));
      }
      video_->write(image_);
    }
#endif
    ++drawn_;
  }

  std::optional<bev::BevRenderer> renderer_;
  bool save_scenes_ = false, saved_style_ = true;
  std::filesystem::path dir_;
  bool png_ = true, mp4_ = false;
  std::uint64_t every_ = 1, frames_seen_ = 0, drawn_ = 0, first_ = 0;
  std::optional<std::uint64_t> last_;
  double fps_ = 10, trail_s_ = 10, min_iou_ = 0.5;
  std::vector<std::string> classes_;
  std::string title_;
  std::deque<bev::Xy> path_;
  std::deque<double> path_stamps_;
  std::map<std::int64_t, std::deque<std::pair<double, bev::Xy>>> trails_;
  cv::Mat image_;
#ifdef PNLIDAR_BEV_VIDEO
  std::unique_ptr<cv::VideoWriter> video_;
#endif
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(io_bev, "Bird's-eye view pictures and videos of a pipeline") {
  registrar.add<pnlidar::plugins::BevSink>("sinks.bev");
  registrar.add<pnlidar::plugins::BevScenesSource>("sources.bev_scenes");
}
