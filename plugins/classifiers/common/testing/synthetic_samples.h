#pragma once

// Labelled feature rows made up for tests and benchmarks of the classifiers. Header-only,
// framework-free; deterministic for a given seed with one standard library.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

namespace pnlidar::classify::testing {

struct Samples {
  std::size_t dimension = 0;
  std::vector<float> values;
  std::vector<std::int8_t> labels;

  std::size_t rows() const { return labels.size(); }
  std::span<const float> row(std::size_t i) const { return {values.data() + i * dimension, dimension}; }
};

// `positives` +1 and `negatives` -1 in random order.
template <class Engine>
std::vector<std::int8_t> shuffled_labels(std::size_t positives, std::size_t negatives, Engine& rng) {
  std::vector<std::int8_t> order(positives, 1);
  order.insert(order.end(), negatives, -1);
  std::shuffle(order.begin(), order.end(), rng);
  return order;
}

// Share of rows whose P(human) > threshold agrees with their label.
inline double accuracy(std::span<const float> probability, std::span<const std::int8_t> labels,
                       float threshold = 0.5f) {
  std::size_t right = 0;
  for (std::size_t i = 0; i < labels.size(); ++i) right += (probability[i] > threshold) == (labels[i] > 0);
  return labels.empty() ? 0.0 : double(right) / double(labels.size());
}

// Two isotropic Gaussian blobs of unit spread whose centres are `separation` apart along
// the diagonal, positives first then negatives interleaved at random.
inline Samples gaussian_blobs(std::size_t positives, std::size_t negatives, std::size_t dimension, double separation,
                              std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  Samples s;
  s.dimension = dimension;
  const std::vector<std::int8_t> order = shuffled_labels(positives, negatives, rng);
  const double offset = separation / 2.0 / std::sqrt(double(dimension));
  for (std::int8_t label : order) {
    s.labels.push_back(label);
    for (std::size_t j = 0; j < dimension; ++j) s.values.push_back(float(label * offset + noise(rng)));
  }
  return s;
}

// Two concentric classes: positives inside a sphere of radius 1, negatives in a shell from
// 1.3 to 2 (not linearly separable: a linear or far too smooth model fails).
inline Samples concentric(std::size_t positives, std::size_t negatives, std::size_t dimension, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Samples s;
  s.dimension = dimension;
  const std::vector<std::int8_t> order = shuffled_labels(positives, negatives, rng);
  std::vector<double> dir(dimension);
  for (std::int8_t label : order) {
    double norm = 0;
    for (double& v : dir) norm += (v = noise(rng)) * v;
    norm = std::sqrt(norm);
    const double r = label > 0 ? std::pow(unit(rng), 1.0 / double(dimension)) : 1.3 + 0.7 * unit(rng);
    s.labels.push_back(label);
    for (double v : dir) s.values.push_back(float(r * v / norm));
  }
  return s;
}

// 71 values a row laid out and scaled like the paper's f1-f4, f8-f10 (the authors' raw
// units: point counts, squared distances, covariances about the sensor, slice extents,
// intensity counts), from a latent cluster of random range, size and reflectance. People
// and other objects overlap (half the objects are person-sized, and sparse far clusters
// are blurred), so an SVM on a thousand rows keeps several hundred support vectors.
inline Samples realistic_features(std::size_t positives, std::size_t negatives, std::uint64_t seed) {
  constexpr std::size_t kDim = 71;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Samples s;
  s.dimension = kDim;
  const std::vector<std::int8_t> order = shuffled_labels(positives, negatives, rng);
  for (std::int8_t label : order) {
    const bool human = label > 0;
    // Half the other objects are person-sized (poles with signs, bins, coats on stands).
    const bool lookalike = !human && u01(rng) < 0.5;
    const double range = 1.0 + 29.0 * u01(rng);
    const double height = human || lookalike ? 1.3 + 0.6 * u01(rng) : 0.2 + 1.8 * u01(rng);
    const double width = human || lookalike ? 0.3 + 0.4 * u01(rng) : 0.2 + 0.8 * u01(rng);
    const double depth = human || lookalike ? 0.2 + 0.3 * u01(rng) : 0.2 + 0.8 * u01(rng);
    const double points = std::max(3.0, 4000.0 * height * width / (range * range) * std::exp(0.3 * n01(rng)));
    // Few points, far away: every shape measure gets noisy.
    const double blur = 0.05 + 0.6 / std::sqrt(points);
    const double bearing = 6.283185307 * u01(rng);
    const double cx = range * std::cos(bearing), cy = range * std::sin(bearing), cz = height / 2 - 0.8;
    std::vector<double> f;
    f.reserve(kDim);
    f.push_back(std::round(points));                                              // f1
    f.push_back(std::pow(range - depth / 2, 2));                                  // f2 (squared)
    const double l1 = height * height / 12, l2 = width * width / 12, l3 = depth * depth / 12;
    for (double v : {l1 + cx * cx, cx * cy, cx * cz, l2 + cy * cy, cy * cz, l3 + cz * cz})  // f3
      f.push_back(v * (1 + blur * n01(rng)));
    for (double v : {points * (l2 + l3), 0.01 * n01(rng), 0.001 * n01(rng), points * (l1 + l3), 0.001 * n01(rng),
                     points * (l1 + l2)})                                         // f4
      f.push_back(v * (1 + blur * n01(rng)));
    const double sway = u01(rng);
    for (int i = 0; i < 10; ++i) {                                                // f8: per-slice extents
      const double z = (i + 0.5) / 10.0;
      // People: legs apart low down, shoulders widest, a small head on top; a lookalike
      // has some of that shape.
      const double person = z < 0.45 ? 0.7 : z < 0.85 ? 1.0 : 0.45;
      const double profile = human ? person : lookalike ? sway * person + (1 - sway) : 1.0;
      f.push_back(std::max(0.0, width * profile * (1 + blur * n01(rng))));
      f.push_back(std::max(0.0, depth * profile * (1 + blur * n01(rng))));
    }
    for (int i = 0; i < 10; ++i) {                                                // f10: slice centroid distance^2
      const double z = -0.8 + height * (i + 0.5) / 10.0;
      f.push_back(cx * cx + cy * cy + z * z + 0.05 * n01(rng));
    }
    const double reflect =                                                      // f9: intensity histogram
        human ? 0.35 + 0.12 * n01(rng) : lookalike ? 0.4 + 0.2 * n01(rng) : u01(rng);
    double mean = 0, var = 0;
    for (int b = 0; b < 25; ++b) {
      const double centre = (b + 0.5) / 25.0;
      const double w = std::exp(-std::pow((centre - reflect) / 0.15, 2));
      const double count = std::round(points * w / 4.0 * std::exp(0.2 * n01(rng)));
      f.push_back(count);
      mean += count * centre;
      var += count * centre * centre;
    }
    f.push_back(std::sqrt(std::max(0.0, var / points - std::pow(mean / points, 2))) * 100);
    f.push_back(mean / points * 100);
    s.labels.push_back(label);
    for (double v : f) s.values.push_back(float(v));
  }
  return s;
}

}  // namespace pnlidar::classify::testing
