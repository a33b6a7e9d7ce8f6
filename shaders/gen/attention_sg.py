#!/usr/bin/env python3
"""Writes the subgroup attention forward kernels `forward_sg_<D4>` (f32 storage) and
`forward_sg_f16_<D4>` (f16 storage, f32 arithmetic) and their gradient kernels into
shaders/generated/attention_sg.wgsl (one `// #ifdef SUBGROUPS` section, appended to
shaders/attention.wgsl at load), for head dims D = Dv = 4 * D4 in DIMS.

Why this shape (lavapipe runs a workgroup of 8 as one AVX2 register; see matmul_sg.py):
- lane l owns query rows r0 + l + 8 q (q < RB), its queries and accumulators in named registers;
- keys come in blocks of 8: lane l gathers key/value row s0 + l once, and every lane receives each
  of the 8 rows by subgroupBroadcast (a register permute), instead of a per-key load that lavapipe
  would gather 8 times over;
- the running max is updated once per block of 8 keys, so the accumulator rescale costs 1/8.

The gradient kernels (row_stats_sg, backward_q_sg, backward_kv_sg) share the scheme, with RB_BWD
row groups per lane: they keep three or four operand rows per row group in registers.

    python3 shaders/gen/attention_sg.py [RB RB_BWD]   # defaults 4 2: 32 and 16 rows per workgroup
"""
import os
import sys

RB, RB_BWD = (int(sys.argv[1]), int(sys.argv[2])) if len(sys.argv) == 3 else (4, 2)
DIMS = [2, 4, 8, 10, 16]  # head dims 8, 16, 32, 40, 64
HERE = os.path.dirname(os.path.abspath(__file__))
# regenerate.sh --check points GEOSTEREO_GENERATED at a scratch folder.
PATH = os.path.join(os.environ.get("GEOSTEREO_GENERATED", os.path.join(HERE, "..", "generated")), "attention_sg.wgsl")


def head(w, name, rb):
    """Entry point with 8 lanes; head bh = wid.y (+ 65535 wid.z), rows r0 .. r0 + 8 rb of it."""
    w("@compute @workgroup_size(8)")
    w(f"fn {name}(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {{")
    w("    let bh = wid.y + wid.z * 65535u;")
    w("    if (bh >= p.b * p.h) { return; }")
    w("    let lane = lid.x;")
    w(f"    let r0 = wid.x * {8 * rb}u;")


