#include "still_places.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pnlidar::trajectory_experts {

namespace {

double overlap_iou(const Footprint& a, const Footprint& b) {
  const double ix = std::min(a.max_x, b.max_x) - std::max(a.min_x, b.min_x);
  const double iy = std::min(a.max_y, b.max_y) - std::max(a.min_y, b.min_y);
  if (ix <= 0 || iy <= 0) return 0;
  const double inter = ix * iy, uni = a.area() + b.area() - inter;
  return uni > 0 ? inter / uni : 0;
}

}  // namespace

bool Footprint::finite() const {
  return std::isfinite(min_x) && std::isfinite(min_y) && std::isfinite(max_x) && std::isfinite(max_y) &&
         max_x >= min_x && max_y >= min_y;
}

std::optional<std::string> PlaceRules::problem() const {
  if (!(min_still_time >= 0)) return "min_still_time must be >= 0";
  if (!(extent_margin >= 0)) return "extent_margin must be >= 0";
  if (!(match_iou > 0 && match_iou <= 1)) return "match_iou must be in (0, 1]";
  if (!(merged_area_ratio > 1)) return "merged_area_ratio must be > 1";
  if (!(forget_after > 0)) return "forget_after must be > 0";
  if (!(view_sector == 0 || (view_sector >= 10 && view_sector <= 180)))
    return "view_sector must be 0 (no sectors) or in [10, 180] degrees";
  return std::nullopt;
}

double StillPlaces::Place::median_area(std::array<double, kAreas>& scratch) const {
  const std::size_t n = std::min(area_count, kAreas);
  std::copy_n(areas.begin(), n, scratch.begin());
  std::nth_element(scratch.begin(), scratch.begin() + std::ptrdiff_t(n / 2), scratch.begin() + std::ptrdiff_t(n));
  return scratch[n / 2];
}

void StillPlaces::Views::add(const Footprint& f, double stamp) {
  if (!any) first = stamp;
  last = stamp;
  unite(f);
  widest = std::max(widest, f.width()), deepest = std::max(deepest, f.depth());
}

// Another set's views: their union joins this one's, and their single largest views count.
void StillPlaces::Views::add(const Views& v) {
  if (!v.any) return;
  first = any ? std::min(first, v.first) : v.first, last = any ? std::max(last, v.last) : v.last;
  unite(v.united);
  widest = std::max(widest, v.widest), deepest = std::max(deepest, v.deepest);
}

void StillPlaces::Views::unite(const Footprint& f) {
  if (!any) united = f, any = true;
  united.min_x = std::min(united.min_x, f.min_x), united.min_y = std::min(united.min_y, f.min_y);
  united.max_x = std::max(united.max_x, f.max_x), united.max_y = std::max(united.max_y, f.max_y);
}

bool StillPlaces::Views::within(double margin) const {
  return united.width() <= widest + margin && united.depth() <= deepest + margin;
}

void StillPlaces::Place::add(const Footprint& f, double stamp, int sector) {
  last = f;
  all.add(f, stamp);
  if (sector >= 0) by_sector[std::size_t(sector)].add(f, stamp);
  last_seen = stamp;
  areas[area_count % kAreas] = f.area();
  ++area_count;
}

// With sectors, every pair of neighbouring sectors must pass too, and the views from about
// the bearing of the latest must span the minimum time: a sensor that drives past an object
// sees each side of it only for a few seconds, which a person's step seldom falls into, so the
// place waits until the sensor sees it again from where it saw it a while ago. A sensor that
// stands sees a place from one bearing, whose views then fall in one pair: the whole place.
bool StillPlaces::Place::still(double stamp, const PlaceRules& r, std::size_t sectors, int sector) const {
  if (stamp - first_seen < r.min_still_time || !all.within(r.extent_margin)) return false;
  if (sectors == 0) return true;
  double longest = 0;
  for (std::size_t s = 0; s < sectors; ++s) {
    if (!by_sector[s].any) continue;
    Views pair = by_sector[s];
    pair.add(by_sector[(s + 1) % sectors]);
    if (!pair.within(r.extent_margin)) return false;
    if (s == std::size_t(sector) || (s + 1) % sectors == std::size_t(sector))
      longest = std::max(longest, pair.last - pair.first);
  }
  return longest >= r.min_still_time;
}

