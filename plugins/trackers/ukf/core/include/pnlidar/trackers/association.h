#pragma once

// Global nearest neighbour association for the tracker: the gate on the squared
// Mahalanobis distance, and the solver the configuration chooses. The solvers themselves
// (pnlidar::assignment, libs/assignment) treat a +inf cost as outside the gate.

#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

#include "pnlidar/assignment/assignment.h"
#include "pnlidar/trackers/tracking_types.h"

namespace pnlidar::tracking {

// The chi-square quantile for 2 degrees of freedom: the squared Mahalanobis distance within
// which a true observation falls with probability p (0.99 -> 9.21).
inline double chi_square_2dof_quantile(double p) { return -2.0 * std::log1p(-p); }

// Rows are tracks (or birth candidates), columns observations; fills row_to_col (-1: none)
// and returns the number of pairs.
inline std::size_t associate(AssociationKind kind, assignment::AssignmentSolver& solver, std::span<const double> cost,
                             std::size_t rows, std::size_t cols, std::vector<int>& row_to_col) {
  return kind == AssociationKind::Greedy ? solver.greedy(cost, rows, cols, row_to_col)
                                         : solver.hungarian(cost, rows, cols, row_to_col);
}

}  // namespace pnlidar::tracking
