#include "kitti_truth.h"

#include <algorithm>

namespace pnlidar::kitti {

int visibility_of(const KittiObject& label, std::uint32_t point_count) {
  if (point_count == 0) return 2;
  return label.occluded == 0 && label.truncated <= 0.15f ? 0 : 1;
}

LidarTruth lidar_truth(const std::vector<KittiObject>& labels, const KittiCalib& calib,
                       const std::vector<VeloPoint>& points, const std::vector<std::string>& classes) {
  LidarTruth t;
  for (const KittiObject& label : labels) {
    const auto cls = class_of_kitti_type(label.type);
    if (!cls) continue;
    if (!classes.empty() && std::find(classes.begin(), classes.end(), *cls) == classes.end()) continue;
    LidarObject o;
    o.cls = *cls;
    o.label = label;
    o.box = camera_to_lidar(label, calib);
    axis_aligned_bounds(o.box, o.min, o.max);
    t.objects.push_back(std::move(o));
  }

  t.point_instance.assign(points.size(), 0);
  t.point_class.assign(points.size(), 0);
  std::vector<std::array<double, 3>> sums(t.objects.size(), {0, 0, 0});
  for (std::size_t i = 0; i < points.size(); ++i) {
    const VeloPoint& p = points[i];
    for (std::size_t k = 0; k < t.objects.size(); ++k) {
      LidarObject& o = t.objects[k];
      // The axis-aligned bounds first: most points are far from every box.
      if (p.x < o.min[0] || p.x > o.max[0] || p.y < o.min[1] || p.y > o.max[1]) continue;
      if (!inside(o.box, p.x, p.y, p.z)) continue;
      ++o.point_count;
      sums[k][0] += p.x, sums[k][1] += p.y, sums[k][2] += p.z;
      if (t.point_instance[i] == 0) {
        t.point_instance[i] = std::int32_t(k + 1);
        t.point_class[i] = class_code(o.cls);
      }
    }
  }
  for (std::size_t k = 0; k < t.objects.size(); ++k) {
    LidarObject& o = t.objects[k];
    for (std::size_t a = 0; a < 3; ++a)
      o.centroid[a] = o.point_count ? float(sums[k][a] / o.point_count) : float(o.box.centre[a]);
    o.visibility = visibility_of(o.label, o.point_count);
  }
  return t;
}

}  // namespace pnlidar::kitti
