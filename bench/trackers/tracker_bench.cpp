// One frame of multi-target tracking in steady state: 50 live tracks, 50 observations.
//
// Fifty people walk circles of 1.5 m radius at about 1 m/s, their centres on a 10 x 5 grid
// 5 m apart (ranges 2 to 25 m from a sensor at the origin); every scan observes each of them
// once, with 5 cm of noise, in a shuffled order. Before timing, 60 frames make every track
// (birth after 4 hits). Each iteration is one scan, the next one in time; frames are made in
// batches of 1,000 outside the timed region.
//
// "core/" times pnlidar::tracking::MultiTargetTracker::step alone, for each filter and
// association; "stage/" the trackers.ukf stage through the StageHarness (ClusterList in,
// TrackList out, framework included) with its defaults. Besides Google Benchmark's mean,
// each reports the median and 95th percentile wall time per frame (median_us, p95_us), the
// mean live tracks (live) and the share of observations that updated a track (matched).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "pnlidar/trackers/multi_target_tracker.h"
#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/clusters.h"
#include "pnlidar/types/tracks.h"

namespace {

namespace trk = pnlidar::tracking;
using Clock = std::chrono::steady_clock;

constexpr int kPeople = 50;
constexpr double kDt = 0.1;
constexpr int kBatch = 1000;
constexpr int kWarmUp = 60;

// The people's world positions, frame after frame.
class Crowd {
 public:
  Crowd() : rng_(2020) {
    std::uniform_real_distribution<double> phase(0, 2 * M_PI);
    for (int i = 0; i < kPeople; ++i) {
      centre_x_.push_back(-22.5 + 5.0 * (i % 10));
      centre_y_.push_back(-10.0 + 5.0 * (i / 10));
      phase_.push_back(phase(rng_));
      direction_.push_back(i % 2 ? 1.0 : -1.0);
    }
  }
  // Appends the next frame's observations (cluster k = the k-th after shuffling).
  void next(std::vector<trk::Observation>& out) {
    const double t = kDt * double(++frame_);
    std::normal_distribution<double> noise(0, 0.05);
    out.clear();
    for (int i = 0; i < kPeople; ++i) {
      const double a = phase_[std::size_t(i)] + direction_[std::size_t(i)] * 0.7 * t;
      out.push_back({centre_x_[std::size_t(i)] + 1.5 * std::cos(a) + noise(rng_),
                     centre_y_[std::size_t(i)] + 1.5 * std::sin(a) + noise(rng_), 0});
    }
    std::shuffle(out.begin(), out.end(), rng_);
    for (std::size_t k = 0; k < out.size(); ++k) out[k].cluster = std::int32_t(k);
  }
  std::uint64_t frame() const { return frame_; }
  double stamp() const { return kDt * double(frame_); }

 private:
  std::mt19937_64 rng_;
  std::vector<double> centre_x_, centre_y_, phase_, direction_;
  std::uint64_t frame_ = 0;
};

double percentile(std::vector<double>& v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(q * double(v.size())))];
}

void report(benchmark::State& state, std::vector<double>& us, double live, double matched, double observed) {
  state.counters["median_us"] = percentile(us, 0.5);
  state.counters["p95_us"] = percentile(us, 0.95);
  state.counters["live"] = live / double(us.size());
  state.counters["matched"] = observed > 0 ? matched / observed : 0.0;
}

void core(benchmark::State& state, trk::FilterKind filter, trk::ObservationKind observation,
          trk::AssociationKind association) {
  trk::TrackerConfig config;
  config.filter = filter;
  config.association = association;
  if (observation == trk::ObservationKind::Cartesian) config.observation = trk::ObservationModel::cartesian(0.1, 0.1);
  trk::MultiTargetTracker tracker(config);
  Crowd crowd;
  std::vector<std::vector<trk::Observation>> frames(kBatch);
  std::vector<trk::Observation> obs;
  for (int k = 0; k < kWarmUp; ++k) {
    crowd.next(obs);
    tracker.step({crowd.frame(), crowd.stamp(), {}, obs});
  }
  std::vector<double> stamps(kBatch);
  std::vector<double> us;
  us.reserve(1 << 16);
  double live = 0;
  const auto before = tracker.counters();
  std::size_t at = kBatch;
  for (auto _ : state) {
    if (at == kBatch) {
      state.PauseTiming();
      for (int k = 0; k < kBatch; ++k) {
        crowd.next(frames[std::size_t(k)]);
        stamps[std::size_t(k)] = crowd.stamp();
      }
      at = 0;
      state.ResumeTiming();
    }
    const auto t0 = Clock::now();
    const trk::StepResult& r = tracker.step({0, stamps[at], {}, frames[at]});
    benchmark::DoNotOptimize(r);
    const auto t1 = Clock::now();
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    live += double(tracker.tracks().size());
    ++at;
  }
  const auto& after = tracker.counters();
  report(state, us, live, double(after.matched - before.matched), double(after.observations - before.observations));
}

void stage(benchmark::State& state) {
  pnlidar::testing::StageHarness h("type: trackers.ukf");
  Crowd crowd;
  std::vector<trk::Observation> obs;
  // Each frame as the stage sees it: 50 one-point clusters in the sensor frame (sensor at
  // the world origin, facing +x).
  auto make_list = [&](const std::vector<trk::Observation>& o) {
    auto cloud = std::make_shared<pnlidar::PointCloud>();
    for (const auto& p : o) cloud->points.push_back({float(p.x), float(p.y), 0.0f, 10, 0, 0, 0});
    auto list = std::make_shared<pnlidar::ClusterList>();
    list->header.sequence = crowd.frame();
    list->header.stamp = crowd.stamp();
    list->header.has_pose = true;
    list->cloud = cloud;
    for (std::uint32_t k = 0; k < o.size(); ++k) list->add(std::span<const std::uint32_t>(&k, 1));
    return list;
  };
  for (int k = 0; k < kWarmUp; ++k) {
    crowd.next(obs);
    h.push("clusters", make_list(obs));
    h.run();
  }
  std::vector<std::shared_ptr<pnlidar::ClusterList>> frames(kBatch);
  std::vector<double> us;
  us.reserve(1 << 16);
  double live = 0;
  std::size_t at = kBatch;
  for (auto _ : state) {
    if (at == kBatch) {
      state.PauseTiming();
      for (int k = 0; k < kBatch; ++k) {
        crowd.next(obs);
        frames[std::size_t(k)] = make_list(obs);
      }
      at = 0;
      state.ResumeTiming();
    }
    const auto t0 = Clock::now();
    h.push("clusters", frames[at]);
    h.run();
    const auto out = h.output<pnlidar::TrackList>("tracks");
    const auto t1 = Clock::now();
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    live += double(out->tracks.size());
    frames[at].reset();
    ++at;
  }
  report(state, us, live, 0, 0);
}

using F = trk::FilterKind;
using O = trk::ObservationKind;
using A = trk::AssociationKind;

BENCHMARK_CAPTURE(core, ukf_polar_hungarian, F::Ukf, O::Polar, A::Hungarian)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(core, ukf_polar_greedy, F::Ukf, O::Polar, A::Greedy)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(core, ukf_cartesian_hungarian, F::Ukf, O::Cartesian, A::Hungarian)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(core, kalman_cartesian_hungarian, F::Kalman, O::Cartesian, A::Hungarian)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(core, kalman_cartesian_greedy, F::Kalman, O::Cartesian, A::Greedy)->Unit(benchmark::kMicrosecond);
BENCHMARK(stage)->Name("stage/ukf_polar_hungarian")->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
