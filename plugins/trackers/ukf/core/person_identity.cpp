#include "person_identity.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pnlidar::tracking {

std::vector<RelinkRules::Problem> RelinkRules::problems() const {
  std::vector<Problem> out;
  if (!(max_gap >= 0)) out.push_back({"person_relink_seconds", "must be >= 0"});
  if (!(max_distance > 0)) out.push_back({"person_relink_distance", "must be > 0"});
  if (!(max_speed >= 0)) out.push_back({"person_relink_speed", "must be >= 0"});
  if (!(spread >= 0)) out.push_back({"person_relink_spread", "must be >= 0"});
  return out;
}

PersonIdentities::PersonIdentities(RelinkRules rules) : rules_(rules) {
  const auto p = rules_.problems();
  if (!p.empty()) throw std::invalid_argument(p.front().field + ": " + p.front().message);
}

// Whether a person last seen at `lost` can be the one now at `now`, and how far off it is.
bool PersonIdentities::predicts(const LastSeen& lost, const LastSeen& now, double& distance) const {
  const double dt = now.stamp - lost.stamp;
  if (dt < 0 || dt > rules_.max_gap) return false;
  const double speed = std::hypot(lost.vx, lost.vy);
  const double scale = speed > rules_.max_speed ? rules_.max_speed / speed : 1.0;
  // Scaled to the distance allowed now, so that candidates lost for different times compare.
  const double allowed = rules_.max_distance + rules_.spread * dt;
  distance = std::hypot(now.x - (lost.x + scale * lost.vx * dt), now.y - (lost.y + scale * lost.vy * dt)) / allowed;
  return distance <= 1.0;
}

std::int64_t PersonIdentities::identity(std::int64_t track, const LastSeen& seen, bool coasting) {
  if (auto it = identity_.find(track); it != identity_.end()) {
    it->second.seen = seen, it->second.coasting = coasting;
    return it->second.identity;
  }
  // Identities lost too long ago are gone for good.
  std::erase_if(lost_, [&](const Lost& l) { return seen.stamp - l.at.stamp > rules_.max_gap; });
  double best_distance = 1.0, d = 0;  // as a share of the distance allowed
  std::size_t best_lost = lost_.size();
  for (std::size_t k = 0; k < lost_.size(); ++k)
    if (predicts(lost_[k].at, seen, d) && d <= best_distance) best_lost = k, best_distance = d;
  std::int64_t best_live = -1;
  for (const auto& [other, live] : identity_)  // coasting persons, in a fixed order below
    if (live.coasting && predicts(live.seen, seen, d) && (d < best_distance || (d == best_distance && other < best_live)))
      best_live = other, best_distance = d, best_lost = lost_.size();
  std::int64_t id = track;
  if (best_live >= 0) {
    id = identity_[best_live].identity;
    superseded_.emplace(best_live, id);
    identity_.erase(best_live);
    ++relinked_;
  } else if (best_lost < lost_.size()) {
    id = lost_[best_lost].identity;
    lost_.erase(lost_.begin() + std::ptrdiff_t(best_lost));
    ++relinked_;
  }
  identity_.emplace(track, Live{id, seen, coasting});
  return id;
}

std::int64_t PersonIdentities::lost(std::int64_t track, const LastSeen& last_seen) {
  if (auto s = superseded_.find(track); s != superseded_.end()) {
    const std::int64_t id = s->second;
    superseded_.erase(s);
    return id;
  }
  const auto it = identity_.find(track);
  if (it == identity_.end()) return track;
  const std::int64_t id = it->second.identity;
  identity_.erase(it);
  if (rules_.max_gap > 0) lost_.push_back({id, last_seen});
  return id;
}

void PersonIdentities::reset() {
  identity_.clear();
  superseded_.clear();
  lost_.clear();
}

}  // namespace pnlidar::tracking
