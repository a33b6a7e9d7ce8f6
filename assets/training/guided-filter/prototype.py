#!/usr/bin/env python3
"""The colour-guided outlier filter's prototype (numpy), on the matching prototype's held-out
scenes (6 of each kind at seed 770001, 256x384; `assets/training/matching-step/prototype.py`
renders them and predicts `raw/`, the branch's own disparity).

    python3 assets/training/guided-filter/prototype.py [--bin target/release/geostereo] [--kinds scenes,hard,floor,dense]

The matching step before the filter is the matching prototype's `refine` (the engine's up to
float rounding); each variant is a joint weighted median of that disparity guided by the left
view's RGB in [0, 1] (`Tensor::weighted_median_filter`): (2 r + 1)^2 taps `dil` px apart,
weights exp(-|I_q - I_p|^2 / (2 sigma^2)), and with a threshold t the pixel keeps its own value
unless the median is more than t away. The first rows are predict's own output (`engine/`,
rewritten by --bin) and the step without the filter. Prints non-occluded EPE / D1."""
import argparse, glob, os, subprocess, sys
import numpy as np
from PIL import Image

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "matching-step"))
from prototype import grey, nonoccluded, pfm, refine, report, score  # noqa: E402


def weighted_median(d, img, r, sigma, dil):
    """Each pixel's weighted median over the dilated window, borders replicated."""
    h, w = d.shape
    e = r * dil
    pd, pi = np.pad(d, e, mode="edge"), np.pad(img, ((e, e), (e, e), (0, 0)), mode="edge")
    vals, wts = [], []
    for dy in range(-e, e + 1, dil):
        for dx in range(-e, e + 1, dil):
            vals.append(pd[e + dy:e + dy + h, e + dx:e + dx + w])
            q = pi[e + dy:e + dy + h, e + dx:e + dx + w]
            wts.append(np.exp(-((q - img) ** 2).sum(2) / (2 * sigma * sigma)))
    v, wt = np.stack(vals), np.stack(wts)
    order = np.argsort(v, 0, kind="stable")
    v, run = np.take_along_axis(v, order, 0), np.cumsum(np.take_along_axis(wt, order, 0), 0)
    pick = (run < run[-1][None] / 2).sum(0)
    return np.take_along_axis(v, pick[None], 0)[0]


def filtered(d, img, r, sigma, dil, t=0.0):
    m = weighted_median(d, img, r, sigma, dil)
    return m if t == 0 else np.where((m > d - t) & (m <= d + t), d, m)


VARIANTS = {
    "5x5 taps 4 apart, sigma 0.12, t 1 px (chosen)": dict(r=2, sigma=0.12, dil=4, t=1.0),
    "7x7 taps 3 apart, t 1": dict(r=3, sigma=0.12, dil=3, t=1.0),
    "11x11 taps 2 apart, t 1": dict(r=5, sigma=0.12, dil=2, t=1.0),
    "7x7 taps 2 apart, t 1": dict(r=3, sigma=0.12, dil=2, t=1.0),
    "5x5 taps 4 apart, sigma 0.06, t 1": dict(r=2, sigma=0.06, dil=4, t=1.0),
    "5x5 taps 4 apart, sigma 0.25, t 1": dict(r=2, sigma=0.25, dil=4, t=1.0),
    "5x5 taps 4 apart, t 0.5": dict(r=2, sigma=0.12, dil=4, t=0.5),
    "5x5 taps 4 apart, t 2": dict(r=2, sigma=0.12, dil=4, t=2.0),
    "5x5 taps 4 apart, no threshold (every pixel its median)": dict(r=2, sigma=0.12, dil=4, t=0.0),
    "21x21 taps 1 apart, no threshold": dict(r=10, sigma=0.12, dil=1, t=0.0),
}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", default="target/release/geostereo")
    ap.add_argument("--kinds", default="scenes,hard,floor,dense")
    ap.add_argument("--work", default="/tmp/matching-step")
    a = ap.parse_args()
    env = dict(os.environ, GEOSTEREO_PROGRESS="off")
    for kind in a.kinds.split(","):
        rows = {}
        for folder in sorted(glob.glob(os.path.join(a.work, kind, "*/"))):
            subprocess.run([a.bin, "predict", "--left", folder + "im0.png", "--right", folder + "im1.png", "--stereo-only",
                            "--out", os.path.join(folder, "engine")], check=True, env=env, capture_output=True)
            img = np.asarray(Image.open(folder + "im0.png").convert("RGB"), np.float64) / 255
            step = refine(grey(folder + "im0.png"), grey(folder + "im1.png"), pfm(folder + "raw/disparity.pfm"))
            gt = pfm(folder + "disp0.pfm")
            m, g = nonoccluded(folder, gt), np.where(np.isfinite(gt), gt, 0)
            preds = {"predict (its default: the chosen filter)": pfm(folder + "engine/disparity.pfm"), "the matching step alone": step}
            preds.update({k: filtered(step, img, **v) for k, v in VARIANTS.items()})
            for k, p in preds.items():
                rows.setdefault(k, []).append(score(p, g, m))
        report(f"{kind} (6 scenes, seed 770001; non-occluded EPE px / D1 %)", rows, width=58)


if __name__ == "__main__":
    main()
