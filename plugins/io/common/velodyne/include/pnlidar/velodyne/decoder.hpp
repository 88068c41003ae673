#pragma once

// Decodes the returns of one Velodyne data packet (VLP-16 or VLP-32C) into points in the
// sensor frame (x forward, y left, z up, metres), following the user manuals: per-laser
// firing times and azimuths interpolated between blocks.

#include <array>
#include <cstdint>
#include <vector>

#include "pnlidar/velodyne/calibration.hpp"
#include "pnlidar/velodyne/packet.hpp"

namespace pnlidar::velodyne {

// Same layout as pnlidar::Point (24 bytes, no padding), so adapters copy frames in bulk.
struct VelodynePoint {
  float x, y, z;
  float intensity;     // calibrated reflectivity, 0..255
  float time;          // seconds since the frame's first firing
  std::uint16_t ring;  // 0 = lowest beam
  std::uint16_t reserved;
};
static_assert(sizeof(VelodynePoint) == 24, "VelodynePoint must stay 24 bytes");

// Which return a point is. In dual mode the sensor sends each firing twice: the even block
// holds the last return, the odd block the strongest (the second strongest when the
// strongest is also the last).
enum class ReturnKind : std::uint8_t { Strongest, Last, DualLast, DualStrongest };

// Which returns of dual-return packets become points. `all` keeps the strongest only where
// it differs from the last, as velodyne_pointcloud and nebula do.
enum class ReturnSelection { All, Last, Strongest };

struct DecoderOptions {
  double min_range_m = 0.4;
  double max_range_m = 130.0;
  ReturnSelection returns = ReturnSelection::All;
};

// One laser return before its conversion to xyz.
struct Return {
  int block = 0;
  int channel = 0;                 // 0..31 in the block
  int laser = 0;                   // calibration index (VLP-16: channel % 16)
  std::uint16_t block_azimuth = 0; // hundredths of a degree, as in the packet
  float azimuth_deg = 0;           // the firing's azimuth, interpolated, before the laser offset
  float distance_m = 0;            // with the laser's distance offset
  std::uint8_t reflectivity = 0;
  ReturnKind kind = ReturnKind::Strongest;
  float time_offset_us = 0;        // since the first firing of the packet
};

class PacketDecoder {
 public:
  // Two blocks further apart than this are not one firing apart (a field-of-view limit, a
  // lost packet): the previous gap is used for interpolation instead. 1.5 degrees is twice
  // a VLP-16 block at 1200 rpm.
  static constexpr float kMaxBlockGap = 150.0f;

  PacketDecoder(Calibration calibration, DecoderOptions options);

  Model model() const { return model_; }
  const Calibration& calibration() const { return cal_; }
  const DecoderOptions& options() const { return opt_; }

  // Per packet: the azimuth gap (hundredths of a degree) that each block's firings spread over.
  using BlockGaps = std::array<float, kBlocksPerPacket>;
  void block_gaps(const PacketView& p, BlockGaps& gaps) const;

  // Calls f(const Return&) for every return of `block` that passes the range filter and the
  // return selection, in firing order. `p` must have passed check_packet().
  template <class F>
  void for_each_return(const PacketView& p, const BlockGaps& gaps, int block, F&& f) const;
  // All blocks of a packet.
  template <class F>
  void for_each_return(const PacketView& p, F&& f) const {
    BlockGaps gaps;
    block_gaps(p, gaps);
    for (int b = 0; b < kBlocksPerPacket; ++b) for_each_return(p, gaps, b, f);
  }

  // The firing time of `block`'s first laser since the packet's timestamp, microseconds.
  float block_time_us(const PacketView& p, int block) const {
    return time_us_[p.return_mode_byte() == std::uint8_t(ReturnMode::Dual)][block][0];
  }

  VelodynePoint to_point(const Return& r, float time_s) const;

 private:
  struct LaserTrig {
    float cos_el, sin_el, cos_off, sin_off, vertical, horizontal, distance_offset;
  };
  Calibration cal_;
  DecoderOptions opt_;
  Model model_;
  std::vector<LaserTrig> trig_;
  std::array<int, kChannelsPerBlock> laser_of_channel_{};
  std::array<float, kChannelsPerBlock> gap_fraction_{};  // of the block gap, per channel
  // [dual][block][channel]: microseconds since the packet's first firing.
  std::array<std::array<std::array<float, kChannelsPerBlock>, kBlocksPerPacket>, 2> time_us_{};
};

template <class F>
void PacketDecoder::for_each_return(const PacketView& p, const BlockGaps& gaps, int block,
                                    F&& f) const {
  const std::uint8_t mode = p.return_mode_byte();
  const bool dual = mode == std::uint8_t(ReturnMode::Dual);
  ReturnKind kind = mode == std::uint8_t(ReturnMode::Last) ? ReturnKind::Last : ReturnKind::Strongest;
  bool is_strongest_of_pair = false;
  if (dual) {
    is_strongest_of_pair = (block % 2) == 1;
    kind = is_strongest_of_pair ? ReturnKind::DualStrongest : ReturnKind::DualLast;
    if (opt_.returns == ReturnSelection::Last && is_strongest_of_pair) return;
    if (opt_.returns == ReturnSelection::Strongest && !is_strongest_of_pair) return;
  }
  const float azimuth = float(p.azimuth(block));
  const float gap = gaps[std::size_t(block)];
  const auto& times = time_us_[dual][std::size_t(block)];
  const float resolution = float(cal_.distance_resolution_m);
  Return r;
  r.block = block;
  r.block_azimuth = p.azimuth(block);
  r.kind = kind;
  for (int c = 0; c < kChannelsPerBlock; ++c) {
    const std::uint16_t raw = p.distance(block, c);
    if (raw == 0) continue;  // no return
    // In `all`, the strongest is only a new point where it differs from the last return.
    if (is_strongest_of_pair && opt_.returns == ReturnSelection::All && raw == p.distance(block - 1, c))
      continue;
    const int laser = laser_of_channel_[std::size_t(c)];
    const float distance = float(raw) * resolution + trig_[std::size_t(laser)].distance_offset;
    if (distance < opt_.min_range_m || distance > opt_.max_range_m) continue;
    r.channel = c;
    r.laser = laser;
    r.distance_m = distance;
    r.reflectivity = p.reflectivity(block, c);
    r.azimuth_deg = (azimuth + gap * gap_fraction_[std::size_t(c)]) * 0.01f;
    r.time_offset_us = times[std::size_t(c)];
    f(static_cast<const Return&>(r));
  }
}

}  // namespace pnlidar::velodyne
