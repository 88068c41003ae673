#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "pnlidar/payload.h"
#include "pnlidar/types/clusters.h"

namespace pnlidar {

// Where one named feature (e.g. "f3") sits in a feature row.
struct FeatureBlock {
  std::string name;
  std::uint32_t offset = 0;
  std::uint32_t size = 0;
};

// One feature row per cluster of `clusters`, row-major. `signature` names the feature set
// and the version of its definitions (e.g. "pnlidar.features/1:f1,f2,f3,f4,f8,f9,f10"):
// a model trained on one signature must never be fed rows of another.
struct PNLIDAR_API FeatureMatrix : Payload {
  PNLIDAR_PAYLOAD("pnlidar.FeatureMatrix");
  nlohmann::json to_json() const override;
  FrameHeader header;
  std::shared_ptr<const ClusterList> clusters;  // row k describes cluster k
  std::string signature;
  std::vector<FeatureBlock> layout;
  std::uint32_t dimension = 0;
  std::vector<float> values;  // rows() * dimension

  std::size_t rows() const { return dimension ? values.size() / dimension : 0; }
  std::span<const float> row(std::size_t k) const { return {values.data() + k * dimension, dimension}; }
};

}  // namespace pnlidar
