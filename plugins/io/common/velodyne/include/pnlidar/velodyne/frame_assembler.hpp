#pragma once

// Cuts the stream of data packets into frames, one per rotation, the way VeloView does: a
// new frame starts at the first block whose azimuth, measured from the cut angle, is smaller
// than the previous block's. Blocks are never split, so a frame may end a fraction of a
// degree past the cut.

#include <cstdint>
#include <deque>
#include <vector>

#include "pnlidar/velodyne/decoder.hpp"

namespace pnlidar::velodyne {

// The cut rule alone, for counting rotations without decoding: fed every block's azimuth in
// order, says which block starts a new rotation.
class WrapDetector {
 public:
  // A block whose azimuth, measured from the cut, is less than the previous block's by more
  // than this (hundredths of a degree) wraps; smaller steps back are jitter.
  static constexpr int kWrapThreshold = 100;

  explicit WrapDetector(double cut_angle_deg);
  bool wraps(std::uint16_t azimuth) {
    // Not reduced modulo 360: a block at exactly 36000 still ends the rotation, as in VeloView.
    const int relative = azimuth >= cut_ ? azimuth - cut_ : azimuth + kAzimuthUnits - cut_;
    const bool w = previous_ >= 0 && relative + kWrapThreshold < previous_;
    previous_ = relative;
    return w;
  }
  void reset() { previous_ = -1; }

 private:
  int cut_ = 0;
  int previous_ = -1;
};

struct Frame {
  std::vector<VelodynePoint> points;
  std::vector<ReturnKind> kinds;  // one per point
  double stamp = 0;               // capture time (s) of the packet holding the first firing
  std::uint64_t first_packet = 0; // packet indices as given to add()
  std::uint64_t last_packet = 0;
  std::uint32_t packets = 0;      // packets that contributed at least one block
  bool starts_at_cut = false;     // false: the input began inside this rotation
  bool ends_at_cut = false;       // false: the input ended inside this rotation

  bool complete() const { return starts_at_cut && ends_at_cut; }
  void clear();
};

class FrameAssembler {
 public:
  FrameAssembler(PacketDecoder decoder, double cut_angle_deg);

  // Adds one packet that passed check_packet(); completed frames are then ready to take().
  void add(const PacketView& p, double capture_time_s, std::uint64_t packet_index);
  // End of input: the frame in progress, if it holds any block, is completed as it is.
  void finish();
  bool ready() const { return !done_.empty(); }
  // Moves the oldest completed frame into `out`; its old buffers are kept for reuse.
  bool take(Frame& out);
  // Forgets everything, as at the start of the input.
  void reset();

  const PacketDecoder& decoder() const { return decoder_; }

 private:
  void start_frame(const PacketView& p, int block, double capture_time_s, std::uint64_t index,
                   bool at_cut);
  void complete_frame(bool at_cut);

  PacketDecoder decoder_;
  WrapDetector wrap_;
  Frame current_;
  bool in_frame_ = false;
  std::uint32_t frame_start_toh_us_ = 0;
  float frame_start_offset_us_ = 0;
  std::deque<Frame> done_;
  std::vector<Frame> spare_;  // recycled buffers: no allocation once they have grown
};

}  // namespace pnlidar::velodyne
