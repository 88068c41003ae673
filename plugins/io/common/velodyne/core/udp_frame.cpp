#include "pnlidar/velodyne/udp_frame.hpp"

namespace pnlidar::velodyne {

namespace {

std::uint16_t be16(const std::uint8_t* p) { return std::uint16_t(p[0] << 8 | p[1]); }

constexpr std::uint16_t kEtherIpv4 = 0x0800;

std::optional<UdpDatagram> fail(std::string* why_not, const char* reason) {
  if (why_not) *why_not = reason;
  return std::nullopt;
}

std::optional<UdpDatagram> parse_ipv4(std::span<const std::uint8_t> ip, std::string* why_not) {
  if (ip.size() < 20) return fail(why_not, "IPv4 header cut short");
  if ((ip[0] >> 4) != 4) return fail(why_not, "not IPv4");
  const std::size_t header = std::size_t(ip[0] & 0x0F) * 4;
  if (header < 20 || ip.size() < header + 8) return fail(why_not, "IPv4 header cut short");
  if (ip[9] != 17) return fail(why_not, "not UDP");
  const std::uint16_t fragment = be16(&ip[6]);
  if ((fragment & 0x2000) || (fragment & 0x1FFF)) return fail(why_not, "an IPv4 fragment");
  const std::uint8_t* udp = ip.data() + header;
  const std::size_t udp_length = be16(udp + 4);
  if (udp_length < 8) return fail(why_not, "bad UDP length");
  if (ip.size() - header < udp_length) return fail(why_not, "UDP datagram cut short by the capture");
  UdpDatagram d;
  d.source_port = be16(udp);
  d.destination_port = be16(udp + 2);
  d.payload = ip.subspan(header + 8, udp_length - 8);
  return d;
}

}  // namespace

bool link_type_supported(int t) {
  return t == kLinkNull || t == kLinkEthernet || t == kLinkRawDlt || t == kLinkRaw ||
         t == kLinkLinuxSll || t == kLinkIpv4 || t == kLinkLinuxSll2;
}

std::optional<UdpDatagram> parse_udp_datagram(int link_type, std::span<const std::uint8_t> f,
                                              std::string* why_not) {
  switch (link_type) {
    case kLinkEthernet: {
      if (f.size() < 14) return fail(why_not, "Ethernet header cut short");
      std::size_t at = 12;
      std::uint16_t type = be16(&f[at]);
      // 802.1Q, 802.1ad and the old QinQ tag: 4 bytes each, possibly stacked.
      while (type == 0x8100 || type == 0x88A8 || type == 0x9100) {
        at += 4;
        if (f.size() < at + 2) return fail(why_not, "VLAN tag cut short");
        type = be16(&f[at]);
      }
      if (type != kEtherIpv4) return fail(why_not, "not IPv4");
      return parse_ipv4(f.subspan(at + 2), why_not);
    }
    case kLinkLinuxSll:  // 16-byte header, protocol in its last two bytes
      if (f.size() < 16) return fail(why_not, "Linux cooked header cut short");
      if (be16(&f[14]) != kEtherIpv4) return fail(why_not, "not IPv4");
      return parse_ipv4(f.subspan(16), why_not);
    case kLinkLinuxSll2:  // 20-byte header, protocol first
      if (f.size() < 20) return fail(why_not, "Linux cooked v2 header cut short");
      if (be16(&f[0]) != kEtherIpv4) return fail(why_not, "not IPv4");
      return parse_ipv4(f.subspan(20), why_not);
    case kLinkNull: {  // 4-byte address family in the capturing host's byte order
      if (f.size() < 4) return fail(why_not, "loopback header cut short");
      const bool inet = (f[0] == 2 && f[1] == 0 && f[2] == 0 && f[3] == 0) ||
                        (f[0] == 0 && f[1] == 0 && f[2] == 0 && f[3] == 2);
      if (!inet) return fail(why_not, "not IPv4");
      return parse_ipv4(f.subspan(4), why_not);
    }
    case kLinkRawDlt:
    case kLinkRaw:
    case kLinkIpv4:
      return parse_ipv4(f, why_not);
    default:
      return fail(why_not, "unsupported link-layer type");
  }
}

}  // namespace pnlidar::velodyne
