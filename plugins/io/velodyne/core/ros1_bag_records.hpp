#pragma once

// The record layer of a ROS 1 bag (format 2.0): record headers of "name=value" fields, records
// inside a byte buffer, and chunk decompression. Every length is checked against what is
// there, so no corrupt bag reads past a buffer or allocates what it claims. Framework-free.
// Format: http://wiki.ros.org/Bags/Format/2.0

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace pnlidar::velodyne::bag {

inline constexpr std::uint8_t kMessageData = 0x02, kBagHeader = 0x03, kIndexData = 0x04, kChunk = 0x05,
                              kChunkInfo = 0x06, kConnection = 0x07;
// rosbag record cuts chunks at 768 KiB; a chunk that claims more than this is corrupt, and
// allocating what it claims would be the damage.
inline constexpr std::uint32_t kMaxChunkBytes = 1u << 30;

std::uint32_t u32(const std::uint8_t* p);

// A record header. Each accessor throws std::runtime_error naming the field that is missing
// or of the wrong size.
struct Fields {
  std::map<std::string, std::string> values;
  bool has(const std::string& k) const { return values.count(k) > 0; }
  const std::string& at(const std::string& k) const;
  std::uint8_t op() const;
  std::uint32_t u32_of(const std::string& k) const;
  std::uint64_t u64_of(const std::string& k) const;
  // A time field (sec, nsec) in seconds.
  double time_of(const std::string& k) const;
};

Fields parse_fields(std::span<const std::uint8_t> header);

// One record in `bytes` at `pos`: its header fields and data; nullopt when it is cut short.
struct Record {
  Fields fields;
  std::span<const std::uint8_t> data;
  std::size_t end = 0;
};
std::optional<Record> record_at(std::span<const std::uint8_t> bytes, std::size_t pos);

// A connection record's topic and message type (from its data, the connection header).
struct Connection {
  std::string topic, datatype;
};
Connection connection_of(const Fields& fields, std::span<const std::uint8_t> data);

// Whether an index or chunk-info record agrees with its own size (a reader takes as many
// entries as its count says).
bool index_record_consistent(const Fields& f, std::uint8_t op, std::uint64_t data_size);

// `compressed` decompressed into `out` (resized to `size`) by `compression` ("lz4" or "bz2");
// throws std::runtime_error, naming `where`, when it does not decompress to exactly `size` bytes.
void decompress(const std::string& compression, std::span<const std::uint8_t> compressed, std::uint32_t size,
                std::vector<std::uint8_t>& out, const std::string& where);

}  // namespace pnlidar::velodyne::bag
