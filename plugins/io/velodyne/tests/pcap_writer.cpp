#include "pcap_writer.hpp"

#include <fstream>

namespace pnlidar::velodyne::testing {

namespace {
void le32(std::vector<std::uint8_t>& v, std::uint32_t x) {
  for (int i = 0; i < 4; ++i) v.push_back(std::uint8_t(x >> (8 * i)));
}
void be16(std::vector<std::uint8_t>& v, std::uint16_t x) {
  v.push_back(std::uint8_t(x >> 8));
  v.push_back(std::uint8_t(x));
}
// push_back, not insert: GCC 12 warns falsely (-Wstringop-overflow) on inserting lists.
void append(std::vector<std::uint8_t>& v, std::initializer_list<std::uint8_t> bytes) {
  for (std::uint8_t b : bytes) v.push_back(b);
}
}  // namespace

std::vector<std::uint8_t> PcapWriter::header() {
  std::vector<std::uint8_t> v;
  le32(v, 0xA1B2C3D4);
  append(v, {2, 0, 4, 0});
  le32(v, 0);
  le32(v, 0);
  le32(v, 65535);
  le32(v, 1);  // Ethernet
  return v;
}

void PcapWriter::udp(double time, std::uint16_t port, std::span<const std::uint8_t> payload, bool vlan) {
  std::vector<std::uint8_t> f(12, 0x11);
  if (vlan) {
    be16(f, 0x8100);
    be16(f, 7);
  }
  be16(f, 0x0800);
  append(f, {0x45, 0});
  be16(f, std::uint16_t(28 + payload.size()));
  append(f, {0, 0, 0x40, 0, 64, 17, 0, 0, 192, 168, 1, 201, 255, 255, 255, 255});
  be16(f, port);
  be16(f, port);
  be16(f, std::uint16_t(8 + payload.size()));
  be16(f, 0);
  for (std::uint8_t b : payload) f.push_back(b);
  const auto sec = std::uint32_t(time);
  le32(bytes_, sec);
  le32(bytes_, std::uint32_t((time - sec) * 1e6 + 0.5));
  le32(bytes_, std::uint32_t(f.size()));
  le32(bytes_, std::uint32_t(f.size()));
  bytes_.insert(bytes_.end(), f.begin(), f.end());
}

void PcapWriter::save(const std::filesystem::path& file) const {
  std::ofstream out(file, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes_.data()), std::streamsize(bytes_.size()));
}

}  // namespace pnlidar::velodyne::testing
