#pragma once

// Scoring a segmentation against per-point ground truth, person by person (paper Sec. 7.1).
// Framework-free: inputs are plain arrays aligned with the original scan.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace pnlidar::eval {

enum class HumanOutcome { Correct, Missed, OverSegmented, UnderSegmented };

struct SegmentationRules {
  double over_fraction = 0.2;  // a cluster "holds" a part of a person from this share of its points
  double under_ratio = 1.3;    // the majority cluster may be at most this times the person's points
};

struct HumanToScore {
  std::int32_t id = 0;         // its value in point_instance
  double range_m = 0;          // for the range bands
  std::uint32_t labelled = 0;  // its points in the scan (ground truth)
};

struct SegmentationCounts {
  std::uint64_t humans = 0, correct = 0, missed = 0, over = 0, under = 0;
  double precision() const { return humans ? double(correct) / double(humans) : 0.0; }
  void add(HumanOutcome o);
};

class SegmentationScore {
 public:
  static constexpr std::array<double, 2> kBandEdges{10.0, 20.0};  // 0-10, 10-20, >20 m

  explicit SegmentationScore(SegmentationRules rules = {}) : rules_(rules) {}

  // One frame. `point_instance[i]` is the object id of original point i (0: none);
  // `cluster_of_point[i]` the cluster holding it (-1: none); `cluster_sizes[c]` the number of
  // points of cluster c. Returns the outcome of every person, in the order given.
  std::vector<HumanOutcome> add_frame(std::span<const std::int32_t> point_instance,
                                      std::span<const std::int32_t> cluster_of_point,
                                      std::span<const std::uint32_t> cluster_sizes,
                                      std::span<const HumanToScore> humans);

  // The cluster holding most of each person of the last frame (-1: missed), in its order.
  std::span<const std::int32_t> last_majority_clusters() const { return majority_; }

  const SegmentationCounts& total() const { return total_; }
  const SegmentationCounts& band(std::size_t i) const { return bands_[i]; }
  static std::size_t band_of(double range_m);

 private:
  SegmentationRules rules_;
  SegmentationCounts total_;
  std::array<SegmentationCounts, kBandEdges.size() + 1> bands_{};
  std::vector<std::uint64_t> pairs_;
  std::vector<std::int32_t> majority_;  // (human slot << 32 | cluster) per clustered human point
};

}  // namespace pnlidar::eval
