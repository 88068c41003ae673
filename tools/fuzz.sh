#!/usr/bin/env bash
# Builds the fuzz targets with clang-15's libFuzzer, ASan and UBSan in build-fuzz/ (installing
# what a fresh Debian 12 machine lacks) and runs them over their seed corpora.
#
#   tools/fuzz.sh [TARGET...] [--seconds S | --runs N] [--jobs J] [--list]
#
# No target: every target, one after another (--jobs J runs J at once). Each run stops after
# S seconds (default 60) or N inputs, or at the first crash, leak or UB report, whose input
# is left in build-fuzz/tests/fuzz/found/<target>/crash-* (make it a regression: copy it
# into tests/fuzz/regressions/<target>/). New inputs that reach new code go to that folder
# too, never into the sources. Each target's log is build-fuzz/fuzz-logs/<target>.log; the
# summary (inputs run, coverage, crashes) is printed and kept in build-fuzz/fuzz-summary.tsv.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PNLIDAR_FUZZ_BUILD_DIR:-$root/build-fuzz}"
fuzz_src="$root/tests/fuzz"

seconds=60 runs="" jobs=1 list=0 targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    --runs) runs="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --list) list=1; shift ;;
    -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "fuzz.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done

all_targets() { sed -n 's/^ *pnlidar_fuzz_target(\([a-z0-9_]*\).*/\1/p' "$fuzz_src/CMakeLists.txt"; }
if [ "$list" = 1 ]; then all_targets; exit 0; fi
[ ${#targets[@]} -gt 0 ] || mapfile -t targets < <(all_targets)
for t in "${targets[@]}"; do
  all_targets | grep -qx "$t" || { echo "fuzz.sh: no fuzz target '$t' (tools/fuzz.sh --list)" >&2; exit 2; }
done

CXX=clang++-15 CC=clang-15 PNLIDAR_BUILD_DIR="$build" PNLIDAR_EXTRA_PACKAGES="clang-15 libfuzzer-15-dev" \
  PNLIDAR_CMAKE_ARGS="-DCMAKE_BUILD_TYPE=RelWithDebInfo -DPNLIDAR_FUZZ=ON -DPNLIDAR_SANITIZE=address,undefined -DPNLIDAR_BUILD_TESTS=OFF -DPNLIDAR_BUILD_BENCHMARKS=OFF -DPNLIDAR_WITH_ROS=OFF" \
  PNLIDAR_BUILD_TARGETS="$(printf 'fuzz_%s ' "${targets[@]}")" "$root/tools/setup.sh"

mkdir -p "$build/fuzz-logs"
# Inputs of the readers that take a file go to memory, not to the disk.
export TMPDIR="${TMPDIR:-/dev/shm}"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

run_target() {
  local t="$1" found="$build/tests/fuzz/found/$1" limit
  mkdir -p "$found"
  limit="-max_total_time=$seconds"
  [ -n "$runs" ] && limit="-runs=$runs"
  local args=("$limit" -timeout=20 -report_slow_units=10 -rss_limit_mb=4096 -print_final_stats=1 "-artifact_prefix=$found/" "$found"
              "$fuzz_src/corpus/$t")
  [ -f "$fuzz_src/dict/$t.dict" ] && args=("-dict=$fuzz_src/dict/$t.dict" "${args[@]}")
  [ -d "$fuzz_src/regressions/$t" ] && args+=("$fuzz_src/regressions/$t")
  local rc=0
  # PCL prints a line for every file it refuses (the pcd target); those are dropped from the log.
  "$build/bin/fuzz_$t" "${args[@]}" 2>&1 | grep -a -v --line-buffered '^\[pcl::' > "$build/fuzz-logs/$t.log"
  rc=${PIPESTATUS[0]}
  local execs cov crashes slow
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$build/fuzz-logs/$t.log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$build/fuzz-logs/$t.log" | tail -1 | cut -d' ' -f2)
  crashes=$(find "$found" -maxdepth 1 \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l)
  # An input slower than 10 s is not a crash, but a scan that stalls a robot that long is a defect.
  slow=$(find "$found" -maxdepth 1 -name 'slow-unit-*' | wc -l)
  printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$t" "${execs:-?}" "${cov:-?}" "$crashes" "$slow" "$rc"
}
export -f run_target
export build fuzz_src seconds runs

printf 'target\tinputs\tcoverage\tcrashes\tslow\texit\n' | tee "$build/fuzz-summary.tsv"
printf '%s\n' "${targets[@]}" | xargs -P "$jobs" -I{} bash -c 'run_target {}' | tee -a "$build/fuzz-summary.tsv"
if awk -F'\t' 'NR > 1 && ($4 != 0 || $5 != 0 || $6 != 0) { bad = 1 } END { exit !bad }' "$build/fuzz-summary.tsv"; then
  echo "fuzz.sh: findings above; see $build/fuzz-logs/ and $build/tests/fuzz/found/" >&2
  exit 1
fi
