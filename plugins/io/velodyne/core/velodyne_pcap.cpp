#include "pnlidar/io/velodyne_pcap.hpp"

#include <cstdio>
#include <cstring>

#include <pcap/pcap.h>

#include "pnlidar/velodyne/frame_assembler.hpp"
#include "pnlidar/velodyne/udp_frame.hpp"

namespace pnlidar::velodyne {

struct VelodynePcapReader::Handle {
  pcap_t* pcap = nullptr;
  ~Handle() {
    if (pcap) pcap_close(pcap);
  }
};

VelodynePcapReader::VelodynePcapReader(std::filesystem::path file, std::uint16_t data_port)
    : file_(std::move(file)), port_(data_port) {
  open();
}

VelodynePcapReader::~VelodynePcapReader() = default;

void VelodynePcapReader::open() {
  char error[PCAP_ERRBUF_SIZE] = {};
  auto h = std::make_unique<Handle>();
  h->pcap = pcap_open_offline(file_.c_str(), error);
  if (!h->pcap) throw PcapError(file_.string() + ": cannot read as a pcap file: " + error);
  link_type_ = pcap_datalink(h->pcap);
  if (!link_type_supported(link_type_))
    throw PcapError(file_.string() + ": link-layer type " + std::to_string(link_type_) +
                    " is not one of Ethernet, Linux cooked capture, raw IPv4 or loopback");
  handle_ = std::move(h);
  stats_ = {};
}

void VelodynePcapReader::rewind() { open(); }

bool VelodynePcapReader::next(Packet& out, std::string* skipped) {
  for (;;) {
    pcap_pkthdr* header = nullptr;
    const u_char* data = nullptr;
    if (stats_.truncated_at) return false;
    const long record_start = std::ftell(pcap_file(handle_->pcap));
    const int rc = pcap_next_ex(handle_->pcap, &header, &data);
    if (rc == PCAP_ERROR_BREAK) return false;  // end of file
    if (rc != 1) {
      const char* error = pcap_geterr(handle_->pcap);
      if (std::strstr(error, "truncated") && record_start >= 0) {
        stats_.truncated_at = std::uint64_t(record_start);
        stats_.truncation = "record " + std::to_string(stats_.records) + ": " + error;
        return false;
      }
      throw PcapError(file_.string() + ": record " + std::to_string(stats_.records) + ": " + error);
    }
    const std::uint64_t index = stats_.records++;
    std::span<const std::uint8_t> frame(data, header->caplen);
    std::string why;
    auto datagram = parse_udp_datagram(link_type_, frame, &why);
    if (!datagram || datagram->destination_port != port_) {
      ++stats_.other_traffic;  // ARP, TCP, position packets, datagrams cut by the snapshot length
      continue;
    }
    if (auto problem = check_packet(datagram->payload)) {
      ++stats_.bad_packets;
      if (skipped) *skipped = "record " + std::to_string(index) + ": " + *problem;
      continue;
    }
    ++stats_.data_packets;
    out.bytes = datagram->payload;
    out.capture_time = double(header->ts.tv_sec) + double(header->ts.tv_usec) * 1e-6;
    out.record_index = index;
    return true;
  }
}

PcapSurvey survey_pcap(const std::filesystem::path& file, std::uint16_t data_port, double cut_angle_deg) {
  VelodynePcapReader reader(file, data_port);
  PcapSurvey s;
  WrapDetector wrap(cut_angle_deg);
  VelodynePcapReader::Packet p;
  std::optional<std::uint32_t> previous_stamp;
  while (reader.next(p)) {
    PacketView v(p.bytes);
    if (!s.product_id) {
      s.product_id = v.product_id();
      s.return_mode = return_mode_of(v);
    }
    if (previous_stamp && v.timestamp_us() > *previous_stamp) {
      const double step = double(v.timestamp_us() - *previous_stamp);
      if (!s.packet_period_us || step < *s.packet_period_us) s.packet_period_us = step;
    }
    previous_stamp = v.timestamp_us();
    for (int b = 0; b < kBlocksPerPacket; ++b) {
      if (s.rotations == 0) s.rotations = 1;
      if (wrap.wraps(v.azimuth(b))) ++s.rotations;
    }
  }
  s.data_packets = reader.stats().data_packets;
  return s;
}

}  // namespace pnlidar::velodyne
