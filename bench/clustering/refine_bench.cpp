// clustering.refine's cost on one core, next to the adaptive clusterer's own on the same
// scans: 20 simulated VLP-16 scans of atrium_stationary spread over its first 2,500 frames,
// ground cut at z > -0.8 m (the paper's threshold, which leaves half of the floor), adaptive
// clustering (the fast core), then the refinement with its defaults and with each rule off.
// Every iteration refines the next scan, timed in thread CPU time; the counters give the
// median ms per scan.
//
//   taskset -c 1 build/bin/refine_bench

#include <benchmark/benchmark.h>

#include <algorithm>
#include <ctime>
#include <string>
#include <vector>

#include "bench_timing.h"
#include "pnlidar/clustering/cluster_refiner.h"
#include "pnlidar/clustering/clusterers.h"
#include "pnlidar/sim/simulator.hpp"

namespace {

namespace cl = pnlidar::clustering;

struct Scan {
  std::vector<float> xyz;
  cl::Clusters clusters;
  double adaptive_ms = 0;
  cl::CloudView view() const { return {xyz.data(), xyz.size() / 3, 3}; }
};

using pnlidar::bench::thread_cpu_ms;
double median(std::vector<double> v) { return pnlidar::bench::percentile(v, 0.5); }

const std::vector<Scan>& scans() {
  static std::vector<Scan> set = [] {
    pnlidar::sim::Simulator simulator(
        pnlidar::sim::load_scenario(std::string(PNLIDAR_SIM_SCENARIO_DIR) + "/atrium_stationary.yaml"), 42);
    cl::AdaptiveConfig config;
    config.rings = cl::RingLayout(2.0, 0.1, 40.0);
    config.limits = {5, 30000};
    cl::FastAdaptive adaptive;
    pnlidar::sim::Frame frame;
    std::vector<Scan> out;
    for (std::size_t k = 0; k < 20; ++k) {
      simulator.render(k * 125, frame);
      Scan s;
      for (const auto& p : frame.points)
        if (p.z >= -0.8f) s.xyz.insert(s.xyz.end(), {p.x, p.y, p.z});
      std::vector<double> ms;
      for (int r = 0; r < 5; ++r) {  // the clusterer's median over 5 runs, warm
        const double t0 = thread_cpu_ms();
        adaptive.cluster(s.view(), config, s.clusters);
        ms.push_back(thread_cpu_ms() - t0);
      }
      s.adaptive_ms = median(ms);
      out.push_back(std::move(s));
    }
    return out;
  }();
  return set;
}

void refine(benchmark::State& state, pnlidar::refine::RefineConfig config) {
  const auto& set = scans();
  pnlidar::refine::ClusterRefiner refiner(config);
  cl::Clusters out;
  for (const Scan& s : set) refiner.refine(s.view(), s.clusters, out);  // buffers grown
  std::vector<double> ms, adaptive;
  std::size_t k = 0;
  for (auto _ : state) {
    const Scan& s = set[k++ % set.size()];
    const double t0 = thread_cpu_ms();
    refiner.refine(s.view(), s.clusters, out);
    ms.push_back(thread_cpu_ms() - t0);
    adaptive.push_back(s.adaptive_ms);
    benchmark::DoNotOptimize(out.indices.data());
  }
  double points = 0;
  for (const Scan& s : set) points += double(s.xyz.size() / 3);
  state.counters["points"] = points / double(set.size());
  state.counters["refine_median_ms"] = median(ms);
  state.counters["adaptive_median_ms"] = median(adaptive);
  state.counters["refine_share_of_adaptive"] = median(ms) / median(adaptive);
}

pnlidar::refine::RefineConfig with(void (*change)(pnlidar::refine::RefineConfig&)) {
  pnlidar::refine::RefineConfig c;
  change(c);
  return c;
}

BENCHMARK_CAPTURE(refine, defaults, pnlidar::refine::RefineConfig{});
BENCHMARK_CAPTURE(refine, no_residue, with([](auto& c) { c.ground_residue = pnlidar::refine::ResidueMode::kOff; }));
BENCHMARK_CAPTURE(refine, no_split, with([](auto& c) { c.split = false; }));
BENCHMARK_CAPTURE(refine, no_join, with([](auto& c) { c.join = false; }));

}  // namespace

BENCHMARK_MAIN();
