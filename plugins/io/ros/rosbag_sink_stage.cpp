// sinks.rosbag: scans into a ROS 1 bag, as a robot would have recorded them: PointCloud2 on a
// cloud topic, and the sensor's pose as tf (fixed frame to the sensor's frame) and optionally
// nav_msgs/Odometry. `pnlidar simulate` and `pnlidar convert` write a .bag through it, which
// `rosbag play` feeds to pnlidar_ros and sources.rosbag reads back.

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>

#include "bag_writer.h"
#include "pnlidar/plugin.h"
#include "pnlidar/types/point_cloud.h"
#include "ros_stages.h"

namespace pnlidar::plugins::ros_io {

namespace live = pnlidar::roslive;
namespace fs = std::filesystem;

static_assert(sizeof(live::CloudPoint) == sizeof(Point));
static_assert(offsetof(live::CloudPoint, ring) == offsetof(Point, ring));
static_assert(offsetof(live::CloudPoint, time) == offsetof(Point, time));

class RosbagSink : public Stage {
 public:
  // Simulated and other relative clocks start near 0, which ROS 1 treats as "no time".
  static constexpr double kRelativeClockBelow = 1e6, kRelativeClockStart = 1.6e9;

  static void declare(Contract& c) {
    c.doc("Writes scans into a ROS 1 bag: PointCloud2, with the sensor's pose as tf and optionally odometry")
        .category(Category::Sink);
    c.input<PointCloud>("cloud", "the scans to record");
    c.param("file", "scans.bag").doc("the bag; a relative path is inside the run's output folder");
    c.param("topic", "/velodyne_points").doc("PointCloud2 topic");
    c.param("frame_id", "velodyne").doc("the clouds' frame_id (the sensor's tf frame)");
    c.param("fixed_frame", "odom").doc("parent frame of the sensor's pose in /tf");
    c.param<bool>("tf", true).doc("record the sensor's pose on /tf when the scans have one");
    c.param("odom_topic", "").doc("also record the pose as nav_msgs/Odometry on this topic; empty: no");
    c.param<double>("time_offset", -1.0)
        .unit("s")
        .doc("added to every stamp; -1: none for clock times, and for a relative clock (a first stamp under "
             "10^6 s, as the simulator's) 1.6e9 (2020-09-13), since ROS 1 times must be positive");
  }

  void open(StageContext& ctx, const Params& p) override {
    fs::path file = p.get<std::string>("file");
    if (file.is_relative()) {
      if (ctx.output_dir().empty()) throw ParamError("file", "a relative bag path needs an --output folder");
      file = ctx.output_dir() / file;
    }
    if (file.has_parent_path()) fs::create_directories(file.parent_path());
    try {
      bag_ = std::make_unique<live::BagWriter>(file.string());
    } catch (const std::exception& e) {
      throw ParamError("file", e.what());
    }
    file_ = file;
    topic_ = p.get<std::string>("topic");
    frame_id_ = p.get<std::string>("frame_id");
    fixed_frame_ = p.get<std::string>("fixed_frame");
    tf_ = p.get<bool>("tf");
    odom_topic_ = p.get<std::string>("odom_topic");
    offset_param_ = p.get<double>("time_offset");
  }

  void process(FrameContext& f) override {
    const PointCloud& cloud = f.in<PointCloud>("cloud");
    if (!offset_)
      offset_ = offset_param_ >= 0 ? offset_param_ : cloud.header.stamp < kRelativeClockBelow ? kRelativeClockStart : 0.0;
    const double stamp = cloud.header.stamp + *offset_;
    if (cloud.header.has_pose) write_pose(cloud.header.sensor_pose, stamp);
    bag_->write_points(topic_, reinterpret_cast<const live::CloudPoint*>(cloud.points.data()), cloud.points.size(),
                       stamp, frame_id_, std::uint32_t(cloud.header.sequence));
    ++scans_;
  }

  void close(StageContext& ctx) override {
    if (!bag_) return;
    bag_->close();
    bag_.reset();
    ctx.log().info("{}: {} scans on {}{}", file_.string(), scans_, topic_, poses_ ? " with their poses" : "");
  }

  nlohmann::json metrics() const override {
    return {{"kind", "sink"}, {"file", file_.string()}, {"scans", scans_}, {"poses", poses_}};
  }

 private:
  void write_pose(const Pose3& s, double stamp) {
    const live::StampedPose pose{stamp, s.x, s.y, s.z, s.roll, s.pitch, s.yaw};
    if (tf_) bag_->write_tf(pose, fixed_frame_, frame_id_);
    if (!odom_topic_.empty()) bag_->write_odometry(odom_topic_, pose, fixed_frame_, frame_id_);
    ++poses_;
  }

  std::unique_ptr<live::BagWriter> bag_;
  fs::path file_;
  std::string topic_, frame_id_, fixed_frame_, odom_topic_;
  bool tf_ = true;
  double offset_param_ = -1;
  std::optional<double> offset_;
  std::uint64_t scans_ = 0, poses_ = 0;
};

void add_rosbag_sink(Registrar& r) { r.add<RosbagSink>("sinks.rosbag"); }

}  // namespace pnlidar::plugins::ros_io
