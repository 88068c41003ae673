// Sample files as the learner and `pnlidar train` read them: LIBSVM rows (dense or sparse),
// with and without dropping a torn last line; the first byte picks the dimension.

#include <cmath>

#include "fuzz_support.h"
#include "pnlidar/learning/sample_files.h"

namespace samples = pnlidar::sample_files;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const samples::Sidecar about{"fuzz-signature", std::uint32_t(1 + data[0] % 24)};
  const std::string_view text = pnlidar::fuzz::as_text(data + 1, size - 1);
  for (bool drop_torn_tail : {false, true}) {
    try {
      samples::TornTail torn;
      const samples::SampleTable table = samples::parse_rows(text, about, "fuzz.libsvm", {drop_torn_tail}, &torn);
      if (table.values.size() != table.rows() * about.dimension) pnlidar::fuzz::fail("rows and values disagree");
      for (float v : table.values)
        if (!std::isfinite(v)) pnlidar::fuzz::fail("a non-finite value was read");
      for (std::int8_t l : table.labels)
        if (l != 1 && l != -1) pnlidar::fuzz::fail("a label other than +1 or -1");
      (void)samples::rows_text(table);
    } catch (const std::exception& e) {
      pnlidar::fuzz::require_named(e, "fuzz.libsvm");
    }
  }
  return 0;
}
