#include "pnlidar/filters/patch_ground.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

namespace pnlidar::seg {

namespace {

constexpr double kPi = 3.14159265358979323846;

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("patch ground: ") + what);
}

float clamp_band(double sigma, const PatchParams& p) {
  return float(std::clamp(p.band_sigmas * sigma, p.min_band, p.distance_threshold));
}

}  // namespace

PatchGround::PatchGround(PatchParams params) : params_(params) {
  const auto& e = params.zone_edges;
  require(e[0] >= 0, "zone_edges[0] must be >= 0");
  for (int z = 0; z < 4; ++z) {
    require(e[z + 1] > e[z], "zone_edges must increase");
    require(params.zone_rings[z] >= 1 && params.zone_rings[z] <= 1000, "zone_rings must be in [1, 1000]");
    require(params.zone_sectors[z] >= 1 && params.zone_sectors[z] <= 3600, "zone_sectors must be in [1, 3600]");
  }
  require(params.min_points >= 3, "min_points must be >= 3");
  require(params.lpr_points >= 1, "lpr_points must be >= 1");
  require(params.iterations >= 1, "iterations must be >= 1");
  require(params.seed_threshold >= 0 && params.distance_threshold > 0 && params.min_band > 0 &&
              params.min_band <= params.distance_threshold,
          "thresholds must be positive, min_band <= distance_threshold");
  require(params.uprightness > 0 && params.uprightness <= 1, "uprightness must be in (0, 1]");
  require(params.sensor_height >= 0 && params.height_tolerance > 0, "sensor_height >= 0, height_tolerance > 0");
  require(params.min_clearance >= 0, "min_clearance must be >= 0");
  tan_slope_ = std::tan(params.max_slope_deg * kPi / 180.0);
  cos_slope_ = std::cos(params.max_slope_deg * kPi / 180.0);
  std::uint32_t first = 0;
  for (int z = 0; z < 4; ++z) {
    zone_first_bin_[z] = first;
    ring_width_[z] = (e[z + 1] - e[z]) / params.zone_rings[z];
    sector_width_[z] = 2 * kPi / params.zone_sectors[z];
    edge_[z] = float(e[z]);
    inv_ring_width_[z] = float(1.0 / ring_width_[z]);
    inv_sector_width_[z] = float(1.0 / sector_width_[z]);
    first += std::uint32_t(params.zone_rings[z] * params.zone_sectors[z]);
  }
  zone_first_bin_[4] = first;
  edge_[4] = float(e[4]);
  bin_count_ = first;
  bins_.resize(bin_count_);
  fits_.resize(bin_count_);
}

std::size_t PatchGround::bin_index(int zone, int ring, int sector) const {
  return zone_first_bin_[zone] + std::size_t(ring) * std::size_t(params_.zone_sectors[zone]) + std::size_t(sector);
}

std::uint32_t PatchGround::bin_of(float x, float y) const {
  const float r = std::sqrt(x * x + y * y);
  if (!(r >= edge_[0]) || !(r < edge_[4])) return kNoBin;  // the robot itself, or too far to fit
  const int z = r < edge_[1] ? 0 : r < edge_[2] ? 1 : r < edge_[3] ? 2 : 3;
  const int ring = std::min(int((r - edge_[z]) * inv_ring_width_[z]), params_.zone_rings[z] - 1);
  const float theta = fast_atan2(y, x) + float(kPi);  // [0, 2 pi]
  const int sector = std::min(int(theta * inv_sector_width_[z]), params_.zone_sectors[z] - 1);
  return zone_first_bin_[z] + std::uint32_t(ring * params_.zone_sectors[z] + sector);
}

std::uint32_t PatchGround::parent_sector(int zone, int sector) const {
  // The sector of the zone inside that contains this sector's centre direction.
  const double centre = (sector + 0.5) * sector_width_[zone];
  return std::uint32_t(std::min(int(centre / sector_width_[zone - 1]), params_.zone_sectors[zone - 1] - 1));
}

void PatchGround::run() {
  ground_count_ = 0;
  inlier_.resize(x_.size());
  residual_.resize(x_.size());
  for (std::uint32_t b = 0; b < bin_count_; ++b) {
    fits_[b] = fit_bin(b);
    bins_[b] = BinResult{};
    bins_[b].points = bin_begin_[b + 1] - bin_begin_[b];
  }
  estimate_reference();
  sweep();
}

