#!/usr/bin/env python3
"""The coarse level's occlusions from a left-right check (numpy), on the matching prototype's
held-out scenes (6 of each kind at seed 770001, 256x384; `assets/training/matching-step/prototype.py`
renders them and predicts `raw/`, the branch's own disparity).

    python3 assets/training/lr-gate/prototype.py [--kinds scenes,hard,floor,dense] [--variants "A;B"] [--extra DIR ...]

The depth-edge gate (`subpixel::prior_weight`) lets census decide next to the branch's depth
edges. A wider gate gains more where the background shows (non-occluded pixels) and loses on the
occluded ones, where census cannot match and the branch's extrapolation was the better guess
(assets/training/README.md, "The coarse prior next to the branch's depth edges"). Here the
occluded pixels come from the views themselves: the coarse level also matches the right view
against the left (census and SGM on the mirrored views, no prior), and a left pixel whose coarse
match lands on a right pixel of another disparity (more than `t` coarse px apart) is occluded.
There the full prior stays; elsewhere the wide gate applies. The first coarse pass (the left
view with the wide gate) gives the disparity that is checked; the second uses the new weights.

Everything else is predict's step (the depth-edges prototype's `refine_w`); the first variant is
predict as it is. `--extra` adds other folders with im0/im1/disp0/mask0nocc and raw/ (reported
only, never used to choose: Motorcycle). Prints non-occluded and all-pixel EPE / D1."""
import os, sys
import numpy as np
from scipy.ndimage import maximum_filter, minimum_filter

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "matching-step"))
import harness  # noqa: E402
edges, mp = harness.depth_edges(), harness.mp


def weights(sd, win, lo, hi):
    jump = maximum_filter(sd, win, mode="nearest") - minimum_filter(sd, win, mode="nearest")
    return 1 - np.clip((jump - lo) / (hi - lo), 0, 1)


def right_coarse(il, ir, f=2, max_disp=64, cr=2):
    """The right view's coarse disparity (census, SGM, the vertex; no prior), from the mirrored
    views: the mirrored right view is the left one of that pair."""
    lv = mp.coarse_level(ir[:, ::-1], il[:, ::-1], np.zeros_like(il), max_disp, f, 4.0, cr)
    out = lv["middle"] + mp.vertex(mp.sgm(lv["c"], lv["middle"], 0.04, 0.8))
    return out[:, ::-1]


def inconsistent(dl, dr, t):
    """Left coarse pixels whose match x - dl lands outside the view or on a right pixel whose
    disparity differs by more than t."""
    h, w = dl.shape
    xr = np.round(np.arange(w)[None, :] - dl).astype(int)
    inside = (xr >= 0) & (xr < w)
    back = dr[np.arange(h)[:, None], np.clip(xr, 0, w - 1)]
    return ~inside | (np.abs(dl - back) > t)


def coarse_lr(il, ir, d, win, lo, hi, t=1.0, lam=0.3, f=2, tau=4.0, narrow=None):
    lv = mp.coarse_level(il, ir, d, 64, f, tau, 2)
    sd = mp.box(d, f) / f
    g = weights(sd, win, lo, hi)
    solve = lambda g: lv["middle"] + mp.vertex(mp.sgm(lv["c"] + lam * g * lv["prior"], lv["middle"], 0.04, 0.8))
    first = solve(g)
    occ = inconsistent(first, right_coarse(il, ir, f), t)
    # Occluded: the full prior (or the narrow gate's weight); else the wide gate.
    keep = np.ones_like(g) if narrow is None else weights(sd, *narrow)
    out = solve(np.where(occ, keep, g))
    return edges.full_size(out, d, f, 5)


def refine(il, ir, rgb, d, lr=None):
    if lr is None:
        return edges.refine_w(il, ir, rgb, d, gate=dict(win=3, lo=2, hi=6))
    c = coarse_lr(il, ir, d, **lr)
    base = np.round(np.maximum(c, 0)).astype(int)
    cl, cr = mp.census(il, 3), mp.census(ir, 3)
    out = base + mp.vertex(mp.sgm(mp.band_costs(cl, cr, base, 5), base, 0.04, 0.8))
    out = np.maximum(mp.median(out, 11), 0)
    return np.maximum(edges.guided.filtered(out, rgb, r=2, sigma=0.12, dil=4, t=1.0), 0)


VARIANTS = {
    "gate 3x3, 2..6 (predict)": dict(lr=None),
    "lr: gate 5x5 2..6, occluded keep the prior": dict(lr=dict(win=5, lo=2, hi=6)),
    "lr: gate 5x5 1..3, occluded keep the prior": dict(lr=dict(win=5, lo=1, hi=3)),
    "lr: gate 5x5 2..6, occluded take the 3x3 gate": dict(lr=dict(win=5, lo=2, hi=6, narrow=(3, 2, 6))),
    "lr: gate 9x9 2..6, occluded keep the prior": dict(lr=dict(win=9, lo=2, hi=6)),
}


def main():
    harness.compare(VARIANTS, refine)


if __name__ == "__main__":
    main()
