#include "pnlidar/classifiers/random_forest.h"

#include "forest_checks.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace pnlidar::classify {

namespace {

cv::Mat rows_mat(std::span<const float> rows, std::size_t n, std::size_t dimension) {
  // A header over the caller's data: OpenCV only reads it.
  return cv::Mat(int(n), int(dimension), CV_32F, const_cast<float*>(rows.data()));
}

}  // namespace

RandomForest RandomForest::train(std::span<const float> rows, std::span<const std::int8_t> labels,
                                 std::size_t dimension, const ForestParams& params, std::uint64_t seed) {
  if (dimension == 0 || rows.size() != labels.size() * dimension)
    throw std::invalid_argument("random trees: " + std::to_string(rows.size()) + " values are not " +
                                std::to_string(labels.size()) + " rows of dimension " + std::to_string(dimension));
  if (params.trees < 1 || params.max_depth < 1 || params.min_sample_count < 1 || params.active_vars < 0)
    throw std::invalid_argument("random trees: trees, max_depth and min_sample_count must be >= 1, active_vars >= 0");
  bool has_pos = false, has_neg = false;
  cv::Mat responses(int(labels.size()), 1, CV_32S);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    responses.at<int>(int(i)) = labels[i] > 0 ? 1 : -1;
    (labels[i] > 0 ? has_pos : has_neg) = true;
  }
  if (!has_pos || !has_neg) throw std::invalid_argument("random trees: training needs both classes");
  // Every feature ordered, the response categorical: a classification forest.
  cv::Mat var_type(int(dimension) + 1, 1, CV_8U, cv::Scalar(cv::ml::VAR_ORDERED));
  var_type.at<uchar>(int(dimension)) = cv::ml::VAR_CATEGORICAL;
  cv::Ptr<cv::ml::TrainData> data = cv::ml::TrainData::create(rows_mat(rows, labels.size(), dimension),
                                                              cv::ml::ROW_SAMPLE, responses, cv::noArray(),
                                                              cv::noArray(), cv::noArray(), var_type);
  RandomForest f;
  f.forest_ = cv::ml::RTrees::create();
  f.forest_->setMaxDepth(params.max_depth);
  f.forest_->setMinSampleCount(params.min_sample_count);
  f.forest_->setActiveVarCount(params.active_vars);
  f.forest_->setRegressionAccuracy(0);
  f.forest_->setUseSurrogates(false);
  f.forest_->setCVFolds(0);
  f.forest_->setCalculateVarImportance(false);
  f.forest_->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, params.trees, 0));
  cv::theRNG() = cv::RNG(seed);
  try {
    if (!f.forest_->train(data)) throw std::invalid_argument("random trees: OpenCV's training failed");
  } catch (const cv::Exception& e) {
    throw std::invalid_argument(std::string("random trees: OpenCV refused the training: ") + e.what());
  }
  f.settle(dimension);
  return f;
}

void RandomForest::settle(std::size_t dimension) {
  if (!forest_ || !forest_->isTrained() || !forest_->isClassifier())
    throw std::invalid_argument("random trees: not a trained classification forest");
  if (std::size_t(forest_->getVarCount()) != dimension)
    throw std::invalid_argument("random trees: the forest reads " + std::to_string(forest_->getVarCount()) +
                                " features, not " + std::to_string(dimension));
  dimension_ = dimension;
  trees_ = int(forest_->getRoots().size());
  check_forest_structure(*forest_, dimension);
  // Row 0 of getVotes' output holds the class labels.
  std::vector<float> zero(dimension, 0.0f);
  cv::Mat votes;
  forest_->getVotes(rows_mat(zero, 1, dimension), votes, 0);
  if (votes.type() != CV_32S || votes.rows != 2 || votes.cols != 2)
    throw std::invalid_argument("random trees: not a two-class forest");
  const int a = votes.at<int>(0, 0), b = votes.at<int>(0, 1);
  if (!((a == 1 && b == -1) || (a == -1 && b == 1)))
    throw std::invalid_argument("random trees: the classes are " + std::to_string(a) + " and " + std::to_string(b) +
                                ", not +1 and -1");
  human_column_ = a == 1 ? 0 : 1;
  flatten();
  // The flat copy must vote as OpenCV does: compare on rows spread over and beyond the
  // scaled range (and the training thresholds' neighbourhood, by their number).
  std::vector<float> probe(64 * dimension);
  std::uint64_t x = 0x9e3779b97f4a7c15ull;
  for (float& v : probe) {
    x ^= x << 13, x ^= x >> 7, x ^= x << 17;
    v = float(double(x >> 11) / double(1ull << 53) * 3.0 - 1.5);
  }
  std::vector<float> mine(64), theirs(64);
  predict(probe, mine);
  predict_opencv(probe, theirs);
  if (mine != theirs)
    throw std::invalid_argument("random trees: the forest uses features this reader does not evaluate like OpenCV "
                                "(categorical splits or a variable subset?)");
}

