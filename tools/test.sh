#!/usr/bin/env bash
# Builds pnlidar (installing what a fresh Debian 12 machine lacks) and runs every test.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PNLIDAR_BUILD_DIR:-$root/build}"
"$root/tools/setup.sh"
ctest --test-dir "$build" --output-on-failure --parallel "$(nproc)" --timeout 600
