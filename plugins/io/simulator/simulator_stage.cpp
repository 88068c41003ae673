// sources.simulator: renders a scenario frame by frame into point clouds and ground truth.

#include <cstring>

#include "pnlidar/plugin.h"
#include "pnlidar/sim/simulator.hpp"
#include "pnlidar/types/ground_truth.h"
#include "pnlidar/types/point_cloud.h"

namespace pnlidar::plugins {

namespace {

static_assert(sizeof(sim::SimPoint) == sizeof(Point), "simulator and framework points must match");

Box3 to_box(const sim::Box3f& b) { return Box3{b.min, b.max}; }

Pose3 to_pose(const sim::Pose& p) { return Pose3{p.x, p.y, p.z, 0.0, 0.0, p.yaw}; }

}  // namespace

class SimulatorSource : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Ray-cast VLP-16 (or other sensor) in a simulated atrium, with exact ground truth")
        .category(Category::Source);
    c.output<PointCloud>("cloud", "the scan, in the sensor frame");
    c.output<GroundTruth>("truth", "people and trolleys: boxes, visibility, per-point instance ids");
    c.required_path("scenario").doc("scenario YAML file (see pipelines/scenarios/)");
    c.param<std::int64_t>("first_frame", 0).at_least(0).doc("first frame of the scenario to render");
    c.param<std::int64_t>("frames", 0).at_least(0).doc("frames to render (0: to the end of the scenario)");
    c.param<std::int64_t>("seed", -1).at_least(-1).doc("noise seed; -1 derives it from the pipeline seed");
    c.param("sensor", "").doc("sensor model replacing the scenario's: vlp16, hdl32e, hdl64e, os1-64, os1-128");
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
    std::int64_t seed = p.get<std::int64_t>("seed");
    sim_ = std::make_unique<sim::Simulator>(std::move(scenario), seed < 0 ? ctx.seed() : std::uint64_t(seed));
    next_ = std::size_t(p.get<std::int64_t>("first_frame"));
    std::size_t total = sim_->frame_count();
    if (next_ > total)
      throw ParamError("first_frame", "the scenario has only " + std::to_string(total) + " frames");
    std::size_t wanted = std::size_t(p.get<std::int64_t>("frames"));
    end_ = wanted == 0 ? total : std::min(total, next_ + wanted);
    first_ = next_;
    ctx.set_expected_frames(end_ - next_);
  }

  void process(FrameContext& f) override {
    if (next_ >= end_) return f.end_of_stream();
    sim_->render(next_++, frame_);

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

  void reset() override { next_ = first_; }

 private:
  std::unique_ptr<sim::Simulator> sim_;
  sim::Frame frame_;  // reused: rendering allocates nothing once its buffers have grown
  std::size_t first_ = 0, next_ = 0, end_ = 0;
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(io_simulator, "Built-in ray-cast LiDAR simulator with ground truth") {
  registrar.add<pnlidar::plugins::SimulatorSource>("sources.simulator");
}
