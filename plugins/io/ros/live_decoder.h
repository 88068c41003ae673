#pragma once

// Turns the messages of a live topic into scans: a sensor_msgs/PointCloud2 is one scan; raw
// Velodyne packets (velodyne_msgs/VelodyneScan) are decoded and cut into rotations as
// sources.pcap does. What cannot be read is reported, never thrown at the pipeline.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "decoding_params.hpp"
#include "pnlidar/types/point_cloud.h"
#include "raw_subscriber.h"

namespace pnlidar::plugins::ros_io {

struct DecodeOutcome {
  std::vector<std::shared_ptr<PointCloud>> scans;  // oldest first
  std::string problem;                             // why the message was skipped; empty if it was not
  std::uint64_t invalid_points = 0;                // NaN or infinite coordinates skipped
  std::uint64_t bad_packets = 0;
};

class LiveDecoder {
 public:
  LiveDecoder(velodyne_io::DecodingSetup setup, std::string frame_id_override);
  DecodeOutcome decode(const pnlidar::roslive::RawMessage& m);

 private:
  void decode_cloud(const pnlidar::roslive::RawMessage& m, DecodeOutcome& out);
  void decode_packets(const pnlidar::roslive::RawMessage& m, DecodeOutcome& out);
  void collect_rotations(double received, DecodeOutcome& out);

  velodyne_io::DecodingSetup setup_;
  std::string frame_id_override_, packet_frame_id_;
  std::unique_ptr<velodyne::FrameAssembler> assembler_;
  velodyne::Frame frame_;
  std::vector<velodyne::VelodynePoint> scratch_;
  std::uint64_t scans_ = 0, packets_ = 0;
};

}  // namespace pnlidar::plugins::ros_io
