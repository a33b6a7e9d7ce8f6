#!/usr/bin/env python3
"""Pixel locking and N_init of stereo predictions on generated scenes (numpy, scipy).

    geostereo synth --out S --count 6 --kind floor --seed 770001
    geostereo predict --left S/<scene>/im0.png --right S/<scene>/im1.png --weights W \
        --stereo-only --out P/<name>/<scene>          # for every scene, for every branch
    python3 locking.py S P/<name> ...

For each prediction folder, over the pixels where the ground truth is smooth (|Laplacian| <
0.05, eroded 3 px): the histogram of the disparity's position inside the light branch's 4-px
volume bins, as a ratio to the ground truth's (1 everywhere: no locking; > 1 at the ends: values
pulled to whole bins), the EPE there, and the mean angular error of the stereo-only normals
(N_init, D2N of the disparity) against normals0.pfm, on smooth pixels and near edges.
"""
import os
import sys

import numpy as np
from scipy import ndimage


def read_pfm(path):
    with open(path, "rb") as f:
        kind = f.readline().strip()
        w, h = (int(v) for v in f.readline().split())
        scale = float(f.readline())
        data = np.frombuffer(f.read(), dtype="<f4" if scale < 0 else ">f4")
    c = 3 if kind == b"PF" else 1
    return np.flipud(data.reshape((h, w, c) if c == 3 else (h, w))).astype(np.float64)


def angle(a, b):
    a = a / np.linalg.norm(a, axis=2, keepdims=True)
    b = b / np.linalg.norm(b, axis=2, keepdims=True)
    return np.degrees(np.arccos(np.clip((a * b).sum(2), -1, 1)))


def main(scenes, preds):
    for pred in preds:
        hist, hist_gt, rows = np.zeros(8), np.zeros(8), []
        for s in sorted(os.listdir(scenes)):
            gt = read_pfm(f"{scenes}/{s}/disp0.pfm")
            d = read_pfm(f"{pred}/{s}/disparity.pfm")
            plain = np.abs(ndimage.laplace(gt)) < 0.05
            smooth = ndimage.binary_erosion(plain, iterations=3)
            hist += np.histogram((d[smooth] / 4) % 1, 8, (0, 1))[0]
            hist_gt += np.histogram((gt[smooth] / 4) % 1, 8, (0, 1))[0]
            err = angle(read_pfm(f"{pred}/{s}/normals.pfm"), read_pfm(f"{scenes}/{s}/normals0.pfm"))
            rows.append([np.abs(d - gt)[smooth].mean(), err[smooth].mean(), err[~smooth].mean()])
        ratio = (hist / hist.sum()) / (hist_gt / hist_gt.sum())
        epe, n_smooth, n_edge = np.mean(rows, 0)
        print(f"{pred}: bin position / ground truth's {np.round(ratio, 2)}; smooth pixels: EPE {epe:.3f} px, "
              f"N_init {n_smooth:.1f} deg; near edges N_init {n_edge:.1f} deg")


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2:])
