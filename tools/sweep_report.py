#!/usr/bin/env python3
"""Tables and plots of a pnlidar sweep (what `pnlidar report <sweep dir>` runs).

Reads <sweep dir>/sweep.json and each cell's cell.json, metrics.json, timings.json and
frame_times.csv, finished or not, and writes:
  results.csv   a row per cell: its status, a column per axis and per metric;
  results.md    per combination of the non-seed axes, each metric's mean +- standard deviation
                over the seeds that finished, the best of each column in bold;
  metric_<m>.png          a bar per combination, the seeds' spread as error bars and dots;
  timing_<stage>.png      box plots of that stage's per-frame times, a box per combination
                          (the paper's Fig. 14).
A metric is a dotted path into metrics.json, then timings.json; a list is indexed by number.
"""
import argparse
import csv
import json
import math
import os
import re
import statistics
import sys

# Metrics where a smaller value is better, by name; everything else is "higher is better".
LOWER_IS_BETTER = re.compile(r"(_ms|_s$|seconds|time|miss|under_segmented|over_segmented|(^|[._])(fp|fn)($|[._])"
                             r"|switch|fragment|error|rmse|motp|latency|wall)", re.IGNORECASE)


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def lookup(doc, path):
    node = doc
    for part in path.split("."):
        if isinstance(node, dict) and part in node:
            node = node[part]
        elif isinstance(node, list) and part.isdigit() and int(part) < len(node):
            node = node[int(part)]
        else:
            return None
    if isinstance(node, bool):
        return 1.0 if node else 0.0
    return float(node) if isinstance(node, (int, float)) else None


def metric_value(cell_dir, path):
    for name in ("metrics.json", "timings.json"):
        doc = read_json(os.path.join(cell_dir, name))
        if doc is not None:
            v = lookup(doc, path)
            if v is not None:
                return v
    return None


def load(sweep_dir):
    sweep = read_json(os.path.join(sweep_dir, "sweep.json"))
    if sweep is None:
        sys.exit(f"{sweep_dir}: no readable sweep.json; give the --output folder of `pnlidar sweep`")
    cells = []
    for c in sweep["cells"]:
        d = os.path.join(sweep_dir, "cells", c["name"])
        rec = read_json(os.path.join(d, "cell.json")) or {}
        status = rec.get("status", "not started")
        values = {m: (metric_value(d, m) if status == "done" else None) for m in sweep["metrics"]}
        cells.append({"name": c["name"], "axes": c["axes"], "dir": d, "status": status,
                      "seconds": rec.get("seconds"), "values": values})
    return sweep, cells


