#include "yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pnlidar::sim::detail {
namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> previous(b.size() + 1);
  std::vector<std::size_t> current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

std::string describe(const YAML::Node& value) {
  if (value.IsScalar()) return "'" + value.Scalar() + "'";
  if (value.IsSequence()) return "a list";
  if (value.IsMap()) return "a mapping";
  return "nothing";
}

}  // namespace

void Problems::add(const std::string& file, const YAML::Mark& mark, const std::string& message) {
  if (mark.is_null()) {
    list_.push_back(file + ": " + message);
  } else {
    list_.push_back(file + ":" + std::to_string(mark.line + 1) + ":" +
                    std::to_string(mark.column + 1) + ": " + message);
  }
}

std::string did_you_mean(std::string_view word, std::span<const std::string> candidates) {
  const std::string* best = nullptr;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const std::string& candidate : candidates) {
    // The distance is at least the difference in length, so such a candidate cannot win.
    const std::size_t gap = std::max(candidate.size(), word.size()) - std::min(candidate.size(), word.size());
    if (gap >= best_distance) continue;
    const std::size_t distance = edit_distance(word, candidate);
    if (distance < best_distance) {
      best_distance = distance;
      best = &candidate;
    }
  }
  return best ? " (did you mean '" + *best + "'?)" : "";
}

std::string format_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

void Origin::problem(const YAML::Node& at, const std::string& path,
                     const std::string& message) const {
  const YAML::Mark mark = at.IsDefined() ? at.Mark() : YAML::Mark::null_mark();
  if (path.empty() && message.rfind(": ", 0) == 0) {
    problems->add(*file, mark, message.substr(2));
  } else {
    problems->add(*file, mark, path + message);
  }
}

bool read_number(const Origin& origin, const YAML::Node& value, const std::string& path,
                 double lo, double hi, double& out) {
  double parsed = 0.0;
  bool ok = value.IsScalar();
  if (ok) {
    try {
      parsed = value.as<double>();
    } catch (const YAML::BadConversion&) {
      ok = false;
    }
  }
  if (!ok || !std::isfinite(parsed)) {
    origin.problem(value, path, ": expected a number, got " + describe(value));
    return false;
  }
  if (parsed < lo || parsed > hi) {
    origin.problem(value, path, " = " + value.Scalar() + "; must be in [" + format_number(lo) +
                                    ", " + format_number(hi) + "]");
    return false;
  }
  out = parsed;
  return true;
}

bool read_point(const Origin& origin, const YAML::Node& value, const std::string& path,
                Vec2& out) {
  if (!value.IsSequence() || value.size() != 2) {
    origin.problem(value, path, ": expected [x, y] in metres, got " + describe(value));
    return false;
  }
  constexpr double kWorldLimit = 10000.0;
  bool ok = read_number(origin, value[0], path + "[0]", -kWorldLimit, kWorldLimit, out.x);
  ok = read_number(origin, value[1], path + "[1]", -kWorldLimit, kWorldLimit, out.y) && ok;
  return ok;
}

MapReader::MapReader(const YAML::Node& node, std::string path, const Origin& origin)
    : node_(node), path_(std::move(path)), origin_(origin), valid_(node.IsMap()) {
  if (!valid_ && node.IsDefined() && !node.IsNull()) {
    origin_.problem(node, path_, ": expected a mapping of keys, got " + describe(node));
  }
}

