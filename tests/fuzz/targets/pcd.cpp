// PCD files (header and body, ascii, binary and binary_compressed) as sources.pcd reads them.

#include <cmath>
#include <sstream>

#include "fuzz_support.h"
#include "pnlidar/io/pcd_scan.h"
#include "pnlidar/io/pcd_header.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pnlidar;
  static fuzz::InputFile file("input.pcd");
  const auto& path = file.write(data, size);
  try {
    const pcd::Scan scan = pcd::read_pcd(path);
    for (const pcd::ScanPoint& p : scan.points)
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) fuzz::fail("a non-finite point was kept");
    if (!scan.label.empty() && scan.label.size() != scan.points.size()) fuzz::fail("labels and points disagree");
  } catch (const std::exception& e) {
    fuzz::require_named(e, path.string());
  }
  std::istringstream header{std::string(fuzz::as_text(data, size))};
  try {
    (void)pcd::parse_pcd_header(header, "header.pcd");
  } catch (const std::exception& e) {
    fuzz::require_named(e, "header.pcd");
  }
  return 0;
}
