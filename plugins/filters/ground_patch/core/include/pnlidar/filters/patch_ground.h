#pragma once

// Local-plane ground removal on a concentric zone model, in the style of Patchwork (Lim et
// al., RA-L 2021) and Patchwork++ (Lee et al., IROS 2022). Framework-free (plain C++, Eigen
// in the .cpp only).
//
// The horizontal plane around the sensor is cut into zones (range bands), each into rings
// (equal range steps) and sectors (equal azimuth steps), coarser far away. In each bin a
// plane is fitted by PCA to its lowest points and refined a few times. Planes that are
// tilted, not flat, or that do not continue the ground found further in are rejected, and
// their bins are classified against the last accepted plane nearer the sensor. The sensor
// height is not needed: the ground under the sensor is estimated every frame from the
// innermost acceptable plane of every sector (an optional hint narrows that estimate).
// See ../README.md for every rule and the failure it fixes.

#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

namespace pnlidar::seg {

struct PatchParams {
  std::array<double, 5> zone_edges{0.5, 4.0, 10.0, 25.0, 80.0};  // m, horizontal range
  std::array<int, 4> zone_rings{2, 4, 4, 4};
  std::array<int, 4> zone_sectors{16, 32, 54, 32};
  std::size_t min_points = 10;       // fewer points: the bin is not fitted
  std::size_t lpr_points = 20;       // lowest points averaged into the lowest point representative
  int iterations = 3;                // PCA refits
  double seed_threshold = 0.2;       // m: seeds are below LPR + this
  double distance_threshold = 0.125; // m: inlier gate of the fit, and the widest ground band
  double min_band = 0.03;            // m: the narrowest ground band
  double band_sigmas = 3.0;          // band = this x the plane's robust residual sigma, clamped
  double uprightness = 0.707;        // minimum n.z of a ground plane (45 deg)
  double flatness = 0.05;            // m: maximum robust residual sigma of a ground plane
  double min_spread = 0.1;           // m: a plane whose second extent is below this is a line
  double min_clearance = 0.1;        // m: a ground plane passes at least this far from the sensor
  double max_step = 0.2;             // m: highest rise from the reference ground at a bin's inner edge
  double max_slope_deg = 12.0;       // largest change of slope between planes, also over skipped bins
  double sensor_height = 0.0;        // m; 0 = unknown (estimated), > 0 = a hint
  double height_tolerance = 0.5;     // m: estimates farther than this from the hint are ignored
};

// A plane n.p + d = 0 with a unit normal pointing up (n.z > 0).
struct PatchPlane {
  double nx = 0, ny = 0, nz = 1, d = 0;
  double height_at(double x, double y) const { return -(nx * x + ny * y + d) / nz; }
  double distance(float x, float y, float z) const { return nx * x + ny * y + nz * z + d; }
};

enum class BinVerdict : std::uint8_t {
  empty,        // too few points (or no reference ground): nothing in it is ground
  own_plane,    // its plane was accepted
  line_plane,   // too narrow for its own normal: the reference's normal, its own height
  too_tilted,   // rejected by uprightness; classified against the reference
  too_rough,    // rejected by flatness
  too_high,     // rejected by elevation
  through_sensor,  // rejected: it passes within min_clearance of the sensor (a beam's cone)
  too_bent,     // rejected: its slope differs from the reference's by more than max_slope_deg
  unfit,        // fewer than 3 seeds or a degenerate fit; classified against the reference
};

struct BinResult {
  BinVerdict verdict = BinVerdict::empty;
  std::uint32_t points = 0;
  PatchPlane plane;  // the plane its points were classified against (when any)
  float band = 0;    // m above that plane still ground
};

class PatchGround {
 public:
  static constexpr std::uint8_t kNonGround = 0, kGround = 1, kDropped = 2;

  // Throws std::invalid_argument on parameters the stage's validate() would refuse.
  explicit PatchGround(PatchParams params = {});

  // Classifies `points` (any type with float x, y, z). Results stay valid until the next
  // call; buffers are kept, so a steady stream of scans allocates nothing.
  template <class P>
  void classify(std::span<const P> points);

  // Per input point: kGround, kNonGround, or kDropped (a non-finite coordinate).
  const std::vector<std::uint8_t>& labels() const { return labels_; }
  std::size_t ground_count() const { return ground_count_; }
  std::size_t dropped_count() const { return dropped_count_; }
  // False when no bin could vouch for a ground under the sensor (and no hint was given):
  // then nothing is ground.
  bool has_reference() const { return has_reference_; }
  // The ground under the sensor this frame (its height is -sensor_height at the origin).
  const PatchPlane& reference() const { return reference_; }
  double sensor_height_estimate() const { return reference_.d / reference_.nz; }
  // Bins in zone, ring, sector order.
  const std::vector<BinResult>& bins() const { return bins_; }
  std::size_t bin_index(int zone, int ring, int sector) const;
  // The bin of a point at (x, y); kNoBin outside the zones.
  std::uint32_t bin_of(float x, float y) const;
  const PatchParams& params() const { return params_; }
  static constexpr std::uint32_t kNoBin = 0xffffffffu;

