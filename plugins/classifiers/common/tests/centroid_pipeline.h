#pragma once

// The shared classifier stage's tests run it through the trivial test_centroid family, fed by the
// fixture plugin's test.feature_feeder. For this folder's tests only.

#include <cstdint>
#include <string>
#include <vector>

#include "classifier_pipeline.h"

namespace pnlidar::classify::testing {

inline PipelineOptions centroid(const std::string& feeder, const std::string& classifier = "{}") {
  PipelineOptions o;
  o.plugins = {PNLIDAR_CLASSIFIER_FIXTURE_DIR};
  o.feeder_params = feeder;
  o.classifier_type = "classifiers.test_centroid";
  o.classifier_params = classifier;
  return o;
}

// Model round of each frame until the feeder ends.
inline std::vector<std::int64_t> rounds_per_frame(ClassifierPipeline& p) {
  std::vector<std::int64_t> r;
  while (auto d = p.next()) r.push_back(d->model_round);
  return r;
}

}  // namespace pnlidar::classify::testing
