#pragma once

// Stable identities for the people output: a person whose track is lost (occluded, merged
// for a second with someone else's cluster) and picked up again by a new track keeps the
// identity it had, when the new person appears within `max_distance` of where the lost one
// would be by now (its last observed position moved on at its last velocity, capped at
// `max_speed`), at most `max_gap` seconds after it was last seen; the longer it has been
// lost, the less sure that position, so the distance allowed grows by `spread` a second. The lost one may have
// ended, or still be coasting unobserved: then it is superseded, and leaves the people
// output. Nearest first; each identity is taken at most once. Framework-free.

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace pnlidar::tracking {

struct RelinkRules {
  double max_gap = 0.0;       // s since the lost person was last observed; 0 (the default): never relink
  double max_distance = 1.0;  // m from where it would be now
  double max_speed = 2.0;     // m/s: its velocity is capped at this for the prediction
  double spread = 0.0;        // m/s: max_distance grows by this for each second it has been lost

  struct Problem {
    std::string field, message;
  };
  std::vector<Problem> problems() const;
};

// Where a person was last observed, in the world frame.
struct LastSeen {
  double stamp = 0, x = 0, y = 0, vx = 0, vy = 0;
};

class PersonIdentities {
 public:
  explicit PersonIdentities(RelinkRules rules);

  // The identity of live track `track`, a person now, last observed at `seen` (`coasting`:
  // not observed this frame): what it was given before, or else that of the nearest person
  // lost a moment ago (ended, or coasting) that it can be, or else its own id.
  std::int64_t identity(std::int64_t track, const LastSeen& seen, bool coasting);
  // True when a newer track took over this track's identity: it is no longer on the output.
  bool superseded(std::int64_t track) const { return superseded_.count(track) > 0; }
  // Track `track` ended; if it had an identity, that identity may pass on. Returns the
  // identity (its own id when it never had one).
  std::int64_t lost(std::int64_t track, const LastSeen& last_seen);
  void reset();
  std::uint64_t relinked() const { return relinked_; }

 private:
  struct Lost {
    std::int64_t identity;
    LastSeen at;
  };
  RelinkRules rules_;
  struct Live {
    std::int64_t identity;
    LastSeen seen;
    bool coasting;
  };
  bool predicts(const LastSeen& lost, const LastSeen& now, double& distance) const;
  std::unordered_map<std::int64_t, Live> identity_;             // live track -> identity
  std::unordered_map<std::int64_t, std::int64_t> superseded_;  // live track -> identity it gave away
  std::vector<Lost> lost_;
  std::uint64_t relinked_ = 0;
};

}  // namespace pnlidar::tracking
