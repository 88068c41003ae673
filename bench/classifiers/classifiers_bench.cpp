// Classifier speed on one core, on synthetic rows shaped like the paper's 71 features
// (classify::testing::realistic_features: counts, squared distances, covariances, slices,
// intensity histograms, with people and person-sized objects overlapping):
//   - Svm/*: P(human) for 50 rows, scaling included, with models trained on 1000 and 1600
//     rows (about 350 and 500 support vectors): the dense predictor and LIBSVM's own
//     svm_predict_probability row by row;
//   - Forest/*: the same 50 rows through 100 trees: the flat walk and OpenCV's getVotes;
//   - Train/*: one training round (scale + LIBSVM with Platt's CV, or 100 trees), and a
//     full grid search (110 cells x 5 folds) on a first round's 200 rows.
//
//   taskset -c 1 build/bin/classifiers_bench

#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "pnlidar/classifiers/dense_rbf_svm.h"
#include "pnlidar/classifiers/libsvm_training.h"
#include "pnlidar/classifiers/random_forest.h"
#include "pnlidar/classify/feature_scaling.h"
#include "synthetic_samples.h"

namespace {

namespace cls = pnlidar::classify;
constexpr std::size_t kRows = 50;

std::vector<float> scale(const cls::MinMaxScaling& s, const std::vector<float>& v) {
  std::vector<float> out(v.size());
  s.apply(v, out);
  return out;
}

struct SvmSetup {
  cls::MinMaxScaling scaling;
  std::shared_ptr<const cls::LibsvmProblem> problem;
  std::unique_ptr<cls::LibsvmModel> model;
  cls::DenseRbfSvm dense;
};

const SvmSetup& svm(std::size_t training_rows) {
  static std::map<std::size_t, SvmSetup> cache;
  auto it = cache.find(training_rows);
  if (it != cache.end()) return it->second;
  SvmSetup& s = cache[training_rows];
  const auto data = cls::testing::realistic_features(training_rows / 2, training_rows / 2, 1);
  s.scaling = cls::MinMaxScaling::fit(data.values, 71);
  s.problem = std::make_shared<cls::LibsvmProblem>(scale(s.scaling, data.values), data.labels, 71);
  s.model = std::make_unique<cls::LibsvmModel>(cls::train_libsvm(s.problem, {}, true, 1));
  s.dense = cls::DenseRbfSvm::from_libsvm(s.model->get(), 71);
  return s;
}

const cls::testing::Samples& scan() {
  static const auto rows = cls::testing::realistic_features(kRows / 2, kRows / 2, 2);
  return rows;
}

void Svm_Dense(benchmark::State& state) {
  const SvmSetup& s = svm(std::size_t(state.range(0)));
  std::vector<float> scaled(scan().values.size()), p(kRows);
  cls::DenseRbfSvm::Workspace ws;
  for (auto _ : state) {
    s.scaling.apply(scan().values, scaled);
    s.dense.predict(scaled, p, ws);
    benchmark::DoNotOptimize(p.data());
  }
  state.counters["support_vectors"] = double(s.dense.support_vectors());
  state.counters["rows"] = double(kRows);
}

void Svm_Libsvm(benchmark::State& state) {
  const SvmSetup& s = svm(std::size_t(state.range(0)));
  std::vector<float> scaled(scan().values.size());
  cls::LibsvmReference ref(s.model->get());
  for (auto _ : state) {
    s.scaling.apply(scan().values, scaled);
    double sum = 0;
    for (std::size_t i = 0; i < kRows; ++i) sum += ref.probability({scaled.data() + i * 71, 71});
    benchmark::DoNotOptimize(sum);
  }
  state.counters["support_vectors"] = double(s.dense.support_vectors());
}

struct ForestSetup {
  cls::MinMaxScaling scaling;
  cls::RandomForest forest;
};

const ForestSetup& forest() {
  static const ForestSetup f = [] {
    ForestSetup s;
    const auto data = cls::testing::realistic_features(500, 500, 1);
    s.scaling = cls::MinMaxScaling::fit(data.values, 71);
    s.forest = cls::RandomForest::train(scale(s.scaling, data.values), data.labels, 71, {}, 1);
    return s;
  }();
  return f;
}

template <bool kFlat>
void Forest(benchmark::State& state) {
  const ForestSetup& f = forest();
  std::vector<float> scaled(scan().values.size()), p(kRows);
  for (auto _ : state) {
    f.scaling.apply(scan().values, scaled);
    if constexpr (kFlat) f.forest.predict(scaled, p);
    else f.forest.predict_opencv(scaled, p);
    benchmark::DoNotOptimize(p.data());
  }
  state.counters["trees"] = double(f.forest.trees());
}

void Train_Svm(benchmark::State& state) {
  const auto data = cls::testing::realistic_features(std::size_t(state.range(0)) / 2, std::size_t(state.range(0)) / 2, 3);
  std::size_t sv = 0;
  for (auto _ : state) {
    const auto scaling = cls::MinMaxScaling::fit(data.values, 71);
    auto problem = std::make_shared<cls::LibsvmProblem>(scale(scaling, data.values), data.labels, 71);
    const auto model = cls::train_libsvm(problem, {}, true, 1);
    sv = std::size_t(model.get().l);
  }
  state.counters["support_vectors"] = double(sv);
}

void Train_Forest(benchmark::State& state) {
  const auto data = cls::testing::realistic_features(std::size_t(state.range(0)) / 2, std::size_t(state.range(0)) / 2, 3);
  for (auto _ : state) {
    const auto scaling = cls::MinMaxScaling::fit(data.values, 71);
    benchmark::DoNotOptimize(cls::RandomForest::train(scale(scaling, data.values), data.labels, 71, {}, 1).trees());
  }
}

void Train_GridSearch(benchmark::State& state) {
  const auto data = cls::testing::realistic_features(100, 100, 4);
  const auto scaling = cls::MinMaxScaling::fit(data.values, 71);
  const cls::LibsvmProblem problem(scale(scaling, data.values), data.labels, 71);
  cls::GridSpec spec;
  spec.threads = int(state.range(0));
  double accuracy = 0;
  for (auto _ : state) accuracy = cls::grid_search(problem, {}, spec, 1).accuracy;
  state.counters["cv_accuracy"] = accuracy;
}

}  // namespace

BENCHMARK(Svm_Dense)->Arg(1000)->Arg(1600)->Unit(benchmark::kMicrosecond);
BENCHMARK(Svm_Libsvm)->Arg(1000)->Arg(1600)->Unit(benchmark::kMicrosecond);
BENCHMARK(Forest<true>)->Name("Forest/flat")->Unit(benchmark::kMicrosecond);
BENCHMARK(Forest<false>)->Name("Forest/opencv_getVotes")->Unit(benchmark::kMicrosecond);
BENCHMARK(Train_Svm)->Arg(200)->Arg(2010)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(Train_Forest)->Arg(200)->Arg(2010)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(Train_GridSearch)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

BENCHMARK_MAIN();