def kernel(d4, f16):
    o = []
    w = o.append
    name = f"forward_sg_f16_{d4}" if f16 else f"forward_sg_{d4}"
    ld = (lambda buf, i: f"unpack4({buf[0]}h[{i}])") if f16 else (lambda buf, i: f"{buf[0]}4[{i}]")
    head(w, name, RB)
    for q in range(RB):
        w(f"    let lq{q} = r0 + {8 * q}u + lane;")
        w(f"    let lc{q} = min(lq{q}, p.l - 1u);")
        w(f"    let qb{q} = (bh * p.l + lc{q}) * {d4}u;")
        for j in range(d4):
            w(f"    let qq{q}_{j} = {ld('q', f'qb{q} + {j}u')} * p.scale;")
            w(f"    var a{q}_{j} = vec4<f32>(0.0);")
        w(f"    var m{q} = NEG_INF;")
        w(f"    var sum{q} = 0.0;")
    w("    var send = p.s;")
    w(f"    if (CAUSAL == 1u) {{ send = min(p.s, r0 + {8 * RB}u); }}")
    w("    for (var s0 = 0u; s0 < send; s0 += 8u) {")
    w("        let kb = (bh * p.s + min(s0 + lane, p.s - 1u)) * " + f"{d4}u;")
    for j in range(d4):
        w(f"        let kl{j} = {ld('k', f'kb + {j}u')};")
        w(f"        let vl{j} = {ld('v', f'kb + {j}u')};")
    for c in range(8):
        for j in range(d4):
            w(f"        let k{c}_{j} = subgroupBroadcast(kl{j}, {c}u);")
        for q in range(RB):
            w("        {")
            w(f"            var dv = qq{q}_0 * k{c}_0;")
            for j in range(1, d4):
                w(f"            dv = fma(qq{q}_{j}, k{c}_{j}, dv);")
            w(f"            s{q}_{c} = dv.x + dv.y + dv.z + dv.w;")
            cond = f"s0 + {c}u >= p.s || (CAUSAL == 1u && s0 + {c}u > lc{q})"
            w(f"            if ({cond}) {{ s{q}_{c} = NEG_INF; }}")
            w("        }")
    for q in range(RB):
        mx = f"s{q}_0"
        for c in range(1, 8):
            mx = f"max({mx}, s{q}_{c})"
        w(f"        let mb{q} = max(m{q}, {mx});")
        w(f"        let corr{q} = exp(m{q} - mb{q});")
        for c in range(8):
            w(f"        let w{q}_{c} = exp(s{q}_{c} - mb{q});")
        tot = " + ".join(f"w{q}_{c}" for c in range(8))
        w(f"        sum{q} = sum{q} * corr{q} + {tot};")
        w(f"        m{q} = mb{q};")
        for j in range(d4):
            w(f"        a{q}_{j} = a{q}_{j} * corr{q};")
    for c in range(8):
        for j in range(d4):
            w(f"        let v{c}_{j} = subgroupBroadcast(vl{j}, {c}u);")
        for q in range(RB):
            w(f"        let ww{q}_{c} = vec4<f32>(w{q}_{c});")
            for j in range(d4):
                w(f"        a{q}_{j} = fma(ww{q}_{c}, v{c}_{j}, a{q}_{j});")
    w("    }")
    for q in range(RB):
        w(f"    if (lq{q} < p.l) {{")
        w(f"        let inv = 1.0 / sum{q};")
        for j in range(d4):
            w(f"        o4[qb{q} + {j}u] = a{q}_{j} * inv;")
        w("    }")
    w("}")
    # The scores are declared up front: WGSL has no block-scoped `var` that outlives its braces.
    decl = "    " + " ".join(f"var s{q}_{c} = 0.0;" for q in range(RB) for c in range(8))
    i = o.index("    for (var s0 = 0u; s0 < send; s0 += 8u) {")
    o.insert(i, decl)
    return "\n".join(o)


def dot(w, acc, xs, ys, indent):
    w(f"{indent}var {acc} = {xs[0]} * {ys[0]};")
    for x, y in zip(xs[1:], ys[1:]):
        w(f"{indent}{acc} = fma({x}, {y}, {acc});")


def prob_and_ds(w, d4, qk, gv, lse, dd, masked):
    """pr = P_is from the stored log-sum-exp (0 where masked) and ds = pr (dO_i . V_s - D_i) scale,
    from the named vec4 rows qk = (query, key) and gv = (grad output, value) (q/k carry the scale)."""
    ind = "            "
    dot(w, "sv", [f"{qk[0]}{j}" for j in range(d4)], [f"{qk[1]}{j}" for j in range(d4)], ind)
    dot(w, "dp", [f"{gv[0]}{j}" for j in range(d4)], [f"{gv[1]}{j}" for j in range(d4)], ind)
    w(f"{ind}var pr = exp(sv.x + sv.y + sv.z + sv.w - {lse});")
    w(f"{ind}if ({masked}) {{ pr = 0.0; }}")
    w(f"{ind}let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - {dd}) * p.scale);")


