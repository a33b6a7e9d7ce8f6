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

// forward_lanes: the forward for D % 4 == 0, Dv % 4 == 0 (D4 = D / 4, DV4 = Dv / 4 <= 16) and no mask:
// a workgroup of 8 is 8 consecutive query rows of one head, so every key and value load is the
// same for all lanes (one load and a broadcast on SIMD CPUs); each lane keeps its query row and
// accumulator as vec4 registers.
override D4: u32 = 1u;
override DV4: u32 = 1u;
@group(0) @binding(8) var<storage, read_write> q4: array<vec4<f32>>;
@group(0) @binding(9) var<storage, read_write> k4: array<vec4<f32>>;
@group(0) @binding(10) var<storage, read_write> v4: array<vec4<f32>>;
@group(0) @binding(11) var<storage, read_write> o4: array<vec4<f32>>;

@compute @workgroup_size(8)
fn forward_lanes(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let l = wid.x * 8u + lid.x;
    let lc = min(l, p.l - 1u);
    let qi = bh * p.l + lc;
    var qr: array<vec4<f32>, 16>;
    var acc: array<vec4<f32>, 16>;
    for (var j = 0u; j < D4; j++) { qr[j] = q4[qi * D4 + j] * p.scale; }
    for (var j = 0u; j < DV4; j++) { acc[j] = vec4<f32>(0.0); }
    var m = NEG_INF;
    var sum = 0.0;
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, wid.x * 8u + 8u); }
    for (var s = 0u; s < send; s++) {
        let kb = (bh * p.s + s) * D4;
        var dv = vec4<f32>(0.0);
        for (var j = 0u; j < D4; j++) { dv = fma(qr[j], k4[kb + j], dv); }
        var sc = dv.x + dv.y + dv.z + dv.w;
        if (CAUSAL == 1u && s > lc) { sc = NEG_INF; }
        let mn = max(m, sc);
        let corr = exp(m - mn);
        let w = select(exp(sc - mn), 0.0, sc <= NEG_INF);
        sum = sum * corr + w;
        let vb = (bh * p.s + s) * DV4;
        for (var j = 0u; j < DV4; j++) { acc[j] = fma(vec4<f32>(w), v4[vb + j], acc[j] * corr); }
        m = mn;
    }
    if (l < p.l) {
        for (var j = 0u; j < DV4; j++) { b5[(bh * p.l + l) * p.dv + 4u * j] = acc[j].x / sum; b5[(bh * p.l + l) * p.dv + 4u * j + 1u] = acc[j].y / sum; b5[(bh * p.l + l) * p.dv + 4u * j + 2u] = acc[j].z / sum; b5[(bh * p.l + l) * p.dv + 4u * j + 3u] = acc[j].w / sum; }
    }
}

// #generated lanes (shaders/gen/attention_lanes.py; edit that, not this)
@compute @workgroup_size(8)
fn forward_lanes_2(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let l = wid.x * 8u + lid.x;
    let lc = min(l, p.l - 1u);
    let qi = bh * p.l + lc;
    let qq0 = q4[qi * 2u + 0u] * p.scale;
    var a0 = vec4<f32>(0.0);
    let qq1 = q4[qi * 2u + 1u] * p.scale;
    var a1 = vec4<f32>(0.0);
    var m = NEG_INF;
    var sum = 0.0;
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, wid.x * 8u + 8u); }
    for (var s = 0u; s < send; s++) {
        let kb = (bh * p.s + s) * 2u;
        var dv = vec4<f32>(0.0);
        dv = fma(qq0, k4[kb + 0u], dv);
        dv = fma(qq1, k4[kb + 1u], dv);
        var sc = dv.x + dv.y + dv.z + dv.w;
        if (CAUSAL == 1u && s > lc) { sc = NEG_INF; }
        let mn = max(m, sc);
        let corr = vec4<f32>(exp(m - mn));
        let wt = select(exp(sc - mn), 0.0, sc <= NEG_INF);
        sum = sum * corr.x + wt;
        let ww = vec4<f32>(wt);
        a0 = fma(ww, v4[kb + 0u], a0 * corr);
        a1 = fma(ww, v4[kb + 1u], a1 * corr);
        m = mn;
    }
    if (l < p.l) {
        let ob = (bh * p.l + l) * 2u;
        o4[ob + 0u] = a0 / sum;
        o4[ob + 1u] = a1 / sum;
    }
}

