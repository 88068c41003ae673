#include "round_schedule.h"

#include <algorithm>

namespace pnlidar::learning {

void RoundSchedule::arrived(std::int8_t label) {
  if (collecting()) ++arrived_[label > 0 ? 1 : 0];
}

std::optional<Round> RoundSchedule::next() {
  if (!collecting()) return std::nullopt;
  const bool first = next_round_ == 0;
  const std::uint64_t want_pos = first ? rules_.initial_positives : rules_.round_positives;
  const std::uint64_t want_neg = first ? rules_.initial_negatives : rules_.round_negatives;
  // New since the last round: everything not yet in a set, the waiting surplus included.
  if (arrived_[1] - used_ < want_pos || arrived_[0] - used_ < want_neg) return std::nullopt;
  used_ = std::min(arrived_[0], arrived_[1]);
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
