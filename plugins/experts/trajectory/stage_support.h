#pragma once

// What the three trajectory expert stages share: the parameters of the P-expert's tests, the
// checks that the tracks and the detections describe the same clusters, and the hand-over of a
// frame's tracks to the core.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/still_places.h"
#include "core/trajectory_expert.h"
#include "pnlidar/contract.h"
#include "pnlidar/params.h"
#include "pnlidar/stage.h"
#include "pnlidar/types/detections.h"
#include "pnlidar/types/floor_transform.h"
#include "pnlidar/types/samples.h"
#include "pnlidar/types/tracks.h"

namespace pnlidar::plugins::trajectory {

namespace tx = pnlidar::trajectory_experts;

void declare_max_entries(Contract& c);
void declare_max_track_samples(Contract& c);
// The motion tests of eqs. 10-12 (min_duration, min_path, min_speed, max_speed, max_variance).
void declare_motion_tests(Contract& c);
tx::PositiveRules motion_tests_from(const Params& p);
void validate_motion_tests(const Params& p, std::vector<ParamIssue>& issues);

// Throws, naming the frames, unless `tracks` and `detections` are of the same frame and every
// cluster a track points at exists in the detections. With `need_features`, the detections must
// carry a feature matrix of the same frame with one row per cluster.
void check_frame(const TrackList& tracks, const Detections& detections, bool need_features);

// Hands this frame's tracks to `expert`: each live track with the cluster that updated it this
// frame (a TrackPoint of an earlier frame, as for a frame the tracker rejected, is no update),
// then each ended track with the point of this frame its history may end on. Rows are copied
// from the detections' features when `with_rows`.
void feed(tx::TrajectoryExpert& expert, const TrackList& tracks, const Detections& detections, bool with_rows);

// The feature set every frame must have: from the detections producer's announcement when it
// made one, else from the first frame.
class FeatureSetGuard {
 public:
  // Takes the set the detections' producer announced, if it announced one.
  void announce(const std::optional<FeatureSetDescription>& announced);
  FeatureSetDescription description() const { return {*signature_, dimension_, {}}; }
  // Throws when `features` differ from the set fixed so far (fixing it on the first frame).
  void check(const FeatureMatrix& features);
  bool known() const { return signature_.has_value(); }
  const std::string& signature() const { return *signature_; }
  std::uint32_t dimension() const { return dimension_; }

 private:
  std::optional<std::string> signature_;
  std::uint32_t dimension_ = 0;
  std::string from_;
};

// Starts the frame's batch on output "samples", with its header and the feature set.
SampleBatch& start_batch(FrameContext& f, const FrameHeader& header, const FeatureSetGuard& set);
void add_sample(SampleBatch& batch, std::span<const float> row, std::int8_t label, const SampleOrigin& origin);

// The frame's sensor-to-floor transform (identity without a pose), made once per frame.
FloorTransform floor_transform_of(const FrameHeader& header);
// The floor footprint of a sensor-frame box in the world frame: the bounds of its eight
// corners there (infinite bounds for a box that is not finite).
tx::Footprint world_footprint(const Box3& box, const FloorTransform& to_world);

// The counters common to the experts, as metrics.
nlohmann::json counters_json(const tx::ExpertCounters& c);

}  // namespace pnlidar::plugins::trajectory
