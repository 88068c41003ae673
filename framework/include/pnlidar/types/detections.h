#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "pnlidar/payload.h"
#include "pnlidar/types/clusters.h"
#include "pnlidar/types/features.h"

namespace pnlidar {

// A classifier's verdict on every cluster of one scan: P(human) and the decision at the
// classifier's threshold. Entry k is about cluster k of `clusters` and row k of `features`.
struct PNLIDAR_API Detections : Payload {
  PNLIDAR_PAYLOAD("pnlidar.Detections");
  nlohmann::json to_json() const override;
  FrameHeader header;
  std::shared_ptr<const ClusterList> clusters;
  std::shared_ptr<const FeatureMatrix> features;  // what the verdicts were made from
  std::vector<float> probability;                 // P(human); NaN while there is no model
  std::vector<std::uint8_t> human;                // probability > threshold
  float threshold = 0.5f;
  std::string classifier;                         // model family, e.g. "svm"
  std::int64_t model_round = -1;                  // training round of the model used; -1: none yet

  std::size_t size() const { return probability.size(); }
  bool has_model() const { return model_round >= 0; }
};

}  // namespace pnlidar