StillPlaces::StillPlaces(PlaceRules rules) : rules_(rules) {
  if (auto p = rules_.problem()) throw std::invalid_argument(*p);
  if (rules_.view_sector > 0) sectors_ = std::size_t(std::ceil(360.0 / rules_.view_sector - 1e-9));
}

int StillPlaces::sector_of(const Footprint& f, const Viewpoint& from) const {
  if (sectors_ == 0) return -1;
  const double bearing = std::atan2(0.5 * (f.min_y + f.max_y) - from.y, 0.5 * (f.min_x + f.max_x) - from.x);
  const double turns = (bearing + M_PI) / (2 * M_PI);  // [0, 1]
  return int(std::min(sectors_ - 1, std::size_t(turns * double(sectors_))));
}

void StillPlaces::reset() {
  places_.clear();
  next_id_ = 1;
  counters_ = {};
}

void StillPlaces::forget_unseen(double stamp) {
  const auto gone = std::remove_if(places_.begin(), places_.end(),
                                   [&](const Place& p) { return stamp - p.last_seen > rules_.forget_after; });
  counters_.places_forgotten += std::uint64_t(places_.end() - gone);
  places_.erase(gone, places_.end());
}

// Every overlapping pair, best first; ties go to the older place and the earlier footprint,
// so the outcome does not depend on the order of the places in memory.
void StillPlaces::match(std::span<const Footprint> footprints) {
  pairs_.clear();
  for (std::uint32_t k = 0; k < footprints.size(); ++k) {
    if (!footprints[k].finite()) continue;
    for (std::uint32_t p = 0; p < places_.size(); ++p) {
      const double iou = overlap_iou(footprints[k], places_[p].last);
      if (iou >= rules_.match_iou) pairs_.push_back({iou, k, p});
    }
  }
  std::sort(pairs_.begin(), pairs_.end(), [&](const Pair& a, const Pair& b) {
    if (a.iou != b.iou) return a.iou > b.iou;
    if (places_[a.place].id != places_[b.place].id) return places_[a.place].id < places_[b.place].id;
    return a.footprint < b.footprint;
  });
}

void StillPlaces::begin_place(const Footprint& f, double stamp, int sector, PlaceVerdict& v) {
  Place& p = places_.emplace_back();
  p.id = next_id_++;
  p.first_seen = stamp;
  p.by_sector.resize(sectors_);
  p.add(f, stamp, sector);
  ++counters_.places_begun;
  v = {p.id, p.still(stamp, rules_, sectors_, sector), 0.0};
}

void StillPlaces::observe(double stamp, const Viewpoint& from, std::span<const Footprint> footprints,
                          std::vector<PlaceVerdict>& out) {
  ++counters_.frames;
  forget_unseen(stamp);
  out.assign(footprints.size(), PlaceVerdict{});
  place_of_.assign(footprints.size(), -1);
  place_taken_.assign(places_.size(), 0);
  merged_.assign(footprints.size(), 0);
  match(footprints);
  for (const Pair& pair : pairs_) {
    if (place_of_[pair.footprint] >= 0 || merged_[pair.footprint] || place_taken_[pair.place]) continue;
    Place& p = places_[pair.place];
    if (footprints[pair.footprint].area() > rules_.merged_area_ratio * p.median_area(scratch_)) {
      merged_[pair.footprint] = 1;  // the place with a passer-by: neither joins nor spoils it
      continue;
    }
    place_taken_[pair.place] = 1;
    place_of_[pair.footprint] = std::int32_t(pair.place);
  }
  for (std::size_t k = 0; k < footprints.size(); ++k) {
    const Footprint& f = footprints[k];
    if (!f.finite()) {
      ++counters_.skipped_views;
      continue;
    }
    ++counters_.views;
    if (merged_[k]) {
      ++counters_.merged_views;
      continue;
    }
    if (place_of_[k] < 0) {
      begin_place(f, stamp, sector_of(f, from), out[k]);
      continue;
    }
    Place& p = places_[std::size_t(place_of_[k])];  // begin_place may have grown places_: index anew
    const int sector = sector_of(f, from);
    p.add(f, stamp, sector);
    out[k] = {p.id, p.still(stamp, rules_, sectors_, sector), stamp - p.first_seen};
    counters_.still_views += out[k].still;
  }
}

}  // namespace pnlidar::trajectory_experts
