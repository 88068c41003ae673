#include "forest_checks.h"

#include "forest_text.h"

#include <stdexcept>
#include <vector>

namespace pnlidar::classify {
namespace {

[[noreturn]] void refuse(const std::string& what) { throw std::invalid_argument("random trees: " + what); }

bool in_range(int i, std::size_t n) { return i >= 0 && std::size_t(i) < n; }

int integer(const cv::FileNode& root, const char* key) {
  const cv::FileNode n = root[key];
  if (!n.isInt()) refuse(std::string("the forest's '") + key + "' is not an integer");
  return int(n);
}

std::vector<double> numbers(const cv::FileNode& root, const char* key) {
  const cv::FileNode n = root[key];
  std::vector<double> out;
  if (n.empty()) return out;
  if (!n.isSeq()) refuse(std::string("the forest's '") + key + "' is not a list");
  for (const cv::FileNode& v : n) {
    if (!v.isInt() && !v.isReal()) refuse(std::string("the forest's '") + key + "' holds a non-number");
    out.push_back(double(v));
  }
  return out;
}

}  // namespace

void check_forest_header(const std::string& text, std::size_t dimension) {
  check_forest_text(text);
  cv::FileStorage fs;
  try {
    if (!fs.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY)) refuse("OpenCV cannot read the forest");
  } catch (const std::exception& e) {  // cv::Exception, or std::length_error from a corrupt length
    refuse(std::string("OpenCV cannot read the forest: ") + e.what());
  }
  const cv::FileNode root = fs["opencv_ml_rtrees"];
  if (!root.isMap()) refuse("the text holds no 'opencv_ml_rtrees'");
  // OpenCV 3 and 4 write format 3; the older formats take other read paths, and OpenCV 4.6
  // dereferences null on a format 1 forest it does not expect (found by fuzzing).
  if (const int format = integer(root, "format"); format != 3)
    refuse("the forest is of format " + std::to_string(format) + "; only format 3 (OpenCV 3 and 4) is read");
  if (integer(root, "is_classifier") != 1) refuse("not a classification forest");
  const int features = integer(root, "var_count");
  if (features < 1 || std::size_t(features) != dimension)
    refuse("the forest reads " + std::to_string(features) + " features, not " + std::to_string(dimension));
  if (integer(root, "var_all") != features + 1 || integer(root, "ord_var_count") != features)
    refuse("the forest's variables are not its features, all ordered, and one response");
  const std::vector<double> types = numbers(root, "var_type");
  if (types.size() != std::size_t(features) + 1) refuse("the forest's var_type does not list every variable");
  for (int k = 0; k < features; ++k)
    if (types[std::size_t(k)] != 0) refuse("feature " + std::to_string(k) + " is categorical");
  const std::vector<double> mapping = numbers(root, "var_idx");
  for (std::size_t k = 0; k < mapping.size(); ++k)
    if (mapping.size() != std::size_t(features) || mapping[k] != double(k)) refuse("the forest remaps its features");
  const std::vector<double> labels = numbers(root, "class_labels");
  if (labels.size() != 2 || !((labels[0] == -1 && labels[1] == 1) || (labels[0] == 1 && labels[1] == -1)))
    refuse("the classes are not +1 and -1");
}

void check_forest_structure(const cv::ml::RTrees& forest, std::size_t dimension) {
  const auto& nodes = forest.getNodes();
  const auto& splits = forest.getSplits();
  for (const cv::ml::DTrees::Split& split : splits) {
    if (!in_range(split.varIdx, dimension))
      refuse("a split on feature " + std::to_string(split.varIdx) + " of a forest over " + std::to_string(dimension));
    if (split.next != -1 && !in_range(split.next, splits.size()))
      refuse("a split links to split " + std::to_string(split.next) + " of " + std::to_string(splits.size()));
  }
  std::vector<int> stack;
  for (int root : forest.getRoots()) {
    // A tree of n nodes is walked in n visits: more means a node is reached twice (a cycle).
    std::size_t visits = 0;
    stack.assign(1, root);
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      if (!in_range(i, nodes.size()))
        refuse("a tree links to node " + std::to_string(i) + " of " + std::to_string(nodes.size()));
      if (++visits > nodes.size()) refuse("a tree reaches a node twice");
      const cv::ml::DTrees::Node& node = nodes[std::size_t(i)];
      if (node.split < 0) {
        if (node.classIdx != 0 && node.classIdx != 1)
          refuse("a leaf of class index " + std::to_string(node.classIdx) + " in a two-class forest");
        continue;
      }
      if (!in_range(node.split, splits.size()))
        refuse("a node uses split " + std::to_string(node.split) + " of " + std::to_string(splits.size()));
      stack.push_back(node.left);
      stack.push_back(node.right);
    }
  }
}

}  // namespace pnlidar::classify
