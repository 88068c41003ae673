#pragma once

// One expert's memory of the tracks: per live track id, the buffered entries; each frame, the
// tracks that got a new entry are judged and the clusters of accepted stretches come out as
// samples, each cluster at most once. Framework-free.

#include <cstddef>
#include <cstdint>
#include <map>
#include <span>
#include <variant>
#include <vector>

#include "entry_ring.h"
#include "trajectory_rules.h"

namespace pnlidar::trajectory_experts {

struct ExpertSample {
  std::int64_t track = -1;
  std::uint64_t sequence = 0;  // frame of the cluster
  std::int32_t cluster = -1;
  // s of consistent evidence behind the label (see TrajectoryExpert::evidence()).
  double evidence = 0;
};

// How a track's samples are rationed: a still track gives a near-copy of one cluster every
// scan for as long as it lasts, and one round's quota would come from one object.
struct SampleLimits {
  std::size_t max_track_samples = 0;  // samples one track id gives in all (0: no limit)
  double min_interval = 0;            // s between two samples of one track (0: none)
};

struct ExpertCounters {
  std::uint64_t tracks = 0;                 // track ids buffered
  std::uint64_t trajectories_judged = 0;    // tracks judged at least once
  std::uint64_t trajectories_accepted = 0;  // tracks accepted at least once
  std::uint64_t judgements = 0, accepted_judgements = 0;
  // Judgements that failed each test (one judgement may fail several).
  std::uint64_t failed_path = 0, failed_speed = 0, failed_variance = 0, failed_spread = 0, failed_never_human = 0;
  std::uint64_t failed_moved_since_birth = 0, failed_too_young = 0, failed_grown_since_birth = 0;
  std::uint64_t failed_escorted = 0;  // P-expert: judgements refused by escort_distance
  std::uint64_t failed_too_wide = 0;  // P-expert: judgements refused by max_median_width
  std::uint64_t spaced_out = 0;  // entries of accepted stretches skipped by min_interval
  std::uint64_t carried = 0;     // P-expert: samples of tracks no longer accepted (carry_time)
  std::uint64_t inconsistent_height = 0;  // P-expert: clusters refused by max_height_change
  std::uint64_t inconsistent_width = 0;   // P-expert: clusters refused by max_width_ratio
  // Clusters held back because the classifier contradicted the label with high confidence
  // (min_probability, max_probability); each cluster counted once.
  std::uint64_t contradicted = 0;
  std::uint64_t samples = 0;
  std::uint64_t dropped_entries = 0;  // oldest entries dropped by the max_entries cap
};

class TrajectoryExpert {
 public:
  using Rules = std::variant<PositiveRules, NegativeRules>;

  TrajectoryExpert(Rules rules, std::size_t max_entries, SampleLimits limits = {});

  // Starts a frame whose feature rows have `dimension` floats (0: no rows are kept).
  void begin_frame(std::uint32_t dimension);
  // A track the tracker reports this frame, live or (`ended`) deleted this frame. `entry` is the
  // cluster that updated it this frame, or nullptr when it only coasted; an entry not newer than
  // the track's last one is ignored. `row` has dimension() floats.
  void track(std::int64_t id, const TrackEntry* entry, std::span<const float> row, bool ended);
  // Judges every track that got an entry this frame and collects the samples; then forgets the
  // tracks that ended, and those that were not reported this frame (they vanished).
  void end_frame();

  // This frame's samples, in track id order, oldest cluster first; row k is samples()[k]'s.
  std::span<const ExpertSample> samples() const { return samples_; }
  std::span<const float> sample_row(std::size_t k) const {
    return {sample_rows_.data() + k * dimension_, dimension_};
  }
  // Whether the latest judgement of a live track accepted it (false for unknown tracks).
  bool accepted_now(std::int64_t id) const;
  // How long a track has shown what its label rests on, in s. P-expert: since the start of the
  // first window of an unbroken run of accepted judgements (a rejection starts it again).
  // N-expert: since its birth, while it passes the still-since-birth tests (still_radius,
  // still_extent_margin; 0 once it fails one). 0 for unknown tracks.
  double evidence(std::int64_t id) const;
  std::size_t live_tracks() const { return tracks_.size(); }

  const ExpertCounters& counters() const { return counters_; }
  // Forgets every track (a new sequence); counters are kept.
  void reset();

 private:
  struct Track {
    EntryRing ring;
    TrackLife life;           // since its birth, over every entry
    bool ever_human = false;  // some entry, kept or dropped, was classified human
    bool judged = false, accepted_once = false, accepted_now = false;
    bool added = false, ended = false;
    bool escorted = false;    // P-expert: found beside a taller track once (escort_distance)
    std::uint64_t seen_frame = 0;
    std::size_t samples = 0;
    double last_sample_stamp = 0;
    double accepted_since = -1;  // P-expert: stamp where the unbroken accepted run began; < 0: none
    double last_accepted = -1;   // stamp of the latest entry of the last accepted judgement; < 0: none
  };

  // Gives out entry i as a sample if its rules and the spacing let it; false when the track's cap is reached.
  bool offer(std::int64_t id, Track& t, std::size_t i);
  // P-expert, carry_time: the newest entry of a track accepted not long ago.
  void carry(std::int64_t id, Track& t);

  double evidence_of(const Track& t) const;

  void judge(std::int64_t id, Track& t);
  // P-expert: the tests on the track as a whole that an accepted walk must pass too
  // (escort_distance, max_median_width); adds their failures to v.
  void check_whole_track(std::int64_t id, Track& t, const PositiveRules& rules, Verdict& v);
  // P-expert, escort_distance: whether track `id` (whose median height is median_height_) keeps
  // beside a taller live track.
  bool escorted(std::int64_t id, const Track& t, const PositiveRules& rules) const;
  void emit(std::int64_t id, Track& t, std::size_t i);

  Rules rules_;
  std::size_t max_entries_;
  SampleLimits limits_;
  std::uint32_t dimension_ = 0;
  std::uint64_t frame_ = 0;
  std::map<std::int64_t, Track> tracks_;  // ordered: samples come out in a fixed order
  std::vector<EntryRing> spare_rings_;    // storage of forgotten tracks, for the next ones
  double median_height_ = 0;  // P-expert: of the track being judged (max_height_change, escort_distance)
  double median_width_ = 0;   // P-expert: of the track being judged (max_width_ratio, max_median_width)
  std::vector<ExpertSample> samples_;
  std::vector<float> sample_rows_;
  ExpertCounters counters_;
};

}  // namespace pnlidar::trajectory_experts