 private:
  struct Fit {
    bool valid = false;
    PatchPlane plane;
    double spread = 0;  // sqrt of the middle eigenvalue, m
    double sigma = 0;   // robust residual sigma of the inliers, m
    double cx = 0, cy = 0, cz = 0;  // centroid of the inliers
  };
  struct Reference {
    PatchPlane plane;
    double r_out = 0;  // outer edge of the bin it came from (0: the ground under the sensor)
    float band = 0;    // its ground band, also used for the bins classified against it
  };

  void run();
  Fit fit_bin(std::uint32_t b);
  bool fit_plane(std::uint32_t begin, std::uint32_t end, Fit& fit, double eig[3]);
  double robust_sigma(std::uint32_t begin, std::uint32_t end, const PatchPlane& plane);
  void estimate_reference();
  void sweep();
  void decide(std::uint32_t b, Reference& ref, double r_out);
  void fall_back(std::uint32_t b, const Reference& ref, BinVerdict why);
  std::uint32_t parent_sector(int zone, int sector) const;
  void label_bin(std::uint32_t b, const PatchPlane& plane, float band);

  PatchParams params_;
  double tan_slope_ = 0, cos_slope_ = 1;
  std::array<double, 4> ring_width_{}, sector_width_{};
  std::array<float, 5> edge_{};
  std::array<float, 4> inv_ring_width_{}, inv_sector_width_{};
  std::array<std::uint32_t, 5> zone_first_bin_{};
  std::uint32_t bin_count_ = 0;
  // The points of every bin, contiguous (counting sort), as a struct of arrays.
  std::vector<std::uint32_t> bin_of_point_, bin_begin_, fill_;
  std::vector<float> x_, y_, z_, scratch_, residual_;
  std::vector<std::uint32_t> order_;
  std::vector<std::uint8_t> inlier_;
  std::vector<Fit> fits_;
  std::vector<BinResult> bins_;
  struct Candidate {
    double h, nx, ny, nz, sigma, r_in;
  };
  std::vector<Candidate> candidates_;
  std::vector<double> vote_ranges_;
  std::vector<std::uint8_t> found_, next_found_;
  std::vector<Reference> refs_, next_refs_;
  std::vector<std::uint8_t> labels_;
  std::size_t ground_count_ = 0, dropped_count_ = 0;
  bool has_reference_ = false;
  PatchPlane reference_;
  float reference_band_ = 0;
  double reference_start_ = 0;
};

// atan2 to about 1e-5 rad, several times faster than std::atan2; bin edges need no more.
inline float fast_atan2(float y, float x) {
  const float ax = std::fabs(x), ay = std::fabs(y);
  const float mx = ax > ay ? ax : ay, mn = ax > ay ? ay : ax;
  if (mx == 0.0f) return 0.0f;
  const float a = mn / mx, s = a * a;
  float r = a * (0.99997726f + s * (-0.33262347f + s * (0.19354346f + s * (-0.11643287f + s * (0.05265332f + s * -0.01172120f)))));
  if (ay > ax) r = 1.57079637f - r;
  if (x < 0) r = 3.14159274f - r;
  return y < 0 ? -r : r;
}

template <class P>
void PatchGround::classify(std::span<const P> points) {
  const std::size_t n = points.size();
  labels_.assign(n, kNonGround);
  bin_of_point_.resize(n);
  x_.resize(n);
  y_.resize(n);
  z_.resize(n);
  order_.resize(n);
  scratch_.resize(n);
  dropped_count_ = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const P& p = points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      labels_[i] = kDropped;
      bin_of_point_[i] = kNoBin;
      ++dropped_count_;
      continue;
    }
    bin_of_point_[i] = bin_of(p.x, p.y);
  }
  bin_begin_.assign(std::size_t(bin_count_) + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (bin_of_point_[i] != kNoBin) ++bin_begin_[bin_of_point_[i] + 1];
  for (std::uint32_t b = 0; b < bin_count_; ++b) bin_begin_[b + 1] += bin_begin_[b];
  fill_.assign(bin_begin_.begin(), bin_begin_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t b = bin_of_point_[i];
    if (b == kNoBin) continue;
    const std::uint32_t at = fill_[b]++;
    x_[at] = points[i].x;
    y_[at] = points[i].y;
    z_[at] = points[i].z;
    order_[at] = std::uint32_t(i);
  }
  run();
}

}  // namespace pnlidar::seg
