#include "places_stage.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace pnlidar::plugins::trajectory {

namespace {

tx::PlaceRules place_rules_from(const Params& p) {
  tx::PlaceRules r;
  r.min_still_time = p.get<double>("min_still_time");
  r.extent_margin = p.get<double>("extent_margin");
  r.match_iou = p.get<double>("match_iou");
  r.merged_area_ratio = p.get<double>("merged_area_ratio");
  r.forget_after = p.get<double>("forget_after");
  r.view_sector = p.get<double>("view_sector");
  return r;
}

tx::Viewpoint viewpoint_of(const FloorTransform& to_world) {
  tx::Viewpoint v;
  to_world.apply(0.0, 0.0, 0.0, v.x, v.y);
  return v;
}

}  // namespace

void StillPlacesStage::declare(Contract& c) {
  const tx::PlaceRules d;
  c.doc("N-expert without tracks: clusters on a place of the floor seen unchanged for a long time become negative "
        "samples")
      .category(Category::Expert);
  c.input<Detections>("detections", "the classifier's verdicts on the frame's clusters, with their boxes and "
                                    "features; the header's sensor pose places them in the world");
  c.input<ClusterList>("places", "optional: the clusters whose footprints make the places, when they should come "
                                 "from another segmentation than the detections' (one that a moving sensor's view "
                                 "cuts the same way every time); a detection is on the place of the cluster that "
                                 "holds most of its points, and the two lists must index the same cloud")
      .optional_port();
  c.output<SampleBatch>("samples", "negatives (-1, expert \"places\"; the sample's track is its place); only "
                                   "non-empty batches");
  c.param<double>("min_still_time", d.min_still_time)
      .at_least(0)
      .unit("s")
      .doc("a place gives negatives once it has been seen for this long since it began, all of its views within "
           "its largest");
  c.param<double>("extent_margin", d.extent_margin)
      .at_least(0)
      .unit("m")
      .doc("the union of a place's views (world-frame footprints) may be at most this much wider or deeper than its "
           "widest and deepest single view; above the jitter of a still object's box edges, below a step");
  c.param<double>("match_iou", d.match_iou)
      .range(0, 1)
      .doc("a cluster continues the place whose last view it overlaps best, with at least this footprint IoU; "
           "otherwise it begins a place");
  c.param<double>("merged_area_ratio", d.merged_area_ratio)
      .above(1)
      .doc("a view whose footprint area exceeds this many times the median of the place's recent views is the "
           "place merged with a passer-by: it neither joins nor spoils the place (> 1)");
  c.param<double>("forget_after", d.forget_after)
      .above(0)
      .unit("s")
      .doc("a place unseen for this long is forgotten; one hidden for a while keeps its history");
  c.param<double>("view_sector", d.view_sector)
      .at_least(0)
      .unit("deg")
      .doc("for a sensor that moves: the views from each pair of neighbouring bearing sectors this wide must pass "
           "the extent test too, since the widest and the deepest view of a person seen from all round come from "
           "different sides and cover a step (0: no sectors, the whole-place test alone; else 10 to 180)");
  c.param<bool>("require_human", true)
      .doc("only the clusters classified human become negatives (the paper's N-expert: false positives "
           "corrected); false: every cluster of a still place");
  c.param<double>("max_probability", 1.0)
      .range(0, 1)
      .doc("agreement: a cluster the classifier gave a P(human) above this is held back (1: none)");
  c.param<double>("min_sample_interval", 1.0)
      .at_least(0)
      .unit("s")
      .doc("at least this long between two samples of one place, so that it gives different moments rather than "
           "near-copies of consecutive scans");
  c.param<bool>("every_correction", false)
      .doc("a cluster classified human at a still place (a false positive corrected) is a sample at every scan; "
           "min_sample_interval then spaces out only the clusters that are already right (false: it spaces out "
           "all of them)");
  c.param<std::int64_t>("max_place_samples", 0)
      .at_least(0)
      .doc("samples one place gives in all (0: no limit)");
}

void StillPlacesStage::validate(const Params& p, std::vector<ParamIssue>& issues) {
  if (auto problem = place_rules_from(p).problem()) issues.push_back(ParamIssue::from_named_problem(*problem));
}

void StillPlacesStage::open(StageContext& ctx, const Params& p) {
  places_.emplace(place_rules_from(p));
  require_human_ = p.get<bool>("require_human");
  max_probability_ = p.get<double>("max_probability");
  min_interval_ = p.get<double>("min_sample_interval");
  every_correction_ = p.get<bool>("every_correction");
  max_place_samples_ = std::uint64_t(p.get<std::int64_t>("max_place_samples"));
  features_ = {};
  features_.announce(ctx.input_features("detections"));
  if (features_.known()) ctx.describe_features("samples", features_.description());
  reset();
}