void RandomForest::flatten() {
  const auto& roots = forest_->getRoots();
  const auto& nodes = forest_->getNodes();
  const auto& splits = forest_->getSplits();
  const float leaf_threshold = std::numeric_limits<float>::quiet_NaN();
  nodes_.clear();
  roots_.clear();
  depths_.clear();
  struct Pending {
    int node;          // OpenCV's index
    std::size_t slot;  // where it goes in nodes_
    int depth;
  };
  std::vector<Pending> stack;
  for (int root : roots) {
    roots_.push_back(std::int32_t(nodes_.size()));
    nodes_.push_back({});
    int deepest = 0;
    stack.assign(1, {root, nodes_.size() - 1, 0});
    while (!stack.empty()) {
      const Pending p = stack.back();
      stack.pop_back();
      const cv::ml::DTrees::Node& node = nodes[std::size_t(p.node)];
      if (node.split < 0) {
        nodes_[p.slot] = {leaf_threshold, 0, std::int32_t(p.slot) - 1, node.classIdx == human_column_ ? 1 : 0};
        deepest = std::max(deepest, p.depth);
        continue;
      }
      const cv::ml::DTrees::Split& split = splits[std::size_t(node.split)];
      if (split.varIdx < 0 || std::size_t(split.varIdx) >= dimension_)
        throw std::invalid_argument("random trees: a split on feature " + std::to_string(split.varIdx) +
                                    " of a forest over " + std::to_string(dimension_));
      const std::size_t first = nodes_.size();
      nodes_.push_back({});
      nodes_.push_back({});
      nodes_[p.slot] = {split.c, split.varIdx, std::int32_t(first), 0};
      stack.push_back({node.left, first, p.depth + 1});
      stack.push_back({node.right, first + 1, p.depth + 1});
    }
    depths_.push_back(deepest);
  }
}

RandomForest RandomForest::from_text(const std::string& text, std::size_t dimension) {
  check_forest_header(text, dimension);
  RandomForest f;
  try {
    f.forest_ = cv::Algorithm::loadFromString<cv::ml::RTrees>(text);
  } catch (const cv::Exception& e) {
    throw std::invalid_argument(std::string("random trees: OpenCV cannot read the forest: ") + e.what());
  }
  if (!f.forest_) throw std::invalid_argument("random trees: OpenCV read no forest from the text");
  f.settle(dimension);
  return f;
}

std::string RandomForest::to_text() const {
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  fs << forest_->getDefaultName() << "{";
  forest_->write(fs);
  fs << "}";
  return fs.releaseAndGetString();
}

void RandomForest::predict(std::span<const float> rows, std::span<float> out) const {
  const std::size_t n = out.size();
  if (rows.size() != n * dimension_)
    throw std::invalid_argument("random trees: " + std::to_string(rows.size()) + " values are not " +
                                std::to_string(n) + " rows of dimension " + std::to_string(dimension_));
  // OpenCV treats this value as missing (TrainData::missingValue()); leave such rows to it.
  for (float v : rows)
    if (v == cv::ml::TrainData::missingValue()) return predict_opencv(rows, out);
  // Tree by tree, four rows at a time: one tree's nodes stay in cache, and the four
  // walks are independent chains of loads the processor overlaps. Votes are counted in
  // `out` itself (whole numbers, exact in float).
  std::fill(out.begin(), out.end(), 0.0f);
  const FlatNode* nodes = nodes_.data();
  const std::size_t d = dimension_;
  auto step = [nodes](std::int32_t at, const float* row) {
    const FlatNode& node = nodes[at];
    return node.first + std::int32_t(!(row[node.feature] <= node.threshold));
  };
  for (std::size_t t = 0; t < roots_.size(); ++t) {
    const std::int32_t root = roots_[t];
    const int depth = depths_[t];
    std::size_t i = 0;
    for (; i + 4 <= n; i += 4) {
      const float* r = rows.data() + i * d;
      std::int32_t a = root, b = root, c = root, e = root;
      for (int k = 0; k < depth; ++k) {
        a = step(a, r);
        b = step(b, r + d);
        c = step(c, r + 2 * d);
        e = step(e, r + 3 * d);
      }
      out[i] += float(nodes[a].vote);
      out[i + 1] += float(nodes[b].vote);
      out[i + 2] += float(nodes[c].vote);
      out[i + 3] += float(nodes[e].vote);
    }
    for (; i < n; ++i) {
      std::int32_t a = root;
      for (int k = 0; k < depth; ++k) a = step(a, rows.data() + i * d);
      out[i] += float(nodes[a].vote);
    }
  }
  const float trees = float(roots_.size());
  for (float& v : out) v /= trees;
}

void RandomForest::predict_opencv(std::span<const float> rows, std::span<float> out) const {
  const std::size_t n = out.size();
  if (rows.size() != n * dimension_)
    throw std::invalid_argument("random trees: " + std::to_string(rows.size()) + " values are not " +
                                std::to_string(n) + " rows of dimension " + std::to_string(dimension_));
  if (n == 0) return;
  cv::Mat votes;
  forest_->getVotes(rows_mat(rows, n, dimension_), votes, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const int human = votes.at<int>(int(i) + 1, human_column_);
    const int other = votes.at<int>(int(i) + 1, 1 - human_column_);
    out[i] = human + other > 0 ? float(human) / float(human + other) : 0.5f;
  }
}

}  // namespace pnlidar::classify
