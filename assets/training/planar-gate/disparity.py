#!/usr/bin/env python3
"""The planar gate's residual on the disparity (not adopted; training README, end of "Trusting
the plane fits where the disparity is planar"): where the best voting window's fit residual is
small, that window's plane evaluated at the pixel replaces the matching step's disparity. Runs
on the folders matching-step/prototype.py leaves in /tmp/matching-step (and `moto`, as in
matching-step/gating.py).

    python3 assets/training/planar-gate/disparity.py scenes,floor,dense,hard[,moto]
"""
import sys, glob, os
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "matching-step"))
import numpy as np
from prototype import pfm, nonoccluded
from scipy.ndimage import uniform_filter, correlate1d

def fits(d, win):
    r = win // 2
    ramp = np.arange(win) - r; s2 = (ramp ** 2).sum()
    mu = d.mean(); x = d - mu
    c = uniform_filter(x, win, mode="nearest")
    m2 = uniform_filter(x * x, win, mode="nearest")
    a = correlate1d(uniform_filter(x, (win, 1), mode="nearest"), ramp / s2, axis=1, mode="nearest")
    b = correlate1d(uniform_filter(x, (1, win), mode="nearest"), ramp / s2, axis=0, mode="nearest")
    rms = np.sqrt(np.maximum(m2 - c ** 2 - (a ** 2 + b ** 2) * s2 / win, 0) + 1e-6)
    h, w = d.shape
    best = np.full_like(rms, np.inf); val = d.copy()
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            ys = np.arange(h)[:, None] + dy * r; xs = np.arange(w)[None, :] + dx * r
            ok = ((ys >= r) & (ys + r < h) & (xs >= r) & (xs + r < w)) | ((dy == 0) & (dx == 0))
            yc, xc = np.clip(ys, 0, h - 1), np.clip(xs, 0, w - 1)
            rr = np.broadcast_to(rms[yc, xc], (h, w))
            v = mu + c[yc, xc] + a[yc, xc] * (-dx * r) + b[yc, xc] * (-dy * r)
            better = ok & (rr < best)
            best = np.where(better, rr, best); val = np.where(better, v, val)
    return best, val

def run(folders, label):
    rows = {}
    for f in folders:
        d = pfm(f + "engine/disparity.pfm"); gt = pfm(f + "disp0.pfm"); m = nonoccluded(f, gt)
        for win in (9, 15, 25):
            r, v = fits(d, win)
            for r0, r1 in ((0.05, 0.2), (0.1, 0.3), (0.2, 0.5)):
                g = np.clip((r1 - r) / (r1 - r0), 0, 1)
                out = g * v + (1 - g) * d
                e = np.abs(out - gt)[m]
                rows.setdefault(f"win {win}, ramp {r0}..{r1}", []).append((e.mean(), 100 * ((e > 3) & (e > 0.05 * gt[m])).mean()))
        e = np.abs(d - gt)[m]
        rows.setdefault("engine", []).append((e.mean(), 100 * ((e > 3) & (e > 0.05 * gt[m])).mean()))
    print("==", label)
    for k in sorted(rows, key=lambda k: k != "engine"):
        v = np.array(rows[k]); print(f"  {k:28s} {v[:, 0].mean():.3f} / {v[:, 1].mean():.2f}", flush=True)

for kind in sys.argv[1].split(","):
    run(["/tmp/moto/"] if kind == "moto" else sorted(glob.glob(f"/tmp/matching-step/{kind}/*/")), kind)
