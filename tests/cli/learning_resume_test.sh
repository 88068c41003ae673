#!/usr/bin/env bash
# eval.learning across `run --resume`: an online-learning run with held-out scans is killed once
# it has trained a few rounds, then resumed. Its metrics.json must list every round of the whole
# run, each scored on the held-out scans with its PR curve written, exactly as the same run left
# alone; and every frame must be counted once, in some round.
set -euo pipefail
pnlidar="$1"; root="$2"; work="$3"
rm -rf "$work" && mkdir -p "$work"
cat > "$work/pipeline.yaml" <<YAML
schema: pnlidar.pipeline/v1
extends: $root/plugins/learning/batch/tests/learning_pipeline.yaml
set:
  - source.frames=900
stages:
  - name: learning
    type: eval.learning
    inputs: {detections: classify.detections, truth: source.truth}
    params: {test_sequence_range: [860, -1], range: [0.5, 25]}
YAML
json() { /usr/bin/python3 -c "import json, sys; m = json.load(open(sys.argv[1])); print($2)" "$3"; }
same() { [ "$1" == "$2" ] || { echo "$3: $1, expected $2"; exit 1; }; }

# 1. Left alone.
"$pnlidar" run "$work/pipeline.yaml" --quiet --output "$work/whole"
rounds=$(json x '[r["round"] for r in m["learning"]["rounds"]]' "$work/whole/metrics.json")
aps=$(json x '[round(r["ap"], 6) for r in m["learning"]["rounds"] if r["round"] >= 0]' "$work/whole/metrics.json")
frames=$(json x 'sum(r["frames"] for r in m["learning"]["rounds"])' "$work/whole/metrics.json")
echo "left alone: rounds $rounds, AP $aps, $frames frames counted"

# 2. Killed in the middle: once its learning state has counted 300 frames and 3 rounds.
out="$work/killed"
"$pnlidar" run "$work/pipeline.yaml" --quiet --output "$out" &
pid=$!
state="$out/learning_state.json"
for _ in $(seq 1 400); do
  if [ -e "$state" ] && [ "$(json x 'm["until"] >= 300 and len(m["rounds"]) >= 4' "$state" 2>/dev/null)" == True ]; then
    break
  fi
  sleep 0.05
done
kill -9 "$pid"
wait "$pid" 2> /dev/null || true
test ! -e "$out/metrics.json" || { echo "the run ended before it was killed"; exit 1; }
test -e "$state" || { echo "no learning state was written within 20 s"; exit 1; }
echo "killed with rounds $(json x '[r["round"] for r in m["rounds"]]' "$state") counted up to frame $(json x 'm["until"]' "$state")"

# 3. Resumed: every round of the whole run, as if it had never stopped.
"$pnlidar" run "$work/pipeline.yaml" --quiet --output "$out" --resume
same "$(json x '[r["round"] for r in m["learning"]["rounds"]]' "$out/metrics.json")" "$rounds" "rounds after resuming"
same "$(json x '[round(r["ap"], 6) for r in m["learning"]["rounds"] if r["round"] >= 0]' "$out/metrics.json")" "$aps" \
  "held-out AP of every round after resuming"
same "$(json x 'sum(r["frames"] for r in m["learning"]["rounds"])' "$out/metrics.json")" "$frames" \
  "frames counted after resuming (each once)"
for r in $(json x '" ".join(str(r["round"]) for r in m["learning"]["rounds"] if r["round"] >= 0)' "$out/metrics.json"); do
  test -s "$out/learning_round_${r}_pr.csv" || { echo "no PR curve of round $r after resuming"; exit 1; }
done
echo "resumed: every round reported"
