#include "pnlidar/classifiers/scaled_model.h"

#include <stdexcept>
#include <string>
#include <vector>

#include "pnlidar/executor.h"

namespace pnlidar::classifiers {

void ScaledModel::predict(std::span<const float> rows, std::span<float> out) const {
  if (dimension == 0 || rows.size() != out.size() * dimension)
    throw std::invalid_argument(std::string(family()) + " model: " + std::to_string(rows.size()) +
                                " feature values are not " + std::to_string(out.size()) + " rows of dimension " +
                                std::to_string(dimension));
  if (out.empty()) return;
  // Per thread, so that the model stays usable from several threads at once.
  thread_local std::vector<float> scaled;
  scaled.resize(rows.size());
  scaling.apply(rows, scaled);
  predict_scaled(scaled, out);
}

classify::ModelHeader ScaledModel::header() const {
  classify::ModelHeader h;
  h.family = std::string(family());
  h.signature = signature;
  h.dimension = dimension;
  h.round = round;
  h.positives = positives;
  h.negatives = negatives;
  h.training = training;
  h.scaling = scaling;
  return h;
}

void ScaledModel::set_header(const classify::ModelHeader& h) {
  signature = h.signature;
  dimension = h.dimension;
  round = h.round;
  positives = h.positives;
  negatives = h.negatives;
  training = h.training;
  scaling = h.scaling;
}

nlohmann::json ScaledModel::file_json() const { return classify::model_file_json(header(), payload_json()); }

void ScaledModel::save(const std::filesystem::path& path) const {
  write_file_atomically(path, file_json().dump() + "\n");
}

}  // namespace pnlidar::classifiers
