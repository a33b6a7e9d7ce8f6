#!/usr/bin/env python3
"""Where neither view has texture above its noise (issue 12): a prototype of a fallback for the
normals, against predict's normals, on generated scenes held out from training.

    python3 assets/training/texture-fallback/prototype.py [--bin target/release/geostereo] [--kinds hard,scenes,floor,dense]
        [--count 16] [--size 256x384] [--grid wide|chosen]

Renders `--count` scenes of each kind at seed 770001 (`geostereo synth`), predicts each with the
bundled model without the engine's rule (`--no-textureless-smoothing`), and prints the mean
angular error (degrees, every pixel with ground truth) of those normals and of the variants: a
texture confidence c in [0, 1] (the local standard deviation of the grey left image in a window
w, less the noise in quadrature, in multiples of the noise, through a ramp lo-hi; the noise by
Immerkaer's estimator), and the normals blended by c with a box mean of themselves ("blur", the
engine's rule `src/models/textureless.rs`: w33 c 2.0-5.0 blur65), with a box mean of the textured
pixels' normals alone ("fill", a normalized convolution), or with the camera-facing normal."""
import argparse, glob, os, subprocess, sys
import numpy as np
from scipy.ndimage import convolve, uniform_filter

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "matching-step"))
import prototype as mp  # noqa: E402


def noise_sigma(g):
    """Immerkaer (1996): the standard deviation of white noise from the Laplacian difference mask."""
    m = np.array([[1, -2, 1], [-2, 4, -2], [1, -2, 1]], np.float64)
    r = convolve(g, m, mode="nearest")[1:-1, 1:-1]
    return np.sqrt(np.pi / 2) * np.abs(r).mean() / 6


LOW = True


def box(x, f):
    """The f x f box mean over the pixels inside the image (the engine's avg_pool2d, stride 1,
    padding f // 2, count_include_pad false)."""
    return uniform_filter(x, f, mode="constant") / uniform_filter(np.ones_like(x), f, mode="constant")


