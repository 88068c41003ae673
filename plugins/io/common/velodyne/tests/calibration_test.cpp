#include <gtest/gtest.h>

#include "pnlidar/velodyne/calibration.hpp"

namespace pnlidar::velodyne {
namespace {

TEST(BuiltinCalibration, Vlp16ElevationsAndRings) {
  Calibration c = builtin_calibration(Model::Vlp16);
  ASSERT_EQ(c.size(), 16u);
  const double expected[16] = {-15, 1, -13, 3, -11, 5, -9, 7, -7, 9, -5, 11, -3, 13, -1, 15};
  for (int i = 0; i < 16; ++i) EXPECT_EQ(c.lasers[std::size_t(i)].elevation_deg, expected[i]) << i;
  const std::uint16_t rings[16] = {0, 8, 1, 9, 2, 10, 3, 11, 4, 12, 5, 13, 6, 14, 7, 15};
  for (int i = 0; i < 16; ++i) EXPECT_EQ(c.ring[std::size_t(i)], rings[i]) << i;
  EXPECT_EQ(c.distance_resolution_m, 0.002);
}

TEST(BuiltinCalibration, Vlp32cRingsFollowElevation) {
  Calibration c = builtin_calibration(Model::Vlp32c);
  ASSERT_EQ(c.size(), 32u);
  EXPECT_EQ(c.distance_resolution_m, 0.004);
  for (std::size_t i = 0; i < 32; ++i)
    for (std::size_t j = 0; j < 32; ++j)
      if (c.lasers[i].elevation_deg < c.lasers[j].elevation_deg) EXPECT_LT(c.ring[i], c.ring[j]);
  EXPECT_EQ(c.ring[0], 0);    // -25 deg
  EXPECT_EQ(c.ring[29], 31);  // +15 deg
  EXPECT_EQ(c.lasers[1].azimuth_offset_deg, 4.2);
}

std::string vlp16_yaml(int lasers, const std::string& extra = "") {
  std::string s = "num_lasers: 16\ndistance_resolution: 0.002\nlasers:\n";
  for (int i = 0; i < lasers; ++i) {
    double el = (i % 2 == 0) ? -15.0 + i : double(i);
    s += "- {laser_id: " + std::to_string(i) + ", rot_correction: 0.0, vert_correction: " +
         std::to_string(el * 3.14159265358979 / 180) + ", dist_correction: 0.01" + extra + "}\n";
  }
  return s;
}

TEST(CalibrationYaml, ReadsAVelodynePointcloudFile) {
  Calibration c = parse_calibration_yaml(vlp16_yaml(16), "test.yaml");
  ASSERT_EQ(c.size(), 16u);
  EXPECT_NEAR(c.lasers[1].elevation_deg, 1.0, 1e-4);  // 6 digits in the file
  EXPECT_NEAR(c.lasers[15].elevation_deg, 15.0, 1e-4);
  EXPECT_EQ(c.lasers[3].distance_offset_m, 0.01);
  EXPECT_EQ(c.ring[1], 8);
  EXPECT_EQ(c.source, "test.yaml");
}

void expect_error(const std::string& text, const std::string& fragment) {
  try {
    parse_calibration_yaml(text, "cal.yaml");
    ADD_FAILURE() << "no error for: " << fragment;
  } catch (const CalibrationError& e) {
    std::string what = e.what();
    EXPECT_EQ(what.rfind("cal.yaml: ", 0), 0u) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

TEST(CalibrationYaml, RejectsBadFilesNamingThem) {
  expect_error("lasers: [", "not valid YAML");
  expect_error("foo: 1\n", "no 'lasers' list");
  expect_error(vlp16_yaml(15), "'lasers' has 15 entries");
  std::string dup = vlp16_yaml(16);
  dup.replace(dup.find("laser_id: 1,"), 12, "laser_id: 0,");
  expect_error(dup, "out of range or repeated");
  std::string degrees = vlp16_yaml(16);
  degrees.replace(degrees.find("vert_correction: 0.017"), 22, "vert_correction: 1.000");
  expect_error(degrees, "radians");
  expect_error(vlp16_yaml(16, ", dist_correction_x: 0.5"), "two-point correction");
  expect_error("num_lasers: 64\nlasers: []\n", "only 16");
  EXPECT_THROW(load_calibration_yaml("/nonexistent/cal.yaml"), CalibrationError);
}

}  // namespace
}  // namespace pnlidar::velodyne
