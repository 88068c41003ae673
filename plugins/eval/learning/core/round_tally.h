#pragma once

// The counts of one training round of online learning: the classifier's errors on the frames
// the round's model classified, and the samples the experts sent while it was in use.
// Framework-free.

#include <cstdint>
#include <optional>

#include "cluster_truth.h"
#include "stability.h"

namespace pnlidar::eval {

struct RoundTally {
  std::optional<std::uint64_t> from_sequence;  // first frame classified by the round's model
  std::uint64_t frames = 0, clusters = 0;
  std::uint64_t humans = 0;     // clusters that truly were human
  std::uint64_t ambiguous = 0;  // clusters on ignored objects, in neither alpha nor beta
  std::uint64_t alpha = 0;      // called human, truly not
  std::uint64_t beta = 0;       // called non-human, truly human

  // Samples that arrived during the round, by the label they carry (+1: P, -1: N).
  std::uint64_t p_samples = 0, n_samples = 0;
  std::uint64_t p_true = 0, p_false = 0, n_true = 0, n_false = 0;
  std::uint64_t p_corrections = 0, n_corrections = 0;  // true samples the classifier had wrong
  std::uint64_t ambiguous_samples = 0;
  std::uint64_t forgotten = 0, no_cluster = 0, row_mismatch = 0;

  void add_frame(std::uint64_t sequence);
  void add_cluster(TrueLabel label, bool called_human);
  void add_sample(int label, const SampleVerdict& verdict);

  std::uint64_t unverifiable() const { return forgotten + no_cluster + row_mismatch; }
  // `corrections_only`: the recalls count only the samples that corrected the classifier.
  ExpertCounts expert_counts(bool corrections_only = false) const {
    return {p_true,
            p_false,
            n_true,
            n_false,
            alpha,
            beta,
            corrections_only ? p_corrections : p_true,
            corrections_only ? n_corrections : n_true};
  }
  // Sums the counts (from_sequence: the first one set): for totals over several rounds.
  RoundTally& operator+=(const RoundTally& other);
};

}  // namespace pnlidar::eval
