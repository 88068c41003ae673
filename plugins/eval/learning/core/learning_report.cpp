#include "learning_report.h"

#include <cmath>

namespace pnlidar::eval {

namespace {

// Undefined values (nothing to divide by) are null in metrics.json, never 0.
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

template <class T>
nlohmann::json optional_json(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json stability_json(const RoundTally& t, bool corrections_only) {
  const ExpertRates rates = expert_rates(t.expert_counts(corrections_only));
  nlohmann::json j = {{"p_samples", t.p_samples},
                      {"n_samples", t.n_samples},
                      {"p_true", t.p_true},
                      {"p_false", t.p_false},
                      {"n_true", t.n_true},
                      {"n_false", t.n_false},
                      {"p_corrections", t.p_corrections},
                      {"n_corrections", t.n_corrections},
                      {"ambiguous_samples", t.ambiguous_samples},
                      {"unverifiable", t.unverifiable()},
                      {"p_precision", number(rates.p_precision)},
                      {"p_recall", number(rates.p_recall)},
                      {"n_precision", number(rates.n_precision)},
                      {"n_recall", number(rates.n_recall)},
                      {"alpha", t.alpha},
                      {"beta", t.beta},
                      {"lambda1", nullptr},
                      {"lambda2", nullptr},
                      {"lambda_imaginary", nullptr},
                      {"spectral_radius", nullptr},
                      {"stable", nullptr}};
  if (const auto m = stability_matrix(rates)) {
    const Eigenvalues e = eigenvalues_2x2(*m);
    j["lambda1"] = e.lambda1;
    j["lambda2"] = e.lambda2;
    j["lambda_imaginary"] = e.imaginary;
    j["spectral_radius"] = e.spectral_radius();
    j["stable"] = e.stable();
  }
  return j;
}

nlohmann::json round_json(std::int64_t round, const RoundRecord& r, bool corrections_only) {
  const RoundTally& t = r.tally;
  nlohmann::json j = {
      {"round", round},
      {"from_sequence", optional_json(t.from_sequence)},
      {"frames", t.frames},
      {"clusters", t.clusters},
      {"humans", t.humans},
      {"ambiguous_clusters", t.ambiguous},
      {"positives", r.training ? nlohmann::json(r.training->positives) : nlohmann::json(nullptr)},
      {"negatives", r.training ? nlohmann::json(r.training->negatives) : nlohmann::json(nullptr)},
      {"training_sequence", r.training ? nlohmann::json(r.training->sequence) : nlohmann::json(nullptr)}};
  j.update(stability_json(t, corrections_only));
  j["model"] = r.model ? nlohmann::json{{"family", r.model->family},
                                        {"positives", r.model->positives},
                                        {"negatives", r.model->negatives}}
                       : nlohmann::json(nullptr);
  // A round the gate refused has its model scored all the same (what refusing it kept away), but
  // no frame was classified with it.
  j["accepted"] = r.gate ? nlohmann::json(r.gate->accepted) : nlohmann::json(nullptr);
  j["gate_reason"] = r.gate ? nlohmann::json(r.gate->reason) : nlohmann::json(nullptr);
  j["gate_score_old"] = r.gate ? number(r.gate->score_old) : nlohmann::json(nullptr);
  j["gate_score_new"] = r.gate ? number(r.gate->score_new) : nlohmann::json(nullptr);
  const ModelScore* s = r.test ? &*r.test : nullptr;
  j["ap"] = s ? number(s->score.curve.ap) : nlohmann::json(nullptr);
  j["f1"] = s ? number(s->score.counts.f1()) : nlohmann::json(nullptr);
  j["precision"] = s ? number(s->score.counts.precision()) : nlohmann::json(nullptr);
  j["recall"] = s ? number(s->score.counts.recall()) : nlohmann::json(nullptr);
  j["test"] =
      s ? nlohmann::json{{"frames", s->frames},      {"complete", s->complete},    {"tp", s->score.counts.tp},
                         {"fp", s->score.counts.fp}, {"fn", s->score.counts.fn()}, {"unscored", s->score.unscored},
                         {"scoring_ms", s->ms}}
        : nlohmann::json(nullptr);
  return j;
}

nlohmann::json summary_json(const std::map<std::int64_t, RoundRecord>& rounds) {
  const std::pair<const std::int64_t, RoundRecord>*first = nullptr, *last = nullptr;
  for (const auto& entry : rounds) {
    const RoundRecord& r = entry.second;
    if (entry.first < 0 || !r.test) continue;
    if (!first) first = &entry;
    if (!r.gate || r.gate->accepted) last = &entry;
  }
  auto ap = [](const auto* e) { return e ? number(e->second.test->score.curve.ap) : nlohmann::json(nullptr); };
  nlohmann::json j = {{"initial_round", first ? nlohmann::json(first->first) : nlohmann::json(nullptr)},
                      {"initial_ap", ap(first)},
                      {"final_round", last ? nlohmann::json(last->first) : nlohmann::json(nullptr)},
                      {"final_ap", ap(last)}};
  j["gain"] = first && last ? number(last->second.test->score.curve.ap - first->second.test->score.curve.ap)
                            : nlohmann::json(nullptr);
  return j;
}

}  // namespace pnlidar::eval
