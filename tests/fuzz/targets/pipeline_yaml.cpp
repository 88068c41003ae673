// Pipeline files through parsing, --set overrides and validation against the built-in plugins'
// contracts: every problem is collected as a located diagnostic, nothing throws past it.

#include "fuzz_support.h"
#include "pnlidar/pipeline.h"
#include "pnlidar/registry.h"

namespace {

pnlidar::StageRegistry& registry() {
  static pnlidar::StageRegistry r;
  return r;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  registry().load_default_plugins();
  if (registry().types().empty()) pnlidar::fuzz::fail("no plugins found in " + pnlidar::StageRegistry::builtin_plugin_dir().string());
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(pnlidar::fuzz::as_text(data, size));
  pnlidar::Diagnostics diags;
  pnlidar::PipelineSpec spec = pnlidar::parse_pipeline_text(text, "fuzz.yaml", "/nonexistent-fuzz-dir", diags);
  if (!diags.empty()) return 0;
  pnlidar::apply_overrides(spec, {"detect.type=clustering.adaptive", "x.y=[1, 2]"}, diags);
  (void)pnlidar::validate_pipeline(std::move(spec), registry(), diags);
  return 0;
}
