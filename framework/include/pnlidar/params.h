#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "pnlidar/diagnostics.h"
#include "pnlidar/export.h"

namespace pnlidar {

// IntTable: a list of integer lists, e.g. segments [[0, 600, 10], [7200, 50, 96]].
enum class ParamType { Bool, Int, Double, String, Path, StringList, DoubleList, IntList, IntTable };

PNLIDAR_API const char* to_string(ParamType t);

using ParamValue = std::variant<bool, std::int64_t, double, std::string, std::vector<std::string>,
                                std::vector<double>, std::vector<std::int64_t>,
                                std::vector<std::vector<std::int64_t>>>;

// "0.5", "[a, b]", "true": how a value is shown in docs and messages.
PNLIDAR_API std::string to_string(const ParamValue& v);

// The C++ type a stage reads a parameter of type `t` as.
template <class T>
constexpr ParamType param_type_of() {
  if constexpr (std::is_same_v<T, bool>) return ParamType::Bool;
  else if constexpr (std::is_integral_v<T>) return ParamType::Int;
  else if constexpr (std::is_floating_point_v<T>) return ParamType::Double;
  else if constexpr (std::is_same_v<T, std::string>) return ParamType::String;
  else if constexpr (std::is_same_v<T, std::vector<std::string>>) return ParamType::StringList;
  else if constexpr (std::is_same_v<T, std::vector<double>>) return ParamType::DoubleList;
  else if constexpr (std::is_same_v<T, std::vector<std::int64_t>>) return ParamType::IntList;
  else if constexpr (std::is_same_v<T, std::vector<std::vector<std::int64_t>>>) return ParamType::IntTable;
  else static_assert(sizeof(T) == 0, "unsupported parameter type");
}

// The declaration of one parameter: its type, default, constraints and documentation.
// Built fluently in a stage's declare():
//   c.param<double>("tolerance", 0.5).above(0).unit("m").doc("cluster distance threshold");
class PNLIDAR_API ParamSpec {
 public:
  ParamSpec(std::string name, ParamType type);

  ParamSpec& doc(std::string text);
  ParamSpec& unit(std::string text);
  ParamSpec& default_value(ParamValue v);
  ParamSpec& required();
  // Inclusive bounds (at_least/at_most) and exclusive bounds (above/below), for numbers and
  // for each element of numeric lists.
  ParamSpec& at_least(double v);
  ParamSpec& at_most(double v);
  ParamSpec& above(double v);
  ParamSpec& below(double v);
  ParamSpec& range(double lo, double hi) { return at_least(lo).at_most(hi); }
  ParamSpec& choices(std::vector<std::string> allowed);
  // Lists only: the number of elements allowed.
  ParamSpec& length(std::size_t min, std::size_t max);
  // Paths only: the value may also be the bare name of a file shipped with pnlidar in
  // <pipelines>/<folder>/, `extension` optional (e.g. `scenario: tiny` for
  // pipelines/scenarios/tiny.yaml). A file of that name beside the pipeline comes first.
  ParamSpec& or_shipped(std::string folder, std::string extension);

  const std::string& name() const { return name_; }
  ParamType type() const { return type_; }
  bool is_required() const { return !default_.has_value(); }
  const std::optional<ParamValue>& default_val() const { return default_; }
  const std::string& doc_text() const { return doc_; }
  const std::string& unit_text() const { return unit_; }
  const std::vector<std::string>& allowed() const { return choices_; }
  const std::string& shipped_folder() const { return shipped_folder_; }
  const std::string& shipped_extension() const { return shipped_extension_; }
  // A one-line statement of the constraints, e.g. "> 0", "in [0, 1]", "one of: fast, pcl".
  std::string constraint_text() const;
  // Checks a value already of the right type against the constraints; empty when fine.
  std::string check(const ParamValue& v) const;

  std::optional<double> min_, max_;
  bool min_exclusive_ = false, max_exclusive_ = false;
  std::optional<std::size_t> min_len_, max_len_;

 private:
  std::string name_;
  ParamType type_;
  std::optional<ParamValue> default_;
  std::string doc_, unit_;
  std::vector<std::string> choices_;
  std::string shipped_folder_, shipped_extension_;
};

// A stage instance's validated parameters: every declared parameter has a value (given or
// default), of its declared type, within its constraints.
class PNLIDAR_API Params {
 public:
  struct Entry {
    ParamValue value;
    SourceLocation where;  // unknown for defaults
    bool from_default = false;
  };

  void set(const std::string& name, Entry e);
  bool has(const std::string& name) const;
  const Entry& entry(const std::string& name) const;  // throws std::out_of_range naming it

  template <class T>
  T get(const std::string& name) const {
    const ParamValue& v = entry(name).value;
    if constexpr (std::is_same_v<T, bool>) return std::get<bool>(v);
    else if constexpr (std::is_integral_v<T>) return static_cast<T>(std::get<std::int64_t>(v));
    else if constexpr (std::is_floating_point_v<T>) return static_cast<T>(std::get<double>(v));
    else return std::get<T>(v);
  }
  SourceLocation location(const std::string& name) const { return entry(name).where; }
  const std::map<std::string, Entry>& all() const { return values_; }

 private:
  std::map<std::string, Entry> values_;
};

}  // namespace pnlidar
