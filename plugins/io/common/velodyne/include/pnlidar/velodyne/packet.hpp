#pragma once

// The raw Velodyne data packet (VLP-16 and VLP-32C user manuals): a 1206-byte UDP payload of
// 12 data blocks, a 4-byte timestamp and two factory bytes. Plain C++, no framework types.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace pnlidar::velodyne {

inline constexpr std::size_t kPacketSize = 1206;
inline constexpr int kBlocksPerPacket = 12;
inline constexpr int kChannelsPerBlock = 32;
inline constexpr std::size_t kBlockSize = 100;  // flag (2) + azimuth (2) + 32 x (distance 2, reflectivity 1)
inline constexpr std::size_t kTimestampOffset = 1200;
inline constexpr std::size_t kReturnModeOffset = 1204;
inline constexpr std::size_t kProductIdOffset = 1205;
inline constexpr std::uint16_t kAzimuthUnits = 36000;  // hundredths of a degree per turn

enum class Model { Vlp16, Vlp32c };

enum class ReturnMode : std::uint8_t { Strongest = 0x37, Last = 0x38, Dual = 0x39 };

// Product ids of the second factory byte. Early VLP-16 firmware reports the HDL-32E's 0x21.
inline constexpr std::uint8_t kProductHdl32e = 0x21;
inline constexpr std::uint8_t kProductVlp16 = 0x22;
inline constexpr std::uint8_t kProductVlp32c = 0x28;

const char* to_string(Model m);
const char* to_string(ReturnMode m);

// Read-only view of one data packet whose size has been checked.
class PacketView {
 public:
  explicit PacketView(std::span<const std::uint8_t> bytes) : b_(bytes.data()) {}

  std::uint16_t block_flag(int block) const { return u16(std::size_t(block) * kBlockSize); }
  std::uint16_t azimuth(int block) const { return u16(std::size_t(block) * kBlockSize + 2); }
  std::uint16_t distance(int block, int channel) const {
    return u16(channel_offset(block, channel));
  }
  std::uint8_t reflectivity(int block, int channel) const {
    return b_[channel_offset(block, channel) + 2];
  }
  // Microseconds past the hour of the first firing of block 0.
  std::uint32_t timestamp_us() const {
    const std::uint8_t* p = b_ + kTimestampOffset;
    return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
           std::uint32_t(p[3]) << 24;
  }
  std::uint8_t return_mode_byte() const { return b_[kReturnModeOffset]; }
  std::uint8_t product_id() const { return b_[kProductIdOffset]; }

 private:
  static std::size_t channel_offset(int block, int channel) {
    return std::size_t(block) * kBlockSize + 4 + std::size_t(channel) * 3;
  }
  std::uint16_t u16(std::size_t at) const { return std::uint16_t(b_[at] | b_[at + 1] << 8); }
  const std::uint8_t* b_;
};

// Why `bytes` is not a data packet this decoder reads (wrong size, a block flag other than
// 0xFFEE, an azimuth over 360 degrees, an unknown return mode), or nullopt when it is one.
std::optional<std::string> check_packet(std::span<const std::uint8_t> bytes);

ReturnMode return_mode_of(const PacketView& p);  // for a checked packet

// The model that sent packets with this product id, return mode and period between packets
// (microseconds, from the packet timestamps; nullopt when unknown). The product id decides
// when it names a supported model; for 0x21 and unknown ids the period does (12 blocks of
// 110.592 us per VLP-16 packet, 55.296 us per VLP-32C packet, half as many in dual mode).
// Returns an error message when the model cannot be told.
struct ModelGuess {
  std::optional<Model> model;
  std::string error;
};
ModelGuess guess_model(std::uint8_t product_id, ReturnMode mode, std::optional<double> period_us);

}  // namespace pnlidar::velodyne
