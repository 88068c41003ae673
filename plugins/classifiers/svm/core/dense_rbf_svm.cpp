#include "pnlidar/classifiers/dense_rbf_svm.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pnlidar::classify {

namespace {
constexpr double kMinProbability = 1e-7;  // LIBSVM's min_prob in svm_predict_probability
}

DenseRbfSvm::DenseRbfSvm(std::size_t dimension, double gamma, double rho, double prob_a, double prob_b,
                         std::vector<double> coefficients, std::vector<float> support_vectors)
    : dimension_(dimension), gamma_(gamma), rho_(rho), prob_a_(prob_a), prob_b_(prob_b) {
  if (dimension == 0) throw std::invalid_argument("svm: the dimension is 0");
  if (coefficients.empty()) throw std::invalid_argument("svm: no support vectors");
  if (support_vectors.size() != coefficients.size() * dimension)
    throw std::invalid_argument("svm: " + std::to_string(support_vectors.size()) + " support vector values are not " +
                                std::to_string(coefficients.size()) + " vectors of dimension " +
                                std::to_string(dimension));
  if (!(gamma > 0) || !std::isfinite(gamma)) throw std::invalid_argument("svm: gamma must be a finite number > 0");
  for (double v : {rho, prob_a, prob_b})
    if (!std::isfinite(v)) throw std::invalid_argument("svm: rho, probA and probB must be finite");
  const std::size_t m = coefficients.size();
  coefficients_ = Eigen::Map<const Eigen::VectorXd>(coefficients.data(), Eigen::Index(m));
  using FloatRows = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  sv_ = Eigen::Map<const FloatRows>(support_vectors.data(), Eigen::Index(m), Eigen::Index(dimension)).cast<double>();
  if (!coefficients_.allFinite() || !sv_.allFinite())
    throw std::invalid_argument("svm: a coefficient or support vector value is not finite");
  sv_norms_ = sv_.rowwise().squaredNorm();
}

DenseRbfSvm DenseRbfSvm::from_libsvm(const svm_model& model, std::size_t dimension) {
  if (model.param.svm_type != C_SVC || model.param.kernel_type != RBF)
    throw std::invalid_argument("svm: the LIBSVM model is not a C-SVC with an RBF kernel");
  if (model.nr_class != 2) throw std::invalid_argument("svm: the LIBSVM model is not a two-class model");
  if (!model.probA || !model.probB)
    throw std::invalid_argument("svm: the LIBSVM model was trained without probability estimates");
  const int first = model.label[0], second = model.label[1];
  if (!((first == 1 && second == -1) || (first == -1 && second == 1)))
    throw std::invalid_argument("svm: the LIBSVM model's labels are not +1 and -1");
  // LIBSVM's decision value favours label[0]; P(label[0]) = 1 / (1 + exp(A f + B)). With
  // -1 first, f' = -f favours +1, and P(+1) = 1 - P(-1) = 1 / (1 + exp(A f' - B)).
  const double sign = first == 1 ? 1.0 : -1.0;
  const std::size_t m = std::size_t(model.l);
  std::vector<double> coefficients(m);
  std::vector<float> vectors(m * dimension, 0.0f);
  for (std::size_t i = 0; i < m; ++i) {
    coefficients[i] = sign * model.sv_coef[0][i];
    for (const svm_node* n = model.SV[i]; n->index != -1; ++n) {
      if (n->index < 1 || std::size_t(n->index) > dimension)
        throw std::invalid_argument("svm: support vector " + std::to_string(i) + " has index " +
                                    std::to_string(n->index) + " beyond the dimension " + std::to_string(dimension));
      // The training nodes were floats, so this is exact.
      vectors[i * dimension + std::size_t(n->index - 1)] = float(n->value);
    }
  }
  return DenseRbfSvm(dimension, model.param.gamma, sign * model.rho[0], model.probA[0], sign * model.probB[0],
                     std::move(coefficients), std::move(vectors));
}

double DenseRbfSvm::probability(double decision, double prob_a, double prob_b) {
  const double f = decision * prob_a + prob_b;
  // As LIBSVM's sigmoid_predict: the form that avoids exp() overflow on either side.
  const double p = f >= 0 ? std::exp(-f) / (1.0 + std::exp(-f)) : 1.0 / (1.0 + std::exp(f));
  return std::clamp(p, kMinProbability, 1.0 - kMinProbability);
}