void StillPlacesStage::process(FrameContext& f) {
  const Detections& d = f.in<Detections>("detections");
  const std::uint64_t seq = d.header.sequence;
  const std::size_t n = d.size();
  if (!d.clusters || d.clusters->boxes.size() != n || d.human.size() != n)
    throw std::runtime_error(fmt::format("frame {}: the detections need one cluster box and one decision per "
                                         "verdict ({} verdicts)", seq, n));
  if (!d.features || d.features->rows() != n || d.features->values.size() != n * d.features->dimension)
    throw std::runtime_error(fmt::format("frame {}: the detections carry no feature row per cluster", seq));
  if (!std::isfinite(d.header.stamp))
    throw std::runtime_error(fmt::format("frame {}: the stamp is not finite", seq));
  features_.check(*d.features);
  ++frames_;
  const FloorTransform to_world = floor_transform_of(d.header);
  if (const auto places = f.in_ptr<ClusterList>("places")) {
    judge_by_places(d, *places, to_world);
  } else {
    footprints_.resize(n);
    for (std::size_t k = 0; k < n; ++k) footprints_[k] = world_footprint(d.clusters->boxes[k], to_world);
    places_->observe(d.header.stamp, viewpoint_of(to_world), footprints_, verdicts_);
  }
  SampleBatch* batch = nullptr;
  for (std::size_t k = 0; k < n; ++k) {
    if (!gives_sample(d, k, verdicts_[k])) continue;
    if (!batch) batch = &start_batch(f, d.header, features_), ++batches_;
    add_sample(*batch, d.features->row(k), -1,
               {seq, std::int32_t(k), verdicts_[k].place, "places", float(verdicts_[k].seen_for)});
    ++samples_;
  }
}

// The places follow the clusters of `places`; each detection takes the verdict of the place
// cluster that holds more than half of its points (none: not on a place).
void StillPlacesStage::judge_by_places(const Detections& d, const ClusterList& places, const FloorTransform& to_world) {
  const std::uint64_t seq = d.header.sequence;
  if (places.header.sequence != seq)
    throw std::runtime_error(fmt::format("frame {}: the places are of frame {}", seq, places.header.sequence));
  if (places.cloud != d.clusters->cloud)
    throw std::runtime_error(fmt::format("frame {}: the places and the detections index different clouds", seq));
  if (places.boxes.size() != places.size())
    throw std::runtime_error(fmt::format("frame {}: {} place clusters but {} boxes", seq, places.size(), places.boxes.size()));
  footprints_.resize(places.size());
  for (std::size_t p = 0; p < places.size(); ++p) footprints_[p] = world_footprint(places.boxes[p], to_world);
  places_->observe(d.header.stamp, viewpoint_of(to_world), footprints_, place_verdicts_);
  std::uint32_t end = 0;
  for (std::uint32_t i : places.indices) end = std::max(end, i + 1);
  if (owner_.size() < end) owner_.resize(end, -1);  // -1 between frames: only the entries set here are reset
  for (std::size_t p = 0; p < places.size(); ++p)
    for (std::uint32_t i : places.points_of(p)) owner_[i] = std::int32_t(p);
  verdicts_.assign(d.size(), tx::PlaceVerdict{});
  for (std::size_t k = 0; k < d.size(); ++k) {
    const std::int32_t p = majority_owner(d.clusters->points_of(k));
    if (p >= 0) verdicts_[k] = place_verdicts_[std::size_t(p)];
    else ++unplaced_;
  }
  for (std::uint32_t i : places.indices) owner_[i] = -1;
}

std::int32_t StillPlacesStage::majority_owner(std::span<const std::uint32_t> points) {
  owner_counts_.clear();
  for (std::uint32_t i : points) {
    const std::int32_t p = i < owner_.size() ? owner_[i] : -1;
    if (p < 0) continue;
    auto it = std::find_if(owner_counts_.begin(), owner_counts_.end(), [p](const auto& c) { return c.first == p; });
    if (it == owner_counts_.end()) owner_counts_.push_back({p, 1});
    else ++it->second;
  }
  for (const auto& [p, count] : owner_counts_)
    if (2 * count > points.size()) return p;
  return -1;
}

bool StillPlacesStage::gives_sample(const Detections& d, std::size_t k, const tx::PlaceVerdict& v) {
  if (!v.still) return false;
  if (require_human_ && !d.human[k]) return ++not_human_, false;
  if (d.probability[k] > max_probability_) return ++contradicted_, false;  // NaN (no model yet) passes
  PlaceSamples& s = given_[v.place];
  if (max_place_samples_ > 0 && s.given >= max_place_samples_) return ++capped_, false;
  const bool correction = d.human[k] != 0;
  if (!(every_correction_ && correction) && s.given > 0 && d.header.stamp - s.last_stamp < min_interval_)
    return ++spaced_out_, false;
  s.given++, s.last_stamp = d.header.stamp;
  corrections_ += correction;
  return true;
}

void StillPlacesStage::reset() {
  if (places_) places_->reset();
  given_.clear();
}

nlohmann::json StillPlacesStage::metrics() const {
  if (!places_) return nullptr;
  const tx::PlaceCounters& c = places_->counters();
  return {{"kind", "expert"},
          {"expert", "places"},
          {"frames", frames_},
          {"batches", batches_},
          {"samples", samples_},
          {"views", c.views},
          {"merged_views", c.merged_views},
          {"skipped_views", c.skipped_views},
          {"still_views", c.still_views},
          {"places_begun", c.places_begun},
          {"places_forgotten", c.places_forgotten},
          {"places_giving_samples", given_.size()},
          {"not_human", not_human_},
          {"contradicted", contradicted_},
          {"spaced_out", spaced_out_},
          {"capped", capped_},
          {"corrections", corrections_},
          {"unplaced", unplaced_}};
}

}  // namespace pnlidar::plugins::trajectory
