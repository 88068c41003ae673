#pragma once

// How many points the sensor puts on each person, by range: the sparsity that adaptive
// clustering exists for (the paper's Fig. 4). Framework-free.

#include <array>
#include <cstdint>
#include <limits>

namespace pnlidar::eval {

struct RangeBandStats {
  std::uint64_t observations = 0;  // person-frames with at least one point
  double points_sum = 0;
  std::uint32_t points_min = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t points_max = 0;
  double mean_points() const { return observations ? points_sum / double(observations) : 0.0; }
};

class TruthStats {
 public:
  // Range bands: [0, 10), [10, 20), [20, inf) metres, as in the segmentation experiment.
  static constexpr std::array<double, 2> kBandEdges{10.0, 20.0};

  void add_frame(std::size_t cloud_points) {
    ++frames_;
    points_sum_ += double(cloud_points);
  }
  void add_person(double range_m, std::uint32_t points) {
    if (points == 0) return;
    ++people_seen_;
    RangeBandStats& b = bands_[band_of(range_m)];
    ++b.observations;
    b.points_sum += points;
    if (points < b.points_min) b.points_min = points;
    if (points > b.points_max) b.points_max = points;
  }

  static std::size_t band_of(double range_m) {
    std::size_t i = 0;
    while (i < kBandEdges.size() && range_m >= kBandEdges[i]) ++i;
    return i;
  }
  std::uint64_t frames() const { return frames_; }
  double mean_points_per_frame() const { return frames_ ? points_sum_ / double(frames_) : 0.0; }
  double mean_people_per_frame() const { return frames_ ? double(people_seen_) / double(frames_) : 0.0; }
  const RangeBandStats& band(std::size_t i) const { return bands_[i]; }

 private:
  std::uint64_t frames_ = 0, people_seen_ = 0;
  double points_sum_ = 0;
  std::array<RangeBandStats, kBandEdges.size() + 1> bands_{};
};

}  // namespace pnlidar::eval
