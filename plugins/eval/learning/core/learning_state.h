#pragma once

// eval.learning's rounds on disk, so that a run killed and resumed (`run --resume`) still reports
// every round of the whole run: <output>/<stage>_state.json, rewritten (atomically) as the run
// goes, holds each round's counts, training and model facts and gate decision, and the last
// frame they include. The held-out scores are not kept: they are scored again, on the held-out
// frames of the resumed run, from the models the classifier saved. Plain data and JSON.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>

#include <nlohmann/json.hpp>

#include "learning_report.h"

namespace pnlidar::eval {

struct LearningState {
  std::uint64_t until = 0;  // the last frame counted
  std::map<std::int64_t, RoundRecord> rounds;  // without their test scores
};

nlohmann::json state_json(std::uint64_t until, const std::map<std::int64_t, RoundRecord>& rounds);
// Throws std::runtime_error naming `where` for a file this stage did not write.
LearningState parse_state(const nlohmann::json& j, const std::string& where);

}  // namespace pnlidar::eval
