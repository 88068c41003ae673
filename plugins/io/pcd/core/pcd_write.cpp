// Binary PCD encoding. Written by hand rather than through PCL: the layout is fixed and
// small, and the caller needs the bytes (for an atomic write), not a file PCL opened itself.

#include <cstring>
#include <stdexcept>
#include <string>

#include "pnlidar/io/pcd_scan.h"

namespace pnlidar::pcd {

namespace {

template <class T>
void put(std::string& out, std::size_t& at, T v) {
  std::memcpy(out.data() + at, &v, sizeof v);
  at += sizeof v;
}

}  // namespace

std::string encode_pcd_binary(const Scan& scan) {
  const bool truth = !scan.instance.empty();
  if (truth && (scan.instance.size() != scan.points.size() || scan.label.size() != scan.points.size()))
    throw std::invalid_argument("per-point instance/label arrays do not match the points");

  std::string fields = "x y z intensity", sizes = "4 4 4 4", types = "F F F F", counts = "1 1 1 1";
  std::size_t step = 16;
  auto add = [&](const char* name, int size, char type) {
    fields += std::string(" ") + name;
    sizes.append(" ").append(std::to_string(size));
    types += std::string(" ") + type;
    counts += " 1";
    step += std::size_t(size);
  };
  if (scan.has_ring) add("ring", 2, 'U');
  if (scan.has_time) add("time", 4, 'F');
  if (truth) {
    add("instance", 4, 'I');
    add("label", 1, 'U');
  }

  const std::string n = std::to_string(scan.points.size());
  std::string out = "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS " + fields +
                    "\nSIZE " + sizes + "\nTYPE " + types + "\nCOUNT " + counts + "\nWIDTH " + n +
                    "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + n + "\nDATA binary\n";
  std::size_t at = out.size();
  out.resize(at + step * scan.points.size());
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    const ScanPoint& p = scan.points[i];
    put(out, at, p.x);
    put(out, at, p.y);
    put(out, at, p.z);
    put(out, at, p.intensity);
    if (scan.has_ring) put(out, at, p.ring);
    if (scan.has_time) put(out, at, p.time);
    if (truth) {
      put(out, at, scan.instance[i]);
      put(out, at, scan.label[i]);
    }
  }
  return out;
}

}  // namespace pnlidar::pcd