@compute @workgroup_size(8)
fn forward_lanes_4(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let l = wid.x * 8u + lid.x;
    let lc = min(l, p.l - 1u);
    let qi = bh * p.l + lc;
    let qq0 = q4[qi * 4u + 0u] * p.scale;
    var a0 = vec4<f32>(0.0);
    let qq1 = q4[qi * 4u + 1u] * p.scale;
    var a1 = vec4<f32>(0.0);
    let qq2 = q4[qi * 4u + 2u] * p.scale;
    var a2 = vec4<f32>(0.0);
    let qq3 = q4[qi * 4u + 3u] * p.scale;
    var a3 = vec4<f32>(0.0);
    var m = NEG_INF;
    var sum = 0.0;
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, wid.x * 8u + 8u); }
    for (var s = 0u; s < send; s++) {
        let kb = (bh * p.s + s) * 4u;
        var dv = vec4<f32>(0.0);
        dv = fma(qq0, k4[kb + 0u], dv);
        dv = fma(qq1, k4[kb + 1u], dv);
        dv = fma(qq2, k4[kb + 2u], dv);
        dv = fma(qq3, k4[kb + 3u], dv);
        var sc = dv.x + dv.y + dv.z + dv.w;
        if (CAUSAL == 1u && s > lc) { sc = NEG_INF; }
        let mn = max(m, sc);
        let corr = vec4<f32>(exp(m - mn));
        let wt = select(exp(sc - mn), 0.0, sc <= NEG_INF);
        sum = sum * corr.x + wt;
        let ww = vec4<f32>(wt);
        a0 = fma(ww, v4[kb + 0u], a0 * corr);
        a1 = fma(ww, v4[kb + 1u], a1 * corr);
        a2 = fma(ww, v4[kb + 2u], a2 * corr);
        a3 = fma(ww, v4[kb + 3u], a3 * corr);
        m = mn;
    }
    if (l < p.l) {
        let ob = (bh * p.l + l) * 4u;
        o4[ob + 0u] = a0 / sum;
        o4[ob + 1u] = a1 / sum;
        o4[ob + 2u] = a2 / sum;
        o4[ob + 3u] = a3 / sum;
    }
}