def row_stats(d4):
    # Per query row (log-sum-exp, dO . O) as row_stats_lanes; O comes in the `v4` slot, dO in `o4`.
    o = []
    w = o.append
    head(w, f"row_stats_sg_{d4}", RB)
    for q in range(RB):
        w(f"    let lq{q} = r0 + {8 * q}u + lane;")
        w(f"    let lc{q} = min(lq{q}, p.l - 1u);")
        w(f"    let qb{q} = (bh * p.l + lc{q}) * {d4}u;")
        for j in range(d4):
            w(f"    let qq{q}_{j} = q4[qb{q} + {j}u] * p.scale;")
        w(f"    var m{q} = NEG_INF;")
        w(f"    var sum{q} = 0.0;")
    w("    " + " ".join(f"var s{q}_{c} = 0.0;" for q in range(RB) for c in range(8)))
    w("    var send = p.s;")
    w(f"    if (CAUSAL == 1u) {{ send = min(p.s, r0 + {8 * RB}u); }}")
    w("    for (var s0 = 0u; s0 < send; s0 += 8u) {")
    w(f"        let kb = (bh * p.s + min(s0 + lane, p.s - 1u)) * {d4}u;")
    for j in range(d4):
        w(f"        let kl{j} = k4[kb + {j}u];")
    for c in range(8):
        for j in range(d4):
            w(f"        let k{c}_{j} = subgroupBroadcast(kl{j}, {c}u);")
        for q in range(RB):
            w("        {")
            dot(w, "dv", [f"qq{q}_{j}" for j in range(d4)], [f"k{c}_{j}" for j in range(d4)], "            ")
            w(f"            s{q}_{c} = dv.x + dv.y + dv.z + dv.w;")
            w(f"            if (s0 + {c}u >= p.s || (CAUSAL == 1u && s0 + {c}u > lc{q})) {{ s{q}_{c} = NEG_INF; }}")
            w("        }")
    for q in range(RB):
        mx = f"s{q}_0"
        for c in range(1, 8):
            mx = f"max({mx}, s{q}_{c})"
        w(f"        let mb{q} = max(m{q}, {mx});")
        tot = " + ".join(f"exp(s{q}_{c} - mb{q})" for c in range(8))
        w(f"        sum{q} = sum{q} * exp(m{q} - mb{q}) + {tot};")
        w(f"        m{q} = mb{q};")
    w("    }")
    for q in range(RB):
        w(f"    if (lq{q} < p.l) {{")
        dot(w, "dd", [f"o4[qb{q} + {j}u]" for j in range(d4)], [f"v4[qb{q} + {j}u]" for j in range(d4)], "        ")
        w(f"        let qi = bh * p.l + lq{q};")
        w(f"        b6[2u * qi] = m{q} + log(sum{q});")
        w("        b6[2u * qi + 1u] = dd.x + dd.y + dd.z + dd.w;")
        w("    }")
    w("}")
    return "\n".join(o)


def backward_q(d4, rb):
    # dQ_i = scale sum_s P_is (dO_i . V_s - D_i) K_s. dO in the `o4` slot, stats in b6, dQ to out4.
    o = []
    w = o.append
    head(w, f"backward_q_sg_{d4}", rb)
    for q in range(rb):
        w(f"    let lq{q} = r0 + {8 * q}u + lane;")
        w(f"    let lc{q} = min(lq{q}, p.l - 1u);")
        w(f"    let qi{q} = bh * p.l + lc{q};")
        w(f"    let lse{q} = b6[2u * qi{q}];")
        w(f"    let dd{q} = b6[2u * qi{q} + 1u];")
        for j in range(d4):
            w(f"    let qq{q}_{j} = q4[qi{q} * {d4}u + {j}u] * p.scale;")
            w(f"    let go{q}_{j} = o4[qi{q} * {d4}u + {j}u];")
            w(f"    var g{q}_{j} = vec4<f32>(0.0);")
    w("    var send = p.s;")
    w(f"    if (CAUSAL == 1u) {{ send = min(p.s, r0 + {8 * rb}u); }}")
    w("    for (var s0 = 0u; s0 < send; s0 += 8u) {")
    w(f"        let kb = (bh * p.s + min(s0 + lane, p.s - 1u)) * {d4}u;")
    for j in range(d4):
        w(f"        let kl{j} = k4[kb + {j}u];")
        w(f"        let vl{j} = v4[kb + {j}u];")
    for c in range(8):
        for j in range(d4):
            w(f"        let k{c}_{j} = subgroupBroadcast(kl{j}, {c}u);")
            w(f"        let v{c}_{j} = subgroupBroadcast(vl{j}, {c}u);")
        for q in range(rb):
            w("        {")
            masked = f"s0 + {c}u >= p.s || (CAUSAL == 1u && s0 + {c}u > lc{q})"
            prob_and_ds(w, d4, (f"qq{q}_", f"k{c}_"), (f"go{q}_", f"v{c}_"), f"lse{q}", f"dd{q}", masked)
            for j in range(d4):
                w(f"            g{q}_{j} = fma(ds, k{c}_{j}, g{q}_{j});")
            w("        }")
    w("    }")
    for q in range(rb):
        w(f"    if (lq{q} < p.l) {{")
        for j in range(d4):
            w(f"        out4[qi{q} * {d4}u + {j}u] = g{q}_{j};")
        w("    }")
    w("}")
    return "\n".join(o)


