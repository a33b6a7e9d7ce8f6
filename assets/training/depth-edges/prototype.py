#!/usr/bin/env python3
"""Two answers to the matching step's errors at depth edges (numpy), on the matching prototype's
held-out scenes (6 of each kind at seed 770001, 256x384; `assets/training/matching-step/prototype.py`
renders them and predicts `raw/`, the branch's own disparity).

    python3 assets/training/depth-edges/prototype.py [--kinds scenes,hard,floor,dense] [--variants "A;B"] [--extra DIR ...]

1. Colour-weighted census (not taken): a census window at a depth edge holds pixels of both
   surfaces, and the wrong surface's bits pull the match to it. Each bit of the left pixel's
   window weighs exp(-|I_q - I_p|^2 / (2 sigma^2)) by its colour distance to the centre in the
   left view's RGB (adaptive support weights applied to census); the cost is the weighted share
   of differing bits.
2. The coarse level's prior weakened next to the branch's own depth edges (chosen): the branch
   fattens and blurs there, so its prior min(|k - D| / 4, 1) x 0.3 ramps down to 0 where the
   branch's coarse disparity jumps (max - min over a win x win window of coarse pixels) from lo
   to hi coarse px (`two`: for every candidate; `side` below / above: only for the candidates
   below / above the branch's disparity; `floor`: the weight's least share; `keep_occluded`:
   the full prior where the branch's own disparity says the pixel is occluded).

Everything else is predict's step (the matching prototype's `refine`, then the guided
prototype's filter with predict's constants); the first variant is predict before the change.
`--extra` adds other folders with im0/im1/disp0/mask0nocc and raw/ (reported only, never used to
choose: Motorcycle). Prints EPE / D1 without occlusions [noc] and over every pixel with ground
truth [all] (`matching-step/harness.py`)."""
import os, sys
import numpy as np
from scipy.ndimage import maximum_filter, minimum_filter

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "matching-step"))
import prototype as mp  # noqa: E402  (the guided prototype imports it by this name too)
from prototype import box, census, median, sgm, vertex, full_size  # noqa: E402
import importlib.util  # noqa: E402
spec = importlib.util.spec_from_file_location("guided", os.path.join(here, "..", "guided-filter", "prototype.py"))
guided = importlib.util.module_from_spec(spec)
spec.loader.exec_module(guided)


def tap_weights(rgb, r, sigma):
    """(taps, h, w) colour weights of the census window's taps (the centre left out), left view."""
    h, w, _ = rgb.shape
    p = np.pad(rgb, ((r, r), (r, r), (0, 0)), mode="edge")
    out = [np.exp(-((p[r + dy:r + dy + h, r + dx:r + dx + w] - rgb) ** 2).sum(2) / (2 * sigma * sigma))
           for dy in range(-r, r + 1) for dx in range(-r, r + 1) if (dy, dx) != (0, 0)]
    return np.stack(out)


def weighted_band_costs(cl, cr, wts, base, radius):
    """The weighted share of differing bits at base + k - radius; 1 outside the view."""
    bits, h, w = cl.shape
    xs, ys = np.arange(w)[None, :], np.broadcast_to(np.arange(h)[:, None], (h, w))
    total = wts.sum(0)
    out = np.ones((2 * radius + 1, h, w))
    for k in range(2 * radius + 1):
        xr = xs - (base + k - radius)
        ham = (wts * (cl != cr[:, ys, np.clip(xr, 0, w - 1)])).sum(0) / total
        out[k] = np.where((xr >= 0) & (xr < w), ham, 1.0)
    return out


def coarse_w(il, ir, rgb, d, sigma, max_disp=64, f=2, lam=0.3, tau=4.0, p1=0.04, p2=0.8, cr=2, cn=5):
    lv = mp.coarse_level(il, ir, d, max_disp, f, tau, cr)
    small = np.stack([box(rgb[..., c], f) for c in range(3)], 2)
    c = weighted_band_costs(lv["cl"], lv["cr"], tap_weights(small, cr, sigma), lv["middle"], lv["half"])
    out = lv["middle"] + vertex(sgm(c + lam * lv["prior"], lv["middle"], p1, p2))
    return full_size(out, d, f, cn)


def occluded(sd, margin=1.0):
    """Pixels that the disparity sd itself says are occluded in the right view: a pixel further
    right lands at or left of this one's match (a right-to-left scan of max(sd(x') - (x' - x)))."""
    out, m = np.zeros(sd.shape, bool), np.full(sd.shape[0], -np.inf)
    for x in range(sd.shape[1] - 1, -1, -1):
        out[:, x] = m > sd[:, x] + margin
        m = np.maximum(m, sd[:, x]) - 1
    return out


