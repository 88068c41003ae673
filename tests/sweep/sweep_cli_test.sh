#!/usr/bin/env bash
# `pnlidar sweep` and `pnlidar report` for real, on short segmentation runs: a dry run, a
# refused sweep file, a sweep with a failing cell, a finished output refused, a sweep killed
# with -9 and resumed (finished cells untouched), a report of a partial sweep, and a metric
# that no cell produces.
set -euo pipefail
pnlidar="$1"; root="$2"; work="$3"
rm -rf "$work" && mkdir -p "$work" && cd "$work"
fail() { echo "FAIL: $*"; exit 1; }

cat > sweep.yaml <<EOF
schema: pnlidar.sweep/v1
name: smoke
pipelines: [$root/pipelines/segmentation/adaptive.yaml]
axes:
  clusterer:
    adaptive: []
    euclidean: [cluster.type=clustering.euclidean, cluster.tolerance=0.5]
  scene:
    crossing: [source.frames=15]
    broken: [source.frames=15, source.scenario=$work/no_such_scenario.yaml]
  seed: [1, 2]
exclude:
  - {scene: broken, seed: 2}
  - {scene: broken, clusterer: euclidean}
metrics: [segmentation.precision, stages.cluster.median_ms]
EOF

# A dry run lists the five cells and their commands, and writes nothing.
out=$("$pnlidar" sweep sweep.yaml -o dry --dry-run)
grep -q "sweep.yaml: 5 cells" <<<"$out" || fail "dry run: $out"
grep -q -- "--set cluster.type=clustering.euclidean --set cluster.tolerance=0.5 --set source.frames=15 --seed 2" <<<"$out" \
  || fail "dry run commands: $out"
test ! -e dry || fail "a dry run wrote $work/dry"

# An override naming a stage the pipeline lacks: refused whole, where the sweep file says it.
sed 's/cluster.tolerance=0.5/clusterx.tolerance=0.5/' sweep.yaml > bad.yaml
set +e; err=$("$pnlidar" sweep bad.yaml -o bad 2>&1); code=$?; set -e
test "$code" -eq 2 || fail "bad sweep exited $code"
grep -q "bad.yaml:7:52: no stage named 'clusterx'" <<<"$err" || fail "bad sweep message: $err"
test ! -e bad || fail "a refused sweep wrote $work/bad"

# The broken scene's cell fails; the sweep records it and goes on with the rest.
set +e; "$pnlidar" sweep sweep.yaml -o out -j 2 2> sweep.log; code=$?; set -e
test "$code" -eq 1 || { cat sweep.log; fail "a sweep with a failed cell exited $code"; }
for c in adaptive__crossing__1 adaptive__crossing__2 euclidean__crossing__1 euclidean__crossing__2; do
  grep -q '"status": "done"' "out/cells/$c/cell.json" || fail "$c not done"
  test -s "out/cells/$c/run.json" || fail "$c has no run.json"
done
broken=out/cells/adaptive__broken__1/cell.json
grep -q '"status": "failed"' "$broken" || fail "the broken cell: $(cat $broken)"
grep -q '"exit_code": 2' "$broken" || fail "the broken cell's exit code: $(cat $broken)"
grep -q "no_such_scenario" "$broken" || fail "the broken cell's log tail: $(cat $broken)"
grep -q "cell adaptive__broken__1 failed" sweep.log || fail "the failure was not reported: $(cat sweep.log)"
# Any cell reruns by hand from its run.sh.
sh out/cells/euclidean__crossing__2/run.sh > /dev/null 2>&1 || fail "run.sh by hand"

# A sweep folder is never overwritten without --resume.
stamp=$(stat -c %Y out/cells/adaptive__crossing__1/metrics.json)
set +e; "$pnlidar" sweep sweep.yaml -o out 2> again.log; code=$?; set -e
test "$code" -eq 2 && grep -q "already holds a sweep" again.log || fail "a second sweep into out: $code $(cat again.log)"

# Killed with -9 in the middle, then resumed: finished cells stay as they were.
cat > slow.yaml <<EOF
schema: pnlidar.sweep/v1
pipelines: [$root/pipelines/segmentation/adaptive.yaml]
axes:
  seed: [1, 2, 3, 4, 5, 6]
metrics: [segmentation.precision]
EOF
"$pnlidar" sweep slow.yaml -o slow -j 1 --quiet & pid=$!
for _ in $(seq 1 300); do
  [ "$(grep -l '"status": "done"' slow/cells/*/cell.json 2>/dev/null | wc -l)" -ge 2 ] && break
  sleep 0.1
done
kill -9 "$pid"; wait "$pid" 2>/dev/null || true
sleep 1  # the running cell was told to stop when the sweep died
done_before=$(grep -l '"status": "done"' slow/cells/*/cell.json | wc -l)
test "$done_before" -ge 2 && test "$done_before" -lt 6 || fail "$done_before cells done before the kill"
first=$(grep -l '"status": "done"' slow/cells/*/cell.json | head -1 | xargs dirname)
before=$(md5sum "$first/metrics.json")
# The report works on the partial sweep.
"$pnlidar" report slow --no-plots > /dev/null
test "$(wc -l < slow/results.csv)" -eq 7 || fail "a partial report: $(cat slow/results.csv)"
grep -q "$done_before of 6 cells done" slow/results.md || fail "partial results.md: $(cat slow/results.md)"
"$pnlidar" sweep slow.yaml -o slow --resume -j 2 --quiet
test "$(grep -l '"status": "done"' slow/cells/*/cell.json | wc -l)" -eq 6 || fail "not every cell done after --resume"
test "$(md5sum "$first/metrics.json")" = "$before" || fail "a finished cell was rerun"

# The report of the first sweep: a row per cell, mean +- sd over seeds, the best in bold, plots.
"$pnlidar" report out > report.log
head -1 out/results.csv | grep -q "^cell,status,clusterer,scene,seed,segmentation.precision,stages.cluster.median_ms,seconds$" \
  || fail "results.csv header: $(head -1 out/results.csv)"
grep -q "^| adaptive | crossing | \*\*1 ± 0 (2)\*\*" out/results.md || fail "results.md: $(cat out/results.md)"
grep -q "Failed or stopped: adaptive__broken__1 (failed)" out/results.md || fail "results.md lists no failure"
test -s out/metric_segmentation.precision.png && test -s out/timing_cluster.png || fail "no plots: $(ls out)"

# A metric no cell has: said after the first finished cell, with the keys that exist there.
sed 's/segmentation.precision\]/segmentation.recal]/' slow.yaml > wrongmetric.yaml
set +e; "$pnlidar" sweep wrongmetric.yaml -o wm -j 1 2> wm.log; code=$?; set -e
test "$code" -eq 2 || fail "a wrong metric exited $code"
grep -q "wrongmetric.yaml:5:11: metric 'segmentation.recal' is not in cell 1: metrics.json has 'segmentation' but no 'recal' under it; there: .*precision" wm.log \
  || fail "wrong metric message: $(cat wm.log)"
grep -q '"status": "done"' wm/cells/1/cell.json || fail "the finished cell was not kept"
echo "sweep CLI: dry run, refusals, failures, kill -9 and resume, reports and metric errors checked"
