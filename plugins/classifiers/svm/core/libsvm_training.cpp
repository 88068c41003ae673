#include "pnlidar/classifiers/libsvm_training.h"

#include "pnlidar/classify/average_precision.h"

#include <algorithm>
#include <array>
#include <map>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>

#include "pnlidar/classify/balance.h"

namespace pnlidar::classify {

namespace {

void quiet(const char*) {}

// LIBSVM prints its progress to stdout unless told otherwise; once per process.
void silence_libsvm() {
  static std::once_flag once;
  std::call_once(once, [] { svm_set_print_string_function(&quiet); });
}

// rand() is LIBSVM's only source of randomness (Platt's internal folds); one lock per
// process keeps a seeded training from sharing it with another.
std::mutex& rand_mutex() {
  static std::mutex m;
  return m;
}

svm_parameter libsvm_parameter(const SvmParams& p, bool probability) {
  svm_parameter q{};
  q.svm_type = C_SVC;
  q.kernel_type = RBF;
  q.degree = 3;
  q.gamma = p.gamma;
  q.coef0 = 0;
  q.cache_size = p.cache_mb;
  q.eps = p.eps;
  q.C = p.C;
  q.nr_weight = 0;
  q.weight_label = nullptr;
  q.weight = nullptr;
  q.nu = 0.5;
  q.p = 0.1;
  q.shrinking = 1;
  q.probability = probability ? 1 : 0;
  return q;
}

}  // namespace

LibsvmProblem::LibsvmProblem(std::span<const float> scaled, std::span<const std::int8_t> labels,
                             std::size_t dimension)
    : dimension_(dimension) {
  if (dimension == 0 || scaled.size() != labels.size() * dimension)
    throw std::invalid_argument("svm: " + std::to_string(scaled.size()) + " values are not " +
                                std::to_string(labels.size()) + " rows of dimension " + std::to_string(dimension));
  std::size_t nonzero = 0;
  for (float v : scaled) nonzero += v != 0.0f;
  nodes_.reserve(nonzero + labels.size());
  std::vector<std::size_t> starts;
  starts.reserve(labels.size());
  for (std::size_t r = 0; r < labels.size(); ++r) {
    starts.push_back(nodes_.size());
    for (std::size_t j = 0; j < dimension; ++j) {
      const float v = scaled[r * dimension + j];
      if (v != 0.0f) nodes_.push_back({int(j + 1), double(v)});
    }
    nodes_.push_back({-1, 0.0});
    y_.push_back(labels[r] > 0 ? 1.0 : -1.0);
  }
  x_.reserve(labels.size());
  for (std::size_t s : starts) x_.push_back(&nodes_[s]);
}

svm_problem LibsvmProblem::whole() const {
  svm_problem p{};
  p.l = int(y_.size());
  p.y = const_cast<double*>(y_.data());
  p.x = const_cast<svm_node**>(x_.data());
  return p;
}

svm_problem LibsvmProblem::subset(std::span<const std::uint32_t> rows, std::vector<double>& y,
                                  std::vector<svm_node*>& x) const {
  y.clear();
  x.clear();
  for (std::uint32_t r : rows) {
    y.push_back(y_[r]);
    x.push_back(x_[r]);
  }
  svm_problem p{};
  p.l = int(rows.size());
  p.y = y.data();
  p.x = x.data();
  return p;
}

LibsvmModel::LibsvmModel(std::shared_ptr<const LibsvmProblem> problem, svm_model* model)
    : problem_(std::move(problem)), model_(model) {}

LibsvmModel::~LibsvmModel() {
  if (model_) svm_free_and_destroy_model(&model_);
}

LibsvmModel train_libsvm(std::shared_ptr<const LibsvmProblem> problem, const SvmParams& params, bool probability,
                         std::uint64_t seed) {
  silence_libsvm();
  const svm_problem prob = problem->whole();
  const svm_parameter param = libsvm_parameter(params, probability);
  if (const char* why = svm_check_parameter(&prob, &param))
    throw std::invalid_argument(std::string("LIBSVM refuses the parameters: ") + why);
  svm_model* model = nullptr;
  if (probability) {
    std::lock_guard lock(rand_mutex());
    std::srand(unsigned(seed ^ (seed >> 32)));
    model = svm_train(&prob, &param);
  } else {
    model = svm_train(&prob, &param);
  }
  if (!model) throw std::runtime_error("LIBSVM returned no model");
  return LibsvmModel(std::move(problem), model);
}

std::vector<int> stratified_folds(const LibsvmProblem& problem, int folds, std::uint64_t seed) {
  if (folds < 2) throw std::invalid_argument("cross validation needs at least 2 folds");
  std::vector<int> fold(problem.rows(), 0);
  std::mt19937_64 rng(seed);
  int next = 0;
  for (double cls : {1.0, -1.0}) {
    std::vector<std::uint32_t> members;
    for (std::size_t i = 0; i < problem.rows(); ++i)
      if (problem.label(i) == cls) members.push_back(std::uint32_t(i));
    for (std::size_t i = members.size(); i > 1; --i)
      std::swap(members[i - 1], members[std::size_t(uniform_below(rng, i))]);
    // Continue dealing where the other class stopped, so the folds' sizes differ by <= 1.
    for (std::uint32_t m : members) {
      fold[m] = next;
      next = (next + 1) % folds;
    }
  }
  return fold;
}

std::vector<int> grouped_folds(const LibsvmProblem& problem, std::span<const std::int64_t> groups, int folds,
                               std::uint64_t seed) {
  if (folds < 2) throw std::invalid_argument("cross validation needs at least 2 folds");
  if (groups.size() != problem.rows())
    throw std::invalid_argument("grouped folds: " + std::to_string(groups.size()) + " groups for " +
                                std::to_string(problem.rows()) + " rows");
  std::map<std::int64_t, std::vector<std::uint32_t>> members;
  for (std::size_t i = 0; i < problem.rows(); ++i) members[groups[i]].push_back(std::uint32_t(i));
  std::vector<const std::vector<std::uint32_t>*> order;
  for (const auto& [id, rows] : members) order.push_back(&rows);
  std::mt19937_64 rng(seed);
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[std::size_t(uniform_below(rng, i))]);
  std::stable_sort(order.begin(), order.end(), [](auto* a, auto* b) { return a->size() > b->size(); });
  std::vector<int> fold(problem.rows(), 0);
  std::vector<std::array<std::size_t, 2>> filled(std::size_t(folds), {0, 0});  // [negatives, positives]
  for (const auto* rows : order) {
    const int cls = problem.label(rows->front()) > 0 ? 1 : 0;
    const auto emptiest = std::min_element(filled.begin(), filled.end(),
                                           [&](const auto& a, const auto& b) { return a[std::size_t(cls)] < b[std::size_t(cls)]; });
    for (std::uint32_t r : *rows) fold[r] = int(emptiest - filled.begin());
    (*emptiest)[std::size_t(cls)] += rows->size();
  }
  return fold;
}

