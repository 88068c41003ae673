#!/usr/bin/python3
"""Classification results from pnlidar runs: the offline baseline and Fig. 16.

  classification_report.py table <run dir>...            one row per classification evaluator:
                                                          classifier, feature set, AP, F1, P, R, counts
                                                          and AP per range band
  classification_report.py pr <run dir>... --png f.png   the runs' precision-recall curves in one plot
                                                          (Fig. 16 from the pipelines/classification/fig16_*)
  classification_report.py markdown <run dir>...         the table as Markdown, for docs/

A run dir is what `pnlidar run <pipeline> --output <dir>` wrote: metrics.json, run.json and, per
eval.classification stage, <stage>_pr.csv. Plots need python3-matplotlib (Debian).
"""
import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pnlidar_runs import load_run, read_curve, stages_of_type  # noqa: E402


def feature_set(run):
    found = stages_of_type(run, "features.")
    if not found:
        return "?", 0
    names = found[0]["params"].get("set", [])
    return describe_set(names), len(names)


def describe_set(names):
    """f1,f2,f3,f4,f8,f9,f10 -> f1-f4, f8-f10 (the paper's notation)."""
    numbers = sorted(int(n[1:]) for n in names if n.startswith("f") and n[1:].isdigit())
    runs, start = [], None
    for i, n in enumerate(numbers):
        if start is None:
            start = n
        if i + 1 == len(numbers) or numbers[i + 1] != n + 1:
            runs.append(f"f{start}" if start == n else f"f{start}-f{n}")
            start = None
    return ", ".join(runs)


def classifier_of(run):
    found = stages_of_type(run, "classifiers.")
    return found[0]["type"].split(".", 1)[1] if found else "?"


def rows(paths):
    out = []
    for path in paths:
        run, metrics = load_run(path)
        fs, _ = feature_set(run)
        for stage, m in metrics.items():
            if not isinstance(m, dict) or m.get("kind") != "classification":
                continue
            out.append({"run": os.path.basename(os.path.normpath(path)), "stage": stage, "dir": path,
                        "classifier": classifier_of(run), "features": fs, "m": m})
    if not out:
        sys.exit("no classification metrics in " + ", ".join(paths))
    return out


def fmt(x, digits=3):
    return "-" if x is None else f"{x:.{digits}f}"


def band_names(rs):
    names = []
    for r in rs:
        for b in r["m"].get("bands", {}):
            if b not in names:
                names.append(b)
    return names


def table(paths, markdown=False):
    rs = rows(paths)
    bands = band_names(rs)
    head = ["run", "evaluator", "classifier", "features", "AP", "F1", "precision", "recall", "tp", "fp", "fn"] + \
        [f"AP {b} m" for b in bands]
    lines = []
    for r in rs:
        m = r["m"]
        cells = [r["run"], r["stage"], r["classifier"], r["features"], fmt(m.get("ap")), fmt(m.get("f1")),
                 fmt(m.get("precision")), fmt(m.get("recall")), str(m.get("tp")), str(m.get("fp")),
                 str(m.get("fn"))]
        cells += [fmt(m.get("bands", {}).get(b, {}).get("ap")) for b in bands]
        lines.append(cells)
    if markdown:
        print("| " + " | ".join(head) + " |")
        print("|" + "|".join("---" for _ in head) + "|")
        for cells in lines:
            print("| " + " | ".join(cells) + " |")
        return
    widths = [max(len(h), *(len(c[i]) for c in lines)) for i, h in enumerate(head)]
    print("  ".join(h.ljust(w) for h, w in zip(head, widths)))
    for cells in lines:
        print("  ".join(c.ljust(w) for c, w in zip(cells, widths)))


def pr_plot(paths, png, title, evaluator):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit("matplotlib is missing: apt-get install python3-matplotlib")
    fig, ax = plt.subplots(figsize=(6, 5))
    for r in rows(paths):
        if evaluator and r["stage"] != evaluator:
            continue
        csv_path = os.path.join(r["dir"], f"{r['stage']}_pr.csv")
        if not os.path.exists(csv_path):
            sys.exit(f"{csv_path}: missing (was the run made with --output?)")
        recall, precision = read_curve(csv_path)
        m = r["m"]
        ax.plot(recall, precision, label=f"({r['features']}) {r['classifier']}: AP {m['ap']:.3f}, F1 {m['f1']:.3f}")
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1.02)
    ax.set_xlabel("recall")
    ax.set_ylabel("precision")
    ax.grid(alpha=0.3)
    ax.set_title(title)
    ax.legend(loc="lower left", fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print(f"wrote {png}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    for name in ("table", "markdown"):
        sub.add_parser(name).add_argument("runs", nargs="+")
    p = sub.add_parser("pr")
    p.add_argument("runs", nargs="+")
    p.add_argument("--png", required=True)
    p.add_argument("--title", default="Precision-recall, held-out scans")
    p.add_argument("--evaluator", default="classification",
                   help="the eval.classification stage to plot (default: classification; '' for all)")
    a = ap.parse_args()
    if a.command == "pr":
        pr_plot(a.runs, a.png, a.title, a.evaluator)
    else:
        table(a.runs, markdown=a.command == "markdown")


if __name__ == "__main__":
    main()
