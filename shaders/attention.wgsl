// scaled_dot_product_attention over (B, H, L, D) queries and (B, H, S, D) keys, (B, H, S, Dv)
// values, with an optional additive mask broadcast to (B, H, L, S) and is_causal. Streaming
// softmax (running max and sum): no L x S matrix is stored, forward or backward. The backward
// recomputes each row's log-sum-exp (row_stats), then the query gradient loops over keys per
// query row and the key/value gradients loop over queries per key row: no atomics.
override CAUSAL: u32 = 0u;
override HAS_MASK: u32 = 0u;

struct P {
    b: u32, h: u32, l: u32, s: u32,
    d: u32, dv: u32, scale: f32, pad: u32,
    ms: vec4<u32>,  // mask strides over (b, h, l, s), 0 on broadcast dims
}
@group(0) @binding(0) var<uniform> p: P;
@group(0) @binding(1) var<storage, read_write> q: array<f32>;
@group(0) @binding(2) var<storage, read_write> k: array<f32>;
@group(0) @binding(3) var<storage, read_write> v: array<f32>;
@group(0) @binding(4) var<storage, read_write> mask: array<f32>;
@group(0) @binding(5) var<storage, read_write> b5: array<f32>;
@group(0) @binding(6) var<storage, read_write> b6: array<f32>;
@group(0) @binding(7) var<storage, read_write> b7: array<f32>;

const NEG_INF: f32 = -3.4028235e38;

// Score of query row `qi` (flat over B, H, L) against key `s`; NEG_INF where masked out.
fn score(qi: u32, s: u32) -> f32 {
    let l = qi % p.l;
    let bh = qi / p.l;
    if (CAUSAL == 1u && s > l) { return NEG_INF; }
    let qb = qi * p.d;
    let kb = (bh * p.s + s) * p.d;
    var acc = 0.0;
    for (var j = 0u; j < p.d; j++) { acc = fma(q[qb + j], k[kb + j], acc); }
    var sc = acc * p.scale;
    if (HAS_MASK == 1u) {
        let bb = bh / p.h;
        let hh = bh % p.h;
        sc += mask[bb * p.ms.x + hh * p.ms.y + l * p.ms.z + s * p.ms.w];
    }
    return max(sc, NEG_INF);
}

// b5 = output (B, H, L, Dv). One invocation per query row; Dv <= 256.
@compute @workgroup_size(64)
fn forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let qi = lin_id(gid, nwg, 64u);
    if (qi >= p.b * p.h * p.l) { return; }
    let bh = qi / p.l;
    var acc: array<f32, 256>;
    for (var j = 0u; j < p.dv; j++) { acc[j] = 0.0; }
    var m = NEG_INF;
    var sum = 0.0;
    for (var s = 0u; s < p.s; s++) {
        let sc = score(qi, s);
        if (sc <= NEG_INF) { continue; }
        let mn = max(m, sc);
        let corr = exp(m - mn);
        let w = exp(sc - mn);
        sum = sum * corr + w;
        let vb = (bh * p.s + s) * p.dv;
        for (var j = 0u; j < p.dv; j++) { acc[j] = fma(w, v[vb + j], acc[j] * corr); }
        m = mn;
    }
    let ob = qi * p.dv;
    for (var j = 0u; j < p.dv; j++) { b5[ob + j] = acc[j] / sum; }
}

// v slot = output O, b5 = grad of O, b6 = per query row (log-sum-exp, sum_j dO_j O_j).
@compute @workgroup_size(64)
fn row_stats(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let qi = lin_id(gid, nwg, 64u);
    if (qi >= p.b * p.h * p.l) { return; }
    var m = NEG_INF;
    var sum = 0.0;
    for (var s = 0u; s < p.s; s++) {
        let sc = score(qi, s);
        if (sc <= NEG_INF) { continue; }
        let mn = max(m, sc);
        sum = sum * exp(m - mn) + exp(sc - mn);
        m = mn;
    }
    var dd = 0.0;
    for (var j = 0u; j < p.dv; j++) { dd = fma(b5[qi * p.dv + j], v[qi * p.dv + j], dd); }  // O is bound in the `v` slot }
    b6[2u * qi] = m + log(sum);
    b6[2u * qi + 1u] = dd;
}

// b5 = grad of O, b6 = row stats, b7 = grad of Q (B, H, L, D).
@compute @workgroup_size(64)
fn backward_q(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let qi = lin_id(gid, nwg, 64u);
    if (qi >= p.b * p.h * p.l) { return; }
    let bh = qi / p.l;
    let lse = b6[2u * qi];
    let dd = b6[2u * qi + 1u];
    var acc: array<f32, 256>;
    for (var j = 0u; j < p.d; j++) { acc[j] = 0.0; }
    for (var s = 0u; s < p.s; s++) {
        let sc = score(qi, s);
        if (sc <= NEG_INF) { continue; }
        let pr = exp(sc - lse);
        let vb = (bh * p.s + s) * p.dv;
        var dp = 0.0;
        for (var j = 0u; j < p.dv; j++) { dp = fma(b5[qi * p.dv + j], v[vb + j], dp); }
        let ds = pr * (dp - dd) * p.scale;
        let kb = (bh * p.s + s) * p.d;
        for (var j = 0u; j < p.d; j++) { acc[j] = fma(ds, k[kb + j], acc[j]); }
    }
    for (var j = 0u; j < p.d; j++) { b7[qi * p.d + j] = acc[j]; }
}

// b5 = grad of O, b6 = row stats, b7 = (grad of K (B, H, S, D), then grad of V (B, H, S, Dv)).
// One invocation per key row.
@compute @workgroup_size(64)
fn backward_kv(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let ki = lin_id(gid, nwg, 64u);
    if (ki >= p.b * p.h * p.s) { return; }
    let bh = ki / p.s;
    let s = ki % p.s;
    var dk: array<f32, 256>;
    var dv: array<f32, 256>;
    for (var j = 0u; j < p.d; j++) { dk[j] = 0.0; }
    for (var j = 0u; j < p.dv; j++) { dv[j] = 0.0; }
    for (var l = 0u; l < p.l; l++) {
        let qi = bh * p.l + l;
        let sc = score(qi, s);
        if (sc <= NEG_INF) { continue; }
        let pr = exp(sc - b6[2u * qi]);
        let vb = ki * p.dv;
        var dp = 0.0;
        for (var j = 0u; j < p.dv; j++) {
            let g = b5[qi * p.dv + j];
            dp = fma(g, v[vb + j], dp);
            dv[j] = fma(pr, g, dv[j]);
        }
        let ds = pr * (dp - b6[2u * qi + 1u]) * p.scale;
        for (var j = 0u; j < p.d; j++) { dk[j] = fma(ds, q[qi * p.d + j], dk[j]); }
    }
    for (var j = 0u; j < p.d; j++) { b7[ki * p.d + j] = dk[j]; }
    let vo = p.b * p.h * p.s * p.d;
    for (var j = 0u; j < p.dv; j++) { b7[vo + ki * p.dv + j] = dv[j]; }
}
