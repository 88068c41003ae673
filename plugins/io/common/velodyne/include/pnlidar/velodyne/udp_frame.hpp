#pragma once

// Finds the UDP datagram in one captured link-layer frame (the bytes libpcap returns), with
// no dependency on libpcap: Ethernet (with 802.1Q / 802.1ad VLAN tags), Linux cooked capture
// (v1 and v2), raw IPv4 and BSD loopback; IPv4 only, as Velodyne sensors send.

#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace pnlidar::velodyne {

// Link-layer header types (pcap LINKTYPE_ / DLT_ values) understood here.
inline constexpr int kLinkNull = 0;
inline constexpr int kLinkEthernet = 1;
inline constexpr int kLinkRawDlt = 12;   // DLT_RAW as libpcap reports it on Linux
inline constexpr int kLinkRaw = 101;     // LINKTYPE_RAW
inline constexpr int kLinkLinuxSll = 113;
inline constexpr int kLinkIpv4 = 228;
inline constexpr int kLinkLinuxSll2 = 276;

bool link_type_supported(int link_type);

struct UdpDatagram {
  std::uint16_t source_port = 0;
  std::uint16_t destination_port = 0;
  std::span<const std::uint8_t> payload;
};

// The datagram, or nullopt with the reason in `why_not` (not IPv4, not UDP, a fragment, cut
// short by the capture's snapshot length, ...).
std::optional<UdpDatagram> parse_udp_datagram(int link_type, std::span<const std::uint8_t> frame,
                                              std::string* why_not = nullptr);

}  // namespace pnlidar::velodyne