std::vector<double> cross_validation_decisions(const LibsvmProblem& problem, const SvmParams& params,
                                               std::span<const int> folds, int fold_count) {
  silence_libsvm();
  const svm_parameter param = libsvm_parameter(params, false);
  std::vector<std::uint32_t> train_rows;
  std::vector<double> y;
  std::vector<svm_node*> x;
  std::vector<double> decisions(problem.rows(), 0.0);
  for (int f = 0; f < fold_count; ++f) {
    train_rows.clear();
    for (std::size_t i = 0; i < problem.rows(); ++i)
      if (folds[i] != f) train_rows.push_back(std::uint32_t(i));
    if (train_rows.size() == problem.rows()) continue;  // an empty fold: nothing to test
    const svm_problem sub = problem.subset(train_rows, y, x);
    if (const char* why = svm_check_parameter(&sub, &param))
      throw std::invalid_argument(std::string("LIBSVM refuses the parameters: ") + why);
    svm_model* model = svm_train(&sub, &param);
    // LIBSVM's decision value is for its first label; a fold with one class has no second.
    const double sign = svm_get_nr_class(model) == 2 && model->label[0] != 1 ? -1.0 : 1.0;
    for (std::size_t i = 0; i < problem.rows(); ++i) {
      if (folds[i] != f) continue;
      double value = 0;
      const double label = svm_predict_values(model, problem.row(i), &value);
      decisions[i] = svm_get_nr_class(model) == 2 ? sign * value : (label > 0 ? 1.0 : -1.0);
    }
    svm_free_and_destroy_model(&model);
  }
  return decisions;
}

std::uint32_t cross_validation_correct(const LibsvmProblem& problem, const SvmParams& params,
                                       std::span<const int> folds, int fold_count) {
  const std::vector<double> d = cross_validation_decisions(problem, params, folds, fold_count);
  std::uint32_t correct = 0;
  for (std::size_t i = 0; i < problem.rows(); ++i) correct += (d[i] > 0 ? 1.0 : -1.0) == problem.label(i);
  return correct;
}

