#!/usr/bin/env python3
"""The coarse level's prior trusted less where the matching itself is sure (not adopted; training
README, "Trusting the matching where it is sure"). Runs on the folders that prototype.py leaves in
/tmp/matching-step (run it first) and, as `moto`, on a folder /tmp/moto/ with Motorcycle's im0,
im1, disp0.pfm, a mask0nocc.png and the engine's raw/ and engine/ predictions (reported only).

    python3 assets/training/matching-step/gating.py scenes,hard,floor,dense[,moto] ["variant;variant"]

uniq(): (the best cost beyond +-1 of the best - the best) / (the mean - the best) of a cost
volume, 0 ambiguous .. 1 distinct. Modes: `inside` the engine's level (the prior inside SGM);
`after` SGM without the prior, the prior added to the aggregated sums (x4: one per path), its
weight scaled down where the sums are distinct; `rawgate` the prior inside SGM, its weight
scaled down where the raw census costs are distinct; `lrgate` SGM without the prior where its
left and right views agree within b px, the engine's level elsewhere (three SGM passes)."""
import sys, os, glob
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np
from prototype import band_costs, box, census, grey, median, nonoccluded, pfm, sgm, vertex

def uniq(s, excl=1):
    """(second best outside +-excl of the best - best) / (mean - best): 0 ambiguous .. 1 distinct."""
    k = s.shape[0]
    i = s.argmin(0)
    best = s.min(0)
    idx = np.arange(k)[:, None, None]
    far = np.where(np.abs(idx - i[None]) > excl, s, np.inf).min(0)
    return (far - best) / np.maximum(s.mean(0) - best, 1e-9)

def coarse2(il, ir, d, max_disp=64, f=2, lam=0.3, tau=4.0, p1=0.04, p2=0.8, cr=2, cn=5, border=4.0, mode="inside", a=0.0, b=1.0, lr=False):
    h, w = il.shape
    half = int(np.ceil(max_disp / (2 * f)))
    sl, sr, sd = box(il, f), box(ir, f), box(d, f) / f
    middle = np.full(sl.shape, half)
    c = band_costs(census(sl, cr), census(sr, cr), middle, half)
    prior = np.minimum(np.abs(np.arange(2 * half + 1)[:, None, None] - sd[None]) / tau, 1.0)
    if mode == "inside":
        s = sgm(c + lam * prior, middle, p1, p2)
    elif mode == "after":
        s0 = sgm(c, middle, p1, p2)
        u = uniq(s0)
        g = np.clip((b - u) / max(b - a, 1e-9), 0, 1) if a < b else 1.0
        s = s0 + 4 * lam * g * prior
    elif mode == "rawgate":
        u = uniq(c)
        g = np.clip((b - u) / max(b - a, 1e-9), 0, 1)
        s = sgm(c + lam * g * prior, middle, p1, p2)
    elif mode == "lrgate":
        s0 = sgm(c, middle, p1, p2)
        dl = middle + vertex(s0)
        # right view: costs of right pixel x at disparity k = left pixel x + k
        cl_, cr_ = census(sl, cr), census(sr, cr)
        cflip = band_costs(cr_[:, :, ::-1], cl_[:, :, ::-1], middle, half)  # flipped: right as left
        dr = (middle + vertex(sgm(cflip, middle, p1, p2)))[:, ::-1]
        hh, ww = dl.shape
        xs = np.arange(ww)[None, :]
        xr = np.clip(np.round(xs - dl).astype(int), 0, ww - 1)
        cons = np.abs(dl - np.take_along_axis(dr, xr, 1)) <= b
        sp = sgm(c + lam * prior, middle, p1, p2)
        dp = middle + vertex(sp)
        out = np.where(cons, dl, dp)
        out = median(out, cn) if cn else out
        up = np.repeat(np.repeat(out, f, 0), f, 1)[:h, :w] * f
        inside = np.clip(np.arange(w)[None, :] - d - border, 0, 1)
        return d + (up - d) * inside
    out = middle + vertex(s)
    out = median(out, cn) if cn else out
    up = np.repeat(np.repeat(out, f, 0), f, 1)[:h, :w] * f
    inside = np.clip(np.arange(w)[None, :] - d - border, 0, 1)
    return d + (up - d) * inside

def refine2(il, ir, d, radius=5, r=3, p1=0.04, p2=0.8, n=11, **kw):
    d = coarse2(il, ir, d, **kw)
    base = np.round(np.maximum(d, 0)).astype(int)
    c = band_costs(census(il, r), census(ir, r), base, radius)
    out = base + vertex(sgm(c, base, p1, p2))
    return np.maximum(median(out, n) if n else out, 0)

V = {
 "chosen (inside, 0.3/4)": dict(mode="inside"),
 "after, 0.3/4": dict(mode="after"),
 "after, 0.15/4": dict(mode="after", lam=0.15),
 "after, 0.6/4": dict(mode="after", lam=0.6),
 "after gated u 0.2..0.6": dict(mode="after", a=0.2, b=0.6),
 "after gated u 0.3..0.9": dict(mode="after", a=0.3, b=0.9),
 "inside, raw-gated u 0.1..0.5": dict(mode="rawgate", a=0.1, b=0.5),
 "inside, raw-gated u 0.2..0.8": dict(mode="rawgate", a=0.2, b=0.8),
 "lr-gated, 1 px": dict(mode="lrgate", b=1.0),
}
if __name__ == "__main__":
    sel = sys.argv[2].split(";") if len(sys.argv) > 2 else list(V)
    kinds = sys.argv[1].split(",")
    for kind in kinds:
        root = os.path.join("/tmp/matching-step", kind)
        rows = {}
        folders = sorted(glob.glob(os.path.join(root, "*/"))) if kind != "moto" else ["/tmp/moto/"]
        for folder in folders:
            s = {"l": grey(folder + "im0.png"), "r": grey(folder + "im1.png"), "raw": pfm(folder + "raw/disparity.pfm")}
            gt = pfm(folder + "disp0.pfm")
            m = nonoccluded(folder, gt)
            preds = {"engine": pfm(folder + "engine/disparity.pfm")}
            for k in sel:
                preds[k] = refine2(s["l"], s["r"], s["raw"], **V[k])
            for k, p in preds.items():
                e = np.abs(p - gt)[m]
                rows.setdefault(k, []).append((e.mean(), 100 * ((e > 3) & (e > 0.05 * gt[m])).mean()))
        print(f"== {kind}")
        for k, v in rows.items():
            v = np.array(v)
            print(f"  {k:40s} {v[:, 0].mean():.3f} / {v[:, 1].mean():.2f}", flush=True)
