// sinks.ros: what a pipeline found, live in RViz: a visualization_msgs/MarkerArray (clusters,
// detections by P(human), tracks with id, velocity and trail), a geometry_msgs/PoseArray of
// the people, and optionally the non-ground cloud and the clusters as PointCloud2. It also
// measures what a robot waits for: message-in (the source's receipt) to markers-out.

#include <algorithm>
#include <cstddef>
#include <deque>
#include <map>
#include <memory>
#include <set>

#include "cloud_message.h"
#include "markers.h"
#include "pnlidar/plugin.h"
#include "ros_stages.h"
#include "pnlidar/types/clusters.h"
#include "pnlidar/types/detections.h"
#include "pnlidar/types/point_cloud.h"
#include "pnlidar/types/tracks.h"
#include "raw_subscriber.h"
#include "ros_session.h"

namespace pnlidar::plugins::ros_io {

namespace live = pnlidar::roslive;

namespace {

static_assert(sizeof(live::CloudPoint) == sizeof(Point));
static_assert(offsetof(live::CloudPoint, ring) == offsetof(Point, ring));
static_assert(offsetof(live::CloudPoint, time) == offsetof(Point, time));

const live::CloudPoint* as_cloud_points(const PointCloud& c) {
  return reinterpret_cast<const live::CloudPoint*>(c.points.data());
}

live::BoxView box_view(const Box3& b) { return {{b.min[0], b.min[1], b.min[2]}, {b.max[0], b.max[1], b.max[2]}}; }

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  const std::size_t k = std::min(v.size() - 1, std::size_t(q * double(v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
  return v[k];
}

}  // namespace

class RosSink : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Publishes a pipeline's results to ROS 1 for RViz: markers of clusters, detections and tracks, the "
          "people as a PoseArray, optionally the cloud and the clusters as PointCloud2")
        .category(Category::Sink);
    c.input<PointCloud>("cloud", "points to publish with publish_cloud (e.g. the non-ground cloud)").optional_port();
    c.input<ClusterList>("clusters", "clusters: grey boxes, and with publish_clusters their points").optional_port();
    c.input<Detections>("detections", "the classifier's verdicts: boxes coloured by P(human)").optional_port();
    c.input<TrackList>("tracks", "every track (e.g. trackers.ukf's tracks): grey discs, ids, velocity, trail")
        .optional_port();
    c.input<TrackList>("people", "the people tracks (trackers.ukf's people): green, and the PoseArray").optional_port();
    c.param("markers_topic", "/pnlidar/markers").doc("visualization_msgs/MarkerArray topic");
    c.param("people_topic", "/pnlidar/people").doc("geometry_msgs/PoseArray topic of the people tracks");
    c.param<bool>("publish_cloud", false).doc("publish the `cloud` input as PointCloud2 on cloud_topic");
    c.param("cloud_topic", "/pnlidar/cloud").doc("PointCloud2 topic of the cloud input");
    c.param<bool>("publish_clusters", false).doc("publish the clusters' points (field `cluster`) on clusters_topic");
    c.param("clusters_topic", "/pnlidar/clusters").doc("PointCloud2 topic of the clusters' points");
    c.param("fixed_frame", "odom").doc("the frame of tracks and people when the scans have a pose");
    c.param("sensor_frame", "").doc("the frame of clusters and detections; empty: the scans' own (header.sensor)");
    c.param<double>("trail", 5.0).at_least(0).unit("s").doc("how much of each track's past its trail shows");
    c.param<double>("master_timeout", 5.0).above(0).unit("s").doc("how long to wait for the ROS master at open");
  }

  void open(StageContext& ctx, const Params& p) override {
    try {
      live::ensure_ros(p.get<double>("master_timeout"));
    } catch (const std::exception& e) {
      throw ParamError("master_timeout", e.what());
    }
    markers_ = std::make_unique<live::MarkerPublisher>(p.get<std::string>("markers_topic"), p.get<std::string>("people_topic"));
    if (p.get<bool>("publish_cloud")) cloud_ = std::make_unique<live::CloudPublisher>(p.get<std::string>("cloud_topic"), 2);
    if (p.get<bool>("publish_clusters"))
      clusters_ = std::make_unique<live::CloudPublisher>(p.get<std::string>("clusters_topic"), 2);
    fixed_frame_ = p.get<std::string>("fixed_frame");
    sensor_frame_ = p.get<std::string>("sensor_frame");
    trail_s_ = p.get<double>("trail");
    ctx.log().info("publishing {} and {}", markers_->markers_topic(), markers_->people_topic());
  }

