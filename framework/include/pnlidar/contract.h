#pragma once

#include <string>
#include <string_view>
#include <deque>
#include <vector>

#include "pnlidar/export.h"
#include "pnlidar/params.h"
#include "pnlidar/payload.h"

namespace pnlidar {

// What a stage is for. Tools group stages by it; the validator uses it for a few rules
// (a source has no inputs; only evaluators report metrics).
enum class Category {
  Source, Filter, Clustering, Features, Classifier, Tracker, Expert, Learner, Sink, Evaluator,
  Utility
};
PNLIDAR_API const char* to_string(Category c);

struct PortSpec {
  std::string name;
  std::string type;  // payload type name, or kAnyPayload for inputs taking anything
  std::string doc;
  bool optional = false;  // inputs only: the stage runs even when nothing arrived

  PortSpec& optional_port() { optional = true; return *this; }
};

// A named, typed value shared between stages outside the stream graph (e.g. the model that
// a trainer publishes and a classifier reads). Readers see a new value from the next frame.
struct ResourceSpec {
  std::string name;
  std::string type;
  std::string doc;
  bool publishes = false;  // false: reads it
};

// Everything the framework knows about a stage type before creating one: what it is, the
// streams it reads and writes, its parameters. Filled by the stage's static declare().
class PNLIDAR_API Contract {
 public:
  Contract& doc(std::string one_line);
  Contract& category(Category c);

  template <PayloadType T>
  PortSpec& input(std::string name, std::string doc = {}) {
    return add_input(std::move(name), std::string(T::kTypeName), std::move(doc));
  }
  PortSpec& input_any(std::string name, std::string doc = {}) {
    return add_input(std::move(name), std::string(kAnyPayload), std::move(doc));
  }
  template <PayloadType T>
  PortSpec& output(std::string name, std::string doc = {}) {
    return add_output(std::move(name), std::string(T::kTypeName), std::move(doc));
  }

  // A parameter with a default (optional in YAML).
  template <class T>
  ParamSpec& param(std::string name, T default_value) {
    ParamSpec& p = add_param(std::move(name), param_type_of<T>());
    if constexpr (std::is_same_v<T, bool>) p.default_value(ParamValue(default_value));
    else if constexpr (std::is_integral_v<T>) p.default_value(ParamValue(std::int64_t(default_value)));
    else if constexpr (std::is_floating_point_v<T>) p.default_value(ParamValue(double(default_value)));
    else p.default_value(ParamValue(std::move(default_value)));
    return p;
  }
  ParamSpec& param(std::string name, const char* default_value) {
    return param<std::string>(std::move(name), std::string(default_value));
  }
  // A parameter the pipeline must give.
  template <class T>
  ParamSpec& required(std::string name) {
    return add_param(std::move(name), param_type_of<T>());
  }
  // A file or folder; relative values are resolved against the pipeline file's folder.
  ParamSpec& path(std::string name, std::string default_value = {});
  ParamSpec& required_path(std::string name);

  template <PayloadType T>
  ResourceSpec& publishes(std::string name, std::string doc = {}) {
    return add_resource(std::move(name), std::string(T::kTypeName), std::move(doc), true);
  }
  template <PayloadType T>
  ResourceSpec& reads(std::string name, std::string doc = {}) {
    return add_resource(std::move(name), std::string(T::kTypeName), std::move(doc), false);
  }

  const std::string& doc_text() const { return doc_; }
  Category category_value() const { return category_; }
  const std::deque<PortSpec>& inputs() const { return inputs_; }
  const std::deque<PortSpec>& outputs() const { return outputs_; }
  const std::deque<ParamSpec>& params() const { return params_; }
  const std::deque<ResourceSpec>& resources() const { return resources_; }
  const PortSpec* find_input(std::string_view name) const;
  const PortSpec* find_output(std::string_view name) const;
  const ParamSpec* find_param(std::string_view name) const;
  const ResourceSpec* find_resource(std::string_view name) const;

  // Problems in the declaration itself (duplicate names, ...), reported at registration.
  const std::vector<std::string>& declaration_errors() const { return errors_; }

 private:
  PortSpec& add_input(std::string name, std::string type, std::string doc);
  PortSpec& add_output(std::string name, std::string type, std::string doc);
  ParamSpec& add_param(std::string name, ParamType type);
  ResourceSpec& add_resource(std::string name, std::string type, std::string doc, bool publishes);

  std::string doc_;
  Category category_ = Category::Utility;
  // deques: references returned by the builders stay valid as more are added.
  std::deque<PortSpec> inputs_, outputs_;
  std::deque<ParamSpec> params_;
  std::deque<ResourceSpec> resources_;
  std::vector<std::string> errors_;
};

}  // namespace pnlidar