def coarse_gated(il, ir, d, win, lo, hi, two=True, side="below", floor=0.0, lam=0.3, f=2, tau=4.0, keep_occluded=False):
    """The coarse level with the prior's weight ramped down next to the branch's depth edges
    (with `keep_occluded`, not where the branch's own disparity says the pixel is occluded)."""
    lv = mp.coarse_level(il, ir, d, 64, f, tau, 2)
    sd = box(d, f) / f
    jump = maximum_filter(sd, win, mode="nearest") - minimum_filter(sd, win, mode="nearest")
    g = 1 - np.clip((jump - lo) / (hi - lo), 0, 1) * (1 - floor)
    if keep_occluded:
        g = np.where(occluded(sd), 1.0, g)
    if not two:
        below = np.arange(lv["prior"].shape[0])[:, None, None] < sd[None]
        g = np.where(below, g[None], 1.0) if side == "below" else np.where(below, 1.0, g[None])
    out = lv["middle"] + vertex(sgm(lv["c"] + lam * g * lv["prior"], lv["middle"], 0.04, 0.8))
    return full_size(out, d, f, 5)


def refine_w(il, ir, rgb, d, sigma=None, coarse_sigma=None, gate=None, radius=5, r=3, p1=0.04, p2=0.8, n=11):
    if gate is not None:
        d = coarse_gated(il, ir, d, **gate)
    else:
        d = mp.coarse(il, ir, d) if coarse_sigma is None else coarse_w(il, ir, rgb, d, coarse_sigma)
    base = np.round(np.maximum(d, 0)).astype(int)
    cl, cr = census(il, r), census(ir, r)
    c = mp.band_costs(cl, cr, base, radius) if sigma is None else weighted_band_costs(cl, cr, tap_weights(rgb, r, sigma), base, radius)
    out = base + vertex(sgm(c, base, p1, p2))
    out = np.maximum(median(out, n) if n else out, 0)
    return np.maximum(guided.filtered(out, rgb, r=2, sigma=0.12, dil=4, t=1.0), 0)


VARIANTS = {
    "plain census, no gate (predict before)": dict(),
    "band weighted, sigma 0.06": dict(sigma=0.06),
    "band weighted, sigma 0.12": dict(sigma=0.12),
    "band weighted, sigma 0.25": dict(sigma=0.25),
    "band 9x9 weighted, sigma 0.12": dict(sigma=0.12, r=4),
    "both levels weighted, sigma 0.12": dict(sigma=0.12, coarse_sigma=0.12),
    "gate 3x3, 2..6 (chosen)": dict(gate=dict(win=3, lo=2, hi=6)),
    "gate 3x3, 1..4": dict(gate=dict(win=3, lo=1, hi=4)),
    "gate 3x3, 2..4": dict(gate=dict(win=3, lo=2, hi=4)),
    "gate 5x5, 2..6": dict(gate=dict(win=5, lo=2, hi=6)),
    "gate 5x5, 1..3": dict(gate=dict(win=5, lo=1, hi=3)),
    "gate 5x5, 3..8": dict(gate=dict(win=5, lo=3, hi=8)),
    "gate 9x9, 2..6": dict(gate=dict(win=9, lo=2, hi=6)),
    "gate 9x9, 2..6, floor 0.3": dict(gate=dict(win=9, lo=2, hi=6, floor=0.3)),
    "gate 5x5, 2..6, below only": dict(gate=dict(win=5, lo=2, hi=6, two=False, side="below")),
    "gate 9x9, 2..6, below only": dict(gate=dict(win=9, lo=2, hi=6, two=False, side="below")),
    "gate 5x5, 2..6, above only": dict(gate=dict(win=5, lo=2, hi=6, two=False, side="above")),
    "gate 3x3, 2..6, prior 0.5": dict(gate=dict(win=3, lo=2, hi=6, lam=0.5)),
    "gate 5x5, 2..6, prior 0.5": dict(gate=dict(win=5, lo=2, hi=6, lam=0.5)),
    "gate 5x5, 1..3, prior 0.5": dict(gate=dict(win=5, lo=1, hi=3, lam=0.5)),
    "gate 5x5, 2..6, the branch's occluded keep the prior": dict(gate=dict(win=5, lo=2, hi=6, keep_occluded=True)),
    "gate 5x5, 1..3, the branch's occluded keep the prior": dict(gate=dict(win=5, lo=1, hi=3, keep_occluded=True)),
}


def main():
    import harness
    harness.compare(VARIANTS, refine_w)


if __name__ == "__main__":
    main()
