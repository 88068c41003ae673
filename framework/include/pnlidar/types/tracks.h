#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "pnlidar/payload.h"
#include "pnlidar/types/frame_header.h"

namespace pnlidar {

// One track at one frame, in the fixed world frame (odometry applied), on the floor.
struct TrackPoint {
  std::uint64_t sequence = 0;
  double stamp = 0;
  double x = 0, y = 0, vx = 0, vy = 0;
  double var_x = 0, var_y = 0, cov_xy = 0;  // position covariance
  std::int32_t cluster = -1;  // index of the cluster that updated the track this frame; -1: predicted only
};

// A track's whole life so far, as the P-N experts judge it.
struct TrackHistory {
  std::int64_t id = 0;
  std::vector<TrackPoint> points;  // oldest first; capped by the tracker's history length
};

struct TrackState {
  std::int64_t id = 0;
  TrackPoint now;
  std::uint32_t age = 0;     // frames since birth
  std::uint32_t misses = 0;  // consecutive frames without an observation
  std::uint32_t hits = 0;    // observations so far
};

// The tracker's output for one frame: the live tracks, and the full history of every track
// deleted this frame. At the end of the stream (Stage::finish) a tracker emits one more list,
// with the last frame's header, no live tracks, and in `ended` every track still alive then.
struct PNLIDAR_API TrackList : Payload {
  PNLIDAR_PAYLOAD("pnlidar.TrackList");
  nlohmann::json to_json() const override;
  FrameHeader header;
  std::vector<TrackState> tracks;
  std::vector<TrackHistory> ended;
};

}  // namespace pnlidar
