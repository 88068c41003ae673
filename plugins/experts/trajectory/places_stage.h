#pragma once

// experts.still_places: an N-expert that needs no tracks. Clusters that stand where a still
// place has been seen unchanged for a minute become negatives (core/still_places.h). A still
// object is usually hidden now and then by walkers, which ends its tracks; its place outlives
// that, so objects the track-based N-expert never reaches give negatives too.

#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <unordered_map>
#include <vector>

#include "core/still_places.h"
#include "pnlidar/stage.h"
#include "stage_support.h"

namespace pnlidar::plugins::trajectory {

class StillPlacesStage : public Stage {
 public:
  static void declare(Contract& c);
  static void validate(const Params& p, std::vector<ParamIssue>& issues);
  void open(StageContext& ctx, const Params& p) override;
  void process(FrameContext& f) override;
  void reset() override;
  nlohmann::json metrics() const override;

 private:
  struct PlaceSamples {
    double last_stamp = 0;
    std::uint64_t given = 0;
  };
  // Whether cluster `k`, on still place `v.place`, becomes a sample now.
  bool gives_sample(const Detections& d, std::size_t k, const tx::PlaceVerdict& v);
  void judge_by_places(const Detections& d, const ClusterList& places, const FloorTransform& to_world);
  std::int32_t majority_owner(std::span<const std::uint32_t> points);

  std::optional<tx::StillPlaces> places_;
  FeatureSetGuard features_;
  bool require_human_ = true;
  double max_probability_ = 1.0, min_interval_ = 0.0;
  bool every_correction_ = false;
  std::uint64_t max_place_samples_ = 0;
  std::unordered_map<std::int64_t, PlaceSamples> given_;  // per place that gave samples
  std::uint64_t frames_ = 0, batches_ = 0, samples_ = 0, not_human_ = 0, contradicted_ = 0, spaced_out_ = 0,
                capped_ = 0, corrections_ = 0, unplaced_ = 0;
  // Reused between frames.
  std::vector<tx::Footprint> footprints_;
  std::vector<tx::PlaceVerdict> verdicts_;
  // With a `places` input: each place cluster's verdict, the place cluster of each point (-1:
  // none) and the owners counted for one detection.
  std::vector<tx::PlaceVerdict> place_verdicts_;
  std::vector<std::int32_t> owner_;
  std::vector<std::pair<std::int32_t, std::size_t>> owner_counts_;
};

}  // namespace pnlidar::plugins::trajectory
