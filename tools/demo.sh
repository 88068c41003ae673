#!/usr/bin/env bash
# Builds pnlidar (installing what a fresh Debian 12 machine lacks) and runs the main
# pipeline on built-in data. Extra arguments go to `pnlidar run`, e.g. --frames 50.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PNLIDAR_BUILD_DIR:-$root/build}"
"$root/tools/setup.sh"
"$build/bin/pnlidar" run "$root/pipelines/demo.yaml" --output "$root/runs/demo" "$@"
