// Random and mutated input: every parser either accepts it or says why, never crashes
// (run under -fsanitize=address,undefined to make "never" mean something).

#include <random>

#include <gtest/gtest.h>

#include "pnlidar/velodyne/frame_assembler.hpp"
#include "pnlidar/velodyne/ros1_messages.hpp"
#include "pnlidar/velodyne/udp_frame.hpp"
#include "ros1_writer.hpp"
#include "synthetic_packets.hpp"

namespace pnlidar::velodyne {
namespace {

TEST(Robustness, RandomPacketsThatPassTheCheckDecodeSafely) {
  std::mt19937 rng(7);
  for (Model m : {Model::Vlp16, Model::Vlp32c}) {
    FrameAssembler a(PacketDecoder(builtin_calibration(m), {0.0, 1000.0, ReturnSelection::All}), 123.0);
    Frame f;
    std::size_t points = 0;
    for (int n = 0; n < 2000; ++n) {
      testing::PacketBytes p;
      for (auto& b : p) b = std::uint8_t(rng());
      for (int b = 0; b < kBlocksPerPacket; ++b) {
        p[std::size_t(b) * kBlockSize] = 0xFF;
        p[std::size_t(b) * kBlockSize + 1] = 0xEE;
        testing::set_azimuth(p, b, std::uint16_t(rng() % 36001));
      }
      p[kReturnModeOffset] = std::uint8_t(0x37 + rng() % 3);
      ASSERT_FALSE(check_packet(p));
      a.add(PacketView(p), n * 0.001, std::uint64_t(n));
      while (a.take(f)) {
        for (const VelodynePoint& q : f.points) ASSERT_TRUE(std::isfinite(q.x) && std::isfinite(q.time));
        points += f.points.size();
      }
    }
    EXPECT_GT(points, 0u);
  }
}

TEST(Robustness, RandomBytesAreRejectedOrParsed) {
  std::mt19937 rng(11);
  std::vector<std::uint8_t> bytes;
  for (int n = 0; n < 3000; ++n) {
    bytes.resize(rng() % 1600);
    for (auto& b : bytes) b = std::uint8_t(rng());
    (void)check_packet(bytes);
    for (int link : {kLinkEthernet, kLinkLinuxSll, kLinkLinuxSll2, kLinkRaw, kLinkNull})
      (void)parse_udp_datagram(link, bytes);
  }
}

// Every truncation and many single-byte corruptions of valid messages.
TEST(Robustness, MutatedRosMessagesThrowMessageErrorOnly) {
  std::vector<std::vector<std::uint8_t>> messages;
  {
    auto packet = testing::empty_packet();
    testing::Ros1Writer w;
    w.header(1, 5.0, "velodyne").value(std::uint32_t(1)).time(5.0).raw(packet.data(), packet.size());
    messages.push_back(w.bytes);
  }
  std::vector<std::uint8_t> data(3 * 16, 0);
  messages.push_back(testing::point_cloud2(1, {{"x", 0, 7}, {"y", 4, 7}, {"z", 8, 7}, {"ring", 12, 4}}, 16, 3, data));
  messages.push_back(testing::odometry(1, 2, 3, 0.5));
  std::mt19937 rng(3);
  auto parse_all = [](const std::vector<std::uint8_t>& m) {
    std::vector<VelodynePoint> out;
    try { (void)ros1::parse_velodyne_scan(m); } catch (const ros1::MessageError&) {}
    try {
      auto c = ros1::parse_point_cloud2(m);
      (void)ros1::convert_point_cloud2(c, 0, 100, out);
    } catch (const ros1::MessageError&) {}
    try { (void)ros1::parse_odometry(m); } catch (const ros1::MessageError&) {}
    try { (void)ros1::parse_tf_message(m); } catch (const ros1::MessageError&) {}
  };
  for (const auto& m : messages) {
    for (std::size_t len = 0; len <= m.size(); len += 1 + len / 64) parse_all({m.begin(), m.begin() + std::ptrdiff_t(len)});
    for (int k = 0; k < 2000; ++k) {
      auto mutated = m;
      mutated[rng() % mutated.size()] = std::uint8_t(rng());
      parse_all(mutated);
    }
  }
}

}  // namespace
}  // namespace pnlidar::velodyne