// The least-squares plane of the inliers of [begin, end); eig gets the eigenvalues, ascending.
bool PatchGround::fit_plane(std::uint32_t begin, std::uint32_t end, Fit& fit, double eig[3]) {
  // Moments about the bin's first point, in single precision in independent lanes (so the
  // compiler vectorises them), folded into double. About that point the coordinates are
  // bounded by the bin's size, and the normal's error from rounding stays near 1e-5 rad.
  constexpr std::uint32_t L = 8;
  const float ox = x_[begin], oy = y_[begin], oz = z_[begin];
  float a[10][L] = {};
  std::uint32_t i = begin;
  for (; i + L <= end; i += L)
    for (std::uint32_t j = 0; j < L; ++j) {
      const float w = inlier_[i + j], x = x_[i + j] - ox, y = y_[i + j] - oy, z = z_[i + j] - oz;
      const float wx = w * x, wy = w * y, wz = w * z;
      a[0][j] += w, a[1][j] += wx, a[2][j] += wy, a[3][j] += wz, a[4][j] += wx * x;
      a[5][j] += wx * y, a[6][j] += wx * z, a[7][j] += wy * y, a[8][j] += wy * z, a[9][j] += wz * z;
    }
  for (; i < end; ++i) {
    const float w = inlier_[i], x = x_[i] - ox, y = y_[i] - oy, z = z_[i] - oz;
    const float wx = w * x, wy = w * y, wz = w * z;
    a[0][0] += w, a[1][0] += wx, a[2][0] += wy, a[3][0] += wz, a[4][0] += wx * x;
    a[5][0] += wx * y, a[6][0] += wx * z, a[7][0] += wy * y, a[8][0] += wy * z, a[9][0] += wz * z;
  }
  double m[10] = {};
  for (int k = 0; k < 10; ++k)
    for (std::uint32_t j = 0; j < L; ++j) m[k] += a[k][j];
  const double n = m[0], sx = m[1], sy = m[2], sz = m[3], sxx = m[4], sxy = m[5], sxz = m[6], syy = m[7], syz = m[8],
               szz = m[9];
  if (n < 3) return false;
  const double mx = sx / n, my = sy / n, mz = sz / n;
  Eigen::Matrix3d cov;
  cov << sxx / n - mx * mx, sxy / n - mx * my, sxz / n - mx * mz,  //
      sxy / n - mx * my, syy / n - my * my, syz / n - my * mz,      //
      sxz / n - mx * mz, syz / n - my * mz, szz / n - mz * mz;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
  if (solver.info() != Eigen::Success) return false;
  Eigen::Vector3d normal = solver.eigenvectors().col(0);
  if (!normal.allFinite() || normal.norm() < 0.5) return false;
  normal.normalize();
  // An eigenvector's sign is arbitrary; "below the plane is ground" needs the normal up.
  if (normal.z() < 0) normal = -normal;
  if (!(normal.z() > 1e-6)) return false;  // a vertical plane has no height to compare
  for (int k = 0; k < 3; ++k) eig[k] = solver.eigenvalues()(k);
  fit.cx = mx + ox, fit.cy = my + oy, fit.cz = mz + oz;
  fit.plane = {normal.x(), normal.y(), normal.z(), -(normal.x() * fit.cx + normal.y() * fit.cy + normal.z() * fit.cz)};
  return true;
}

// The noise of the surface about `plane`: 1.4826 x the median absolute residual of the points
// within a gate that starts at min_band and widens to band_sigmas x the last estimate (three
// rounds, capped at distance_threshold). Starting narrow keeps the object points near the
// surface (feet, the base of a wall), often as many as the surface's own, out of it.
double PatchGround::robust_sigma(std::uint32_t begin, std::uint32_t end, const PatchPlane& plane) {
  // |distance| of every point once, then the rounds only compare and select.
  const float nx = float(plane.nx), ny = float(plane.ny), nz = float(plane.nz), d = float(plane.d);
  for (std::uint32_t i = begin; i < end; ++i) residual_[i] = std::fabs(nx * x_[i] + ny * y_[i] + nz * z_[i] + d);
  float* const kept = scratch_.data();  // sized to the scan in classify()
  double sigma = params_.min_band / params_.band_sigmas;
  for (int round = 0; round < 3; ++round) {
    const float gate = clamp_band(sigma, params_);
    std::size_t count = 0;
    for (std::uint32_t i = begin; i < end; ++i) {
      kept[count] = residual_[i];
      count += residual_[i] < gate;  // branch-free: the slot is overwritten unless the point is kept
    }
    if (count == 0) return params_.distance_threshold;  // nothing near the plane
    std::nth_element(kept, kept + count / 2, kept + count);
    const double next = 1.4826 * double(kept[count / 2]);
    if (clamp_band(next, params_) == gate) return next;  // the gate no longer moves
    sigma = next;
  }
  return sigma;
}

