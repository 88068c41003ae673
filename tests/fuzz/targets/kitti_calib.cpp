// KITTI calibration files (calib/NNNNNN.txt).

#include "fuzz_support.h"
#include "pnlidar/io/kitti_calib.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pnlidar;
  try {
    (void)kitti::parse_kitti_calib(fuzz::as_text(data, size), "fuzz.txt");
  } catch (const std::exception& e) {
    fuzz::require_named(e, "fuzz.txt");
  }
  return 0;
}
