#pragma once

// Writes small classic pcap files by hand (Ethernet, IPv4, UDP), for tests.

#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

namespace pnlidar::velodyne::testing {

class PcapWriter {
 public:
  // Adds one UDP datagram from port `port` to port `port`, captured at `time` seconds.
  void udp(double time, std::uint16_t port, std::span<const std::uint8_t> payload, bool vlan = false);
  void save(const std::filesystem::path& file) const;
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_ = header();
  static std::vector<std::uint8_t> header();
};

}  // namespace pnlidar::velodyne::testing
