#include "synthetic_packets.hpp"

#include <cmath>

namespace pnlidar::velodyne::testing {

PacketBytes empty_packet(ReturnMode mode, std::uint8_t product) {
  PacketBytes p{};
  for (int b = 0; b < kBlocksPerPacket; ++b) {
    p[std::size_t(b) * kBlockSize] = 0xFF;
    p[std::size_t(b) * kBlockSize + 1] = 0xEE;
  }
  p[kReturnModeOffset] = std::uint8_t(mode);
  p[kProductIdOffset] = product;
  return p;
}

void set_azimuth(PacketBytes& p, int block, std::uint16_t azimuth) {
  p[std::size_t(block) * kBlockSize + 2] = std::uint8_t(azimuth & 0xFF);
  p[std::size_t(block) * kBlockSize + 3] = std::uint8_t(azimuth >> 8);
}

void set_return(PacketBytes& p, int block, int channel, std::uint16_t distance, std::uint8_t reflectivity) {
  const std::size_t at = std::size_t(block) * kBlockSize + 4 + std::size_t(channel) * 3;
  p[at] = std::uint8_t(distance & 0xFF);
  p[at + 1] = std::uint8_t(distance >> 8);
  p[at + 2] = reflectivity;
}

void set_timestamp(PacketBytes& p, std::uint32_t us) {
  for (int i = 0; i < 4; ++i) p[kTimestampOffset + std::size_t(i)] = std::uint8_t(us >> (8 * i));
}

double SpinningSensor::packet_period_us() const {
  const double firing = model == Model::Vlp16 ? 110.592 : 55.296;
  return firing * (mode == ReturnMode::Dual ? 6 : 12);
}

std::vector<PacketBytes> SpinningSensor::packets(int count) const {
  const double firing_us = model == Model::Vlp16 ? 110.592 : 55.296;
  const double deg_per_us = rpm * 360.0 / 60.0 / 1e6;
  const std::uint8_t product = model == Model::Vlp16 ? kProductVlp16 : kProductVlp32c;
  const bool dual = mode == ReturnMode::Dual;
  std::vector<PacketBytes> out;
  int firing = 0;
  for (int n = 0; n < count; ++n) {
    PacketBytes p = empty_packet(mode, product);
    const double t0 = start_timestamp_us + n * packet_period_us();
    set_timestamp(p, std::uint32_t(std::llround(t0)) % 3600000000u);
    for (int b = 0; b < kBlocksPerPacket; ++b) {
      const int f = dual ? firing + b / 2 : firing + b;
      const double az = std::fmod(start_azimuth_deg + f * firing_us * deg_per_us, 360.0);
      set_azimuth(p, b, std::uint16_t(std::lround(az * 100)) % kAzimuthUnits);
      for (int c = 0; c < kChannelsPerBlock; ++c) {
        std::uint16_t d = distance(f, c);
        // Dual: the strongest block (odd) repeats the last return one step nearer.
        if (dual && b % 2 == 1 && d > 0 && c % 2 == 1) d = std::uint16_t(d - 100);
        set_return(p, b, c, d, std::uint8_t(c));
      }
    }
    firing += dual ? 6 : 12;
    out.push_back(p);
  }
  return out;
}

}  // namespace pnlidar::velodyne::testing
