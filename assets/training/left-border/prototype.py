#!/usr/bin/env python3
"""The matching step's rule at the right view's left edge (numpy), on the matching prototype's
held-out scenes (6 of each kind at seed 770001, 256x384; `assets/training/matching-step/prototype.py`
renders them and predicts `raw/`, the branch's own disparity).

    python3 assets/training/left-border/prototype.py [--kinds scenes,hard,floor,dense] [--variants "A;B"] [--extra DIR ...] [--all-pixels]

Predict keeps the branch's disparity D where its match x - D falls within 4 px of the right view's
left edge (`BORDER`): there the right view cannot decide, and the coarse level's answer would be
the best of mismatches. But where the branch is too near, the rule keeps it on columns that the
right view does see (Motorcycle's left wall: ground truth 9-12 px, the branch 25-28, so the rule
holds 29 columns and the band of +-5 around them cannot reach the wall). The variants decide
"inside" by another disparity: the coarse level's (`coarse`), or whichever of the two puts the
match further inside (`either`: min(D, coarse)), with an optional margin.

Everything else is predict's step (the depth-edges prototype's `refine_w` with the chosen 3 x 3
gate); the first variant is predict as it is. `--extra` adds other folders with
im0/im1/disp0/mask0nocc and raw/ (reported only, never used to choose: Motorcycle). Prints
non-occluded EPE / D1 (with `--all-pixels`: every pixel with ground truth)."""
import argparse, glob, os, sys
import numpy as np
from PIL import Image

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "depth-edges"))
sys.path.insert(0, os.path.join(here, "..", "matching-step"))
import prototype as mp  # noqa: E402  (the matching prototype, as the depth-edges one imports it)
from prototype import grey, nonoccluded, pfm, report, score, median  # noqa: E402
import importlib.util  # noqa: E402
spec = importlib.util.spec_from_file_location("edges", os.path.join(here, "..", "depth-edges", "prototype.py"))
edges = importlib.util.module_from_spec(spec)
spec.loader.exec_module(edges)

RULE = {"by": "branch", "margin": 0.0}


def full_size(out, d, f=2, cn=5, border=4.0):
    """mp.full_size with the inside test on the disparity that RULE names."""
    h, w = d.shape
    out = median(out, cn) if cn else out
    up = np.repeat(np.repeat(out, f, 0), f, 1)[:h, :w] * f
    by = {"branch": d, "coarse": up, "either": np.minimum(d, up)}[RULE["by"]]
    inside = np.clip(np.arange(w)[None, :] - by - border - RULE["margin"], 0, 1)
    return d + (up - d) * inside


edges.full_size = full_size
GATE = dict(win=3, lo=2, hi=6)
VARIANTS = {
    "the branch decides (predict)": dict(by="branch"),
    "the coarse level decides": dict(by="coarse"),
    "either: min(D, coarse)": dict(by="either"),
    "the coarse level decides, margin 4": dict(by="coarse", margin=4.0),
    "either, margin 4": dict(by="either", margin=4.0),
}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--kinds", default="scenes,hard,floor,dense")
    ap.add_argument("--work", default="/tmp/matching-step")
    ap.add_argument("--variants", default=";".join(VARIANTS), help="names separated by ;")
    ap.add_argument("--extra", nargs="*", default=[], help="other folders with im0/im1/disp0/mask0nocc and raw/ (reported only)")
    ap.add_argument("--all-pixels", action="store_true", help="score every pixel with ground truth, occluded ones included")
    a = ap.parse_args()
    chosen = {k: VARIANTS[k] for k in a.variants.split(";")}
    sets = [(kind, sorted(glob.glob(os.path.join(a.work, kind, "*/")))) for kind in a.kinds.split(",") if kind]
    sets += [(os.path.basename(e.rstrip("/")), [e.rstrip("/") + "/"]) for e in a.extra]
    for title, folders in sets:
        rows = {}
        for folder in folders:
            rgb = np.asarray(Image.open(folder + "im0.png").convert("RGB"), np.float64) / 255
            il, ir, raw = grey(folder + "im0.png"), grey(folder + "im1.png"), pfm(folder + "raw/disparity.pfm")
            gt = pfm(folder + "disp0.pfm")
            g = np.where(np.isfinite(gt), gt, 0)
            masks = {"noc": nonoccluded(folder, gt), "all": np.isfinite(gt)}
            for k, v in chosen.items():
                RULE.update({"margin": 0.0, **v})
                out = edges.refine_w(il, ir, rgb, raw, gate=GATE)
                for mk, m in masks.items():
                    rows.setdefault(f"{k} [{mk}]", []).append(score(out, g, m))
        report(f"{title} ({len(folders)} pairs; non-occluded [noc] and all [all] EPE px / D1 %)", rows, width=60)


if __name__ == "__main__":
    main()
