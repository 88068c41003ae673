// Clustering speed on one core: clustering.adaptive and clustering.euclidean, fast (exact
// voxel grid) vs pcl (EuclideanClusterExtraction, the authors' pattern: sorted KdTree), on
//   - simulated atrium_stationary scans, VLP-16 (the paper's sensor) and HDL-64E, with the
//     floor removed by the authors' z threshold (z > -0.8 m, sensor 0.8 m up) and with all
//     returns;
//   - KITTI HDL-64E frames 000000..000005 (z > -1.5 m, sensor 1.73 m up, and all returns)
//     when the shared data is present.
// Each iteration clusters the next scan of its set (fast: many passes over the set; pcl: each
// scan once). Every iteration is timed in thread CPU time; the summary printed at the end
// gives the median ms per scan, points per ms and the speed-up (medians over all
// repetitions).
//
//   taskset -c 1 build/bin/clustering_bench [--benchmark_filter=...]

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "pnlidar/clustering/clusterers.h"
#include "pnlidar/clustering/pcl_clusterers.h"
#include "pnlidar/sim/simulator.hpp"

namespace {

namespace cl = pnlidar::clustering;
namespace fs = std::filesystem;

struct Scan {
  std::vector<float> xyz;  // x y z per point
  cl::CloudView view() const { return {xyz.data(), xyz.size() / 3, 3}; }
};

struct ScanSet {
  std::string name;
  std::vector<Scan> scans;
  double mean_points() const {
    double s = 0;
    for (const auto& sc : scans) s += double(sc.xyz.size() / 3);
    return scans.empty() ? 0 : s / double(scans.size());
  }
};

// Consecutive 10 Hz scans would be near duplicates: take every `step`-th frame.
ScanSet simulated(const std::string& name, const char* sensor, float z_min, std::size_t frames, std::size_t step) {
  pnlidar::sim::Scenario scenario =
      pnlidar::sim::load_scenario(std::string(PNLIDAR_SIM_SCENARIO_DIR) + "/atrium_stationary.yaml");
  scenario.sensor = pnlidar::sim::sensor_by_name(sensor);
  pnlidar::sim::Simulator simulator(std::move(scenario), 1);
  pnlidar::sim::Frame frame;
  ScanSet set{name, {}};
  for (std::size_t k = 0; k < frames; ++k) {
    simulator.render(k * step, frame);
    Scan s;
    for (const auto& p : frame.points)
      if (p.z > z_min) s.xyz.insert(s.xyz.end(), {p.x, p.y, p.z});
    set.scans.push_back(std::move(s));
  }
  return set;
}

ScanSet kitti(const std::string& name, float z_min) {
  ScanSet set{name, {}};
  const fs::path dir = fs::path(PNLIDAR_SHARED_DATA_DIR) / "kitti_object/training/velodyne";
  for (int k = 0; k <= 5; ++k) {
    char file[16];
    std::snprintf(file, sizeof file, "%06d.bin", k);
    std::ifstream in(dir / file, std::ios::binary);
    if (!in) return {name, {}};
    Scan s;
    float v[4];
    while (in.read(reinterpret_cast<char*>(v), sizeof v))
      if (std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]) && v[2] > z_min)
        s.xyz.insert(s.xyz.end(), {v[0], v[1], v[2]});
    set.scans.push_back(std::move(s));
  }
  return set;
}

const ScanSet& scan_set(const std::string& name) {
  static std::map<std::string, ScanSet> sets;
  auto it = sets.find(name);
  if (it != sets.end()) return it->second;
  ScanSet s;
  if (name == "vlp16") s = simulated(name, "vlp16", -0.8f, 20, 150);
  else if (name == "vlp16_all") s = simulated(name, "vlp16", -1e9f, 20, 150);
  else if (name == "hdl64e") s = simulated(name, "hdl64e", -0.8f, 8, 370);
  else if (name == "hdl64e_all") s = simulated(name, "hdl64e", -1e9f, 8, 370);
  else if (name == "kitti") s = kitti(name, -1.5f);
  else if (name == "kitti_all") s = kitti(name, -1e9f);
  return sets.emplace(name, std::move(s)).first->second;
}

