#pragma once

// Line handling shared by the sample-file readers. Internal to pnlidar::sample_files.

#include <algorithm>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <string_view>

#include "pnlidar/learning/sample_files.h"

namespace pnlidar::sample_files::detail {

inline std::string read_text(const std::filesystem::path& p, const char* what) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error(p.string() + ": cannot open the " + what);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

[[noreturn]] inline void bad_line(const std::string& where, std::size_t line, const std::string& message) {
  throw std::runtime_error(where + ":" + std::to_string(line) + ": " + message);
}

// With drop_torn_tail, removes a last line that has no newline from `text` and says so in `torn`.
inline void cut_torn_tail(std::string_view& text, const ReadOptions& options, TornTail* torn) {
  if (torn) *torn = {};
  if (!options.drop_torn_tail || text.empty() || text.back() == '\n') return;
  const std::size_t last_newline = text.rfind('\n');
  const std::size_t keep = last_newline == std::string_view::npos ? 0 : last_newline + 1;
  if (torn) torn->line = std::size_t(std::count(text.begin(), text.begin() + std::ptrdiff_t(keep), '\n')) + 1;
  if (torn) torn->bytes = text.size() - keep;
  text = text.substr(0, keep);
}

// Calls line(number, text) for every line, without its newline (nor a CR before it).
template <class F>
void for_each_line(std::string_view text, F&& line) {
  std::size_t number = 0;
  while (!text.empty()) {
    const std::size_t eol = std::min(text.find('\n'), text.size());
    std::string_view rest = text.substr(0, eol);
    text.remove_prefix(std::min(eol + 1, text.size()));
    if (!rest.empty() && rest.back() == '\r') rest.remove_suffix(1);
    line(++number, rest);
  }
}

}  // namespace pnlidar::sample_files::detail
