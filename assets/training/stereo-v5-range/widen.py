#!/usr/bin/env python3
"""Widens a light stereo branch's disparity range (issue 13: near-range headroom).

The light branch carries disparity as channels of its 2-D aggregation: the input conv reads
[correlation (D), ZNCC (D, when zncc_window > 0), features (fpn)] and the head writes D logits,
D = max_disp / 4. Widening to a new max_disp keeps every learned weight and adds the new
candidates neutrally: zero input weights for the new volume channels, and head rows with zero
weights whose bias is the old top candidate's, so that until training moves them the new
candidates' logits are that bias plus the cost skip's temperature x cost.

With --argmin-radius R it also sets the branch's argmin_radius (D_init's soft-argmin over R
candidates either side of the most likely one; no weights change), and NEW_MAX_DISP may then be
the current one.

usage: widen.py IN.safetensors OUT.safetensors NEW_MAX_DISP [--argmin-radius R]   (numpy only)
"""

import json
import struct
import sys

import numpy as np


def read(path):
    with open(path, "rb") as f:
        n = struct.unpack("<Q", f.read(8))[0]
        header = json.loads(f.read(n))
        blob = f.read()
    meta = header.pop("__metadata__", {})
    tensors = {}
    for name, t in header.items():
        if t["dtype"] != "F32":
            sys.exit(f"{path}: tensor {name} is {t['dtype']}, expected F32")
        a, b = t["data_offsets"]
        tensors[name] = np.frombuffer(blob[a:b], dtype="<f4").reshape(t["shape"]).copy()
    return meta, tensors


def write(path, meta, tensors):
    header, chunks, off = {"__metadata__": meta}, [], 0
    for name in sorted(tensors):
        b = np.ascontiguousarray(tensors[name], dtype="<f4").tobytes()
        header[name] = {"dtype": "F32", "shape": list(tensors[name].shape), "data_offsets": [off, off + len(b)]}
        chunks.append(b)
        off += len(b)
    h = json.dumps(header, separators=(",", ":")).encode()
    h += b" " * (-len(h) % 8)
    with open(path, "wb") as f:
        f.write(struct.pack("<Q", len(h)) + h + b"".join(chunks))


def main():
    args = sys.argv[1:]
    radius = None
    if len(args) == 5 and args[3] == "--argmin-radius":
        radius = int(args[4])
        args = args[:3]
    if len(args) != 3:
        sys.exit(__doc__)
    src, dst, new_max = args[0], args[1], int(args[2])
    meta, t = read(src)
    cfg = json.loads(meta["geostereo.config"])
    if cfg["branch"] != "light":
        sys.exit(f"{src}: branch {cfg['branch']}, only light is supported")
    c = cfg["config"]
    d, nd = c["max_disp"] // 4, new_max // 4
    if new_max % 4 or nd < d or (nd == d and radius is None):
        sys.exit(f"new max_disp {new_max} must be a multiple of 4 above {c['max_disp']} (or equal, with --argmin-radius)")
    if radius is not None:
        if radius < 0:
            sys.exit(f"--argmin-radius {radius} must not be negative")
        c["argmin_radius"] = radius
    if nd == d:
        meta["geostereo.config"] = json.dumps(cfg, indent=2)
        write(dst, meta, t)
        print(f"{dst}: argmin_radius {radius}")
        return
    volumes = 2 if c.get("zncc_window", 0) > 0 else 1

    w = t["aggregation.input.conv.weight"]  # (out, volumes * D + fpn, k, k)
    out, _, k, _ = w.shape
    parts = [w[:, i * d:(i + 1) * d] for i in range(volumes)]
    pad = np.zeros((out, nd - d, k, k), dtype=w.dtype)
    t["aggregation.input.conv.weight"] = np.concatenate([x for p in parts for x in (p, pad)] + [w[:, volumes * d:]], axis=1)

    hw, hb = t["aggregation.head.weight"], t["aggregation.head.bias"]  # (D, C, k, k), (D,)
    t["aggregation.head.weight"] = np.concatenate([hw, np.zeros((nd - d,) + hw.shape[1:], dtype=hw.dtype)])
    t["aggregation.head.bias"] = np.concatenate([hb, np.full(nd - d, hb[-1], dtype=hb.dtype)])

    c["max_disp"] = new_max
    meta["geostereo.config"] = json.dumps(cfg, indent=2)
    write(dst, meta, t)
    print(f"{dst}: max_disp {new_max} ({nd} candidates, was {d}), argmin_radius {c.get('argmin_radius', 0)}")


if __name__ == "__main__":
    main()
