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
fn row_stats_lanes_2(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let nrow = p.l;
    let row = wid.x * 8u + lid.x;
    let rc = min(row, nrow - 1u);
    let qi = bh * p.l + rc;
    let qq0 = q4[qi * 2u + 0u];
    let qq1 = q4[qi * 2u + 1u];
    var m = NEG_INF;
    var sum = 0.0;
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, wid.x * 8u + 8u); }
    for (var s = 0u; s < send; s++) {
        let kb = (bh * p.s + s) * 2u;
        var dv = vec4<f32>(0.0);
        dv = fma(qq0, k4[kb + 0u], dv);
        dv = fma(qq1, k4[kb + 1u], dv);
        var sc = (dv.x + dv.y + dv.z + dv.w) * p.scale;
        if (CAUSAL == 1u && s > rc) { continue; }
        let mn = max(m, sc);
        sum = sum * exp(m - mn) + exp(sc - mn);
        m = mn;
    }
    var dd = vec4<f32>(0.0);
    dd = fma(o4[qi * 2u + 0u], v4[qi * 2u + 0u], dd);
    dd = fma(o4[qi * 2u + 1u], v4[qi * 2u + 1u], dd);
    if (row < p.l) {
        b6[2u * qi] = m + log(sum);
        b6[2u * qi + 1u] = dd.x + dd.y + dd.z + dd.w;
    }
}

@compute @workgroup_size(8)
fn backward_q_lanes_2(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let nrow = p.l;
    let row = wid.x * 8u + lid.x;
    let rc = min(row, nrow - 1u);
    let qi = bh * p.l + rc;
    let lse = b6[2u * qi];
    let dd = b6[2u * qi + 1u];
    let qq0 = q4[qi * 2u + 0u];
    let go0 = o4[qi * 2u + 0u];
    var g0 = vec4<f32>(0.0);
    let qq1 = q4[qi * 2u + 1u];
    let go1 = o4[qi * 2u + 1u];
    var g1 = vec4<f32>(0.0);
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, wid.x * 8u + 8u); }
    for (var s = 0u; s < send; s++) {
        let kb = (bh * p.s + s) * 2u;
        var dv = vec4<f32>(0.0);
        dv = fma(qq0, k4[kb + 0u], dv);
        dv = fma(qq1, k4[kb + 1u], dv);
        var sc = (dv.x + dv.y + dv.z + dv.w) * p.scale;
        var pr = exp(sc - lse);
        if (CAUSAL == 1u && s > rc) { pr = 0.0; }
        var dp = vec4<f32>(0.0);
        dp = fma(go0, v4[kb + 0u], dp);
        dp = fma(go1, v4[kb + 1u], dp);
        let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd) * p.scale);
        g0 = fma(ds, k4[kb + 0u], g0);
        g1 = fma(ds, k4[kb + 1u], g1);
    }
    if (row < p.l) {
        b7[qi * 8u + 0u] = g0[0];
        b7[qi * 8u + 1u] = g0[1];
        b7[qi * 8u + 2u] = g0[2];
        b7[qi * 8u + 3u] = g0[3];
        b7[qi * 8u + 4u] = g1[0];
        b7[qi * 8u + 5u] = g1[1];
        b7[qi * 8u + 6u] = g1[2];
        b7[qi * 8u + 7u] = g1[3];
    }
}

@compute @workgroup_size(8)
fn backward_kv_lanes_2(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let nrow = p.s;
    let row = wid.x * 8u + lid.x;
    let rc = min(row, nrow - 1u);
    let ki = bh * p.s + rc;
    let kk0 = k4[ki * 2u + 0u];
    let vv0 = v4[ki * 2u + 0u];
    var dk0 = vec4<f32>(0.0);
    var dv0 = vec4<f32>(0.0);
    let kk1 = k4[ki * 2u + 1u];
    let vv1 = v4[ki * 2u + 1u];
    var dk1 = vec4<f32>(0.0);
    var dv1 = vec4<f32>(0.0);
    var l0 = 0u;
    if (CAUSAL == 1u) { l0 = wid.x * 8u; }
    for (var l = l0; l < p.l; l++) {
        let qi = bh * p.l + l;
        let qb = qi * 2u;
        var dv = vec4<f32>(0.0);
        dv = fma(q4[qb + 0u], kk0, dv);
        dv = fma(q4[qb + 1u], kk1, dv);
        var sc = (dv.x + dv.y + dv.z + dv.w) * p.scale;
        var pr = exp(sc - b6[2u * qi]);
        if (CAUSAL == 1u && rc > l) { pr = 0.0; }
        var dp = vec4<f32>(0.0);
        dp = fma(o4[qb + 0u], vv0, dp);
        dp = fma(o4[qb + 1u], vv1, dp);
        let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - b6[2u * qi + 1u]) * p.scale);
        let pv = vec4<f32>(pr);
        dk0 = fma(ds, q4[qb + 0u], dk0);
        dv0 = fma(pv, o4[qb + 0u], dv0);
        dk1 = fma(ds, q4[qb + 1u], dk1);
        dv1 = fma(pv, o4[qb + 1u], dv1);
    }
    if (row < p.s) {
        let vo = p.b * p.h * p.s * 8u;
        b7[ki * 8u + 0u] = dk0[0];
        b7[vo + ki * 8u + 0u] = dv0[0];
        b7[ki * 8u + 1u] = dk0[1];
        b7[vo + ki * 8u + 1u] = dv0[1];
        b7[ki * 8u + 2u] = dk0[2];
        b7[vo + ki * 8u + 2u] = dv0[2];
        b7[ki * 8u + 3u] = dk0[3];
        b7[vo + ki * 8u + 3u] = dv0[3];
        b7[ki * 8u + 4u] = dk1[0];
        b7[vo + ki * 8u + 4u] = dv1[0];
        b7[ki * 8u + 5u] = dk1[1];
        b7[vo + ki * 8u + 5u] = dv1[1];
        b7[ki * 8u + 6u] = dk1[2];
        b7[vo + ki * 8u + 6u] = dv1[2];
        b7[ki * 8u + 7u] = dk1[3];
        b7[vo + ki * 8u + 7u] = dv1[3];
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
fn row_stats_lanes_4(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let nrow = p.l;
    let row = wid.x * 8u + lid.x;
    let rc = min(row, nrow - 1u);
    let qi = bh * p.l + rc;
    let qq0 = q4[qi * 4u + 0u];
    let qq1 = q4[qi * 4u + 1u];
    let qq2 = q4[qi * 4u + 2u];
    let qq3 = q4[qi * 4u + 3u];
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
        var sc = (dv.x + dv.y + dv.z + dv.w) * p.scale;
        if (CAUSAL == 1u && s > rc) { continue; }
        let mn = max(m, sc);
        sum = sum * exp(m - mn) + exp(sc - mn);
        m = mn;
    }
    var dd = vec4<f32>(0.0);
    dd = fma(o4[qi * 4u + 0u], v4[qi * 4u + 0u], dd);
    dd = fma(o4[qi * 4u + 1u], v4[qi * 4u + 1u], dd);
    dd = fma(o4[qi * 4u + 2u], v4[qi * 4u + 2u], dd);
    dd = fma(o4[qi * 4u + 3u], v4[qi * 4u + 3u], dd);
    if (row < p.l) {
        b6[2u * qi] = m + log(sum);
        b6[2u * qi + 1u] = dd.x + dd.y + dd.z + dd.w;
    }
}

@compute @workgroup_size(8)
fn backward_q_lanes_4(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let nrow = p.l;
    let row = wid.x * 8u + lid.x;
    let rc = min(row, nrow - 1u);
    let qi = bh * p.l + rc;
    let lse = b6[2u * qi];
    let dd = b6[2u * qi + 1u];
    let qq0 = q4[qi * 4u + 0u];
    let go0 = o4[qi * 4u + 0u];
    var g0 = vec4<f32>(0.0);
    let qq1 = q4[qi * 4u + 1u];
    let go1 = o4[qi * 4u + 1u];
    var g1 = vec4<f32>(0.0);
    let qq2 = q4[qi * 4u + 2u];
    let go2 = o4[qi * 4u + 2u];
    var g2 = vec4<f32>(0.0);
    let qq3 = q4[qi * 4u + 3u];
    let go3 = o4[qi * 4u + 3u];
    var g3 = vec4<f32>(0.0);
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, wid.x * 8u + 8u); }
    for (var s = 0u; s < send; s++) {
        let kb = (bh * p.s + s) * 4u;
        var dv = vec4<f32>(0.0);
        dv = fma(qq0, k4[kb + 0u], dv);
        dv = fma(qq1, k4[kb + 1u], dv);
        dv = fma(qq2, k4[kb + 2u], dv);
        dv = fma(qq3, k4[kb + 3u], dv);
        var sc = (dv.x + dv.y + dv.z + dv.w) * p.scale;
        var pr = exp(sc - lse);
        if (CAUSAL == 1u && s > rc) { pr = 0.0; }
        var dp = vec4<f32>(0.0);
        dp = fma(go0, v4[kb + 0u], dp);
        dp = fma(go1, v4[kb + 1u], dp);
        dp = fma(go2, v4[kb + 2u], dp);
        dp = fma(go3, v4[kb + 3u], dp);
        let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd) * p.scale);
        g0 = fma(ds, k4[kb + 0u], g0);
        g1 = fma(ds, k4[kb + 1u], g1);
        g2 = fma(ds, k4[kb + 2u], g2);
        g3 = fma(ds, k4[kb + 3u], g3);
    }
    if (row < p.l) {
        b7[qi * 16u + 0u] = g0[0];
        b7[qi * 16u + 1u] = g0[1];
        b7[qi * 16u + 2u] = g0[2];
        b7[qi * 16u + 3u] = g0[3];
        b7[qi * 16u + 4u] = g1[0];
        b7[qi * 16u + 5u] = g1[1];
        b7[qi * 16u + 6u] = g1[2];
        b7[qi * 16u + 7u] = g1[3];
        b7[qi * 16u + 8u] = g2[0];
        b7[qi * 16u + 9u] = g2[1];
        b7[qi * 16u + 10u] = g2[2];
        b7[qi * 16u + 11u] = g2[3];
        b7[qi * 16u + 12u] = g3[0];
        b7[qi * 16u + 13u] = g3[1];
        b7[qi * 16u + 14u] = g3[2];
        b7[qi * 16u + 15u] = g3[3];
    }
}

