#include <random>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/frame_names.h"
#include "test_files.h"

namespace pnlidar::pcd {
namespace {

using ::testing::HasSubstr;
using testing::ScratchDir;

TEST(FrameNames, LcasNamesAreStamps) {
  FrameName n = parse_frame_name("1464001237.670017000");
  EXPECT_TRUE(n.has_stamp);
  EXPECT_FALSE(n.has_sequence);
  EXPECT_DOUBLE_EQ(n.stamp, 1464001237.670017);
}

TEST(FrameNames, LongIntegersAreEpochTimesShortOnesFrameNumbers) {
  FrameName ns = parse_frame_name("1673400472138016708");
  EXPECT_TRUE(ns.has_stamp);
  EXPECT_NEAR(ns.stamp, 1673400472.138016708, 1e-6);
  FrameName s = parse_frame_name("1464001237");
  EXPECT_DOUBLE_EQ(s.stamp, 1464001237.0);
  FrameName seq = parse_frame_name("000042");
  EXPECT_TRUE(seq.has_sequence);
  EXPECT_FALSE(seq.has_stamp);
  EXPECT_EQ(seq.sequence, 42u);
}

TEST(FrameNames, OtherNamesSayNothing) {
  for (const char* stem : {"scan_0001", "1e5", "-1.5", "1.2.3", "", ".5", "nan"}) {
    FrameName n = parse_frame_name(stem);
    EXPECT_FALSE(n.has_stamp || n.has_sequence) << stem;
  }
}

TEST(FrameNames, StampNamesReadBackAsTheSameDouble) {
  EXPECT_EQ(stamp_file_name(1464001237.670017), "1464001237.670017000");
  EXPECT_EQ(stamp_file_name(0.1), "0.100000000");
  EXPECT_EQ(stamp_file_name(3.0), "3.000000000");
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> stamps(0.0, 2e9);
  for (int i = 0; i < 1000; ++i) {
    const double t = stamps(rng);
    EXPECT_EQ(parse_frame_name(stamp_file_name(t)).stamp, t) << stamp_file_name(t);
  }
  EXPECT_THROW(stamp_file_name(-1.0), std::invalid_argument);
  EXPECT_EQ(sequence_file_name(42), "000042");
  EXPECT_EQ(sequence_file_name(1234567), "1234567");
}

TEST(FrameNames, ListsPcdFilesNumbersFirstInNumericOrder) {
  ScratchDir dir;
  for (const char* f : {"10.5.pcd", "9.25.pcd", "b.pcd", "a.PCD", "notes.txt", "000011.pcd"}) dir.write(f, "");
  std::filesystem::create_directories(dir / "label");
  std::vector<std::string> names;
  for (const auto& p : list_pcd_files(dir.path())) names.push_back(p.filename().string());
  EXPECT_THAT(names, ::testing::ElementsAre("9.25.pcd", "10.5.pcd", "000011.pcd", "a.PCD", "b.pcd"));
  EXPECT_EQ(list_pcd_files(dir / "b.pcd").size(), 1u);
}

TEST(FrameNames, MissingOrEmptyFoldersAreErrors) {
  ScratchDir dir;
  std::filesystem::create_directories(dir / "empty");
  try {
    list_pcd_files(dir / "empty");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("empty: the folder holds no .pcd file"));
  }
  EXPECT_THROW(list_pcd_files(dir / "nowhere"), std::runtime_error);
}

}  // namespace
}  // namespace pnlidar::pcd