def write_csv(sweep, cells, out):
    axes = [a["name"] for a in sweep["axes"]]
    with open(os.path.join(out, "results.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["cell", "status"] + axes + sweep["metrics"] + ["seconds"])
        for c in cells:
            vals = ["" if c["values"][m] is None else repr(c["values"][m]) for m in sweep["metrics"]]
            secs = "" if c["seconds"] is None else f"{c['seconds']:.3f}"
            w.writerow([c["name"], c["status"]] + [c["axes"].get(a, "") for a in axes] + vals + [secs])


def groups_of(sweep, cells):
    """Cells by their non-seed axis values, in sweep order."""
    keys = [a["name"] for a in sweep["axes"] if not a.get("seeds")]
    groups = {}
    for c in cells:
        groups.setdefault(tuple(c["axes"].get(k, "") for k in keys), []).append(c)
    return keys, groups


def stats(values):
    vs = [v for v in values if v is not None and math.isfinite(v)]
    if not vs:
        return None
    return statistics.fmean(vs), (statistics.stdev(vs) if len(vs) > 1 else 0.0), len(vs)


def fmt(v):
    if v == 0:
        return "0"
    if abs(v) < 1e-3 or abs(v) >= 1e9:
        return f"{v:.2e}"
    return f"{v:.4g}" if abs(v) < 1e3 else f"{v:.1f}"


def write_md(sweep, cells, out):
    keys, groups = groups_of(sweep, cells)
    metrics = sweep["metrics"]
    seeds = any(a.get("seeds") for a in sweep["axes"])
    table = {g: [stats([c["values"][m] for c in cs]) for m in metrics] for g, cs in groups.items()}
    best = []
    for i, m in enumerate(metrics):
        means = [t[i][0] for t in table.values() if t[i] is not None]
        best.append(None if not means else (min(means) if LOWER_IS_BETTER.search(m) else max(means)))
    done = sum(c["status"] == "done" for c in cells)
    lines = [f"# {sweep.get('name', 'sweep')}", ""]
    if sweep.get("description"):
        lines += [sweep["description"].strip(), ""]
    lines += [f"{done} of {len(cells)} cells done." + (" Each value is the mean ± standard deviation over the seeds "
              "that finished (n)." if seeds else "") + " The best of each column is in bold (lower is better for "
              "times, misses and errors; higher for the rest).", ""]
    lines.append("| " + " | ".join(keys + metrics + ["cells done"]) + " |")
    lines.append("|" + "---|" * (len(keys) + len(metrics) + 1))
    for g, cs in groups.items():
        row = list(g)
        for i, s in enumerate(table[g]):
            if s is None:
                row.append("—")
                continue
            text = fmt(s[0]) + (f" ± {fmt(s[1])} ({s[2]})" if seeds else "")
            row.append(f"**{text}**" if best[i] is not None and s[0] == best[i] else text)
        row.append(f"{sum(c['status'] == 'done' for c in cs)}/{len(cs)}")
        lines.append("| " + " | ".join(row) + " |")
    failed = [c for c in cells if c["status"] in ("failed", "killed")]
    if failed:
        lines += ["", "Failed or stopped: " + ", ".join(f"{c['name']} ({c['status']})" for c in failed) + "."]
    with open(os.path.join(out, "results.md"), "w") as f:
        f.write("\n".join(lines) + "\n")


def labels_of(keys, groups):
    """Plot labels: the values of the axes that vary, joined by '/'."""
    varying = [i for i in range(len(keys)) if len({g[i] for g in groups}) > 1]
    return ["/".join(g[i] for i in varying) if varying else "all" for g in groups]


def safe(name):
    return re.sub(r"[^A-Za-z0-9_.+-]", "_", name)


def plot_metrics(sweep, cells, out, plt):
    keys, groups = groups_of(sweep, cells)
    labels = labels_of(keys, list(groups))
    for m in sweep["metrics"]:
        per_group = [[c["values"][m] for c in cs if c["values"][m] is not None] for cs in groups.values()]
        if not any(per_group):
            continue
        fig, ax = plt.subplots(figsize=(max(4, 0.7 * len(labels) + 2), 4))
        means = [statistics.fmean(v) if v else 0 for v in per_group]
        spread = [statistics.stdev(v) if len(v) > 1 else 0 for v in per_group]
        ax.bar(range(len(labels)), means, yerr=spread, capsize=4, color="#7aa6c2")
        for i, v in enumerate(per_group):
            ax.scatter([i] * len(v), v, color="#1f3b4d", s=12, zorder=3)
        ax.set_xticks(range(len(labels)), labels, rotation=30, ha="right")
        ax.set_ylabel(m)
        ax.set_title(f"{m} ({'mean, seed spread' if any(len(v) > 1 for v in per_group) else 'per cell'})")
        fig.tight_layout()
        fig.savefig(os.path.join(out, f"metric_{safe(m)}.png"), dpi=110)
        plt.close(fig)


def frame_times(cell_dir):
    try:
        with open(os.path.join(cell_dir, "frame_times.csv")) as f:
            rows = list(csv.DictReader(f))
    except OSError:
        return {}
    cols = {}
    for r in rows:
        for k, v in r.items():
            if k in ("frame", "background_tasks") or v in (None, ""):
                continue
            cols.setdefault(k, []).append(float(v))
    return cols


def plot_timings(sweep, cells, out, plt):
    keys, groups = groups_of(sweep, cells)
    labels = labels_of(keys, list(groups))
    pooled = []  # per group: stage -> times over its finished cells
    for cs in groups.values():
        merged = {}
        for c in cs:
            if c["status"] != "done":
                continue
            for stage, times in frame_times(c["dir"]).items():
                merged.setdefault(stage, []).extend(times)
        pooled.append(merged)
    stages = sorted({s for p in pooled for s in p})
    for stage in stages:
        data = [p.get(stage, []) for p in pooled]
        shown = [(l, d) for l, d in zip(labels, data) if d]
        if not shown:
            continue
        fig, ax = plt.subplots(figsize=(max(4, 0.7 * len(shown) + 2), 4))
        ax.boxplot([d for _, d in shown], showfliers=False)
        ax.set_xticks(range(1, len(shown) + 1), [l for l, _ in shown], rotation=30, ha="right")
        ax.set_ylabel("ms per frame (box: quartiles; whiskers: 1.5 IQR)")
        ax.set_title(f"{stage}: time per frame", fontsize=10)
        fig.tight_layout()
        fig.savefig(os.path.join(out, f"timing_{safe(stage)}.png"), dpi=110)
        plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sweep_dir")
    ap.add_argument("--output", "-o", help="where to write (default: the sweep folder)")
    ap.add_argument("--no-plots", action="store_true", help="tables only")
    a = ap.parse_args()
    out = a.output or a.sweep_dir
    os.makedirs(out, exist_ok=True)
    sweep, cells = load(a.sweep_dir)
    write_csv(sweep, cells, out)
    write_md(sweep, cells, out)
    made = ["results.csv", "results.md"]
    if not a.no_plots:
        try:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            sys.exit("matplotlib is missing (Debian: python3-matplotlib); --no-plots writes the tables alone")
        plot_metrics(sweep, cells, out, plt)
        plot_timings(sweep, cells, out, plt)
        made.append("PNG plots")
    done = sum(c["status"] == "done" for c in cells)
    print(f"{out}: {', '.join(made)} for {done} of {len(cells)} cells done")


if __name__ == "__main__":
    main()
