#include "pnlidar/velodyne/packet.hpp"

#include <cmath>
#include <cstdio>

namespace pnlidar::velodyne {

const char* to_string(Model m) {
  switch (m) {
    case Model::Vlp16: return "vlp16";
    case Model::Vlp32c: return "vlp32c";
  }
  return "?";
}

const char* to_string(ReturnMode m) {
  switch (m) {
    case ReturnMode::Strongest: return "strongest";
    case ReturnMode::Last: return "last";
    case ReturnMode::Dual: return "dual";
  }
  return "?";
}

namespace {
std::string hex(unsigned v, int digits) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%0*X", digits, v);
  return buf;
}
}  // namespace

std::optional<std::string> check_packet(std::span<const std::uint8_t> bytes) {
  if (bytes.size() != kPacketSize)
    return "a Velodyne data packet has 1206 bytes, this one " + std::to_string(bytes.size());
  PacketView p(bytes);
  for (int b = 0; b < kBlocksPerPacket; ++b) {
    // 0xFFEE on the wire (little-endian 0xEEFF). Lower-bank blocks (0xDDFF) only exist on
    // the HDL-64, which this decoder does not read.
    if (p.block_flag(b) != 0xEEFF)
      return "block " + std::to_string(b) + " starts with " + hex(p.block_flag(b) & 0xFF, 2) +
             hex(p.block_flag(b) >> 8, 2).substr(2) + " instead of 0xFFEE";
    // 36000 itself occurs at the wrap on some firmware; VeloView reads it as 0.
    if (p.azimuth(b) > kAzimuthUnits)
      return "block " + std::to_string(b) + " has azimuth " + std::to_string(p.azimuth(b)) +
             " (hundredths of a degree, must be at most 36000)";
  }
  std::uint8_t mode = p.return_mode_byte();
  if (mode != 0x37 && mode != 0x38 && mode != 0x39)
    return "unknown return mode byte " + hex(mode, 2) + " (0x37 strongest, 0x38 last, 0x39 dual)";
  return std::nullopt;
}

ReturnMode return_mode_of(const PacketView& p) { return ReturnMode(p.return_mode_byte()); }

ModelGuess guess_model(std::uint8_t product_id, ReturnMode mode, std::optional<double> period_us) {
  if (product_id == kProductVlp16) return {Model::Vlp16, {}};
  if (product_id == kProductVlp32c) return {Model::Vlp32c, {}};
  const double blocks = mode == ReturnMode::Dual ? 6.0 : 12.0;
  const double vlp16 = blocks * 110.592, vlp32c = blocks * 55.296;
  std::string id = "product id " + hex(product_id, 2);
  if (!period_us)
    return {std::nullopt, id + " does not name a supported model and the packet period is "
                               "unknown; set the model"};
  // 5% tolerance: packet timestamps are exact to the microsecond.
  if (std::abs(*period_us - vlp16) < 0.05 * vlp16) return {Model::Vlp16, {}};
  if (std::abs(*period_us - vlp32c) < 0.05 * vlp32c) return {Model::Vlp32c, {}};
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f", *period_us);
  return {std::nullopt, id + " with packets every " + buf + " us (" + to_string(mode) +
                            " return) is neither a VLP-16 nor a VLP-32C (HDL-32E, VLS-128 and "
                            "others are not supported); set the model if it is one of them"};
}

}  // namespace pnlidar::velodyne
