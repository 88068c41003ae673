#pragma once

// Hand-made frames for the stage tests: a TrackList and the Detections of the same clusters.
// Row k of frame s's features is [k, 100 s + k], so a sample's row names its cluster and frame.

#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/detections.h"
#include "pnlidar/types/samples.h"
#include "pnlidar/types/tracks.h"

namespace pnlidar::trajectory_testing {

constexpr double kDt = 0.1;

struct Frame {
  std::shared_ptr<TrackList> tracks = std::make_shared<TrackList>();
  std::shared_ptr<Detections> detections = std::make_shared<Detections>();
};

// `clusters` clusters, those in `human` classified human (P = 0.9, else 0.1); no tracks yet.
inline Frame frame(std::uint64_t seq, std::size_t clusters, const std::set<std::size_t>& human = {}) {
  Frame f;
  f.tracks->header.sequence = seq;
  f.tracks->header.stamp = double(seq) * kDt;
  auto list = std::make_shared<ClusterList>();
  list->header = f.tracks->header;
  for (std::size_t k = 0; k < clusters; ++k) {
    list->indices.push_back(0);
    list->offsets.push_back(std::uint32_t(list->indices.size()));
    list->boxes.push_back({});
    list->centroids.push_back({0, 0, 0});
  }
  auto features = std::make_shared<FeatureMatrix>();
  features->header = f.tracks->header;
  features->clusters = list;
  features->signature = "test/1:a,b";
  features->dimension = 2;
  for (std::size_t k = 0; k < clusters; ++k) {
    features->values.push_back(float(k));
    features->values.push_back(float(100 * seq + k));
  }
  Detections& d = *f.detections;
  d.header = f.tracks->header;
  d.clusters = list;
  d.features = features;
  d.model_round = 0;
  d.classifier = "test";
  for (std::size_t k = 0; k < clusters; ++k) {
    d.human.push_back(human.count(k) ? 1 : 0);
    d.probability.push_back(human.count(k) ? 0.9f : 0.1f);
  }
  return f;
}

// The state of a target at (x0 + vx t, y0 + vy t) at frame `seq`, updated by `cluster`.
inline TrackState target(std::int64_t id, std::uint64_t seq, std::int32_t cluster, double vx, double vy,
                         double variance = 0.01, double x0 = 0, double y0 = 0) {
  TrackState t;
  t.id = id;
  t.now.sequence = seq;
  t.now.stamp = double(seq) * kDt;
  t.now.x = x0 + vx * t.now.stamp, t.now.y = y0 + vy * t.now.stamp;
  t.now.vx = vx, t.now.vy = vy;
  t.now.var_x = t.now.var_y = variance / 2;
  t.now.cluster = cluster;
  return t;
}

inline std::shared_ptr<const SampleBatch> feed(testing::StageHarness& h, const Frame& f, bool with_tracks = true) {
  if (with_tracks) h.push("tracks", f.tracks);
  h.push("detections", f.detections);
  h.run();
  return h.output<SampleBatch>("samples");
}

inline std::string stage(const std::string& type, const std::string& params = "", const std::string& name = "expert") {
  return "name: " + name + "\ntype: " + type + "\nparams: {" + params + "}\n";
}

// Every batch's rows, in order.
struct Collected {
  std::vector<std::shared_ptr<const SampleBatch>> batches;
  std::size_t rows() const {
    std::size_t n = 0;
    for (const auto& b : batches) n += b->rows();
    return n;
  }
  std::vector<SampleOrigin> origins() const {
    std::vector<SampleOrigin> o;
    for (const auto& b : batches) o.insert(o.end(), b->origins.begin(), b->origins.end());
    return o;
  }
};

}  // namespace pnlidar::trajectory_testing
