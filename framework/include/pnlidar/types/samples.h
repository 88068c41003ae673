#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "pnlidar/payload.h"
#include "pnlidar/types/frame_header.h"

namespace pnlidar {

// Where a training sample came from, so evaluators can check it against ground truth.
struct SampleOrigin {
  std::uint64_t sequence = 0;  // frame (FrameHeader::sequence) of the cluster
  std::int32_t cluster = -1;   // index in that frame's cluster list (-1: unknown)
  std::int64_t track = -1;     // track it was taken from (-1: none)
  std::string expert;          // who labelled it: "truth", "p", "n", "file", ...
  // Seconds of consistent evidence behind the label when it was given (0: none stated). The
  // trajectory experts state how long the track has kept the behaviour its label rests on, so
  // a learner can tell a minute of evidence from a moment (learning.batch's validation set).
  float evidence = 0;
};

// Labelled feature rows (+1 human, -1 not), all of one feature signature.
struct LabelledRows {
  std::string signature;
  std::uint32_t dimension = 0;
  std::vector<float> values;        // rows() * dimension
  std::vector<std::int8_t> labels;  // per row
  std::vector<SampleOrigin> origins;  // per row, or empty

  std::size_t rows() const { return labels.size(); }
  std::span<const float> row(std::size_t k) const { return {values.data() + k * dimension, dimension}; }
  std::size_t positives() const {
    std::size_t n = 0;
    for (auto l : labels) n += l > 0;
    return n;
  }
  std::size_t negatives() const { return rows() - positives(); }
};

// The samples one expert labelled in one frame.
struct PNLIDAR_API SampleBatch : Payload, LabelledRows {
  PNLIDAR_PAYLOAD("pnlidar.SampleBatch");
  nlohmann::json to_json() const override;
  FrameHeader header;
};

// Everything a trainer needs for one round: all samples so far (the paper retrains in
// batch from every sample collected since the start).
struct PNLIDAR_API TrainingSet : Payload, LabelledRows {
  PNLIDAR_PAYLOAD("pnlidar.TrainingSet");
  nlohmann::json to_json() const override;
  std::uint64_t round = 0;     // 0 = the initial training
  std::uint64_t sequence = 0;  // frame at which the set was completed
  // Samples the learner trusts and did not put in the set, for judging the model trained on
  // it against the one in use (the classifier's acceptance gate). Empty: no gate.
  LabelledRows validation;
};

}  // namespace pnlidar
