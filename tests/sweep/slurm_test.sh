#!/usr/bin/env bash
# `pnlidar sweep --executor slurm` against a real one-node Slurm (munged, slurmctld and slurmd
# started here, on localhost, with their own files): the cells run as one job array and are
# collected like the local executor's; a sweep started locally resumes on Slurm; a Slurm that
# is not reachable gives a clear error and changes nothing. Exits 77 (skipped) with the reason
# where Slurm cannot start.
set -euo pipefail
pnlidar="$1"; root="$2"; work="$3"
rm -rf "$work" && mkdir -p "$work" && cd "$work"
fail() { echo "FAIL: $*"; tail -5 "$work"/slurm/slurmctld.log "$work"/slurm/slurmd.log 2>/dev/null || true; exit 1; }

. "$root/tests/sweep/slurm_cluster.sh" "$work/slurm"
trap slurm_cluster_stop EXIT
slurm_cluster_start || exit 77

cat > sweep.yaml <<EOF
schema: pnlidar.sweep/v1
name: slurm-smoke
pipelines: [$root/pipelines/segmentation/adaptive.yaml]
axes:
  clusterer:
    adaptive: []
    euclidean: [cluster.type=clustering.euclidean, cluster.tolerance=0.5]
  seed: [1, 2]
metrics: [segmentation.precision, stages.cluster.median_ms]
slurm:
  partition: test
  time: "00:10:00"
  cpus_per_task: 1
  sbatch: ["--comment=pnlidar-test"]
EOF

# Four cells as one array of four tasks, two at a time.
"$pnlidar" sweep sweep.yaml -o out --executor slurm --workers 2 --quiet
for c in adaptive__1 adaptive__2 euclidean__1 euclidean__2; do
  grep -q '"status": "done"' "out/cells/$c/cell.json" || fail "$c: $(cat out/cells/$c/cell.json)"
  grep -q '"executor": "slurm"' "out/cells/$c/cell.json" || fail "$c did not run on Slurm"
  grep -Eq '"job": "[0-9]+_[0-3]"' "out/cells/$c/cell.json" || fail "$c has no Slurm task"
done
script=$(ls out/slurm/array-*.sh | head -1)
grep -q "^#SBATCH --array=0-3%2$" "$script" || fail "array line: $(cat "$script")"
grep -q "^#SBATCH --partition=test$" "$script" && grep -q "^#SBATCH --time=00:10:00$" "$script" \
  && grep -q "^#SBATCH --comment=pnlidar-test$" "$script" || fail "sbatch flags: $(cat "$script")"
"$pnlidar" report out --no-plots > /dev/null
test "$(wc -l < out/results.csv)" -eq 5 || fail "results.csv: $(cat out/results.csv)"

# Started locally, one cell lost (as if killed), resumed on Slurm: only that cell runs there.
"$pnlidar" sweep sweep.yaml -o mixed --executor local -j 2 --quiet
kept=$(md5sum mixed/cells/adaptive__1/metrics.json)
python3 - mixed/cells/euclidean__2/cell.json <<'PY'
import json, sys
r = json.load(open(sys.argv[1])); r["status"] = "running"; r["exit_code"] = -1
json.dump(r, open(sys.argv[1], "w"))
PY
"$pnlidar" sweep sweep.yaml -o mixed --resume --executor slurm --quiet --time 00:05:00 --cpus-per-task 2 \
  --sbatch=--comment=from-the-command-line
resumed=$(ls mixed/slurm/array-*.sh | head -1)
grep -q "^#SBATCH --array=0-0$" "$resumed" && grep -q "^#SBATCH --time=00:05:00$" "$resumed" \
  && grep -q "^#SBATCH --cpus-per-task=2$" "$resumed" && grep -q "^#SBATCH --comment=from-the-command-line$" "$resumed" \
  || fail "command-line Slurm settings: $(cat "$resumed")"
grep -q '"executor": "slurm"' mixed/cells/euclidean__2/cell.json || fail "the lost cell did not rerun on Slurm"
grep -q '"status": "done"' mixed/cells/euclidean__2/cell.json || fail "the lost cell: $(cat mixed/cells/euclidean__2/cell.json)"
grep -q '"executor": "local"' mixed/cells/adaptive__1/cell.json || fail "a finished local cell was rerun"
test "$(md5sum mixed/cells/adaptive__1/metrics.json)" = "$kept" || fail "a finished cell changed"
test -d mixed/failed/euclidean__2.attempt1 || fail "the lost cell's first attempt was not kept aside"

# Slurm gone: a clear error, exit 1, and the cells as they were.
slurm_cluster_stop
set +e; err=$("$pnlidar" sweep sweep.yaml -o gone --executor slurm 2>&1); code=$?; set -e
test "$code" -eq 1 || fail "an unreachable Slurm exited $code: $err"
grep -q "sbatch could not take the job" <<<"$err" || fail "unreachable Slurm message: $err"
grep -q '"status": "pending"' gone/cells/adaptive__1/cell.json || fail "cells after a refused submission: $(cat gone/cells/adaptive__1/cell.json)"
echo "sweep on Slurm: job array, flags, report, resume from local, unreachable controller checked"
