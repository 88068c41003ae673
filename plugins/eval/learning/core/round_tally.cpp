#include "round_tally.h"

#include <algorithm>

namespace pnlidar::eval {

void RoundTally::add_frame(std::uint64_t sequence) {
  if (!from_sequence) from_sequence = sequence;
  ++frames;
}

void RoundTally::add_cluster(TrueLabel label, bool called_human) {
  ++clusters;
  switch (label) {
    case TrueLabel::Ambiguous:
      ++ambiguous;
      break;
    case TrueLabel::Human:
      ++humans, beta += called_human ? 0 : 1;
      break;
    case TrueLabel::NonHuman:
      alpha += called_human ? 1 : 0;
      break;
  }
}

void RoundTally::add_sample(int label, const SampleVerdict& verdict) {
  const bool positive = label > 0;
  ++(positive ? p_samples : n_samples);
  switch (verdict.check) {
    case SampleCheck::True:
      ++(positive ? p_true : n_true);
      if (verdict.correction) ++(positive ? p_corrections : n_corrections);
      break;
    case SampleCheck::False:
      ++(positive ? p_false : n_false);
      break;
    case SampleCheck::Ambiguous:
      ++ambiguous_samples;
      break;
    case SampleCheck::Forgotten:
      ++forgotten;
      break;
    case SampleCheck::NoCluster:
      ++no_cluster;
      break;
    case SampleCheck::RowMismatch:
      ++row_mismatch;
      break;
  }
}

RoundTally& RoundTally::operator+=(const RoundTally& o) {
  if (!from_sequence) from_sequence = o.from_sequence;
  frames += o.frames, clusters += o.clusters, humans += o.humans, ambiguous += o.ambiguous;
  alpha += o.alpha, beta += o.beta;
  p_samples += o.p_samples, n_samples += o.n_samples;
  p_true += o.p_true, p_false += o.p_false, n_true += o.n_true, n_false += o.n_false;
  p_corrections += o.p_corrections, n_corrections += o.n_corrections;
  ambiguous_samples += o.ambiguous_samples;
  forgotten += o.forgotten, no_cluster += o.no_cluster, row_mismatch += o.row_mismatch;
  return *this;
}

}  // namespace pnlidar::eval
