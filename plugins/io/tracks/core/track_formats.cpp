#include "track_formats.h"

#include <cstdio>

namespace pnlidar::track_formats {

std::string mot_line(const TrackRow& r, const PersonSize& size) {
  const double half = 0.5 * size.footprint;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%llu,%lld,%.3f,%.3f,%.3f,%.3f,%.4f,%.3f,%.3f,0",
                static_cast<unsigned long long>(r.frame + 1), static_cast<long long>(r.id), r.x - half, r.y - half,
                size.footprint, size.footprint, double(r.score), r.x, r.y);
  return buf;
}

std::string kitti_line(const TrackRow& r, const PersonSize& size, const std::string& type) {
  char buf[320];
  std::snprintf(buf, sizeof buf, "%llu %lld %s 0 0 -10 -1 -1 -1 -1 %.2f %.2f %.2f %.3f %.3f %.3f %.4f %.4f",
                static_cast<unsigned long long>(r.frame), static_cast<long long>(r.id), type.c_str(), size.height,
                size.width, size.length, r.x, r.y, r.z, r.heading, double(r.score));
  return buf;
}

}  // namespace pnlidar::track_formats
