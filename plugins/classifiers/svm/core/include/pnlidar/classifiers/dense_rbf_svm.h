#pragma once

// A trained two-class RBF SVM with Platt probabilities, evaluated densely: the kernel
// between every row of a frame and every support vector is one matrix product, so a frame
// of 50 clusters against 500 support vectors costs one small GEMM and 25 000 exp().
// The support vectors are floats (the scaled training rows were), but the product, the
// distances and the kernel are in double: with the authors' gamma the decision value
// sums hundreds of kernel terms of up to C each, and float arithmetic there moves
// P(human) by several 1e-5 (more with the grid's large C). Framework-free.

#include <cstddef>
#include <span>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <svm.h>

#include "pnlidar/classify/model_file.h"

namespace pnlidar::classify {

class DenseRbfSvm {
 public:
  // Scratch reused from call to call; one per thread.
  struct Workspace {
    std::vector<double> rows;  // the rows in double
    std::vector<double> gram;  // support vectors x rows
  };

  DenseRbfSvm() = default;
  // Oriented so that a positive decision value means human (+1): the coefficients, rho and
  // probB of a model whose first label is -1 are turned round. Throws std::invalid_argument
  // unless `dimension` values a row, decision sum_i coefficients[i] K(x, sv_i) - rho,
  // P(human) = 1 / (1 + exp(prob_a * decision + prob_b)).
  DenseRbfSvm(std::size_t dimension, double gamma, double rho, double prob_a, double prob_b,
              std::vector<double> coefficients, std::vector<float> support_vectors);
  // From a C-SVC, RBF, two-class LIBSVM model trained with probability estimates.
  static DenseRbfSvm from_libsvm(const svm_model& model, std::size_t dimension);

  // P(human) of `out.size()` scaled rows (row-major, dimension() values each). Equals
  // svm_predict_probability's estimate for +1, clamped to [1e-7, 1 - 1e-7] as LIBSVM does.
  void predict(std::span<const float> scaled, std::span<float> out, Workspace& ws) const;
  void decision_values(std::span<const float> scaled, std::span<double> out, Workspace& ws) const;
  // LIBSVM's sigmoid_predict and its clamp.
  static double probability(double decision, double prob_a, double prob_b);

  // {"gamma", "rho", "prob_a", "prob_b", "coefficients": [...], "support_vectors": [[...], ...]}
  nlohmann::json to_json() const;
  static DenseRbfSvm from_json(const nlohmann::json& payload, const ModelFileReader& reader, std::size_t dimension);

  std::size_t dimension() const { return dimension_; }
  std::size_t support_vectors() const { return coefficients_.size(); }
  double gamma() const { return gamma_; }
  double rho() const { return rho_; }
  double prob_a() const { return prob_a_; }
  double prob_b() const { return prob_b_; }

 private:
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  std::size_t dimension_ = 0;
  double gamma_ = 0, rho_ = 0, prob_a_ = 0, prob_b_ = 0;
  Eigen::VectorXd coefficients_;
  RowMajor sv_;               // support vectors x dimension, exactly the float values
  Eigen::VectorXd sv_norms_;  // squared norms of the support vectors
};

}  // namespace pnlidar::classify
