// Six real KITTI frames from ../shared/data/kitti_object (never copied here), against
// derived_label_lidar/: the label_2 boxes already converted to the LiDAR frame with their
// points recounted (format in SOURCE.txt). Skipped when the shared data is absent.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include <gtest/gtest.h>

#include "core/kitti_boxes.h"
#include "core/kitti_truth.h"

namespace pnlidar::kitti {
namespace {

namespace fs = std::filesystem;

const fs::path kRoot = fs::path(PNLIDAR_SHARED_DATA_DIR) / "kitti_object";

struct Derived {  // type truncated occluded x y z l w h yaw num_points_in_box
  std::string type;
  double x, y, z, l, w, h, yaw;
  std::uint32_t points;
};

std::vector<Derived> read_derived(const fs::path& file) {
  std::vector<Derived> out;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream w(line);
    Derived d;
    double truncated, occluded;
    w >> d.type >> truncated >> occluded >> d.x >> d.y >> d.z >> d.l >> d.w >> d.h >> d.yaw >> d.points;
    if (w) out.push_back(d);
  }
  return out;
}

std::string stem(int frame) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%06d", frame);
  return buf;
}

TEST(KittiRealData, BoxesAndPointCountsMatchDerivedLabels) {
  if (!fs::is_directory(kRoot / "derived_label_lidar"))
    GTEST_SKIP() << "shared KITTI data not found at " << kRoot << " (see ../shared/README.md)";
  double worst_centre = 0, worst_yaw = 0;
  int objects = 0, exact_counts = 0;
  for (int frame = 0; frame < 6; ++frame) {
    SCOPED_TRACE("frame " + stem(frame));
    const fs::path training = kRoot / "training";
    const KittiCalib calib = read_kitti_calib(training / "calib" / (stem(frame) + ".txt"));
    const VeloScan scan = read_velodyne_bin(training / "velodyne" / (stem(frame) + ".bin"));
    const LidarTruth truth =
        lidar_truth(read_kitti_labels(training / "label_2" / (stem(frame) + ".txt")), calib, scan.points, {});
    const std::vector<Derived> derived = read_derived(kRoot / "derived_label_lidar" / (stem(frame) + ".txt"));
    ASSERT_EQ(truth.objects.size(), derived.size());  // every non-DontCare label, in file order
    for (std::size_t k = 0; k < derived.size(); ++k) {
      const LidarObject& o = truth.objects[k];
      const Derived& d = derived[k];
      EXPECT_EQ(o.label.type, d.type);
      const double centre = std::hypot(o.box.centre[0] - d.x, o.box.centre[1] - d.y, o.box.centre[2] - d.z);
      const double yaw = std::fabs(wrap_angle(o.box.yaw - d.yaw));
      // derived gives 3 decimals of metres and 4 of radians; its yaw is -ry - pi/2, ours keeps
      // the calibration's own small yaw (up to 1.6 mrad in these frames).
      EXPECT_LT(centre, 0.002) << d.type;
      EXPECT_LT(yaw, 0.002) << d.type;
      EXPECT_NEAR(o.box.length, d.l, 0.005);
      EXPECT_NEAR(o.box.width, d.w, 0.005);
      EXPECT_NEAR(o.box.height, d.h, 0.005);
      EXPECT_EQ(o.point_count, d.points) << d.type;
      worst_centre = std::max(worst_centre, centre);
      worst_yaw = std::max(worst_yaw, yaw);
      ++objects;
      exact_counts += o.point_count == d.points;
    }
  }
  std::cout << "[ KITTI    ] " << objects << " objects in 6 frames: centres within " << worst_centre
            << " m, yaws within " << worst_yaw << " rad, " << exact_counts << "/" << objects
            << " point counts exact\n";
  EXPECT_EQ(objects, 10);
}

TEST(KittiRealData, TheTwoPedestriansOfSourceTxt) {
  if (!fs::is_directory(kRoot / "training")) GTEST_SKIP() << "shared KITTI data not found at " << kRoot;
  // SOURCE.txt: 000000 has a pedestrian at 8.9 m with 377 points, 000005 one at 24.8 m with 70.
  for (auto [frame, range, points] : {std::tuple{0, 8.9, 377u}, std::tuple{5, 24.8, 70u}}) {
    const fs::path training = kRoot / "training";
    const LidarTruth t = lidar_truth(read_kitti_labels(training / "label_2" / (stem(frame) + ".txt")),
                                     read_kitti_calib(training / "calib" / (stem(frame) + ".txt")),
                                     read_velodyne_bin(training / "velodyne" / (stem(frame) + ".bin")).points,
                                     {"pedestrian"});
    ASSERT_EQ(t.objects.size(), 1u);
    EXPECT_EQ(t.objects[0].point_count, points);
    EXPECT_NEAR(std::hypot(t.objects[0].box.centre[0], t.objects[0].box.centre[1]), range, 0.05);
    EXPECT_EQ(t.objects[0].visibility, 0);
    EXPECT_EQ(std::count(t.point_instance.begin(), t.point_instance.end(), 1), std::ptrdiff_t(points));
  }
}

TEST(KittiRealData, RingsFromScanOrderClimbWithElevation) {
  if (!fs::is_directory(kRoot / "training")) GTEST_SKIP() << "shared KITTI data not found at " << kRoot;
  for (int frame = 0; frame < 6; ++frame) {
    SCOPED_TRACE("frame " + stem(frame));
    const VeloScan scan = read_velodyne_bin(kRoot / "training/velodyne" / (stem(frame) + ".bin"));
    std::vector<std::uint16_t> rings;
    ASSERT_TRUE(rings_from_scan_order(scan.points, 64, rings));
    // The median elevation of each ring must rise with the ring number: the HDL-64E spans
    // about -24.8 to +2 degrees.
    std::vector<std::vector<float>> elevations(64);
    for (std::size_t i = 0; i < scan.points.size(); ++i) {
      const VeloPoint& p = scan.points[i];
      elevations[rings[i]].push_back(float(std::atan2(p.z, std::hypot(p.x, p.y)) * 180.0 / M_PI));
    }
    float previous = -90;
    for (int r = 0; r < 64; ++r) {
      auto& e = elevations[std::size_t(r)];
      ASSERT_GT(e.size(), 100u) << "ring " << r;
      std::nth_element(e.begin(), e.begin() + std::ptrdiff_t(e.size() / 2), e.end());
      const float median = e[e.size() / 2];
      EXPECT_GT(median, previous) << "ring " << r;
      previous = median;
    }
    EXPECT_GT(previous, 1.0f);  // the top laser looks slightly up
  }
}

}  // namespace
}  // namespace pnlidar::kitti
