// The decoder against nebula's decoder-test fixtures (tier4/nebula, Apache-2.0): raw packets
// of a real VLP-16 (dual return) and VLP-32C in ROS 2 bags, and the clouds nebula decoded
// from them. Nebula cuts scans differently from VeloView (point by point, with an
// "overflow" of the points past the cut, and its own angle window), so the test replays
// nebula's scan bookkeeping on our decoded returns to pick the same points, then compares
// them one by one. Nebula's azimuths have quirks (VLP-16 dual: the strongest blocks take the
// next firing's azimuth, the last pair of a packet is not interpolated; VLP-32C: the gap is
// spread per channel instead of per laser pair): points are compared within 1 cm where
// nebula's azimuth is ours, and within range x azimuth difference elsewhere.

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

#include <gtest/gtest.h>

#include "pcd_reader.hpp"
#include "pnlidar/velodyne/decoder.hpp"
#include "ros2_bag_reader.hpp"

namespace pnlidar::velodyne {
namespace {

namespace fs = std::filesystem;
const fs::path kNebula = fs::path(PNLIDAR_SHARED_DATA_DIR) / "nebula_velodyne";
constexpr double kPi = 3.14159265358979323846;

struct Decoded {
  VelodynePoint point;
  Return ret;
  float nebula_azimuth_cdeg;  // where nebula puts this return, hundredths of a degree
  int nebula_return_type = 0;
  float nebula_gap = 0;  // the interpolation gap nebula used for the block
};

// vlp16_decoder.cpp's return type of a dual-return point, from it and the other block of its
// pair: IDENTICAL 6, FIRST_WEAK 4, LAST_WEAK 5, FIRST_STRONGEST 9, LAST_STRONGEST 10.
int nebula_return_type(const PacketView& p, const Return& r) {
  const int other_block = r.block ^ 1;
  const std::uint16_t current = p.distance(r.block, r.channel), other = p.distance(other_block, r.channel);
  if (other == 0 || other == current) return 6;
  const std::uint8_t intensity = p.reflectivity(r.block, r.channel), other_i = p.reflectivity(other_block, r.channel);
  const bool first = current > other;
  bool strongest = intensity > other_i;
  if (intensity == other_i) strongest = !first;
  return first ? (strongest ? 9 : 4) : (strongest ? 10 : 5);
}

// Nebula's block azimuth and interpolation gap, as its decoders' loop computes them. In dual
// mode the odd (strongest) blocks take the next firing's azimuth with no gap, and the last
// pair gets no gap: nebula's strongest returns sit one firing (0.4 degrees) ahead.
struct NebulaBlock {
  float azimuth, gap;
};
std::array<NebulaBlock, kBlocksPerPacket> nebula_blocks(const PacketView& p, bool dual) {
  std::array<NebulaBlock, kBlocksPerPacket> out{};
  std::uint16_t next = 0;
  float last_diff = 0;
  const int step = dual ? 2 : 1;
  for (int b = 0; b < kBlocksPerPacket; ++b) {
    const std::uint16_t azimuth = b == 0 ? p.azimuth(0) : next;
    float diff;
    if (b < kBlocksPerPacket - step) {
      next = p.azimuth(b + step);
      diff = float((36000 + next - azimuth) % 36000);
      last_diff = diff;
    } else {
      diff = b == kBlocksPerPacket - (dual ? 1 : 0) - 1 ? 0.0f : last_diff;
    }
    out[std::size_t(b)] = {float(azimuth), diff};
  }
  return out;
}

// Nebula's scan-complete test on a packet's first and last block azimuths.
struct NebulaScanCut {
  std::uint32_t phase;
  std::size_t packets = 0;
  std::uint32_t previous_first = 0;
  bool operator()(const PacketView& p) {
    ++packets;
    const std::uint32_t first = (36000 + p.azimuth(0) - phase) % 36000;
    const std::uint32_t last = (36000 + p.azimuth(11) - phase) % 36000;
    const bool cut = packets > 1 && (last < first || first < previous_first);
    previous_first = first;
    return cut;
  }
};

TEST(NebulaReference, Vlp16DualReturn) {
  const fs::path dir = kNebula / "vlp16";
  const fs::path bag = dir / "1673400471837873222/1673400471837873222_0.db3";
  if (!fs::exists(bag)) GTEST_SKIP() << "no nebula fixtures at " << dir;
  auto scans = testing::read_ros2_velodyne_scans(bag, "/velodyne_packets");
  ASSERT_EQ(scans.size(), 4u);
  testing::PcdCloud ref = testing::read_binary_pcd(dir / "1673400472138016708.pcd");
  ASSERT_EQ(ref.points, 14831u);

  // Nebula's test settings: min_range 0.3 (exclusive), max_range 300, phase 0, window 0-359.
  PacketDecoder decoder(builtin_calibration(Model::Vlp16), {0.301, 300.0, ReturnSelection::All});
  NebulaScanCut cut{0};
  std::vector<Decoded> scan, overflow, result;
  bool done = false;
  for (const auto& msg : scans) {
    for (const auto& pkt : msg.packets) {
      if (done) break;
      PacketView p(pkt.data);
      ASSERT_FALSE(check_packet(pkt.data));
      ASSERT_EQ(p.return_mode_byte(), 0x39);
      const bool complete = cut(p);
      const auto nebula = nebula_blocks(p, true);
      PacketDecoder::BlockGaps gaps;
      decoder.block_gaps(p, gaps);
      for (int b = 0; b < kBlocksPerPacket; ++b) {
        const NebulaBlock nb = nebula[std::size_t(b)];
        if (nb.azimuth > 35900) continue;  // nebula's block window
        decoder.for_each_return(p, gaps, b, [&](const Return& r) {
          // vlp16_decoder.cpp, in its float arithmetic.
          const int dsr = r.channel % 16, firing = r.channel / 16;
          const float az = nb.azimuth + (nb.gap * ((float(dsr) * 2.304f) + (float(firing) * 55.296f)) / 110.592f);
          const int rounded = int(std::lround(az)) % 36000;
          if (rounded > 35900) return;  // nebula's point window
          scan.push_back({decoder.to_point(r, 0), r, float(rounded), nebula_return_type(p, r)});
        });
      }
      if (!complete) continue;
      // get_pointcloud(): points within 90 degrees past the cut go to the next scan.
      while (!scan.empty() && scan.back().nebula_azimuth_cdeg < 9000) {
        overflow.push_back(scan.back());
        scan.pop_back();
      }
      if (msg.bag_time_ns == 1673400472138016708) {
        result = scan;
        done = true;
      }
      scan.assign(overflow.rbegin(), overflow.rend());
      overflow.clear();
    }
  }
  ASSERT_EQ(result.size(), ref.points) << "points in nebula's scan";

  std::size_t ours_last = 0, ours_strongest = 0;
  std::size_t alike = 0;
  double worst_alike = 0, worst = 0, worst_distance = 0;
  for (std::size_t i = 0; i < result.size(); ++i) {
    const Decoded& d = result[i];
    (d.ret.kind == ReturnKind::DualLast ? ours_last : ours_strongest)++;
    // Which block of its pair a point came from is in nebula's return type.
    ASSERT_EQ(d.nebula_return_type, int(ref.fields["return_type"][i])) << "point " << i;
    ASSERT_EQ(d.point.ring, ref.fields["channel"][i]) << i;
    ASSERT_EQ(d.point.intensity, ref.fields["intensity"][i]) << i;
    worst_distance = std::max(worst_distance, std::abs(d.ret.distance_m - ref.fields["distance"][i]));
    // Our copy of nebula's azimuth must be nebula's, or the emulation is wrong.
    ASSERT_NEAR(d.nebula_azimuth_cdeg * kPi / 18000, ref.fields["azimuth"][i], 1e-5) << "point " << i;
    const double dx = d.point.x - ref.fields["x"][i], dy = d.point.y - ref.fields["y"][i],
                 dz = d.point.z - ref.fields["z"][i];
    const double error = std::sqrt(dx * dx + dy * dy + dz * dz);
    double dazimuth = std::abs(d.ret.azimuth_deg * 100 - d.nebula_azimuth_cdeg);
    dazimuth = std::min(dazimuth, 36000 - dazimuth) * kPi / 18000;
    // 0.005 degrees: nebula rounds azimuths to hundredths of a degree.
    EXPECT_LT(error, 0.002 + d.ret.distance_m * (dazimuth + 0.005 * kPi / 180)) << "point " << i;
    worst = std::max(worst, error);
    if (dazimuth < 0.01 * kPi / 180) {
      ++alike;
      worst_alike = std::max(worst_alike, error);
    }
  }
  EXPECT_GT(ours_strongest, 0u);
  EXPECT_LT(worst_distance, 1e-5);
  EXPECT_LT(worst_alike, 0.01);
  EXPECT_GT(alike, result.size() / 2);
  std::printf("[ measured ] VLP-16 dual: %zu points (%zu last, %zu strongest) as nebula; %zu interpolated alike, "
              "worst %.4f m; worst %.3f m elsewhere, within nebula's azimuth difference\n",
              result.size(), ours_last, ours_strongest, alike, worst_alike, worst);
}

TEST(NebulaReference, Vlp32cStrongest) {
  const fs::path dir = kNebula / "vlp32";
  const fs::path bag = dir / "1713492677464078412/1713492677464078412_0.db3";
  if (!fs::exists(bag)) GTEST_SKIP() << "no nebula fixtures at " << dir;
  auto scans = testing::read_ros2_velodyne_scans(bag, "/sensing/lidar/front/velodyne_packets");
  ASSERT_EQ(scans.size(), 5u);
  testing::PcdCloud ref = testing::read_binary_pcd(dir / "1713492677464078412.pcd");
  ASSERT_EQ(ref.points, 26216u);

  // Nebula's test settings: min_range 0.4, max_range 50 (exclusive), phase 180, window 270-90
  // on the block azimuth. Its scan ends with the packet that wraps past the phase: here the
  // first message's last packet.
  PacketDecoder decoder(builtin_calibration(Model::Vlp32c), {0.404, 49.999, ReturnSelection::All});
  NebulaScanCut cut{18000};
  std::vector<Decoded> result;
  std::size_t same_azimuth = 0;
  double worst = 0, worst_distance = 0, worst_same = 0;
  for (const auto& pkt : scans[0].packets) {
    PacketView p(pkt.data);
    ASSERT_EQ(p.product_id(), kProductVlp32c);
    const bool complete = cut(p);
    const auto nebula = nebula_blocks(p, false);
    PacketDecoder::BlockGaps gaps;
    decoder.block_gaps(p, gaps);
    for (int b = 0; b < kBlocksPerPacket; ++b) {
      const float ngap = nebula[std::size_t(b)].gap;
      if (p.azimuth(b) > 9000 && p.azimuth(b) < 27000) continue;
      decoder.for_each_return(p, gaps, b, [&](const Return& r) {
        result.push_back({decoder.to_point(r, 0), r, 0.0f, 0, ngap});
      });
    }
    if (complete) break;
  }
  ASSERT_EQ(result.size(), ref.points);
  for (std::size_t i = 0; i < result.size(); ++i) {
    const Decoded& d = result[i];
    const double rx = ref.fields["x"][i], ry = ref.fields["y"][i], rz = ref.fields["z"][i];
    worst_distance = std::max(worst_distance, std::abs(std::sqrt(rx * rx + ry * ry + rz * rz) - d.ret.distance_m));
    const double error = std::hypot(d.point.x - rx, d.point.y - ry, d.point.z - rz);
    // Nebula spreads the block gap over channel j; the manual (and we) over firing pair j/2.
    const double nebula_offset = d.nebula_gap * 2.304 / 55.296 * d.ret.channel;
    const double our_offset = d.ret.azimuth_deg * 100.0 - d.ret.block_azimuth;
    const double dazimuth = std::abs(nebula_offset - our_offset) * kPi / 18000;
    // 0.005 degrees: nebula rounds azimuths to hundredths of a degree.
    const double explained = 0.002 + d.ret.distance_m * (dazimuth + 0.005 * kPi / 180);
    EXPECT_LT(error, explained) << "point " << i << ", channel " << d.ret.channel;
    if (dazimuth < 1e-6) {
      ++same_azimuth;
      worst_same = std::max(worst_same, error);
      EXPECT_LT(error, 0.01) << "point " << i;
    }
    worst = std::max(worst, error);
  }
  EXPECT_LT(worst_distance, 1e-4);  // the same ranges: the point is on the same beam
  EXPECT_GT(same_azimuth, 0u);
  std::printf("[ measured ] VLP-32C: %zu points as nebula; %zu interpolated alike, worst %.4f m; worst %.3f m "
              "elsewhere, all within nebula's azimuth difference\n",
              result.size(), same_azimuth, worst_same, worst);
}

}  // namespace
}  // namespace pnlidar::velodyne