@compute @workgroup_size(8)
fn backward_kv_lanes_4(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let nrow = p.s;
    let row = wid.x * 8u + lid.x;
    let rc = min(row, nrow - 1u);
    let ki = bh * p.s + rc;
    let kk0 = k4[ki * 4u + 0u];
    let vv0 = v4[ki * 4u + 0u];
    var dk0 = vec4<f32>(0.0);
    var dv0 = vec4<f32>(0.0);
    let kk1 = k4[ki * 4u + 1u];
    let vv1 = v4[ki * 4u + 1u];
    var dk1 = vec4<f32>(0.0);
    var dv1 = vec4<f32>(0.0);
    let kk2 = k4[ki * 4u + 2u];
    let vv2 = v4[ki * 4u + 2u];
    var dk2 = vec4<f32>(0.0);
    var dv2 = vec4<f32>(0.0);
    let kk3 = k4[ki * 4u + 3u];
    let vv3 = v4[ki * 4u + 3u];
    var dk3 = vec4<f32>(0.0);
    var dv3 = vec4<f32>(0.0);
    var l0 = 0u;
    if (CAUSAL == 1u) { l0 = wid.x * 8u; }
    for (var l = l0; l < p.l; l++) {
        let qi = bh * p.l + l;
        let qb = qi * 4u;
        var dv = vec4<f32>(0.0);
        dv = fma(q4[qb + 0u], kk0, dv);
        dv = fma(q4[qb + 1u], kk1, dv);
        dv = fma(q4[qb + 2u], kk2, dv);
        dv = fma(q4[qb + 3u], kk3, dv);
        var sc = (dv.x + dv.y + dv.z + dv.w) * p.scale;
        var pr = exp(sc - b6[2u * qi]);
        if (CAUSAL == 1u && rc > l) { pr = 0.0; }
        var dp = vec4<f32>(0.0);
        dp = fma(o4[qb + 0u], vv0, dp);
        dp = fma(o4[qb + 1u], vv1, dp);
        dp = fma(o4[qb + 2u], vv2, dp);
        dp = fma(o4[qb + 3u], vv3, dp);
        let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - b6[2u * qi + 1u]) * p.scale);
        let pv = vec4<f32>(pr);
        dk0 = fma(ds, q4[qb + 0u], dk0);
        dv0 = fma(pv, o4[qb + 0u], dv0);
        dk1 = fma(ds, q4[qb + 1u], dk1);
        dv1 = fma(pv, o4[qb + 1u], dv1);
        dk2 = fma(ds, q4[qb + 2u], dk2);
        dv2 = fma(pv, o4[qb + 2u], dv2);
        dk3 = fma(ds, q4[qb + 3u], dk3);
        dv3 = fma(pv, o4[qb + 3u], dv3);
    }
    if (row < p.s) {
        let vo = p.b * p.h * p.s * 16u;
        b7[ki * 16u + 0u] = dk0[0];
        b7[vo + ki * 16u + 0u] = dv0[0];
        b7[ki * 16u + 1u] = dk0[1];
        b7[vo + ki * 16u + 1u] = dv0[1];
        b7[ki * 16u + 2u] = dk0[2];
        b7[vo + ki * 16u + 2u] = dv0[2];
        b7[ki * 16u + 3u] = dk0[3];
        b7[vo + ki * 16u + 3u] = dv0[3];
        b7[ki * 16u + 4u] = dk1[0];
        b7[vo + ki * 16u + 4u] = dv1[0];
        b7[ki * 16u + 5u] = dk1[1];
        b7[vo + ki * 16u + 5u] = dv1[1];
        b7[ki * 16u + 6u] = dk1[2];
        b7[vo + ki * 16u + 6u] = dv1[2];
        b7[ki * 16u + 7u] = dk1[3];
        b7[vo + ki * 16u + 7u] = dv1[3];
        b7[ki * 16u + 8u] = dk2[0];
        b7[vo + ki * 16u + 8u] = dv2[0];
        b7[ki * 16u + 9u] = dk2[1];
        b7[vo + ki * 16u + 9u] = dv2[1];
        b7[ki * 16u + 10u] = dk2[2];
        b7[vo + ki * 16u + 10u] = dv2[2];
        b7[ki * 16u + 11u] = dk2[3];
        b7[vo + ki * 16u + 11u] = dv2[3];
        b7[ki * 16u + 12u] = dk3[0];
        b7[vo + ki * 16u + 12u] = dv3[0];
        b7[ki * 16u + 13u] = dk3[1];
        b7[vo + ki * 16u + 13u] = dv3[1];
        b7[ki * 16u + 14u] = dk3[2];
        b7[vo + ki * 16u + 14u] = dv3[2];
        b7[ki * 16u + 15u] = dk3[3];
        b7[vo + ki * 16u + 15u] = dv3[3];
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
fn row_stats_lanes_8(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let nrow = p.l;
    let row = wid.x * 8u + lid.x;
    let rc = min(row, nrow - 1u);
    let qi = bh * p.l + rc;
    let qq0 = q4[qi * 8u + 0u];
    let qq1 = q4[qi * 8u + 1u];
    let qq2 = q4[qi * 8u + 2u];
    let qq3 = q4[qi * 8u + 3u];
    let qq4 = q4[qi * 8u + 4u];
    let qq5 = q4[qi * 8u + 5u];
    let qq6 = q4[qi * 8u + 6u];
    let qq7 = q4[qi * 8u + 7u];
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
        var sc = (dv.x + dv.y + dv.z + dv.w) * p.scale;
        if (CAUSAL == 1u && s > rc) { continue; }
        let mn = max(m, sc);
        sum = sum * exp(m - mn) + exp(sc - mn);
        m = mn;
    }
    var dd = vec4<f32>(0.0);
    dd = fma(o4[qi * 8u + 0u], v4[qi * 8u + 0u], dd);
    dd = fma(o4[qi * 8u + 1u], v4[qi * 8u + 1u], dd);
    dd = fma(o4[qi * 8u + 2u], v4[qi * 8u + 2u], dd);
    dd = fma(o4[qi * 8u + 3u], v4[qi * 8u + 3u], dd);
    dd = fma(o4[qi * 8u + 4u], v4[qi * 8u + 4u], dd);
    dd = fma(o4[qi * 8u + 5u], v4[qi * 8u + 5u], dd);
    dd = fma(o4[qi * 8u + 6u], v4[qi * 8u + 6u], dd);
    dd = fma(o4[qi * 8u + 7u], v4[qi * 8u + 7u], dd);
    if (row < p.l) {
        b6[2u * qi] = m + log(sum);
        b6[2u * qi + 1u] = dd.x + dd.y + dd.z + dd.w;
    }
}

