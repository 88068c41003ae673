#include "pnlidar/contract.h"

namespace pnlidar {

const char* to_string(Category c) {
  switch (c) {
    case Category::Source: return "source";
    case Category::Filter: return "filter";
    case Category::Clustering: return "clustering";
    case Category::Features: return "features";
    case Category::Classifier: return "classifier";
    case Category::Tracker: return "tracker";
    case Category::Expert: return "expert";
    case Category::Learner: return "learner";
    case Category::Sink: return "sink";
    case Category::Evaluator: return "evaluator";
    case Category::Utility: return "utility";
  }
  return "?";
}

Contract& Contract::doc(std::string one_line) { doc_ = std::move(one_line); return *this; }
Contract& Contract::category(Category c) { category_ = c; return *this; }

namespace {
template <class Seq>
bool has_name(const Seq& seq, const std::string& name) {
  for (const auto& x : seq)
    if (x.name() == name) return true;
  return false;
}
template <class Seq>
bool has_port(const Seq& seq, const std::string& name) {
  for (const auto& x : seq)
    if (x.name == name) return true;
  return false;
}
}  // namespace

PortSpec& Contract::add_input(std::string name, std::string type, std::string doc) {
  if (has_port(inputs_, name)) errors_.push_back("input '" + name + "' declared twice");
  return inputs_.emplace_back(PortSpec{std::move(name), std::move(type), std::move(doc), false});
}
PortSpec& Contract::add_output(std::string name, std::string type, std::string doc) {
  if (has_port(outputs_, name)) errors_.push_back("output '" + name + "' declared twice");
  if (type == kAnyPayload) errors_.push_back("output '" + name + "' must have a concrete type");
  return outputs_.emplace_back(PortSpec{std::move(name), std::move(type), std::move(doc), false});
}
ParamSpec& Contract::add_param(std::string name, ParamType type) {
  if (has_name(params_, name)) errors_.push_back("parameter '" + name + "' declared twice");
  return params_.emplace_back(std::move(name), type);
}
ParamSpec& Contract::path(std::string name, std::string default_value) {
  ParamSpec& p = add_param(std::move(name), ParamType::Path);
  p.default_value(ParamValue(std::move(default_value)));
  return p;
}
ParamSpec& Contract::required_path(std::string name) { return add_param(std::move(name), ParamType::Path); }
ResourceSpec& Contract::add_resource(std::string name, std::string type, std::string doc, bool publishes) {
  if (has_port(resources_, name)) errors_.push_back("resource '" + name + "' declared twice");
  return resources_.emplace_back(ResourceSpec{std::move(name), std::move(type), std::move(doc), publishes});
}

template <class Seq>
static auto* find_named(const Seq& seq, std::string_view name) {
  for (const auto& x : seq)
    if (x.name == name) return &x;
  return static_cast<decltype(&seq.front())>(nullptr);
}
const PortSpec* Contract::find_input(std::string_view name) const { return find_named(inputs_, name); }
const PortSpec* Contract::find_output(std::string_view name) const { return find_named(outputs_, name); }
const ResourceSpec* Contract::find_resource(std::string_view name) const { return find_named(resources_, name); }
const ParamSpec* Contract::find_param(std::string_view name) const {
  for (const auto& p : params_)
    if (p.name() == name) return &p;
  return nullptr;
}

}  // namespace pnlidar
