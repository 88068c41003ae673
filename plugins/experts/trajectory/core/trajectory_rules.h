#pragma once

// The P-N experts' tests on a stretch of a track (Yan, Duckett & Bellotto 2020, eqs. 10-13).
// Framework-free.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "entry_ring.h"

namespace pnlidar::trajectory_experts {

// What eqs. 10-13 look at, over entries [first, first + entries) of a ring.
struct TrajectoryStats {
  std::size_t first = 0, entries = 0;
  double duration = 0;       // s: stamp of the last entry minus that of the first (K dt)
  double path = 0;           // m: sum of the steps r_k between consecutive entries (eq. 10)
  double max_step = 0;       // m: the largest single step r_k (eq. 13 bounds every r_k)
  double mean_speed = 0;     // m/s: mean over the entries of hypot(vx, vy) (eq. 11)
  double mean_variance = 0;  // m^2: mean over the entries of var_x + var_y (eqs. 12, 13)
  double spread = 0;         // m: the farthest entry from the entries' mean position
};

TrajectoryStats trajectory_stats(const EntryRing& ring, std::size_t first, std::size_t count);

// Why a stretch was not accepted; several may hold at once.
enum Failure : std::uint32_t {
  kTooShort = 1u << 0,     // duration (or entries) below the minimum
  kPath = 1u << 1,         // path outside its bound
  kSpeed = 1u << 2,        // mean speed outside its bounds
  kVariance = 1u << 3,     // mean variance above its bound
  kNeverHuman = 1u << 4,   // P-expert: no cluster of the track was classified human
  kSpread = 1u << 5,       // N-expert: an entry farther from the mean position than max_spread
  kMovedSinceBirth = 1u << 6,  // N-expert: the track has been farther than still_radius from where it was born
  kTooYoung = 1u << 7,     // N-expert: observed for less than still_lifetime since it was born
  kGrewSinceBirth = 1u << 8,  // N-expert: its views since birth do not fit within its largest one
  kEscorted = 1u << 9,        // P-expert: it keeps beside a taller track (escort_distance)
  kTooWide = 1u << 10,        // P-expert: its clusters' median width is above max_median_width
};

struct Verdict {
  bool judged = false;    // the window was long enough to be judged
  bool accepted = false;
  std::uint32_t failures = 0;
  TrajectoryStats stats;
};

// P-expert (eqs. 10-12): a human-like trajectory. Judged over every buffered entry of the track.
struct PositiveRules {
  double min_duration = 3.0;  // s: K dt
  double min_path = 3.0;      // m: r_min
  double min_speed = 0.3;     // m/s: v_min
  double max_speed = 1.4;     // m/s: v_max (the paper; the authors' code: 1.0)
  double max_variance = 0.1;  // m^2: sigma_max^2
  bool require_human = true;  // at least one cluster of the track classified human
  bool per_cluster_variance = true;  // a cluster above max_variance is never a sample (Fig. 7)
  // A person who walked and then stopped is still a person: for this long after a track's last
  // accepted judgement its new clusters are positives too, although the window no longer looks
  // like a walk (the still and sitting people the N-expert's eq. 13 mistakes for furniture).
  // 0: none (the paper).
  double carry_time = 0;  // s
  // A cluster whose height differs from the median of the track's buffered clusters by more than
  // this is not a sample: a part of a person (legs, a torso cut at a ring border) or a person
  // merged with what stood beside them is not what the track is. 0: no such test (the paper).
  double max_height_change = 0;  // m
  // A cluster wider than this many times the median width of the track's buffered clusters, or
  // narrower than its inverse, is not a sample: a person merged with a neighbour or with what
  // they passed, or a sliver of one. Width: the horizontal diagonal of the cluster's box.
  // 0: no such test (the paper).
  double max_width_ratio = 0;
  // Agreement: a cluster the classifier called human with a probability below this is held back,
  // not given out. The model in use contradicts the expert with high confidence there: parts of
  // people and trolleys on a walker's track, not the missed people near the boundary that the
  // corrections are for. 0: none (the paper).
  double min_probability = 0;
  // Escorted: a track that keeps within escort_distance of another track over its latest
  // min_duration, and whose median height is at least escort_height below that track's, is
  // something a person pushes, pulls or leads (a trolley, a pram, a case, a child by the hand):
  // it walks like a person without being one. Once found so, the track gives no more samples:
  // a lapse of the test (the person's track coasting) would otherwise give out its whole
  // buffered walk at once. 0: no such test (the paper).
  double escort_distance = 0;  // m
  double escort_height = 0.4;  // m
  // A track whose clusters' median width (the horizontal diagonal of the box) is above this is
  // two or three people walking as one cluster (a group side by side), not one person: a
  // person's box is about 0.4-0.8 m across whichever way they face. 0: no such test (the paper).
  double max_median_width = 0;  // m

