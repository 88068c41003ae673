#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/frame_names.h"
#include "pnlidar/io/pcd_scan.h"
#include "test_files.h"

namespace pnlidar::pcd {
namespace {

using ::testing::HasSubstr;
using testing::ascii_header;
using testing::ScratchDir;

std::string error_of(const std::filesystem::path& file) {
  try {
    read_pcd(file);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

Scan sample_scan(bool truth) {
  Scan s;
  s.has_ring = true;
  s.has_time = true;
  for (int i = 0; i < 50; ++i)
    s.points.push_back({0.1f * float(i), -3.5f + 0.01f * float(i), 0.25f * float(i % 7) - 0.8f,
                        float(i * 5 % 256), 0.0005f * float(i), std::uint16_t(i % 16)});
  if (truth) {
    for (int i = 0; i < 50; ++i) {
      s.instance.push_back(i < 20 ? 0 : (i < 35 ? 7 : -3));
      s.label.push_back(std::uint8_t(i < 20 ? 0 : 200 + i % 3));
    }
  }
  return s;
}

void expect_same_points(const Scan& a, const Scan& b) {
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_EQ(a.points[i].x, b.points[i].x) << i;
    EXPECT_EQ(a.points[i].y, b.points[i].y) << i;
    EXPECT_EQ(a.points[i].z, b.points[i].z) << i;
    EXPECT_EQ(a.points[i].intensity, b.points[i].intensity) << i;
    EXPECT_EQ(a.points[i].time, b.points[i].time) << i;
    EXPECT_EQ(a.points[i].ring, b.points[i].ring) << i;
  }
}

TEST(PcdReadWrite, BinaryRoundTripKeepsEveryFieldExactly) {
  ScratchDir dir;
  const Scan in = sample_scan(true);
  const Scan out = read_pcd(dir.write("a.pcd", encode_pcd_binary(in)));
  EXPECT_TRUE(out.has_ring);
  EXPECT_TRUE(out.has_time);
  expect_same_points(in, out);
  EXPECT_EQ(out.instance, in.instance);
  EXPECT_EQ(out.label, in.label);
  EXPECT_EQ(out.dropped_non_finite, 0u);
}

TEST(PcdReadWrite, FieldsTheCloudLacksAreNotWritten) {
  Scan in = sample_scan(false);
  in.has_ring = false;
  in.has_time = false;
  const std::string bytes = encode_pcd_binary(in);
  EXPECT_THAT(bytes, HasSubstr("FIELDS x y z intensity\n"));
  ScratchDir dir;
  const Scan out = read_pcd(dir.write("a.pcd", bytes));
  EXPECT_FALSE(out.has_ring);
  EXPECT_FALSE(out.has_time);
  EXPECT_TRUE(out.instance.empty());
  EXPECT_EQ(out.points.size(), in.points.size());
}

TEST(PcdReadWrite, ConvertsOtherFieldTypesAndNames) {
  // intensity as uint8, the laser index as `channel`, times as uint32 nanoseconds (nebula).
  ScratchDir dir;
  const std::string text =
      ascii_header("x y z intensity channel time_stamp", "4 4 4 1 2 4", "F F F U U U", 3) +
      "1 2 3 255 15 0\n"
      "4 5 6 7 0 50000000\n"
      "-1 -2 -3 0 3 99000000\n";
  const Scan s = read_pcd(dir.write("n.pcd", text));
  ASSERT_EQ(s.points.size(), 3u);
  EXPECT_TRUE(s.has_ring);
  EXPECT_TRUE(s.has_time);
  EXPECT_EQ(s.points[0].intensity, 255.0f);
  EXPECT_EQ(s.points[0].ring, 15);
  EXPECT_FLOAT_EQ(s.points[1].time, 0.05f);
  EXPECT_FLOAT_EQ(s.points[2].time, 0.099f);
  EXPECT_EQ(s.points[2].z, -3.0f);
}

TEST(PcdReadWrite, NegativeAndAbsoluteTimesStartTheSweepAtZero) {
  ScratchDir dir;
  // velodyne_pointcloud stamps relative to the last firing: -0.1 .. 0 s.
  const Scan rel = read_pcd(dir.write("r.pcd", ascii_header("x y z time", "4 4 4 4", "F F F F", 2) +
                                                   "1 1 1 -0.1\n2 2 2 -0.025\n"));
  EXPECT_FLOAT_EQ(rel.points[0].time, 0.0f);
  EXPECT_NEAR(rel.points[1].time, 0.075f, 1e-6);
  const Scan abs = read_pcd(dir.write("a.pcd", ascii_header("x y z t", "4 4 4 8", "F F F F", 2) +
                                                   "1 1 1 1464001237.5\n2 2 2 1464001237.55\n"));
  EXPECT_FLOAT_EQ(abs.points[0].time, 0.0f);
  EXPECT_NEAR(abs.points[1].time, 0.05f, 1e-5);
}

TEST(PcdReadWrite, DropsNonFinitePointsAndKeepsPerPointTruthInStep) {
  ScratchDir dir;
  Scan in = sample_scan(true);
  in.points[3].x = std::numeric_limits<float>::quiet_NaN();
  in.points[25].z = std::numeric_limits<float>::infinity();
  in.points[40].y = -std::numeric_limits<float>::infinity();
  const Scan out = read_pcd(dir.write("nan.pcd", encode_pcd_binary(in)));
  EXPECT_EQ(out.dropped_non_finite, 3u);
  ASSERT_EQ(out.points.size(), 47u);
  ASSERT_EQ(out.instance.size(), 47u);
  for (const auto& p : out.points) EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
  // Point 26 of the file is kept as point 24 (3 and 25 went): its id and class move with it.
  EXPECT_EQ(out.points[24].x, in.points[26].x);
  EXPECT_EQ(out.instance[24], in.instance[26]);
  EXPECT_EQ(out.label[24], in.label[26]);

  // The same in ascii, where NaN is spelled out.
  const Scan a = read_pcd(dir.write("nan_ascii.pcd", ascii_header("x y z", "4 4 4", "F F F", 3) +
                                                        "1 2 3\nnan nan nan\n4 5 6\n"));
  EXPECT_EQ(a.dropped_non_finite, 1u);
  EXPECT_EQ(a.points.size(), 2u);
}

TEST(PcdReadWrite, ReportsATruncatedFileByName) {
  ScratchDir dir;
  std::string bytes = encode_pcd_binary(sample_scan(false));
  bytes.resize(bytes.size() - 100);
  const auto file = dir.write("short.pcd", bytes);
  EXPECT_THAT(error_of(file), HasSubstr(file.string() + ": the binary body holds "));
  EXPECT_THAT(error_of(file), HasSubstr("the header's 50 points of "));
}

// Found by fuzzing: PCL keeps a point's size in an int, and COUNT 2147483647 overflowed it
// into reading outside the file's mapping.
TEST(PcdReadWrite, RefusesACountPclCannotHold) {
  ScratchDir dir;
  const auto file = dir.write("count.pcd", "VERSION 0.7\nFIELDS x y z\nSIZE 8 4 4\nTYPE F F F\nCOUNT 2147483647 1 1\n"
                                           "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA binary\n0123456789abcdef");
  EXPECT_THAT(error_of(file), HasSubstr(file.string() + ":5: COUNT of field 'x' is 2147483647; at most 65536"));
}

// Found by fuzzing: PCL's header reader goes on after DATA while lines look like header lines,
// so it would read another layout (or a POINTS allocated on trust) than the one checked here;
// on a bare second DATA line it threw std::out_of_range, a message naming no file.
TEST(PcdReadWrite, RefusesHeaderLinesAfterData) {
  ScratchDir dir;
  const std::string header = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n";
  const auto points = dir.write("points.pcd", header + "# a comment PCL skips\nPOINTS 2000000000\n1 2 3\n");
  EXPECT_THAT(error_of(points), HasSubstr(points.string() + ":9: a header line ('POINTS') after DATA"));
  const auto data = dir.write("data.pcd", header + "DATA\n1 2 3\n");
  EXPECT_THAT(error_of(data), HasSubstr(data.string() + ":8: a header line ('DATA') after DATA"));
  const auto fine = dir.write("fine.pcd", header + "\n1 2 3\n");
  ASSERT_EQ(read_pcd(fine).points.size(), 1u);
  EXPECT_EQ(read_pcd(fine).points[0].z, 3.0f);
}

// A scan of no returns is a frame like any other.
// Found by fuzzing: PCL ends its header at a line of only spaces or tabs, reads the rest as a
// body of no fields and read through a null pointer (twice: 32 points, and none).
TEST(PcdReadWrite, RefusesABlankLineInTheHeader) {
  ScratchDir dir;
  const auto file = dir.write("blank.pcd", " \n" + ascii_header("x y z", "4 4 4", "F F F", 1) + "1 2 3\n");
  EXPECT_THAT(error_of(file), HasSubstr(file.string() + ":1: a blank line of spaces or tabs in the header"));
  const auto tab = dir.write("tab.pcd", "VERSION 0.7\n\t\n" + ascii_header("x y z", "4 4 4", "F F F", 1) + "1 2 3\n");
  EXPECT_THAT(error_of(tab), HasSubstr(tab.string() + ":2: a blank line"));
  const auto empty_line = dir.write("empty.pcd", "VERSION 0.7\n\n" + ascii_header("x y z", "4 4 4", "F F F", 1) + "1 2 3\n");
  EXPECT_EQ(read_pcd(empty_line).points.size(), 1u);  // an empty line PCL skips, as here
}

TEST(PcdReadWrite, AFileOfNoPointsIsAnEmptyScan) {
  ScratchDir dir;
  const auto file = dir.write("none.pcd", "VERSION 0.7\nFIELDS x y z ring t\nSIZE 4 4 4 2 4\nTYPE F F F U U\n"
                                          "WIDTH 0\nHEIGHT 1\nPOINTS 0\nDATA binary\n#x\n\n\nile\n");
  const Scan scan = read_pcd(file);
  EXPECT_TRUE(scan.points.empty());
  EXPECT_TRUE(scan.has_ring);
  EXPECT_TRUE(scan.has_time);
  EXPECT_TRUE(scan.label.empty());
}

TEST(PcdReadWrite, ReportsAnAsciiFileWithTooFewPoints) {
  ScratchDir dir;
  const auto file = dir.write("few.pcd", ascii_header("x y z", "4 4 4", "F F F", 3) + "1.0 2.0 3.0\n4.0 5.0 6.0\n");
  EXPECT_THAT(error_of(file), HasSubstr("few.pcd: the point data does not match the header"));
  // A claim the file cannot hold is refused before PCL allocates it.
  const auto huge = dir.write("huge.pcd", ascii_header("x y z", "4 4 4", "F F F", 2000000000) + "1 2 3\n");
  EXPECT_THAT(error_of(huge), HasSubstr("huge.pcd: the ascii body holds 6 bytes; the header's 2000000000 points of 3 "
                                        "values need at least 6 bytes each"));
  const auto exact = dir.write("exact.pcd", ascii_header("x y z", "4 4 4", "F F F", 2) + "1 2 3\n4 5 6\n");
  EXPECT_EQ(read_pcd(exact).points.size(), 2u);
}

TEST(PcdReadWrite, ReportsAWrongHeaderWithFileAndLine) {
  ScratchDir dir;
  const auto file = dir.write("bad.pcd", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4\nTYPE F F F\nPOINTS 1\nDATA ascii\n1 2 3\n");
  EXPECT_THAT(error_of(file), HasSubstr(file.string() + ":3: SIZE has 2 values but FIELDS names 3"));
  EXPECT_THAT(error_of(dir / "missing.pcd"), HasSubstr("missing.pcd: cannot open the file"));
}

// A real VLP-16 scan decoded by Tier IV's nebula (see ../shared/data/nebula_velodyne/SOURCE.txt):
// binary, intensity uint8, channel uint16, time_stamp uint32 nanoseconds, ROS 2 style name.
TEST(PcdRealData, ReadsANebulaVlp16Scan) {
  const std::filesystem::path file =
      std::filesystem::path(PNLIDAR_SHARED_DATA_DIR) / "nebula_velodyne/vlp16/1673400472138016708.pcd";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "shared data not found: " << file;
  const Scan s = read_pcd(file);
  EXPECT_EQ(s.points.size(), 14831u);  // SOURCE.txt: 14,831 points
  EXPECT_EQ(s.dropped_non_finite, 0u);
  ASSERT_TRUE(s.has_ring);
  ASSERT_TRUE(s.has_time);
  std::uint16_t max_ring = 0;
  float max_time = 0, max_intensity = 0;
  std::vector<float> ranges;
  for (const auto& p : s.points) {
    max_ring = std::max(max_ring, p.ring);
    max_time = std::max(max_time, p.time);
    max_intensity = std::max(max_intensity, p.intensity);
    ranges.push_back(std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z));
  }
  std::sort(ranges.begin(), ranges.end());
  EXPECT_EQ(max_ring, 15);                        // 16 lasers
  EXPECT_GT(max_time, 0.0f);                      // nanoseconds became seconds
  EXPECT_LT(max_time, 0.2f);                      // within one 10 Hz sweep (and a bit)
  EXPECT_LE(max_intensity, 255.0f);
  EXPECT_NEAR(ranges.front(), 0.5f, 0.1f);        // SOURCE.txt: 0.5-14.6 m, median 1.7 m
  EXPECT_NEAR(ranges.back(), 14.6f, 0.1f);
  EXPECT_NEAR(ranges[ranges.size() / 2], 1.7f, 0.1f);
  const FrameName n = parse_frame_name(file.stem().string());
  ASSERT_TRUE(n.has_stamp);
  EXPECT_NEAR(n.stamp, 1673400472.138016708, 1e-6);
}

}  // namespace
}  // namespace pnlidar::pcd
