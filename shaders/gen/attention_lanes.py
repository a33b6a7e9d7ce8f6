#!/usr/bin/env python3
"""Writes the unrolled `forward_lanes_<D4>` attention kernels into shaders/attention.wgsl (between
`// #generated lanes` and `// #end generated`), for head dims D = Dv = 4 * D4 in DIMS. Unrolled
for the reason given in matmul_sg.py: lavapipe keeps loop-indexed vec4 arrays in memory (3.3
GFLOP/s at (1, 8, 1024, 40)), named registers are 2x faster (6.4).

    python3 shaders/gen/attention_lanes.py
"""
import os

DIMS = [2, 4, 8, 10, 16]  # head dims 8, 16, 32, 40, 64
HERE = os.path.dirname(os.path.abspath(__file__))
PATH = os.path.join(HERE, "..", "attention.wgsl")


def kernel(d4):
    o = []
    w = o.append
    w("@compute @workgroup_size(8)")
    w(f"fn forward_lanes_{d4}(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {{")
    w("    let bh = wid.y + wid.z * 65535u;")
    w("    if (bh >= p.b * p.h) { return; }")
    w("    let l = wid.x * 8u + lid.x;")
    w("    let lc = min(l, p.l - 1u);")
    w("    let qi = bh * p.l + lc;")
    for j in range(d4):
        w(f"    let qq{j} = q4[qi * {d4}u + {j}u] * p.scale;")
        w(f"    var a{j} = vec4<f32>(0.0);")
    w("    var m = NEG_INF;")
    w("    var sum = 0.0;")
    w("    var send = p.s;")
    w("    if (CAUSAL == 1u) { send = min(p.s, wid.x * 8u + 8u); }")
    w("    for (var s = 0u; s < send; s++) {")
    w(f"        let kb = (bh * p.s + s) * {d4}u;")
    w("        var dv = vec4<f32>(0.0);")
    for j in range(d4):
        w(f"        dv = fma(qq{j}, k4[kb + {j}u], dv);")
    w("        var sc = dv.x + dv.y + dv.z + dv.w;")
    w("        if (CAUSAL == 1u && s > lc) { sc = NEG_INF; }")
    w("        let mn = max(m, sc);")
    w("        let corr = vec4<f32>(exp(m - mn));")
    w("        let wt = select(exp(sc - mn), 0.0, sc <= NEG_INF);")
    w("        sum = sum * corr.x + wt;")
    w("        let ww = vec4<f32>(wt);")
    for j in range(d4):
        w(f"        a{j} = fma(ww, v4[kb + {j}u], a{j} * corr);")
    w("        m = mn;")
    w("    }")
    w("    if (l < p.l) {")
    w(f"        let ob = (bh * p.l + l) * {d4}u;")
    for j in range(d4):
        w(f"        o4[ob + {j}u] = a{j} / sum;")
    w("    }")
    w("}")
    return "\n".join(o)


body = "// #generated lanes (shaders/gen/attention_lanes.py; edit that, not this)\n" + "\n\n".join(kernel(d) for d in DIMS) + "\n// #end generated\n"
src = open(PATH).read()
if "// #generated lanes" in src:
    a = src.index("// #generated lanes")
    b = src.index("// #end generated") + len("// #end generated\n")
    src = src[:a] + body + src[b:]
else:
    src = src.rstrip() + "\n\n" + body
open(PATH, "w").write(src)
print(f"wrote forward_lanes for D4 in {DIMS} into {os.path.normpath(PATH)}")
