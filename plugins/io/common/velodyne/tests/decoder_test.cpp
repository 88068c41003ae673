#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "pnlidar/velodyne/decoder.hpp"
#include "synthetic_packets.hpp"

namespace pnlidar::velodyne {
namespace {

using testing::empty_packet;
using testing::set_azimuth;
using testing::set_return;

constexpr double kPi = 3.14159265358979323846;
double rad(double deg) { return deg * kPi / 180.0; }

std::vector<Return> returns_of(const PacketDecoder& d, const testing::PacketBytes& p) {
  std::vector<Return> out;
  d.for_each_return(PacketView(p), [&](const Return& r) { out.push_back(r); });
  return out;
}

// Block azimuths 90.00, 90.40, 90.80, ... degrees.
testing::PacketBytes steady_packet(ReturnMode mode = ReturnMode::Strongest, std::uint8_t product = kProductVlp16) {
  auto p = empty_packet(mode, product);
  for (int b = 0; b < kBlocksPerPacket; ++b) set_azimuth(p, b, std::uint16_t(9000 + 40 * (mode == ReturnMode::Dual ? b / 2 : b)));
  return p;
}

TEST(PacketCheck, AcceptsAWellFormedPacketAndSaysWhatIsWrongOtherwise) {
  auto p = steady_packet();
  EXPECT_FALSE(check_packet(p).has_value());
  EXPECT_NE(check_packet(std::span(p).first(512))->find("1206 bytes, this one 512"), std::string::npos);
  auto flag = p;
  flag[300] = 0xDD;  // block 3
  EXPECT_NE(check_packet(flag)->find("block 3 starts with 0xDDEE"), std::string::npos);
  auto az = p;
  set_azimuth(az, 5, 36000);  // sent at the wrap by some firmware
  EXPECT_FALSE(check_packet(az).has_value());
  set_azimuth(az, 5, 36001);
  EXPECT_NE(check_packet(az)->find("block 5 has azimuth 36001"), std::string::npos);
  auto mode = p;
  mode[kReturnModeOffset] = 0x40;
  EXPECT_NE(check_packet(mode)->find("return mode byte 0x40"), std::string::npos);
}

TEST(Vlp16Decoder, PutsAReturnWhereTheManualSays) {
  auto p = steady_packet();
  set_return(p, 0, 0, 5000, 77);  // laser 0 (-15 deg), 10 m, first firing: no interpolation
  PacketDecoder d(builtin_calibration(Model::Vlp16), {});
  auto r = returns_of(d, p);
  ASSERT_EQ(r.size(), 1u);
  VelodynePoint pt = d.to_point(r[0], 0.0f);
  // Azimuth 90 deg is to the right: -y.
  EXPECT_NEAR(pt.x, 0.0, 1e-5);
  EXPECT_NEAR(pt.y, -10 * std::cos(rad(15)), 1e-4);
  EXPECT_NEAR(pt.z, -10 * std::sin(rad(15)), 1e-4);
  EXPECT_EQ(pt.ring, 0);
  EXPECT_EQ(pt.intensity, 77.0f);
}

TEST(Vlp16Decoder, InterpolatesAzimuthAndTimesEachLaser) {
  auto p = steady_packet();
  set_return(p, 0, 16, 5000, 1);  // laser 0, second firing sequence
  set_return(p, 0, 17, 5000, 1);  // laser 1 (+1 deg), second sequence
  set_return(p, 1, 3, 5000, 1);   // laser 3, block 1
  set_return(p, 11, 0, 5000, 1);  // the last block reuses the previous gap
  PacketDecoder d(builtin_calibration(Model::Vlp16), {});
  auto r = returns_of(d, p);
  ASSERT_EQ(r.size(), 4u);
  EXPECT_NEAR(r[0].azimuth_deg, 90.0 + 0.4 * 0.5, 1e-4);
  EXPECT_NEAR(r[0].time_offset_us, 55.296, 1e-3);
  EXPECT_NEAR(r[1].azimuth_deg, 90.0 + 0.4 * (55.296 + 2.304) / 110.592, 1e-4);
  EXPECT_NEAR(r[1].time_offset_us, 57.6, 1e-3);
  EXPECT_EQ(d.to_point(r[1], 0).ring, 8);  // +1 deg is the 9th beam from the bottom
  EXPECT_NEAR(r[2].azimuth_deg, 90.4 + 0.4 * 3 * 2.304 / 110.592, 1e-4);
  EXPECT_NEAR(r[2].time_offset_us, 110.592 + 3 * 2.304, 1e-3);
  EXPECT_NEAR(r[3].azimuth_deg, 94.4, 1e-4);
  EXPECT_NEAR(r[3].time_offset_us, 11 * 110.592, 1e-3);
  // The point lies on its beam: 10 m at the interpolated azimuth.
  VelodynePoint pt = d.to_point(r[1], 0);
  EXPECT_NEAR(std::atan2(-pt.y, pt.x) * 180 / kPi, r[1].azimuth_deg, 1e-3);
  EXPECT_NEAR(std::hypot(pt.x, pt.y, pt.z), 10.0, 1e-4);
}

TEST(Vlp16Decoder, WideGapsAreNotInterpolatedAcross) {
  auto p = steady_packet();
  set_azimuth(p, 6, 20000);  // a jump (field-of-view limit): block 5 uses block 4's gap
  set_return(p, 5, 16, 5000, 1);
  PacketDecoder d(builtin_calibration(Model::Vlp16), {});
  auto r = returns_of(d, p);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r[0].azimuth_deg, 92.0 + 0.2, 1e-4);
}

TEST(Vlp16Decoder, FiltersByRange) {
  auto p = steady_packet();
  set_return(p, 0, 0, 199, 1);    // 0.398 m < 0.4 m
  set_return(p, 0, 1, 200, 1);    // 0.4 m: kept
  set_return(p, 0, 2, 65000, 1);  // 130 m: kept
  set_return(p, 0, 3, 65001, 1);  // 130.002 m: dropped
  PacketDecoder d(builtin_calibration(Model::Vlp16), {0.4, 130.0, ReturnSelection::All});
  auto r = returns_of(d, p);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].channel, 1);
  EXPECT_EQ(r[1].channel, 2);
}

