#!/usr/bin/env bash
# The offline baseline and its random-trees variant on a short version of the paper's set-up
# (100 training scans, 8 test scans), then tools/classification_report.py on the runs.
set -euo pipefail
pnlidar="$1"; root="$2"; work="$3"
rm -rf "$work" && mkdir -p "$work"
short=(--set "source.segments=[[0, 100, 10], [7200, 8, 96]]" --set "annotator.sequence_range=[0, 990]"
       --set annotator.positives=150 --set annotator.negatives=150
       --set learner.initial_positives=150 --set learner.initial_negatives=150)
for p in offline_svm offline_random_trees; do
  "$pnlidar" run "$root/pipelines/classification/$p.yaml" --quiet --output "$work/$p" "${short[@]}"
  test -s "$work/$p/classification_pr.png"
  test -s "$work/$p/models/classify/latest.json"
done
table=$(/usr/bin/python3 "$root/tools/classification_report.py" table "$work/offline_svm" "$work/offline_random_trees")
echo "$table"
# A trained classifier separates people from background on held-out scans: AP well above chance.
for run in offline_svm offline_random_trees; do
  ap=$(awk -v r="$run" '$1 == r && $2 == "classification" {print $5}' <<<"$table")
  awk -v ap="$ap" -v r="$run" 'BEGIN { if (ap == "" || ap < 0.8) { print r ": AP " ap " is below 0.8"; exit 1 } }'
done
grep -q "^offline_svm .*classification .*svm .*f1-f4, f8-f10" <<<"$table"
grep -q "^offline_random_trees .*random_trees" <<<"$table"
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  /usr/bin/python3 "$root/tools/classification_report.py" pr "$work/offline_svm" "$work/offline_random_trees" \
    --png "$work/pr.png"
  test -s "$work/pr.png"
else
  echo "python3-matplotlib not installed: plots not checked"
fi
echo "classification report: table, AP and plots checked"
