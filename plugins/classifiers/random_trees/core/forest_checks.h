#pragma once

// What a forest read from a file must be before OpenCV evaluates it. OpenCV's reader keeps
// whatever the text says (class labels, variable indices, node links) and its prediction
// follows them unchecked, so a corrupt model file would crash it (found by fuzzing).

#include <cstddef>
#include <string>

#include <opencv2/ml.hpp>

namespace pnlidar::classify {

// The header of OpenCV's text: format 3, a two-class (-1, +1) classification forest over `dimension`
// ordered features, none of them remapped. Throws std::invalid_argument saying what is wrong.
void check_forest_header(const std::string& text, std::size_t dimension);

// The trees as read: every root, child, split and surrogate index in range, every tree a
// tree (no node reached twice), every split on one of the `dimension` features, every leaf of
// class 0 or 1. Throws std::invalid_argument saying what is wrong.
void check_forest_structure(const cv::ml::RTrees& forest, std::size_t dimension);

}  // namespace pnlidar::classify
