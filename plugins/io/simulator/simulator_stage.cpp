// sources.simulator: renders a scenario frame by frame into point clouds and ground truth.

#include <cstring>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "pnlidar/plugin.h"
#include "pnlidar/sim/simulator.hpp"
#include "pnlidar/types/ground_truth.h"
#include "pnlidar/types/point_cloud.h"

namespace pnlidar::plugins {

namespace {

static_assert(sizeof(sim::SimPoint) == sizeof(Point), "simulator and framework points must match");

Box3 to_box(const sim::Box3f& b) { return Box3{b.min, b.max}; }

Pose3 to_pose(const sim::Pose& p) { return Pose3{p.x, p.y, p.z, 0.0, 0.0, p.yaw}; }

// Frames first, first + stride, ... (count of them): one part of the scenario to render.
struct Segment {
  std::size_t first = 0, count = 0, stride = 1;
  std::size_t last() const { return first + (count - 1) * stride; }
};

std::string shown(const Segment& s) { return fmt::format("[{}, {}, {}]", s.first, s.count, s.stride); }

// Rows of `segments` that are not [first, count, stride] are reported by validate(); here they
// are skipped.
std::vector<Segment> segments_of(const std::vector<std::vector<std::int64_t>>& rows) {
  std::vector<Segment> out;
  for (const auto& r : rows)
    if (r.size() == 3) out.push_back({std::size_t(r[0]), std::size_t(r[1]), std::size_t(r[2])});
  return out;
}

}  // namespace

class SimulatorSource : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Ray-cast VLP-16 (or other sensor) in a simulated atrium, with exact ground truth")
        .category(Category::Source);
    c.output<PointCloud>("cloud", "the scan, in the sensor frame");
    c.output<GroundTruth>("truth", "people and trolleys: boxes, visibility, per-point instance ids");
    c.required_path("scenario").or_shipped("scenarios", ".yaml").doc("scenario YAML file (see pipelines/scenarios/)");
    c.param<std::int64_t>("first_frame", 0).at_least(0).doc("first frame of the scenario to render");
    c.param<std::int64_t>("frames", 0).at_least(0).doc("frames to render (0: to the end of the scenario)");
    c.param("segments", std::vector<std::vector<std::int64_t>>{}).at_least(0)
        .doc("instead of first_frame/frames: [first, count, stride] rows, e.g. [[0, 600, 10], [7200, 50, 96]]; "
             "each renders count frames first, first + stride, ..., in order, without overlap");
    c.param<std::int64_t>("seed", -1).at_least(-1).doc("noise seed; -1 derives it from the pipeline seed");
    c.param("idle_motion", "scenario")
        .choices({"scenario", "sway", "fidget"})
        .doc("what standing and sitting people do: as the scenario says, a slight sway, or fidgeting");
    c.param("sensor", "").doc("sensor model replacing the scenario's: vlp16, hdl32e, hdl64e, os1-64, os1-128");
  }

  static void validate(const Params& p, std::vector<ParamIssue>& issues) {
    const auto rows = p.get<std::vector<std::vector<std::int64_t>>>("segments");
    if (rows.empty()) return;
    for (std::size_t k = 0; k < rows.size(); ++k)
      if (rows[k].size() != 3)
        issues.push_back({"segments", fmt::format("segment {} has {} numbers; each is [first, count, stride]", k,
                                                  rows[k].size())});
    if (p.get<std::int64_t>("first_frame") != 0 || p.get<std::int64_t>("frames") != 0)
      issues.push_back({"segments", "give either segments or first_frame/frames, not both"});
    const auto segments = segments_of(rows);
    for (std::size_t k = 0; k < segments.size(); ++k) {
      const Segment& s = segments[k];
      if (s.count < 1)
        issues.push_back({"segments", fmt::format("segment {} = {}: count must be at least 1", k, shown(s))});
      if (s.stride < 1)
        issues.push_back({"segments", fmt::format("segment {} = {}: stride must be at least 1", k, shown(s))});
      if (k == 0 || s.count < 1 || segments[k - 1].count < 1) continue;
      const Segment& before = segments[k - 1];
      if (s.first <= before.last())
        issues.push_back({"segments", fmt::format("segment {} = {} starts at frame {}, not after the last frame ({}) "
                                                  "of segment {} = {}: segments must not overlap or go backwards",
                                                  k, shown(s), s.first, before.last(), k - 1, shown(before))});
    }
  }

  void open(StageContext& ctx, const Params& p) override {
    sim::Scenario scenario;
    try {
      scenario = sim::load_scenario(p.get<std::string>("scenario"));
    } catch (const std::exception& e) {
      throw ParamError("scenario", e.what());
    }
    if (std::string name = p.get<std::string>("sensor"); !name.empty()) {
      try {
        scenario.sensor = sim::sensor_by_name(name);
      } catch (const std::exception& e) {
        throw ParamError("sensor", e.what());
      }
    }
    if (const std::string motion = p.get<std::string>("idle_motion"); motion != "scenario")
      scenario.idle_motion = motion == "fidget" ? sim::IdleMotion::fidget : sim::IdleMotion::sway;
    std::int64_t seed = p.get<std::int64_t>("seed");
    sim_ = std::make_unique<sim::Simulator>(std::move(scenario), seed < 0 ? ctx.seed() : std::uint64_t(seed));
    const std::size_t total = sim_->frame_count();
    segments_ = segments_of(p.get<std::vector<std::vector<std::int64_t>>>("segments"));
    if (segments_.empty()) {
      const std::size_t first = std::size_t(p.get<std::int64_t>("first_frame"));
      if (first > total)
        throw ParamError("first_frame", "the scenario has only " + std::to_string(total) + " frames");
      const std::size_t wanted = std::size_t(p.get<std::int64_t>("frames"));
      const std::size_t end = wanted == 0 ? total : std::min(total, first + wanted);
      if (end > first) segments_.push_back({first, end - first, 1});
    }
    std::size_t expected = 0;
    nlohmann::json plan = nlohmann::json::array();
    for (std::size_t k = 0; k < segments_.size(); ++k) {
      const Segment& s = segments_[k];
      if (s.last() >= total)
        throw ParamError("segments", fmt::format("segment {} = {} ends at frame {}, but the scenario has only {} "
                                                 "frames (0 to {})", k, shown(s), s.last(), total, total - 1));
      expected += s.count;
      plan.push_back({s.first, s.count, s.stride});
    }
    // Stages downstream (a sampler that must finish by the end of a range) may plan ahead.
    ctx.describe_output("cloud", {{"segments", plan}});
    ctx.describe_output("truth", {{"segments", plan}});
    ctx.set_expected_frames(expected);
    reset();
  }

  void process(FrameContext& f) override {
    if (segment_ >= segments_.size()) return f.end_of_stream();
    const Segment& s = segments_[segment_];
    sim_->render(s.first + in_segment_ * s.stride, frame_);
    if (++in_segment_ == s.count) ++segment_, in_segment_ = 0;

    FrameHeader header;
    header.sequence = frame_.sequence;
    header.stamp = frame_.stamp;
    header.sensor_pose = to_pose(frame_.odom_pose);
    header.has_pose = true;
    header.sensor = sim_->sensor().name;

    auto& cloud = f.emplace<PointCloud>("cloud");
    cloud.header = header;
    cloud.has_time = true;
    cloud.points.resize(frame_.points.size());
    if (!frame_.points.empty())
      std::memcpy(cloud.points.data(), frame_.points.data(), frame_.points.size() * sizeof(Point));

    // The cloud carries what the robot knows (odometry); the truth carries where it really
    // was, so evaluators can place world-frame ground truth exactly.
    auto& truth = f.emplace<GroundTruth>("truth");
    truth.header = header;
    truth.header.sensor_pose = to_pose(frame_.true_pose);
    truth.point_instance = frame_.instance;
    truth.point_class = frame_.point_class;
    truth.objects.reserve(frame_.objects.size());
    for (const auto& o : frame_.objects) {
      ObjectTruth t;
      t.id = o.id;
      t.cls = std::string(sim::to_string(o.object_class));
      t.box = to_box(o.hit_box);
      t.centroid = o.centroid;
      t.visibility = int(o.visibility);
      t.point_count = o.num_points;
      t.world_position = {o.position.x, o.position.y};
      t.world_velocity = {o.velocity.x, o.velocity.y};
      t.has_world_state = true;
      truth.objects.push_back(std::move(t));
    }
  }

  void reset() override { segment_ = 0, in_segment_ = 0; }

 private:
  std::unique_ptr<sim::Simulator> sim_;
  sim::Frame frame_;  // reused: rendering allocates nothing once its buffers have grown
  std::vector<Segment> segments_;           // the frames to render, in order
  std::size_t segment_ = 0, in_segment_ = 0;  // the next frame: segments_[segment_], its in_segment_-th
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(io_simulator, "Built-in ray-cast LiDAR simulator with ground truth") {
  registrar.add<pnlidar::plugins::SimulatorSource>("sources.simulator");
}
