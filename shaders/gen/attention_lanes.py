#!/usr/bin/env python3
"""Writes the unrolled `forward_lanes_<D4>` attention kernels (and their gradient kernels) into
shaders/generated/attention_lanes.wgsl, appended to shaders/attention.wgsl at load, for head dims
D = Dv = 4 * D4 in DIMS. Unrolled for the reason given in matmul_sg.py: lavapipe keeps
loop-indexed vec4 arrays in memory (3.3 GFLOP/s at (1, 8, 1024, 40)), named registers are 2x
faster (6.4).

    python3 shaders/gen/attention_lanes.py
"""
import os

DIMS = [2, 4, 8, 10, 16]  # head dims 8, 16, 32, 40, 64
HERE = os.path.dirname(os.path.abspath(__file__))
# regenerate.sh --check points GEOSTEREO_GENERATED at a scratch folder.
PATH = os.path.join(os.environ.get("GEOSTEREO_GENERATED", os.path.join(HERE, "..", "generated")), "attention_lanes.wgsl")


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


def head(w, name, d4, rows):
    """Lane = one row (query rows for rows == 'l', key rows for 's') of head bh = wid.y (+ z)."""
    w("@compute @workgroup_size(8)")
    w(f"fn {name}_{d4}(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {{")
    w("    let bh = wid.y + wid.z * 65535u;")
    w("    if (bh >= p.b * p.h) { return; }")
    w("    let nrow = " + ("p.l" if rows == "l" else "p.s") + ";")
    w("    let row = wid.x * 8u + lid.x;")
    w("    let rc = min(row, nrow - 1u);")


def score_lines(w, d4, qname, kname, indent="        "):
    w(indent + "var dv = vec4<f32>(0.0);")
    for j in range(d4):
        w(indent + f"dv = fma({qname(j)}, {kname(j)}, dv);")
    w(indent + "var sc = (dv.x + dv.y + dv.z + dv.w) * p.scale;")


def row_stats(d4):
    # lse and sum_j dO_j O_j per query row; O sits in the `v4` slot, dO in `o4` (see attention.rs).
    o = []
    w = o.append
    head(w, "row_stats_lanes", d4, "l")
    w("    let qi = bh * p.l + rc;")
    for j in range(d4):
        w(f"    let qq{j} = q4[qi * {d4}u + {j}u];")
    w("    var m = NEG_INF;")
    w("    var sum = 0.0;")
    w("    var send = p.s;")
    w("    if (CAUSAL == 1u) { send = min(p.s, wid.x * 8u + 8u); }")
    w("    for (var s = 0u; s < send; s++) {")
    w(f"        let kb = (bh * p.s + s) * {d4}u;")
    score_lines(w, d4, lambda j: f"qq{j}", lambda j: f"k4[kb + {j}u]")
    w("        if (CAUSAL == 1u && s > rc) { continue; }")
    w("        let mn = max(m, sc);")
    w("        sum = sum * exp(m - mn) + exp(sc - mn);")
    w("        m = mn;")
    w("    }")
    w("    var dd = vec4<f32>(0.0);")
    for j in range(d4):
        w(f"    dd = fma(o4[qi * {d4}u + {j}u], v4[qi * {d4}u + {j}u], dd);")
    w("    if (row < p.l) {")
    w("        b6[2u * qi] = m + log(sum);")
    w("        b6[2u * qi + 1u] = dd.x + dd.y + dd.z + dd.w;")
    w("    }")
    w("}")
    return "\n".join(o)


