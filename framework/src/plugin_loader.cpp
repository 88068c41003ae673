#include <algorithm>
#include <cstdlib>
#include <mutex>

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <fmt/format.h>

#include "pnlidar/registry.h"

namespace pnlidar {

const char* framework_build_fingerprint() { return PNLIDAR_BUILD_FINGERPRINT; }

namespace {

namespace fs = std::filesystem;

// Every library this process opened, kept until exit on purpose: objects, vtables and
// exception types from a plugin may be referenced anywhere until then. Never destroyed,
// so no static destructor can unload a library under a live object.
struct LibraryTable {
  std::mutex mutex;
  std::map<std::string, std::shared_ptr<boost::dll::shared_library>> by_path;
};
LibraryTable& library_table() {
  static auto* table = new LibraryTable();
  return *table;
}

std::string major_minor(const std::string& version) {
  auto first = version.find('.');
  if (first == std::string::npos) return version;
  auto second = version.find('.', first + 1);
  return version.substr(0, second);
}

}  // namespace

class StageRegistry::Collector final : public Registrar {
 public:
  Collector(StageRegistry& reg, PluginRecord& rec, const SourceLocation& where)
      : reg_(reg), rec_(rec), where_(where) {}
  void error(std::string message) override {
    ++errors;
    reg_.errors_.add(where_, fmt::format("plugin '{}': {}", rec_.name, message));
  }
  int errors = 0;

 protected:
  void add_type(StageTypeInfo info) override {
    const std::string& t = info.type;
    auto dot = t.find('.');
    bool well_formed = dot != std::string::npos && dot > 0 && dot + 1 < t.size() &&
                       std::all_of(t.begin(), t.end(), [](char c) {
                         return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '.';
                       }) &&
                       t.find('.', dot + 1) == std::string::npos;
    if (!well_formed) {
      error(fmt::format("stage type '{}' is not of the form <family>.<name> in lower_snake_case", t));
      return;
    }
    for (const auto& e : info.contract.declaration_errors()) error(fmt::format("stage type '{}': {}", t, e));
    if (!info.contract.declaration_errors().empty()) return;
    if (auto it = reg_.types_.find(t); it != reg_.types_.end()) {
      std::string first = it->second.library.empty() ? it->second.plugin : it->second.library;
      std::string second = rec_.path.empty() ? rec_.name : rec_.path;
      reg_.errors_.add(where_, fmt::format("stage type '{}' is registered twice: by {} and by {}", t,
                                           first, second));
      ++errors;
      return;
    }
    info.library = rec_.path;
    info.plugin = rec_.name;
    rec_.types.push_back(t);
    reg_.types_.emplace(t, std::move(info));
  }

