#pragma once

// CLEAR MOT scores of a multi-object tracker against ground truth (Bernardin & Stiefelhagen,
// "Evaluating multiple object tracking performance: the CLEAR MOT metrics", 2008), with the
// trajectory-level counts of Li, Huang & Nevatia (2009): mostly tracked / lost, fragments.
// Framework-free: objects and hypotheses are ids with floor positions in one common frame.

#include <cstdint>
#include <limits>
#include <span>
#include <unordered_map>
#include <utility>
#include <vector>

#include "pnlidar/assignment/assignment.h"

namespace pnlidar::eval {

struct ClearMotRules {
  double max_distance = 0.5;    // metres: an object and a hypothesis farther apart never match
  double mostly_tracked = 0.8;  // share of its frames a trajectory must be matched in (>=)
  double mostly_lost = 0.2;     // share at or below which it is mostly lost (<=)
  // Hypotheses left unmatched but within max_distance of a "don't care" object (one not
  // scored this frame, e.g. hidden) are excused rather than counted as false positives.
  bool excuse_near_unscored = true;
};

struct TruthObject {
  std::int64_t id = 0;  // stable over the sequence
  double x = 0, y = 0;
  bool scored = true;   // false: a "don't care" object, never a miss, never matched
};

struct Hypothesis {
  std::int64_t id = 0;  // the track's id
  double x = 0, y = 0;
};

struct MotMatch {
  std::size_t object = 0, hypothesis = 0;  // indices into the frame's inputs
  double distance = 0;                     // metres
  bool id_switch = false;
};

struct MotCounts {
  std::uint64_t objects = 0;  // scored ground-truth objects (the "GT" of MOTA)
  std::uint64_t matches = 0, false_positives = 0, misses = 0, id_switches = 0, fragmentations = 0;
  std::uint64_t excused = 0;  // hypotheses near a don't-care object
  double distance_sum = 0;    // metres, over the matches
  void add(const MotCounts& o);
};

struct MotSummary {
  MotCounts counts;
  std::uint64_t frames = 0;
  std::uint64_t trajectories = 0;  // distinct scored objects (per sequence)
  std::uint64_t mostly_tracked = 0, partially_tracked = 0, mostly_lost = 0;
  // 1 - (FN + FP + IDSW) / GT; NaN without any scored object.
  double mota() const;
  // Mean distance of the matched pairs in metres; NaN without any match.
  double motp() const;
};

class ClearMot {
 public:
  explicit ClearMot(ClearMotRules rules = {});

  // Scores one frame. Throws std::invalid_argument when two scored objects, or two
  // hypotheses, share an id. The matches of the frame are then in matches().
  MotCounts add_frame(std::span<const TruthObject> objects, std::span<const Hypothesis> hypotheses);
  const std::vector<MotMatch>& matches() const { return matches_; }

  // A new sequence starts: trajectories so far are closed (their mostly-tracked class is
  // fixed) and correspondences forgotten, so ids may be reused. Totals are kept.
  void end_sequence();

  MotSummary summary() const;

 private:
  struct Trajectory {
    std::uint64_t scored_frames = 0, matched_frames = 0;
    std::int64_t last_track = 0;  // the hypothesis it was last matched to
    bool ever_matched = false;
    std::uint64_t last_matched_frame = 0;  // frame index in the sequence
    bool interrupted = false;  // unmatched since it was last matched
  };
  static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

  void check_unique_ids(std::span<const TruthObject> objects, std::span<const Hypothesis> hypotheses);
  std::size_t hypothesis_with_id(std::int64_t id) const;
  // Optimal matching, within max_distance, of the objects in `rows` to the still free
  // hypotheses: first as many pairs as possible, then the least total distance.
  void match_optimally(std::span<const TruthObject> objects, std::span<const Hypothesis> hypotheses,
                       const std::vector<std::size_t>& rows, std::vector<std::pair<std::size_t, std::size_t>>& pairs);
  void classify(const Trajectory& t, MotSummary& s) const;

  ClearMotRules rules_;
  MotCounts totals_;
  std::uint64_t frames_ = 0, sequence_frames_ = 0;
  std::unordered_map<std::int64_t, Trajectory> trajectories_;  // this sequence's, by object id
  MotSummary closed_;  // trajectory classes of the sequences already ended

  // Per frame, reused.
  std::vector<MotMatch> matches_;
  std::vector<std::size_t> object_hypothesis_, free_rows_, free_cols_;
  std::vector<char> hypothesis_taken_;
  std::vector<std::pair<std::int64_t, std::size_t>> hypothesis_ids_, object_ids_;  // sorted (id, index)
  std::vector<std::pair<std::size_t, std::size_t>> pairs_;
  std::vector<double> cost_;
  std::vector<int> col_of_row_;
  assignment::AssignmentSolver assignment_;
};

}  // namespace pnlidar::eval
