#include "pnlidar/scoring/classification_score.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace pnlidar::eval {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string metres(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

double ratio(std::uint64_t num, std::uint64_t den) { return den ? double(num) / double(den) : kNaN; }

}  // namespace

double box_iou(const AxisBox& a, const AxisBox& b) {
  double inter = 1, vol_a = 1, vol_b = 1;
  for (int k = 0; k < 3; ++k) {
    const double lo = std::max(a.min[k], b.min[k]), hi = std::min(a.max[k], b.max[k]);
    inter *= std::max(0.0, hi - lo);
    vol_a *= std::max(0.0, double(a.max[k]) - a.min[k]);
    vol_b *= std::max(0.0, double(b.max[k]) - b.min[k]);
  }
  const double uni = vol_a + vol_b - inter;
  return uni > 0 ? inter / uni : 0.0;
}

double DecisionCounts::precision() const { return ratio(tp, tp + fp); }
double DecisionCounts::recall() const { return ratio(tp, humans); }
double DecisionCounts::f1() const { return ratio(2 * tp, 2 * tp + fp + fn()); }

ClassificationScore::ClassificationScore(MatchRules rules) : rules_(std::move(rules)) {
  if (!(rules_.min_iou >= 0 && rules_.min_iou < 1))
    throw std::invalid_argument("min_iou must be in [0, 1), got " + metres(rules_.min_iou));
  double previous = 0;
  for (double edge : rules_.band_edges) {
    if (!(edge > previous))
      throw std::invalid_argument("band edges must be positive and increasing, got " + metres(edge) +
                                  " after " + metres(previous));
    band_names_.push_back(metres(previous) + "-" + metres(edge));
    previous = edge;
  }
  band_names_.push_back(metres(previous) + "+");
  bands_.resize(band_names_.size());
}

std::size_t ClassificationScore::band_of(double range_m) const {
  // An edge belongs to the band above it.
  return std::size_t(std::upper_bound(rules_.band_edges.begin(), rules_.band_edges.end(), range_m) -
                     rules_.band_edges.begin());
}

std::span<const CandidateResult> ClassificationScore::add_frame(std::span<const Candidate> candidates,
                                                                std::span<const TruthBox> truths) {
  ++frames_;
  candidates_ += candidates.size();
  const std::size_t nt = truths.size();
  iou_.resize(candidates.size() * nt);
  for (std::size_t c = 0; c < candidates.size(); ++c)
    for (std::size_t t = 0; t < nt; ++t) iou_[c * nt + t] = box_iou(candidates[c].box, truths[t].box);

  for (std::size_t t = 0; t < nt; ++t) {
    if (truths[t].ignored) {
      ++ignored_truths_;
      continue;
    }
    DecisionCounts& band = bands_[band_of(truths[t].range_m)];
    bool reached = false;
    for (std::size_t c = 0; c < candidates.size() && !reached; ++c) reached = iou_[c * nt + t] > rules_.min_iou;
    if (!reached) ++total_.fn_unclustered, ++band.fn_unclustered;
    // An unreached human can match no candidate, so leaving it out changes only the counts.
    if (reached || rules_.unclustered_missed) ++total_.humans, ++band.humans;
  }

  results_.assign(candidates.size(), CandidateResult{});
  for (const Candidate& c : candidates) unscored_ += std::isnan(c.score) ? 1 : 0;
  match(candidates, truths, /*ranked=*/true);
  match(candidates, truths, /*ranked=*/false);
  return results_;
}

void ClassificationScore::match(std::span<const Candidate> candidates, std::span<const TruthBox> truths,
                                bool ranked) {
  const std::size_t nt = truths.size();
  order_.clear();
  for (std::uint32_t c = 0; c < candidates.size(); ++c) {
    const bool scored = !std::isnan(candidates[c].score);
    if (!ranked && scored && !candidates[c].positive) results_[c].decided = Verdict::Negative;
    if (scored && (ranked || candidates[c].positive)) order_.push_back(c);
  }
  std::stable_sort(order_.begin(), order_.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return candidates[a].score > candidates[b].score; });
  taken_.assign(nt, 0);

  for (std::uint32_t c : order_) {
    // The best overlap among objects still available: unmatched humans and every ignored
    // object (which can absorb any number of candidates). On a tie a human wins.
    std::int32_t best = -1;
    double best_iou = -1;
    for (std::size_t t = 0; t < nt; ++t) {
      if (!truths[t].ignored && taken_[t]) continue;
      const double v = iou_[c * nt + t];
      if (v > best_iou || (v == best_iou && best >= 0 && truths[best].ignored && !truths[t].ignored))
        best = std::int32_t(t), best_iou = v;
    }
    Verdict verdict = Verdict::FalsePositive;
    if (best >= 0 && best_iou > rules_.min_iou)
      verdict = truths[best].ignored ? Verdict::Ignored : Verdict::TruePositive;
    if (verdict == Verdict::TruePositive) taken_[best] = 1;

    const std::uint32_t band = std::uint32_t(verdict == Verdict::TruePositive ? band_of(truths[best].range_m)
                                                                              : band_of(candidates[c].range_m));
    if (ranked) {
      results_[c].ranked = verdict;
      results_[c].truth = verdict == Verdict::TruePositive ? best : -1;
      if (verdict == Verdict::Ignored) ++ignored_candidates_;
      else ranked_.push_back({candidates[c].score, verdict == Verdict::TruePositive, band});
    } else {
      results_[c].decided = verdict;
      if (verdict == Verdict::TruePositive) ++total_.tp, ++bands_[band].tp;
      if (verdict == Verdict::FalsePositive) ++total_.fp, ++bands_[band].fp;
    }
  }
}

PrCurve ClassificationScore::curve_of(std::uint32_t band, bool all_bands, std::uint64_t positives) const {
  std::vector<RankedDetection> list;
  list.reserve(ranked_.size());
  for (const RankedEntry& e : ranked_)
    if (all_bands || e.band == band) list.push_back({e.score, e.true_positive});
  return precision_recall(list, positives);
}

PrCurve ClassificationScore::curve() const { return curve_of(0, true, total_.humans); }

PrCurve ClassificationScore::band_curve(std::size_t band) const {
  return curve_of(std::uint32_t(band), false, bands_.at(band).humans);
}

void ClassificationScore::reset() {
  total_ = {};
  std::fill(bands_.begin(), bands_.end(), DecisionCounts{});
  ranked_.clear();
  frames_ = candidates_ = unscored_ = ignored_candidates_ = ignored_truths_ = 0;
}

}  // namespace pnlidar::eval
