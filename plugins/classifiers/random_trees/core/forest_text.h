#pragma once

// Only the YAML that OpenCV's own writer emits may reach OpenCV's reader. Debian's OpenCV
// 4.6 reads one byte before its buffer on a mapping key that is empty (`: 1` on a line of its
// own, found by the fuzzer under TSan and confirmed with valgrind), and a model file is text a
// user did not necessarily write. The subset: the `%YAML:1.0` and `---` lines, then lines of
// `key: value`, `key:`, `- ` items, and flow lists `[ ... ]` and maps `{ key:value, ... }`
// that may run over several lines; keys are identifiers, values numbers or plain words.

#include <string>

namespace pnlidar::classify {

// Throws std::invalid_argument naming the line (1-based) that is not of that subset.
void check_forest_text(const std::string& text);

}  // namespace pnlidar::classify