def pool(x, k):
    """The k x k cell means (avg_pool2d with ceil_mode: partial cells over their pixels)."""
    h, w = x.shape
    ph, pw = -h % k, -w % k
    v = np.pad(x, ((0, ph), (0, pw)))
    n = np.pad(np.ones_like(x), ((0, ph), (0, pw)))
    cells = lambda a: a.reshape((h + ph) // k, k, (w + pw) // k, k).sum((1, 3))
    return cells(v) / cells(n)


def upsample(x, h, w):
    """PyTorch's bilinear interpolation (align_corners=False) of x to (h, w)."""
    def axis(n_in, n_out):
        src = np.maximum((np.arange(n_out) + 0.5) * n_in / n_out - 0.5, 0)
        i0 = np.minimum(np.floor(src).astype(int), n_in - 1)
        return i0, np.minimum(i0 + 1, n_in - 1), src - i0
    y0, y1, ly = axis(x.shape[0], h)
    x0, x1, lx = axis(x.shape[1], w)
    rows = x[y0] * (1 - ly)[:, None] + x[y1] * ly[:, None]
    return rows[:, x0] * (1 - lx) + rows[:, x1] * lx


def low_box(x, f, k=4):
    """The engine's box mean: at 1/k of the size (cell means), a box of f // k taps rounded to
    odd, upsampled back (bilinear)."""
    t = (f // k) | 1
    return upsample(box(pool(x, k), t), *x.shape)


def texture(g, win):
    """The local standard deviation above the noise, in multiples of the noise (the engine's: at
    a quarter of the size)."""
    s = noise_sigma(g)
    b = (lambda x, f: box(pool(x, 4), (f // 4) | 1)) if LOW else box
    mean = b(g, win)
    var = b(g * g, win) - mean * mean
    return np.sqrt(np.maximum(var - s * s, 0)) / max(s, 1e-4), s


def confidence(g, win, lo, hi):
    """The texture confidence in [0, 1] at the image's size."""
    t, s = texture(g, win)
    c = np.clip((t - lo) / (hi - lo), 0, 1)
    return upsample(c, *g.shape) if LOW else c


def blur_normals(n, f):
    out = np.stack([(low_box if LOW else box)(n[..., c], f) for c in range(3)], -1)
    return out / np.maximum(np.linalg.norm(out, axis=-1, keepdims=True), 1e-6)


def angle(p, g):
    ok = np.isfinite(g).all(-1)
    cos = np.clip((p[ok] * g[ok]).sum(-1), -1, 1)
    return np.degrees(np.arccos(cos)).mean()


def fallback(n, c, kind, f):
    if kind == "facing":
        alt = np.zeros_like(n)
        alt[..., 2] = -1
    elif kind == "fill":
        # Normalized convolution: the textured neighbours' normals, the plain blur where none are.
        alt = np.stack([box(n[..., k] * c, f) for k in range(3)], -1) + blur_normals(n, f) * 1e-3
        alt = alt / np.maximum(np.linalg.norm(alt, axis=-1, keepdims=True), 1e-6)
    else:
        alt = blur_normals(n, f)
    out = alt + (n - alt) * c[..., None]
    return out / np.maximum(np.linalg.norm(out, axis=-1, keepdims=True), 1e-6)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", default="target/release/geostereo")
    ap.add_argument("--kinds", default="hard,scenes,floor,dense")
    ap.add_argument("--work", default="/tmp/texture-fallback")
    ap.add_argument("--count", type=int, default=16)
    ap.add_argument("--size", default="256x384", help="HxW of the rendered scenes")
    ap.add_argument("--grid", default="wide", choices=["wide", "chosen", "engine"], help="the variants")
    ap.add_argument("--exact", action="store_true", help="box means at full size (else the engine's, at a quarter size)")
    ap.add_argument("--extra", nargs="*", default=[], help="predicted folders (normals.pfm, im0.png) to report c on")
    a = ap.parse_args()
    global LOW
    LOW = not a.exact
    env = dict(os.environ, GEOSTEREO_PROGRESS="off")
    variants = {"predict": None}
    if a.grid == "wide":
        for win in (9, 17, 33):
            for lo, hi in ((1.0, 3.0), (1.0, 5.0), (2.0, 5.0)):
                for kind, f in (("blur", 33), ("blur", 49), ("blur", 65), ("facing", 0)):
                    variants[f"w{win} c {lo}-{hi} {kind}{f or ''}"] = (win, lo, hi, kind, f)
    elif a.grid == "engine":
        variants["engine's rule"] = (33, 2.0, 5.0, "blur", 65)
    else:
        for win in (17, 33):
            for lo, hi in ((1.0, 5.0), (2.0, 5.0)):
                for kind, f in (("blur", 33), ("blur", 65), ("blur", 129), ("fill", 65), ("fill", 129)):
                    variants[f"w{win} c {lo}-{hi} {kind}{f or ''}"] = (win, lo, hi, kind, f)
    h, w = a.size.split("x")
    for kind in a.kinds.split(","):
        root = os.path.join(a.work, kind if a.size == "256x384" else f"{kind}-{a.size}")
        if not os.path.isdir(root):
            subprocess.run([a.bin, "synth", "--out", root, "--count", str(a.count), "--kind", kind, "--seed", "770001",
                            "--height", h, "--width", w],
                           check=True, env=env, capture_output=True)
        rows, sigmas = {}, []
        for folder in sorted(glob.glob(os.path.join(root, "*/"))):
            out = os.path.join(folder, "predict")
            if not os.path.exists(os.path.join(out, "normals.pfm")):
                subprocess.run([a.bin, "predict", "--left", folder + "im0.png", "--right", folder + "im1.png", "--out", out,
                                "--no-textureless-smoothing"],
                               check=True, env=env, capture_output=True)
            n, gt, g = mp.pfm(out + "/normals.pfm"), mp.pfm(folder + "normals0.pfm"), mp.grey(folder + "im0.png")
            for name, v in variants.items():
                if v is None:
                    rows.setdefault(name, []).append(angle(n, gt))
                    continue
                win, lo, hi, fk, f = v
                c = confidence(g, win, lo, hi)
                rows.setdefault(name, []).append(angle(fallback(n, c, fk, f), gt))
            t, s = texture(g, 9)
            sigmas.append((os.path.basename(folder.rstrip("/")), s, float((t < 1).mean())))
        print(f"\n{kind} ({len(sigmas)} scenes, seed 770001; mean angular error, degrees)")
        base = np.array(rows["predict"])
        for name, v in rows.items():
            v = np.array(v)
            print(f"  {name:32s} {v.mean():6.2f}  worst {v.max():6.2f}  scenes better {int((v < base - 0.05).sum()):2d} worse {int((v > base + 0.05).sum()):2d}")
        print("  per scene: noise sigma, fraction with texture < 1 sigma, predict's error:")
        for (nm, s, fr), e in zip(sigmas, base):
            print(f"    {nm:12s} {s:.4f} {fr:5.2f} {e:6.2f}")
    for e in a.extra:
        g = mp.grey(os.path.join(e, "im0.png"))
        t, s = texture(g, 9)
        print(f"{e}: noise sigma {s:.4f}, fraction with texture < 1 / 2 sigma {(t < 1).mean():.3f} / {(t < 2).mean():.3f}")


if __name__ == "__main__":
    main()
