// Velodyne VLP-16 / VLP-32C data packets, as they arrive from a socket or a capture: the
// first byte picks the model and the return selection, the rest is cut into 1206-byte
// packets that go through the check, the decoder and the frame assembler. The same bytes are
// also read as a captured link-layer frame of every link type a pcap may have.

#include <cmath>

#include "fuzz_support.h"
#include "pnlidar/velodyne/frame_assembler.hpp"
#include "pnlidar/velodyne/udp_frame.hpp"

namespace v = pnlidar::velodyne;

namespace {

void assemble(const std::uint8_t* data, std::size_t size, v::Model model, v::ReturnSelection returns) {
  v::FrameAssembler assembler(v::PacketDecoder(v::builtin_calibration(model), {0.4, 130.0, returns}), 0.0);
  v::Frame frame;
  std::uint64_t index = 0;
  for (std::size_t at = 0; at + v::kPacketSize <= size; at += v::kPacketSize, ++index) {
    const std::span<const std::uint8_t> packet(data + at, v::kPacketSize);
    if (v::check_packet(packet)) continue;  // refused, with a reason
    assembler.add(v::PacketView(packet), double(index) * 0.001, index);
    while (assembler.take(frame))
      for (const v::VelodynePoint& p : frame.points)
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !std::isfinite(p.time))
          pnlidar::fuzz::fail("a decoded point is not finite");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t choice = data[0];
  const v::Model model = (choice & 1) ? v::Model::Vlp32c : v::Model::Vlp16;
  const v::ReturnSelection returns = std::array{v::ReturnSelection::All, v::ReturnSelection::Last,
                                                v::ReturnSelection::Strongest}[(choice >> 1) % 3];
  assemble(data + 1, size - 1, model, returns);
  const std::span<const std::uint8_t> frame(data + 1, size - 1);
  std::string why_not;
  for (int link : {v::kLinkNull, v::kLinkEthernet, v::kLinkRawDlt, v::kLinkRaw, v::kLinkLinuxSll, v::kLinkIpv4,
                   v::kLinkLinuxSll2}) {
    const auto datagram = v::parse_udp_datagram(link, frame, &why_not);
    if (datagram && (datagram->payload.data() < frame.data() ||
                     datagram->payload.data() + datagram->payload.size() > frame.data() + frame.size()))
      pnlidar::fuzz::fail("a datagram's payload lies outside its frame");
    if (!datagram && why_not.empty()) pnlidar::fuzz::fail("a frame refused without a reason");
  }
  return 0;
}
