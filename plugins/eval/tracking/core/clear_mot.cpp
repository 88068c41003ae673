#include "clear_mot.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace pnlidar::eval {

namespace {

double distance(const TruthObject& o, const Hypothesis& h) { return std::hypot(o.x - h.x, o.y - h.y); }

}  // namespace

void MotCounts::add(const MotCounts& o) {
  objects += o.objects;
  matches += o.matches;
  false_positives += o.false_positives;
  misses += o.misses;
  id_switches += o.id_switches;
  fragmentations += o.fragmentations;
  excused += o.excused;
  distance_sum += o.distance_sum;
}

double MotSummary::mota() const {
  if (counts.objects == 0) return std::numeric_limits<double>::quiet_NaN();
  return 1.0 - double(counts.misses + counts.false_positives + counts.id_switches) / double(counts.objects);
}

double MotSummary::motp() const {
  if (counts.matches == 0) return std::numeric_limits<double>::quiet_NaN();
  return counts.distance_sum / double(counts.matches);
}

ClearMot::ClearMot(ClearMotRules rules) : rules_(rules) {
  if (!(rules_.max_distance > 0))
    throw std::invalid_argument("CLEAR MOT: max_distance must be > 0, got " + std::to_string(rules_.max_distance));
  if (!(rules_.mostly_lost >= 0 && rules_.mostly_lost < rules_.mostly_tracked && rules_.mostly_tracked <= 1))
    throw std::invalid_argument("CLEAR MOT: need 0 <= mostly_lost < mostly_tracked <= 1");
}

void ClearMot::check_unique_ids(std::span<const TruthObject> objects, std::span<const Hypothesis> hypotheses) {
  hypothesis_ids_.clear();
  for (std::size_t k = 0; k < hypotheses.size(); ++k) hypothesis_ids_.emplace_back(hypotheses[k].id, k);
  std::sort(hypothesis_ids_.begin(), hypothesis_ids_.end());
  for (std::size_t k = 1; k < hypothesis_ids_.size(); ++k)
    if (hypothesis_ids_[k].first == hypothesis_ids_[k - 1].first)
      throw std::invalid_argument("two tracks of one frame have the same id " +
                                  std::to_string(hypothesis_ids_[k].first));
  object_ids_.clear();
  for (std::size_t k = 0; k < objects.size(); ++k)
    if (objects[k].scored) object_ids_.emplace_back(objects[k].id, k);
  std::sort(object_ids_.begin(), object_ids_.end());
  for (std::size_t k = 1; k < object_ids_.size(); ++k)
    if (object_ids_[k].first == object_ids_[k - 1].first)
      throw std::invalid_argument("two scored ground-truth objects of one frame have the same id " +
                                  std::to_string(object_ids_[k].first));
}

std::size_t ClearMot::hypothesis_with_id(std::int64_t id) const {
  auto it = std::lower_bound(hypothesis_ids_.begin(), hypothesis_ids_.end(), std::pair<std::int64_t, std::size_t>{id, 0});
  return it != hypothesis_ids_.end() && it->first == id ? it->second : kNone;
}

void ClearMot::match_optimally(std::span<const TruthObject> objects, std::span<const Hypothesis> hypotheses,
                               const std::vector<std::size_t>& rows,
                               std::vector<std::pair<std::size_t, std::size_t>>& pairs) {
  pairs.clear();
  free_cols_.clear();
  for (std::size_t h = 0; h < hypotheses.size(); ++h)
    if (!hypothesis_taken_[h]) free_cols_.push_back(h);
  if (rows.empty() || free_cols_.empty()) return;
  // A pair beyond the threshold is forbidden (+inf). The solver then gives the most pairs
  // within the threshold, and among those the least total distance: CLEAR MOT's rule.
  const double T = rules_.max_distance;
  cost_.resize(rows.size() * free_cols_.size());
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < free_cols_.size(); ++c) {
      const double d = distance(objects[rows[r]], hypotheses[free_cols_[c]]);
      cost_[r * free_cols_.size() + c] = d <= T ? d : std::numeric_limits<double>::infinity();
    }
  assignment_.hungarian(cost_, rows.size(), free_cols_.size(), col_of_row_);
  for (std::size_t r = 0; r < rows.size(); ++r)
    if (col_of_row_[r] >= 0) pairs.emplace_back(rows[r], free_cols_[std::size_t(col_of_row_[r])]);
}

