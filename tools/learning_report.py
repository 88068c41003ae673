#!/usr/bin/python3
"""Online learning results from pnlidar runs: Table 5, Fig. 15 and the demo's summary.

  learning_report.py rounds <run dir>            every round of every eval.learning stage: samples so far,
                                                 the experts' P+, R+, P-, R-, eq. 14's eigenvalues, AP and F1
  learning_report.py table5 <run dir>...         one row per run: the experts over all rounds (Table 5)
  learning_report.py fig15 <run dir>... --offline <run dir>... --png f.png
                                                 PR curves of each online run's first and last round against
                                                 the offline classifier (Fig. 15)
  learning_report.py summary <run dir>           the rounds, then how far the last classifier beats the first
  learning_report.py true-samples <run dir> -o f.libsvm [--strict] [--negatives-per-track N]
                                                 the learner's samples minus those the truth says are wrong
                                                 (needs eval.learning's sample_log): train on them with
                                                 `pnlidar train` to see what perfect experts would have given

A run dir is what `pnlidar run <pipeline> --output <dir>` wrote: metrics.json, run.json and, per
eval.learning stage, <stage>_round_<k>_pr.csv. Plots need python3-matplotlib (Debian).
"""
import argparse
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pnlidar_runs import load_run, read_curve, stages_of_type  # noqa: E402


def learning_stages(path):
    run, metrics = load_run(path)
    found = [(name, m) for name, m in metrics.items() if isinstance(m, dict) and m.get("kind") == "learning"]
    if not found:
        sys.exit(f"{path}: no eval.learning metrics in metrics.json")
    return run, found


def num(x, digits=3):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    return f"{x:.{digits}f}" if isinstance(x, float) else str(x)


def print_table(head, rows):
    widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h) for i, h in enumerate(head)]
    print("  ".join(h.ljust(w) for h, w in zip(head, widths)))
    for r in rows:
        print("  ".join(c.ljust(w) for c, w in zip(r, widths)))


def rounds(path):
    _, found = learning_stages(path)
    for name, m in found:
        print(f"{os.path.basename(os.path.normpath(path))}: {name}")
        head = ["round", "positives", "negatives", "P+", "R+", "P-", "R-", "lambda1", "lambda2", "AP", "F1", "gate"]
        rows = [[str(r.get("round")), num(r.get("positives")), num(r.get("negatives")), num(r.get("p_precision")),
                 num(r.get("p_recall")), num(r.get("n_precision")), num(r.get("n_recall")), num(r.get("lambda1")),
                 num(r.get("lambda2")), num(r.get("ap")), num(r.get("f1")), gate(r)] for r in m.get("rounds", [])]
        print_table(head, rows)


def gate(r):
    """The classifier's decision on the round's model, with both validation scores when it judged."""
    if r.get("accepted") is None:
        return "-"
    word = "used" if r["accepted"] else "REFUSED"
    old, new = r.get("gate_score_old"), r.get("gate_score_new")
    if old is None or new is None:
        return f"{word} ({r.get('gate_reason')})"
    return f"{word} ({old:.4f} -> {new:.4f})"


def in_use_at_end(m):
    """The last scored round whose model was used (a refused one never classified a frame)."""
    used = [r for r in scored_rounds(m) if r.get("accepted") is not False]
    return used[-1] if used else None


def learner_quota(run):
    found = stages_of_type(run, "learning.")
    if not found:
        return "?"
    p = found[0]["params"]
    return f"{p.get('round_positives', '?')}/{p.get('round_negatives', '?')}"


def table5(paths):
    head = ["run", "retrain every", "rounds", "P+", "R+", "P-", "R-", "lambda1", "lambda2", "recall counts"]
    rows = []
    for path in paths:
        run, found = learning_stages(path)
        for name, m in found:
            o = m.get("overall", {})  # every round >= 0, counted by eval.learning itself
            rows.append([os.path.basename(os.path.normpath(path)), learner_quota(run), str(o.get("rounds")),
                         num(o.get("p_precision")), num(o.get("p_recall")), num(o.get("n_precision")),
                         num(o.get("n_recall")), num(o.get("lambda1")), num(o.get("lambda2")),
                         m.get("recall_counts", "?")])
    print_table(head, rows)


def scored_rounds(m):
    return [r for r in m.get("rounds", []) if r.get("ap") is not None]


def simulated_scenes(run):
    """The (scenario file, idle motion) of each simulator source: runs with equal ones saw the same world."""
    return sorted((os.path.basename(str(s.get("params", {}).get("scenario"))), str(s.get("params", {}).get("idle_motion")))
                  for s in stages_of_type(run, "sources.simulator"))


