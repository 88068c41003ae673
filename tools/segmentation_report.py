#!/usr/bin/python3
"""The paper's segmentation experiment from pnlidar runs: Table 4, Fig. 14 and Fig. 12.

  segmentation_report.py table <run dir>...     Table 4: one row per run of pipelines/segmentation/*.yaml
  segmentation_report.py fig14 <run dir> --png fig14.png
                                                 runtime box plot of each clusterer with its ground removal,
                                                 from a run of pipelines/bench/clustering_all.yaml
  segmentation_report.py fig12 --pnlidar build/bin/pnlidar --output runs/fig12 --png fig12.png
                                                 runs pipelines/bench/adaptive_range.yaml for maximum ranges
                                                 of 2 m to 40 m and plots the clustering rate (Hz)

A run dir is what `pnlidar run <pipeline> --output <dir>` wrote: metrics.json, run.json and
frame_times.csv. Plots need python3-matplotlib (Debian); the table needs nothing else.
"""
import argparse
import csv
import os
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pnlidar_runs import load_run, producer_of, stage_by_name  # noqa: E402


def describe_ground(stage):
    if stage is None:
        return "none"
    p, t = stage["params"], stage["type"]
    if t == "filters.ground_z":
        return f"{p['z_min']:g} m"
    if t == "filters.ground_angle":
        return f"{p['angle_deg']:g} deg"
    if t == "filters.ground_gpf":
        return (f"GPF (segs {p['segments']}, iter {p['iterations']}, LPR {p['lpr_points']}, "
                f"seeds {p['seed_threshold']:g} m, dist {p['distance_threshold']:g} m)")
    return t


def describe_threshold(stage):
    p, t = stage["params"], stage["type"]
    if t == "clustering.adaptive":
        return f"adaptive (d step {p['delta_d']:g} m, {p['vertical_resolution_deg']:g} deg)"
    if t == "clustering.euclidean":
        return f"{p['tolerance']:g} m"
    if t == "clustering.depth":
        return f"{p['angle_deg']:g} deg"
    if t == "clustering.run":
        return f"run {p['run_threshold']:g} m, merge {p['merge_threshold']:g} m"
    return t


def table(paths):
    rows = []
    for path in paths:
        run, metrics = load_run(path)
        for name, m in metrics.items():
            if m.get("kind") != "segmentation":
                continue
            evaluator = stage_by_name(run, name)
            cluster, refined = clusterer_behind(run, evaluator["inputs"]["clusters"])
            ground = producer_of(run, cluster["inputs"]["cloud"])
            if ground is not None and not ground["type"].startswith("filters."):
                ground = None
            rows.append([
                cluster["type"].split(".")[1] + (" (pcl)" if cluster["params"].get("implementation") == "pcl" else "")
                + (" + refine" if refined else ""),
                describe_ground(ground),
                f"{cluster['params']['min_points']}/{cluster['params']['max_points']:,}",
                describe_threshold(cluster),
                f"{100 * m['precision']:.1f}% ({m['missed']} missed, {m['over_segmented']} over-, "
                f"{m['under_segmented']} under-segmented; {m['humans']} people)",
            ])
    if not rows:
        sys.exit("no segmentation metrics in " + ", ".join(paths))
    head = ["Approach", "Ground removal", "Min/Max points", "Clustering threshold", "Precision"]
    widths = [max(len(r[i]) for r in rows + [head]) for i in range(len(head))]
    for r in [head, ["-" * w for w in widths]] + rows:
        print("  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip())


def clusterer_behind(run, stream):
    """The clustering stage that made `stream`, through any clustering.refine stages, and
    whether a refinement was on the way."""
    stage, refined = producer_of(run, stream), False
    while stage["type"] == "clustering.refine":
        stage, refined = producer_of(run, stage["inputs"]["clusters"]), True
    return stage, refined


def frame_times(path):
    with open(os.path.join(path, "frame_times.csv")) as f:
        return list(csv.DictReader(f))


def method_times(run, rows):
    """Per clustering stage: per-frame ms of it plus the ground removal feeding it."""
    out = {}
    for s in run["stages"]:
        if not s["type"].startswith("clustering."):
            continue
        parts = [s["name"]]
        clusterer = s
        if s["type"] == "clustering.refine":  # the clusterer and its ground removal, then the refinement
            clusterer, _ = clusterer_behind(run, s["inputs"]["clusters"])
            parts.append(clusterer["name"])
        ground = producer_of(run, clusterer["inputs"]["cloud"])
        parts += [ground["name"]] if ground and ground["type"].startswith("filters.") else []
        label = clusterer["type"].split(".")[1] + (" (pcl)" if clusterer["params"].get("implementation") == "pcl" else "")
        label += " + refine" if s["type"] == "clustering.refine" else ""
        ms = [sum(float(r[p]) for p in parts) for r in rows if all(r[p] for p in parts)]
        out[label] = ms
    return out


def plot_box(data, ylabel, title, png, log=False):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    labels = list(data)
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.boxplot([data[k] for k in labels], labels=labels, showfliers=False)
    for i, k in enumerate(labels, start=1):
        ax.text(i, ax.get_ylim()[1], f"{statistics.mean(data[k]):.2f}", ha="center", va="bottom", fontsize=8)
    if log:
        ax.set_yscale("log")
    ax.set_ylabel(ylabel)
    ax.set_title(title, pad=18)
    ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print(f"wrote {png}")


def fig14(path, png):
    run, _ = load_run(path)
    data = method_times(run, frame_times(path))
    for k, v in data.items():
        print(f"{k:16s} median {statistics.median(v):8.3f} ms  mean {statistics.mean(v):8.3f} ms  ({len(v)} frames)")
    plot_box(data, "ms per scan (ground removal + clustering)", "Runtime of the clustering methods (Fig. 14)",
             png, log=True)


def fig12(pnlidar, output, png, frames):
    ranges = [2, 5, 8, 11, 14, 17, 20, 22, 25, 28, 40]
    pipeline = os.path.join(ROOT, "pipelines", "bench", "adaptive_range.yaml")
    data = {}
    for r in ranges:
        out = os.path.join(output, f"range_{r}")
        cmd = [pnlidar, "run", pipeline, "--set", f"cluster.max_range={r}", "--output", out, "--quiet"]
        if frames:
            cmd += ["--frames", str(frames)]
        subprocess.run(cmd, check=True)
        rows = frame_times(out)
        data[f"{r} m"] = [1000.0 / max(1e-6, float(x["cluster"]) + float(x["ground"])) for x in rows
                          if x["cluster"] and x["ground"]]
        print(f"max range {r:3d} m: median {statistics.median(data[f'{r} m']):8.1f} Hz")
    plot_box(data, "clustering rate (Hz)", "Adaptive clustering rate against the maximum range (Fig. 12)", png)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    t = sub.add_parser("table")
    t.add_argument("runs", nargs="+")
    f14 = sub.add_parser("fig14")
    f14.add_argument("run")
    f14.add_argument("--png", default="fig14.png")
    f12 = sub.add_parser("fig12")
    f12.add_argument("--pnlidar", default=os.path.join(ROOT, "build", "bin", "pnlidar"))
    f12.add_argument("--output", default=os.path.join(ROOT, "runs", "fig12"))
    f12.add_argument("--png", default="fig12.png")
    f12.add_argument("--frames", type=int, default=0)
    a = ap.parse_args()
    if a.command == "table":
        table(a.runs)
    elif a.command == "fig14":
        fig14(a.run, a.png)
    else:
        fig12(a.pnlidar, a.output, a.png, a.frames)


if __name__ == "__main__":
    main()
