#include "pnlidar/trackers/track_birth.h"

#include <limits>

namespace pnlidar::tracking {

Birth TrackBirth::birth_of(const Candidate& c) {
  Birth b;
  const double dt = c.last_stamp - c.first_stamp;
  const double vx = dt > 0 ? (c.last_x - c.first_x) / dt : 0.0;
  const double vy = dt > 0 ? (c.last_y - c.first_y) / dt : 0.0;
  b.x << c.last_x, vx, c.last_y, vy;
  b.cluster = c.last_cluster;
  b.hits = c.count;
  return b;
}

void TrackBirth::step(std::uint64_t frame, double stamp, std::span<const Observation> observations,
                      std::span<const int> unmatched, const ObservationModel& model, const SensorPose2& pose,
                      const BirthRules& rules, AssociationKind association, assignment::AssignmentSolver& solver,
                      std::vector<Birth>& born) {
  // Forget the candidates that went quiet for too long.
  kept_.clear();
  for (const Candidate& c : candidates_)
    if (frame - c.last_frame <= std::uint64_t(rules.max_gap)) kept_.push_back(c);
  candidates_.swap(kept_);

  const std::size_t rows = candidates_.size(), cols = unmatched.size();
  obs_cov_.resize(cols);
  for (std::size_t j = 0; j < cols; ++j) {
    const Observation& o = observations[std::size_t(unmatched[j])];
    obs_cov_[j] = model.world_covariance(o.x, o.y, pose);
  }
  cost_.assign(rows * cols, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < rows; ++i) {
    const Candidate& c = candidates_[i];
    for (std::size_t j = 0; j < cols; ++j) {
      const Observation& o = observations[std::size_t(unmatched[j])];
      const Eigen::Vector2d d(o.x - c.last_x, o.y - c.last_y);
      const Eigen::Matrix2d C = c.last_cov + obs_cov_[j];
      const double det = C.determinant();
      if (!(det > 0)) continue;
      const double d2 = d.dot(C.inverse() * d);
      if (d2 <= rules.gate) cost_[i * cols + j] = d2;
    }
  }
  associate(association, solver, cost_, rows, cols, assignment_);

  extended_.assign(cols, 0);
  const std::size_t before = candidates_.size();
  for (std::size_t i = 0; i < before; ++i) {
    const int j = assignment_[i];
    if (j < 0) continue;
    extended_[std::size_t(j)] = 1;
    Candidate& c = candidates_[i];
    const Observation& o = observations[std::size_t(unmatched[std::size_t(j)])];
    c.last_stamp = stamp;
    c.last_x = o.x;
    c.last_y = o.y;
    c.last_cov = obs_cov_[std::size_t(j)];
    c.last_frame = frame;
    c.last_cluster = o.cluster;
    ++c.count;
  }
  for (std::size_t j = 0; j < cols; ++j) {
    if (extended_[j]) continue;
    const Observation& o = observations[std::size_t(unmatched[j])];
    Candidate c;
    c.first_stamp = c.last_stamp = stamp;
    c.first_x = c.last_x = o.x;
    c.first_y = c.last_y = o.y;
    c.last_cov = obs_cov_[j];
    c.last_frame = frame;
    c.last_cluster = o.cluster;
    c.count = 1;
    candidates_.push_back(c);
  }

  // Promote the candidates that have enough observations.
  kept_.clear();
  for (const Candidate& c : candidates_) {
    if (c.count >= std::uint32_t(rules.hits)) born.push_back(birth_of(c));
    else kept_.push_back(c);
  }
  candidates_.swap(kept_);
}

}  // namespace pnlidar::tracking
