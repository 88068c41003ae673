#include "learning_contract.h"

#include <fmt/format.h>

#include "pnlidar/types/detections.h"
#include "pnlidar/types/ground_truth.h"
#include "pnlidar/types/model.h"
#include "pnlidar/types/samples.h"
#include "pnlidar/sequence_range.h"

namespace pnlidar::plugins {

void declare_learning_evaluator(Contract& c) {
  c.doc(
       "Online learning per round: P-N experts' precision/recall, eigenvalues of eq. (14), held-out AP "
       "(paper Sec. 7.2-7.3, Table 5, Fig. 15)")
      .category(Category::Evaluator);
  c.input<Detections>("detections", "the classifier's verdicts; rounds are the runs of equal model_round");
  c.input<GroundTruth>("truth", "labelled objects of the same scan");
  c.input<SampleBatch>("p_samples", "the P-expert's samples (origins: sequence and cluster)").optional_port();
  c.input<SampleBatch>("n_samples", "the N-expert's samples (origins: sequence and cluster)").optional_port();
  c.reads<ClassifierModel>("model", "each new model is scored on the held-out frames");
  c.reads<TrainingSet>("training_set", "the samples each round was trained on");
  c.reads<EarlierModels>("earlier_models", "resumed runs: the models of the rounds before the restart, scored too");
  c.reads<ModelVerdict>("gate", "the classifier's decision on each round's model: a model it did not use is scored too");
  c.param<std::vector<std::string>>("classes", {"pedestrian"}).doc("truth classes that are humans");
  c.param<std::vector<std::string>>("ignore_classes", {"group"})
      .doc(
          "truth classes a cluster may overlap without being either (not in alpha/beta, samples on it ambiguous; "
          "VOC 'difficult' on the held-out frames)");
  c.param<double>("min_iou", 0.5)
      .at_least(0)
      .below(1)
      .doc("a cluster is an object when their 3-D box IoU is above this");
  c.param<std::int64_t>("history_frames", 3000)
      .at_least(1)
      .unit("frames")
      .doc("frames whose clusters' true labels are kept for late samples; older ones make samples unverifiable");
  c.param("recall_counts", "all")
      .choices({"all", "corrections"})
      .doc(
          "numerators of R+ and R-: every true sample (eq. 15 as printed) or only those that corrected the "
          "classifier's decision at their frame (Kalal et al.)");
  c.param<bool>("check_rows", true)
      .doc("a sample whose feature row differs from its cluster's is unverifiable (row_mismatch), not trusted");
  declare_sequence_range(c, "test_sequence_range", /*may_be_empty=*/true)
      .doc("[first, last] header.sequence of the held-out frames (last -1: no end); [] = no held-out scoring");
  c.param<bool>("count_test_frames", false).doc("held-out frames also count in the rounds' frames, alpha and beta");
  c.param<double>("threshold", 0.5)
      .range(0, 1)
      .unit("probability")
      .doc("held-out decisions: human when P(human) > threshold");
  c.param<std::int64_t>("min_points", 5).at_least(0).doc("held-out humans with fewer points are ignored");
  c.param<std::int64_t>("max_visibility", 1).range(0, 2).doc("held-out humans seen worse than this are ignored");
  c.param<std::vector<double>>("range", {0.0, 0.0})
      .length(2, 2)
      .at_least(0)
      .unit("m")
      .doc("[min, max] horizontal range of the held-out humans scored, others ignored; max 0 = no limit");
  c.param<bool>("sample_log", false)
      .doc(
          "write <stage>_samples.csv: every expert sample with its round, frame, cluster, track and verdict against "
          "the truth");
  c.param("unclustered", "ignored")
      .choices({"missed", "ignored"})
      .doc(
          "a held-out human no cluster overlaps: a false negative (missed) or not scored (ignored: the paper's "
          "test set of labelled clusters)");
}

void validate_learning_evaluator(const Params& p, std::vector<ParamIssue>& issues) {
  check_sequence_range(p, "test_sequence_range", issues);
  const auto range = p.get<std::vector<double>>("range");
  if (range[1] != 0 && range[1] <= range[0])
    issues.push_back({"range", fmt::format("max {} must be above min {} (or 0 for no limit)", range[1], range[0])});
  const auto classes = p.get<std::vector<std::string>>("classes");
  if (classes.empty()) issues.push_back({"classes", "at least one truth class must count as human"});
  for (const auto& c : p.get<std::vector<std::string>>("ignore_classes"))
    if (contains(classes, c)) issues.push_back({"ignore_classes", "'" + c + "' is also in classes"});
}

}  // namespace pnlidar::plugins