void DenseRbfSvm::decision_values(std::span<const float> scaled, std::span<double> out, Workspace& ws) const {
  const std::size_t n = out.size();
  if (scaled.size() != n * dimension_)
    throw std::invalid_argument("svm: " + std::to_string(scaled.size()) + " values are not " + std::to_string(n) +
                                " rows of dimension " + std::to_string(dimension_));
  if (n == 0) return;
  const Eigen::Index m = sv_.rows();
  if (ws.rows.size() < n * dimension_) ws.rows.resize(n * dimension_);
  if (ws.gram.size() < std::size_t(m) * n) ws.gram.resize(std::size_t(m) * n);
  Eigen::Map<RowMajor> x(ws.rows.data(), Eigen::Index(n), Eigen::Index(dimension_));
  x = Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          scaled.data(), Eigen::Index(n), Eigen::Index(dimension_)).cast<double>();
  Eigen::Map<Eigen::MatrixXd> gram(ws.gram.data(), m, Eigen::Index(n));
  gram.noalias() = sv_ * x.transpose();
  for (std::size_t j = 0; j < n; ++j) {
    const double x_norm = x.row(Eigen::Index(j)).squaredNorm();
    auto k = gram.col(Eigen::Index(j)).array();
    // |x - s|^2 = |x|^2 + |s|^2 - 2 x.s, never below 0 despite rounding.
    k = ((2.0 * k - sv_norms_.array() - x_norm) * gamma_).min(0.0).exp();
    out[j] = coefficients_.dot(k.matrix()) - rho_;
  }
}

void DenseRbfSvm::predict(std::span<const float> scaled, std::span<float> out, Workspace& ws) const {
  const std::size_t n = out.size();
  if (scaled.size() != n * dimension_)
    throw std::invalid_argument("svm: " + std::to_string(scaled.size()) + " values are not " + std::to_string(n) +
                                " rows of dimension " + std::to_string(dimension_));
  // Decision values stay in double, a block of rows at a time in a stack buffer.
  constexpr std::size_t kBlock = 64;
  double decisions[kBlock];
  for (std::size_t start = 0; start < n; start += kBlock) {
    const std::size_t count = std::min(kBlock, n - start);
    decision_values(scaled.subspan(start * dimension_, count * dimension_), std::span<double>(decisions, count), ws);
    for (std::size_t j = 0; j < count; ++j) out[start + j] = float(probability(decisions[j], prob_a_, prob_b_));
  }
}

nlohmann::json DenseRbfSvm::to_json() const {
  nlohmann::json vectors = nlohmann::json::array();
  for (Eigen::Index i = 0; i < sv_.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < sv_.cols(); ++j) row.push_back(sv_(i, j));  // a float's value
    vectors.push_back(std::move(row));
  }
  return {{"gamma", gamma_},
          {"rho", rho_},
          {"prob_a", prob_a_},
          {"prob_b", prob_b_},
          {"decision", "sum_i coefficients[i] exp(-gamma |x - support_vectors[i]|^2) - rho; > 0 favours human"},
          {"coefficients", std::vector<double>(coefficients_.data(), coefficients_.data() + coefficients_.size())},
          {"support_vectors", std::move(vectors)}};
}

DenseRbfSvm DenseRbfSvm::from_json(const nlohmann::json& payload, const ModelFileReader& r, std::size_t dimension) {
  const double gamma = r.number(r.member(payload, "gamma", "svm"), "svm.gamma");
  if (!(gamma > 0)) r.fail("svm.gamma must be > 0");
  const double rho = r.number(r.member(payload, "rho", "svm"), "svm.rho");
  const double prob_a = r.number(r.member(payload, "prob_a", "svm"), "svm.prob_a");
  const double prob_b = r.number(r.member(payload, "prob_b", "svm"), "svm.prob_b");
  const auto& coef_json = r.member(payload, "coefficients", "svm");
  if (!coef_json.is_array() || coef_json.empty()) r.fail("svm.coefficients is not a non-empty array");
  std::vector<double> coefficients = r.numbers(coef_json, "svm.coefficients", coef_json.size());
  const auto& sv_json = r.member(payload, "support_vectors", "svm");
  if (!sv_json.is_array() || sv_json.size() != coefficients.size())
    r.fail("svm.support_vectors must be an array of " + std::to_string(coefficients.size()) +
           " vectors, one per coefficient");
  std::vector<float> vectors;
  vectors.reserve(coefficients.size() * dimension);
  for (std::size_t i = 0; i < sv_json.size(); ++i) {
    // numbers() checks that each vector has exactly `dimension` values.
    for (double v : r.numbers(sv_json[i], "svm.support_vectors[" + std::to_string(i) + "]", dimension))
      vectors.push_back(float(v));
  }
  try {
    return DenseRbfSvm(dimension, gamma, rho, prob_a, prob_b, std::move(coefficients), std::move(vectors));
  } catch (const std::invalid_argument& e) {
    r.fail(e.what());
  }
}

}  // namespace pnlidar::classify
