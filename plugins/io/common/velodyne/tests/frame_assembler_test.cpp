#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "pnlidar/velodyne/frame_assembler.hpp"
#include "synthetic_packets.hpp"

namespace pnlidar::velodyne {
namespace {

std::vector<Frame> assemble(const std::vector<testing::PacketBytes>& packets, double cut_deg,
                            DecoderOptions opt = {}) {
  FrameAssembler a(PacketDecoder(builtin_calibration(Model::Vlp16), opt), cut_deg);
  std::vector<Frame> frames;
  Frame f;
  for (std::size_t i = 0; i < packets.size(); ++i) {
    a.add(PacketView(packets[i]), 100.0 + double(i) * 0.001, i);
    while (a.take(f)) frames.push_back(f);
  }
  a.finish();
  while (a.take(f)) frames.push_back(f);
  return frames;
}

// 600 rpm single return: 0.398 deg per block, 4.78 deg per packet, 75.4 packets per turn.
TEST(FrameAssembler, CutsWhereTheAzimuthWrapsPastTheCutAngle) {
  testing::SpinningSensor s;
  s.start_azimuth_deg = 90;
  const int packets = 260;  // 1242 deg: 270 to the first cut, two whole turns, 252 more
  auto frames = assemble(s.packets(packets), 0.0);
  ASSERT_EQ(frames.size(), 4u);
  EXPECT_FALSE(frames[0].starts_at_cut);
  EXPECT_TRUE(frames[0].ends_at_cut);
  EXPECT_TRUE(frames[1].complete());
  EXPECT_TRUE(frames[2].complete());
  EXPECT_TRUE(frames[3].starts_at_cut);
  EXPECT_FALSE(frames[3].ends_at_cut);
  // Every block of every packet lands in exactly one frame: 32 returns per block.
  std::size_t total = 0;
  for (const Frame& f : frames) total += f.points.size();
  EXPECT_EQ(total, std::size_t(packets) * 12 * 32);
  // A whole turn at 600 rpm is 904.3 blocks.
  EXPECT_NEAR(double(frames[1].points.size()) / 32, 904.3, 1.5);
  EXPECT_EQ(frames[1].kinds.size(), frames[1].points.size());
  // A complete frame starts just after the cut: its first points look straight ahead.
  const VelodynePoint& first = frames[1].points.front();
  EXPECT_NEAR(std::atan2(-first.y, first.x) * 180 / 3.14159265358979, 0.2, 0.25);
}

TEST(FrameAssembler, HonoursACutAngle) {
  testing::SpinningSensor s;
  s.start_azimuth_deg = 90;
  auto frames = assemble(s.packets(100), 180.0);  // 90 to 568 deg: cut at 180 and 540
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_TRUE(frames[1].complete());
  const VelodynePoint& first = frames[1].points.front();
  EXPECT_NEAR(std::atan2(-first.y, first.x) * 180 / 3.14159265358979, -180 + 0.2, 0.25);
  EXPECT_NEAR(double(frames[0].points.size()) / 32 * 0.398, 90.0, 0.5);
}

TEST(FrameAssembler, PointTimesRunFromTheFirstFiringAcrossTheHour) {
  testing::SpinningSensor s;
  s.start_azimuth_deg = 1;
  s.start_timestamp_us = 3600000000u - 50000;  // the hour ends 50 ms into the turn
  auto frames = assemble(s.packets(70), 0.0);
  ASSERT_EQ(frames.size(), 1u);
  const Frame& f = frames[0];
  EXPECT_FLOAT_EQ(f.points.front().time, 0.0f);
  float previous = -1;
  for (const VelodynePoint& p : f.points) {
    ASSERT_GE(p.time, previous);
    previous = p.time;
  }
  // The last firing: 70 packets x 12 blocks, less one block, plus its last laser.
  EXPECT_NEAR(f.points.back().time, (70 * 12 - 1) * 110.592e-6 + 55.296e-6 + 15 * 2.304e-6, 2e-6);
  EXPECT_DOUBLE_EQ(f.stamp, 100.0);
  EXPECT_EQ(f.packets, 70u);
}

TEST(FrameAssembler, DualReturnPairsStayTogether) {
  testing::SpinningSensor s;
  s.mode = ReturnMode::Dual;
  s.start_azimuth_deg = 300;
  auto frames = assemble(s.packets(200), 0.0);  // 6 firings per packet: 300 to 778 deg
  ASSERT_EQ(frames.size(), 3u);
  std::size_t strongest = 0;
  for (ReturnKind k : frames[1].kinds) strongest += k == ReturnKind::DualStrongest;
  // The synthetic strongest differs from the last on odd channels only.
  EXPECT_EQ(strongest * 3, frames[1].points.size());
}

TEST(FrameAssembler, ResetStartsOver) {
  testing::SpinningSensor s;
  auto packets = s.packets(80);
  FrameAssembler a(PacketDecoder(builtin_calibration(Model::Vlp16), {}), 0.0);
  for (std::size_t i = 0; i < 40; ++i) a.add(PacketView(packets[i]), 0, i);
  a.reset();
  Frame f;
  for (std::size_t i = 0; i < packets.size(); ++i) a.add(PacketView(packets[i]), 0, i);
  ASSERT_TRUE(a.take(f));
  EXPECT_FALSE(f.starts_at_cut);
  EXPECT_EQ(f.first_packet, 0u);
  EXPECT_FALSE(a.take(f));
}

}  // namespace
}  // namespace pnlidar::velodyne
