#include "pnlidar/velodyne/decoder.hpp"

#include <cmath>
#include <stdexcept>

namespace pnlidar::velodyne {

namespace {

constexpr float kRadPerDeg = 3.14159265358979f / 180.0f;
// Firing timing, VLP-16 and VLP-32C user manuals: one laser (VLP-32C: one pair of lasers)
// every 2.304 us, one firing sequence every 55.296 us.
constexpr float kLaserPeriodUs = 2.304f;
constexpr float kSequencePeriodUs = 55.296f;

}  // namespace

PacketDecoder::PacketDecoder(Calibration calibration, DecoderOptions options)
    : cal_(std::move(calibration)), opt_(options) {
  if (cal_.size() != 16 && cal_.size() != 32)
    throw std::invalid_argument("a calibration of 16 (VLP-16) or 32 (VLP-32C) lasers is needed, not " +
                                std::to_string(cal_.size()));
  if (cal_.ring.size() != cal_.size()) assign_rings(cal_);
  model_ = model_of(cal_);
  trig_.reserve(cal_.size());
  for (const LaserCorrection& l : cal_.lasers) {
    const float el = float(l.elevation_deg) * kRadPerDeg, off = float(l.azimuth_offset_deg) * kRadPerDeg;
    trig_.push_back({std::cos(el), std::sin(el), std::cos(off), std::sin(off), float(l.vertical_offset_m),
                     float(l.horizontal_offset_m), float(l.distance_offset_m)});
  }
  for (int c = 0; c < kChannelsPerBlock; ++c) {
    for (int dual = 0; dual < 2; ++dual) {
      for (int b = 0; b < kBlocksPerPacket; ++b) {
        // Dual mode sends each firing twice, so a packet holds half as many firings.
        const int firing_block = dual ? b / 2 : b;
        float t;
        if (model_ == Model::Vlp16) {
          // A VLP-16 block holds two firing sequences of the 16 lasers.
          t = 2 * kSequencePeriodUs * float(firing_block) + kSequencePeriodUs * float(c / 16) +
              kLaserPeriodUs * float(c % 16);
        } else {
          // A VLP-32C block holds one sequence; lasers fire in pairs.
          t = kSequencePeriodUs * float(firing_block) + kLaserPeriodUs * float(c / 2);
        }
        time_us_[std::size_t(dual)][std::size_t(b)][std::size_t(c)] = t;
      }
    }
    if (model_ == Model::Vlp16) {
      laser_of_channel_[std::size_t(c)] = c % 16;
      // The block's azimuth gap spans both sequences.
      gap_fraction_[std::size_t(c)] =
          (kSequencePeriodUs * float(c / 16) + kLaserPeriodUs * float(c % 16)) / (2 * kSequencePeriodUs);
    } else {
      laser_of_channel_[std::size_t(c)] = c;
      gap_fraction_[std::size_t(c)] = kLaserPeriodUs * float(c / 2) / kSequencePeriodUs;
    }
  }
}

void PacketDecoder::block_gaps(const PacketView& p, BlockGaps& gaps) const {
  const int step = p.return_mode_byte() == std::uint8_t(ReturnMode::Dual) ? 2 : 1;
  // Each firing spreads over the gap to the next firing's azimuth; the last firings of a
  // packet, and any gap too wide to be one firing, reuse the previous gap (as
  // velodyne_pointcloud does). Dual pairs share their firing's gap.
  float last_good = -1;
  for (int b = 0; b < kBlocksPerPacket; b += step) {
    float gap = -1;
    if (b + step < kBlocksPerPacket) {
      gap = float((kAzimuthUnits + p.azimuth(b + step) - p.azimuth(b)) % kAzimuthUnits);
      if (gap > kMaxBlockGap) gap = -1;
    }
    if (gap < 0) gap = last_good;
    gaps[std::size_t(b)] = gap;
    if (gap >= 0) last_good = gap;
  }
  // Blocks before the first good gap (a packet with none at all has no interpolation).
  float next_good = last_good < 0 ? 0 : last_good;
  for (int b = kBlocksPerPacket - step; b >= 0; b -= step) {
    if (gaps[std::size_t(b)] < 0) gaps[std::size_t(b)] = next_good;
    else next_good = gaps[std::size_t(b)];
  }
  if (step == 2)
    for (int b = 1; b < kBlocksPerPacket; b += 2) gaps[std::size_t(b)] = gaps[std::size_t(b - 1)];
}

VelodynePoint PacketDecoder::to_point(const Return& r, float time_s) const {
  const LaserTrig& t = trig_[std::size_t(r.laser)];
  const float a = r.azimuth_deg * kRadPerDeg;
  // Beam azimuth = firing azimuth - the laser's offset, by the angle-difference identities.
  const float ca = std::cos(a), sa = std::sin(a);
  const float cos_az = ca * t.cos_off + sa * t.sin_off;
  const float sin_az = sa * t.cos_off - ca * t.sin_off;
  const float d = r.distance_m;
  const float xy = d * t.cos_el - t.vertical * t.sin_el;
  // Velodyne's azimuth runs clockwise from the front: x = xy cos(az), y = -xy sin(az).
  VelodynePoint p;
  p.x = xy * cos_az + t.horizontal * sin_az;
  p.y = -xy * sin_az + t.horizontal * cos_az;
  p.z = d * t.sin_el + t.vertical * t.cos_el;
  p.intensity = float(r.reflectivity);
  p.time = time_s;
  p.ring = cal_.ring[std::size_t(r.laser)];
  p.reserved = 0;
  return p;
}

}  // namespace pnlidar::velodyne