namespace {

void score_cell(GridCell& cell, const LibsvmProblem& problem, const SvmParams& params, std::span<const int> folds,
                int fold_count) {
  const std::vector<double> d = cross_validation_decisions(problem, params, folds, fold_count);
  std::vector<float> scores(d.begin(), d.end());
  std::vector<std::int8_t> labels(problem.rows());
  cell.correct = 0;
  for (std::size_t i = 0; i < problem.rows(); ++i) {
    labels[i] = problem.label(i) > 0 ? 1 : -1;
    cell.correct += (d[i] > 0 ? 1 : -1) == labels[i];
  }
  const double ap = average_precision(scores, labels);
  cell.average_precision = std::isnan(ap) ? 0.0 : ap;
}

}  // namespace

std::vector<double> grid_range(double begin, double end, double step) {
  if (step == 0) throw std::invalid_argument("grid range: the step is 0");
  std::vector<double> out;
  // Steps counted, not accumulated, so that no rounding drops the end point.
  const double n = std::floor((end - begin) / step + 1e-9);
  for (long i = 0; i <= long(n); ++i) out.push_back(begin + double(i) * step);
  return out;
}

GridResult grid_search(const LibsvmProblem& problem, const SvmParams& base, const GridSpec& spec, std::uint64_t seed,
                       const std::function<bool()>& stop, std::span<const std::int64_t> groups) {
  if (spec.log2_c.empty() || spec.log2_gamma.empty()) throw std::invalid_argument("grid search: an empty grid");
  const std::vector<int> folds = spec.by_group && !groups.empty() ? grouped_folds(problem, groups, spec.folds, seed)
                                                                  : stratified_folds(problem, spec.folds, seed);
  GridResult result;
  for (double lc : spec.log2_c)
    for (double lg : spec.log2_gamma) result.cells.push_back({lc, lg, 0});

  std::atomic<std::size_t> next{0};
  std::atomic<bool> halted{false};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto work = [&] {
    for (;;) {
      if (halted) return;
      if (stop && stop()) {
        halted = true;
        return;
      }
      const std::size_t k = next++;
      if (k >= result.cells.size()) return;
      try {
        SvmParams p = base;
        p.C = std::exp2(result.cells[k].log2_c);
        p.gamma = std::exp2(result.cells[k].log2_gamma);
        score_cell(result.cells[k], problem, p, folds, spec.folds);
      } catch (...) {
        std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        halted = true;
        return;
      }
    }
  };
  const int threads = std::max(1, std::min<int>(spec.threads, int(result.cells.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  if (halted) throw std::runtime_error("grid search stopped before it finished");

  auto score = [&](const GridCell& c) {
    return spec.score == GridScore::Accuracy ? double(c.correct) : c.average_precision;
  };
  const GridCell* best = &result.cells.front();
  for (const GridCell& c : result.cells) {
    const bool better = score(c) > score(*best) ||
                        (score(c) == score(*best) &&
                         (c.log2_c < best->log2_c || (c.log2_c == best->log2_c && c.log2_gamma < best->log2_gamma)));
    if (better) best = &c;
  }
  result.C = std::exp2(best->log2_c);
  result.gamma = std::exp2(best->log2_gamma);
  result.accuracy = problem.rows() ? double(best->correct) / double(problem.rows()) : 0.0;
  result.average_precision = best->average_precision;
  return result;
}

LibsvmReference::LibsvmReference(const svm_model& model) : model_(model) {
  if (svm_get_nr_class(&model) != 2) throw std::invalid_argument("svm: the model is not a two-class model");
  positive_index_ = model.label[0] == 1 ? 0 : 1;
}

void LibsvmReference::fill(std::span<const float> row) {
  nodes_.clear();
  for (std::size_t j = 0; j < row.size(); ++j)
    if (row[j] != 0.0f) nodes_.push_back({int(j + 1), double(row[j])});
  nodes_.push_back({-1, 0.0});
}

double LibsvmReference::probability(std::span<const float> scaled_row) {
  fill(scaled_row);
  double p[2] = {0, 0};
  svm_predict_probability(&model_, nodes_.data(), p);
  return p[positive_index_];
}

double LibsvmReference::decision_value(std::span<const float> scaled_row) {
  fill(scaled_row);
  double d = 0;
  svm_predict_values(&model_, nodes_.data(), &d);
  return model_.label[0] == 1 ? d : -d;
}

}  // namespace pnlidar::classify
