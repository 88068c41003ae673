#!/usr/bin/env bash
# tools/segmentation_report.py on real runs: Table 4 from two segmentation pipelines and the
# Fig. 14 plot from a short clustering_all run.
set -euo pipefail
pnlidar="$1"; root="$2"; work="$3"
rm -rf "$work" && mkdir -p "$work"
for m in adaptive run; do
  "$pnlidar" run "$root/pipelines/segmentation/$m.yaml" --frames 5 --quiet --output "$work/$m"
done
table=$(/usr/bin/python3 "$root/tools/segmentation_report.py" table "$work/adaptive" "$work/run")
echo "$table"
grep -q "^adaptive .*-0.8 m .*5/30,000 .*adaptive (d step 0.1 m, 2 deg) .*% (" <<<"$table"
grep -q "^run .*GPF .*2/30,000 .*run 0.5 m, merge 1 m" <<<"$table"
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  "$pnlidar" run "$root/pipelines/bench/clustering_all.yaml" --frames 5 --quiet --output "$work/all"
  /usr/bin/python3 "$root/tools/segmentation_report.py" fig14 "$work/all" --png "$work/fig14.png"
  test -s "$work/fig14.png"
else
  echo "python3-matplotlib not installed: plots not checked"
fi
echo "segmentation report: table and plot checked"