def fig15(paths, offline, png, title):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit("matplotlib is missing: apt-get install python3-matplotlib")
    fig, axes = plt.subplots(1, len(paths), figsize=(5.2 * len(paths), 4.6), squeeze=False)
    # Each offline classifier was scored on its own scans: drawn only beside runs of the same scene.
    offline_curves = []
    for off in offline or []:
        offline_run, metrics = load_run(off)
        m = metrics.get("classification")
        if not isinstance(m, dict) or m.get("kind") != "classification":
            sys.exit(f"{off}: no 'classification' evaluator in metrics.json")
        offline_curves.append((simulated_scenes(offline_run), read_curve(os.path.join(off, "classification_pr.csv")), m))
    for ax, path in zip(axes[0], paths):
        run, found = learning_stages(path)
        name, m = found[0]
        done = scored_rounds(m)
        if not done:
            sys.exit(f"{path}: no round was scored on a test set")
        for r, style in ((done[0], "--"), (done[-1], "-")):
            curve = os.path.join(path, f"{name}_round_{r['round']}_pr.csv")
            recall, precision = read_curve(curve)
            ax.plot(recall, precision, style, label=f"online, round {r['round']}: AP {r['ap']:.3f}")
        for scenes, (recall, precision), om in offline_curves:
            if scenes == simulated_scenes(run):
                ax.plot(recall, precision, ":", label=f"offline, 1,000 labels: AP {om['ap']:.3f}")
        ax.set_title(os.path.basename(os.path.normpath(path)))
        ax.set_xlim(0, 1)
        ax.set_ylim(0, 1.02)
        ax.set_xlabel("recall")
        ax.set_ylabel("precision")
        ax.grid(alpha=0.3)
        ax.legend(loc="lower left", fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print(f"wrote {png}")


def summary(path):
    rounds(path)
    _, found = learning_stages(path)
    for name, m in found:
        done = scored_rounds(m)
        if len(done) < 2:
            print(f"{name}: fewer than two rounds were scored; nothing to compare")
            continue
        first, last = done[0], in_use_at_end(m)
        refused = sum(1 for r in done if r.get("accepted") is False)
        if refused:
            print(f"\n{name}: the gate refused {refused} of {len(done)} rounds' models (their AP is shown all the same)")
        gain = last["ap"] - first["ap"]
        verdict = "beats" if gain > 0 else "falls short of"
        print(f"\n{name}: the final classifier (round {last['round']}, {last.get('positives')} + "
              f"{last.get('negatives')} samples) {verdict} the initial one (round {first['round']}, "
              f"{num(first.get('positives'))} + {num(first.get('negatives'))} labelled by hand) by "
              f"{abs(gain):.3f} AP: {first['ap']:.3f} -> {last['ap']:.3f}; F1 {num(first.get('f1'))} -> "
              f"{num(last.get('f1'))}")


def true_samples(path, out, strict, negatives_per_track):
    """Keeps the hand labels and the expert samples that eval.learning's sample log found true."""
    run, _ = learning_stages(path)
    learners = stages_of_type(run, "learning.")
    logs = [f for f in os.listdir(path) if f.endswith("_samples.csv")]
    if len(learners) != 1 or len(logs) != 1:
        sys.exit(f"{path}: needs one learning.* stage and one <stage>_samples.csv "
                 f"(run with --set <eval.learning stage>.sample_log=true); found {len(learners)} and {logs}")
    rows_path = os.path.join(path, "samples", learners[0]["name"] + ".libsvm")
    origins_path = os.path.join(path, "samples", learners[0]["name"] + ".origins.csv")
    verdict = {}
    with open(os.path.join(path, logs[0])) as f:
        for r in csv.DictReader(f):
            check = r["check"]
            # Strict: a negative that overlaps a person at all (a part of one) is not true.
            if strict and check == "true" and int(r["label"]) < 0 and float(r.get("human_iou") or 0) > 0:
                check = "part_of_person"
            verdict[(r["port"][0], r["sequence"], r["cluster"])] = check
    with open(rows_path) as f:
        rows = f.read().splitlines()
    with open(origins_path) as f:
        origins = list(csv.DictReader(f))
    if len(rows) != len(origins):
        sys.exit(f"{rows_path}: {len(rows)} rows but {len(origins)} origins")
    kept, counts, per_track = [], {}, {}
    for row, o in zip(rows, origins):
        check = "true" if o["expert"] == "truth" else verdict.get((o["expert"][:1], o["sequence"], o["cluster"]), "unlogged")
        if check == "true" and negatives_per_track and o["expert"] != "truth" and row.startswith("-1"):
            per_track[o["track"]] = per_track.get(o["track"], 0) + 1
            if per_track[o["track"]] > negatives_per_track:
                check = "over_track_cap"
        counts[(o["expert"], check)] = counts.get((o["expert"], check), 0) + 1
        if check == "true":
            kept.append(row)
    with open(out, "w") as f:
        f.write("\n".join(kept) + "\n")
    with open(rows_path + ".json") as f, open(out + ".json", "w") as g:
        g.write(f.read())
    for (expert, check), n in sorted(counts.items()):
        print(f"{expert:>8} {check:<12} {n}")
    print(f"wrote {out}: {len(kept)} of {len(rows)} samples")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    sub.add_parser("rounds").add_argument("run")
    sub.add_parser("summary").add_argument("run")
    sub.add_parser("table5").add_argument("runs", nargs="+")
    t = sub.add_parser("true-samples")
    t.add_argument("run")
    t.add_argument("-o", "--output", required=True)
    t.add_argument("--strict", action="store_true", help="also leave out negatives that overlap a person at all")
    t.add_argument("--negatives-per-track", type=int, default=0,
                   help="keep at most this many negatives of one track (0: all)")
    p = sub.add_parser("fig15")
    p.add_argument("runs", nargs="+")
    p.add_argument("--offline", nargs="+", help="runs of an offline baseline (pipelines/learning/offline_*.yaml); "
                                                "each is drawn beside the online runs of its scene")
    p.add_argument("--png", required=True)
    p.add_argument("--title", default="Online learning: first and last round against the offline classifier")
    a = ap.parse_args()
    if a.command == "rounds":
        rounds(a.run)
    elif a.command == "summary":
        summary(a.run)
    elif a.command == "table5":
        table5(a.runs)
    elif a.command == "true-samples":
        true_samples(a.run, a.output, a.strict, a.negatives_per_track)
    else:
        fig15(a.runs, a.offline, a.png, a.title)


if __name__ == "__main__":
    main()
