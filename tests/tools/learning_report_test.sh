#!/usr/bin/env bash
# A short online-learning run (the demo's pipeline on 600 learning scans and 8 held-out ones,
# rounds of 10 + 10, places still for 20 s instead of 60 s so that a minute gives negatives),
# then tools/learning_report.py on it: every round is listed with its experts, AP and the gate's
# decision, the summary compares the first round with the last one whose model was used, and
# Table 5's row is printed.
set -euo pipefail
pnlidar="$1"; root="$2"; work="$3"
rm -rf "$work" && mkdir -p "$work"
"$pnlidar" run "$root/pipelines/demo.yaml" --quiet --output "$work/online" \
  --set "source.segments=[[0, 600, 1], [7200, 8, 96]]" --set "seed_labels.sequence_range=[0, 599]" \
  --set learner.round_positives=10 --set learner.round_negatives=10 --set learner.max_rounds=3 \
  --set classify.grid_search=false --set classify.model_lag=1 --set learning.sample_log=true \
  --set n_expert.min_still_time=20
test -s "$work/online/learning_round_0_pr.csv"
test -s "$work/online/samples/learner.libsvm"
# Every expert sample is in the log with its verdict.
head -1 "$work/online/learning_samples.csv" | grep -q "^round,port,frame,sequence,cluster,track,label,check"
test "$(wc -l < "$work/online/learning_samples.csv")" -gt 20
summary=$(/usr/bin/python3 "$root/tools/learning_report.py" summary "$work/online")
echo "$summary"
# Round 0 is the 5 + 5 hand labels; rounds 1 and 2 each added at least 10 + 10 (the experts
# give a trajectory's samples at once, so a round may take more), and each was scored. Round 0's
# model is used as there is none before it; the gate judged rounds 1 and 2 on the held-back
# samples, with both scores shown.
grep -Eq "^0 +5 +5 .* [01]\.[0-9]{3} +[01]\.[0-9]{3} +used \(no model in use\) *$" <<<"$summary"
judged='(used|REFUSED) \(-?[0-9]+\.[0-9]{4} -> -?[0-9]+\.[0-9]{4}\) *$'
grep -Eq "^1 .* $judged" <<<"$summary" && grep -Eq "^2 .* $judged" <<<"$summary" \
  || { echo "the gate's decisions on rounds 1 and 2 are not shown"; exit 1; }
p1=$(awk '$1 == "1" {print $2}' <<<"$summary"); p2=$(awk '$1 == "2" {print $2}' <<<"$summary")
test "$p1" -ge 15 && test "$p2" -ge $((p1 + 10)) || { echo "rounds 1 and 2 have $p1 and $p2 positives"; exit 1; }
# The final classifier is the last round whose model the gate let in.
last=$(awk '$1 ~ /^[0-9]+$/ && / used \(/ {r = $1; p = $2} END {print r, p}' <<<"$summary")
read -r last_round last_positives <<<"$last"
grep -Eq "the final classifier \(round $last_round, $last_positives \+ [0-9]+ samples\) (beats|falls short of) the initial one \(round 0, 5 \+ 5 labelled by hand\) by [0-9.]+ AP" <<<"$summary" \
  || { echo "the summary does not compare round $last_round (the last used) with round 0"; exit 1; }
table=$(/usr/bin/python3 "$root/tools/learning_report.py" table5 "$work/online")
echo "$table"
grep -q "^online " <<<"$table"
echo "learning report: rounds, summary and Table 5 checked"