MotCounts ClearMot::add_frame(std::span<const TruthObject> objects, std::span<const Hypothesis> hypotheses) {
  check_unique_ids(objects, hypotheses);
  const double T = rules_.max_distance;
  MotCounts c;
  matches_.clear();
  object_hypothesis_.assign(objects.size(), kNone);
  hypothesis_taken_.assign(hypotheses.size(), 0);

  // 1. Last frame's correspondences stand while they are within the threshold.
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (!objects[i].scored) continue;
    ++c.objects;
    auto it = trajectories_.find(objects[i].id);
    if (it == trajectories_.end() || !it->second.ever_matched || it->second.last_matched_frame + 1 != sequence_frames_)
      continue;
    const std::size_t h = hypothesis_with_id(it->second.last_track);
    if (h == kNone || hypothesis_taken_[h] || distance(objects[i], hypotheses[h]) > T) continue;
    object_hypothesis_[i] = h;
    hypothesis_taken_[h] = 1;
  }

  // 2. The others, optimally.
  free_rows_.clear();
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (objects[i].scored && object_hypothesis_[i] == kNone) free_rows_.push_back(i);
  match_optimally(objects, hypotheses, free_rows_, pairs_);
  for (auto [i, h] : pairs_) {
    object_hypothesis_[i] = h;
    hypothesis_taken_[h] = 1;
  }

  // 3. Matches, misses, identity switches and fragments, object by object.
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (!objects[i].scored) continue;
    Trajectory& t = trajectories_[objects[i].id];
    ++t.scored_frames;
    const std::size_t h = object_hypothesis_[i];
    if (h == kNone) {
      ++c.misses;
      if (t.ever_matched) t.interrupted = true;
      continue;
    }
    MotMatch m{i, h, distance(objects[i], hypotheses[h]), t.ever_matched && t.last_track != hypotheses[h].id};
    c.id_switches += m.id_switch;
    if (t.interrupted) ++c.fragmentations, t.interrupted = false;
    t.ever_matched = true;
    t.last_track = hypotheses[h].id;
    t.last_matched_frame = sequence_frames_;
    ++t.matched_frames;
    ++c.matches;
    c.distance_sum += m.distance;
    matches_.push_back(m);
  }

  // 4. Hypotheses left over are false positives, unless they are on a don't-care object.
  if (rules_.excuse_near_unscored) {
    free_rows_.clear();
    for (std::size_t i = 0; i < objects.size(); ++i)
      if (!objects[i].scored) free_rows_.push_back(i);
    match_optimally(objects, hypotheses, free_rows_, pairs_);
    for (auto [i, h] : pairs_) hypothesis_taken_[h] = 1;
    c.excused = pairs_.size();
  }
  c.false_positives = std::uint64_t(std::count(hypothesis_taken_.begin(), hypothesis_taken_.end(), 0));

  ++sequence_frames_;
  ++frames_;
  totals_.add(c);
  return c;
}

void ClearMot::classify(const Trajectory& t, MotSummary& s) const {
  ++s.trajectories;
  const double share = double(t.matched_frames) / double(t.scored_frames);
  if (share >= rules_.mostly_tracked) ++s.mostly_tracked;
  else if (share <= rules_.mostly_lost) ++s.mostly_lost;
  else ++s.partially_tracked;
}

void ClearMot::end_sequence() {
  for (const auto& [id, t] : trajectories_) classify(t, closed_);
  trajectories_.clear();
  sequence_frames_ = 0;
}

MotSummary ClearMot::summary() const {
  MotSummary s = closed_;
  s.counts = totals_;
  s.frames = frames_;
  for (const auto& [id, t] : trajectories_) classify(t, s);
  return s;
}

}  // namespace pnlidar::eval
