#!/usr/bin/env python3
"""A matching confidence beside the texture one (measured, not taken): where the census of the
two views still matches at the predicted disparity, keep the normals even without texture.

    python3 assets/training/texture-fallback/match_confidence.py grid|stats|margin /tmp/texture-fallback/hard ...

Reads the folders that prototype.py rendered and predicted (`predict/`), computes each scene's
best census cost (7x7, normalized Hamming) within 1 px of the predicted disparity, its 33-px box
mean m, and the confidence max(c_texture, ramp of m from hi down to lo); `stats` prints m where
the texture confidence is low. A flat, clean region has census cost 0 (every comparison is
false in both views), so this signal says "matched" exactly where nothing can be matched.
`margin`: the margin of SGM's aggregated band instead (the engine's band of 5 around the
predicted disparity, P1 0.04, P2 0.8, over 4 paths: the next-best candidate at least 2 away less
the best), box mean over 33 px, ramped lo-hi, either as a second "keep" signal
(max(texture, margin)) or as a second "smooth" one (texture x margin)."""
import glob, importlib.util, os, sys
import numpy as np

spec = importlib.util.spec_from_file_location("tf", os.path.join(os.path.dirname(os.path.abspath(__file__)), "prototype.py"))
tf = importlib.util.module_from_spec(spec)
spec.loader.exec_module(tf)
mp = tf.mp


def min_cost(f):
    p = f + "mincost.npy"
    if os.path.exists(p):
        return np.load(p)
    gl, gr, d = mp.grey(f + "im0.png"), mp.grey(f + "im1.png"), mp.pfm(f + "predict/disparity.pfm")
    m = mp.band_costs(mp.census(gl, 3), mp.census(gr, 3), np.round(d).astype(int), 1).min(0)
    np.save(p, m)
    return m


def sgm_margin(f):
    p = f + "margin.npy"
    if os.path.exists(p):
        return np.load(p)
    gl, gr, d = mp.grey(f + "im0.png"), mp.grey(f + "im1.png"), mp.pfm(f + "predict/disparity.pfm")
    base = np.round(np.maximum(d, 0)).astype(int)
    s = mp.sgm(mp.band_costs(mp.census(gl, 3), mp.census(gr, 3), base, 5), base, 0.04, 0.8) / 4
    i = s.argmin(0)
    k = np.arange(s.shape[0])[:, None, None]
    m = np.where(np.abs(k - i[None]) >= 2, s, np.inf).min(0) - s.min(0)
    np.save(p, m)
    return m


def main():
    mode, roots = sys.argv[1], sys.argv[2:]
    for root in roots:
        rows = {}
        for f in sorted(glob.glob(root + "/*/")):
            gt, n, g = mp.pfm(f + "normals0.pfm"), mp.pfm(f + "predict/normals.pfm"), mp.grey(f + "im0.png")
            ct = tf.confidence(g, 33, 2.0, 5.0)
            if mode == "stats":
                mb = tf.box(min_cost(f), 33)
                sel = ct < 0.5
                there = f"{np.median(mb[sel]):.3f}" if sel.any() else "-"
                print(os.path.basename(root), os.path.basename(f.rstrip("/")), f"textureless {sel.mean():.2f}, box-mean census cost there {there}")
                continue
            rows.setdefault("texture (the engine's rule)", []).append(tf.angle(tf.fallback(n, ct, "blur", 65), gt))
            if mode == "margin":
                mm = tf.box(sgm_margin(f), 33)
                for lo, hi in ((0.02, 0.05), (0.05, 0.1), (0.1, 0.2)):
                    cm = np.clip((mm - lo) / (hi - lo), 0, 1)
                    rows.setdefault(f"max(texture, margin {lo}-{hi})", []).append(tf.angle(tf.fallback(n, np.maximum(ct, cm), "blur", 65), gt))
                    rows.setdefault(f"texture x margin {lo}-{hi}", []).append(tf.angle(tf.fallback(n, ct * cm, "blur", 65), gt))
                continue
            mb = tf.box(min_cost(f), 33)
            for lo, hi in ((0.10, 0.20), (0.15, 0.25), (0.20, 0.30), (0.25, 0.35)):
                cm = np.clip((hi - mb) / (hi - lo), 0, 1)
                rows.setdefault(f"max(texture, match {lo}-{hi})", []).append(tf.angle(tf.fallback(n, np.maximum(ct, cm), "blur", 65), gt))
        if mode != "stats":
            base = np.array(rows["texture (the engine's rule)"])
            for k, v in rows.items():
                v = np.array(v)
                print(f"{os.path.basename(root):12s} {k:32s} {v.mean():6.2f}  scenes better {(v < base - 0.05).sum()} worse {(v > base + 0.05).sum()}")


if __name__ == "__main__":
    main()
