"""The comparison loop that the matching step's later prototypes share (left-border, cost-mix,
lr-gate): every variant on every held-out scene of each kind (and on the `--extra` folders,
reported only), scored without occlusions [noc] and over every pixel with ground truth [all]."""
import argparse, glob, importlib.util, os
import numpy as np
from PIL import Image
import prototype as mp

here = os.path.dirname(os.path.abspath(__file__))


def depth_edges():
    """The depth-edges prototype as a module (its file name clashes with this folder's)."""
    spec = importlib.util.spec_from_file_location("edges", os.path.join(here, "..", "depth-edges", "prototype.py"))
    m = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(m)
    return m


def compare(variants, predict, width=52):
    """`predict(il, ir, rgb, raw, **variant)` -> disparity, for the variants named on the
    command line (all of `variants` by default); prints the mean EPE px / D1 % per set."""
    ap = argparse.ArgumentParser()
    ap.add_argument("--kinds", default="scenes,hard,floor,dense")
    ap.add_argument("--work", default="/tmp/matching-step")
    ap.add_argument("--variants", default=";".join(variants), help="names separated by ;")
    ap.add_argument("--extra", nargs="*", default=[], help="other folders with im0/im1/disp0/mask0nocc and raw/ (reported only)")
    a = ap.parse_args()
    chosen = {k: variants[k] for k in a.variants.split(";")}
    sets = [(kind, sorted(glob.glob(os.path.join(a.work, kind, "*/")))) for kind in a.kinds.split(",") if kind]
    sets += [(os.path.basename(e.rstrip("/")), [e.rstrip("/") + "/"]) for e in a.extra]
    for title, folders in sets:
        rows = {}
        for folder in folders:
            rgb = np.asarray(Image.open(folder + "im0.png").convert("RGB"), np.float64) / 255
            il, ir, raw = mp.grey(folder + "im0.png"), mp.grey(folder + "im1.png"), mp.pfm(folder + "raw/disparity.pfm")
            gt = mp.pfm(folder + "disp0.pfm")
            g = np.where(np.isfinite(gt), gt, 0)
            masks = {"noc": mp.nonoccluded(folder, gt), "all": np.isfinite(gt)}
            for k, v in chosen.items():
                out = predict(il, ir, rgb, raw, **v)
                for mk, m in masks.items():
                    rows.setdefault(f"{k} [{mk}]", []).append(mp.score(out, g, m))
        mp.report(f"{title} ({len(folders)} pairs; non-occluded [noc] and all [all] EPE px / D1 %)", rows, width=width)
