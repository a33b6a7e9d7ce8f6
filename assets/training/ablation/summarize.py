#!/usr/bin/env python3
"""Mean +- sd over seeds of the joint vs stereo-only ablation (issue 13, item 8).

Reads <dir>/<arm>-s<seed>/eval-<data>.json (`geostereo eval --json` of each run's model folder;
runs/ablation.sh-style layout, default dir: this folder's results/) and prints a markdown table:
per data set and arm, the mean over seeds of the scene-mean non-occluded EPE, D1, N_init and
normal-branch errors, +- the sample standard deviation, and the seeds counted; then the paired
differences joint - stereo-only over the seeds both arms ran (the same seed draws the same pairs
in both arms, so the pairing removes the data's share of the run-to-run noise).
Usage: python3 assets/training/ablation/summarize.py [DIR]
"""
import glob
import json
import os
import statistics
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = ["synthetic_16", "synthetic_16_floor", "synthetic_16_hard", "motorcycle"]
METRICS = [("noc EPE px", lambda s: s["noc"]["epe"]), ("noc D1 %", lambda s: s["noc"]["d1"]),
           ("N_init deg", lambda s: s["n_init"]["mean"]), ("normals deg", lambda s: s["normals"]["mean"])]


def scene_mean(path, get):
    scenes = json.load(open(path))
    return sum(get(s) for s in scenes) / len(scenes)


def fmt(vals):
    if not vals:
        return "-"
    if len(vals) == 1:
        return f"{vals[0]:.3f} (1 seed)"
    return f"{statistics.mean(vals):.3f} +- {statistics.stdev(vals):.3f}"


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "results")
    print("| data | arm | seeds | " + " | ".join(m for m, _ in METRICS) + " |")
    print("|---|---|---|" + "---|" * len(METRICS))
    for data in DATA:
        for arm in ["joint", "stereo"]:
            files = sorted(glob.glob(os.path.join(root, f"{arm}-s*", f"eval-{data}.json")))
            if not files:
                continue
            seeds = ",".join(os.path.basename(os.path.dirname(f)).split("-s")[1] for f in files)
            cells = [fmt([scene_mean(f, get) for f in files]) for _, get in METRICS]
            print(f"| {data} | {arm} | {seeds} | " + " | ".join(cells) + " |")
    print()
    print("| data | joint - stereo-only, paired | seeds | " + " | ".join(m for m, _ in METRICS) + " |")
    print("|---|---|---|" + "---|" * len(METRICS))
    for data in DATA:
        run = lambda arm, seed: os.path.join(root, f"{arm}-s{seed}", f"eval-{data}.json")
        both = sorted(os.path.basename(os.path.dirname(f)).split("-s")[1] for f in glob.glob(run("joint", "*")))
        both = [k for k in both if os.path.exists(run("stereo", k))]
        if not both:
            continue
        cells = [fmt([scene_mean(run("joint", k), get) - scene_mean(run("stereo", k), get) for k in both]) for _, get in METRICS]
        print(f"| {data} | difference | {','.join(both)} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
