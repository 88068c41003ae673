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

namespace {

// Takes `need` of the positions [0, available) of one class that are not taken yet: evenly
// spaced over [from, available) when enough are free there, else all of those and then the
// oldest free ones before `from`.
void pick_class(std::vector<char>& taken, std::uint64_t from, std::uint64_t available, std::uint64_t need) {
  std::vector<std::uint64_t> window;
  for (std::uint64_t k = from; k < available; ++k)
    if (!taken[k]) window.push_back(k);
  if (window.size() >= need) {
    const double stride = double(window.size()) / double(std::max<std::uint64_t>(need, 1));
    for (std::uint64_t i = 0; i < need; ++i) taken[window[std::size_t((double(i) + 0.5) * stride)]] = 1;
    return;
  }
  for (std::uint64_t k : window) taken[k] = 1;
  need -= window.size();
  for (std::uint64_t k = 0; k < from && need > 0; ++k)
    if (!taken[k]) taken[k] = 1, --need;
}

}  // namespace

void spread_rows(std::span<const std::int8_t> labels, std::span<const RoundArrivals> rounds,
                 std::vector<std::uint32_t>& out) {
  out.clear();
  std::vector<std::uint32_t> of_class[2];  // positions in `labels`, per class, in arrival order
  for (std::size_t k = 0; k < labels.size(); ++k) of_class[labels[k] > 0 ? 1 : 0].push_back(std::uint32_t(k));
  std::vector<char> taken[2] = {std::vector<char>(of_class[0].size(), 0), std::vector<char>(of_class[1].size(), 0)};
  std::uint64_t before = 0, from[2] = {0, 0};
  for (const RoundArrivals& r : rounds) {
    for (int c = 0; c < 2; ++c) {
      const std::uint64_t available = std::min<std::uint64_t>(r.arrived[c], of_class[c].size());
      const std::uint64_t need = r.per_class > before ? r.per_class - before : 0;
      pick_class(taken[c], std::min(from[c], available), available, std::min(need, available));
      from[c] = available;
    }
    before = std::max(before, r.per_class);
  }
  for (int c = 0; c < 2; ++c)
    for (std::size_t i = 0; i < of_class[c].size(); ++i)
      if (taken[c][i]) out.push_back(of_class[c][i]);
  std::sort(out.begin(), out.end());
}

}  // namespace pnlidar::learning
