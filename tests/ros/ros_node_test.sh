#!/usr/bin/env bash
# pnlidar_ros with real ROS 1 parts: a roscore, the node started by roslaunch from the shipped
# launch file, `rosbag play` of a bag `pnlidar simulate` wrote, and ros_probe listening. Checks
# that markers and people poses arrive for the simulated people, that bad input (a cloud
# without x/y/z, an empty cloud, NaN points, a missing tf, a silent topic) is counted and
# never crashes the node, and that a restarted node resumes its learning run.
# Exits 77 (skipped) where ROS is not installed or a roscore cannot start.
#   ros_node_test.sh <pnlidar> <pnlidar_ros> <ros_probe> <ros_feed> <ROS package root (build/ros)>
set -euo pipefail
cli=$1 node=$2 probe=$3 feed=$4 package_root=$5
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"

for tool in roscore roslaunch rosbag rostopic; do
  if ! command -v "$tool" >/dev/null; then
    echo "SKIP: $tool not found (apt-get install ros-core-dev python3-rosbag python3-rostopic)"
    exit 77
  fi
done

work="$(mktemp -d /tmp/pnlidar_ros_test.XXXXXX)"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null || true; done
  sleep 1
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
  [ -n "${PNLIDAR_KEEP_TEST_DIR:-}" ] && echo "kept $work" || rm -rf "$work"
}
trap cleanup EXIT

port=$((20000 + RANDOM % 20000))
export ROS_MASTER_URI="http://localhost:$port" ROS_HOME="$work/ros_home" ROS_LOG_DIR="$work/ros_log"
export ROS_PACKAGE_PATH="$package_root" ROS_IP=127.0.0.1
# No master yet: a live pipeline fails at open, located, within master_timeout; it never hangs.
set +e
timeout -s KILL 60 "$cli" run "$root/pipelines/ros/live.yaml" --set source.master_timeout=1 >"$work/no_master.log" 2>&1
code=$?
set -e
[ "$code" -eq 2 ] && grep -q "stage 'source' (sources.ros).*no ROS master at $ROS_MASTER_URI" "$work/no_master.log" || {
  echo "FAIL: without a master: exit $code"; cat "$work/no_master.log"; exit 1; }

roscore -p "$port" >"$work/roscore.log" 2>&1 &
pids+=($!)
for _ in $(seq 1 100); do
  rostopic list >/dev/null 2>&1 && break
  sleep 0.2
done
if ! rostopic list >/dev/null 2>&1; then
  echo "SKIP: roscore did not start on port $port:"
  tail -5 "$work/roscore.log"
  exit 77
fi
echo "roscore up at $ROS_MASTER_URI"

