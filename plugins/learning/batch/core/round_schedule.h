#pragma once

// When the online learner retrains, and on what (Algorithm 1 of Yan et al. 2020): round 0 when
// the initial quota of positives and negatives has arrived, then a round each time the round
// quota of new ones has. The training set of a round is balanced 1:1: each class gives as many
// samples as the scarcer class has (at most the quota more than the last round's, unless
// grow_by_quota is off), oldest first; the surplus is not dropped but waits, and counts as new
// for the next round. Framework-free.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace pnlidar::learning {

struct RoundRules {
  std::uint64_t initial_positives = 5, initial_negatives = 5;  // round 0
  std::uint64_t round_positives = 100, round_negatives = 100;  // each later round
  std::uint64_t max_rounds = 11;                               // round 0 + 10 retrains
  // True: a later round's set grows by at most its quota of each class (the paper's 5, 105,
  // ..., 1,005; the rest waits for later rounds). False: it takes everything arrived, balanced.
  bool grow_by_quota = true;
};

struct Round {
  std::uint64_t number = 0;
  std::uint64_t per_class = 0;  // positives = negatives in its set
};

class RoundSchedule {
 public:
  explicit RoundSchedule(const RoundRules& rules = {}) : rules_(rules) {}
  // Continues the schedule of an earlier run from what it recorded: `positives` and `negatives`
  // arrived, `rounds_done` rounds given out, the last of them with `used_per_class` of each class.
  // Throws std::invalid_argument when no schedule could have reached that state.
  static RoundSchedule resumed(const RoundRules& rules, std::uint64_t positives, std::uint64_t negatives,
                               std::uint64_t rounds_done, std::uint64_t used_per_class);

  // False once the last round was given out: nothing more is collected.
  bool collecting() const { return next_round_ < rules_.max_rounds; }
  // Counts one arrived sample (label > 0: positive). Ignored when no longer collecting.
  void arrived(std::int8_t label);
  // The next round, when its quota is met (at most one per call); nullopt otherwise.
  std::optional<Round> next();

  std::uint64_t arrived_positives() const { return arrived_[1]; }
  std::uint64_t arrived_negatives() const { return arrived_[0]; }
  // In the last round's set (0 before round 0).
  std::uint64_t used_per_class() const { return used_; }
  std::uint64_t rounds_done() const { return next_round_; }

 private:
  RoundRules rules_;
  std::uint64_t arrived_[2] = {0, 0};  // [negatives, positives]
  std::uint64_t used_ = 0;
  std::uint64_t next_round_ = 0;
};

// The rows of a balanced set: the first `per_class` positives and the first `per_class` negatives
// of `labels`, in arrival order. `out` is cleared first.
void balanced_rows(std::span<const std::int8_t> labels, std::uint64_t per_class, std::vector<std::uint32_t>& out);

// A round as the spread pick needs it: its set's size per class, and how many samples of each
// class had arrived when it was given out ([negatives, positives]).
struct RoundArrivals {
  std::uint64_t per_class = 0;
  std::uint64_t arrived[2] = {0, 0};
};

// The rows of the last of `rounds`' sets, each round adding to the one before: round 0 takes
// the first samples of each class; a later round takes its new samples of a class evenly spaced
// over those that arrived since the round before it, so that a class that comes in bursts (every
// cluster of a walk) is sampled across the round rather than from its first seconds. When fewer
// arrived in that window than the round needs (the scarcer class), it takes every one of them
// and then the oldest not yet taken. Rows come out in arrival order; `out` is cleared first.
void spread_rows(std::span<const std::int8_t> labels, std::span<const RoundArrivals> rounds,
                 std::vector<std::uint32_t>& out);

}  // namespace pnlidar::learning
