#pragma once

// What each cluster of a frame really was, remembered for as long as experts may still send
// samples about it, and the check of one sample against that memory. Framework-free.

#include <cstdint>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include "pnlidar/scoring/classification_score.h"

namespace pnlidar::eval {

enum class TrueLabel : std::uint8_t {
  NonHuman,
  Human,
  Ambiguous,  // best overlap with an object of an ignored class (a group): neither
};

// A labelled object a cluster may be: a human (one of the human classes) or ignored.
struct LabelledObject {
  AxisBox box;
  bool human = false;
};

// Human when the cluster's box has a 3-D IoU above `min_iou` with a human object, ambiguous
// when its best such overlap is with an ignored object, non-human otherwise. Each cluster is
// judged alone: two clusters may both be the same person. On a tie a human wins.
TrueLabel true_label(const AxisBox& cluster, std::span<const LabelledObject> objects, double min_iou);
// The cluster's best 3-D IoU with a human object (0 when none): tells a part of a person,
// which `true_label` calls non-human, from background.
float best_human_iou(const AxisBox& cluster, std::span<const LabelledObject> objects);

// A 32-bit FNV-1a hash of a feature row's bits: a sample whose row differs from the cluster's
// it claims to come from was not cut from that cluster (a wiring mistake).
std::uint32_t row_fingerprint(std::span<const float> row);

struct ClusterMemo {
  TrueLabel label = TrueLabel::NonHuman;
  bool called_human = false;  // the classifier's decision in that frame
  bool has_row = false;       // false: the frame carried no features, rows cannot be compared
  std::uint32_t fingerprint = 0;
  float human_iou = 0;  // best_human_iou
  std::int64_t round = 0;  // the model_round that classified the frame
  float x = 0, y = 0;      // the cluster's centroid, sensor frame (kept for the sample log)
};

// The clusters of the last `capacity` frames, by FrameHeader::sequence. A frame seen again
// replaces its earlier record. Storage is reused once the ring is full.
class LabelHistory {
 public:
  explicit LabelHistory(std::size_t capacity);

  // Starts the record of frame `sequence` (forgetting the oldest when full); fill it in.
  std::vector<ClusterMemo>& record(std::uint64_t sequence);
  // nullptr when the frame was never seen or is forgotten.
  const std::vector<ClusterMemo>* find(std::uint64_t sequence) const;

  std::size_t size() const { return index_.size(); }
  std::size_t capacity() const { return capacity_; }
  void clear();

 private:
  struct Slot {
    std::uint64_t sequence = 0;
    bool used = false;
    std::vector<ClusterMemo> clusters;
  };
  std::size_t capacity_;
  std::size_t next_ = 0;
  std::vector<Slot> slots_;
  std::unordered_map<std::uint64_t, std::size_t> index_;
};

enum class SampleCheck : std::uint8_t {
  True,         // the label agrees with the truth
  False,        // it contradicts it
  Ambiguous,    // the cluster was on an ignored object: counted neither way
  Forgotten,    // its frame is not (or no longer) in the history
  NoCluster,    // no cluster index, or one the frame did not have
  RowMismatch,  // its feature row is not that cluster's
};

struct SampleVerdict {
  SampleCheck check = SampleCheck::Forgotten;
  // A true sample that corrects the classifier's decision at its frame (a human the
  // classifier called non-human, or the reverse): Kalal's reading of the experts' recall.
  bool correction = false;
  float human_iou = 0;  // of the cluster, when its frame is remembered
  std::optional<std::int64_t> round;  // the round that classified its frame, when remembered
  float x = 0, y = 0;                 // the cluster's centroid, when remembered
  bool verifiable() const {
    return check == SampleCheck::True || check == SampleCheck::False || check == SampleCheck::Ambiguous;
  }
};

// `label` > 0 claims human. `fingerprint`: of the sample's row, or nullptr not to compare.
SampleVerdict check_sample(const LabelHistory& history, std::uint64_t sequence, std::int32_t cluster, int label,
                           const std::uint32_t* fingerprint);

}  // namespace pnlidar::eval
