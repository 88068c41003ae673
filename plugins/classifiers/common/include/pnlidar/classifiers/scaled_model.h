#pragma once

// The ClassifierModel of every family here: it scales each row as its training rows were
// scaled (ranges kept in the model), then lets the family score the scaled rows.

#include <filesystem>
#include <span>

#include <nlohmann/json.hpp>

#include "pnlidar/classify/feature_scaling.h"
#include "pnlidar/classify/model_file.h"
#include "pnlidar/types/model.h"

namespace pnlidar::classifiers {

class ScaledModel : public ClassifierModel {
 public:
  classify::MinMaxScaling scaling;

  // Scales into a per-thread buffer (reused from call to call), then predict_scaled().
  // Throws std::invalid_argument when rows are not whole rows of `dimension` or `out`
  // has another count.
  void predict(std::span<const float> rows, std::span<float> out) const final;
  // The model file (see classify::model_file_json), written through a temporary file and a rename.
  void save(const std::filesystem::path& path) const final;
  nlohmann::json file_json() const;

  classify::ModelHeader header() const;
  void set_header(const classify::ModelHeader& h);

 protected:
  // P(human) of each scaled row; `scaled` holds out.size() rows of `dimension`.
  virtual void predict_scaled(std::span<const float> scaled, std::span<float> out) const = 0;
  // What goes under the family's name in the file.
  virtual nlohmann::json payload_json() const = 0;
};

}  // namespace pnlidar::classifiers
