// Our files against PCL itself: what sinks.pcd writes must load as pcl::PointXYZI in any
// PCL tool, and what PCL writes (binary_compressed included) must load through read_pcd.

#include <fstream>
#include <iterator>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include "pnlidar/io/pcd_scan.h"
#include "test_files.h"

namespace pnlidar::pcd {
namespace {

using testing::ScratchDir;

Scan scan_with_truth() {
  Scan s;
  s.has_ring = true;
  s.has_time = true;
  for (int i = 0; i < 30; ++i) {
    s.points.push_back({float(i) * 0.5f, 1.0f - float(i), 0.1f * float(i), float(i), 0.001f * float(i),
                        std::uint16_t(i % 16)});
    s.instance.push_back(i % 3);
    s.label.push_back(std::uint8_t(i % 3));
  }
  return s;
}

TEST(PcdPclInterop, PclLoadsOurFileAsPointXYZI) {
  ScratchDir dir;
  const Scan s = scan_with_truth();
  const auto file = dir.write("ours.pcd", encode_pcd_binary(s));
  pcl::PointCloud<pcl::PointXYZI> cloud;
  ASSERT_EQ(pcl::io::loadPCDFile(file.string(), cloud), 0);
  ASSERT_EQ(cloud.size(), s.points.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    EXPECT_EQ(cloud[i].x, s.points[i].x);
    EXPECT_EQ(cloud[i].y, s.points[i].y);
    EXPECT_EQ(cloud[i].z, s.points[i].z);
    EXPECT_EQ(cloud[i].intensity, s.points[i].intensity);
  }
}

TEST(PcdPclInterop, ReadsWhatPclWritesInEveryEncoding) {
  pcl::PointCloud<pcl::PointXYZI> cloud;
  for (int i = 0; i < 40; ++i) cloud.push_back(pcl::PointXYZI{float(i), -float(i) / 3.0f, 0.5f, float(i % 200)});
  ScratchDir dir;
  pcl::PCDWriter writer;
  ASSERT_EQ(writer.writeASCII((dir / "ascii.pcd").string(), cloud, 8), 0);
  ASSERT_EQ(writer.writeBinary((dir / "binary.pcd").string(), cloud), 0);
  ASSERT_EQ(writer.writeBinaryCompressed((dir / "compressed.pcd").string(), cloud), 0);
  for (const char* name : {"ascii.pcd", "binary.pcd", "compressed.pcd"}) {
    SCOPED_TRACE(name);
    const Scan s = read_pcd(dir / name);
    ASSERT_EQ(s.points.size(), cloud.size());
    EXPECT_FALSE(s.has_ring);
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      EXPECT_FLOAT_EQ(s.points[i].x, cloud[i].x);
      EXPECT_FLOAT_EQ(s.points[i].y, cloud[i].y);
      EXPECT_FLOAT_EQ(s.points[i].intensity, cloud[i].intensity);
    }
  }
}

std::string pcl_compressed_file_with_claim(const ScratchDir& dir, std::uint32_t claimed) {
  pcl::PointCloud<pcl::PointXYZI> cloud;
  for (int i = 0; i < 10; ++i) cloud.push_back(pcl::PointXYZI{float(i), 1.0f, 0.5f, 7.0f});
  const auto file = dir / "compressed.pcd";
  EXPECT_EQ(pcl::PCDWriter().writeBinaryCompressed(file.string(), cloud), 0);
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::size_t body = bytes.find("DATA binary_compressed\n") + std::string("DATA binary_compressed\n").size();
  bytes.replace(body + 4, 4, reinterpret_cast<const char*>(&claimed), 4);
  return bytes;
}

std::string error_reading(const std::filesystem::path& file) {
  try {
    (void)read_pcd(file);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(the file was read)";
}

// Found by fuzzing: PCL allocates the uncompressed size a binary_compressed body claims
// (here 3.9 GB) before it checks it. read_pcd checks it against LZF's ratio and the header first.
TEST(PcdPclInterop, RefusesACompressedBodyThatClaimsMoreThanItsPoints) {
  ScratchDir dir;
  const auto huge = dir.write("huge.pcd", pcl_compressed_file_with_claim(dir, 3905699752u));
  EXPECT_THAT(error_reading(huge), ::testing::HasSubstr(huge.string() + ": the binary_compressed body claims 3905699752 "
                                                        "bytes uncompressed from "));
  EXPECT_THAT(error_reading(huge), ::testing::HasSubstr("LZF expands at most 88-fold"));
  const auto more = dir.write("more.pcd", pcl_compressed_file_with_claim(dir, 161));
  EXPECT_THAT(error_reading(more), ::testing::HasSubstr(more.string() + ": the binary_compressed body claims 161 bytes "
                                                        "uncompressed; the header's 10 points of 16 bytes take 160"));
  const auto right = dir.write("right.pcd", pcl_compressed_file_with_claim(dir, 160));
  EXPECT_EQ(read_pcd(right).points.size(), 10u);
}

}  // namespace
}  // namespace pnlidar::pcd
