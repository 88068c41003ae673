#!/usr/bin/env bash
# `pnlidar simulate <scene> -o x.bag` writes a bag that sources.rosbag reads back scan for
# scan: `convert x.bag` gives the same point counts as simulating straight to PCD, a bag cut
# short gives the scans before the cut, and the poses on /tf come back through
# sources.rosbag's tf lookup. No ROS master needed.
#   bag_roundtrip_test.sh <pnlidar>
set -euo pipefail
cli=$1
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
work="$(mktemp -d /tmp/pnlidar_bag_test.XXXXXX)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$cli" simulate tiny -o "$work/tiny.bag" -q || fail "simulate to a bag"
"$cli" simulate tiny -o "$work/direct" -q || fail "simulate to PCD"
"$cli" convert "$work/tiny.bag" -o "$work/back" -q || fail "convert the bag"
cut -d, -f4 "$work/direct/index.csv" >"$work/direct.points"
cut -d, -f4 "$work/back/index.csv" >"$work/back.points"
diff "$work/direct.points" "$work/back.points" >/dev/null || fail "point counts differ: $(diff "$work/direct.points" "$work/back.points" | head -5)"
echo "$(($(wc -l <"$work/back.points") - 1)) scans read back with their point counts"

# A bag cut short (a recording that did not end): convert writes every scan before the cut,
# says the input is incomplete, and exits 0.
cp "$work/tiny.bag" "$work/cut.bag"
truncate -s $(($(stat -c %s "$work/tiny.bag") * 6 / 10)) "$work/cut.bag"
"$cli" convert "$work/cut.bag" -o "$work/cut" >"$work/cut.log" 2>&1 || fail "convert of a cut bag exited $?: $(cat "$work/cut.log")"
grep -q "warning: the input is incomplete (cut short at byte" "$work/cut.log" || fail "no incomplete-input warning: $(cat "$work/cut.log")"
kept=$(($(wc -l <"$work/cut/index.csv") - 1))
[ "$kept" -ge 8 ] && [ "$kept" -lt 20 ] || fail "$kept scans written from the cut bag"
head -n $((kept + 1)) "$work/direct/index.csv" | cut -d, -f4 >"$work/direct_head.points"
cut -d, -f4 "$work/cut/index.csv" | diff - "$work/direct_head.points" >/dev/null || fail "the scans before the cut differ"
echo "cut bag: the $kept scans before the cut written, the input called incomplete"

# The poses: a moving robot's, on /tf (odom -> velodyne), read back by sources.rosbag's tf
# lookup, equal the simulator's.
"$cli" simulate atrium_moving -n 30 -o "$work/moving.bag" -q || fail "simulate the moving robot"
for source in bag simulator; do
  if [ "$source" = bag ]; then
    params="{type: sources.rosbag, params: {file: \"$work/moving.bag\", odom_frame: odom, base_frame: velodyne}}"
  else
    params="{type: sources.simulator, params: {scenario: \"$root/pipelines/scenarios/atrium_moving.yaml\", frames: 30}}"
  fi
  cat >"$work/$source.yaml" <<YAML
schema: pnlidar.pipeline/v1
name: poses-$source
seed: 0
stages:
  - {name: source, $(echo "$params" | sed 's/^{//; s/}$//')}
  - {name: write, type: sinks.jsonl, inputs: {in: source.cloud}, params: {file: poses.jsonl}}
YAML
  "$cli" run "$work/$source.yaml" -o "$work/$source" -q || fail "reading the poses ($source)"
done
python3 - "$work" <<'PY' || fail "poses"
import json, sys
work = sys.argv[1]
bag = [json.loads(l)["header"] for l in open(f"{work}/bag/poses.jsonl")]
sim = [json.loads(l)["header"] for l in open(f"{work}/simulator/poses.jsonl")]
assert len(bag) == len(sim) == 30, (len(bag), len(sim))
moved = 0.0
for b, s in zip(bag, sim):
    assert "sensor_pose" in b, "a scan from the bag has no pose"
    for k in ("x", "y", "z", "yaw"):
        assert abs(b["sensor_pose"][k] - s["sensor_pose"][k]) < 1e-5, (k, b, s)
    assert abs(b["stamp"] - 1.6e9 - s["stamp"]) < 1e-6, "stamps must be the simulator's plus 1.6e9"
moved = abs(bag[-1]["sensor_pose"]["x"] - bag[0]["sensor_pose"]["x"]) + abs(bag[-1]["sensor_pose"]["y"] - bag[0]["sensor_pose"]["y"])
assert moved > 0.1, "the robot should move"
print(f"30 poses read back from /tf, equal to the simulator's; the robot moved {moved:.2f} m")
PY
echo "PASS"