  void process(FrameContext& f) override {
    const auto cloud = f.in_ptr<PointCloud>("cloud");
    const auto clusters = f.in_ptr<ClusterList>("clusters");
    const auto detections = f.in_ptr<Detections>("detections");
    const auto tracks = f.in_ptr<TrackList>("tracks");
    const auto people = f.in_ptr<TrackList>("people");
    const FrameHeader* h = cloud ? &cloud->header : clusters ? &clusters->header : detections ? &detections->header
                         : tracks ? &tracks->header : people ? &people->header : nullptr;
    if (!h) return;
    live::MarkerFrame frame;
    frame.stamp = h->stamp;
    frame.sensor_frame = sensor_frame_.empty() ? h->sensor : sensor_frame_;
    frame.track_frame = h->has_pose ? fixed_frame_ : frame.sensor_frame;
    if (clusters)
      for (const Box3& b : clusters->boxes) frame.clusters.push_back(box_view(b));
    if (detections) add_detections(*detections, frame);
    add_tracks(tracks.get(), people.get(), frame);
    markers_->publish(frame);
    if (h->received > 0) record_latency((live::steady_seconds() - h->received) * 1e3);
    publish_clouds(cloud.get(), clusters.get(), frame);
    ++frames_;
  }

  void close(StageContext& ctx) override {
    if (!latencies_ms_.empty())
      ctx.log().info("{} frames published; message-in to markers-out: median {:.2f} ms, p95 {:.2f} ms", frames_,
                     percentile(latencies_ms_, 0.5), percentile(latencies_ms_, 0.95));
    markers_.reset();
    cloud_.reset();
    clusters_.reset();
  }

  nlohmann::json metrics() const override {
    nlohmann::json j = {{"kind", "live_sink"}, {"frames", frames_}};
    if (!latencies_ms_.empty())
      j["latency_ms"] = {{"median", percentile(latencies_ms_, 0.5)},
                         {"p95", percentile(latencies_ms_, 0.95)},
                         {"max", *std::max_element(latencies_ms_.begin(), latencies_ms_.end())},
                         {"window_frames", latencies_ms_.size()}};
    return j;
  }

 private:
  // The last kLatencyWindow frames' latencies, so a day-long run holds a bounded window.
  void record_latency(double ms) {
    if (latencies_ms_.size() < kLatencyWindow) latencies_ms_.push_back(ms);
    else latencies_ms_[latency_count_ % kLatencyWindow] = ms;
    ++latency_count_;
  }

  static void add_detections(const Detections& d, live::MarkerFrame& frame) {
    if (!d.clusters) return;
    for (std::size_t k = 0; k < d.size() && k < d.clusters->boxes.size(); ++k)
      frame.detections.push_back({box_view(d.clusters->boxes[k]), d.probability[k], d.human[k] != 0});
  }

  // Every track once: from `tracks` (people among them flagged), or the people alone.
  void add_tracks(const TrackList* all, const TrackList* people, live::MarkerFrame& frame) {
    std::set<std::int64_t> person_ids;
    if (people)
      for (const TrackState& t : people->tracks) person_ids.insert(t.id);
    const TrackList* shown = all ? all : people;
    std::map<std::int64_t, std::deque<std::array<double, 3>>> kept;
    if (shown)
      for (const TrackState& t : shown->tracks) {
        auto& trail = trails_[t.id];
        trail.push_back({t.now.stamp, t.now.x, t.now.y});
        while (trail.front()[0] < t.now.stamp - trail_s_) trail.pop_front();
        live::TrackView v{t.id, t.now.x, t.now.y, t.now.vx, t.now.vy, person_ids.count(t.id) > 0, {}};
        for (const auto& p : trail) v.trail.push_back({p[1], p[2]});
        frame.tracks.push_back(std::move(v));
        kept[t.id] = std::move(trail);
      }
    trails_ = std::move(kept);  // ended tracks are forgotten
  }

  void publish_clouds(const PointCloud* cloud, const ClusterList* clusters, const live::MarkerFrame& frame) {
    if (cloud_ && cloud) cloud_->publish_points(as_cloud_points(*cloud), cloud->points.size(), frame.stamp, frame.sensor_frame);
    if (!clusters_ || !clusters || !clusters->cloud) return;
    points_.clear();
    segment_of_.clear();
    for (std::size_t k = 0; k < clusters->size(); ++k)
      for (std::uint32_t i : clusters->points_of(k)) {
        const Point& p = clusters->cloud->points[i];
        points_.push_back(*reinterpret_cast<const live::CloudPoint*>(&p));
        segment_of_.push_back(std::uint32_t(k));
      }
    clusters_->publish_segments(points_.data(), segment_of_.data(), points_.size(), frame.stamp, frame.sensor_frame);
  }

  std::unique_ptr<live::MarkerPublisher> markers_;
  std::unique_ptr<live::CloudPublisher> cloud_, clusters_;
  std::string fixed_frame_, sensor_frame_;
  double trail_s_ = 5;
  std::map<std::int64_t, std::deque<std::array<double, 3>>> trails_;
  static constexpr std::size_t kLatencyWindow = 6000;  // ten minutes at 10 Hz
  std::vector<double> latencies_ms_;
  std::uint64_t frames_ = 0, latency_count_ = 0;
  std::vector<live::CloudPoint> points_;
  std::vector<std::uint32_t> segment_of_;
};

void add_ros_sink(Registrar& r) { r.add<RosSink>("sinks.ros"); }

}  // namespace pnlidar::plugins::ros_io
