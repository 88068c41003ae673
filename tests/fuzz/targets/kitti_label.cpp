// KITTI object labels (label_2/NNNNNN.txt).

#include "fuzz_support.h"
#include "pnlidar/io/kitti_labels.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pnlidar;
  try {
    for (const kitti::KittiObject& o : kitti::parse_kitti_labels(fuzz::as_text(data, size), "fuzz.txt"))
      (void)kitti::format_kitti_label(o);
  } catch (const std::exception& e) {
    fuzz::require_named(e, "fuzz.txt");
  }
  return 0;
}
