#pragma once

// Scan-to-map matching on the floor: corrects a drifting odometry pose by registering each scan
// against a map of the static structure built from earlier scans. The points in a height band
// (by default the structure above people's heads, which moves for nobody) are projected onto
// the floor; the map keeps one point per occupied cell, with the normal of the line its
// neighbours form. Each scan is fitted from the odometry's prediction for x, y and heading by
// Gauss-Newton: point to line along the map's normal where there is one, point to point where
// not. A table of every cell's nearest map point, rebuilt when the map grows or the robot has
// moved, makes each correspondence one lookup. PCL's point-to-point ICP was tried first: 20-60
// ms a scan and slow to converge along walls.
//
// The map is anchored at the first scan's pose and kept for the whole run, so a robot that
// comes back to a place it has seen is matched against what it saw there: the drift does not
// accumulate over loops as odometry's does.
//
// Framework-free: points in, a pose out (Eigen in the .cpp).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "pnlidar/geometry/pose2.h"

namespace pnlidar::localization {

using geometry::Pose2;
using geometry::between;
using geometry::compose;
using geometry::distance;
using geometry::turn;
using geometry::wrap_angle;

struct MatchRules {
  double min_z = 1.2;                // m, sensor frame: lowest point used (above people's heads)
  double max_z = 1e9;                // m, sensor frame: highest point used
  double min_range = 1.0;            // m: nearer points (the robot itself) are not used
  double max_range = 40.0;           // m: farther points are too sparse to match
  double cell = 0.1;                 // m: the map's grid, and one scan point per cell
  double max_correspondence = 0.5;   // m: a scan point farther than this from the map does not pull
  double inlier_distance = 0.15;     // m: a point this near the map after the match fits it
  int max_iterations = 20;
  double min_inlier_share = 0.3;     // of the scan's points that fit the map after the match
  std::size_t min_points = 50;       // fewer usable points: the scan is not matched
  double max_correction = 0.5;       // m: a match this far from the prediction is refused
  double max_turn_correction = 0.1;  // rad: likewise for the heading
  double keyframe_distance = 0.5;    // m driven since the last scan added to the map
  double keyframe_turn = 0.1;        // rad turned since then
  std::size_t max_map_points = 2000000;  // occupied cells

  // The first rule broken, or none.
  std::optional<std::string> problem() const;
};

// One scan's points: `count` points of `stride` bytes each, x, y, z the first three floats.
struct PointsView {
  const float* xyz = nullptr;
  std::size_t count = 0;
  std::size_t stride = 3 * sizeof(float);
  const float* at(std::size_t i) const {
    return reinterpret_cast<const float*>(reinterpret_cast<const char*>(xyz) + i * stride);
  }
};

enum class MatchOutcome : std::uint8_t {
  First,       // the first scan: the map begins at the odometry pose
  Matched,     // registered against the map
  TooFew,      // too few usable points: the prediction is kept
  NoFit,       // too few points fit the map after the match: the prediction is kept
  TooFar,      // the match moved the prediction beyond max_correction: the prediction is kept
};
const char* to_string(MatchOutcome o);

struct MatchResult {
  Pose2 pose;                  // the corrected pose in the map frame
  MatchOutcome outcome = MatchOutcome::First;
  double inlier_share = 0;     // after the match
  std::size_t points_used = 0; // after the band, one per cell
  bool keyframe = false;       // the scan joined the map
};

struct MatchCounters {
  std::uint64_t scans = 0, matched = 0, too_few = 0, no_fit = 0, too_far = 0, keyframes = 0, fields = 0;
  double correction_sum = 0;   // m, |match - prediction| summed over matched scans
  double correction_max = 0;
};

class ScanMatcher {
 public:
  explicit ScanMatcher(MatchRules rules);
  ~ScanMatcher();
  ScanMatcher(ScanMatcher&&) noexcept;
  ScanMatcher& operator=(ScanMatcher&&) noexcept;

  // One scan with its odometry pose (any frame that drifts slowly). The prediction is the last
  // corrected pose moved by the odometry's motion since the last scan.
  MatchResult correct(const PointsView& scan, const Pose2& odometry);
  void reset();

  std::size_t map_points() const;
  const MatchCounters& counters() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace pnlidar::localization