struct Record {
  std::string set, algorithm, impl;
  double points = 0;
  std::vector<double> ms;
  std::size_t clusters = 0;
};
std::map<std::string, Record>& records() {
  static std::map<std::string, Record> r;
  return r;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The thread's CPU time: on a shared machine it leaves out the time the thread waited.
double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

using ClusterFn = std::function<void(const cl::CloudView&, cl::Clusters&)>;

void run(benchmark::State& state, const std::string& set_name, const std::string& algorithm, const std::string& impl,
         const ClusterFn& fn) {
  const ScanSet& set = scan_set(set_name);
  if (set.scans.empty()) {
    state.SkipWithError("scan set not available (shared data missing?)");
    return;
  }
  Record& rec = records()[set_name + "/" + algorithm + "/" + impl];
  rec.set = set_name;
  rec.algorithm = algorithm;
  rec.impl = impl;
  rec.points = set.mean_points();
  cl::Clusters out;
  if (rec.ms.empty()) {  // first run: warm up on every scan (buffers grown) and count clusters
    std::size_t clusters = 0;
    for (const Scan& s : set.scans) {
      fn(s.view(), out);
      clusters += out.size();
    }
    rec.clusters = clusters / set.scans.size();
  }
  std::size_t k = 0;
  for (auto _ : state) {
    const Scan& s = set.scans[k % set.scans.size()];
    const double t0 = thread_cpu_ms();
    fn(s.view(), out);
    const double t1 = thread_cpu_ms();
    benchmark::DoNotOptimize(out.indices.data());
    rec.ms.push_back(t1 - t0);
    ++k;
  }
  state.counters["points"] = rec.points;
  state.counters["clusters"] = double(rec.clusters);
  state.counters["median_ms"] = median(rec.ms);
}

cl::AdaptiveConfig adaptive_config(double theta, double max_range, bool merge) {
  cl::AdaptiveConfig c;
  c.rings = cl::RingLayout(theta, 0.1, max_range);
  c.merge_ring_borders = merge;
  return c;
}

// One benchmark per (scan set, algorithm, implementation). pcl runs a fixed number of scans
// (each takes from tens of ms to seconds).
void register_all() {
  const std::vector<std::string> sets{"vlp16", "vlp16_all", "hdl64e", "hdl64e_all", "kitti", "kitti_all"};
  struct Algo {
    std::string name;
    cl::AdaptiveConfig adaptive;  // unused for euclidean
    bool is_adaptive;
    bool hdl_only;
  };
  const std::vector<Algo> algos{
      {"adaptive", adaptive_config(2.0, 40.0, false), true, false},
      {"adaptive+merge", adaptive_config(2.0, 40.0, true), true, false},
      {"adaptive_0.4deg_80m", adaptive_config(0.4, 80.0, false), true, true},
      {"euclidean_0.5", {}, false, false},
  };
  for (const auto& set : sets) {
    const bool hdl = set.rfind("vlp16", 0) != 0;
    // pcl (tens of ms to seconds a scan) clusters every scan of the set once.
    const auto pcl_iterations = std::max<std::size_t>(1, scan_set(set).scans.size());
    for (const auto& a : algos) {
      if (a.hdl_only && !hdl) continue;
      // pcl_unsorted: EuclideanClusterExtraction's own unsorted KdTree, PCL's fastest setting
      // (same partition), as a second baseline.
      const std::vector<std::string> impls = a.name == "adaptive+merge" ? std::vector<std::string>{"fast", "pcl"}
                                                                         : std::vector<std::string>{"fast", "pcl", "pcl_unsorted"};
      for (const auto& impl : impls) {
        ClusterFn fn;
        if (a.is_adaptive) {
          const cl::AdaptiveConfig cfg = a.adaptive;
          if (impl == "fast") {
            auto c = std::make_shared<cl::FastAdaptive>();
            fn = [c, cfg](const cl::CloudView& v, cl::Clusters& o) { c->cluster(v, cfg, o); };
          } else {
            auto c = std::make_shared<cl::PclAdaptive>(impl == "pcl");
            fn = [c, cfg](const cl::CloudView& v, cl::Clusters& o) { c->cluster(v, cfg, o); };
          }
        } else {
          const cl::SizeLimits lim{5, 30000};
          if (impl == "fast") {
            auto c = std::make_shared<cl::FastEuclidean>();
            fn = [c, lim](const cl::CloudView& v, cl::Clusters& o) { c->cluster(v, 0.5, lim, o); };
          } else {
            auto c = std::make_shared<cl::PclEuclidean>(impl == "pcl");
            fn = [c, lim](const cl::CloudView& v, cl::Clusters& o) { c->cluster(v, 0.5, lim, o); };
          }
        }
        auto* b = benchmark::RegisterBenchmark(
            (set + "/" + a.name + "/" + impl).c_str(),
            [set, name = a.name, impl, fn](benchmark::State& st) { run(st, set, name, impl, fn); });
        b->Unit(benchmark::kMillisecond);
        if (impl != "fast") b->Iterations(benchmark::IterationCount(pcl_iterations));
      }
    }
  }
}

void print_summary() {
  std::printf("\n%-12s %-20s %9s %11s %11s %9s %11s %11s %9s\n", "scans", "algorithm", "points", "fast ms",
              "pcl ms", "speed-up", "fast pts/ms", "pcl_unsorted", "speed-up");
  std::map<std::pair<std::string, std::string>, std::map<std::string, const Record*>> rows;
  for (const auto& [key, r] : records()) rows[{r.set, r.algorithm}][r.impl] = &r;
  for (const auto& [k, by] : rows) {
    auto med = [&](const char* impl) {
      auto it = by.find(impl);
      return it == by.end() || it->second->ms.empty() ? 0.0 : median(it->second->ms);
    };
    const double f = med("fast"), p = med("pcl"), u = med("pcl_unsorted");
    const double pts = by.begin()->second->points;
    std::printf("%-12s %-20s %9.0f %11.3f %11.1f %8.1fx %11.0f %11.1f %8.1fx\n", k.first.c_str(), k.second.c_str(), pts,
                f, p, f > 0 && p > 0 ? p / f : 0.0, f > 0 ? pts / f : 0.0, u, f > 0 && u > 0 ? u / f : 0.0);
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  print_summary();
  return 0;
}