  std::optional<std::string> problem() const;  // a broken combination, named; nullopt when fine
};

// N-expert (eq. 13): a static object. Judged over the latest entries that span min_duration
// or number min_entries, whichever is reached with fewer entries.
struct NegativeRules {
  double max_path = 0.2;       // m: r_max
  // Eq. 13 bounds every step r_k by r_max (true, the paper); the authors' code bounds the
  // sum of the steps instead (false), which grows with every jitter of the centroid.
  bool per_step = true;
  double max_speed = 0.2;      // m/s: v_max
  double max_variance = 0.02;  // m^2: sigma_max^2
  double min_duration = 3.0;   // s
  std::size_t min_entries = 31;  // the authors judge a track once it has more than 30 entries
  // The paper's premise (Sec. 5.2) made a test: a person, even one standing, is never
  // *completely* still, so over the window every position stays within max_spread of the
  // mean. 0: no such bound (eq. 13 alone).
  double max_spread = 0;
  // Still since birth: a negative only from a track observed for at least still_lifetime
  // since it was born, every position of which lay within still_radius of the first. A person
  // who walked in and stopped, or who shifts their weight now and then, never qualifies;
  // furniture does. 0: no such rule (the paper).
  double still_lifetime = 0;  // s
  double still_radius = 0.1;  // m; 0: no radius test (then still_extent_margin must be set)
  // Still since birth, judged by the views rather than the centroid: every box the track's
  // clusters had since its birth fits within its largest one, so the union of the boxes is at
  // most this much wider or deeper (world frame) than the widest and deepest single box. Walkers
  // who hide part of a still object shift its centroid, but what is left of it stays inside its
  // full view; a person who steps or shifts their weight moves the box itself, and the union
  // grows by the step. 0: no such test.
  double still_extent_margin = 0;  // m
  // Only the clusters the classifier called human become negatives (true, the paper: the
  // expert corrects false positives); false: every cluster of an accepted track, so that what
  // is already right is learnt too (diverse negatives, as the P-expert's require_human false).
  bool require_human = true;
  // Agreement: a cluster with P(human) above this is held back (the model in use is sure it is a
  // person; a still person's clusters are, furniture mistaken for one is near the boundary).
  // 1: none (the paper).
  double max_probability = 1;

  std::optional<std::string> problem() const;
};

// What a track has done since it was born, over every entry it ever had (the ring keeps only
// the latest): the N-expert's still-since-birth rule reads it.
struct TrackLife {
  double born_stamp = 0, born_x = 0, born_y = 0;
  double last_stamp = 0;
  double farthest = 0;  // m: the largest distance of an entry from the first
  bool started = false;
  // The union of the entries' footprints and the largest single one (world frame), over the
  // entries that had one; `footprints` counts them.
  std::size_t footprints = 0;
  double union_min_x = 0, union_max_x = 0, union_min_y = 0, union_max_y = 0;
  double widest = 0, deepest = 0;  // m: the largest single extent along x and along y
  void add(const TrackEntry& e);
  double observed() const { return last_stamp - born_stamp; }
  // m: how much wider or deeper the union of the footprints is than the largest single ones
  // (the larger of the two); infinite without a footprint.
  double extent_growth() const;
};

// The still-since-birth rule's failures for a track (0: it passes, or the rule is off).
std::uint32_t still_since_birth_failures(const TrackLife& life, const NegativeRules& rules);
// Whether a track's life so far is still by the rule's tests (radius and extent, each when on),
// regardless of how long it has been observed.
bool still_so_far(const TrackLife& life, const NegativeRules& rules);

// `ever_human`: some entry of the track, buffered now or dropped, was classified human.
Verdict judge_positive(const EntryRing& ring, bool ever_human, const PositiveRules& rules);
Verdict judge_negative(const EntryRing& ring, const NegativeRules& rules);

// The entries of an accepted window that the expert turns into samples (not yet emitted).
bool positive_sample(const TrackEntry& e, const PositiveRules& rules);
// The median height of the ring's clusters with a known height (0: none known).
double median_height(const EntryRing& ring);
// The same for the width (TrackEntry::width).
double median_width(const EntryRing& ring);
// max_height_change's test for entry e of a track whose median height is `median`.
bool consistent_height(const TrackEntry& e, double median, const PositiveRules& rules);
// max_width_ratio's test for entry e of a track whose median width is `median`.
bool consistent_width(const TrackEntry& e, double median, const PositiveRules& rules);
bool negative_sample(const TrackEntry& e, const NegativeRules& rules);
// Whether `track`'s entries since `since` (a stamp) keep within `distance` of `other`'s entries of
// the same frames: at least 4 of them and half are matched by a frame of `other` (a person and
// what they push are often one cluster, and then one of the two tracks coasts), and every
// matched pair is that close.
bool keeps_beside(const EntryRing& track, double since, const EntryRing& other, double distance);
// Whether the classifier's P(human) for e contradicts the expert's label beyond the rules'
// bound (min_probability, max_probability). A cluster seen without a model never is.
bool contradicted(const TrackEntry& e, const PositiveRules& rules);
bool contradicted(const TrackEntry& e, const NegativeRules& rules);

}  // namespace pnlidar::trajectory_experts
