#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "pnlidar/sim/sensor.hpp"
#include "test_support.hpp"

namespace pnlidar::sim {
namespace {

TEST(SensorModel, Vlp16HasSixteenRingsTwoDegreesApartAnd1800Columns) {
  const SensorModel vlp16 = sensor_by_name("vlp16");
  ASSERT_EQ(vlp16.rings(), 16);
  for (int r = 0; r < 16; ++r) EXPECT_FLOAT_EQ(vlp16.elevation_deg[r], -15.0f + 2.0f * r);
  EXPECT_EQ(vlp16.columns, 1800);
  EXPECT_DOUBLE_EQ(vlp16.rate_hz, 10.0);
  EXPECT_GT(vlp16.range_noise_sigma, 0.009);
  EXPECT_LT(vlp16.range_noise_sigma, 0.021);
}

TEST(SensorModel, EveryModelHasAscendingElevationsInItsPublishedField) {
  struct Expected {
    const char* name;
    int rings;
    int columns;
    float lowest;
    float highest;
  };
  for (const Expected& e : {Expected{"hdl32e", 32, 2160, -30.67f, 10.67f},
                            Expected{"hdl64e", 64, 2083, -24.8f, 2.0f},
                            Expected{"os1-64", 64, 1024, -22.5f, 22.5f},
                            Expected{"os1-128", 128, 2048, -22.5f, 22.5f}}) {
    SCOPED_TRACE(e.name);
    const SensorModel model = sensor_by_name(e.name);
    EXPECT_EQ(model.rings(), e.rings);
    EXPECT_EQ(model.columns, e.columns);
    EXPECT_NEAR(model.elevation_deg.front(), e.lowest, 1e-3);
    EXPECT_NEAR(model.elevation_deg.back(), e.highest, 1e-3);
    EXPECT_TRUE(std::is_sorted(model.elevation_deg.begin(), model.elevation_deg.end()));
  }
}

TEST(SensorModel, NamesIgnoreCaseAndDashesAndUnknownNamesListTheKnownOnes) {
  EXPECT_EQ(sensor_by_name("VLP-16").name, "vlp16");
  EXPECT_EQ(sensor_by_name("OS1_128").name, "os1-128");
  try {
    sensor_by_name("vlp32");
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("vlp32"), std::string::npos);
    EXPECT_NE(message.find("hdl64e"), std::string::npos);
    EXPECT_NE(message.find("os1-128"), std::string::npos);
  }
}

TEST(SensorModel, Vlp16SweepHasAtMostOnePointPerBeamAndEachPointSitsOnItsRing) {
  Simulator simulator(testing::load_named("tiny.yaml"), 1);
  Frame frame;
  simulator.render(0, frame);
  const SensorModel& sensor = simulator.sensor();
  ASSERT_GT(frame.points.size(), 10000u);  // an enclosed room returns most beams
  EXPECT_LE(frame.points.size(), 16u * 1800u);
  std::vector<int> per_ring(16, 0);
  for (const SimPoint& p : frame.points) {
    ASSERT_LT(p.ring, 16);
    ++per_ring[p.ring];
    const double elevation = std::atan2(p.z, testing::horizontal_range(p)) * 180.0 / std::numbers::pi;
    ASSERT_NEAR(elevation, sensor.elevation_deg[p.ring], 1e-3);
    ASSERT_GE(p.time, 0.0f);
    ASSERT_LT(p.time, 0.1f);
    ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
    ASSERT_GE(p.intensity, 0.0f);
    ASSERT_LE(p.intensity, 255.0f);
  }
  for (int r = 0; r < 16; ++r) EXPECT_LE(per_ring[r], 1800) << "ring " << r;
}

TEST(SensorModel, ColumnsSweepClockwiseFromBehindAndTimeGrowsWithColumn) {
  Simulator simulator(testing::load_named("tiny.yaml"), 1);
  Frame frame;
  simulator.render(0, frame);
  // Clockwise seen from above, starting behind: azimuth pi, then pi/2 (left), 0, -pi/2.
  const SimPoint& first = frame.points.front();
  EXPECT_LT(first.time, 0.001f);
  EXPECT_LT(first.x, 0.0f);
  EXPECT_LT(std::abs(first.y), std::abs(first.x) * 0.05f);
  for (const SimPoint& p : frame.points) {
    const double azimuth = std::atan2(p.y, p.x);
    // Azimuth pi - 2 pi t / T, wrapped.
    const double expected = std::remainder(std::numbers::pi - 2.0 * std::numbers::pi * p.time / 0.1, 2.0 * std::numbers::pi);
    ASSERT_NEAR(std::remainder(azimuth - expected, 2.0 * std::numbers::pi), 0.0, 0.01);
  }
}

}  // namespace
}  // namespace pnlidar::sim
