// Ground removal and range-image clustering on one core: the three ground stages, the two
// clusterers, and the pairs of Table 4 (clustering.run after filters.ground_gpf,
// clustering.depth after filters.ground_angle), on simulated VLP-16 scans of the stationary
// atrium (its first 2,500 frames, as the paper's runtime test) and on the same hall seen by an
// HDL-64E.
//
// Each iteration processes one scan; the scans cycle. Besides Google Benchmark's mean, every
// benchmark reports over its iterations the median and 95th percentile wall time (median_ms,
// p95_ms), the median CPU time of the thread (cpu_median_ms), the mean number of input
// points and the median CPU nanoseconds per input point (ns_per_point). "Stage/" benchmarks run the real plugins through
// pnlidar::testing::StageHarness (output payloads, copies and framework overhead included);
// "Core/" benchmarks call the framework-free algorithms alone.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "pnlidar/filters/angle_ground.h"
#include "pnlidar/clustering/depth_clusterer.h"
#include "pnlidar/filters/ground_plane_fit.h"
#include "atrium_scans.h"
#include "bench_timing.h"
#include "pnlidar/sim/simulator.hpp"
#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/clusters.h"
#include "pnlidar/types/point_cloud.h"
#include "pnlidar/clustering/scan_line_run.h"

namespace {

using pnlidar::bench::timed;

using pnlidar::ClusterList;
using pnlidar::Point;
using pnlidar::PointCloud;
using pnlidar::testing::StageHarness;
using Clock = std::chrono::steady_clock;

struct Scans {
  std::vector<std::shared_ptr<PointCloud>> raw, after_angle, after_gpf;
};

std::shared_ptr<const PointCloud> through(StageHarness& h, const std::shared_ptr<const PointCloud>& in) {
  h.push("cloud", in);
  h.run();
  return h.output<PointCloud>("cloud");
}

// The raw scans (bench/common/atrium_scans.h), and each after the two ground stages.
const Scans& scans(const std::string& sensor) {
  static std::map<std::string, Scans> cache;
  auto it = cache.find(sensor);
  if (it != cache.end()) return it->second;
  Scans s;
  StageHarness angle("type: filters.ground_angle"), gpf("type: filters.ground_gpf");
  for (const auto& raw : pnlidar::bench::atrium_scans(sensor)) {
    s.raw.push_back(raw);
    s.after_angle.push_back(std::make_shared<PointCloud>(*through(angle, raw)));
    s.after_gpf.push_back(std::make_shared<PointCloud>(*through(gpf, raw)));
  }
  return cache.emplace(sensor, std::move(s)).first->second;
}


void stage(benchmark::State& state, const std::string& sensor, const char* type, bool on_ground_removed_by = false,
           const char* ground = nullptr) {
  const Scans& s = scans(sensor);
  const auto& input = !ground ? s.raw : std::string(ground) == "filters.ground_angle" ? s.after_angle : s.after_gpf;
  (void)on_ground_removed_by;
  StageHarness h(std::string("type: ") + type);
  const bool clusters = std::string(type).rfind("clustering.", 0) == 0;
  timed(state, input, [&](std::size_t k) {
    h.push("cloud", input[k]);
    h.run();
    if (clusters) benchmark::DoNotOptimize(h.output<ClusterList>("clusters")->size());
    else benchmark::DoNotOptimize(h.output<PointCloud>("cloud")->points.size());
  });
}

// A ground stage followed by a clusterer, on the raw scans.
void pair(benchmark::State& state, const std::string& sensor, const char* ground, const char* clusterer) {
  const Scans& s = scans(sensor);
  StageHarness g(std::string("type: ") + ground), c(std::string("type: ") + clusterer);
  timed(state, s.raw, [&](std::size_t k) {
    g.push("cloud", s.raw[k]);
    g.run();
    c.push("cloud", g.output<PointCloud>("cloud"));
    c.run();
    benchmark::DoNotOptimize(c.output<ClusterList>("clusters")->size());
  });
}

int columns(const std::string& sensor) { return pnlidar::seg::columns_for_sensor(sensor); }

void core_ground_angle(benchmark::State& state, const std::string& sensor) {
  const Scans& s = scans(sensor);
  pnlidar::seg::AngleGroundRemover g;
  timed(state, s.raw, [&](std::size_t k) {
    g.classify(std::span<const Point>(s.raw[k]->points), columns(sensor));
    benchmark::DoNotOptimize(g.ground_count());
  });
}
void core_ground_gpf(benchmark::State& state, const std::string& sensor) {
  const Scans& s = scans(sensor);
  pnlidar::seg::GroundPlaneFit g;
  timed(state, s.raw, [&](std::size_t k) {
    g.classify(std::span<const Point>(s.raw[k]->points));
    benchmark::DoNotOptimize(g.ground_count());
  });
}
void core_depth(benchmark::State& state, const std::string& sensor) {
  const Scans& s = scans(sensor);
  pnlidar::seg::DepthClusterer d;
  timed(state, s.after_angle, [&](std::size_t k) {
    d.segment(std::span<const Point>(s.after_angle[k]->points), columns(sensor));
    benchmark::DoNotOptimize(d.clusters().size());
  });
}
void core_run(benchmark::State& state, const std::string& sensor) {
  const Scans& s = scans(sensor);
  pnlidar::seg::ScanLineRun r;
  timed(state, s.after_gpf, [&](std::size_t k) {
    r.segment(std::span<const Point>(s.after_gpf[k]->points), columns(sensor));
    benchmark::DoNotOptimize(r.clusters().size());
  });
}

#define PNLIDAR_SEG_BENCH(NAME, ...)                                                              \
  BENCHMARK_CAPTURE(NAME, vlp16, std::string("vlp16") __VA_OPT__(, ) __VA_ARGS__)->Unit(benchmark::kMillisecond); \
  BENCHMARK_CAPTURE(NAME, hdl64e, std::string("hdl64e") __VA_OPT__(, ) __VA_ARGS__)->Unit(benchmark::kMillisecond)

void Stage_GroundZ(benchmark::State& st, std::string sensor) { stage(st, sensor, "filters.ground_z"); }
void Stage_GroundGpf(benchmark::State& st, std::string sensor) { stage(st, sensor, "filters.ground_gpf"); }
void Stage_GroundAngle(benchmark::State& st, std::string sensor) { stage(st, sensor, "filters.ground_angle"); }
void Stage_Depth(benchmark::State& st, std::string sensor) {
  stage(st, sensor, "clustering.depth", true, "filters.ground_angle");
}
void Stage_Run(benchmark::State& st, std::string sensor) { stage(st, sensor, "clustering.run", true, "filters.ground_gpf"); }
void Pair_AngleThenDepth(benchmark::State& st, std::string sensor) {
  pair(st, sensor, "filters.ground_angle", "clustering.depth");
}
void Pair_GpfThenRun(benchmark::State& st, std::string sensor) { pair(st, sensor, "filters.ground_gpf", "clustering.run"); }
void Core_GroundAngle(benchmark::State& st, std::string sensor) { core_ground_angle(st, sensor); }
void Core_GroundGpf(benchmark::State& st, std::string sensor) { core_ground_gpf(st, sensor); }
void Core_Depth(benchmark::State& st, std::string sensor) { core_depth(st, sensor); }
void Core_Run(benchmark::State& st, std::string sensor) { core_run(st, sensor); }

PNLIDAR_SEG_BENCH(Stage_GroundZ);
PNLIDAR_SEG_BENCH(Stage_GroundGpf);
PNLIDAR_SEG_BENCH(Stage_GroundAngle);
PNLIDAR_SEG_BENCH(Stage_Depth);
PNLIDAR_SEG_BENCH(Stage_Run);
PNLIDAR_SEG_BENCH(Pair_AngleThenDepth);
PNLIDAR_SEG_BENCH(Pair_GpfThenRun);
PNLIDAR_SEG_BENCH(Core_GroundAngle);
PNLIDAR_SEG_BENCH(Core_GroundGpf);
PNLIDAR_SEG_BENCH(Core_Depth);
PNLIDAR_SEG_BENCH(Core_Run);

}  // namespace

BENCHMARK_MAIN();