@compute @workgroup_size(8)
fn backward_q_lanes_8(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let nrow = p.l;
    let row = wid.x * 8u + lid.x;
    let rc = min(row, nrow - 1u);
    let qi = bh * p.l + rc;
    let lse = b6[2u * qi];
    let dd = b6[2u * qi + 1u];
    let qq0 = q4[qi * 8u + 0u];
    let go0 = o4[qi * 8u + 0u];
    var g0 = vec4<f32>(0.0);
    let qq1 = q4[qi * 8u + 1u];
    let go1 = o4[qi * 8u + 1u];
    var g1 = vec4<f32>(0.0);
    let qq2 = q4[qi * 8u + 2u];
    let go2 = o4[qi * 8u + 2u];
    var g2 = vec4<f32>(0.0);
    let qq3 = q4[qi * 8u + 3u];
    let go3 = o4[qi * 8u + 3u];
    var g3 = vec4<f32>(0.0);
    let qq4 = q4[qi * 8u + 4u];
    let go4 = o4[qi * 8u + 4u];
    var g4 = vec4<f32>(0.0);
    let qq5 = q4[qi * 8u + 5u];
    let go5 = o4[qi * 8u + 5u];
    var g5 = vec4<f32>(0.0);
    let qq6 = q4[qi * 8u + 6u];
    let go6 = o4[qi * 8u + 6u];
    var g6 = vec4<f32>(0.0);
    let qq7 = q4[qi * 8u + 7u];
    let go7 = o4[qi * 8u + 7u];
    var g7 = vec4<f32>(0.0);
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
        var sc = (dv.x + dv.y + dv.z + dv.w) * p.scale;
        var pr = exp(sc - lse);
        if (CAUSAL == 1u && s > rc) { pr = 0.0; }
        var dp = vec4<f32>(0.0);
        dp = fma(go0, v4[kb + 0u], dp);
        dp = fma(go1, v4[kb + 1u], dp);
        dp = fma(go2, v4[kb + 2u], dp);
        dp = fma(go3, v4[kb + 3u], dp);
        dp = fma(go4, v4[kb + 4u], dp);
        dp = fma(go5, v4[kb + 5u], dp);
        dp = fma(go6, v4[kb + 6u], dp);
        dp = fma(go7, v4[kb + 7u], dp);
        let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd) * p.scale);
        g0 = fma(ds, k4[kb + 0u], g0);
        g1 = fma(ds, k4[kb + 1u], g1);
        g2 = fma(ds, k4[kb + 2u], g2);
        g3 = fma(ds, k4[kb + 3u], g3);
        g4 = fma(ds, k4[kb + 4u], g4);
        g5 = fma(ds, k4[kb + 5u], g5);
        g6 = fma(ds, k4[kb + 6u], g6);
        g7 = fma(ds, k4[kb + 7u], g7);
    }
    if (row < p.l) {
        b7[qi * 32u + 0u] = g0[0];
        b7[qi * 32u + 1u] = g0[1];
        b7[qi * 32u + 2u] = g0[2];
        b7[qi * 32u + 3u] = g0[3];
        b7[qi * 32u + 4u] = g1[0];
        b7[qi * 32u + 5u] = g1[1];
        b7[qi * 32u + 6u] = g1[2];
        b7[qi * 32u + 7u] = g1[3];
        b7[qi * 32u + 8u] = g2[0];
        b7[qi * 32u + 9u] = g2[1];
        b7[qi * 32u + 10u] = g2[2];
        b7[qi * 32u + 11u] = g2[3];
        b7[qi * 32u + 12u] = g3[0];
        b7[qi * 32u + 13u] = g3[1];
        b7[qi * 32u + 14u] = g3[2];
        b7[qi * 32u + 15u] = g3[3];
        b7[qi * 32u + 16u] = g4[0];
        b7[qi * 32u + 17u] = g4[1];
        b7[qi * 32u + 18u] = g4[2];
        b7[qi * 32u + 19u] = g4[3];
        b7[qi * 32u + 20u] = g5[0];
        b7[qi * 32u + 21u] = g5[1];
        b7[qi * 32u + 22u] = g5[2];
        b7[qi * 32u + 23u] = g5[3];
        b7[qi * 32u + 24u] = g6[0];
        b7[qi * 32u + 25u] = g6[1];
        b7[qi * 32u + 26u] = g6[2];
        b7[qi * 32u + 27u] = g6[3];
        b7[qi * 32u + 28u] = g7[0];
        b7[qi * 32u + 29u] = g7[1];
        b7[qi * 32u + 30u] = g7[2];
        b7[qi * 32u + 31u] = g7[3];
    }
}

@compute @workgroup_size(8)
fn backward_kv_lanes_8(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let nrow = p.s;
    let row = wid.x * 8u + lid.x;
    let rc = min(row, nrow - 1u);
    let ki = bh * p.s + rc;
    let kk0 = k4[ki * 8u + 0u];
    let vv0 = v4[ki * 8u + 0u];
    var dk0 = vec4<f32>(0.0);
    var dv0 = vec4<f32>(0.0);
    let kk1 = k4[ki * 8u + 1u];
    let vv1 = v4[ki * 8u + 1u];
    var dk1 = vec4<f32>(0.0);
    var dv1 = vec4<f32>(0.0);
    let kk2 = k4[ki * 8u + 2u];
    let vv2 = v4[ki * 8u + 2u];
    var dk2 = vec4<f32>(0.0);
    var dv2 = vec4<f32>(0.0);
    let kk3 = k4[ki * 8u + 3u];
    let vv3 = v4[ki * 8u + 3u];
    var dk3 = vec4<f32>(0.0);
    var dv3 = vec4<f32>(0.0);
    let kk4 = k4[ki * 8u + 4u];
    let vv4 = v4[ki * 8u + 4u];
    var dk4 = vec4<f32>(0.0);
    var dv4 = vec4<f32>(0.0);
    let kk5 = k4[ki * 8u + 5u];
    let vv5 = v4[ki * 8u + 5u];
    var dk5 = vec4<f32>(0.0);
    var dv5 = vec4<f32>(0.0);
    let kk6 = k4[ki * 8u + 6u];
    let vv6 = v4[ki * 8u + 6u];
    var dk6 = vec4<f32>(0.0);
    var dv6 = vec4<f32>(0.0);
    let kk7 = k4[ki * 8u + 7u];
    let vv7 = v4[ki * 8u + 7u];
    var dk7 = vec4<f32>(0.0);
    var dv7 = vec4<f32>(0.0);
    var l0 = 0u;
    if (CAUSAL == 1u) { l0 = wid.x * 8u; }
    for (var l = l0; l < p.l; l++) {
        let qi = bh * p.l + l;
        let qb = qi * 8u;
        var dv = vec4<f32>(0.0);
        dv = fma(q4[qb + 0u], kk0, dv);
        dv = fma(q4[qb + 1u], kk1, dv);
        dv = fma(q4[qb + 2u], kk2, dv);
        dv = fma(q4[qb + 3u], kk3, dv);
        dv = fma(q4[qb + 4u], kk4, dv);
        dv = fma(q4[qb + 5u], kk5, dv);
        dv = fma(q4[qb + 6u], kk6, dv);
        dv = fma(q4[qb + 7u], kk7, dv);
        var sc = (dv.x + dv.y + dv.z + dv.w) * p.scale;
        var pr = exp(sc - b6[2u * qi]);
        if (CAUSAL == 1u && rc > l) { pr = 0.0; }
        var dp = vec4<f32>(0.0);
        dp = fma(o4[qb + 0u], vv0, dp);
        dp = fma(o4[qb + 1u], vv1, dp);
        dp = fma(o4[qb + 2u], vv2, dp);
        dp = fma(o4[qb + 3u], vv3, dp);
        dp = fma(o4[qb + 4u], vv4, dp);
        dp = fma(o4[qb + 5u], vv5, dp);
        dp = fma(o4[qb + 6u], vv6, dp);
        dp = fma(o4[qb + 7u], vv7, dp);
        let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - b6[2u * qi + 1u]) * p.scale);
        let pv = vec4<f32>(pr);
        dk0 = fma(ds, q4[qb + 0u], dk0);
        dv0 = fma(pv, o4[qb + 0u], dv0);
        dk1 = fma(ds, q4[qb + 1u], dk1);
        dv1 = fma(pv, o4[qb + 1u], dv1);
        dk2 = fma(ds, q4[qb + 2u], dk2);
        dv2 = fma(pv, o4[qb + 2u], dv2);
        dk3 = fma(ds, q4[qb + 3u], dk3);
        dv3 = fma(pv, o4[qb + 3u], dv3);
        dk4 = fma(ds, q4[qb + 4u], dk4);
        dv4 = fma(pv, o4[qb + 4u], dv4);
        dk5 = fma(ds, q4[qb + 5u], dk5);
        dv5 = fma(pv, o4[qb + 5u], dv5);
        dk6 = fma(ds, q4[qb + 6u], dk6);
        dv6 = fma(pv, o4[qb + 6u], dv6);
        dk7 = fma(ds, q4[qb + 7u], dk7);
        dv7 = fma(pv, o4[qb + 7u], dv7);
    }
    if (row < p.s) {
        let vo = p.b * p.h * p.s * 32u;
        b7[ki * 32u + 0u] = dk0[0];
        b7[vo + ki * 32u + 0u] = dv0[0];
        b7[ki * 32u + 1u] = dk0[1];
        b7[vo + ki * 32u + 1u] = dv0[1];
        b7[ki * 32u + 2u] = dk0[2];
        b7[vo + ki * 32u + 2u] = dv0[2];
        b7[ki * 32u + 3u] = dk0[3];
        b7[vo + ki * 32u + 3u] = dv0[3];
        b7[ki * 32u + 4u] = dk1[0];
        b7[vo + ki * 32u + 4u] = dv1[0];
        b7[ki * 32u + 5u] = dk1[1];
        b7[vo + ki * 32u + 5u] = dv1[1];
        b7[ki * 32u + 6u] = dk1[2];
        b7[vo + ki * 32u + 6u] = dv1[2];
        b7[ki * 32u + 7u] = dk1[3];
        b7[vo + ki * 32u + 7u] = dv1[3];
        b7[ki * 32u + 8u] = dk2[0];
        b7[vo + ki * 32u + 8u] = dv2[0];
        b7[ki * 32u + 9u] = dk2[1];
        b7[vo + ki * 32u + 9u] = dv2[1];
        b7[ki * 32u + 10u] = dk2[2];
        b7[vo + ki * 32u + 10u] = dv2[2];
        b7[ki * 32u + 11u] = dk2[3];
        b7[vo + ki * 32u + 11u] = dv2[3];
        b7[ki * 32u + 12u] = dk3[0];
        b7[vo + ki * 32u + 12u] = dv3[0];
        b7[ki * 32u + 13u] = dk3[1];
        b7[vo + ki * 32u + 13u] = dv3[1];
        b7[ki * 32u + 14u] = dk3[2];
        b7[vo + ki * 32u + 14u] = dv3[2];
        b7[ki * 32u + 15u] = dk3[3];
        b7[vo + ki * 32u + 15u] = dv3[3];
        b7[ki * 32u + 16u] = dk4[0];
        b7[vo + ki * 32u + 16u] = dv4[0];
        b7[ki * 32u + 17u] = dk4[1];
        b7[vo + ki * 32u + 17u] = dv4[1];
        b7[ki * 32u + 18u] = dk4[2];
        b7[vo + ki * 32u + 18u] = dv4[2];
        b7[ki * 32u + 19u] = dk4[3];
        b7[vo + ki * 32u + 19u] = dv4[3];
        b7[ki * 32u + 20u] = dk5[0];
        b7[vo + ki * 32u + 20u] = dv5[0];
        b7[ki * 32u + 21u] = dk5[1];
        b7[vo + ki * 32u + 21u] = dv5[1];
        b7[ki * 32u + 22u] = dk5[2];
        b7[vo + ki * 32u + 22u] = dv5[2];
        b7[ki * 32u + 23u] = dk5[3];
        b7[vo + ki * 32u + 23u] = dv5[3];
        b7[ki * 32u + 24u] = dk6[0];
        b7[vo + ki * 32u + 24u] = dv6[0];
        b7[ki * 32u + 25u] = dk6[1];
        b7[vo + ki * 32u + 25u] = dv6[1];
        b7[ki * 32u + 26u] = dk6[2];
        b7[vo + ki * 32u + 26u] = dv6[2];
        b7[ki * 32u + 27u] = dk6[3];
        b7[vo + ki * 32u + 27u] = dv6[3];
        b7[ki * 32u + 28u] = dk7[0];
        b7[vo + ki * 32u + 28u] = dv7[0];
        b7[ki * 32u + 29u] = dk7[1];
        b7[vo + ki * 32u + 29u] = dv7[1];
        b7[ki * 32u + 30u] = dk7[2];
        b7[vo + ki * 32u + 30u] = dv7[2];
        b7[ki * 32u + 31u] = dk7[3];
        b7[vo + ki * 32u + 31u] = dv7[3];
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
fn row_stats_lanes_10(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let nrow = p.l;
    let row = wid.x * 8u + lid.x;
    let rc = min(row, nrow - 1u);
    let qi = bh * p.l + rc;
    let qq0 = q4[qi * 10u + 0u];
    let qq1 = q4[qi * 10u + 1u];
    let qq2 = q4[qi * 10u + 2u];
    let qq3 = q4[qi * 10u + 3u];
    let qq4 = q4[qi * 10u + 4u];
    let qq5 = q4[qi * 10u + 5u];
    let qq6 = q4[qi * 10u + 6u];
    let qq7 = q4[qi * 10u + 7u];
    let qq8 = q4[qi * 10u + 8u];
    let qq9 = q4[qi * 10u + 9u];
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
        var sc = (dv.x + dv.y + dv.z + dv.w) * p.scale;
        if (CAUSAL == 1u && s > rc) { continue; }
        let mn = max(m, sc);
        sum = sum * exp(m - mn) + exp(sc - mn);
        m = mn;
    }
    var dd = vec4<f32>(0.0);
    dd = fma(o4[qi * 10u + 0u], v4[qi * 10u + 0u], dd);
    dd = fma(o4[qi * 10u + 1u], v4[qi * 10u + 1u], dd);
    dd = fma(o4[qi * 10u + 2u], v4[qi * 10u + 2u], dd);
    dd = fma(o4[qi * 10u + 3u], v4[qi * 10u + 3u], dd);
    dd = fma(o4[qi * 10u + 4u], v4[qi * 10u + 4u], dd);
    dd = fma(o4[qi * 10u + 5u], v4[qi * 10u + 5u], dd);
    dd = fma(o4[qi * 10u + 6u], v4[qi * 10u + 6u], dd);
    dd = fma(o4[qi * 10u + 7u], v4[qi * 10u + 7u], dd);
    dd = fma(o4[qi * 10u + 8u], v4[qi * 10u + 8u], dd);
    dd = fma(o4[qi * 10u + 9u], v4[qi * 10u + 9u], dd);
    if (row < p.l) {
        b6[2u * qi] = m + log(sum);
        b6[2u * qi + 1u] = dd.x + dd.y + dd.z + dd.w;
    }
}

