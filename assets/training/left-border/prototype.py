#!/usr/bin/env python3
"""The matching step's rule at the right view's left edge (numpy), on the matching prototype's
held-out scenes (6 of each kind at seed 770001, 256x384; `assets/training/matching-step/prototype.py`
renders them and predicts `raw/`, the branch's own disparity).

    python3 assets/training/left-border/prototype.py [--kinds scenes,hard,floor,dense] [--variants "A;B"] [--extra DIR ...]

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
EPE / D1 without occlusions [noc] and over every pixel with ground truth [all]."""
import os, sys
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "matching-step"))
import harness  # noqa: E402
edges, mp = harness.depth_edges(), harness.mp

RULE = {"by": "branch", "margin": 0.0}


def full_size(out, d, f=2, cn=5, border=4.0):
    """mp.full_size with the inside test on the disparity that RULE names."""
    h, w = d.shape
    out = mp.median(out, cn) if cn else out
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


def predict(il, ir, rgb, raw, **rule):
    RULE.update({"margin": 0.0, **rule})
    return edges.refine_w(il, ir, rgb, raw, gate=GATE)


def main():
    harness.compare(VARIANTS, predict, width=60)


if __name__ == "__main__":
    main()
