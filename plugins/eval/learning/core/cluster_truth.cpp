#include <algorithm>
#include "cluster_truth.h"

#include <cstring>
#include <stdexcept>

namespace pnlidar::eval {

TrueLabel true_label(const AxisBox& cluster, std::span<const LabelledObject> objects, double min_iou) {
  double best = -1;
  bool best_human = false;
  for (const LabelledObject& o : objects) {
    const double v = box_iou(cluster, o.box);
    if (v > best || (v == best && o.human)) best = v, best_human = o.human;
  }
  if (!(best > min_iou)) return TrueLabel::NonHuman;
  return best_human ? TrueLabel::Human : TrueLabel::Ambiguous;
}

float best_human_iou(const AxisBox& cluster, std::span<const LabelledObject> objects) {
  double best = 0;
  for (const LabelledObject& o : objects)
    if (o.human) best = std::max(best, box_iou(cluster, o.box));
  return float(best);
}

std::uint32_t row_fingerprint(std::span<const float> row) {
  std::uint32_t h = 2166136261u;
  for (float v : row) {
    std::uint32_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    for (int k = 0; k < 4; ++k) {
      h ^= (bits >> (8 * k)) & 0xffu;
      h *= 16777619u;
    }
  }
  return h;
}

LabelHistory::LabelHistory(std::size_t capacity) : capacity_(capacity) {
  if (capacity_ == 0) throw std::invalid_argument("the label history must hold at least one frame");
  index_.reserve(capacity_);
}

std::vector<ClusterMemo>& LabelHistory::record(std::uint64_t sequence) {
  if (slots_.size() < capacity_ && next_ == slots_.size()) slots_.emplace_back();
  const std::size_t at = next_;
  next_ = (next_ + 1) % capacity_;
  Slot& slot = slots_[at];
  if (slot.used) {
    auto it = index_.find(slot.sequence);
    if (it != index_.end() && it->second == at) index_.erase(it);
  }
  // A frame seen again: its earlier slot stays in the ring but is no longer found.
  index_[sequence] = at;
  slot.sequence = sequence;
  slot.used = true;
  slot.clusters.clear();
  return slot.clusters;
}

const std::vector<ClusterMemo>* LabelHistory::find(std::uint64_t sequence) const {
  auto it = index_.find(sequence);
  return it == index_.end() ? nullptr : &slots_[it->second].clusters;
}

void LabelHistory::clear() {
  for (Slot& s : slots_) s.used = false, s.clusters.clear();
  index_.clear();
  next_ = 0;
}

SampleVerdict check_sample(const LabelHistory& history, std::uint64_t sequence, std::int32_t cluster, int label,
                           const std::uint32_t* fingerprint) {
  const std::vector<ClusterMemo>* frame = history.find(sequence);
  if (!frame) return {SampleCheck::Forgotten, false};
  if (cluster < 0 || std::size_t(cluster) >= frame->size()) return {SampleCheck::NoCluster, false};
  const ClusterMemo& memo = (*frame)[std::size_t(cluster)];
  if (fingerprint && memo.has_row && *fingerprint != memo.fingerprint)
    return {SampleCheck::RowMismatch, false, 0, memo.round, memo.x, memo.y};
  SampleVerdict v{SampleCheck::True, false, memo.human_iou, memo.round, memo.x, memo.y};
  const bool claims_human = label > 0;
  const bool is_human = memo.label == TrueLabel::Human;
  if (memo.label == TrueLabel::Ambiguous)
    v.check = SampleCheck::Ambiguous;
  else if (claims_human != is_human)
    v.check = SampleCheck::False;
  else
    v.correction = memo.called_human != is_human;
  return v;
}

}  // namespace pnlidar::eval