@compute @workgroup_size(8)
fn forward_lanes_8(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let l = wid.x * 8u + lid.x;
    let lc = min(l, p.l - 1u);
    let qi = bh * p.l + lc;
    let qq0 = q4[qi * 8u + 0u] * p.scale;
    var a0 = vec4<f32>(0.0);
    let qq1 = q4[qi * 8u + 1u] * p.scale;
    var a1 = vec4<f32>(0.0);
    let qq2 = q4[qi * 8u + 2u] * p.scale;
    var a2 = vec4<f32>(0.0);
    let qq3 = q4[qi * 8u + 3u] * p.scale;
    var a3 = vec4<f32>(0.0);
    let qq4 = q4[qi * 8u + 4u] * p.scale;
    var a4 = vec4<f32>(0.0);
    let qq5 = q4[qi * 8u + 5u] * p.scale;
    var a5 = vec4<f32>(0.0);
    let qq6 = q4[qi * 8u + 6u] * p.scale;
    var a6 = vec4<f32>(0.0);
    let qq7 = q4[qi * 8u + 7u] * p.scale;
    var a7 = vec4<f32>(0.0);
    var m = NEG_INF;
    var sum = 0.0;
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, wid.x * 8u + 8u); }
    for (var s = 0u; s < send; s++) {
        let kb = (bh * p.s + s) * 8u;
        var dv = vec4<f32>(0.0);
        dv = fma(qq0, k4[kb + 0u], dv);
        dv = fma(qq1, k4[kb + 1u], dv);
        dv = fma(qq2, k4[kb + 2u], dv);
        dv = fma(qq3, k4[kb + 3u], dv);
        dv = fma(qq4, k4[kb + 4u], dv);
        dv = fma(qq5, k4[kb + 5u], dv);
        dv = fma(qq6, k4[kb + 6u], dv);
        dv = fma(qq7, k4[kb + 7u], dv);
        var sc = dv.x + dv.y + dv.z + dv.w;
        if (CAUSAL == 1u && s > lc) { sc = NEG_INF; }
        let mn = max(m, sc);
        let corr = vec4<f32>(exp(m - mn));
        let wt = select(exp(sc - mn), 0.0, sc <= NEG_INF);
        sum = sum * corr.x + wt;
        let ww = vec4<f32>(wt);
        a0 = fma(ww, v4[kb + 0u], a0 * corr);
        a1 = fma(ww, v4[kb + 1u], a1 * corr);
        a2 = fma(ww, v4[kb + 2u], a2 * corr);
        a3 = fma(ww, v4[kb + 3u], a3 * corr);
        a4 = fma(ww, v4[kb + 4u], a4 * corr);
        a5 = fma(ww, v4[kb + 5u], a5 * corr);
        a6 = fma(ww, v4[kb + 6u], a6 * corr);
        a7 = fma(ww, v4[kb + 7u], a7 * corr);
        m = mn;
    }
    if (l < p.l) {
        let ob = (bh * p.l + l) * 8u;
        o4[ob + 0u] = a0 / sum;
        o4[ob + 1u] = a1 / sum;
        o4[ob + 2u] = a2 / sum;
        o4[ob + 3u] = a3 / sum;
        o4[ob + 4u] = a4 / sum;
        o4[ob + 5u] = a5 / sum;
        o4[ob + 6u] = a6 / sum;
        o4[ob + 7u] = a7 / sum;
    }
}

