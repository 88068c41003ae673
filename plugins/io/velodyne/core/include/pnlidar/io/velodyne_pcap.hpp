#pragma once

// Velodyne data packets from a pcap (or pcapng) file through libpcap: every UDP datagram to
// the data port, with its capture time. Framework-free.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

#include "pnlidar/velodyne/packet.hpp"

namespace pnlidar::velodyne {

class PcapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PcapStats {
  std::uint64_t records = 0;        // captured frames read
  std::uint64_t data_packets = 0;   // valid Velodyne data packets returned
  std::uint64_t other_traffic = 0;  // not UDP/IPv4, or UDP to another port (8308 positions, ...)
  std::uint64_t bad_packets = 0;    // to the data port but not a data packet this decoder reads
  // A file cut short (a capture that crashed, a copy that stopped): the byte offset where the
  // incomplete record starts, and libpcap's words. Everything before it was read.
  std::optional<std::uint64_t> truncated_at;
  std::string truncation;
};

class VelodynePcapReader {
 public:
  struct Packet {
    std::span<const std::uint8_t> bytes;  // valid until the next call
    double capture_time = 0;              // seconds since the epoch
    std::uint64_t record_index = 0;       // 0-based position in the file
  };

  // Throws PcapError naming the file when it cannot be opened or its link type is unknown.
  VelodynePcapReader(std::filesystem::path file, std::uint16_t data_port);
  ~VelodynePcapReader();
  VelodynePcapReader(const VelodynePcapReader&) = delete;
  VelodynePcapReader& operator=(const VelodynePcapReader&) = delete;

  // The next valid data packet; false at the end of the file, or at a record the file was cut
  // short in (stats().truncated_at says where; tcpdump reads such files up to the cut too). A
  // datagram to the data port that is not a valid packet is skipped, its reason left in
  // `skipped` (when given) until the next call. Throws PcapError naming the file and record
  // on a corrupt file.
  bool next(Packet& out, std::string* skipped = nullptr);
  // Back to the first record.
  void rewind();

  const PcapStats& stats() const { return stats_; }
  const std::filesystem::path& file() const { return file_; }
  int link_type() const { return link_type_; }

 private:
  void open();
  std::filesystem::path file_;
  std::uint16_t port_;
  struct Handle;
  std::unique_ptr<Handle> handle_;
  int link_type_ = 0;
  PcapStats stats_;
};

// What a first pass over a capture finds: the model its packets name, and the number of
// rotations by the frame cut rule (partial first and last ones included).
struct PcapSurvey {
  std::uint64_t data_packets = 0;
  std::uint64_t rotations = 0;
  std::optional<std::uint8_t> product_id;
  std::optional<ReturnMode> return_mode;
  std::optional<double> packet_period_us;  // the smallest step between packet timestamps
};
PcapSurvey survey_pcap(const std::filesystem::path& file, std::uint16_t data_port, double cut_angle_deg);

}  // namespace pnlidar::velodyne