std::string MapReader::path_of(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

bool MapReader::has(std::string_view key) { return child(key).IsDefined(); }

YAML::Node MapReader::child(std::string_view key) {
  known_.emplace(key);
  if (!valid_) return YAML::Node(YAML::NodeType::Undefined);
  const YAML::Node& map = node_;  // const lookup: never inserts the key
  YAML::Node value = map[std::string(key)];
  if (!value.IsDefined() || value.IsNull()) return YAML::Node(YAML::NodeType::Undefined);
  return value;
}

double MapReader::number(std::string_view key, double fallback, double lo, double hi) {
  return optional_number(key, lo, hi).value_or(fallback);
}

std::optional<double> MapReader::optional_number(std::string_view key, double lo, double hi) {
  const YAML::Node value = child(key);
  double out = 0.0;
  if (value.IsDefined() && read_number(origin_, value, path_of(key), lo, hi, out)) return out;
  return std::nullopt;
}

double MapReader::required_number(std::string_view key, double lo, double hi) {
  require(key);
  return number(key, lo, lo, hi);
}

bool MapReader::boolean(std::string_view key, bool fallback) {
  const YAML::Node value = child(key);
  if (!value.IsDefined()) return fallback;
  if (value.IsScalar()) {
    try {
      return value.as<bool>();
    } catch (const YAML::BadConversion&) {
    }
  }
  origin_.problem(value, path_of(key), ": expected true or false, got " + describe(value));
  return fallback;
}

std::string MapReader::text(std::string_view key, const std::string& fallback) {
  const YAML::Node value = child(key);
  if (!value.IsDefined()) return fallback;
  if (!value.IsScalar()) {
    origin_.problem(value, path_of(key), ": expected text, got " + describe(value));
    return fallback;
  }
  return value.Scalar();
}

std::optional<std::size_t> MapReader::choice(std::string_view key,
                                             std::span<const std::string_view> options) {
  const YAML::Node value = child(key);
  if (!value.IsDefined()) return std::nullopt;
  const std::string word = value.IsScalar() ? value.Scalar() : std::string();
  for (std::size_t i = 0; i < options.size(); ++i) {
    if (word == options[i]) return i;
  }
  std::string listed;
  std::vector<std::string> names;
  for (std::string_view option : options) {
    listed += (listed.empty() ? "" : ", ") + std::string(option);
    names.emplace_back(option);
  }
  origin_.problem(value, path_of(key),
                  " = " + (value.IsScalar() ? word : describe(value)) + "; must be one of " +
                      listed + did_you_mean(word, names));
  return std::nullopt;
}

std::optional<Vec2> MapReader::point(std::string_view key) {
  const YAML::Node value = child(key);
  Vec2 out;
  if (value.IsDefined() && read_point(origin_, value, path_of(key), out)) return out;
  return std::nullopt;
}

std::optional<Vec2> MapReader::range(std::string_view key, double lo, double hi) {
  const std::vector<double> pair = numbers(key, 2, lo, hi);
  if (pair.size() != 2) return std::nullopt;
  if (pair[0] > pair[1]) {
    problem(key, ": [min, max] has min > max");
    return std::nullopt;
  }
  return Vec2{pair[0], pair[1]};
}

std::vector<Vec2> MapReader::points(std::string_view key, std::size_t min_count) {
  const YAML::Node value = child(key);
  std::vector<Vec2> out;
  if (!value.IsDefined()) return out;
  if (!value.IsSequence() || value.size() < min_count) {
    origin_.problem(value, path_of(key),
                    ": expected a list of at least " + std::to_string(min_count) +
                        " [x, y] points, got " + describe(value));
    return out;
  }
  bool ok = true;
  for (std::size_t i = 0; i < value.size(); ++i) {
    Vec2 p;
    ok = read_point(origin_, value[i], path_of(key) + "[" + std::to_string(i) + "]", p) && ok;
    out.push_back(p);
  }
  if (!ok) out.clear();
  return out;
}

std::vector<double> MapReader::numbers(std::string_view key, std::size_t count, double lo,
                                       double hi) {
  const YAML::Node value = child(key);
  std::vector<double> out;
  if (!value.IsDefined()) return out;
  if (!value.IsSequence() || value.size() != count) {
    origin_.problem(value, path_of(key),
                    ": expected a list of " + std::to_string(count) + " numbers, got " +
                        describe(value));
    return out;
  }
  bool ok = true;
  for (std::size_t i = 0; i < count; ++i) {
    double number = 0.0;
    ok = read_number(origin_, value[i], path_of(key) + "[" + std::to_string(i) + "]", lo, hi,
                     number) &&
         ok;
    out.push_back(number);
  }
  if (!ok) out.clear();
  return out;
}

void MapReader::problem(std::string_view key, const std::string& message) {
  const YAML::Node value = child(key);
  origin_.problem(value.IsDefined() ? value : node_, path_of(key), message);
}

void MapReader::problem_here(const std::string& message) {
  origin_.problem(node_, path_, ": " + message);
}

void MapReader::require(std::string_view key) {
  if (!has(key)) problem_here("missing required key '" + std::string(key) + "'");
}

void MapReader::report_unknown_keys(std::string_view context) {
  if (!valid_) return;
  const std::vector<std::string> known(known_.begin(), known_.end());
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (known_.count(key)) continue;
    origin_.problem(it->first, path_,
                    ": unknown key '" + key + "'" +
                        (context.empty() ? "" : " " + std::string(context)) +
                        did_you_mean(key, known));
  }
}

}  // namespace pnlidar::sim::detail
