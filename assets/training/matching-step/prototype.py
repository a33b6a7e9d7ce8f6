#!/usr/bin/env python3
"""The matching step's prototype (numpy + scipy), against the engine's step, on generated scenes
held out from training. Two levels: the coarse one searches the whole range at half size with the
stereo branch's disparity as a truncated prior; the fine one takes census costs over a band of
whole disparities around the coarse result, SGM's path aggregation of the band, the equiangular
vertex and the separable median.

    python3 assets/training/matching-step/prototype.py [--bin target/release/geostereo] [--kinds scenes,hard,floor,dense] [--variants two-level|band]

Renders 6 scenes of each kind at seed 770001 (`geostereo synth`), predicts each with
`--stereo-only --no-subpixel` (the branch's raw disparity) and with `--stereo-only` (the engine's
step), and prints non-occluded EPE / D1 of the raw disparity, the engine's step and the variants
below. `refine` is the engine's formulation (src/models/stereo/subpixel.rs); the engine matches it
to float rounding."""
import argparse, glob, os, subprocess, sys
import numpy as np
from PIL import Image
from scipy.ndimage import median_filter, uniform_filter


def pfm(path):
    with open(path, "rb") as f:
        kind = f.readline().strip()
        w, h = (int(v) for v in f.readline().split())
        scale = float(f.readline())
        shape = (h, w, 3) if kind == b"PF" else (h, w)
        return np.flipud(np.fromfile(f, "<f4" if scale < 0 else ">f4").reshape(shape)).astype(np.float64)


def grey(path):
    return np.asarray(Image.open(path).convert("RGB"), np.float64).mean(2) / 255


def census(img, r):
    h, w = img.shape
    padded = np.pad(img, r, mode="edge")
    return np.stack([padded[r + dy:r + dy + h, r + dx:r + dx + w] < img
                     for dy in range(-r, r + 1) for dx in range(-r, r + 1) if (dy, dx) != (0, 0)])


def band_costs(cl, cr, base, radius):
    """Hamming distance / bits at the whole disparities base + k - radius; 1 outside the view."""
    bits, h, w = cl.shape
    xs, ys = np.arange(w)[None, :], np.broadcast_to(np.arange(h)[:, None], (h, w))
    out = np.ones((2 * radius + 1, h, w))
    for k in range(2 * radius + 1):
        xr = xs - (base + k - radius)
        ham = (cl != cr[:, ys, np.clip(xr, 0, w - 1)]).sum(0) / bits
        out[k] = np.where((xr >= 0) & (xr < w), ham, 1.0)
    return out


def sad_costs(il, ir, base, radius, win=7):
    h, w = il.shape
    xs, ys = np.arange(w)[None, :], np.broadcast_to(np.arange(h)[:, None], (h, w))
    out = np.ones((2 * radius + 1, h, w))
    for k in range(2 * radius + 1):
        xr = xs - (base + k - radius)
        diff = np.where((xr >= 0) & (xr < w), np.abs(il - ir[ys, np.clip(xr, 0, w - 1)]), 1.0)
        out[k] = uniform_filter(diff, win, mode="nearest")
    return out


def step(prev, bprev, bcur, p1, p2):
    """min(L'(d), L'(d -+ 1) + P1, m + P2) - m over the previous pixel's band, by whole disparity."""
    k = prev.shape[0]
    m = prev.min(0)

    def at(j):
        v = np.take_along_axis(prev, np.clip(j, 0, k - 1)[None], 0)[0]
        return np.where((j >= 0) & (j < k), v, np.inf)
    out = np.empty_like(prev)
    for i in range(k):
        j = i + bcur - bprev
        out[i] = np.minimum(np.minimum(at(j), np.minimum(at(j - 1), at(j + 1)) + p1), m + p2) - m
    return out


def path(c, base, p1, p2, axis, reverse):
    """One scanline direction: along x (axis 2) or y (axis 1), forwards or backwards."""
    c, base = np.moveaxis(c, axis, 1), np.moveaxis(base, axis - 1, 0)
    order = range(c.shape[1] - 1, -1, -1) if reverse else range(c.shape[1])
    out, prev = np.empty_like(c), None
    for t in order:
        out[:, t] = c[:, t] if prev is None else c[:, t] + step(out[:, prev], base[prev], base[t], p1, p2)
        prev = t
    return np.moveaxis(out, 1, axis)


