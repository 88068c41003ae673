#include "pnlidar/stage.h"

#include <cctype>

#include <fmt/format.h>

#include "pnlidar/plugin.h"
#include "runtime.h"

namespace pnlidar {

Payload::~Payload() = default;
Stage::~Stage() = default;
void Stage::open(StageContext&, const Params&) {}
void Stage::finish(FrameContext&) {}
void Stage::close(StageContext&) {}
void Stage::reset() {}
nlohmann::json Stage::metrics() const { return nullptr; }
detail::StageHandle::~StageHandle() = default;
Registrar::~Registrar() = default;
TaskQueue::~TaskQueue() = default;

const std::string& StageContext::name() const { return rt_.name(); }
const std::string& StageContext::type() const { return rt_.type(); }
const Logger& StageContext::log() const { return rt_.log; }
std::uint64_t StageContext::seed() const { return rt_.seed; }
const std::filesystem::path& StageContext::output_dir() const { return rt_.output_dir; }
const std::filesystem::path& StageContext::pipeline_dir() const { return rt_.pipeline_dir; }
bool StageContext::deterministic() const { return rt_.deterministic; }
TaskQueue& StageContext::tasks() { return *rt_.tasks; }
bool StageContext::stop_requested() const { return rt_.stop && rt_.stop->load(); }
bool StageContext::resuming() const { return rt_.resume; }
void StageContext::set_expected_frames(std::uint64_t n) {
  if (rt_.expected_frames) *rt_.expected_frames = n;
}

void StageContext::describe_output(std::string_view port, nlohmann::json description) {
  const auto& specs = rt_.contract().outputs();
  for (std::size_t i = 0; i < specs.size(); ++i)
    if (specs[i].name == port) {
      (*rt_.descriptions)[std::size_t(rt_.stage->output_streams[i])] = std::move(description);
      return;
    }
  throw std::logic_error(fmt::format("output '{}' is not declared in the stage's contract", port));
}

const nlohmann::json& StageContext::input_description(std::string_view port) const {
  static const nlohmann::json none;
  const auto& specs = rt_.contract().inputs();
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (specs[i].name != port) continue;
    int s = rt_.stage->input_streams[i];
    return s < 0 ? none : (*rt_.descriptions)[std::size_t(s)];
  }
  throw std::logic_error(fmt::format("input '{}' is not declared in the stage's contract", port));
}

void StageContext::describe_features(std::string_view port, const FeatureSetDescription& features) {
  describe_output(port, features.to_json());
}

std::optional<FeatureSetDescription> StageContext::input_features(std::string_view port) const {
  const nlohmann::json& announced = input_description(port);
  if (!FeatureSetDescription::announced_in(announced)) return std::nullopt;
  try {
    return FeatureSetDescription::from_json(announced);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(fmt::format("input '{}': its producer announced a malformed feature set: {}", port, e.what()));
  }
}

ResourceCell* StageContext::resource_cell(std::string_view name, std::string_view type) const {
  const auto& specs = rt_.contract().resources();
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (specs[i].name != name) continue;
    if (specs[i].type != type)
      throw std::logic_error(fmt::format("resource '{}' is declared as {} but requested as {}", name,
                                         specs[i].type, type));
    return i < rt_.resources.size() ? rt_.resources[i] : nullptr;
  }
  throw std::logic_error(fmt::format("resource '{}' is not declared in the stage's contract", name));
}

Packet FrameContext::input_packet(std::string_view port) const {
  const auto& specs = rt_.contract().inputs();
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (specs[i].name != port) continue;
    int s = rt_.stage->input_streams[i];
    return s < 0 ? nullptr : (*rt_.streams)[std::size_t(s)];
  }
  throw std::logic_error(fmt::format("input '{}' is not declared in the stage's contract", port));
}

void FrameContext::missing_input(std::string_view port, std::string_view type) const {
  Packet p = input_packet(port);
  if (p)
    throw RuntimeError(fmt::format("input '{}' carries {} but {} was requested", port,
                                   p->type_name(), type));
  throw RuntimeError(fmt::format("nothing arrived on input '{}' this frame", port));
}

void FrameContext::output_packet(std::string_view port, Packet p, std::string_view type) {
  const auto& specs = rt_.contract().outputs();
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (specs[i].name != port) continue;
    if (specs[i].type != type)
      throw std::logic_error(fmt::format("output '{}' is declared as {} but {} was emitted", port,
                                         specs[i].type, type));
    if (rt_.emitted[i]) throw std::logic_error(fmt::format("output '{}' emitted twice in one frame", port));
    rt_.emitted[i] = true;
    (*rt_.streams)[std::size_t(rt_.stage->output_streams[i])] = std::move(p);
    return;
  }
  throw std::logic_error(fmt::format("output '{}' is not declared in the stage's contract", port));
}

void FrameContext::end_of_stream() { rt_.end_of_stream = true; }

ParamIssue ParamIssue::from_named_problem(std::string_view problem) {
  auto is_name_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.'; };
  std::size_t end = 0;
  while (end < problem.size() && is_name_char(problem[end])) ++end;
  std::string_view rest = problem.substr(end);
  if (end == 0 || rest.empty() || (rest[0] != ' ' && rest[0] != ':')) return {"", std::string(problem)};
  if (rest[0] == ':') rest.remove_prefix(1);
  while (!rest.empty() && rest[0] == ' ') rest.remove_prefix(1);
  if (rest.empty()) return {"", std::string(problem)};
  return {std::string(problem.substr(0, end)), std::string(rest)};
}

}  // namespace pnlidar
