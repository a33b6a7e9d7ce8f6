#!/usr/bin/env python3
"""The planar gate's residual on the disparity (not adopted; training README, end of "Trusting
the plane fits where the disparity is planar"): where the best voting window's fit residual is
small, that window's plane evaluated at the pixel replaces the matching step's disparity. Runs
on the folders matching-step/prototype.py leaves in /tmp/matching-step (and `moto`, as in
matching-step/gating.py).

    python3 assets/training/planar-gate/disparity.py scenes,floor,dense,hard[,moto]
"""
import sys, glob, os
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "matching-step"))
import numpy as np
from prototype import nonoccluded, pfm, report, score
import importlib.util

# The gate's prototype (this folder's prototype.py; the name `prototype` is matching-step's).
_spec = importlib.util.spec_from_file_location("planar_gate", os.path.join(os.path.dirname(os.path.abspath(__file__)), "prototype.py"))
planar_gate = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(planar_gate)

def run(folders, label):
    rows = {"engine": []}
    for f in folders:
        d = pfm(f + "engine/disparity.pfm"); gt = pfm(f + "disp0.pfm"); m = nonoccluded(f, gt)
        rows["engine"].append(score(d, gt, m))
        for win in (9, 15, 25):
            r, v = planar_gate.best_window(d, win)
            for r0, r1 in ((0.05, 0.2), (0.1, 0.3), (0.2, 0.5)):
                g = np.clip((r1 - r) / (r1 - r0), 0, 1)
                rows.setdefault(f"win {win}, ramp {r0}..{r1}", []).append(score(g * v + (1 - g) * d, gt, m))
    report(label, rows, 28)


for kind in sys.argv[1].split(","):
    run(["/tmp/moto/"] if kind == "moto" else sorted(glob.glob(f"/tmp/matching-step/{kind}/*/")), kind)
