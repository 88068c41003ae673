#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "pnlidar/diagnostics.h"
#include "pnlidar/export.h"
#include "pnlidar/plugin.h"

namespace pnlidar {

// A plugin library that was loaded, or that was refused and why.
struct PluginRecord {
  std::string path;
  std::string name;
  std::string description;
  std::string framework_version;
  std::vector<std::string> types;  // stage types it registered
  std::string error;               // empty when it loaded
};

// The stage types known to one pipeline run, and the plugins they came from.
//
// Libraries are opened once per process (RTLD_NOW | RTLD_LOCAL) and never unloaded: code
// from a plugin (vtables, deleters, exception objects) may be referenced until exit.
class PNLIDAR_API StageRegistry {
 public:
  StageRegistry();
  ~StageRegistry();
  StageRegistry(const StageRegistry&) = delete;
  StageRegistry& operator=(const StageRegistry&) = delete;

  // The built-in plugin folder: <folder of the framework library>/pnlidar/plugins, which is
  // the same relative place in the build tree and in an installed tree.
  static std::filesystem::path builtin_plugin_dir();
  // Folders in PNLIDAR_PLUGIN_PATH (colon-separated), in order.
  static std::vector<std::filesystem::path> env_plugin_dirs();

  // Loads the built-in folder, then PNLIDAR_PLUGIN_PATH.
  void load_default_plugins();
  // Loads every pnlidar_*.so in `dir` (sorted by name), or the one file `path` names.
  // `origin` is where the path was asked for (a pipeline's plugin_paths entry), for errors.
  void load_path(const std::filesystem::path& path, const SourceLocation& origin = {});
  // Registers stages from a function linked into this process (tests, static builds).
  void load_static(const std::string& plugin_name, int (*register_fn)(Registrar&) noexcept);

  const StageTypeInfo* find(std::string_view type) const;
  std::vector<std::string> type_names() const;  // sorted
  std::vector<const StageTypeInfo*> types() const;  // sorted by type name
  const std::vector<PluginRecord>& plugins() const { return plugins_; }
  // Everything that went wrong while loading: refused libraries, duplicate stage types.
  const Diagnostics& load_errors() const { return errors_; }

 private:
  class Collector;
  void register_from(PluginRecord& record, PluginRegisterFn* fn, const SourceLocation& origin);
  void load_library(const std::filesystem::path& file, const SourceLocation& origin);

  std::map<std::string, StageTypeInfo, std::less<>> types_;
  std::vector<PluginRecord> plugins_;
  std::vector<std::string> loaded_paths_;  // canonical, to load each file once
  Diagnostics errors_;
};

}  // namespace pnlidar
