#pragma once

// Which tracks are people: the classifier's verdicts on the clusters that updated a track,
// accumulated over the track's life as log-odds (the trajectory probability of Yan, Dondrup,
// Duckett & Bellotto, IROS 2018), with hysteresis so that one doubtful scan neither makes nor
// unmakes a person. Framework-free.
//
// Each vote adds logit(p) = ln(p / (1 - p)) of the cluster's P(human), p clamped to
// [probability_floor, 1 - probability_floor] so one overconfident scan weighs at most
// logit(1 - floor). The sum L is clamped to [-max_evidence, max_evidence], so a track that was
// a person for minutes can still be given up within a few scans when it turns out not to be
// one (and the reverse). A track becomes a person when L >= confirm after at least min_votes
// votes, and stops being one only when L < release (release < confirm).

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace pnlidar::tracking {

struct PersonRules {
  double confirm = 4.0;             // log-odds to become a person
  double release = 0.0;             // log-odds below which a person is given up
  std::uint32_t min_votes = 3;      // votes before a track can become a person
  double max_evidence = 10.0;       // |L| is clamped to this
  double probability_floor = 0.01;  // P(human) is clamped to [floor, 1 - floor]

  struct Problem {
    std::string field, message;  // field: the stage parameter it is about
  };
  std::vector<Problem> problems() const;
};

struct PersonState {
  double log_odds = 0;      // L: 0 before any vote (P = 0.5)
  std::uint32_t votes = 0;
  bool person = false;      // now
  bool ever_person = false;  // at some frame of its life
};

class PersonEvidence {
 public:
  // Throws std::invalid_argument listing rules.problems() when there are any.
  explicit PersonEvidence(PersonRules rules);

  // One classifier verdict on a cluster that updated track `id`. A NaN probability (no model
  // yet) is no vote. Returns whether it counted.
  bool vote(std::int64_t id, double probability);
  // The track's state; a track never voted on is not a person.
  PersonState state(std::int64_t id) const;
  bool is_person(std::int64_t id) const { return state(id).person; }
  // The track ended: its evidence goes.
  void forget(std::int64_t id) { tracks_.erase(id); }
  // A new sequence: every track goes.
  void reset() { tracks_.clear(); }
  std::size_t size() const { return tracks_.size(); }
  const PersonRules& rules() const { return rules_; }

 private:
  PersonRules rules_;
  std::unordered_map<std::int64_t, PersonState> tracks_;
};

}  // namespace pnlidar::tracking
