#include "round_schedule.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace pnlidar::learning {

void RoundSchedule::arrived(std::int8_t label) {
  if (collecting()) ++arrived_[label > 0 ? 1 : 0];
}

RoundSchedule RoundSchedule::resumed(const RoundRules& rules, std::uint64_t positives, std::uint64_t negatives,
                                     std::uint64_t rounds_done, std::uint64_t used_per_class) {
  if (used_per_class > std::min(positives, negatives))
    throw std::invalid_argument("the last round used " + std::to_string(used_per_class) +
                                " samples of each class, but only " + std::to_string(positives) + " positives and " +
                                std::to_string(negatives) + " negatives arrived");
  if ((rounds_done == 0) != (used_per_class == 0))
    throw std::invalid_argument(std::to_string(rounds_done) + " rounds given out cannot have used " +
                                std::to_string(used_per_class) + " samples of each class");
  RoundSchedule s(rules);
  s.arrived_[1] = positives;
  s.arrived_[0] = negatives;
  s.next_round_ = rounds_done;
  s.used_ = used_per_class;
  return s;
}

std::optional<Round> RoundSchedule::next() {
  if (!collecting()) return std::nullopt;
  const bool first = next_round_ == 0;
  const std::uint64_t want_pos = first ? rules_.initial_positives : rules_.round_positives;
  const std::uint64_t want_neg = first ? rules_.initial_negatives : rules_.round_negatives;
  // New since the last round: everything not yet in a set, the waiting surplus included.
  if (arrived_[1] - used_ < want_pos || arrived_[0] - used_ < want_neg) return std::nullopt;
  const std::uint64_t used_before = used_;
  used_ = std::min(arrived_[0], arrived_[1]);
  // Round 0 takes every labelled sample there is (a seed file may hold thousands).
  if (rules_.grow_by_quota && !first) used_ = std::min(used_, used_before + std::max(want_pos, want_neg));
  return Round{next_round_++, used_};
}

void balanced_rows(std::span<const std::int8_t> labels, std::uint64_t per_class, std::vector<std::uint32_t>& out) {
  out.clear();
  std::uint64_t taken[2] = {0, 0};
  for (std::size_t k = 0; k < labels.size(); ++k) {
    std::uint64_t& n = taken[labels[k] > 0 ? 1 : 0];
    if (n < per_class) ++n, out.push_back(std::uint32_t(k));
  }
}

}  // namespace pnlidar::learning