@compute @workgroup_size(8)
fn backward_q_lanes_10(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let nrow = p.l;
    let row = wid.x * 8u + lid.x;
    let rc = min(row, nrow - 1u);
    let qi = bh * p.l + rc;
    let lse = b6[2u * qi];
    let dd = b6[2u * qi + 1u];
    let qq0 = q4[qi * 10u + 0u];
    let go0 = o4[qi * 10u + 0u];
    var g0 = vec4<f32>(0.0);
    let qq1 = q4[qi * 10u + 1u];
    let go1 = o4[qi * 10u + 1u];
    var g1 = vec4<f32>(0.0);
    let qq2 = q4[qi * 10u + 2u];
    let go2 = o4[qi * 10u + 2u];
    var g2 = vec4<f32>(0.0);
    let qq3 = q4[qi * 10u + 3u];
    let go3 = o4[qi * 10u + 3u];
    var g3 = vec4<f32>(0.0);
    let qq4 = q4[qi * 10u + 4u];
    let go4 = o4[qi * 10u + 4u];
    var g4 = vec4<f32>(0.0);
    let qq5 = q4[qi * 10u + 5u];
    let go5 = o4[qi * 10u + 5u];
    var g5 = vec4<f32>(0.0);
    let qq6 = q4[qi * 10u + 6u];
    let go6 = o4[qi * 10u + 6u];
    var g6 = vec4<f32>(0.0);
    let qq7 = q4[qi * 10u + 7u];
    let go7 = o4[qi * 10u + 7u];
    var g7 = vec4<f32>(0.0);
    let qq8 = q4[qi * 10u + 8u];
    let go8 = o4[qi * 10u + 8u];
    var g8 = vec4<f32>(0.0);
    let qq9 = q4[qi * 10u + 9u];
    let go9 = o4[qi * 10u + 9u];
    var g9 = vec4<f32>(0.0);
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
        var sc = (dv.x + dv.y + dv.z + dv.w) * p.scale;
        var pr = exp(sc - lse);
        if (CAUSAL == 1u && s > rc) { pr = 0.0; }
        var dp = vec4<f32>(0.0);
        dp = fma(go0, v4[kb + 0u], dp);
        dp = fma(go1, v4[kb + 1u], dp);
        dp = fma(go2, v4[kb + 2u], dp);
        dp = fma(go3, v4[kb + 3u], dp);
        dp = fma(go4, v4[kb + 4u], dp);
        dp = fma(go5, v4[kb + 5u], dp);
        dp = fma(go6, v4[kb + 6u], dp);
        dp = fma(go7, v4[kb + 7u], dp);
        dp = fma(go8, v4[kb + 8u], dp);
        dp = fma(go9, v4[kb + 9u], dp);
        let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd) * p.scale);
        g0 = fma(ds, k4[kb + 0u], g0);
        g1 = fma(ds, k4[kb + 1u], g1);
        g2 = fma(ds, k4[kb + 2u], g2);
        g3 = fma(ds, k4[kb + 3u], g3);
        g4 = fma(ds, k4[kb + 4u], g4);
        g5 = fma(ds, k4[kb + 5u], g5);
        g6 = fma(ds, k4[kb + 6u], g6);
        g7 = fma(ds, k4[kb + 7u], g7);
        g8 = fma(ds, k4[kb + 8u], g8);
        g9 = fma(ds, k4[kb + 9u], g9);
    }
    if (row < p.l) {
        b7[qi * 40u + 0u] = g0[0];
        b7[qi * 40u + 1u] = g0[1];
        b7[qi * 40u + 2u] = g0[2];
        b7[qi * 40u + 3u] = g0[3];
        b7[qi * 40u + 4u] = g1[0];
        b7[qi * 40u + 5u] = g1[1];
        b7[qi * 40u + 6u] = g1[2];
        b7[qi * 40u + 7u] = g1[3];
        b7[qi * 40u + 8u] = g2[0];
        b7[qi * 40u + 9u] = g2[1];
        b7[qi * 40u + 10u] = g2[2];
        b7[qi * 40u + 11u] = g2[3];
        b7[qi * 40u + 12u] = g3[0];
        b7[qi * 40u + 13u] = g3[1];
        b7[qi * 40u + 14u] = g3[2];
        b7[qi * 40u + 15u] = g3[3];
        b7[qi * 40u + 16u] = g4[0];
        b7[qi * 40u + 17u] = g4[1];
        b7[qi * 40u + 18u] = g4[2];
        b7[qi * 40u + 19u] = g4[3];
        b7[qi * 40u + 20u] = g5[0];
        b7[qi * 40u + 21u] = g5[1];
        b7[qi * 40u + 22u] = g5[2];
        b7[qi * 40u + 23u] = g5[3];
        b7[qi * 40u + 24u] = g6[0];
        b7[qi * 40u + 25u] = g6[1];
        b7[qi * 40u + 26u] = g6[2];
        b7[qi * 40u + 27u] = g6[3];
        b7[qi * 40u + 28u] = g7[0];
        b7[qi * 40u + 29u] = g7[1];
        b7[qi * 40u + 30u] = g7[2];
        b7[qi * 40u + 31u] = g7[3];
        b7[qi * 40u + 32u] = g8[0];
        b7[qi * 40u + 33u] = g8[1];
        b7[qi * 40u + 34u] = g8[2];
        b7[qi * 40u + 35u] = g8[3];
        b7[qi * 40u + 36u] = g9[0];
        b7[qi * 40u + 37u] = g9[1];
        b7[qi * 40u + 38u] = g9[2];
        b7[qi * 40u + 39u] = g9[3];
    }
}

