#pragma once

// Parameters of the cluster refinement (clustering.refine). Framework-free. Every length is
// in metres, in the frame of the points (the sensor frame: z up).

#include <cstddef>
#include <string>

namespace pnlidar::refine {

// What to do with floor returns that a ground filter left in a cluster.
enum class ResidueMode {
  kOff,    // leave them in the cluster
  kSplit,  // give them clusters of their own (nothing is lost; they are flat)
  kDrop,   // remove them from the output: they are ground (the default)
};

struct RefineConfig {
  // Ground residue: points less than residue_height above the cluster's lowest point with no
  // higher point of the cluster in their grid cell or within residue_radius of it (whole
  // cells: a person's feet keep the floor right under them).
  ResidueMode ground_residue = ResidueMode::kDrop;
  float residue_height = 0.08f;
  float residue_radius = 0.0f;
  // Floor spreads: a patch of such cells narrower than this (a foot in mid-stride, a far
  // person's lowest ring) stays with the body.
  float residue_min_width = 0.25f;

  // Top-down grid: square cells of cell_size, widened with range so that neighbouring
  // returns of one ring (azimuth_resolution_deg apart) always fall in touching cells.
  float cell_size = 0.08f;
  float azimuth_resolution_deg = 0.2f;

  // Split: clusters whose footprint (longest extent along its principal axis) is wider than
  // split_min_width are cut at the saddles of their top-down height map: a peak more than
  // min_prominence above the highest saddle towards a higher peak is an object of its own.
  bool split = true;
  float split_min_width = 0.8f;
  float min_prominence = 0.15f;
  // Neighbouring cells whose tops differ by more than max_step are not one surface (a
  // trolley's top beside a person's shoulders, a desk beside a chest).
  float max_step = 0.35f;
  // Body cut: a part still wider than split_min_width whose peak looks like a head
  // (head_min_height..head_max_height above the cluster's lowest point, with its surroundings
  // within body_radius at least head_drop lower on average) keeps only the cells within
  // body_radius of the head; the rest becomes objects of its own.
  float head_min_height = 0.9f;
  float head_max_height = 2.3f;
  float head_drop = 0.12f;
  float body_radius = 0.4f;
  // Parts with fewer points go back to the part they touch (arms, feet, noise).
  std::size_t min_part_points = 8;

  // Join: two clusters whose boxes are within join_gap horizontally and within the vertical
  // gap of two missing laser rings (at least join_min_vertical_gap) are one cluster if their
  // union still fits a person: at most join_max_width along x and y and join_max_height tall.
  bool join = true;
  float join_gap = 0.15f;
  float join_min_vertical_gap = 0.3f;
  float vertical_resolution_deg = 2.0f;
  float join_max_width = 0.8f;
  float join_max_height = 2.2f;

  // Output: clusters with fewer points are dropped (as the clusterers' own min_points).
  std::size_t min_points = 1;

  // The first rule the values break, as "name: reason"; empty when they are consistent.
  std::string problem() const;
};

}  // namespace pnlidar::refine