def backward_q(d4):
    # dQ_i = sum_s P_is (dO_i . V_s - D_i) K_s scale; dO in `o4`, stats in b6, dQ to b7 as scalars.
    o = []
    w = o.append
    head(w, "backward_q_lanes", d4, "l")
    w("    let qi = bh * p.l + rc;")
    w("    let lse = b6[2u * qi];")
    w("    let dd = b6[2u * qi + 1u];")
    for j in range(d4):
        w(f"    let qq{j} = q4[qi * {d4}u + {j}u];")
        w(f"    let go{j} = o4[qi * {d4}u + {j}u];")
        w(f"    var g{j} = vec4<f32>(0.0);")
    w("    var send = p.s;")
    w("    if (CAUSAL == 1u) { send = min(p.s, wid.x * 8u + 8u); }")
    w("    for (var s = 0u; s < send; s++) {")
    w(f"        let kb = (bh * p.s + s) * {d4}u;")
    score_lines(w, d4, lambda j: f"qq{j}", lambda j: f"k4[kb + {j}u]")
    w("        var pr = exp(sc - lse);")
    w("        if (CAUSAL == 1u && s > rc) { pr = 0.0; }")
    w("        var dp = vec4<f32>(0.0);")
    for j in range(d4):
        w(f"        dp = fma(go{j}, v4[kb + {j}u], dp);")
    w("        let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd) * p.scale);")
    for j in range(d4):
        w(f"        g{j} = fma(ds, k4[kb + {j}u], g{j});")
    w("    }")
    w("    if (row < p.l) {")
    for j in range(d4):
        for c in range(4):
            w(f"        b7[qi * {4 * d4}u + {4 * j + c}u] = g{j}[{c}];")
    w("    }")
    w("}")
    return "\n".join(o)


def backward_kv(d4):
    # Lane = key row s: dK_s = sum_i P_is (dO_i . V_s - D_i) Q_i scale, dV_s = sum_i P_is dO_i.
    o = []
    w = o.append
    head(w, "backward_kv_lanes", d4, "s")
    w("    let ki = bh * p.s + rc;")
    for j in range(d4):
        w(f"    let kk{j} = k4[ki * {d4}u + {j}u];")
        w(f"    let vv{j} = v4[ki * {d4}u + {j}u];")
        w(f"    var dk{j} = vec4<f32>(0.0);")
        w(f"    var dv{j} = vec4<f32>(0.0);")
    w("    var l0 = 0u;")
    w("    if (CAUSAL == 1u) { l0 = wid.x * 8u; }")
    w("    for (var l = l0; l < p.l; l++) {")
    w("        let qi = bh * p.l + l;")
    w(f"        let qb = qi * {d4}u;")
    score_lines(w, d4, lambda j: f"q4[qb + {j}u]", lambda j: f"kk{j}")
    w("        var pr = exp(sc - b6[2u * qi]);")
    w("        if (CAUSAL == 1u && rc > l) { pr = 0.0; }")
    w("        var dp = vec4<f32>(0.0);")
    for j in range(d4):
        w(f"        dp = fma(o4[qb + {j}u], vv{j}, dp);")
    w("        let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - b6[2u * qi + 1u]) * p.scale);")
    w("        let pv = vec4<f32>(pr);")
    for j in range(d4):
        w(f"        dk{j} = fma(ds, q4[qb + {j}u], dk{j});")
        w(f"        dv{j} = fma(pv, o4[qb + {j}u], dv{j});")
    w("    }")
    w("    if (row < p.s) {")
    w(f"        let vo = p.b * p.h * p.s * {4 * d4}u;")
    for j in range(d4):
        for c in range(4):
            w(f"        b7[ki * {4 * d4}u + {4 * j + c}u] = dk{j}[{c}];")
            w(f"        b7[vo + ki * {4 * d4}u + {4 * j + c}u] = dv{j}[{c}];")
    w("    }")
    w("}")
    return "\n".join(o)


parts = []
for d in DIMS:
    parts += [kernel(d), row_stats(d), backward_q(d), backward_kv(d)]
header = "// Generated by shaders/gen/attention_lanes.py (shaders/gen/regenerate.sh); edit that, not this.\n"
open(PATH, "w").write(header + "\n\n".join(parts) + "\n")
print(f"wrote forward_lanes for D4 in {DIMS} into {os.path.normpath(PATH)}")