@compute @workgroup_size(8)
fn backward_kv_lanes_10(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let nrow = p.s;
    let row = wid.x * 8u + lid.x;
    let rc = min(row, nrow - 1u);
    let ki = bh * p.s + rc;
    let kk0 = k4[ki * 10u + 0u];
    let vv0 = v4[ki * 10u + 0u];
    var dk0 = vec4<f32>(0.0);
    var dv0 = vec4<f32>(0.0);
    let kk1 = k4[ki * 10u + 1u];
    let vv1 = v4[ki * 10u + 1u];
    var dk1 = vec4<f32>(0.0);
    var dv1 = vec4<f32>(0.0);
    let kk2 = k4[ki * 10u + 2u];
    let vv2 = v4[ki * 10u + 2u];
    var dk2 = vec4<f32>(0.0);
    var dv2 = vec4<f32>(0.0);
    let kk3 = k4[ki * 10u + 3u];
    let vv3 = v4[ki * 10u + 3u];
    var dk3 = vec4<f32>(0.0);
    var dv3 = vec4<f32>(0.0);
    let kk4 = k4[ki * 10u + 4u];
    let vv4 = v4[ki * 10u + 4u];
    var dk4 = vec4<f32>(0.0);
    var dv4 = vec4<f32>(0.0);
    let kk5 = k4[ki * 10u + 5u];
    let vv5 = v4[ki * 10u + 5u];
    var dk5 = vec4<f32>(0.0);
    var dv5 = vec4<f32>(0.0);
    let kk6 = k4[ki * 10u + 6u];
    let vv6 = v4[ki * 10u + 6u];
    var dk6 = vec4<f32>(0.0);
    var dv6 = vec4<f32>(0.0);
    let kk7 = k4[ki * 10u + 7u];
    let vv7 = v4[ki * 10u + 7u];
    var dk7 = vec4<f32>(0.0);
    var dv7 = vec4<f32>(0.0);
    let kk8 = k4[ki * 10u + 8u];
    let vv8 = v4[ki * 10u + 8u];
    var dk8 = vec4<f32>(0.0);
    var dv8 = vec4<f32>(0.0);
    let kk9 = k4[ki * 10u + 9u];
    let vv9 = v4[ki * 10u + 9u];
    var dk9 = vec4<f32>(0.0);
    var dv9 = vec4<f32>(0.0);
    var l0 = 0u;
    if (CAUSAL == 1u) { l0 = wid.x * 8u; }
    for (var l = l0; l < p.l; l++) {
        let qi = bh * p.l + l;
        let qb = qi * 10u;
        var dv = vec4<f32>(0.0);
        dv = fma(q4[qb + 0u], kk0, dv);
        dv = fma(q4[qb + 1u], kk1, dv);
        dv = fma(q4[qb + 2u], kk2, dv);
        dv = fma(q4[qb + 3u], kk3, dv);
        dv = fma(q4[qb + 4u], kk4, dv);
        dv = fma(q4[qb + 5u], kk5, dv);
        dv = fma(q4[qb + 6u], kk6, dv);
        dv = fma(q4[qb + 7u], kk7, dv);
        dv = fma(q4[qb + 8u], kk8, dv);
        dv = fma(q4[qb + 9u], kk9, dv);
        var sc = (dv.x + dv.y + dv.z + dv.w) * p.scale;
        var pr = exp(sc - b6[2u * qi]);
        if (CAUSAL == 1u && rc > l) { pr = 0.0; }
        var dp = vec4<f32>(0.0);
        dp = fma(o4[qb + 0u], vv0, dp);
        dp = fma(o4[qb + 1u], vv1, dp);
        dp = fma(o4[qb + 2u], vv2, dp);
        dp = fma(o4[qb + 3u], vv3, dp);
        dp = fma(o4[qb + 4u], vv4, dp);
        dp = fma(o4[qb + 5u], vv5, dp);
        dp = fma(o4[qb + 6u], vv6, dp);
        dp = fma(o4[qb + 7u], vv7, dp);
        dp = fma(o4[qb + 8u], vv8, dp);
        dp = fma(o4[qb + 9u], vv9, dp);
        let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - b6[2u * qi + 1u]) * p.scale);
        let pv = vec4<f32>(pr);
        dk0 = fma(ds, q4[qb + 0u], dk0);
        dv0 = fma(pv, o4[qb + 0u], dv0);
        dk1 = fma(ds, q4[qb + 1u], dk1);
        dv1 = fma(pv, o4[qb + 1u], dv1);
        dk2 = fma(ds, q4[qb + 2u], dk2);
        dv2 = fma(pv, o4[qb + 2u], dv2);
        dk3 = fma(ds, q4[qb + 3u], dk3);
        dv3 = fma(pv, o4[qb + 3u], dv3);
        dk4 = fma(ds, q4[qb + 4u], dk4);
        dv4 = fma(pv, o4[qb + 4u], dv4);
        dk5 = fma(ds, q4[qb + 5u], dk5);
        dv5 = fma(pv, o4[qb + 5u], dv5);
        dk6 = fma(ds, q4[qb + 6u], dk6);
        dv6 = fma(pv, o4[qb + 6u], dv6);
        dk7 = fma(ds, q4[qb + 7u], dk7);
        dv7 = fma(pv, o4[qb + 7u], dv7);
        dk8 = fma(ds, q4[qb + 8u], dk8);
        dv8 = fma(pv, o4[qb + 8u], dv8);
        dk9 = fma(ds, q4[qb + 9u], dk9);
        dv9 = fma(pv, o4[qb + 9u], dv9);
    }
    if (row < p.s) {
        let vo = p.b * p.h * p.s * 40u;
        b7[ki * 40u + 0u] = dk0[0];
        b7[vo + ki * 40u + 0u] = dv0[0];
        b7[ki * 40u + 1u] = dk0[1];
        b7[vo + ki * 40u + 1u] = dv0[1];
        b7[ki * 40u + 2u] = dk0[2];
        b7[vo + ki * 40u + 2u] = dv0[2];
        b7[ki * 40u + 3u] = dk0[3];
        b7[vo + ki * 40u + 3u] = dv0[3];
        b7[ki * 40u + 4u] = dk1[0];
        b7[vo + ki * 40u + 4u] = dv1[0];
        b7[ki * 40u + 5u] = dk1[1];
        b7[vo + ki * 40u + 5u] = dv1[1];
        b7[ki * 40u + 6u] = dk1[2];
        b7[vo + ki * 40u + 6u] = dv1[2];
        b7[ki * 40u + 7u] = dk1[3];
        b7[vo + ki * 40u + 7u] = dv1[3];
        b7[ki * 40u + 8u] = dk2[0];
        b7[vo + ki * 40u + 8u] = dv2[0];
        b7[ki * 40u + 9u] = dk2[1];
        b7[vo + ki * 40u + 9u] = dv2[1];
        b7[ki * 40u + 10u] = dk2[2];
        b7[vo + ki * 40u + 10u] = dv2[2];
        b7[ki * 40u + 11u] = dk2[3];
        b7[vo + ki * 40u + 11u] = dv2[3];
        b7[ki * 40u + 12u] = dk3[0];
        b7[vo + ki * 40u + 12u] = dv3[0];
        b7[ki * 40u + 13u] = dk3[1];
        b7[vo + ki * 40u + 13u] = dv3[1];
        b7[ki * 40u + 14u] = dk3[2];
        b7[vo + ki * 40u + 14u] = dv3[2];
        b7[ki * 40u + 15u] = dk3[3];
        b7[vo + ki * 40u + 15u] = dv3[3];
        b7[ki * 40u + 16u] = dk4[0];
        b7[vo + ki * 40u + 16u] = dv4[0];
        b7[ki * 40u + 17u] = dk4[1];
        b7[vo + ki * 40u + 17u] = dv4[1];
        b7[ki * 40u + 18u] = dk4[2];
        b7[vo + ki * 40u + 18u] = dv4[2];
        b7[ki * 40u + 19u] = dk4[3];
        b7[vo + ki * 40u + 19u] = dv4[3];
        b7[ki * 40u + 20u] = dk5[0];
        b7[vo + ki * 40u + 20u] = dv5[0];
        b7[ki * 40u + 21u] = dk5[1];
        b7[vo + ki * 40u + 21u] = dv5[1];
        b7[ki * 40u + 22u] = dk5[2];
        b7[vo + ki * 40u + 22u] = dv5[2];
        b7[ki * 40u + 23u] = dk5[3];
        b7[vo + ki * 40u + 23u] = dv5[3];
        b7[ki * 40u + 24u] = dk6[0];
        b7[vo + ki * 40u + 24u] = dv6[0];
        b7[ki * 40u + 25u] = dk6[1];
        b7[vo + ki * 40u + 25u] = dv6[1];
        b7[ki * 40u + 26u] = dk6[2];
        b7[vo + ki * 40u + 26u] = dv6[2];
        b7[ki * 40u + 27u] = dk6[3];
        b7[vo + ki * 40u + 27u] = dv6[3];
        b7[ki * 40u + 28u] = dk7[0];
        b7[vo + ki * 40u + 28u] = dv7[0];
        b7[ki * 40u + 29u] = dk7[1];
        b7[vo + ki * 40u + 29u] = dv7[1];
        b7[ki * 40u + 30u] = dk7[2];
        b7[vo + ki * 40u + 30u] = dv7[2];
        b7[ki * 40u + 31u] = dk7[3];
        b7[vo + ki * 40u + 31u] = dv7[3];
        b7[ki * 40u + 32u] = dk8[0];
        b7[vo + ki * 40u + 32u] = dv8[0];
        b7[ki * 40u + 33u] = dk8[1];
        b7[vo + ki * 40u + 33u] = dv8[1];
        b7[ki * 40u + 34u] = dk8[2];
        b7[vo + ki * 40u + 34u] = dv8[2];
        b7[ki * 40u + 35u] = dk8[3];
        b7[vo + ki * 40u + 35u] = dv8[3];
        b7[ki * 40u + 36u] = dk9[0];
        b7[vo + ki * 40u + 36u] = dv9[0];
        b7[ki * 40u + 37u] = dk9[1];
        b7[vo + ki * 40u + 37u] = dv9[1];
        b7[ki * 40u + 38u] = dk9[2];
        b7[vo + ki * 40u + 38u] = dv9[2];
        b7[ki * 40u + 39u] = dk9[3];
        b7[vo + ki * 40u + 39u] = dv9[3];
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

@compute @workgroup_size(8)
fn row_stats_lanes_16(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let nrow = p.l;
    let row = wid.x * 8u + lid.x;
    let rc = min(row, nrow - 1u);
    let qi = bh * p.l + rc;
    let qq0 = q4[qi * 16u + 0u];
    let qq1 = q4[qi * 16u + 1u];
    let qq2 = q4[qi * 16u + 2u];
    let qq3 = q4[qi * 16u + 3u];
    let qq4 = q4[qi * 16u + 4u];
    let qq5 = q4[qi * 16u + 5u];
    let qq6 = q4[qi * 16u + 6u];
    let qq7 = q4[qi * 16u + 7u];
    let qq8 = q4[qi * 16u + 8u];
    let qq9 = q4[qi * 16u + 9u];
    let qq10 = q4[qi * 16u + 10u];
    let qq11 = q4[qi * 16u + 11u];
    let qq12 = q4[qi * 16u + 12u];
    let qq13 = q4[qi * 16u + 13u];
    let qq14 = q4[qi * 16u + 14u];
    let qq15 = q4[qi * 16u + 15u];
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
        var sc = (dv.x + dv.y + dv.z + dv.w) * p.scale;
        if (CAUSAL == 1u && s > rc) { continue; }
        let mn = max(m, sc);
        sum = sum * exp(m - mn) + exp(sc - mn);
        m = mn;
    }
    var dd = vec4<f32>(0.0);
    dd = fma(o4[qi * 16u + 0u], v4[qi * 16u + 0u], dd);
    dd = fma(o4[qi * 16u + 1u], v4[qi * 16u + 1u], dd);
    dd = fma(o4[qi * 16u + 2u], v4[qi * 16u + 2u], dd);
    dd = fma(o4[qi * 16u + 3u], v4[qi * 16u + 3u], dd);
    dd = fma(o4[qi * 16u + 4u], v4[qi * 16u + 4u], dd);
    dd = fma(o4[qi * 16u + 5u], v4[qi * 16u + 5u], dd);
    dd = fma(o4[qi * 16u + 6u], v4[qi * 16u + 6u], dd);
    dd = fma(o4[qi * 16u + 7u], v4[qi * 16u + 7u], dd);
    dd = fma(o4[qi * 16u + 8u], v4[qi * 16u + 8u], dd);
    dd = fma(o4[qi * 16u + 9u], v4[qi * 16u + 9u], dd);
    dd = fma(o4[qi * 16u + 10u], v4[qi * 16u + 10u], dd);
    dd = fma(o4[qi * 16u + 11u], v4[qi * 16u + 11u], dd);
    dd = fma(o4[qi * 16u + 12u], v4[qi * 16u + 12u], dd);
    dd = fma(o4[qi * 16u + 13u], v4[qi * 16u + 13u], dd);
    dd = fma(o4[qi * 16u + 14u], v4[qi * 16u + 14u], dd);
    dd = fma(o4[qi * 16u + 15u], v4[qi * 16u + 15u], dd);
    if (row < p.l) {
        b6[2u * qi] = m + log(sum);
        b6[2u * qi + 1u] = dd.x + dd.y + dd.z + dd.w;
    }
}

