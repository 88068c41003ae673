#pragma once

// Training C-SVC with an RBF kernel through LIBSVM, k-fold cross validation on seeded
// stratified folds, and libsvm's grid search (grid.py) over C and gamma. Framework-free.

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include <svm.h>

namespace pnlidar::classify {

struct SvmParams {
  double C = 8;        // the authors' value (object3d_detector_ol.cpp)
  double gamma = 0.02;
  double eps = 1e-3;   // LIBSVM's default stopping tolerance
  double cache_mb = 100;
};

// Scaled rows as LIBSVM nodes (zeros left out, as in its sparse format), with the problem
// that points into them. Immutable once built; any number of trainings may share it.
class LibsvmProblem {
 public:
  LibsvmProblem(std::span<const float> scaled, std::span<const std::int8_t> labels, std::size_t dimension);
  LibsvmProblem(const LibsvmProblem&) = delete;
  LibsvmProblem& operator=(const LibsvmProblem&) = delete;

  std::size_t rows() const { return y_.size(); }
  std::size_t dimension() const { return dimension_; }
  double label(std::size_t i) const { return y_[i]; }
  svm_node* row(std::size_t i) const { return x_[i]; }
  // The whole problem, or the rows `subset` (no copy of the nodes).
  svm_problem whole() const;
  svm_problem subset(std::span<const std::uint32_t> rows, std::vector<double>& y, std::vector<svm_node*>& x) const;

 private:
  std::size_t dimension_;
  std::vector<svm_node> nodes_;
  std::vector<svm_node*> x_;
  std::vector<double> y_;
};

// A trained svm_model. LIBSVM's support vectors point into the training nodes, so the
// model keeps its problem alive.
class LibsvmModel {
 public:
  LibsvmModel(std::shared_ptr<const LibsvmProblem> problem, svm_model* model);
  ~LibsvmModel();
  LibsvmModel(LibsvmModel&& o) noexcept : problem_(std::move(o.problem_)), model_(o.model_) { o.model_ = nullptr; }
  LibsvmModel(const LibsvmModel&) = delete;
  LibsvmModel& operator=(const LibsvmModel&) = delete;
  LibsvmModel& operator=(LibsvmModel&&) = delete;

  const svm_model& get() const { return *model_; }

 private:
  std::shared_ptr<const LibsvmProblem> problem_;
  svm_model* model_;
};

// Trains on the whole problem. With `probability`, LIBSVM fits Platt's sigmoid on an
// internal 5-fold cross validation drawn with rand(): it is seeded with `seed` under a
// process-wide lock, so the same rows and seed give the same model. Throws
// std::invalid_argument with LIBSVM's reason when the parameters are refused.
LibsvmModel train_libsvm(std::shared_ptr<const LibsvmProblem> problem, const SvmParams& params, bool probability,
                         std::uint64_t seed);

// The fold (0..folds-1) of every row: each class shuffled with `seed` and dealt round
// robin, so every fold holds its share of both classes. The same for every grid cell.
std::vector<int> stratified_folds(const LibsvmProblem& problem, int folds, std::uint64_t seed);
// The same, but every row of one group (`groups[i]`, e.g. a track id) in one fold: the groups,
// shuffled with `seed`, largest first, each to the fold with the fewest rows of its first row's
// class. Near-copies of one object then never sit on both sides of a fold's split, and the
// cross validation measures how well a model does on objects it has not seen.
std::vector<int> grouped_folds(const LibsvmProblem& problem, std::span<const std::int64_t> groups, int folds,
                               std::uint64_t seed);
// Rows predicted right in a k-fold cross validation (LIBSVM's plain decision, no probability).
std::uint32_t cross_validation_correct(const LibsvmProblem& problem, const SvmParams& params,
                                       std::span<const int> folds, int fold_count);
// Every row's decision value from the model of the folds it was not in (> 0: human).
std::vector<double> cross_validation_decisions(const LibsvmProblem& problem, const SvmParams& params,
                                               std::span<const int> folds, int fold_count);

// grid.py's range: begin, begin + step, ... while not past end (end included).
std::vector<double> grid_range(double begin, double end, double step);

// What a grid cell is judged by. Accuracy: grid.py's. On easy rows many cells are right on all but
// a handful, and which wins is chance; the average precision of the held-out decision values also
// counts how far each row lies on its side, and ties far less.
enum class GridScore { Accuracy, AveragePrecision };

struct GridSpec {
  GridScore score = GridScore::Accuracy;
  bool by_group = false;  // grouped_folds (with the problem's groups) instead of stratified_folds
  std::vector<double> log2_c = grid_range(-5, 15, 2);
  std::vector<double> log2_gamma = grid_range(3, -15, -2);
  int folds = 5;
  int threads = 2;
};

struct GridCell {
  double log2_c = 0, log2_gamma = 0;
  std::uint32_t correct = 0;
  double average_precision = 0;  // of the held-out decision values
};

struct GridResult {
  double C = 0, gamma = 0;
  double accuracy = 0;  // cross-validation accuracy of the chosen pair, in [0, 1]
  double average_precision = 0;  // and its held-out decision values' average precision
  std::vector<GridCell> cells;
};

// Every (C, gamma) pair of the grid by cross validation on `threads` threads; the best
// score (spec.score) wins, ties going to the smaller C, then the smaller gamma (the same answer
// whatever the threads' order). `stop` is polled between cells; when it returns true the
// search throws std::runtime_error.
GridResult grid_search(const LibsvmProblem& problem, const SvmParams& base, const GridSpec& spec, std::uint64_t seed,
                       const std::function<bool()>& stop = {}, std::span<const std::int64_t> groups = {});

// svm_predict_probability's P(+1) for one scaled row: the reference the dense predictor
// is tested and benchmarked against. Reuses its node buffer.
class LibsvmReference {
 public:
  explicit LibsvmReference(const svm_model& model);
  double probability(std::span<const float> scaled_row);
  double decision_value(std::span<const float> scaled_row);

 private:
  void fill(std::span<const float> row);
  const svm_model& model_;
  int positive_index_ = 0;
  std::vector<svm_node> nodes_;
};

}  // namespace pnlidar::classify
