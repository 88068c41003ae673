// classifiers.svm: C-SVC with an RBF kernel and Platt probabilities (LIBSVM), the paper's
// human classifier (Sec. 5.1), predicted densely (pnlidar/classifiers/dense_rbf_svm.h).

#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "pnlidar/classifiers/dense_rbf_svm.h"
#include "pnlidar/classifiers/libsvm_training.h"
#include "pnlidar/classifiers/classifier_stage.h"
#include "pnlidar/classify/balance.h"
#include "pnlidar/plugin.h"

namespace pnlidar::plugins {

namespace {

class SvmModel final : public classifiers::ScaledModel {
 public:
  explicit SvmModel(classify::DenseRbfSvm svm) : svm_(std::move(svm)) {}
  std::string_view family() const override { return "svm"; }
  const classify::DenseRbfSvm& svm() const { return svm_; }

 protected:
  void predict_scaled(std::span<const float> scaled, std::span<float> out) const override {
    thread_local classify::DenseRbfSvm::Workspace workspace;
    svm_.predict(scaled, out, workspace);
  }
  nlohmann::json payload_json() const override { return svm_.to_json(); }

 private:
  classify::DenseRbfSvm svm_;
};

classify::GridSpec grid_spec(const Params& p) {
  const auto c = p.get<std::vector<double>>("grid_log2_c");
  const auto g = p.get<std::vector<double>>("grid_log2_gamma");
  classify::GridSpec spec;
  spec.log2_c = classify::grid_range(c.at(0), c.at(1), c.at(2));
  spec.log2_gamma = classify::grid_range(g.at(0), g.at(1), g.at(2));
  spec.folds = p.get<int>("grid_folds");
  spec.by_group = p.get<std::string>("grid_folds_by") == "track";
  spec.score = p.get<std::string>("grid_score") == "ap" ? classify::GridScore::AveragePrecision
                                                        : classify::GridScore::Accuracy;
  spec.threads = p.get<int>("grid_threads");
  return spec;
}

class SvmBackend final : public classifiers::ClassifierBackend {
 public:
  std::string_view family() const override { return "svm"; }

  void configure(const Params& p) override {
    params_.C = p.get<double>("C");
    params_.gamma = p.get<double>("gamma");
    grid_ = p.get<bool>("grid_search");
    grid_min_samples_ = std::size_t(p.get<std::int64_t>("grid_min_samples"));
    spec_ = grid_spec(p);
  }

  std::shared_ptr<classifiers::ScaledModel> train(const classifiers::TrainingRows& rows,
                                                  std::stop_token stop) const override {
    auto problem = std::make_shared<const classify::LibsvmProblem>(rows.scaled, rows.labels, rows.dimension);
    classify::SvmParams params = params_;
    // Cross validation over a handful of samples picks cells at random: the fixed C and gamma
    // serve until both classes have enough rows.
    const std::size_t positives = std::size_t(std::count_if(rows.labels.begin(), rows.labels.end(), [](auto l) { return l > 0; }));
    const std::size_t smaller = std::min(positives, rows.labels.size() - positives);
    const bool grid = grid_ && smaller >= grid_min_samples_;
    nlohmann::json facts = {{"grid_search", grid}};
    if (grid_ && !grid) facts["grid_skipped"] = fmt::format("{} rows in the smaller class, below grid_min_samples", smaller);
    if (grid) {
      const classify::GridResult g = classify::grid_search(*problem, params, spec_, classify::mix_seed(rows.seed, 1),
                                                           [&] { return stop.stop_requested(); }, rows.groups);
      params.C = g.C;
      params.gamma = g.gamma;
      facts["cv_accuracy"] = g.accuracy;
      facts["cv_average_precision"] = g.average_precision;
      facts["grid_score"] = spec_.score == classify::GridScore::Accuracy ? "accuracy" : "ap";
      facts["cv_folds"] = spec_.folds;
      facts["cv_folds_by"] = spec_.by_group && !rows.groups.empty() ? "track" : "sample";
      facts["grid_cells"] = g.cells.size();
    }
    const classify::LibsvmModel trained = classify::train_libsvm(problem, params, true, classify::mix_seed(rows.seed, 2));
    auto model = std::make_shared<SvmModel>(classify::DenseRbfSvm::from_libsvm(trained.get(), rows.dimension));
    facts["C"] = params.C;
    facts["gamma"] = params.gamma;
    facts["support_vectors"] = model->svm().support_vectors();
    model->training = std::move(facts);
    return model;
  }

