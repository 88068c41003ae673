#!/usr/bin/env bash
# Live latency of pnlidar_ros: a roscore, the node on pipelines/ros/live.yaml with a model from
# pipelines/ros/train_model.yaml, and `rosbag play` of a simulated scene at 10 Hz. Prints the
# node's own message-in to markers-out latency (sinks.ros's metrics), the frame time, the
# dropped scans, and the end-to-end time the probe sees (bag publish -> markers back).
#   bench/ros_latency.sh [scenario (atrium_stationary)] [frames (600)] [build dir (build)] [more ~set]
#   [playback rate (1)]
#   e.g. bench/ros_latency.sh atrium_moving 600 build "source.pose=tf"
#        bench/ros_latency.sh atrium_stationary 600 build "" 20   # 200 Hz: scans must be dropped
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
scenario=${1:-atrium_stationary} frames=${2:-600} build=${3:-$root/build} more=${4:-} rate=${5:-1}
work="$(mktemp -d /tmp/pnlidar_ros_bench.XXXXXX)"
pids=()
cleanup() { for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null || true; done; sleep 1; rm -rf "$work"; }
trap cleanup EXIT
port=$((20000 + RANDOM % 20000))
export ROS_MASTER_URI="http://localhost:$port" ROS_HOME="$work/ros_home" ROS_IP=127.0.0.1
roscore -p "$port" >"$work/roscore.log" 2>&1 &
pids+=($!)
until rostopic list >/dev/null 2>&1; do sleep 0.2; done
"$build/bin/pnlidar" run "$root/pipelines/ros/train_model.yaml" -o "$work/model" -q >/dev/null
"$build/bin/pnlidar" simulate "$scenario" -n "$frames" -o "$work/scene.bag" -q
"$build/bin/pnlidar_ros" _pipeline:="$root/pipelines/ros/live.yaml" _output:="$work/run" \
  _model:="$work/model/models/classify/latest.json" _set:="source.end_after_silence=5${more:+; $more}" >"$work/node.log" 2>&1 &
node=$!
pids+=($node)
until rostopic list 2>/dev/null | grep -qx /pnlidar/markers; do sleep 0.2; done
"$build/bin/ros_probe" "$work" --idle 4 --timeout 600 >/dev/null 2>&1 &
probe=$!
pids+=($probe)
sleep 1
rosbag play -q -r "$rate" "$work/scene.bag"
wait "$node"
wait "$probe" || true
python3 - "$work" "$scenario" <<'PY'
import csv, json, os, statistics, sys
work, scenario = sys.argv[1], sys.argv[2]
m = json.load(open(os.path.join(work, "run", "metrics.json")))
t = json.load(open(os.path.join(work, "run", "timings.json")))
lat, src = m["publish"]["latency_ms"], m["source"]
print(f"{scenario}: {src['messages']} scans in, {src['scans']} processed, {src['dropped_behind']} dropped behind, "
      f"{src['dropped_no_pose']} without a pose")
print(f"message-in -> markers-out (node): median {lat['median']:.2f} ms, p95 {lat['p95']:.2f} ms, max {lat['max']:.2f} ms")
f = t["frame"]
print(f"frame time (includes waiting for the scan): median {f['median_ms']:.2f} ms")
for name, s in t["stages"].items():
    if name != "source":
        print(f"  {name:<11} {s['type']:<22} median {s['median_ms']:.3f} ms")
ins = {round(float(r["stamp"]), 3): float(r["arrival"]) for r in csv.DictReader(open(os.path.join(work, "input.csv")))}
e2e = [1e3 * (float(r["arrival"]) - ins[round(float(r["stamp"]), 3)])
       for r in csv.DictReader(open(os.path.join(work, "markers.csv"))) if round(float(r["stamp"]), 3) in ins]
if e2e:
    e2e.sort()
    print(f"end to end at the probe: median {statistics.median(e2e):.2f} ms, p95 {e2e[int(0.95 * (len(e2e) - 1))]:.2f} ms")
PY
