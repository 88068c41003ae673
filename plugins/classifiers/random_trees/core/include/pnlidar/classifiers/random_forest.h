#pragma once

// A random forest (OpenCV's cv::ml::RTrees) for the human / non-human decision:
// P(human) = the fraction of trees voting +1. OpenCV trains it; prediction walks a flat
// copy of its trees (OpenCV's getVotes costs ~0.8 ms for 50 rows and 100 trees, most of it
// per-call overhead), checked against getVotes whenever a forest is made or read.
// Framework-free.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

namespace pnlidar::classify {

struct ForestParams {
  int trees = 100;
  int max_depth = 12;
  int min_sample_count = 2;  // a node with fewer samples is not split
  int active_vars = 0;       // features tried at each split; 0: sqrt(dimension)
};

class RandomForest {
 public:
  RandomForest() = default;
  // Throws std::invalid_argument on bad sizes, a single class or parameters OpenCV refuses.
  // OpenCV draws its bootstrap samples and split candidates from this thread's cv::theRNG(),
  // which is reseeded with `seed` first: the same rows and seed give the same forest.
  static RandomForest train(std::span<const float> rows, std::span<const std::int8_t> labels, std::size_t dimension,
                            const ForestParams& params, std::uint64_t seed = 1);
  // From to_text(). Throws std::invalid_argument when OpenCV cannot read it or it is not a
  // two-class (+1 / -1) forest over `dimension` features.
  static RandomForest from_text(const std::string& text, std::size_t dimension);
  // The forest as OpenCV writes it (YAML, in memory).
  std::string to_text() const;

  // Fraction of trees voting +1 for each of `out.size()` rows. Thread-safe.
  void predict(std::span<const float> rows, std::span<float> out) const;
  // The same through OpenCV's own getVotes (the reference).
  void predict_opencv(std::span<const float> rows, std::span<float> out) const;

  int trees() const { return trees_; }
  std::size_t dimension() const { return dimension_; }
  const cv::ml::RTrees& opencv() const { return *forest_; }

 private:
  // A node of the flat copy. Children sit side by side: a row goes to `first` when
  // row[feature] <= threshold (OpenCV's rule for ordered features, NaN going right), else
  // to first + 1. A leaf points back at itself (first = itself - 1, threshold NaN), so a
  // walk of the tree's depth ends on the row's leaf with no branch; `vote` is 1 for human.
  struct FlatNode {
    float threshold;
    std::int32_t feature;
    std::int32_t first;
    std::int32_t vote;
  };
  void settle(std::size_t dimension);
  void flatten();
  cv::Ptr<cv::ml::RTrees> forest_;
  std::vector<FlatNode> nodes_;
  std::vector<std::int32_t> roots_;
  std::vector<std::int32_t> depths_;  // steps from each root to its deepest leaf
  std::size_t dimension_ = 0;
  int trees_ = 0;
  int human_column_ = 0;  // the column of +1 in getVotes' output
};

}  // namespace pnlidar::classify