// Seeds below the lowest point representative, then `iterations` PCA fits, each to the
// points within distance_threshold of the one before.
PatchGround::Fit PatchGround::fit_bin(std::uint32_t b) {
  Fit fit;
  const std::uint32_t begin = bin_begin_[b], end = bin_begin_[b + 1], n = end - begin;
  if (n < params_.min_points) return fit;
  float* const low = scratch_.data();  // sized to the scan in classify()
  std::copy(z_.begin() + begin, z_.begin() + end, low);
  const std::size_t k = std::min<std::size_t>(params_.lpr_points, n);
  std::nth_element(low, low + (k - 1), low + n);
  double lpr = 0;
  for (std::size_t i = 0; i < k; ++i) lpr += low[i];
  const float seed_top = float(lpr / double(k) + params_.seed_threshold);
  for (std::uint32_t i = begin; i < end; ++i) inlier_[i] = z_[i] < seed_top;
  double eig[3] = {0, 0, 0};
  for (int it = 0; it < params_.iterations; ++it) {
    if (!fit_plane(begin, end, fit, eig)) return Fit{};
    if (it + 1 == params_.iterations) break;
    // Refits take the plane's own band (its robust noise, within distance_threshold), not
    // the whole gate: low object parts inside the gate (a kerb face, feet) would tilt it.
    const float gate = clamp_band(robust_sigma(begin, end, fit.plane), params_);
    for (std::uint32_t i = begin; i < end; ++i) inlier_[i] = residual_[i] < gate;  // left by robust_sigma
  }
  fit.valid = true;
  fit.spread = std::sqrt(std::max(eig[1], 0.0));
  fit.sigma = robust_sigma(begin, end, fit.plane);
  return fit;
}

// The ground under the sensor: in every direction, the innermost plane that is upright,
// flat and two-dimensional votes with its height at the origin; the median wins, and the
// normals of the votes that agree with it are averaged.
void PatchGround::estimate_reference() {
  candidates_.clear();
  const double hint = params_.sensor_height;
  for (int z = 0; z < 4; ++z) {
    next_found_.assign(std::size_t(params_.zone_sectors[z]), 0);
    if (z > 0)
      for (int s = 0; s < params_.zone_sectors[z]; ++s) next_found_[s] = found_[parent_sector(z, s)];
    found_.swap(next_found_);
    for (int ring = 0; ring < params_.zone_rings[z]; ++ring)
      for (int s = 0; s < params_.zone_sectors[z]; ++s) {
        const Fit& f = fits_[bin_index(z, ring, s)];
        if (found_[s] || !f.valid || f.plane.nz < params_.uprightness || f.sigma > params_.flatness ||
            f.spread < params_.min_spread)
          continue;
        const double h = f.plane.d / f.plane.nz;
        if (!(h >= params_.min_clearance) || (hint > 0 && std::fabs(h - hint) > params_.height_tolerance)) continue;
        candidates_.push_back({h, f.plane.nx, f.plane.ny, f.plane.nz, f.sigma, params_.zone_edges[z] + ring * ring_width_[z]});
        found_[s] = 1;
      }
  }
  has_reference_ = !candidates_.empty() || hint > 0;
  if (candidates_.empty()) {
    reference_ = {0, 0, 1, hint};  // the hint alone, level (or nothing is ground: no hint)
    reference_band_ = float(params_.distance_threshold);
    reference_start_ = 0;
    return;
  }
  const auto mid = candidates_.begin() + std::ptrdiff_t((candidates_.size() - 1) / 2);
  std::nth_element(candidates_.begin(), mid, candidates_.end(),
                   [](const Candidate& a, const Candidate& b) { return a.h < b.h; });
  const double h = mid->h;
  double nx = 0, ny = 0, nz = 0, sigma = 0;
  vote_ranges_.clear();
  for (const Candidate& c : candidates_)
    if (std::fabs(c.h - h) <= params_.max_step) {
      nx += c.nx, ny += c.ny, nz += c.nz, sigma = std::max(sigma, c.sigma);
      vote_ranges_.push_back(c.r_in);
    }
  // Where the ground comes into view (the median voter's inner edge): the slope allowance
  // of the first bins counts from there, not from the sensor, or anything flat nearer in
  // than the first ground ring (a bench seen by a high sensor) would pass as ground.
  const auto mid_r = vote_ranges_.begin() + std::ptrdiff_t((vote_ranges_.size() - 1) / 2);
  std::nth_element(vote_ranges_.begin(), mid_r, vote_ranges_.end());
  reference_start_ = double(*mid_r);
  reference_band_ = clamp_band(sigma, params_);
  const double norm = std::sqrt(nx * nx + ny * ny + nz * nz);
  reference_ = {nx / norm, ny / norm, nz / norm, h * nz / norm};
}

