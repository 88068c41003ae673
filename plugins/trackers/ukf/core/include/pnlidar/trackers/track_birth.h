#pragma once

// Track initialisation from observations no track took (the authors' seq_size / seq_time
// idea, counted in frames): each unmatched observation extends a candidate sequence, or
// starts one. A candidate becomes a track once it holds `hits` observations, each at most
// `max_gap` frames after the previous one and consistent with it under a static model: the
// squared Mahalanobis distance between the two, with both observations' noise in world
// coordinates (C1 + C2), within the association gate. Candidates left without an
// observation for more than `max_gap` frames are dropped.

#include <cstdint>
#include <span>
#include <vector>

#include "pnlidar/trackers/association.h"
#include "pnlidar/trackers/observation_model.h"

namespace pnlidar::tracking {

struct BirthRules {
  int hits = 4;           // observations needed
  int max_gap = 3;        // frames allowed between successive observations (1: consecutive)
  double gate = 9.21;     // on the squared Mahalanobis distance
};

// A candidate that has just become a track.
struct Birth {
  State x = State::Zero();  // position of the last observation, velocity from first to last
  std::int32_t cluster = -1;
  std::uint32_t hits = 0;
};

class TrackBirth {
 public:
  // `frame` counts the tracker's accepted frames. `unmatched` indexes into `observations`.
  // Appends the candidates that reached the rule to `born`, and forgets them.
  void step(std::uint64_t frame, double stamp, std::span<const Observation> observations,
            std::span<const int> unmatched, const ObservationModel& model, const SensorPose2& pose,
            const BirthRules& rules, AssociationKind association, assignment::AssignmentSolver& solver,
            std::vector<Birth>& born);
  void clear() { candidates_.clear(); }
  std::size_t candidates() const { return candidates_.size(); }

 private:
  struct Candidate {
    double first_stamp = 0, first_x = 0, first_y = 0;
    double last_stamp = 0, last_x = 0, last_y = 0;
    Eigen::Matrix2d last_cov = Eigen::Matrix2d::Identity();  // world x/y noise of the last observation
    std::uint64_t last_frame = 0;
    std::int32_t last_cluster = -1;
    std::uint32_t count = 0;
  };
  static Birth birth_of(const Candidate& c);

  std::vector<Candidate> candidates_;
  std::vector<Candidate> kept_;
  std::vector<double> cost_;
  std::vector<int> assignment_;
  std::vector<Eigen::Matrix2d> obs_cov_;
  std::vector<char> extended_;
};

}  // namespace pnlidar::tracking