def sgm(c, base, p1, p2):
    return sum(path(c, base, p1, p2, axis, rev) for axis in (1, 2) for rev in (False, True))


def vertex(s, parabola=False):
    k = s.shape[0]
    i = np.clip(s.argmin(0), 1, k - 2)
    a, c0, c = (np.take_along_axis(s, (i + o)[None], 0)[0] for o in (-1, 0, 1))
    den = (a - 2 * c0 + c) if parabola else 2 * np.maximum(a - c0, c - c0)
    delta = np.where(den > 0, np.clip((a - c) / np.where(den > 0, den, 1) * (0.5 if parabola else 1.0), -0.5, 0.5), 0)
    return i - (k - 1) // 2 + delta


def median(d, n=11):
    return median_filter(median_filter(d, size=(1, n), mode="nearest"), size=(n, 1), mode="nearest")


def box(img, f):
    """f x f box filter of replicated borders up to a multiple of f."""
    h, w = img.shape
    img = np.pad(img, ((0, -h % f), (0, -w % f)), mode="edge")
    return img.reshape(img.shape[0] // f, f, img.shape[1] // f, f).mean((1, 3))


def coarse_level(il, ir, d, max_disp=64, f=2, tau=4.0, cr=2):
    """The coarse level's inputs at 1/f size: census costs `c` of every whole disparity
    (candidates 0 ..= 2 half around `middle`), the network's prior min(|k - D / f| / tau, 1) and
    the census maps `cl`, `cr` of the two views."""
    half = int(np.ceil(max_disp / (2 * f)))
    sl, sr, sd = box(il, f), box(ir, f), box(d, f) / f
    middle = np.full(sl.shape, half)
    cl, crt = census(sl, cr), census(sr, cr)
    prior = np.minimum(np.abs(np.arange(2 * half + 1)[:, None, None] - sd[None]) / tau, 1.0)
    return {"c": band_costs(cl, crt, middle, half), "prior": prior, "middle": middle, "half": half, "cl": cl, "cr": crt}


def full_size(out, d, f=2, cn=5, border=4.0):
    """A coarse disparity `out` back at full size: separable median, upsampled; where the
    network's match is within `border` px of the right view's left edge, its disparity stays."""
    h, w = d.shape
    out = median(out, cn) if cn else out
    up = np.repeat(np.repeat(out, f, 0), f, 1)[:h, :w] * f
    inside = np.clip(np.arange(w)[None, :] - d - border, 0, 1)
    return d + (up - d) * inside


def coarse(il, ir, d, max_disp=64, f=2, lam=0.3, tau=4.0, p1=0.04, p2=0.8, cr=2, cn=5, border=4.0):
    """The coarse level: the costs plus lam x the network's prior, SGM, vertex, back at full size."""
    lv = coarse_level(il, ir, d, max_disp, f, tau, cr)
    out = lv["middle"] + vertex(sgm(lv["c"] + lam * lv["prior"], lv["middle"], p1, p2))
    return full_size(out, d, f, cn, border)


def refine(il, ir, d, radius=5, r=3, p1=0.04, p2=0.8, cost="census", parabola=False, n=11, levels=2, coarse_fn=coarse, **coarse_args):
    if levels == 2:
        d = coarse_fn(il, ir, d, **coarse_args)
    base = np.round(np.maximum(d, 0)).astype(int)
    c = band_costs(census(il, r), census(ir, r), base, radius) if cost == "census" else sad_costs(il, ir, base, radius)
    out = base + vertex(sgm(c, base, p1, p2), parabola)
    return np.maximum(median(out, n) if n else out, 0)


def score(p, gt, m):
    """Non-occluded EPE (px) and D1 (%) of disparity p."""
    e = np.abs(p - gt)[m]
    return e.mean(), 100 * ((e > 3) & (e > 0.05 * gt[m])).mean()


def report(title, rows, width=46):
    """One line per variant: the mean over scenes of its (EPE, D1) rows."""
    print(f"== {title}")
    for k, v in rows.items():
        v = np.array(v)
        print(f"  {k:{width}s} {v[:, 0].mean():.3f} / {v[:, 1].mean():.2f}", flush=True)


VARIANTS = {
    "the band alone (session 21's step)": lambda s: refine(s["l"], s["r"], s["raw"], levels=1),
    "coarse level: prior 0.3, truncated at 4 (chosen)": lambda s: refine(s["l"], s["r"], s["raw"]),
    "coarse level: no prior": lambda s: refine(s["l"], s["r"], s["raw"], lam=0.0, tau=2.0),
    "coarse level: prior 0.1, truncated at 2": lambda s: refine(s["l"], s["r"], s["raw"], lam=0.1, tau=2.0),
    "coarse level: prior 0.2, truncated at 2": lambda s: refine(s["l"], s["r"], s["raw"], lam=0.2, tau=2.0),
    "coarse level: prior 0.3, truncated at 2": lambda s: refine(s["l"], s["r"], s["raw"], lam=0.3, tau=2.0),
    "coarse level: prior 0.5, truncated at 2": lambda s: refine(s["l"], s["r"], s["raw"], lam=0.5, tau=2.0),
    "coarse level at a quarter (census 3x3, median 3)": lambda s: refine(s["l"], s["r"], s["raw"], f=4, cr=1, cn=3),
    "coarse level, then band 3": lambda s: refine(s["l"], s["r"], s["raw"], radius=3),
}
BAND_VARIANTS = {
    "census 7x7, band 5, P1 0.04, P2 0.8": lambda s: refine(s["l"], s["r"], s["raw"], levels=1),
    "P1 0.02, P2 0.4": lambda s: refine(s["l"], s["r"], s["raw"], p1=0.02, p2=0.4, levels=1),
    "P1 0.08, P2 1.6": lambda s: refine(s["l"], s["r"], s["raw"], p1=0.08, p2=1.6, levels=1),
    "band 4": lambda s: refine(s["l"], s["r"], s["raw"], radius=4, levels=1),
    "census 5x5": lambda s: refine(s["l"], s["r"], s["raw"], r=2, levels=1),
    "parabola": lambda s: refine(s["l"], s["r"], s["raw"], parabola=True, levels=1),
    "no median": lambda s: refine(s["l"], s["r"], s["raw"], n=0, levels=1),
    "SAD 7x7 instead of census, P1 0.01, P2 0.2": lambda s: refine(s["l"], s["r"], s["raw"], cost="sad", p1=0.01, p2=0.2, levels=1),
}


def nonoccluded(folder, gt):
    m = np.asarray(Image.open(os.path.join(folder, "mask0nocc.png")).convert("L"))
    return (m > 200) & np.isfinite(gt)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", default="target/release/geostereo")
    ap.add_argument("--kinds", default="scenes,hard,floor,dense")
    ap.add_argument("--work", default="/tmp/matching-step")
    ap.add_argument("--variants", default="two-level", choices=["two-level", "band"],
                    help="the coarse level's variants, or session 21's variants of the band alone")
    a = ap.parse_args()
    env = dict(os.environ, GEOSTEREO_PROGRESS="off")
    for kind in a.kinds.split(","):
        root = os.path.join(a.work, kind)
        if not os.path.isdir(root):
            subprocess.run([a.bin, "synth", "--out", root, "--count", "6", "--kind", kind, "--seed", "770001"], check=True, env=env, capture_output=True)
        rows = {}
        for folder in sorted(glob.glob(os.path.join(root, "*/"))):
            for name, extra in (("raw", ["--no-subpixel"]), ("engine", [])):
                if not os.path.exists(os.path.join(folder, name, "disparity.pfm")):
                    subprocess.run([a.bin, "predict", "--left", folder + "im0.png", "--right", folder + "im1.png", "--stereo-only",
                                    "--out", os.path.join(folder, name)] + extra, check=True, env=env, capture_output=True)
            s = {"l": grey(folder + "im0.png"), "r": grey(folder + "im1.png"), "raw": pfm(folder + "raw/disparity.pfm")}
            gt = pfm(folder + "disp0.pfm")
            m = nonoccluded(folder, gt)
            preds = {"raw (the branch's disparity)": s["raw"], "engine's step": pfm(folder + "engine/disparity.pfm")}
            preds.update({k: f(s) for k, f in (VARIANTS if a.variants == "two-level" else BAND_VARIANTS).items()})
            for k, p in preds.items():
                rows.setdefault(k, []).append(score(p, gt, m))
        report(f"{kind} (6 scenes, seed 770001; non-occluded EPE px / D1 %)", rows)


if __name__ == "__main__":
    main()
