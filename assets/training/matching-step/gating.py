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
from prototype import band_costs, coarse_level, full_size, grey, nonoccluded, pfm, refine, report, score, sgm, vertex

def uniq(s, excl=1):
    """(second best outside +-excl of the best - best) / (mean - best): 0 ambiguous .. 1 distinct."""
    k = s.shape[0]
    i = s.argmin(0)
    best = s.min(0)
    idx = np.arange(k)[:, None, None]
    far = np.where(np.abs(idx - i[None]) > excl, s, np.inf).min(0)
    return (far - best) / np.maximum(s.mean(0) - best, 1e-9)

def coarse2(il, ir, d, max_disp=64, f=2, lam=0.3, tau=4.0, p1=0.04, p2=0.8, cr=2, cn=5, border=4.0, mode="inside", a=0.0, b=1.0):
    lv = coarse_level(il, ir, d, max_disp, f, tau, cr)
    c, prior, middle, half = lv["c"], lv["prior"], lv["middle"], lv["half"]
    ramp = lambda u: np.clip((b - u) / max(b - a, 1e-9), 0, 1)
    if mode == "inside":
        out = middle + vertex(sgm(c + lam * prior, middle, p1, p2))
    elif mode == "after":
        s0 = sgm(c, middle, p1, p2)
        out = middle + vertex(s0 + 4 * lam * (ramp(uniq(s0)) if a < b else 1.0) * prior)
    elif mode == "rawgate":
        out = middle + vertex(sgm(c + lam * ramp(uniq(c)) * prior, middle, p1, p2))
    elif mode == "lrgate":
        dl = middle + vertex(sgm(c, middle, p1, p2))
        # The right view's disparity: its costs as the left view's of the mirrored pair.
        cflip = band_costs(lv["cr"][:, :, ::-1], lv["cl"][:, :, ::-1], middle, half)
        dr = (middle + vertex(sgm(cflip, middle, p1, p2)))[:, ::-1]
        xr = np.clip(np.round(np.arange(dl.shape[1])[None, :] - dl).astype(int), 0, dl.shape[1] - 1)
        agree = np.abs(dl - np.take_along_axis(dr, xr, 1)) <= b
        out = np.where(agree, dl, middle + vertex(sgm(c + lam * prior, middle, p1, p2)))
    return full_size(out, d, f, cn, border)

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
                preds[k] = refine(s["l"], s["r"], s["raw"], coarse_fn=coarse2, **V[k])
            for k, p in preds.items():
                rows.setdefault(k, []).append(score(p, gt, m))
        report(kind, rows, 40)
