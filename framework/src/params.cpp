#include "pnlidar/params.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace pnlidar {

const char* to_string(ParamType t) {
  switch (t) {
    case ParamType::Bool: return "bool";
    case ParamType::Int: return "int";
    case ParamType::Double: return "double";
    case ParamType::String: return "string";
    case ParamType::Path: return "path";
    case ParamType::StringList: return "list of strings";
    case ParamType::DoubleList: return "list of doubles";
    case ParamType::IntList: return "list of ints";
    case ParamType::IntTable: return "list of int lists";
  }
  return "?";
}

namespace {
std::string number(double v) {
  if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e15) return fmt::format("{}", (long long)v);
  return fmt::format("{}", v);
}
}  // namespace

std::string to_string(const ParamValue& v) {
  return std::visit(
      [](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>) return x ? "true" : "false";
        else if constexpr (std::is_same_v<T, std::int64_t>) return std::to_string(x);
        else if constexpr (std::is_same_v<T, double>) return number(x);
        else if constexpr (std::is_same_v<T, std::string>) return x;
        else {
          std::string out = "[";
          for (std::size_t i = 0; i < x.size(); ++i) {
            if (i) out += ", ";
            if constexpr (std::is_same_v<T, std::vector<std::string>>) out += x[i];
            else if constexpr (std::is_same_v<T, std::vector<double>>) out += number(x[i]);
            else if constexpr (std::is_same_v<T, std::vector<std::int64_t>>) out += std::to_string(x[i]);
            else out += to_string(ParamValue(x[i]));
          }
          return out + "]";
        }
      },
      v);
}

ParamSpec::ParamSpec(std::string name, ParamType type) : name_(std::move(name)), type_(type) {}
ParamSpec& ParamSpec::doc(std::string text) { doc_ = std::move(text); return *this; }
ParamSpec& ParamSpec::unit(std::string text) { unit_ = std::move(text); return *this; }
ParamSpec& ParamSpec::default_value(ParamValue v) { default_ = std::move(v); return *this; }
ParamSpec& ParamSpec::required() { default_.reset(); return *this; }
ParamSpec& ParamSpec::at_least(double v) { min_ = v; min_exclusive_ = false; return *this; }
ParamSpec& ParamSpec::at_most(double v) { max_ = v; max_exclusive_ = false; return *this; }
ParamSpec& ParamSpec::above(double v) { min_ = v; min_exclusive_ = true; return *this; }
ParamSpec& ParamSpec::below(double v) { max_ = v; max_exclusive_ = true; return *this; }
ParamSpec& ParamSpec::choices(std::vector<std::string> allowed) { choices_ = std::move(allowed); return *this; }
ParamSpec& ParamSpec::length(std::size_t min, std::size_t max) { min_len_ = min; max_len_ = max; return *this; }
ParamSpec& ParamSpec::or_shipped(std::string folder, std::string extension) {
  shipped_folder_ = std::move(folder);
  shipped_extension_ = std::move(extension);
  return *this;
}

std::string ParamSpec::constraint_text() const {
  std::vector<std::string> parts;
  if (min_ && max_) {
    parts.push_back(fmt::format("in {}{}, {}{}", min_exclusive_ ? "(" : "[", number(*min_),
                                number(*max_), max_exclusive_ ? ")" : "]"));
  } else if (min_) {
    parts.push_back(fmt::format("{} {}", min_exclusive_ ? ">" : ">=", number(*min_)));
  } else if (max_) {
    parts.push_back(fmt::format("{} {}", max_exclusive_ ? "<" : "<=", number(*max_)));
  }
  if (!choices_.empty()) parts.push_back("one of: " + fmt::format("{}", fmt::join(choices_, ", ")));
  if (!shipped_folder_.empty()) parts.push_back("or the name of a shipped one in pipelines/" + shipped_folder_);
  if (min_len_ && max_len_) {
    if (*min_len_ == *max_len_) parts.push_back(fmt::format("exactly {} elements", *min_len_));
    else parts.push_back(fmt::format("{} to {} elements", *min_len_, *max_len_));
  }
  return fmt::format("{}", fmt::join(parts, "; "));
}

namespace {
std::string check_number(const ParamSpec& s, double v) {
  if (!std::isfinite(v)) return "must be a finite number";
  bool low = s.min_ && (s.min_exclusive_ ? !(v > *s.min_) : !(v >= *s.min_));
  bool high = s.max_ && (s.max_exclusive_ ? !(v < *s.max_) : !(v <= *s.max_));
  if (low || high) return "must be " + s.constraint_text();
  return {};
}
std::string check_choice(const ParamSpec& s, const std::string& v) {
  if (s.allowed().empty()) return {};
  for (const auto& c : s.allowed())
    if (c == v) return {};
  return "must be one of: " + fmt::format("{}", fmt::join(s.allowed(), ", "));
}
}  // namespace

std::string ParamSpec::check(const ParamValue& v) const {
  auto check_len = [&](std::size_t n) -> std::string {
    if ((min_len_ && n < *min_len_) || (max_len_ && n > *max_len_))
      return fmt::format("has {} elements; must have {}", n, constraint_text());
    return {};
  };
  return std::visit(
      [&](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>) return {};
        else if constexpr (std::is_same_v<T, std::int64_t> || std::is_same_v<T, double>)
          return check_number(*this, double(x));
        else if constexpr (std::is_same_v<T, std::string>) return check_choice(*this, x);
        else {
          if (auto e = check_len(x.size()); !e.empty()) return e;
          for (const auto& e : x) {
            std::string r;
            if constexpr (std::is_same_v<T, std::vector<std::string>>) r = check_choice(*this, e);
            else if constexpr (std::is_same_v<T, std::vector<std::vector<std::int64_t>>>) {
              // Range constraints apply to every number of every row.
              for (std::int64_t n : e)
                if (r = check_number(*this, double(n)); !r.empty()) break;
            } else r = check_number(*this, double(e));
            if (!r.empty()) return "element " + to_string(ParamValue(e)) + " " + r;
          }
          return {};
        }
      },
      v);
}

void Params::set(const std::string& name, Entry e) { values_[name] = std::move(e); }
bool Params::has(const std::string& name) const { return values_.count(name) != 0; }
const Params::Entry& Params::entry(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end())
    throw std::out_of_range("no parameter '" + name + "' (is it declared in the stage's contract?)");
  return it->second;
}

}  // namespace pnlidar
