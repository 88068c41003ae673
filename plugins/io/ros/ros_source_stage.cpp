// sources.ros: live scans from a ROS 1 topic (sensor_msgs/PointCloud2 of any field layout, or
// raw Velodyne packets), with the pose from odometry or tf. The pipeline always takes the
// newest scan: one that arrives while the previous is still being processed replaces it, and
// the replaced one is counted as dropped, so the node never falls behind nor queues.

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

#include "latest_slot.h"
#include "live_decoder.h"
#include "pnlidar/executor.h"
#include "pnlidar/plugin.h"
#include "ros_stages.h"
#include "pose_source.h"
#include "raw_subscriber.h"
#include "ros_session.h"

namespace pnlidar::plugins::ros_io {

namespace live = pnlidar::roslive;

namespace {

live::PoseSettings::Kind pose_kind(const std::string& s) {
  if (s == "odometry") return live::PoseSettings::Kind::Odometry;
  if (s == "tf") return live::PoseSettings::Kind::Tf;
  return live::PoseSettings::Kind::None;
}

// A problem that may repeat every scan: counted always, logged the first time only.
struct Incident {
  std::uint64_t count = 0;
  void report(const Logger& log, const std::string& what) {
    if (count++ == 0) log.warn("{} (logged once; counted in the run's metrics)", what);
  }
};

}  // namespace

class RosSource : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Live scans from a ROS 1 topic: PointCloud2, or raw Velodyne packets decoded like sources.pcap; "
          "always the newest scan, the ones it could not keep up with dropped and counted")
        .category(Category::Source);
    c.output<PointCloud>("cloud", "one scan, in the sensor frame (header.sensor: its frame_id), with the pose when known");
    c.param("topic", "/velodyne_points").doc("sensor_msgs/PointCloud2 or velodyne_msgs/VelodyneScan topic");
    c.param("pose", "none").choices({"none", "odometry", "tf"})
        .doc("where the sensor's pose comes from: none (a robot that stays put), odometry (odom_topic plus "
             "sensor_offset) or tf (fixed_frame to the cloud's frame_id)");
    c.param("odom_topic", "/odom").doc("nav_msgs/Odometry topic, with pose: odometry");
    c.param("fixed_frame", "odom").doc("the tf frame tracks live in, with pose: tf");
    c.param<std::vector<double>>("sensor_offset", {0.0, 0.0, 0.0}).length(3, 3).unit("m")
        .doc("pose: odometry: the sensor's position in the robot's frame");
    c.param<double>("pose_timeout", 0.05).at_least(0).unit("s").doc("how long a scan waits for its pose");
    c.param<double>("pose_tolerance", 0.2).above(0).unit("s")
        .doc("a pose further than this from the scan's stamp is stale: the scan is dropped and counted");
    c.param("frame_id", "").doc("the scans' frame, replacing the messages' frame_id; empty: theirs");
    c.param<double>("silence_warning", 2.0).above(0).unit("s").doc("warn when the topic has been silent this long");
    c.param<double>("end_after_silence", 0.0).at_least(0).unit("s")
        .doc("end the stream when no scan came for this long (0: wait for ever, until the node is stopped)");
    c.param<double>("master_timeout", 5.0).above(0).unit("s").doc("how long to wait for the ROS master at open");
    velodyne_io::declare_decoding_params(c);
  }
  static void validate(const Params& p, std::vector<ParamIssue>& issues) {
    velodyne_io::validate_decoding_params(p, issues);
  }

  void open(StageContext& ctx, const Params& p) override {
    log_ = ctx.log();
    try {
      live::ensure_ros(p.get<double>("master_timeout"));
    } catch (const std::exception& e) {
      throw ParamError("master_timeout", e.what());
    }
    decoder_.emplace(velodyne_io::read_decoding_params(p), p.get<std::string>("frame_id"));
    live::PoseSettings pose;
    pose.kind = pose_kind(p.get<std::string>("pose"));
    pose.odom_topic = p.get<std::string>("odom_topic");
    pose.fixed_frame = p.get<std::string>("fixed_frame");
    const auto offset = p.get<std::vector<double>>("sensor_offset");
    pose.sensor_offset = {offset[0], offset[1], offset[2]};
    pose.timeout_s = p.get<double>("pose_timeout");
    pose.tolerance_s = p.get<double>("pose_tolerance");
    poses_ = std::make_unique<live::PoseSource>(pose);
    silence_warning_ = p.get<double>("silence_warning");
    end_after_silence_ = p.get<double>("end_after_silence");
    topic_ = p.get<std::string>("topic");
    subscriber_ = std::make_unique<live::RawSubscriber>(topic_, 2, [this](std::shared_ptr<const live::RawMessage> m) {
      slot_.put(std::move(m));
    });
    last_message_ = live::steady_seconds();
    restore_sequence(ctx);
    ctx.log().info("listening to {} on {} (pose: {})", subscriber_->topic(), live::master_uri(), p.get<std::string>("pose"));
  }

  void process(FrameContext& f) override {
    for (;;) {
      if (f.stage().stop_requested() || !live::ros_ok()) return f.end_of_stream();
      if (auto scan = next_scan()) {
        f.out<PointCloud>("cloud", std::move(scan));
        return;
      }
      if (end_after_silence_ > 0 && live::steady_seconds() - last_message_ > end_after_silence_) {
        log_.info("no scan on {} for {:.1f} s: end of stream", topic_, end_after_silence_);
        return f.end_of_stream();
      }
    }
  }

  void close(StageContext& ctx) override {
    subscriber_.reset();
    poses_.reset();
    ctx.log().info("{}: {} messages, {} scans processed, {} dropped behind, {} without a pose, {} unreadable, {} empty",
                   topic_, slot_.received(), scans_, slot_.dropped() + dropped_rotations_, no_pose_.count, bad_.count,
                   empty_.count);
  }

  nlohmann::json metrics() const override {
    return {{"kind", "live_source"},
            {"topic", topic_},
            {"messages", slot_.received()},
            {"scans", scans_},
            {"dropped_behind", slot_.dropped() + dropped_rotations_},
            {"dropped_no_pose", no_pose_.count},
            {"unreadable_messages", bad_.count},
            {"empty_scans", empty_.count},
            {"invalid_points", invalid_points_},
            {"bad_packets", bad_packets_},
            {"silences", silence_.count}};
  }

 private:
  // The newest scan that arrived, decoded and with its pose; nullptr after ~0.1 s without one.
  std::shared_ptr<PointCloud> next_scan() {
    auto message = slot_.take(std::chrono::milliseconds(100));
    const double now = live::steady_seconds();
    if (!message) {
      if (now - last_message_ > silence_warning_ && !silent_) {
        silent_ = true;
        silence_.report(log_, fmt::format("no message on {} for {:.1f} s ({} publishers)", topic_, silence_warning_,
                                          subscriber_->publishers()));
      }
      return nullptr;
    }
    last_message_ = now;
    silent_ = false;
    DecodeOutcome d = decoder_->decode(**message);
    invalid_points_ += d.invalid_points;
    bad_packets_ += d.bad_packets;
    if (!d.problem.empty()) return bad_.report(log_, fmt::format("{}: message skipped: {}", topic_, d.problem)), nullptr;
    if (d.invalid_points > 0 && invalid_points_ == d.invalid_points)
      log_.warn("{}: {} points with NaN or infinite coordinates skipped (logged once; counted in the metrics)", topic_,
                d.invalid_points);
    if (d.scans.empty()) return nullptr;  // packets still filling a rotation
    dropped_rotations_ += d.scans.size() - 1;  // a message holding several rotations: the newest counts
    std::shared_ptr<PointCloud> scan = std::move(d.scans.back());
    if (scan->points.empty()) empty_.report(log_, fmt::format("{}: an empty scan (no valid point)", topic_));
    if (poses_->enabled()) {
      std::string why;
      auto pose = poses_->at(scan->header.stamp, scan->header.sensor, why);
      if (!pose) {
        no_pose_.report(log_, fmt::format("{}: scan at {:.3f} dropped: {}", topic_, scan->header.stamp, why));
        return nullptr;
      }
      scan->header.sensor_pose = Pose3{pose->x, pose->y, pose->z, pose->roll, pose->pitch, pose->yaw};
      scan->header.has_pose = true;
    }
    scan->header.sequence = sequence_++;
    ++scans_;
    if (!state_file_.empty() && sequence_ % kSequenceReserve == 1) reserve_sequences();
    return scan;
  }

  // A live source numbers its scans on from where a resumed run stopped, so that what the
  // earlier run learned from (frames up to N) is never mistaken for the new scans. The file
  // reserves numbers ahead: after a kill, numbering resumes past any number used before it.
  void restore_sequence(StageContext& ctx) {
    if (ctx.output_dir().empty()) return;
    state_file_ = ctx.output_dir() / "sources" / (ctx.name() + ".json");
    if (ctx.resuming() && std::filesystem::exists(state_file_)) {
      try {
        std::ifstream in(state_file_);
        sequence_ = nlohmann::json::parse(in).at("next_sequence").get<std::uint64_t>();
        ctx.log().info("resumed: scans are numbered from {}", sequence_);
      } catch (const std::exception& e) {
        throw std::runtime_error(state_file_.string() + ": cannot resume the scan numbering: " + e.what());
      }
    }
    std::filesystem::create_directories(state_file_.parent_path());
    reserve_sequences();
  }

  void reserve_sequences() {
    write_file_atomically(state_file_, nlohmann::json{{"next_sequence", sequence_ + kSequenceReserve}}.dump() + "\n");
  }

  Logger log_;
  std::string topic_;
  std::optional<LiveDecoder> decoder_;
  std::unique_ptr<live::PoseSource> poses_;
  live::LatestSlot<std::shared_ptr<const live::RawMessage>> slot_;
  std::unique_ptr<live::RawSubscriber> subscriber_;
  double silence_warning_ = 2, end_after_silence_ = 0, last_message_ = 0;
  bool silent_ = false;
  Incident bad_, empty_, no_pose_, silence_;
  static constexpr std::uint64_t kSequenceReserve = 100;
  std::filesystem::path state_file_;
  std::uint64_t sequence_ = 0, scans_ = 0, dropped_rotations_ = 0, invalid_points_ = 0, bad_packets_ = 0;
};

void add_ros_source(Registrar& r) { r.add<RosSource>("sources.ros"); }

}  // namespace pnlidar::plugins::ros_io
