#pragma once

// Reading line-based text records (label and calibration files) with errors that name the
// file and line. Header-only and framework-free, shared by the io plugins' cores.

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace pnlidar::io {

[[noreturn]] inline void fail_at(const std::string& file, int line, const std::string& message) {
  throw std::runtime_error(file + ":" + std::to_string(line) + ": " + message);
}

// `word` as a finite float, or an error naming the column.
inline float parse_finite_float(std::string_view word, const std::string& file, int line, const char* column) {
  float v = 0;
  auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
  if (ec != std::errc() || end != word.data() + word.size() || !std::isfinite(v))
    fail_at(file, line, std::string(column) + " is not a finite number: '" + std::string(word) + "'");
  return v;
}

// The whole of a small text file; `what` names it in the error ("the label file").
inline std::string read_text_file(const std::filesystem::path& file, const char* what) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot open " + what);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace pnlidar::io
