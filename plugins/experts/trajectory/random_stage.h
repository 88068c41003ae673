#pragma once

// experts.random: the no-expert baseline of the paper's Sec. 7.3.2 (Fig. 15, middle column):
// "the negative samples are randomly selected background samples", with nobody checking them.

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "core/trajectory_expert.h"
#include "pnlidar/stage.h"
#include "stage_support.h"

namespace pnlidar::plugins::trajectory {

class RandomNegativesStage : public Stage {
 public:
  static void declare(Contract& c);
  static void validate(const Params& p, std::vector<ParamIssue>& issues);
  void open(StageContext& ctx, const Params& p) override;
  void process(FrameContext& f) override;
  void reset() override;
  nlohmann::json metrics() const override;

 private:
  // Marks the clusters of this frame on live human-like tracks, and notes each cluster's track.
  void mark_tracks(const TrackList& tracks, const Detections& detections);

  std::uint64_t seed_ = 0;
  std::mt19937_64 rng_;
  std::size_t per_frame_ = 1;
  std::uint64_t total_ = 0;  // 0: no limit
  bool exclude_human_like_ = true;
  std::optional<tx::TrajectoryExpert> human_like_;
  FeatureSetGuard features_;
  std::uint64_t frames_ = 0, samples_ = 0, batches_ = 0, excluded_ = 0, eligible_ = 0;
  // Reused between frames.
  std::vector<std::int64_t> track_of_;  // per cluster of the frame: the track it updated, or -1
  std::vector<std::uint8_t> excluded_now_;
  std::vector<std::uint32_t> candidates_;
};

}  // namespace pnlidar::plugins::trajectory
