#pragma once

// Which expert samples the learner keeps out of training to judge new models with (the
// classifier's acceptance gate). Whole tracks are held out, every `every`-th track id, because
// the samples of one track are near-copies of each other: a model trained on some of them would
// be judged on what it has seen. Of a held-out track's samples only those with enough seconds of
// consistent evidence behind them are trusted to judge by (the experts' evidence differs: a
// walk of some seconds, a minute of stillness, so each label has its bound); the rest are
// dropped. Hand-labelled samples (no track) are trained on and judged by, as the one
// set both models are meant to get right. Framework-free.

#include <cstdint>

namespace pnlidar::learning {

enum class SampleUse : std::uint8_t {
  Train,           // into the training pool
  TrainAndJudge,   // a hand label: trained on and in the validation set
  Judge,           // held out: only in the validation set
  Drop,            // held out, but too little evidence to judge by
};

struct ValidationSplit {
  bool enabled = false;     // false: no validation set, every sample is trained on
  double positive_evidence = 5, negative_evidence = 60;  // s
  std::int64_t every = 4;   // track ids divisible by this are held out

  bool active() const { return enabled; }
  // `hand_label`: from the learner's seed inputs (hand labels or a seed file).
  SampleUse use(bool hand_label, std::int64_t track, std::int8_t label, double evidence) const {
    if (!enabled) return SampleUse::Train;
    if (hand_label) return SampleUse::TrainAndJudge;
    if (track < 0 || track % every != 0) return SampleUse::Train;
    return evidence >= (label > 0 ? positive_evidence : negative_evidence) ? SampleUse::Judge : SampleUse::Drop;
  }
};

}  // namespace pnlidar::learning
