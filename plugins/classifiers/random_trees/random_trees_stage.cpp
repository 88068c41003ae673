// classifiers.random_trees: a random forest (OpenCV cv::ml::RTrees) as a drop-in for
// classifiers.svm: the same ports, resources, training and model parameters.

#include <memory>
#include <string>
#include <vector>

#include "pnlidar/classifiers/random_forest.h"
#include "pnlidar/classifiers/classifier_stage.h"
#include "pnlidar/plugin.h"

namespace pnlidar::plugins {

namespace {

class ForestModel final : public classifiers::ScaledModel {
 public:
  explicit ForestModel(classify::RandomForest forest) : forest_(std::move(forest)) {}
  std::string_view family() const override { return "random_trees"; }
  const classify::RandomForest& forest() const { return forest_; }

 protected:
  void predict_scaled(std::span<const float> scaled, std::span<float> out) const override {
    forest_.predict(scaled, out);
  }
  nlohmann::json payload_json() const override {
    return {{"trees", forest_.trees()}, {"opencv_yaml", forest_.to_text()}};
  }

 private:
  classify::RandomForest forest_;
};

class ForestBackend final : public classifiers::ClassifierBackend {
 public:
  std::string_view family() const override { return "random_trees"; }

  void configure(const Params& p) override {
    params_.trees = p.get<int>("trees");
    params_.max_depth = p.get<int>("max_depth");
    params_.min_sample_count = p.get<int>("min_sample_count");
    params_.active_vars = p.get<int>("active_vars");
  }

  std::shared_ptr<classifiers::ScaledModel> train(const classifiers::TrainingRows& rows,
                                                  std::stop_token) const override {
    auto model = std::make_shared<ForestModel>(
        classify::RandomForest::train(rows.scaled, rows.labels, rows.dimension, params_, rows.seed));
    model->training = {{"trees", params_.trees},
                       {"max_depth", params_.max_depth},
                       {"min_sample_count", params_.min_sample_count},
                       {"active_vars", params_.active_vars}};
    return model;
  }

  std::shared_ptr<classifiers::ScaledModel> load(const nlohmann::json& payload, const std::string& file,
                                                 std::uint32_t dimension) const override {
    const classify::ModelFileReader r(file);
    const auto& text = r.member(payload, "opencv_yaml", "random_trees");
    if (!text.is_string() || text.get<std::string>().empty()) r.fail("random_trees.opencv_yaml is not a non-empty string");
    const std::int64_t trees = r.integer(r.member(payload, "trees", "random_trees"), "random_trees.trees");
    try {
      auto model = std::make_shared<ForestModel>(classify::RandomForest::from_text(text.get<std::string>(), dimension));
      if (model->forest().trees() != trees)
        r.fail("random_trees.trees is " + std::to_string(trees) + " but the forest has " +
               std::to_string(model->forest().trees()));
      return model;
    } catch (const std::invalid_argument& e) {
      r.fail(e.what());
    }
  }

 private:
  classify::ForestParams params_;
};

}  // namespace

class RandomTreesStage : public classifiers::ClassifierStage {
 public:
  static void declare(Contract& c) {
    classifiers::declare_classifier(
        c, "Human classifier: random forest (OpenCV RTrees), P(human) = fraction of trees voting human");
    c.param<std::int64_t>("trees", 100).range(1, 10000).doc("trees in the forest");
    c.param<std::int64_t>("max_depth", 12).range(1, 64).doc("deepest a tree may grow");
    c.param<std::int64_t>("min_sample_count", 2).range(1, 1000000)
        .doc("a node with fewer training samples is not split");
    c.param<std::int64_t>("active_vars", 0).range(0, 1000000)
        .doc("features drawn at random at each split; 0: sqrt(dimension)");
  }

  static void validate(const Params& p, std::vector<ParamIssue>& issues) { classifiers::validate_classifier(p, issues); }

  RandomTreesStage() : ClassifierStage(std::make_shared<ForestBackend>()) {}
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(classifiers_random_trees, "Random-forest human classifier (OpenCV RTrees), with online retraining") {
  registrar.add<pnlidar::plugins::RandomTreesStage>("classifiers.random_trees");
}
