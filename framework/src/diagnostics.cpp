#include "pnlidar/diagnostics.h"

#include <algorithm>
#include <sstream>

namespace pnlidar {

std::string SourceLocation::str() const {
  if (file.empty()) return {};
  if (line <= 0) return file;
  if (column <= 0) return file + ":" + std::to_string(line);
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

std::string Diagnostic::str() const {
  std::string out;
  if (where.known()) out += where.str() + ": ";
  if (!stage.empty()) {
    out += "stage '" + stage + "'";
    if (!stage_type.empty()) out += " (" + stage_type + ")";
    out += ": ";
  }
  out += message;
  return out;
}

void Diagnostics::add(Diagnostic d) { items_.push_back(std::move(d)); }

void Diagnostics::add(SourceLocation where, std::string message) {
  items_.push_back(Diagnostic{std::move(where), {}, {}, std::move(message)});
}

void Diagnostics::merge(const Diagnostics& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

std::string Diagnostics::str() const {
  std::string out;
  for (const auto& d : items_) {
    if (!out.empty()) out += '\n';
    out += d.str();
  }
  return out;
}

ConfigError::ConfigError(Diagnostics diagnostics)
    : std::runtime_error(diagnostics.str()), diagnostics_(std::move(diagnostics)) {}
ConfigError::ConfigError(const std::string& message) : std::runtime_error(message) {
  diagnostics_.add({}, message);
}
ConfigError::~ConfigError() = default;
RuntimeError::~RuntimeError() = default;

ParamError::ParamError(std::string param, const std::string& message)
    : std::runtime_error(message), param_(std::move(param)) {}
ParamError::~ParamError() = default;

namespace {
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t subst = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, subst});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}
}  // namespace

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  // Close enough to be a typo: a third of the word, at least two edits allowed.
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const auto& c : candidates) {
    // The distance is at least the difference in length: such a candidate cannot qualify,
    // and a long word against every known name is quadratic for nothing.
    const std::size_t length_gap = c.size() > word.size() ? c.size() - word.size() : word.size() - c.size();
    if (length_gap > limit) continue;
    std::size_t d = edit_distance(word, c);
    if (d < best_d) best_d = d, best = c;
  }
  if (best_d == std::string::npos || best_d > limit) {
    // A wrong family with the right name ("cluster.adaptive") is still worth suggesting.
    auto dot = word.find('.');
    if (dot != std::string::npos) {
      std::string tail = word.substr(dot);
      for (const auto& c : candidates)
        if (c.size() > tail.size() && c.ends_with(tail)) return c;
    }
    return {};
  }
  return best;
}

}  // namespace pnlidar
