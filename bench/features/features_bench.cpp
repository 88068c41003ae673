// Cluster feature extraction on one core, per scan: the paper's set (f1-f4, f8-f10, 71
// values) and every feature (f1-f10, 223 values), on the clusters of 20 simulated VLP-16
// scans of the stationary atrium (frames 0, 150, ..., 2850). Each scan: floor removed at
// z > -0.8 m (the authors' threshold, sensor 0.8 m up), clustered by clustering.adaptive's
// fast core (paper parameters), then either every cluster or only those passing the human
// size filter (eq. 3: x, y extents in [0.2, 1] m, height in [0.2, 2] m), which is what the
// paper's classifier sees.
//
// Core/ benchmarks call pnlidar::features::compute for every cluster of a scan; Stage/
// runs features.cluster through StageHarness (the output FeatureMatrix and framework
// overhead included). Timing is this thread's CPU time per scan; counters give the median
// ms per scan, the median us per cluster, the clusters per scan and the points per cluster.
//
//   taskset -c 1 build/bin/features_bench --benchmark_min_time=0.5

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstring>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "pnlidar/clustering/clusterers.h"
#include "pnlidar/features/cluster_features.h"
#include "pnlidar/sim/simulator.hpp"
#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/clusters.h"
#include "pnlidar/types/features.h"

namespace {

namespace cl = pnlidar::clustering;
namespace ft = pnlidar::features;

struct Scan {
  std::shared_ptr<pnlidar::PointCloud> cloud;       // floor removed
  std::shared_ptr<pnlidar::ClusterList> every, human_size;
};

bool human_sized(const pnlidar::Box3& b) {
  const float w = b.max[0] - b.min[0], d = b.max[1] - b.min[1], h = b.max[2] - b.min[2];
  return w >= 0.2f && w <= 1.0f && d >= 0.2f && d <= 1.0f && h >= 0.2f && h <= 2.0f && b.min[2] <= 2.0f;
}

const std::vector<Scan>& scans() {
  static const std::vector<Scan> all = [] {
    pnlidar::sim::Simulator simulator(
        pnlidar::sim::load_scenario(std::string(PNLIDAR_SIM_SCENARIO_DIR) + "/atrium_stationary.yaml"), 1);
    pnlidar::sim::Frame frame;
    cl::FastAdaptive clusterer;
    cl::Clusters clusters;
    std::vector<Scan> out;
    for (std::size_t k = 0; k < 20; ++k) {
      simulator.render(k * 150, frame);
      Scan s;
      s.cloud = std::make_shared<pnlidar::PointCloud>();
      s.cloud->header.sequence = frame.sequence;
      s.cloud->header.sensor = "vlp16";
      for (const auto& p : frame.points) {
        if (p.z <= -0.8f) continue;
        pnlidar::Point q;
        std::memcpy(&q, &p, sizeof q);
        s.cloud->points.push_back(q);
      }
      clusterer.cluster({&s.cloud->points.data()->x, s.cloud->points.size(), sizeof(pnlidar::Point) / sizeof(float)},
                        cl::AdaptiveConfig{}, clusters);
      s.every = std::make_shared<pnlidar::ClusterList>();
      s.human_size = std::make_shared<pnlidar::ClusterList>();
      s.every->cloud = s.human_size->cloud = s.cloud;
      for (std::size_t c = 0; c < clusters.size(); ++c) {
        s.every->add(clusters.members(c));
        if (human_sized(s.every->boxes.back())) s.human_size->add(clusters.members(c));
      }
      out.push_back(std::move(s));
    }
    return out;
  }();
  return all;
}

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

const pnlidar::ClusterList& list_of(const Scan& s, bool human_size) { return human_size ? *s.human_size : *s.every; }

template <class F>
void timed(benchmark::State& state, bool human_size, F&& per_scan) {
  const auto& set = scans();
  double clusters = 0, points = 0;
  for (const Scan& s : set) {
    const auto& l = list_of(s, human_size);
    clusters += double(l.size());
    points += double(l.indices.size());
  }
  std::vector<double> ms;
  std::size_t k = 0;
  for (auto _ : state) {
    const Scan& s = set[k++ % set.size()];
    const double t0 = thread_cpu_ms();
    per_scan(s);
    ms.push_back(thread_cpu_ms() - t0);
  }
  const double per_scan_clusters = clusters / double(set.size());
  state.counters["median_ms"] = median(ms);
  state.counters["clusters"] = per_scan_clusters;
  state.counters["points_per_cluster"] = points / clusters;
  state.counters["us_per_cluster"] = 1e3 * median(ms) / per_scan_clusters;
}

void core(benchmark::State& state, const ft::FeatureSet& set, bool human_size) {
  ft::FeatureScratch scratch;
  std::vector<float> values;
  timed(state, human_size, [&](const Scan& s) {
    const auto& l = list_of(s, human_size);
    values.resize(l.size() * set.dimension());
    const auto view = ft::view_of(std::span<const pnlidar::Point>(s.cloud->points));
    for (std::size_t c = 0; c < l.size(); ++c)
      ft::compute(set, view, l.points_of(c), std::span(values).subspan(c * set.dimension(), set.dimension()), scratch);
    benchmark::DoNotOptimize(values.data());
  });
}

void stage(benchmark::State& state, const char* set_yaml, bool human_size) {
  pnlidar::testing::StageHarness h(std::string("type: features.cluster\nparams: {set: ") + set_yaml + "}");
  timed(state, human_size, [&](const Scan& s) {
    h.push("clusters", human_size ? s.human_size : s.every);
    h.run();
    benchmark::DoNotOptimize(h.output<pnlidar::FeatureMatrix>("features")->values.data());
  });
}

void Core_Paper_HumanSize(benchmark::State& st) { core(st, ft::FeatureSet::paper(), true); }
void Core_All_HumanSize(benchmark::State& st) { core(st, ft::FeatureSet::all(), true); }
void Core_Paper_EveryCluster(benchmark::State& st) { core(st, ft::FeatureSet::paper(), false); }
void Core_All_EveryCluster(benchmark::State& st) { core(st, ft::FeatureSet::all(), false); }
void Stage_Paper_HumanSize(benchmark::State& st) { stage(st, "[f1, f2, f3, f4, f8, f9, f10]", true); }
void Stage_Paper_EveryCluster(benchmark::State& st) { stage(st, "[f1, f2, f3, f4, f8, f9, f10]", false); }

BENCHMARK(Core_Paper_HumanSize)->Unit(benchmark::kMicrosecond);
BENCHMARK(Core_All_HumanSize)->Unit(benchmark::kMicrosecond);
BENCHMARK(Core_Paper_EveryCluster)->Unit(benchmark::kMicrosecond);
BENCHMARK(Core_All_EveryCluster)->Unit(benchmark::kMicrosecond);
BENCHMARK(Stage_Paper_HumanSize)->Unit(benchmark::kMicrosecond);
BENCHMARK(Stage_Paper_EveryCluster)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
