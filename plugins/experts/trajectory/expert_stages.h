#pragma once

// experts.p and experts.n: the P-N experts of Yan, Duckett & Bellotto (2020), Sec. 5.2. Both
// buffer the observed frames of each track and judge its trajectory; the P-expert turns the
// non-human clusters of human-like trajectories into positives, the N-expert the human
// clusters of static ones into negatives.

#include <cstdint>
#include <optional>
#include <vector>

#include "core/trajectory_expert.h"
#include "pnlidar/stage.h"
#include "stage_support.h"

namespace pnlidar::plugins::trajectory {

enum class ExpertKind { Positive, Negative };

template <ExpertKind K>
class TrajectoryExpertStage : public Stage {
 public:
  static void declare(Contract& c);
  static void validate(const Params& p, std::vector<ParamIssue>& issues);
  void open(StageContext& ctx, const Params& p) override;
  void process(FrameContext& f) override;
  void reset() override;
  nlohmann::json metrics() const override;

 private:
  static constexpr const char* kExpert = K == ExpertKind::Positive ? "p" : "n";
  static constexpr std::int8_t kLabel = K == ExpertKind::Positive ? +1 : -1;

  std::optional<tx::TrajectoryExpert> expert_;
  FeatureSetGuard features_;
  std::uint64_t frames_ = 0, batches_ = 0;
};

using PositiveExpertStage = TrajectoryExpertStage<ExpertKind::Positive>;
using NegativeExpertStage = TrajectoryExpertStage<ExpertKind::Negative>;

// Each expert has its own parameters (defined in expert_stages.cpp).
template <>
void PositiveExpertStage::declare(Contract& c);
template <>
void NegativeExpertStage::declare(Contract& c);
template <>
void PositiveExpertStage::validate(const Params& p, std::vector<ParamIssue>& issues);
template <>
void NegativeExpertStage::validate(const Params& p, std::vector<ParamIssue>& issues);

extern template class TrajectoryExpertStage<ExpertKind::Positive>;
extern template class TrajectoryExpertStage<ExpertKind::Negative>;

}  // namespace pnlidar::plugins::trajectory
