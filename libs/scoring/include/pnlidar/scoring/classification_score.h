#pragma once

// Scoring a human classifier's detections against labelled boxes, frame by frame, as in the
// paper's Sec. 7.3.1: PASCAL VOC matching by 3-D box overlap, counts at the classifier's own
// decision threshold, and the precision-recall curve and AP over every scored candidate,
// in total and per range band. Framework-free: the inputs are plain boxes and scores.

#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "pnlidar/scoring/precision_recall.h"

namespace pnlidar::eval {

// Axis-aligned 3-D box.
struct AxisBox {
  std::array<float, 3> min{0, 0, 0};
  std::array<float, 3> max{0, 0, 0};
};

// Intersection volume over union volume; 0 when the union is empty (degenerate boxes).
double box_iou(const AxisBox& a, const AxisBox& b);

// One cluster the classifier judged.
struct Candidate {
  AxisBox box;
  double range_m = 0;  // horizontal range of its centroid: the band of a false positive
  float score = std::numeric_limits<float>::quiet_NaN();  // P(human); NaN: not scored
  bool positive = false;                                  // the classifier's decision
};

// One labelled object a candidate may match.
struct TruthBox {
  AxisBox box;
  double range_m = 0;    // horizontal range of its centroid: its band
  bool ignored = false;  // VOC "difficult": matching it makes a candidate count as nothing
};

enum class Verdict : std::uint8_t {
  TruePositive,
  FalsePositive,
  Ignored,   // its best available overlap was with an ignored object
  Unscored,  // no score (NaN): left out of every count
  Negative,  // at the threshold only: the classifier did not call it human
};

struct CandidateResult {
  Verdict ranked = Verdict::Unscored;   // in the score ranking behind the PR curve and AP
  Verdict decided = Verdict::Unscored;  // among the candidates the classifier called human
  std::int32_t truth = -1;              // the truth it matched in the ranking, else -1
};

struct MatchRules {
  double min_iou = 0.5;                      // a match needs IoU strictly above this
  std::vector<double> band_edges{10.0, 20.0};  // metres, increasing: "0-10", "10-20", "20+"
  // A human no candidate overlaps above min_iou: a false negative (true), or left out of the
  // scored humans (false), as in a test set of labelled clusters like the paper's.
  bool unclustered_missed = true;
};

// Counts at the classifier's decision threshold.
struct DecisionCounts {
  std::uint64_t humans = 0;          // scored (not ignored) truth humans
  std::uint64_t tp = 0, fp = 0;
  // Humans no candidate overlapped above min_iou at all: among the false negatives, or, when
  // MatchRules::unclustered_missed is false, not scored and not in `humans`.
  std::uint64_t fn_unclustered = 0;
  std::uint64_t fn() const { return humans - tp; }
  // NaN when undefined (no positive decisions / no humans / nothing at all).
  double precision() const;
  double recall() const;
  double f1() const;  // 2 tp / (2 tp + fp + fn)
};

class ClassificationScore {
 public:
  // Throws std::invalid_argument when min_iou is outside [0, 1) or the edges do not increase.
  explicit ClassificationScore(MatchRules rules = {});

  // One frame. Returns a verdict per candidate, in the order given (valid until the next call).
  std::span<const CandidateResult> add_frame(std::span<const Candidate> candidates,
                                             std::span<const TruthBox> truths);

  const DecisionCounts& counts() const { return total_; }
  const DecisionCounts& band_counts(std::size_t band) const { return bands_[band]; }
  std::size_t band_count() const { return band_names_.size(); }
  const std::string& band_name(std::size_t band) const { return band_names_[band]; }
  std::size_t band_of(double range_m) const;

  // Over every frame so far. A true positive's band is its truth's, a false positive's its own.
  PrCurve curve() const;
  PrCurve band_curve(std::size_t band) const;

  std::uint64_t frames() const { return frames_; }
  std::uint64_t candidates() const { return candidates_; }
  std::uint64_t unscored() const { return unscored_; }
  std::uint64_t ignored_candidates() const { return ignored_candidates_; }
  std::uint64_t ignored_truths() const { return ignored_truths_; }

  void reset();

 private:
  struct RankedEntry {
    float score;
    bool true_positive;
    std::uint32_t band;
  };
  // Greedy matching in score order of the candidates in `order_`; fills one verdict field.
  void match(std::span<const Candidate> candidates, std::span<const TruthBox> truths, bool ranked);
  PrCurve curve_of(std::uint32_t band, bool all_bands, std::uint64_t positives) const;

  MatchRules rules_;
  std::vector<std::string> band_names_;
  DecisionCounts total_;
  std::vector<DecisionCounts> bands_;
  std::vector<RankedEntry> ranked_;
  std::uint64_t frames_ = 0, candidates_ = 0, unscored_ = 0, ignored_candidates_ = 0, ignored_truths_ = 0;
  // Per-frame scratch, reused.
  std::vector<CandidateResult> results_;
  std::vector<double> iou_;             // candidates x truths, row-major
  std::vector<std::uint32_t> order_;
  std::vector<std::uint8_t> taken_;
};

}  // namespace pnlidar::eval
