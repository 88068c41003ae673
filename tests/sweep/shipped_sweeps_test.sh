#!/usr/bin/env bash
# Every sweep in pipelines/sweeps/ is checked whole (each cell's pipeline with its overrides),
# as the shipped pipelines are: a renamed parameter can never leave a broken sweep behind.
set -euo pipefail
pnlidar="$1"; root="$2"
n=0
for f in "$root"/pipelines/sweeps/*.yaml; do
  out=$("$pnlidar" sweep "$f" --output "$(mktemp -u)" --dry-run) || { echo "FAIL: $f"; exit 1; }
  grep -Eq "^$f: [0-9]+ cells \(nothing run\)$" <<<"$out" || { echo "FAIL: $f: $out"; exit 1; }
  n=$((n + 1))
done
test "$n" -ge 5 || { echo "FAIL: only $n shipped sweeps"; exit 1; }
echo "$n shipped sweeps check"
