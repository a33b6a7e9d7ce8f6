#!/usr/bin/env python3
"""SGM's penalties at the matching step's coarse level (numpy), on the matching prototype's
held-out scenes (6 of each kind at seed 770001, 256x384; `assets/training/matching-step/prototype.py`
renders them and predicts `raw/`, the branch's own disparity).

    python3 assets/training/coarse-sgm/prototype.py [--kinds scenes,hard,floor,dense] [--variants "A;B"] [--extra DIR ...]

Both levels run SGM with P1 = 0.04 and P2 = 0.8 (on census costs in 0 .. 1), chosen for the band
alone (assets/training/README.md, "The matching step") before the coarse level, its prior and
the depth-edge gate existed. The variants change the coarse level's pair only; the band keeps
its own. Everything else is predict's step (the depth-edges prototype's 3 x 3 gate); the first
variant is predict as it is. `--extra` adds other folders with im0/im1/disp0/mask0nocc and raw/
(reported only, never used to choose: Motorcycle). Prints EPE / D1 without occlusions [noc] and
over every pixel with ground truth [all]."""
import os, sys
import numpy as np
from scipy.ndimage import maximum_filter, minimum_filter

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "matching-step"))
import harness  # noqa: E402
edges, mp = harness.depth_edges(), harness.mp


def coarse(il, ir, d, p1, p2, win=3, lo=2.0, hi=6.0, lam=0.3, f=2, tau=4.0):
    """Predict's coarse level (the 3 x 3 depth-edge gate) with SGM's penalties p1, p2."""
    lv = mp.coarse_level(il, ir, d, 64, f, tau, 2)
    sd = mp.box(d, f) / f
    jump = maximum_filter(sd, win, mode="nearest") - minimum_filter(sd, win, mode="nearest")
    g = 1 - np.clip((jump - lo) / (hi - lo), 0, 1)
    out = lv["middle"] + mp.vertex(mp.sgm(lv["c"] + lam * g * lv["prior"], lv["middle"], p1, p2))
    return mp.full_size(out, d, f, 5)


def predict(il, ir, rgb, raw, p1, p2):
    base = np.round(np.maximum(coarse(il, ir, raw, p1, p2), 0)).astype(int)
    cl, cr = mp.census(il, 3), mp.census(ir, 3)
    out = base + mp.vertex(mp.sgm(mp.band_costs(cl, cr, base, 5), base, 0.04, 0.8))
    out = np.maximum(mp.median(out, 11), 0)
    return np.maximum(edges.guided.filtered(out, rgb, r=2, sigma=0.12, dil=4, t=1.0), 0)


VARIANTS = {
    "P1 0.04, P2 0.8 (predict)": dict(p1=0.04, p2=0.8),
    "P1 0.02, P2 0.8": dict(p1=0.02, p2=0.8),
    "P1 0.08, P2 0.8": dict(p1=0.08, p2=0.8),
    "P1 0.04, P2 0.5": dict(p1=0.04, p2=0.5),
    "P1 0.04, P2 1.2": dict(p1=0.04, p2=1.2),
    "P1 0.08, P2 1.2": dict(p1=0.08, p2=1.2),
}


def main():
    harness.compare(VARIANTS, predict, width=36)


if __name__ == "__main__":
    main()