// Ring by ring outward; each sector carries the last accepted plane in its direction.
void PatchGround::sweep() {
  refs_.assign(std::size_t(params_.zone_sectors[0]), Reference{reference_, reference_start_, reference_band_});
  for (int z = 0; z < 4; ++z) {
    if (z > 0) {
      next_refs_.resize(std::size_t(params_.zone_sectors[z]));
      for (int s = 0; s < params_.zone_sectors[z]; ++s) next_refs_[s] = refs_[parent_sector(z, s)];
      refs_.swap(next_refs_);
    }
    for (int ring = 0; ring < params_.zone_rings[z]; ++ring) {
      const double r_out = params_.zone_edges[z] + (ring + 1) * ring_width_[z];
      for (int s = 0; s < params_.zone_sectors[z]; ++s)
        decide(std::uint32_t(bin_index(z, ring, s)), refs_[s], r_out);
    }
  }
}

// The rejection rules (see the README for the failure each one fixes).
void PatchGround::decide(std::uint32_t b, Reference& ref, double r_out) {
  BinResult& res = bins_[b];
  const Fit& f = fits_[b];
  if (res.points == 0 || !has_reference_) return;  // verdict empty: nothing is ground
  if (!f.valid) return fall_back(b, ref, BinVerdict::unfit);
  const bool line = f.spread < params_.min_spread;
  PatchPlane plane = f.plane;
  double sigma = f.sigma;
  if (line) {
    // A strip (one scan ring) fixes no normal: keep the reference's and take the strip's height.
    plane = ref.plane;
    plane.d = -(plane.nx * f.cx + plane.ny * f.cy + plane.nz * f.cz);
    sigma = robust_sigma(bin_begin_[b], bin_begin_[b + 1], plane);
  } else if (plane.nz < params_.uprightness) {
    return fall_back(b, ref, BinVerdict::too_tilted);
  } else if (std::fabs(plane.d) < params_.min_clearance) {
    // One beam's hits on objects at different ranges lie on that beam's cone, which looks
    // like a gently sloping plane through the sensor: ground never passes through it.
    return fall_back(b, ref, BinVerdict::through_sensor);
  } else if (plane.nx * ref.plane.nx + plane.ny * ref.plane.ny + plane.nz * ref.plane.nz < cos_slope_) {
    return fall_back(b, ref, BinVerdict::too_bent);
  }
  if (sigma > params_.flatness) return fall_back(b, ref, BinVerdict::too_rough);
  // Elevation, at the centroid of the plane's inliers: at most max_step above the reference
  // ground, plus the rise max_slope allows from where that ground was seen. A strip, weaker
  // evidence, gets half the step and no slope.
  const double gap = std::max(0.0, std::hypot(f.cx, f.cy) - ref.r_out);
  const double rise = plane.height_at(f.cx, f.cy) - ref.plane.height_at(f.cx, f.cy);
  const double allowed = line ? 0.5 * params_.max_step : params_.max_step + tan_slope_ * gap;
  if (rise > allowed) return fall_back(b, ref, BinVerdict::too_high);
  res.verdict = line ? BinVerdict::line_plane : BinVerdict::own_plane;
  res.plane = plane;
  res.band = clamp_band(sigma, params_);
  label_bin(b, plane, res.band);
  ref = {plane, r_out, res.band};
}

void PatchGround::fall_back(std::uint32_t b, const Reference& ref, BinVerdict why) {
  BinResult& res = bins_[b];
  res.verdict = why;
  res.plane = ref.plane;
  res.band = ref.band;
  label_bin(b, ref.plane, res.band);
}

// Ground: below the plane, or less than `band` above it.
void PatchGround::label_bin(std::uint32_t b, const PatchPlane& plane, float band) {
  for (std::uint32_t i = bin_begin_[b]; i < bin_begin_[b + 1]; ++i)
    if (plane.distance(x_[i], y_[i], z_[i]) < band) {
      labels_[order_[i]] = kGround;
      ++ground_count_;
    }
}

}  // namespace pnlidar::seg
