#include "pnlidar/shipped_files.h"

#include <algorithm>

#include <boost/dll/runtime_symbol_info.hpp>

namespace pnlidar {

namespace fs = std::filesystem;

std::vector<fs::path> shipped_pipeline_dirs() {
  std::vector<fs::path> dirs;
  std::error_code ec;
  // The library's own location, whichever program loaded it: <prefix>/<libdir>/libpnlidar.so.
  fs::path self = boost::dll::this_line_location();
  if (fs::path canonical = fs::weakly_canonical(self, ec); !ec) self = canonical;
  const fs::path installed = (self.parent_path() / PNLIDAR_LIBDIR_TO_PIPELINES).lexically_normal();
  if (fs::is_directory(installed, ec)) dirs.push_back(installed);
  const fs::path source = PNLIDAR_SOURCE_PIPELINES_DIR;
  if (fs::is_directory(source, ec) && std::find(dirs.begin(), dirs.end(), source) == dirs.end()) dirs.push_back(source);
  return dirs;
}

std::optional<fs::path> find_shipped_file(const std::string& folder, const std::string& name,
                                          const std::string& extension) {
  const fs::path file = fs::path(name).has_extension() ? fs::path(name) : fs::path(name + extension);
  if (name.empty() || file.has_parent_path()) return std::nullopt;
  std::error_code ec;
  for (const fs::path& dir : shipped_pipeline_dirs())
    if (fs::is_regular_file(dir / folder / file, ec)) return dir / folder / file;
  return std::nullopt;
}

std::vector<std::string> shipped_file_names(const std::string& folder, const std::string& extension) {
  std::vector<std::string> names;
  for (const fs::path& dir : shipped_pipeline_dirs()) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir / folder, ec))
      if (entry.path().extension() == extension) names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

}  // namespace pnlidar
