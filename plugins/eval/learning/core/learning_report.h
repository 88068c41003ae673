#pragma once

// What eval.learning keeps per training round, and how it is written into metrics.json (the
// PR-curve files use eval.classification's pr_csv). Plain data and JSON; no stage code.

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "held_out_set.h"
#include "round_tally.h"

namespace pnlidar::eval {

// The round's model scored on the held-out frames.
struct ModelScore {
  HeldOutSet::Score score;
  std::uint64_t frames = 0;  // held-out frames it was scored on
  bool complete = true;      // false: scored at close on a test set that never completed
  double ms = 0;             // prediction and scoring time
};

// What the round's model says about itself.
struct ModelFacts {
  std::string family;
  std::uint64_t positives = 0, negatives = 0;  // rows it was trained on (after balancing)
};

// The round's training set (learning.batch): every sample collected so far.
struct TrainingFacts {
  std::uint64_t positives = 0, negatives = 0, sequence = 0;
};

// The classifier's acceptance gate on the round's model (ModelVerdict).
struct GateFacts {
  bool accepted = true;
  std::string reason;
  double score_old = 0, score_new = 0;  // NaN: not scored
};

struct RoundRecord {
  RoundTally tally;
  std::optional<GateFacts> gate;
  std::optional<ModelScore> test;
  std::optional<ModelFacts> model;
  std::optional<TrainingFacts> training;
};

// One entry of "rounds" (round -1: the frames classified before any model).
// `corrections_only`: the recalls count only the samples that corrected the classifier.
nlohmann::json round_json(std::int64_t round, const RoundRecord& r, bool corrections_only);
// The first scored round against the last one the classifier used (a round its gate refused
// is not), as one flat block for sweeps and reports: initial_round, initial_ap, final_round,
// final_ap, gain (nulls before any round is scored).
nlohmann::json summary_json(const std::map<std::int64_t, RoundRecord>& rounds);
// The experts' rates and the eigenvalues of eq. (14) from a tally: for rounds and totals.
nlohmann::json stability_json(const RoundTally& t, bool corrections_only);

}  // namespace pnlidar::eval