 private:
  StageRegistry& reg_;
  PluginRecord& rec_;
  SourceLocation where_;
};

StageRegistry::StageRegistry() = default;
StageRegistry::~StageRegistry() = default;

fs::path StageRegistry::builtin_plugin_dir() {
  // The framework library's own location, whichever executable loaded it.
  fs::path self = boost::dll::this_line_location();
  std::error_code ec;
  if (fs::path canonical = fs::weakly_canonical(self, ec); !ec) self = canonical;
  return self.parent_path() / PNLIDAR_PLUGIN_SUBDIR;
}

std::vector<fs::path> StageRegistry::env_plugin_dirs() {
  std::vector<fs::path> out;
  const char* env = std::getenv("PNLIDAR_PLUGIN_PATH");
  if (!env) return out;
  std::string s(env);
  std::size_t start = 0;
  while (start <= s.size()) {
    auto end = s.find(':', start);
    if (end == std::string::npos) end = s.size();
    if (end > start) out.emplace_back(s.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

void StageRegistry::load_default_plugins() {
  fs::path builtin = builtin_plugin_dir();
  std::error_code ec;
  if (fs::is_directory(builtin, ec)) load_path(builtin);
  for (const auto& dir : env_plugin_dirs())
    load_path(dir, SourceLocation{"PNLIDAR_PLUGIN_PATH", 0, 0});
}

void StageRegistry::load_path(const fs::path& path, const SourceLocation& origin) {
  std::error_code ec;
  auto status = fs::status(path, ec);
  SourceLocation where = origin.known() ? origin : SourceLocation{path.string(), 0, 0};
  if (ec || !fs::exists(status)) {
    errors_.add(where, fmt::format("plugin path '{}' does not exist", path.string()));
    return;
  }
  if (!fs::is_directory(status)) {
    load_library(path, origin);
    return;
  }
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(path, ec)) {
    const auto name = entry.path().filename().string();
    if (entry.is_regular_file() && name.starts_with("pnlidar_") && entry.path().extension() == ".so")
      files.push_back(entry.path());
  }
  if (ec) errors_.add(where, fmt::format("cannot list plugin folder '{}': {}", path.string(), ec.message()));
  std::sort(files.begin(), files.end());
  for (const auto& f : files) load_library(f, origin);
}

void StageRegistry::load_library(const fs::path& file, const SourceLocation& origin) {
  std::error_code ec;
  fs::path canonical = fs::weakly_canonical(file, ec);
  std::string key = ec ? file.string() : canonical.string();
  if (std::find(loaded_paths_.begin(), loaded_paths_.end(), key) != loaded_paths_.end()) return;
  loaded_paths_.push_back(key);

  PluginRecord& rec = plugins_.emplace_back();
  rec.path = file.string();
  rec.name = file.stem().string();
  SourceLocation where = origin.known() ? origin : SourceLocation{file.string(), 0, 0};
  auto refuse = [&](std::string why) {
    rec.error = why;
    std::string msg = origin.known() ? fmt::format("{}: {}", file.string(), why) : why;
    errors_.add(SourceLocation{where}, msg);
  };

  std::shared_ptr<boost::dll::shared_library> lib;
  {
    auto& table = library_table();
    std::lock_guard lock(table.mutex);
    auto it = table.by_path.find(key);
    if (it != table.by_path.end()) {
      lib = it->second;
    } else {
      try {
        // rtld_now: a missing symbol fails here, with the loader's message, not mid-run.
        lib = std::make_shared<boost::dll::shared_library>(
            fs::path(key), boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
      } catch (const std::exception& e) {
        refuse(fmt::format("cannot load plugin: {}", e.what()));
        return;
      }
      table.by_path.emplace(key, lib);
    }
  }

  if (!lib->has("pnlidar_plugin_manifest_v1")) {
    refuse("not a pnlidar plugin: it exports no 'pnlidar_plugin_manifest_v1' (build it with "
           "pnlidar_add_plugin() and define it with PNLIDAR_PLUGIN(...))");
    return;
  }
  const PluginManifest& m = lib->get_alias<const PluginManifest>("pnlidar_plugin_manifest_v1");
  if (m.abi_version != PNLIDAR_PLUGIN_ABI_VERSION) {
    refuse(fmt::format("plugin ABI version {} does not match the framework's ABI version {}; rebuild "
                       "the plugin against this framework",
                       m.abi_version, PNLIDAR_PLUGIN_ABI_VERSION));
    return;
  }
  // From here on, the manifest's strings are known to be laid out as this ABI says.
  rec.name = m.plugin_name ? m.plugin_name : rec.name;
  rec.description = m.description ? m.description : "";
  rec.framework_version = m.framework_version ? m.framework_version : "";
  if (major_minor(rec.framework_version) != major_minor(PNLIDAR_VERSION_STRING)) {
    refuse(fmt::format("plugin built for framework version {}, this framework is version {}",
                       rec.framework_version, PNLIDAR_VERSION_STRING));
    return;
  }
  std::string fingerprint = m.build_fingerprint ? m.build_fingerprint : "";
  if (fingerprint != framework_build_fingerprint()) {
    refuse(fmt::format("plugin build fingerprint '{}' does not match the framework's '{}'", fingerprint,
                       framework_build_fingerprint()));
    return;
  }
  if (!lib->has("pnlidar_plugin_register_v1")) {
    refuse("plugin exports a manifest but no 'pnlidar_plugin_register_v1' function");
    return;
  }
  auto& fn = lib->get_alias<PluginRegisterFn>("pnlidar_plugin_register_v1");
  register_from(rec, &fn, where);
}

void StageRegistry::register_from(PluginRecord& rec, PluginRegisterFn* fn, const SourceLocation& where) {
  Collector collector(*this, rec, where);
  // The function is noexcept by construction (PNLIDAR_PLUGIN); a hand-written one that
  // throws anyway is caught here, while its library is certainly still loaded.
  try {
    fn(&collector);
  } catch (const std::exception& e) {
    collector.error(fmt::format("registration threw: {}", e.what()));
  } catch (...) {
    collector.error("registration threw an unknown exception");
  }
  if (collector.errors > 0 && rec.error.empty()) rec.error = "registration reported problems";
}

void StageRegistry::load_static(const std::string& plugin_name, int (*register_fn)(Registrar&) noexcept) {
  PluginRecord& rec = plugins_.emplace_back();
  rec.name = plugin_name;
  Collector collector(*this, rec, SourceLocation{});
  register_fn(collector);
}

const StageTypeInfo* StageRegistry::find(std::string_view type) const {
  auto it = types_.find(type);
  return it == types_.end() ? nullptr : &it->second;
}

std::vector<std::string> StageRegistry::type_names() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : types_) out.push_back(k);
  return out;
}

std::vector<const StageTypeInfo*> StageRegistry::types() const {
  std::vector<const StageTypeInfo*> out;
  for (const auto& [k, v] : types_) out.push_back(&v);
  return out;
}

}  // namespace pnlidar
