// The KITTI file readers: calibration, labels, Velodyne scans, rings, class names.

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "pnlidar/io/kitti_calib.h"
#include "pnlidar/io/kitti_labels.h"
#include "pnlidar/io/kitti_velodyne.h"
#include "kitti_test_data.h"

namespace pnlidar::kitti {
namespace {

using ::testing::HasSubstr;
using testing::calib_text;
using testing::ScratchDir;

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(KittiCalib, ReadsTheTransformsAndInvertsThem) {
  KittiCalib c = parse_kitti_calib(calib_text(), "calib/000000.txt");
  EXPECT_TRUE(c.has_p2);
  const Eigen::Vector3d p(12.5, -3.0, 0.7);
  EXPECT_LT((c.to_velo(c.to_rect(p)) - p).norm(), 1e-9);
  // The camera looks along LiDAR x: a point ahead is at large camera z.
  EXPECT_GT(c.to_rect(Eigen::Vector3d(10, 0, 0)).z(), 9.5);
  EXPECT_EQ(c.p2(0, 0), 700.0);
}

TEST(KittiCalib, AcceptsTheTrackingBenchmarkSpellings) {
  std::string text = calib_text(0.0, false);
  text.replace(text.find("R0_rect:"), 8, "R_rect");
  text.replace(text.find("Tr_velo_to_cam:"), 15, "Tr_velo_cam");
  EXPECT_NO_THROW(parse_kitti_calib(text, "calib.txt"));
}

TEST(KittiCalib, ReportsMissingLinesAndBadValues) {
  EXPECT_THAT(error_of([] { parse_kitti_calib("R0_rect: 1 0 0 0 1 0 0 0 1\n", "calib/000001.txt"); }),
              HasSubstr("calib/000001.txt: no Tr_velo_to_cam line"));
  EXPECT_THAT(error_of([] { parse_kitti_calib("P0: 1 2 3\nR0_rect: 1 0 0 0 1 0 0 0\n", "c.txt"); }),
              HasSubstr("c.txt:1: P0 needs 12 values, found 3"));
  EXPECT_THAT(error_of([] { parse_kitti_calib("R0_rect: 1 0 0 0 1 0 0 0 one\n", "c.txt"); }),
              HasSubstr("c.txt:1: R0_rect: 'one' is not a finite number"));
  EXPECT_THAT(error_of([] { read_kitti_calib("/nonexistent/calib/000009.txt"); }),
              HasSubstr("000009.txt: cannot open the calibration file"));
}

const char* kPedestrian = "Pedestrian 0.00 0 -0.20 712.40 143.00 810.73 307.92 1.89 0.48 1.20 1.84 1.47 8.41 0.01";

TEST(KittiLabels, ParsesObjectsAndFormatsThemBack) {
  auto objects = parse_kitti_labels(std::string(kPedestrian) +
                                        "\nDontCare -1 -1 -10 503.89 169.71 590.61 190.13 -1 -1 -1 -1000 -1000 -1000 -10\n",
                                    "label_2/000000.txt");
  ASSERT_EQ(objects.size(), 2u);
  EXPECT_EQ(objects[0].type, "Pedestrian");
  EXPECT_FLOAT_EQ(objects[0].h, 1.89f);
  EXPECT_FLOAT_EQ(objects[0].l, 1.20f);
  EXPECT_FLOAT_EQ(objects[0].z, 8.41f);
  EXPECT_FLOAT_EQ(objects[0].ry, 0.01f);
  EXPECT_EQ(format_kitti_label(objects[0]), kPedestrian);
  EXPECT_EQ(objects[1].type, "DontCare");  // kept here; the conversion skips it
}

TEST(KittiLabels, ALineWithTenColumnsNamesFileAndLine) {
  EXPECT_THAT(error_of([] { parse_kitti_labels(std::string(kPedestrian) + "\nCar 0.00 0 1.85 387.63 181.54 423.81 203.12 1.67 1.87\n",
                                               "label_2/000001.txt"); }),
              HasSubstr("label_2/000001.txt:2: expected 15 columns (type truncated occluded alpha left top right "
                        "bottom h w l x y z ry), found 10"));
}

TEST(KittiLabels, RejectsBadValues) {
  EXPECT_THAT(error_of([] { parse_kitti_labels("Car 0.00 0 1.85 387.63 181.54 423.81 203.12 1.67 1.87 3.69 x 2.39 58.49 1.57", "l.txt"); }),
              HasSubstr("l.txt:1: x is not a finite number: 'x'"));
  EXPECT_THAT(error_of([] { parse_kitti_labels("Car 0.00 5 1.85 387.63 181.54 423.81 203.12 1.67 1.87 3.69 1 2.39 58.49 1.57", "l.txt"); }),
              HasSubstr("l.txt:1: occluded must be 0, 1, 2 or 3, not '5'"));
  EXPECT_THAT(error_of([] { parse_kitti_labels("Car 0.00 0 1.85 387.63 181.54 423.81 203.12 0 1.87 3.69 1 2.39 58.49 1.57", "l.txt"); }),
              HasSubstr("l.txt:1: h, w and l must be positive for a Car"));
  // Found by fuzzing: a value beyond int's range was converted before it was checked (UB).
  EXPECT_THAT(error_of([] { parse_kitti_labels("Car 0.00 7777777777777777777777770 1.85 387.63 181.54 423.81 203.12 1.67 1.87 3.69 1 2.39 58.49 1.57", "l.txt"); }),
              HasSubstr("l.txt:1: occluded must be 0, 1, 2 or 3, not '7777777777777777777777770'"));
}

TEST(KittiClasses, MapKittiTypesToOurClassesAndBack) {
  EXPECT_EQ(class_of_kitti_type("Pedestrian"), "pedestrian");
  EXPECT_EQ(class_of_kitti_type("Person_sitting"), "pedestrian");
  EXPECT_EQ(class_of_kitti_type("Cyclist"), "cyclist");
  EXPECT_EQ(class_of_kitti_type("Van"), "van");
  EXPECT_EQ(class_of_kitti_type("DontCare"), std::nullopt);
  EXPECT_EQ(kitti_type_of_class("pedestrian"), "Pedestrian");
  EXPECT_EQ(kitti_type_of_class("trolley"), "Trolley");
  EXPECT_EQ(class_code("pedestrian"), 1);
  EXPECT_EQ(class_code("misc"), 7);
  EXPECT_EQ(class_code("group"), kOtherClassCode);
}

TEST(KittiVelodyne, ReadsPointsAndDropsNonFiniteOnes) {
  ScratchDir dir;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const auto file = dir.write("000000.bin", testing::bin_of({{1, 2, 3, 0.5f}, {nan, 0, 0, 0}, {4, 5, 6, 1.0f}}));
  VeloScan s = read_velodyne_bin(file);
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_EQ(s.dropped_non_finite, 1u);
  EXPECT_EQ(s.points[1].x, 4.0f);
  EXPECT_EQ(s.points[1].reflectance, 1.0f);
}

TEST(KittiVelodyne, ASizeThatIsNotWholePointsIsAnError) {
  ScratchDir dir;
  const auto file = dir.write("000001.bin", std::string(17, '\0'));
  EXPECT_THAT(error_of([&] { read_velodyne_bin(file); }),
              HasSubstr("000001.bin: 17 bytes is not a whole number of 16-byte points"));
  EXPECT_THAT(error_of([&] { read_velodyne_bin(dir / "000002.bin"); }), HasSubstr("000002.bin: cannot open"));
  EXPECT_TRUE(read_velodyne_bin(dir.write("000003.bin", "")).points.empty());
}

// Three lasers, each a revolution from the front turning left, top laser first, with jitter
// about azimuth 0 at the start of each revolution.
std::vector<VeloPoint> three_revolutions() {
  std::vector<VeloPoint> points;
  for (int laser = 0; laser < 3; ++laser) {
    const float z = 0.5f - 0.5f * float(laser);
    for (double a : {0.001, -0.0005, 0.002}) points.push_back({float(std::cos(a)), float(std::sin(a)), z, 0});
    for (int i = 1; i < 360; ++i) {
      const double a = std::numbers::pi / 180.0 * i;
      points.push_back({float(10 * std::cos(a)), float(10 * std::sin(a)), z, 0});
    }
  }
  return points;
}

TEST(KittiRings, FollowTheScanOrderLowestBeamZero) {
  const auto points = three_revolutions();
  std::vector<std::uint16_t> rings;
  ASSERT_TRUE(rings_from_scan_order(points, 3, rings));
  ASSERT_EQ(rings.size(), points.size());
  EXPECT_EQ(rings.front(), 2);           // the first revolution is the top laser
  EXPECT_EQ(rings[361], 2);              // its last point (3 + 359 points a revolution)
  EXPECT_EQ(rings[362], 1);              // the next laser starts at the front
  EXPECT_EQ(rings[363], 1);              // jitter below 0 does not start another
  EXPECT_EQ(rings[724], 0);
  EXPECT_EQ(rings.back(), 0);
}

TEST(KittiRings, AnotherNumberOfRevolutionsGivesNoRings) {
  std::vector<std::uint16_t> rings;
  EXPECT_FALSE(rings_from_scan_order(three_revolutions(), 64, rings));
  EXPECT_TRUE(rings.empty());
  EXPECT_FALSE(rings_from_scan_order(three_revolutions(), 2, rings));
}

}  // namespace
}  // namespace pnlidar::kitti
