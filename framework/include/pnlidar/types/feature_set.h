#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pnlidar/export.h"
#include "pnlidar/types/features.h"

namespace pnlidar {

// What a stream of feature rows will carry (the rows of a FeatureMatrix, or of the samples of
// a SampleBatch). Its producer announces it in open() (StageContext::describe_features) and
// its consumers read it in theirs (StageContext::input_features), so that a model, a sample
// file or a producer of another feature set is refused before any frame.
struct PNLIDAR_API FeatureSetDescription {
  std::string signature;             // the set and its definitions' version
  std::uint32_t dimension = 0;       // floats per row
  std::vector<FeatureBlock> layout;  // the named parts of a row, in order; empty when unknown

  // The names of the layout's parts ("f1", "f2", ...), in order.
  std::vector<std::string> names() const;
  // The same set: signature and dimension.
  bool same_set(const FeatureSetDescription& other) const {
    return signature == other.signature && dimension == other.dimension;
  }

  nlohmann::json to_json() const;
  // Whether a port's announcement is meant as a feature set (it has a "signature").
  static bool announced_in(const nlohmann::json& announcement);
  // The one place an announcement is checked: a non-empty signature, a dimension of at least
  // one, and a layout (if any) of named parts that tile the row. std::invalid_argument says
  // what is wrong.
  static FeatureSetDescription from_json(const nlohmann::json& announcement);
};

}  // namespace pnlidar
