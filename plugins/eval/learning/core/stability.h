#pragma once

// The stability analysis of P-N learning (paper Sec. 7.2, after Kalal et al.): how the P-N
// experts' precision and recall (eq. 15) drive the classifier's false positives and false
// negatives from one training round to the next (eq. 14). Framework-free.

#include <array>
#include <cstdint>
#include <optional>

namespace pnlidar::eval {

// What one round (or several) of P-N learning produced, checked against the truth.
struct ExpertCounts {
  std::uint64_t p_true = 0, p_false = 0;  // n_t+, n_f+: positive samples truly human / not
  std::uint64_t n_true = 0, n_false = 0;  // n_t-, n_f-: negative samples truly non-human / human
  std::uint64_t alpha = 0;                // the classifier's false positives (N-expert's work)
  std::uint64_t beta = 0;                 // the classifier's false negatives (P-expert's work)
  // The numerators of the recalls: n_t+ and n_t- as printed in eq. (15), or only the true
  // samples that corrected the classifier (Kalal et al.'s reading, at most beta and alpha when
  // the samples are about the round's own frames).
  std::uint64_t p_recalled = 0, n_recalled = 0;
};

// Eq. (15), recalls from p_recalled / n_recalled. Each is NaN when its denominator is 0.
struct ExpertRates {
  double p_precision = 0, p_recall = 0, n_precision = 0, n_recall = 0;
};

ExpertRates expert_rates(const ExpertCounts& c);

// M of eq. (14), row-major, as printed:
//   [[1 - R-,             (1 - P+) / P+ * R+],
//    [(1 - P-) / P- * R-,  1 - R+           ]]
// nullopt when a rate is undefined or a precision is 0 (the entry would divide by zero).
std::optional<std::array<double, 4>> stability_matrix(const ExpertRates& r);

// The eigenvalues of a real 2x2 matrix. When they are complex they are conjugates: `lambda1`
// and `lambda2` hold their (equal) real part and `imaginary` the size of the imaginary part.
// Order: lambda1 is the one that tends to m[0] (1 - R-) as the off-diagonal product vanishes,
// so a triangular or diagonal M gives lambda1 = m[0], lambda2 = m[3], as in the paper's
// P+ = P- = 1 case. With equal diagonal entries lambda1 is the larger.
struct Eigenvalues {
  double lambda1 = 0, lambda2 = 0;
  double imaginary = 0;
  bool is_complex() const { return imaginary != 0; }
  double spectral_radius() const;                        // the larger modulus
  bool stable() const { return spectral_radius() < 1; }  // x_k -> 0 from any start
};

Eigenvalues eigenvalues_2x2(const std::array<double, 4>& m);

}  // namespace pnlidar::eval