@compute @workgroup_size(8)
fn forward_lanes_10(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let l = wid.x * 8u + lid.x;
    let lc = min(l, p.l - 1u);
    let qi = bh * p.l + lc;
    let qq0 = q4[qi * 10u + 0u] * p.scale;
    var a0 = vec4<f32>(0.0);
    let qq1 = q4[qi * 10u + 1u] * p.scale;
    var a1 = vec4<f32>(0.0);
    let qq2 = q4[qi * 10u + 2u] * p.scale;
    var a2 = vec4<f32>(0.0);
    let qq3 = q4[qi * 10u + 3u] * p.scale;
    var a3 = vec4<f32>(0.0);
    let qq4 = q4[qi * 10u + 4u] * p.scale;
    var a4 = vec4<f32>(0.0);
    let qq5 = q4[qi * 10u + 5u] * p.scale;
    var a5 = vec4<f32>(0.0);
    let qq6 = q4[qi * 10u + 6u] * p.scale;
    var a6 = vec4<f32>(0.0);
    let qq7 = q4[qi * 10u + 7u] * p.scale;
    var a7 = vec4<f32>(0.0);
    let qq8 = q4[qi * 10u + 8u] * p.scale;
    var a8 = vec4<f32>(0.0);
    let qq9 = q4[qi * 10u + 9u] * p.scale;
    var a9 = vec4<f32>(0.0);
    var m = NEG_INF;
    var sum = 0.0;
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, wid.x * 8u + 8u); }
    for (var s = 0u; s < send; s++) {
        let kb = (bh * p.s + s) * 10u;
        var dv = vec4<f32>(0.0);
        dv = fma(qq0, k4[kb + 0u], dv);
        dv = fma(qq1, k4[kb + 1u], dv);
        dv = fma(qq2, k4[kb + 2u], dv);
        dv = fma(qq3, k4[kb + 3u], dv);
        dv = fma(qq4, k4[kb + 4u], dv);
        dv = fma(qq5, k4[kb + 5u], dv);
        dv = fma(qq6, k4[kb + 6u], dv);
        dv = fma(qq7, k4[kb + 7u], dv);
        dv = fma(qq8, k4[kb + 8u], dv);
        dv = fma(qq9, k4[kb + 9u], dv);
        var sc = dv.x + dv.y + dv.z + dv.w;
        if (CAUSAL == 1u && s > lc) { sc = NEG_INF; }
        let mn = max(m, sc);
        let corr = vec4<f32>(exp(m - mn));
        let wt = select(exp(sc - mn), 0.0, sc <= NEG_INF);
        sum = sum * corr.x + wt;
        let ww = vec4<f32>(wt);
        a0 = fma(ww, v4[kb + 0u], a0 * corr);
        a1 = fma(ww, v4[kb + 1u], a1 * corr);
        a2 = fma(ww, v4[kb + 2u], a2 * corr);
        a3 = fma(ww, v4[kb + 3u], a3 * corr);
        a4 = fma(ww, v4[kb + 4u], a4 * corr);
        a5 = fma(ww, v4[kb + 5u], a5 * corr);
        a6 = fma(ww, v4[kb + 6u], a6 * corr);
        a7 = fma(ww, v4[kb + 7u], a7 * corr);
        a8 = fma(ww, v4[kb + 8u], a8 * corr);
        a9 = fma(ww, v4[kb + 9u], a9 * corr);
        m = mn;
    }
    if (l < p.l) {
        let ob = (bh * p.l + l) * 10u;
        o4[ob + 0u] = a0 / sum;
        o4[ob + 1u] = a1 / sum;
        o4[ob + 2u] = a2 / sum;
        o4[ob + 3u] = a3 / sum;
        o4[ob + 4u] = a4 / sum;
        o4[ob + 5u] = a5 / sum;
        o4[ob + 6u] = a6 / sum;
        o4[ob + 7u] = a7 / sum;
        o4[ob + 8u] = a8 / sum;
        o4[ob + 9u] = a9 / sum;
    }
}