fail() { echo "FAIL: $*"; for f in "$work"/*.log; do echo "--- $f"; tail -20 "$f"; done; exit 1; }

# A classifier, the scene as a bag, and the same scene's labels (same seed: the same scans).
"$cli" run "$root/pipelines/ros/train_model.yaml" -o "$work/model" -q >"$work/train.log" 2>&1 || fail "training"
model="$work/model/models/classify/latest.json"
[ -f "$model" ] || fail "no model at $model"
"$cli" simulate two_people_crossing -o "$work/scene.bag" -q >"$work/simulate.log" 2>&1 || fail "simulate to a bag"
"$cli" simulate two_people_crossing -o "$work/truth" -q >>"$work/simulate.log" 2>&1 || fail "simulate to PCD"

wait_for_topic() {  # the node is ready once its sink advertises
  for _ in $(seq 1 150); do
    rostopic list 2>/dev/null | grep -qx "$1" && return 0
    sleep 0.2
  done
  return 1
}

# --- 1. The scene through the launch file: markers and people -------------------------------
roslaunch pnlidar pnlidar.launch rviz:=false model:="$model" output:="$work/run" \
  set:="[source.end_after_silence=6]" >"$work/node.log" 2>&1 &
node_pid=$!
pids+=($node_pid)
wait_for_topic /pnlidar/markers || fail "the node never advertised /pnlidar/markers"
"$probe" "$work" --idle 5 --timeout 240 >"$work/probe.log" 2>&1 &
probe_pid=$!
pids+=($probe_pid)
sleep 2.5  # longer than source.silence_warning: a silence is counted
rosbag play -q "$work/scene.bag" >"$work/play.log" 2>&1 || fail "rosbag play"
# Bad input on the same topic: no x/y/z, an empty cloud, one NaN point among finite ones.
"$feed" /velodyne_points no_xyz empty nan >"$work/feed.log" 2>&1 || fail "ros_feed"
wait "$node_pid" || fail "the node exited with $?"
wait "$probe_pid" || true

/usr/bin/env python3 - "$work" <<'PY' || fail "the live results"
import csv, glob, json, os, statistics, sys
work = sys.argv[1]
offset = 1.6e9  # sinks.rosbag moves the simulator's relative clock there
rows = list(csv.DictReader(open(os.path.join(work, "truth", "index.csv"))))
labels = sorted(glob.glob(os.path.join(work, "truth", "label", "*.txt")))
truth = {}
for r, path in zip(rows, labels):
    people = []
    for line in open(path):
        f = line.split()
        if f and f[0] == "pedestrian":
            people.append((float(f[1]), float(f[2])))
    truth[round(float(r["stamp"]) + offset, 3)] = people
markers = list(csv.DictReader(open(os.path.join(work, "markers.csv"))))
scans = len(rows)
print(f"{len(markers)} marker arrays for {scans} scans")
assert len(markers) >= 0.9 * scans, "markers missing"
assert max(int(m["tracks"]) for m in markers) >= 2, "no tracks drawn"
poses = [p for p in csv.DictReader(open(os.path.join(work, "people.csv"))) if p["x"]]
near = {0: 0, 1: 0}
far = 0
for p in poses:
    people = truth.get(round(float(p["stamp"]), 3))
    if people is None:
        continue
    d = [((p_x - float(p["x"])) ** 2 + (p_y - float(p["y"])) ** 2) ** 0.5 for p_x, p_y in people]
    if d and min(d) < 1.0:
        near[d.index(min(d))] += 1
    else:
        far += 1
print(f"people poses: {len(poses)}; within 1 m of person 1: {near[0]}, of person 2: {near[1]}; elsewhere: {far}")
assert near[0] >= 20 and near[1] >= 20, "both people must be published as people"
assert far <= 0.2 * len(poses), "too many people poses where nobody is"
metrics = json.load(open(os.path.join(work, "run", "metrics.json")))
src, sink = metrics["source"], metrics["publish"]
print("source:", json.dumps(src))
print("sink:", json.dumps(sink))
assert src["unreadable_messages"] >= 1, "the cloud without x/y/z was not counted"
assert src["empty_scans"] >= 1, "the empty cloud was not counted"
assert src["invalid_points"] >= 1, "the NaN point was not counted"
assert src["silences"] >= 1, "the silence before the bag was not counted"
assert src["scans"] >= scans, "scans lost"
lat = sink["latency_ms"]
print(f"message-in to markers-out: median {lat['median']:.2f} ms, p95 {lat['p95']:.2f} ms, max {lat['max']:.2f} ms")
ins = {round(float(r["stamp"]), 3): float(r["arrival"]) for r in csv.DictReader(open(os.path.join(work, "input.csv")))}
e2e = [1e3 * (float(m["arrival"]) - ins[round(float(m["stamp"]), 3)]) for m in markers if round(float(m["stamp"]), 3) in ins]
if e2e:
    print(f"end to end at the probe (publish, node, markers back): median {statistics.median(e2e):.2f} ms over {len(e2e)}")
PY
grep -q "logged once" "$work/node.log" || fail "no logged-once warning"
for what in "has no field" "empty scan" "NaN or infinite"; do
  [ "$(grep -c "$what" "$work/node.log")" -eq 1 ] || fail "'$what' must be logged exactly once"
done

# --- 2. A tf that never comes: every scan dropped and counted, logged once ------------------
"$node" _pipeline:="$root/pipelines/ros/live.yaml" _output:="$work/no_tf" \
  _set:="source.pose=tf; source.end_after_silence=3; source.pose_timeout=0.01" >"$work/node_tf.log" 2>&1 &
node_pid=$!
pids+=($node_pid)
wait_for_topic /pnlidar/markers || fail "the second node never advertised"
rosbag play -q -u 2 --topics /velodyne_points -- "$work/scene.bag" >>"$work/play.log" 2>&1 || fail "rosbag play (no tf)"
wait "$node_pid" || fail "the node without tf exited with $?"
python3 -c "
import json, sys
m = json.load(open('$work/no_tf/metrics.json'))['source']
print('without tf:', m['dropped_no_pose'], 'scans dropped of', m['messages'])
assert m['dropped_no_pose'] >= 10 and m['scans'] == 0, m
" || fail "missing tf"
[ "$(grep -c "no tf from odom to velodyne" "$work/node_tf.log")" -eq 1 ] || fail "the missing tf must be logged once"

# --- 3. Online learning in the node, stopped and started again: it resumes ------------------
# 8 s of silence before the end: the node must still be up when `rostopic list` (slow on a
# loaded machine) first sees it and the bag starts (with 3 s, a resumed node once ended first).
learn() {
  PNLIDAR_SEED_SAMPLES="$work/model/samples/learner.libsvm" "$node" \
    _pipeline:="$root/pipelines/ros/live_learning.yaml" _output:="$work/learning" \
    _set:="source.end_after_silence=8" >"$work/node_learning_$1.log" 2>&1 &
  node_pid=$!
  pids+=($node_pid)
  wait_for_topic /pnlidar/markers || fail "the learning node ($1) never advertised"
  sleep 1
  rosbag play -q -u 5 "$work/scene.bag" >>"$work/play.log" 2>&1 || fail "rosbag play (learning $1)"
  wait "$node_pid" || fail "the learning node ($1) exited with $?"
}
learn first
[ -f "$work/learning/models/classify/round_0.json" ] || fail "the learning node saved no model"
grep -q "resuming" "$work/node_learning_first.log" && fail "a fresh folder must not be resumed"
learn again
grep -q "resuming the run in $work/learning" "$work/node_learning_again.log" || fail "the restarted node did not resume"
grep -q "resumed from the model of round" "$work/node_learning_again.log" || fail "the restarted node did not load its model"
grep -q "resumed: scans are numbered from" "$work/node_learning_again.log" || fail "the scan numbering did not resume"
python3 -c "
import json
m = json.load(open('$work/learning/metrics.json'))['learner']
print('after the restart: learner', json.dumps(m))
assert m['skipped_replayed'] == 0, 'new scans were taken for replayed ones'
" || fail "the resumed learner"

echo "PASS"
