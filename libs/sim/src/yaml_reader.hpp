#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "pnlidar/sim/types.hpp"

// Reading YAML that may be wrong: every getter records a "file:line:col: path: message"
// problem instead of throwing, so that one run reports all mistakes at once.
namespace pnlidar::sim::detail {

class Problems {
 public:
  void add(const std::string& file, const YAML::Mark& mark, const std::string& message);
  bool empty() const { return list_.empty(); }
  std::vector<std::string>& list() { return list_; }

 private:
  std::vector<std::string> list_;
};

// " (did you mean 'x'?)" for the closest candidate within a small edit distance, else "".
std::string did_you_mean(std::string_view word, std::span<const std::string> candidates);

std::string format_number(double value);

// Where a node came from, for messages: file, dotted path, and the problem sink.
struct Origin {
  const std::string* file;
  Problems* problems;

  void problem(const YAML::Node& at, const std::string& path, const std::string& message) const;
};

// Reads a scalar or a list of numbers; reports and returns false when it is not one.
bool read_number(const Origin& origin, const YAML::Node& value, const std::string& path,
                 double lo, double hi, double& out);
bool read_point(const Origin& origin, const YAML::Node& value, const std::string& path, Vec2& out);

// One YAML mapping. Keys are marked as known when asked for; report_unknown_keys() then
// names the rest, with a suggestion drawn from the known ones.
class MapReader {
 public:
  MapReader(const YAML::Node& node, std::string path, const Origin& origin);

  bool valid() const { return valid_; }
  const std::string& path() const { return path_; }
  std::string path_of(std::string_view key) const;
  const Origin& origin() const { return origin_; }
  const YAML::Node& node() const { return node_; }

  bool has(std::string_view key);
  YAML::Node child(std::string_view key);  // invalid node when absent

  double number(std::string_view key, double fallback, double lo, double hi);
  std::optional<double> optional_number(std::string_view key, double lo, double hi);
  double required_number(std::string_view key, double lo, double hi);
  bool boolean(std::string_view key, bool fallback);
  std::string text(std::string_view key, const std::string& fallback);
  // Index into `options`, or nullopt when absent or invalid (invalid is reported).
  std::optional<std::size_t> choice(std::string_view key, std::span<const std::string_view> options);
  std::optional<Vec2> point(std::string_view key);
  std::optional<Vec2> range(std::string_view key, double lo, double hi);  // [min, max]
  std::vector<Vec2> points(std::string_view key, std::size_t min_count);
  std::vector<double> numbers(std::string_view key, std::size_t count, double lo, double hi);

  void problem(std::string_view key, const std::string& message);  // at the key's value
  void problem_here(const std::string& message);                   // at the mapping
  void require(std::string_view key);
  void report_unknown_keys(std::string_view context = {});

 private:
  YAML::Node node_;
  std::string path_;
  Origin origin_;
  bool valid_ = false;
  std::set<std::string, std::less<>> known_;
};

}  // namespace pnlidar::sim::detail
