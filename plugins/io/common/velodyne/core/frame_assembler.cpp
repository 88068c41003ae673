#include "pnlidar/velodyne/frame_assembler.hpp"

#include <cmath>

namespace pnlidar::velodyne {

namespace {
constexpr std::uint32_t kHourUs = 3600u * 1000000u;
}

void Frame::clear() {
  points.clear();
  kinds.clear();
  stamp = 0;
  first_packet = last_packet = 0;
  packets = 0;
  starts_at_cut = ends_at_cut = false;
}

WrapDetector::WrapDetector(double cut_angle_deg) {
  double c = std::fmod(cut_angle_deg, 360.0);
  if (c < 0) c += 360.0;
  cut_ = int(std::lround(c * 100.0)) % kAzimuthUnits;
}

FrameAssembler::FrameAssembler(PacketDecoder decoder, double cut_angle_deg)
    : decoder_(std::move(decoder)), wrap_(cut_angle_deg) {}

void FrameAssembler::reset() {
  current_.clear();
  in_frame_ = false;
  wrap_.reset();
  while (!done_.empty()) {
    spare_.push_back(std::move(done_.front()));
    done_.pop_front();
  }
}

void FrameAssembler::start_frame(const PacketView& p, int block, double capture_time_s,
                                 std::uint64_t index, bool at_cut) {
  current_.clear();
  current_.stamp = capture_time_s;
  current_.first_packet = index;
  current_.starts_at_cut = at_cut;
  frame_start_toh_us_ = p.timestamp_us();
  frame_start_offset_us_ = decoder_.block_time_us(p, block);
  in_frame_ = true;
}

void FrameAssembler::complete_frame(bool at_cut) {
  current_.ends_at_cut = at_cut;
  done_.push_back(std::move(current_));
  if (!spare_.empty()) {
    current_ = std::move(spare_.back());
    spare_.pop_back();
  } else {
    current_ = Frame{};
  }
  current_.clear();
  in_frame_ = false;
}

void FrameAssembler::add(const PacketView& p, double capture_time_s, std::uint64_t packet_index) {
  PacketDecoder::BlockGaps gaps;
  decoder_.block_gaps(p, gaps);
  // Microseconds from the frame's first firing to this packet's, across the top of the hour.
  auto since_frame_start = [&] {
    const std::uint64_t hour = kHourUs;
    const std::uint64_t d = (p.timestamp_us() % hour + hour - frame_start_toh_us_ % hour) % hour;
    return float(d) - frame_start_offset_us_;
  };
  float packet_offset_us = 0;
  bool counted = false;
  for (int b = 0; b < kBlocksPerPacket; ++b) {
    const bool wraps = wrap_.wraps(p.azimuth(b));
    if (wraps && in_frame_) complete_frame(true);
    if (!in_frame_) {
      start_frame(p, b, capture_time_s, packet_index, wraps);
      counted = false;
    }
    if (!counted) {
      packet_offset_us = since_frame_start();
      current_.last_packet = packet_index;
      ++current_.packets;
      counted = true;
    }
    decoder_.for_each_return(p, gaps, b, [&](const Return& r) {
      current_.points.push_back(decoder_.to_point(r, (packet_offset_us + r.time_offset_us) * 1e-6f));
      current_.kinds.push_back(r.kind);
    });
  }
}

void FrameAssembler::finish() {
  if (in_frame_) complete_frame(false);
  wrap_.reset();
}

bool FrameAssembler::take(Frame& out) {
  if (done_.empty()) return false;
  spare_.push_back(std::move(out));
  out = std::move(done_.front());
  done_.pop_front();
  return true;
}

}  // namespace pnlidar::velodyne
