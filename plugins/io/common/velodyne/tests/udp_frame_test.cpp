#include <vector>

#include <gtest/gtest.h>

#include "pnlidar/velodyne/udp_frame.hpp"

namespace pnlidar::velodyne {
namespace {

void be16(std::vector<std::uint8_t>& v, std::uint16_t x) {
  v.push_back(std::uint8_t(x >> 8));
  v.push_back(std::uint8_t(x));
}

// IPv4 + UDP carrying `payload` from port 2368 to `port`.
std::vector<std::uint8_t> ipv4_udp(std::size_t payload, std::uint16_t port = 2368, std::uint8_t protocol = 17,
                                   std::uint16_t fragment = 0) {
  std::vector<std::uint8_t> v = {0x45, 0};
  be16(v, std::uint16_t(20 + 8 + payload));
  be16(v, 0);
  be16(v, fragment);
  v.insert(v.end(), {64, protocol, 0, 0, 192, 168, 1, 201, 255, 255, 255, 255});
  be16(v, 2368);
  be16(v, port);
  be16(v, std::uint16_t(8 + payload));
  be16(v, 0);
  for (std::size_t i = 0; i < payload; ++i) v.push_back(std::uint8_t(i));
  return v;
}

std::vector<std::uint8_t> ethernet(const std::vector<std::uint8_t>& ip, std::vector<std::uint16_t> tags = {}) {
  std::vector<std::uint8_t> v(12, 0xAA);
  for (std::uint16_t t : tags) {
    be16(v, t);
    be16(v, 42);  // VLAN id
  }
  be16(v, 0x0800);
  v.insert(v.end(), ip.begin(), ip.end());
  return v;
}

TEST(UdpFrame, EthernetWithAndWithoutVlanTags) {
  for (auto tags : {std::vector<std::uint16_t>{}, {0x8100}, {0x88A8, 0x8100}}) {
    auto f = ethernet(ipv4_udp(1206), tags);
    auto d = parse_udp_datagram(kLinkEthernet, f);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->destination_port, 2368);
    EXPECT_EQ(d->payload.size(), 1206u);
    EXPECT_EQ(d->payload[5], 5);
  }
}

TEST(UdpFrame, CookedRawAndLoopbackCaptures) {
  auto ip = ipv4_udp(512, 8308);
  std::vector<std::uint8_t> sll(14, 0);
  be16(sll, 0x0800);
  sll.insert(sll.end(), ip.begin(), ip.end());
  EXPECT_EQ(parse_udp_datagram(kLinkLinuxSll, sll)->destination_port, 8308);
  std::vector<std::uint8_t> sll2;
  be16(sll2, 0x0800);
  sll2.resize(20, 0);
  sll2.insert(sll2.end(), ip.begin(), ip.end());
  EXPECT_EQ(parse_udp_datagram(kLinkLinuxSll2, sll2)->payload.size(), 512u);
  EXPECT_TRUE(parse_udp_datagram(kLinkRaw, ip));
  std::vector<std::uint8_t> loop = {2, 0, 0, 0};
  loop.insert(loop.end(), ip.begin(), ip.end());
  EXPECT_TRUE(parse_udp_datagram(kLinkNull, loop));
}

TEST(UdpFrame, SaysWhyAFrameIsNotADatagram) {
  std::string why;
  EXPECT_FALSE(parse_udp_datagram(kLinkEthernet, ethernet(ipv4_udp(10, 2368, 6)), &why));
  EXPECT_EQ(why, "not UDP");
  EXPECT_FALSE(parse_udp_datagram(kLinkEthernet, ethernet(ipv4_udp(10, 2368, 17, 0x2000)), &why));
  EXPECT_EQ(why, "an IPv4 fragment");
  auto cut = ethernet(ipv4_udp(1206));
  cut.resize(600);  // snapshot length shorter than the packet
  EXPECT_FALSE(parse_udp_datagram(kLinkEthernet, cut, &why));
  EXPECT_EQ(why, "UDP datagram cut short by the capture");
  auto arp = ethernet(ipv4_udp(10));
  arp[12] = 0x08;
  arp[13] = 0x06;
  EXPECT_FALSE(parse_udp_datagram(kLinkEthernet, arp, &why));
  EXPECT_EQ(why, "not IPv4");
  EXPECT_FALSE(parse_udp_datagram(kLinkEthernet, std::vector<std::uint8_t>(5), &why));
  EXPECT_FALSE(parse_udp_datagram(147, ipv4_udp(10), &why));
  EXPECT_FALSE(link_type_supported(147));
}

}  // namespace
}  // namespace pnlidar::velodyne
