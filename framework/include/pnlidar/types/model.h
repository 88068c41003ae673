#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "pnlidar/payload.h"

namespace pnlidar {

// A trained human/non-human classifier, of any family. Classifier stages publish theirs as
// a resource so that evaluators and learners can score held-out data with the model of
// each round without knowing the family. Immutable once published; thread-safe to use.
class PNLIDAR_API ClassifierModel : public Payload {
 public:
  PNLIDAR_PAYLOAD("pnlidar.ClassifierModel");
  nlohmann::json to_json() const override;

  virtual std::string_view family() const = 0;  // "svm", "random_trees", ...
  // P(human) for each of rows.size()/dimension rows (row-major) into `out`.
  virtual void predict(std::span<const float> rows, std::span<float> out) const = 0;
  // Writes the model file atomically (a temporary file, then a rename).
  virtual void save(const std::filesystem::path& path) const = 0;

  std::string signature;       // feature signature the model was trained on
  std::uint32_t dimension = 0;
  std::int64_t round = 0;      // training round (0: initial or offline)
  std::uint64_t positives = 0, negatives = 0;  // samples it was trained on
  nlohmann::json training = nlohmann::json::object();  // family-specific facts (C, gamma, trees, ...)
};

// A classifier's decision on a model it trained: used (accepted) or not, and why. Published
// for every training that produced a model, so that a learner waiting for the round's model
// knows when it will not come, and evaluators can report the gate's decisions.
struct PNLIDAR_API ModelVerdict : Payload {
  PNLIDAR_PAYLOAD("pnlidar.ModelVerdict");
  nlohmann::json to_json() const override;

  std::int64_t round = 0;
  bool accepted = true;
  std::string reason;  // "no model in use", "no validation samples", "scores no worse", "scores worse"
  // Scores on the validation samples (NaN: not scored): the model in use, the new one.
  double score_old = std::numeric_limits<double>::quiet_NaN();
  double score_new = std::numeric_limits<double>::quiet_NaN();
  std::uint64_t validation_positives = 0, validation_negatives = 0;
  std::int64_t round_in_use = -1;  // the round of the model in use after the decision
  std::shared_ptr<const ClassifierModel> candidate;  // the model judged, used or not
};

// The models a classifier trained in the earlier run that this one resumes (`run --resume`),
// read back from its saved round files, oldest round first: so that evaluators can still score
// the rounds before the restart.
struct PNLIDAR_API EarlierModels : Payload {
  PNLIDAR_PAYLOAD("pnlidar.EarlierModels");
  nlohmann::json to_json() const override;
  std::vector<std::shared_ptr<const ClassifierModel>> models;
};

}  // namespace pnlidar
