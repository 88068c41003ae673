#include "held_out_set.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace pnlidar::eval {

HeldOutSet::HeldOutSet(MatchRules rules) : rules_(rules), census_(rules), scorer_(std::move(rules)) {}

void HeldOutSet::add_frame(std::span<const Candidate> candidates, std::span<const float> rows, std::uint32_t dimension,
                           std::span<const TruthBox> truths) {
  if (rows.size() != candidates.size() * std::size_t(dimension))
    throw std::invalid_argument(std::to_string(candidates.size()) + " candidates but " + std::to_string(rows.size()) +
                                " feature values of dimension " + std::to_string(dimension));
  if (!candidates.empty()) {
    if (dimension == 0) throw std::invalid_argument("feature rows of dimension 0");
    if (dimension_ != 0 && dimension != dimension_)
      throw std::invalid_argument("feature rows of dimension " + std::to_string(dimension) +
                                  " after frames of dimension " + std::to_string(dimension_));
    dimension_ = dimension;
  }
  const std::size_t first = candidates_.size();
  candidates_.insert(candidates_.end(), candidates.begin(), candidates.end());
  for (std::size_t k = first; k < candidates_.size(); ++k)
    candidates_[k].score = std::numeric_limits<float>::quiet_NaN();
  candidate_offsets_.push_back(candidates_.size());
  truths_.insert(truths_.end(), truths.begin(), truths.end());
  truth_offsets_.push_back(truths_.size());
  rows_.insert(rows_.end(), rows.begin(), rows.end());
  // Unscored candidates still show which humans a cluster reached: the census needs no model.
  census_.add_frame(std::span<const Candidate>(candidates_).subspan(first), truths);
}

HeldOutSet::Score HeldOutSet::score(const Predict& predict, float threshold) {
  probability_.assign(candidates_.size(), std::numeric_limits<float>::quiet_NaN());
  if (!candidates_.empty()) predict(rows_, probability_);
  for (std::size_t k = 0; k < candidates_.size(); ++k) {
    candidates_[k].score = probability_[k];
    candidates_[k].positive = probability_[k] > threshold;
  }
  scorer_.reset();
  const std::span<const Candidate> all(candidates_);
  const std::span<const TruthBox> truths(truths_);
  for (std::size_t f = 0; f + 1 < candidate_offsets_.size(); ++f)
    scorer_.add_frame(all.subspan(candidate_offsets_[f], candidate_offsets_[f + 1] - candidate_offsets_[f]),
                      truths.subspan(truth_offsets_[f], truth_offsets_[f + 1] - truth_offsets_[f]));
  return {scorer_.counts(), scorer_.curve(), scorer_.unscored()};
}

void HeldOutSet::clear() {
  census_.reset();
  scorer_.reset();
  dimension_ = 0;
  candidates_.clear();
  candidate_offsets_.assign(1, 0);
  truths_.clear();
  truth_offsets_.assign(1, 0);
  rows_.clear();
}

}  // namespace pnlidar::eval