TEST(Vlp16Decoder, DualReturnKeepsTheStrongestOnlyWhereItDiffers) {
  auto p = steady_packet(ReturnMode::Dual);
  set_return(p, 0, 0, 3000, 10);  // last return
  set_return(p, 1, 0, 3000, 10);  // strongest: the same echo
  set_return(p, 0, 1, 4000, 10);
  set_return(p, 1, 1, 2000, 90);  // a nearer, stronger echo
  set_return(p, 2, 0, 3000, 10);  // pair 1 fires one block time later
  auto count = [&](ReturnSelection s) {
    PacketDecoder d(builtin_calibration(Model::Vlp16), {0.4, 130.0, s});
    return returns_of(d, p);
  };
  auto all = count(ReturnSelection::All);
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(all[0].kind, ReturnKind::DualLast);
  EXPECT_EQ(all[2].kind, ReturnKind::DualStrongest);
  EXPECT_EQ(all[2].distance_m, 4.0f);
  EXPECT_NEAR(all[3].time_offset_us, 110.592, 1e-3);
  EXPECT_NEAR(all[0].azimuth_deg, all[2].azimuth_deg - 0.4 * 2.304 / 110.592, 1e-4);
  EXPECT_EQ(count(ReturnSelection::Last).size(), 3u);
  EXPECT_EQ(count(ReturnSelection::Strongest).size(), 2u);  // the identical one included
}

TEST(Vlp32cDecoder, UsesItsOwnTableAndPairedFiring) {
  auto p = steady_packet(ReturnMode::Strongest, kProductVlp32c);
  set_return(p, 0, 0, 2500, 5);   // laser 0: -25 deg, azimuth offset +1.4 deg, 4 mm units: 10 m
  set_return(p, 0, 29, 2500, 5);  // laser 29: +15 deg, the top beam
  set_return(p, 2, 3, 2500, 5);
  PacketDecoder d(builtin_calibration(Model::Vlp32c), {});
  auto r = returns_of(d, p);
  ASSERT_EQ(r.size(), 3u);
  VelodynePoint low = d.to_point(r[0], 0), top = d.to_point(r[1], 0);
  EXPECT_EQ(low.ring, 0);
  EXPECT_EQ(top.ring, 31);
  EXPECT_NEAR(std::hypot(low.x, low.y, low.z), 10.0, 1e-4);
  EXPECT_NEAR(std::atan2(low.z, std::hypot(low.x, low.y)) * 180 / kPi, -25.0, 1e-3);
  EXPECT_NEAR(std::atan2(-low.y, low.x) * 180 / kPi, 90.0 + 1.4, 1e-3);
  EXPECT_NEAR(r[1].time_offset_us, 14 * 2.304, 1e-3);
  EXPECT_NEAR(r[1].azimuth_deg, 90.0 + 0.4 * 14 * 2.304 / 55.296, 1e-4);
  EXPECT_NEAR(r[2].time_offset_us, 2 * 55.296 + 2.304, 1e-3);
}

TEST(ModelGuess, ProductIdFirstThenPacketPeriod) {
  EXPECT_EQ(guess_model(kProductVlp16, ReturnMode::Strongest, std::nullopt).model, Model::Vlp16);
  EXPECT_EQ(guess_model(kProductVlp32c, ReturnMode::Dual, std::nullopt).model, Model::Vlp32c);
  // Early VLP-16 firmware says HDL-32E (0x21); its packet period gives it away.
  EXPECT_EQ(guess_model(kProductHdl32e, ReturnMode::Strongest, 1327.0).model, Model::Vlp16);
  EXPECT_EQ(guess_model(kProductHdl32e, ReturnMode::Dual, 663.5).model, Model::Vlp16);
  EXPECT_EQ(guess_model(0x00, ReturnMode::Strongest, 663.5).model, Model::Vlp32c);
  auto hdl32 = guess_model(kProductHdl32e, ReturnMode::Strongest, 553.0);
  EXPECT_FALSE(hdl32.model);
  EXPECT_NE(hdl32.error.find("neither a VLP-16 nor a VLP-32C"), std::string::npos);
  EXPECT_FALSE(guess_model(0x99, ReturnMode::Strongest, std::nullopt).model);
}

}  // namespace
}  // namespace pnlidar::velodyne
