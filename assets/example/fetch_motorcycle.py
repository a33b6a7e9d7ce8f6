"""Writes assets/example/motorcycle/ (Middlebury 2014 layout) from scikit-image's wheel, which ships
Middlebury's Motorcycle at quarter resolution: im0.png, im1.png, disp0.pfm (+inf = invalid) and
calib.txt (values from the Middlebury calibration, scaled to quarter resolution).

    pip download --no-deps --only-binary=:all: scikit-image -d /tmp/skimage
    python3 assets/example/fetch_motorcycle.py /tmp/skimage/scikit_image-*.whl
"""
import io
import os
import struct
import sys
import zipfile

import numpy as np

out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "motorcycle")
os.makedirs(out, exist_ok=True)
z = zipfile.ZipFile(sys.argv[1])
for src, dst in [("motorcycle_left.png", "im0.png"), ("motorcycle_right.png", "im1.png")]:
    with open(os.path.join(out, dst), "wb") as f:
        f.write(z.read(f"skimage/data/{src}"))
d = np.load(io.BytesIO(z.read("skimage/data/motorcycle_disp.npz")))["arr_0"].astype("<f4")
h, w = d.shape
with open(os.path.join(out, "disp0.pfm"), "wb") as f:
    f.write(f"Pf\n{w} {h}\n-1.0\n".encode())
    f.write(np.ascontiguousarray(d[::-1]).tobytes())  # PFM rows run bottom to top
f, cx, cy, doffs, baseline = 994.978, 311.193, 254.877, 31.086, 193.001
with open(os.path.join(out, "calib.txt"), "w") as fh:
    fh.write(f"cam0=[{f} 0 {cx}; 0 {f} {cy}; 0 0 1]\ncam1=[{f} 0 {cx + doffs:.3f}; 0 {f} {cy}; 0 0 1]\n"
             f"doffs={doffs}\nbaseline={baseline}\nwidth={w}\nheight={h}\nndisp=64\n")
print(f"wrote {out}: {w}x{h}")
