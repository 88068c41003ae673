#pragma once

// Velodyne data packets built byte by byte, for tests with known answers.

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "pnlidar/velodyne/packet.hpp"

namespace pnlidar::velodyne::testing {

using PacketBytes = std::array<std::uint8_t, kPacketSize>;

// A packet with every block flagged 0xFFEE, all distances zero (no return).
PacketBytes empty_packet(ReturnMode mode = ReturnMode::Strongest, std::uint8_t product = kProductVlp16);
void set_azimuth(PacketBytes& p, int block, std::uint16_t azimuth);
void set_return(PacketBytes& p, int block, int channel, std::uint16_t distance, std::uint8_t reflectivity);
void set_timestamp(PacketBytes& p, std::uint32_t microseconds_past_hour);

// A sensor spinning at `rpm` from `start_azimuth_deg`: `count` consecutive packets with
// consistent azimuths and timestamps. distance(block_index_overall, channel) gives each
// raw distance (0 = no return); reflectivity is the channel number.
struct SpinningSensor {
  Model model = Model::Vlp16;
  ReturnMode mode = ReturnMode::Strongest;
  double rpm = 600;
  double start_azimuth_deg = 0;
  std::uint32_t start_timestamp_us = 1000;
  std::function<std::uint16_t(int firing, int channel)> distance = [](int, int) { return std::uint16_t(2500); };

  std::vector<PacketBytes> packets(int count) const;
  double packet_period_us() const;
};

}  // namespace pnlidar::velodyne::testing
