// LIBSVM training, cross validation and grid search (pnlidar/classifiers/libsvm_training.h).

#include <gtest/gtest.h>

#include <map>
#include <set>

#include <algorithm>
#include <memory>

#include "pnlidar/classifiers/dense_rbf_svm.h"
#include "pnlidar/classifiers/libsvm_training.h"
#include "pnlidar/classify/feature_scaling.h"
#include "synthetic_samples.h"

namespace pnlidar::classify {
namespace {

using testing::Samples;

struct Trained {
  MinMaxScaling scaling;
  std::shared_ptr<const LibsvmProblem> problem;
  DenseRbfSvm svm;
};

std::vector<float> scaled(const MinMaxScaling& s, const std::vector<float>& v) {
  std::vector<float> out(v.size());
  s.apply(v, out);
  return out;
}

Trained train(const Samples& data, const SvmParams& params = {}, std::uint64_t seed = 1) {
  Trained t;
  t.scaling = MinMaxScaling::fit(data.values, data.dimension);
  t.problem = std::make_shared<LibsvmProblem>(scaled(t.scaling, data.values), data.labels, data.dimension);
  const LibsvmModel m = train_libsvm(t.problem, params, true, seed);
  t.svm = DenseRbfSvm::from_libsvm(m.get(), data.dimension);
  return t;
}

double accuracy(const Trained& t, const Samples& test) {
  std::vector<float> p(test.rows());
  DenseRbfSvm::Workspace ws;
  t.svm.predict(scaled(t.scaling, test.values), p, ws);
  return testing::accuracy(p, test.labels);
}

TEST(SvmTraining, SeparatesGaussianBlobsIn10D) {
  const Samples train_set = testing::gaussian_blobs(150, 150, 10, 5.0, 11);
  const Samples test_set = testing::gaussian_blobs(300, 300, 10, 5.0, 12);
  const Trained t = train(train_set);
  EXPECT_GT(accuracy(t, test_set), 0.95);
  EXPECT_GT(t.svm.support_vectors(), 0u);
  EXPECT_LT(t.svm.support_vectors(), 300u);
}

TEST(SvmTraining, ProbabilityRisesFromTheNegativeToThePositiveCentre) {
  const Samples data = testing::gaussian_blobs(150, 150, 10, 5.0, 21);
  const Trained t = train(data);
  // Along the diagonal through both centres (+-0.79 on every attribute, in raw units).
  std::vector<float> rows;
  const int steps = 21;
  for (int i = 0; i < steps; ++i)
    for (int j = 0; j < 10; ++j) rows.push_back(float(-1.6 + 3.2 * i / (steps - 1)));
  std::vector<float> p(steps);
  DenseRbfSvm::Workspace ws;
  t.svm.predict(scaled(t.scaling, rows), p, ws);
  EXPECT_LT(p.front(), 0.05f);
  EXPECT_GT(p.back(), 0.95f);
  for (int i = 1; i < steps; ++i) EXPECT_GE(p[i], p[i - 1]) << "step " << i;
}

TEST(SvmTraining, TheSameSeedGivesTheSameModelAndLabelOrderDoesNotMatter) {
  Samples data = testing::gaussian_blobs(60, 60, 5, 3.0, 31);
  const Trained a = train(data, {}, 7), b = train(data, {}, 7);
  EXPECT_EQ(a.svm.prob_a(), b.svm.prob_a());
  EXPECT_EQ(a.svm.prob_b(), b.svm.prob_b());
  EXPECT_EQ(a.svm.rho(), b.svm.rho());
  // LIBSVM 3.24 puts +1 first whatever comes first in the data; move a -1 to the front.
  auto first_negative = std::find(data.labels.begin(), data.labels.end(), -1) - data.labels.begin();
  std::swap(data.labels[0], data.labels[std::size_t(first_negative)]);
  for (std::size_t j = 0; j < data.dimension; ++j)
    std::swap(data.values[j], data.values[std::size_t(first_negative) * data.dimension + j]);
  ASSERT_EQ(data.labels[0], -1);
  const MinMaxScaling s = MinMaxScaling::fit(data.values, data.dimension);
  auto problem = std::make_shared<LibsvmProblem>(scaled(s, data.values), data.labels, data.dimension);
  const LibsvmModel m = train_libsvm(problem, {}, true, 7);
  EXPECT_EQ(m.get().label[0], 1);
  EXPECT_EQ(m.get().label[1], -1);
}

TEST(SvmTraining, RefusesParametersLibsvmRefuses) {
  const Samples data = testing::gaussian_blobs(5, 5, 2, 3.0, 1);
  auto problem = std::make_shared<LibsvmProblem>(data.values, data.labels, 2);
  SvmParams bad;
  bad.C = -1;
  EXPECT_THROW(train_libsvm(problem, bad, true, 1), std::invalid_argument);
}

TEST(CrossValidation, FoldsAreStratifiedAndSeeded) {
  const Samples data = testing::gaussian_blobs(23, 41, 2, 3.0, 2);
  LibsvmProblem problem(data.values, data.labels, 2);
  const auto folds = stratified_folds(problem, 5, 9);
  EXPECT_EQ(folds, stratified_folds(problem, 5, 9));
  EXPECT_NE(folds, stratified_folds(problem, 5, 10));
  std::vector<int> pos(5, 0), all(5, 0);
  for (std::size_t i = 0; i < folds.size(); ++i) {
    ++all[std::size_t(folds[i])];
    pos[std::size_t(folds[i])] += data.labels[i] > 0;
  }
  EXPECT_LE(*std::max_element(pos.begin(), pos.end()) - *std::min_element(pos.begin(), pos.end()), 1);
  EXPECT_LE(*std::max_element(all.begin(), all.end()) - *std::min_element(all.begin(), all.end()), 1);
}

TEST(GridSearch, RangesIncludeBothEndsLikeGridPy) {
  EXPECT_EQ(grid_range(-5, 15, 2).size(), 11u);
  EXPECT_EQ(grid_range(-5, 15, 2).back(), 15);
  EXPECT_EQ(grid_range(3, -15, -2), (std::vector<double>{3, 1, -1, -3, -5, -7, -9, -11, -13, -15}));
  EXPECT_EQ(grid_range(0, 1, 0.5), (std::vector<double>{0, 0.5, 1}));
  EXPECT_TRUE(grid_range(0, 1, -1).empty());
  EXPECT_THROW(grid_range(0, 1, 0), std::invalid_argument);
}

TEST(GridSearch, FindsParametersBetterThanABadStart) {
  // Not linearly separable: a near-linear, heavily regularised model cannot do it.
  const Samples train_set = testing::concentric(60, 60, 3, 41);
  const Samples test_set = testing::concentric(200, 200, 3, 42);
  const MinMaxScaling s = MinMaxScaling::fit(train_set.values, 3);
  const LibsvmProblem problem(scaled(s, train_set.values), train_set.labels, 3);
  SvmParams bad;
  bad.C = std::exp2(-5);
  bad.gamma = std::exp2(-15);
  const auto folds = stratified_folds(problem, 5, 3);
  const double bad_cv = double(cross_validation_correct(problem, bad, folds, 5)) / double(problem.rows());
  GridSpec spec;
  spec.log2_c = {-5, 1, 7};
  spec.log2_gamma = {-15, -5, 1};
  const GridResult g = grid_search(problem, bad, spec, 3);
  EXPECT_EQ(g.cells.size(), 9u);
  EXPECT_GT(g.accuracy, bad_cv + 0.2) << "bad start " << bad_cv << ", grid C " << g.C << " gamma " << g.gamma;
  // gamma = 2 separates the shells at every C of the grid: the tie goes to the smallest C.
  EXPECT_EQ(g.gamma, 2.0);
  EXPECT_EQ(g.C, std::exp2(-5));
  // And the chosen pair generalises better too.
  SvmParams chosen;
  chosen.C = g.C;
  chosen.gamma = g.gamma;
  EXPECT_GT(accuracy(train(train_set, chosen), test_set), accuracy(train(train_set, bad), test_set) + 0.2);
}

TEST(GridSearch, TiesGoToTheSmallerCThenTheSmallerGammaWhateverTheThreads) {
  // Far-apart blobs: every cell of this grid classifies every held-out row right.
  const Samples data = testing::gaussian_blobs(20, 20, 2, 30.0, 5);
  const MinMaxScaling s = MinMaxScaling::fit(data.values, 2);
  const LibsvmProblem problem(scaled(s, data.values), data.labels, 2);
  GridSpec spec;
  spec.log2_c = {3, 1, 5};
  spec.log2_gamma = {-1, -3, 0};
  for (int threads : {1, 2, 3}) {
    spec.threads = threads;
    const GridResult g = grid_search(problem, {}, spec, 8);
    for (const auto& c : g.cells) ASSERT_EQ(c.correct, problem.rows()) << c.log2_c << " " << c.log2_gamma;
    EXPECT_EQ(g.C, 2.0);
    EXPECT_EQ(g.gamma, 0.125);
    EXPECT_EQ(g.accuracy, 1.0);
  }
}

TEST(GridSearch, GroupedFoldsKeepEveryGroupInOneFoldAndBalanceTheClasses) {
  // 12 groups of 5 rows: 6 positive groups and 6 negative ones, over 3 folds.
  const Samples data = testing::gaussian_blobs(30, 30, 2, 3.0, 5);
  const LibsvmProblem problem(data.values, data.labels, 2);
  std::vector<std::int64_t> groups(problem.rows());
  std::map<double, int> seen;
  for (std::size_t i = 0; i < problem.rows(); ++i) {
    const int k = seen[problem.label(i)]++;
    groups[i] = (problem.label(i) > 0 ? 100 : 200) + k / 5;
  }
  const std::vector<int> folds = grouped_folds(problem, groups, 3, 7);
  std::map<std::int64_t, std::set<int>> folds_of_group;
  std::map<std::pair<int, double>, int> rows_of;
  for (std::size_t i = 0; i < problem.rows(); ++i) {
    folds_of_group[groups[i]].insert(folds[i]);
    ++rows_of[{folds[i], problem.label(i)}];
  }
  for (const auto& [g, f] : folds_of_group) EXPECT_EQ(f.size(), 1u) << "group " << g;
  for (int f = 0; f < 3; ++f) {
    EXPECT_EQ((rows_of[{f, 1.0}]), 10) << "fold " << f;
    EXPECT_EQ((rows_of[{f, -1.0}]), 10) << "fold " << f;
  }
  EXPECT_EQ(grouped_folds(problem, groups, 3, 7), folds);  // seeded
  EXPECT_THROW(grouped_folds(problem, std::vector<std::int64_t>(3), 3, 7), std::invalid_argument);
}

TEST(GridSearch, StopsWhenAsked) {
  const Samples data = testing::gaussian_blobs(20, 20, 2, 3.0, 5);
  const LibsvmProblem problem(data.values, data.labels, 2);
  EXPECT_THROW(grid_search(problem, {}, {}, 1, [] { return true; }), std::runtime_error);
}

}  // namespace
}  // namespace pnlidar::classify
