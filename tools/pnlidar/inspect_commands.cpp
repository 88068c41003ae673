#include <cstdio>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "pnlidar/pipeline.h"
#include "pnlidar/registry.h"

namespace pnlidar::cli {

namespace {

void load(StageRegistry& registry, const CommonOptions& common) {
  registry.load_default_plugins();
  for (const auto& p : common.plugin_paths) registry.load_path(p, SourceLocation{"--plugin-path", 0, 0});
}

int report_load_errors(const StageRegistry& registry) {
  if (registry.load_errors().empty()) return kExitOk;
  std::fprintf(stderr, "%s\n", registry.load_errors().str().c_str());
  return kExitConfig;
}

nlohmann::json param_json(const ParamSpec& p) {
  nlohmann::json j = {{"name", p.name()}, {"type", to_string(p.type())}, {"required", p.is_required()},
                      {"doc", p.doc_text()}, {"unit", p.unit_text()}};
  if (p.default_val()) j["default"] = to_string(*p.default_val());
  if (p.min_) j[p.min_exclusive_ ? "exclusive_minimum" : "minimum"] = *p.min_;
  if (p.max_) j[p.max_exclusive_ ? "exclusive_maximum" : "maximum"] = *p.max_;
  if (!p.allowed().empty()) j["choices"] = p.allowed();
  return j;
}

nlohmann::json stage_json(const StageTypeInfo& t) {
  const Contract& c = t.contract;
  nlohmann::json j = {{"type", t.type}, {"category", to_string(c.category_value())}, {"doc", c.doc_text()},
                      {"plugin", t.plugin}, {"library", t.library}};
  auto ports = [](const auto& list) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& p : list) a.push_back({{"name", p.name}, {"type", p.type}, {"doc", p.doc}, {"optional", p.optional}});
    return a;
  };
  j["inputs"] = ports(c.inputs());
  j["outputs"] = ports(c.outputs());
  j["params"] = nlohmann::json::array();
  for (const auto& p : c.params()) j["params"].push_back(param_json(p));
  j["resources"] = nlohmann::json::array();
  for (const auto& r : c.resources())
    j["resources"].push_back({{"name", r.name}, {"type", r.type}, {"doc", r.doc}, {"publishes", r.publishes}});
  return j;
}

}  // namespace

int list_plugins(const CommonOptions& common, bool json) {
  StageRegistry registry;
  load(registry, common);
  if (json) {
    nlohmann::json out = {{"stages", nlohmann::json::array()}, {"plugins", nlohmann::json::array()}};
    for (const auto* t : registry.types())
      out["stages"].push_back({{"type", t->type}, {"category", to_string(t->contract.category_value())},
                               {"library", t->library}, {"plugin", t->plugin}, {"doc", t->contract.doc_text()}});
    for (const auto& p : registry.plugins())
      out["plugins"].push_back({{"name", p.name}, {"path", p.path}, {"description", p.description},
                                {"framework_version", p.framework_version}, {"types", p.types}, {"error", p.error}});
    std::cout << out.dump(2) << "\n";
  } else {
    std::size_t width = 4, lib_width = 7;
    for (const auto* t : registry.types()) {
      width = std::max(width, t->type.size());
      lib_width = std::max(lib_width, std::filesystem::path(t->library).filename().string().size());
    }
    std::cout << fmt::format("{:<{}}  {:<10}  {:<{}}  {}\n", "TYPE", width, "CATEGORY", "LIBRARY", lib_width, "SUMMARY");
    for (const auto* t : registry.types())
      std::cout << fmt::format("{:<{}}  {:<10}  {:<{}}  {}\n", t->type, width, to_string(t->contract.category_value()),
                               std::filesystem::path(t->library).filename().string(), lib_width,
                               t->contract.doc_text());
    if (registry.types().empty())
      std::cout << fmt::format("(no stage types found; built-in plugin folder: {})\n",
                               StageRegistry::builtin_plugin_dir().string());
  }
  return report_load_errors(registry);
}

int describe_stage(const CommonOptions& common, const std::string& type, bool json) {
  StageRegistry registry;
  load(registry, common);
  const StageTypeInfo* t = registry.find(type);
  if (!t) {
    std::string hint = did_you_mean(type, registry.type_names());
    std::fprintf(stderr, "pnlidar: unknown stage type '%s'%s\n", type.c_str(),
                 hint.empty() ? " (run 'pnlidar plugins' to list them)" : fmt::format("; did you mean '{}'?", hint).c_str());
    report_load_errors(registry);
    return kExitConfig;
  }
  if (json) {
    std::cout << stage_json(*t).dump(2) << "\n";
    return kExitOk;
  }
  const Contract& c = t->contract;
  std::cout << fmt::format("{} ({})\n  {}\n  from {}\n", t->type, to_string(c.category_value()), c.doc_text(),
                           t->library.empty() ? t->plugin : t->library);
  auto ports = [](const char* title, const auto& list) {
    std::cout << fmt::format("\n{}:\n", title);
    if (list.empty()) std::cout << "  (none)\n";
    for (const auto& p : list)
      std::cout << fmt::format("  {:<16} {:<26} {}{}\n", p.name, p.type, p.doc, p.optional ? " (optional)" : "");
  };
  ports("Inputs", c.inputs());
  ports("Outputs", c.outputs());
  std::cout << "\nParameters:\n";
  if (c.params().empty()) std::cout << "  (none)\n";
  for (const auto& p : c.params()) {
    std::string def = p.is_required() ? "required" : "default " + to_string(*p.default_val());
    std::string unit = p.unit_text().empty() ? "" : " [" + p.unit_text() + "]";
    std::string cons = p.constraint_text();
    std::cout << fmt::format("  {:<16} {:<16} {}{}{}\n      {}\n", p.name(), to_string(p.type()), def, unit,
                             cons.empty() ? "" : "; " + cons, p.doc_text());
  }
  if (!c.resources().empty()) {
    std::cout << "\nShared resources:\n";
    for (const auto& r : c.resources())
      std::cout << fmt::format("  {:<16} {:<26} {} {}\n", r.name, r.type, r.publishes ? "publishes" : "reads", r.doc);
  }
  return kExitOk;
}

int validate_pipeline_file(const CommonOptions& common, const std::filesystem::path& file,
                           const std::vector<std::string>& sets, std::optional<std::uint64_t> seed) {
  StageRegistry registry;
  LoadOptions options;
  options.sets = sets;
  options.seed = seed;
  options.plugin_paths = common.plugin_paths;
  try {
    ValidatedPipeline vp = load_pipeline(file, options, registry);
    std::cout << fmt::format("{}: OK ({} stages, {} streams)\n", file.string(), vp.stages.size(), vp.streams.size());
    return kExitOk;
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    std::fprintf(stderr, "%s: %zu error(s)\n", file.string().c_str(), e.diagnostics().size());
    return kExitConfig;
  }
}

std::string yaml_quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace pnlidar::cli