@compute @workgroup_size(8)
fn backward_q_lanes_16(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let nrow = p.l;
    let row = wid.x * 8u + lid.x;
    let rc = min(row, nrow - 1u);
    let qi = bh * p.l + rc;
    let lse = b6[2u * qi];
    let dd = b6[2u * qi + 1u];
    let qq0 = q4[qi * 16u + 0u];
    let go0 = o4[qi * 16u + 0u];
    var g0 = vec4<f32>(0.0);
    let qq1 = q4[qi * 16u + 1u];
    let go1 = o4[qi * 16u + 1u];
    var g1 = vec4<f32>(0.0);
    let qq2 = q4[qi * 16u + 2u];
    let go2 = o4[qi * 16u + 2u];
    var g2 = vec4<f32>(0.0);
    let qq3 = q4[qi * 16u + 3u];
    let go3 = o4[qi * 16u + 3u];
    var g3 = vec4<f32>(0.0);
    let qq4 = q4[qi * 16u + 4u];
    let go4 = o4[qi * 16u + 4u];
    var g4 = vec4<f32>(0.0);
    let qq5 = q4[qi * 16u + 5u];
    let go5 = o4[qi * 16u + 5u];
    var g5 = vec4<f32>(0.0);
    let qq6 = q4[qi * 16u + 6u];
    let go6 = o4[qi * 16u + 6u];
    var g6 = vec4<f32>(0.0);
    let qq7 = q4[qi * 16u + 7u];
    let go7 = o4[qi * 16u + 7u];
    var g7 = vec4<f32>(0.0);
    let qq8 = q4[qi * 16u + 8u];
    let go8 = o4[qi * 16u + 8u];
    var g8 = vec4<f32>(0.0);
    let qq9 = q4[qi * 16u + 9u];
    let go9 = o4[qi * 16u + 9u];
    var g9 = vec4<f32>(0.0);
    let qq10 = q4[qi * 16u + 10u];
    let go10 = o4[qi * 16u + 10u];
    var g10 = vec4<f32>(0.0);
    let qq11 = q4[qi * 16u + 11u];
    let go11 = o4[qi * 16u + 11u];
    var g11 = vec4<f32>(0.0);
    let qq12 = q4[qi * 16u + 12u];
    let go12 = o4[qi * 16u + 12u];
    var g12 = vec4<f32>(0.0);
    let qq13 = q4[qi * 16u + 13u];
    let go13 = o4[qi * 16u + 13u];
    var g13 = vec4<f32>(0.0);
    let qq14 = q4[qi * 16u + 14u];
    let go14 = o4[qi * 16u + 14u];
    var g14 = vec4<f32>(0.0);
    let qq15 = q4[qi * 16u + 15u];
    let go15 = o4[qi * 16u + 15u];
    var g15 = vec4<f32>(0.0);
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
        var sc = (dv.x + dv.y + dv.z + dv.w) * p.scale;
        var pr = exp(sc - lse);
        if (CAUSAL == 1u && s > rc) { pr = 0.0; }
        var dp = vec4<f32>(0.0);
        dp = fma(go0, v4[kb + 0u], dp);
        dp = fma(go1, v4[kb + 1u], dp);
        dp = fma(go2, v4[kb + 2u], dp);
        dp = fma(go3, v4[kb + 3u], dp);
        dp = fma(go4, v4[kb + 4u], dp);
        dp = fma(go5, v4[kb + 5u], dp);
        dp = fma(go6, v4[kb + 6u], dp);
        dp = fma(go7, v4[kb + 7u], dp);
        dp = fma(go8, v4[kb + 8u], dp);
        dp = fma(go9, v4[kb + 9u], dp);
        dp = fma(go10, v4[kb + 10u], dp);
        dp = fma(go11, v4[kb + 11u], dp);
        dp = fma(go12, v4[kb + 12u], dp);
        dp = fma(go13, v4[kb + 13u], dp);
        dp = fma(go14, v4[kb + 14u], dp);
        dp = fma(go15, v4[kb + 15u], dp);
        let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd) * p.scale);
        g0 = fma(ds, k4[kb + 0u], g0);
        g1 = fma(ds, k4[kb + 1u], g1);
        g2 = fma(ds, k4[kb + 2u], g2);
        g3 = fma(ds, k4[kb + 3u], g3);
        g4 = fma(ds, k4[kb + 4u], g4);
        g5 = fma(ds, k4[kb + 5u], g5);
        g6 = fma(ds, k4[kb + 6u], g6);
        g7 = fma(ds, k4[kb + 7u], g7);
        g8 = fma(ds, k4[kb + 8u], g8);
        g9 = fma(ds, k4[kb + 9u], g9);
        g10 = fma(ds, k4[kb + 10u], g10);
        g11 = fma(ds, k4[kb + 11u], g11);
        g12 = fma(ds, k4[kb + 12u], g12);
        g13 = fma(ds, k4[kb + 13u], g13);
        g14 = fma(ds, k4[kb + 14u], g14);
        g15 = fma(ds, k4[kb + 15u], g15);
    }
    if (row < p.l) {
        b7[qi * 64u + 0u] = g0[0];
        b7[qi * 64u + 1u] = g0[1];
        b7[qi * 64u + 2u] = g0[2];
        b7[qi * 64u + 3u] = g0[3];
        b7[qi * 64u + 4u] = g1[0];
        b7[qi * 64u + 5u] = g1[1];
        b7[qi * 64u + 6u] = g1[2];
        b7[qi * 64u + 7u] = g1[3];
        b7[qi * 64u + 8u] = g2[0];
        b7[qi * 64u + 9u] = g2[1];
        b7[qi * 64u + 10u] = g2[2];
        b7[qi * 64u + 11u] = g2[3];
        b7[qi * 64u + 12u] = g3[0];
        b7[qi * 64u + 13u] = g3[1];
        b7[qi * 64u + 14u] = g3[2];
        b7[qi * 64u + 15u] = g3[3];
        b7[qi * 64u + 16u] = g4[0];
        b7[qi * 64u + 17u] = g4[1];
        b7[qi * 64u + 18u] = g4[2];
        b7[qi * 64u + 19u] = g4[3];
        b7[qi * 64u + 20u] = g5[0];
        b7[qi * 64u + 21u] = g5[1];
        b7[qi * 64u + 22u] = g5[2];
        b7[qi * 64u + 23u] = g5[3];
        b7[qi * 64u + 24u] = g6[0];
        b7[qi * 64u + 25u] = g6[1];
        b7[qi * 64u + 26u] = g6[2];
        b7[qi * 64u + 27u] = g6[3];
        b7[qi * 64u + 28u] = g7[0];
        b7[qi * 64u + 29u] = g7[1];
        b7[qi * 64u + 30u] = g7[2];
        b7[qi * 64u + 31u] = g7[3];
        b7[qi * 64u + 32u] = g8[0];
        b7[qi * 64u + 33u] = g8[1];
        b7[qi * 64u + 34u] = g8[2];
        b7[qi * 64u + 35u] = g8[3];
        b7[qi * 64u + 36u] = g9[0];
        b7[qi * 64u + 37u] = g9[1];
        b7[qi * 64u + 38u] = g9[2];
        b7[qi * 64u + 39u] = g9[3];
        b7[qi * 64u + 40u] = g10[0];
        b7[qi * 64u + 41u] = g10[1];
        b7[qi * 64u + 42u] = g10[2];
        b7[qi * 64u + 43u] = g10[3];
        b7[qi * 64u + 44u] = g11[0];
        b7[qi * 64u + 45u] = g11[1];
        b7[qi * 64u + 46u] = g11[2];
        b7[qi * 64u + 47u] = g11[3];
        b7[qi * 64u + 48u] = g12[0];
        b7[qi * 64u + 49u] = g12[1];
        b7[qi * 64u + 50u] = g12[2];
        b7[qi * 64u + 51u] = g12[3];
        b7[qi * 64u + 52u] = g13[0];
        b7[qi * 64u + 53u] = g13[1];
        b7[qi * 64u + 54u] = g13[2];
        b7[qi * 64u + 55u] = g13[3];
        b7[qi * 64u + 56u] = g14[0];
        b7[qi * 64u + 57u] = g14[1];
        b7[qi * 64u + 58u] = g14[2];
        b7[qi * 64u + 59u] = g14[3];
        b7[qi * 64u + 60u] = g15[0];
        b7[qi * 64u + 61u] = g15[1];
        b7[qi * 64u + 62u] = g15[2];
        b7[qi * 64u + 63u] = g15[3];
    }
}

