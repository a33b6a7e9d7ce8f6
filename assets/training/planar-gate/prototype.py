#!/usr/bin/env python3
"""The planar gate's prototype (training README, "Trusting the plane fits where the disparity is
planar"): the upsampled branch N, or its fusion with the full-size plane fits P, replaced by P
where the disparity is planar (the best voting window's RMS fit residual r, in pixels). Needs the
512x768 held-out sets and predict's outputs without the gate and with its default:

    for k in scenes hard floor dense; do
      geostereo synth --out /tmp/fuse768/$k --count 8 --kind $k --seed 770001 --height 512 --width 768 --max-disp 64
      for s in /tmp/fuse768/$k/*/; do
        GEOSTEREO_PLANE_FUSION=0 geostereo predict --left $s/im0.png --right $s/im1.png --intrinsics $s/calib.txt --out $s/nofuse
        geostereo predict --left $s/im0.png --right $s/im1.png --intrinsics $s/calib.txt --out $s/fuse
      done
    done
    python3 assets/training/planar-gate/prototype.py scenes,hard,floor,dense

Prints the mean angular error (pixels with ground truth, pooled over a set's scenes) of each rule.
`best_window`'s residual is the op's (`Tensor::plane_fits`: the window's moments, the vote's
candidates). The first row is predict's own output (`fuse/`): the gate alone since it was
adopted (the fusion alone before), so it matches the row "gate alone 0.05..0.2"."""
import sys, glob, os
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "matching-step"))
import numpy as np
from prototype import pfm
from scipy.ndimage import uniform_filter, correlate1d

W = 25
def best_window(d, win=W):
    """The best of the windows that vote at each pixel (its own and the eight centred half a
    window away that lie inside the image), by the RMS residual of their least-squares planes
    (replicated borders): that residual, and that window's plane evaluated at the pixel."""
    r = win // 2
    ramp = np.arange(win) - r
    s2 = (ramp ** 2).sum()
    mu = d.mean()
    x = d - mu
    c = uniform_filter(x, win, mode="nearest")
    m2 = uniform_filter(x * x, win, mode="nearest")
    a = correlate1d(uniform_filter(x, (win, 1), mode="nearest"), ramp / s2, axis=1, mode="nearest")
    b = correlate1d(uniform_filter(x, (1, win), mode="nearest"), ramp / s2, axis=0, mode="nearest")
    rms = np.sqrt(np.maximum(m2 - c ** 2 - (a ** 2 + b ** 2) * s2 / win, 0) + 1e-6)
    h, w = d.shape
    best, value = np.full_like(rms, np.inf), d.copy()
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            ys, xs = np.arange(h)[:, None] + dy * r, np.arange(w)[None, :] + dx * r
            ok = ((ys >= r) & (ys + r < h) & (xs >= r) & (xs + r < w)) | ((dy == 0) & (dx == 0))
            yc, xc = np.clip(ys, 0, h - 1), np.clip(xs, 0, w - 1)
            better = ok & (rms[yc, xc] < best)
            best = np.where(better, rms[yc, xc], best)
            value = np.where(better, mu + c[yc, xc] - a[yc, xc] * dx * r - b[yc, xc] * dy * r, value)
    return best, value

def norm(v):
    return v / np.maximum(np.linalg.norm(v, axis=-1, keepdims=True), 1e-6)

def fuse(n, p, s):
    w = np.exp(((n * p).sum(-1, keepdims=True) - 1) / s)
    return norm(w * p + (1 - w) * n)

def ang(a, b, m):
    c = np.clip((a * b).sum(-1), -1, 1)
    return np.degrees(np.arccos(c))[m]

def s_of(t):
    return np.radians(t) ** 2 / 2

def load(folder):
    n = pfm(folder + "nofuse/normals.pfm"); p = pfm(folder + "nofuse/normals_plane.pfm")
    d = pfm(folder + "nofuse/disparity.pfm")
    return n, p, d

# The gate (weight 1 at r0 falling to 0 at r1) on the branch (t None) or on its fusion at t degrees.
def gated(t, r0=0.05, r1=0.2):
    return lambda n, p, r: (lambda f, g: norm(g * p + (1 - g) * f))(n if t is None else fuse(n, p, s_of(t)), np.clip((r1 - r) / (r1 - r0), 0, 1)[..., None])
VARIANTS = {
  "predict (its default: the gate alone)": None,
  "t10": lambda n, p, r: fuse(n, p, s_of(10)),
}
for r0 in (0.07, 0.1, 0.14, 0.2):
    VARIANTS[f"P where r < {r0}, else t10"] = (lambda r0: lambda n, p, r: np.where((r < r0)[..., None], p, fuse(n, p, s_of(10))))(r0)
for r0, r1 in ((0.05, 0.15), (0.05, 0.2), (0.1, 0.2), (0.0, 0.2), (0.0, 0.3), (0.07, 0.14)):
    VARIANTS[f"ramp {r0}..{r1}"] = gated(10, r0, r1)
# The gate after the fusion at other t, and the gate on the upsampled branch alone (what predict runs).
for t in (5, 10, 20):
    VARIANTS[f"gate after the fusion, t {t}"] = gated(t)
for r0, r1 in ((0.05, 0.2), (0.0, 0.2), (0.0, 0.3), (0.05, 0.3), (0.1, 0.3), (0.1, 0.4)):
    VARIANTS[f"gate alone {r0}..{r1}"] = gated(None, r0, r1)
# The fusion's own range widened where r is small: t from 10 up to thi degrees as exp(-r / r0).
for thi in (20, 30, 45):
    for r0 in (0.05, 0.1, 0.2, 0.4):
        VARIANTS[f"t 10..{thi}, r0 {r0}"] = (lambda thi, r0: lambda n, p, r: fuse(n, p, s_of(10 + (thi - 10) * np.exp(-r / r0))[..., None]))(thi, r0)
if __name__ == "__main__":
    sets = sys.argv[1].split(",")
    for st in sets:
        rows = {}
        folders = sorted(glob.glob(f"/tmp/fuse768/{st}/*/"))
        for f in folders:
            n, p, d = load(f)
            gt = pfm(f + "normals0.pfm")
            m = np.isfinite(gt).all(-1) & (np.linalg.norm(np.nan_to_num(gt), axis=-1) > 0.5)
            r, _ = best_window(d)
            for k, fn in VARIANTS.items():
                out = pfm(f + "fuse/normals.pfm") if fn is None else fn(n, p, r)
                e = ang(out, gt, m)
                rows.setdefault(k, []).append((e.sum(), e.size))
        print("==", st)
        for k, v in rows.items():
            v = np.array(v); print(f"  {k:34s} {v[:,0].sum()/v[:,1].sum():.2f}", flush=True)
