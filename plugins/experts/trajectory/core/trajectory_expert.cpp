#include "trajectory_expert.h"

#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <string>
#include <utility>

namespace pnlidar::trajectory_experts {

TrajectoryExpert::TrajectoryExpert(Rules rules, std::size_t max_entries, SampleLimits limits)
    : rules_(std::move(rules)), max_entries_(max_entries), limits_(limits) {
  if (max_entries_ < 2) throw std::invalid_argument("max_entries must be at least 2");
  if (!(limits_.min_interval >= 0)) throw std::invalid_argument("min_sample_interval must be >= 0");
  const auto problem = std::visit([](const auto& r) { return r.problem(); }, rules_);
  if (problem) throw std::invalid_argument(*problem);
}

void TrajectoryExpert::begin_frame(std::uint32_t dimension) {
  ++frame_;
  dimension_ = dimension;
  samples_.clear();
  sample_rows_.clear();
}

void TrajectoryExpert::track(std::int64_t id, const TrackEntry* entry, std::span<const float> row, bool ended) {
  auto it = tracks_.find(id);
  if (it == tracks_.end()) {
    if (!entry) return;  // nothing to remember yet
    it = tracks_.emplace(id, Track{}).first;
    Track& t = it->second;
    if (!spare_rings_.empty()) {
      t.ring = std::move(spare_rings_.back());
      spare_rings_.pop_back();
    }
    t.ring.clear(max_entries_, dimension_);
    ++counters_.tracks;
  }
  Track& t = it->second;
  t.seen_frame = frame_;
  t.ended = t.ended || ended;
  if (!entry || (!t.ring.empty() && entry->sequence <= t.ring.back().sequence)) return;
  if (row.size() != t.ring.dimension())
    throw std::invalid_argument("track " + std::to_string(id) + ": a feature row of " + std::to_string(row.size()) +
                                " values, but the track's rows have " + std::to_string(t.ring.dimension()));
  TrackEntry e = *entry;
  e.emitted = false;
  if (t.ring.push(e, row)) ++counters_.dropped_entries;
  t.life.add(e);
  t.ever_human = t.ever_human || e.human;
  t.added = true;
}

void TrajectoryExpert::end_frame() {
  for (auto it = tracks_.begin(); it != tracks_.end();) {
    Track& t = it->second;
    // A verdict depends only on the entries, so it can change only when one was added.
    if (t.added) judge(it->first, t);
    t.added = false;
    if (t.ended || t.seen_frame != frame_) {
      spare_rings_.push_back(std::move(t.ring));
      it = tracks_.erase(it);  // erase returns the next element: none is skipped
    } else {
      ++it;
    }
  }
}

void TrajectoryExpert::judge(std::int64_t id, Track& t) {
  Verdict v = std::visit(
      [&](const auto& r) {
        if constexpr (std::is_same_v<std::decay_t<decltype(r)>, PositiveRules>) {
          return judge_positive(t.ring, t.ever_human, r);
        } else {
          Verdict n = judge_negative(t.ring, r);
          if (n.judged) n.failures |= still_since_birth_failures(t.life, r);
          n.accepted = n.judged && n.failures == 0;
          return n;
        }
      },
      rules_);
  if (const auto* p = std::get_if<PositiveRules>(&rules_); p && v.judged) {
    if (p->max_height_change > 0 || p->escort_distance > 0) median_height_ = median_height(t.ring);
    if (p->max_width_ratio > 0 || p->max_median_width > 0) median_width_ = median_width(t.ring);
    if (v.accepted) check_whole_track(id, t, *p, v);
  }
  t.accepted_now = v.accepted;
  if (!v.judged) return;
  if (!v.accepted)
    t.accepted_since = -1;
  else if (t.accepted_since < 0)
    t.accepted_since = t.ring[v.stats.first].stamp;
  ++counters_.judgements;
  if (!t.judged) ++counters_.trajectories_judged;
  t.judged = true;
  counters_.failed_path += (v.failures & kPath) != 0;
  counters_.failed_speed += (v.failures & kSpeed) != 0;
  counters_.failed_variance += (v.failures & kVariance) != 0;
  counters_.failed_spread += (v.failures & kSpread) != 0;
  counters_.failed_never_human += (v.failures & kNeverHuman) != 0;
  counters_.failed_moved_since_birth += (v.failures & kMovedSinceBirth) != 0;
  counters_.failed_too_young += (v.failures & kTooYoung) != 0;
  counters_.failed_grown_since_birth += (v.failures & kGrewSinceBirth) != 0;
  counters_.failed_escorted += (v.failures & kEscorted) != 0;
  counters_.failed_too_wide += (v.failures & kTooWide) != 0;
  if (!v.accepted) {
    carry(id, t);
    return;
  }
  ++counters_.accepted_judgements;
  if (!t.accepted_once) ++counters_.trajectories_accepted;
  t.accepted_once = true;
  t.last_accepted = t.ring.back().stamp;
  const std::size_t end = v.stats.first + v.stats.entries;
  for (std::size_t i = v.stats.first; i < end; ++i)
    if (!offer(id, t, i)) break;
}

void TrajectoryExpert::check_whole_track(std::int64_t id, Track& t, const PositiveRules& rules, Verdict& v) {
  t.escorted = t.escorted || escorted(id, t, rules);
  if (t.escorted) v.failures |= kEscorted;
  if (rules.max_median_width > 0 && median_width_ > rules.max_median_width) v.failures |= kTooWide;
  v.accepted = v.failures == 0;
}

bool TrajectoryExpert::escorted(std::int64_t id, const Track& t, const PositiveRules& rules) const {
  if (rules.escort_distance <= 0 || t.ring.empty()) return false;
  const TrackEntry& last = t.ring.back();
  const double since = last.stamp - rules.min_duration;
  for (const auto& [other_id, other] : tracks_) {
    if (other_id == id || other.ring.empty()) continue;
    const TrackEntry& near = other.ring.back();
    if (std::hypot(near.x - last.x, near.y - last.y) > rules.escort_distance) continue;
    if (median_height(other.ring) < median_height_ + rules.escort_height) continue;
    if (keeps_beside(t.ring, since, other.ring, rules.escort_distance)) return true;
  }
  return false;
}

bool TrajectoryExpert::offer(std::int64_t id, Track& t, std::size_t i) {
  if (limits_.max_track_samples != 0 && t.samples >= limits_.max_track_samples) return false;
  const TrackEntry& e = t.ring[i];
  // A microsecond of slack: stamps of a 10 Hz scan are sums of 0.1 s and carry rounding.
  if (limits_.min_interval > 0 && t.samples > 0 && !e.emitted && e.stamp + 1e-6 < t.last_sample_stamp + limits_.min_interval) {
    ++counters_.spaced_out;
    return true;
  }
  const bool take = std::visit(
      [&](const auto& r) {
        if constexpr (std::is_same_v<std::decay_t<decltype(r)>, PositiveRules>) {
          if (!positive_sample(e, r)) return false;
          if (!consistent_height(e, median_height_, r)) {
            ++counters_.inconsistent_height;
            return false;
          }
          if (!consistent_width(e, median_width_, r)) {
            ++counters_.inconsistent_width;
            return false;
          }
        } else {
          if (!negative_sample(e, r)) return false;
        }
        if (e.held_back) return false;
        if (!contradicted(e, r)) return true;
        t.ring[i].held_back = true;  // its probability will not change: count it once
        ++counters_.contradicted;
        return false;
      },
      rules_);
  if (take) emit(id, t, i);
  return true;
}

void TrajectoryExpert::carry(std::int64_t id, Track& t) {
  const auto* rules = std::get_if<PositiveRules>(&rules_);
  if (!rules || rules->carry_time <= 0 || t.last_accepted < 0 || t.escorted) return;
  if (t.ring.back().stamp - t.last_accepted > rules->carry_time + 1e-6) return;
  const std::uint64_t before = counters_.samples;
  offer(id, t, t.ring.size() - 1);
  counters_.carried += counters_.samples - before;
}

void TrajectoryExpert::emit(std::int64_t id, Track& t, std::size_t i) {
  TrackEntry& e = t.ring[i];
  e.emitted = true;
  ++t.samples;
  t.last_sample_stamp = e.stamp;
  samples_.push_back({id, e.sequence, e.cluster, evidence_of(t)});
  const auto row = t.ring.row(i);
  sample_rows_.insert(sample_rows_.end(), row.begin(), row.end());
  ++counters_.samples;
}

bool TrajectoryExpert::accepted_now(std::int64_t id) const {
  const auto it = tracks_.find(id);
  return it != tracks_.end() && it->second.accepted_now;
}

double TrajectoryExpert::evidence_of(const Track& t) const {
  if (t.ring.empty()) return 0;
  if (const auto* n = std::get_if<NegativeRules>(&rules_))
    return still_so_far(t.life, *n) ? t.life.observed() : 0;
  return t.accepted_since < 0 ? 0 : t.ring.back().stamp - t.accepted_since;
}

double TrajectoryExpert::evidence(std::int64_t id) const {
  const auto it = tracks_.find(id);
  return it == tracks_.end() ? 0 : evidence_of(it->second);
}

void TrajectoryExpert::reset() {
  for (auto& [id, t] : tracks_) spare_rings_.push_back(std::move(t.ring));
  tracks_.clear();
  samples_.clear();
  sample_rows_.clear();
}

}  // namespace pnlidar::trajectory_experts
