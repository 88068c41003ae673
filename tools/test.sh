#!/usr/bin/env bash
# Builds pnlidar (installing what a fresh Debian 12 machine lacks) and runs every test.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PNLIDAR_BUILD_DIR:-$root/build}"
# --sanitize [address,undefined | thread]: the same suite on a build with sanitizers, in its
# own folder (build-sanitize, build-sanitize-thread).
if [ "${1:-}" = "--sanitize" ]; then
  sanitizers="${2:-address,undefined}"
  build="$root/build-sanitize"
  [ "$sanitizers" = "thread" ] && build="$root/build-sanitize-thread"
  # Set before the build too: it runs every test program once to list its tests.
  # intercept_tls_get_addr=0: GCC 12's LeakSanitizer misreads glibc 2.36's dynamic TLS of a
  # dlopened plugin and crashes in its own scan at exit (google/sanitizers#1322); leaks are
  # still found everywhere else. tsan.supp: reports inside libraries Debian builds without
  # TSan, each explained there.
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:intercept_tls_get_addr=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$root/tests/sanitizers/tsan.supp"
  PNLIDAR_BUILD_DIR="$build" PNLIDAR_CMAKE_ARGS="-DPNLIDAR_SANITIZE=$sanitizers -DCMAKE_BUILD_TYPE=RelWithDebInfo" \
    "$root/tools/setup.sh"
  exec ctest --test-dir "$build" --output-on-failure --parallel "$(nproc)" --timeout 1800
fi
"$root/tools/setup.sh"
ctest --test-dir "$build" --output-on-failure --parallel "$(nproc)" --timeout 600
