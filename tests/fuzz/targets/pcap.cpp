// pcap captures of a Velodyne, as sources.pcap reads them: records, link layers, UDP to the
// data port, packets, frames; and the first pass that counts rotations.

#include <cmath>

#include "fuzz_support.h"
#include "pnlidar/velodyne/frame_assembler.hpp"
#include "pnlidar/io/velodyne_pcap.hpp"

namespace v = pnlidar::velodyne;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static pnlidar::fuzz::InputFile file("input.pcap");
  const auto& path = file.write(data, size);
  try {
    v::VelodynePcapReader reader(path, 2368);
    v::FrameAssembler assembler(v::PacketDecoder(v::builtin_calibration(v::Model::Vlp16), {}), 0.0);
    v::VelodynePcapReader::Packet packet;
    v::Frame frame;
    std::string skipped;
    while (reader.next(packet, &skipped)) {
      if (packet.bytes.size() != v::kPacketSize || v::check_packet(packet.bytes))
        pnlidar::fuzz::fail("the reader returned a packet that fails the check");
      assembler.add(v::PacketView(packet.bytes), packet.capture_time, packet.record_index);
      while (assembler.take(frame)) {
      }
    }
    (void)v::survey_pcap(path, 2368, 0.0);
  } catch (const std::exception& e) {
    pnlidar::fuzz::require_named(e, path.string());
  }
  return 0;
}
