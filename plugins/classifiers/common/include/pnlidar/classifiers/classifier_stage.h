#pragma once

// What every classifier stage shares, so that a family's stage is its parameters and a
// backend (train, load):
//   input `features` (FeatureMatrix) -> output `detections` (Detections);
//   reads resource `training_set` (TrainingSet): each new set is trained on, and the model
//     swapped in `model_lag` frames later (deterministic runs) or when it is ready;
//   publishes resource `model` (ClassifierModel): every model it loads or trains;
//   common parameters: model, training_samples, threshold, save_models, model_lag, balance.
// See plugins/classifiers/common/README.md.

#include <cstdint>
#include <memory>
#include <span>
#include <stop_token>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "pnlidar/classifiers/scaled_model.h"
#include "pnlidar/stage.h"

namespace pnlidar::classifiers {

// Scaled, balanced rows for one training.
struct TrainingRows {
  std::span<const float> scaled;  // rows * dimension, every attribute in [-1, 1]
  std::span<const std::int8_t> labels;
  std::uint32_t dimension = 0;
  std::int64_t round = 0;
  std::uint64_t seed = 0;  // for every random choice of the family (folds, Platt's CV, ...)
  // Per row, the object it was taken from (a track id; rows of none have ids of their own), so a
  // cross validation can keep one object's near-copies in one fold. Empty: every row its own.
  std::span<const std::int64_t> groups;
};

// A family's half of a classifier stage.
class ClassifierBackend {
 public:
  virtual ~ClassifierBackend();
  virtual std::string_view family() const = 0;
  // open(): reads the family's own parameters.
  virtual void configure(const Params& params) = 0;
  // Runs on a worker thread while frames go on: must only read the configuration. Returns
  // the model with `training` holding the family's facts (C, gamma, trees, cv_accuracy...);
  // the caller fills in the header (signature, round, counts, scaling). May give up with
  // an exception when `stop` is requested.
  virtual std::shared_ptr<ScaledModel> train(const TrainingRows& rows, std::stop_token stop) const = 0;
  // The family's model from the payload of a file whose header was already checked;
  // throws naming `file` when the payload is wrong.
  virtual std::shared_ptr<ScaledModel> load(const nlohmann::json& payload, const std::string& file,
                                            std::uint32_t dimension) const = 0;
};

// The ports, resources and common parameters; a family's declare() calls this first.
void declare_classifier(Contract& c, std::string doc);
// The common cross-parameter rules; a family's validate() calls this.
void validate_classifier(const Params& p, std::vector<ParamIssue>& issues);

class ClassifierStage : public Stage {
 public:
  explicit ClassifierStage(std::shared_ptr<ClassifierBackend> backend);
  ~ClassifierStage() override;

  void open(StageContext& ctx, const Params& params) override;
  void process(FrameContext& frame) override;
  void close(StageContext& ctx) override;
  void reset() override;
  nlohmann::json metrics() const override;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace pnlidar::classifiers
