#!/usr/bin/env bash
# `pnlidar run --resume` after a kill -9: an online-learning pipeline (simulated atrium,
# experts.truth, learning.batch, classifiers.svm) is killed once it has saved samples and a model,
# then resumed. Afterwards every sample that was on disk is still there (then only new ones), the
# rounds continue, and the classifier starts from its saved model. Two plain runs in one folder:
# the second starts afresh.
set -euo pipefail
pnlidar="$1"; root="$2"; work="$3"
rm -rf "$work" && mkdir -p "$work"
# The learning pipeline of learning.batch's resume test, made long: the kill comes long before its end.
pipeline="$root/plugins/learning/batch/tests/learning_pipeline.yaml"
long=(--set source.frames=3000)
out="$work/run"
samples="$out/samples/learner.libsvm"
json() { /usr/bin/python3 -c "import json, sys; m = json.load(open(sys.argv[1])); print($2)" "$3"; }
same() { [ "$1" == "$2" ] || { echo "$3: $1, expected $2"; exit 1; }; }

# 1. Killed once it has recorded 30 samples and saved a model (3000 frames would take far longer).
"$pnlidar" run "$pipeline" "${long[@]}" --quiet --output "$out" &
pid=$!
for _ in $(seq 1 200); do
  if [ -e "$out/models/classify/latest.json" ] && [ "$(wc -l < "$samples" 2>/dev/null || echo 0)" -ge 30 ]; then break; fi
  sleep 0.05
done
kill -9 "$pid"
wait "$pid" || true
test -e "$out/models/classify/latest.json" || { echo "no model was saved within 10 s"; exit 1; }
test ! -e "$out/metrics.json" || { echo "the run ended before it was killed"; exit 1; }
# What was on disk: its complete lines (a kill can leave the last one torn).
/usr/bin/python3 -c 'import sys; t = open(sys.argv[1]).read(); sys.stdout.write(t[:t.rfind("\n") + 1])' \
  "$samples" > "$work/on_disk.libsvm"
saved_round=$(json x 'm["round"]' "$out/models/classify/latest.json")
rounds_before=$(json x 'len(m)' "$out/samples/learner_rounds.json")
echo "killed with $(wc -l < "$work/on_disk.libsvm") samples, $rounds_before rounds, model of round $saved_round"

# 2. Resumed, to the pipeline's own end (200 frames, well past the kill).
"$pnlidar" run "$pipeline" --quiet --output "$out" --resume
cmp -n "$(stat -c %s "$work/on_disk.libsvm")" "$work/on_disk.libsvm" "$samples" ||
  { echo "samples on disk before the kill were lost or changed"; exit 1; }
metrics="$out/metrics.json"
same "$(json x 'm["classify"]["resumed_from_round"]' "$metrics")" "$saved_round" "classifier resumed from round"
same "$(json x 'm["classify"]["frames_without_model"]' "$metrics")" 0 "frames without a model after resuming"
same "$(json x 'm["learner"]["resumed"]["rounds"]' "$metrics")" "$rounds_before" "rounds read back"
same "$(json x 'm["learner"]["skipped_replayed"] > 0' "$metrics")" True "replayed samples skipped"
# Every round once, numbered on from the earlier run's.
same "$(json x '[r["round"] for r in m] == list(range(len(m))) and len(m) > '"$rounds_before" \
      "$out/samples/learner_rounds.json")" True "rounds 0, 1, ... and more than before the kill"
# A sample never twice: one origin per row, frames in order, no cluster of a frame twice.
same "$(( $(wc -l < "$out/samples/learner.origins.csv") - 1 ))" "$(wc -l < "$samples")" "origins for the samples"
/usr/bin/python3 - "$out/samples/learner.origins.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
frames = [int(r["frame"]) for r in rows]
assert frames == sorted(frames), "origins go back in frames: a replayed frame was learned twice"
keys = [(r["frame"], r["cluster"]) for r in rows]
assert len(keys) == len(set(keys)), "a cluster of a frame was learned twice"
PY

# 3. Two plain runs in one folder: the second starts afresh and writes what the first did.
"$pnlidar" run "$pipeline" --quiet --output "$work/plain" --frames 40
first=$(cat "$work/plain/samples/learner.libsvm")
"$pnlidar" run "$pipeline" --quiet --output "$work/plain" --frames 40
same "$(cat "$work/plain/samples/learner.libsvm")" "$first" "samples of the second plain run"
same "$(json x 'm["learner"]["resumed"] is None and m["classify"]["resumed_from_round"] is None' \
      "$work/plain/metrics.json")" True "a plain run resumed nothing"

# 4. Nothing to resume.
if "$pnlidar" run "$pipeline" --quiet --output "$work/none" --resume 2> "$work/none.err"; then
  echo "--resume of a missing folder should fail"; exit 1
fi
grep -q "nothing to resume" "$work/none.err"
echo "resume: kill -9, resume, samples and rounds kept, model restored; plain runs start afresh"
