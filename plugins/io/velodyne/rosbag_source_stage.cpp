// sources.rosbag: clouds from a ROS 1 bag, either sensor_msgs/PointCloud2 or raw Velodyne
// packets (velodyne_msgs/VelodyneScan, decoded and cut like sources.pcap), with the robot's
// pose from odometry or tf.

#include <algorithm>
#include <deque>
#include <memory>

#include "pnlidar/io/ros1_bag.hpp"
#include "decoding_params.hpp"
#include "pnlidar/velodyne/pose_track.hpp"
#include "pnlidar/velodyne/ros1_messages.hpp"

namespace pnlidar::plugins::velodyne_io {

namespace {

namespace v = pnlidar::velodyne;

const std::string kPointCloud2 = "sensor_msgs/PointCloud2";
const std::string kVelodyneScan = "velodyne_msgs/VelodyneScan";
const std::string kOdometry = "nav_msgs/Odometry";

bool is_tf_type(const std::string& t) { return t == "tf2_msgs/TFMessage" || t == "tf/tfMessage"; }

std::string strip_slash(std::string s) { return !s.empty() && s[0] == '/' ? s.substr(1) : s; }

std::string list_topics(const std::vector<v::Ros1BagReader::Topic>& topics) {
  std::string s;
  for (const auto& t : topics) s += (s.empty() ? "" : ", ") + t.name + " (" + t.datatype + ")";
  return s.empty() ? "none" : s;
}

v::TimedPose to_timed(const v::ros1::StampedPose& p) {
  v::TimedPose t;
  t.stamp = p.stamp;
  t.x = p.x;
  t.y = p.y;
  t.z = p.z;
  v::ros1::quaternion_to_rpy(p.qx, p.qy, p.qz, p.qw, t.roll, t.pitch, t.yaw);
  return t;
}

}  // namespace

class RosbagSource : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Clouds from a ROS 1 bag: PointCloud2, or raw Velodyne packets decoded like sources.pcap")
        .category(Category::Source);
    c.output<PointCloud>("cloud", "one scan, in the sensor frame, with the robot pose when known");
    c.required_path("file").doc("ROS 1 bag (.bag)");
    c.param("topic", "").doc("cloud topic; empty: the first sensor_msgs/PointCloud2 or velodyne_msgs/VelodyneScan topic");
    c.param("odom_topic", "").doc("nav_msgs/Odometry topic for the pose; empty: tf, if odom_frame and base_frame are set");
    c.param("tf_topic", "/tf").doc("tf2_msgs/TFMessage topic, read when odom_frame and base_frame are set");
    c.param("odom_frame", "").doc("tf parent frame of the pose (e.g. odom)");
    c.param("base_frame", "").doc("tf child frame of the pose (e.g. base_link)");
    c.param("pose_match", "nearest").choices({"nearest", "before"})
        .doc("the pose sample nearest the scan's stamp, or the latest at or before it");
    c.param<double>("pose_tolerance", 0.5).above(0).unit("s")
        .doc("a pose further than this from the scan's stamp is not used (has_pose = false)");
    c.param<std::vector<double>>("sensor_offset", {0.0, 0.0, 0.0}).length(3, 3).unit("m")
        .doc("the sensor's position in the robot's frame, added to the pose");
    declare_decoding_params(c);
  }
  static void validate(const Params& p, std::vector<ParamIssue>& issues) {
    validate_decoding_params(p, issues);
    if (p.get<std::string>("odom_frame").empty() != p.get<std::string>("base_frame").empty())
      issues.push_back({"base_frame", "odom_frame and base_frame are set together"});
  }

  void open(StageContext& ctx, const Params& p) override {
    setup_ = read_decoding_params(p);
    file_ = p.get<std::string>("file");
    try {
      bag_ = std::make_unique<v::Ros1BagReader>(file_);
    } catch (const v::BagError& e) {
      throw ParamError("file", e.what());
    }
    if (!bag_->unindexed().empty())
      ctx.log().warn("{}: the bag has no index ({}), as a recording that did not end: read record by record{}", file_,
                     bag_->unindexed(),
                     bag_->truncated_at() ? fmt::format("; it is cut short at byte {}, and every message before "
                                                        "the cut is read", *bag_->truncated_at())
                                          : std::string());
    const auto topics = bag_->topics();
    auto find = [&](const std::string& name) -> const v::Ros1BagReader::Topic* {
      for (const auto& t : topics)
        if (t.name == name) return &t;
      return nullptr;
    };
    const v::Ros1BagReader::Topic* cloud = nullptr;
    if (std::string wanted = p.get<std::string>("topic"); !wanted.empty()) {
      cloud = find(wanted);
      if (!cloud) throw ParamError("topic", file_ + " has no topic " + wanted + "; it has " + list_topics(topics));
      if (cloud->datatype != kPointCloud2 && cloud->datatype != kVelodyneScan)
        throw ParamError("topic", wanted + " carries " + cloud->datatype + ", not " + kPointCloud2 + " or " + kVelodyneScan);
    } else {
      for (const auto& t : topics)
        if (t.datatype == kPointCloud2 || t.datatype == kVelodyneScan) {
          cloud = &t;
          break;
        }
      if (!cloud) throw ParamError("file", file_ + " has no PointCloud2 or VelodyneScan topic; it has " + list_topics(topics));
    }
    cloud_topic_ = cloud->name;
    packets_ = cloud->datatype == kVelodyneScan;

    std::vector<std::string> selected = {cloud_topic_};
    odom_topic_ = p.get<std::string>("odom_topic");
    odom_frame_ = strip_slash(p.get<std::string>("odom_frame"));
    base_frame_ = strip_slash(p.get<std::string>("base_frame"));
    if (!odom_topic_.empty()) {
      const auto* t = find(odom_topic_);
      if (!t || t->datatype != kOdometry)
        throw ParamError("odom_topic", file_ + ": " + odom_topic_ + (t ? " carries " + t->datatype : " is not in the bag") +
                                           ", a " + kOdometry + " topic is needed; it has " + list_topics(topics));
      selected.push_back(odom_topic_);
    } else if (!odom_frame_.empty()) {
      tf_topic_ = p.get<std::string>("tf_topic");
      const auto* t = find(tf_topic_);
      if (!t || !is_tf_type(t->datatype))
        throw ParamError("tf_topic", file_ + ": " + tf_topic_ + " is not a tf2_msgs/TFMessage topic; it has " + list_topics(topics));
      selected.push_back(tf_topic_);
    }
    pose_match_ = p.get<std::string>("pose_match") == "before" ? v::PoseTrack::Match::Before : v::PoseTrack::Match::Nearest;
    pose_tolerance_ = p.get<double>("pose_tolerance");
    poses_ = std::make_unique<v::PoseTrack>(pose_match_, pose_tolerance_);
    log_ = ctx.log();
    offset_ = p.get<std::vector<double>>("sensor_offset");

    if (packets_) make_assembler();
    selected_ = selected;
    bag_->select(selected_);
    // One message per rotation for VelodyneScan (velodyne_driver's default): an estimate.
    ctx.set_expected_frames(cloud->messages);
    ctx.log().info("{}: {} ({}, {} messages){}", file_, cloud_topic_, cloud->datatype, cloud->messages,
                   selected.size() > 1 ? ", pose from " + selected[1] : std::string());
  }

  void process(FrameContext& f) override {
    for (;;) {
      // A scan waits for the poses around its stamp; never for more than a few scans, in
      // case the bag's record times and the message stamps differ.
      if (!pending_.empty() && (ended_ || selected_.size() == 1 || pending_.size() > kMaxPending ||
                                poses_->settled(pending_.front()->header.stamp, now_))) {
        std::shared_ptr<PointCloud> cloud = std::move(pending_.front());
        pending_.pop_front();
        attach_pose(*cloud);
        f.out<PointCloud>("cloud", std::move(cloud));
        return;
      }
      if (ended_) return f.end_of_stream();
      read_one();
    }
  }

  void reset() override {
    bag_->select(selected_);
    pending_.clear();
    poses_ = std::make_unique<v::PoseTrack>(pose_match_, pose_tolerance_);
    if (assembler_) assembler_->reset();
    ended_ = false;
    now_ = 0;
    cloud_messages_ = rotations_ = 0;
  }

  // "incomplete": the bag was cut short, and what came before the cut was read.
  nlohmann::json metrics() const override {
    if (!bag_) return nullptr;
    nlohmann::json j = {{"kind", "source"}, {"file", file_}, {"topic", cloud_topic_}, {"scans", cloud_messages_ + rotations_},
                        {"indexed", bag_->unindexed().empty()}, {"incomplete", bag_->truncated_at().has_value()}};
    if (bag_->truncated_at()) j["truncated_at_byte"] = *bag_->truncated_at();
    return j;
  }

  void close(StageContext& ctx) override {
    if (bad_packets_ > 0) ctx.log().warn("{}: skipped {} invalid packets in {}", file_, bad_packets_, cloud_topic_);
    if (missing_poses_ > 0) ctx.log().warn("{}: {} scans without a pose", file_, missing_poses_);
  }

 private:
  // The decoder needs the model: from the calibration, the parameter, or the first packets.
  void make_assembler() {
    bag_->select({cloud_topic_});
    v::Ros1BagReader::Message m;
    std::uint8_t product = 0;
    v::ReturnMode mode = v::ReturnMode::Strongest;
    std::optional<double> period;
    bool found = false;
    while (!found && bag_->next(m)) {
      v::ros1::VelodyneScan scan = parse_scan(m);
      for (std::size_t i = 0; i < scan.packets.size(); ++i) {
        if (v::check_packet(scan.packets[i].data)) continue;
        v::PacketView first(scan.packets[i].data);
        product = first.product_id();
        mode = v::return_mode_of(first);
        if (i + 1 < scan.packets.size() && !v::check_packet(scan.packets[i + 1].data)) {
          const std::uint32_t a = first.timestamp_us(), b = v::PacketView(scan.packets[i + 1].data).timestamp_us();
          if (b > a) period = double(b - a);
        }
        found = true;
        break;
      }
    }
    if (!found) throw ParamError("topic", file_ + ": " + cloud_topic_ + " holds no valid Velodyne data packet");
    auto decoder = make_decoder(setup_, product, mode, period, file_ + ": " + cloud_topic_);
    if (setup_.sensor.empty()) setup_.sensor = v::to_string(decoder.model());
    assembler_ = std::make_unique<v::FrameAssembler>(std::move(decoder), setup_.cut_angle_deg);
  }

  v::ros1::VelodyneScan parse_scan(const v::Ros1BagReader::Message& m) const {
    try {
      return v::ros1::parse_velodyne_scan(m.bytes);
    } catch (const v::ros1::MessageError& e) {
      throw std::runtime_error(where(m) + e.what());
    }
  }

  std::string where(const v::Ros1BagReader::Message& m) const {
    return file_ + ": " + *m.topic + " message " + std::to_string(m.index) + " (bag time " + std::to_string(m.time) + "): ";
  }

  void read_one() {
    v::Ros1BagReader::Message m;
    if (!bag_->next(m)) {
      ended_ = true;
      if (assembler_) {
        assembler_->finish();
        collect_frames();
      }
      return;
    }
    now_ = std::max(now_, m.time);
    try {
      if (*m.topic == cloud_topic_) {
        packets_ ? read_packets(m) : read_cloud(m);
      } else if (*m.topic == odom_topic_) {
        poses_->add(to_timed(v::ros1::parse_odometry(m.bytes)));
      } else {
        for (const auto& t : v::ros1::parse_tf_message(m.bytes))
          if (strip_slash(t.frame_id) == odom_frame_ && strip_slash(t.child_frame_id) == base_frame_) poses_->add(to_timed(t));
      }
    } catch (const v::ros1::MessageError& e) {
      throw std::runtime_error(where(m) + e.what());
    }
    if (!pending_.empty()) poses_->forget_before(pending_.front()->header.stamp);
  }

  void read_cloud(const v::Ros1BagReader::Message& m) {
    v::ros1::PointCloud2 msg = v::ros1::parse_point_cloud2(m.bytes);
    auto cloud = std::make_shared<PointCloud>();
    scratch_.clear();
    v::ros1::CloudConversion c = v::ros1::convert_point_cloud2(msg, setup_.options.min_range_m, setup_.options.max_range_m, scratch_);
    fill_cloud(scratch_, *cloud);
    cloud->header.sequence = cloud_messages_++;
    cloud->header.stamp = msg.header.stamp;
    cloud->header.sensor = setup_.sensor.empty() ? msg.header.frame_id : setup_.sensor;
    cloud->has_ring = c.has_ring;
    cloud->has_time = c.has_time;
    pending_.push_back(std::move(cloud));
  }

  void read_packets(const v::Ros1BagReader::Message& m) {
    v::ros1::VelodyneScan scan = v::ros1::parse_velodyne_scan(m.bytes);
    for (std::size_t i = 0; i < scan.packets.size(); ++i) {
      if (auto problem = v::check_packet(scan.packets[i].data)) {
        if (++bad_packets_ <= 5) log_.warn("{}packet {}: {}: skipped", where(m), i, *problem);
        continue;
      }
      assembler_->add(v::PacketView(scan.packets[i].data), scan.packets[i].stamp, packet_index_++);
    }
    collect_frames();
  }

  void collect_frames() {
    while (assembler_->take(frame_)) {
      const std::uint64_t rotation = rotations_++;
      if (!frame_.complete() && !setup_.emit_partial) continue;
      auto cloud = std::make_shared<PointCloud>();
      cloud->header.sequence = rotation;
      cloud->header.stamp = frame_.stamp;
      cloud->header.sensor = setup_.sensor;
      cloud->has_ring = cloud->has_time = true;
      fill_cloud(frame_.points, *cloud);
      pending_.push_back(std::move(cloud));
    }
  }

  void attach_pose(PointCloud& cloud) {
    if (selected_.size() == 1) return;
    auto pose = poses_->at(cloud.header.stamp);
    if (!pose) {
      if (++missing_poses_ == 1)
        log_.warn("{}: no pose within pose_tolerance of scan {} (stamp {:.3f}); has_pose = false", file_,
                       cloud.header.sequence, cloud.header.stamp);
      return;
    }
    v::TimedPose s = v::mounted(*pose, offset_[0], offset_[1], offset_[2]);
    cloud.header.sensor_pose = Pose3{s.x, s.y, s.z, s.roll, s.pitch, s.yaw};
    cloud.header.has_pose = true;
  }

  static constexpr std::size_t kMaxPending = 8;
  DecodingSetup setup_;
  std::string file_, cloud_topic_, odom_topic_, tf_topic_, odom_frame_, base_frame_;
  bool packets_ = false;
  std::vector<std::string> selected_;
  std::unique_ptr<v::Ros1BagReader> bag_;
  std::unique_ptr<v::FrameAssembler> assembler_;
  std::unique_ptr<v::PoseTrack> poses_;
  v::PoseTrack::Match pose_match_ = v::PoseTrack::Match::Nearest;
  double pose_tolerance_ = 0.5;
  std::vector<double> offset_;
  std::deque<std::shared_ptr<PointCloud>> pending_;  // decoded, waiting for their pose
  std::vector<v::VelodynePoint> scratch_;
  v::Frame frame_;
  Logger log_;
  double now_ = 0;
  bool ended_ = false;
  std::uint64_t cloud_messages_ = 0, rotations_ = 0, packet_index_ = 0, bad_packets_ = 0, missing_poses_ = 0;
};

}  // namespace pnlidar::plugins::velodyne_io

PNLIDAR_PLUGIN(io_rosbag, "ROS 1 bag reader: PointCloud2 or raw Velodyne packets, with odometry or tf poses") {
  registrar.add<pnlidar::plugins::velodyne_io::RosbagSource>("sources.rosbag");
}