def backward_kv(d4, rb):
    # Lane owns key rows: dK_s = scale sum_i P_is (dO_i . V_s - D_i) Q_i, dV_s = sum_i P_is dO_i;
    # dK then dV into out4 (the dV half starts at B H S D / 4).
    o = []
    w = o.append
    head(w, f"backward_kv_sg_{d4}", rb)
    for q in range(rb):
        w(f"    let sq{q} = r0 + {8 * q}u + lane;")
        w(f"    let sc{q} = min(sq{q}, p.s - 1u);")
        w(f"    let ki{q} = bh * p.s + sc{q};")
        for j in range(d4):
            w(f"    let kk{q}_{j} = k4[ki{q} * {d4}u + {j}u] * p.scale;")
            w(f"    let vv{q}_{j} = v4[ki{q} * {d4}u + {j}u];")
            w(f"    var dk{q}_{j} = vec4<f32>(0.0);")
            w(f"    var dv{q}_{j} = vec4<f32>(0.0);")
    w("    var lstart = 0u;")
    w("    if (CAUSAL == 1u) { lstart = r0; }")
    w("    for (var l0 = lstart; l0 < p.l; l0 += 8u) {")
    w("        let ql = bh * p.l + min(l0 + lane, p.l - 1u);")
    w("        let lsel = b6[2u * ql];")
    w("        let ddl = b6[2u * ql + 1u];")
    for j in range(d4):
        w(f"        let ql{j} = q4[ql * {d4}u + {j}u];")
        w(f"        let gl{j} = o4[ql * {d4}u + {j}u];")
    for c in range(8):
        w(f"        let lse{c} = subgroupBroadcast(lsel, {c}u);")
        w(f"        let dd{c} = subgroupBroadcast(ddl, {c}u);")
        for j in range(d4):
            w(f"        let q{c}_{j} = subgroupBroadcast(ql{j}, {c}u);")
            w(f"        let g{c}_{j} = subgroupBroadcast(gl{j}, {c}u);")
        for q in range(rb):
            w("        {")
            masked = f"l0 + {c}u >= p.l || (CAUSAL == 1u && sc{q} > l0 + {c}u)"
            prob_and_ds(w, d4, (f"q{c}_", f"kk{q}_"), (f"g{c}_", f"vv{q}_"), f"lse{c}", f"dd{c}", masked)
            w("            let pv = vec4<f32>(pr);")
            for j in range(d4):
                w(f"            dk{q}_{j} = fma(ds, q{c}_{j}, dk{q}_{j});")
                w(f"            dv{q}_{j} = fma(pv, g{c}_{j}, dv{q}_{j});")
            w("        }")
    w("    }")
    w(f"    let vo = p.b * p.h * p.s * {d4}u;")
    for q in range(rb):
        w(f"    if (sq{q} < p.s) {{")
        for j in range(d4):
            w(f"        out4[ki{q} * {d4}u + {j}u] = dk{q}_{j};")
            w(f"        out4[vo + ki{q} * {d4}u + {j}u] = dv{q}_{j};")
        w("    }")
    w("}")
    return "\n".join(o)



parts = [
    "// Generated by shaders/gen/attention_sg.py (shaders/gen/regenerate.sh); edit that, not this.",
    "// #ifdef SUBGROUPS",
    f"// forward_sg_<D4>: {8 * RB} query rows per workgroup of 8 lanes, keys in blocks of 8 shared by",
    "// subgroupBroadcast. Bindings 8..11 are the vec4 views of q, k, v and the output; 12..14 the",
    "// f16 views (4 halves per vec2<u32>) of q, k, v for forward_sg_f16_<D4>.",
    "@group(0) @binding(12) var<storage, read_write> qh: array<vec2<u32>>;",
    "@group(0) @binding(13) var<storage, read_write> kh: array<vec2<u32>>;",
    "@group(0) @binding(14) var<storage, read_write> vh: array<vec2<u32>>;",
    "// The gradient kernels write their result through binding 15.",
    "@group(0) @binding(15) var<storage, read_write> out4: array<vec4<f32>>;",
    "",
]
for d in DIMS:
    parts += [kernel(d, False), "", kernel(d, True), "", row_stats(d), "", backward_q(d, RB_BWD), "", backward_kv(d, RB_BWD), ""]
parts += ["// #endif"]
open(PATH, "w").write("\n".join(parts) + "\n")
print(f"wrote forward_sg ({8 * RB} rows per workgroup) for D4 in {DIMS} into {os.path.normpath(PATH)}")