  std::shared_ptr<classifiers::ScaledModel> load(const nlohmann::json& payload, const std::string& file,
                                                 std::uint32_t dimension) const override {
    return std::make_shared<SvmModel>(classify::DenseRbfSvm::from_json(payload, classify::ModelFileReader(file), dimension));
  }

 private:
  classify::SvmParams params_;
  bool grid_ = false;
  std::size_t grid_min_samples_ = 0;
  classify::GridSpec spec_;
};

}  // namespace

class SvmStage : public classifiers::ClassifierStage {
 public:
  static void declare(Contract& c) {
    classifiers::declare_classifier(
        c, "Human classifier: C-SVC, RBF kernel, Platt probabilities (LIBSVM), features scaled to [-1, 1]");
    c.param<double>("C", 8.0).above(0).doc("soft-margin penalty (the authors' 8); replaced by the grid's choice with grid_search");
    c.param<double>("gamma", 0.02).above(0)
        .doc("RBF kernel width exp(-gamma |x - y|^2) on scaled features (the authors' 0.02)");
    c.param<bool>("grid_search", false)
        .doc("choose C and gamma by cross validation at every training, as libsvm's grid.py");
    c.param("grid_log2_c", std::vector<double>{-5, 15, 2}).length(3, 3)
        .doc("[begin, end, step] of log2 C in the grid (end included)");
    c.param("grid_log2_gamma", std::vector<double>{3, -15, -2}).length(3, 3)
        .doc("[begin, end, step] of log2 gamma in the grid (end included)");
    c.param<std::int64_t>("grid_min_samples", 20).at_least(0)
        .doc("the grid runs only when both classes have at least this many training rows; below, C and gamma as given");
    c.param("grid_score", "accuracy").choices({"accuracy", "ap"})
        .doc("what picks the grid's cell: accuracy (grid.py's) or ap, the average precision of the held-out "
             "decision values, which on easy rows does not leave the choice to a handful of samples");
    c.param("grid_folds_by", "sample").choices({"sample", "track"})
        .doc("how the grid's folds are drawn: sample, each row on its own (grid.py); track, every sample of one "
             "track in one fold (rows of no track each on their own), so that the many near-copies an expert takes "
             "from one object do not let the cross validation reward memorising them");
    c.param<std::int64_t>("grid_folds", 5).range(2, 20).doc("cross-validation folds of the grid search");
    c.param<std::int64_t>("grid_threads", 2).range(1, 64)
        .doc("threads of the grid search, inside the training task");
  }

  static void validate(const Params& p, std::vector<ParamIssue>& issues) {
    classifiers::validate_classifier(p, issues);
    for (const char* name : {"grid_log2_c", "grid_log2_gamma"}) {
      const auto v = p.get<std::vector<double>>(name);
      if (v.size() != 3) continue;
      if (v[2] == 0) issues.push_back({name, "the step must not be 0"});
      else if ((v[1] - v[0]) / v[2] < 0) issues.push_back({name, "the step goes away from the end: the grid would be empty"});
      else if ((v[1] - v[0]) / v[2] > 1000) issues.push_back({name, "more than 1000 grid values"});
    }
  }

  SvmStage() : ClassifierStage(std::make_shared<SvmBackend>()) {}
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(classifiers_svm, "SVM human classifier (LIBSVM, dense RBF prediction), with online retraining") {
  registrar.add<pnlidar::plugins::SvmStage>("classifiers.svm");
}
