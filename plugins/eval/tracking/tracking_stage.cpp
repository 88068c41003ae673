// eval.tracking: CLEAR MOT scores (MOTA, MOTP, identity switches, fragments, mostly tracked /
// lost) of a tracker's live tracks against the ground truth, frame by frame.

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/clear_mot.h"
#include "core/floor_frames.h"
#include "pnlidar/plugin.h"
#include "pnlidar/types/ground_truth.h"
#include "pnlidar/types/point_cloud.h"
#include "pnlidar/types/tracks.h"
#include "pnlidar/sequence_range.h"

namespace pnlidar::plugins {

namespace {

eval::SensorPose to_sensor_pose(const FrameHeader& h) {
  const Pose3& p = h.sensor_pose;
  return h.has_pose ? eval::SensorPose{p.x, p.y, p.z, p.roll, p.pitch, p.yaw} : eval::SensorPose{};
}

nlohmann::json number_or_null(double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); }

}  // namespace

class TrackingEvaluator : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("CLEAR MOT tracking scores against the ground truth: MOTA, MOTP, id switches, fragments, MT/PT/ML")
        .category(Category::Evaluator);
    c.input<TrackList>("tracks", "the tracker's live tracks, positions in its world frame");
    c.input<GroundTruth>("truth", "objects with stable ids; world positions or sensor-frame centroids");
    c.input<PointCloud>("scan", "the scan the tracker's clusters came from: its header has the odometry pose")
        .optional_port();
    c.param<std::vector<std::string>>("classes", {"pedestrian"}).doc("ground-truth classes a tracker should follow");
    c.param<std::int64_t>("max_visibility", 1).range(0, 2)
        .doc("objects more hidden than this (0 visible, 1 partly, 2 not seen) are not scored");
    c.param<std::int64_t>("min_points", 1).at_least(0).doc("objects with fewer points in the scan are not scored");
    c.param<double>("max_distance", 0.5).above(0).unit("m")
        .doc("an object and a track farther apart on the floor (x, y) never match");
    c.param<std::int64_t>("min_track_hits", 0).at_least(0)
        .doc("tracks with fewer observations so far are left out (neither matches nor false positives)");
    c.param("frame", "odometry").choices({"odometry", "world"})
        .doc("the tracks' frame: the robot's odometry frame (the truth is mapped into it) or the true world");
    c.param<bool>("excuse_unscored", true)
        .doc("a track on a person of `classes` who is not scored this frame (hidden, too few points) is no false positive");
    declare_sequence_range(c, "sequence_range")
        .doc("[first, last] truth header.sequence of the frames scored (last -1 = no end); e.g. the test scans after "
             "a pipeline's training segment");
  }

  static void validate(const Params& p, std::vector<ParamIssue>& issues) {
    check_sequence_range(p, "sequence_range", issues);
  }

  void open(StageContext&, const Params& p) override {
    classes_ = p.get<std::vector<std::string>>("classes");
    max_visibility_ = int(p.get<std::int64_t>("max_visibility"));
    min_points_ = std::uint32_t(p.get<std::int64_t>("min_points"));
    min_track_hits_ = std::uint32_t(p.get<std::int64_t>("min_track_hits"));
    odometry_frame_ = p.get<std::string>("frame") == "odometry";
    scored_ = *sequence_range_of(p, "sequence_range");
    eval::ClearMotRules rules;
    rules.max_distance = p.get<double>("max_distance");
    rules.excuse_near_unscored = p.get<bool>("excuse_unscored");
    score_ = eval::ClearMot(rules);
  }

  // Frames only: the tracker's end-of-stream list (Stage::finish: every remaining track in
  // `ended`, none live) is not a frame in which every object went missing, so this stage keeps
  // Stage's finish(), which scores nothing.
  void process(FrameContext& f) override {
    const auto& tracks = f.in<TrackList>("tracks");
    const auto& truth = f.in<GroundTruth>("truth");
    const std::uint64_t sequence = truth.header.sequence;
    if (!scored_.contains(sequence)) {
      ++frames_outside_;
      return;
    }

    const eval::SensorPose true_pose = to_sensor_pose(truth.header);
    eval::SensorPose odom_pose = true_pose;
    if (odometry_frame_) odom_pose = odometry_pose(f.in_ptr<PointCloud>("scan").get(), tracks, truth);

    objects_.clear();
    for (std::size_t k = 0; k < truth.objects.size(); ++k) {
      const ObjectTruth& o = truth.objects[k];
      if (!is_followed(o.cls)) continue;
      const bool scored = o.visibility <= max_visibility_ && o.point_count >= min_points_;
      if (scored && o.id == 0)
        throw std::runtime_error(fmt::format("truth object {} ({}) of frame {} has id 0: tracking scores need ids "
                                             "that stay the same over the sequence", k, o.cls, sequence));
      eval::FloorPoint at = o.has_world_state ? eval::FloorPoint{o.world_position[0], o.world_position[1]}
                                              : eval::sensor_to_fixed(true_pose, o.centroid);
      if (odometry_frame_) at = eval::world_to_odometry(true_pose, odom_pose, at);
      objects_.push_back({o.id, at.x, at.y, scored});
    }
    hypotheses_.clear();
    for (const TrackState& t : tracks.tracks)
      if (t.hits >= min_track_hits_) hypotheses_.push_back({t.id, t.now.x, t.now.y});

    try {
      score_.add_frame(objects_, hypotheses_);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(fmt::format("frame {}: {}", sequence, e.what()));
    }
  }

  // A new sequence: its ids are new objects and new tracks.
  void reset() override { score_.end_sequence(); }

  nlohmann::json metrics() const override {
    const eval::MotSummary s = score_.summary();
    return {{"kind", "tracking"},
            {"mota", number_or_null(s.mota())},
            {"motp", number_or_null(s.motp())},
            {"id_switches", s.counts.id_switches},
            {"fragmentations", s.counts.fragmentations},
            {"mostly_tracked", s.mostly_tracked},
            {"partially_tracked", s.partially_tracked},
            {"mostly_lost", s.mostly_lost},
            {"gt_tracks", s.trajectories},
            {"objects", s.counts.objects},
            {"matches", s.counts.matches},
            {"fp", s.counts.false_positives},
            {"fn", s.counts.misses},
            {"excused", s.counts.excused},
            {"frames", s.frames},
            {"frames_outside_sequence_range", frames_outside_}};
  }

 private:
  bool is_followed(const std::string& cls) const {
    for (const auto& c : classes_)
      if (c == cls) return true;
    return false;
  }

  // Where the robot believed it was: the scan's header, else the tracks' (a tracker carries
  // its input's header). Without any pose at all the source had no odometry and the tracker
  // worked in the sensor frame (identity).
  eval::SensorPose odometry_pose(const PointCloud* scan, const TrackList& tracks, const GroundTruth& truth) const {
    const std::uint64_t sequence = truth.header.sequence;
    const FrameHeader* header = nullptr;
    const char* from = "";
    if (scan && scan->header.has_pose) header = &scan->header, from = "input 'scan'";
    else if (tracks.header.has_pose) header = &tracks.header, from = "input 'tracks'";
    if (!header) {
      if (truth.header.has_pose)
        throw std::runtime_error(fmt::format(
            "frame {}: frame 'odometry' needs the robot's odometry pose, and neither 'scan' (unconnected or without a "
            "pose) nor the tracks' header has one: connect 'scan' to the cloud the tracker worked on, or set "
            "frame: world", sequence));
      return {};
    }
    if (header->sequence != sequence)
      throw std::runtime_error(fmt::format("the odometry pose of {} is for frame {}, the truth for frame {}: they "
                                           "must come from the same scan", from, header->sequence, sequence));
    return to_sensor_pose(*header);
  }

  std::vector<std::string> classes_;
  int max_visibility_ = 1;
  std::uint32_t min_points_ = 1, min_track_hits_ = 0;
  bool odometry_frame_ = true;
  SequenceRange scored_;
  std::uint64_t frames_outside_ = 0;
  eval::ClearMot score_;
  // Reused between frames.
  std::vector<eval::TruthObject> objects_;
  std::vector<eval::Hypothesis> hypotheses_;
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(eval_tracking, "CLEAR MOT tracking scores against the ground truth") {
  registrar.add<pnlidar::plugins::TrackingEvaluator>("eval.tracking");
}
