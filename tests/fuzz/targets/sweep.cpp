// Sweep files (`pnlidar sweep`): parsing, then the cells they expand to. The base pipelines
// they name do not exist here, which is reported as a problem, not thrown.

#include "fuzz_support.h"
#include "sweep/sweep_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(pnlidar::fuzz::as_text(data, size));
  pnlidar::Diagnostics diags;
  const pnlidar::sweep::SweepSpec spec = pnlidar::sweep::parse_sweep_text(text, "fuzz.yaml", "/nonexistent-fuzz-dir", diags);
  if (!diags.empty()) return 0;
  (void)pnlidar::sweep::expand_cells(spec, diags);
  return 0;
}
