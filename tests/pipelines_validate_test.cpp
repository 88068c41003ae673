// Every pipeline shipped in pipelines/ validates against the built-in plugins, so a
// renamed parameter or stage type can never leave a broken example behind.

#include <filesystem>

#include "framework/test_support.h"
#include "pnlidar/pipeline.h"

namespace pnlidar::test {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> shipped_pipelines() {
  std::vector<fs::path> out;
  fs::path root = fs::path(PNLIDAR_SOURCE_DIR) / "pipelines";
  if (!fs::exists(root)) return out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_regular_file() || e.path().extension() != ".yaml") continue;
    // Scenario files describe simulated worlds, sweep files runs of pipelines: not pipelines.
    const auto folder = e.path().parent_path().filename();
    if (folder == "scenarios" || folder == "sweeps") continue;
    out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ShippedPipelines, AllValidate) {
  auto files = shipped_pipelines();
  if (files.empty()) GTEST_SKIP() << "no pipelines under pipelines/ yet";
  for (const auto& f : files) {
    StageRegistry registry;
    try {
      load_pipeline(f, LoadOptions{}, registry);
    } catch (const ConfigError& e) {
      ADD_FAILURE() << f << " does not validate:\n" << e.what();
    }
  }
}

}  // namespace
}  // namespace pnlidar::test