@compute @workgroup_size(8)
fn forward_lanes_16(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let l = wid.x * 8u + lid.x;
    let lc = min(l, p.l - 1u);
    let qi = bh * p.l + lc;
    let qq0 = q4[qi * 16u + 0u] * p.scale;
    var a0 = vec4<f32>(0.0);
    let qq1 = q4[qi * 16u + 1u] * p.scale;
    var a1 = vec4<f32>(0.0);
    let qq2 = q4[qi * 16u + 2u] * p.scale;
    var a2 = vec4<f32>(0.0);
    let qq3 = q4[qi * 16u + 3u] * p.scale;
    var a3 = vec4<f32>(0.0);
    let qq4 = q4[qi * 16u + 4u] * p.scale;
    var a4 = vec4<f32>(0.0);
    let qq5 = q4[qi * 16u + 5u] * p.scale;
    var a5 = vec4<f32>(0.0);
    let qq6 = q4[qi * 16u + 6u] * p.scale;
    var a6 = vec4<f32>(0.0);
    let qq7 = q4[qi * 16u + 7u] * p.scale;
    var a7 = vec4<f32>(0.0);
    let qq8 = q4[qi * 16u + 8u] * p.scale;
    var a8 = vec4<f32>(0.0);
    let qq9 = q4[qi * 16u + 9u] * p.scale;
    var a9 = vec4<f32>(0.0);
    let qq10 = q4[qi * 16u + 10u] * p.scale;
    var a10 = vec4<f32>(0.0);
    let qq11 = q4[qi * 16u + 11u] * p.scale;
    var a11 = vec4<f32>(0.0);
    let qq12 = q4[qi * 16u + 12u] * p.scale;
    var a12 = vec4<f32>(0.0);
    let qq13 = q4[qi * 16u + 13u] * p.scale;
    var a13 = vec4<f32>(0.0);
    let qq14 = q4[qi * 16u + 14u] * p.scale;
    var a14 = vec4<f32>(0.0);
    let qq15 = q4[qi * 16u + 15u] * p.scale;
    var a15 = vec4<f32>(0.0);
    var m = NEG_INF;
    var sum = 0.0;
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, wid.x * 8u + 8u); }
    for (var s = 0u; s < send; s++) {
        let kb = (bh * p.s + s) * 16u;
        var dv = vec4<f32>(0.0);
        dv = fma(qq0, k4[kb + 0u], dv);
        dv = fma(qq1, k4[kb + 1u], dv);
        dv = fma(qq2, k4[kb + 2u], dv);
        dv = fma(qq3, k4[kb + 3u], dv);
        dv = fma(qq4, k4[kb + 4u], dv);
        dv = fma(qq5, k4[kb + 5u], dv);
        dv = fma(qq6, k4[kb + 6u], dv);
        dv = fma(qq7, k4[kb + 7u], dv);
        dv = fma(qq8, k4[kb + 8u], dv);
        dv = fma(qq9, k4[kb + 9u], dv);
        dv = fma(qq10, k4[kb + 10u], dv);
        dv = fma(qq11, k4[kb + 11u], dv);
        dv = fma(qq12, k4[kb + 12u], dv);
        dv = fma(qq13, k4[kb + 13u], dv);
        dv = fma(qq14, k4[kb + 14u], dv);
        dv = fma(qq15, k4[kb + 15u], dv);
        var sc = dv.x + dv.y + dv.z + dv.w;
        if (CAUSAL == 1u && s > lc) { sc = NEG_INF; }
        let mn = max(m, sc);
        let corr = vec4<f32>(exp(m - mn));
        let wt = select(exp(sc - mn), 0.0, sc <= NEG_INF);
        sum = sum * corr.x + wt;
        let ww = vec4<f32>(wt);
        a0 = fma(ww, v4[kb + 0u], a0 * corr);
        a1 = fma(ww, v4[kb + 1u], a1 * corr);
        a2 = fma(ww, v4[kb + 2u], a2 * corr);
        a3 = fma(ww, v4[kb + 3u], a3 * corr);
        a4 = fma(ww, v4[kb + 4u], a4 * corr);
        a5 = fma(ww, v4[kb + 5u], a5 * corr);
        a6 = fma(ww, v4[kb + 6u], a6 * corr);
        a7 = fma(ww, v4[kb + 7u], a7 * corr);
        a8 = fma(ww, v4[kb + 8u], a8 * corr);
        a9 = fma(ww, v4[kb + 9u], a9 * corr);
        a10 = fma(ww, v4[kb + 10u], a10 * corr);
        a11 = fma(ww, v4[kb + 11u], a11 * corr);
        a12 = fma(ww, v4[kb + 12u], a12 * corr);
        a13 = fma(ww, v4[kb + 13u], a13 * corr);
        a14 = fma(ww, v4[kb + 14u], a14 * corr);
        a15 = fma(ww, v4[kb + 15u], a15 * corr);
        m = mn;
    }
    if (l < p.l) {
        let ob = (bh * p.l + l) * 16u;
        o4[ob + 0u] = a0 / sum;
        o4[ob + 1u] = a1 / sum;
        o4[ob + 2u] = a2 / sum;
        o4[ob + 3u] = a3 / sum;
        o4[ob + 4u] = a4 / sum;
        o4[ob + 5u] = a5 / sum;
        o4[ob + 6u] = a6 / sum;
        o4[ob + 7u] = a7 / sum;
        o4[ob + 8u] = a8 / sum;
        o4[ob + 9u] = a9 / sum;
        o4[ob + 10u] = a10 / sum;
        o4[ob + 11u] = a11 / sum;
        o4[ob + 12u] = a12 / sum;
        o4[ob + 13u] = a13 / sum;
        o4[ob + 14u] = a14 / sum;
        o4[ob + 15u] = a15 / sum;
    }
}
// #end generated
