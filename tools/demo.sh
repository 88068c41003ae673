#!/usr/bin/env bash
# Builds pnlidar (installing what a fresh Debian 12 machine lacks), then runs the online-learning
# demo on the built-in simulator: the classifier starts from 5 + 5 labelled samples and learns
# from its own tracker. Prints every round's AP on held-out scans and how far the final
# classifier beats the initial one. Extra arguments go to `pnlidar run`, e.g. --set or --frames.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PNLIDAR_BUILD_DIR:-$root/build}"
out="$root/runs/demo"
"$root/tools/setup.sh"
if [ -d "$out" ]; then rm -rf "$out.previous" && mv "$out" "$out.previous"; fi
"$build/bin/pnlidar" run "$root/pipelines/demo.yaml" --output "$out" "$@"
echo
python3 "$root/tools/learning_report.py" summary "$out"
echo "(samples, models and metrics in $out; docs/learning.md explains the columns)"