@compute @workgroup_size(8)
fn backward_kv_lanes_16(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let nrow = p.s;
    let row = wid.x * 8u + lid.x;
    let rc = min(row, nrow - 1u);
    let ki = bh * p.s + rc;
    let kk0 = k4[ki * 16u + 0u];
    let vv0 = v4[ki * 16u + 0u];
    var dk0 = vec4<f32>(0.0);
    var dv0 = vec4<f32>(0.0);
    let kk1 = k4[ki * 16u + 1u];
    let vv1 = v4[ki * 16u + 1u];
    var dk1 = vec4<f32>(0.0);
    var dv1 = vec4<f32>(0.0);
    let kk2 = k4[ki * 16u + 2u];
    let vv2 = v4[ki * 16u + 2u];
    var dk2 = vec4<f32>(0.0);
    var dv2 = vec4<f32>(0.0);
    let kk3 = k4[ki * 16u + 3u];
    let vv3 = v4[ki * 16u + 3u];
    var dk3 = vec4<f32>(0.0);
    var dv3 = vec4<f32>(0.0);
    let kk4 = k4[ki * 16u + 4u];
    let vv4 = v4[ki * 16u + 4u];
    var dk4 = vec4<f32>(0.0);
    var dv4 = vec4<f32>(0.0);
    let kk5 = k4[ki * 16u + 5u];
    let vv5 = v4[ki * 16u + 5u];
    var dk5 = vec4<f32>(0.0);
    var dv5 = vec4<f32>(0.0);
    let kk6 = k4[ki * 16u + 6u];
    let vv6 = v4[ki * 16u + 6u];
    var dk6 = vec4<f32>(0.0);
    var dv6 = vec4<f32>(0.0);
    let kk7 = k4[ki * 16u + 7u];
    let vv7 = v4[ki * 16u + 7u];
    var dk7 = vec4<f32>(0.0);
    var dv7 = vec4<f32>(0.0);
    let kk8 = k4[ki * 16u + 8u];
    let vv8 = v4[ki * 16u + 8u];
    var dk8 = vec4<f32>(0.0);
    var dv8 = vec4<f32>(0.0);
    let kk9 = k4[ki * 16u + 9u];
    let vv9 = v4[ki * 16u + 9u];
    var dk9 = vec4<f32>(0.0);
    var dv9 = vec4<f32>(0.0);
    let kk10 = k4[ki * 16u + 10u];
    let vv10 = v4[ki * 16u + 10u];
    var dk10 = vec4<f32>(0.0);
    var dv10 = vec4<f32>(0.0);
    let kk11 = k4[ki * 16u + 11u];
    let vv11 = v4[ki * 16u + 11u];
    var dk11 = vec4<f32>(0.0);
    var dv11 = vec4<f32>(0.0);
    let kk12 = k4[ki * 16u + 12u];
    let vv12 = v4[ki * 16u + 12u];
    var dk12 = vec4<f32>(0.0);
    var dv12 = vec4<f32>(0.0);
    let kk13 = k4[ki * 16u + 13u];
    let vv13 = v4[ki * 16u + 13u];
    var dk13 = vec4<f32>(0.0);
    var dv13 = vec4<f32>(0.0);
    let kk14 = k4[ki * 16u + 14u];
    let vv14 = v4[ki * 16u + 14u];
    var dk14 = vec4<f32>(0.0);
    var dv14 = vec4<f32>(0.0);
    let kk15 = k4[ki * 16u + 15u];
    let vv15 = v4[ki * 16u + 15u];
    var dk15 = vec4<f32>(0.0);
    var dv15 = vec4<f32>(0.0);
    var l0 = 0u;
    if (CAUSAL == 1u) { l0 = wid.x * 8u; }
    for (var l = l0; l < p.l; l++) {
        let qi = bh * p.l + l;
        let qb = qi * 16u;
        var dv = vec4<f32>(0.0);
        dv = fma(q4[qb + 0u], kk0, dv);
        dv = fma(q4[qb + 1u], kk1, dv);
        dv = fma(q4[qb + 2u], kk2, dv);
        dv = fma(q4[qb + 3u], kk3, dv);
        dv = fma(q4[qb + 4u], kk4, dv);
        dv = fma(q4[qb + 5u], kk5, dv);
        dv = fma(q4[qb + 6u], kk6, dv);
        dv = fma(q4[qb + 7u], kk7, dv);
        dv = fma(q4[qb + 8u], kk8, dv);
        dv = fma(q4[qb + 9u], kk9, dv);
        dv = fma(q4[qb + 10u], kk10, dv);
        dv = fma(q4[qb + 11u], kk11, dv);
        dv = fma(q4[qb + 12u], kk12, dv);
        dv = fma(q4[qb + 13u], kk13, dv);
        dv = fma(q4[qb + 14u], kk14, dv);
        dv = fma(q4[qb + 15u], kk15, dv);
        var sc = (dv.x + dv.y + dv.z + dv.w) * p.scale;
        var pr = exp(sc - b6[2u * qi]);
        if (CAUSAL == 1u && rc > l) { pr = 0.0; }
        var dp = vec4<f32>(0.0);
        dp = fma(o4[qb + 0u], vv0, dp);
        dp = fma(o4[qb + 1u], vv1, dp);
        dp = fma(o4[qb + 2u], vv2, dp);
        dp = fma(o4[qb + 3u], vv3, dp);
        dp = fma(o4[qb + 4u], vv4, dp);
        dp = fma(o4[qb + 5u], vv5, dp);
        dp = fma(o4[qb + 6u], vv6, dp);
        dp = fma(o4[qb + 7u], vv7, dp);
        dp = fma(o4[qb + 8u], vv8, dp);
        dp = fma(o4[qb + 9u], vv9, dp);
        dp = fma(o4[qb + 10u], vv10, dp);
        dp = fma(o4[qb + 11u], vv11, dp);
        dp = fma(o4[qb + 12u], vv12, dp);
        dp = fma(o4[qb + 13u], vv13, dp);
        dp = fma(o4[qb + 14u], vv14, dp);
        dp = fma(o4[qb + 15u], vv15, dp);
        let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - b6[2u * qi + 1u]) * p.scale);
        let pv = vec4<f32>(pr);
        dk0 = fma(ds, q4[qb + 0u], dk0);
        dv0 = fma(pv, o4[qb + 0u], dv0);
        dk1 = fma(ds, q4[qb + 1u], dk1);
        dv1 = fma(pv, o4[qb + 1u], dv1);
        dk2 = fma(ds, q4[qb + 2u], dk2);
        dv2 = fma(pv, o4[qb + 2u], dv2);
        dk3 = fma(ds, q4[qb + 3u], dk3);
        dv3 = fma(pv, o4[qb + 3u], dv3);
        dk4 = fma(ds, q4[qb + 4u], dk4);
        dv4 = fma(pv, o4[qb + 4u], dv4);
        dk5 = fma(ds, q4[qb + 5u], dk5);
        dv5 = fma(pv, o4[qb + 5u], dv5);
        dk6 = fma(ds, q4[qb + 6u], dk6);
        dv6 = fma(pv, o4[qb + 6u], dv6);
        dk7 = fma(ds, q4[qb + 7u], dk7);
        dv7 = fma(pv, o4[qb + 7u], dv7);
        dk8 = fma(ds, q4[qb + 8u], dk8);
        dv8 = fma(pv, o4[qb + 8u], dv8);
        dk9 = fma(ds, q4[qb + 9u], dk9);
        dv9 = fma(pv, o4[qb + 9u], dv9);
        dk10 = fma(ds, q4[qb + 10u], dk10);
        dv10 = fma(pv, o4[qb + 10u], dv10);
        dk11 = fma(ds, q4[qb + 11u], dk11);
        dv11 = fma(pv, o4[qb + 11u], dv11);
        dk12 = fma(ds, q4[qb + 12u], dk12);
        dv12 = fma(pv, o4[qb + 12u], dv12);
        dk13 = fma(ds, q4[qb + 13u], dk13);
        dv13 = fma(pv, o4[qb + 13u], dv13);
        dk14 = fma(ds, q4[qb + 14u], dk14);
        dv14 = fma(pv, o4[qb + 14u], dv14);
        dk15 = fma(ds, q4[qb + 15u], dk15);
        dv15 = fma(pv, o4[qb + 15u], dv15);
    }
    if (row < p.s) {
        let vo = p.b * p.h * p.s * 64u;
        b7[ki * 64u + 0u] = dk0[0];
        b7[vo + ki * 64u + 0u] = dv0[0];
        b7[ki * 64u + 1u] = dk0[1];
        b7[vo + ki * 64u + 1u] = dv0[1];
        b7[ki * 64u + 2u] = dk0[2];
        b7[vo + ki * 64u + 2u] = dv0[2];
        b7[ki * 64u + 3u] = dk0[3];
        b7[vo + ki * 64u + 3u] = dv0[3];
        b7[ki * 64u + 4u] = dk1[0];
        b7[vo + ki * 64u + 4u] = dv1[0];
        b7[ki * 64u + 5u] = dk1[1];
        b7[vo + ki * 64u + 5u] = dv1[1];
        b7[ki * 64u + 6u] = dk1[2];
        b7[vo + ki * 64u + 6u] = dv1[2];
        b7[ki * 64u + 7u] = dk1[3];
        b7[vo + ki * 64u + 7u] = dv1[3];
        b7[ki * 64u + 8u] = dk2[0];
        b7[vo + ki * 64u + 8u] = dv2[0];
        b7[ki * 64u + 9u] = dk2[1];
        b7[vo + ki * 64u + 9u] = dv2[1];
        b7[ki * 64u + 10u] = dk2[2];
        b7[vo + ki * 64u + 10u] = dv2[2];
        b7[ki * 64u + 11u] = dk2[3];
        b7[vo + ki * 64u + 11u] = dv2[3];
        b7[ki * 64u + 12u] = dk3[0];
        b7[vo + ki * 64u + 12u] = dv3[0];
        b7[ki * 64u + 13u] = dk3[1];
        b7[vo + ki * 64u + 13u] = dv3[1];
        b7[ki * 64u + 14u] = dk3[2];
        b7[vo + ki * 64u + 14u] = dv3[2];
        b7[ki * 64u + 15u] = dk3[3];
        b7[vo + ki * 64u + 15u] = dv3[3];
        b7[ki * 64u + 16u] = dk4[0];
        b7[vo + ki * 64u + 16u] = dv4[0];
        b7[ki * 64u + 17u] = dk4[1];
        b7[vo + ki * 64u + 17u] = dv4[1];
        b7[ki * 64u + 18u] = dk4[2];
        b7[vo + ki * 64u + 18u] = dv4[2];
        b7[ki * 64u + 19u] = dk4[3];
        b7[vo + ki * 64u + 19u] = dv4[3];
        b7[ki * 64u + 20u] = dk5[0];
        b7[vo + ki * 64u + 20u] = dv5[0];
        b7[ki * 64u + 21u] = dk5[1];
        b7[vo + ki * 64u + 21u] = dv5[1];
        b7[ki * 64u + 22u] = dk5[2];
        b7[vo + ki * 64u + 22u] = dv5[2];
        b7[ki * 64u + 23u] = dk5[3];
        b7[vo + ki * 64u + 23u] = dv5[3];
        b7[ki * 64u + 24u] = dk6[0];
        b7[vo + ki * 64u + 24u] = dv6[0];
        b7[ki * 64u + 25u] = dk6[1];
        b7[vo + ki * 64u + 25u] = dv6[1];
        b7[ki * 64u + 26u] = dk6[2];
        b7[vo + ki * 64u + 26u] = dv6[2];
        b7[ki * 64u + 27u] = dk6[3];
        b7[vo + ki * 64u + 27u] = dv6[3];
        b7[ki * 64u + 28u] = dk7[0];
        b7[vo + ki * 64u + 28u] = dv7[0];
        b7[ki * 64u + 29u] = dk7[1];
        b7[vo + ki * 64u + 29u] = dv7[1];
        b7[ki * 64u + 30u] = dk7[2];
        b7[vo + ki * 64u + 30u] = dv7[2];
        b7[ki * 64u + 31u] = dk7[3];
        b7[vo + ki * 64u + 31u] = dv7[3];
        b7[ki * 64u + 32u] = dk8[0];
        b7[vo + ki * 64u + 32u] = dv8[0];
        b7[ki * 64u + 33u] = dk8[1];
        b7[vo + ki * 64u + 33u] = dv8[1];
        b7[ki * 64u + 34u] = dk8[2];
        b7[vo + ki * 64u + 34u] = dv8[2];
        b7[ki * 64u + 35u] = dk8[3];
        b7[vo + ki * 64u + 35u] = dv8[3];
        b7[ki * 64u + 36u] = dk9[0];
        b7[vo + ki * 64u + 36u] = dv9[0];
        b7[ki * 64u + 37u] = dk9[1];
        b7[vo + ki * 64u + 37u] = dv9[1];
        b7[ki * 64u + 38u] = dk9[2];
        b7[vo + ki * 64u + 38u] = dv9[2];
        b7[ki * 64u + 39u] = dk9[3];
        b7[vo + ki * 64u + 39u] = dv9[3];
        b7[ki * 64u + 40u] = dk10[0];
        b7[vo + ki * 64u + 40u] = dv10[0];
        b7[ki * 64u + 41u] = dk10[1];
        b7[vo + ki * 64u + 41u] = dv10[1];
        b7[ki * 64u + 42u] = dk10[2];
        b7[vo + ki * 64u + 42u] = dv10[2];
        b7[ki * 64u + 43u] = dk10[3];
        b7[vo + ki * 64u + 43u] = dv10[3];
        b7[ki * 64u + 44u] = dk11[0];
        b7[vo + ki * 64u + 44u] = dv11[0];
        b7[ki * 64u + 45u] = dk11[1];
        b7[vo + ki * 64u + 45u] = dv11[1];
        b7[ki * 64u + 46u] = dk11[2];
        b7[vo + ki * 64u + 46u] = dv11[2];
        b7[ki * 64u + 47u] = dk11[3];
        b7[vo + ki * 64u + 47u] = dv11[3];
        b7[ki * 64u + 48u] = dk12[0];
        b7[vo + ki * 64u + 48u] = dv12[0];
        b7[ki * 64u + 49u] = dk12[1];
        b7[vo + ki * 64u + 49u] = dv12[1];
        b7[ki * 64u + 50u] = dk12[2];
        b7[vo + ki * 64u + 50u] = dv12[2];
        b7[ki * 64u + 51u] = dk12[3];
        b7[vo + ki * 64u + 51u] = dv12[3];
        b7[ki * 64u + 52u] = dk13[0];
        b7[vo + ki * 64u + 52u] = dv13[0];
        b7[ki * 64u + 53u] = dk13[1];
        b7[vo + ki * 64u + 53u] = dv13[1];
        b7[ki * 64u + 54u] = dk13[2];
        b7[vo + ki * 64u + 54u] = dv13[2];
        b7[ki * 64u + 55u] = dk13[3];
        b7[vo + ki * 64u + 55u] = dv13[3];
        b7[ki * 64u + 56u] = dk14[0];
        b7[vo + ki * 64u + 56u] = dv14[0];
        b7[ki * 64u + 57u] = dk14[1];
        b7[vo + ki * 64u + 57u] = dv14[1];
        b7[ki * 64u + 58u] = dk14[2];
        b7[vo + ki * 64u + 58u] = dv14[2];
        b7[ki * 64u + 59u] = dk14[3];
        b7[vo + ki * 64u + 59u] = dv14[3];
        b7[ki * 64u + 60u] = dk15[0];
        b7[vo + ki * 64u + 60u] = dv15[0];
        b7[ki * 64u + 61u] = dk15[1];
        b7[vo + ki * 64u + 61u] = dv15[1];
        b7[ki * 64u + 62u] = dk15[2];
        b7[vo + ki * 64u + 62u] = dv15[2];
        b7[ki * 64u + 63u] = dk15[3];
        b7[vo + ki * 64u + 63u] = dv15[3];
    }
}
// #end generated
