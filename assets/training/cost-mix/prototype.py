#!/usr/bin/env python3
"""Census mixed with a second matching cost in the matching step's coarse level (numpy), on the
matching prototype's held-out scenes (6 of each kind at seed 770001, 256x384;
`assets/training/matching-step/prototype.py` renders them and predicts `raw/`, the branch's own
disparity).

    python3 assets/training/cost-mix/prototype.py [--kinds scenes,hard,floor,dense] [--variants "A;B"] [--extra DIR ...]

Census keeps one bit per neighbour: where the texture is faint (Motorcycle's dark left wall) its
costs are flat and the wrong disparity wins by a few bits. The variants add a cost that keeps the
intensities: c = (1 - a) census + a x (1 - ZNCC) / 2 over a (2 r + 1)^2 window of the coarse grey
views (zero-mean, normalised: gain and offset between the views cancel, as census's do), or the
sum of absolute differences min(SAD / t, 1) (not gain-invariant), as AD-census mixes them.

Everything else is predict's step (the depth-edges prototype's `refine_w` with the chosen 3 x 3
gate); the first variant is predict as it is. `--extra` adds other folders with
im0/im1/disp0/mask0nocc and raw/ (reported only, never used to choose: Motorcycle). Prints
non-occluded and all-pixel EPE / D1."""
import os, sys
import numpy as np
from scipy.ndimage import uniform_filter

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "matching-step"))
import harness  # noqa: E402
edges, mp = harness.depth_edges(), harness.mp
MIX = {"kind": None, "a": 0.0, "r": 2, "t": 0.1}
plain_level = mp.coarse_level


def shifted(img, k):
    """img at x - k (replicated at the left edge)."""
    return np.concatenate([np.repeat(img[:, :1], k, 1), img[:, :img.shape[1] - k]], 1) if k else img


def mixed_level(il, ir, d, max_disp=64, f=2, tau=4.0, cr=2):
    lv = plain_level(il, ir, d, max_disp, f, tau, cr)
    if MIX["kind"] is None:
        return lv
    sl, sr = mp.box(il, f), mp.box(ir, f)
    n = 2 * MIX["r"] + 1
    mean = lambda x: uniform_filter(x, n, mode="nearest")
    ml = mean(sl)
    vl = np.maximum(mean(sl * sl) - ml * ml, 0)
    w = sl.shape[1]
    out = np.empty_like(lv["c"])
    for k in range(lv["c"].shape[0]):
        s = shifted(sr, k)
        if MIX["kind"] == "zncc":
            ms = mean(s)
            vs = np.maximum(mean(s * s) - ms * ms, 0)
            cov = mean(sl * s) - ml * ms
            z = cov / np.sqrt(vl * vs + 1e-6)
            extra = (1 - np.clip(z, -1, 1)) / 2
        else:
            extra = np.minimum(mean(np.abs(sl - s)) / MIX["t"], 1.0)
        extra[:, :k] = 1.0
        out[k] = (1 - MIX["a"]) * lv["c"][k] + MIX["a"] * extra
    lv["c"] = out
    return lv


mp.coarse_level = mixed_level
GATE = dict(win=3, lo=2, hi=6)
VARIANTS = {
    "census (predict)": dict(kind=None),
    "zncc 5x5, a 0.25": dict(kind="zncc", a=0.25, r=2),
    "zncc 5x5, a 0.5": dict(kind="zncc", a=0.5, r=2),
    "zncc 9x9, a 0.25": dict(kind="zncc", a=0.25, r=4),
    "sad 5x5, t 0.1, a 0.25": dict(kind="sad", a=0.25, r=2, t=0.1),
}


def predict(il, ir, rgb, raw, **mix):
    MIX.update({"kind": None, "a": 0.0, "r": 2, "t": 0.1, **mix})
    return edges.refine_w(il, ir, rgb, raw, gate=GATE)


def main():
    harness.compare(VARIANTS, predict, width=44)


if __name__ == "__main__":
    main()
