#pragma once

// The fixed held-out frames on which every round's model is scored (paper Sec. 7.3.1,
// Fig. 15): their clusters' boxes and feature rows and their truth boxes are kept, and each new
// model predicts every row again and is scored with eval.classification's rules.
// Framework-free: the model is a function from rows to P(human).

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "pnlidar/scoring/classification_score.h"

namespace pnlidar::eval {

class HeldOutSet {
 public:
  explicit HeldOutSet(MatchRules rules);

  // Stores one frame: its candidates (box and range; their score and decision are ignored),
  // their feature rows (candidates.size() x dimension values, row-major) and its truth boxes.
  // Throws std::invalid_argument when the sizes disagree or the dimension changes.
  void add_frame(std::span<const Candidate> candidates, std::span<const float> rows, std::uint32_t dimension,
                 std::span<const TruthBox> truths);

  std::uint64_t frames() const { return census_.frames(); }
  std::uint64_t candidates() const { return census_.candidates(); }
  std::uint32_t dimension() const { return dimension_; }
  // What the set holds whatever the model: `humans` (the scored humans), `fn_unclustered`.
  const DecisionCounts& census() const { return census_.counts(); }
  std::uint64_t ignored_objects() const { return census_.ignored_truths(); }

  // P(human) of each of rows.size() / dimension rows into `out`.
  using Predict = std::function<void(std::span<const float> rows, std::span<float> out)>;
  struct Score {
    DecisionCounts counts;       // at `threshold`: called human when P(human) > threshold
    PrCurve curve;               // over every scored candidate; curve.ap
    std::uint64_t unscored = 0;  // candidates the model gave NaN
  };
  // Predicts every stored row in one call and scores the frames.
  Score score(const Predict& predict, float threshold);

  void clear();

 private:
  MatchRules rules_;
  ClassificationScore census_, scorer_;
  std::uint32_t dimension_ = 0;
  std::vector<Candidate> candidates_;  // every frame's, one after another; scores are rewritten
  std::vector<std::size_t> candidate_offsets_{0};
  std::vector<TruthBox> truths_;
  std::vector<std::size_t> truth_offsets_{0};
  std::vector<float> rows_;
  std::vector<float> probability_;  // scratch of score()
};

}  // namespace pnlidar::eval
