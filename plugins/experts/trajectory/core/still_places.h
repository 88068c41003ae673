#pragma once

// Still places: where on the floor something has stood unchanged for a long time, judged by
// the footprints of the clusters seen there, whatever the tracker made of them. A place
// begins with a cluster that overlaps no place, and follows the clusters that overlap it
// best (a walker drags their place along, so it never stays still). It is still once it has
// been seen for `min_still_time` and the union of all its views is at most `extent_margin`
// wider or deeper than its widest and deepest single view: a still object partly hidden by
// walkers shows parts of itself, which lie inside its full view; a person who steps moves
// the view. A view much larger than the place's usual (`merged_area_ratio`) is the place
// merged with a passer-by and is not its own: it neither joins nor spoils it. A sensor that
// drives round an object sees its width from one side and its depth from another, so the
// widest and deepest views of a person come from different sides and cover a step; with
// `view_sector` the same test also holds for the views from each pair of neighbouring
// bearing sectors, which see the object alike, and the views from about the latest one's
// bearing must span `min_still_time` (for a sensor that stands, one pair of sectors holds
// every view, so this is the whole-place test again). Unlike a track,
// a place outlives occlusions: it is forgotten only when unseen for `forget_after`.
// Framework-free; world-frame footprints in, a verdict per footprint out.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace pnlidar::trajectory_experts {

struct Footprint {
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;
  double width() const { return max_x - min_x; }
  double depth() const { return max_y - min_y; }
  double area() const { return width() * depth(); }
  bool finite() const;
};

struct PlaceRules {
  double min_still_time = 60.0;    // s a place must have been seen, since it began
  double extent_margin = 0.05;     // m the union of its views may exceed its largest view by
  double match_iou = 0.3;          // footprint IoU with a place's last view that continues it
  double merged_area_ratio = 1.5;  // a view this many times the place's median area is a merge
  double forget_after = 30.0;      // s unseen after which a place is gone
  double view_sector = 0.0;        // degrees of bearing a sector of views spans; 0: no sectors

  // The first rule broken, or none.
  std::optional<std::string> problem() const;
};

// Where the sensor was, in the footprints' frame.
struct Viewpoint {
  double x = 0, y = 0;
};

struct PlaceVerdict {
  std::int64_t place = -1;  // the place the footprint continues or began; -1: a merged view
  bool still = false;
  double seen_for = 0;      // s since the place began
};

struct PlaceCounters {
  std::uint64_t frames = 0, views = 0, merged_views = 0, skipped_views = 0, places_begun = 0, places_forgotten = 0,
                still_views = 0;
};

class StillPlaces {
 public:
  explicit StillPlaces(PlaceRules rules);

  // One frame at `stamp` (s, increasing): `out[k]` is the verdict on `footprints[k]`. A
  // footprint that is not finite gets place -1 and counts as skipped. Every footprint joins
  // at most one place, and every place takes at most one footprint a frame, the best
  // overlapping pairs first.
  // `from` is the sensor's position, for `view_sector`.
  void observe(double stamp, const Viewpoint& from, std::span<const Footprint> footprints,
               std::vector<PlaceVerdict>& out);
  void observe(double stamp, std::span<const Footprint> footprints, std::vector<PlaceVerdict>& out) {
    observe(stamp, Viewpoint{}, footprints, out);
  }
  void reset();
  std::size_t places() const { return places_.size(); }
  const PlaceCounters& counters() const { return counters_; }

 private:
  static constexpr std::size_t kAreas = 32;  // views kept for the median area
  // The views of a place, together: their union and their largest single width and depth.
  struct Views {
    Footprint united;
    double widest = 0, deepest = 0, first = 0, last = 0;  // first and last: stamps of the views
    bool any = false;
    void add(const Footprint& f, double stamp);
    void add(const Views& v);
    bool within(double margin) const;
    void unite(const Footprint& f);
  };
  struct Place {
    std::int64_t id = 0;
    Footprint last;
    Views all;
    std::vector<Views> by_sector;  // one per sector with view_sector, else none
    double first_seen = 0, last_seen = 0;
    std::array<double, kAreas> areas{};
    std::size_t area_count = 0;
    double median_area(std::array<double, kAreas>& scratch) const;
    void add(const Footprint& f, double stamp, int sector);
    bool still(double stamp, const PlaceRules& r, std::size_t sectors, int sector) const;
  };
  struct Pair {
    double iou;
    std::uint32_t footprint, place;
  };
  void forget_unseen(double stamp);
  void match(std::span<const Footprint> footprints);
  void begin_place(const Footprint& f, double stamp, int sector, PlaceVerdict& v);
  int sector_of(const Footprint& f, const Viewpoint& from) const;  // -1 without sectors

  PlaceRules rules_;
  std::size_t sectors_ = 0;
  std::vector<Place> places_;
  std::int64_t next_id_ = 1;
  PlaceCounters counters_;
  // Reused between frames.
  std::vector<Pair> pairs_;
  std::vector<std::int32_t> place_of_;   // per footprint: index into places_, or -1
  std::vector<std::uint8_t> place_taken_, merged_;
  std::array<double, kAreas> scratch_{};
};

}  // namespace pnlidar::trajectory_experts
