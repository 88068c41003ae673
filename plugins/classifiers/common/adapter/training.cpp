#include "training.h"

#include <chrono>
#include <stdexcept>
#include <vector>

#include "pnlidar/classify/feature_scaling.h"

namespace pnlidar::classifiers {

TrainingResult train_model(const ClassifierBackend& backend, const TrainingSource& source, classify::Balance balance,
                           std::uint64_t seed, std::int64_t round, std::stop_token stop) {
  const std::uint32_t d = source.dimension;
  auto fail = [&](const std::string& why) -> void { throw std::runtime_error(source.what + ": " + why); };
  if (d == 0) fail("the dimension is 0");
  if (source.values.size() != source.labels.size() * d)
    fail(std::to_string(source.values.size()) + " feature values are not " + std::to_string(source.labels.size()) +
         " rows of dimension " + std::to_string(d));
  std::vector<std::uint32_t> rows;
  try {
    rows = classify::balanced_rows(source.labels, balance, seed);
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
  std::vector<float> raw;
  std::vector<std::int8_t> labels;
  std::vector<std::int64_t> groups;
  if (!source.groups.empty() && source.groups.size() != source.labels.size())
    fail(std::to_string(source.groups.size()) + " groups for " + std::to_string(source.labels.size()) + " rows");
  raw.reserve(rows.size() * d);
  labels.reserve(rows.size());
  std::uint64_t positives = 0;
  for (std::uint32_t r : rows) {
    raw.insert(raw.end(), source.values.begin() + std::ptrdiff_t(r) * d,
               source.values.begin() + (std::ptrdiff_t(r) + 1) * d);
    labels.push_back(source.labels[r]);
    if (!source.groups.empty()) groups.push_back(source.groups[r]);
    positives += source.labels[r] > 0;
  }
  const std::uint64_t negatives = labels.size() - positives;
  if (positives == 0 || negatives == 0)
    fail("needs both classes to train, but has " + std::to_string(positives) + " positives and " +
         std::to_string(negatives) + " negatives");
  classify::MinMaxScaling scaling;
  try {
    scaling = classify::MinMaxScaling::fit(raw, d);
  } catch (const std::invalid_argument& e) {
    fail(std::string(e.what()) + " (in the rows kept for training)");
  }
  std::vector<float> scaled(raw.size());
  scaling.apply(raw, scaled);

  const auto t0 = std::chrono::steady_clock::now();
  TrainingRows input{scaled, labels, d, round, seed, groups};
  std::shared_ptr<ScaledModel> model;
  try {
    model = backend.train(input, stop);
  } catch (const std::exception& e) {
    fail(e.what());
  }
  if (!model) fail("the " + std::string(backend.family()) + " backend returned no model");
  TrainingResult out;
  out.train_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  model->signature = source.signature;
  model->dimension = d;
  model->round = round;
  model->positives = positives;
  model->negatives = negatives;
  model->scaling = std::move(scaling);
  model->training["balance"] = classify::to_string(balance);
  std::uint64_t available_positives = 0;
  for (std::int8_t l : source.labels) available_positives += l > 0;
  model->training["available_positives"] = available_positives;
  model->training["available_negatives"] = source.labels.size() - available_positives;
  model->training["seed"] = seed;
  out.model = std::move(model);
  return out;
}

nlohmann::json round_record(const ClassifierModel& model, double train_ms) {
  nlohmann::json r = {{"round", model.round}, {"positives", model.positives}, {"negatives", model.negatives},
                      {"train_ms", train_ms}};
  for (auto it = model.training.begin(); it != model.training.end(); ++it)
    if (!r.contains(it.key())) r[it.key()] = it.value();
  return r;
}

}  // namespace pnlidar::classifiers
