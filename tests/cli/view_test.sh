#!/usr/bin/env bash
# `pnlidar view`: a run whose sinks.bev kept its frames is drawn again without running it, to
# the same pixels; at another size; as an MP4; and the errors when there is nothing to draw.
set -euo pipefail
pnlidar="$1"; root="$2"; work="$3"
rm -rf "$work" && mkdir -p "$work" && cd "$work"
fail() { echo "FAIL: $*"; exit 1; }
cat > drawn.yaml <<YAML
schema: pnlidar.pipeline/v1
extends: $root/pipelines/segmentation/adaptive.yaml
set: [source.frames=12]
stages:
  - name: bev
    type: sinks.bev
    inputs: {cloud: ground.cloud, clusters: refine.clusters, truth: source.truth}
    params: {every: 4, save_scenes: true, size: 500, range: 30}
YAML
"$pnlidar" run drawn.yaml -o run --quiet
ls run/bev/scenes/*.bev > /dev/null || fail "no saved frames"
# The same frame, drawn again from what was saved: byte for byte the PNG of the run.
out=$("$pnlidar" view run --frame 8)
test "$out" = "run/bev/view/000008.png" || fail "view printed '$out'"
cmp run/bev/000008.png run/bev/view/000008.png || fail "the redrawn frame differs from the one drawn in the run"
# Every saved frame, at another size.
"$pnlidar" view run --size 256 -o small > /dev/null
test "$(ls small/*.png | wc -l)" -eq 3 || fail "$(ls small)"
size=$(python3 -c "import struct, sys; print(*struct.unpack('>II', open(sys.argv[1], 'rb').read()[16:24]))" small/000004.png)
test "$size" = "256 256" || fail "small/000004.png is $size"
if "$pnlidar" describe sinks.bev | grep -q "mp4"; then
  "$pnlidar" view run --mp4 -o video > /dev/null
  test -s video/bev.mp4 || fail "no MP4"
fi
# Nothing to draw: said, with what to do.
set +e
err=$("$pnlidar" view run --frame 5 2>&1); code=$?
set -e
test "$code" -eq 2 && grep -q "no saved frame" <<<"$err" || fail "a frame not saved: $code $err"
"$pnlidar" run "$root/pipelines/segmentation/adaptive.yaml" -o plain --frames 2 --quiet
set +e
err=$("$pnlidar" view plain 2>&1); code=$?
set -e
test "$code" -eq 2 && grep -q "has no sinks.bev stage" <<<"$err" || fail "a run without pictures: $code $err"
echo "view: redrawn byte for byte, resized, as MP4, and refused where nothing was kept"
