// The dense predictor against LIBSVM's own svm_predict_probability, and its model file payload.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "pnlidar/classifiers/dense_rbf_svm.h"
#include "pnlidar/classifiers/libsvm_training.h"
#include "pnlidar/classify/feature_scaling.h"
#include "synthetic_samples.h"

namespace pnlidar::classify {
namespace {

using testing::Samples;

struct Fixture {
  std::shared_ptr<const LibsvmProblem> problem;
  std::unique_ptr<LibsvmModel> model;
  MinMaxScaling scaling;
};

Fixture train(const Samples& data, const SvmParams& params = {}) {
  Fixture f;
  f.scaling = MinMaxScaling::fit(data.values, data.dimension);
  std::vector<float> s(data.values.size());
  f.scaling.apply(data.values, s);
  f.problem = std::make_shared<LibsvmProblem>(s, data.labels, data.dimension);
  f.model = std::make_unique<LibsvmModel>(train_libsvm(f.problem, params, true, 3));
  return f;
}

// Largest |dense - libsvm| over the rows.
double max_difference(const svm_model& model, const DenseRbfSvm& dense, const std::vector<float>& rows) {
  const std::size_t d = dense.dimension(), n = rows.size() / d;
  std::vector<float> p(n);
  DenseRbfSvm::Workspace ws;
  dense.predict(rows, p, ws);
  LibsvmReference ref(model);
  double worst = 0;
  for (std::size_t i = 0; i < n; ++i)
    worst = std::max(worst, std::abs(double(p[i]) - ref.probability({rows.data() + i * d, d})));
  return worst;
}

std::vector<float> uniform_rows(std::size_t n, std::size_t d, double lo, double hi, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<float> v(n * d);
  for (float& x : v) x = float(u(rng));
  return v;
}

TEST(DenseRbfSvm, EqualsLibsvmOnRandomRows) {
  const Samples data = testing::gaussian_blobs(120, 120, 10, 3.0, 1);
  const Fixture f = train(data);
  const DenseRbfSvm dense = DenseRbfSvm::from_libsvm(f.model->get(), 10);
  EXPECT_EQ(dense.support_vectors(), std::size_t(f.model->get().l));
  // Scaled-space rows, inside and outside the training range (no clipping).
  EXPECT_LT(max_difference(f.model->get(), dense, uniform_rows(300, 10, -1.5, 1.5, 2)), 1e-5);
  // More rows than one block of the predictor.
  EXPECT_LT(max_difference(f.model->get(), dense, uniform_rows(130, 10, -1, 1, 3)), 1e-5);
}

TEST(DenseRbfSvm, EqualsLibsvmOnRealisticFeaturesWithHundredsOfSupportVectors) {
  const Samples train_set = testing::realistic_features(500, 500, 4);
  const Samples test_set = testing::realistic_features(200, 200, 5);
  const Fixture f = train(train_set);
  const DenseRbfSvm dense = DenseRbfSvm::from_libsvm(f.model->get(), 71);
  EXPECT_GT(dense.support_vectors(), 200u);
  std::vector<float> rows(test_set.values.size());
  f.scaling.apply(test_set.values, rows);
  EXPECT_LT(max_difference(f.model->get(), dense, rows), 1e-5);
}

TEST(DenseRbfSvm, EqualsLibsvmForALargeGammaAndC) {
  const Samples data = testing::concentric(100, 100, 6, 7);
  SvmParams p;
  p.C = 512;
  p.gamma = 4;
  const Fixture f = train(data, p);
  const DenseRbfSvm dense = DenseRbfSvm::from_libsvm(f.model->get(), 6);
  EXPECT_LT(max_difference(f.model->get(), dense, uniform_rows(200, 6, -1, 1, 8)), 1e-5);
}

TEST(DenseRbfSvm, HandlesAModelWhoseFirstLabelIsMinusOne) {
  // LIBSVM itself always puts +1 first for +-1 labels; a model from elsewhere (or an older
  // LIBSVM) may not. Turn a trained model round by hand: same classifier, other order.
  const Samples data = testing::gaussian_blobs(50, 50, 4, 3.0, 9);
  Fixture f = train(data);
  svm_model flipped = f.model->get();
  std::vector<int> labels = {-1, 1};
  std::vector<double> coef(f.model->get().sv_coef[0], f.model->get().sv_coef[0] + flipped.l);
  for (double& c : coef) c = -c;
  double* coef_rows[1] = {coef.data()};
  double rho = -f.model->get().rho[0];
  double prob_b = -f.model->get().probB[0];
  flipped.label = labels.data();
  flipped.sv_coef = coef_rows;
  flipped.rho = &rho;
  flipped.probB = &prob_b;
  const auto rows = uniform_rows(100, 4, -1.2, 1.2, 10);
  LibsvmReference original(f.model->get()), turned(flipped);
  for (std::size_t i = 0; i < 100; ++i)  // the hand-turned model is the same classifier
    ASSERT_NEAR(original.probability({rows.data() + i * 4, 4}), turned.probability({rows.data() + i * 4, 4}), 1e-12);
  const DenseRbfSvm dense = DenseRbfSvm::from_libsvm(flipped, 4);
  EXPECT_LT(max_difference(flipped, dense, rows), 1e-5);
  EXPECT_NEAR(dense.rho(), f.model->get().rho[0], 1e-15);
}

TEST(DenseRbfSvm, ClampsProbabilitiesAsLibsvmDoes) {
  EXPECT_DOUBLE_EQ(DenseRbfSvm::probability(1e6, -1, 0), 1 - 1e-7);
  EXPECT_DOUBLE_EQ(DenseRbfSvm::probability(-1e6, -1, 0), 1e-7);
  EXPECT_DOUBLE_EQ(DenseRbfSvm::probability(0, -1, 0), 0.5);
  EXPECT_NEAR(DenseRbfSvm::probability(2, -1.5, 0.5), 1 / (1 + std::exp(-2.5)), 1e-15);
}

TEST(DenseRbfSvm, JsonRoundTripGivesIdenticalPredictions) {
  const Samples data = testing::realistic_features(150, 150, 11);
  const Fixture f = train(data);
  const DenseRbfSvm dense = DenseRbfSvm::from_libsvm(f.model->get(), 71);
  const DenseRbfSvm back =
      DenseRbfSvm::from_json(nlohmann::json::parse(dense.to_json().dump()), ModelFileReader("m.json"), 71);
  const auto rows = uniform_rows(60, 71, -1, 1, 12);
  std::vector<float> a(60), b(60);
  DenseRbfSvm::Workspace ws;
  dense.predict(rows, a, ws);
  back.predict(rows, b, ws);
  EXPECT_EQ(a, b);
}

std::string refusal(nlohmann::json payload, std::size_t dimension = 2) {
  try {
    DenseRbfSvm::from_json(payload, ModelFileReader("m.json"), dimension);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "accepted";
}

TEST(DenseRbfSvm, RefusesABrokenPayloadNamingTheFile) {
  const nlohmann::json good = {{"gamma", 0.5}, {"rho", 0.1}, {"prob_a", -2.0}, {"prob_b", 0.0},
                               {"coefficients", {1.0, -1.0}}, {"support_vectors", {{0.0, 1.0}, {1.0, 0.0}}}};
  EXPECT_EQ(refusal(good), "accepted");
  auto with = [&](const char* key, nlohmann::json v) {
    nlohmann::json j = good;
    j[key] = std::move(v);
    return refusal(j);
  };
  EXPECT_EQ(with("support_vectors", {{0.0, 1.0}, {1.0}}),
            "model file 'm.json': svm.support_vectors[1] has 1 values, but the model needs 2");
  EXPECT_EQ(with("support_vectors", {{0.0, 1.0}}),
            "model file 'm.json': svm.support_vectors must be an array of 2 vectors, one per coefficient");
  EXPECT_EQ(with("coefficients", {1.0, nullptr}),
            "model file 'm.json': svm.coefficients[1] is null, not a finite number (NaN and infinity are written as null)");
  EXPECT_EQ(with("gamma", 0.0), "model file 'm.json': svm.gamma must be > 0");
  nlohmann::json missing = good;
  missing.erase("rho");
  EXPECT_EQ(refusal(missing), "model file 'm.json': svm has no \"rho\"");
}

TEST(DenseRbfSvm, AnEmptyFrameIsFine) {
  const DenseRbfSvm dense(2, 0.5, 0, -1, 0, {1.0}, {0.0f, 0.0f});
  DenseRbfSvm::Workspace ws;
  std::vector<float> none;
  dense.predict({}, none, ws);
  std::vector<float> one(1);
  EXPECT_THROW(dense.predict(std::vector<float>{1, 2, 3}, one, ws), std::invalid_argument);
}

}  // namespace
}  // namespace pnlidar::classify
