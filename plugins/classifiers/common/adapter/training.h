#pragma once

// One training, whatever the family: balance, learn the scaling, scale, let the backend
// train, fill in the model's header. Used at open (training_samples) and by the background
// tasks (TrainingSet rounds).

#include <cstdint>
#include <memory>
#include <span>
#include <stop_token>
#include <string>

#include <nlohmann/json.hpp>

#include "pnlidar/classifiers/classifier_stage.h"
#include "pnlidar/classify/balance.h"

namespace pnlidar::classifiers {

struct TrainingSource {
  std::string what;  // for messages: "training set round 3", "training samples 'x.txt'"
  std::string signature;
  std::uint32_t dimension = 0;
  std::span<const float> values;  // raw features, never modified
  std::span<const std::int8_t> labels;
  std::span<const std::int64_t> groups = {};  // per row, or empty (TrainingRows::groups)
};

struct TrainingResult {
  std::shared_ptr<ScaledModel> model;
  double train_ms = 0;  // the backend's training (grid search included), wall clock
};

// Throws std::runtime_error naming `source.what` when the rows cannot be trained on (a
// class missing, sizes that disagree, non-finite values) or the backend fails.
TrainingResult train_model(const ClassifierBackend& backend, const TrainingSource& source, classify::Balance balance,
                           std::uint64_t seed, std::int64_t round, std::stop_token stop);

// The metrics entry of a trained round: round, positives, negatives, train_ms and the
// family's facts from the model's `training`.
nlohmann::json round_record(const ClassifierModel& model, double train_ms);

}  // namespace pnlidar::classifiers
