#!/usr/bin/env bash
# A long simulated run of the demo pipeline with online learning (issue 16): resident memory,
# open files and the sample store sampled every few seconds, and the per-frame time of the
# first ten minutes against the last ten. Defaults: one hour at 10 Hz (36,000 frames).
#   bench/long_run.sh [frames (36000)] [build dir (build)] [output dir (runs/long_run)]
# Writes <output>/samples.csv (t_s, rss_kib, open_files, samples) and prints the summary that
# goes in docs/reliability.md.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
frames=${1:-36000} build=${2:-$root/build} out=${3:-$root/runs/long_run}
rm -rf "$out" && mkdir -p "$out"
# The atrium scenario is 12,000 frames long; its people keep moving past that, so a copy
# that is as long as the run gives one continuous hour.
# Then, as in the demo, 50 held-out scans the rounds' models are scored on, after the run.
test_from=$((frames + 100))
sed "s/^frames: .*/frames: $((test_from + 1000))/" "$root/pipelines/scenarios/atrium_stationary.yaml" >"$out/atrium_long.yaml"
"$build/bin/pnlidar" run "$root/pipelines/demo.yaml" -o "$out/run" -q \
  --set "source.scenario=$out/atrium_long.yaml" --set "source.segments=[[0, $frames, 1], [$test_from, 50, 20]]" \
  --set "learning.test_sequence_range=[$test_from, -1]" --set "learner.max_rounds=1000" &
pid=$!
echo "t_s,rss_kib,open_files,samples" >"$out/samples.csv"
start=$(date +%s)
while kill -0 "$pid" 2>/dev/null; do
  rss=$(awk '/VmRSS/ {print $2}' "/proc/$pid/status" 2>/dev/null || true)
  fds=$( (ls "/proc/$pid/fd" 2>/dev/null || true) | wc -l)
  samples=$( (cat "$out"/run/samples/*.libsvm 2>/dev/null || true) | wc -l)
  [ -n "$rss" ] && echo "$(($(date +%s) - start)),$rss,$fds,$samples" >>"$out/samples.csv"
  sleep 5
done
wait "$pid"
python3 - "$out" "$frames" <<'PY'
import csv, statistics, sys
out, frames = sys.argv[1], int(sys.argv[2])
rows = [r for r in csv.DictReader(open(f"{out}/samples.csv"))]
t = [float(r["t_s"]) for r in rows]; rss = [float(r["rss_kib"]) / 1024 for r in rows]
fds = [int(r["open_files"]) for r in rows]; smp = [int(r["samples"]) for r in rows]
# Memory against the sample store: least squares of RSS on samples after the first minute.
pts = [(s, m) for tt, s, m in zip(t, smp, rss) if tt > min(60, 0.1 * t[-1])]
print(f"resident memory: {rss[0]:.0f} MiB at the start, {max(rss):.0f} MiB at most, {rss[-1]:.0f} MiB at the end "
      f"({smp[-1]} samples stored)")
if len(pts) > 2 and len({s for s, _ in pts}) > 1:
    ms, mm = statistics.mean(s for s, _ in pts), statistics.mean(m for _, m in pts)
    slope = sum((s - ms) * (m - mm) for s, m in pts) / sum((s - ms) ** 2 for s, _ in pts)
    print(f"  growth with the sample store: {1000 * slope:.2f} MiB per 1,000 samples")
print(f"open files: {min(fds)} to {max(fds)}")
times = [float(r["frame_ms"]) for r in csv.DictReader(open(f"{out}/run/frame_times.csv"))][:frames]
ten = min(6000, len(times) // 3)
print(f"frame time, median: first {ten} frames {statistics.median(times[:ten]):.2f} ms, "
      f"last {ten} {statistics.median(times[-ten:]):.2f} ms ({len(times)} frames)")
PY
