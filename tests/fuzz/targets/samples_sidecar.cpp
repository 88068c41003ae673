// The files beside a sample file: the sidecar (signature, dimension) and the origins CSV.

#include "fuzz_support.h"
#include "pnlidar/learning/sample_files.h"

namespace samples = pnlidar::sample_files;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = pnlidar::fuzz::as_text(data, size);
  try {
    const samples::Sidecar about = samples::parse_sidecar(text, "fuzz.json");
    if (about.dimension == 0) pnlidar::fuzz::fail("a sidecar of dimension 0 was accepted");
    (void)samples::sidecar_text(about);
  } catch (const std::exception& e) {
    pnlidar::fuzz::require_named(e, "fuzz.json");
  }
  for (bool drop_torn_tail : {false, true}) {
    try {
      (void)samples::parse_origins(text, "fuzz.origins.csv", {drop_torn_tail});
    } catch (const std::exception& e) {
      pnlidar::fuzz::require_named(e, "fuzz.origins.csv");
    }
  }
  return 0;
}
