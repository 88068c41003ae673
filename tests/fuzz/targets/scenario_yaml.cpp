// Simulator scenarios (the YAML `pnlidar simulate` and sources.simulator read).

#include "fuzz_support.h"
#include "pnlidar/sim/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)pnlidar::sim::parse_scenario(pnlidar::fuzz::as_text(data, size), "/nonexistent-fuzz-dir/fuzz.yaml");
  } catch (const std::exception& e) {
    pnlidar::fuzz::require_named(e, "fuzz.yaml");
  }
  return 0;
}
