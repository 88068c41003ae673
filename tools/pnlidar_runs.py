"""Reading the folders `pnlidar run --output <dir>` writes (run.json, metrics.json), for the
report tools next to this file."""
import csv
import json
import os
import sys


def load_run(path):
    """(run.json, metrics.json) of a run folder; exits with a message naming the folder."""
    try:
        with open(os.path.join(path, "run.json")) as f:
            run = json.load(f)
        with open(os.path.join(path, "metrics.json")) as f:
            metrics = json.load(f)
    except OSError as e:
        sys.exit(f"{path}: not a pnlidar run folder ({e.strerror}: {e.filename})")
    except json.JSONDecodeError as e:
        sys.exit(f"{path}: unreadable run files ({e})")
    return run, metrics


def stage_by_name(run, name):
    for s in run["stages"]:
        if s["name"] == name:
            return s
    return None


def producer_of(run, stream):
    """The stage whose output is `stream` ("<stage>.<port>")."""
    return stage_by_name(run, stream.split(".")[0])


def stages_of_type(run, prefix):
    return [s for s in run["stages"] if s["type"].startswith(prefix)]


def read_curve(path):
    """(recall, precision) lists from a <stage>_pr.csv an evaluator wrote."""
    recall, precision = [], []
    with open(path) as f:
        for row in csv.DictReader(f):
            recall.append(float(row["recall"]))
            precision.append(float(row["precision"]))
    return recall, precision
