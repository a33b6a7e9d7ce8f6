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

// #ifdef SUBGROUPS
// #generated sg (shaders/gen/attention_sg.py; edit that, not this)
// forward_sg_<D4>: 32 query rows per workgroup of 8 lanes, keys in blocks of 8 shared by
// subgroupBroadcast. Bindings 8..11 are the vec4 views of q, k, v and the output; 12..14 the
// f16 views (4 halves per vec2<u32>) of q, k, v for forward_sg_f16_<D4>.
@group(0) @binding(12) var<storage, read_write> qh: array<vec2<u32>>;
@group(0) @binding(13) var<storage, read_write> kh: array<vec2<u32>>;
@group(0) @binding(14) var<storage, read_write> vh: array<vec2<u32>>;
// The gradient kernels write their result through binding 15.
@group(0) @binding(15) var<storage, read_write> out4: array<vec4<f32>>;

@compute @workgroup_size(8)
fn forward_sg_2(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let lane = lid.x;
    let r0 = wid.x * 32u;
    let lq0 = r0 + 0u + lane;
    let lc0 = min(lq0, p.l - 1u);
    let qb0 = (bh * p.l + lc0) * 2u;
    let qq0_0 = q4[qb0 + 0u] * p.scale;
    var a0_0 = vec4<f32>(0.0);
    let qq0_1 = q4[qb0 + 1u] * p.scale;
    var a0_1 = vec4<f32>(0.0);
    var m0 = NEG_INF;
    var sum0 = 0.0;
    let lq1 = r0 + 8u + lane;
    let lc1 = min(lq1, p.l - 1u);
    let qb1 = (bh * p.l + lc1) * 2u;
    let qq1_0 = q4[qb1 + 0u] * p.scale;
    var a1_0 = vec4<f32>(0.0);
    let qq1_1 = q4[qb1 + 1u] * p.scale;
    var a1_1 = vec4<f32>(0.0);
    var m1 = NEG_INF;
    var sum1 = 0.0;
    let lq2 = r0 + 16u + lane;
    let lc2 = min(lq2, p.l - 1u);
    let qb2 = (bh * p.l + lc2) * 2u;
    let qq2_0 = q4[qb2 + 0u] * p.scale;
    var a2_0 = vec4<f32>(0.0);
    let qq2_1 = q4[qb2 + 1u] * p.scale;
    var a2_1 = vec4<f32>(0.0);
    var m2 = NEG_INF;
    var sum2 = 0.0;
    let lq3 = r0 + 24u + lane;
    let lc3 = min(lq3, p.l - 1u);
    let qb3 = (bh * p.l + lc3) * 2u;
    let qq3_0 = q4[qb3 + 0u] * p.scale;
    var a3_0 = vec4<f32>(0.0);
    let qq3_1 = q4[qb3 + 1u] * p.scale;
    var a3_1 = vec4<f32>(0.0);
    var m3 = NEG_INF;
    var sum3 = 0.0;
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, r0 + 32u); }
    var s0_0 = 0.0; var s0_1 = 0.0; var s0_2 = 0.0; var s0_3 = 0.0; var s0_4 = 0.0; var s0_5 = 0.0; var s0_6 = 0.0; var s0_7 = 0.0; var s1_0 = 0.0; var s1_1 = 0.0; var s1_2 = 0.0; var s1_3 = 0.0; var s1_4 = 0.0; var s1_5 = 0.0; var s1_6 = 0.0; var s1_7 = 0.0; var s2_0 = 0.0; var s2_1 = 0.0; var s2_2 = 0.0; var s2_3 = 0.0; var s2_4 = 0.0; var s2_5 = 0.0; var s2_6 = 0.0; var s2_7 = 0.0; var s3_0 = 0.0; var s3_1 = 0.0; var s3_2 = 0.0; var s3_3 = 0.0; var s3_4 = 0.0; var s3_5 = 0.0; var s3_6 = 0.0; var s3_7 = 0.0;
    for (var s0 = 0u; s0 < send; s0 += 8u) {
        let kb = (bh * p.s + min(s0 + lane, p.s - 1u)) * 2u;
        let kl0 = k4[kb + 0u];
        let vl0 = v4[kb + 0u];
        let kl1 = k4[kb + 1u];
        let vl1 = v4[kb + 1u];
        let k0_0 = subgroupBroadcast(kl0, 0u);
        let k0_1 = subgroupBroadcast(kl1, 0u);
        {
            var dv = qq0_0 * k0_0;
            dv = fma(qq0_1, k0_1, dv);
            s0_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc0)) { s0_0 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k0_0;
            dv = fma(qq1_1, k0_1, dv);
            s1_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc1)) { s1_0 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k0_0;
            dv = fma(qq2_1, k0_1, dv);
            s2_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc2)) { s2_0 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k0_0;
            dv = fma(qq3_1, k0_1, dv);
            s3_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc3)) { s3_0 = NEG_INF; }
        }
        let k1_0 = subgroupBroadcast(kl0, 1u);
        let k1_1 = subgroupBroadcast(kl1, 1u);
        {
            var dv = qq0_0 * k1_0;
            dv = fma(qq0_1, k1_1, dv);
            s0_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc0)) { s0_1 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k1_0;
            dv = fma(qq1_1, k1_1, dv);
            s1_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc1)) { s1_1 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k1_0;
            dv = fma(qq2_1, k1_1, dv);
            s2_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc2)) { s2_1 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k1_0;
            dv = fma(qq3_1, k1_1, dv);
            s3_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc3)) { s3_1 = NEG_INF; }
        }
        let k2_0 = subgroupBroadcast(kl0, 2u);
        let k2_1 = subgroupBroadcast(kl1, 2u);
        {
            var dv = qq0_0 * k2_0;
            dv = fma(qq0_1, k2_1, dv);
            s0_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc0)) { s0_2 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k2_0;
            dv = fma(qq1_1, k2_1, dv);
            s1_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc1)) { s1_2 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k2_0;
            dv = fma(qq2_1, k2_1, dv);
            s2_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc2)) { s2_2 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k2_0;
            dv = fma(qq3_1, k2_1, dv);
            s3_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc3)) { s3_2 = NEG_INF; }
        }
        let k3_0 = subgroupBroadcast(kl0, 3u);
        let k3_1 = subgroupBroadcast(kl1, 3u);
        {
            var dv = qq0_0 * k3_0;
            dv = fma(qq0_1, k3_1, dv);
            s0_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc0)) { s0_3 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k3_0;
            dv = fma(qq1_1, k3_1, dv);
            s1_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc1)) { s1_3 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k3_0;
            dv = fma(qq2_1, k3_1, dv);
            s2_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc2)) { s2_3 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k3_0;
            dv = fma(qq3_1, k3_1, dv);
            s3_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc3)) { s3_3 = NEG_INF; }
        }
        let k4_0 = subgroupBroadcast(kl0, 4u);
        let k4_1 = subgroupBroadcast(kl1, 4u);
        {
            var dv = qq0_0 * k4_0;
            dv = fma(qq0_1, k4_1, dv);
            s0_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc0)) { s0_4 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k4_0;
            dv = fma(qq1_1, k4_1, dv);
            s1_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc1)) { s1_4 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k4_0;
            dv = fma(qq2_1, k4_1, dv);
            s2_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc2)) { s2_4 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k4_0;
            dv = fma(qq3_1, k4_1, dv);
            s3_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc3)) { s3_4 = NEG_INF; }
        }
        let k5_0 = subgroupBroadcast(kl0, 5u);
        let k5_1 = subgroupBroadcast(kl1, 5u);
        {
            var dv = qq0_0 * k5_0;
            dv = fma(qq0_1, k5_1, dv);
            s0_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc0)) { s0_5 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k5_0;
            dv = fma(qq1_1, k5_1, dv);
            s1_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc1)) { s1_5 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k5_0;
            dv = fma(qq2_1, k5_1, dv);
            s2_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc2)) { s2_5 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k5_0;
            dv = fma(qq3_1, k5_1, dv);
            s3_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc3)) { s3_5 = NEG_INF; }
        }
        let k6_0 = subgroupBroadcast(kl0, 6u);
        let k6_1 = subgroupBroadcast(kl1, 6u);
        {
            var dv = qq0_0 * k6_0;
            dv = fma(qq0_1, k6_1, dv);
            s0_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc0)) { s0_6 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k6_0;
            dv = fma(qq1_1, k6_1, dv);
            s1_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc1)) { s1_6 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k6_0;
            dv = fma(qq2_1, k6_1, dv);
            s2_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc2)) { s2_6 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k6_0;
            dv = fma(qq3_1, k6_1, dv);
            s3_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc3)) { s3_6 = NEG_INF; }
        }
        let k7_0 = subgroupBroadcast(kl0, 7u);
        let k7_1 = subgroupBroadcast(kl1, 7u);
        {
            var dv = qq0_0 * k7_0;
            dv = fma(qq0_1, k7_1, dv);
            s0_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc0)) { s0_7 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k7_0;
            dv = fma(qq1_1, k7_1, dv);
            s1_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc1)) { s1_7 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k7_0;
            dv = fma(qq2_1, k7_1, dv);
            s2_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc2)) { s2_7 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k7_0;
            dv = fma(qq3_1, k7_1, dv);
            s3_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc3)) { s3_7 = NEG_INF; }
        }
        let mb0 = max(m0, max(max(max(max(max(max(max(s0_0, s0_1), s0_2), s0_3), s0_4), s0_5), s0_6), s0_7));
        let corr0 = exp(m0 - mb0);
        let w0_0 = exp(s0_0 - mb0);
        let w0_1 = exp(s0_1 - mb0);
        let w0_2 = exp(s0_2 - mb0);
        let w0_3 = exp(s0_3 - mb0);
        let w0_4 = exp(s0_4 - mb0);
        let w0_5 = exp(s0_5 - mb0);
        let w0_6 = exp(s0_6 - mb0);
        let w0_7 = exp(s0_7 - mb0);
        sum0 = sum0 * corr0 + w0_0 + w0_1 + w0_2 + w0_3 + w0_4 + w0_5 + w0_6 + w0_7;
        m0 = mb0;
        a0_0 = a0_0 * corr0;
        a0_1 = a0_1 * corr0;
        let mb1 = max(m1, max(max(max(max(max(max(max(s1_0, s1_1), s1_2), s1_3), s1_4), s1_5), s1_6), s1_7));
        let corr1 = exp(m1 - mb1);
        let w1_0 = exp(s1_0 - mb1);
        let w1_1 = exp(s1_1 - mb1);
        let w1_2 = exp(s1_2 - mb1);
        let w1_3 = exp(s1_3 - mb1);
        let w1_4 = exp(s1_4 - mb1);
        let w1_5 = exp(s1_5 - mb1);
        let w1_6 = exp(s1_6 - mb1);
        let w1_7 = exp(s1_7 - mb1);
        sum1 = sum1 * corr1 + w1_0 + w1_1 + w1_2 + w1_3 + w1_4 + w1_5 + w1_6 + w1_7;
        m1 = mb1;
        a1_0 = a1_0 * corr1;
        a1_1 = a1_1 * corr1;
        let mb2 = max(m2, max(max(max(max(max(max(max(s2_0, s2_1), s2_2), s2_3), s2_4), s2_5), s2_6), s2_7));
        let corr2 = exp(m2 - mb2);
        let w2_0 = exp(s2_0 - mb2);
        let w2_1 = exp(s2_1 - mb2);
        let w2_2 = exp(s2_2 - mb2);
        let w2_3 = exp(s2_3 - mb2);
        let w2_4 = exp(s2_4 - mb2);
        let w2_5 = exp(s2_5 - mb2);
        let w2_6 = exp(s2_6 - mb2);
        let w2_7 = exp(s2_7 - mb2);
        sum2 = sum2 * corr2 + w2_0 + w2_1 + w2_2 + w2_3 + w2_4 + w2_5 + w2_6 + w2_7;
        m2 = mb2;
        a2_0 = a2_0 * corr2;
        a2_1 = a2_1 * corr2;
        let mb3 = max(m3, max(max(max(max(max(max(max(s3_0, s3_1), s3_2), s3_3), s3_4), s3_5), s3_6), s3_7));
        let corr3 = exp(m3 - mb3);
        let w3_0 = exp(s3_0 - mb3);
        let w3_1 = exp(s3_1 - mb3);
        let w3_2 = exp(s3_2 - mb3);
        let w3_3 = exp(s3_3 - mb3);
        let w3_4 = exp(s3_4 - mb3);
        let w3_5 = exp(s3_5 - mb3);
        let w3_6 = exp(s3_6 - mb3);
        let w3_7 = exp(s3_7 - mb3);
        sum3 = sum3 * corr3 + w3_0 + w3_1 + w3_2 + w3_3 + w3_4 + w3_5 + w3_6 + w3_7;
        m3 = mb3;
        a3_0 = a3_0 * corr3;
        a3_1 = a3_1 * corr3;
        let v0_0 = subgroupBroadcast(vl0, 0u);
        let v0_1 = subgroupBroadcast(vl1, 0u);
        let ww0_0 = vec4<f32>(w0_0);
        a0_0 = fma(ww0_0, v0_0, a0_0);
        a0_1 = fma(ww0_0, v0_1, a0_1);
        let ww1_0 = vec4<f32>(w1_0);
        a1_0 = fma(ww1_0, v0_0, a1_0);
        a1_1 = fma(ww1_0, v0_1, a1_1);
        let ww2_0 = vec4<f32>(w2_0);
        a2_0 = fma(ww2_0, v0_0, a2_0);
        a2_1 = fma(ww2_0, v0_1, a2_1);
        let ww3_0 = vec4<f32>(w3_0);
        a3_0 = fma(ww3_0, v0_0, a3_0);
        a3_1 = fma(ww3_0, v0_1, a3_1);
        let v1_0 = subgroupBroadcast(vl0, 1u);
        let v1_1 = subgroupBroadcast(vl1, 1u);
        let ww0_1 = vec4<f32>(w0_1);
        a0_0 = fma(ww0_1, v1_0, a0_0);
        a0_1 = fma(ww0_1, v1_1, a0_1);
        let ww1_1 = vec4<f32>(w1_1);
        a1_0 = fma(ww1_1, v1_0, a1_0);
        a1_1 = fma(ww1_1, v1_1, a1_1);
        let ww2_1 = vec4<f32>(w2_1);
        a2_0 = fma(ww2_1, v1_0, a2_0);
        a2_1 = fma(ww2_1, v1_1, a2_1);
        let ww3_1 = vec4<f32>(w3_1);
        a3_0 = fma(ww3_1, v1_0, a3_0);
        a3_1 = fma(ww3_1, v1_1, a3_1);
        let v2_0 = subgroupBroadcast(vl0, 2u);
        let v2_1 = subgroupBroadcast(vl1, 2u);
        let ww0_2 = vec4<f32>(w0_2);
        a0_0 = fma(ww0_2, v2_0, a0_0);
        a0_1 = fma(ww0_2, v2_1, a0_1);
        let ww1_2 = vec4<f32>(w1_2);
        a1_0 = fma(ww1_2, v2_0, a1_0);
        a1_1 = fma(ww1_2, v2_1, a1_1);
        let ww2_2 = vec4<f32>(w2_2);
        a2_0 = fma(ww2_2, v2_0, a2_0);
        a2_1 = fma(ww2_2, v2_1, a2_1);
        let ww3_2 = vec4<f32>(w3_2);
        a3_0 = fma(ww3_2, v2_0, a3_0);
        a3_1 = fma(ww3_2, v2_1, a3_1);
        let v3_0 = subgroupBroadcast(vl0, 3u);
        let v3_1 = subgroupBroadcast(vl1, 3u);
        let ww0_3 = vec4<f32>(w0_3);
        a0_0 = fma(ww0_3, v3_0, a0_0);
        a0_1 = fma(ww0_3, v3_1, a0_1);
        let ww1_3 = vec4<f32>(w1_3);
        a1_0 = fma(ww1_3, v3_0, a1_0);
        a1_1 = fma(ww1_3, v3_1, a1_1);
        let ww2_3 = vec4<f32>(w2_3);
        a2_0 = fma(ww2_3, v3_0, a2_0);
        a2_1 = fma(ww2_3, v3_1, a2_1);
        let ww3_3 = vec4<f32>(w3_3);
        a3_0 = fma(ww3_3, v3_0, a3_0);
        a3_1 = fma(ww3_3, v3_1, a3_1);
        let v4_0 = subgroupBroadcast(vl0, 4u);
        let v4_1 = subgroupBroadcast(vl1, 4u);
        let ww0_4 = vec4<f32>(w0_4);
        a0_0 = fma(ww0_4, v4_0, a0_0);
        a0_1 = fma(ww0_4, v4_1, a0_1);
        let ww1_4 = vec4<f32>(w1_4);
        a1_0 = fma(ww1_4, v4_0, a1_0);
        a1_1 = fma(ww1_4, v4_1, a1_1);
        let ww2_4 = vec4<f32>(w2_4);
        a2_0 = fma(ww2_4, v4_0, a2_0);
        a2_1 = fma(ww2_4, v4_1, a2_1);
        let ww3_4 = vec4<f32>(w3_4);
        a3_0 = fma(ww3_4, v4_0, a3_0);
        a3_1 = fma(ww3_4, v4_1, a3_1);
        let v5_0 = subgroupBroadcast(vl0, 5u);
        let v5_1 = subgroupBroadcast(vl1, 5u);
        let ww0_5 = vec4<f32>(w0_5);
        a0_0 = fma(ww0_5, v5_0, a0_0);
        a0_1 = fma(ww0_5, v5_1, a0_1);
        let ww1_5 = vec4<f32>(w1_5);
        a1_0 = fma(ww1_5, v5_0, a1_0);
        a1_1 = fma(ww1_5, v5_1, a1_1);
        let ww2_5 = vec4<f32>(w2_5);
        a2_0 = fma(ww2_5, v5_0, a2_0);
        a2_1 = fma(ww2_5, v5_1, a2_1);
        let ww3_5 = vec4<f32>(w3_5);
        a3_0 = fma(ww3_5, v5_0, a3_0);
        a3_1 = fma(ww3_5, v5_1, a3_1);
        let v6_0 = subgroupBroadcast(vl0, 6u);
        let v6_1 = subgroupBroadcast(vl1, 6u);
        let ww0_6 = vec4<f32>(w0_6);
        a0_0 = fma(ww0_6, v6_0, a0_0);
        a0_1 = fma(ww0_6, v6_1, a0_1);
        let ww1_6 = vec4<f32>(w1_6);
        a1_0 = fma(ww1_6, v6_0, a1_0);
        a1_1 = fma(ww1_6, v6_1, a1_1);
        let ww2_6 = vec4<f32>(w2_6);
        a2_0 = fma(ww2_6, v6_0, a2_0);
        a2_1 = fma(ww2_6, v6_1, a2_1);
        let ww3_6 = vec4<f32>(w3_6);
        a3_0 = fma(ww3_6, v6_0, a3_0);
        a3_1 = fma(ww3_6, v6_1, a3_1);
        let v7_0 = subgroupBroadcast(vl0, 7u);
        let v7_1 = subgroupBroadcast(vl1, 7u);
        let ww0_7 = vec4<f32>(w0_7);
        a0_0 = fma(ww0_7, v7_0, a0_0);
        a0_1 = fma(ww0_7, v7_1, a0_1);
        let ww1_7 = vec4<f32>(w1_7);
        a1_0 = fma(ww1_7, v7_0, a1_0);
        a1_1 = fma(ww1_7, v7_1, a1_1);
        let ww2_7 = vec4<f32>(w2_7);
        a2_0 = fma(ww2_7, v7_0, a2_0);
        a2_1 = fma(ww2_7, v7_1, a2_1);
        let ww3_7 = vec4<f32>(w3_7);
        a3_0 = fma(ww3_7, v7_0, a3_0);
        a3_1 = fma(ww3_7, v7_1, a3_1);
    }
    if (lq0 < p.l) {
        let inv = 1.0 / sum0;
        o4[qb0 + 0u] = a0_0 * inv;
        o4[qb0 + 1u] = a0_1 * inv;
    }
    if (lq1 < p.l) {
        let inv = 1.0 / sum1;
        o4[qb1 + 0u] = a1_0 * inv;
        o4[qb1 + 1u] = a1_1 * inv;
    }
    if (lq2 < p.l) {
        let inv = 1.0 / sum2;
        o4[qb2 + 0u] = a2_0 * inv;
        o4[qb2 + 1u] = a2_1 * inv;
    }
    if (lq3 < p.l) {
        let inv = 1.0 / sum3;
        o4[qb3 + 0u] = a3_0 * inv;
        o4[qb3 + 1u] = a3_1 * inv;
    }
}

@compute @workgroup_size(8)
fn forward_sg_f16_2(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let lane = lid.x;
    let r0 = wid.x * 32u;
    let lq0 = r0 + 0u + lane;
    let lc0 = min(lq0, p.l - 1u);
    let qb0 = (bh * p.l + lc0) * 2u;
    let qq0_0 = unpack4(qh[qb0 + 0u]) * p.scale;
    var a0_0 = vec4<f32>(0.0);
    let qq0_1 = unpack4(qh[qb0 + 1u]) * p.scale;
    var a0_1 = vec4<f32>(0.0);
    var m0 = NEG_INF;
    var sum0 = 0.0;
    let lq1 = r0 + 8u + lane;
    let lc1 = min(lq1, p.l - 1u);
    let qb1 = (bh * p.l + lc1) * 2u;
    let qq1_0 = unpack4(qh[qb1 + 0u]) * p.scale;
    var a1_0 = vec4<f32>(0.0);
    let qq1_1 = unpack4(qh[qb1 + 1u]) * p.scale;
    var a1_1 = vec4<f32>(0.0);
    var m1 = NEG_INF;
    var sum1 = 0.0;
    let lq2 = r0 + 16u + lane;
    let lc2 = min(lq2, p.l - 1u);
    let qb2 = (bh * p.l + lc2) * 2u;
    let qq2_0 = unpack4(qh[qb2 + 0u]) * p.scale;
    var a2_0 = vec4<f32>(0.0);
    let qq2_1 = unpack4(qh[qb2 + 1u]) * p.scale;
    var a2_1 = vec4<f32>(0.0);
    var m2 = NEG_INF;
    var sum2 = 0.0;
    let lq3 = r0 + 24u + lane;
    let lc3 = min(lq3, p.l - 1u);
    let qb3 = (bh * p.l + lc3) * 2u;
    let qq3_0 = unpack4(qh[qb3 + 0u]) * p.scale;
    var a3_0 = vec4<f32>(0.0);
    let qq3_1 = unpack4(qh[qb3 + 1u]) * p.scale;
    var a3_1 = vec4<f32>(0.0);
    var m3 = NEG_INF;
    var sum3 = 0.0;
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, r0 + 32u); }
    var s0_0 = 0.0; var s0_1 = 0.0; var s0_2 = 0.0; var s0_3 = 0.0; var s0_4 = 0.0; var s0_5 = 0.0; var s0_6 = 0.0; var s0_7 = 0.0; var s1_0 = 0.0; var s1_1 = 0.0; var s1_2 = 0.0; var s1_3 = 0.0; var s1_4 = 0.0; var s1_5 = 0.0; var s1_6 = 0.0; var s1_7 = 0.0; var s2_0 = 0.0; var s2_1 = 0.0; var s2_2 = 0.0; var s2_3 = 0.0; var s2_4 = 0.0; var s2_5 = 0.0; var s2_6 = 0.0; var s2_7 = 0.0; var s3_0 = 0.0; var s3_1 = 0.0; var s3_2 = 0.0; var s3_3 = 0.0; var s3_4 = 0.0; var s3_5 = 0.0; var s3_6 = 0.0; var s3_7 = 0.0;
    for (var s0 = 0u; s0 < send; s0 += 8u) {
        let kb = (bh * p.s + min(s0 + lane, p.s - 1u)) * 2u;
        let kl0 = unpack4(kh[kb + 0u]);
        let vl0 = unpack4(vh[kb + 0u]);
        let kl1 = unpack4(kh[kb + 1u]);
        let vl1 = unpack4(vh[kb + 1u]);
        let k0_0 = subgroupBroadcast(kl0, 0u);
        let k0_1 = subgroupBroadcast(kl1, 0u);
        {
            var dv = qq0_0 * k0_0;
            dv = fma(qq0_1, k0_1, dv);
            s0_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc0)) { s0_0 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k0_0;
            dv = fma(qq1_1, k0_1, dv);
            s1_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc1)) { s1_0 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k0_0;
            dv = fma(qq2_1, k0_1, dv);
            s2_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc2)) { s2_0 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k0_0;
            dv = fma(qq3_1, k0_1, dv);
            s3_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc3)) { s3_0 = NEG_INF; }
        }
        let k1_0 = subgroupBroadcast(kl0, 1u);
        let k1_1 = subgroupBroadcast(kl1, 1u);
        {
            var dv = qq0_0 * k1_0;
            dv = fma(qq0_1, k1_1, dv);
            s0_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc0)) { s0_1 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k1_0;
            dv = fma(qq1_1, k1_1, dv);
            s1_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc1)) { s1_1 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k1_0;
            dv = fma(qq2_1, k1_1, dv);
            s2_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc2)) { s2_1 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k1_0;
            dv = fma(qq3_1, k1_1, dv);
            s3_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc3)) { s3_1 = NEG_INF; }
        }
        let k2_0 = subgroupBroadcast(kl0, 2u);
        let k2_1 = subgroupBroadcast(kl1, 2u);
        {
            var dv = qq0_0 * k2_0;
            dv = fma(qq0_1, k2_1, dv);
            s0_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc0)) { s0_2 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k2_0;
            dv = fma(qq1_1, k2_1, dv);
            s1_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc1)) { s1_2 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k2_0;
            dv = fma(qq2_1, k2_1, dv);
            s2_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc2)) { s2_2 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k2_0;
            dv = fma(qq3_1, k2_1, dv);
            s3_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc3)) { s3_2 = NEG_INF; }
        }
        let k3_0 = subgroupBroadcast(kl0, 3u);
        let k3_1 = subgroupBroadcast(kl1, 3u);
        {
            var dv = qq0_0 * k3_0;
            dv = fma(qq0_1, k3_1, dv);
            s0_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc0)) { s0_3 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k3_0;
            dv = fma(qq1_1, k3_1, dv);
            s1_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc1)) { s1_3 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k3_0;
            dv = fma(qq2_1, k3_1, dv);
            s2_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc2)) { s2_3 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k3_0;
            dv = fma(qq3_1, k3_1, dv);
            s3_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc3)) { s3_3 = NEG_INF; }
        }
        let k4_0 = subgroupBroadcast(kl0, 4u);
        let k4_1 = subgroupBroadcast(kl1, 4u);
        {
            var dv = qq0_0 * k4_0;
            dv = fma(qq0_1, k4_1, dv);
            s0_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc0)) { s0_4 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k4_0;
            dv = fma(qq1_1, k4_1, dv);
            s1_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc1)) { s1_4 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k4_0;
            dv = fma(qq2_1, k4_1, dv);
            s2_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc2)) { s2_4 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k4_0;
            dv = fma(qq3_1, k4_1, dv);
            s3_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc3)) { s3_4 = NEG_INF; }
        }
        let k5_0 = subgroupBroadcast(kl0, 5u);
        let k5_1 = subgroupBroadcast(kl1, 5u);
        {
            var dv = qq0_0 * k5_0;
            dv = fma(qq0_1, k5_1, dv);
            s0_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc0)) { s0_5 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k5_0;
            dv = fma(qq1_1, k5_1, dv);
            s1_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc1)) { s1_5 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k5_0;
            dv = fma(qq2_1, k5_1, dv);
            s2_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc2)) { s2_5 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k5_0;
            dv = fma(qq3_1, k5_1, dv);
            s3_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc3)) { s3_5 = NEG_INF; }
        }
        let k6_0 = subgroupBroadcast(kl0, 6u);
        let k6_1 = subgroupBroadcast(kl1, 6u);
        {
            var dv = qq0_0 * k6_0;
            dv = fma(qq0_1, k6_1, dv);
            s0_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc0)) { s0_6 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k6_0;
            dv = fma(qq1_1, k6_1, dv);
            s1_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc1)) { s1_6 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k6_0;
            dv = fma(qq2_1, k6_1, dv);
            s2_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc2)) { s2_6 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k6_0;
            dv = fma(qq3_1, k6_1, dv);
            s3_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc3)) { s3_6 = NEG_INF; }
        }
        let k7_0 = subgroupBroadcast(kl0, 7u);
        let k7_1 = subgroupBroadcast(kl1, 7u);
        {
            var dv = qq0_0 * k7_0;
            dv = fma(qq0_1, k7_1, dv);
            s0_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc0)) { s0_7 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k7_0;
            dv = fma(qq1_1, k7_1, dv);
            s1_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc1)) { s1_7 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k7_0;
            dv = fma(qq2_1, k7_1, dv);
            s2_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc2)) { s2_7 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k7_0;
            dv = fma(qq3_1, k7_1, dv);
            s3_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc3)) { s3_7 = NEG_INF; }
        }
        let mb0 = max(m0, max(max(max(max(max(max(max(s0_0, s0_1), s0_2), s0_3), s0_4), s0_5), s0_6), s0_7));
        let corr0 = exp(m0 - mb0);
        let w0_0 = exp(s0_0 - mb0);
        let w0_1 = exp(s0_1 - mb0);
        let w0_2 = exp(s0_2 - mb0);
        let w0_3 = exp(s0_3 - mb0);
        let w0_4 = exp(s0_4 - mb0);
        let w0_5 = exp(s0_5 - mb0);
        let w0_6 = exp(s0_6 - mb0);
        let w0_7 = exp(s0_7 - mb0);
        sum0 = sum0 * corr0 + w0_0 + w0_1 + w0_2 + w0_3 + w0_4 + w0_5 + w0_6 + w0_7;
        m0 = mb0;
        a0_0 = a0_0 * corr0;
        a0_1 = a0_1 * corr0;
        let mb1 = max(m1, max(max(max(max(max(max(max(s1_0, s1_1), s1_2), s1_3), s1_4), s1_5), s1_6), s1_7));
        let corr1 = exp(m1 - mb1);
        let w1_0 = exp(s1_0 - mb1);
        let w1_1 = exp(s1_1 - mb1);
        let w1_2 = exp(s1_2 - mb1);
        let w1_3 = exp(s1_3 - mb1);
        let w1_4 = exp(s1_4 - mb1);
        let w1_5 = exp(s1_5 - mb1);
        let w1_6 = exp(s1_6 - mb1);
        let w1_7 = exp(s1_7 - mb1);
        sum1 = sum1 * corr1 + w1_0 + w1_1 + w1_2 + w1_3 + w1_4 + w1_5 + w1_6 + w1_7;
        m1 = mb1;
        a1_0 = a1_0 * corr1;
        a1_1 = a1_1 * corr1;
        let mb2 = max(m2, max(max(max(max(max(max(max(s2_0, s2_1), s2_2), s2_3), s2_4), s2_5), s2_6), s2_7));
        let corr2 = exp(m2 - mb2);
        let w2_0 = exp(s2_0 - mb2);
        let w2_1 = exp(s2_1 - mb2);
        let w2_2 = exp(s2_2 - mb2);
        let w2_3 = exp(s2_3 - mb2);
        let w2_4 = exp(s2_4 - mb2);
        let w2_5 = exp(s2_5 - mb2);
        let w2_6 = exp(s2_6 - mb2);
        let w2_7 = exp(s2_7 - mb2);
        sum2 = sum2 * corr2 + w2_0 + w2_1 + w2_2 + w2_3 + w2_4 + w2_5 + w2_6 + w2_7;
        m2 = mb2;
        a2_0 = a2_0 * corr2;
        a2_1 = a2_1 * corr2;
        let mb3 = max(m3, max(max(max(max(max(max(max(s3_0, s3_1), s3_2), s3_3), s3_4), s3_5), s3_6), s3_7));
        let corr3 = exp(m3 - mb3);
        let w3_0 = exp(s3_0 - mb3);
        let w3_1 = exp(s3_1 - mb3);
        let w3_2 = exp(s3_2 - mb3);
        let w3_3 = exp(s3_3 - mb3);
        let w3_4 = exp(s3_4 - mb3);
        let w3_5 = exp(s3_5 - mb3);
        let w3_6 = exp(s3_6 - mb3);
        let w3_7 = exp(s3_7 - mb3);
        sum3 = sum3 * corr3 + w3_0 + w3_1 + w3_2 + w3_3 + w3_4 + w3_5 + w3_6 + w3_7;
        m3 = mb3;
        a3_0 = a3_0 * corr3;
        a3_1 = a3_1 * corr3;
        let v0_0 = subgroupBroadcast(vl0, 0u);
        let v0_1 = subgroupBroadcast(vl1, 0u);
        let ww0_0 = vec4<f32>(w0_0);
        a0_0 = fma(ww0_0, v0_0, a0_0);
        a0_1 = fma(ww0_0, v0_1, a0_1);
        let ww1_0 = vec4<f32>(w1_0);
        a1_0 = fma(ww1_0, v0_0, a1_0);
        a1_1 = fma(ww1_0, v0_1, a1_1);
        let ww2_0 = vec4<f32>(w2_0);
        a2_0 = fma(ww2_0, v0_0, a2_0);
        a2_1 = fma(ww2_0, v0_1, a2_1);
        let ww3_0 = vec4<f32>(w3_0);
        a3_0 = fma(ww3_0, v0_0, a3_0);
        a3_1 = fma(ww3_0, v0_1, a3_1);
        let v1_0 = subgroupBroadcast(vl0, 1u);
        let v1_1 = subgroupBroadcast(vl1, 1u);
        let ww0_1 = vec4<f32>(w0_1);
        a0_0 = fma(ww0_1, v1_0, a0_0);
        a0_1 = fma(ww0_1, v1_1, a0_1);
        let ww1_1 = vec4<f32>(w1_1);
        a1_0 = fma(ww1_1, v1_0, a1_0);
        a1_1 = fma(ww1_1, v1_1, a1_1);
        let ww2_1 = vec4<f32>(w2_1);
        a2_0 = fma(ww2_1, v1_0, a2_0);
        a2_1 = fma(ww2_1, v1_1, a2_1);
        let ww3_1 = vec4<f32>(w3_1);
        a3_0 = fma(ww3_1, v1_0, a3_0);
        a3_1 = fma(ww3_1, v1_1, a3_1);
        let v2_0 = subgroupBroadcast(vl0, 2u);
        let v2_1 = subgroupBroadcast(vl1, 2u);
        let ww0_2 = vec4<f32>(w0_2);
        a0_0 = fma(ww0_2, v2_0, a0_0);
        a0_1 = fma(ww0_2, v2_1, a0_1);
        let ww1_2 = vec4<f32>(w1_2);
        a1_0 = fma(ww1_2, v2_0, a1_0);
        a1_1 = fma(ww1_2, v2_1, a1_1);
        let ww2_2 = vec4<f32>(w2_2);
        a2_0 = fma(ww2_2, v2_0, a2_0);
        a2_1 = fma(ww2_2, v2_1, a2_1);
        let ww3_2 = vec4<f32>(w3_2);
        a3_0 = fma(ww3_2, v2_0, a3_0);
        a3_1 = fma(ww3_2, v2_1, a3_1);
        let v3_0 = subgroupBroadcast(vl0, 3u);
        let v3_1 = subgroupBroadcast(vl1, 3u);
        let ww0_3 = vec4<f32>(w0_3);
        a0_0 = fma(ww0_3, v3_0, a0_0);
        a0_1 = fma(ww0_3, v3_1, a0_1);
        let ww1_3 = vec4<f32>(w1_3);
        a1_0 = fma(ww1_3, v3_0, a1_0);
        a1_1 = fma(ww1_3, v3_1, a1_1);
        let ww2_3 = vec4<f32>(w2_3);
        a2_0 = fma(ww2_3, v3_0, a2_0);
        a2_1 = fma(ww2_3, v3_1, a2_1);
        let ww3_3 = vec4<f32>(w3_3);
        a3_0 = fma(ww3_3, v3_0, a3_0);
        a3_1 = fma(ww3_3, v3_1, a3_1);
        let v4_0 = subgroupBroadcast(vl0, 4u);
        let v4_1 = subgroupBroadcast(vl1, 4u);
        let ww0_4 = vec4<f32>(w0_4);
        a0_0 = fma(ww0_4, v4_0, a0_0);
        a0_1 = fma(ww0_4, v4_1, a0_1);
        let ww1_4 = vec4<f32>(w1_4);
        a1_0 = fma(ww1_4, v4_0, a1_0);
        a1_1 = fma(ww1_4, v4_1, a1_1);
        let ww2_4 = vec4<f32>(w2_4);
        a2_0 = fma(ww2_4, v4_0, a2_0);
        a2_1 = fma(ww2_4, v4_1, a2_1);
        let ww3_4 = vec4<f32>(w3_4);
        a3_0 = fma(ww3_4, v4_0, a3_0);
        a3_1 = fma(ww3_4, v4_1, a3_1);
        let v5_0 = subgroupBroadcast(vl0, 5u);
        let v5_1 = subgroupBroadcast(vl1, 5u);
        let ww0_5 = vec4<f32>(w0_5);
        a0_0 = fma(ww0_5, v5_0, a0_0);
        a0_1 = fma(ww0_5, v5_1, a0_1);
        let ww1_5 = vec4<f32>(w1_5);
        a1_0 = fma(ww1_5, v5_0, a1_0);
        a1_1 = fma(ww1_5, v5_1, a1_1);
        let ww2_5 = vec4<f32>(w2_5);
        a2_0 = fma(ww2_5, v5_0, a2_0);
        a2_1 = fma(ww2_5, v5_1, a2_1);
        let ww3_5 = vec4<f32>(w3_5);
        a3_0 = fma(ww3_5, v5_0, a3_0);
        a3_1 = fma(ww3_5, v5_1, a3_1);
        let v6_0 = subgroupBroadcast(vl0, 6u);
        let v6_1 = subgroupBroadcast(vl1, 6u);
        let ww0_6 = vec4<f32>(w0_6);
        a0_0 = fma(ww0_6, v6_0, a0_0);
        a0_1 = fma(ww0_6, v6_1, a0_1);
        let ww1_6 = vec4<f32>(w1_6);
        a1_0 = fma(ww1_6, v6_0, a1_0);
        a1_1 = fma(ww1_6, v6_1, a1_1);
        let ww2_6 = vec4<f32>(w2_6);
        a2_0 = fma(ww2_6, v6_0, a2_0);
        a2_1 = fma(ww2_6, v6_1, a2_1);
        let ww3_6 = vec4<f32>(w3_6);
        a3_0 = fma(ww3_6, v6_0, a3_0);
        a3_1 = fma(ww3_6, v6_1, a3_1);
        let v7_0 = subgroupBroadcast(vl0, 7u);
        let v7_1 = subgroupBroadcast(vl1, 7u);
        let ww0_7 = vec4<f32>(w0_7);
        a0_0 = fma(ww0_7, v7_0, a0_0);
        a0_1 = fma(ww0_7, v7_1, a0_1);
        let ww1_7 = vec4<f32>(w1_7);
        a1_0 = fma(ww1_7, v7_0, a1_0);
        a1_1 = fma(ww1_7, v7_1, a1_1);
        let ww2_7 = vec4<f32>(w2_7);
        a2_0 = fma(ww2_7, v7_0, a2_0);
        a2_1 = fma(ww2_7, v7_1, a2_1);
        let ww3_7 = vec4<f32>(w3_7);
        a3_0 = fma(ww3_7, v7_0, a3_0);
        a3_1 = fma(ww3_7, v7_1, a3_1);
    }
    if (lq0 < p.l) {
        let inv = 1.0 / sum0;
        o4[qb0 + 0u] = a0_0 * inv;
        o4[qb0 + 1u] = a0_1 * inv;
    }
    if (lq1 < p.l) {
        let inv = 1.0 / sum1;
        o4[qb1 + 0u] = a1_0 * inv;
        o4[qb1 + 1u] = a1_1 * inv;
    }
    if (lq2 < p.l) {
        let inv = 1.0 / sum2;
        o4[qb2 + 0u] = a2_0 * inv;
        o4[qb2 + 1u] = a2_1 * inv;
    }
    if (lq3 < p.l) {
        let inv = 1.0 / sum3;
        o4[qb3 + 0u] = a3_0 * inv;
        o4[qb3 + 1u] = a3_1 * inv;
    }
}

@compute @workgroup_size(8)
fn row_stats_sg_2(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let lane = lid.x;
    let r0 = wid.x * 32u;
    let lq0 = r0 + 0u + lane;
    let lc0 = min(lq0, p.l - 1u);
    let qb0 = (bh * p.l + lc0) * 2u;
    let qq0_0 = q4[qb0 + 0u] * p.scale;
    let qq0_1 = q4[qb0 + 1u] * p.scale;
    var m0 = NEG_INF;
    var sum0 = 0.0;
    let lq1 = r0 + 8u + lane;
    let lc1 = min(lq1, p.l - 1u);
    let qb1 = (bh * p.l + lc1) * 2u;
    let qq1_0 = q4[qb1 + 0u] * p.scale;
    let qq1_1 = q4[qb1 + 1u] * p.scale;
    var m1 = NEG_INF;
    var sum1 = 0.0;
    let lq2 = r0 + 16u + lane;
    let lc2 = min(lq2, p.l - 1u);
    let qb2 = (bh * p.l + lc2) * 2u;
    let qq2_0 = q4[qb2 + 0u] * p.scale;
    let qq2_1 = q4[qb2 + 1u] * p.scale;
    var m2 = NEG_INF;
    var sum2 = 0.0;
    let lq3 = r0 + 24u + lane;
    let lc3 = min(lq3, p.l - 1u);
    let qb3 = (bh * p.l + lc3) * 2u;
    let qq3_0 = q4[qb3 + 0u] * p.scale;
    let qq3_1 = q4[qb3 + 1u] * p.scale;
    var m3 = NEG_INF;
    var sum3 = 0.0;
    var s0_0 = 0.0; var s0_1 = 0.0; var s0_2 = 0.0; var s0_3 = 0.0; var s0_4 = 0.0; var s0_5 = 0.0; var s0_6 = 0.0; var s0_7 = 0.0; var s1_0 = 0.0; var s1_1 = 0.0; var s1_2 = 0.0; var s1_3 = 0.0; var s1_4 = 0.0; var s1_5 = 0.0; var s1_6 = 0.0; var s1_7 = 0.0; var s2_0 = 0.0; var s2_1 = 0.0; var s2_2 = 0.0; var s2_3 = 0.0; var s2_4 = 0.0; var s2_5 = 0.0; var s2_6 = 0.0; var s2_7 = 0.0; var s3_0 = 0.0; var s3_1 = 0.0; var s3_2 = 0.0; var s3_3 = 0.0; var s3_4 = 0.0; var s3_5 = 0.0; var s3_6 = 0.0; var s3_7 = 0.0;
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, r0 + 32u); }
    for (var s0 = 0u; s0 < send; s0 += 8u) {
        let kb = (bh * p.s + min(s0 + lane, p.s - 1u)) * 2u;
        let kl0 = k4[kb + 0u];
        let kl1 = k4[kb + 1u];
        let k0_0 = subgroupBroadcast(kl0, 0u);
        let k0_1 = subgroupBroadcast(kl1, 0u);
        {
            var dv = qq0_0 * k0_0;
            dv = fma(qq0_1, k0_1, dv);
            s0_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc0)) { s0_0 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k0_0;
            dv = fma(qq1_1, k0_1, dv);
            s1_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc1)) { s1_0 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k0_0;
            dv = fma(qq2_1, k0_1, dv);
            s2_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc2)) { s2_0 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k0_0;
            dv = fma(qq3_1, k0_1, dv);
            s3_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc3)) { s3_0 = NEG_INF; }
        }
        let k1_0 = subgroupBroadcast(kl0, 1u);
        let k1_1 = subgroupBroadcast(kl1, 1u);
        {
            var dv = qq0_0 * k1_0;
            dv = fma(qq0_1, k1_1, dv);
            s0_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc0)) { s0_1 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k1_0;
            dv = fma(qq1_1, k1_1, dv);
            s1_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc1)) { s1_1 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k1_0;
            dv = fma(qq2_1, k1_1, dv);
            s2_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc2)) { s2_1 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k1_0;
            dv = fma(qq3_1, k1_1, dv);
            s3_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc3)) { s3_1 = NEG_INF; }
        }
        let k2_0 = subgroupBroadcast(kl0, 2u);
        let k2_1 = subgroupBroadcast(kl1, 2u);
        {
            var dv = qq0_0 * k2_0;
            dv = fma(qq0_1, k2_1, dv);
            s0_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc0)) { s0_2 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k2_0;
            dv = fma(qq1_1, k2_1, dv);
            s1_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc1)) { s1_2 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k2_0;
            dv = fma(qq2_1, k2_1, dv);
            s2_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc2)) { s2_2 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k2_0;
            dv = fma(qq3_1, k2_1, dv);
            s3_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc3)) { s3_2 = NEG_INF; }
        }
        let k3_0 = subgroupBroadcast(kl0, 3u);
        let k3_1 = subgroupBroadcast(kl1, 3u);
        {
            var dv = qq0_0 * k3_0;
            dv = fma(qq0_1, k3_1, dv);
            s0_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc0)) { s0_3 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k3_0;
            dv = fma(qq1_1, k3_1, dv);
            s1_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc1)) { s1_3 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k3_0;
            dv = fma(qq2_1, k3_1, dv);
            s2_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc2)) { s2_3 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k3_0;
            dv = fma(qq3_1, k3_1, dv);
            s3_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc3)) { s3_3 = NEG_INF; }
        }
        let k4_0 = subgroupBroadcast(kl0, 4u);
        let k4_1 = subgroupBroadcast(kl1, 4u);
        {
            var dv = qq0_0 * k4_0;
            dv = fma(qq0_1, k4_1, dv);
            s0_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc0)) { s0_4 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k4_0;
            dv = fma(qq1_1, k4_1, dv);
            s1_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc1)) { s1_4 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k4_0;
            dv = fma(qq2_1, k4_1, dv);
            s2_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc2)) { s2_4 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k4_0;
            dv = fma(qq3_1, k4_1, dv);
            s3_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc3)) { s3_4 = NEG_INF; }
        }
        let k5_0 = subgroupBroadcast(kl0, 5u);
        let k5_1 = subgroupBroadcast(kl1, 5u);
        {
            var dv = qq0_0 * k5_0;
            dv = fma(qq0_1, k5_1, dv);
            s0_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc0)) { s0_5 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k5_0;
            dv = fma(qq1_1, k5_1, dv);
            s1_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc1)) { s1_5 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k5_0;
            dv = fma(qq2_1, k5_1, dv);
            s2_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc2)) { s2_5 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k5_0;
            dv = fma(qq3_1, k5_1, dv);
            s3_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc3)) { s3_5 = NEG_INF; }
        }
        let k6_0 = subgroupBroadcast(kl0, 6u);
        let k6_1 = subgroupBroadcast(kl1, 6u);
        {
            var dv = qq0_0 * k6_0;
            dv = fma(qq0_1, k6_1, dv);
            s0_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc0)) { s0_6 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k6_0;
            dv = fma(qq1_1, k6_1, dv);
            s1_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc1)) { s1_6 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k6_0;
            dv = fma(qq2_1, k6_1, dv);
            s2_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc2)) { s2_6 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k6_0;
            dv = fma(qq3_1, k6_1, dv);
            s3_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc3)) { s3_6 = NEG_INF; }
        }
        let k7_0 = subgroupBroadcast(kl0, 7u);
        let k7_1 = subgroupBroadcast(kl1, 7u);
        {
            var dv = qq0_0 * k7_0;
            dv = fma(qq0_1, k7_1, dv);
            s0_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc0)) { s0_7 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k7_0;
            dv = fma(qq1_1, k7_1, dv);
            s1_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc1)) { s1_7 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k7_0;
            dv = fma(qq2_1, k7_1, dv);
            s2_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc2)) { s2_7 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k7_0;
            dv = fma(qq3_1, k7_1, dv);
            s3_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc3)) { s3_7 = NEG_INF; }
        }
        let mb0 = max(m0, max(max(max(max(max(max(max(s0_0, s0_1), s0_2), s0_3), s0_4), s0_5), s0_6), s0_7));
        sum0 = sum0 * exp(m0 - mb0) + exp(s0_0 - mb0) + exp(s0_1 - mb0) + exp(s0_2 - mb0) + exp(s0_3 - mb0) + exp(s0_4 - mb0) + exp(s0_5 - mb0) + exp(s0_6 - mb0) + exp(s0_7 - mb0);
        m0 = mb0;
        let mb1 = max(m1, max(max(max(max(max(max(max(s1_0, s1_1), s1_2), s1_3), s1_4), s1_5), s1_6), s1_7));
        sum1 = sum1 * exp(m1 - mb1) + exp(s1_0 - mb1) + exp(s1_1 - mb1) + exp(s1_2 - mb1) + exp(s1_3 - mb1) + exp(s1_4 - mb1) + exp(s1_5 - mb1) + exp(s1_6 - mb1) + exp(s1_7 - mb1);
        m1 = mb1;
        let mb2 = max(m2, max(max(max(max(max(max(max(s2_0, s2_1), s2_2), s2_3), s2_4), s2_5), s2_6), s2_7));
        sum2 = sum2 * exp(m2 - mb2) + exp(s2_0 - mb2) + exp(s2_1 - mb2) + exp(s2_2 - mb2) + exp(s2_3 - mb2) + exp(s2_4 - mb2) + exp(s2_5 - mb2) + exp(s2_6 - mb2) + exp(s2_7 - mb2);
        m2 = mb2;
        let mb3 = max(m3, max(max(max(max(max(max(max(s3_0, s3_1), s3_2), s3_3), s3_4), s3_5), s3_6), s3_7));
        sum3 = sum3 * exp(m3 - mb3) + exp(s3_0 - mb3) + exp(s3_1 - mb3) + exp(s3_2 - mb3) + exp(s3_3 - mb3) + exp(s3_4 - mb3) + exp(s3_5 - mb3) + exp(s3_6 - mb3) + exp(s3_7 - mb3);
        m3 = mb3;
    }
    if (lq0 < p.l) {
        var dd = o4[qb0 + 0u] * v4[qb0 + 0u];
        dd = fma(o4[qb0 + 1u], v4[qb0 + 1u], dd);
        let qi = bh * p.l + lq0;
        b6[2u * qi] = m0 + log(sum0);
        b6[2u * qi + 1u] = dd.x + dd.y + dd.z + dd.w;
    }
    if (lq1 < p.l) {
        var dd = o4[qb1 + 0u] * v4[qb1 + 0u];
        dd = fma(o4[qb1 + 1u], v4[qb1 + 1u], dd);
        let qi = bh * p.l + lq1;
        b6[2u * qi] = m1 + log(sum1);
        b6[2u * qi + 1u] = dd.x + dd.y + dd.z + dd.w;
    }
    if (lq2 < p.l) {
        var dd = o4[qb2 + 0u] * v4[qb2 + 0u];
        dd = fma(o4[qb2 + 1u], v4[qb2 + 1u], dd);
        let qi = bh * p.l + lq2;
        b6[2u * qi] = m2 + log(sum2);
        b6[2u * qi + 1u] = dd.x + dd.y + dd.z + dd.w;
    }
    if (lq3 < p.l) {
        var dd = o4[qb3 + 0u] * v4[qb3 + 0u];
        dd = fma(o4[qb3 + 1u], v4[qb3 + 1u], dd);
        let qi = bh * p.l + lq3;
        b6[2u * qi] = m3 + log(sum3);
        b6[2u * qi + 1u] = dd.x + dd.y + dd.z + dd.w;
    }
}

@compute @workgroup_size(8)
fn backward_q_sg_2(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let lane = lid.x;
    let r0 = wid.x * 16u;
    let lq0 = r0 + 0u + lane;
    let lc0 = min(lq0, p.l - 1u);
    let qi0 = bh * p.l + lc0;
    let lse0 = b6[2u * qi0];
    let dd0 = b6[2u * qi0 + 1u];
    let qq0_0 = q4[qi0 * 2u + 0u] * p.scale;
    let go0_0 = o4[qi0 * 2u + 0u];
    var g0_0 = vec4<f32>(0.0);
    let qq0_1 = q4[qi0 * 2u + 1u] * p.scale;
    let go0_1 = o4[qi0 * 2u + 1u];
    var g0_1 = vec4<f32>(0.0);
    let lq1 = r0 + 8u + lane;
    let lc1 = min(lq1, p.l - 1u);
    let qi1 = bh * p.l + lc1;
    let lse1 = b6[2u * qi1];
    let dd1 = b6[2u * qi1 + 1u];
    let qq1_0 = q4[qi1 * 2u + 0u] * p.scale;
    let go1_0 = o4[qi1 * 2u + 0u];
    var g1_0 = vec4<f32>(0.0);
    let qq1_1 = q4[qi1 * 2u + 1u] * p.scale;
    let go1_1 = o4[qi1 * 2u + 1u];
    var g1_1 = vec4<f32>(0.0);
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, r0 + 16u); }
    for (var s0 = 0u; s0 < send; s0 += 8u) {
        let kb = (bh * p.s + min(s0 + lane, p.s - 1u)) * 2u;
        let kl0 = k4[kb + 0u];
        let vl0 = v4[kb + 0u];
        let kl1 = k4[kb + 1u];
        let vl1 = v4[kb + 1u];
        let k0_0 = subgroupBroadcast(kl0, 0u);
        let v0_0 = subgroupBroadcast(vl0, 0u);
        let k0_1 = subgroupBroadcast(kl1, 0u);
        let v0_1 = subgroupBroadcast(vl1, 0u);
        {
            var sv = qq0_0 * k0_0;
            sv = fma(qq0_1, k0_1, sv);
            var dp = go0_0 * v0_0;
            dp = fma(go0_1, v0_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k0_0, g0_0);
            g0_1 = fma(ds, k0_1, g0_1);
        }
        {
            var sv = qq1_0 * k0_0;
            sv = fma(qq1_1, k0_1, sv);
            var dp = go1_0 * v0_0;
            dp = fma(go1_1, v0_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k0_0, g1_0);
            g1_1 = fma(ds, k0_1, g1_1);
        }
        let k1_0 = subgroupBroadcast(kl0, 1u);
        let v1_0 = subgroupBroadcast(vl0, 1u);
        let k1_1 = subgroupBroadcast(kl1, 1u);
        let v1_1 = subgroupBroadcast(vl1, 1u);
        {
            var sv = qq0_0 * k1_0;
            sv = fma(qq0_1, k1_1, sv);
            var dp = go0_0 * v1_0;
            dp = fma(go0_1, v1_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k1_0, g0_0);
            g0_1 = fma(ds, k1_1, g0_1);
        }
        {
            var sv = qq1_0 * k1_0;
            sv = fma(qq1_1, k1_1, sv);
            var dp = go1_0 * v1_0;
            dp = fma(go1_1, v1_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k1_0, g1_0);
            g1_1 = fma(ds, k1_1, g1_1);
        }
        let k2_0 = subgroupBroadcast(kl0, 2u);
        let v2_0 = subgroupBroadcast(vl0, 2u);
        let k2_1 = subgroupBroadcast(kl1, 2u);
        let v2_1 = subgroupBroadcast(vl1, 2u);
        {
            var sv = qq0_0 * k2_0;
            sv = fma(qq0_1, k2_1, sv);
            var dp = go0_0 * v2_0;
            dp = fma(go0_1, v2_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k2_0, g0_0);
            g0_1 = fma(ds, k2_1, g0_1);
        }
        {
            var sv = qq1_0 * k2_0;
            sv = fma(qq1_1, k2_1, sv);
            var dp = go1_0 * v2_0;
            dp = fma(go1_1, v2_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k2_0, g1_0);
            g1_1 = fma(ds, k2_1, g1_1);
        }
        let k3_0 = subgroupBroadcast(kl0, 3u);
        let v3_0 = subgroupBroadcast(vl0, 3u);
        let k3_1 = subgroupBroadcast(kl1, 3u);
        let v3_1 = subgroupBroadcast(vl1, 3u);
        {
            var sv = qq0_0 * k3_0;
            sv = fma(qq0_1, k3_1, sv);
            var dp = go0_0 * v3_0;
            dp = fma(go0_1, v3_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k3_0, g0_0);
            g0_1 = fma(ds, k3_1, g0_1);
        }
        {
            var sv = qq1_0 * k3_0;
            sv = fma(qq1_1, k3_1, sv);
            var dp = go1_0 * v3_0;
            dp = fma(go1_1, v3_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k3_0, g1_0);
            g1_1 = fma(ds, k3_1, g1_1);
        }
        let k4_0 = subgroupBroadcast(kl0, 4u);
        let v4_0 = subgroupBroadcast(vl0, 4u);
        let k4_1 = subgroupBroadcast(kl1, 4u);
        let v4_1 = subgroupBroadcast(vl1, 4u);
        {
            var sv = qq0_0 * k4_0;
            sv = fma(qq0_1, k4_1, sv);
            var dp = go0_0 * v4_0;
            dp = fma(go0_1, v4_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k4_0, g0_0);
            g0_1 = fma(ds, k4_1, g0_1);
        }
        {
            var sv = qq1_0 * k4_0;
            sv = fma(qq1_1, k4_1, sv);
            var dp = go1_0 * v4_0;
            dp = fma(go1_1, v4_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k4_0, g1_0);
            g1_1 = fma(ds, k4_1, g1_1);
        }
        let k5_0 = subgroupBroadcast(kl0, 5u);
        let v5_0 = subgroupBroadcast(vl0, 5u);
        let k5_1 = subgroupBroadcast(kl1, 5u);
        let v5_1 = subgroupBroadcast(vl1, 5u);
        {
            var sv = qq0_0 * k5_0;
            sv = fma(qq0_1, k5_1, sv);
            var dp = go0_0 * v5_0;
            dp = fma(go0_1, v5_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k5_0, g0_0);
            g0_1 = fma(ds, k5_1, g0_1);
        }
        {
            var sv = qq1_0 * k5_0;
            sv = fma(qq1_1, k5_1, sv);
            var dp = go1_0 * v5_0;
            dp = fma(go1_1, v5_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k5_0, g1_0);
            g1_1 = fma(ds, k5_1, g1_1);
        }
        let k6_0 = subgroupBroadcast(kl0, 6u);
        let v6_0 = subgroupBroadcast(vl0, 6u);
        let k6_1 = subgroupBroadcast(kl1, 6u);
        let v6_1 = subgroupBroadcast(vl1, 6u);
        {
            var sv = qq0_0 * k6_0;
            sv = fma(qq0_1, k6_1, sv);
            var dp = go0_0 * v6_0;
            dp = fma(go0_1, v6_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k6_0, g0_0);
            g0_1 = fma(ds, k6_1, g0_1);
        }
        {
            var sv = qq1_0 * k6_0;
            sv = fma(qq1_1, k6_1, sv);
            var dp = go1_0 * v6_0;
            dp = fma(go1_1, v6_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k6_0, g1_0);
            g1_1 = fma(ds, k6_1, g1_1);
        }
        let k7_0 = subgroupBroadcast(kl0, 7u);
        let v7_0 = subgroupBroadcast(vl0, 7u);
        let k7_1 = subgroupBroadcast(kl1, 7u);
        let v7_1 = subgroupBroadcast(vl1, 7u);
        {
            var sv = qq0_0 * k7_0;
            sv = fma(qq0_1, k7_1, sv);
            var dp = go0_0 * v7_0;
            dp = fma(go0_1, v7_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k7_0, g0_0);
            g0_1 = fma(ds, k7_1, g0_1);
        }
        {
            var sv = qq1_0 * k7_0;
            sv = fma(qq1_1, k7_1, sv);
            var dp = go1_0 * v7_0;
            dp = fma(go1_1, v7_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k7_0, g1_0);
            g1_1 = fma(ds, k7_1, g1_1);
        }
    }
    if (lq0 < p.l) {
        out4[qi0 * 2u + 0u] = g0_0;
        out4[qi0 * 2u + 1u] = g0_1;
    }
    if (lq1 < p.l) {
        out4[qi1 * 2u + 0u] = g1_0;
        out4[qi1 * 2u + 1u] = g1_1;
    }
}

@compute @workgroup_size(8)
fn backward_kv_sg_2(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let lane = lid.x;
    let r0 = wid.x * 16u;
    let sq0 = r0 + 0u + lane;
    let sc0 = min(sq0, p.s - 1u);
    let ki0 = bh * p.s + sc0;
    let kk0_0 = k4[ki0 * 2u + 0u] * p.scale;
    let vv0_0 = v4[ki0 * 2u + 0u];
    var dk0_0 = vec4<f32>(0.0);
    var dv0_0 = vec4<f32>(0.0);
    let kk0_1 = k4[ki0 * 2u + 1u] * p.scale;
    let vv0_1 = v4[ki0 * 2u + 1u];
    var dk0_1 = vec4<f32>(0.0);
    var dv0_1 = vec4<f32>(0.0);
    let sq1 = r0 + 8u + lane;
    let sc1 = min(sq1, p.s - 1u);
    let ki1 = bh * p.s + sc1;
    let kk1_0 = k4[ki1 * 2u + 0u] * p.scale;
    let vv1_0 = v4[ki1 * 2u + 0u];
    var dk1_0 = vec4<f32>(0.0);
    var dv1_0 = vec4<f32>(0.0);
    let kk1_1 = k4[ki1 * 2u + 1u] * p.scale;
    let vv1_1 = v4[ki1 * 2u + 1u];
    var dk1_1 = vec4<f32>(0.0);
    var dv1_1 = vec4<f32>(0.0);
    var lstart = 0u;
    if (CAUSAL == 1u) { lstart = r0; }
    for (var l0 = lstart; l0 < p.l; l0 += 8u) {
        let ql = bh * p.l + min(l0 + lane, p.l - 1u);
        let lsel = b6[2u * ql];
        let ddl = b6[2u * ql + 1u];
        let ql0 = q4[ql * 2u + 0u];
        let gl0 = o4[ql * 2u + 0u];
        let ql1 = q4[ql * 2u + 1u];
        let gl1 = o4[ql * 2u + 1u];
        let lse0 = subgroupBroadcast(lsel, 0u);
        let dd0 = subgroupBroadcast(ddl, 0u);
        let q0_0 = subgroupBroadcast(ql0, 0u);
        let g0_0 = subgroupBroadcast(gl0, 0u);
        let q0_1 = subgroupBroadcast(ql1, 0u);
        let g0_1 = subgroupBroadcast(gl1, 0u);
        {
            var sv = q0_0 * kk0_0;
            sv = fma(q0_1, kk0_1, sv);
            var dp = g0_0 * vv0_0;
            dp = fma(g0_1, vv0_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (l0 + 0u >= p.l || (CAUSAL == 1u && sc0 > l0 + 0u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q0_0, dk0_0);
            dv0_0 = fma(pv, g0_0, dv0_0);
            dk0_1 = fma(ds, q0_1, dk0_1);
            dv0_1 = fma(pv, g0_1, dv0_1);
        }
        {
            var sv = q0_0 * kk1_0;
            sv = fma(q0_1, kk1_1, sv);
            var dp = g0_0 * vv1_0;
            dp = fma(g0_1, vv1_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (l0 + 0u >= p.l || (CAUSAL == 1u && sc1 > l0 + 0u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q0_0, dk1_0);
            dv1_0 = fma(pv, g0_0, dv1_0);
            dk1_1 = fma(ds, q0_1, dk1_1);
            dv1_1 = fma(pv, g0_1, dv1_1);
        }
        let lse1 = subgroupBroadcast(lsel, 1u);
        let dd1 = subgroupBroadcast(ddl, 1u);
        let q1_0 = subgroupBroadcast(ql0, 1u);
        let g1_0 = subgroupBroadcast(gl0, 1u);
        let q1_1 = subgroupBroadcast(ql1, 1u);
        let g1_1 = subgroupBroadcast(gl1, 1u);
        {
            var sv = q1_0 * kk0_0;
            sv = fma(q1_1, kk0_1, sv);
            var dp = g1_0 * vv0_0;
            dp = fma(g1_1, vv0_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (l0 + 1u >= p.l || (CAUSAL == 1u && sc0 > l0 + 1u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q1_0, dk0_0);
            dv0_0 = fma(pv, g1_0, dv0_0);
            dk0_1 = fma(ds, q1_1, dk0_1);
            dv0_1 = fma(pv, g1_1, dv0_1);
        }
        {
            var sv = q1_0 * kk1_0;
            sv = fma(q1_1, kk1_1, sv);
            var dp = g1_0 * vv1_0;
            dp = fma(g1_1, vv1_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (l0 + 1u >= p.l || (CAUSAL == 1u && sc1 > l0 + 1u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q1_0, dk1_0);
            dv1_0 = fma(pv, g1_0, dv1_0);
            dk1_1 = fma(ds, q1_1, dk1_1);
            dv1_1 = fma(pv, g1_1, dv1_1);
        }
        let lse2 = subgroupBroadcast(lsel, 2u);
        let dd2 = subgroupBroadcast(ddl, 2u);
        let q2_0 = subgroupBroadcast(ql0, 2u);
        let g2_0 = subgroupBroadcast(gl0, 2u);
        let q2_1 = subgroupBroadcast(ql1, 2u);
        let g2_1 = subgroupBroadcast(gl1, 2u);
        {
            var sv = q2_0 * kk0_0;
            sv = fma(q2_1, kk0_1, sv);
            var dp = g2_0 * vv0_0;
            dp = fma(g2_1, vv0_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse2);
            if (l0 + 2u >= p.l || (CAUSAL == 1u && sc0 > l0 + 2u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd2) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q2_0, dk0_0);
            dv0_0 = fma(pv, g2_0, dv0_0);
            dk0_1 = fma(ds, q2_1, dk0_1);
            dv0_1 = fma(pv, g2_1, dv0_1);
        }
        {
            var sv = q2_0 * kk1_0;
            sv = fma(q2_1, kk1_1, sv);
            var dp = g2_0 * vv1_0;
            dp = fma(g2_1, vv1_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse2);
            if (l0 + 2u >= p.l || (CAUSAL == 1u && sc1 > l0 + 2u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd2) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q2_0, dk1_0);
            dv1_0 = fma(pv, g2_0, dv1_0);
            dk1_1 = fma(ds, q2_1, dk1_1);
            dv1_1 = fma(pv, g2_1, dv1_1);
        }
        let lse3 = subgroupBroadcast(lsel, 3u);
        let dd3 = subgroupBroadcast(ddl, 3u);
        let q3_0 = subgroupBroadcast(ql0, 3u);
        let g3_0 = subgroupBroadcast(gl0, 3u);
        let q3_1 = subgroupBroadcast(ql1, 3u);
        let g3_1 = subgroupBroadcast(gl1, 3u);
        {
            var sv = q3_0 * kk0_0;
            sv = fma(q3_1, kk0_1, sv);
            var dp = g3_0 * vv0_0;
            dp = fma(g3_1, vv0_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse3);
            if (l0 + 3u >= p.l || (CAUSAL == 1u && sc0 > l0 + 3u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd3) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q3_0, dk0_0);
            dv0_0 = fma(pv, g3_0, dv0_0);
            dk0_1 = fma(ds, q3_1, dk0_1);
            dv0_1 = fma(pv, g3_1, dv0_1);
        }
        {
            var sv = q3_0 * kk1_0;
            sv = fma(q3_1, kk1_1, sv);
            var dp = g3_0 * vv1_0;
            dp = fma(g3_1, vv1_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse3);
            if (l0 + 3u >= p.l || (CAUSAL == 1u && sc1 > l0 + 3u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd3) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q3_0, dk1_0);
            dv1_0 = fma(pv, g3_0, dv1_0);
            dk1_1 = fma(ds, q3_1, dk1_1);
            dv1_1 = fma(pv, g3_1, dv1_1);
        }
        let lse4 = subgroupBroadcast(lsel, 4u);
        let dd4 = subgroupBroadcast(ddl, 4u);
        let q4_0 = subgroupBroadcast(ql0, 4u);
        let g4_0 = subgroupBroadcast(gl0, 4u);
        let q4_1 = subgroupBroadcast(ql1, 4u);
        let g4_1 = subgroupBroadcast(gl1, 4u);
        {
            var sv = q4_0 * kk0_0;
            sv = fma(q4_1, kk0_1, sv);
            var dp = g4_0 * vv0_0;
            dp = fma(g4_1, vv0_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse4);
            if (l0 + 4u >= p.l || (CAUSAL == 1u && sc0 > l0 + 4u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd4) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q4_0, dk0_0);
            dv0_0 = fma(pv, g4_0, dv0_0);
            dk0_1 = fma(ds, q4_1, dk0_1);
            dv0_1 = fma(pv, g4_1, dv0_1);
        }
        {
            var sv = q4_0 * kk1_0;
            sv = fma(q4_1, kk1_1, sv);
            var dp = g4_0 * vv1_0;
            dp = fma(g4_1, vv1_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse4);
            if (l0 + 4u >= p.l || (CAUSAL == 1u && sc1 > l0 + 4u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd4) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q4_0, dk1_0);
            dv1_0 = fma(pv, g4_0, dv1_0);
            dk1_1 = fma(ds, q4_1, dk1_1);
            dv1_1 = fma(pv, g4_1, dv1_1);
        }
        let lse5 = subgroupBroadcast(lsel, 5u);
        let dd5 = subgroupBroadcast(ddl, 5u);
        let q5_0 = subgroupBroadcast(ql0, 5u);
        let g5_0 = subgroupBroadcast(gl0, 5u);
        let q5_1 = subgroupBroadcast(ql1, 5u);
        let g5_1 = subgroupBroadcast(gl1, 5u);
        {
            var sv = q5_0 * kk0_0;
            sv = fma(q5_1, kk0_1, sv);
            var dp = g5_0 * vv0_0;
            dp = fma(g5_1, vv0_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse5);
            if (l0 + 5u >= p.l || (CAUSAL == 1u && sc0 > l0 + 5u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd5) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q5_0, dk0_0);
            dv0_0 = fma(pv, g5_0, dv0_0);
            dk0_1 = fma(ds, q5_1, dk0_1);
            dv0_1 = fma(pv, g5_1, dv0_1);
        }
        {
            var sv = q5_0 * kk1_0;
            sv = fma(q5_1, kk1_1, sv);
            var dp = g5_0 * vv1_0;
            dp = fma(g5_1, vv1_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse5);
            if (l0 + 5u >= p.l || (CAUSAL == 1u && sc1 > l0 + 5u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd5) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q5_0, dk1_0);
            dv1_0 = fma(pv, g5_0, dv1_0);
            dk1_1 = fma(ds, q5_1, dk1_1);
            dv1_1 = fma(pv, g5_1, dv1_1);
        }
        let lse6 = subgroupBroadcast(lsel, 6u);
        let dd6 = subgroupBroadcast(ddl, 6u);
        let q6_0 = subgroupBroadcast(ql0, 6u);
        let g6_0 = subgroupBroadcast(gl0, 6u);
        let q6_1 = subgroupBroadcast(ql1, 6u);
        let g6_1 = subgroupBroadcast(gl1, 6u);
        {
            var sv = q6_0 * kk0_0;
            sv = fma(q6_1, kk0_1, sv);
            var dp = g6_0 * vv0_0;
            dp = fma(g6_1, vv0_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse6);
            if (l0 + 6u >= p.l || (CAUSAL == 1u && sc0 > l0 + 6u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd6) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q6_0, dk0_0);
            dv0_0 = fma(pv, g6_0, dv0_0);
            dk0_1 = fma(ds, q6_1, dk0_1);
            dv0_1 = fma(pv, g6_1, dv0_1);
        }
        {
            var sv = q6_0 * kk1_0;
            sv = fma(q6_1, kk1_1, sv);
            var dp = g6_0 * vv1_0;
            dp = fma(g6_1, vv1_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse6);
            if (l0 + 6u >= p.l || (CAUSAL == 1u && sc1 > l0 + 6u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd6) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q6_0, dk1_0);
            dv1_0 = fma(pv, g6_0, dv1_0);
            dk1_1 = fma(ds, q6_1, dk1_1);
            dv1_1 = fma(pv, g6_1, dv1_1);
        }
        let lse7 = subgroupBroadcast(lsel, 7u);
        let dd7 = subgroupBroadcast(ddl, 7u);
        let q7_0 = subgroupBroadcast(ql0, 7u);
        let g7_0 = subgroupBroadcast(gl0, 7u);
        let q7_1 = subgroupBroadcast(ql1, 7u);
        let g7_1 = subgroupBroadcast(gl1, 7u);
        {
            var sv = q7_0 * kk0_0;
            sv = fma(q7_1, kk0_1, sv);
            var dp = g7_0 * vv0_0;
            dp = fma(g7_1, vv0_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse7);
            if (l0 + 7u >= p.l || (CAUSAL == 1u && sc0 > l0 + 7u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd7) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q7_0, dk0_0);
            dv0_0 = fma(pv, g7_0, dv0_0);
            dk0_1 = fma(ds, q7_1, dk0_1);
            dv0_1 = fma(pv, g7_1, dv0_1);
        }
        {
            var sv = q7_0 * kk1_0;
            sv = fma(q7_1, kk1_1, sv);
            var dp = g7_0 * vv1_0;
            dp = fma(g7_1, vv1_1, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse7);
            if (l0 + 7u >= p.l || (CAUSAL == 1u && sc1 > l0 + 7u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd7) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q7_0, dk1_0);
            dv1_0 = fma(pv, g7_0, dv1_0);
            dk1_1 = fma(ds, q7_1, dk1_1);
            dv1_1 = fma(pv, g7_1, dv1_1);
        }
    }
    let vo = p.b * p.h * p.s * 2u;
    if (sq0 < p.s) {
        out4[ki0 * 2u + 0u] = dk0_0;
        out4[vo + ki0 * 2u + 0u] = dv0_0;
        out4[ki0 * 2u + 1u] = dk0_1;
        out4[vo + ki0 * 2u + 1u] = dv0_1;
    }
    if (sq1 < p.s) {
        out4[ki1 * 2u + 0u] = dk1_0;
        out4[vo + ki1 * 2u + 0u] = dv1_0;
        out4[ki1 * 2u + 1u] = dk1_1;
        out4[vo + ki1 * 2u + 1u] = dv1_1;
    }
}

@compute @workgroup_size(8)
fn forward_sg_4(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let lane = lid.x;
    let r0 = wid.x * 32u;
    let lq0 = r0 + 0u + lane;
    let lc0 = min(lq0, p.l - 1u);
    let qb0 = (bh * p.l + lc0) * 4u;
    let qq0_0 = q4[qb0 + 0u] * p.scale;
    var a0_0 = vec4<f32>(0.0);
    let qq0_1 = q4[qb0 + 1u] * p.scale;
    var a0_1 = vec4<f32>(0.0);
    let qq0_2 = q4[qb0 + 2u] * p.scale;
    var a0_2 = vec4<f32>(0.0);
    let qq0_3 = q4[qb0 + 3u] * p.scale;
    var a0_3 = vec4<f32>(0.0);
    var m0 = NEG_INF;
    var sum0 = 0.0;
    let lq1 = r0 + 8u + lane;
    let lc1 = min(lq1, p.l - 1u);
    let qb1 = (bh * p.l + lc1) * 4u;
    let qq1_0 = q4[qb1 + 0u] * p.scale;
    var a1_0 = vec4<f32>(0.0);
    let qq1_1 = q4[qb1 + 1u] * p.scale;
    var a1_1 = vec4<f32>(0.0);
    let qq1_2 = q4[qb1 + 2u] * p.scale;
    var a1_2 = vec4<f32>(0.0);
    let qq1_3 = q4[qb1 + 3u] * p.scale;
    var a1_3 = vec4<f32>(0.0);
    var m1 = NEG_INF;
    var sum1 = 0.0;
    let lq2 = r0 + 16u + lane;
    let lc2 = min(lq2, p.l - 1u);
    let qb2 = (bh * p.l + lc2) * 4u;
    let qq2_0 = q4[qb2 + 0u] * p.scale;
    var a2_0 = vec4<f32>(0.0);
    let qq2_1 = q4[qb2 + 1u] * p.scale;
    var a2_1 = vec4<f32>(0.0);
    let qq2_2 = q4[qb2 + 2u] * p.scale;
    var a2_2 = vec4<f32>(0.0);
    let qq2_3 = q4[qb2 + 3u] * p.scale;
    var a2_3 = vec4<f32>(0.0);
    var m2 = NEG_INF;
    var sum2 = 0.0;
    let lq3 = r0 + 24u + lane;
    let lc3 = min(lq3, p.l - 1u);
    let qb3 = (bh * p.l + lc3) * 4u;
    let qq3_0 = q4[qb3 + 0u] * p.scale;
    var a3_0 = vec4<f32>(0.0);
    let qq3_1 = q4[qb3 + 1u] * p.scale;
    var a3_1 = vec4<f32>(0.0);
    let qq3_2 = q4[qb3 + 2u] * p.scale;
    var a3_2 = vec4<f32>(0.0);
    let qq3_3 = q4[qb3 + 3u] * p.scale;
    var a3_3 = vec4<f32>(0.0);
    var m3 = NEG_INF;
    var sum3 = 0.0;
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, r0 + 32u); }
    var s0_0 = 0.0; var s0_1 = 0.0; var s0_2 = 0.0; var s0_3 = 0.0; var s0_4 = 0.0; var s0_5 = 0.0; var s0_6 = 0.0; var s0_7 = 0.0; var s1_0 = 0.0; var s1_1 = 0.0; var s1_2 = 0.0; var s1_3 = 0.0; var s1_4 = 0.0; var s1_5 = 0.0; var s1_6 = 0.0; var s1_7 = 0.0; var s2_0 = 0.0; var s2_1 = 0.0; var s2_2 = 0.0; var s2_3 = 0.0; var s2_4 = 0.0; var s2_5 = 0.0; var s2_6 = 0.0; var s2_7 = 0.0; var s3_0 = 0.0; var s3_1 = 0.0; var s3_2 = 0.0; var s3_3 = 0.0; var s3_4 = 0.0; var s3_5 = 0.0; var s3_6 = 0.0; var s3_7 = 0.0;
    for (var s0 = 0u; s0 < send; s0 += 8u) {
        let kb = (bh * p.s + min(s0 + lane, p.s - 1u)) * 4u;
        let kl0 = k4[kb + 0u];
        let vl0 = v4[kb + 0u];
        let kl1 = k4[kb + 1u];
        let vl1 = v4[kb + 1u];
        let kl2 = k4[kb + 2u];
        let vl2 = v4[kb + 2u];
        let kl3 = k4[kb + 3u];
        let vl3 = v4[kb + 3u];
        let k0_0 = subgroupBroadcast(kl0, 0u);
        let k0_1 = subgroupBroadcast(kl1, 0u);
        let k0_2 = subgroupBroadcast(kl2, 0u);
        let k0_3 = subgroupBroadcast(kl3, 0u);
        {
            var dv = qq0_0 * k0_0;
            dv = fma(qq0_1, k0_1, dv);
            dv = fma(qq0_2, k0_2, dv);
            dv = fma(qq0_3, k0_3, dv);
            s0_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc0)) { s0_0 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k0_0;
            dv = fma(qq1_1, k0_1, dv);
            dv = fma(qq1_2, k0_2, dv);
            dv = fma(qq1_3, k0_3, dv);
            s1_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc1)) { s1_0 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k0_0;
            dv = fma(qq2_1, k0_1, dv);
            dv = fma(qq2_2, k0_2, dv);
            dv = fma(qq2_3, k0_3, dv);
            s2_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc2)) { s2_0 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k0_0;
            dv = fma(qq3_1, k0_1, dv);
            dv = fma(qq3_2, k0_2, dv);
            dv = fma(qq3_3, k0_3, dv);
            s3_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc3)) { s3_0 = NEG_INF; }
        }
        let k1_0 = subgroupBroadcast(kl0, 1u);
        let k1_1 = subgroupBroadcast(kl1, 1u);
        let k1_2 = subgroupBroadcast(kl2, 1u);
        let k1_3 = subgroupBroadcast(kl3, 1u);
        {
            var dv = qq0_0 * k1_0;
            dv = fma(qq0_1, k1_1, dv);
            dv = fma(qq0_2, k1_2, dv);
            dv = fma(qq0_3, k1_3, dv);
            s0_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc0)) { s0_1 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k1_0;
            dv = fma(qq1_1, k1_1, dv);
            dv = fma(qq1_2, k1_2, dv);
            dv = fma(qq1_3, k1_3, dv);
            s1_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc1)) { s1_1 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k1_0;
            dv = fma(qq2_1, k1_1, dv);
            dv = fma(qq2_2, k1_2, dv);
            dv = fma(qq2_3, k1_3, dv);
            s2_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc2)) { s2_1 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k1_0;
            dv = fma(qq3_1, k1_1, dv);
            dv = fma(qq3_2, k1_2, dv);
            dv = fma(qq3_3, k1_3, dv);
            s3_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc3)) { s3_1 = NEG_INF; }
        }
        let k2_0 = subgroupBroadcast(kl0, 2u);
        let k2_1 = subgroupBroadcast(kl1, 2u);
        let k2_2 = subgroupBroadcast(kl2, 2u);
        let k2_3 = subgroupBroadcast(kl3, 2u);
        {
            var dv = qq0_0 * k2_0;
            dv = fma(qq0_1, k2_1, dv);
            dv = fma(qq0_2, k2_2, dv);
            dv = fma(qq0_3, k2_3, dv);
            s0_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc0)) { s0_2 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k2_0;
            dv = fma(qq1_1, k2_1, dv);
            dv = fma(qq1_2, k2_2, dv);
            dv = fma(qq1_3, k2_3, dv);
            s1_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc1)) { s1_2 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k2_0;
            dv = fma(qq2_1, k2_1, dv);
            dv = fma(qq2_2, k2_2, dv);
            dv = fma(qq2_3, k2_3, dv);
            s2_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc2)) { s2_2 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k2_0;
            dv = fma(qq3_1, k2_1, dv);
            dv = fma(qq3_2, k2_2, dv);
            dv = fma(qq3_3, k2_3, dv);
            s3_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc3)) { s3_2 = NEG_INF; }
        }
        let k3_0 = subgroupBroadcast(kl0, 3u);
        let k3_1 = subgroupBroadcast(kl1, 3u);
        let k3_2 = subgroupBroadcast(kl2, 3u);
        let k3_3 = subgroupBroadcast(kl3, 3u);
        {
            var dv = qq0_0 * k3_0;
            dv = fma(qq0_1, k3_1, dv);
            dv = fma(qq0_2, k3_2, dv);
            dv = fma(qq0_3, k3_3, dv);
            s0_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc0)) { s0_3 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k3_0;
            dv = fma(qq1_1, k3_1, dv);
            dv = fma(qq1_2, k3_2, dv);
            dv = fma(qq1_3, k3_3, dv);
            s1_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc1)) { s1_3 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k3_0;
            dv = fma(qq2_1, k3_1, dv);
            dv = fma(qq2_2, k3_2, dv);
            dv = fma(qq2_3, k3_3, dv);
            s2_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc2)) { s2_3 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k3_0;
            dv = fma(qq3_1, k3_1, dv);
            dv = fma(qq3_2, k3_2, dv);
            dv = fma(qq3_3, k3_3, dv);
            s3_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc3)) { s3_3 = NEG_INF; }
        }
        let k4_0 = subgroupBroadcast(kl0, 4u);
        let k4_1 = subgroupBroadcast(kl1, 4u);
        let k4_2 = subgroupBroadcast(kl2, 4u);
        let k4_3 = subgroupBroadcast(kl3, 4u);
        {
            var dv = qq0_0 * k4_0;
            dv = fma(qq0_1, k4_1, dv);
            dv = fma(qq0_2, k4_2, dv);
            dv = fma(qq0_3, k4_3, dv);
            s0_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc0)) { s0_4 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k4_0;
            dv = fma(qq1_1, k4_1, dv);
            dv = fma(qq1_2, k4_2, dv);
            dv = fma(qq1_3, k4_3, dv);
            s1_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc1)) { s1_4 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k4_0;
            dv = fma(qq2_1, k4_1, dv);
            dv = fma(qq2_2, k4_2, dv);
            dv = fma(qq2_3, k4_3, dv);
            s2_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc2)) { s2_4 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k4_0;
            dv = fma(qq3_1, k4_1, dv);
            dv = fma(qq3_2, k4_2, dv);
            dv = fma(qq3_3, k4_3, dv);
            s3_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc3)) { s3_4 = NEG_INF; }
        }
        let k5_0 = subgroupBroadcast(kl0, 5u);
        let k5_1 = subgroupBroadcast(kl1, 5u);
        let k5_2 = subgroupBroadcast(kl2, 5u);
        let k5_3 = subgroupBroadcast(kl3, 5u);
        {
            var dv = qq0_0 * k5_0;
            dv = fma(qq0_1, k5_1, dv);
            dv = fma(qq0_2, k5_2, dv);
            dv = fma(qq0_3, k5_3, dv);
            s0_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc0)) { s0_5 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k5_0;
            dv = fma(qq1_1, k5_1, dv);
            dv = fma(qq1_2, k5_2, dv);
            dv = fma(qq1_3, k5_3, dv);
            s1_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc1)) { s1_5 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k5_0;
            dv = fma(qq2_1, k5_1, dv);
            dv = fma(qq2_2, k5_2, dv);
            dv = fma(qq2_3, k5_3, dv);
            s2_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc2)) { s2_5 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k5_0;
            dv = fma(qq3_1, k5_1, dv);
            dv = fma(qq3_2, k5_2, dv);
            dv = fma(qq3_3, k5_3, dv);
            s3_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc3)) { s3_5 = NEG_INF; }
        }
        let k6_0 = subgroupBroadcast(kl0, 6u);
        let k6_1 = subgroupBroadcast(kl1, 6u);
        let k6_2 = subgroupBroadcast(kl2, 6u);
        let k6_3 = subgroupBroadcast(kl3, 6u);
        {
            var dv = qq0_0 * k6_0;
            dv = fma(qq0_1, k6_1, dv);
            dv = fma(qq0_2, k6_2, dv);
            dv = fma(qq0_3, k6_3, dv);
            s0_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc0)) { s0_6 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k6_0;
            dv = fma(qq1_1, k6_1, dv);
            dv = fma(qq1_2, k6_2, dv);
            dv = fma(qq1_3, k6_3, dv);
            s1_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc1)) { s1_6 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k6_0;
            dv = fma(qq2_1, k6_1, dv);
            dv = fma(qq2_2, k6_2, dv);
            dv = fma(qq2_3, k6_3, dv);
            s2_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc2)) { s2_6 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k6_0;
            dv = fma(qq3_1, k6_1, dv);
            dv = fma(qq3_2, k6_2, dv);
            dv = fma(qq3_3, k6_3, dv);
            s3_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc3)) { s3_6 = NEG_INF; }
        }
        let k7_0 = subgroupBroadcast(kl0, 7u);
        let k7_1 = subgroupBroadcast(kl1, 7u);
        let k7_2 = subgroupBroadcast(kl2, 7u);
        let k7_3 = subgroupBroadcast(kl3, 7u);
        {
            var dv = qq0_0 * k7_0;
            dv = fma(qq0_1, k7_1, dv);
            dv = fma(qq0_2, k7_2, dv);
            dv = fma(qq0_3, k7_3, dv);
            s0_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc0)) { s0_7 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k7_0;
            dv = fma(qq1_1, k7_1, dv);
            dv = fma(qq1_2, k7_2, dv);
            dv = fma(qq1_3, k7_3, dv);
            s1_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc1)) { s1_7 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k7_0;
            dv = fma(qq2_1, k7_1, dv);
            dv = fma(qq2_2, k7_2, dv);
            dv = fma(qq2_3, k7_3, dv);
            s2_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc2)) { s2_7 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k7_0;
            dv = fma(qq3_1, k7_1, dv);
            dv = fma(qq3_2, k7_2, dv);
            dv = fma(qq3_3, k7_3, dv);
            s3_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc3)) { s3_7 = NEG_INF; }
        }
        let mb0 = max(m0, max(max(max(max(max(max(max(s0_0, s0_1), s0_2), s0_3), s0_4), s0_5), s0_6), s0_7));
        let corr0 = exp(m0 - mb0);
        let w0_0 = exp(s0_0 - mb0);
        let w0_1 = exp(s0_1 - mb0);
        let w0_2 = exp(s0_2 - mb0);
        let w0_3 = exp(s0_3 - mb0);
        let w0_4 = exp(s0_4 - mb0);
        let w0_5 = exp(s0_5 - mb0);
        let w0_6 = exp(s0_6 - mb0);
        let w0_7 = exp(s0_7 - mb0);
        sum0 = sum0 * corr0 + w0_0 + w0_1 + w0_2 + w0_3 + w0_4 + w0_5 + w0_6 + w0_7;
        m0 = mb0;
        a0_0 = a0_0 * corr0;
        a0_1 = a0_1 * corr0;
        a0_2 = a0_2 * corr0;
        a0_3 = a0_3 * corr0;
        let mb1 = max(m1, max(max(max(max(max(max(max(s1_0, s1_1), s1_2), s1_3), s1_4), s1_5), s1_6), s1_7));
        let corr1 = exp(m1 - mb1);
        let w1_0 = exp(s1_0 - mb1);
        let w1_1 = exp(s1_1 - mb1);
        let w1_2 = exp(s1_2 - mb1);
        let w1_3 = exp(s1_3 - mb1);
        let w1_4 = exp(s1_4 - mb1);
        let w1_5 = exp(s1_5 - mb1);
        let w1_6 = exp(s1_6 - mb1);
        let w1_7 = exp(s1_7 - mb1);
        sum1 = sum1 * corr1 + w1_0 + w1_1 + w1_2 + w1_3 + w1_4 + w1_5 + w1_6 + w1_7;
        m1 = mb1;
        a1_0 = a1_0 * corr1;
        a1_1 = a1_1 * corr1;
        a1_2 = a1_2 * corr1;
        a1_3 = a1_3 * corr1;
        let mb2 = max(m2, max(max(max(max(max(max(max(s2_0, s2_1), s2_2), s2_3), s2_4), s2_5), s2_6), s2_7));
        let corr2 = exp(m2 - mb2);
        let w2_0 = exp(s2_0 - mb2);
        let w2_1 = exp(s2_1 - mb2);
        let w2_2 = exp(s2_2 - mb2);
        let w2_3 = exp(s2_3 - mb2);
        let w2_4 = exp(s2_4 - mb2);
        let w2_5 = exp(s2_5 - mb2);
        let w2_6 = exp(s2_6 - mb2);
        let w2_7 = exp(s2_7 - mb2);
        sum2 = sum2 * corr2 + w2_0 + w2_1 + w2_2 + w2_3 + w2_4 + w2_5 + w2_6 + w2_7;
        m2 = mb2;
        a2_0 = a2_0 * corr2;
        a2_1 = a2_1 * corr2;
        a2_2 = a2_2 * corr2;
        a2_3 = a2_3 * corr2;
        let mb3 = max(m3, max(max(max(max(max(max(max(s3_0, s3_1), s3_2), s3_3), s3_4), s3_5), s3_6), s3_7));
        let corr3 = exp(m3 - mb3);
        let w3_0 = exp(s3_0 - mb3);
        let w3_1 = exp(s3_1 - mb3);
        let w3_2 = exp(s3_2 - mb3);
        let w3_3 = exp(s3_3 - mb3);
        let w3_4 = exp(s3_4 - mb3);
        let w3_5 = exp(s3_5 - mb3);
        let w3_6 = exp(s3_6 - mb3);
        let w3_7 = exp(s3_7 - mb3);
        sum3 = sum3 * corr3 + w3_0 + w3_1 + w3_2 + w3_3 + w3_4 + w3_5 + w3_6 + w3_7;
        m3 = mb3;
        a3_0 = a3_0 * corr3;
        a3_1 = a3_1 * corr3;
        a3_2 = a3_2 * corr3;
        a3_3 = a3_3 * corr3;
        let v0_0 = subgroupBroadcast(vl0, 0u);
        let v0_1 = subgroupBroadcast(vl1, 0u);
        let v0_2 = subgroupBroadcast(vl2, 0u);
        let v0_3 = subgroupBroadcast(vl3, 0u);
        let ww0_0 = vec4<f32>(w0_0);
        a0_0 = fma(ww0_0, v0_0, a0_0);
        a0_1 = fma(ww0_0, v0_1, a0_1);
        a0_2 = fma(ww0_0, v0_2, a0_2);
        a0_3 = fma(ww0_0, v0_3, a0_3);
        let ww1_0 = vec4<f32>(w1_0);
        a1_0 = fma(ww1_0, v0_0, a1_0);
        a1_1 = fma(ww1_0, v0_1, a1_1);
        a1_2 = fma(ww1_0, v0_2, a1_2);
        a1_3 = fma(ww1_0, v0_3, a1_3);
        let ww2_0 = vec4<f32>(w2_0);
        a2_0 = fma(ww2_0, v0_0, a2_0);
        a2_1 = fma(ww2_0, v0_1, a2_1);
        a2_2 = fma(ww2_0, v0_2, a2_2);
        a2_3 = fma(ww2_0, v0_3, a2_3);
        let ww3_0 = vec4<f32>(w3_0);
        a3_0 = fma(ww3_0, v0_0, a3_0);
        a3_1 = fma(ww3_0, v0_1, a3_1);
        a3_2 = fma(ww3_0, v0_2, a3_2);
        a3_3 = fma(ww3_0, v0_3, a3_3);
        let v1_0 = subgroupBroadcast(vl0, 1u);
        let v1_1 = subgroupBroadcast(vl1, 1u);
        let v1_2 = subgroupBroadcast(vl2, 1u);
        let v1_3 = subgroupBroadcast(vl3, 1u);
        let ww0_1 = vec4<f32>(w0_1);
        a0_0 = fma(ww0_1, v1_0, a0_0);
        a0_1 = fma(ww0_1, v1_1, a0_1);
        a0_2 = fma(ww0_1, v1_2, a0_2);
        a0_3 = fma(ww0_1, v1_3, a0_3);
        let ww1_1 = vec4<f32>(w1_1);
        a1_0 = fma(ww1_1, v1_0, a1_0);
        a1_1 = fma(ww1_1, v1_1, a1_1);
        a1_2 = fma(ww1_1, v1_2, a1_2);
        a1_3 = fma(ww1_1, v1_3, a1_3);
        let ww2_1 = vec4<f32>(w2_1);
        a2_0 = fma(ww2_1, v1_0, a2_0);
        a2_1 = fma(ww2_1, v1_1, a2_1);
        a2_2 = fma(ww2_1, v1_2, a2_2);
        a2_3 = fma(ww2_1, v1_3, a2_3);
        let ww3_1 = vec4<f32>(w3_1);
        a3_0 = fma(ww3_1, v1_0, a3_0);
        a3_1 = fma(ww3_1, v1_1, a3_1);
        a3_2 = fma(ww3_1, v1_2, a3_2);
        a3_3 = fma(ww3_1, v1_3, a3_3);
        let v2_0 = subgroupBroadcast(vl0, 2u);
        let v2_1 = subgroupBroadcast(vl1, 2u);
        let v2_2 = subgroupBroadcast(vl2, 2u);
        let v2_3 = subgroupBroadcast(vl3, 2u);
        let ww0_2 = vec4<f32>(w0_2);
        a0_0 = fma(ww0_2, v2_0, a0_0);
        a0_1 = fma(ww0_2, v2_1, a0_1);
        a0_2 = fma(ww0_2, v2_2, a0_2);
        a0_3 = fma(ww0_2, v2_3, a0_3);
        let ww1_2 = vec4<f32>(w1_2);
        a1_0 = fma(ww1_2, v2_0, a1_0);
        a1_1 = fma(ww1_2, v2_1, a1_1);
        a1_2 = fma(ww1_2, v2_2, a1_2);
        a1_3 = fma(ww1_2, v2_3, a1_3);
        let ww2_2 = vec4<f32>(w2_2);
        a2_0 = fma(ww2_2, v2_0, a2_0);
        a2_1 = fma(ww2_2, v2_1, a2_1);
        a2_2 = fma(ww2_2, v2_2, a2_2);
        a2_3 = fma(ww2_2, v2_3, a2_3);
        let ww3_2 = vec4<f32>(w3_2);
        a3_0 = fma(ww3_2, v2_0, a3_0);
        a3_1 = fma(ww3_2, v2_1, a3_1);
        a3_2 = fma(ww3_2, v2_2, a3_2);
        a3_3 = fma(ww3_2, v2_3, a3_3);
        let v3_0 = subgroupBroadcast(vl0, 3u);
        let v3_1 = subgroupBroadcast(vl1, 3u);
        let v3_2 = subgroupBroadcast(vl2, 3u);
        let v3_3 = subgroupBroadcast(vl3, 3u);
        let ww0_3 = vec4<f32>(w0_3);
        a0_0 = fma(ww0_3, v3_0, a0_0);
        a0_1 = fma(ww0_3, v3_1, a0_1);
        a0_2 = fma(ww0_3, v3_2, a0_2);
        a0_3 = fma(ww0_3, v3_3, a0_3);
        let ww1_3 = vec4<f32>(w1_3);
        a1_0 = fma(ww1_3, v3_0, a1_0);
        a1_1 = fma(ww1_3, v3_1, a1_1);
        a1_2 = fma(ww1_3, v3_2, a1_2);
        a1_3 = fma(ww1_3, v3_3, a1_3);
        let ww2_3 = vec4<f32>(w2_3);
        a2_0 = fma(ww2_3, v3_0, a2_0);
        a2_1 = fma(ww2_3, v3_1, a2_1);
        a2_2 = fma(ww2_3, v3_2, a2_2);
        a2_3 = fma(ww2_3, v3_3, a2_3);
        let ww3_3 = vec4<f32>(w3_3);
        a3_0 = fma(ww3_3, v3_0, a3_0);
        a3_1 = fma(ww3_3, v3_1, a3_1);
        a3_2 = fma(ww3_3, v3_2, a3_2);
        a3_3 = fma(ww3_3, v3_3, a3_3);
        let v4_0 = subgroupBroadcast(vl0, 4u);
        let v4_1 = subgroupBroadcast(vl1, 4u);
        let v4_2 = subgroupBroadcast(vl2, 4u);
        let v4_3 = subgroupBroadcast(vl3, 4u);
        let ww0_4 = vec4<f32>(w0_4);
        a0_0 = fma(ww0_4, v4_0, a0_0);
        a0_1 = fma(ww0_4, v4_1, a0_1);
        a0_2 = fma(ww0_4, v4_2, a0_2);
        a0_3 = fma(ww0_4, v4_3, a0_3);
        let ww1_4 = vec4<f32>(w1_4);
        a1_0 = fma(ww1_4, v4_0, a1_0);
        a1_1 = fma(ww1_4, v4_1, a1_1);
        a1_2 = fma(ww1_4, v4_2, a1_2);
        a1_3 = fma(ww1_4, v4_3, a1_3);
        let ww2_4 = vec4<f32>(w2_4);
        a2_0 = fma(ww2_4, v4_0, a2_0);
        a2_1 = fma(ww2_4, v4_1, a2_1);
        a2_2 = fma(ww2_4, v4_2, a2_2);
        a2_3 = fma(ww2_4, v4_3, a2_3);
        let ww3_4 = vec4<f32>(w3_4);
        a3_0 = fma(ww3_4, v4_0, a3_0);
        a3_1 = fma(ww3_4, v4_1, a3_1);
        a3_2 = fma(ww3_4, v4_2, a3_2);
        a3_3 = fma(ww3_4, v4_3, a3_3);
        let v5_0 = subgroupBroadcast(vl0, 5u);
        let v5_1 = subgroupBroadcast(vl1, 5u);
        let v5_2 = subgroupBroadcast(vl2, 5u);
        let v5_3 = subgroupBroadcast(vl3, 5u);
        let ww0_5 = vec4<f32>(w0_5);
        a0_0 = fma(ww0_5, v5_0, a0_0);
        a0_1 = fma(ww0_5, v5_1, a0_1);
        a0_2 = fma(ww0_5, v5_2, a0_2);
        a0_3 = fma(ww0_5, v5_3, a0_3);
        let ww1_5 = vec4<f32>(w1_5);
        a1_0 = fma(ww1_5, v5_0, a1_0);
        a1_1 = fma(ww1_5, v5_1, a1_1);
        a1_2 = fma(ww1_5, v5_2, a1_2);
        a1_3 = fma(ww1_5, v5_3, a1_3);
        let ww2_5 = vec4<f32>(w2_5);
        a2_0 = fma(ww2_5, v5_0, a2_0);
        a2_1 = fma(ww2_5, v5_1, a2_1);
        a2_2 = fma(ww2_5, v5_2, a2_2);
        a2_3 = fma(ww2_5, v5_3, a2_3);
        let ww3_5 = vec4<f32>(w3_5);
        a3_0 = fma(ww3_5, v5_0, a3_0);
        a3_1 = fma(ww3_5, v5_1, a3_1);
        a3_2 = fma(ww3_5, v5_2, a3_2);
        a3_3 = fma(ww3_5, v5_3, a3_3);
        let v6_0 = subgroupBroadcast(vl0, 6u);
        let v6_1 = subgroupBroadcast(vl1, 6u);
        let v6_2 = subgroupBroadcast(vl2, 6u);
        let v6_3 = subgroupBroadcast(vl3, 6u);
        let ww0_6 = vec4<f32>(w0_6);
        a0_0 = fma(ww0_6, v6_0, a0_0);
        a0_1 = fma(ww0_6, v6_1, a0_1);
        a0_2 = fma(ww0_6, v6_2, a0_2);
        a0_3 = fma(ww0_6, v6_3, a0_3);
        let ww1_6 = vec4<f32>(w1_6);
        a1_0 = fma(ww1_6, v6_0, a1_0);
        a1_1 = fma(ww1_6, v6_1, a1_1);
        a1_2 = fma(ww1_6, v6_2, a1_2);
        a1_3 = fma(ww1_6, v6_3, a1_3);
        let ww2_6 = vec4<f32>(w2_6);
        a2_0 = fma(ww2_6, v6_0, a2_0);
        a2_1 = fma(ww2_6, v6_1, a2_1);
        a2_2 = fma(ww2_6, v6_2, a2_2);
        a2_3 = fma(ww2_6, v6_3, a2_3);
        let ww3_6 = vec4<f32>(w3_6);
        a3_0 = fma(ww3_6, v6_0, a3_0);
        a3_1 = fma(ww3_6, v6_1, a3_1);
        a3_2 = fma(ww3_6, v6_2, a3_2);
        a3_3 = fma(ww3_6, v6_3, a3_3);
        let v7_0 = subgroupBroadcast(vl0, 7u);
        let v7_1 = subgroupBroadcast(vl1, 7u);
        let v7_2 = subgroupBroadcast(vl2, 7u);
        let v7_3 = subgroupBroadcast(vl3, 7u);
        let ww0_7 = vec4<f32>(w0_7);
        a0_0 = fma(ww0_7, v7_0, a0_0);
        a0_1 = fma(ww0_7, v7_1, a0_1);
        a0_2 = fma(ww0_7, v7_2, a0_2);
        a0_3 = fma(ww0_7, v7_3, a0_3);
        let ww1_7 = vec4<f32>(w1_7);
        a1_0 = fma(ww1_7, v7_0, a1_0);
        a1_1 = fma(ww1_7, v7_1, a1_1);
        a1_2 = fma(ww1_7, v7_2, a1_2);
        a1_3 = fma(ww1_7, v7_3, a1_3);
        let ww2_7 = vec4<f32>(w2_7);
        a2_0 = fma(ww2_7, v7_0, a2_0);
        a2_1 = fma(ww2_7, v7_1, a2_1);
        a2_2 = fma(ww2_7, v7_2, a2_2);
        a2_3 = fma(ww2_7, v7_3, a2_3);
        let ww3_7 = vec4<f32>(w3_7);
        a3_0 = fma(ww3_7, v7_0, a3_0);
        a3_1 = fma(ww3_7, v7_1, a3_1);
        a3_2 = fma(ww3_7, v7_2, a3_2);
        a3_3 = fma(ww3_7, v7_3, a3_3);
    }
    if (lq0 < p.l) {
        let inv = 1.0 / sum0;
        o4[qb0 + 0u] = a0_0 * inv;
        o4[qb0 + 1u] = a0_1 * inv;
        o4[qb0 + 2u] = a0_2 * inv;
        o4[qb0 + 3u] = a0_3 * inv;
    }
    if (lq1 < p.l) {
        let inv = 1.0 / sum1;
        o4[qb1 + 0u] = a1_0 * inv;
        o4[qb1 + 1u] = a1_1 * inv;
        o4[qb1 + 2u] = a1_2 * inv;
        o4[qb1 + 3u] = a1_3 * inv;
    }
    if (lq2 < p.l) {
        let inv = 1.0 / sum2;
        o4[qb2 + 0u] = a2_0 * inv;
        o4[qb2 + 1u] = a2_1 * inv;
        o4[qb2 + 2u] = a2_2 * inv;
        o4[qb2 + 3u] = a2_3 * inv;
    }
    if (lq3 < p.l) {
        let inv = 1.0 / sum3;
        o4[qb3 + 0u] = a3_0 * inv;
        o4[qb3 + 1u] = a3_1 * inv;
        o4[qb3 + 2u] = a3_2 * inv;
        o4[qb3 + 3u] = a3_3 * inv;
    }
}

@compute @workgroup_size(8)
fn forward_sg_f16_4(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let lane = lid.x;
    let r0 = wid.x * 32u;
    let lq0 = r0 + 0u + lane;
    let lc0 = min(lq0, p.l - 1u);
    let qb0 = (bh * p.l + lc0) * 4u;
    let qq0_0 = unpack4(qh[qb0 + 0u]) * p.scale;
    var a0_0 = vec4<f32>(0.0);
    let qq0_1 = unpack4(qh[qb0 + 1u]) * p.scale;
    var a0_1 = vec4<f32>(0.0);
    let qq0_2 = unpack4(qh[qb0 + 2u]) * p.scale;
    var a0_2 = vec4<f32>(0.0);
    let qq0_3 = unpack4(qh[qb0 + 3u]) * p.scale;
    var a0_3 = vec4<f32>(0.0);
    var m0 = NEG_INF;
    var sum0 = 0.0;
    let lq1 = r0 + 8u + lane;
    let lc1 = min(lq1, p.l - 1u);
    let qb1 = (bh * p.l + lc1) * 4u;
    let qq1_0 = unpack4(qh[qb1 + 0u]) * p.scale;
    var a1_0 = vec4<f32>(0.0);
    let qq1_1 = unpack4(qh[qb1 + 1u]) * p.scale;
    var a1_1 = vec4<f32>(0.0);
    let qq1_2 = unpack4(qh[qb1 + 2u]) * p.scale;
    var a1_2 = vec4<f32>(0.0);
    let qq1_3 = unpack4(qh[qb1 + 3u]) * p.scale;
    var a1_3 = vec4<f32>(0.0);
    var m1 = NEG_INF;
    var sum1 = 0.0;
    let lq2 = r0 + 16u + lane;
    let lc2 = min(lq2, p.l - 1u);
    let qb2 = (bh * p.l + lc2) * 4u;
    let qq2_0 = unpack4(qh[qb2 + 0u]) * p.scale;
    var a2_0 = vec4<f32>(0.0);
    let qq2_1 = unpack4(qh[qb2 + 1u]) * p.scale;
    var a2_1 = vec4<f32>(0.0);
    let qq2_2 = unpack4(qh[qb2 + 2u]) * p.scale;
    var a2_2 = vec4<f32>(0.0);
    let qq2_3 = unpack4(qh[qb2 + 3u]) * p.scale;
    var a2_3 = vec4<f32>(0.0);
    var m2 = NEG_INF;
    var sum2 = 0.0;
    let lq3 = r0 + 24u + lane;
    let lc3 = min(lq3, p.l - 1u);
    let qb3 = (bh * p.l + lc3) * 4u;
    let qq3_0 = unpack4(qh[qb3 + 0u]) * p.scale;
    var a3_0 = vec4<f32>(0.0);
    let qq3_1 = unpack4(qh[qb3 + 1u]) * p.scale;
    var a3_1 = vec4<f32>(0.0);
    let qq3_2 = unpack4(qh[qb3 + 2u]) * p.scale;
    var a3_2 = vec4<f32>(0.0);
    let qq3_3 = unpack4(qh[qb3 + 3u]) * p.scale;
    var a3_3 = vec4<f32>(0.0);
    var m3 = NEG_INF;
    var sum3 = 0.0;
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, r0 + 32u); }
    var s0_0 = 0.0; var s0_1 = 0.0; var s0_2 = 0.0; var s0_3 = 0.0; var s0_4 = 0.0; var s0_5 = 0.0; var s0_6 = 0.0; var s0_7 = 0.0; var s1_0 = 0.0; var s1_1 = 0.0; var s1_2 = 0.0; var s1_3 = 0.0; var s1_4 = 0.0; var s1_5 = 0.0; var s1_6 = 0.0; var s1_7 = 0.0; var s2_0 = 0.0; var s2_1 = 0.0; var s2_2 = 0.0; var s2_3 = 0.0; var s2_4 = 0.0; var s2_5 = 0.0; var s2_6 = 0.0; var s2_7 = 0.0; var s3_0 = 0.0; var s3_1 = 0.0; var s3_2 = 0.0; var s3_3 = 0.0; var s3_4 = 0.0; var s3_5 = 0.0; var s3_6 = 0.0; var s3_7 = 0.0;
    for (var s0 = 0u; s0 < send; s0 += 8u) {
        let kb = (bh * p.s + min(s0 + lane, p.s - 1u)) * 4u;
        let kl0 = unpack4(kh[kb + 0u]);
        let vl0 = unpack4(vh[kb + 0u]);
        let kl1 = unpack4(kh[kb + 1u]);
        let vl1 = unpack4(vh[kb + 1u]);
        let kl2 = unpack4(kh[kb + 2u]);
        let vl2 = unpack4(vh[kb + 2u]);
        let kl3 = unpack4(kh[kb + 3u]);
        let vl3 = unpack4(vh[kb + 3u]);
        let k0_0 = subgroupBroadcast(kl0, 0u);
        let k0_1 = subgroupBroadcast(kl1, 0u);
        let k0_2 = subgroupBroadcast(kl2, 0u);
        let k0_3 = subgroupBroadcast(kl3, 0u);
        {
            var dv = qq0_0 * k0_0;
            dv = fma(qq0_1, k0_1, dv);
            dv = fma(qq0_2, k0_2, dv);
            dv = fma(qq0_3, k0_3, dv);
            s0_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc0)) { s0_0 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k0_0;
            dv = fma(qq1_1, k0_1, dv);
            dv = fma(qq1_2, k0_2, dv);
            dv = fma(qq1_3, k0_3, dv);
            s1_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc1)) { s1_0 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k0_0;
            dv = fma(qq2_1, k0_1, dv);
            dv = fma(qq2_2, k0_2, dv);
            dv = fma(qq2_3, k0_3, dv);
            s2_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc2)) { s2_0 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k0_0;
            dv = fma(qq3_1, k0_1, dv);
            dv = fma(qq3_2, k0_2, dv);
            dv = fma(qq3_3, k0_3, dv);
            s3_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc3)) { s3_0 = NEG_INF; }
        }
        let k1_0 = subgroupBroadcast(kl0, 1u);
        let k1_1 = subgroupBroadcast(kl1, 1u);
        let k1_2 = subgroupBroadcast(kl2, 1u);
        let k1_3 = subgroupBroadcast(kl3, 1u);
        {
            var dv = qq0_0 * k1_0;
            dv = fma(qq0_1, k1_1, dv);
            dv = fma(qq0_2, k1_2, dv);
            dv = fma(qq0_3, k1_3, dv);
            s0_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc0)) { s0_1 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k1_0;
            dv = fma(qq1_1, k1_1, dv);
            dv = fma(qq1_2, k1_2, dv);
            dv = fma(qq1_3, k1_3, dv);
            s1_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc1)) { s1_1 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k1_0;
            dv = fma(qq2_1, k1_1, dv);
            dv = fma(qq2_2, k1_2, dv);
            dv = fma(qq2_3, k1_3, dv);
            s2_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc2)) { s2_1 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k1_0;
            dv = fma(qq3_1, k1_1, dv);
            dv = fma(qq3_2, k1_2, dv);
            dv = fma(qq3_3, k1_3, dv);
            s3_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc3)) { s3_1 = NEG_INF; }
        }
        let k2_0 = subgroupBroadcast(kl0, 2u);
        let k2_1 = subgroupBroadcast(kl1, 2u);
        let k2_2 = subgroupBroadcast(kl2, 2u);
        let k2_3 = subgroupBroadcast(kl3, 2u);
        {
            var dv = qq0_0 * k2_0;
            dv = fma(qq0_1, k2_1, dv);
            dv = fma(qq0_2, k2_2, dv);
            dv = fma(qq0_3, k2_3, dv);
            s0_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc0)) { s0_2 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k2_0;
            dv = fma(qq1_1, k2_1, dv);
            dv = fma(qq1_2, k2_2, dv);
            dv = fma(qq1_3, k2_3, dv);
            s1_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc1)) { s1_2 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k2_0;
            dv = fma(qq2_1, k2_1, dv);
            dv = fma(qq2_2, k2_2, dv);
            dv = fma(qq2_3, k2_3, dv);
            s2_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc2)) { s2_2 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k2_0;
            dv = fma(qq3_1, k2_1, dv);
            dv = fma(qq3_2, k2_2, dv);
            dv = fma(qq3_3, k2_3, dv);
            s3_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc3)) { s3_2 = NEG_INF; }
        }
        let k3_0 = subgroupBroadcast(kl0, 3u);
        let k3_1 = subgroupBroadcast(kl1, 3u);
        let k3_2 = subgroupBroadcast(kl2, 3u);
        let k3_3 = subgroupBroadcast(kl3, 3u);
        {
            var dv = qq0_0 * k3_0;
            dv = fma(qq0_1, k3_1, dv);
            dv = fma(qq0_2, k3_2, dv);
            dv = fma(qq0_3, k3_3, dv);
            s0_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc0)) { s0_3 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k3_0;
            dv = fma(qq1_1, k3_1, dv);
            dv = fma(qq1_2, k3_2, dv);
            dv = fma(qq1_3, k3_3, dv);
            s1_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc1)) { s1_3 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k3_0;
            dv = fma(qq2_1, k3_1, dv);
            dv = fma(qq2_2, k3_2, dv);
            dv = fma(qq2_3, k3_3, dv);
            s2_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc2)) { s2_3 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k3_0;
            dv = fma(qq3_1, k3_1, dv);
            dv = fma(qq3_2, k3_2, dv);
            dv = fma(qq3_3, k3_3, dv);
            s3_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc3)) { s3_3 = NEG_INF; }
        }
        let k4_0 = subgroupBroadcast(kl0, 4u);
        let k4_1 = subgroupBroadcast(kl1, 4u);
        let k4_2 = subgroupBroadcast(kl2, 4u);
        let k4_3 = subgroupBroadcast(kl3, 4u);
        {
            var dv = qq0_0 * k4_0;
            dv = fma(qq0_1, k4_1, dv);
            dv = fma(qq0_2, k4_2, dv);
            dv = fma(qq0_3, k4_3, dv);
            s0_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc0)) { s0_4 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k4_0;
            dv = fma(qq1_1, k4_1, dv);
            dv = fma(qq1_2, k4_2, dv);
            dv = fma(qq1_3, k4_3, dv);
            s1_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc1)) { s1_4 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k4_0;
            dv = fma(qq2_1, k4_1, dv);
            dv = fma(qq2_2, k4_2, dv);
            dv = fma(qq2_3, k4_3, dv);
            s2_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc2)) { s2_4 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k4_0;
            dv = fma(qq3_1, k4_1, dv);
            dv = fma(qq3_2, k4_2, dv);
            dv = fma(qq3_3, k4_3, dv);
            s3_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc3)) { s3_4 = NEG_INF; }
        }
        let k5_0 = subgroupBroadcast(kl0, 5u);
        let k5_1 = subgroupBroadcast(kl1, 5u);
        let k5_2 = subgroupBroadcast(kl2, 5u);
        let k5_3 = subgroupBroadcast(kl3, 5u);
        {
            var dv = qq0_0 * k5_0;
            dv = fma(qq0_1, k5_1, dv);
            dv = fma(qq0_2, k5_2, dv);
            dv = fma(qq0_3, k5_3, dv);
            s0_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc0)) { s0_5 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k5_0;
            dv = fma(qq1_1, k5_1, dv);
            dv = fma(qq1_2, k5_2, dv);
            dv = fma(qq1_3, k5_3, dv);
            s1_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc1)) { s1_5 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k5_0;
            dv = fma(qq2_1, k5_1, dv);
            dv = fma(qq2_2, k5_2, dv);
            dv = fma(qq2_3, k5_3, dv);
            s2_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc2)) { s2_5 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k5_0;
            dv = fma(qq3_1, k5_1, dv);
            dv = fma(qq3_2, k5_2, dv);
            dv = fma(qq3_3, k5_3, dv);
            s3_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc3)) { s3_5 = NEG_INF; }
        }
        let k6_0 = subgroupBroadcast(kl0, 6u);
        let k6_1 = subgroupBroadcast(kl1, 6u);
        let k6_2 = subgroupBroadcast(kl2, 6u);
        let k6_3 = subgroupBroadcast(kl3, 6u);
        {
            var dv = qq0_0 * k6_0;
            dv = fma(qq0_1, k6_1, dv);
            dv = fma(qq0_2, k6_2, dv);
            dv = fma(qq0_3, k6_3, dv);
            s0_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc0)) { s0_6 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k6_0;
            dv = fma(qq1_1, k6_1, dv);
            dv = fma(qq1_2, k6_2, dv);
            dv = fma(qq1_3, k6_3, dv);
            s1_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc1)) { s1_6 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k6_0;
            dv = fma(qq2_1, k6_1, dv);
            dv = fma(qq2_2, k6_2, dv);
            dv = fma(qq2_3, k6_3, dv);
            s2_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc2)) { s2_6 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k6_0;
            dv = fma(qq3_1, k6_1, dv);
            dv = fma(qq3_2, k6_2, dv);
            dv = fma(qq3_3, k6_3, dv);
            s3_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc3)) { s3_6 = NEG_INF; }
        }
        let k7_0 = subgroupBroadcast(kl0, 7u);
        let k7_1 = subgroupBroadcast(kl1, 7u);
        let k7_2 = subgroupBroadcast(kl2, 7u);
        let k7_3 = subgroupBroadcast(kl3, 7u);
        {
            var dv = qq0_0 * k7_0;
            dv = fma(qq0_1, k7_1, dv);
            dv = fma(qq0_2, k7_2, dv);
            dv = fma(qq0_3, k7_3, dv);
            s0_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc0)) { s0_7 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k7_0;
            dv = fma(qq1_1, k7_1, dv);
            dv = fma(qq1_2, k7_2, dv);
            dv = fma(qq1_3, k7_3, dv);
            s1_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc1)) { s1_7 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k7_0;
            dv = fma(qq2_1, k7_1, dv);
            dv = fma(qq2_2, k7_2, dv);
            dv = fma(qq2_3, k7_3, dv);
            s2_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc2)) { s2_7 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k7_0;
            dv = fma(qq3_1, k7_1, dv);
            dv = fma(qq3_2, k7_2, dv);
            dv = fma(qq3_3, k7_3, dv);
            s3_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc3)) { s3_7 = NEG_INF; }
        }
        let mb0 = max(m0, max(max(max(max(max(max(max(s0_0, s0_1), s0_2), s0_3), s0_4), s0_5), s0_6), s0_7));
        let corr0 = exp(m0 - mb0);
        let w0_0 = exp(s0_0 - mb0);
        let w0_1 = exp(s0_1 - mb0);
        let w0_2 = exp(s0_2 - mb0);
        let w0_3 = exp(s0_3 - mb0);
        let w0_4 = exp(s0_4 - mb0);
        let w0_5 = exp(s0_5 - mb0);
        let w0_6 = exp(s0_6 - mb0);
        let w0_7 = exp(s0_7 - mb0);
        sum0 = sum0 * corr0 + w0_0 + w0_1 + w0_2 + w0_3 + w0_4 + w0_5 + w0_6 + w0_7;
        m0 = mb0;
        a0_0 = a0_0 * corr0;
        a0_1 = a0_1 * corr0;
        a0_2 = a0_2 * corr0;
        a0_3 = a0_3 * corr0;
        let mb1 = max(m1, max(max(max(max(max(max(max(s1_0, s1_1), s1_2), s1_3), s1_4), s1_5), s1_6), s1_7));
        let corr1 = exp(m1 - mb1);
        let w1_0 = exp(s1_0 - mb1);
        let w1_1 = exp(s1_1 - mb1);
        let w1_2 = exp(s1_2 - mb1);
        let w1_3 = exp(s1_3 - mb1);
        let w1_4 = exp(s1_4 - mb1);
        let w1_5 = exp(s1_5 - mb1);
        let w1_6 = exp(s1_6 - mb1);
        let w1_7 = exp(s1_7 - mb1);
        sum1 = sum1 * corr1 + w1_0 + w1_1 + w1_2 + w1_3 + w1_4 + w1_5 + w1_6 + w1_7;
        m1 = mb1;
        a1_0 = a1_0 * corr1;
        a1_1 = a1_1 * corr1;
        a1_2 = a1_2 * corr1;
        a1_3 = a1_3 * corr1;
        let mb2 = max(m2, max(max(max(max(max(max(max(s2_0, s2_1), s2_2), s2_3), s2_4), s2_5), s2_6), s2_7));
        let corr2 = exp(m2 - mb2);
        let w2_0 = exp(s2_0 - mb2);
        let w2_1 = exp(s2_1 - mb2);
        let w2_2 = exp(s2_2 - mb2);
        let w2_3 = exp(s2_3 - mb2);
        let w2_4 = exp(s2_4 - mb2);
        let w2_5 = exp(s2_5 - mb2);
        let w2_6 = exp(s2_6 - mb2);
        let w2_7 = exp(s2_7 - mb2);
        sum2 = sum2 * corr2 + w2_0 + w2_1 + w2_2 + w2_3 + w2_4 + w2_5 + w2_6 + w2_7;
        m2 = mb2;
        a2_0 = a2_0 * corr2;
        a2_1 = a2_1 * corr2;
        a2_2 = a2_2 * corr2;
        a2_3 = a2_3 * corr2;
        let mb3 = max(m3, max(max(max(max(max(max(max(s3_0, s3_1), s3_2), s3_3), s3_4), s3_5), s3_6), s3_7));
        let corr3 = exp(m3 - mb3);
        let w3_0 = exp(s3_0 - mb3);
        let w3_1 = exp(s3_1 - mb3);
        let w3_2 = exp(s3_2 - mb3);
        let w3_3 = exp(s3_3 - mb3);
        let w3_4 = exp(s3_4 - mb3);
        let w3_5 = exp(s3_5 - mb3);
        let w3_6 = exp(s3_6 - mb3);
        let w3_7 = exp(s3_7 - mb3);
        sum3 = sum3 * corr3 + w3_0 + w3_1 + w3_2 + w3_3 + w3_4 + w3_5 + w3_6 + w3_7;
        m3 = mb3;
        a3_0 = a3_0 * corr3;
        a3_1 = a3_1 * corr3;
        a3_2 = a3_2 * corr3;
        a3_3 = a3_3 * corr3;
        let v0_0 = subgroupBroadcast(vl0, 0u);
        let v0_1 = subgroupBroadcast(vl1, 0u);
        let v0_2 = subgroupBroadcast(vl2, 0u);
        let v0_3 = subgroupBroadcast(vl3, 0u);
        let ww0_0 = vec4<f32>(w0_0);
        a0_0 = fma(ww0_0, v0_0, a0_0);
        a0_1 = fma(ww0_0, v0_1, a0_1);
        a0_2 = fma(ww0_0, v0_2, a0_2);
        a0_3 = fma(ww0_0, v0_3, a0_3);
        let ww1_0 = vec4<f32>(w1_0);
        a1_0 = fma(ww1_0, v0_0, a1_0);
        a1_1 = fma(ww1_0, v0_1, a1_1);
        a1_2 = fma(ww1_0, v0_2, a1_2);
        a1_3 = fma(ww1_0, v0_3, a1_3);
        let ww2_0 = vec4<f32>(w2_0);
        a2_0 = fma(ww2_0, v0_0, a2_0);
        a2_1 = fma(ww2_0, v0_1, a2_1);
        a2_2 = fma(ww2_0, v0_2, a2_2);
        a2_3 = fma(ww2_0, v0_3, a2_3);
        let ww3_0 = vec4<f32>(w3_0);
        a3_0 = fma(ww3_0, v0_0, a3_0);
        a3_1 = fma(ww3_0, v0_1, a3_1);
        a3_2 = fma(ww3_0, v0_2, a3_2);
        a3_3 = fma(ww3_0, v0_3, a3_3);
        let v1_0 = subgroupBroadcast(vl0, 1u);
        let v1_1 = subgroupBroadcast(vl1, 1u);
        let v1_2 = subgroupBroadcast(vl2, 1u);
        let v1_3 = subgroupBroadcast(vl3, 1u);
        let ww0_1 = vec4<f32>(w0_1);
        a0_0 = fma(ww0_1, v1_0, a0_0);
        a0_1 = fma(ww0_1, v1_1, a0_1);
        a0_2 = fma(ww0_1, v1_2, a0_2);
        a0_3 = fma(ww0_1, v1_3, a0_3);
        let ww1_1 = vec4<f32>(w1_1);
        a1_0 = fma(ww1_1, v1_0, a1_0);
        a1_1 = fma(ww1_1, v1_1, a1_1);
        a1_2 = fma(ww1_1, v1_2, a1_2);
        a1_3 = fma(ww1_1, v1_3, a1_3);
        let ww2_1 = vec4<f32>(w2_1);
        a2_0 = fma(ww2_1, v1_0, a2_0);
        a2_1 = fma(ww2_1, v1_1, a2_1);
        a2_2 = fma(ww2_1, v1_2, a2_2);
        a2_3 = fma(ww2_1, v1_3, a2_3);
        let ww3_1 = vec4<f32>(w3_1);
        a3_0 = fma(ww3_1, v1_0, a3_0);
        a3_1 = fma(ww3_1, v1_1, a3_1);
        a3_2 = fma(ww3_1, v1_2, a3_2);
        a3_3 = fma(ww3_1, v1_3, a3_3);
        let v2_0 = subgroupBroadcast(vl0, 2u);
        let v2_1 = subgroupBroadcast(vl1, 2u);
        let v2_2 = subgroupBroadcast(vl2, 2u);
        let v2_3 = subgroupBroadcast(vl3, 2u);
        let ww0_2 = vec4<f32>(w0_2);
        a0_0 = fma(ww0_2, v2_0, a0_0);
        a0_1 = fma(ww0_2, v2_1, a0_1);
        a0_2 = fma(ww0_2, v2_2, a0_2);
        a0_3 = fma(ww0_2, v2_3, a0_3);
        let ww1_2 = vec4<f32>(w1_2);
        a1_0 = fma(ww1_2, v2_0, a1_0);
        a1_1 = fma(ww1_2, v2_1, a1_1);
        a1_2 = fma(ww1_2, v2_2, a1_2);
        a1_3 = fma(ww1_2, v2_3, a1_3);
        let ww2_2 = vec4<f32>(w2_2);
        a2_0 = fma(ww2_2, v2_0, a2_0);
        a2_1 = fma(ww2_2, v2_1, a2_1);
        a2_2 = fma(ww2_2, v2_2, a2_2);
        a2_3 = fma(ww2_2, v2_3, a2_3);
        let ww3_2 = vec4<f32>(w3_2);
        a3_0 = fma(ww3_2, v2_0, a3_0);
        a3_1 = fma(ww3_2, v2_1, a3_1);
        a3_2 = fma(ww3_2, v2_2, a3_2);
        a3_3 = fma(ww3_2, v2_3, a3_3);
        let v3_0 = subgroupBroadcast(vl0, 3u);
        let v3_1 = subgroupBroadcast(vl1, 3u);
        let v3_2 = subgroupBroadcast(vl2, 3u);
        let v3_3 = subgroupBroadcast(vl3, 3u);
        let ww0_3 = vec4<f32>(w0_3);
        a0_0 = fma(ww0_3, v3_0, a0_0);
        a0_1 = fma(ww0_3, v3_1, a0_1);
        a0_2 = fma(ww0_3, v3_2, a0_2);
        a0_3 = fma(ww0_3, v3_3, a0_3);
        let ww1_3 = vec4<f32>(w1_3);
        a1_0 = fma(ww1_3, v3_0, a1_0);
        a1_1 = fma(ww1_3, v3_1, a1_1);
        a1_2 = fma(ww1_3, v3_2, a1_2);
        a1_3 = fma(ww1_3, v3_3, a1_3);
        let ww2_3 = vec4<f32>(w2_3);
        a2_0 = fma(ww2_3, v3_0, a2_0);
        a2_1 = fma(ww2_3, v3_1, a2_1);
        a2_2 = fma(ww2_3, v3_2, a2_2);
        a2_3 = fma(ww2_3, v3_3, a2_3);
        let ww3_3 = vec4<f32>(w3_3);
        a3_0 = fma(ww3_3, v3_0, a3_0);
        a3_1 = fma(ww3_3, v3_1, a3_1);
        a3_2 = fma(ww3_3, v3_2, a3_2);
        a3_3 = fma(ww3_3, v3_3, a3_3);
        let v4_0 = subgroupBroadcast(vl0, 4u);
        let v4_1 = subgroupBroadcast(vl1, 4u);
        let v4_2 = subgroupBroadcast(vl2, 4u);
        let v4_3 = subgroupBroadcast(vl3, 4u);
        let ww0_4 = vec4<f32>(w0_4);
        a0_0 = fma(ww0_4, v4_0, a0_0);
        a0_1 = fma(ww0_4, v4_1, a0_1);
        a0_2 = fma(ww0_4, v4_2, a0_2);
        a0_3 = fma(ww0_4, v4_3, a0_3);
        let ww1_4 = vec4<f32>(w1_4);
        a1_0 = fma(ww1_4, v4_0, a1_0);
        a1_1 = fma(ww1_4, v4_1, a1_1);
        a1_2 = fma(ww1_4, v4_2, a1_2);
        a1_3 = fma(ww1_4, v4_3, a1_3);
        let ww2_4 = vec4<f32>(w2_4);
        a2_0 = fma(ww2_4, v4_0, a2_0);
        a2_1 = fma(ww2_4, v4_1, a2_1);
        a2_2 = fma(ww2_4, v4_2, a2_2);
        a2_3 = fma(ww2_4, v4_3, a2_3);
        let ww3_4 = vec4<f32>(w3_4);
        a3_0 = fma(ww3_4, v4_0, a3_0);
        a3_1 = fma(ww3_4, v4_1, a3_1);
        a3_2 = fma(ww3_4, v4_2, a3_2);
        a3_3 = fma(ww3_4, v4_3, a3_3);
        let v5_0 = subgroupBroadcast(vl0, 5u);
        let v5_1 = subgroupBroadcast(vl1, 5u);
        let v5_2 = subgroupBroadcast(vl2, 5u);
        let v5_3 = subgroupBroadcast(vl3, 5u);
        let ww0_5 = vec4<f32>(w0_5);
        a0_0 = fma(ww0_5, v5_0, a0_0);
        a0_1 = fma(ww0_5, v5_1, a0_1);
        a0_2 = fma(ww0_5, v5_2, a0_2);
        a0_3 = fma(ww0_5, v5_3, a0_3);
        let ww1_5 = vec4<f32>(w1_5);
        a1_0 = fma(ww1_5, v5_0, a1_0);
        a1_1 = fma(ww1_5, v5_1, a1_1);
        a1_2 = fma(ww1_5, v5_2, a1_2);
        a1_3 = fma(ww1_5, v5_3, a1_3);
        let ww2_5 = vec4<f32>(w2_5);
        a2_0 = fma(ww2_5, v5_0, a2_0);
        a2_1 = fma(ww2_5, v5_1, a2_1);
        a2_2 = fma(ww2_5, v5_2, a2_2);
        a2_3 = fma(ww2_5, v5_3, a2_3);
        let ww3_5 = vec4<f32>(w3_5);
        a3_0 = fma(ww3_5, v5_0, a3_0);
        a3_1 = fma(ww3_5, v5_1, a3_1);
        a3_2 = fma(ww3_5, v5_2, a3_2);
        a3_3 = fma(ww3_5, v5_3, a3_3);
        let v6_0 = subgroupBroadcast(vl0, 6u);
        let v6_1 = subgroupBroadcast(vl1, 6u);
        let v6_2 = subgroupBroadcast(vl2, 6u);
        let v6_3 = subgroupBroadcast(vl3, 6u);
        let ww0_6 = vec4<f32>(w0_6);
        a0_0 = fma(ww0_6, v6_0, a0_0);
        a0_1 = fma(ww0_6, v6_1, a0_1);
        a0_2 = fma(ww0_6, v6_2, a0_2);
        a0_3 = fma(ww0_6, v6_3, a0_3);
        let ww1_6 = vec4<f32>(w1_6);
        a1_0 = fma(ww1_6, v6_0, a1_0);
        a1_1 = fma(ww1_6, v6_1, a1_1);
        a1_2 = fma(ww1_6, v6_2, a1_2);
        a1_3 = fma(ww1_6, v6_3, a1_3);
        let ww2_6 = vec4<f32>(w2_6);
        a2_0 = fma(ww2_6, v6_0, a2_0);
        a2_1 = fma(ww2_6, v6_1, a2_1);
        a2_2 = fma(ww2_6, v6_2, a2_2);
        a2_3 = fma(ww2_6, v6_3, a2_3);
        let ww3_6 = vec4<f32>(w3_6);
        a3_0 = fma(ww3_6, v6_0, a3_0);
        a3_1 = fma(ww3_6, v6_1, a3_1);
        a3_2 = fma(ww3_6, v6_2, a3_2);
        a3_3 = fma(ww3_6, v6_3, a3_3);
        let v7_0 = subgroupBroadcast(vl0, 7u);
        let v7_1 = subgroupBroadcast(vl1, 7u);
        let v7_2 = subgroupBroadcast(vl2, 7u);
        let v7_3 = subgroupBroadcast(vl3, 7u);
        let ww0_7 = vec4<f32>(w0_7);
        a0_0 = fma(ww0_7, v7_0, a0_0);
        a0_1 = fma(ww0_7, v7_1, a0_1);
        a0_2 = fma(ww0_7, v7_2, a0_2);
        a0_3 = fma(ww0_7, v7_3, a0_3);
        let ww1_7 = vec4<f32>(w1_7);
        a1_0 = fma(ww1_7, v7_0, a1_0);
        a1_1 = fma(ww1_7, v7_1, a1_1);
        a1_2 = fma(ww1_7, v7_2, a1_2);
        a1_3 = fma(ww1_7, v7_3, a1_3);
        let ww2_7 = vec4<f32>(w2_7);
        a2_0 = fma(ww2_7, v7_0, a2_0);
        a2_1 = fma(ww2_7, v7_1, a2_1);
        a2_2 = fma(ww2_7, v7_2, a2_2);
        a2_3 = fma(ww2_7, v7_3, a2_3);
        let ww3_7 = vec4<f32>(w3_7);
        a3_0 = fma(ww3_7, v7_0, a3_0);
        a3_1 = fma(ww3_7, v7_1, a3_1);
        a3_2 = fma(ww3_7, v7_2, a3_2);
        a3_3 = fma(ww3_7, v7_3, a3_3);
    }
    if (lq0 < p.l) {
        let inv = 1.0 / sum0;
        o4[qb0 + 0u] = a0_0 * inv;
        o4[qb0 + 1u] = a0_1 * inv;
        o4[qb0 + 2u] = a0_2 * inv;
        o4[qb0 + 3u] = a0_3 * inv;
    }
    if (lq1 < p.l) {
        let inv = 1.0 / sum1;
        o4[qb1 + 0u] = a1_0 * inv;
        o4[qb1 + 1u] = a1_1 * inv;
        o4[qb1 + 2u] = a1_2 * inv;
        o4[qb1 + 3u] = a1_3 * inv;
    }
    if (lq2 < p.l) {
        let inv = 1.0 / sum2;
        o4[qb2 + 0u] = a2_0 * inv;
        o4[qb2 + 1u] = a2_1 * inv;
        o4[qb2 + 2u] = a2_2 * inv;
        o4[qb2 + 3u] = a2_3 * inv;
    }
    if (lq3 < p.l) {
        let inv = 1.0 / sum3;
        o4[qb3 + 0u] = a3_0 * inv;
        o4[qb3 + 1u] = a3_1 * inv;
        o4[qb3 + 2u] = a3_2 * inv;
        o4[qb3 + 3u] = a3_3 * inv;
    }
}

@compute @workgroup_size(8)
fn row_stats_sg_4(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let lane = lid.x;
    let r0 = wid.x * 32u;
    let lq0 = r0 + 0u + lane;
    let lc0 = min(lq0, p.l - 1u);
    let qb0 = (bh * p.l + lc0) * 4u;
    let qq0_0 = q4[qb0 + 0u] * p.scale;
    let qq0_1 = q4[qb0 + 1u] * p.scale;
    let qq0_2 = q4[qb0 + 2u] * p.scale;
    let qq0_3 = q4[qb0 + 3u] * p.scale;
    var m0 = NEG_INF;
    var sum0 = 0.0;
    let lq1 = r0 + 8u + lane;
    let lc1 = min(lq1, p.l - 1u);
    let qb1 = (bh * p.l + lc1) * 4u;
    let qq1_0 = q4[qb1 + 0u] * p.scale;
    let qq1_1 = q4[qb1 + 1u] * p.scale;
    let qq1_2 = q4[qb1 + 2u] * p.scale;
    let qq1_3 = q4[qb1 + 3u] * p.scale;
    var m1 = NEG_INF;
    var sum1 = 0.0;
    let lq2 = r0 + 16u + lane;
    let lc2 = min(lq2, p.l - 1u);
    let qb2 = (bh * p.l + lc2) * 4u;
    let qq2_0 = q4[qb2 + 0u] * p.scale;
    let qq2_1 = q4[qb2 + 1u] * p.scale;
    let qq2_2 = q4[qb2 + 2u] * p.scale;
    let qq2_3 = q4[qb2 + 3u] * p.scale;
    var m2 = NEG_INF;
    var sum2 = 0.0;
    let lq3 = r0 + 24u + lane;
    let lc3 = min(lq3, p.l - 1u);
    let qb3 = (bh * p.l + lc3) * 4u;
    let qq3_0 = q4[qb3 + 0u] * p.scale;
    let qq3_1 = q4[qb3 + 1u] * p.scale;
    let qq3_2 = q4[qb3 + 2u] * p.scale;
    let qq3_3 = q4[qb3 + 3u] * p.scale;
    var m3 = NEG_INF;
    var sum3 = 0.0;
    var s0_0 = 0.0; var s0_1 = 0.0; var s0_2 = 0.0; var s0_3 = 0.0; var s0_4 = 0.0; var s0_5 = 0.0; var s0_6 = 0.0; var s0_7 = 0.0; var s1_0 = 0.0; var s1_1 = 0.0; var s1_2 = 0.0; var s1_3 = 0.0; var s1_4 = 0.0; var s1_5 = 0.0; var s1_6 = 0.0; var s1_7 = 0.0; var s2_0 = 0.0; var s2_1 = 0.0; var s2_2 = 0.0; var s2_3 = 0.0; var s2_4 = 0.0; var s2_5 = 0.0; var s2_6 = 0.0; var s2_7 = 0.0; var s3_0 = 0.0; var s3_1 = 0.0; var s3_2 = 0.0; var s3_3 = 0.0; var s3_4 = 0.0; var s3_5 = 0.0; var s3_6 = 0.0; var s3_7 = 0.0;
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, r0 + 32u); }
    for (var s0 = 0u; s0 < send; s0 += 8u) {
        let kb = (bh * p.s + min(s0 + lane, p.s - 1u)) * 4u;
        let kl0 = k4[kb + 0u];
        let kl1 = k4[kb + 1u];
        let kl2 = k4[kb + 2u];
        let kl3 = k4[kb + 3u];
        let k0_0 = subgroupBroadcast(kl0, 0u);
        let k0_1 = subgroupBroadcast(kl1, 0u);
        let k0_2 = subgroupBroadcast(kl2, 0u);
        let k0_3 = subgroupBroadcast(kl3, 0u);
        {
            var dv = qq0_0 * k0_0;
            dv = fma(qq0_1, k0_1, dv);
            dv = fma(qq0_2, k0_2, dv);
            dv = fma(qq0_3, k0_3, dv);
            s0_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc0)) { s0_0 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k0_0;
            dv = fma(qq1_1, k0_1, dv);
            dv = fma(qq1_2, k0_2, dv);
            dv = fma(qq1_3, k0_3, dv);
            s1_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc1)) { s1_0 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k0_0;
            dv = fma(qq2_1, k0_1, dv);
            dv = fma(qq2_2, k0_2, dv);
            dv = fma(qq2_3, k0_3, dv);
            s2_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc2)) { s2_0 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k0_0;
            dv = fma(qq3_1, k0_1, dv);
            dv = fma(qq3_2, k0_2, dv);
            dv = fma(qq3_3, k0_3, dv);
            s3_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc3)) { s3_0 = NEG_INF; }
        }
        let k1_0 = subgroupBroadcast(kl0, 1u);
        let k1_1 = subgroupBroadcast(kl1, 1u);
        let k1_2 = subgroupBroadcast(kl2, 1u);
        let k1_3 = subgroupBroadcast(kl3, 1u);
        {
            var dv = qq0_0 * k1_0;
            dv = fma(qq0_1, k1_1, dv);
            dv = fma(qq0_2, k1_2, dv);
            dv = fma(qq0_3, k1_3, dv);
            s0_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc0)) { s0_1 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k1_0;
            dv = fma(qq1_1, k1_1, dv);
            dv = fma(qq1_2, k1_2, dv);
            dv = fma(qq1_3, k1_3, dv);
            s1_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc1)) { s1_1 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k1_0;
            dv = fma(qq2_1, k1_1, dv);
            dv = fma(qq2_2, k1_2, dv);
            dv = fma(qq2_3, k1_3, dv);
            s2_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc2)) { s2_1 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k1_0;
            dv = fma(qq3_1, k1_1, dv);
            dv = fma(qq3_2, k1_2, dv);
            dv = fma(qq3_3, k1_3, dv);
            s3_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc3)) { s3_1 = NEG_INF; }
        }
        let k2_0 = subgroupBroadcast(kl0, 2u);
        let k2_1 = subgroupBroadcast(kl1, 2u);
        let k2_2 = subgroupBroadcast(kl2, 2u);
        let k2_3 = subgroupBroadcast(kl3, 2u);
        {
            var dv = qq0_0 * k2_0;
            dv = fma(qq0_1, k2_1, dv);
            dv = fma(qq0_2, k2_2, dv);
            dv = fma(qq0_3, k2_3, dv);
            s0_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc0)) { s0_2 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k2_0;
            dv = fma(qq1_1, k2_1, dv);
            dv = fma(qq1_2, k2_2, dv);
            dv = fma(qq1_3, k2_3, dv);
            s1_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc1)) { s1_2 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k2_0;
            dv = fma(qq2_1, k2_1, dv);
            dv = fma(qq2_2, k2_2, dv);
            dv = fma(qq2_3, k2_3, dv);
            s2_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc2)) { s2_2 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k2_0;
            dv = fma(qq3_1, k2_1, dv);
            dv = fma(qq3_2, k2_2, dv);
            dv = fma(qq3_3, k2_3, dv);
            s3_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc3)) { s3_2 = NEG_INF; }
        }
        let k3_0 = subgroupBroadcast(kl0, 3u);
        let k3_1 = subgroupBroadcast(kl1, 3u);
        let k3_2 = subgroupBroadcast(kl2, 3u);
        let k3_3 = subgroupBroadcast(kl3, 3u);
        {
            var dv = qq0_0 * k3_0;
            dv = fma(qq0_1, k3_1, dv);
            dv = fma(qq0_2, k3_2, dv);
            dv = fma(qq0_3, k3_3, dv);
            s0_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc0)) { s0_3 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k3_0;
            dv = fma(qq1_1, k3_1, dv);
            dv = fma(qq1_2, k3_2, dv);
            dv = fma(qq1_3, k3_3, dv);
            s1_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc1)) { s1_3 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k3_0;
            dv = fma(qq2_1, k3_1, dv);
            dv = fma(qq2_2, k3_2, dv);
            dv = fma(qq2_3, k3_3, dv);
            s2_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc2)) { s2_3 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k3_0;
            dv = fma(qq3_1, k3_1, dv);
            dv = fma(qq3_2, k3_2, dv);
            dv = fma(qq3_3, k3_3, dv);
            s3_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc3)) { s3_3 = NEG_INF; }
        }
        let k4_0 = subgroupBroadcast(kl0, 4u);
        let k4_1 = subgroupBroadcast(kl1, 4u);
        let k4_2 = subgroupBroadcast(kl2, 4u);
        let k4_3 = subgroupBroadcast(kl3, 4u);
        {
            var dv = qq0_0 * k4_0;
            dv = fma(qq0_1, k4_1, dv);
            dv = fma(qq0_2, k4_2, dv);
            dv = fma(qq0_3, k4_3, dv);
            s0_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc0)) { s0_4 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k4_0;
            dv = fma(qq1_1, k4_1, dv);
            dv = fma(qq1_2, k4_2, dv);
            dv = fma(qq1_3, k4_3, dv);
            s1_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc1)) { s1_4 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k4_0;
            dv = fma(qq2_1, k4_1, dv);
            dv = fma(qq2_2, k4_2, dv);
            dv = fma(qq2_3, k4_3, dv);
            s2_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc2)) { s2_4 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k4_0;
            dv = fma(qq3_1, k4_1, dv);
            dv = fma(qq3_2, k4_2, dv);
            dv = fma(qq3_3, k4_3, dv);
            s3_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc3)) { s3_4 = NEG_INF; }
        }
        let k5_0 = subgroupBroadcast(kl0, 5u);
        let k5_1 = subgroupBroadcast(kl1, 5u);
        let k5_2 = subgroupBroadcast(kl2, 5u);
        let k5_3 = subgroupBroadcast(kl3, 5u);
        {
            var dv = qq0_0 * k5_0;
            dv = fma(qq0_1, k5_1, dv);
            dv = fma(qq0_2, k5_2, dv);
            dv = fma(qq0_3, k5_3, dv);
            s0_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc0)) { s0_5 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k5_0;
            dv = fma(qq1_1, k5_1, dv);
            dv = fma(qq1_2, k5_2, dv);
            dv = fma(qq1_3, k5_3, dv);
            s1_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc1)) { s1_5 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k5_0;
            dv = fma(qq2_1, k5_1, dv);
            dv = fma(qq2_2, k5_2, dv);
            dv = fma(qq2_3, k5_3, dv);
            s2_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc2)) { s2_5 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k5_0;
            dv = fma(qq3_1, k5_1, dv);
            dv = fma(qq3_2, k5_2, dv);
            dv = fma(qq3_3, k5_3, dv);
            s3_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc3)) { s3_5 = NEG_INF; }
        }
        let k6_0 = subgroupBroadcast(kl0, 6u);
        let k6_1 = subgroupBroadcast(kl1, 6u);
        let k6_2 = subgroupBroadcast(kl2, 6u);
        let k6_3 = subgroupBroadcast(kl3, 6u);
        {
            var dv = qq0_0 * k6_0;
            dv = fma(qq0_1, k6_1, dv);
            dv = fma(qq0_2, k6_2, dv);
            dv = fma(qq0_3, k6_3, dv);
            s0_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc0)) { s0_6 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k6_0;
            dv = fma(qq1_1, k6_1, dv);
            dv = fma(qq1_2, k6_2, dv);
            dv = fma(qq1_3, k6_3, dv);
            s1_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc1)) { s1_6 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k6_0;
            dv = fma(qq2_1, k6_1, dv);
            dv = fma(qq2_2, k6_2, dv);
            dv = fma(qq2_3, k6_3, dv);
            s2_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc2)) { s2_6 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k6_0;
            dv = fma(qq3_1, k6_1, dv);
            dv = fma(qq3_2, k6_2, dv);
            dv = fma(qq3_3, k6_3, dv);
            s3_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc3)) { s3_6 = NEG_INF; }
        }
        let k7_0 = subgroupBroadcast(kl0, 7u);
        let k7_1 = subgroupBroadcast(kl1, 7u);
        let k7_2 = subgroupBroadcast(kl2, 7u);
        let k7_3 = subgroupBroadcast(kl3, 7u);
        {
            var dv = qq0_0 * k7_0;
            dv = fma(qq0_1, k7_1, dv);
            dv = fma(qq0_2, k7_2, dv);
            dv = fma(qq0_3, k7_3, dv);
            s0_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc0)) { s0_7 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k7_0;
            dv = fma(qq1_1, k7_1, dv);
            dv = fma(qq1_2, k7_2, dv);
            dv = fma(qq1_3, k7_3, dv);
            s1_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc1)) { s1_7 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k7_0;
            dv = fma(qq2_1, k7_1, dv);
            dv = fma(qq2_2, k7_2, dv);
            dv = fma(qq2_3, k7_3, dv);
            s2_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc2)) { s2_7 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k7_0;
            dv = fma(qq3_1, k7_1, dv);
            dv = fma(qq3_2, k7_2, dv);
            dv = fma(qq3_3, k7_3, dv);
            s3_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc3)) { s3_7 = NEG_INF; }
        }
        let mb0 = max(m0, max(max(max(max(max(max(max(s0_0, s0_1), s0_2), s0_3), s0_4), s0_5), s0_6), s0_7));
        sum0 = sum0 * exp(m0 - mb0) + exp(s0_0 - mb0) + exp(s0_1 - mb0) + exp(s0_2 - mb0) + exp(s0_3 - mb0) + exp(s0_4 - mb0) + exp(s0_5 - mb0) + exp(s0_6 - mb0) + exp(s0_7 - mb0);
        m0 = mb0;
        let mb1 = max(m1, max(max(max(max(max(max(max(s1_0, s1_1), s1_2), s1_3), s1_4), s1_5), s1_6), s1_7));
        sum1 = sum1 * exp(m1 - mb1) + exp(s1_0 - mb1) + exp(s1_1 - mb1) + exp(s1_2 - mb1) + exp(s1_3 - mb1) + exp(s1_4 - mb1) + exp(s1_5 - mb1) + exp(s1_6 - mb1) + exp(s1_7 - mb1);
        m1 = mb1;
        let mb2 = max(m2, max(max(max(max(max(max(max(s2_0, s2_1), s2_2), s2_3), s2_4), s2_5), s2_6), s2_7));
        sum2 = sum2 * exp(m2 - mb2) + exp(s2_0 - mb2) + exp(s2_1 - mb2) + exp(s2_2 - mb2) + exp(s2_3 - mb2) + exp(s2_4 - mb2) + exp(s2_5 - mb2) + exp(s2_6 - mb2) + exp(s2_7 - mb2);
        m2 = mb2;
        let mb3 = max(m3, max(max(max(max(max(max(max(s3_0, s3_1), s3_2), s3_3), s3_4), s3_5), s3_6), s3_7));
        sum3 = sum3 * exp(m3 - mb3) + exp(s3_0 - mb3) + exp(s3_1 - mb3) + exp(s3_2 - mb3) + exp(s3_3 - mb3) + exp(s3_4 - mb3) + exp(s3_5 - mb3) + exp(s3_6 - mb3) + exp(s3_7 - mb3);
        m3 = mb3;
    }
    if (lq0 < p.l) {
        var dd = o4[qb0 + 0u] * v4[qb0 + 0u];
        dd = fma(o4[qb0 + 1u], v4[qb0 + 1u], dd);
        dd = fma(o4[qb0 + 2u], v4[qb0 + 2u], dd);
        dd = fma(o4[qb0 + 3u], v4[qb0 + 3u], dd);
        let qi = bh * p.l + lq0;
        b6[2u * qi] = m0 + log(sum0);
        b6[2u * qi + 1u] = dd.x + dd.y + dd.z + dd.w;
    }
    if (lq1 < p.l) {
        var dd = o4[qb1 + 0u] * v4[qb1 + 0u];
        dd = fma(o4[qb1 + 1u], v4[qb1 + 1u], dd);
        dd = fma(o4[qb1 + 2u], v4[qb1 + 2u], dd);
        dd = fma(o4[qb1 + 3u], v4[qb1 + 3u], dd);
        let qi = bh * p.l + lq1;
        b6[2u * qi] = m1 + log(sum1);
        b6[2u * qi + 1u] = dd.x + dd.y + dd.z + dd.w;
    }
    if (lq2 < p.l) {
        var dd = o4[qb2 + 0u] * v4[qb2 + 0u];
        dd = fma(o4[qb2 + 1u], v4[qb2 + 1u], dd);
        dd = fma(o4[qb2 + 2u], v4[qb2 + 2u], dd);
        dd = fma(o4[qb2 + 3u], v4[qb2 + 3u], dd);
        let qi = bh * p.l + lq2;
        b6[2u * qi] = m2 + log(sum2);
        b6[2u * qi + 1u] = dd.x + dd.y + dd.z + dd.w;
    }
    if (lq3 < p.l) {
        var dd = o4[qb3 + 0u] * v4[qb3 + 0u];
        dd = fma(o4[qb3 + 1u], v4[qb3 + 1u], dd);
        dd = fma(o4[qb3 + 2u], v4[qb3 + 2u], dd);
        dd = fma(o4[qb3 + 3u], v4[qb3 + 3u], dd);
        let qi = bh * p.l + lq3;
        b6[2u * qi] = m3 + log(sum3);
        b6[2u * qi + 1u] = dd.x + dd.y + dd.z + dd.w;
    }
}

@compute @workgroup_size(8)
fn backward_q_sg_4(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let lane = lid.x;
    let r0 = wid.x * 16u;
    let lq0 = r0 + 0u + lane;
    let lc0 = min(lq0, p.l - 1u);
    let qi0 = bh * p.l + lc0;
    let lse0 = b6[2u * qi0];
    let dd0 = b6[2u * qi0 + 1u];
    let qq0_0 = q4[qi0 * 4u + 0u] * p.scale;
    let go0_0 = o4[qi0 * 4u + 0u];
    var g0_0 = vec4<f32>(0.0);
    let qq0_1 = q4[qi0 * 4u + 1u] * p.scale;
    let go0_1 = o4[qi0 * 4u + 1u];
    var g0_1 = vec4<f32>(0.0);
    let qq0_2 = q4[qi0 * 4u + 2u] * p.scale;
    let go0_2 = o4[qi0 * 4u + 2u];
    var g0_2 = vec4<f32>(0.0);
    let qq0_3 = q4[qi0 * 4u + 3u] * p.scale;
    let go0_3 = o4[qi0 * 4u + 3u];
    var g0_3 = vec4<f32>(0.0);
    let lq1 = r0 + 8u + lane;
    let lc1 = min(lq1, p.l - 1u);
    let qi1 = bh * p.l + lc1;
    let lse1 = b6[2u * qi1];
    let dd1 = b6[2u * qi1 + 1u];
    let qq1_0 = q4[qi1 * 4u + 0u] * p.scale;
    let go1_0 = o4[qi1 * 4u + 0u];
    var g1_0 = vec4<f32>(0.0);
    let qq1_1 = q4[qi1 * 4u + 1u] * p.scale;
    let go1_1 = o4[qi1 * 4u + 1u];
    var g1_1 = vec4<f32>(0.0);
    let qq1_2 = q4[qi1 * 4u + 2u] * p.scale;
    let go1_2 = o4[qi1 * 4u + 2u];
    var g1_2 = vec4<f32>(0.0);
    let qq1_3 = q4[qi1 * 4u + 3u] * p.scale;
    let go1_3 = o4[qi1 * 4u + 3u];
    var g1_3 = vec4<f32>(0.0);
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, r0 + 16u); }
    for (var s0 = 0u; s0 < send; s0 += 8u) {
        let kb = (bh * p.s + min(s0 + lane, p.s - 1u)) * 4u;
        let kl0 = k4[kb + 0u];
        let vl0 = v4[kb + 0u];
        let kl1 = k4[kb + 1u];
        let vl1 = v4[kb + 1u];
        let kl2 = k4[kb + 2u];
        let vl2 = v4[kb + 2u];
        let kl3 = k4[kb + 3u];
        let vl3 = v4[kb + 3u];
        let k0_0 = subgroupBroadcast(kl0, 0u);
        let v0_0 = subgroupBroadcast(vl0, 0u);
        let k0_1 = subgroupBroadcast(kl1, 0u);
        let v0_1 = subgroupBroadcast(vl1, 0u);
        let k0_2 = subgroupBroadcast(kl2, 0u);
        let v0_2 = subgroupBroadcast(vl2, 0u);
        let k0_3 = subgroupBroadcast(kl3, 0u);
        let v0_3 = subgroupBroadcast(vl3, 0u);
        {
            var sv = qq0_0 * k0_0;
            sv = fma(qq0_1, k0_1, sv);
            sv = fma(qq0_2, k0_2, sv);
            sv = fma(qq0_3, k0_3, sv);
            var dp = go0_0 * v0_0;
            dp = fma(go0_1, v0_1, dp);
            dp = fma(go0_2, v0_2, dp);
            dp = fma(go0_3, v0_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k0_0, g0_0);
            g0_1 = fma(ds, k0_1, g0_1);
            g0_2 = fma(ds, k0_2, g0_2);
            g0_3 = fma(ds, k0_3, g0_3);
        }
        {
            var sv = qq1_0 * k0_0;
            sv = fma(qq1_1, k0_1, sv);
            sv = fma(qq1_2, k0_2, sv);
            sv = fma(qq1_3, k0_3, sv);
            var dp = go1_0 * v0_0;
            dp = fma(go1_1, v0_1, dp);
            dp = fma(go1_2, v0_2, dp);
            dp = fma(go1_3, v0_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k0_0, g1_0);
            g1_1 = fma(ds, k0_1, g1_1);
            g1_2 = fma(ds, k0_2, g1_2);
            g1_3 = fma(ds, k0_3, g1_3);
        }
        let k1_0 = subgroupBroadcast(kl0, 1u);
        let v1_0 = subgroupBroadcast(vl0, 1u);
        let k1_1 = subgroupBroadcast(kl1, 1u);
        let v1_1 = subgroupBroadcast(vl1, 1u);
        let k1_2 = subgroupBroadcast(kl2, 1u);
        let v1_2 = subgroupBroadcast(vl2, 1u);
        let k1_3 = subgroupBroadcast(kl3, 1u);
        let v1_3 = subgroupBroadcast(vl3, 1u);
        {
            var sv = qq0_0 * k1_0;
            sv = fma(qq0_1, k1_1, sv);
            sv = fma(qq0_2, k1_2, sv);
            sv = fma(qq0_3, k1_3, sv);
            var dp = go0_0 * v1_0;
            dp = fma(go0_1, v1_1, dp);
            dp = fma(go0_2, v1_2, dp);
            dp = fma(go0_3, v1_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k1_0, g0_0);
            g0_1 = fma(ds, k1_1, g0_1);
            g0_2 = fma(ds, k1_2, g0_2);
            g0_3 = fma(ds, k1_3, g0_3);
        }
        {
            var sv = qq1_0 * k1_0;
            sv = fma(qq1_1, k1_1, sv);
            sv = fma(qq1_2, k1_2, sv);
            sv = fma(qq1_3, k1_3, sv);
            var dp = go1_0 * v1_0;
            dp = fma(go1_1, v1_1, dp);
            dp = fma(go1_2, v1_2, dp);
            dp = fma(go1_3, v1_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k1_0, g1_0);
            g1_1 = fma(ds, k1_1, g1_1);
            g1_2 = fma(ds, k1_2, g1_2);
            g1_3 = fma(ds, k1_3, g1_3);
        }
        let k2_0 = subgroupBroadcast(kl0, 2u);
        let v2_0 = subgroupBroadcast(vl0, 2u);
        let k2_1 = subgroupBroadcast(kl1, 2u);
        let v2_1 = subgroupBroadcast(vl1, 2u);
        let k2_2 = subgroupBroadcast(kl2, 2u);
        let v2_2 = subgroupBroadcast(vl2, 2u);
        let k2_3 = subgroupBroadcast(kl3, 2u);
        let v2_3 = subgroupBroadcast(vl3, 2u);
        {
            var sv = qq0_0 * k2_0;
            sv = fma(qq0_1, k2_1, sv);
            sv = fma(qq0_2, k2_2, sv);
            sv = fma(qq0_3, k2_3, sv);
            var dp = go0_0 * v2_0;
            dp = fma(go0_1, v2_1, dp);
            dp = fma(go0_2, v2_2, dp);
            dp = fma(go0_3, v2_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k2_0, g0_0);
            g0_1 = fma(ds, k2_1, g0_1);
            g0_2 = fma(ds, k2_2, g0_2);
            g0_3 = fma(ds, k2_3, g0_3);
        }
        {
            var sv = qq1_0 * k2_0;
            sv = fma(qq1_1, k2_1, sv);
            sv = fma(qq1_2, k2_2, sv);
            sv = fma(qq1_3, k2_3, sv);
            var dp = go1_0 * v2_0;
            dp = fma(go1_1, v2_1, dp);
            dp = fma(go1_2, v2_2, dp);
            dp = fma(go1_3, v2_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k2_0, g1_0);
            g1_1 = fma(ds, k2_1, g1_1);
            g1_2 = fma(ds, k2_2, g1_2);
            g1_3 = fma(ds, k2_3, g1_3);
        }
        let k3_0 = subgroupBroadcast(kl0, 3u);
        let v3_0 = subgroupBroadcast(vl0, 3u);
        let k3_1 = subgroupBroadcast(kl1, 3u);
        let v3_1 = subgroupBroadcast(vl1, 3u);
        let k3_2 = subgroupBroadcast(kl2, 3u);
        let v3_2 = subgroupBroadcast(vl2, 3u);
        let k3_3 = subgroupBroadcast(kl3, 3u);
        let v3_3 = subgroupBroadcast(vl3, 3u);
        {
            var sv = qq0_0 * k3_0;
            sv = fma(qq0_1, k3_1, sv);
            sv = fma(qq0_2, k3_2, sv);
            sv = fma(qq0_3, k3_3, sv);
            var dp = go0_0 * v3_0;
            dp = fma(go0_1, v3_1, dp);
            dp = fma(go0_2, v3_2, dp);
            dp = fma(go0_3, v3_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k3_0, g0_0);
            g0_1 = fma(ds, k3_1, g0_1);
            g0_2 = fma(ds, k3_2, g0_2);
            g0_3 = fma(ds, k3_3, g0_3);
        }
        {
            var sv = qq1_0 * k3_0;
            sv = fma(qq1_1, k3_1, sv);
            sv = fma(qq1_2, k3_2, sv);
            sv = fma(qq1_3, k3_3, sv);
            var dp = go1_0 * v3_0;
            dp = fma(go1_1, v3_1, dp);
            dp = fma(go1_2, v3_2, dp);
            dp = fma(go1_3, v3_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k3_0, g1_0);
            g1_1 = fma(ds, k3_1, g1_1);
            g1_2 = fma(ds, k3_2, g1_2);
            g1_3 = fma(ds, k3_3, g1_3);
        }
        let k4_0 = subgroupBroadcast(kl0, 4u);
        let v4_0 = subgroupBroadcast(vl0, 4u);
        let k4_1 = subgroupBroadcast(kl1, 4u);
        let v4_1 = subgroupBroadcast(vl1, 4u);
        let k4_2 = subgroupBroadcast(kl2, 4u);
        let v4_2 = subgroupBroadcast(vl2, 4u);
        let k4_3 = subgroupBroadcast(kl3, 4u);
        let v4_3 = subgroupBroadcast(vl3, 4u);
        {
            var sv = qq0_0 * k4_0;
            sv = fma(qq0_1, k4_1, sv);
            sv = fma(qq0_2, k4_2, sv);
            sv = fma(qq0_3, k4_3, sv);
            var dp = go0_0 * v4_0;
            dp = fma(go0_1, v4_1, dp);
            dp = fma(go0_2, v4_2, dp);
            dp = fma(go0_3, v4_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k4_0, g0_0);
            g0_1 = fma(ds, k4_1, g0_1);
            g0_2 = fma(ds, k4_2, g0_2);
            g0_3 = fma(ds, k4_3, g0_3);
        }
        {
            var sv = qq1_0 * k4_0;
            sv = fma(qq1_1, k4_1, sv);
            sv = fma(qq1_2, k4_2, sv);
            sv = fma(qq1_3, k4_3, sv);
            var dp = go1_0 * v4_0;
            dp = fma(go1_1, v4_1, dp);
            dp = fma(go1_2, v4_2, dp);
            dp = fma(go1_3, v4_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k4_0, g1_0);
            g1_1 = fma(ds, k4_1, g1_1);
            g1_2 = fma(ds, k4_2, g1_2);
            g1_3 = fma(ds, k4_3, g1_3);
        }
        let k5_0 = subgroupBroadcast(kl0, 5u);
        let v5_0 = subgroupBroadcast(vl0, 5u);
        let k5_1 = subgroupBroadcast(kl1, 5u);
        let v5_1 = subgroupBroadcast(vl1, 5u);
        let k5_2 = subgroupBroadcast(kl2, 5u);
        let v5_2 = subgroupBroadcast(vl2, 5u);
        let k5_3 = subgroupBroadcast(kl3, 5u);
        let v5_3 = subgroupBroadcast(vl3, 5u);
        {
            var sv = qq0_0 * k5_0;
            sv = fma(qq0_1, k5_1, sv);
            sv = fma(qq0_2, k5_2, sv);
            sv = fma(qq0_3, k5_3, sv);
            var dp = go0_0 * v5_0;
            dp = fma(go0_1, v5_1, dp);
            dp = fma(go0_2, v5_2, dp);
            dp = fma(go0_3, v5_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k5_0, g0_0);
            g0_1 = fma(ds, k5_1, g0_1);
            g0_2 = fma(ds, k5_2, g0_2);
            g0_3 = fma(ds, k5_3, g0_3);
        }
        {
            var sv = qq1_0 * k5_0;
            sv = fma(qq1_1, k5_1, sv);
            sv = fma(qq1_2, k5_2, sv);
            sv = fma(qq1_3, k5_3, sv);
            var dp = go1_0 * v5_0;
            dp = fma(go1_1, v5_1, dp);
            dp = fma(go1_2, v5_2, dp);
            dp = fma(go1_3, v5_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k5_0, g1_0);
            g1_1 = fma(ds, k5_1, g1_1);
            g1_2 = fma(ds, k5_2, g1_2);
            g1_3 = fma(ds, k5_3, g1_3);
        }
        let k6_0 = subgroupBroadcast(kl0, 6u);
        let v6_0 = subgroupBroadcast(vl0, 6u);
        let k6_1 = subgroupBroadcast(kl1, 6u);
        let v6_1 = subgroupBroadcast(vl1, 6u);
        let k6_2 = subgroupBroadcast(kl2, 6u);
        let v6_2 = subgroupBroadcast(vl2, 6u);
        let k6_3 = subgroupBroadcast(kl3, 6u);
        let v6_3 = subgroupBroadcast(vl3, 6u);
        {
            var sv = qq0_0 * k6_0;
            sv = fma(qq0_1, k6_1, sv);
            sv = fma(qq0_2, k6_2, sv);
            sv = fma(qq0_3, k6_3, sv);
            var dp = go0_0 * v6_0;
            dp = fma(go0_1, v6_1, dp);
            dp = fma(go0_2, v6_2, dp);
            dp = fma(go0_3, v6_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k6_0, g0_0);
            g0_1 = fma(ds, k6_1, g0_1);
            g0_2 = fma(ds, k6_2, g0_2);
            g0_3 = fma(ds, k6_3, g0_3);
        }
        {
            var sv = qq1_0 * k6_0;
            sv = fma(qq1_1, k6_1, sv);
            sv = fma(qq1_2, k6_2, sv);
            sv = fma(qq1_3, k6_3, sv);
            var dp = go1_0 * v6_0;
            dp = fma(go1_1, v6_1, dp);
            dp = fma(go1_2, v6_2, dp);
            dp = fma(go1_3, v6_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k6_0, g1_0);
            g1_1 = fma(ds, k6_1, g1_1);
            g1_2 = fma(ds, k6_2, g1_2);
            g1_3 = fma(ds, k6_3, g1_3);
        }
        let k7_0 = subgroupBroadcast(kl0, 7u);
        let v7_0 = subgroupBroadcast(vl0, 7u);
        let k7_1 = subgroupBroadcast(kl1, 7u);
        let v7_1 = subgroupBroadcast(vl1, 7u);
        let k7_2 = subgroupBroadcast(kl2, 7u);
        let v7_2 = subgroupBroadcast(vl2, 7u);
        let k7_3 = subgroupBroadcast(kl3, 7u);
        let v7_3 = subgroupBroadcast(vl3, 7u);
        {
            var sv = qq0_0 * k7_0;
            sv = fma(qq0_1, k7_1, sv);
            sv = fma(qq0_2, k7_2, sv);
            sv = fma(qq0_3, k7_3, sv);
            var dp = go0_0 * v7_0;
            dp = fma(go0_1, v7_1, dp);
            dp = fma(go0_2, v7_2, dp);
            dp = fma(go0_3, v7_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k7_0, g0_0);
            g0_1 = fma(ds, k7_1, g0_1);
            g0_2 = fma(ds, k7_2, g0_2);
            g0_3 = fma(ds, k7_3, g0_3);
        }
        {
            var sv = qq1_0 * k7_0;
            sv = fma(qq1_1, k7_1, sv);
            sv = fma(qq1_2, k7_2, sv);
            sv = fma(qq1_3, k7_3, sv);
            var dp = go1_0 * v7_0;
            dp = fma(go1_1, v7_1, dp);
            dp = fma(go1_2, v7_2, dp);
            dp = fma(go1_3, v7_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k7_0, g1_0);
            g1_1 = fma(ds, k7_1, g1_1);
            g1_2 = fma(ds, k7_2, g1_2);
            g1_3 = fma(ds, k7_3, g1_3);
        }
    }
    if (lq0 < p.l) {
        out4[qi0 * 4u + 0u] = g0_0;
        out4[qi0 * 4u + 1u] = g0_1;
        out4[qi0 * 4u + 2u] = g0_2;
        out4[qi0 * 4u + 3u] = g0_3;
    }
    if (lq1 < p.l) {
        out4[qi1 * 4u + 0u] = g1_0;
        out4[qi1 * 4u + 1u] = g1_1;
        out4[qi1 * 4u + 2u] = g1_2;
        out4[qi1 * 4u + 3u] = g1_3;
    }
}

@compute @workgroup_size(8)
fn backward_kv_sg_4(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let lane = lid.x;
    let r0 = wid.x * 16u;
    let sq0 = r0 + 0u + lane;
    let sc0 = min(sq0, p.s - 1u);
    let ki0 = bh * p.s + sc0;
    let kk0_0 = k4[ki0 * 4u + 0u] * p.scale;
    let vv0_0 = v4[ki0 * 4u + 0u];
    var dk0_0 = vec4<f32>(0.0);
    var dv0_0 = vec4<f32>(0.0);
    let kk0_1 = k4[ki0 * 4u + 1u] * p.scale;
    let vv0_1 = v4[ki0 * 4u + 1u];
    var dk0_1 = vec4<f32>(0.0);
    var dv0_1 = vec4<f32>(0.0);
    let kk0_2 = k4[ki0 * 4u + 2u] * p.scale;
    let vv0_2 = v4[ki0 * 4u + 2u];
    var dk0_2 = vec4<f32>(0.0);
    var dv0_2 = vec4<f32>(0.0);
    let kk0_3 = k4[ki0 * 4u + 3u] * p.scale;
    let vv0_3 = v4[ki0 * 4u + 3u];
    var dk0_3 = vec4<f32>(0.0);
    var dv0_3 = vec4<f32>(0.0);
    let sq1 = r0 + 8u + lane;
    let sc1 = min(sq1, p.s - 1u);
    let ki1 = bh * p.s + sc1;
    let kk1_0 = k4[ki1 * 4u + 0u] * p.scale;
    let vv1_0 = v4[ki1 * 4u + 0u];
    var dk1_0 = vec4<f32>(0.0);
    var dv1_0 = vec4<f32>(0.0);
    let kk1_1 = k4[ki1 * 4u + 1u] * p.scale;
    let vv1_1 = v4[ki1 * 4u + 1u];
    var dk1_1 = vec4<f32>(0.0);
    var dv1_1 = vec4<f32>(0.0);
    let kk1_2 = k4[ki1 * 4u + 2u] * p.scale;
    let vv1_2 = v4[ki1 * 4u + 2u];
    var dk1_2 = vec4<f32>(0.0);
    var dv1_2 = vec4<f32>(0.0);
    let kk1_3 = k4[ki1 * 4u + 3u] * p.scale;
    let vv1_3 = v4[ki1 * 4u + 3u];
    var dk1_3 = vec4<f32>(0.0);
    var dv1_3 = vec4<f32>(0.0);
    var lstart = 0u;
    if (CAUSAL == 1u) { lstart = r0; }
    for (var l0 = lstart; l0 < p.l; l0 += 8u) {
        let ql = bh * p.l + min(l0 + lane, p.l - 1u);
        let lsel = b6[2u * ql];
        let ddl = b6[2u * ql + 1u];
        let ql0 = q4[ql * 4u + 0u];
        let gl0 = o4[ql * 4u + 0u];
        let ql1 = q4[ql * 4u + 1u];
        let gl1 = o4[ql * 4u + 1u];
        let ql2 = q4[ql * 4u + 2u];
        let gl2 = o4[ql * 4u + 2u];
        let ql3 = q4[ql * 4u + 3u];
        let gl3 = o4[ql * 4u + 3u];
        let lse0 = subgroupBroadcast(lsel, 0u);
        let dd0 = subgroupBroadcast(ddl, 0u);
        let q0_0 = subgroupBroadcast(ql0, 0u);
        let g0_0 = subgroupBroadcast(gl0, 0u);
        let q0_1 = subgroupBroadcast(ql1, 0u);
        let g0_1 = subgroupBroadcast(gl1, 0u);
        let q0_2 = subgroupBroadcast(ql2, 0u);
        let g0_2 = subgroupBroadcast(gl2, 0u);
        let q0_3 = subgroupBroadcast(ql3, 0u);
        let g0_3 = subgroupBroadcast(gl3, 0u);
        {
            var sv = q0_0 * kk0_0;
            sv = fma(q0_1, kk0_1, sv);
            sv = fma(q0_2, kk0_2, sv);
            sv = fma(q0_3, kk0_3, sv);
            var dp = g0_0 * vv0_0;
            dp = fma(g0_1, vv0_1, dp);
            dp = fma(g0_2, vv0_2, dp);
            dp = fma(g0_3, vv0_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (l0 + 0u >= p.l || (CAUSAL == 1u && sc0 > l0 + 0u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q0_0, dk0_0);
            dv0_0 = fma(pv, g0_0, dv0_0);
            dk0_1 = fma(ds, q0_1, dk0_1);
            dv0_1 = fma(pv, g0_1, dv0_1);
            dk0_2 = fma(ds, q0_2, dk0_2);
            dv0_2 = fma(pv, g0_2, dv0_2);
            dk0_3 = fma(ds, q0_3, dk0_3);
            dv0_3 = fma(pv, g0_3, dv0_3);
        }
        {
            var sv = q0_0 * kk1_0;
            sv = fma(q0_1, kk1_1, sv);
            sv = fma(q0_2, kk1_2, sv);
            sv = fma(q0_3, kk1_3, sv);
            var dp = g0_0 * vv1_0;
            dp = fma(g0_1, vv1_1, dp);
            dp = fma(g0_2, vv1_2, dp);
            dp = fma(g0_3, vv1_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (l0 + 0u >= p.l || (CAUSAL == 1u && sc1 > l0 + 0u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q0_0, dk1_0);
            dv1_0 = fma(pv, g0_0, dv1_0);
            dk1_1 = fma(ds, q0_1, dk1_1);
            dv1_1 = fma(pv, g0_1, dv1_1);
            dk1_2 = fma(ds, q0_2, dk1_2);
            dv1_2 = fma(pv, g0_2, dv1_2);
            dk1_3 = fma(ds, q0_3, dk1_3);
            dv1_3 = fma(pv, g0_3, dv1_3);
        }
        let lse1 = subgroupBroadcast(lsel, 1u);
        let dd1 = subgroupBroadcast(ddl, 1u);
        let q1_0 = subgroupBroadcast(ql0, 1u);
        let g1_0 = subgroupBroadcast(gl0, 1u);
        let q1_1 = subgroupBroadcast(ql1, 1u);
        let g1_1 = subgroupBroadcast(gl1, 1u);
        let q1_2 = subgroupBroadcast(ql2, 1u);
        let g1_2 = subgroupBroadcast(gl2, 1u);
        let q1_3 = subgroupBroadcast(ql3, 1u);
        let g1_3 = subgroupBroadcast(gl3, 1u);
        {
            var sv = q1_0 * kk0_0;
            sv = fma(q1_1, kk0_1, sv);
            sv = fma(q1_2, kk0_2, sv);
            sv = fma(q1_3, kk0_3, sv);
            var dp = g1_0 * vv0_0;
            dp = fma(g1_1, vv0_1, dp);
            dp = fma(g1_2, vv0_2, dp);
            dp = fma(g1_3, vv0_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (l0 + 1u >= p.l || (CAUSAL == 1u && sc0 > l0 + 1u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q1_0, dk0_0);
            dv0_0 = fma(pv, g1_0, dv0_0);
            dk0_1 = fma(ds, q1_1, dk0_1);
            dv0_1 = fma(pv, g1_1, dv0_1);
            dk0_2 = fma(ds, q1_2, dk0_2);
            dv0_2 = fma(pv, g1_2, dv0_2);
            dk0_3 = fma(ds, q1_3, dk0_3);
            dv0_3 = fma(pv, g1_3, dv0_3);
        }
        {
            var sv = q1_0 * kk1_0;
            sv = fma(q1_1, kk1_1, sv);
            sv = fma(q1_2, kk1_2, sv);
            sv = fma(q1_3, kk1_3, sv);
            var dp = g1_0 * vv1_0;
            dp = fma(g1_1, vv1_1, dp);
            dp = fma(g1_2, vv1_2, dp);
            dp = fma(g1_3, vv1_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (l0 + 1u >= p.l || (CAUSAL == 1u && sc1 > l0 + 1u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q1_0, dk1_0);
            dv1_0 = fma(pv, g1_0, dv1_0);
            dk1_1 = fma(ds, q1_1, dk1_1);
            dv1_1 = fma(pv, g1_1, dv1_1);
            dk1_2 = fma(ds, q1_2, dk1_2);
            dv1_2 = fma(pv, g1_2, dv1_2);
            dk1_3 = fma(ds, q1_3, dk1_3);
            dv1_3 = fma(pv, g1_3, dv1_3);
        }
        let lse2 = subgroupBroadcast(lsel, 2u);
        let dd2 = subgroupBroadcast(ddl, 2u);
        let q2_0 = subgroupBroadcast(ql0, 2u);
        let g2_0 = subgroupBroadcast(gl0, 2u);
        let q2_1 = subgroupBroadcast(ql1, 2u);
        let g2_1 = subgroupBroadcast(gl1, 2u);
        let q2_2 = subgroupBroadcast(ql2, 2u);
        let g2_2 = subgroupBroadcast(gl2, 2u);
        let q2_3 = subgroupBroadcast(ql3, 2u);
        let g2_3 = subgroupBroadcast(gl3, 2u);
        {
            var sv = q2_0 * kk0_0;
            sv = fma(q2_1, kk0_1, sv);
            sv = fma(q2_2, kk0_2, sv);
            sv = fma(q2_3, kk0_3, sv);
            var dp = g2_0 * vv0_0;
            dp = fma(g2_1, vv0_1, dp);
            dp = fma(g2_2, vv0_2, dp);
            dp = fma(g2_3, vv0_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse2);
            if (l0 + 2u >= p.l || (CAUSAL == 1u && sc0 > l0 + 2u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd2) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q2_0, dk0_0);
            dv0_0 = fma(pv, g2_0, dv0_0);
            dk0_1 = fma(ds, q2_1, dk0_1);
            dv0_1 = fma(pv, g2_1, dv0_1);
            dk0_2 = fma(ds, q2_2, dk0_2);
            dv0_2 = fma(pv, g2_2, dv0_2);
            dk0_3 = fma(ds, q2_3, dk0_3);
            dv0_3 = fma(pv, g2_3, dv0_3);
        }
        {
            var sv = q2_0 * kk1_0;
            sv = fma(q2_1, kk1_1, sv);
            sv = fma(q2_2, kk1_2, sv);
            sv = fma(q2_3, kk1_3, sv);
            var dp = g2_0 * vv1_0;
            dp = fma(g2_1, vv1_1, dp);
            dp = fma(g2_2, vv1_2, dp);
            dp = fma(g2_3, vv1_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse2);
            if (l0 + 2u >= p.l || (CAUSAL == 1u && sc1 > l0 + 2u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd2) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q2_0, dk1_0);
            dv1_0 = fma(pv, g2_0, dv1_0);
            dk1_1 = fma(ds, q2_1, dk1_1);
            dv1_1 = fma(pv, g2_1, dv1_1);
            dk1_2 = fma(ds, q2_2, dk1_2);
            dv1_2 = fma(pv, g2_2, dv1_2);
            dk1_3 = fma(ds, q2_3, dk1_3);
            dv1_3 = fma(pv, g2_3, dv1_3);
        }
        let lse3 = subgroupBroadcast(lsel, 3u);
        let dd3 = subgroupBroadcast(ddl, 3u);
        let q3_0 = subgroupBroadcast(ql0, 3u);
        let g3_0 = subgroupBroadcast(gl0, 3u);
        let q3_1 = subgroupBroadcast(ql1, 3u);
        let g3_1 = subgroupBroadcast(gl1, 3u);
        let q3_2 = subgroupBroadcast(ql2, 3u);
        let g3_2 = subgroupBroadcast(gl2, 3u);
        let q3_3 = subgroupBroadcast(ql3, 3u);
        let g3_3 = subgroupBroadcast(gl3, 3u);
        {
            var sv = q3_0 * kk0_0;
            sv = fma(q3_1, kk0_1, sv);
            sv = fma(q3_2, kk0_2, sv);
            sv = fma(q3_3, kk0_3, sv);
            var dp = g3_0 * vv0_0;
            dp = fma(g3_1, vv0_1, dp);
            dp = fma(g3_2, vv0_2, dp);
            dp = fma(g3_3, vv0_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse3);
            if (l0 + 3u >= p.l || (CAUSAL == 1u && sc0 > l0 + 3u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd3) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q3_0, dk0_0);
            dv0_0 = fma(pv, g3_0, dv0_0);
            dk0_1 = fma(ds, q3_1, dk0_1);
            dv0_1 = fma(pv, g3_1, dv0_1);
            dk0_2 = fma(ds, q3_2, dk0_2);
            dv0_2 = fma(pv, g3_2, dv0_2);
            dk0_3 = fma(ds, q3_3, dk0_3);
            dv0_3 = fma(pv, g3_3, dv0_3);
        }
        {
            var sv = q3_0 * kk1_0;
            sv = fma(q3_1, kk1_1, sv);
            sv = fma(q3_2, kk1_2, sv);
            sv = fma(q3_3, kk1_3, sv);
            var dp = g3_0 * vv1_0;
            dp = fma(g3_1, vv1_1, dp);
            dp = fma(g3_2, vv1_2, dp);
            dp = fma(g3_3, vv1_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse3);
            if (l0 + 3u >= p.l || (CAUSAL == 1u && sc1 > l0 + 3u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd3) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q3_0, dk1_0);
            dv1_0 = fma(pv, g3_0, dv1_0);
            dk1_1 = fma(ds, q3_1, dk1_1);
            dv1_1 = fma(pv, g3_1, dv1_1);
            dk1_2 = fma(ds, q3_2, dk1_2);
            dv1_2 = fma(pv, g3_2, dv1_2);
            dk1_3 = fma(ds, q3_3, dk1_3);
            dv1_3 = fma(pv, g3_3, dv1_3);
        }
        let lse4 = subgroupBroadcast(lsel, 4u);
        let dd4 = subgroupBroadcast(ddl, 4u);
        let q4_0 = subgroupBroadcast(ql0, 4u);
        let g4_0 = subgroupBroadcast(gl0, 4u);
        let q4_1 = subgroupBroadcast(ql1, 4u);
        let g4_1 = subgroupBroadcast(gl1, 4u);
        let q4_2 = subgroupBroadcast(ql2, 4u);
        let g4_2 = subgroupBroadcast(gl2, 4u);
        let q4_3 = subgroupBroadcast(ql3, 4u);
        let g4_3 = subgroupBroadcast(gl3, 4u);
        {
            var sv = q4_0 * kk0_0;
            sv = fma(q4_1, kk0_1, sv);
            sv = fma(q4_2, kk0_2, sv);
            sv = fma(q4_3, kk0_3, sv);
            var dp = g4_0 * vv0_0;
            dp = fma(g4_1, vv0_1, dp);
            dp = fma(g4_2, vv0_2, dp);
            dp = fma(g4_3, vv0_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse4);
            if (l0 + 4u >= p.l || (CAUSAL == 1u && sc0 > l0 + 4u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd4) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q4_0, dk0_0);
            dv0_0 = fma(pv, g4_0, dv0_0);
            dk0_1 = fma(ds, q4_1, dk0_1);
            dv0_1 = fma(pv, g4_1, dv0_1);
            dk0_2 = fma(ds, q4_2, dk0_2);
            dv0_2 = fma(pv, g4_2, dv0_2);
            dk0_3 = fma(ds, q4_3, dk0_3);
            dv0_3 = fma(pv, g4_3, dv0_3);
        }
        {
            var sv = q4_0 * kk1_0;
            sv = fma(q4_1, kk1_1, sv);
            sv = fma(q4_2, kk1_2, sv);
            sv = fma(q4_3, kk1_3, sv);
            var dp = g4_0 * vv1_0;
            dp = fma(g4_1, vv1_1, dp);
            dp = fma(g4_2, vv1_2, dp);
            dp = fma(g4_3, vv1_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse4);
            if (l0 + 4u >= p.l || (CAUSAL == 1u && sc1 > l0 + 4u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd4) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q4_0, dk1_0);
            dv1_0 = fma(pv, g4_0, dv1_0);
            dk1_1 = fma(ds, q4_1, dk1_1);
            dv1_1 = fma(pv, g4_1, dv1_1);
            dk1_2 = fma(ds, q4_2, dk1_2);
            dv1_2 = fma(pv, g4_2, dv1_2);
            dk1_3 = fma(ds, q4_3, dk1_3);
            dv1_3 = fma(pv, g4_3, dv1_3);
        }
        let lse5 = subgroupBroadcast(lsel, 5u);
        let dd5 = subgroupBroadcast(ddl, 5u);
        let q5_0 = subgroupBroadcast(ql0, 5u);
        let g5_0 = subgroupBroadcast(gl0, 5u);
        let q5_1 = subgroupBroadcast(ql1, 5u);
        let g5_1 = subgroupBroadcast(gl1, 5u);
        let q5_2 = subgroupBroadcast(ql2, 5u);
        let g5_2 = subgroupBroadcast(gl2, 5u);
        let q5_3 = subgroupBroadcast(ql3, 5u);
        let g5_3 = subgroupBroadcast(gl3, 5u);
        {
            var sv = q5_0 * kk0_0;
            sv = fma(q5_1, kk0_1, sv);
            sv = fma(q5_2, kk0_2, sv);
            sv = fma(q5_3, kk0_3, sv);
            var dp = g5_0 * vv0_0;
            dp = fma(g5_1, vv0_1, dp);
            dp = fma(g5_2, vv0_2, dp);
            dp = fma(g5_3, vv0_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse5);
            if (l0 + 5u >= p.l || (CAUSAL == 1u && sc0 > l0 + 5u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd5) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q5_0, dk0_0);
            dv0_0 = fma(pv, g5_0, dv0_0);
            dk0_1 = fma(ds, q5_1, dk0_1);
            dv0_1 = fma(pv, g5_1, dv0_1);
            dk0_2 = fma(ds, q5_2, dk0_2);
            dv0_2 = fma(pv, g5_2, dv0_2);
            dk0_3 = fma(ds, q5_3, dk0_3);
            dv0_3 = fma(pv, g5_3, dv0_3);
        }
        {
            var sv = q5_0 * kk1_0;
            sv = fma(q5_1, kk1_1, sv);
            sv = fma(q5_2, kk1_2, sv);
            sv = fma(q5_3, kk1_3, sv);
            var dp = g5_0 * vv1_0;
            dp = fma(g5_1, vv1_1, dp);
            dp = fma(g5_2, vv1_2, dp);
            dp = fma(g5_3, vv1_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse5);
            if (l0 + 5u >= p.l || (CAUSAL == 1u && sc1 > l0 + 5u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd5) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q5_0, dk1_0);
            dv1_0 = fma(pv, g5_0, dv1_0);
            dk1_1 = fma(ds, q5_1, dk1_1);
            dv1_1 = fma(pv, g5_1, dv1_1);
            dk1_2 = fma(ds, q5_2, dk1_2);
            dv1_2 = fma(pv, g5_2, dv1_2);
            dk1_3 = fma(ds, q5_3, dk1_3);
            dv1_3 = fma(pv, g5_3, dv1_3);
        }
        let lse6 = subgroupBroadcast(lsel, 6u);
        let dd6 = subgroupBroadcast(ddl, 6u);
        let q6_0 = subgroupBroadcast(ql0, 6u);
        let g6_0 = subgroupBroadcast(gl0, 6u);
        let q6_1 = subgroupBroadcast(ql1, 6u);
        let g6_1 = subgroupBroadcast(gl1, 6u);
        let q6_2 = subgroupBroadcast(ql2, 6u);
        let g6_2 = subgroupBroadcast(gl2, 6u);
        let q6_3 = subgroupBroadcast(ql3, 6u);
        let g6_3 = subgroupBroadcast(gl3, 6u);
        {
            var sv = q6_0 * kk0_0;
            sv = fma(q6_1, kk0_1, sv);
            sv = fma(q6_2, kk0_2, sv);
            sv = fma(q6_3, kk0_3, sv);
            var dp = g6_0 * vv0_0;
            dp = fma(g6_1, vv0_1, dp);
            dp = fma(g6_2, vv0_2, dp);
            dp = fma(g6_3, vv0_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse6);
            if (l0 + 6u >= p.l || (CAUSAL == 1u && sc0 > l0 + 6u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd6) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q6_0, dk0_0);
            dv0_0 = fma(pv, g6_0, dv0_0);
            dk0_1 = fma(ds, q6_1, dk0_1);
            dv0_1 = fma(pv, g6_1, dv0_1);
            dk0_2 = fma(ds, q6_2, dk0_2);
            dv0_2 = fma(pv, g6_2, dv0_2);
            dk0_3 = fma(ds, q6_3, dk0_3);
            dv0_3 = fma(pv, g6_3, dv0_3);
        }
        {
            var sv = q6_0 * kk1_0;
            sv = fma(q6_1, kk1_1, sv);
            sv = fma(q6_2, kk1_2, sv);
            sv = fma(q6_3, kk1_3, sv);
            var dp = g6_0 * vv1_0;
            dp = fma(g6_1, vv1_1, dp);
            dp = fma(g6_2, vv1_2, dp);
            dp = fma(g6_3, vv1_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse6);
            if (l0 + 6u >= p.l || (CAUSAL == 1u && sc1 > l0 + 6u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd6) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q6_0, dk1_0);
            dv1_0 = fma(pv, g6_0, dv1_0);
            dk1_1 = fma(ds, q6_1, dk1_1);
            dv1_1 = fma(pv, g6_1, dv1_1);
            dk1_2 = fma(ds, q6_2, dk1_2);
            dv1_2 = fma(pv, g6_2, dv1_2);
            dk1_3 = fma(ds, q6_3, dk1_3);
            dv1_3 = fma(pv, g6_3, dv1_3);
        }
        let lse7 = subgroupBroadcast(lsel, 7u);
        let dd7 = subgroupBroadcast(ddl, 7u);
        let q7_0 = subgroupBroadcast(ql0, 7u);
        let g7_0 = subgroupBroadcast(gl0, 7u);
        let q7_1 = subgroupBroadcast(ql1, 7u);
        let g7_1 = subgroupBroadcast(gl1, 7u);
        let q7_2 = subgroupBroadcast(ql2, 7u);
        let g7_2 = subgroupBroadcast(gl2, 7u);
        let q7_3 = subgroupBroadcast(ql3, 7u);
        let g7_3 = subgroupBroadcast(gl3, 7u);
        {
            var sv = q7_0 * kk0_0;
            sv = fma(q7_1, kk0_1, sv);
            sv = fma(q7_2, kk0_2, sv);
            sv = fma(q7_3, kk0_3, sv);
            var dp = g7_0 * vv0_0;
            dp = fma(g7_1, vv0_1, dp);
            dp = fma(g7_2, vv0_2, dp);
            dp = fma(g7_3, vv0_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse7);
            if (l0 + 7u >= p.l || (CAUSAL == 1u && sc0 > l0 + 7u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd7) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q7_0, dk0_0);
            dv0_0 = fma(pv, g7_0, dv0_0);
            dk0_1 = fma(ds, q7_1, dk0_1);
            dv0_1 = fma(pv, g7_1, dv0_1);
            dk0_2 = fma(ds, q7_2, dk0_2);
            dv0_2 = fma(pv, g7_2, dv0_2);
            dk0_3 = fma(ds, q7_3, dk0_3);
            dv0_3 = fma(pv, g7_3, dv0_3);
        }
        {
            var sv = q7_0 * kk1_0;
            sv = fma(q7_1, kk1_1, sv);
            sv = fma(q7_2, kk1_2, sv);
            sv = fma(q7_3, kk1_3, sv);
            var dp = g7_0 * vv1_0;
            dp = fma(g7_1, vv1_1, dp);
            dp = fma(g7_2, vv1_2, dp);
            dp = fma(g7_3, vv1_3, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse7);
            if (l0 + 7u >= p.l || (CAUSAL == 1u && sc1 > l0 + 7u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd7) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q7_0, dk1_0);
            dv1_0 = fma(pv, g7_0, dv1_0);
            dk1_1 = fma(ds, q7_1, dk1_1);
            dv1_1 = fma(pv, g7_1, dv1_1);
            dk1_2 = fma(ds, q7_2, dk1_2);
            dv1_2 = fma(pv, g7_2, dv1_2);
            dk1_3 = fma(ds, q7_3, dk1_3);
            dv1_3 = fma(pv, g7_3, dv1_3);
        }
    }
    let vo = p.b * p.h * p.s * 4u;
    if (sq0 < p.s) {
        out4[ki0 * 4u + 0u] = dk0_0;
        out4[vo + ki0 * 4u + 0u] = dv0_0;
        out4[ki0 * 4u + 1u] = dk0_1;
        out4[vo + ki0 * 4u + 1u] = dv0_1;
        out4[ki0 * 4u + 2u] = dk0_2;
        out4[vo + ki0 * 4u + 2u] = dv0_2;
        out4[ki0 * 4u + 3u] = dk0_3;
        out4[vo + ki0 * 4u + 3u] = dv0_3;
    }
    if (sq1 < p.s) {
        out4[ki1 * 4u + 0u] = dk1_0;
        out4[vo + ki1 * 4u + 0u] = dv1_0;
        out4[ki1 * 4u + 1u] = dk1_1;
        out4[vo + ki1 * 4u + 1u] = dv1_1;
        out4[ki1 * 4u + 2u] = dk1_2;
        out4[vo + ki1 * 4u + 2u] = dv1_2;
        out4[ki1 * 4u + 3u] = dk1_3;
        out4[vo + ki1 * 4u + 3u] = dv1_3;
    }
}

@compute @workgroup_size(8)
fn forward_sg_8(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let lane = lid.x;
    let r0 = wid.x * 32u;
    let lq0 = r0 + 0u + lane;
    let lc0 = min(lq0, p.l - 1u);
    let qb0 = (bh * p.l + lc0) * 8u;
    let qq0_0 = q4[qb0 + 0u] * p.scale;
    var a0_0 = vec4<f32>(0.0);
    let qq0_1 = q4[qb0 + 1u] * p.scale;
    var a0_1 = vec4<f32>(0.0);
    let qq0_2 = q4[qb0 + 2u] * p.scale;
    var a0_2 = vec4<f32>(0.0);
    let qq0_3 = q4[qb0 + 3u] * p.scale;
    var a0_3 = vec4<f32>(0.0);
    let qq0_4 = q4[qb0 + 4u] * p.scale;
    var a0_4 = vec4<f32>(0.0);
    let qq0_5 = q4[qb0 + 5u] * p.scale;
    var a0_5 = vec4<f32>(0.0);
    let qq0_6 = q4[qb0 + 6u] * p.scale;
    var a0_6 = vec4<f32>(0.0);
    let qq0_7 = q4[qb0 + 7u] * p.scale;
    var a0_7 = vec4<f32>(0.0);
    var m0 = NEG_INF;
    var sum0 = 0.0;
    let lq1 = r0 + 8u + lane;
    let lc1 = min(lq1, p.l - 1u);
    let qb1 = (bh * p.l + lc1) * 8u;
    let qq1_0 = q4[qb1 + 0u] * p.scale;
    var a1_0 = vec4<f32>(0.0);
    let qq1_1 = q4[qb1 + 1u] * p.scale;
    var a1_1 = vec4<f32>(0.0);
    let qq1_2 = q4[qb1 + 2u] * p.scale;
    var a1_2 = vec4<f32>(0.0);
    let qq1_3 = q4[qb1 + 3u] * p.scale;
    var a1_3 = vec4<f32>(0.0);
    let qq1_4 = q4[qb1 + 4u] * p.scale;
    var a1_4 = vec4<f32>(0.0);
    let qq1_5 = q4[qb1 + 5u] * p.scale;
    var a1_5 = vec4<f32>(0.0);
    let qq1_6 = q4[qb1 + 6u] * p.scale;
    var a1_6 = vec4<f32>(0.0);
    let qq1_7 = q4[qb1 + 7u] * p.scale;
    var a1_7 = vec4<f32>(0.0);
    var m1 = NEG_INF;
    var sum1 = 0.0;
    let lq2 = r0 + 16u + lane;
    let lc2 = min(lq2, p.l - 1u);
    let qb2 = (bh * p.l + lc2) * 8u;
    let qq2_0 = q4[qb2 + 0u] * p.scale;
    var a2_0 = vec4<f32>(0.0);
    let qq2_1 = q4[qb2 + 1u] * p.scale;
    var a2_1 = vec4<f32>(0.0);
    let qq2_2 = q4[qb2 + 2u] * p.scale;
    var a2_2 = vec4<f32>(0.0);
    let qq2_3 = q4[qb2 + 3u] * p.scale;
    var a2_3 = vec4<f32>(0.0);
    let qq2_4 = q4[qb2 + 4u] * p.scale;
    var a2_4 = vec4<f32>(0.0);
    let qq2_5 = q4[qb2 + 5u] * p.scale;
    var a2_5 = vec4<f32>(0.0);
    let qq2_6 = q4[qb2 + 6u] * p.scale;
    var a2_6 = vec4<f32>(0.0);
    let qq2_7 = q4[qb2 + 7u] * p.scale;
    var a2_7 = vec4<f32>(0.0);
    var m2 = NEG_INF;
    var sum2 = 0.0;
    let lq3 = r0 + 24u + lane;
    let lc3 = min(lq3, p.l - 1u);
    let qb3 = (bh * p.l + lc3) * 8u;
    let qq3_0 = q4[qb3 + 0u] * p.scale;
    var a3_0 = vec4<f32>(0.0);
    let qq3_1 = q4[qb3 + 1u] * p.scale;
    var a3_1 = vec4<f32>(0.0);
    let qq3_2 = q4[qb3 + 2u] * p.scale;
    var a3_2 = vec4<f32>(0.0);
    let qq3_3 = q4[qb3 + 3u] * p.scale;
    var a3_3 = vec4<f32>(0.0);
    let qq3_4 = q4[qb3 + 4u] * p.scale;
    var a3_4 = vec4<f32>(0.0);
    let qq3_5 = q4[qb3 + 5u] * p.scale;
    var a3_5 = vec4<f32>(0.0);
    let qq3_6 = q4[qb3 + 6u] * p.scale;
    var a3_6 = vec4<f32>(0.0);
    let qq3_7 = q4[qb3 + 7u] * p.scale;
    var a3_7 = vec4<f32>(0.0);
    var m3 = NEG_INF;
    var sum3 = 0.0;
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, r0 + 32u); }
    var s0_0 = 0.0; var s0_1 = 0.0; var s0_2 = 0.0; var s0_3 = 0.0; var s0_4 = 0.0; var s0_5 = 0.0; var s0_6 = 0.0; var s0_7 = 0.0; var s1_0 = 0.0; var s1_1 = 0.0; var s1_2 = 0.0; var s1_3 = 0.0; var s1_4 = 0.0; var s1_5 = 0.0; var s1_6 = 0.0; var s1_7 = 0.0; var s2_0 = 0.0; var s2_1 = 0.0; var s2_2 = 0.0; var s2_3 = 0.0; var s2_4 = 0.0; var s2_5 = 0.0; var s2_6 = 0.0; var s2_7 = 0.0; var s3_0 = 0.0; var s3_1 = 0.0; var s3_2 = 0.0; var s3_3 = 0.0; var s3_4 = 0.0; var s3_5 = 0.0; var s3_6 = 0.0; var s3_7 = 0.0;
    for (var s0 = 0u; s0 < send; s0 += 8u) {
        let kb = (bh * p.s + min(s0 + lane, p.s - 1u)) * 8u;
        let kl0 = k4[kb + 0u];
        let vl0 = v4[kb + 0u];
        let kl1 = k4[kb + 1u];
        let vl1 = v4[kb + 1u];
        let kl2 = k4[kb + 2u];
        let vl2 = v4[kb + 2u];
        let kl3 = k4[kb + 3u];
        let vl3 = v4[kb + 3u];
        let kl4 = k4[kb + 4u];
        let vl4 = v4[kb + 4u];
        let kl5 = k4[kb + 5u];
        let vl5 = v4[kb + 5u];
        let kl6 = k4[kb + 6u];
        let vl6 = v4[kb + 6u];
        let kl7 = k4[kb + 7u];
        let vl7 = v4[kb + 7u];
        let k0_0 = subgroupBroadcast(kl0, 0u);
        let k0_1 = subgroupBroadcast(kl1, 0u);
        let k0_2 = subgroupBroadcast(kl2, 0u);
        let k0_3 = subgroupBroadcast(kl3, 0u);
        let k0_4 = subgroupBroadcast(kl4, 0u);
        let k0_5 = subgroupBroadcast(kl5, 0u);
        let k0_6 = subgroupBroadcast(kl6, 0u);
        let k0_7 = subgroupBroadcast(kl7, 0u);
        {
            var dv = qq0_0 * k0_0;
            dv = fma(qq0_1, k0_1, dv);
            dv = fma(qq0_2, k0_2, dv);
            dv = fma(qq0_3, k0_3, dv);
            dv = fma(qq0_4, k0_4, dv);
            dv = fma(qq0_5, k0_5, dv);
            dv = fma(qq0_6, k0_6, dv);
            dv = fma(qq0_7, k0_7, dv);
            s0_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc0)) { s0_0 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k0_0;
            dv = fma(qq1_1, k0_1, dv);
            dv = fma(qq1_2, k0_2, dv);
            dv = fma(qq1_3, k0_3, dv);
            dv = fma(qq1_4, k0_4, dv);
            dv = fma(qq1_5, k0_5, dv);
            dv = fma(qq1_6, k0_6, dv);
            dv = fma(qq1_7, k0_7, dv);
            s1_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc1)) { s1_0 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k0_0;
            dv = fma(qq2_1, k0_1, dv);
            dv = fma(qq2_2, k0_2, dv);
            dv = fma(qq2_3, k0_3, dv);
            dv = fma(qq2_4, k0_4, dv);
            dv = fma(qq2_5, k0_5, dv);
            dv = fma(qq2_6, k0_6, dv);
            dv = fma(qq2_7, k0_7, dv);
            s2_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc2)) { s2_0 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k0_0;
            dv = fma(qq3_1, k0_1, dv);
            dv = fma(qq3_2, k0_2, dv);
            dv = fma(qq3_3, k0_3, dv);
            dv = fma(qq3_4, k0_4, dv);
            dv = fma(qq3_5, k0_5, dv);
            dv = fma(qq3_6, k0_6, dv);
            dv = fma(qq3_7, k0_7, dv);
            s3_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc3)) { s3_0 = NEG_INF; }
        }
        let k1_0 = subgroupBroadcast(kl0, 1u);
        let k1_1 = subgroupBroadcast(kl1, 1u);
        let k1_2 = subgroupBroadcast(kl2, 1u);
        let k1_3 = subgroupBroadcast(kl3, 1u);
        let k1_4 = subgroupBroadcast(kl4, 1u);
        let k1_5 = subgroupBroadcast(kl5, 1u);
        let k1_6 = subgroupBroadcast(kl6, 1u);
        let k1_7 = subgroupBroadcast(kl7, 1u);
        {
            var dv = qq0_0 * k1_0;
            dv = fma(qq0_1, k1_1, dv);
            dv = fma(qq0_2, k1_2, dv);
            dv = fma(qq0_3, k1_3, dv);
            dv = fma(qq0_4, k1_4, dv);
            dv = fma(qq0_5, k1_5, dv);
            dv = fma(qq0_6, k1_6, dv);
            dv = fma(qq0_7, k1_7, dv);
            s0_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc0)) { s0_1 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k1_0;
            dv = fma(qq1_1, k1_1, dv);
            dv = fma(qq1_2, k1_2, dv);
            dv = fma(qq1_3, k1_3, dv);
            dv = fma(qq1_4, k1_4, dv);
            dv = fma(qq1_5, k1_5, dv);
            dv = fma(qq1_6, k1_6, dv);
            dv = fma(qq1_7, k1_7, dv);
            s1_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc1)) { s1_1 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k1_0;
            dv = fma(qq2_1, k1_1, dv);
            dv = fma(qq2_2, k1_2, dv);
            dv = fma(qq2_3, k1_3, dv);
            dv = fma(qq2_4, k1_4, dv);
            dv = fma(qq2_5, k1_5, dv);
            dv = fma(qq2_6, k1_6, dv);
            dv = fma(qq2_7, k1_7, dv);
            s2_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc2)) { s2_1 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k1_0;
            dv = fma(qq3_1, k1_1, dv);
            dv = fma(qq3_2, k1_2, dv);
            dv = fma(qq3_3, k1_3, dv);
            dv = fma(qq3_4, k1_4, dv);
            dv = fma(qq3_5, k1_5, dv);
            dv = fma(qq3_6, k1_6, dv);
            dv = fma(qq3_7, k1_7, dv);
            s3_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc3)) { s3_1 = NEG_INF; }
        }
        let k2_0 = subgroupBroadcast(kl0, 2u);
        let k2_1 = subgroupBroadcast(kl1, 2u);
        let k2_2 = subgroupBroadcast(kl2, 2u);
        let k2_3 = subgroupBroadcast(kl3, 2u);
        let k2_4 = subgroupBroadcast(kl4, 2u);
        let k2_5 = subgroupBroadcast(kl5, 2u);
        let k2_6 = subgroupBroadcast(kl6, 2u);
        let k2_7 = subgroupBroadcast(kl7, 2u);
        {
            var dv = qq0_0 * k2_0;
            dv = fma(qq0_1, k2_1, dv);
            dv = fma(qq0_2, k2_2, dv);
            dv = fma(qq0_3, k2_3, dv);
            dv = fma(qq0_4, k2_4, dv);
            dv = fma(qq0_5, k2_5, dv);
            dv = fma(qq0_6, k2_6, dv);
            dv = fma(qq0_7, k2_7, dv);
            s0_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc0)) { s0_2 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k2_0;
            dv = fma(qq1_1, k2_1, dv);
            dv = fma(qq1_2, k2_2, dv);
            dv = fma(qq1_3, k2_3, dv);
            dv = fma(qq1_4, k2_4, dv);
            dv = fma(qq1_5, k2_5, dv);
            dv = fma(qq1_6, k2_6, dv);
            dv = fma(qq1_7, k2_7, dv);
            s1_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc1)) { s1_2 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k2_0;
            dv = fma(qq2_1, k2_1, dv);
            dv = fma(qq2_2, k2_2, dv);
            dv = fma(qq2_3, k2_3, dv);
            dv = fma(qq2_4, k2_4, dv);
            dv = fma(qq2_5, k2_5, dv);
            dv = fma(qq2_6, k2_6, dv);
            dv = fma(qq2_7, k2_7, dv);
            s2_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc2)) { s2_2 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k2_0;
            dv = fma(qq3_1, k2_1, dv);
            dv = fma(qq3_2, k2_2, dv);
            dv = fma(qq3_3, k2_3, dv);
            dv = fma(qq3_4, k2_4, dv);
            dv = fma(qq3_5, k2_5, dv);
            dv = fma(qq3_6, k2_6, dv);
            dv = fma(qq3_7, k2_7, dv);
            s3_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc3)) { s3_2 = NEG_INF; }
        }
        let k3_0 = subgroupBroadcast(kl0, 3u);
        let k3_1 = subgroupBroadcast(kl1, 3u);
        let k3_2 = subgroupBroadcast(kl2, 3u);
        let k3_3 = subgroupBroadcast(kl3, 3u);
        let k3_4 = subgroupBroadcast(kl4, 3u);
        let k3_5 = subgroupBroadcast(kl5, 3u);
        let k3_6 = subgroupBroadcast(kl6, 3u);
        let k3_7 = subgroupBroadcast(kl7, 3u);
        {
            var dv = qq0_0 * k3_0;
            dv = fma(qq0_1, k3_1, dv);
            dv = fma(qq0_2, k3_2, dv);
            dv = fma(qq0_3, k3_3, dv);
            dv = fma(qq0_4, k3_4, dv);
            dv = fma(qq0_5, k3_5, dv);
            dv = fma(qq0_6, k3_6, dv);
            dv = fma(qq0_7, k3_7, dv);
            s0_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc0)) { s0_3 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k3_0;
            dv = fma(qq1_1, k3_1, dv);
            dv = fma(qq1_2, k3_2, dv);
            dv = fma(qq1_3, k3_3, dv);
            dv = fma(qq1_4, k3_4, dv);
            dv = fma(qq1_5, k3_5, dv);
            dv = fma(qq1_6, k3_6, dv);
            dv = fma(qq1_7, k3_7, dv);
            s1_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc1)) { s1_3 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k3_0;
            dv = fma(qq2_1, k3_1, dv);
            dv = fma(qq2_2, k3_2, dv);
            dv = fma(qq2_3, k3_3, dv);
            dv = fma(qq2_4, k3_4, dv);
            dv = fma(qq2_5, k3_5, dv);
            dv = fma(qq2_6, k3_6, dv);
            dv = fma(qq2_7, k3_7, dv);
            s2_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc2)) { s2_3 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k3_0;
            dv = fma(qq3_1, k3_1, dv);
            dv = fma(qq3_2, k3_2, dv);
            dv = fma(qq3_3, k3_3, dv);
            dv = fma(qq3_4, k3_4, dv);
            dv = fma(qq3_5, k3_5, dv);
            dv = fma(qq3_6, k3_6, dv);
            dv = fma(qq3_7, k3_7, dv);
            s3_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc3)) { s3_3 = NEG_INF; }
        }
        let k4_0 = subgroupBroadcast(kl0, 4u);
        let k4_1 = subgroupBroadcast(kl1, 4u);
        let k4_2 = subgroupBroadcast(kl2, 4u);
        let k4_3 = subgroupBroadcast(kl3, 4u);
        let k4_4 = subgroupBroadcast(kl4, 4u);
        let k4_5 = subgroupBroadcast(kl5, 4u);
        let k4_6 = subgroupBroadcast(kl6, 4u);
        let k4_7 = subgroupBroadcast(kl7, 4u);
        {
            var dv = qq0_0 * k4_0;
            dv = fma(qq0_1, k4_1, dv);
            dv = fma(qq0_2, k4_2, dv);
            dv = fma(qq0_3, k4_3, dv);
            dv = fma(qq0_4, k4_4, dv);
            dv = fma(qq0_5, k4_5, dv);
            dv = fma(qq0_6, k4_6, dv);
            dv = fma(qq0_7, k4_7, dv);
            s0_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc0)) { s0_4 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k4_0;
            dv = fma(qq1_1, k4_1, dv);
            dv = fma(qq1_2, k4_2, dv);
            dv = fma(qq1_3, k4_3, dv);
            dv = fma(qq1_4, k4_4, dv);
            dv = fma(qq1_5, k4_5, dv);
            dv = fma(qq1_6, k4_6, dv);
            dv = fma(qq1_7, k4_7, dv);
            s1_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc1)) { s1_4 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k4_0;
            dv = fma(qq2_1, k4_1, dv);
            dv = fma(qq2_2, k4_2, dv);
            dv = fma(qq2_3, k4_3, dv);
            dv = fma(qq2_4, k4_4, dv);
            dv = fma(qq2_5, k4_5, dv);
            dv = fma(qq2_6, k4_6, dv);
            dv = fma(qq2_7, k4_7, dv);
            s2_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc2)) { s2_4 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k4_0;
            dv = fma(qq3_1, k4_1, dv);
            dv = fma(qq3_2, k4_2, dv);
            dv = fma(qq3_3, k4_3, dv);
            dv = fma(qq3_4, k4_4, dv);
            dv = fma(qq3_5, k4_5, dv);
            dv = fma(qq3_6, k4_6, dv);
            dv = fma(qq3_7, k4_7, dv);
            s3_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc3)) { s3_4 = NEG_INF; }
        }
        let k5_0 = subgroupBroadcast(kl0, 5u);
        let k5_1 = subgroupBroadcast(kl1, 5u);
        let k5_2 = subgroupBroadcast(kl2, 5u);
        let k5_3 = subgroupBroadcast(kl3, 5u);
        let k5_4 = subgroupBroadcast(kl4, 5u);
        let k5_5 = subgroupBroadcast(kl5, 5u);
        let k5_6 = subgroupBroadcast(kl6, 5u);
        let k5_7 = subgroupBroadcast(kl7, 5u);
        {
            var dv = qq0_0 * k5_0;
            dv = fma(qq0_1, k5_1, dv);
            dv = fma(qq0_2, k5_2, dv);
            dv = fma(qq0_3, k5_3, dv);
            dv = fma(qq0_4, k5_4, dv);
            dv = fma(qq0_5, k5_5, dv);
            dv = fma(qq0_6, k5_6, dv);
            dv = fma(qq0_7, k5_7, dv);
            s0_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc0)) { s0_5 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k5_0;
            dv = fma(qq1_1, k5_1, dv);
            dv = fma(qq1_2, k5_2, dv);
            dv = fma(qq1_3, k5_3, dv);
            dv = fma(qq1_4, k5_4, dv);
            dv = fma(qq1_5, k5_5, dv);
            dv = fma(qq1_6, k5_6, dv);
            dv = fma(qq1_7, k5_7, dv);
            s1_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc1)) { s1_5 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k5_0;
            dv = fma(qq2_1, k5_1, dv);
            dv = fma(qq2_2, k5_2, dv);
            dv = fma(qq2_3, k5_3, dv);
            dv = fma(qq2_4, k5_4, dv);
            dv = fma(qq2_5, k5_5, dv);
            dv = fma(qq2_6, k5_6, dv);
            dv = fma(qq2_7, k5_7, dv);
            s2_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc2)) { s2_5 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k5_0;
            dv = fma(qq3_1, k5_1, dv);
            dv = fma(qq3_2, k5_2, dv);
            dv = fma(qq3_3, k5_3, dv);
            dv = fma(qq3_4, k5_4, dv);
            dv = fma(qq3_5, k5_5, dv);
            dv = fma(qq3_6, k5_6, dv);
            dv = fma(qq3_7, k5_7, dv);
            s3_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc3)) { s3_5 = NEG_INF; }
        }
        let k6_0 = subgroupBroadcast(kl0, 6u);
        let k6_1 = subgroupBroadcast(kl1, 6u);
        let k6_2 = subgroupBroadcast(kl2, 6u);
        let k6_3 = subgroupBroadcast(kl3, 6u);
        let k6_4 = subgroupBroadcast(kl4, 6u);
        let k6_5 = subgroupBroadcast(kl5, 6u);
        let k6_6 = subgroupBroadcast(kl6, 6u);
        let k6_7 = subgroupBroadcast(kl7, 6u);
        {
            var dv = qq0_0 * k6_0;
            dv = fma(qq0_1, k6_1, dv);
            dv = fma(qq0_2, k6_2, dv);
            dv = fma(qq0_3, k6_3, dv);
            dv = fma(qq0_4, k6_4, dv);
            dv = fma(qq0_5, k6_5, dv);
            dv = fma(qq0_6, k6_6, dv);
            dv = fma(qq0_7, k6_7, dv);
            s0_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc0)) { s0_6 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k6_0;
            dv = fma(qq1_1, k6_1, dv);
            dv = fma(qq1_2, k6_2, dv);
            dv = fma(qq1_3, k6_3, dv);
            dv = fma(qq1_4, k6_4, dv);
            dv = fma(qq1_5, k6_5, dv);
            dv = fma(qq1_6, k6_6, dv);
            dv = fma(qq1_7, k6_7, dv);
            s1_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc1)) { s1_6 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k6_0;
            dv = fma(qq2_1, k6_1, dv);
            dv = fma(qq2_2, k6_2, dv);
            dv = fma(qq2_3, k6_3, dv);
            dv = fma(qq2_4, k6_4, dv);
            dv = fma(qq2_5, k6_5, dv);
            dv = fma(qq2_6, k6_6, dv);
            dv = fma(qq2_7, k6_7, dv);
            s2_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc2)) { s2_6 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k6_0;
            dv = fma(qq3_1, k6_1, dv);
            dv = fma(qq3_2, k6_2, dv);
            dv = fma(qq3_3, k6_3, dv);
            dv = fma(qq3_4, k6_4, dv);
            dv = fma(qq3_5, k6_5, dv);
            dv = fma(qq3_6, k6_6, dv);
            dv = fma(qq3_7, k6_7, dv);
            s3_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc3)) { s3_6 = NEG_INF; }
        }
        let k7_0 = subgroupBroadcast(kl0, 7u);
        let k7_1 = subgroupBroadcast(kl1, 7u);
        let k7_2 = subgroupBroadcast(kl2, 7u);
        let k7_3 = subgroupBroadcast(kl3, 7u);
        let k7_4 = subgroupBroadcast(kl4, 7u);
        let k7_5 = subgroupBroadcast(kl5, 7u);
        let k7_6 = subgroupBroadcast(kl6, 7u);
        let k7_7 = subgroupBroadcast(kl7, 7u);
        {
            var dv = qq0_0 * k7_0;
            dv = fma(qq0_1, k7_1, dv);
            dv = fma(qq0_2, k7_2, dv);
            dv = fma(qq0_3, k7_3, dv);
            dv = fma(qq0_4, k7_4, dv);
            dv = fma(qq0_5, k7_5, dv);
            dv = fma(qq0_6, k7_6, dv);
            dv = fma(qq0_7, k7_7, dv);
            s0_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc0)) { s0_7 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k7_0;
            dv = fma(qq1_1, k7_1, dv);
            dv = fma(qq1_2, k7_2, dv);
            dv = fma(qq1_3, k7_3, dv);
            dv = fma(qq1_4, k7_4, dv);
            dv = fma(qq1_5, k7_5, dv);
            dv = fma(qq1_6, k7_6, dv);
            dv = fma(qq1_7, k7_7, dv);
            s1_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc1)) { s1_7 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k7_0;
            dv = fma(qq2_1, k7_1, dv);
            dv = fma(qq2_2, k7_2, dv);
            dv = fma(qq2_3, k7_3, dv);
            dv = fma(qq2_4, k7_4, dv);
            dv = fma(qq2_5, k7_5, dv);
            dv = fma(qq2_6, k7_6, dv);
            dv = fma(qq2_7, k7_7, dv);
            s2_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc2)) { s2_7 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k7_0;
            dv = fma(qq3_1, k7_1, dv);
            dv = fma(qq3_2, k7_2, dv);
            dv = fma(qq3_3, k7_3, dv);
            dv = fma(qq3_4, k7_4, dv);
            dv = fma(qq3_5, k7_5, dv);
            dv = fma(qq3_6, k7_6, dv);
            dv = fma(qq3_7, k7_7, dv);
            s3_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc3)) { s3_7 = NEG_INF; }
        }
        let mb0 = max(m0, max(max(max(max(max(max(max(s0_0, s0_1), s0_2), s0_3), s0_4), s0_5), s0_6), s0_7));
        let corr0 = exp(m0 - mb0);
        let w0_0 = exp(s0_0 - mb0);
        let w0_1 = exp(s0_1 - mb0);
        let w0_2 = exp(s0_2 - mb0);
        let w0_3 = exp(s0_3 - mb0);
        let w0_4 = exp(s0_4 - mb0);
        let w0_5 = exp(s0_5 - mb0);
        let w0_6 = exp(s0_6 - mb0);
        let w0_7 = exp(s0_7 - mb0);
        sum0 = sum0 * corr0 + w0_0 + w0_1 + w0_2 + w0_3 + w0_4 + w0_5 + w0_6 + w0_7;
        m0 = mb0;
        a0_0 = a0_0 * corr0;
        a0_1 = a0_1 * corr0;
        a0_2 = a0_2 * corr0;
        a0_3 = a0_3 * corr0;
        a0_4 = a0_4 * corr0;
        a0_5 = a0_5 * corr0;
        a0_6 = a0_6 * corr0;
        a0_7 = a0_7 * corr0;
        let mb1 = max(m1, max(max(max(max(max(max(max(s1_0, s1_1), s1_2), s1_3), s1_4), s1_5), s1_6), s1_7));
        let corr1 = exp(m1 - mb1);
        let w1_0 = exp(s1_0 - mb1);
        let w1_1 = exp(s1_1 - mb1);
        let w1_2 = exp(s1_2 - mb1);
        let w1_3 = exp(s1_3 - mb1);
        let w1_4 = exp(s1_4 - mb1);
        let w1_5 = exp(s1_5 - mb1);
        let w1_6 = exp(s1_6 - mb1);
        let w1_7 = exp(s1_7 - mb1);
        sum1 = sum1 * corr1 + w1_0 + w1_1 + w1_2 + w1_3 + w1_4 + w1_5 + w1_6 + w1_7;
        m1 = mb1;
        a1_0 = a1_0 * corr1;
        a1_1 = a1_1 * corr1;
        a1_2 = a1_2 * corr1;
        a1_3 = a1_3 * corr1;
        a1_4 = a1_4 * corr1;
        a1_5 = a1_5 * corr1;
        a1_6 = a1_6 * corr1;
        a1_7 = a1_7 * corr1;
        let mb2 = max(m2, max(max(max(max(max(max(max(s2_0, s2_1), s2_2), s2_3), s2_4), s2_5), s2_6), s2_7));
        let corr2 = exp(m2 - mb2);
        let w2_0 = exp(s2_0 - mb2);
        let w2_1 = exp(s2_1 - mb2);
        let w2_2 = exp(s2_2 - mb2);
        let w2_3 = exp(s2_3 - mb2);
        let w2_4 = exp(s2_4 - mb2);
        let w2_5 = exp(s2_5 - mb2);
        let w2_6 = exp(s2_6 - mb2);
        let w2_7 = exp(s2_7 - mb2);
        sum2 = sum2 * corr2 + w2_0 + w2_1 + w2_2 + w2_3 + w2_4 + w2_5 + w2_6 + w2_7;
        m2 = mb2;
        a2_0 = a2_0 * corr2;
        a2_1 = a2_1 * corr2;
        a2_2 = a2_2 * corr2;
        a2_3 = a2_3 * corr2;
        a2_4 = a2_4 * corr2;
        a2_5 = a2_5 * corr2;
        a2_6 = a2_6 * corr2;
        a2_7 = a2_7 * corr2;
        let mb3 = max(m3, max(max(max(max(max(max(max(s3_0, s3_1), s3_2), s3_3), s3_4), s3_5), s3_6), s3_7));
        let corr3 = exp(m3 - mb3);
        let w3_0 = exp(s3_0 - mb3);
        let w3_1 = exp(s3_1 - mb3);
        let w3_2 = exp(s3_2 - mb3);
        let w3_3 = exp(s3_3 - mb3);
        let w3_4 = exp(s3_4 - mb3);
        let w3_5 = exp(s3_5 - mb3);
        let w3_6 = exp(s3_6 - mb3);
        let w3_7 = exp(s3_7 - mb3);
        sum3 = sum3 * corr3 + w3_0 + w3_1 + w3_2 + w3_3 + w3_4 + w3_5 + w3_6 + w3_7;
        m3 = mb3;
        a3_0 = a3_0 * corr3;
        a3_1 = a3_1 * corr3;
        a3_2 = a3_2 * corr3;
        a3_3 = a3_3 * corr3;
        a3_4 = a3_4 * corr3;
        a3_5 = a3_5 * corr3;
        a3_6 = a3_6 * corr3;
        a3_7 = a3_7 * corr3;
        let v0_0 = subgroupBroadcast(vl0, 0u);
        let v0_1 = subgroupBroadcast(vl1, 0u);
        let v0_2 = subgroupBroadcast(vl2, 0u);
        let v0_3 = subgroupBroadcast(vl3, 0u);
        let v0_4 = subgroupBroadcast(vl4, 0u);
        let v0_5 = subgroupBroadcast(vl5, 0u);
        let v0_6 = subgroupBroadcast(vl6, 0u);
        let v0_7 = subgroupBroadcast(vl7, 0u);
        let ww0_0 = vec4<f32>(w0_0);
        a0_0 = fma(ww0_0, v0_0, a0_0);
        a0_1 = fma(ww0_0, v0_1, a0_1);
        a0_2 = fma(ww0_0, v0_2, a0_2);
        a0_3 = fma(ww0_0, v0_3, a0_3);
        a0_4 = fma(ww0_0, v0_4, a0_4);
        a0_5 = fma(ww0_0, v0_5, a0_5);
        a0_6 = fma(ww0_0, v0_6, a0_6);
        a0_7 = fma(ww0_0, v0_7, a0_7);
        let ww1_0 = vec4<f32>(w1_0);
        a1_0 = fma(ww1_0, v0_0, a1_0);
        a1_1 = fma(ww1_0, v0_1, a1_1);
        a1_2 = fma(ww1_0, v0_2, a1_2);
        a1_3 = fma(ww1_0, v0_3, a1_3);
        a1_4 = fma(ww1_0, v0_4, a1_4);
        a1_5 = fma(ww1_0, v0_5, a1_5);
        a1_6 = fma(ww1_0, v0_6, a1_6);
        a1_7 = fma(ww1_0, v0_7, a1_7);
        let ww2_0 = vec4<f32>(w2_0);
        a2_0 = fma(ww2_0, v0_0, a2_0);
        a2_1 = fma(ww2_0, v0_1, a2_1);
        a2_2 = fma(ww2_0, v0_2, a2_2);
        a2_3 = fma(ww2_0, v0_3, a2_3);
        a2_4 = fma(ww2_0, v0_4, a2_4);
        a2_5 = fma(ww2_0, v0_5, a2_5);
        a2_6 = fma(ww2_0, v0_6, a2_6);
        a2_7 = fma(ww2_0, v0_7, a2_7);
        let ww3_0 = vec4<f32>(w3_0);
        a3_0 = fma(ww3_0, v0_0, a3_0);
        a3_1 = fma(ww3_0, v0_1, a3_1);
        a3_2 = fma(ww3_0, v0_2, a3_2);
        a3_3 = fma(ww3_0, v0_3, a3_3);
        a3_4 = fma(ww3_0, v0_4, a3_4);
        a3_5 = fma(ww3_0, v0_5, a3_5);
        a3_6 = fma(ww3_0, v0_6, a3_6);
        a3_7 = fma(ww3_0, v0_7, a3_7);
        let v1_0 = subgroupBroadcast(vl0, 1u);
        let v1_1 = subgroupBroadcast(vl1, 1u);
        let v1_2 = subgroupBroadcast(vl2, 1u);
        let v1_3 = subgroupBroadcast(vl3, 1u);
        let v1_4 = subgroupBroadcast(vl4, 1u);
        let v1_5 = subgroupBroadcast(vl5, 1u);
        let v1_6 = subgroupBroadcast(vl6, 1u);
        let v1_7 = subgroupBroadcast(vl7, 1u);
        let ww0_1 = vec4<f32>(w0_1);
        a0_0 = fma(ww0_1, v1_0, a0_0);
        a0_1 = fma(ww0_1, v1_1, a0_1);
        a0_2 = fma(ww0_1, v1_2, a0_2);
        a0_3 = fma(ww0_1, v1_3, a0_3);
        a0_4 = fma(ww0_1, v1_4, a0_4);
        a0_5 = fma(ww0_1, v1_5, a0_5);
        a0_6 = fma(ww0_1, v1_6, a0_6);
        a0_7 = fma(ww0_1, v1_7, a0_7);
        let ww1_1 = vec4<f32>(w1_1);
        a1_0 = fma(ww1_1, v1_0, a1_0);
        a1_1 = fma(ww1_1, v1_1, a1_1);
        a1_2 = fma(ww1_1, v1_2, a1_2);
        a1_3 = fma(ww1_1, v1_3, a1_3);
        a1_4 = fma(ww1_1, v1_4, a1_4);
        a1_5 = fma(ww1_1, v1_5, a1_5);
        a1_6 = fma(ww1_1, v1_6, a1_6);
        a1_7 = fma(ww1_1, v1_7, a1_7);
        let ww2_1 = vec4<f32>(w2_1);
        a2_0 = fma(ww2_1, v1_0, a2_0);
        a2_1 = fma(ww2_1, v1_1, a2_1);
        a2_2 = fma(ww2_1, v1_2, a2_2);
        a2_3 = fma(ww2_1, v1_3, a2_3);
        a2_4 = fma(ww2_1, v1_4, a2_4);
        a2_5 = fma(ww2_1, v1_5, a2_5);
        a2_6 = fma(ww2_1, v1_6, a2_6);
        a2_7 = fma(ww2_1, v1_7, a2_7);
        let ww3_1 = vec4<f32>(w3_1);
        a3_0 = fma(ww3_1, v1_0, a3_0);
        a3_1 = fma(ww3_1, v1_1, a3_1);
        a3_2 = fma(ww3_1, v1_2, a3_2);
        a3_3 = fma(ww3_1, v1_3, a3_3);
        a3_4 = fma(ww3_1, v1_4, a3_4);
        a3_5 = fma(ww3_1, v1_5, a3_5);
        a3_6 = fma(ww3_1, v1_6, a3_6);
        a3_7 = fma(ww3_1, v1_7, a3_7);
        let v2_0 = subgroupBroadcast(vl0, 2u);
        let v2_1 = subgroupBroadcast(vl1, 2u);
        let v2_2 = subgroupBroadcast(vl2, 2u);
        let v2_3 = subgroupBroadcast(vl3, 2u);
        let v2_4 = subgroupBroadcast(vl4, 2u);
        let v2_5 = subgroupBroadcast(vl5, 2u);
        let v2_6 = subgroupBroadcast(vl6, 2u);
        let v2_7 = subgroupBroadcast(vl7, 2u);
        let ww0_2 = vec4<f32>(w0_2);
        a0_0 = fma(ww0_2, v2_0, a0_0);
        a0_1 = fma(ww0_2, v2_1, a0_1);
        a0_2 = fma(ww0_2, v2_2, a0_2);
        a0_3 = fma(ww0_2, v2_3, a0_3);
        a0_4 = fma(ww0_2, v2_4, a0_4);
        a0_5 = fma(ww0_2, v2_5, a0_5);
        a0_6 = fma(ww0_2, v2_6, a0_6);
        a0_7 = fma(ww0_2, v2_7, a0_7);
        let ww1_2 = vec4<f32>(w1_2);
        a1_0 = fma(ww1_2, v2_0, a1_0);
        a1_1 = fma(ww1_2, v2_1, a1_1);
        a1_2 = fma(ww1_2, v2_2, a1_2);
        a1_3 = fma(ww1_2, v2_3, a1_3);
        a1_4 = fma(ww1_2, v2_4, a1_4);
        a1_5 = fma(ww1_2, v2_5, a1_5);
        a1_6 = fma(ww1_2, v2_6, a1_6);
        a1_7 = fma(ww1_2, v2_7, a1_7);
        let ww2_2 = vec4<f32>(w2_2);
        a2_0 = fma(ww2_2, v2_0, a2_0);
        a2_1 = fma(ww2_2, v2_1, a2_1);
        a2_2 = fma(ww2_2, v2_2, a2_2);
        a2_3 = fma(ww2_2, v2_3, a2_3);
        a2_4 = fma(ww2_2, v2_4, a2_4);
        a2_5 = fma(ww2_2, v2_5, a2_5);
        a2_6 = fma(ww2_2, v2_6, a2_6);
        a2_7 = fma(ww2_2, v2_7, a2_7);
        let ww3_2 = vec4<f32>(w3_2);
        a3_0 = fma(ww3_2, v2_0, a3_0);
        a3_1 = fma(ww3_2, v2_1, a3_1);
        a3_2 = fma(ww3_2, v2_2, a3_2);
        a3_3 = fma(ww3_2, v2_3, a3_3);
        a3_4 = fma(ww3_2, v2_4, a3_4);
        a3_5 = fma(ww3_2, v2_5, a3_5);
        a3_6 = fma(ww3_2, v2_6, a3_6);
        a3_7 = fma(ww3_2, v2_7, a3_7);
        let v3_0 = subgroupBroadcast(vl0, 3u);
        let v3_1 = subgroupBroadcast(vl1, 3u);
        let v3_2 = subgroupBroadcast(vl2, 3u);
        let v3_3 = subgroupBroadcast(vl3, 3u);
        let v3_4 = subgroupBroadcast(vl4, 3u);
        let v3_5 = subgroupBroadcast(vl5, 3u);
        let v3_6 = subgroupBroadcast(vl6, 3u);
        let v3_7 = subgroupBroadcast(vl7, 3u);
        let ww0_3 = vec4<f32>(w0_3);
        a0_0 = fma(ww0_3, v3_0, a0_0);
        a0_1 = fma(ww0_3, v3_1, a0_1);
        a0_2 = fma(ww0_3, v3_2, a0_2);
        a0_3 = fma(ww0_3, v3_3, a0_3);
        a0_4 = fma(ww0_3, v3_4, a0_4);
        a0_5 = fma(ww0_3, v3_5, a0_5);
        a0_6 = fma(ww0_3, v3_6, a0_6);
        a0_7 = fma(ww0_3, v3_7, a0_7);
        let ww1_3 = vec4<f32>(w1_3);
        a1_0 = fma(ww1_3, v3_0, a1_0);
        a1_1 = fma(ww1_3, v3_1, a1_1);
        a1_2 = fma(ww1_3, v3_2, a1_2);
        a1_3 = fma(ww1_3, v3_3, a1_3);
        a1_4 = fma(ww1_3, v3_4, a1_4);
        a1_5 = fma(ww1_3, v3_5, a1_5);
        a1_6 = fma(ww1_3, v3_6, a1_6);
        a1_7 = fma(ww1_3, v3_7, a1_7);
        let ww2_3 = vec4<f32>(w2_3);
        a2_0 = fma(ww2_3, v3_0, a2_0);
        a2_1 = fma(ww2_3, v3_1, a2_1);
        a2_2 = fma(ww2_3, v3_2, a2_2);
        a2_3 = fma(ww2_3, v3_3, a2_3);
        a2_4 = fma(ww2_3, v3_4, a2_4);
        a2_5 = fma(ww2_3, v3_5, a2_5);
        a2_6 = fma(ww2_3, v3_6, a2_6);
        a2_7 = fma(ww2_3, v3_7, a2_7);
        let ww3_3 = vec4<f32>(w3_3);
        a3_0 = fma(ww3_3, v3_0, a3_0);
        a3_1 = fma(ww3_3, v3_1, a3_1);
        a3_2 = fma(ww3_3, v3_2, a3_2);
        a3_3 = fma(ww3_3, v3_3, a3_3);
        a3_4 = fma(ww3_3, v3_4, a3_4);
        a3_5 = fma(ww3_3, v3_5, a3_5);
        a3_6 = fma(ww3_3, v3_6, a3_6);
        a3_7 = fma(ww3_3, v3_7, a3_7);
        let v4_0 = subgroupBroadcast(vl0, 4u);
        let v4_1 = subgroupBroadcast(vl1, 4u);
        let v4_2 = subgroupBroadcast(vl2, 4u);
        let v4_3 = subgroupBroadcast(vl3, 4u);
        let v4_4 = subgroupBroadcast(vl4, 4u);
        let v4_5 = subgroupBroadcast(vl5, 4u);
        let v4_6 = subgroupBroadcast(vl6, 4u);
        let v4_7 = subgroupBroadcast(vl7, 4u);
        let ww0_4 = vec4<f32>(w0_4);
        a0_0 = fma(ww0_4, v4_0, a0_0);
        a0_1 = fma(ww0_4, v4_1, a0_1);
        a0_2 = fma(ww0_4, v4_2, a0_2);
        a0_3 = fma(ww0_4, v4_3, a0_3);
        a0_4 = fma(ww0_4, v4_4, a0_4);
        a0_5 = fma(ww0_4, v4_5, a0_5);
        a0_6 = fma(ww0_4, v4_6, a0_6);
        a0_7 = fma(ww0_4, v4_7, a0_7);
        let ww1_4 = vec4<f32>(w1_4);
        a1_0 = fma(ww1_4, v4_0, a1_0);
        a1_1 = fma(ww1_4, v4_1, a1_1);
        a1_2 = fma(ww1_4, v4_2, a1_2);
        a1_3 = fma(ww1_4, v4_3, a1_3);
        a1_4 = fma(ww1_4, v4_4, a1_4);
        a1_5 = fma(ww1_4, v4_5, a1_5);
        a1_6 = fma(ww1_4, v4_6, a1_6);
        a1_7 = fma(ww1_4, v4_7, a1_7);
        let ww2_4 = vec4<f32>(w2_4);
        a2_0 = fma(ww2_4, v4_0, a2_0);
        a2_1 = fma(ww2_4, v4_1, a2_1);
        a2_2 = fma(ww2_4, v4_2, a2_2);
        a2_3 = fma(ww2_4, v4_3, a2_3);
        a2_4 = fma(ww2_4, v4_4, a2_4);
        a2_5 = fma(ww2_4, v4_5, a2_5);
        a2_6 = fma(ww2_4, v4_6, a2_6);
        a2_7 = fma(ww2_4, v4_7, a2_7);
        let ww3_4 = vec4<f32>(w3_4);
        a3_0 = fma(ww3_4, v4_0, a3_0);
        a3_1 = fma(ww3_4, v4_1, a3_1);
        a3_2 = fma(ww3_4, v4_2, a3_2);
        a3_3 = fma(ww3_4, v4_3, a3_3);
        a3_4 = fma(ww3_4, v4_4, a3_4);
        a3_5 = fma(ww3_4, v4_5, a3_5);
        a3_6 = fma(ww3_4, v4_6, a3_6);
        a3_7 = fma(ww3_4, v4_7, a3_7);
        let v5_0 = subgroupBroadcast(vl0, 5u);
        let v5_1 = subgroupBroadcast(vl1, 5u);
        let v5_2 = subgroupBroadcast(vl2, 5u);
        let v5_3 = subgroupBroadcast(vl3, 5u);
        let v5_4 = subgroupBroadcast(vl4, 5u);
        let v5_5 = subgroupBroadcast(vl5, 5u);
        let v5_6 = subgroupBroadcast(vl6, 5u);
        let v5_7 = subgroupBroadcast(vl7, 5u);
        let ww0_5 = vec4<f32>(w0_5);
        a0_0 = fma(ww0_5, v5_0, a0_0);
        a0_1 = fma(ww0_5, v5_1, a0_1);
        a0_2 = fma(ww0_5, v5_2, a0_2);
        a0_3 = fma(ww0_5, v5_3, a0_3);
        a0_4 = fma(ww0_5, v5_4, a0_4);
        a0_5 = fma(ww0_5, v5_5, a0_5);
        a0_6 = fma(ww0_5, v5_6, a0_6);
        a0_7 = fma(ww0_5, v5_7, a0_7);
        let ww1_5 = vec4<f32>(w1_5);
        a1_0 = fma(ww1_5, v5_0, a1_0);
        a1_1 = fma(ww1_5, v5_1, a1_1);
        a1_2 = fma(ww1_5, v5_2, a1_2);
        a1_3 = fma(ww1_5, v5_3, a1_3);
        a1_4 = fma(ww1_5, v5_4, a1_4);
        a1_5 = fma(ww1_5, v5_5, a1_5);
        a1_6 = fma(ww1_5, v5_6, a1_6);
        a1_7 = fma(ww1_5, v5_7, a1_7);
        let ww2_5 = vec4<f32>(w2_5);
        a2_0 = fma(ww2_5, v5_0, a2_0);
        a2_1 = fma(ww2_5, v5_1, a2_1);
        a2_2 = fma(ww2_5, v5_2, a2_2);
        a2_3 = fma(ww2_5, v5_3, a2_3);
        a2_4 = fma(ww2_5, v5_4, a2_4);
        a2_5 = fma(ww2_5, v5_5, a2_5);
        a2_6 = fma(ww2_5, v5_6, a2_6);
        a2_7 = fma(ww2_5, v5_7, a2_7);
        let ww3_5 = vec4<f32>(w3_5);
        a3_0 = fma(ww3_5, v5_0, a3_0);
        a3_1 = fma(ww3_5, v5_1, a3_1);
        a3_2 = fma(ww3_5, v5_2, a3_2);
        a3_3 = fma(ww3_5, v5_3, a3_3);
        a3_4 = fma(ww3_5, v5_4, a3_4);
        a3_5 = fma(ww3_5, v5_5, a3_5);
        a3_6 = fma(ww3_5, v5_6, a3_6);
        a3_7 = fma(ww3_5, v5_7, a3_7);
        let v6_0 = subgroupBroadcast(vl0, 6u);
        let v6_1 = subgroupBroadcast(vl1, 6u);
        let v6_2 = subgroupBroadcast(vl2, 6u);
        let v6_3 = subgroupBroadcast(vl3, 6u);
        let v6_4 = subgroupBroadcast(vl4, 6u);
        let v6_5 = subgroupBroadcast(vl5, 6u);
        let v6_6 = subgroupBroadcast(vl6, 6u);
        let v6_7 = subgroupBroadcast(vl7, 6u);
        let ww0_6 = vec4<f32>(w0_6);
        a0_0 = fma(ww0_6, v6_0, a0_0);
        a0_1 = fma(ww0_6, v6_1, a0_1);
        a0_2 = fma(ww0_6, v6_2, a0_2);
        a0_3 = fma(ww0_6, v6_3, a0_3);
        a0_4 = fma(ww0_6, v6_4, a0_4);
        a0_5 = fma(ww0_6, v6_5, a0_5);
        a0_6 = fma(ww0_6, v6_6, a0_6);
        a0_7 = fma(ww0_6, v6_7, a0_7);
        let ww1_6 = vec4<f32>(w1_6);
        a1_0 = fma(ww1_6, v6_0, a1_0);
        a1_1 = fma(ww1_6, v6_1, a1_1);
        a1_2 = fma(ww1_6, v6_2, a1_2);
        a1_3 = fma(ww1_6, v6_3, a1_3);
        a1_4 = fma(ww1_6, v6_4, a1_4);
        a1_5 = fma(ww1_6, v6_5, a1_5);
        a1_6 = fma(ww1_6, v6_6, a1_6);
        a1_7 = fma(ww1_6, v6_7, a1_7);
        let ww2_6 = vec4<f32>(w2_6);
        a2_0 = fma(ww2_6, v6_0, a2_0);
        a2_1 = fma(ww2_6, v6_1, a2_1);
        a2_2 = fma(ww2_6, v6_2, a2_2);
        a2_3 = fma(ww2_6, v6_3, a2_3);
        a2_4 = fma(ww2_6, v6_4, a2_4);
        a2_5 = fma(ww2_6, v6_5, a2_5);
        a2_6 = fma(ww2_6, v6_6, a2_6);
        a2_7 = fma(ww2_6, v6_7, a2_7);
        let ww3_6 = vec4<f32>(w3_6);
        a3_0 = fma(ww3_6, v6_0, a3_0);
        a3_1 = fma(ww3_6, v6_1, a3_1);
        a3_2 = fma(ww3_6, v6_2, a3_2);
        a3_3 = fma(ww3_6, v6_3, a3_3);
        a3_4 = fma(ww3_6, v6_4, a3_4);
        a3_5 = fma(ww3_6, v6_5, a3_5);
        a3_6 = fma(ww3_6, v6_6, a3_6);
        a3_7 = fma(ww3_6, v6_7, a3_7);
        let v7_0 = subgroupBroadcast(vl0, 7u);
        let v7_1 = subgroupBroadcast(vl1, 7u);
        let v7_2 = subgroupBroadcast(vl2, 7u);
        let v7_3 = subgroupBroadcast(vl3, 7u);
        let v7_4 = subgroupBroadcast(vl4, 7u);
        let v7_5 = subgroupBroadcast(vl5, 7u);
        let v7_6 = subgroupBroadcast(vl6, 7u);
        let v7_7 = subgroupBroadcast(vl7, 7u);
        let ww0_7 = vec4<f32>(w0_7);
        a0_0 = fma(ww0_7, v7_0, a0_0);
        a0_1 = fma(ww0_7, v7_1, a0_1);
        a0_2 = fma(ww0_7, v7_2, a0_2);
        a0_3 = fma(ww0_7, v7_3, a0_3);
        a0_4 = fma(ww0_7, v7_4, a0_4);
        a0_5 = fma(ww0_7, v7_5, a0_5);
        a0_6 = fma(ww0_7, v7_6, a0_6);
        a0_7 = fma(ww0_7, v7_7, a0_7);
        let ww1_7 = vec4<f32>(w1_7);
        a1_0 = fma(ww1_7, v7_0, a1_0);
        a1_1 = fma(ww1_7, v7_1, a1_1);
        a1_2 = fma(ww1_7, v7_2, a1_2);
        a1_3 = fma(ww1_7, v7_3, a1_3);
        a1_4 = fma(ww1_7, v7_4, a1_4);
        a1_5 = fma(ww1_7, v7_5, a1_5);
        a1_6 = fma(ww1_7, v7_6, a1_6);
        a1_7 = fma(ww1_7, v7_7, a1_7);
        let ww2_7 = vec4<f32>(w2_7);
        a2_0 = fma(ww2_7, v7_0, a2_0);
        a2_1 = fma(ww2_7, v7_1, a2_1);
        a2_2 = fma(ww2_7, v7_2, a2_2);
        a2_3 = fma(ww2_7, v7_3, a2_3);
        a2_4 = fma(ww2_7, v7_4, a2_4);
        a2_5 = fma(ww2_7, v7_5, a2_5);
        a2_6 = fma(ww2_7, v7_6, a2_6);
        a2_7 = fma(ww2_7, v7_7, a2_7);
        let ww3_7 = vec4<f32>(w3_7);
        a3_0 = fma(ww3_7, v7_0, a3_0);
        a3_1 = fma(ww3_7, v7_1, a3_1);
        a3_2 = fma(ww3_7, v7_2, a3_2);
        a3_3 = fma(ww3_7, v7_3, a3_3);
        a3_4 = fma(ww3_7, v7_4, a3_4);
        a3_5 = fma(ww3_7, v7_5, a3_5);
        a3_6 = fma(ww3_7, v7_6, a3_6);
        a3_7 = fma(ww3_7, v7_7, a3_7);
    }
    if (lq0 < p.l) {
        let inv = 1.0 / sum0;
        o4[qb0 + 0u] = a0_0 * inv;
        o4[qb0 + 1u] = a0_1 * inv;
        o4[qb0 + 2u] = a0_2 * inv;
        o4[qb0 + 3u] = a0_3 * inv;
        o4[qb0 + 4u] = a0_4 * inv;
        o4[qb0 + 5u] = a0_5 * inv;
        o4[qb0 + 6u] = a0_6 * inv;
        o4[qb0 + 7u] = a0_7 * inv;
    }
    if (lq1 < p.l) {
        let inv = 1.0 / sum1;
        o4[qb1 + 0u] = a1_0 * inv;
        o4[qb1 + 1u] = a1_1 * inv;
        o4[qb1 + 2u] = a1_2 * inv;
        o4[qb1 + 3u] = a1_3 * inv;
        o4[qb1 + 4u] = a1_4 * inv;
        o4[qb1 + 5u] = a1_5 * inv;
        o4[qb1 + 6u] = a1_6 * inv;
        o4[qb1 + 7u] = a1_7 * inv;
    }
    if (lq2 < p.l) {
        let inv = 1.0 / sum2;
        o4[qb2 + 0u] = a2_0 * inv;
        o4[qb2 + 1u] = a2_1 * inv;
        o4[qb2 + 2u] = a2_2 * inv;
        o4[qb2 + 3u] = a2_3 * inv;
        o4[qb2 + 4u] = a2_4 * inv;
        o4[qb2 + 5u] = a2_5 * inv;
        o4[qb2 + 6u] = a2_6 * inv;
        o4[qb2 + 7u] = a2_7 * inv;
    }
    if (lq3 < p.l) {
        let inv = 1.0 / sum3;
        o4[qb3 + 0u] = a3_0 * inv;
        o4[qb3 + 1u] = a3_1 * inv;
        o4[qb3 + 2u] = a3_2 * inv;
        o4[qb3 + 3u] = a3_3 * inv;
        o4[qb3 + 4u] = a3_4 * inv;
        o4[qb3 + 5u] = a3_5 * inv;
        o4[qb3 + 6u] = a3_6 * inv;
        o4[qb3 + 7u] = a3_7 * inv;
    }
}

@compute @workgroup_size(8)
fn forward_sg_f16_8(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let lane = lid.x;
    let r0 = wid.x * 32u;
    let lq0 = r0 + 0u + lane;
    let lc0 = min(lq0, p.l - 1u);
    let qb0 = (bh * p.l + lc0) * 8u;
    let qq0_0 = unpack4(qh[qb0 + 0u]) * p.scale;
    var a0_0 = vec4<f32>(0.0);
    let qq0_1 = unpack4(qh[qb0 + 1u]) * p.scale;
    var a0_1 = vec4<f32>(0.0);
    let qq0_2 = unpack4(qh[qb0 + 2u]) * p.scale;
    var a0_2 = vec4<f32>(0.0);
    let qq0_3 = unpack4(qh[qb0 + 3u]) * p.scale;
    var a0_3 = vec4<f32>(0.0);
    let qq0_4 = unpack4(qh[qb0 + 4u]) * p.scale;
    var a0_4 = vec4<f32>(0.0);
    let qq0_5 = unpack4(qh[qb0 + 5u]) * p.scale;
    var a0_5 = vec4<f32>(0.0);
    let qq0_6 = unpack4(qh[qb0 + 6u]) * p.scale;
    var a0_6 = vec4<f32>(0.0);
    let qq0_7 = unpack4(qh[qb0 + 7u]) * p.scale;
    var a0_7 = vec4<f32>(0.0);
    var m0 = NEG_INF;
    var sum0 = 0.0;
    let lq1 = r0 + 8u + lane;
    let lc1 = min(lq1, p.l - 1u);
    let qb1 = (bh * p.l + lc1) * 8u;
    let qq1_0 = unpack4(qh[qb1 + 0u]) * p.scale;
    var a1_0 = vec4<f32>(0.0);
    let qq1_1 = unpack4(qh[qb1 + 1u]) * p.scale;
    var a1_1 = vec4<f32>(0.0);
    let qq1_2 = unpack4(qh[qb1 + 2u]) * p.scale;
    var a1_2 = vec4<f32>(0.0);
    let qq1_3 = unpack4(qh[qb1 + 3u]) * p.scale;
    var a1_3 = vec4<f32>(0.0);
    let qq1_4 = unpack4(qh[qb1 + 4u]) * p.scale;
    var a1_4 = vec4<f32>(0.0);
    let qq1_5 = unpack4(qh[qb1 + 5u]) * p.scale;
    var a1_5 = vec4<f32>(0.0);
    let qq1_6 = unpack4(qh[qb1 + 6u]) * p.scale;
    var a1_6 = vec4<f32>(0.0);
    let qq1_7 = unpack4(qh[qb1 + 7u]) * p.scale;
    var a1_7 = vec4<f32>(0.0);
    var m1 = NEG_INF;
    var sum1 = 0.0;
    let lq2 = r0 + 16u + lane;
    let lc2 = min(lq2, p.l - 1u);
    let qb2 = (bh * p.l + lc2) * 8u;
    let qq2_0 = unpack4(qh[qb2 + 0u]) * p.scale;
    var a2_0 = vec4<f32>(0.0);
    let qq2_1 = unpack4(qh[qb2 + 1u]) * p.scale;
    var a2_1 = vec4<f32>(0.0);
    let qq2_2 = unpack4(qh[qb2 + 2u]) * p.scale;
    var a2_2 = vec4<f32>(0.0);
    let qq2_3 = unpack4(qh[qb2 + 3u]) * p.scale;
    var a2_3 = vec4<f32>(0.0);
    let qq2_4 = unpack4(qh[qb2 + 4u]) * p.scale;
    var a2_4 = vec4<f32>(0.0);
    let qq2_5 = unpack4(qh[qb2 + 5u]) * p.scale;
    var a2_5 = vec4<f32>(0.0);
    let qq2_6 = unpack4(qh[qb2 + 6u]) * p.scale;
    var a2_6 = vec4<f32>(0.0);
    let qq2_7 = unpack4(qh[qb2 + 7u]) * p.scale;
    var a2_7 = vec4<f32>(0.0);
    var m2 = NEG_INF;
    var sum2 = 0.0;
    let lq3 = r0 + 24u + lane;
    let lc3 = min(lq3, p.l - 1u);
    let qb3 = (bh * p.l + lc3) * 8u;
    let qq3_0 = unpack4(qh[qb3 + 0u]) * p.scale;
    var a3_0 = vec4<f32>(0.0);
    let qq3_1 = unpack4(qh[qb3 + 1u]) * p.scale;
    var a3_1 = vec4<f32>(0.0);
    let qq3_2 = unpack4(qh[qb3 + 2u]) * p.scale;
    var a3_2 = vec4<f32>(0.0);
    let qq3_3 = unpack4(qh[qb3 + 3u]) * p.scale;
    var a3_3 = vec4<f32>(0.0);
    let qq3_4 = unpack4(qh[qb3 + 4u]) * p.scale;
    var a3_4 = vec4<f32>(0.0);
    let qq3_5 = unpack4(qh[qb3 + 5u]) * p.scale;
    var a3_5 = vec4<f32>(0.0);
    let qq3_6 = unpack4(qh[qb3 + 6u]) * p.scale;
    var a3_6 = vec4<f32>(0.0);
    let qq3_7 = unpack4(qh[qb3 + 7u]) * p.scale;
    var a3_7 = vec4<f32>(0.0);
    var m3 = NEG_INF;
    var sum3 = 0.0;
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, r0 + 32u); }
    var s0_0 = 0.0; var s0_1 = 0.0; var s0_2 = 0.0; var s0_3 = 0.0; var s0_4 = 0.0; var s0_5 = 0.0; var s0_6 = 0.0; var s0_7 = 0.0; var s1_0 = 0.0; var s1_1 = 0.0; var s1_2 = 0.0; var s1_3 = 0.0; var s1_4 = 0.0; var s1_5 = 0.0; var s1_6 = 0.0; var s1_7 = 0.0; var s2_0 = 0.0; var s2_1 = 0.0; var s2_2 = 0.0; var s2_3 = 0.0; var s2_4 = 0.0; var s2_5 = 0.0; var s2_6 = 0.0; var s2_7 = 0.0; var s3_0 = 0.0; var s3_1 = 0.0; var s3_2 = 0.0; var s3_3 = 0.0; var s3_4 = 0.0; var s3_5 = 0.0; var s3_6 = 0.0; var s3_7 = 0.0;
    for (var s0 = 0u; s0 < send; s0 += 8u) {
        let kb = (bh * p.s + min(s0 + lane, p.s - 1u)) * 8u;
        let kl0 = unpack4(kh[kb + 0u]);
        let vl0 = unpack4(vh[kb + 0u]);
        let kl1 = unpack4(kh[kb + 1u]);
        let vl1 = unpack4(vh[kb + 1u]);
        let kl2 = unpack4(kh[kb + 2u]);
        let vl2 = unpack4(vh[kb + 2u]);
        let kl3 = unpack4(kh[kb + 3u]);
        let vl3 = unpack4(vh[kb + 3u]);
        let kl4 = unpack4(kh[kb + 4u]);
        let vl4 = unpack4(vh[kb + 4u]);
        let kl5 = unpack4(kh[kb + 5u]);
        let vl5 = unpack4(vh[kb + 5u]);
        let kl6 = unpack4(kh[kb + 6u]);
        let vl6 = unpack4(vh[kb + 6u]);
        let kl7 = unpack4(kh[kb + 7u]);
        let vl7 = unpack4(vh[kb + 7u]);
        let k0_0 = subgroupBroadcast(kl0, 0u);
        let k0_1 = subgroupBroadcast(kl1, 0u);
        let k0_2 = subgroupBroadcast(kl2, 0u);
        let k0_3 = subgroupBroadcast(kl3, 0u);
        let k0_4 = subgroupBroadcast(kl4, 0u);
        let k0_5 = subgroupBroadcast(kl5, 0u);
        let k0_6 = subgroupBroadcast(kl6, 0u);
        let k0_7 = subgroupBroadcast(kl7, 0u);
        {
            var dv = qq0_0 * k0_0;
            dv = fma(qq0_1, k0_1, dv);
            dv = fma(qq0_2, k0_2, dv);
            dv = fma(qq0_3, k0_3, dv);
            dv = fma(qq0_4, k0_4, dv);
            dv = fma(qq0_5, k0_5, dv);
            dv = fma(qq0_6, k0_6, dv);
            dv = fma(qq0_7, k0_7, dv);
            s0_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc0)) { s0_0 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k0_0;
            dv = fma(qq1_1, k0_1, dv);
            dv = fma(qq1_2, k0_2, dv);
            dv = fma(qq1_3, k0_3, dv);
            dv = fma(qq1_4, k0_4, dv);
            dv = fma(qq1_5, k0_5, dv);
            dv = fma(qq1_6, k0_6, dv);
            dv = fma(qq1_7, k0_7, dv);
            s1_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc1)) { s1_0 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k0_0;
            dv = fma(qq2_1, k0_1, dv);
            dv = fma(qq2_2, k0_2, dv);
            dv = fma(qq2_3, k0_3, dv);
            dv = fma(qq2_4, k0_4, dv);
            dv = fma(qq2_5, k0_5, dv);
            dv = fma(qq2_6, k0_6, dv);
            dv = fma(qq2_7, k0_7, dv);
            s2_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc2)) { s2_0 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k0_0;
            dv = fma(qq3_1, k0_1, dv);
            dv = fma(qq3_2, k0_2, dv);
            dv = fma(qq3_3, k0_3, dv);
            dv = fma(qq3_4, k0_4, dv);
            dv = fma(qq3_5, k0_5, dv);
            dv = fma(qq3_6, k0_6, dv);
            dv = fma(qq3_7, k0_7, dv);
            s3_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc3)) { s3_0 = NEG_INF; }
        }
        let k1_0 = subgroupBroadcast(kl0, 1u);
        let k1_1 = subgroupBroadcast(kl1, 1u);
        let k1_2 = subgroupBroadcast(kl2, 1u);
        let k1_3 = subgroupBroadcast(kl3, 1u);
        let k1_4 = subgroupBroadcast(kl4, 1u);
        let k1_5 = subgroupBroadcast(kl5, 1u);
        let k1_6 = subgroupBroadcast(kl6, 1u);
        let k1_7 = subgroupBroadcast(kl7, 1u);
        {
            var dv = qq0_0 * k1_0;
            dv = fma(qq0_1, k1_1, dv);
            dv = fma(qq0_2, k1_2, dv);
            dv = fma(qq0_3, k1_3, dv);
            dv = fma(qq0_4, k1_4, dv);
            dv = fma(qq0_5, k1_5, dv);
            dv = fma(qq0_6, k1_6, dv);
            dv = fma(qq0_7, k1_7, dv);
            s0_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc0)) { s0_1 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k1_0;
            dv = fma(qq1_1, k1_1, dv);
            dv = fma(qq1_2, k1_2, dv);
            dv = fma(qq1_3, k1_3, dv);
            dv = fma(qq1_4, k1_4, dv);
            dv = fma(qq1_5, k1_5, dv);
            dv = fma(qq1_6, k1_6, dv);
            dv = fma(qq1_7, k1_7, dv);
            s1_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc1)) { s1_1 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k1_0;
            dv = fma(qq2_1, k1_1, dv);
            dv = fma(qq2_2, k1_2, dv);
            dv = fma(qq2_3, k1_3, dv);
            dv = fma(qq2_4, k1_4, dv);
            dv = fma(qq2_5, k1_5, dv);
            dv = fma(qq2_6, k1_6, dv);
            dv = fma(qq2_7, k1_7, dv);
            s2_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc2)) { s2_1 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k1_0;
            dv = fma(qq3_1, k1_1, dv);
            dv = fma(qq3_2, k1_2, dv);
            dv = fma(qq3_3, k1_3, dv);
            dv = fma(qq3_4, k1_4, dv);
            dv = fma(qq3_5, k1_5, dv);
            dv = fma(qq3_6, k1_6, dv);
            dv = fma(qq3_7, k1_7, dv);
            s3_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc3)) { s3_1 = NEG_INF; }
        }
        let k2_0 = subgroupBroadcast(kl0, 2u);
        let k2_1 = subgroupBroadcast(kl1, 2u);
        let k2_2 = subgroupBroadcast(kl2, 2u);
        let k2_3 = subgroupBroadcast(kl3, 2u);
        let k2_4 = subgroupBroadcast(kl4, 2u);
        let k2_5 = subgroupBroadcast(kl5, 2u);
        let k2_6 = subgroupBroadcast(kl6, 2u);
        let k2_7 = subgroupBroadcast(kl7, 2u);
        {
            var dv = qq0_0 * k2_0;
            dv = fma(qq0_1, k2_1, dv);
            dv = fma(qq0_2, k2_2, dv);
            dv = fma(qq0_3, k2_3, dv);
            dv = fma(qq0_4, k2_4, dv);
            dv = fma(qq0_5, k2_5, dv);
            dv = fma(qq0_6, k2_6, dv);
            dv = fma(qq0_7, k2_7, dv);
            s0_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc0)) { s0_2 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k2_0;
            dv = fma(qq1_1, k2_1, dv);
            dv = fma(qq1_2, k2_2, dv);
            dv = fma(qq1_3, k2_3, dv);
            dv = fma(qq1_4, k2_4, dv);
            dv = fma(qq1_5, k2_5, dv);
            dv = fma(qq1_6, k2_6, dv);
            dv = fma(qq1_7, k2_7, dv);
            s1_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc1)) { s1_2 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k2_0;
            dv = fma(qq2_1, k2_1, dv);
            dv = fma(qq2_2, k2_2, dv);
            dv = fma(qq2_3, k2_3, dv);
            dv = fma(qq2_4, k2_4, dv);
            dv = fma(qq2_5, k2_5, dv);
            dv = fma(qq2_6, k2_6, dv);
            dv = fma(qq2_7, k2_7, dv);
            s2_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc2)) { s2_2 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k2_0;
            dv = fma(qq3_1, k2_1, dv);
            dv = fma(qq3_2, k2_2, dv);
            dv = fma(qq3_3, k2_3, dv);
            dv = fma(qq3_4, k2_4, dv);
            dv = fma(qq3_5, k2_5, dv);
            dv = fma(qq3_6, k2_6, dv);
            dv = fma(qq3_7, k2_7, dv);
            s3_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc3)) { s3_2 = NEG_INF; }
        }
        let k3_0 = subgroupBroadcast(kl0, 3u);
        let k3_1 = subgroupBroadcast(kl1, 3u);
        let k3_2 = subgroupBroadcast(kl2, 3u);
        let k3_3 = subgroupBroadcast(kl3, 3u);
        let k3_4 = subgroupBroadcast(kl4, 3u);
        let k3_5 = subgroupBroadcast(kl5, 3u);
        let k3_6 = subgroupBroadcast(kl6, 3u);
        let k3_7 = subgroupBroadcast(kl7, 3u);
        {
            var dv = qq0_0 * k3_0;
            dv = fma(qq0_1, k3_1, dv);
            dv = fma(qq0_2, k3_2, dv);
            dv = fma(qq0_3, k3_3, dv);
            dv = fma(qq0_4, k3_4, dv);
            dv = fma(qq0_5, k3_5, dv);
            dv = fma(qq0_6, k3_6, dv);
            dv = fma(qq0_7, k3_7, dv);
            s0_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc0)) { s0_3 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k3_0;
            dv = fma(qq1_1, k3_1, dv);
            dv = fma(qq1_2, k3_2, dv);
            dv = fma(qq1_3, k3_3, dv);
            dv = fma(qq1_4, k3_4, dv);
            dv = fma(qq1_5, k3_5, dv);
            dv = fma(qq1_6, k3_6, dv);
            dv = fma(qq1_7, k3_7, dv);
            s1_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc1)) { s1_3 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k3_0;
            dv = fma(qq2_1, k3_1, dv);
            dv = fma(qq2_2, k3_2, dv);
            dv = fma(qq2_3, k3_3, dv);
            dv = fma(qq2_4, k3_4, dv);
            dv = fma(qq2_5, k3_5, dv);
            dv = fma(qq2_6, k3_6, dv);
            dv = fma(qq2_7, k3_7, dv);
            s2_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc2)) { s2_3 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k3_0;
            dv = fma(qq3_1, k3_1, dv);
            dv = fma(qq3_2, k3_2, dv);
            dv = fma(qq3_3, k3_3, dv);
            dv = fma(qq3_4, k3_4, dv);
            dv = fma(qq3_5, k3_5, dv);
            dv = fma(qq3_6, k3_6, dv);
            dv = fma(qq3_7, k3_7, dv);
            s3_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc3)) { s3_3 = NEG_INF; }
        }
        let k4_0 = subgroupBroadcast(kl0, 4u);
        let k4_1 = subgroupBroadcast(kl1, 4u);
        let k4_2 = subgroupBroadcast(kl2, 4u);
        let k4_3 = subgroupBroadcast(kl3, 4u);
        let k4_4 = subgroupBroadcast(kl4, 4u);
        let k4_5 = subgroupBroadcast(kl5, 4u);
        let k4_6 = subgroupBroadcast(kl6, 4u);
        let k4_7 = subgroupBroadcast(kl7, 4u);
        {
            var dv = qq0_0 * k4_0;
            dv = fma(qq0_1, k4_1, dv);
            dv = fma(qq0_2, k4_2, dv);
            dv = fma(qq0_3, k4_3, dv);
            dv = fma(qq0_4, k4_4, dv);
            dv = fma(qq0_5, k4_5, dv);
            dv = fma(qq0_6, k4_6, dv);
            dv = fma(qq0_7, k4_7, dv);
            s0_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc0)) { s0_4 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k4_0;
            dv = fma(qq1_1, k4_1, dv);
            dv = fma(qq1_2, k4_2, dv);
            dv = fma(qq1_3, k4_3, dv);
            dv = fma(qq1_4, k4_4, dv);
            dv = fma(qq1_5, k4_5, dv);
            dv = fma(qq1_6, k4_6, dv);
            dv = fma(qq1_7, k4_7, dv);
            s1_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc1)) { s1_4 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k4_0;
            dv = fma(qq2_1, k4_1, dv);
            dv = fma(qq2_2, k4_2, dv);
            dv = fma(qq2_3, k4_3, dv);
            dv = fma(qq2_4, k4_4, dv);
            dv = fma(qq2_5, k4_5, dv);
            dv = fma(qq2_6, k4_6, dv);
            dv = fma(qq2_7, k4_7, dv);
            s2_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc2)) { s2_4 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k4_0;
            dv = fma(qq3_1, k4_1, dv);
            dv = fma(qq3_2, k4_2, dv);
            dv = fma(qq3_3, k4_3, dv);
            dv = fma(qq3_4, k4_4, dv);
            dv = fma(qq3_5, k4_5, dv);
            dv = fma(qq3_6, k4_6, dv);
            dv = fma(qq3_7, k4_7, dv);
            s3_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc3)) { s3_4 = NEG_INF; }
        }
        let k5_0 = subgroupBroadcast(kl0, 5u);
        let k5_1 = subgroupBroadcast(kl1, 5u);
        let k5_2 = subgroupBroadcast(kl2, 5u);
        let k5_3 = subgroupBroadcast(kl3, 5u);
        let k5_4 = subgroupBroadcast(kl4, 5u);
        let k5_5 = subgroupBroadcast(kl5, 5u);
        let k5_6 = subgroupBroadcast(kl6, 5u);
        let k5_7 = subgroupBroadcast(kl7, 5u);
        {
            var dv = qq0_0 * k5_0;
            dv = fma(qq0_1, k5_1, dv);
            dv = fma(qq0_2, k5_2, dv);
            dv = fma(qq0_3, k5_3, dv);
            dv = fma(qq0_4, k5_4, dv);
            dv = fma(qq0_5, k5_5, dv);
            dv = fma(qq0_6, k5_6, dv);
            dv = fma(qq0_7, k5_7, dv);
            s0_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc0)) { s0_5 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k5_0;
            dv = fma(qq1_1, k5_1, dv);
            dv = fma(qq1_2, k5_2, dv);
            dv = fma(qq1_3, k5_3, dv);
            dv = fma(qq1_4, k5_4, dv);
            dv = fma(qq1_5, k5_5, dv);
            dv = fma(qq1_6, k5_6, dv);
            dv = fma(qq1_7, k5_7, dv);
            s1_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc1)) { s1_5 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k5_0;
            dv = fma(qq2_1, k5_1, dv);
            dv = fma(qq2_2, k5_2, dv);
            dv = fma(qq2_3, k5_3, dv);
            dv = fma(qq2_4, k5_4, dv);
            dv = fma(qq2_5, k5_5, dv);
            dv = fma(qq2_6, k5_6, dv);
            dv = fma(qq2_7, k5_7, dv);
            s2_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc2)) { s2_5 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k5_0;
            dv = fma(qq3_1, k5_1, dv);
            dv = fma(qq3_2, k5_2, dv);
            dv = fma(qq3_3, k5_3, dv);
            dv = fma(qq3_4, k5_4, dv);
            dv = fma(qq3_5, k5_5, dv);
            dv = fma(qq3_6, k5_6, dv);
            dv = fma(qq3_7, k5_7, dv);
            s3_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc3)) { s3_5 = NEG_INF; }
        }
        let k6_0 = subgroupBroadcast(kl0, 6u);
        let k6_1 = subgroupBroadcast(kl1, 6u);
        let k6_2 = subgroupBroadcast(kl2, 6u);
        let k6_3 = subgroupBroadcast(kl3, 6u);
        let k6_4 = subgroupBroadcast(kl4, 6u);
        let k6_5 = subgroupBroadcast(kl5, 6u);
        let k6_6 = subgroupBroadcast(kl6, 6u);
        let k6_7 = subgroupBroadcast(kl7, 6u);
        {
            var dv = qq0_0 * k6_0;
            dv = fma(qq0_1, k6_1, dv);
            dv = fma(qq0_2, k6_2, dv);
            dv = fma(qq0_3, k6_3, dv);
            dv = fma(qq0_4, k6_4, dv);
            dv = fma(qq0_5, k6_5, dv);
            dv = fma(qq0_6, k6_6, dv);
            dv = fma(qq0_7, k6_7, dv);
            s0_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc0)) { s0_6 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k6_0;
            dv = fma(qq1_1, k6_1, dv);
            dv = fma(qq1_2, k6_2, dv);
            dv = fma(qq1_3, k6_3, dv);
            dv = fma(qq1_4, k6_4, dv);
            dv = fma(qq1_5, k6_5, dv);
            dv = fma(qq1_6, k6_6, dv);
            dv = fma(qq1_7, k6_7, dv);
            s1_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc1)) { s1_6 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k6_0;
            dv = fma(qq2_1, k6_1, dv);
            dv = fma(qq2_2, k6_2, dv);
            dv = fma(qq2_3, k6_3, dv);
            dv = fma(qq2_4, k6_4, dv);
            dv = fma(qq2_5, k6_5, dv);
            dv = fma(qq2_6, k6_6, dv);
            dv = fma(qq2_7, k6_7, dv);
            s2_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc2)) { s2_6 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k6_0;
            dv = fma(qq3_1, k6_1, dv);
            dv = fma(qq3_2, k6_2, dv);
            dv = fma(qq3_3, k6_3, dv);
            dv = fma(qq3_4, k6_4, dv);
            dv = fma(qq3_5, k6_5, dv);
            dv = fma(qq3_6, k6_6, dv);
            dv = fma(qq3_7, k6_7, dv);
            s3_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc3)) { s3_6 = NEG_INF; }
        }
        let k7_0 = subgroupBroadcast(kl0, 7u);
        let k7_1 = subgroupBroadcast(kl1, 7u);
        let k7_2 = subgroupBroadcast(kl2, 7u);
        let k7_3 = subgroupBroadcast(kl3, 7u);
        let k7_4 = subgroupBroadcast(kl4, 7u);
        let k7_5 = subgroupBroadcast(kl5, 7u);
        let k7_6 = subgroupBroadcast(kl6, 7u);
        let k7_7 = subgroupBroadcast(kl7, 7u);
        {
            var dv = qq0_0 * k7_0;
            dv = fma(qq0_1, k7_1, dv);
            dv = fma(qq0_2, k7_2, dv);
            dv = fma(qq0_3, k7_3, dv);
            dv = fma(qq0_4, k7_4, dv);
            dv = fma(qq0_5, k7_5, dv);
            dv = fma(qq0_6, k7_6, dv);
            dv = fma(qq0_7, k7_7, dv);
            s0_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc0)) { s0_7 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k7_0;
            dv = fma(qq1_1, k7_1, dv);
            dv = fma(qq1_2, k7_2, dv);
            dv = fma(qq1_3, k7_3, dv);
            dv = fma(qq1_4, k7_4, dv);
            dv = fma(qq1_5, k7_5, dv);
            dv = fma(qq1_6, k7_6, dv);
            dv = fma(qq1_7, k7_7, dv);
            s1_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc1)) { s1_7 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k7_0;
            dv = fma(qq2_1, k7_1, dv);
            dv = fma(qq2_2, k7_2, dv);
            dv = fma(qq2_3, k7_3, dv);
            dv = fma(qq2_4, k7_4, dv);
            dv = fma(qq2_5, k7_5, dv);
            dv = fma(qq2_6, k7_6, dv);
            dv = fma(qq2_7, k7_7, dv);
            s2_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc2)) { s2_7 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k7_0;
            dv = fma(qq3_1, k7_1, dv);
            dv = fma(qq3_2, k7_2, dv);
            dv = fma(qq3_3, k7_3, dv);
            dv = fma(qq3_4, k7_4, dv);
            dv = fma(qq3_5, k7_5, dv);
            dv = fma(qq3_6, k7_6, dv);
            dv = fma(qq3_7, k7_7, dv);
            s3_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc3)) { s3_7 = NEG_INF; }
        }
        let mb0 = max(m0, max(max(max(max(max(max(max(s0_0, s0_1), s0_2), s0_3), s0_4), s0_5), s0_6), s0_7));
        let corr0 = exp(m0 - mb0);
        let w0_0 = exp(s0_0 - mb0);
        let w0_1 = exp(s0_1 - mb0);
        let w0_2 = exp(s0_2 - mb0);
        let w0_3 = exp(s0_3 - mb0);
        let w0_4 = exp(s0_4 - mb0);
        let w0_5 = exp(s0_5 - mb0);
        let w0_6 = exp(s0_6 - mb0);
        let w0_7 = exp(s0_7 - mb0);
        sum0 = sum0 * corr0 + w0_0 + w0_1 + w0_2 + w0_3 + w0_4 + w0_5 + w0_6 + w0_7;
        m0 = mb0;
        a0_0 = a0_0 * corr0;
        a0_1 = a0_1 * corr0;
        a0_2 = a0_2 * corr0;
        a0_3 = a0_3 * corr0;
        a0_4 = a0_4 * corr0;
        a0_5 = a0_5 * corr0;
        a0_6 = a0_6 * corr0;
        a0_7 = a0_7 * corr0;
        let mb1 = max(m1, max(max(max(max(max(max(max(s1_0, s1_1), s1_2), s1_3), s1_4), s1_5), s1_6), s1_7));
        let corr1 = exp(m1 - mb1);
        let w1_0 = exp(s1_0 - mb1);
        let w1_1 = exp(s1_1 - mb1);
        let w1_2 = exp(s1_2 - mb1);
        let w1_3 = exp(s1_3 - mb1);
        let w1_4 = exp(s1_4 - mb1);
        let w1_5 = exp(s1_5 - mb1);
        let w1_6 = exp(s1_6 - mb1);
        let w1_7 = exp(s1_7 - mb1);
        sum1 = sum1 * corr1 + w1_0 + w1_1 + w1_2 + w1_3 + w1_4 + w1_5 + w1_6 + w1_7;
        m1 = mb1;
        a1_0 = a1_0 * corr1;
        a1_1 = a1_1 * corr1;
        a1_2 = a1_2 * corr1;
        a1_3 = a1_3 * corr1;
        a1_4 = a1_4 * corr1;
        a1_5 = a1_5 * corr1;
        a1_6 = a1_6 * corr1;
        a1_7 = a1_7 * corr1;
        let mb2 = max(m2, max(max(max(max(max(max(max(s2_0, s2_1), s2_2), s2_3), s2_4), s2_5), s2_6), s2_7));
        let corr2 = exp(m2 - mb2);
        let w2_0 = exp(s2_0 - mb2);
        let w2_1 = exp(s2_1 - mb2);
        let w2_2 = exp(s2_2 - mb2);
        let w2_3 = exp(s2_3 - mb2);
        let w2_4 = exp(s2_4 - mb2);
        let w2_5 = exp(s2_5 - mb2);
        let w2_6 = exp(s2_6 - mb2);
        let w2_7 = exp(s2_7 - mb2);
        sum2 = sum2 * corr2 + w2_0 + w2_1 + w2_2 + w2_3 + w2_4 + w2_5 + w2_6 + w2_7;
        m2 = mb2;
        a2_0 = a2_0 * corr2;
        a2_1 = a2_1 * corr2;
        a2_2 = a2_2 * corr2;
        a2_3 = a2_3 * corr2;
        a2_4 = a2_4 * corr2;
        a2_5 = a2_5 * corr2;
        a2_6 = a2_6 * corr2;
        a2_7 = a2_7 * corr2;
        let mb3 = max(m3, max(max(max(max(max(max(max(s3_0, s3_1), s3_2), s3_3), s3_4), s3_5), s3_6), s3_7));
        let corr3 = exp(m3 - mb3);
        let w3_0 = exp(s3_0 - mb3);
        let w3_1 = exp(s3_1 - mb3);
        let w3_2 = exp(s3_2 - mb3);
        let w3_3 = exp(s3_3 - mb3);
        let w3_4 = exp(s3_4 - mb3);
        let w3_5 = exp(s3_5 - mb3);
        let w3_6 = exp(s3_6 - mb3);
        let w3_7 = exp(s3_7 - mb3);
        sum3 = sum3 * corr3 + w3_0 + w3_1 + w3_2 + w3_3 + w3_4 + w3_5 + w3_6 + w3_7;
        m3 = mb3;
        a3_0 = a3_0 * corr3;
        a3_1 = a3_1 * corr3;
        a3_2 = a3_2 * corr3;
        a3_3 = a3_3 * corr3;
        a3_4 = a3_4 * corr3;
        a3_5 = a3_5 * corr3;
        a3_6 = a3_6 * corr3;
        a3_7 = a3_7 * corr3;
        let v0_0 = subgroupBroadcast(vl0, 0u);
        let v0_1 = subgroupBroadcast(vl1, 0u);
        let v0_2 = subgroupBroadcast(vl2, 0u);
        let v0_3 = subgroupBroadcast(vl3, 0u);
        let v0_4 = subgroupBroadcast(vl4, 0u);
        let v0_5 = subgroupBroadcast(vl5, 0u);
        let v0_6 = subgroupBroadcast(vl6, 0u);
        let v0_7 = subgroupBroadcast(vl7, 0u);
        let ww0_0 = vec4<f32>(w0_0);
        a0_0 = fma(ww0_0, v0_0, a0_0);
        a0_1 = fma(ww0_0, v0_1, a0_1);
        a0_2 = fma(ww0_0, v0_2, a0_2);
        a0_3 = fma(ww0_0, v0_3, a0_3);
        a0_4 = fma(ww0_0, v0_4, a0_4);
        a0_5 = fma(ww0_0, v0_5, a0_5);
        a0_6 = fma(ww0_0, v0_6, a0_6);
        a0_7 = fma(ww0_0, v0_7, a0_7);
        let ww1_0 = vec4<f32>(w1_0);
        a1_0 = fma(ww1_0, v0_0, a1_0);
        a1_1 = fma(ww1_0, v0_1, a1_1);
        a1_2 = fma(ww1_0, v0_2, a1_2);
        a1_3 = fma(ww1_0, v0_3, a1_3);
        a1_4 = fma(ww1_0, v0_4, a1_4);
        a1_5 = fma(ww1_0, v0_5, a1_5);
        a1_6 = fma(ww1_0, v0_6, a1_6);
        a1_7 = fma(ww1_0, v0_7, a1_7);
        let ww2_0 = vec4<f32>(w2_0);
        a2_0 = fma(ww2_0, v0_0, a2_0);
        a2_1 = fma(ww2_0, v0_1, a2_1);
        a2_2 = fma(ww2_0, v0_2, a2_2);
        a2_3 = fma(ww2_0, v0_3, a2_3);
        a2_4 = fma(ww2_0, v0_4, a2_4);
        a2_5 = fma(ww2_0, v0_5, a2_5);
        a2_6 = fma(ww2_0, v0_6, a2_6);
        a2_7 = fma(ww2_0, v0_7, a2_7);
        let ww3_0 = vec4<f32>(w3_0);
        a3_0 = fma(ww3_0, v0_0, a3_0);
        a3_1 = fma(ww3_0, v0_1, a3_1);
        a3_2 = fma(ww3_0, v0_2, a3_2);
        a3_3 = fma(ww3_0, v0_3, a3_3);
        a3_4 = fma(ww3_0, v0_4, a3_4);
        a3_5 = fma(ww3_0, v0_5, a3_5);
        a3_6 = fma(ww3_0, v0_6, a3_6);
        a3_7 = fma(ww3_0, v0_7, a3_7);
        let v1_0 = subgroupBroadcast(vl0, 1u);
        let v1_1 = subgroupBroadcast(vl1, 1u);
        let v1_2 = subgroupBroadcast(vl2, 1u);
        let v1_3 = subgroupBroadcast(vl3, 1u);
        let v1_4 = subgroupBroadcast(vl4, 1u);
        let v1_5 = subgroupBroadcast(vl5, 1u);
        let v1_6 = subgroupBroadcast(vl6, 1u);
        let v1_7 = subgroupBroadcast(vl7, 1u);
        let ww0_1 = vec4<f32>(w0_1);
        a0_0 = fma(ww0_1, v1_0, a0_0);
        a0_1 = fma(ww0_1, v1_1, a0_1);
        a0_2 = fma(ww0_1, v1_2, a0_2);
        a0_3 = fma(ww0_1, v1_3, a0_3);
        a0_4 = fma(ww0_1, v1_4, a0_4);
        a0_5 = fma(ww0_1, v1_5, a0_5);
        a0_6 = fma(ww0_1, v1_6, a0_6);
        a0_7 = fma(ww0_1, v1_7, a0_7);
        let ww1_1 = vec4<f32>(w1_1);
        a1_0 = fma(ww1_1, v1_0, a1_0);
        a1_1 = fma(ww1_1, v1_1, a1_1);
        a1_2 = fma(ww1_1, v1_2, a1_2);
        a1_3 = fma(ww1_1, v1_3, a1_3);
        a1_4 = fma(ww1_1, v1_4, a1_4);
        a1_5 = fma(ww1_1, v1_5, a1_5);
        a1_6 = fma(ww1_1, v1_6, a1_6);
        a1_7 = fma(ww1_1, v1_7, a1_7);
        let ww2_1 = vec4<f32>(w2_1);
        a2_0 = fma(ww2_1, v1_0, a2_0);
        a2_1 = fma(ww2_1, v1_1, a2_1);
        a2_2 = fma(ww2_1, v1_2, a2_2);
        a2_3 = fma(ww2_1, v1_3, a2_3);
        a2_4 = fma(ww2_1, v1_4, a2_4);
        a2_5 = fma(ww2_1, v1_5, a2_5);
        a2_6 = fma(ww2_1, v1_6, a2_6);
        a2_7 = fma(ww2_1, v1_7, a2_7);
        let ww3_1 = vec4<f32>(w3_1);
        a3_0 = fma(ww3_1, v1_0, a3_0);
        a3_1 = fma(ww3_1, v1_1, a3_1);
        a3_2 = fma(ww3_1, v1_2, a3_2);
        a3_3 = fma(ww3_1, v1_3, a3_3);
        a3_4 = fma(ww3_1, v1_4, a3_4);
        a3_5 = fma(ww3_1, v1_5, a3_5);
        a3_6 = fma(ww3_1, v1_6, a3_6);
        a3_7 = fma(ww3_1, v1_7, a3_7);
        let v2_0 = subgroupBroadcast(vl0, 2u);
        let v2_1 = subgroupBroadcast(vl1, 2u);
        let v2_2 = subgroupBroadcast(vl2, 2u);
        let v2_3 = subgroupBroadcast(vl3, 2u);
        let v2_4 = subgroupBroadcast(vl4, 2u);
        let v2_5 = subgroupBroadcast(vl5, 2u);
        let v2_6 = subgroupBroadcast(vl6, 2u);
        let v2_7 = subgroupBroadcast(vl7, 2u);
        let ww0_2 = vec4<f32>(w0_2);
        a0_0 = fma(ww0_2, v2_0, a0_0);
        a0_1 = fma(ww0_2, v2_1, a0_1);
        a0_2 = fma(ww0_2, v2_2, a0_2);
        a0_3 = fma(ww0_2, v2_3, a0_3);
        a0_4 = fma(ww0_2, v2_4, a0_4);
        a0_5 = fma(ww0_2, v2_5, a0_5);
        a0_6 = fma(ww0_2, v2_6, a0_6);
        a0_7 = fma(ww0_2, v2_7, a0_7);
        let ww1_2 = vec4<f32>(w1_2);
        a1_0 = fma(ww1_2, v2_0, a1_0);
        a1_1 = fma(ww1_2, v2_1, a1_1);
        a1_2 = fma(ww1_2, v2_2, a1_2);
        a1_3 = fma(ww1_2, v2_3, a1_3);
        a1_4 = fma(ww1_2, v2_4, a1_4);
        a1_5 = fma(ww1_2, v2_5, a1_5);
        a1_6 = fma(ww1_2, v2_6, a1_6);
        a1_7 = fma(ww1_2, v2_7, a1_7);
        let ww2_2 = vec4<f32>(w2_2);
        a2_0 = fma(ww2_2, v2_0, a2_0);
        a2_1 = fma(ww2_2, v2_1, a2_1);
        a2_2 = fma(ww2_2, v2_2, a2_2);
        a2_3 = fma(ww2_2, v2_3, a2_3);
        a2_4 = fma(ww2_2, v2_4, a2_4);
        a2_5 = fma(ww2_2, v2_5, a2_5);
        a2_6 = fma(ww2_2, v2_6, a2_6);
        a2_7 = fma(ww2_2, v2_7, a2_7);
        let ww3_2 = vec4<f32>(w3_2);
        a3_0 = fma(ww3_2, v2_0, a3_0);
        a3_1 = fma(ww3_2, v2_1, a3_1);
        a3_2 = fma(ww3_2, v2_2, a3_2);
        a3_3 = fma(ww3_2, v2_3, a3_3);
        a3_4 = fma(ww3_2, v2_4, a3_4);
        a3_5 = fma(ww3_2, v2_5, a3_5);
        a3_6 = fma(ww3_2, v2_6, a3_6);
        a3_7 = fma(ww3_2, v2_7, a3_7);
        let v3_0 = subgroupBroadcast(vl0, 3u);
        let v3_1 = subgroupBroadcast(vl1, 3u);
        let v3_2 = subgroupBroadcast(vl2, 3u);
        let v3_3 = subgroupBroadcast(vl3, 3u);
        let v3_4 = subgroupBroadcast(vl4, 3u);
        let v3_5 = subgroupBroadcast(vl5, 3u);
        let v3_6 = subgroupBroadcast(vl6, 3u);
        let v3_7 = subgroupBroadcast(vl7, 3u);
        let ww0_3 = vec4<f32>(w0_3);
        a0_0 = fma(ww0_3, v3_0, a0_0);
        a0_1 = fma(ww0_3, v3_1, a0_1);
        a0_2 = fma(ww0_3, v3_2, a0_2);
        a0_3 = fma(ww0_3, v3_3, a0_3);
        a0_4 = fma(ww0_3, v3_4, a0_4);
        a0_5 = fma(ww0_3, v3_5, a0_5);
        a0_6 = fma(ww0_3, v3_6, a0_6);
        a0_7 = fma(ww0_3, v3_7, a0_7);
        let ww1_3 = vec4<f32>(w1_3);
        a1_0 = fma(ww1_3, v3_0, a1_0);
        a1_1 = fma(ww1_3, v3_1, a1_1);
        a1_2 = fma(ww1_3, v3_2, a1_2);
        a1_3 = fma(ww1_3, v3_3, a1_3);
        a1_4 = fma(ww1_3, v3_4, a1_4);
        a1_5 = fma(ww1_3, v3_5, a1_5);
        a1_6 = fma(ww1_3, v3_6, a1_6);
        a1_7 = fma(ww1_3, v3_7, a1_7);
        let ww2_3 = vec4<f32>(w2_3);
        a2_0 = fma(ww2_3, v3_0, a2_0);
        a2_1 = fma(ww2_3, v3_1, a2_1);
        a2_2 = fma(ww2_3, v3_2, a2_2);
        a2_3 = fma(ww2_3, v3_3, a2_3);
        a2_4 = fma(ww2_3, v3_4, a2_4);
        a2_5 = fma(ww2_3, v3_5, a2_5);
        a2_6 = fma(ww2_3, v3_6, a2_6);
        a2_7 = fma(ww2_3, v3_7, a2_7);
        let ww3_3 = vec4<f32>(w3_3);
        a3_0 = fma(ww3_3, v3_0, a3_0);
        a3_1 = fma(ww3_3, v3_1, a3_1);
        a3_2 = fma(ww3_3, v3_2, a3_2);
        a3_3 = fma(ww3_3, v3_3, a3_3);
        a3_4 = fma(ww3_3, v3_4, a3_4);
        a3_5 = fma(ww3_3, v3_5, a3_5);
        a3_6 = fma(ww3_3, v3_6, a3_6);
        a3_7 = fma(ww3_3, v3_7, a3_7);
        let v4_0 = subgroupBroadcast(vl0, 4u);
        let v4_1 = subgroupBroadcast(vl1, 4u);
        let v4_2 = subgroupBroadcast(vl2, 4u);
        let v4_3 = subgroupBroadcast(vl3, 4u);
        let v4_4 = subgroupBroadcast(vl4, 4u);
        let v4_5 = subgroupBroadcast(vl5, 4u);
        let v4_6 = subgroupBroadcast(vl6, 4u);
        let v4_7 = subgroupBroadcast(vl7, 4u);
        let ww0_4 = vec4<f32>(w0_4);
        a0_0 = fma(ww0_4, v4_0, a0_0);
        a0_1 = fma(ww0_4, v4_1, a0_1);
        a0_2 = fma(ww0_4, v4_2, a0_2);
        a0_3 = fma(ww0_4, v4_3, a0_3);
        a0_4 = fma(ww0_4, v4_4, a0_4);
        a0_5 = fma(ww0_4, v4_5, a0_5);
        a0_6 = fma(ww0_4, v4_6, a0_6);
        a0_7 = fma(ww0_4, v4_7, a0_7);
        let ww1_4 = vec4<f32>(w1_4);
        a1_0 = fma(ww1_4, v4_0, a1_0);
        a1_1 = fma(ww1_4, v4_1, a1_1);
        a1_2 = fma(ww1_4, v4_2, a1_2);
        a1_3 = fma(ww1_4, v4_3, a1_3);
        a1_4 = fma(ww1_4, v4_4, a1_4);
        a1_5 = fma(ww1_4, v4_5, a1_5);
        a1_6 = fma(ww1_4, v4_6, a1_6);
        a1_7 = fma(ww1_4, v4_7, a1_7);
        let ww2_4 = vec4<f32>(w2_4);
        a2_0 = fma(ww2_4, v4_0, a2_0);
        a2_1 = fma(ww2_4, v4_1, a2_1);
        a2_2 = fma(ww2_4, v4_2, a2_2);
        a2_3 = fma(ww2_4, v4_3, a2_3);
        a2_4 = fma(ww2_4, v4_4, a2_4);
        a2_5 = fma(ww2_4, v4_5, a2_5);
        a2_6 = fma(ww2_4, v4_6, a2_6);
        a2_7 = fma(ww2_4, v4_7, a2_7);
        let ww3_4 = vec4<f32>(w3_4);
        a3_0 = fma(ww3_4, v4_0, a3_0);
        a3_1 = fma(ww3_4, v4_1, a3_1);
        a3_2 = fma(ww3_4, v4_2, a3_2);
        a3_3 = fma(ww3_4, v4_3, a3_3);
        a3_4 = fma(ww3_4, v4_4, a3_4);
        a3_5 = fma(ww3_4, v4_5, a3_5);
        a3_6 = fma(ww3_4, v4_6, a3_6);
        a3_7 = fma(ww3_4, v4_7, a3_7);
        let v5_0 = subgroupBroadcast(vl0, 5u);
        let v5_1 = subgroupBroadcast(vl1, 5u);
        let v5_2 = subgroupBroadcast(vl2, 5u);
        let v5_3 = subgroupBroadcast(vl3, 5u);
        let v5_4 = subgroupBroadcast(vl4, 5u);
        let v5_5 = subgroupBroadcast(vl5, 5u);
        let v5_6 = subgroupBroadcast(vl6, 5u);
        let v5_7 = subgroupBroadcast(vl7, 5u);
        let ww0_5 = vec4<f32>(w0_5);
        a0_0 = fma(ww0_5, v5_0, a0_0);
        a0_1 = fma(ww0_5, v5_1, a0_1);
        a0_2 = fma(ww0_5, v5_2, a0_2);
        a0_3 = fma(ww0_5, v5_3, a0_3);
        a0_4 = fma(ww0_5, v5_4, a0_4);
        a0_5 = fma(ww0_5, v5_5, a0_5);
        a0_6 = fma(ww0_5, v5_6, a0_6);
        a0_7 = fma(ww0_5, v5_7, a0_7);
        let ww1_5 = vec4<f32>(w1_5);
        a1_0 = fma(ww1_5, v5_0, a1_0);
        a1_1 = fma(ww1_5, v5_1, a1_1);
        a1_2 = fma(ww1_5, v5_2, a1_2);
        a1_3 = fma(ww1_5, v5_3, a1_3);
        a1_4 = fma(ww1_5, v5_4, a1_4);
        a1_5 = fma(ww1_5, v5_5, a1_5);
        a1_6 = fma(ww1_5, v5_6, a1_6);
        a1_7 = fma(ww1_5, v5_7, a1_7);
        let ww2_5 = vec4<f32>(w2_5);
        a2_0 = fma(ww2_5, v5_0, a2_0);
        a2_1 = fma(ww2_5, v5_1, a2_1);
        a2_2 = fma(ww2_5, v5_2, a2_2);
        a2_3 = fma(ww2_5, v5_3, a2_3);
        a2_4 = fma(ww2_5, v5_4, a2_4);
        a2_5 = fma(ww2_5, v5_5, a2_5);
        a2_6 = fma(ww2_5, v5_6, a2_6);
        a2_7 = fma(ww2_5, v5_7, a2_7);
        let ww3_5 = vec4<f32>(w3_5);
        a3_0 = fma(ww3_5, v5_0, a3_0);
        a3_1 = fma(ww3_5, v5_1, a3_1);
        a3_2 = fma(ww3_5, v5_2, a3_2);
        a3_3 = fma(ww3_5, v5_3, a3_3);
        a3_4 = fma(ww3_5, v5_4, a3_4);
        a3_5 = fma(ww3_5, v5_5, a3_5);
        a3_6 = fma(ww3_5, v5_6, a3_6);
        a3_7 = fma(ww3_5, v5_7, a3_7);
        let v6_0 = subgroupBroadcast(vl0, 6u);
        let v6_1 = subgroupBroadcast(vl1, 6u);
        let v6_2 = subgroupBroadcast(vl2, 6u);
        let v6_3 = subgroupBroadcast(vl3, 6u);
        let v6_4 = subgroupBroadcast(vl4, 6u);
        let v6_5 = subgroupBroadcast(vl5, 6u);
        let v6_6 = subgroupBroadcast(vl6, 6u);
        let v6_7 = subgroupBroadcast(vl7, 6u);
        let ww0_6 = vec4<f32>(w0_6);
        a0_0 = fma(ww0_6, v6_0, a0_0);
        a0_1 = fma(ww0_6, v6_1, a0_1);
        a0_2 = fma(ww0_6, v6_2, a0_2);
        a0_3 = fma(ww0_6, v6_3, a0_3);
        a0_4 = fma(ww0_6, v6_4, a0_4);
        a0_5 = fma(ww0_6, v6_5, a0_5);
        a0_6 = fma(ww0_6, v6_6, a0_6);
        a0_7 = fma(ww0_6, v6_7, a0_7);
        let ww1_6 = vec4<f32>(w1_6);
        a1_0 = fma(ww1_6, v6_0, a1_0);
        a1_1 = fma(ww1_6, v6_1, a1_1);
        a1_2 = fma(ww1_6, v6_2, a1_2);
        a1_3 = fma(ww1_6, v6_3, a1_3);
        a1_4 = fma(ww1_6, v6_4, a1_4);
        a1_5 = fma(ww1_6, v6_5, a1_5);
        a1_6 = fma(ww1_6, v6_6, a1_6);
        a1_7 = fma(ww1_6, v6_7, a1_7);
        let ww2_6 = vec4<f32>(w2_6);
        a2_0 = fma(ww2_6, v6_0, a2_0);
        a2_1 = fma(ww2_6, v6_1, a2_1);
        a2_2 = fma(ww2_6, v6_2, a2_2);
        a2_3 = fma(ww2_6, v6_3, a2_3);
        a2_4 = fma(ww2_6, v6_4, a2_4);
        a2_5 = fma(ww2_6, v6_5, a2_5);
        a2_6 = fma(ww2_6, v6_6, a2_6);
        a2_7 = fma(ww2_6, v6_7, a2_7);
        let ww3_6 = vec4<f32>(w3_6);
        a3_0 = fma(ww3_6, v6_0, a3_0);
        a3_1 = fma(ww3_6, v6_1, a3_1);
        a3_2 = fma(ww3_6, v6_2, a3_2);
        a3_3 = fma(ww3_6, v6_3, a3_3);
        a3_4 = fma(ww3_6, v6_4, a3_4);
        a3_5 = fma(ww3_6, v6_5, a3_5);
        a3_6 = fma(ww3_6, v6_6, a3_6);
        a3_7 = fma(ww3_6, v6_7, a3_7);
        let v7_0 = subgroupBroadcast(vl0, 7u);
        let v7_1 = subgroupBroadcast(vl1, 7u);
        let v7_2 = subgroupBroadcast(vl2, 7u);
        let v7_3 = subgroupBroadcast(vl3, 7u);
        let v7_4 = subgroupBroadcast(vl4, 7u);
        let v7_5 = subgroupBroadcast(vl5, 7u);
        let v7_6 = subgroupBroadcast(vl6, 7u);
        let v7_7 = subgroupBroadcast(vl7, 7u);
        let ww0_7 = vec4<f32>(w0_7);
        a0_0 = fma(ww0_7, v7_0, a0_0);
        a0_1 = fma(ww0_7, v7_1, a0_1);
        a0_2 = fma(ww0_7, v7_2, a0_2);
        a0_3 = fma(ww0_7, v7_3, a0_3);
        a0_4 = fma(ww0_7, v7_4, a0_4);
        a0_5 = fma(ww0_7, v7_5, a0_5);
        a0_6 = fma(ww0_7, v7_6, a0_6);
        a0_7 = fma(ww0_7, v7_7, a0_7);
        let ww1_7 = vec4<f32>(w1_7);
        a1_0 = fma(ww1_7, v7_0, a1_0);
        a1_1 = fma(ww1_7, v7_1, a1_1);
        a1_2 = fma(ww1_7, v7_2, a1_2);
        a1_3 = fma(ww1_7, v7_3, a1_3);
        a1_4 = fma(ww1_7, v7_4, a1_4);
        a1_5 = fma(ww1_7, v7_5, a1_5);
        a1_6 = fma(ww1_7, v7_6, a1_6);
        a1_7 = fma(ww1_7, v7_7, a1_7);
        let ww2_7 = vec4<f32>(w2_7);
        a2_0 = fma(ww2_7, v7_0, a2_0);
        a2_1 = fma(ww2_7, v7_1, a2_1);
        a2_2 = fma(ww2_7, v7_2, a2_2);
        a2_3 = fma(ww2_7, v7_3, a2_3);
        a2_4 = fma(ww2_7, v7_4, a2_4);
        a2_5 = fma(ww2_7, v7_5, a2_5);
        a2_6 = fma(ww2_7, v7_6, a2_6);
        a2_7 = fma(ww2_7, v7_7, a2_7);
        let ww3_7 = vec4<f32>(w3_7);
        a3_0 = fma(ww3_7, v7_0, a3_0);
        a3_1 = fma(ww3_7, v7_1, a3_1);
        a3_2 = fma(ww3_7, v7_2, a3_2);
        a3_3 = fma(ww3_7, v7_3, a3_3);
        a3_4 = fma(ww3_7, v7_4, a3_4);
        a3_5 = fma(ww3_7, v7_5, a3_5);
        a3_6 = fma(ww3_7, v7_6, a3_6);
        a3_7 = fma(ww3_7, v7_7, a3_7);
    }
    if (lq0 < p.l) {
        let inv = 1.0 / sum0;
        o4[qb0 + 0u] = a0_0 * inv;
        o4[qb0 + 1u] = a0_1 * inv;
        o4[qb0 + 2u] = a0_2 * inv;
        o4[qb0 + 3u] = a0_3 * inv;
        o4[qb0 + 4u] = a0_4 * inv;
        o4[qb0 + 5u] = a0_5 * inv;
        o4[qb0 + 6u] = a0_6 * inv;
        o4[qb0 + 7u] = a0_7 * inv;
    }
    if (lq1 < p.l) {
        let inv = 1.0 / sum1;
        o4[qb1 + 0u] = a1_0 * inv;
        o4[qb1 + 1u] = a1_1 * inv;
        o4[qb1 + 2u] = a1_2 * inv;
        o4[qb1 + 3u] = a1_3 * inv;
        o4[qb1 + 4u] = a1_4 * inv;
        o4[qb1 + 5u] = a1_5 * inv;
        o4[qb1 + 6u] = a1_6 * inv;
        o4[qb1 + 7u] = a1_7 * inv;
    }
    if (lq2 < p.l) {
        let inv = 1.0 / sum2;
        o4[qb2 + 0u] = a2_0 * inv;
        o4[qb2 + 1u] = a2_1 * inv;
        o4[qb2 + 2u] = a2_2 * inv;
        o4[qb2 + 3u] = a2_3 * inv;
        o4[qb2 + 4u] = a2_4 * inv;
        o4[qb2 + 5u] = a2_5 * inv;
        o4[qb2 + 6u] = a2_6 * inv;
        o4[qb2 + 7u] = a2_7 * inv;
    }
    if (lq3 < p.l) {
        let inv = 1.0 / sum3;
        o4[qb3 + 0u] = a3_0 * inv;
        o4[qb3 + 1u] = a3_1 * inv;
        o4[qb3 + 2u] = a3_2 * inv;
        o4[qb3 + 3u] = a3_3 * inv;
        o4[qb3 + 4u] = a3_4 * inv;
        o4[qb3 + 5u] = a3_5 * inv;
        o4[qb3 + 6u] = a3_6 * inv;
        o4[qb3 + 7u] = a3_7 * inv;
    }
}

@compute @workgroup_size(8)
fn row_stats_sg_8(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let lane = lid.x;
    let r0 = wid.x * 32u;
    let lq0 = r0 + 0u + lane;
    let lc0 = min(lq0, p.l - 1u);
    let qb0 = (bh * p.l + lc0) * 8u;
    let qq0_0 = q4[qb0 + 0u] * p.scale;
    let qq0_1 = q4[qb0 + 1u] * p.scale;
    let qq0_2 = q4[qb0 + 2u] * p.scale;
    let qq0_3 = q4[qb0 + 3u] * p.scale;
    let qq0_4 = q4[qb0 + 4u] * p.scale;
    let qq0_5 = q4[qb0 + 5u] * p.scale;
    let qq0_6 = q4[qb0 + 6u] * p.scale;
    let qq0_7 = q4[qb0 + 7u] * p.scale;
    var m0 = NEG_INF;
    var sum0 = 0.0;
    let lq1 = r0 + 8u + lane;
    let lc1 = min(lq1, p.l - 1u);
    let qb1 = (bh * p.l + lc1) * 8u;
    let qq1_0 = q4[qb1 + 0u] * p.scale;
    let qq1_1 = q4[qb1 + 1u] * p.scale;
    let qq1_2 = q4[qb1 + 2u] * p.scale;
    let qq1_3 = q4[qb1 + 3u] * p.scale;
    let qq1_4 = q4[qb1 + 4u] * p.scale;
    let qq1_5 = q4[qb1 + 5u] * p.scale;
    let qq1_6 = q4[qb1 + 6u] * p.scale;
    let qq1_7 = q4[qb1 + 7u] * p.scale;
    var m1 = NEG_INF;
    var sum1 = 0.0;
    let lq2 = r0 + 16u + lane;
    let lc2 = min(lq2, p.l - 1u);
    let qb2 = (bh * p.l + lc2) * 8u;
    let qq2_0 = q4[qb2 + 0u] * p.scale;
    let qq2_1 = q4[qb2 + 1u] * p.scale;
    let qq2_2 = q4[qb2 + 2u] * p.scale;
    let qq2_3 = q4[qb2 + 3u] * p.scale;
    let qq2_4 = q4[qb2 + 4u] * p.scale;
    let qq2_5 = q4[qb2 + 5u] * p.scale;
    let qq2_6 = q4[qb2 + 6u] * p.scale;
    let qq2_7 = q4[qb2 + 7u] * p.scale;
    var m2 = NEG_INF;
    var sum2 = 0.0;
    let lq3 = r0 + 24u + lane;
    let lc3 = min(lq3, p.l - 1u);
    let qb3 = (bh * p.l + lc3) * 8u;
    let qq3_0 = q4[qb3 + 0u] * p.scale;
    let qq3_1 = q4[qb3 + 1u] * p.scale;
    let qq3_2 = q4[qb3 + 2u] * p.scale;
    let qq3_3 = q4[qb3 + 3u] * p.scale;
    let qq3_4 = q4[qb3 + 4u] * p.scale;
    let qq3_5 = q4[qb3 + 5u] * p.scale;
    let qq3_6 = q4[qb3 + 6u] * p.scale;
    let qq3_7 = q4[qb3 + 7u] * p.scale;
    var m3 = NEG_INF;
    var sum3 = 0.0;
    var s0_0 = 0.0; var s0_1 = 0.0; var s0_2 = 0.0; var s0_3 = 0.0; var s0_4 = 0.0; var s0_5 = 0.0; var s0_6 = 0.0; var s0_7 = 0.0; var s1_0 = 0.0; var s1_1 = 0.0; var s1_2 = 0.0; var s1_3 = 0.0; var s1_4 = 0.0; var s1_5 = 0.0; var s1_6 = 0.0; var s1_7 = 0.0; var s2_0 = 0.0; var s2_1 = 0.0; var s2_2 = 0.0; var s2_3 = 0.0; var s2_4 = 0.0; var s2_5 = 0.0; var s2_6 = 0.0; var s2_7 = 0.0; var s3_0 = 0.0; var s3_1 = 0.0; var s3_2 = 0.0; var s3_3 = 0.0; var s3_4 = 0.0; var s3_5 = 0.0; var s3_6 = 0.0; var s3_7 = 0.0;
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, r0 + 32u); }
    for (var s0 = 0u; s0 < send; s0 += 8u) {
        let kb = (bh * p.s + min(s0 + lane, p.s - 1u)) * 8u;
        let kl0 = k4[kb + 0u];
        let kl1 = k4[kb + 1u];
        let kl2 = k4[kb + 2u];
        let kl3 = k4[kb + 3u];
        let kl4 = k4[kb + 4u];
        let kl5 = k4[kb + 5u];
        let kl6 = k4[kb + 6u];
        let kl7 = k4[kb + 7u];
        let k0_0 = subgroupBroadcast(kl0, 0u);
        let k0_1 = subgroupBroadcast(kl1, 0u);
        let k0_2 = subgroupBroadcast(kl2, 0u);
        let k0_3 = subgroupBroadcast(kl3, 0u);
        let k0_4 = subgroupBroadcast(kl4, 0u);
        let k0_5 = subgroupBroadcast(kl5, 0u);
        let k0_6 = subgroupBroadcast(kl6, 0u);
        let k0_7 = subgroupBroadcast(kl7, 0u);
        {
            var dv = qq0_0 * k0_0;
            dv = fma(qq0_1, k0_1, dv);
            dv = fma(qq0_2, k0_2, dv);
            dv = fma(qq0_3, k0_3, dv);
            dv = fma(qq0_4, k0_4, dv);
            dv = fma(qq0_5, k0_5, dv);
            dv = fma(qq0_6, k0_6, dv);
            dv = fma(qq0_7, k0_7, dv);
            s0_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc0)) { s0_0 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k0_0;
            dv = fma(qq1_1, k0_1, dv);
            dv = fma(qq1_2, k0_2, dv);
            dv = fma(qq1_3, k0_3, dv);
            dv = fma(qq1_4, k0_4, dv);
            dv = fma(qq1_5, k0_5, dv);
            dv = fma(qq1_6, k0_6, dv);
            dv = fma(qq1_7, k0_7, dv);
            s1_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc1)) { s1_0 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k0_0;
            dv = fma(qq2_1, k0_1, dv);
            dv = fma(qq2_2, k0_2, dv);
            dv = fma(qq2_3, k0_3, dv);
            dv = fma(qq2_4, k0_4, dv);
            dv = fma(qq2_5, k0_5, dv);
            dv = fma(qq2_6, k0_6, dv);
            dv = fma(qq2_7, k0_7, dv);
            s2_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc2)) { s2_0 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k0_0;
            dv = fma(qq3_1, k0_1, dv);
            dv = fma(qq3_2, k0_2, dv);
            dv = fma(qq3_3, k0_3, dv);
            dv = fma(qq3_4, k0_4, dv);
            dv = fma(qq3_5, k0_5, dv);
            dv = fma(qq3_6, k0_6, dv);
            dv = fma(qq3_7, k0_7, dv);
            s3_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc3)) { s3_0 = NEG_INF; }
        }
        let k1_0 = subgroupBroadcast(kl0, 1u);
        let k1_1 = subgroupBroadcast(kl1, 1u);
        let k1_2 = subgroupBroadcast(kl2, 1u);
        let k1_3 = subgroupBroadcast(kl3, 1u);
        let k1_4 = subgroupBroadcast(kl4, 1u);
        let k1_5 = subgroupBroadcast(kl5, 1u);
        let k1_6 = subgroupBroadcast(kl6, 1u);
        let k1_7 = subgroupBroadcast(kl7, 1u);
        {
            var dv = qq0_0 * k1_0;
            dv = fma(qq0_1, k1_1, dv);
            dv = fma(qq0_2, k1_2, dv);
            dv = fma(qq0_3, k1_3, dv);
            dv = fma(qq0_4, k1_4, dv);
            dv = fma(qq0_5, k1_5, dv);
            dv = fma(qq0_6, k1_6, dv);
            dv = fma(qq0_7, k1_7, dv);
            s0_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc0)) { s0_1 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k1_0;
            dv = fma(qq1_1, k1_1, dv);
            dv = fma(qq1_2, k1_2, dv);
            dv = fma(qq1_3, k1_3, dv);
            dv = fma(qq1_4, k1_4, dv);
            dv = fma(qq1_5, k1_5, dv);
            dv = fma(qq1_6, k1_6, dv);
            dv = fma(qq1_7, k1_7, dv);
            s1_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc1)) { s1_1 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k1_0;
            dv = fma(qq2_1, k1_1, dv);
            dv = fma(qq2_2, k1_2, dv);
            dv = fma(qq2_3, k1_3, dv);
            dv = fma(qq2_4, k1_4, dv);
            dv = fma(qq2_5, k1_5, dv);
            dv = fma(qq2_6, k1_6, dv);
            dv = fma(qq2_7, k1_7, dv);
            s2_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc2)) { s2_1 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k1_0;
            dv = fma(qq3_1, k1_1, dv);
            dv = fma(qq3_2, k1_2, dv);
            dv = fma(qq3_3, k1_3, dv);
            dv = fma(qq3_4, k1_4, dv);
            dv = fma(qq3_5, k1_5, dv);
            dv = fma(qq3_6, k1_6, dv);
            dv = fma(qq3_7, k1_7, dv);
            s3_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc3)) { s3_1 = NEG_INF; }
        }
        let k2_0 = subgroupBroadcast(kl0, 2u);
        let k2_1 = subgroupBroadcast(kl1, 2u);
        let k2_2 = subgroupBroadcast(kl2, 2u);
        let k2_3 = subgroupBroadcast(kl3, 2u);
        let k2_4 = subgroupBroadcast(kl4, 2u);
        let k2_5 = subgroupBroadcast(kl5, 2u);
        let k2_6 = subgroupBroadcast(kl6, 2u);
        let k2_7 = subgroupBroadcast(kl7, 2u);
        {
            var dv = qq0_0 * k2_0;
            dv = fma(qq0_1, k2_1, dv);
            dv = fma(qq0_2, k2_2, dv);
            dv = fma(qq0_3, k2_3, dv);
            dv = fma(qq0_4, k2_4, dv);
            dv = fma(qq0_5, k2_5, dv);
            dv = fma(qq0_6, k2_6, dv);
            dv = fma(qq0_7, k2_7, dv);
            s0_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc0)) { s0_2 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k2_0;
            dv = fma(qq1_1, k2_1, dv);
            dv = fma(qq1_2, k2_2, dv);
            dv = fma(qq1_3, k2_3, dv);
            dv = fma(qq1_4, k2_4, dv);
            dv = fma(qq1_5, k2_5, dv);
            dv = fma(qq1_6, k2_6, dv);
            dv = fma(qq1_7, k2_7, dv);
            s1_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc1)) { s1_2 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k2_0;
            dv = fma(qq2_1, k2_1, dv);
            dv = fma(qq2_2, k2_2, dv);
            dv = fma(qq2_3, k2_3, dv);
            dv = fma(qq2_4, k2_4, dv);
            dv = fma(qq2_5, k2_5, dv);
            dv = fma(qq2_6, k2_6, dv);
            dv = fma(qq2_7, k2_7, dv);
            s2_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc2)) { s2_2 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k2_0;
            dv = fma(qq3_1, k2_1, dv);
            dv = fma(qq3_2, k2_2, dv);
            dv = fma(qq3_3, k2_3, dv);
            dv = fma(qq3_4, k2_4, dv);
            dv = fma(qq3_5, k2_5, dv);
            dv = fma(qq3_6, k2_6, dv);
            dv = fma(qq3_7, k2_7, dv);
            s3_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc3)) { s3_2 = NEG_INF; }
        }
        let k3_0 = subgroupBroadcast(kl0, 3u);
        let k3_1 = subgroupBroadcast(kl1, 3u);
        let k3_2 = subgroupBroadcast(kl2, 3u);
        let k3_3 = subgroupBroadcast(kl3, 3u);
        let k3_4 = subgroupBroadcast(kl4, 3u);
        let k3_5 = subgroupBroadcast(kl5, 3u);
        let k3_6 = subgroupBroadcast(kl6, 3u);
        let k3_7 = subgroupBroadcast(kl7, 3u);
        {
            var dv = qq0_0 * k3_0;
            dv = fma(qq0_1, k3_1, dv);
            dv = fma(qq0_2, k3_2, dv);
            dv = fma(qq0_3, k3_3, dv);
            dv = fma(qq0_4, k3_4, dv);
            dv = fma(qq0_5, k3_5, dv);
            dv = fma(qq0_6, k3_6, dv);
            dv = fma(qq0_7, k3_7, dv);
            s0_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc0)) { s0_3 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k3_0;
            dv = fma(qq1_1, k3_1, dv);
            dv = fma(qq1_2, k3_2, dv);
            dv = fma(qq1_3, k3_3, dv);
            dv = fma(qq1_4, k3_4, dv);
            dv = fma(qq1_5, k3_5, dv);
            dv = fma(qq1_6, k3_6, dv);
            dv = fma(qq1_7, k3_7, dv);
            s1_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc1)) { s1_3 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k3_0;
            dv = fma(qq2_1, k3_1, dv);
            dv = fma(qq2_2, k3_2, dv);
            dv = fma(qq2_3, k3_3, dv);
            dv = fma(qq2_4, k3_4, dv);
            dv = fma(qq2_5, k3_5, dv);
            dv = fma(qq2_6, k3_6, dv);
            dv = fma(qq2_7, k3_7, dv);
            s2_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc2)) { s2_3 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k3_0;
            dv = fma(qq3_1, k3_1, dv);
            dv = fma(qq3_2, k3_2, dv);
            dv = fma(qq3_3, k3_3, dv);
            dv = fma(qq3_4, k3_4, dv);
            dv = fma(qq3_5, k3_5, dv);
            dv = fma(qq3_6, k3_6, dv);
            dv = fma(qq3_7, k3_7, dv);
            s3_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc3)) { s3_3 = NEG_INF; }
        }
        let k4_0 = subgroupBroadcast(kl0, 4u);
        let k4_1 = subgroupBroadcast(kl1, 4u);
        let k4_2 = subgroupBroadcast(kl2, 4u);
        let k4_3 = subgroupBroadcast(kl3, 4u);
        let k4_4 = subgroupBroadcast(kl4, 4u);
        let k4_5 = subgroupBroadcast(kl5, 4u);
        let k4_6 = subgroupBroadcast(kl6, 4u);
        let k4_7 = subgroupBroadcast(kl7, 4u);
        {
            var dv = qq0_0 * k4_0;
            dv = fma(qq0_1, k4_1, dv);
            dv = fma(qq0_2, k4_2, dv);
            dv = fma(qq0_3, k4_3, dv);
            dv = fma(qq0_4, k4_4, dv);
            dv = fma(qq0_5, k4_5, dv);
            dv = fma(qq0_6, k4_6, dv);
            dv = fma(qq0_7, k4_7, dv);
            s0_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc0)) { s0_4 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k4_0;
            dv = fma(qq1_1, k4_1, dv);
            dv = fma(qq1_2, k4_2, dv);
            dv = fma(qq1_3, k4_3, dv);
            dv = fma(qq1_4, k4_4, dv);
            dv = fma(qq1_5, k4_5, dv);
            dv = fma(qq1_6, k4_6, dv);
            dv = fma(qq1_7, k4_7, dv);
            s1_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc1)) { s1_4 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k4_0;
            dv = fma(qq2_1, k4_1, dv);
            dv = fma(qq2_2, k4_2, dv);
            dv = fma(qq2_3, k4_3, dv);
            dv = fma(qq2_4, k4_4, dv);
            dv = fma(qq2_5, k4_5, dv);
            dv = fma(qq2_6, k4_6, dv);
            dv = fma(qq2_7, k4_7, dv);
            s2_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc2)) { s2_4 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k4_0;
            dv = fma(qq3_1, k4_1, dv);
            dv = fma(qq3_2, k4_2, dv);
            dv = fma(qq3_3, k4_3, dv);
            dv = fma(qq3_4, k4_4, dv);
            dv = fma(qq3_5, k4_5, dv);
            dv = fma(qq3_6, k4_6, dv);
            dv = fma(qq3_7, k4_7, dv);
            s3_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc3)) { s3_4 = NEG_INF; }
        }
        let k5_0 = subgroupBroadcast(kl0, 5u);
        let k5_1 = subgroupBroadcast(kl1, 5u);
        let k5_2 = subgroupBroadcast(kl2, 5u);
        let k5_3 = subgroupBroadcast(kl3, 5u);
        let k5_4 = subgroupBroadcast(kl4, 5u);
        let k5_5 = subgroupBroadcast(kl5, 5u);
        let k5_6 = subgroupBroadcast(kl6, 5u);
        let k5_7 = subgroupBroadcast(kl7, 5u);
        {
            var dv = qq0_0 * k5_0;
            dv = fma(qq0_1, k5_1, dv);
            dv = fma(qq0_2, k5_2, dv);
            dv = fma(qq0_3, k5_3, dv);
            dv = fma(qq0_4, k5_4, dv);
            dv = fma(qq0_5, k5_5, dv);
            dv = fma(qq0_6, k5_6, dv);
            dv = fma(qq0_7, k5_7, dv);
            s0_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc0)) { s0_5 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k5_0;
            dv = fma(qq1_1, k5_1, dv);
            dv = fma(qq1_2, k5_2, dv);
            dv = fma(qq1_3, k5_3, dv);
            dv = fma(qq1_4, k5_4, dv);
            dv = fma(qq1_5, k5_5, dv);
            dv = fma(qq1_6, k5_6, dv);
            dv = fma(qq1_7, k5_7, dv);
            s1_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc1)) { s1_5 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k5_0;
            dv = fma(qq2_1, k5_1, dv);
            dv = fma(qq2_2, k5_2, dv);
            dv = fma(qq2_3, k5_3, dv);
            dv = fma(qq2_4, k5_4, dv);
            dv = fma(qq2_5, k5_5, dv);
            dv = fma(qq2_6, k5_6, dv);
            dv = fma(qq2_7, k5_7, dv);
            s2_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc2)) { s2_5 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k5_0;
            dv = fma(qq3_1, k5_1, dv);
            dv = fma(qq3_2, k5_2, dv);
            dv = fma(qq3_3, k5_3, dv);
            dv = fma(qq3_4, k5_4, dv);
            dv = fma(qq3_5, k5_5, dv);
            dv = fma(qq3_6, k5_6, dv);
            dv = fma(qq3_7, k5_7, dv);
            s3_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc3)) { s3_5 = NEG_INF; }
        }
        let k6_0 = subgroupBroadcast(kl0, 6u);
        let k6_1 = subgroupBroadcast(kl1, 6u);
        let k6_2 = subgroupBroadcast(kl2, 6u);
        let k6_3 = subgroupBroadcast(kl3, 6u);
        let k6_4 = subgroupBroadcast(kl4, 6u);
        let k6_5 = subgroupBroadcast(kl5, 6u);
        let k6_6 = subgroupBroadcast(kl6, 6u);
        let k6_7 = subgroupBroadcast(kl7, 6u);
        {
            var dv = qq0_0 * k6_0;
            dv = fma(qq0_1, k6_1, dv);
            dv = fma(qq0_2, k6_2, dv);
            dv = fma(qq0_3, k6_3, dv);
            dv = fma(qq0_4, k6_4, dv);
            dv = fma(qq0_5, k6_5, dv);
            dv = fma(qq0_6, k6_6, dv);
            dv = fma(qq0_7, k6_7, dv);
            s0_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc0)) { s0_6 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k6_0;
            dv = fma(qq1_1, k6_1, dv);
            dv = fma(qq1_2, k6_2, dv);
            dv = fma(qq1_3, k6_3, dv);
            dv = fma(qq1_4, k6_4, dv);
            dv = fma(qq1_5, k6_5, dv);
            dv = fma(qq1_6, k6_6, dv);
            dv = fma(qq1_7, k6_7, dv);
            s1_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc1)) { s1_6 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k6_0;
            dv = fma(qq2_1, k6_1, dv);
            dv = fma(qq2_2, k6_2, dv);
            dv = fma(qq2_3, k6_3, dv);
            dv = fma(qq2_4, k6_4, dv);
            dv = fma(qq2_5, k6_5, dv);
            dv = fma(qq2_6, k6_6, dv);
            dv = fma(qq2_7, k6_7, dv);
            s2_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc2)) { s2_6 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k6_0;
            dv = fma(qq3_1, k6_1, dv);
            dv = fma(qq3_2, k6_2, dv);
            dv = fma(qq3_3, k6_3, dv);
            dv = fma(qq3_4, k6_4, dv);
            dv = fma(qq3_5, k6_5, dv);
            dv = fma(qq3_6, k6_6, dv);
            dv = fma(qq3_7, k6_7, dv);
            s3_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc3)) { s3_6 = NEG_INF; }
        }
        let k7_0 = subgroupBroadcast(kl0, 7u);
        let k7_1 = subgroupBroadcast(kl1, 7u);
        let k7_2 = subgroupBroadcast(kl2, 7u);
        let k7_3 = subgroupBroadcast(kl3, 7u);
        let k7_4 = subgroupBroadcast(kl4, 7u);
        let k7_5 = subgroupBroadcast(kl5, 7u);
        let k7_6 = subgroupBroadcast(kl6, 7u);
        let k7_7 = subgroupBroadcast(kl7, 7u);
        {
            var dv = qq0_0 * k7_0;
            dv = fma(qq0_1, k7_1, dv);
            dv = fma(qq0_2, k7_2, dv);
            dv = fma(qq0_3, k7_3, dv);
            dv = fma(qq0_4, k7_4, dv);
            dv = fma(qq0_5, k7_5, dv);
            dv = fma(qq0_6, k7_6, dv);
            dv = fma(qq0_7, k7_7, dv);
            s0_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc0)) { s0_7 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k7_0;
            dv = fma(qq1_1, k7_1, dv);
            dv = fma(qq1_2, k7_2, dv);
            dv = fma(qq1_3, k7_3, dv);
            dv = fma(qq1_4, k7_4, dv);
            dv = fma(qq1_5, k7_5, dv);
            dv = fma(qq1_6, k7_6, dv);
            dv = fma(qq1_7, k7_7, dv);
            s1_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc1)) { s1_7 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k7_0;
            dv = fma(qq2_1, k7_1, dv);
            dv = fma(qq2_2, k7_2, dv);
            dv = fma(qq2_3, k7_3, dv);
            dv = fma(qq2_4, k7_4, dv);
            dv = fma(qq2_5, k7_5, dv);
            dv = fma(qq2_6, k7_6, dv);
            dv = fma(qq2_7, k7_7, dv);
            s2_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc2)) { s2_7 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k7_0;
            dv = fma(qq3_1, k7_1, dv);
            dv = fma(qq3_2, k7_2, dv);
            dv = fma(qq3_3, k7_3, dv);
            dv = fma(qq3_4, k7_4, dv);
            dv = fma(qq3_5, k7_5, dv);
            dv = fma(qq3_6, k7_6, dv);
            dv = fma(qq3_7, k7_7, dv);
            s3_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc3)) { s3_7 = NEG_INF; }
        }
        let mb0 = max(m0, max(max(max(max(max(max(max(s0_0, s0_1), s0_2), s0_3), s0_4), s0_5), s0_6), s0_7));
        sum0 = sum0 * exp(m0 - mb0) + exp(s0_0 - mb0) + exp(s0_1 - mb0) + exp(s0_2 - mb0) + exp(s0_3 - mb0) + exp(s0_4 - mb0) + exp(s0_5 - mb0) + exp(s0_6 - mb0) + exp(s0_7 - mb0);
        m0 = mb0;
        let mb1 = max(m1, max(max(max(max(max(max(max(s1_0, s1_1), s1_2), s1_3), s1_4), s1_5), s1_6), s1_7));
        sum1 = sum1 * exp(m1 - mb1) + exp(s1_0 - mb1) + exp(s1_1 - mb1) + exp(s1_2 - mb1) + exp(s1_3 - mb1) + exp(s1_4 - mb1) + exp(s1_5 - mb1) + exp(s1_6 - mb1) + exp(s1_7 - mb1);
        m1 = mb1;
        let mb2 = max(m2, max(max(max(max(max(max(max(s2_0, s2_1), s2_2), s2_3), s2_4), s2_5), s2_6), s2_7));
        sum2 = sum2 * exp(m2 - mb2) + exp(s2_0 - mb2) + exp(s2_1 - mb2) + exp(s2_2 - mb2) + exp(s2_3 - mb2) + exp(s2_4 - mb2) + exp(s2_5 - mb2) + exp(s2_6 - mb2) + exp(s2_7 - mb2);
        m2 = mb2;
        let mb3 = max(m3, max(max(max(max(max(max(max(s3_0, s3_1), s3_2), s3_3), s3_4), s3_5), s3_6), s3_7));
        sum3 = sum3 * exp(m3 - mb3) + exp(s3_0 - mb3) + exp(s3_1 - mb3) + exp(s3_2 - mb3) + exp(s3_3 - mb3) + exp(s3_4 - mb3) + exp(s3_5 - mb3) + exp(s3_6 - mb3) + exp(s3_7 - mb3);
        m3 = mb3;
    }
    if (lq0 < p.l) {
        var dd = o4[qb0 + 0u] * v4[qb0 + 0u];
        dd = fma(o4[qb0 + 1u], v4[qb0 + 1u], dd);
        dd = fma(o4[qb0 + 2u], v4[qb0 + 2u], dd);
        dd = fma(o4[qb0 + 3u], v4[qb0 + 3u], dd);
        dd = fma(o4[qb0 + 4u], v4[qb0 + 4u], dd);
        dd = fma(o4[qb0 + 5u], v4[qb0 + 5u], dd);
        dd = fma(o4[qb0 + 6u], v4[qb0 + 6u], dd);
        dd = fma(o4[qb0 + 7u], v4[qb0 + 7u], dd);
        let qi = bh * p.l + lq0;
        b6[2u * qi] = m0 + log(sum0);
        b6[2u * qi + 1u] = dd.x + dd.y + dd.z + dd.w;
    }
    if (lq1 < p.l) {
        var dd = o4[qb1 + 0u] * v4[qb1 + 0u];
        dd = fma(o4[qb1 + 1u], v4[qb1 + 1u], dd);
        dd = fma(o4[qb1 + 2u], v4[qb1 + 2u], dd);
        dd = fma(o4[qb1 + 3u], v4[qb1 + 3u], dd);
        dd = fma(o4[qb1 + 4u], v4[qb1 + 4u], dd);
        dd = fma(o4[qb1 + 5u], v4[qb1 + 5u], dd);
        dd = fma(o4[qb1 + 6u], v4[qb1 + 6u], dd);
        dd = fma(o4[qb1 + 7u], v4[qb1 + 7u], dd);
        let qi = bh * p.l + lq1;
        b6[2u * qi] = m1 + log(sum1);
        b6[2u * qi + 1u] = dd.x + dd.y + dd.z + dd.w;
    }
    if (lq2 < p.l) {
        var dd = o4[qb2 + 0u] * v4[qb2 + 0u];
        dd = fma(o4[qb2 + 1u], v4[qb2 + 1u], dd);
        dd = fma(o4[qb2 + 2u], v4[qb2 + 2u], dd);
        dd = fma(o4[qb2 + 3u], v4[qb2 + 3u], dd);
        dd = fma(o4[qb2 + 4u], v4[qb2 + 4u], dd);
        dd = fma(o4[qb2 + 5u], v4[qb2 + 5u], dd);
        dd = fma(o4[qb2 + 6u], v4[qb2 + 6u], dd);
        dd = fma(o4[qb2 + 7u], v4[qb2 + 7u], dd);
        let qi = bh * p.l + lq2;
        b6[2u * qi] = m2 + log(sum2);
        b6[2u * qi + 1u] = dd.x + dd.y + dd.z + dd.w;
    }
    if (lq3 < p.l) {
        var dd = o4[qb3 + 0u] * v4[qb3 + 0u];
        dd = fma(o4[qb3 + 1u], v4[qb3 + 1u], dd);
        dd = fma(o4[qb3 + 2u], v4[qb3 + 2u], dd);
        dd = fma(o4[qb3 + 3u], v4[qb3 + 3u], dd);
        dd = fma(o4[qb3 + 4u], v4[qb3 + 4u], dd);
        dd = fma(o4[qb3 + 5u], v4[qb3 + 5u], dd);
        dd = fma(o4[qb3 + 6u], v4[qb3 + 6u], dd);
        dd = fma(o4[qb3 + 7u], v4[qb3 + 7u], dd);
        let qi = bh * p.l + lq3;
        b6[2u * qi] = m3 + log(sum3);
        b6[2u * qi + 1u] = dd.x + dd.y + dd.z + dd.w;
    }
}

@compute @workgroup_size(8)
fn backward_q_sg_8(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let lane = lid.x;
    let r0 = wid.x * 16u;
    let lq0 = r0 + 0u + lane;
    let lc0 = min(lq0, p.l - 1u);
    let qi0 = bh * p.l + lc0;
    let lse0 = b6[2u * qi0];
    let dd0 = b6[2u * qi0 + 1u];
    let qq0_0 = q4[qi0 * 8u + 0u] * p.scale;
    let go0_0 = o4[qi0 * 8u + 0u];
    var g0_0 = vec4<f32>(0.0);
    let qq0_1 = q4[qi0 * 8u + 1u] * p.scale;
    let go0_1 = o4[qi0 * 8u + 1u];
    var g0_1 = vec4<f32>(0.0);
    let qq0_2 = q4[qi0 * 8u + 2u] * p.scale;
    let go0_2 = o4[qi0 * 8u + 2u];
    var g0_2 = vec4<f32>(0.0);
    let qq0_3 = q4[qi0 * 8u + 3u] * p.scale;
    let go0_3 = o4[qi0 * 8u + 3u];
    var g0_3 = vec4<f32>(0.0);
    let qq0_4 = q4[qi0 * 8u + 4u] * p.scale;
    let go0_4 = o4[qi0 * 8u + 4u];
    var g0_4 = vec4<f32>(0.0);
    let qq0_5 = q4[qi0 * 8u + 5u] * p.scale;
    let go0_5 = o4[qi0 * 8u + 5u];
    var g0_5 = vec4<f32>(0.0);
    let qq0_6 = q4[qi0 * 8u + 6u] * p.scale;
    let go0_6 = o4[qi0 * 8u + 6u];
    var g0_6 = vec4<f32>(0.0);
    let qq0_7 = q4[qi0 * 8u + 7u] * p.scale;
    let go0_7 = o4[qi0 * 8u + 7u];
    var g0_7 = vec4<f32>(0.0);
    let lq1 = r0 + 8u + lane;
    let lc1 = min(lq1, p.l - 1u);
    let qi1 = bh * p.l + lc1;
    let lse1 = b6[2u * qi1];
    let dd1 = b6[2u * qi1 + 1u];
    let qq1_0 = q4[qi1 * 8u + 0u] * p.scale;
    let go1_0 = o4[qi1 * 8u + 0u];
    var g1_0 = vec4<f32>(0.0);
    let qq1_1 = q4[qi1 * 8u + 1u] * p.scale;
    let go1_1 = o4[qi1 * 8u + 1u];
    var g1_1 = vec4<f32>(0.0);
    let qq1_2 = q4[qi1 * 8u + 2u] * p.scale;
    let go1_2 = o4[qi1 * 8u + 2u];
    var g1_2 = vec4<f32>(0.0);
    let qq1_3 = q4[qi1 * 8u + 3u] * p.scale;
    let go1_3 = o4[qi1 * 8u + 3u];
    var g1_3 = vec4<f32>(0.0);
    let qq1_4 = q4[qi1 * 8u + 4u] * p.scale;
    let go1_4 = o4[qi1 * 8u + 4u];
    var g1_4 = vec4<f32>(0.0);
    let qq1_5 = q4[qi1 * 8u + 5u] * p.scale;
    let go1_5 = o4[qi1 * 8u + 5u];
    var g1_5 = vec4<f32>(0.0);
    let qq1_6 = q4[qi1 * 8u + 6u] * p.scale;
    let go1_6 = o4[qi1 * 8u + 6u];
    var g1_6 = vec4<f32>(0.0);
    let qq1_7 = q4[qi1 * 8u + 7u] * p.scale;
    let go1_7 = o4[qi1 * 8u + 7u];
    var g1_7 = vec4<f32>(0.0);
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, r0 + 16u); }
    for (var s0 = 0u; s0 < send; s0 += 8u) {
        let kb = (bh * p.s + min(s0 + lane, p.s - 1u)) * 8u;
        let kl0 = k4[kb + 0u];
        let vl0 = v4[kb + 0u];
        let kl1 = k4[kb + 1u];
        let vl1 = v4[kb + 1u];
        let kl2 = k4[kb + 2u];
        let vl2 = v4[kb + 2u];
        let kl3 = k4[kb + 3u];
        let vl3 = v4[kb + 3u];
        let kl4 = k4[kb + 4u];
        let vl4 = v4[kb + 4u];
        let kl5 = k4[kb + 5u];
        let vl5 = v4[kb + 5u];
        let kl6 = k4[kb + 6u];
        let vl6 = v4[kb + 6u];
        let kl7 = k4[kb + 7u];
        let vl7 = v4[kb + 7u];
        let k0_0 = subgroupBroadcast(kl0, 0u);
        let v0_0 = subgroupBroadcast(vl0, 0u);
        let k0_1 = subgroupBroadcast(kl1, 0u);
        let v0_1 = subgroupBroadcast(vl1, 0u);
        let k0_2 = subgroupBroadcast(kl2, 0u);
        let v0_2 = subgroupBroadcast(vl2, 0u);
        let k0_3 = subgroupBroadcast(kl3, 0u);
        let v0_3 = subgroupBroadcast(vl3, 0u);
        let k0_4 = subgroupBroadcast(kl4, 0u);
        let v0_4 = subgroupBroadcast(vl4, 0u);
        let k0_5 = subgroupBroadcast(kl5, 0u);
        let v0_5 = subgroupBroadcast(vl5, 0u);
        let k0_6 = subgroupBroadcast(kl6, 0u);
        let v0_6 = subgroupBroadcast(vl6, 0u);
        let k0_7 = subgroupBroadcast(kl7, 0u);
        let v0_7 = subgroupBroadcast(vl7, 0u);
        {
            var sv = qq0_0 * k0_0;
            sv = fma(qq0_1, k0_1, sv);
            sv = fma(qq0_2, k0_2, sv);
            sv = fma(qq0_3, k0_3, sv);
            sv = fma(qq0_4, k0_4, sv);
            sv = fma(qq0_5, k0_5, sv);
            sv = fma(qq0_6, k0_6, sv);
            sv = fma(qq0_7, k0_7, sv);
            var dp = go0_0 * v0_0;
            dp = fma(go0_1, v0_1, dp);
            dp = fma(go0_2, v0_2, dp);
            dp = fma(go0_3, v0_3, dp);
            dp = fma(go0_4, v0_4, dp);
            dp = fma(go0_5, v0_5, dp);
            dp = fma(go0_6, v0_6, dp);
            dp = fma(go0_7, v0_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k0_0, g0_0);
            g0_1 = fma(ds, k0_1, g0_1);
            g0_2 = fma(ds, k0_2, g0_2);
            g0_3 = fma(ds, k0_3, g0_3);
            g0_4 = fma(ds, k0_4, g0_4);
            g0_5 = fma(ds, k0_5, g0_5);
            g0_6 = fma(ds, k0_6, g0_6);
            g0_7 = fma(ds, k0_7, g0_7);
        }
        {
            var sv = qq1_0 * k0_0;
            sv = fma(qq1_1, k0_1, sv);
            sv = fma(qq1_2, k0_2, sv);
            sv = fma(qq1_3, k0_3, sv);
            sv = fma(qq1_4, k0_4, sv);
            sv = fma(qq1_5, k0_5, sv);
            sv = fma(qq1_6, k0_6, sv);
            sv = fma(qq1_7, k0_7, sv);
            var dp = go1_0 * v0_0;
            dp = fma(go1_1, v0_1, dp);
            dp = fma(go1_2, v0_2, dp);
            dp = fma(go1_3, v0_3, dp);
            dp = fma(go1_4, v0_4, dp);
            dp = fma(go1_5, v0_5, dp);
            dp = fma(go1_6, v0_6, dp);
            dp = fma(go1_7, v0_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k0_0, g1_0);
            g1_1 = fma(ds, k0_1, g1_1);
            g1_2 = fma(ds, k0_2, g1_2);
            g1_3 = fma(ds, k0_3, g1_3);
            g1_4 = fma(ds, k0_4, g1_4);
            g1_5 = fma(ds, k0_5, g1_5);
            g1_6 = fma(ds, k0_6, g1_6);
            g1_7 = fma(ds, k0_7, g1_7);
        }
        let k1_0 = subgroupBroadcast(kl0, 1u);
        let v1_0 = subgroupBroadcast(vl0, 1u);
        let k1_1 = subgroupBroadcast(kl1, 1u);
        let v1_1 = subgroupBroadcast(vl1, 1u);
        let k1_2 = subgroupBroadcast(kl2, 1u);
        let v1_2 = subgroupBroadcast(vl2, 1u);
        let k1_3 = subgroupBroadcast(kl3, 1u);
        let v1_3 = subgroupBroadcast(vl3, 1u);
        let k1_4 = subgroupBroadcast(kl4, 1u);
        let v1_4 = subgroupBroadcast(vl4, 1u);
        let k1_5 = subgroupBroadcast(kl5, 1u);
        let v1_5 = subgroupBroadcast(vl5, 1u);
        let k1_6 = subgroupBroadcast(kl6, 1u);
        let v1_6 = subgroupBroadcast(vl6, 1u);
        let k1_7 = subgroupBroadcast(kl7, 1u);
        let v1_7 = subgroupBroadcast(vl7, 1u);
        {
            var sv = qq0_0 * k1_0;
            sv = fma(qq0_1, k1_1, sv);
            sv = fma(qq0_2, k1_2, sv);
            sv = fma(qq0_3, k1_3, sv);
            sv = fma(qq0_4, k1_4, sv);
            sv = fma(qq0_5, k1_5, sv);
            sv = fma(qq0_6, k1_6, sv);
            sv = fma(qq0_7, k1_7, sv);
            var dp = go0_0 * v1_0;
            dp = fma(go0_1, v1_1, dp);
            dp = fma(go0_2, v1_2, dp);
            dp = fma(go0_3, v1_3, dp);
            dp = fma(go0_4, v1_4, dp);
            dp = fma(go0_5, v1_5, dp);
            dp = fma(go0_6, v1_6, dp);
            dp = fma(go0_7, v1_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k1_0, g0_0);
            g0_1 = fma(ds, k1_1, g0_1);
            g0_2 = fma(ds, k1_2, g0_2);
            g0_3 = fma(ds, k1_3, g0_3);
            g0_4 = fma(ds, k1_4, g0_4);
            g0_5 = fma(ds, k1_5, g0_5);
            g0_6 = fma(ds, k1_6, g0_6);
            g0_7 = fma(ds, k1_7, g0_7);
        }
        {
            var sv = qq1_0 * k1_0;
            sv = fma(qq1_1, k1_1, sv);
            sv = fma(qq1_2, k1_2, sv);
            sv = fma(qq1_3, k1_3, sv);
            sv = fma(qq1_4, k1_4, sv);
            sv = fma(qq1_5, k1_5, sv);
            sv = fma(qq1_6, k1_6, sv);
            sv = fma(qq1_7, k1_7, sv);
            var dp = go1_0 * v1_0;
            dp = fma(go1_1, v1_1, dp);
            dp = fma(go1_2, v1_2, dp);
            dp = fma(go1_3, v1_3, dp);
            dp = fma(go1_4, v1_4, dp);
            dp = fma(go1_5, v1_5, dp);
            dp = fma(go1_6, v1_6, dp);
            dp = fma(go1_7, v1_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k1_0, g1_0);
            g1_1 = fma(ds, k1_1, g1_1);
            g1_2 = fma(ds, k1_2, g1_2);
            g1_3 = fma(ds, k1_3, g1_3);
            g1_4 = fma(ds, k1_4, g1_4);
            g1_5 = fma(ds, k1_5, g1_5);
            g1_6 = fma(ds, k1_6, g1_6);
            g1_7 = fma(ds, k1_7, g1_7);
        }
        let k2_0 = subgroupBroadcast(kl0, 2u);
        let v2_0 = subgroupBroadcast(vl0, 2u);
        let k2_1 = subgroupBroadcast(kl1, 2u);
        let v2_1 = subgroupBroadcast(vl1, 2u);
        let k2_2 = subgroupBroadcast(kl2, 2u);
        let v2_2 = subgroupBroadcast(vl2, 2u);
        let k2_3 = subgroupBroadcast(kl3, 2u);
        let v2_3 = subgroupBroadcast(vl3, 2u);
        let k2_4 = subgroupBroadcast(kl4, 2u);
        let v2_4 = subgroupBroadcast(vl4, 2u);
        let k2_5 = subgroupBroadcast(kl5, 2u);
        let v2_5 = subgroupBroadcast(vl5, 2u);
        let k2_6 = subgroupBroadcast(kl6, 2u);
        let v2_6 = subgroupBroadcast(vl6, 2u);
        let k2_7 = subgroupBroadcast(kl7, 2u);
        let v2_7 = subgroupBroadcast(vl7, 2u);
        {
            var sv = qq0_0 * k2_0;
            sv = fma(qq0_1, k2_1, sv);
            sv = fma(qq0_2, k2_2, sv);
            sv = fma(qq0_3, k2_3, sv);
            sv = fma(qq0_4, k2_4, sv);
            sv = fma(qq0_5, k2_5, sv);
            sv = fma(qq0_6, k2_6, sv);
            sv = fma(qq0_7, k2_7, sv);
            var dp = go0_0 * v2_0;
            dp = fma(go0_1, v2_1, dp);
            dp = fma(go0_2, v2_2, dp);
            dp = fma(go0_3, v2_3, dp);
            dp = fma(go0_4, v2_4, dp);
            dp = fma(go0_5, v2_5, dp);
            dp = fma(go0_6, v2_6, dp);
            dp = fma(go0_7, v2_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k2_0, g0_0);
            g0_1 = fma(ds, k2_1, g0_1);
            g0_2 = fma(ds, k2_2, g0_2);
            g0_3 = fma(ds, k2_3, g0_3);
            g0_4 = fma(ds, k2_4, g0_4);
            g0_5 = fma(ds, k2_5, g0_5);
            g0_6 = fma(ds, k2_6, g0_6);
            g0_7 = fma(ds, k2_7, g0_7);
        }
        {
            var sv = qq1_0 * k2_0;
            sv = fma(qq1_1, k2_1, sv);
            sv = fma(qq1_2, k2_2, sv);
            sv = fma(qq1_3, k2_3, sv);
            sv = fma(qq1_4, k2_4, sv);
            sv = fma(qq1_5, k2_5, sv);
            sv = fma(qq1_6, k2_6, sv);
            sv = fma(qq1_7, k2_7, sv);
            var dp = go1_0 * v2_0;
            dp = fma(go1_1, v2_1, dp);
            dp = fma(go1_2, v2_2, dp);
            dp = fma(go1_3, v2_3, dp);
            dp = fma(go1_4, v2_4, dp);
            dp = fma(go1_5, v2_5, dp);
            dp = fma(go1_6, v2_6, dp);
            dp = fma(go1_7, v2_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k2_0, g1_0);
            g1_1 = fma(ds, k2_1, g1_1);
            g1_2 = fma(ds, k2_2, g1_2);
            g1_3 = fma(ds, k2_3, g1_3);
            g1_4 = fma(ds, k2_4, g1_4);
            g1_5 = fma(ds, k2_5, g1_5);
            g1_6 = fma(ds, k2_6, g1_6);
            g1_7 = fma(ds, k2_7, g1_7);
        }
        let k3_0 = subgroupBroadcast(kl0, 3u);
        let v3_0 = subgroupBroadcast(vl0, 3u);
        let k3_1 = subgroupBroadcast(kl1, 3u);
        let v3_1 = subgroupBroadcast(vl1, 3u);
        let k3_2 = subgroupBroadcast(kl2, 3u);
        let v3_2 = subgroupBroadcast(vl2, 3u);
        let k3_3 = subgroupBroadcast(kl3, 3u);
        let v3_3 = subgroupBroadcast(vl3, 3u);
        let k3_4 = subgroupBroadcast(kl4, 3u);
        let v3_4 = subgroupBroadcast(vl4, 3u);
        let k3_5 = subgroupBroadcast(kl5, 3u);
        let v3_5 = subgroupBroadcast(vl5, 3u);
        let k3_6 = subgroupBroadcast(kl6, 3u);
        let v3_6 = subgroupBroadcast(vl6, 3u);
        let k3_7 = subgroupBroadcast(kl7, 3u);
        let v3_7 = subgroupBroadcast(vl7, 3u);
        {
            var sv = qq0_0 * k3_0;
            sv = fma(qq0_1, k3_1, sv);
            sv = fma(qq0_2, k3_2, sv);
            sv = fma(qq0_3, k3_3, sv);
            sv = fma(qq0_4, k3_4, sv);
            sv = fma(qq0_5, k3_5, sv);
            sv = fma(qq0_6, k3_6, sv);
            sv = fma(qq0_7, k3_7, sv);
            var dp = go0_0 * v3_0;
            dp = fma(go0_1, v3_1, dp);
            dp = fma(go0_2, v3_2, dp);
            dp = fma(go0_3, v3_3, dp);
            dp = fma(go0_4, v3_4, dp);
            dp = fma(go0_5, v3_5, dp);
            dp = fma(go0_6, v3_6, dp);
            dp = fma(go0_7, v3_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k3_0, g0_0);
            g0_1 = fma(ds, k3_1, g0_1);
            g0_2 = fma(ds, k3_2, g0_2);
            g0_3 = fma(ds, k3_3, g0_3);
            g0_4 = fma(ds, k3_4, g0_4);
            g0_5 = fma(ds, k3_5, g0_5);
            g0_6 = fma(ds, k3_6, g0_6);
            g0_7 = fma(ds, k3_7, g0_7);
        }
        {
            var sv = qq1_0 * k3_0;
            sv = fma(qq1_1, k3_1, sv);
            sv = fma(qq1_2, k3_2, sv);
            sv = fma(qq1_3, k3_3, sv);
            sv = fma(qq1_4, k3_4, sv);
            sv = fma(qq1_5, k3_5, sv);
            sv = fma(qq1_6, k3_6, sv);
            sv = fma(qq1_7, k3_7, sv);
            var dp = go1_0 * v3_0;
            dp = fma(go1_1, v3_1, dp);
            dp = fma(go1_2, v3_2, dp);
            dp = fma(go1_3, v3_3, dp);
            dp = fma(go1_4, v3_4, dp);
            dp = fma(go1_5, v3_5, dp);
            dp = fma(go1_6, v3_6, dp);
            dp = fma(go1_7, v3_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k3_0, g1_0);
            g1_1 = fma(ds, k3_1, g1_1);
            g1_2 = fma(ds, k3_2, g1_2);
            g1_3 = fma(ds, k3_3, g1_3);
            g1_4 = fma(ds, k3_4, g1_4);
            g1_5 = fma(ds, k3_5, g1_5);
            g1_6 = fma(ds, k3_6, g1_6);
            g1_7 = fma(ds, k3_7, g1_7);
        }
        let k4_0 = subgroupBroadcast(kl0, 4u);
        let v4_0 = subgroupBroadcast(vl0, 4u);
        let k4_1 = subgroupBroadcast(kl1, 4u);
        let v4_1 = subgroupBroadcast(vl1, 4u);
        let k4_2 = subgroupBroadcast(kl2, 4u);
        let v4_2 = subgroupBroadcast(vl2, 4u);
        let k4_3 = subgroupBroadcast(kl3, 4u);
        let v4_3 = subgroupBroadcast(vl3, 4u);
        let k4_4 = subgroupBroadcast(kl4, 4u);
        let v4_4 = subgroupBroadcast(vl4, 4u);
        let k4_5 = subgroupBroadcast(kl5, 4u);
        let v4_5 = subgroupBroadcast(vl5, 4u);
        let k4_6 = subgroupBroadcast(kl6, 4u);
        let v4_6 = subgroupBroadcast(vl6, 4u);
        let k4_7 = subgroupBroadcast(kl7, 4u);
        let v4_7 = subgroupBroadcast(vl7, 4u);
        {
            var sv = qq0_0 * k4_0;
            sv = fma(qq0_1, k4_1, sv);
            sv = fma(qq0_2, k4_2, sv);
            sv = fma(qq0_3, k4_3, sv);
            sv = fma(qq0_4, k4_4, sv);
            sv = fma(qq0_5, k4_5, sv);
            sv = fma(qq0_6, k4_6, sv);
            sv = fma(qq0_7, k4_7, sv);
            var dp = go0_0 * v4_0;
            dp = fma(go0_1, v4_1, dp);
            dp = fma(go0_2, v4_2, dp);
            dp = fma(go0_3, v4_3, dp);
            dp = fma(go0_4, v4_4, dp);
            dp = fma(go0_5, v4_5, dp);
            dp = fma(go0_6, v4_6, dp);
            dp = fma(go0_7, v4_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k4_0, g0_0);
            g0_1 = fma(ds, k4_1, g0_1);
            g0_2 = fma(ds, k4_2, g0_2);
            g0_3 = fma(ds, k4_3, g0_3);
            g0_4 = fma(ds, k4_4, g0_4);
            g0_5 = fma(ds, k4_5, g0_5);
            g0_6 = fma(ds, k4_6, g0_6);
            g0_7 = fma(ds, k4_7, g0_7);
        }
        {
            var sv = qq1_0 * k4_0;
            sv = fma(qq1_1, k4_1, sv);
            sv = fma(qq1_2, k4_2, sv);
            sv = fma(qq1_3, k4_3, sv);
            sv = fma(qq1_4, k4_4, sv);
            sv = fma(qq1_5, k4_5, sv);
            sv = fma(qq1_6, k4_6, sv);
            sv = fma(qq1_7, k4_7, sv);
            var dp = go1_0 * v4_0;
            dp = fma(go1_1, v4_1, dp);
            dp = fma(go1_2, v4_2, dp);
            dp = fma(go1_3, v4_3, dp);
            dp = fma(go1_4, v4_4, dp);
            dp = fma(go1_5, v4_5, dp);
            dp = fma(go1_6, v4_6, dp);
            dp = fma(go1_7, v4_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k4_0, g1_0);
            g1_1 = fma(ds, k4_1, g1_1);
            g1_2 = fma(ds, k4_2, g1_2);
            g1_3 = fma(ds, k4_3, g1_3);
            g1_4 = fma(ds, k4_4, g1_4);
            g1_5 = fma(ds, k4_5, g1_5);
            g1_6 = fma(ds, k4_6, g1_6);
            g1_7 = fma(ds, k4_7, g1_7);
        }
        let k5_0 = subgroupBroadcast(kl0, 5u);
        let v5_0 = subgroupBroadcast(vl0, 5u);
        let k5_1 = subgroupBroadcast(kl1, 5u);
        let v5_1 = subgroupBroadcast(vl1, 5u);
        let k5_2 = subgroupBroadcast(kl2, 5u);
        let v5_2 = subgroupBroadcast(vl2, 5u);
        let k5_3 = subgroupBroadcast(kl3, 5u);
        let v5_3 = subgroupBroadcast(vl3, 5u);
        let k5_4 = subgroupBroadcast(kl4, 5u);
        let v5_4 = subgroupBroadcast(vl4, 5u);
        let k5_5 = subgroupBroadcast(kl5, 5u);
        let v5_5 = subgroupBroadcast(vl5, 5u);
        let k5_6 = subgroupBroadcast(kl6, 5u);
        let v5_6 = subgroupBroadcast(vl6, 5u);
        let k5_7 = subgroupBroadcast(kl7, 5u);
        let v5_7 = subgroupBroadcast(vl7, 5u);
        {
            var sv = qq0_0 * k5_0;
            sv = fma(qq0_1, k5_1, sv);
            sv = fma(qq0_2, k5_2, sv);
            sv = fma(qq0_3, k5_3, sv);
            sv = fma(qq0_4, k5_4, sv);
            sv = fma(qq0_5, k5_5, sv);
            sv = fma(qq0_6, k5_6, sv);
            sv = fma(qq0_7, k5_7, sv);
            var dp = go0_0 * v5_0;
            dp = fma(go0_1, v5_1, dp);
            dp = fma(go0_2, v5_2, dp);
            dp = fma(go0_3, v5_3, dp);
            dp = fma(go0_4, v5_4, dp);
            dp = fma(go0_5, v5_5, dp);
            dp = fma(go0_6, v5_6, dp);
            dp = fma(go0_7, v5_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k5_0, g0_0);
            g0_1 = fma(ds, k5_1, g0_1);
            g0_2 = fma(ds, k5_2, g0_2);
            g0_3 = fma(ds, k5_3, g0_3);
            g0_4 = fma(ds, k5_4, g0_4);
            g0_5 = fma(ds, k5_5, g0_5);
            g0_6 = fma(ds, k5_6, g0_6);
            g0_7 = fma(ds, k5_7, g0_7);
        }
        {
            var sv = qq1_0 * k5_0;
            sv = fma(qq1_1, k5_1, sv);
            sv = fma(qq1_2, k5_2, sv);
            sv = fma(qq1_3, k5_3, sv);
            sv = fma(qq1_4, k5_4, sv);
            sv = fma(qq1_5, k5_5, sv);
            sv = fma(qq1_6, k5_6, sv);
            sv = fma(qq1_7, k5_7, sv);
            var dp = go1_0 * v5_0;
            dp = fma(go1_1, v5_1, dp);
            dp = fma(go1_2, v5_2, dp);
            dp = fma(go1_3, v5_3, dp);
            dp = fma(go1_4, v5_4, dp);
            dp = fma(go1_5, v5_5, dp);
            dp = fma(go1_6, v5_6, dp);
            dp = fma(go1_7, v5_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k5_0, g1_0);
            g1_1 = fma(ds, k5_1, g1_1);
            g1_2 = fma(ds, k5_2, g1_2);
            g1_3 = fma(ds, k5_3, g1_3);
            g1_4 = fma(ds, k5_4, g1_4);
            g1_5 = fma(ds, k5_5, g1_5);
            g1_6 = fma(ds, k5_6, g1_6);
            g1_7 = fma(ds, k5_7, g1_7);
        }
        let k6_0 = subgroupBroadcast(kl0, 6u);
        let v6_0 = subgroupBroadcast(vl0, 6u);
        let k6_1 = subgroupBroadcast(kl1, 6u);
        let v6_1 = subgroupBroadcast(vl1, 6u);
        let k6_2 = subgroupBroadcast(kl2, 6u);
        let v6_2 = subgroupBroadcast(vl2, 6u);
        let k6_3 = subgroupBroadcast(kl3, 6u);
        let v6_3 = subgroupBroadcast(vl3, 6u);
        let k6_4 = subgroupBroadcast(kl4, 6u);
        let v6_4 = subgroupBroadcast(vl4, 6u);
        let k6_5 = subgroupBroadcast(kl5, 6u);
        let v6_5 = subgroupBroadcast(vl5, 6u);
        let k6_6 = subgroupBroadcast(kl6, 6u);
        let v6_6 = subgroupBroadcast(vl6, 6u);
        let k6_7 = subgroupBroadcast(kl7, 6u);
        let v6_7 = subgroupBroadcast(vl7, 6u);
        {
            var sv = qq0_0 * k6_0;
            sv = fma(qq0_1, k6_1, sv);
            sv = fma(qq0_2, k6_2, sv);
            sv = fma(qq0_3, k6_3, sv);
            sv = fma(qq0_4, k6_4, sv);
            sv = fma(qq0_5, k6_5, sv);
            sv = fma(qq0_6, k6_6, sv);
            sv = fma(qq0_7, k6_7, sv);
            var dp = go0_0 * v6_0;
            dp = fma(go0_1, v6_1, dp);
            dp = fma(go0_2, v6_2, dp);
            dp = fma(go0_3, v6_3, dp);
            dp = fma(go0_4, v6_4, dp);
            dp = fma(go0_5, v6_5, dp);
            dp = fma(go0_6, v6_6, dp);
            dp = fma(go0_7, v6_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k6_0, g0_0);
            g0_1 = fma(ds, k6_1, g0_1);
            g0_2 = fma(ds, k6_2, g0_2);
            g0_3 = fma(ds, k6_3, g0_3);
            g0_4 = fma(ds, k6_4, g0_4);
            g0_5 = fma(ds, k6_5, g0_5);
            g0_6 = fma(ds, k6_6, g0_6);
            g0_7 = fma(ds, k6_7, g0_7);
        }
        {
            var sv = qq1_0 * k6_0;
            sv = fma(qq1_1, k6_1, sv);
            sv = fma(qq1_2, k6_2, sv);
            sv = fma(qq1_3, k6_3, sv);
            sv = fma(qq1_4, k6_4, sv);
            sv = fma(qq1_5, k6_5, sv);
            sv = fma(qq1_6, k6_6, sv);
            sv = fma(qq1_7, k6_7, sv);
            var dp = go1_0 * v6_0;
            dp = fma(go1_1, v6_1, dp);
            dp = fma(go1_2, v6_2, dp);
            dp = fma(go1_3, v6_3, dp);
            dp = fma(go1_4, v6_4, dp);
            dp = fma(go1_5, v6_5, dp);
            dp = fma(go1_6, v6_6, dp);
            dp = fma(go1_7, v6_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k6_0, g1_0);
            g1_1 = fma(ds, k6_1, g1_1);
            g1_2 = fma(ds, k6_2, g1_2);
            g1_3 = fma(ds, k6_3, g1_3);
            g1_4 = fma(ds, k6_4, g1_4);
            g1_5 = fma(ds, k6_5, g1_5);
            g1_6 = fma(ds, k6_6, g1_6);
            g1_7 = fma(ds, k6_7, g1_7);
        }
        let k7_0 = subgroupBroadcast(kl0, 7u);
        let v7_0 = subgroupBroadcast(vl0, 7u);
        let k7_1 = subgroupBroadcast(kl1, 7u);
        let v7_1 = subgroupBroadcast(vl1, 7u);
        let k7_2 = subgroupBroadcast(kl2, 7u);
        let v7_2 = subgroupBroadcast(vl2, 7u);
        let k7_3 = subgroupBroadcast(kl3, 7u);
        let v7_3 = subgroupBroadcast(vl3, 7u);
        let k7_4 = subgroupBroadcast(kl4, 7u);
        let v7_4 = subgroupBroadcast(vl4, 7u);
        let k7_5 = subgroupBroadcast(kl5, 7u);
        let v7_5 = subgroupBroadcast(vl5, 7u);
        let k7_6 = subgroupBroadcast(kl6, 7u);
        let v7_6 = subgroupBroadcast(vl6, 7u);
        let k7_7 = subgroupBroadcast(kl7, 7u);
        let v7_7 = subgroupBroadcast(vl7, 7u);
        {
            var sv = qq0_0 * k7_0;
            sv = fma(qq0_1, k7_1, sv);
            sv = fma(qq0_2, k7_2, sv);
            sv = fma(qq0_3, k7_3, sv);
            sv = fma(qq0_4, k7_4, sv);
            sv = fma(qq0_5, k7_5, sv);
            sv = fma(qq0_6, k7_6, sv);
            sv = fma(qq0_7, k7_7, sv);
            var dp = go0_0 * v7_0;
            dp = fma(go0_1, v7_1, dp);
            dp = fma(go0_2, v7_2, dp);
            dp = fma(go0_3, v7_3, dp);
            dp = fma(go0_4, v7_4, dp);
            dp = fma(go0_5, v7_5, dp);
            dp = fma(go0_6, v7_6, dp);
            dp = fma(go0_7, v7_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k7_0, g0_0);
            g0_1 = fma(ds, k7_1, g0_1);
            g0_2 = fma(ds, k7_2, g0_2);
            g0_3 = fma(ds, k7_3, g0_3);
            g0_4 = fma(ds, k7_4, g0_4);
            g0_5 = fma(ds, k7_5, g0_5);
            g0_6 = fma(ds, k7_6, g0_6);
            g0_7 = fma(ds, k7_7, g0_7);
        }
        {
            var sv = qq1_0 * k7_0;
            sv = fma(qq1_1, k7_1, sv);
            sv = fma(qq1_2, k7_2, sv);
            sv = fma(qq1_3, k7_3, sv);
            sv = fma(qq1_4, k7_4, sv);
            sv = fma(qq1_5, k7_5, sv);
            sv = fma(qq1_6, k7_6, sv);
            sv = fma(qq1_7, k7_7, sv);
            var dp = go1_0 * v7_0;
            dp = fma(go1_1, v7_1, dp);
            dp = fma(go1_2, v7_2, dp);
            dp = fma(go1_3, v7_3, dp);
            dp = fma(go1_4, v7_4, dp);
            dp = fma(go1_5, v7_5, dp);
            dp = fma(go1_6, v7_6, dp);
            dp = fma(go1_7, v7_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k7_0, g1_0);
            g1_1 = fma(ds, k7_1, g1_1);
            g1_2 = fma(ds, k7_2, g1_2);
            g1_3 = fma(ds, k7_3, g1_3);
            g1_4 = fma(ds, k7_4, g1_4);
            g1_5 = fma(ds, k7_5, g1_5);
            g1_6 = fma(ds, k7_6, g1_6);
            g1_7 = fma(ds, k7_7, g1_7);
        }
    }
    if (lq0 < p.l) {
        out4[qi0 * 8u + 0u] = g0_0;
        out4[qi0 * 8u + 1u] = g0_1;
        out4[qi0 * 8u + 2u] = g0_2;
        out4[qi0 * 8u + 3u] = g0_3;
        out4[qi0 * 8u + 4u] = g0_4;
        out4[qi0 * 8u + 5u] = g0_5;
        out4[qi0 * 8u + 6u] = g0_6;
        out4[qi0 * 8u + 7u] = g0_7;
    }
    if (lq1 < p.l) {
        out4[qi1 * 8u + 0u] = g1_0;
        out4[qi1 * 8u + 1u] = g1_1;
        out4[qi1 * 8u + 2u] = g1_2;
        out4[qi1 * 8u + 3u] = g1_3;
        out4[qi1 * 8u + 4u] = g1_4;
        out4[qi1 * 8u + 5u] = g1_5;
        out4[qi1 * 8u + 6u] = g1_6;
        out4[qi1 * 8u + 7u] = g1_7;
    }
}

@compute @workgroup_size(8)
fn backward_kv_sg_8(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let lane = lid.x;
    let r0 = wid.x * 16u;
    let sq0 = r0 + 0u + lane;
    let sc0 = min(sq0, p.s - 1u);
    let ki0 = bh * p.s + sc0;
    let kk0_0 = k4[ki0 * 8u + 0u] * p.scale;
    let vv0_0 = v4[ki0 * 8u + 0u];
    var dk0_0 = vec4<f32>(0.0);
    var dv0_0 = vec4<f32>(0.0);
    let kk0_1 = k4[ki0 * 8u + 1u] * p.scale;
    let vv0_1 = v4[ki0 * 8u + 1u];
    var dk0_1 = vec4<f32>(0.0);
    var dv0_1 = vec4<f32>(0.0);
    let kk0_2 = k4[ki0 * 8u + 2u] * p.scale;
    let vv0_2 = v4[ki0 * 8u + 2u];
    var dk0_2 = vec4<f32>(0.0);
    var dv0_2 = vec4<f32>(0.0);
    let kk0_3 = k4[ki0 * 8u + 3u] * p.scale;
    let vv0_3 = v4[ki0 * 8u + 3u];
    var dk0_3 = vec4<f32>(0.0);
    var dv0_3 = vec4<f32>(0.0);
    let kk0_4 = k4[ki0 * 8u + 4u] * p.scale;
    let vv0_4 = v4[ki0 * 8u + 4u];
    var dk0_4 = vec4<f32>(0.0);
    var dv0_4 = vec4<f32>(0.0);
    let kk0_5 = k4[ki0 * 8u + 5u] * p.scale;
    let vv0_5 = v4[ki0 * 8u + 5u];
    var dk0_5 = vec4<f32>(0.0);
    var dv0_5 = vec4<f32>(0.0);
    let kk0_6 = k4[ki0 * 8u + 6u] * p.scale;
    let vv0_6 = v4[ki0 * 8u + 6u];
    var dk0_6 = vec4<f32>(0.0);
    var dv0_6 = vec4<f32>(0.0);
    let kk0_7 = k4[ki0 * 8u + 7u] * p.scale;
    let vv0_7 = v4[ki0 * 8u + 7u];
    var dk0_7 = vec4<f32>(0.0);
    var dv0_7 = vec4<f32>(0.0);
    let sq1 = r0 + 8u + lane;
    let sc1 = min(sq1, p.s - 1u);
    let ki1 = bh * p.s + sc1;
    let kk1_0 = k4[ki1 * 8u + 0u] * p.scale;
    let vv1_0 = v4[ki1 * 8u + 0u];
    var dk1_0 = vec4<f32>(0.0);
    var dv1_0 = vec4<f32>(0.0);
    let kk1_1 = k4[ki1 * 8u + 1u] * p.scale;
    let vv1_1 = v4[ki1 * 8u + 1u];
    var dk1_1 = vec4<f32>(0.0);
    var dv1_1 = vec4<f32>(0.0);
    let kk1_2 = k4[ki1 * 8u + 2u] * p.scale;
    let vv1_2 = v4[ki1 * 8u + 2u];
    var dk1_2 = vec4<f32>(0.0);
    var dv1_2 = vec4<f32>(0.0);
    let kk1_3 = k4[ki1 * 8u + 3u] * p.scale;
    let vv1_3 = v4[ki1 * 8u + 3u];
    var dk1_3 = vec4<f32>(0.0);
    var dv1_3 = vec4<f32>(0.0);
    let kk1_4 = k4[ki1 * 8u + 4u] * p.scale;
    let vv1_4 = v4[ki1 * 8u + 4u];
    var dk1_4 = vec4<f32>(0.0);
    var dv1_4 = vec4<f32>(0.0);
    let kk1_5 = k4[ki1 * 8u + 5u] * p.scale;
    let vv1_5 = v4[ki1 * 8u + 5u];
    var dk1_5 = vec4<f32>(0.0);
    var dv1_5 = vec4<f32>(0.0);
    let kk1_6 = k4[ki1 * 8u + 6u] * p.scale;
    let vv1_6 = v4[ki1 * 8u + 6u];
    var dk1_6 = vec4<f32>(0.0);
    var dv1_6 = vec4<f32>(0.0);
    let kk1_7 = k4[ki1 * 8u + 7u] * p.scale;
    let vv1_7 = v4[ki1 * 8u + 7u];
    var dk1_7 = vec4<f32>(0.0);
    var dv1_7 = vec4<f32>(0.0);
    var lstart = 0u;
    if (CAUSAL == 1u) { lstart = r0; }
    for (var l0 = lstart; l0 < p.l; l0 += 8u) {
        let ql = bh * p.l + min(l0 + lane, p.l - 1u);
        let lsel = b6[2u * ql];
        let ddl = b6[2u * ql + 1u];
        let ql0 = q4[ql * 8u + 0u];
        let gl0 = o4[ql * 8u + 0u];
        let ql1 = q4[ql * 8u + 1u];
        let gl1 = o4[ql * 8u + 1u];
        let ql2 = q4[ql * 8u + 2u];
        let gl2 = o4[ql * 8u + 2u];
        let ql3 = q4[ql * 8u + 3u];
        let gl3 = o4[ql * 8u + 3u];
        let ql4 = q4[ql * 8u + 4u];
        let gl4 = o4[ql * 8u + 4u];
        let ql5 = q4[ql * 8u + 5u];
        let gl5 = o4[ql * 8u + 5u];
        let ql6 = q4[ql * 8u + 6u];
        let gl6 = o4[ql * 8u + 6u];
        let ql7 = q4[ql * 8u + 7u];
        let gl7 = o4[ql * 8u + 7u];
        let lse0 = subgroupBroadcast(lsel, 0u);
        let dd0 = subgroupBroadcast(ddl, 0u);
        let q0_0 = subgroupBroadcast(ql0, 0u);
        let g0_0 = subgroupBroadcast(gl0, 0u);
        let q0_1 = subgroupBroadcast(ql1, 0u);
        let g0_1 = subgroupBroadcast(gl1, 0u);
        let q0_2 = subgroupBroadcast(ql2, 0u);
        let g0_2 = subgroupBroadcast(gl2, 0u);
        let q0_3 = subgroupBroadcast(ql3, 0u);
        let g0_3 = subgroupBroadcast(gl3, 0u);
        let q0_4 = subgroupBroadcast(ql4, 0u);
        let g0_4 = subgroupBroadcast(gl4, 0u);
        let q0_5 = subgroupBroadcast(ql5, 0u);
        let g0_5 = subgroupBroadcast(gl5, 0u);
        let q0_6 = subgroupBroadcast(ql6, 0u);
        let g0_6 = subgroupBroadcast(gl6, 0u);
        let q0_7 = subgroupBroadcast(ql7, 0u);
        let g0_7 = subgroupBroadcast(gl7, 0u);
        {
            var sv = q0_0 * kk0_0;
            sv = fma(q0_1, kk0_1, sv);
            sv = fma(q0_2, kk0_2, sv);
            sv = fma(q0_3, kk0_3, sv);
            sv = fma(q0_4, kk0_4, sv);
            sv = fma(q0_5, kk0_5, sv);
            sv = fma(q0_6, kk0_6, sv);
            sv = fma(q0_7, kk0_7, sv);
            var dp = g0_0 * vv0_0;
            dp = fma(g0_1, vv0_1, dp);
            dp = fma(g0_2, vv0_2, dp);
            dp = fma(g0_3, vv0_3, dp);
            dp = fma(g0_4, vv0_4, dp);
            dp = fma(g0_5, vv0_5, dp);
            dp = fma(g0_6, vv0_6, dp);
            dp = fma(g0_7, vv0_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (l0 + 0u >= p.l || (CAUSAL == 1u && sc0 > l0 + 0u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q0_0, dk0_0);
            dv0_0 = fma(pv, g0_0, dv0_0);
            dk0_1 = fma(ds, q0_1, dk0_1);
            dv0_1 = fma(pv, g0_1, dv0_1);
            dk0_2 = fma(ds, q0_2, dk0_2);
            dv0_2 = fma(pv, g0_2, dv0_2);
            dk0_3 = fma(ds, q0_3, dk0_3);
            dv0_3 = fma(pv, g0_3, dv0_3);
            dk0_4 = fma(ds, q0_4, dk0_4);
            dv0_4 = fma(pv, g0_4, dv0_4);
            dk0_5 = fma(ds, q0_5, dk0_5);
            dv0_5 = fma(pv, g0_5, dv0_5);
            dk0_6 = fma(ds, q0_6, dk0_6);
            dv0_6 = fma(pv, g0_6, dv0_6);
            dk0_7 = fma(ds, q0_7, dk0_7);
            dv0_7 = fma(pv, g0_7, dv0_7);
        }
        {
            var sv = q0_0 * kk1_0;
            sv = fma(q0_1, kk1_1, sv);
            sv = fma(q0_2, kk1_2, sv);
            sv = fma(q0_3, kk1_3, sv);
            sv = fma(q0_4, kk1_4, sv);
            sv = fma(q0_5, kk1_5, sv);
            sv = fma(q0_6, kk1_6, sv);
            sv = fma(q0_7, kk1_7, sv);
            var dp = g0_0 * vv1_0;
            dp = fma(g0_1, vv1_1, dp);
            dp = fma(g0_2, vv1_2, dp);
            dp = fma(g0_3, vv1_3, dp);
            dp = fma(g0_4, vv1_4, dp);
            dp = fma(g0_5, vv1_5, dp);
            dp = fma(g0_6, vv1_6, dp);
            dp = fma(g0_7, vv1_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (l0 + 0u >= p.l || (CAUSAL == 1u && sc1 > l0 + 0u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q0_0, dk1_0);
            dv1_0 = fma(pv, g0_0, dv1_0);
            dk1_1 = fma(ds, q0_1, dk1_1);
            dv1_1 = fma(pv, g0_1, dv1_1);
            dk1_2 = fma(ds, q0_2, dk1_2);
            dv1_2 = fma(pv, g0_2, dv1_2);
            dk1_3 = fma(ds, q0_3, dk1_3);
            dv1_3 = fma(pv, g0_3, dv1_3);
            dk1_4 = fma(ds, q0_4, dk1_4);
            dv1_4 = fma(pv, g0_4, dv1_4);
            dk1_5 = fma(ds, q0_5, dk1_5);
            dv1_5 = fma(pv, g0_5, dv1_5);
            dk1_6 = fma(ds, q0_6, dk1_6);
            dv1_6 = fma(pv, g0_6, dv1_6);
            dk1_7 = fma(ds, q0_7, dk1_7);
            dv1_7 = fma(pv, g0_7, dv1_7);
        }
        let lse1 = subgroupBroadcast(lsel, 1u);
        let dd1 = subgroupBroadcast(ddl, 1u);
        let q1_0 = subgroupBroadcast(ql0, 1u);
        let g1_0 = subgroupBroadcast(gl0, 1u);
        let q1_1 = subgroupBroadcast(ql1, 1u);
        let g1_1 = subgroupBroadcast(gl1, 1u);
        let q1_2 = subgroupBroadcast(ql2, 1u);
        let g1_2 = subgroupBroadcast(gl2, 1u);
        let q1_3 = subgroupBroadcast(ql3, 1u);
        let g1_3 = subgroupBroadcast(gl3, 1u);
        let q1_4 = subgroupBroadcast(ql4, 1u);
        let g1_4 = subgroupBroadcast(gl4, 1u);
        let q1_5 = subgroupBroadcast(ql5, 1u);
        let g1_5 = subgroupBroadcast(gl5, 1u);
        let q1_6 = subgroupBroadcast(ql6, 1u);
        let g1_6 = subgroupBroadcast(gl6, 1u);
        let q1_7 = subgroupBroadcast(ql7, 1u);
        let g1_7 = subgroupBroadcast(gl7, 1u);
        {
            var sv = q1_0 * kk0_0;
            sv = fma(q1_1, kk0_1, sv);
            sv = fma(q1_2, kk0_2, sv);
            sv = fma(q1_3, kk0_3, sv);
            sv = fma(q1_4, kk0_4, sv);
            sv = fma(q1_5, kk0_5, sv);
            sv = fma(q1_6, kk0_6, sv);
            sv = fma(q1_7, kk0_7, sv);
            var dp = g1_0 * vv0_0;
            dp = fma(g1_1, vv0_1, dp);
            dp = fma(g1_2, vv0_2, dp);
            dp = fma(g1_3, vv0_3, dp);
            dp = fma(g1_4, vv0_4, dp);
            dp = fma(g1_5, vv0_5, dp);
            dp = fma(g1_6, vv0_6, dp);
            dp = fma(g1_7, vv0_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (l0 + 1u >= p.l || (CAUSAL == 1u && sc0 > l0 + 1u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q1_0, dk0_0);
            dv0_0 = fma(pv, g1_0, dv0_0);
            dk0_1 = fma(ds, q1_1, dk0_1);
            dv0_1 = fma(pv, g1_1, dv0_1);
            dk0_2 = fma(ds, q1_2, dk0_2);
            dv0_2 = fma(pv, g1_2, dv0_2);
            dk0_3 = fma(ds, q1_3, dk0_3);
            dv0_3 = fma(pv, g1_3, dv0_3);
            dk0_4 = fma(ds, q1_4, dk0_4);
            dv0_4 = fma(pv, g1_4, dv0_4);
            dk0_5 = fma(ds, q1_5, dk0_5);
            dv0_5 = fma(pv, g1_5, dv0_5);
            dk0_6 = fma(ds, q1_6, dk0_6);
            dv0_6 = fma(pv, g1_6, dv0_6);
            dk0_7 = fma(ds, q1_7, dk0_7);
            dv0_7 = fma(pv, g1_7, dv0_7);
        }
        {
            var sv = q1_0 * kk1_0;
            sv = fma(q1_1, kk1_1, sv);
            sv = fma(q1_2, kk1_2, sv);
            sv = fma(q1_3, kk1_3, sv);
            sv = fma(q1_4, kk1_4, sv);
            sv = fma(q1_5, kk1_5, sv);
            sv = fma(q1_6, kk1_6, sv);
            sv = fma(q1_7, kk1_7, sv);
            var dp = g1_0 * vv1_0;
            dp = fma(g1_1, vv1_1, dp);
            dp = fma(g1_2, vv1_2, dp);
            dp = fma(g1_3, vv1_3, dp);
            dp = fma(g1_4, vv1_4, dp);
            dp = fma(g1_5, vv1_5, dp);
            dp = fma(g1_6, vv1_6, dp);
            dp = fma(g1_7, vv1_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (l0 + 1u >= p.l || (CAUSAL == 1u && sc1 > l0 + 1u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q1_0, dk1_0);
            dv1_0 = fma(pv, g1_0, dv1_0);
            dk1_1 = fma(ds, q1_1, dk1_1);
            dv1_1 = fma(pv, g1_1, dv1_1);
            dk1_2 = fma(ds, q1_2, dk1_2);
            dv1_2 = fma(pv, g1_2, dv1_2);
            dk1_3 = fma(ds, q1_3, dk1_3);
            dv1_3 = fma(pv, g1_3, dv1_3);
            dk1_4 = fma(ds, q1_4, dk1_4);
            dv1_4 = fma(pv, g1_4, dv1_4);
            dk1_5 = fma(ds, q1_5, dk1_5);
            dv1_5 = fma(pv, g1_5, dv1_5);
            dk1_6 = fma(ds, q1_6, dk1_6);
            dv1_6 = fma(pv, g1_6, dv1_6);
            dk1_7 = fma(ds, q1_7, dk1_7);
            dv1_7 = fma(pv, g1_7, dv1_7);
        }
        let lse2 = subgroupBroadcast(lsel, 2u);
        let dd2 = subgroupBroadcast(ddl, 2u);
        let q2_0 = subgroupBroadcast(ql0, 2u);
        let g2_0 = subgroupBroadcast(gl0, 2u);
        let q2_1 = subgroupBroadcast(ql1, 2u);
        let g2_1 = subgroupBroadcast(gl1, 2u);
        let q2_2 = subgroupBroadcast(ql2, 2u);
        let g2_2 = subgroupBroadcast(gl2, 2u);
        let q2_3 = subgroupBroadcast(ql3, 2u);
        let g2_3 = subgroupBroadcast(gl3, 2u);
        let q2_4 = subgroupBroadcast(ql4, 2u);
        let g2_4 = subgroupBroadcast(gl4, 2u);
        let q2_5 = subgroupBroadcast(ql5, 2u);
        let g2_5 = subgroupBroadcast(gl5, 2u);
        let q2_6 = subgroupBroadcast(ql6, 2u);
        let g2_6 = subgroupBroadcast(gl6, 2u);
        let q2_7 = subgroupBroadcast(ql7, 2u);
        let g2_7 = subgroupBroadcast(gl7, 2u);
        {
            var sv = q2_0 * kk0_0;
            sv = fma(q2_1, kk0_1, sv);
            sv = fma(q2_2, kk0_2, sv);
            sv = fma(q2_3, kk0_3, sv);
            sv = fma(q2_4, kk0_4, sv);
            sv = fma(q2_5, kk0_5, sv);
            sv = fma(q2_6, kk0_6, sv);
            sv = fma(q2_7, kk0_7, sv);
            var dp = g2_0 * vv0_0;
            dp = fma(g2_1, vv0_1, dp);
            dp = fma(g2_2, vv0_2, dp);
            dp = fma(g2_3, vv0_3, dp);
            dp = fma(g2_4, vv0_4, dp);
            dp = fma(g2_5, vv0_5, dp);
            dp = fma(g2_6, vv0_6, dp);
            dp = fma(g2_7, vv0_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse2);
            if (l0 + 2u >= p.l || (CAUSAL == 1u && sc0 > l0 + 2u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd2) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q2_0, dk0_0);
            dv0_0 = fma(pv, g2_0, dv0_0);
            dk0_1 = fma(ds, q2_1, dk0_1);
            dv0_1 = fma(pv, g2_1, dv0_1);
            dk0_2 = fma(ds, q2_2, dk0_2);
            dv0_2 = fma(pv, g2_2, dv0_2);
            dk0_3 = fma(ds, q2_3, dk0_3);
            dv0_3 = fma(pv, g2_3, dv0_3);
            dk0_4 = fma(ds, q2_4, dk0_4);
            dv0_4 = fma(pv, g2_4, dv0_4);
            dk0_5 = fma(ds, q2_5, dk0_5);
            dv0_5 = fma(pv, g2_5, dv0_5);
            dk0_6 = fma(ds, q2_6, dk0_6);
            dv0_6 = fma(pv, g2_6, dv0_6);
            dk0_7 = fma(ds, q2_7, dk0_7);
            dv0_7 = fma(pv, g2_7, dv0_7);
        }
        {
            var sv = q2_0 * kk1_0;
            sv = fma(q2_1, kk1_1, sv);
            sv = fma(q2_2, kk1_2, sv);
            sv = fma(q2_3, kk1_3, sv);
            sv = fma(q2_4, kk1_4, sv);
            sv = fma(q2_5, kk1_5, sv);
            sv = fma(q2_6, kk1_6, sv);
            sv = fma(q2_7, kk1_7, sv);
            var dp = g2_0 * vv1_0;
            dp = fma(g2_1, vv1_1, dp);
            dp = fma(g2_2, vv1_2, dp);
            dp = fma(g2_3, vv1_3, dp);
            dp = fma(g2_4, vv1_4, dp);
            dp = fma(g2_5, vv1_5, dp);
            dp = fma(g2_6, vv1_6, dp);
            dp = fma(g2_7, vv1_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse2);
            if (l0 + 2u >= p.l || (CAUSAL == 1u && sc1 > l0 + 2u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd2) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q2_0, dk1_0);
            dv1_0 = fma(pv, g2_0, dv1_0);
            dk1_1 = fma(ds, q2_1, dk1_1);
            dv1_1 = fma(pv, g2_1, dv1_1);
            dk1_2 = fma(ds, q2_2, dk1_2);
            dv1_2 = fma(pv, g2_2, dv1_2);
            dk1_3 = fma(ds, q2_3, dk1_3);
            dv1_3 = fma(pv, g2_3, dv1_3);
            dk1_4 = fma(ds, q2_4, dk1_4);
            dv1_4 = fma(pv, g2_4, dv1_4);
            dk1_5 = fma(ds, q2_5, dk1_5);
            dv1_5 = fma(pv, g2_5, dv1_5);
            dk1_6 = fma(ds, q2_6, dk1_6);
            dv1_6 = fma(pv, g2_6, dv1_6);
            dk1_7 = fma(ds, q2_7, dk1_7);
            dv1_7 = fma(pv, g2_7, dv1_7);
        }
        let lse3 = subgroupBroadcast(lsel, 3u);
        let dd3 = subgroupBroadcast(ddl, 3u);
        let q3_0 = subgroupBroadcast(ql0, 3u);
        let g3_0 = subgroupBroadcast(gl0, 3u);
        let q3_1 = subgroupBroadcast(ql1, 3u);
        let g3_1 = subgroupBroadcast(gl1, 3u);
        let q3_2 = subgroupBroadcast(ql2, 3u);
        let g3_2 = subgroupBroadcast(gl2, 3u);
        let q3_3 = subgroupBroadcast(ql3, 3u);
        let g3_3 = subgroupBroadcast(gl3, 3u);
        let q3_4 = subgroupBroadcast(ql4, 3u);
        let g3_4 = subgroupBroadcast(gl4, 3u);
        let q3_5 = subgroupBroadcast(ql5, 3u);
        let g3_5 = subgroupBroadcast(gl5, 3u);
        let q3_6 = subgroupBroadcast(ql6, 3u);
        let g3_6 = subgroupBroadcast(gl6, 3u);
        let q3_7 = subgroupBroadcast(ql7, 3u);
        let g3_7 = subgroupBroadcast(gl7, 3u);
        {
            var sv = q3_0 * kk0_0;
            sv = fma(q3_1, kk0_1, sv);
            sv = fma(q3_2, kk0_2, sv);
            sv = fma(q3_3, kk0_3, sv);
            sv = fma(q3_4, kk0_4, sv);
            sv = fma(q3_5, kk0_5, sv);
            sv = fma(q3_6, kk0_6, sv);
            sv = fma(q3_7, kk0_7, sv);
            var dp = g3_0 * vv0_0;
            dp = fma(g3_1, vv0_1, dp);
            dp = fma(g3_2, vv0_2, dp);
            dp = fma(g3_3, vv0_3, dp);
            dp = fma(g3_4, vv0_4, dp);
            dp = fma(g3_5, vv0_5, dp);
            dp = fma(g3_6, vv0_6, dp);
            dp = fma(g3_7, vv0_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse3);
            if (l0 + 3u >= p.l || (CAUSAL == 1u && sc0 > l0 + 3u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd3) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q3_0, dk0_0);
            dv0_0 = fma(pv, g3_0, dv0_0);
            dk0_1 = fma(ds, q3_1, dk0_1);
            dv0_1 = fma(pv, g3_1, dv0_1);
            dk0_2 = fma(ds, q3_2, dk0_2);
            dv0_2 = fma(pv, g3_2, dv0_2);
            dk0_3 = fma(ds, q3_3, dk0_3);
            dv0_3 = fma(pv, g3_3, dv0_3);
            dk0_4 = fma(ds, q3_4, dk0_4);
            dv0_4 = fma(pv, g3_4, dv0_4);
            dk0_5 = fma(ds, q3_5, dk0_5);
            dv0_5 = fma(pv, g3_5, dv0_5);
            dk0_6 = fma(ds, q3_6, dk0_6);
            dv0_6 = fma(pv, g3_6, dv0_6);
            dk0_7 = fma(ds, q3_7, dk0_7);
            dv0_7 = fma(pv, g3_7, dv0_7);
        }
        {
            var sv = q3_0 * kk1_0;
            sv = fma(q3_1, kk1_1, sv);
            sv = fma(q3_2, kk1_2, sv);
            sv = fma(q3_3, kk1_3, sv);
            sv = fma(q3_4, kk1_4, sv);
            sv = fma(q3_5, kk1_5, sv);
            sv = fma(q3_6, kk1_6, sv);
            sv = fma(q3_7, kk1_7, sv);
            var dp = g3_0 * vv1_0;
            dp = fma(g3_1, vv1_1, dp);
            dp = fma(g3_2, vv1_2, dp);
            dp = fma(g3_3, vv1_3, dp);
            dp = fma(g3_4, vv1_4, dp);
            dp = fma(g3_5, vv1_5, dp);
            dp = fma(g3_6, vv1_6, dp);
            dp = fma(g3_7, vv1_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse3);
            if (l0 + 3u >= p.l || (CAUSAL == 1u && sc1 > l0 + 3u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd3) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q3_0, dk1_0);
            dv1_0 = fma(pv, g3_0, dv1_0);
            dk1_1 = fma(ds, q3_1, dk1_1);
            dv1_1 = fma(pv, g3_1, dv1_1);
            dk1_2 = fma(ds, q3_2, dk1_2);
            dv1_2 = fma(pv, g3_2, dv1_2);
            dk1_3 = fma(ds, q3_3, dk1_3);
            dv1_3 = fma(pv, g3_3, dv1_3);
            dk1_4 = fma(ds, q3_4, dk1_4);
            dv1_4 = fma(pv, g3_4, dv1_4);
            dk1_5 = fma(ds, q3_5, dk1_5);
            dv1_5 = fma(pv, g3_5, dv1_5);
            dk1_6 = fma(ds, q3_6, dk1_6);
            dv1_6 = fma(pv, g3_6, dv1_6);
            dk1_7 = fma(ds, q3_7, dk1_7);
            dv1_7 = fma(pv, g3_7, dv1_7);
        }
        let lse4 = subgroupBroadcast(lsel, 4u);
        let dd4 = subgroupBroadcast(ddl, 4u);
        let q4_0 = subgroupBroadcast(ql0, 4u);
        let g4_0 = subgroupBroadcast(gl0, 4u);
        let q4_1 = subgroupBroadcast(ql1, 4u);
        let g4_1 = subgroupBroadcast(gl1, 4u);
        let q4_2 = subgroupBroadcast(ql2, 4u);
        let g4_2 = subgroupBroadcast(gl2, 4u);
        let q4_3 = subgroupBroadcast(ql3, 4u);
        let g4_3 = subgroupBroadcast(gl3, 4u);
        let q4_4 = subgroupBroadcast(ql4, 4u);
        let g4_4 = subgroupBroadcast(gl4, 4u);
        let q4_5 = subgroupBroadcast(ql5, 4u);
        let g4_5 = subgroupBroadcast(gl5, 4u);
        let q4_6 = subgroupBroadcast(ql6, 4u);
        let g4_6 = subgroupBroadcast(gl6, 4u);
        let q4_7 = subgroupBroadcast(ql7, 4u);
        let g4_7 = subgroupBroadcast(gl7, 4u);
        {
            var sv = q4_0 * kk0_0;
            sv = fma(q4_1, kk0_1, sv);
            sv = fma(q4_2, kk0_2, sv);
            sv = fma(q4_3, kk0_3, sv);
            sv = fma(q4_4, kk0_4, sv);
            sv = fma(q4_5, kk0_5, sv);
            sv = fma(q4_6, kk0_6, sv);
            sv = fma(q4_7, kk0_7, sv);
            var dp = g4_0 * vv0_0;
            dp = fma(g4_1, vv0_1, dp);
            dp = fma(g4_2, vv0_2, dp);
            dp = fma(g4_3, vv0_3, dp);
            dp = fma(g4_4, vv0_4, dp);
            dp = fma(g4_5, vv0_5, dp);
            dp = fma(g4_6, vv0_6, dp);
            dp = fma(g4_7, vv0_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse4);
            if (l0 + 4u >= p.l || (CAUSAL == 1u && sc0 > l0 + 4u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd4) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q4_0, dk0_0);
            dv0_0 = fma(pv, g4_0, dv0_0);
            dk0_1 = fma(ds, q4_1, dk0_1);
            dv0_1 = fma(pv, g4_1, dv0_1);
            dk0_2 = fma(ds, q4_2, dk0_2);
            dv0_2 = fma(pv, g4_2, dv0_2);
            dk0_3 = fma(ds, q4_3, dk0_3);
            dv0_3 = fma(pv, g4_3, dv0_3);
            dk0_4 = fma(ds, q4_4, dk0_4);
            dv0_4 = fma(pv, g4_4, dv0_4);
            dk0_5 = fma(ds, q4_5, dk0_5);
            dv0_5 = fma(pv, g4_5, dv0_5);
            dk0_6 = fma(ds, q4_6, dk0_6);
            dv0_6 = fma(pv, g4_6, dv0_6);
            dk0_7 = fma(ds, q4_7, dk0_7);
            dv0_7 = fma(pv, g4_7, dv0_7);
        }
        {
            var sv = q4_0 * kk1_0;
            sv = fma(q4_1, kk1_1, sv);
            sv = fma(q4_2, kk1_2, sv);
            sv = fma(q4_3, kk1_3, sv);
            sv = fma(q4_4, kk1_4, sv);
            sv = fma(q4_5, kk1_5, sv);
            sv = fma(q4_6, kk1_6, sv);
            sv = fma(q4_7, kk1_7, sv);
            var dp = g4_0 * vv1_0;
            dp = fma(g4_1, vv1_1, dp);
            dp = fma(g4_2, vv1_2, dp);
            dp = fma(g4_3, vv1_3, dp);
            dp = fma(g4_4, vv1_4, dp);
            dp = fma(g4_5, vv1_5, dp);
            dp = fma(g4_6, vv1_6, dp);
            dp = fma(g4_7, vv1_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse4);
            if (l0 + 4u >= p.l || (CAUSAL == 1u && sc1 > l0 + 4u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd4) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q4_0, dk1_0);
            dv1_0 = fma(pv, g4_0, dv1_0);
            dk1_1 = fma(ds, q4_1, dk1_1);
            dv1_1 = fma(pv, g4_1, dv1_1);
            dk1_2 = fma(ds, q4_2, dk1_2);
            dv1_2 = fma(pv, g4_2, dv1_2);
            dk1_3 = fma(ds, q4_3, dk1_3);
            dv1_3 = fma(pv, g4_3, dv1_3);
            dk1_4 = fma(ds, q4_4, dk1_4);
            dv1_4 = fma(pv, g4_4, dv1_4);
            dk1_5 = fma(ds, q4_5, dk1_5);
            dv1_5 = fma(pv, g4_5, dv1_5);
            dk1_6 = fma(ds, q4_6, dk1_6);
            dv1_6 = fma(pv, g4_6, dv1_6);
            dk1_7 = fma(ds, q4_7, dk1_7);
            dv1_7 = fma(pv, g4_7, dv1_7);
        }
        let lse5 = subgroupBroadcast(lsel, 5u);
        let dd5 = subgroupBroadcast(ddl, 5u);
        let q5_0 = subgroupBroadcast(ql0, 5u);
        let g5_0 = subgroupBroadcast(gl0, 5u);
        let q5_1 = subgroupBroadcast(ql1, 5u);
        let g5_1 = subgroupBroadcast(gl1, 5u);
        let q5_2 = subgroupBroadcast(ql2, 5u);
        let g5_2 = subgroupBroadcast(gl2, 5u);
        let q5_3 = subgroupBroadcast(ql3, 5u);
        let g5_3 = subgroupBroadcast(gl3, 5u);
        let q5_4 = subgroupBroadcast(ql4, 5u);
        let g5_4 = subgroupBroadcast(gl4, 5u);
        let q5_5 = subgroupBroadcast(ql5, 5u);
        let g5_5 = subgroupBroadcast(gl5, 5u);
        let q5_6 = subgroupBroadcast(ql6, 5u);
        let g5_6 = subgroupBroadcast(gl6, 5u);
        let q5_7 = subgroupBroadcast(ql7, 5u);
        let g5_7 = subgroupBroadcast(gl7, 5u);
        {
            var sv = q5_0 * kk0_0;
            sv = fma(q5_1, kk0_1, sv);
            sv = fma(q5_2, kk0_2, sv);
            sv = fma(q5_3, kk0_3, sv);
            sv = fma(q5_4, kk0_4, sv);
            sv = fma(q5_5, kk0_5, sv);
            sv = fma(q5_6, kk0_6, sv);
            sv = fma(q5_7, kk0_7, sv);
            var dp = g5_0 * vv0_0;
            dp = fma(g5_1, vv0_1, dp);
            dp = fma(g5_2, vv0_2, dp);
            dp = fma(g5_3, vv0_3, dp);
            dp = fma(g5_4, vv0_4, dp);
            dp = fma(g5_5, vv0_5, dp);
            dp = fma(g5_6, vv0_6, dp);
            dp = fma(g5_7, vv0_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse5);
            if (l0 + 5u >= p.l || (CAUSAL == 1u && sc0 > l0 + 5u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd5) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q5_0, dk0_0);
            dv0_0 = fma(pv, g5_0, dv0_0);
            dk0_1 = fma(ds, q5_1, dk0_1);
            dv0_1 = fma(pv, g5_1, dv0_1);
            dk0_2 = fma(ds, q5_2, dk0_2);
            dv0_2 = fma(pv, g5_2, dv0_2);
            dk0_3 = fma(ds, q5_3, dk0_3);
            dv0_3 = fma(pv, g5_3, dv0_3);
            dk0_4 = fma(ds, q5_4, dk0_4);
            dv0_4 = fma(pv, g5_4, dv0_4);
            dk0_5 = fma(ds, q5_5, dk0_5);
            dv0_5 = fma(pv, g5_5, dv0_5);
            dk0_6 = fma(ds, q5_6, dk0_6);
            dv0_6 = fma(pv, g5_6, dv0_6);
            dk0_7 = fma(ds, q5_7, dk0_7);
            dv0_7 = fma(pv, g5_7, dv0_7);
        }
        {
            var sv = q5_0 * kk1_0;
            sv = fma(q5_1, kk1_1, sv);
            sv = fma(q5_2, kk1_2, sv);
            sv = fma(q5_3, kk1_3, sv);
            sv = fma(q5_4, kk1_4, sv);
            sv = fma(q5_5, kk1_5, sv);
            sv = fma(q5_6, kk1_6, sv);
            sv = fma(q5_7, kk1_7, sv);
            var dp = g5_0 * vv1_0;
            dp = fma(g5_1, vv1_1, dp);
            dp = fma(g5_2, vv1_2, dp);
            dp = fma(g5_3, vv1_3, dp);
            dp = fma(g5_4, vv1_4, dp);
            dp = fma(g5_5, vv1_5, dp);
            dp = fma(g5_6, vv1_6, dp);
            dp = fma(g5_7, vv1_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse5);
            if (l0 + 5u >= p.l || (CAUSAL == 1u && sc1 > l0 + 5u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd5) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q5_0, dk1_0);
            dv1_0 = fma(pv, g5_0, dv1_0);
            dk1_1 = fma(ds, q5_1, dk1_1);
            dv1_1 = fma(pv, g5_1, dv1_1);
            dk1_2 = fma(ds, q5_2, dk1_2);
            dv1_2 = fma(pv, g5_2, dv1_2);
            dk1_3 = fma(ds, q5_3, dk1_3);
            dv1_3 = fma(pv, g5_3, dv1_3);
            dk1_4 = fma(ds, q5_4, dk1_4);
            dv1_4 = fma(pv, g5_4, dv1_4);
            dk1_5 = fma(ds, q5_5, dk1_5);
            dv1_5 = fma(pv, g5_5, dv1_5);
            dk1_6 = fma(ds, q5_6, dk1_6);
            dv1_6 = fma(pv, g5_6, dv1_6);
            dk1_7 = fma(ds, q5_7, dk1_7);
            dv1_7 = fma(pv, g5_7, dv1_7);
        }
        let lse6 = subgroupBroadcast(lsel, 6u);
        let dd6 = subgroupBroadcast(ddl, 6u);
        let q6_0 = subgroupBroadcast(ql0, 6u);
        let g6_0 = subgroupBroadcast(gl0, 6u);
        let q6_1 = subgroupBroadcast(ql1, 6u);
        let g6_1 = subgroupBroadcast(gl1, 6u);
        let q6_2 = subgroupBroadcast(ql2, 6u);
        let g6_2 = subgroupBroadcast(gl2, 6u);
        let q6_3 = subgroupBroadcast(ql3, 6u);
        let g6_3 = subgroupBroadcast(gl3, 6u);
        let q6_4 = subgroupBroadcast(ql4, 6u);
        let g6_4 = subgroupBroadcast(gl4, 6u);
        let q6_5 = subgroupBroadcast(ql5, 6u);
        let g6_5 = subgroupBroadcast(gl5, 6u);
        let q6_6 = subgroupBroadcast(ql6, 6u);
        let g6_6 = subgroupBroadcast(gl6, 6u);
        let q6_7 = subgroupBroadcast(ql7, 6u);
        let g6_7 = subgroupBroadcast(gl7, 6u);
        {
            var sv = q6_0 * kk0_0;
            sv = fma(q6_1, kk0_1, sv);
            sv = fma(q6_2, kk0_2, sv);
            sv = fma(q6_3, kk0_3, sv);
            sv = fma(q6_4, kk0_4, sv);
            sv = fma(q6_5, kk0_5, sv);
            sv = fma(q6_6, kk0_6, sv);
            sv = fma(q6_7, kk0_7, sv);
            var dp = g6_0 * vv0_0;
            dp = fma(g6_1, vv0_1, dp);
            dp = fma(g6_2, vv0_2, dp);
            dp = fma(g6_3, vv0_3, dp);
            dp = fma(g6_4, vv0_4, dp);
            dp = fma(g6_5, vv0_5, dp);
            dp = fma(g6_6, vv0_6, dp);
            dp = fma(g6_7, vv0_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse6);
            if (l0 + 6u >= p.l || (CAUSAL == 1u && sc0 > l0 + 6u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd6) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q6_0, dk0_0);
            dv0_0 = fma(pv, g6_0, dv0_0);
            dk0_1 = fma(ds, q6_1, dk0_1);
            dv0_1 = fma(pv, g6_1, dv0_1);
            dk0_2 = fma(ds, q6_2, dk0_2);
            dv0_2 = fma(pv, g6_2, dv0_2);
            dk0_3 = fma(ds, q6_3, dk0_3);
            dv0_3 = fma(pv, g6_3, dv0_3);
            dk0_4 = fma(ds, q6_4, dk0_4);
            dv0_4 = fma(pv, g6_4, dv0_4);
            dk0_5 = fma(ds, q6_5, dk0_5);
            dv0_5 = fma(pv, g6_5, dv0_5);
            dk0_6 = fma(ds, q6_6, dk0_6);
            dv0_6 = fma(pv, g6_6, dv0_6);
            dk0_7 = fma(ds, q6_7, dk0_7);
            dv0_7 = fma(pv, g6_7, dv0_7);
        }
        {
            var sv = q6_0 * kk1_0;
            sv = fma(q6_1, kk1_1, sv);
            sv = fma(q6_2, kk1_2, sv);
            sv = fma(q6_3, kk1_3, sv);
            sv = fma(q6_4, kk1_4, sv);
            sv = fma(q6_5, kk1_5, sv);
            sv = fma(q6_6, kk1_6, sv);
            sv = fma(q6_7, kk1_7, sv);
            var dp = g6_0 * vv1_0;
            dp = fma(g6_1, vv1_1, dp);
            dp = fma(g6_2, vv1_2, dp);
            dp = fma(g6_3, vv1_3, dp);
            dp = fma(g6_4, vv1_4, dp);
            dp = fma(g6_5, vv1_5, dp);
            dp = fma(g6_6, vv1_6, dp);
            dp = fma(g6_7, vv1_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse6);
            if (l0 + 6u >= p.l || (CAUSAL == 1u && sc1 > l0 + 6u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd6) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q6_0, dk1_0);
            dv1_0 = fma(pv, g6_0, dv1_0);
            dk1_1 = fma(ds, q6_1, dk1_1);
            dv1_1 = fma(pv, g6_1, dv1_1);
            dk1_2 = fma(ds, q6_2, dk1_2);
            dv1_2 = fma(pv, g6_2, dv1_2);
            dk1_3 = fma(ds, q6_3, dk1_3);
            dv1_3 = fma(pv, g6_3, dv1_3);
            dk1_4 = fma(ds, q6_4, dk1_4);
            dv1_4 = fma(pv, g6_4, dv1_4);
            dk1_5 = fma(ds, q6_5, dk1_5);
            dv1_5 = fma(pv, g6_5, dv1_5);
            dk1_6 = fma(ds, q6_6, dk1_6);
            dv1_6 = fma(pv, g6_6, dv1_6);
            dk1_7 = fma(ds, q6_7, dk1_7);
            dv1_7 = fma(pv, g6_7, dv1_7);
        }
        let lse7 = subgroupBroadcast(lsel, 7u);
        let dd7 = subgroupBroadcast(ddl, 7u);
        let q7_0 = subgroupBroadcast(ql0, 7u);
        let g7_0 = subgroupBroadcast(gl0, 7u);
        let q7_1 = subgroupBroadcast(ql1, 7u);
        let g7_1 = subgroupBroadcast(gl1, 7u);
        let q7_2 = subgroupBroadcast(ql2, 7u);
        let g7_2 = subgroupBroadcast(gl2, 7u);
        let q7_3 = subgroupBroadcast(ql3, 7u);
        let g7_3 = subgroupBroadcast(gl3, 7u);
        let q7_4 = subgroupBroadcast(ql4, 7u);
        let g7_4 = subgroupBroadcast(gl4, 7u);
        let q7_5 = subgroupBroadcast(ql5, 7u);
        let g7_5 = subgroupBroadcast(gl5, 7u);
        let q7_6 = subgroupBroadcast(ql6, 7u);
        let g7_6 = subgroupBroadcast(gl6, 7u);
        let q7_7 = subgroupBroadcast(ql7, 7u);
        let g7_7 = subgroupBroadcast(gl7, 7u);
        {
            var sv = q7_0 * kk0_0;
            sv = fma(q7_1, kk0_1, sv);
            sv = fma(q7_2, kk0_2, sv);
            sv = fma(q7_3, kk0_3, sv);
            sv = fma(q7_4, kk0_4, sv);
            sv = fma(q7_5, kk0_5, sv);
            sv = fma(q7_6, kk0_6, sv);
            sv = fma(q7_7, kk0_7, sv);
            var dp = g7_0 * vv0_0;
            dp = fma(g7_1, vv0_1, dp);
            dp = fma(g7_2, vv0_2, dp);
            dp = fma(g7_3, vv0_3, dp);
            dp = fma(g7_4, vv0_4, dp);
            dp = fma(g7_5, vv0_5, dp);
            dp = fma(g7_6, vv0_6, dp);
            dp = fma(g7_7, vv0_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse7);
            if (l0 + 7u >= p.l || (CAUSAL == 1u && sc0 > l0 + 7u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd7) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q7_0, dk0_0);
            dv0_0 = fma(pv, g7_0, dv0_0);
            dk0_1 = fma(ds, q7_1, dk0_1);
            dv0_1 = fma(pv, g7_1, dv0_1);
            dk0_2 = fma(ds, q7_2, dk0_2);
            dv0_2 = fma(pv, g7_2, dv0_2);
            dk0_3 = fma(ds, q7_3, dk0_3);
            dv0_3 = fma(pv, g7_3, dv0_3);
            dk0_4 = fma(ds, q7_4, dk0_4);
            dv0_4 = fma(pv, g7_4, dv0_4);
            dk0_5 = fma(ds, q7_5, dk0_5);
            dv0_5 = fma(pv, g7_5, dv0_5);
            dk0_6 = fma(ds, q7_6, dk0_6);
            dv0_6 = fma(pv, g7_6, dv0_6);
            dk0_7 = fma(ds, q7_7, dk0_7);
            dv0_7 = fma(pv, g7_7, dv0_7);
        }
        {
            var sv = q7_0 * kk1_0;
            sv = fma(q7_1, kk1_1, sv);
            sv = fma(q7_2, kk1_2, sv);
            sv = fma(q7_3, kk1_3, sv);
            sv = fma(q7_4, kk1_4, sv);
            sv = fma(q7_5, kk1_5, sv);
            sv = fma(q7_6, kk1_6, sv);
            sv = fma(q7_7, kk1_7, sv);
            var dp = g7_0 * vv1_0;
            dp = fma(g7_1, vv1_1, dp);
            dp = fma(g7_2, vv1_2, dp);
            dp = fma(g7_3, vv1_3, dp);
            dp = fma(g7_4, vv1_4, dp);
            dp = fma(g7_5, vv1_5, dp);
            dp = fma(g7_6, vv1_6, dp);
            dp = fma(g7_7, vv1_7, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse7);
            if (l0 + 7u >= p.l || (CAUSAL == 1u && sc1 > l0 + 7u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd7) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q7_0, dk1_0);
            dv1_0 = fma(pv, g7_0, dv1_0);
            dk1_1 = fma(ds, q7_1, dk1_1);
            dv1_1 = fma(pv, g7_1, dv1_1);
            dk1_2 = fma(ds, q7_2, dk1_2);
            dv1_2 = fma(pv, g7_2, dv1_2);
            dk1_3 = fma(ds, q7_3, dk1_3);
            dv1_3 = fma(pv, g7_3, dv1_3);
            dk1_4 = fma(ds, q7_4, dk1_4);
            dv1_4 = fma(pv, g7_4, dv1_4);
            dk1_5 = fma(ds, q7_5, dk1_5);
            dv1_5 = fma(pv, g7_5, dv1_5);
            dk1_6 = fma(ds, q7_6, dk1_6);
            dv1_6 = fma(pv, g7_6, dv1_6);
            dk1_7 = fma(ds, q7_7, dk1_7);
            dv1_7 = fma(pv, g7_7, dv1_7);
        }
    }
    let vo = p.b * p.h * p.s * 8u;
    if (sq0 < p.s) {
        out4[ki0 * 8u + 0u] = dk0_0;
        out4[vo + ki0 * 8u + 0u] = dv0_0;
        out4[ki0 * 8u + 1u] = dk0_1;
        out4[vo + ki0 * 8u + 1u] = dv0_1;
        out4[ki0 * 8u + 2u] = dk0_2;
        out4[vo + ki0 * 8u + 2u] = dv0_2;
        out4[ki0 * 8u + 3u] = dk0_3;
        out4[vo + ki0 * 8u + 3u] = dv0_3;
        out4[ki0 * 8u + 4u] = dk0_4;
        out4[vo + ki0 * 8u + 4u] = dv0_4;
        out4[ki0 * 8u + 5u] = dk0_5;
        out4[vo + ki0 * 8u + 5u] = dv0_5;
        out4[ki0 * 8u + 6u] = dk0_6;
        out4[vo + ki0 * 8u + 6u] = dv0_6;
        out4[ki0 * 8u + 7u] = dk0_7;
        out4[vo + ki0 * 8u + 7u] = dv0_7;
    }
    if (sq1 < p.s) {
        out4[ki1 * 8u + 0u] = dk1_0;
        out4[vo + ki1 * 8u + 0u] = dv1_0;
        out4[ki1 * 8u + 1u] = dk1_1;
        out4[vo + ki1 * 8u + 1u] = dv1_1;
        out4[ki1 * 8u + 2u] = dk1_2;
        out4[vo + ki1 * 8u + 2u] = dv1_2;
        out4[ki1 * 8u + 3u] = dk1_3;
        out4[vo + ki1 * 8u + 3u] = dv1_3;
        out4[ki1 * 8u + 4u] = dk1_4;
        out4[vo + ki1 * 8u + 4u] = dv1_4;
        out4[ki1 * 8u + 5u] = dk1_5;
        out4[vo + ki1 * 8u + 5u] = dv1_5;
        out4[ki1 * 8u + 6u] = dk1_6;
        out4[vo + ki1 * 8u + 6u] = dv1_6;
        out4[ki1 * 8u + 7u] = dk1_7;
        out4[vo + ki1 * 8u + 7u] = dv1_7;
    }
}

@compute @workgroup_size(8)
fn forward_sg_10(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let lane = lid.x;
    let r0 = wid.x * 32u;
    let lq0 = r0 + 0u + lane;
    let lc0 = min(lq0, p.l - 1u);
    let qb0 = (bh * p.l + lc0) * 10u;
    let qq0_0 = q4[qb0 + 0u] * p.scale;
    var a0_0 = vec4<f32>(0.0);
    let qq0_1 = q4[qb0 + 1u] * p.scale;
    var a0_1 = vec4<f32>(0.0);
    let qq0_2 = q4[qb0 + 2u] * p.scale;
    var a0_2 = vec4<f32>(0.0);
    let qq0_3 = q4[qb0 + 3u] * p.scale;
    var a0_3 = vec4<f32>(0.0);
    let qq0_4 = q4[qb0 + 4u] * p.scale;
    var a0_4 = vec4<f32>(0.0);
    let qq0_5 = q4[qb0 + 5u] * p.scale;
    var a0_5 = vec4<f32>(0.0);
    let qq0_6 = q4[qb0 + 6u] * p.scale;
    var a0_6 = vec4<f32>(0.0);
    let qq0_7 = q4[qb0 + 7u] * p.scale;
    var a0_7 = vec4<f32>(0.0);
    let qq0_8 = q4[qb0 + 8u] * p.scale;
    var a0_8 = vec4<f32>(0.0);
    let qq0_9 = q4[qb0 + 9u] * p.scale;
    var a0_9 = vec4<f32>(0.0);
    var m0 = NEG_INF;
    var sum0 = 0.0;
    let lq1 = r0 + 8u + lane;
    let lc1 = min(lq1, p.l - 1u);
    let qb1 = (bh * p.l + lc1) * 10u;
    let qq1_0 = q4[qb1 + 0u] * p.scale;
    var a1_0 = vec4<f32>(0.0);
    let qq1_1 = q4[qb1 + 1u] * p.scale;
    var a1_1 = vec4<f32>(0.0);
    let qq1_2 = q4[qb1 + 2u] * p.scale;
    var a1_2 = vec4<f32>(0.0);
    let qq1_3 = q4[qb1 + 3u] * p.scale;
    var a1_3 = vec4<f32>(0.0);
    let qq1_4 = q4[qb1 + 4u] * p.scale;
    var a1_4 = vec4<f32>(0.0);
    let qq1_5 = q4[qb1 + 5u] * p.scale;
    var a1_5 = vec4<f32>(0.0);
    let qq1_6 = q4[qb1 + 6u] * p.scale;
    var a1_6 = vec4<f32>(0.0);
    let qq1_7 = q4[qb1 + 7u] * p.scale;
    var a1_7 = vec4<f32>(0.0);
    let qq1_8 = q4[qb1 + 8u] * p.scale;
    var a1_8 = vec4<f32>(0.0);
    let qq1_9 = q4[qb1 + 9u] * p.scale;
    var a1_9 = vec4<f32>(0.0);
    var m1 = NEG_INF;
    var sum1 = 0.0;
    let lq2 = r0 + 16u + lane;
    let lc2 = min(lq2, p.l - 1u);
    let qb2 = (bh * p.l + lc2) * 10u;
    let qq2_0 = q4[qb2 + 0u] * p.scale;
    var a2_0 = vec4<f32>(0.0);
    let qq2_1 = q4[qb2 + 1u] * p.scale;
    var a2_1 = vec4<f32>(0.0);
    let qq2_2 = q4[qb2 + 2u] * p.scale;
    var a2_2 = vec4<f32>(0.0);
    let qq2_3 = q4[qb2 + 3u] * p.scale;
    var a2_3 = vec4<f32>(0.0);
    let qq2_4 = q4[qb2 + 4u] * p.scale;
    var a2_4 = vec4<f32>(0.0);
    let qq2_5 = q4[qb2 + 5u] * p.scale;
    var a2_5 = vec4<f32>(0.0);
    let qq2_6 = q4[qb2 + 6u] * p.scale;
    var a2_6 = vec4<f32>(0.0);
    let qq2_7 = q4[qb2 + 7u] * p.scale;
    var a2_7 = vec4<f32>(0.0);
    let qq2_8 = q4[qb2 + 8u] * p.scale;
    var a2_8 = vec4<f32>(0.0);
    let qq2_9 = q4[qb2 + 9u] * p.scale;
    var a2_9 = vec4<f32>(0.0);
    var m2 = NEG_INF;
    var sum2 = 0.0;
    let lq3 = r0 + 24u + lane;
    let lc3 = min(lq3, p.l - 1u);
    let qb3 = (bh * p.l + lc3) * 10u;
    let qq3_0 = q4[qb3 + 0u] * p.scale;
    var a3_0 = vec4<f32>(0.0);
    let qq3_1 = q4[qb3 + 1u] * p.scale;
    var a3_1 = vec4<f32>(0.0);
    let qq3_2 = q4[qb3 + 2u] * p.scale;
    var a3_2 = vec4<f32>(0.0);
    let qq3_3 = q4[qb3 + 3u] * p.scale;
    var a3_3 = vec4<f32>(0.0);
    let qq3_4 = q4[qb3 + 4u] * p.scale;
    var a3_4 = vec4<f32>(0.0);
    let qq3_5 = q4[qb3 + 5u] * p.scale;
    var a3_5 = vec4<f32>(0.0);
    let qq3_6 = q4[qb3 + 6u] * p.scale;
    var a3_6 = vec4<f32>(0.0);
    let qq3_7 = q4[qb3 + 7u] * p.scale;
    var a3_7 = vec4<f32>(0.0);
    let qq3_8 = q4[qb3 + 8u] * p.scale;
    var a3_8 = vec4<f32>(0.0);
    let qq3_9 = q4[qb3 + 9u] * p.scale;
    var a3_9 = vec4<f32>(0.0);
    var m3 = NEG_INF;
    var sum3 = 0.0;
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, r0 + 32u); }
    var s0_0 = 0.0; var s0_1 = 0.0; var s0_2 = 0.0; var s0_3 = 0.0; var s0_4 = 0.0; var s0_5 = 0.0; var s0_6 = 0.0; var s0_7 = 0.0; var s1_0 = 0.0; var s1_1 = 0.0; var s1_2 = 0.0; var s1_3 = 0.0; var s1_4 = 0.0; var s1_5 = 0.0; var s1_6 = 0.0; var s1_7 = 0.0; var s2_0 = 0.0; var s2_1 = 0.0; var s2_2 = 0.0; var s2_3 = 0.0; var s2_4 = 0.0; var s2_5 = 0.0; var s2_6 = 0.0; var s2_7 = 0.0; var s3_0 = 0.0; var s3_1 = 0.0; var s3_2 = 0.0; var s3_3 = 0.0; var s3_4 = 0.0; var s3_5 = 0.0; var s3_6 = 0.0; var s3_7 = 0.0;
    for (var s0 = 0u; s0 < send; s0 += 8u) {
        let kb = (bh * p.s + min(s0 + lane, p.s - 1u)) * 10u;
        let kl0 = k4[kb + 0u];
        let vl0 = v4[kb + 0u];
        let kl1 = k4[kb + 1u];
        let vl1 = v4[kb + 1u];
        let kl2 = k4[kb + 2u];
        let vl2 = v4[kb + 2u];
        let kl3 = k4[kb + 3u];
        let vl3 = v4[kb + 3u];
        let kl4 = k4[kb + 4u];
        let vl4 = v4[kb + 4u];
        let kl5 = k4[kb + 5u];
        let vl5 = v4[kb + 5u];
        let kl6 = k4[kb + 6u];
        let vl6 = v4[kb + 6u];
        let kl7 = k4[kb + 7u];
        let vl7 = v4[kb + 7u];
        let kl8 = k4[kb + 8u];
        let vl8 = v4[kb + 8u];
        let kl9 = k4[kb + 9u];
        let vl9 = v4[kb + 9u];
        let k0_0 = subgroupBroadcast(kl0, 0u);
        let k0_1 = subgroupBroadcast(kl1, 0u);
        let k0_2 = subgroupBroadcast(kl2, 0u);
        let k0_3 = subgroupBroadcast(kl3, 0u);
        let k0_4 = subgroupBroadcast(kl4, 0u);
        let k0_5 = subgroupBroadcast(kl5, 0u);
        let k0_6 = subgroupBroadcast(kl6, 0u);
        let k0_7 = subgroupBroadcast(kl7, 0u);
        let k0_8 = subgroupBroadcast(kl8, 0u);
        let k0_9 = subgroupBroadcast(kl9, 0u);
        {
            var dv = qq0_0 * k0_0;
            dv = fma(qq0_1, k0_1, dv);
            dv = fma(qq0_2, k0_2, dv);
            dv = fma(qq0_3, k0_3, dv);
            dv = fma(qq0_4, k0_4, dv);
            dv = fma(qq0_5, k0_5, dv);
            dv = fma(qq0_6, k0_6, dv);
            dv = fma(qq0_7, k0_7, dv);
            dv = fma(qq0_8, k0_8, dv);
            dv = fma(qq0_9, k0_9, dv);
            s0_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc0)) { s0_0 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k0_0;
            dv = fma(qq1_1, k0_1, dv);
            dv = fma(qq1_2, k0_2, dv);
            dv = fma(qq1_3, k0_3, dv);
            dv = fma(qq1_4, k0_4, dv);
            dv = fma(qq1_5, k0_5, dv);
            dv = fma(qq1_6, k0_6, dv);
            dv = fma(qq1_7, k0_7, dv);
            dv = fma(qq1_8, k0_8, dv);
            dv = fma(qq1_9, k0_9, dv);
            s1_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc1)) { s1_0 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k0_0;
            dv = fma(qq2_1, k0_1, dv);
            dv = fma(qq2_2, k0_2, dv);
            dv = fma(qq2_3, k0_3, dv);
            dv = fma(qq2_4, k0_4, dv);
            dv = fma(qq2_5, k0_5, dv);
            dv = fma(qq2_6, k0_6, dv);
            dv = fma(qq2_7, k0_7, dv);
            dv = fma(qq2_8, k0_8, dv);
            dv = fma(qq2_9, k0_9, dv);
            s2_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc2)) { s2_0 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k0_0;
            dv = fma(qq3_1, k0_1, dv);
            dv = fma(qq3_2, k0_2, dv);
            dv = fma(qq3_3, k0_3, dv);
            dv = fma(qq3_4, k0_4, dv);
            dv = fma(qq3_5, k0_5, dv);
            dv = fma(qq3_6, k0_6, dv);
            dv = fma(qq3_7, k0_7, dv);
            dv = fma(qq3_8, k0_8, dv);
            dv = fma(qq3_9, k0_9, dv);
            s3_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc3)) { s3_0 = NEG_INF; }
        }
        let k1_0 = subgroupBroadcast(kl0, 1u);
        let k1_1 = subgroupBroadcast(kl1, 1u);
        let k1_2 = subgroupBroadcast(kl2, 1u);
        let k1_3 = subgroupBroadcast(kl3, 1u);
        let k1_4 = subgroupBroadcast(kl4, 1u);
        let k1_5 = subgroupBroadcast(kl5, 1u);
        let k1_6 = subgroupBroadcast(kl6, 1u);
        let k1_7 = subgroupBroadcast(kl7, 1u);
        let k1_8 = subgroupBroadcast(kl8, 1u);
        let k1_9 = subgroupBroadcast(kl9, 1u);
        {
            var dv = qq0_0 * k1_0;
            dv = fma(qq0_1, k1_1, dv);
            dv = fma(qq0_2, k1_2, dv);
            dv = fma(qq0_3, k1_3, dv);
            dv = fma(qq0_4, k1_4, dv);
            dv = fma(qq0_5, k1_5, dv);
            dv = fma(qq0_6, k1_6, dv);
            dv = fma(qq0_7, k1_7, dv);
            dv = fma(qq0_8, k1_8, dv);
            dv = fma(qq0_9, k1_9, dv);
            s0_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc0)) { s0_1 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k1_0;
            dv = fma(qq1_1, k1_1, dv);
            dv = fma(qq1_2, k1_2, dv);
            dv = fma(qq1_3, k1_3, dv);
            dv = fma(qq1_4, k1_4, dv);
            dv = fma(qq1_5, k1_5, dv);
            dv = fma(qq1_6, k1_6, dv);
            dv = fma(qq1_7, k1_7, dv);
            dv = fma(qq1_8, k1_8, dv);
            dv = fma(qq1_9, k1_9, dv);
            s1_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc1)) { s1_1 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k1_0;
            dv = fma(qq2_1, k1_1, dv);
            dv = fma(qq2_2, k1_2, dv);
            dv = fma(qq2_3, k1_3, dv);
            dv = fma(qq2_4, k1_4, dv);
            dv = fma(qq2_5, k1_5, dv);
            dv = fma(qq2_6, k1_6, dv);
            dv = fma(qq2_7, k1_7, dv);
            dv = fma(qq2_8, k1_8, dv);
            dv = fma(qq2_9, k1_9, dv);
            s2_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc2)) { s2_1 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k1_0;
            dv = fma(qq3_1, k1_1, dv);
            dv = fma(qq3_2, k1_2, dv);
            dv = fma(qq3_3, k1_3, dv);
            dv = fma(qq3_4, k1_4, dv);
            dv = fma(qq3_5, k1_5, dv);
            dv = fma(qq3_6, k1_6, dv);
            dv = fma(qq3_7, k1_7, dv);
            dv = fma(qq3_8, k1_8, dv);
            dv = fma(qq3_9, k1_9, dv);
            s3_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc3)) { s3_1 = NEG_INF; }
        }
        let k2_0 = subgroupBroadcast(kl0, 2u);
        let k2_1 = subgroupBroadcast(kl1, 2u);
        let k2_2 = subgroupBroadcast(kl2, 2u);
        let k2_3 = subgroupBroadcast(kl3, 2u);
        let k2_4 = subgroupBroadcast(kl4, 2u);
        let k2_5 = subgroupBroadcast(kl5, 2u);
        let k2_6 = subgroupBroadcast(kl6, 2u);
        let k2_7 = subgroupBroadcast(kl7, 2u);
        let k2_8 = subgroupBroadcast(kl8, 2u);
        let k2_9 = subgroupBroadcast(kl9, 2u);
        {
            var dv = qq0_0 * k2_0;
            dv = fma(qq0_1, k2_1, dv);
            dv = fma(qq0_2, k2_2, dv);
            dv = fma(qq0_3, k2_3, dv);
            dv = fma(qq0_4, k2_4, dv);
            dv = fma(qq0_5, k2_5, dv);
            dv = fma(qq0_6, k2_6, dv);
            dv = fma(qq0_7, k2_7, dv);
            dv = fma(qq0_8, k2_8, dv);
            dv = fma(qq0_9, k2_9, dv);
            s0_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc0)) { s0_2 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k2_0;
            dv = fma(qq1_1, k2_1, dv);
            dv = fma(qq1_2, k2_2, dv);
            dv = fma(qq1_3, k2_3, dv);
            dv = fma(qq1_4, k2_4, dv);
            dv = fma(qq1_5, k2_5, dv);
            dv = fma(qq1_6, k2_6, dv);
            dv = fma(qq1_7, k2_7, dv);
            dv = fma(qq1_8, k2_8, dv);
            dv = fma(qq1_9, k2_9, dv);
            s1_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc1)) { s1_2 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k2_0;
            dv = fma(qq2_1, k2_1, dv);
            dv = fma(qq2_2, k2_2, dv);
            dv = fma(qq2_3, k2_3, dv);
            dv = fma(qq2_4, k2_4, dv);
            dv = fma(qq2_5, k2_5, dv);
            dv = fma(qq2_6, k2_6, dv);
            dv = fma(qq2_7, k2_7, dv);
            dv = fma(qq2_8, k2_8, dv);
            dv = fma(qq2_9, k2_9, dv);
            s2_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc2)) { s2_2 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k2_0;
            dv = fma(qq3_1, k2_1, dv);
            dv = fma(qq3_2, k2_2, dv);
            dv = fma(qq3_3, k2_3, dv);
            dv = fma(qq3_4, k2_4, dv);
            dv = fma(qq3_5, k2_5, dv);
            dv = fma(qq3_6, k2_6, dv);
            dv = fma(qq3_7, k2_7, dv);
            dv = fma(qq3_8, k2_8, dv);
            dv = fma(qq3_9, k2_9, dv);
            s3_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc3)) { s3_2 = NEG_INF; }
        }
        let k3_0 = subgroupBroadcast(kl0, 3u);
        let k3_1 = subgroupBroadcast(kl1, 3u);
        let k3_2 = subgroupBroadcast(kl2, 3u);
        let k3_3 = subgroupBroadcast(kl3, 3u);
        let k3_4 = subgroupBroadcast(kl4, 3u);
        let k3_5 = subgroupBroadcast(kl5, 3u);
        let k3_6 = subgroupBroadcast(kl6, 3u);
        let k3_7 = subgroupBroadcast(kl7, 3u);
        let k3_8 = subgroupBroadcast(kl8, 3u);
        let k3_9 = subgroupBroadcast(kl9, 3u);
        {
            var dv = qq0_0 * k3_0;
            dv = fma(qq0_1, k3_1, dv);
            dv = fma(qq0_2, k3_2, dv);
            dv = fma(qq0_3, k3_3, dv);
            dv = fma(qq0_4, k3_4, dv);
            dv = fma(qq0_5, k3_5, dv);
            dv = fma(qq0_6, k3_6, dv);
            dv = fma(qq0_7, k3_7, dv);
            dv = fma(qq0_8, k3_8, dv);
            dv = fma(qq0_9, k3_9, dv);
            s0_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc0)) { s0_3 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k3_0;
            dv = fma(qq1_1, k3_1, dv);
            dv = fma(qq1_2, k3_2, dv);
            dv = fma(qq1_3, k3_3, dv);
            dv = fma(qq1_4, k3_4, dv);
            dv = fma(qq1_5, k3_5, dv);
            dv = fma(qq1_6, k3_6, dv);
            dv = fma(qq1_7, k3_7, dv);
            dv = fma(qq1_8, k3_8, dv);
            dv = fma(qq1_9, k3_9, dv);
            s1_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc1)) { s1_3 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k3_0;
            dv = fma(qq2_1, k3_1, dv);
            dv = fma(qq2_2, k3_2, dv);
            dv = fma(qq2_3, k3_3, dv);
            dv = fma(qq2_4, k3_4, dv);
            dv = fma(qq2_5, k3_5, dv);
            dv = fma(qq2_6, k3_6, dv);
            dv = fma(qq2_7, k3_7, dv);
            dv = fma(qq2_8, k3_8, dv);
            dv = fma(qq2_9, k3_9, dv);
            s2_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc2)) { s2_3 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k3_0;
            dv = fma(qq3_1, k3_1, dv);
            dv = fma(qq3_2, k3_2, dv);
            dv = fma(qq3_3, k3_3, dv);
            dv = fma(qq3_4, k3_4, dv);
            dv = fma(qq3_5, k3_5, dv);
            dv = fma(qq3_6, k3_6, dv);
            dv = fma(qq3_7, k3_7, dv);
            dv = fma(qq3_8, k3_8, dv);
            dv = fma(qq3_9, k3_9, dv);
            s3_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc3)) { s3_3 = NEG_INF; }
        }
        let k4_0 = subgroupBroadcast(kl0, 4u);
        let k4_1 = subgroupBroadcast(kl1, 4u);
        let k4_2 = subgroupBroadcast(kl2, 4u);
        let k4_3 = subgroupBroadcast(kl3, 4u);
        let k4_4 = subgroupBroadcast(kl4, 4u);
        let k4_5 = subgroupBroadcast(kl5, 4u);
        let k4_6 = subgroupBroadcast(kl6, 4u);
        let k4_7 = subgroupBroadcast(kl7, 4u);
        let k4_8 = subgroupBroadcast(kl8, 4u);
        let k4_9 = subgroupBroadcast(kl9, 4u);
        {
            var dv = qq0_0 * k4_0;
            dv = fma(qq0_1, k4_1, dv);
            dv = fma(qq0_2, k4_2, dv);
            dv = fma(qq0_3, k4_3, dv);
            dv = fma(qq0_4, k4_4, dv);
            dv = fma(qq0_5, k4_5, dv);
            dv = fma(qq0_6, k4_6, dv);
            dv = fma(qq0_7, k4_7, dv);
            dv = fma(qq0_8, k4_8, dv);
            dv = fma(qq0_9, k4_9, dv);
            s0_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc0)) { s0_4 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k4_0;
            dv = fma(qq1_1, k4_1, dv);
            dv = fma(qq1_2, k4_2, dv);
            dv = fma(qq1_3, k4_3, dv);
            dv = fma(qq1_4, k4_4, dv);
            dv = fma(qq1_5, k4_5, dv);
            dv = fma(qq1_6, k4_6, dv);
            dv = fma(qq1_7, k4_7, dv);
            dv = fma(qq1_8, k4_8, dv);
            dv = fma(qq1_9, k4_9, dv);
            s1_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc1)) { s1_4 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k4_0;
            dv = fma(qq2_1, k4_1, dv);
            dv = fma(qq2_2, k4_2, dv);
            dv = fma(qq2_3, k4_3, dv);
            dv = fma(qq2_4, k4_4, dv);
            dv = fma(qq2_5, k4_5, dv);
            dv = fma(qq2_6, k4_6, dv);
            dv = fma(qq2_7, k4_7, dv);
            dv = fma(qq2_8, k4_8, dv);
            dv = fma(qq2_9, k4_9, dv);
            s2_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc2)) { s2_4 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k4_0;
            dv = fma(qq3_1, k4_1, dv);
            dv = fma(qq3_2, k4_2, dv);
            dv = fma(qq3_3, k4_3, dv);
            dv = fma(qq3_4, k4_4, dv);
            dv = fma(qq3_5, k4_5, dv);
            dv = fma(qq3_6, k4_6, dv);
            dv = fma(qq3_7, k4_7, dv);
            dv = fma(qq3_8, k4_8, dv);
            dv = fma(qq3_9, k4_9, dv);
            s3_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc3)) { s3_4 = NEG_INF; }
        }
        let k5_0 = subgroupBroadcast(kl0, 5u);
        let k5_1 = subgroupBroadcast(kl1, 5u);
        let k5_2 = subgroupBroadcast(kl2, 5u);
        let k5_3 = subgroupBroadcast(kl3, 5u);
        let k5_4 = subgroupBroadcast(kl4, 5u);
        let k5_5 = subgroupBroadcast(kl5, 5u);
        let k5_6 = subgroupBroadcast(kl6, 5u);
        let k5_7 = subgroupBroadcast(kl7, 5u);
        let k5_8 = subgroupBroadcast(kl8, 5u);
        let k5_9 = subgroupBroadcast(kl9, 5u);
        {
            var dv = qq0_0 * k5_0;
            dv = fma(qq0_1, k5_1, dv);
            dv = fma(qq0_2, k5_2, dv);
            dv = fma(qq0_3, k5_3, dv);
            dv = fma(qq0_4, k5_4, dv);
            dv = fma(qq0_5, k5_5, dv);
            dv = fma(qq0_6, k5_6, dv);
            dv = fma(qq0_7, k5_7, dv);
            dv = fma(qq0_8, k5_8, dv);
            dv = fma(qq0_9, k5_9, dv);
            s0_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc0)) { s0_5 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k5_0;
            dv = fma(qq1_1, k5_1, dv);
            dv = fma(qq1_2, k5_2, dv);
            dv = fma(qq1_3, k5_3, dv);
            dv = fma(qq1_4, k5_4, dv);
            dv = fma(qq1_5, k5_5, dv);
            dv = fma(qq1_6, k5_6, dv);
            dv = fma(qq1_7, k5_7, dv);
            dv = fma(qq1_8, k5_8, dv);
            dv = fma(qq1_9, k5_9, dv);
            s1_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc1)) { s1_5 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k5_0;
            dv = fma(qq2_1, k5_1, dv);
            dv = fma(qq2_2, k5_2, dv);
            dv = fma(qq2_3, k5_3, dv);
            dv = fma(qq2_4, k5_4, dv);
            dv = fma(qq2_5, k5_5, dv);
            dv = fma(qq2_6, k5_6, dv);
            dv = fma(qq2_7, k5_7, dv);
            dv = fma(qq2_8, k5_8, dv);
            dv = fma(qq2_9, k5_9, dv);
            s2_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc2)) { s2_5 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k5_0;
            dv = fma(qq3_1, k5_1, dv);
            dv = fma(qq3_2, k5_2, dv);
            dv = fma(qq3_3, k5_3, dv);
            dv = fma(qq3_4, k5_4, dv);
            dv = fma(qq3_5, k5_5, dv);
            dv = fma(qq3_6, k5_6, dv);
            dv = fma(qq3_7, k5_7, dv);
            dv = fma(qq3_8, k5_8, dv);
            dv = fma(qq3_9, k5_9, dv);
            s3_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc3)) { s3_5 = NEG_INF; }
        }
        let k6_0 = subgroupBroadcast(kl0, 6u);
        let k6_1 = subgroupBroadcast(kl1, 6u);
        let k6_2 = subgroupBroadcast(kl2, 6u);
        let k6_3 = subgroupBroadcast(kl3, 6u);
        let k6_4 = subgroupBroadcast(kl4, 6u);
        let k6_5 = subgroupBroadcast(kl5, 6u);
        let k6_6 = subgroupBroadcast(kl6, 6u);
        let k6_7 = subgroupBroadcast(kl7, 6u);
        let k6_8 = subgroupBroadcast(kl8, 6u);
        let k6_9 = subgroupBroadcast(kl9, 6u);
        {
            var dv = qq0_0 * k6_0;
            dv = fma(qq0_1, k6_1, dv);
            dv = fma(qq0_2, k6_2, dv);
            dv = fma(qq0_3, k6_3, dv);
            dv = fma(qq0_4, k6_4, dv);
            dv = fma(qq0_5, k6_5, dv);
            dv = fma(qq0_6, k6_6, dv);
            dv = fma(qq0_7, k6_7, dv);
            dv = fma(qq0_8, k6_8, dv);
            dv = fma(qq0_9, k6_9, dv);
            s0_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc0)) { s0_6 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k6_0;
            dv = fma(qq1_1, k6_1, dv);
            dv = fma(qq1_2, k6_2, dv);
            dv = fma(qq1_3, k6_3, dv);
            dv = fma(qq1_4, k6_4, dv);
            dv = fma(qq1_5, k6_5, dv);
            dv = fma(qq1_6, k6_6, dv);
            dv = fma(qq1_7, k6_7, dv);
            dv = fma(qq1_8, k6_8, dv);
            dv = fma(qq1_9, k6_9, dv);
            s1_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc1)) { s1_6 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k6_0;
            dv = fma(qq2_1, k6_1, dv);
            dv = fma(qq2_2, k6_2, dv);
            dv = fma(qq2_3, k6_3, dv);
            dv = fma(qq2_4, k6_4, dv);
            dv = fma(qq2_5, k6_5, dv);
            dv = fma(qq2_6, k6_6, dv);
            dv = fma(qq2_7, k6_7, dv);
            dv = fma(qq2_8, k6_8, dv);
            dv = fma(qq2_9, k6_9, dv);
            s2_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc2)) { s2_6 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k6_0;
            dv = fma(qq3_1, k6_1, dv);
            dv = fma(qq3_2, k6_2, dv);
            dv = fma(qq3_3, k6_3, dv);
            dv = fma(qq3_4, k6_4, dv);
            dv = fma(qq3_5, k6_5, dv);
            dv = fma(qq3_6, k6_6, dv);
            dv = fma(qq3_7, k6_7, dv);
            dv = fma(qq3_8, k6_8, dv);
            dv = fma(qq3_9, k6_9, dv);
            s3_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc3)) { s3_6 = NEG_INF; }
        }
        let k7_0 = subgroupBroadcast(kl0, 7u);
        let k7_1 = subgroupBroadcast(kl1, 7u);
        let k7_2 = subgroupBroadcast(kl2, 7u);
        let k7_3 = subgroupBroadcast(kl3, 7u);
        let k7_4 = subgroupBroadcast(kl4, 7u);
        let k7_5 = subgroupBroadcast(kl5, 7u);
        let k7_6 = subgroupBroadcast(kl6, 7u);
        let k7_7 = subgroupBroadcast(kl7, 7u);
        let k7_8 = subgroupBroadcast(kl8, 7u);
        let k7_9 = subgroupBroadcast(kl9, 7u);
        {
            var dv = qq0_0 * k7_0;
            dv = fma(qq0_1, k7_1, dv);
            dv = fma(qq0_2, k7_2, dv);
            dv = fma(qq0_3, k7_3, dv);
            dv = fma(qq0_4, k7_4, dv);
            dv = fma(qq0_5, k7_5, dv);
            dv = fma(qq0_6, k7_6, dv);
            dv = fma(qq0_7, k7_7, dv);
            dv = fma(qq0_8, k7_8, dv);
            dv = fma(qq0_9, k7_9, dv);
            s0_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc0)) { s0_7 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k7_0;
            dv = fma(qq1_1, k7_1, dv);
            dv = fma(qq1_2, k7_2, dv);
            dv = fma(qq1_3, k7_3, dv);
            dv = fma(qq1_4, k7_4, dv);
            dv = fma(qq1_5, k7_5, dv);
            dv = fma(qq1_6, k7_6, dv);
            dv = fma(qq1_7, k7_7, dv);
            dv = fma(qq1_8, k7_8, dv);
            dv = fma(qq1_9, k7_9, dv);
            s1_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc1)) { s1_7 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k7_0;
            dv = fma(qq2_1, k7_1, dv);
            dv = fma(qq2_2, k7_2, dv);
            dv = fma(qq2_3, k7_3, dv);
            dv = fma(qq2_4, k7_4, dv);
            dv = fma(qq2_5, k7_5, dv);
            dv = fma(qq2_6, k7_6, dv);
            dv = fma(qq2_7, k7_7, dv);
            dv = fma(qq2_8, k7_8, dv);
            dv = fma(qq2_9, k7_9, dv);
            s2_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc2)) { s2_7 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k7_0;
            dv = fma(qq3_1, k7_1, dv);
            dv = fma(qq3_2, k7_2, dv);
            dv = fma(qq3_3, k7_3, dv);
            dv = fma(qq3_4, k7_4, dv);
            dv = fma(qq3_5, k7_5, dv);
            dv = fma(qq3_6, k7_6, dv);
            dv = fma(qq3_7, k7_7, dv);
            dv = fma(qq3_8, k7_8, dv);
            dv = fma(qq3_9, k7_9, dv);
            s3_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc3)) { s3_7 = NEG_INF; }
        }
        let mb0 = max(m0, max(max(max(max(max(max(max(s0_0, s0_1), s0_2), s0_3), s0_4), s0_5), s0_6), s0_7));
        let corr0 = exp(m0 - mb0);
        let w0_0 = exp(s0_0 - mb0);
        let w0_1 = exp(s0_1 - mb0);
        let w0_2 = exp(s0_2 - mb0);
        let w0_3 = exp(s0_3 - mb0);
        let w0_4 = exp(s0_4 - mb0);
        let w0_5 = exp(s0_5 - mb0);
        let w0_6 = exp(s0_6 - mb0);
        let w0_7 = exp(s0_7 - mb0);
        sum0 = sum0 * corr0 + w0_0 + w0_1 + w0_2 + w0_3 + w0_4 + w0_5 + w0_6 + w0_7;
        m0 = mb0;
        a0_0 = a0_0 * corr0;
        a0_1 = a0_1 * corr0;
        a0_2 = a0_2 * corr0;
        a0_3 = a0_3 * corr0;
        a0_4 = a0_4 * corr0;
        a0_5 = a0_5 * corr0;
        a0_6 = a0_6 * corr0;
        a0_7 = a0_7 * corr0;
        a0_8 = a0_8 * corr0;
        a0_9 = a0_9 * corr0;
        let mb1 = max(m1, max(max(max(max(max(max(max(s1_0, s1_1), s1_2), s1_3), s1_4), s1_5), s1_6), s1_7));
        let corr1 = exp(m1 - mb1);
        let w1_0 = exp(s1_0 - mb1);
        let w1_1 = exp(s1_1 - mb1);
        let w1_2 = exp(s1_2 - mb1);
        let w1_3 = exp(s1_3 - mb1);
        let w1_4 = exp(s1_4 - mb1);
        let w1_5 = exp(s1_5 - mb1);
        let w1_6 = exp(s1_6 - mb1);
        let w1_7 = exp(s1_7 - mb1);
        sum1 = sum1 * corr1 + w1_0 + w1_1 + w1_2 + w1_3 + w1_4 + w1_5 + w1_6 + w1_7;
        m1 = mb1;
        a1_0 = a1_0 * corr1;
        a1_1 = a1_1 * corr1;
        a1_2 = a1_2 * corr1;
        a1_3 = a1_3 * corr1;
        a1_4 = a1_4 * corr1;
        a1_5 = a1_5 * corr1;
        a1_6 = a1_6 * corr1;
        a1_7 = a1_7 * corr1;
        a1_8 = a1_8 * corr1;
        a1_9 = a1_9 * corr1;
        let mb2 = max(m2, max(max(max(max(max(max(max(s2_0, s2_1), s2_2), s2_3), s2_4), s2_5), s2_6), s2_7));
        let corr2 = exp(m2 - mb2);
        let w2_0 = exp(s2_0 - mb2);
        let w2_1 = exp(s2_1 - mb2);
        let w2_2 = exp(s2_2 - mb2);
        let w2_3 = exp(s2_3 - mb2);
        let w2_4 = exp(s2_4 - mb2);
        let w2_5 = exp(s2_5 - mb2);
        let w2_6 = exp(s2_6 - mb2);
        let w2_7 = exp(s2_7 - mb2);
        sum2 = sum2 * corr2 + w2_0 + w2_1 + w2_2 + w2_3 + w2_4 + w2_5 + w2_6 + w2_7;
        m2 = mb2;
        a2_0 = a2_0 * corr2;
        a2_1 = a2_1 * corr2;
        a2_2 = a2_2 * corr2;
        a2_3 = a2_3 * corr2;
        a2_4 = a2_4 * corr2;
        a2_5 = a2_5 * corr2;
        a2_6 = a2_6 * corr2;
        a2_7 = a2_7 * corr2;
        a2_8 = a2_8 * corr2;
        a2_9 = a2_9 * corr2;
        let mb3 = max(m3, max(max(max(max(max(max(max(s3_0, s3_1), s3_2), s3_3), s3_4), s3_5), s3_6), s3_7));
        let corr3 = exp(m3 - mb3);
        let w3_0 = exp(s3_0 - mb3);
        let w3_1 = exp(s3_1 - mb3);
        let w3_2 = exp(s3_2 - mb3);
        let w3_3 = exp(s3_3 - mb3);
        let w3_4 = exp(s3_4 - mb3);
        let w3_5 = exp(s3_5 - mb3);
        let w3_6 = exp(s3_6 - mb3);
        let w3_7 = exp(s3_7 - mb3);
        sum3 = sum3 * corr3 + w3_0 + w3_1 + w3_2 + w3_3 + w3_4 + w3_5 + w3_6 + w3_7;
        m3 = mb3;
        a3_0 = a3_0 * corr3;
        a3_1 = a3_1 * corr3;
        a3_2 = a3_2 * corr3;
        a3_3 = a3_3 * corr3;
        a3_4 = a3_4 * corr3;
        a3_5 = a3_5 * corr3;
        a3_6 = a3_6 * corr3;
        a3_7 = a3_7 * corr3;
        a3_8 = a3_8 * corr3;
        a3_9 = a3_9 * corr3;
        let v0_0 = subgroupBroadcast(vl0, 0u);
        let v0_1 = subgroupBroadcast(vl1, 0u);
        let v0_2 = subgroupBroadcast(vl2, 0u);
        let v0_3 = subgroupBroadcast(vl3, 0u);
        let v0_4 = subgroupBroadcast(vl4, 0u);
        let v0_5 = subgroupBroadcast(vl5, 0u);
        let v0_6 = subgroupBroadcast(vl6, 0u);
        let v0_7 = subgroupBroadcast(vl7, 0u);
        let v0_8 = subgroupBroadcast(vl8, 0u);
        let v0_9 = subgroupBroadcast(vl9, 0u);
        let ww0_0 = vec4<f32>(w0_0);
        a0_0 = fma(ww0_0, v0_0, a0_0);
        a0_1 = fma(ww0_0, v0_1, a0_1);
        a0_2 = fma(ww0_0, v0_2, a0_2);
        a0_3 = fma(ww0_0, v0_3, a0_3);
        a0_4 = fma(ww0_0, v0_4, a0_4);
        a0_5 = fma(ww0_0, v0_5, a0_5);
        a0_6 = fma(ww0_0, v0_6, a0_6);
        a0_7 = fma(ww0_0, v0_7, a0_7);
        a0_8 = fma(ww0_0, v0_8, a0_8);
        a0_9 = fma(ww0_0, v0_9, a0_9);
        let ww1_0 = vec4<f32>(w1_0);
        a1_0 = fma(ww1_0, v0_0, a1_0);
        a1_1 = fma(ww1_0, v0_1, a1_1);
        a1_2 = fma(ww1_0, v0_2, a1_2);
        a1_3 = fma(ww1_0, v0_3, a1_3);
        a1_4 = fma(ww1_0, v0_4, a1_4);
        a1_5 = fma(ww1_0, v0_5, a1_5);
        a1_6 = fma(ww1_0, v0_6, a1_6);
        a1_7 = fma(ww1_0, v0_7, a1_7);
        a1_8 = fma(ww1_0, v0_8, a1_8);
        a1_9 = fma(ww1_0, v0_9, a1_9);
        let ww2_0 = vec4<f32>(w2_0);
        a2_0 = fma(ww2_0, v0_0, a2_0);
        a2_1 = fma(ww2_0, v0_1, a2_1);
        a2_2 = fma(ww2_0, v0_2, a2_2);
        a2_3 = fma(ww2_0, v0_3, a2_3);
        a2_4 = fma(ww2_0, v0_4, a2_4);
        a2_5 = fma(ww2_0, v0_5, a2_5);
        a2_6 = fma(ww2_0, v0_6, a2_6);
        a2_7 = fma(ww2_0, v0_7, a2_7);
        a2_8 = fma(ww2_0, v0_8, a2_8);
        a2_9 = fma(ww2_0, v0_9, a2_9);
        let ww3_0 = vec4<f32>(w3_0);
        a3_0 = fma(ww3_0, v0_0, a3_0);
        a3_1 = fma(ww3_0, v0_1, a3_1);
        a3_2 = fma(ww3_0, v0_2, a3_2);
        a3_3 = fma(ww3_0, v0_3, a3_3);
        a3_4 = fma(ww3_0, v0_4, a3_4);
        a3_5 = fma(ww3_0, v0_5, a3_5);
        a3_6 = fma(ww3_0, v0_6, a3_6);
        a3_7 = fma(ww3_0, v0_7, a3_7);
        a3_8 = fma(ww3_0, v0_8, a3_8);
        a3_9 = fma(ww3_0, v0_9, a3_9);
        let v1_0 = subgroupBroadcast(vl0, 1u);
        let v1_1 = subgroupBroadcast(vl1, 1u);
        let v1_2 = subgroupBroadcast(vl2, 1u);
        let v1_3 = subgroupBroadcast(vl3, 1u);
        let v1_4 = subgroupBroadcast(vl4, 1u);
        let v1_5 = subgroupBroadcast(vl5, 1u);
        let v1_6 = subgroupBroadcast(vl6, 1u);
        let v1_7 = subgroupBroadcast(vl7, 1u);
        let v1_8 = subgroupBroadcast(vl8, 1u);
        let v1_9 = subgroupBroadcast(vl9, 1u);
        let ww0_1 = vec4<f32>(w0_1);
        a0_0 = fma(ww0_1, v1_0, a0_0);
        a0_1 = fma(ww0_1, v1_1, a0_1);
        a0_2 = fma(ww0_1, v1_2, a0_2);
        a0_3 = fma(ww0_1, v1_3, a0_3);
        a0_4 = fma(ww0_1, v1_4, a0_4);
        a0_5 = fma(ww0_1, v1_5, a0_5);
        a0_6 = fma(ww0_1, v1_6, a0_6);
        a0_7 = fma(ww0_1, v1_7, a0_7);
        a0_8 = fma(ww0_1, v1_8, a0_8);
        a0_9 = fma(ww0_1, v1_9, a0_9);
        let ww1_1 = vec4<f32>(w1_1);
        a1_0 = fma(ww1_1, v1_0, a1_0);
        a1_1 = fma(ww1_1, v1_1, a1_1);
        a1_2 = fma(ww1_1, v1_2, a1_2);
        a1_3 = fma(ww1_1, v1_3, a1_3);
        a1_4 = fma(ww1_1, v1_4, a1_4);
        a1_5 = fma(ww1_1, v1_5, a1_5);
        a1_6 = fma(ww1_1, v1_6, a1_6);
        a1_7 = fma(ww1_1, v1_7, a1_7);
        a1_8 = fma(ww1_1, v1_8, a1_8);
        a1_9 = fma(ww1_1, v1_9, a1_9);
        let ww2_1 = vec4<f32>(w2_1);
        a2_0 = fma(ww2_1, v1_0, a2_0);
        a2_1 = fma(ww2_1, v1_1, a2_1);
        a2_2 = fma(ww2_1, v1_2, a2_2);
        a2_3 = fma(ww2_1, v1_3, a2_3);
        a2_4 = fma(ww2_1, v1_4, a2_4);
        a2_5 = fma(ww2_1, v1_5, a2_5);
        a2_6 = fma(ww2_1, v1_6, a2_6);
        a2_7 = fma(ww2_1, v1_7, a2_7);
        a2_8 = fma(ww2_1, v1_8, a2_8);
        a2_9 = fma(ww2_1, v1_9, a2_9);
        let ww3_1 = vec4<f32>(w3_1);
        a3_0 = fma(ww3_1, v1_0, a3_0);
        a3_1 = fma(ww3_1, v1_1, a3_1);
        a3_2 = fma(ww3_1, v1_2, a3_2);
        a3_3 = fma(ww3_1, v1_3, a3_3);
        a3_4 = fma(ww3_1, v1_4, a3_4);
        a3_5 = fma(ww3_1, v1_5, a3_5);
        a3_6 = fma(ww3_1, v1_6, a3_6);
        a3_7 = fma(ww3_1, v1_7, a3_7);
        a3_8 = fma(ww3_1, v1_8, a3_8);
        a3_9 = fma(ww3_1, v1_9, a3_9);
        let v2_0 = subgroupBroadcast(vl0, 2u);
        let v2_1 = subgroupBroadcast(vl1, 2u);
        let v2_2 = subgroupBroadcast(vl2, 2u);
        let v2_3 = subgroupBroadcast(vl3, 2u);
        let v2_4 = subgroupBroadcast(vl4, 2u);
        let v2_5 = subgroupBroadcast(vl5, 2u);
        let v2_6 = subgroupBroadcast(vl6, 2u);
        let v2_7 = subgroupBroadcast(vl7, 2u);
        let v2_8 = subgroupBroadcast(vl8, 2u);
        let v2_9 = subgroupBroadcast(vl9, 2u);
        let ww0_2 = vec4<f32>(w0_2);
        a0_0 = fma(ww0_2, v2_0, a0_0);
        a0_1 = fma(ww0_2, v2_1, a0_1);
        a0_2 = fma(ww0_2, v2_2, a0_2);
        a0_3 = fma(ww0_2, v2_3, a0_3);
        a0_4 = fma(ww0_2, v2_4, a0_4);
        a0_5 = fma(ww0_2, v2_5, a0_5);
        a0_6 = fma(ww0_2, v2_6, a0_6);
        a0_7 = fma(ww0_2, v2_7, a0_7);
        a0_8 = fma(ww0_2, v2_8, a0_8);
        a0_9 = fma(ww0_2, v2_9, a0_9);
        let ww1_2 = vec4<f32>(w1_2);
        a1_0 = fma(ww1_2, v2_0, a1_0);
        a1_1 = fma(ww1_2, v2_1, a1_1);
        a1_2 = fma(ww1_2, v2_2, a1_2);
        a1_3 = fma(ww1_2, v2_3, a1_3);
        a1_4 = fma(ww1_2, v2_4, a1_4);
        a1_5 = fma(ww1_2, v2_5, a1_5);
        a1_6 = fma(ww1_2, v2_6, a1_6);
        a1_7 = fma(ww1_2, v2_7, a1_7);
        a1_8 = fma(ww1_2, v2_8, a1_8);
        a1_9 = fma(ww1_2, v2_9, a1_9);
        let ww2_2 = vec4<f32>(w2_2);
        a2_0 = fma(ww2_2, v2_0, a2_0);
        a2_1 = fma(ww2_2, v2_1, a2_1);
        a2_2 = fma(ww2_2, v2_2, a2_2);
        a2_3 = fma(ww2_2, v2_3, a2_3);
        a2_4 = fma(ww2_2, v2_4, a2_4);
        a2_5 = fma(ww2_2, v2_5, a2_5);
        a2_6 = fma(ww2_2, v2_6, a2_6);
        a2_7 = fma(ww2_2, v2_7, a2_7);
        a2_8 = fma(ww2_2, v2_8, a2_8);
        a2_9 = fma(ww2_2, v2_9, a2_9);
        let ww3_2 = vec4<f32>(w3_2);
        a3_0 = fma(ww3_2, v2_0, a3_0);
        a3_1 = fma(ww3_2, v2_1, a3_1);
        a3_2 = fma(ww3_2, v2_2, a3_2);
        a3_3 = fma(ww3_2, v2_3, a3_3);
        a3_4 = fma(ww3_2, v2_4, a3_4);
        a3_5 = fma(ww3_2, v2_5, a3_5);
        a3_6 = fma(ww3_2, v2_6, a3_6);
        a3_7 = fma(ww3_2, v2_7, a3_7);
        a3_8 = fma(ww3_2, v2_8, a3_8);
        a3_9 = fma(ww3_2, v2_9, a3_9);
        let v3_0 = subgroupBroadcast(vl0, 3u);
        let v3_1 = subgroupBroadcast(vl1, 3u);
        let v3_2 = subgroupBroadcast(vl2, 3u);
        let v3_3 = subgroupBroadcast(vl3, 3u);
        let v3_4 = subgroupBroadcast(vl4, 3u);
        let v3_5 = subgroupBroadcast(vl5, 3u);
        let v3_6 = subgroupBroadcast(vl6, 3u);
        let v3_7 = subgroupBroadcast(vl7, 3u);
        let v3_8 = subgroupBroadcast(vl8, 3u);
        let v3_9 = subgroupBroadcast(vl9, 3u);
        let ww0_3 = vec4<f32>(w0_3);
        a0_0 = fma(ww0_3, v3_0, a0_0);
        a0_1 = fma(ww0_3, v3_1, a0_1);
        a0_2 = fma(ww0_3, v3_2, a0_2);
        a0_3 = fma(ww0_3, v3_3, a0_3);
        a0_4 = fma(ww0_3, v3_4, a0_4);
        a0_5 = fma(ww0_3, v3_5, a0_5);
        a0_6 = fma(ww0_3, v3_6, a0_6);
        a0_7 = fma(ww0_3, v3_7, a0_7);
        a0_8 = fma(ww0_3, v3_8, a0_8);
        a0_9 = fma(ww0_3, v3_9, a0_9);
        let ww1_3 = vec4<f32>(w1_3);
        a1_0 = fma(ww1_3, v3_0, a1_0);
        a1_1 = fma(ww1_3, v3_1, a1_1);
        a1_2 = fma(ww1_3, v3_2, a1_2);
        a1_3 = fma(ww1_3, v3_3, a1_3);
        a1_4 = fma(ww1_3, v3_4, a1_4);
        a1_5 = fma(ww1_3, v3_5, a1_5);
        a1_6 = fma(ww1_3, v3_6, a1_6);
        a1_7 = fma(ww1_3, v3_7, a1_7);
        a1_8 = fma(ww1_3, v3_8, a1_8);
        a1_9 = fma(ww1_3, v3_9, a1_9);
        let ww2_3 = vec4<f32>(w2_3);
        a2_0 = fma(ww2_3, v3_0, a2_0);
        a2_1 = fma(ww2_3, v3_1, a2_1);
        a2_2 = fma(ww2_3, v3_2, a2_2);
        a2_3 = fma(ww2_3, v3_3, a2_3);
        a2_4 = fma(ww2_3, v3_4, a2_4);
        a2_5 = fma(ww2_3, v3_5, a2_5);
        a2_6 = fma(ww2_3, v3_6, a2_6);
        a2_7 = fma(ww2_3, v3_7, a2_7);
        a2_8 = fma(ww2_3, v3_8, a2_8);
        a2_9 = fma(ww2_3, v3_9, a2_9);
        let ww3_3 = vec4<f32>(w3_3);
        a3_0 = fma(ww3_3, v3_0, a3_0);
        a3_1 = fma(ww3_3, v3_1, a3_1);
        a3_2 = fma(ww3_3, v3_2, a3_2);
        a3_3 = fma(ww3_3, v3_3, a3_3);
        a3_4 = fma(ww3_3, v3_4, a3_4);
        a3_5 = fma(ww3_3, v3_5, a3_5);
        a3_6 = fma(ww3_3, v3_6, a3_6);
        a3_7 = fma(ww3_3, v3_7, a3_7);
        a3_8 = fma(ww3_3, v3_8, a3_8);
        a3_9 = fma(ww3_3, v3_9, a3_9);
        let v4_0 = subgroupBroadcast(vl0, 4u);
        let v4_1 = subgroupBroadcast(vl1, 4u);
        let v4_2 = subgroupBroadcast(vl2, 4u);
        let v4_3 = subgroupBroadcast(vl3, 4u);
        let v4_4 = subgroupBroadcast(vl4, 4u);
        let v4_5 = subgroupBroadcast(vl5, 4u);
        let v4_6 = subgroupBroadcast(vl6, 4u);
        let v4_7 = subgroupBroadcast(vl7, 4u);
        let v4_8 = subgroupBroadcast(vl8, 4u);
        let v4_9 = subgroupBroadcast(vl9, 4u);
        let ww0_4 = vec4<f32>(w0_4);
        a0_0 = fma(ww0_4, v4_0, a0_0);
        a0_1 = fma(ww0_4, v4_1, a0_1);
        a0_2 = fma(ww0_4, v4_2, a0_2);
        a0_3 = fma(ww0_4, v4_3, a0_3);
        a0_4 = fma(ww0_4, v4_4, a0_4);
        a0_5 = fma(ww0_4, v4_5, a0_5);
        a0_6 = fma(ww0_4, v4_6, a0_6);
        a0_7 = fma(ww0_4, v4_7, a0_7);
        a0_8 = fma(ww0_4, v4_8, a0_8);
        a0_9 = fma(ww0_4, v4_9, a0_9);
        let ww1_4 = vec4<f32>(w1_4);
        a1_0 = fma(ww1_4, v4_0, a1_0);
        a1_1 = fma(ww1_4, v4_1, a1_1);
        a1_2 = fma(ww1_4, v4_2, a1_2);
        a1_3 = fma(ww1_4, v4_3, a1_3);
        a1_4 = fma(ww1_4, v4_4, a1_4);
        a1_5 = fma(ww1_4, v4_5, a1_5);
        a1_6 = fma(ww1_4, v4_6, a1_6);
        a1_7 = fma(ww1_4, v4_7, a1_7);
        a1_8 = fma(ww1_4, v4_8, a1_8);
        a1_9 = fma(ww1_4, v4_9, a1_9);
        let ww2_4 = vec4<f32>(w2_4);
        a2_0 = fma(ww2_4, v4_0, a2_0);
        a2_1 = fma(ww2_4, v4_1, a2_1);
        a2_2 = fma(ww2_4, v4_2, a2_2);
        a2_3 = fma(ww2_4, v4_3, a2_3);
        a2_4 = fma(ww2_4, v4_4, a2_4);
        a2_5 = fma(ww2_4, v4_5, a2_5);
        a2_6 = fma(ww2_4, v4_6, a2_6);
        a2_7 = fma(ww2_4, v4_7, a2_7);
        a2_8 = fma(ww2_4, v4_8, a2_8);
        a2_9 = fma(ww2_4, v4_9, a2_9);
        let ww3_4 = vec4<f32>(w3_4);
        a3_0 = fma(ww3_4, v4_0, a3_0);
        a3_1 = fma(ww3_4, v4_1, a3_1);
        a3_2 = fma(ww3_4, v4_2, a3_2);
        a3_3 = fma(ww3_4, v4_3, a3_3);
        a3_4 = fma(ww3_4, v4_4, a3_4);
        a3_5 = fma(ww3_4, v4_5, a3_5);
        a3_6 = fma(ww3_4, v4_6, a3_6);
        a3_7 = fma(ww3_4, v4_7, a3_7);
        a3_8 = fma(ww3_4, v4_8, a3_8);
        a3_9 = fma(ww3_4, v4_9, a3_9);
        let v5_0 = subgroupBroadcast(vl0, 5u);
        let v5_1 = subgroupBroadcast(vl1, 5u);
        let v5_2 = subgroupBroadcast(vl2, 5u);
        let v5_3 = subgroupBroadcast(vl3, 5u);
        let v5_4 = subgroupBroadcast(vl4, 5u);
        let v5_5 = subgroupBroadcast(vl5, 5u);
        let v5_6 = subgroupBroadcast(vl6, 5u);
        let v5_7 = subgroupBroadcast(vl7, 5u);
        let v5_8 = subgroupBroadcast(vl8, 5u);
        let v5_9 = subgroupBroadcast(vl9, 5u);
        let ww0_5 = vec4<f32>(w0_5);
        a0_0 = fma(ww0_5, v5_0, a0_0);
        a0_1 = fma(ww0_5, v5_1, a0_1);
        a0_2 = fma(ww0_5, v5_2, a0_2);
        a0_3 = fma(ww0_5, v5_3, a0_3);
        a0_4 = fma(ww0_5, v5_4, a0_4);
        a0_5 = fma(ww0_5, v5_5, a0_5);
        a0_6 = fma(ww0_5, v5_6, a0_6);
        a0_7 = fma(ww0_5, v5_7, a0_7);
        a0_8 = fma(ww0_5, v5_8, a0_8);
        a0_9 = fma(ww0_5, v5_9, a0_9);
        let ww1_5 = vec4<f32>(w1_5);
        a1_0 = fma(ww1_5, v5_0, a1_0);
        a1_1 = fma(ww1_5, v5_1, a1_1);
        a1_2 = fma(ww1_5, v5_2, a1_2);
        a1_3 = fma(ww1_5, v5_3, a1_3);
        a1_4 = fma(ww1_5, v5_4, a1_4);
        a1_5 = fma(ww1_5, v5_5, a1_5);
        a1_6 = fma(ww1_5, v5_6, a1_6);
        a1_7 = fma(ww1_5, v5_7, a1_7);
        a1_8 = fma(ww1_5, v5_8, a1_8);
        a1_9 = fma(ww1_5, v5_9, a1_9);
        let ww2_5 = vec4<f32>(w2_5);
        a2_0 = fma(ww2_5, v5_0, a2_0);
        a2_1 = fma(ww2_5, v5_1, a2_1);
        a2_2 = fma(ww2_5, v5_2, a2_2);
        a2_3 = fma(ww2_5, v5_3, a2_3);
        a2_4 = fma(ww2_5, v5_4, a2_4);
        a2_5 = fma(ww2_5, v5_5, a2_5);
        a2_6 = fma(ww2_5, v5_6, a2_6);
        a2_7 = fma(ww2_5, v5_7, a2_7);
        a2_8 = fma(ww2_5, v5_8, a2_8);
        a2_9 = fma(ww2_5, v5_9, a2_9);
        let ww3_5 = vec4<f32>(w3_5);
        a3_0 = fma(ww3_5, v5_0, a3_0);
        a3_1 = fma(ww3_5, v5_1, a3_1);
        a3_2 = fma(ww3_5, v5_2, a3_2);
        a3_3 = fma(ww3_5, v5_3, a3_3);
        a3_4 = fma(ww3_5, v5_4, a3_4);
        a3_5 = fma(ww3_5, v5_5, a3_5);
        a3_6 = fma(ww3_5, v5_6, a3_6);
        a3_7 = fma(ww3_5, v5_7, a3_7);
        a3_8 = fma(ww3_5, v5_8, a3_8);
        a3_9 = fma(ww3_5, v5_9, a3_9);
        let v6_0 = subgroupBroadcast(vl0, 6u);
        let v6_1 = subgroupBroadcast(vl1, 6u);
        let v6_2 = subgroupBroadcast(vl2, 6u);
        let v6_3 = subgroupBroadcast(vl3, 6u);
        let v6_4 = subgroupBroadcast(vl4, 6u);
        let v6_5 = subgroupBroadcast(vl5, 6u);
        let v6_6 = subgroupBroadcast(vl6, 6u);
        let v6_7 = subgroupBroadcast(vl7, 6u);
        let v6_8 = subgroupBroadcast(vl8, 6u);
        let v6_9 = subgroupBroadcast(vl9, 6u);
        let ww0_6 = vec4<f32>(w0_6);
        a0_0 = fma(ww0_6, v6_0, a0_0);
        a0_1 = fma(ww0_6, v6_1, a0_1);
        a0_2 = fma(ww0_6, v6_2, a0_2);
        a0_3 = fma(ww0_6, v6_3, a0_3);
        a0_4 = fma(ww0_6, v6_4, a0_4);
        a0_5 = fma(ww0_6, v6_5, a0_5);
        a0_6 = fma(ww0_6, v6_6, a0_6);
        a0_7 = fma(ww0_6, v6_7, a0_7);
        a0_8 = fma(ww0_6, v6_8, a0_8);
        a0_9 = fma(ww0_6, v6_9, a0_9);
        let ww1_6 = vec4<f32>(w1_6);
        a1_0 = fma(ww1_6, v6_0, a1_0);
        a1_1 = fma(ww1_6, v6_1, a1_1);
        a1_2 = fma(ww1_6, v6_2, a1_2);
        a1_3 = fma(ww1_6, v6_3, a1_3);
        a1_4 = fma(ww1_6, v6_4, a1_4);
        a1_5 = fma(ww1_6, v6_5, a1_5);
        a1_6 = fma(ww1_6, v6_6, a1_6);
        a1_7 = fma(ww1_6, v6_7, a1_7);
        a1_8 = fma(ww1_6, v6_8, a1_8);
        a1_9 = fma(ww1_6, v6_9, a1_9);
        let ww2_6 = vec4<f32>(w2_6);
        a2_0 = fma(ww2_6, v6_0, a2_0);
        a2_1 = fma(ww2_6, v6_1, a2_1);
        a2_2 = fma(ww2_6, v6_2, a2_2);
        a2_3 = fma(ww2_6, v6_3, a2_3);
        a2_4 = fma(ww2_6, v6_4, a2_4);
        a2_5 = fma(ww2_6, v6_5, a2_5);
        a2_6 = fma(ww2_6, v6_6, a2_6);
        a2_7 = fma(ww2_6, v6_7, a2_7);
        a2_8 = fma(ww2_6, v6_8, a2_8);
        a2_9 = fma(ww2_6, v6_9, a2_9);
        let ww3_6 = vec4<f32>(w3_6);
        a3_0 = fma(ww3_6, v6_0, a3_0);
        a3_1 = fma(ww3_6, v6_1, a3_1);
        a3_2 = fma(ww3_6, v6_2, a3_2);
        a3_3 = fma(ww3_6, v6_3, a3_3);
        a3_4 = fma(ww3_6, v6_4, a3_4);
        a3_5 = fma(ww3_6, v6_5, a3_5);
        a3_6 = fma(ww3_6, v6_6, a3_6);
        a3_7 = fma(ww3_6, v6_7, a3_7);
        a3_8 = fma(ww3_6, v6_8, a3_8);
        a3_9 = fma(ww3_6, v6_9, a3_9);
        let v7_0 = subgroupBroadcast(vl0, 7u);
        let v7_1 = subgroupBroadcast(vl1, 7u);
        let v7_2 = subgroupBroadcast(vl2, 7u);
        let v7_3 = subgroupBroadcast(vl3, 7u);
        let v7_4 = subgroupBroadcast(vl4, 7u);
        let v7_5 = subgroupBroadcast(vl5, 7u);
        let v7_6 = subgroupBroadcast(vl6, 7u);
        let v7_7 = subgroupBroadcast(vl7, 7u);
        let v7_8 = subgroupBroadcast(vl8, 7u);
        let v7_9 = subgroupBroadcast(vl9, 7u);
        let ww0_7 = vec4<f32>(w0_7);
        a0_0 = fma(ww0_7, v7_0, a0_0);
        a0_1 = fma(ww0_7, v7_1, a0_1);
        a0_2 = fma(ww0_7, v7_2, a0_2);
        a0_3 = fma(ww0_7, v7_3, a0_3);
        a0_4 = fma(ww0_7, v7_4, a0_4);
        a0_5 = fma(ww0_7, v7_5, a0_5);
        a0_6 = fma(ww0_7, v7_6, a0_6);
        a0_7 = fma(ww0_7, v7_7, a0_7);
        a0_8 = fma(ww0_7, v7_8, a0_8);
        a0_9 = fma(ww0_7, v7_9, a0_9);
        let ww1_7 = vec4<f32>(w1_7);
        a1_0 = fma(ww1_7, v7_0, a1_0);
        a1_1 = fma(ww1_7, v7_1, a1_1);
        a1_2 = fma(ww1_7, v7_2, a1_2);
        a1_3 = fma(ww1_7, v7_3, a1_3);
        a1_4 = fma(ww1_7, v7_4, a1_4);
        a1_5 = fma(ww1_7, v7_5, a1_5);
        a1_6 = fma(ww1_7, v7_6, a1_6);
        a1_7 = fma(ww1_7, v7_7, a1_7);
        a1_8 = fma(ww1_7, v7_8, a1_8);
        a1_9 = fma(ww1_7, v7_9, a1_9);
        let ww2_7 = vec4<f32>(w2_7);
        a2_0 = fma(ww2_7, v7_0, a2_0);
        a2_1 = fma(ww2_7, v7_1, a2_1);
        a2_2 = fma(ww2_7, v7_2, a2_2);
        a2_3 = fma(ww2_7, v7_3, a2_3);
        a2_4 = fma(ww2_7, v7_4, a2_4);
        a2_5 = fma(ww2_7, v7_5, a2_5);
        a2_6 = fma(ww2_7, v7_6, a2_6);
        a2_7 = fma(ww2_7, v7_7, a2_7);
        a2_8 = fma(ww2_7, v7_8, a2_8);
        a2_9 = fma(ww2_7, v7_9, a2_9);
        let ww3_7 = vec4<f32>(w3_7);
        a3_0 = fma(ww3_7, v7_0, a3_0);
        a3_1 = fma(ww3_7, v7_1, a3_1);
        a3_2 = fma(ww3_7, v7_2, a3_2);
        a3_3 = fma(ww3_7, v7_3, a3_3);
        a3_4 = fma(ww3_7, v7_4, a3_4);
        a3_5 = fma(ww3_7, v7_5, a3_5);
        a3_6 = fma(ww3_7, v7_6, a3_6);
        a3_7 = fma(ww3_7, v7_7, a3_7);
        a3_8 = fma(ww3_7, v7_8, a3_8);
        a3_9 = fma(ww3_7, v7_9, a3_9);
    }
    if (lq0 < p.l) {
        let inv = 1.0 / sum0;
        o4[qb0 + 0u] = a0_0 * inv;
        o4[qb0 + 1u] = a0_1 * inv;
        o4[qb0 + 2u] = a0_2 * inv;
        o4[qb0 + 3u] = a0_3 * inv;
        o4[qb0 + 4u] = a0_4 * inv;
        o4[qb0 + 5u] = a0_5 * inv;
        o4[qb0 + 6u] = a0_6 * inv;
        o4[qb0 + 7u] = a0_7 * inv;
        o4[qb0 + 8u] = a0_8 * inv;
        o4[qb0 + 9u] = a0_9 * inv;
    }
    if (lq1 < p.l) {
        let inv = 1.0 / sum1;
        o4[qb1 + 0u] = a1_0 * inv;
        o4[qb1 + 1u] = a1_1 * inv;
        o4[qb1 + 2u] = a1_2 * inv;
        o4[qb1 + 3u] = a1_3 * inv;
        o4[qb1 + 4u] = a1_4 * inv;
        o4[qb1 + 5u] = a1_5 * inv;
        o4[qb1 + 6u] = a1_6 * inv;
        o4[qb1 + 7u] = a1_7 * inv;
        o4[qb1 + 8u] = a1_8 * inv;
        o4[qb1 + 9u] = a1_9 * inv;
    }
    if (lq2 < p.l) {
        let inv = 1.0 / sum2;
        o4[qb2 + 0u] = a2_0 * inv;
        o4[qb2 + 1u] = a2_1 * inv;
        o4[qb2 + 2u] = a2_2 * inv;
        o4[qb2 + 3u] = a2_3 * inv;
        o4[qb2 + 4u] = a2_4 * inv;
        o4[qb2 + 5u] = a2_5 * inv;
        o4[qb2 + 6u] = a2_6 * inv;
        o4[qb2 + 7u] = a2_7 * inv;
        o4[qb2 + 8u] = a2_8 * inv;
        o4[qb2 + 9u] = a2_9 * inv;
    }
    if (lq3 < p.l) {
        let inv = 1.0 / sum3;
        o4[qb3 + 0u] = a3_0 * inv;
        o4[qb3 + 1u] = a3_1 * inv;
        o4[qb3 + 2u] = a3_2 * inv;
        o4[qb3 + 3u] = a3_3 * inv;
        o4[qb3 + 4u] = a3_4 * inv;
        o4[qb3 + 5u] = a3_5 * inv;
        o4[qb3 + 6u] = a3_6 * inv;
        o4[qb3 + 7u] = a3_7 * inv;
        o4[qb3 + 8u] = a3_8 * inv;
        o4[qb3 + 9u] = a3_9 * inv;
    }
}

@compute @workgroup_size(8)
fn forward_sg_f16_10(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let lane = lid.x;
    let r0 = wid.x * 32u;
    let lq0 = r0 + 0u + lane;
    let lc0 = min(lq0, p.l - 1u);
    let qb0 = (bh * p.l + lc0) * 10u;
    let qq0_0 = unpack4(qh[qb0 + 0u]) * p.scale;
    var a0_0 = vec4<f32>(0.0);
    let qq0_1 = unpack4(qh[qb0 + 1u]) * p.scale;
    var a0_1 = vec4<f32>(0.0);
    let qq0_2 = unpack4(qh[qb0 + 2u]) * p.scale;
    var a0_2 = vec4<f32>(0.0);
    let qq0_3 = unpack4(qh[qb0 + 3u]) * p.scale;
    var a0_3 = vec4<f32>(0.0);
    let qq0_4 = unpack4(qh[qb0 + 4u]) * p.scale;
    var a0_4 = vec4<f32>(0.0);
    let qq0_5 = unpack4(qh[qb0 + 5u]) * p.scale;
    var a0_5 = vec4<f32>(0.0);
    let qq0_6 = unpack4(qh[qb0 + 6u]) * p.scale;
    var a0_6 = vec4<f32>(0.0);
    let qq0_7 = unpack4(qh[qb0 + 7u]) * p.scale;
    var a0_7 = vec4<f32>(0.0);
    let qq0_8 = unpack4(qh[qb0 + 8u]) * p.scale;
    var a0_8 = vec4<f32>(0.0);
    let qq0_9 = unpack4(qh[qb0 + 9u]) * p.scale;
    var a0_9 = vec4<f32>(0.0);
    var m0 = NEG_INF;
    var sum0 = 0.0;
    let lq1 = r0 + 8u + lane;
    let lc1 = min(lq1, p.l - 1u);
    let qb1 = (bh * p.l + lc1) * 10u;
    let qq1_0 = unpack4(qh[qb1 + 0u]) * p.scale;
    var a1_0 = vec4<f32>(0.0);
    let qq1_1 = unpack4(qh[qb1 + 1u]) * p.scale;
    var a1_1 = vec4<f32>(0.0);
    let qq1_2 = unpack4(qh[qb1 + 2u]) * p.scale;
    var a1_2 = vec4<f32>(0.0);
    let qq1_3 = unpack4(qh[qb1 + 3u]) * p.scale;
    var a1_3 = vec4<f32>(0.0);
    let qq1_4 = unpack4(qh[qb1 + 4u]) * p.scale;
    var a1_4 = vec4<f32>(0.0);
    let qq1_5 = unpack4(qh[qb1 + 5u]) * p.scale;
    var a1_5 = vec4<f32>(0.0);
    let qq1_6 = unpack4(qh[qb1 + 6u]) * p.scale;
    var a1_6 = vec4<f32>(0.0);
    let qq1_7 = unpack4(qh[qb1 + 7u]) * p.scale;
    var a1_7 = vec4<f32>(0.0);
    let qq1_8 = unpack4(qh[qb1 + 8u]) * p.scale;
    var a1_8 = vec4<f32>(0.0);
    let qq1_9 = unpack4(qh[qb1 + 9u]) * p.scale;
    var a1_9 = vec4<f32>(0.0);
    var m1 = NEG_INF;
    var sum1 = 0.0;
    let lq2 = r0 + 16u + lane;
    let lc2 = min(lq2, p.l - 1u);
    let qb2 = (bh * p.l + lc2) * 10u;
    let qq2_0 = unpack4(qh[qb2 + 0u]) * p.scale;
    var a2_0 = vec4<f32>(0.0);
    let qq2_1 = unpack4(qh[qb2 + 1u]) * p.scale;
    var a2_1 = vec4<f32>(0.0);
    let qq2_2 = unpack4(qh[qb2 + 2u]) * p.scale;
    var a2_2 = vec4<f32>(0.0);
    let qq2_3 = unpack4(qh[qb2 + 3u]) * p.scale;
    var a2_3 = vec4<f32>(0.0);
    let qq2_4 = unpack4(qh[qb2 + 4u]) * p.scale;
    var a2_4 = vec4<f32>(0.0);
    let qq2_5 = unpack4(qh[qb2 + 5u]) * p.scale;
    var a2_5 = vec4<f32>(0.0);
    let qq2_6 = unpack4(qh[qb2 + 6u]) * p.scale;
    var a2_6 = vec4<f32>(0.0);
    let qq2_7 = unpack4(qh[qb2 + 7u]) * p.scale;
    var a2_7 = vec4<f32>(0.0);
    let qq2_8 = unpack4(qh[qb2 + 8u]) * p.scale;
    var a2_8 = vec4<f32>(0.0);
    let qq2_9 = unpack4(qh[qb2 + 9u]) * p.scale;
    var a2_9 = vec4<f32>(0.0);
    var m2 = NEG_INF;
    var sum2 = 0.0;
    let lq3 = r0 + 24u + lane;
    let lc3 = min(lq3, p.l - 1u);
    let qb3 = (bh * p.l + lc3) * 10u;
    let qq3_0 = unpack4(qh[qb3 + 0u]) * p.scale;
    var a3_0 = vec4<f32>(0.0);
    let qq3_1 = unpack4(qh[qb3 + 1u]) * p.scale;
    var a3_1 = vec4<f32>(0.0);
    let qq3_2 = unpack4(qh[qb3 + 2u]) * p.scale;
    var a3_2 = vec4<f32>(0.0);
    let qq3_3 = unpack4(qh[qb3 + 3u]) * p.scale;
    var a3_3 = vec4<f32>(0.0);
    let qq3_4 = unpack4(qh[qb3 + 4u]) * p.scale;
    var a3_4 = vec4<f32>(0.0);
    let qq3_5 = unpack4(qh[qb3 + 5u]) * p.scale;
    var a3_5 = vec4<f32>(0.0);
    let qq3_6 = unpack4(qh[qb3 + 6u]) * p.scale;
    var a3_6 = vec4<f32>(0.0);
    let qq3_7 = unpack4(qh[qb3 + 7u]) * p.scale;
    var a3_7 = vec4<f32>(0.0);
    let qq3_8 = unpack4(qh[qb3 + 8u]) * p.scale;
    var a3_8 = vec4<f32>(0.0);
    let qq3_9 = unpack4(qh[qb3 + 9u]) * p.scale;
    var a3_9 = vec4<f32>(0.0);
    var m3 = NEG_INF;
    var sum3 = 0.0;
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, r0 + 32u); }
    var s0_0 = 0.0; var s0_1 = 0.0; var s0_2 = 0.0; var s0_3 = 0.0; var s0_4 = 0.0; var s0_5 = 0.0; var s0_6 = 0.0; var s0_7 = 0.0; var s1_0 = 0.0; var s1_1 = 0.0; var s1_2 = 0.0; var s1_3 = 0.0; var s1_4 = 0.0; var s1_5 = 0.0; var s1_6 = 0.0; var s1_7 = 0.0; var s2_0 = 0.0; var s2_1 = 0.0; var s2_2 = 0.0; var s2_3 = 0.0; var s2_4 = 0.0; var s2_5 = 0.0; var s2_6 = 0.0; var s2_7 = 0.0; var s3_0 = 0.0; var s3_1 = 0.0; var s3_2 = 0.0; var s3_3 = 0.0; var s3_4 = 0.0; var s3_5 = 0.0; var s3_6 = 0.0; var s3_7 = 0.0;
    for (var s0 = 0u; s0 < send; s0 += 8u) {
        let kb = (bh * p.s + min(s0 + lane, p.s - 1u)) * 10u;
        let kl0 = unpack4(kh[kb + 0u]);
        let vl0 = unpack4(vh[kb + 0u]);
        let kl1 = unpack4(kh[kb + 1u]);
        let vl1 = unpack4(vh[kb + 1u]);
        let kl2 = unpack4(kh[kb + 2u]);
        let vl2 = unpack4(vh[kb + 2u]);
        let kl3 = unpack4(kh[kb + 3u]);
        let vl3 = unpack4(vh[kb + 3u]);
        let kl4 = unpack4(kh[kb + 4u]);
        let vl4 = unpack4(vh[kb + 4u]);
        let kl5 = unpack4(kh[kb + 5u]);
        let vl5 = unpack4(vh[kb + 5u]);
        let kl6 = unpack4(kh[kb + 6u]);
        let vl6 = unpack4(vh[kb + 6u]);
        let kl7 = unpack4(kh[kb + 7u]);
        let vl7 = unpack4(vh[kb + 7u]);
        let kl8 = unpack4(kh[kb + 8u]);
        let vl8 = unpack4(vh[kb + 8u]);
        let kl9 = unpack4(kh[kb + 9u]);
        let vl9 = unpack4(vh[kb + 9u]);
        let k0_0 = subgroupBroadcast(kl0, 0u);
        let k0_1 = subgroupBroadcast(kl1, 0u);
        let k0_2 = subgroupBroadcast(kl2, 0u);
        let k0_3 = subgroupBroadcast(kl3, 0u);
        let k0_4 = subgroupBroadcast(kl4, 0u);
        let k0_5 = subgroupBroadcast(kl5, 0u);
        let k0_6 = subgroupBroadcast(kl6, 0u);
        let k0_7 = subgroupBroadcast(kl7, 0u);
        let k0_8 = subgroupBroadcast(kl8, 0u);
        let k0_9 = subgroupBroadcast(kl9, 0u);
        {
            var dv = qq0_0 * k0_0;
            dv = fma(qq0_1, k0_1, dv);
            dv = fma(qq0_2, k0_2, dv);
            dv = fma(qq0_3, k0_3, dv);
            dv = fma(qq0_4, k0_4, dv);
            dv = fma(qq0_5, k0_5, dv);
            dv = fma(qq0_6, k0_6, dv);
            dv = fma(qq0_7, k0_7, dv);
            dv = fma(qq0_8, k0_8, dv);
            dv = fma(qq0_9, k0_9, dv);
            s0_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc0)) { s0_0 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k0_0;
            dv = fma(qq1_1, k0_1, dv);
            dv = fma(qq1_2, k0_2, dv);
            dv = fma(qq1_3, k0_3, dv);
            dv = fma(qq1_4, k0_4, dv);
            dv = fma(qq1_5, k0_5, dv);
            dv = fma(qq1_6, k0_6, dv);
            dv = fma(qq1_7, k0_7, dv);
            dv = fma(qq1_8, k0_8, dv);
            dv = fma(qq1_9, k0_9, dv);
            s1_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc1)) { s1_0 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k0_0;
            dv = fma(qq2_1, k0_1, dv);
            dv = fma(qq2_2, k0_2, dv);
            dv = fma(qq2_3, k0_3, dv);
            dv = fma(qq2_4, k0_4, dv);
            dv = fma(qq2_5, k0_5, dv);
            dv = fma(qq2_6, k0_6, dv);
            dv = fma(qq2_7, k0_7, dv);
            dv = fma(qq2_8, k0_8, dv);
            dv = fma(qq2_9, k0_9, dv);
            s2_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc2)) { s2_0 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k0_0;
            dv = fma(qq3_1, k0_1, dv);
            dv = fma(qq3_2, k0_2, dv);
            dv = fma(qq3_3, k0_3, dv);
            dv = fma(qq3_4, k0_4, dv);
            dv = fma(qq3_5, k0_5, dv);
            dv = fma(qq3_6, k0_6, dv);
            dv = fma(qq3_7, k0_7, dv);
            dv = fma(qq3_8, k0_8, dv);
            dv = fma(qq3_9, k0_9, dv);
            s3_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc3)) { s3_0 = NEG_INF; }
        }
        let k1_0 = subgroupBroadcast(kl0, 1u);
        let k1_1 = subgroupBroadcast(kl1, 1u);
        let k1_2 = subgroupBroadcast(kl2, 1u);
        let k1_3 = subgroupBroadcast(kl3, 1u);
        let k1_4 = subgroupBroadcast(kl4, 1u);
        let k1_5 = subgroupBroadcast(kl5, 1u);
        let k1_6 = subgroupBroadcast(kl6, 1u);
        let k1_7 = subgroupBroadcast(kl7, 1u);
        let k1_8 = subgroupBroadcast(kl8, 1u);
        let k1_9 = subgroupBroadcast(kl9, 1u);
        {
            var dv = qq0_0 * k1_0;
            dv = fma(qq0_1, k1_1, dv);
            dv = fma(qq0_2, k1_2, dv);
            dv = fma(qq0_3, k1_3, dv);
            dv = fma(qq0_4, k1_4, dv);
            dv = fma(qq0_5, k1_5, dv);
            dv = fma(qq0_6, k1_6, dv);
            dv = fma(qq0_7, k1_7, dv);
            dv = fma(qq0_8, k1_8, dv);
            dv = fma(qq0_9, k1_9, dv);
            s0_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc0)) { s0_1 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k1_0;
            dv = fma(qq1_1, k1_1, dv);
            dv = fma(qq1_2, k1_2, dv);
            dv = fma(qq1_3, k1_3, dv);
            dv = fma(qq1_4, k1_4, dv);
            dv = fma(qq1_5, k1_5, dv);
            dv = fma(qq1_6, k1_6, dv);
            dv = fma(qq1_7, k1_7, dv);
            dv = fma(qq1_8, k1_8, dv);
            dv = fma(qq1_9, k1_9, dv);
            s1_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc1)) { s1_1 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k1_0;
            dv = fma(qq2_1, k1_1, dv);
            dv = fma(qq2_2, k1_2, dv);
            dv = fma(qq2_3, k1_3, dv);
            dv = fma(qq2_4, k1_4, dv);
            dv = fma(qq2_5, k1_5, dv);
            dv = fma(qq2_6, k1_6, dv);
            dv = fma(qq2_7, k1_7, dv);
            dv = fma(qq2_8, k1_8, dv);
            dv = fma(qq2_9, k1_9, dv);
            s2_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc2)) { s2_1 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k1_0;
            dv = fma(qq3_1, k1_1, dv);
            dv = fma(qq3_2, k1_2, dv);
            dv = fma(qq3_3, k1_3, dv);
            dv = fma(qq3_4, k1_4, dv);
            dv = fma(qq3_5, k1_5, dv);
            dv = fma(qq3_6, k1_6, dv);
            dv = fma(qq3_7, k1_7, dv);
            dv = fma(qq3_8, k1_8, dv);
            dv = fma(qq3_9, k1_9, dv);
            s3_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc3)) { s3_1 = NEG_INF; }
        }
        let k2_0 = subgroupBroadcast(kl0, 2u);
        let k2_1 = subgroupBroadcast(kl1, 2u);
        let k2_2 = subgroupBroadcast(kl2, 2u);
        let k2_3 = subgroupBroadcast(kl3, 2u);
        let k2_4 = subgroupBroadcast(kl4, 2u);
        let k2_5 = subgroupBroadcast(kl5, 2u);
        let k2_6 = subgroupBroadcast(kl6, 2u);
        let k2_7 = subgroupBroadcast(kl7, 2u);
        let k2_8 = subgroupBroadcast(kl8, 2u);
        let k2_9 = subgroupBroadcast(kl9, 2u);
        {
            var dv = qq0_0 * k2_0;
            dv = fma(qq0_1, k2_1, dv);
            dv = fma(qq0_2, k2_2, dv);
            dv = fma(qq0_3, k2_3, dv);
            dv = fma(qq0_4, k2_4, dv);
            dv = fma(qq0_5, k2_5, dv);
            dv = fma(qq0_6, k2_6, dv);
            dv = fma(qq0_7, k2_7, dv);
            dv = fma(qq0_8, k2_8, dv);
            dv = fma(qq0_9, k2_9, dv);
            s0_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc0)) { s0_2 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k2_0;
            dv = fma(qq1_1, k2_1, dv);
            dv = fma(qq1_2, k2_2, dv);
            dv = fma(qq1_3, k2_3, dv);
            dv = fma(qq1_4, k2_4, dv);
            dv = fma(qq1_5, k2_5, dv);
            dv = fma(qq1_6, k2_6, dv);
            dv = fma(qq1_7, k2_7, dv);
            dv = fma(qq1_8, k2_8, dv);
            dv = fma(qq1_9, k2_9, dv);
            s1_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc1)) { s1_2 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k2_0;
            dv = fma(qq2_1, k2_1, dv);
            dv = fma(qq2_2, k2_2, dv);
            dv = fma(qq2_3, k2_3, dv);
            dv = fma(qq2_4, k2_4, dv);
            dv = fma(qq2_5, k2_5, dv);
            dv = fma(qq2_6, k2_6, dv);
            dv = fma(qq2_7, k2_7, dv);
            dv = fma(qq2_8, k2_8, dv);
            dv = fma(qq2_9, k2_9, dv);
            s2_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc2)) { s2_2 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k2_0;
            dv = fma(qq3_1, k2_1, dv);
            dv = fma(qq3_2, k2_2, dv);
            dv = fma(qq3_3, k2_3, dv);
            dv = fma(qq3_4, k2_4, dv);
            dv = fma(qq3_5, k2_5, dv);
            dv = fma(qq3_6, k2_6, dv);
            dv = fma(qq3_7, k2_7, dv);
            dv = fma(qq3_8, k2_8, dv);
            dv = fma(qq3_9, k2_9, dv);
            s3_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc3)) { s3_2 = NEG_INF; }
        }
        let k3_0 = subgroupBroadcast(kl0, 3u);
        let k3_1 = subgroupBroadcast(kl1, 3u);
        let k3_2 = subgroupBroadcast(kl2, 3u);
        let k3_3 = subgroupBroadcast(kl3, 3u);
        let k3_4 = subgroupBroadcast(kl4, 3u);
        let k3_5 = subgroupBroadcast(kl5, 3u);
        let k3_6 = subgroupBroadcast(kl6, 3u);
        let k3_7 = subgroupBroadcast(kl7, 3u);
        let k3_8 = subgroupBroadcast(kl8, 3u);
        let k3_9 = subgroupBroadcast(kl9, 3u);
        {
            var dv = qq0_0 * k3_0;
            dv = fma(qq0_1, k3_1, dv);
            dv = fma(qq0_2, k3_2, dv);
            dv = fma(qq0_3, k3_3, dv);
            dv = fma(qq0_4, k3_4, dv);
            dv = fma(qq0_5, k3_5, dv);
            dv = fma(qq0_6, k3_6, dv);
            dv = fma(qq0_7, k3_7, dv);
            dv = fma(qq0_8, k3_8, dv);
            dv = fma(qq0_9, k3_9, dv);
            s0_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc0)) { s0_3 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k3_0;
            dv = fma(qq1_1, k3_1, dv);
            dv = fma(qq1_2, k3_2, dv);
            dv = fma(qq1_3, k3_3, dv);
            dv = fma(qq1_4, k3_4, dv);
            dv = fma(qq1_5, k3_5, dv);
            dv = fma(qq1_6, k3_6, dv);
            dv = fma(qq1_7, k3_7, dv);
            dv = fma(qq1_8, k3_8, dv);
            dv = fma(qq1_9, k3_9, dv);
            s1_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc1)) { s1_3 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k3_0;
            dv = fma(qq2_1, k3_1, dv);
            dv = fma(qq2_2, k3_2, dv);
            dv = fma(qq2_3, k3_3, dv);
            dv = fma(qq2_4, k3_4, dv);
            dv = fma(qq2_5, k3_5, dv);
            dv = fma(qq2_6, k3_6, dv);
            dv = fma(qq2_7, k3_7, dv);
            dv = fma(qq2_8, k3_8, dv);
            dv = fma(qq2_9, k3_9, dv);
            s2_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc2)) { s2_3 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k3_0;
            dv = fma(qq3_1, k3_1, dv);
            dv = fma(qq3_2, k3_2, dv);
            dv = fma(qq3_3, k3_3, dv);
            dv = fma(qq3_4, k3_4, dv);
            dv = fma(qq3_5, k3_5, dv);
            dv = fma(qq3_6, k3_6, dv);
            dv = fma(qq3_7, k3_7, dv);
            dv = fma(qq3_8, k3_8, dv);
            dv = fma(qq3_9, k3_9, dv);
            s3_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc3)) { s3_3 = NEG_INF; }
        }
        let k4_0 = subgroupBroadcast(kl0, 4u);
        let k4_1 = subgroupBroadcast(kl1, 4u);
        let k4_2 = subgroupBroadcast(kl2, 4u);
        let k4_3 = subgroupBroadcast(kl3, 4u);
        let k4_4 = subgroupBroadcast(kl4, 4u);
        let k4_5 = subgroupBroadcast(kl5, 4u);
        let k4_6 = subgroupBroadcast(kl6, 4u);
        let k4_7 = subgroupBroadcast(kl7, 4u);
        let k4_8 = subgroupBroadcast(kl8, 4u);
        let k4_9 = subgroupBroadcast(kl9, 4u);
        {
            var dv = qq0_0 * k4_0;
            dv = fma(qq0_1, k4_1, dv);
            dv = fma(qq0_2, k4_2, dv);
            dv = fma(qq0_3, k4_3, dv);
            dv = fma(qq0_4, k4_4, dv);
            dv = fma(qq0_5, k4_5, dv);
            dv = fma(qq0_6, k4_6, dv);
            dv = fma(qq0_7, k4_7, dv);
            dv = fma(qq0_8, k4_8, dv);
            dv = fma(qq0_9, k4_9, dv);
            s0_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc0)) { s0_4 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k4_0;
            dv = fma(qq1_1, k4_1, dv);
            dv = fma(qq1_2, k4_2, dv);
            dv = fma(qq1_3, k4_3, dv);
            dv = fma(qq1_4, k4_4, dv);
            dv = fma(qq1_5, k4_5, dv);
            dv = fma(qq1_6, k4_6, dv);
            dv = fma(qq1_7, k4_7, dv);
            dv = fma(qq1_8, k4_8, dv);
            dv = fma(qq1_9, k4_9, dv);
            s1_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc1)) { s1_4 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k4_0;
            dv = fma(qq2_1, k4_1, dv);
            dv = fma(qq2_2, k4_2, dv);
            dv = fma(qq2_3, k4_3, dv);
            dv = fma(qq2_4, k4_4, dv);
            dv = fma(qq2_5, k4_5, dv);
            dv = fma(qq2_6, k4_6, dv);
            dv = fma(qq2_7, k4_7, dv);
            dv = fma(qq2_8, k4_8, dv);
            dv = fma(qq2_9, k4_9, dv);
            s2_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc2)) { s2_4 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k4_0;
            dv = fma(qq3_1, k4_1, dv);
            dv = fma(qq3_2, k4_2, dv);
            dv = fma(qq3_3, k4_3, dv);
            dv = fma(qq3_4, k4_4, dv);
            dv = fma(qq3_5, k4_5, dv);
            dv = fma(qq3_6, k4_6, dv);
            dv = fma(qq3_7, k4_7, dv);
            dv = fma(qq3_8, k4_8, dv);
            dv = fma(qq3_9, k4_9, dv);
            s3_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc3)) { s3_4 = NEG_INF; }
        }
        let k5_0 = subgroupBroadcast(kl0, 5u);
        let k5_1 = subgroupBroadcast(kl1, 5u);
        let k5_2 = subgroupBroadcast(kl2, 5u);
        let k5_3 = subgroupBroadcast(kl3, 5u);
        let k5_4 = subgroupBroadcast(kl4, 5u);
        let k5_5 = subgroupBroadcast(kl5, 5u);
        let k5_6 = subgroupBroadcast(kl6, 5u);
        let k5_7 = subgroupBroadcast(kl7, 5u);
        let k5_8 = subgroupBroadcast(kl8, 5u);
        let k5_9 = subgroupBroadcast(kl9, 5u);
        {
            var dv = qq0_0 * k5_0;
            dv = fma(qq0_1, k5_1, dv);
            dv = fma(qq0_2, k5_2, dv);
            dv = fma(qq0_3, k5_3, dv);
            dv = fma(qq0_4, k5_4, dv);
            dv = fma(qq0_5, k5_5, dv);
            dv = fma(qq0_6, k5_6, dv);
            dv = fma(qq0_7, k5_7, dv);
            dv = fma(qq0_8, k5_8, dv);
            dv = fma(qq0_9, k5_9, dv);
            s0_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc0)) { s0_5 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k5_0;
            dv = fma(qq1_1, k5_1, dv);
            dv = fma(qq1_2, k5_2, dv);
            dv = fma(qq1_3, k5_3, dv);
            dv = fma(qq1_4, k5_4, dv);
            dv = fma(qq1_5, k5_5, dv);
            dv = fma(qq1_6, k5_6, dv);
            dv = fma(qq1_7, k5_7, dv);
            dv = fma(qq1_8, k5_8, dv);
            dv = fma(qq1_9, k5_9, dv);
            s1_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc1)) { s1_5 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k5_0;
            dv = fma(qq2_1, k5_1, dv);
            dv = fma(qq2_2, k5_2, dv);
            dv = fma(qq2_3, k5_3, dv);
            dv = fma(qq2_4, k5_4, dv);
            dv = fma(qq2_5, k5_5, dv);
            dv = fma(qq2_6, k5_6, dv);
            dv = fma(qq2_7, k5_7, dv);
            dv = fma(qq2_8, k5_8, dv);
            dv = fma(qq2_9, k5_9, dv);
            s2_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc2)) { s2_5 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k5_0;
            dv = fma(qq3_1, k5_1, dv);
            dv = fma(qq3_2, k5_2, dv);
            dv = fma(qq3_3, k5_3, dv);
            dv = fma(qq3_4, k5_4, dv);
            dv = fma(qq3_5, k5_5, dv);
            dv = fma(qq3_6, k5_6, dv);
            dv = fma(qq3_7, k5_7, dv);
            dv = fma(qq3_8, k5_8, dv);
            dv = fma(qq3_9, k5_9, dv);
            s3_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc3)) { s3_5 = NEG_INF; }
        }
        let k6_0 = subgroupBroadcast(kl0, 6u);
        let k6_1 = subgroupBroadcast(kl1, 6u);
        let k6_2 = subgroupBroadcast(kl2, 6u);
        let k6_3 = subgroupBroadcast(kl3, 6u);
        let k6_4 = subgroupBroadcast(kl4, 6u);
        let k6_5 = subgroupBroadcast(kl5, 6u);
        let k6_6 = subgroupBroadcast(kl6, 6u);
        let k6_7 = subgroupBroadcast(kl7, 6u);
        let k6_8 = subgroupBroadcast(kl8, 6u);
        let k6_9 = subgroupBroadcast(kl9, 6u);
        {
            var dv = qq0_0 * k6_0;
            dv = fma(qq0_1, k6_1, dv);
            dv = fma(qq0_2, k6_2, dv);
            dv = fma(qq0_3, k6_3, dv);
            dv = fma(qq0_4, k6_4, dv);
            dv = fma(qq0_5, k6_5, dv);
            dv = fma(qq0_6, k6_6, dv);
            dv = fma(qq0_7, k6_7, dv);
            dv = fma(qq0_8, k6_8, dv);
            dv = fma(qq0_9, k6_9, dv);
            s0_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc0)) { s0_6 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k6_0;
            dv = fma(qq1_1, k6_1, dv);
            dv = fma(qq1_2, k6_2, dv);
            dv = fma(qq1_3, k6_3, dv);
            dv = fma(qq1_4, k6_4, dv);
            dv = fma(qq1_5, k6_5, dv);
            dv = fma(qq1_6, k6_6, dv);
            dv = fma(qq1_7, k6_7, dv);
            dv = fma(qq1_8, k6_8, dv);
            dv = fma(qq1_9, k6_9, dv);
            s1_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc1)) { s1_6 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k6_0;
            dv = fma(qq2_1, k6_1, dv);
            dv = fma(qq2_2, k6_2, dv);
            dv = fma(qq2_3, k6_3, dv);
            dv = fma(qq2_4, k6_4, dv);
            dv = fma(qq2_5, k6_5, dv);
            dv = fma(qq2_6, k6_6, dv);
            dv = fma(qq2_7, k6_7, dv);
            dv = fma(qq2_8, k6_8, dv);
            dv = fma(qq2_9, k6_9, dv);
            s2_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc2)) { s2_6 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k6_0;
            dv = fma(qq3_1, k6_1, dv);
            dv = fma(qq3_2, k6_2, dv);
            dv = fma(qq3_3, k6_3, dv);
            dv = fma(qq3_4, k6_4, dv);
            dv = fma(qq3_5, k6_5, dv);
            dv = fma(qq3_6, k6_6, dv);
            dv = fma(qq3_7, k6_7, dv);
            dv = fma(qq3_8, k6_8, dv);
            dv = fma(qq3_9, k6_9, dv);
            s3_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc3)) { s3_6 = NEG_INF; }
        }
        let k7_0 = subgroupBroadcast(kl0, 7u);
        let k7_1 = subgroupBroadcast(kl1, 7u);
        let k7_2 = subgroupBroadcast(kl2, 7u);
        let k7_3 = subgroupBroadcast(kl3, 7u);
        let k7_4 = subgroupBroadcast(kl4, 7u);
        let k7_5 = subgroupBroadcast(kl5, 7u);
        let k7_6 = subgroupBroadcast(kl6, 7u);
        let k7_7 = subgroupBroadcast(kl7, 7u);
        let k7_8 = subgroupBroadcast(kl8, 7u);
        let k7_9 = subgroupBroadcast(kl9, 7u);
        {
            var dv = qq0_0 * k7_0;
            dv = fma(qq0_1, k7_1, dv);
            dv = fma(qq0_2, k7_2, dv);
            dv = fma(qq0_3, k7_3, dv);
            dv = fma(qq0_4, k7_4, dv);
            dv = fma(qq0_5, k7_5, dv);
            dv = fma(qq0_6, k7_6, dv);
            dv = fma(qq0_7, k7_7, dv);
            dv = fma(qq0_8, k7_8, dv);
            dv = fma(qq0_9, k7_9, dv);
            s0_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc0)) { s0_7 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k7_0;
            dv = fma(qq1_1, k7_1, dv);
            dv = fma(qq1_2, k7_2, dv);
            dv = fma(qq1_3, k7_3, dv);
            dv = fma(qq1_4, k7_4, dv);
            dv = fma(qq1_5, k7_5, dv);
            dv = fma(qq1_6, k7_6, dv);
            dv = fma(qq1_7, k7_7, dv);
            dv = fma(qq1_8, k7_8, dv);
            dv = fma(qq1_9, k7_9, dv);
            s1_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc1)) { s1_7 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k7_0;
            dv = fma(qq2_1, k7_1, dv);
            dv = fma(qq2_2, k7_2, dv);
            dv = fma(qq2_3, k7_3, dv);
            dv = fma(qq2_4, k7_4, dv);
            dv = fma(qq2_5, k7_5, dv);
            dv = fma(qq2_6, k7_6, dv);
            dv = fma(qq2_7, k7_7, dv);
            dv = fma(qq2_8, k7_8, dv);
            dv = fma(qq2_9, k7_9, dv);
            s2_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc2)) { s2_7 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k7_0;
            dv = fma(qq3_1, k7_1, dv);
            dv = fma(qq3_2, k7_2, dv);
            dv = fma(qq3_3, k7_3, dv);
            dv = fma(qq3_4, k7_4, dv);
            dv = fma(qq3_5, k7_5, dv);
            dv = fma(qq3_6, k7_6, dv);
            dv = fma(qq3_7, k7_7, dv);
            dv = fma(qq3_8, k7_8, dv);
            dv = fma(qq3_9, k7_9, dv);
            s3_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc3)) { s3_7 = NEG_INF; }
        }
        let mb0 = max(m0, max(max(max(max(max(max(max(s0_0, s0_1), s0_2), s0_3), s0_4), s0_5), s0_6), s0_7));
        let corr0 = exp(m0 - mb0);
        let w0_0 = exp(s0_0 - mb0);
        let w0_1 = exp(s0_1 - mb0);
        let w0_2 = exp(s0_2 - mb0);
        let w0_3 = exp(s0_3 - mb0);
        let w0_4 = exp(s0_4 - mb0);
        let w0_5 = exp(s0_5 - mb0);
        let w0_6 = exp(s0_6 - mb0);
        let w0_7 = exp(s0_7 - mb0);
        sum0 = sum0 * corr0 + w0_0 + w0_1 + w0_2 + w0_3 + w0_4 + w0_5 + w0_6 + w0_7;
        m0 = mb0;
        a0_0 = a0_0 * corr0;
        a0_1 = a0_1 * corr0;
        a0_2 = a0_2 * corr0;
        a0_3 = a0_3 * corr0;
        a0_4 = a0_4 * corr0;
        a0_5 = a0_5 * corr0;
        a0_6 = a0_6 * corr0;
        a0_7 = a0_7 * corr0;
        a0_8 = a0_8 * corr0;
        a0_9 = a0_9 * corr0;
        let mb1 = max(m1, max(max(max(max(max(max(max(s1_0, s1_1), s1_2), s1_3), s1_4), s1_5), s1_6), s1_7));
        let corr1 = exp(m1 - mb1);
        let w1_0 = exp(s1_0 - mb1);
        let w1_1 = exp(s1_1 - mb1);
        let w1_2 = exp(s1_2 - mb1);
        let w1_3 = exp(s1_3 - mb1);
        let w1_4 = exp(s1_4 - mb1);
        let w1_5 = exp(s1_5 - mb1);
        let w1_6 = exp(s1_6 - mb1);
        let w1_7 = exp(s1_7 - mb1);
        sum1 = sum1 * corr1 + w1_0 + w1_1 + w1_2 + w1_3 + w1_4 + w1_5 + w1_6 + w1_7;
        m1 = mb1;
        a1_0 = a1_0 * corr1;
        a1_1 = a1_1 * corr1;
        a1_2 = a1_2 * corr1;
        a1_3 = a1_3 * corr1;
        a1_4 = a1_4 * corr1;
        a1_5 = a1_5 * corr1;
        a1_6 = a1_6 * corr1;
        a1_7 = a1_7 * corr1;
        a1_8 = a1_8 * corr1;
        a1_9 = a1_9 * corr1;
        let mb2 = max(m2, max(max(max(max(max(max(max(s2_0, s2_1), s2_2), s2_3), s2_4), s2_5), s2_6), s2_7));
        let corr2 = exp(m2 - mb2);
        let w2_0 = exp(s2_0 - mb2);
        let w2_1 = exp(s2_1 - mb2);
        let w2_2 = exp(s2_2 - mb2);
        let w2_3 = exp(s2_3 - mb2);
        let w2_4 = exp(s2_4 - mb2);
        let w2_5 = exp(s2_5 - mb2);
        let w2_6 = exp(s2_6 - mb2);
        let w2_7 = exp(s2_7 - mb2);
        sum2 = sum2 * corr2 + w2_0 + w2_1 + w2_2 + w2_3 + w2_4 + w2_5 + w2_6 + w2_7;
        m2 = mb2;
        a2_0 = a2_0 * corr2;
        a2_1 = a2_1 * corr2;
        a2_2 = a2_2 * corr2;
        a2_3 = a2_3 * corr2;
        a2_4 = a2_4 * corr2;
        a2_5 = a2_5 * corr2;
        a2_6 = a2_6 * corr2;
        a2_7 = a2_7 * corr2;
        a2_8 = a2_8 * corr2;
        a2_9 = a2_9 * corr2;
        let mb3 = max(m3, max(max(max(max(max(max(max(s3_0, s3_1), s3_2), s3_3), s3_4), s3_5), s3_6), s3_7));
        let corr3 = exp(m3 - mb3);
        let w3_0 = exp(s3_0 - mb3);
        let w3_1 = exp(s3_1 - mb3);
        let w3_2 = exp(s3_2 - mb3);
        let w3_3 = exp(s3_3 - mb3);
        let w3_4 = exp(s3_4 - mb3);
        let w3_5 = exp(s3_5 - mb3);
        let w3_6 = exp(s3_6 - mb3);
        let w3_7 = exp(s3_7 - mb3);
        sum3 = sum3 * corr3 + w3_0 + w3_1 + w3_2 + w3_3 + w3_4 + w3_5 + w3_6 + w3_7;
        m3 = mb3;
        a3_0 = a3_0 * corr3;
        a3_1 = a3_1 * corr3;
        a3_2 = a3_2 * corr3;
        a3_3 = a3_3 * corr3;
        a3_4 = a3_4 * corr3;
        a3_5 = a3_5 * corr3;
        a3_6 = a3_6 * corr3;
        a3_7 = a3_7 * corr3;
        a3_8 = a3_8 * corr3;
        a3_9 = a3_9 * corr3;
        let v0_0 = subgroupBroadcast(vl0, 0u);
        let v0_1 = subgroupBroadcast(vl1, 0u);
        let v0_2 = subgroupBroadcast(vl2, 0u);
        let v0_3 = subgroupBroadcast(vl3, 0u);
        let v0_4 = subgroupBroadcast(vl4, 0u);
        let v0_5 = subgroupBroadcast(vl5, 0u);
        let v0_6 = subgroupBroadcast(vl6, 0u);
        let v0_7 = subgroupBroadcast(vl7, 0u);
        let v0_8 = subgroupBroadcast(vl8, 0u);
        let v0_9 = subgroupBroadcast(vl9, 0u);
        let ww0_0 = vec4<f32>(w0_0);
        a0_0 = fma(ww0_0, v0_0, a0_0);
        a0_1 = fma(ww0_0, v0_1, a0_1);
        a0_2 = fma(ww0_0, v0_2, a0_2);
        a0_3 = fma(ww0_0, v0_3, a0_3);
        a0_4 = fma(ww0_0, v0_4, a0_4);
        a0_5 = fma(ww0_0, v0_5, a0_5);
        a0_6 = fma(ww0_0, v0_6, a0_6);
        a0_7 = fma(ww0_0, v0_7, a0_7);
        a0_8 = fma(ww0_0, v0_8, a0_8);
        a0_9 = fma(ww0_0, v0_9, a0_9);
        let ww1_0 = vec4<f32>(w1_0);
        a1_0 = fma(ww1_0, v0_0, a1_0);
        a1_1 = fma(ww1_0, v0_1, a1_1);
        a1_2 = fma(ww1_0, v0_2, a1_2);
        a1_3 = fma(ww1_0, v0_3, a1_3);
        a1_4 = fma(ww1_0, v0_4, a1_4);
        a1_5 = fma(ww1_0, v0_5, a1_5);
        a1_6 = fma(ww1_0, v0_6, a1_6);
        a1_7 = fma(ww1_0, v0_7, a1_7);
        a1_8 = fma(ww1_0, v0_8, a1_8);
        a1_9 = fma(ww1_0, v0_9, a1_9);
        let ww2_0 = vec4<f32>(w2_0);
        a2_0 = fma(ww2_0, v0_0, a2_0);
        a2_1 = fma(ww2_0, v0_1, a2_1);
        a2_2 = fma(ww2_0, v0_2, a2_2);
        a2_3 = fma(ww2_0, v0_3, a2_3);
        a2_4 = fma(ww2_0, v0_4, a2_4);
        a2_5 = fma(ww2_0, v0_5, a2_5);
        a2_6 = fma(ww2_0, v0_6, a2_6);
        a2_7 = fma(ww2_0, v0_7, a2_7);
        a2_8 = fma(ww2_0, v0_8, a2_8);
        a2_9 = fma(ww2_0, v0_9, a2_9);
        let ww3_0 = vec4<f32>(w3_0);
        a3_0 = fma(ww3_0, v0_0, a3_0);
        a3_1 = fma(ww3_0, v0_1, a3_1);
        a3_2 = fma(ww3_0, v0_2, a3_2);
        a3_3 = fma(ww3_0, v0_3, a3_3);
        a3_4 = fma(ww3_0, v0_4, a3_4);
        a3_5 = fma(ww3_0, v0_5, a3_5);
        a3_6 = fma(ww3_0, v0_6, a3_6);
        a3_7 = fma(ww3_0, v0_7, a3_7);
        a3_8 = fma(ww3_0, v0_8, a3_8);
        a3_9 = fma(ww3_0, v0_9, a3_9);
        let v1_0 = subgroupBroadcast(vl0, 1u);
        let v1_1 = subgroupBroadcast(vl1, 1u);
        let v1_2 = subgroupBroadcast(vl2, 1u);
        let v1_3 = subgroupBroadcast(vl3, 1u);
        let v1_4 = subgroupBroadcast(vl4, 1u);
        let v1_5 = subgroupBroadcast(vl5, 1u);
        let v1_6 = subgroupBroadcast(vl6, 1u);
        let v1_7 = subgroupBroadcast(vl7, 1u);
        let v1_8 = subgroupBroadcast(vl8, 1u);
        let v1_9 = subgroupBroadcast(vl9, 1u);
        let ww0_1 = vec4<f32>(w0_1);
        a0_0 = fma(ww0_1, v1_0, a0_0);
        a0_1 = fma(ww0_1, v1_1, a0_1);
        a0_2 = fma(ww0_1, v1_2, a0_2);
        a0_3 = fma(ww0_1, v1_3, a0_3);
        a0_4 = fma(ww0_1, v1_4, a0_4);
        a0_5 = fma(ww0_1, v1_5, a0_5);
        a0_6 = fma(ww0_1, v1_6, a0_6);
        a0_7 = fma(ww0_1, v1_7, a0_7);
        a0_8 = fma(ww0_1, v1_8, a0_8);
        a0_9 = fma(ww0_1, v1_9, a0_9);
        let ww1_1 = vec4<f32>(w1_1);
        a1_0 = fma(ww1_1, v1_0, a1_0);
        a1_1 = fma(ww1_1, v1_1, a1_1);
        a1_2 = fma(ww1_1, v1_2, a1_2);
        a1_3 = fma(ww1_1, v1_3, a1_3);
        a1_4 = fma(ww1_1, v1_4, a1_4);
        a1_5 = fma(ww1_1, v1_5, a1_5);
        a1_6 = fma(ww1_1, v1_6, a1_6);
        a1_7 = fma(ww1_1, v1_7, a1_7);
        a1_8 = fma(ww1_1, v1_8, a1_8);
        a1_9 = fma(ww1_1, v1_9, a1_9);
        let ww2_1 = vec4<f32>(w2_1);
        a2_0 = fma(ww2_1, v1_0, a2_0);
        a2_1 = fma(ww2_1, v1_1, a2_1);
        a2_2 = fma(ww2_1, v1_2, a2_2);
        a2_3 = fma(ww2_1, v1_3, a2_3);
        a2_4 = fma(ww2_1, v1_4, a2_4);
        a2_5 = fma(ww2_1, v1_5, a2_5);
        a2_6 = fma(ww2_1, v1_6, a2_6);
        a2_7 = fma(ww2_1, v1_7, a2_7);
        a2_8 = fma(ww2_1, v1_8, a2_8);
        a2_9 = fma(ww2_1, v1_9, a2_9);
        let ww3_1 = vec4<f32>(w3_1);
        a3_0 = fma(ww3_1, v1_0, a3_0);
        a3_1 = fma(ww3_1, v1_1, a3_1);
        a3_2 = fma(ww3_1, v1_2, a3_2);
        a3_3 = fma(ww3_1, v1_3, a3_3);
        a3_4 = fma(ww3_1, v1_4, a3_4);
        a3_5 = fma(ww3_1, v1_5, a3_5);
        a3_6 = fma(ww3_1, v1_6, a3_6);
        a3_7 = fma(ww3_1, v1_7, a3_7);
        a3_8 = fma(ww3_1, v1_8, a3_8);
        a3_9 = fma(ww3_1, v1_9, a3_9);
        let v2_0 = subgroupBroadcast(vl0, 2u);
        let v2_1 = subgroupBroadcast(vl1, 2u);
        let v2_2 = subgroupBroadcast(vl2, 2u);
        let v2_3 = subgroupBroadcast(vl3, 2u);
        let v2_4 = subgroupBroadcast(vl4, 2u);
        let v2_5 = subgroupBroadcast(vl5, 2u);
        let v2_6 = subgroupBroadcast(vl6, 2u);
        let v2_7 = subgroupBroadcast(vl7, 2u);
        let v2_8 = subgroupBroadcast(vl8, 2u);
        let v2_9 = subgroupBroadcast(vl9, 2u);
        let ww0_2 = vec4<f32>(w0_2);
        a0_0 = fma(ww0_2, v2_0, a0_0);
        a0_1 = fma(ww0_2, v2_1, a0_1);
        a0_2 = fma(ww0_2, v2_2, a0_2);
        a0_3 = fma(ww0_2, v2_3, a0_3);
        a0_4 = fma(ww0_2, v2_4, a0_4);
        a0_5 = fma(ww0_2, v2_5, a0_5);
        a0_6 = fma(ww0_2, v2_6, a0_6);
        a0_7 = fma(ww0_2, v2_7, a0_7);
        a0_8 = fma(ww0_2, v2_8, a0_8);
        a0_9 = fma(ww0_2, v2_9, a0_9);
        let ww1_2 = vec4<f32>(w1_2);
        a1_0 = fma(ww1_2, v2_0, a1_0);
        a1_1 = fma(ww1_2, v2_1, a1_1);
        a1_2 = fma(ww1_2, v2_2, a1_2);
        a1_3 = fma(ww1_2, v2_3, a1_3);
        a1_4 = fma(ww1_2, v2_4, a1_4);
        a1_5 = fma(ww1_2, v2_5, a1_5);
        a1_6 = fma(ww1_2, v2_6, a1_6);
        a1_7 = fma(ww1_2, v2_7, a1_7);
        a1_8 = fma(ww1_2, v2_8, a1_8);
        a1_9 = fma(ww1_2, v2_9, a1_9);
        let ww2_2 = vec4<f32>(w2_2);
        a2_0 = fma(ww2_2, v2_0, a2_0);
        a2_1 = fma(ww2_2, v2_1, a2_1);
        a2_2 = fma(ww2_2, v2_2, a2_2);
        a2_3 = fma(ww2_2, v2_3, a2_3);
        a2_4 = fma(ww2_2, v2_4, a2_4);
        a2_5 = fma(ww2_2, v2_5, a2_5);
        a2_6 = fma(ww2_2, v2_6, a2_6);
        a2_7 = fma(ww2_2, v2_7, a2_7);
        a2_8 = fma(ww2_2, v2_8, a2_8);
        a2_9 = fma(ww2_2, v2_9, a2_9);
        let ww3_2 = vec4<f32>(w3_2);
        a3_0 = fma(ww3_2, v2_0, a3_0);
        a3_1 = fma(ww3_2, v2_1, a3_1);
        a3_2 = fma(ww3_2, v2_2, a3_2);
        a3_3 = fma(ww3_2, v2_3, a3_3);
        a3_4 = fma(ww3_2, v2_4, a3_4);
        a3_5 = fma(ww3_2, v2_5, a3_5);
        a3_6 = fma(ww3_2, v2_6, a3_6);
        a3_7 = fma(ww3_2, v2_7, a3_7);
        a3_8 = fma(ww3_2, v2_8, a3_8);
        a3_9 = fma(ww3_2, v2_9, a3_9);
        let v3_0 = subgroupBroadcast(vl0, 3u);
        let v3_1 = subgroupBroadcast(vl1, 3u);
        let v3_2 = subgroupBroadcast(vl2, 3u);
        let v3_3 = subgroupBroadcast(vl3, 3u);
        let v3_4 = subgroupBroadcast(vl4, 3u);
        let v3_5 = subgroupBroadcast(vl5, 3u);
        let v3_6 = subgroupBroadcast(vl6, 3u);
        let v3_7 = subgroupBroadcast(vl7, 3u);
        let v3_8 = subgroupBroadcast(vl8, 3u);
        let v3_9 = subgroupBroadcast(vl9, 3u);
        let ww0_3 = vec4<f32>(w0_3);
        a0_0 = fma(ww0_3, v3_0, a0_0);
        a0_1 = fma(ww0_3, v3_1, a0_1);
        a0_2 = fma(ww0_3, v3_2, a0_2);
        a0_3 = fma(ww0_3, v3_3, a0_3);
        a0_4 = fma(ww0_3, v3_4, a0_4);
        a0_5 = fma(ww0_3, v3_5, a0_5);
        a0_6 = fma(ww0_3, v3_6, a0_6);
        a0_7 = fma(ww0_3, v3_7, a0_7);
        a0_8 = fma(ww0_3, v3_8, a0_8);
        a0_9 = fma(ww0_3, v3_9, a0_9);
        let ww1_3 = vec4<f32>(w1_3);
        a1_0 = fma(ww1_3, v3_0, a1_0);
        a1_1 = fma(ww1_3, v3_1, a1_1);
        a1_2 = fma(ww1_3, v3_2, a1_2);
        a1_3 = fma(ww1_3, v3_3, a1_3);
        a1_4 = fma(ww1_3, v3_4, a1_4);
        a1_5 = fma(ww1_3, v3_5, a1_5);
        a1_6 = fma(ww1_3, v3_6, a1_6);
        a1_7 = fma(ww1_3, v3_7, a1_7);
        a1_8 = fma(ww1_3, v3_8, a1_8);
        a1_9 = fma(ww1_3, v3_9, a1_9);
        let ww2_3 = vec4<f32>(w2_3);
        a2_0 = fma(ww2_3, v3_0, a2_0);
        a2_1 = fma(ww2_3, v3_1, a2_1);
        a2_2 = fma(ww2_3, v3_2, a2_2);
        a2_3 = fma(ww2_3, v3_3, a2_3);
        a2_4 = fma(ww2_3, v3_4, a2_4);
        a2_5 = fma(ww2_3, v3_5, a2_5);
        a2_6 = fma(ww2_3, v3_6, a2_6);
        a2_7 = fma(ww2_3, v3_7, a2_7);
        a2_8 = fma(ww2_3, v3_8, a2_8);
        a2_9 = fma(ww2_3, v3_9, a2_9);
        let ww3_3 = vec4<f32>(w3_3);
        a3_0 = fma(ww3_3, v3_0, a3_0);
        a3_1 = fma(ww3_3, v3_1, a3_1);
        a3_2 = fma(ww3_3, v3_2, a3_2);
        a3_3 = fma(ww3_3, v3_3, a3_3);
        a3_4 = fma(ww3_3, v3_4, a3_4);
        a3_5 = fma(ww3_3, v3_5, a3_5);
        a3_6 = fma(ww3_3, v3_6, a3_6);
        a3_7 = fma(ww3_3, v3_7, a3_7);
        a3_8 = fma(ww3_3, v3_8, a3_8);
        a3_9 = fma(ww3_3, v3_9, a3_9);
        let v4_0 = subgroupBroadcast(vl0, 4u);
        let v4_1 = subgroupBroadcast(vl1, 4u);
        let v4_2 = subgroupBroadcast(vl2, 4u);
        let v4_3 = subgroupBroadcast(vl3, 4u);
        let v4_4 = subgroupBroadcast(vl4, 4u);
        let v4_5 = subgroupBroadcast(vl5, 4u);
        let v4_6 = subgroupBroadcast(vl6, 4u);
        let v4_7 = subgroupBroadcast(vl7, 4u);
        let v4_8 = subgroupBroadcast(vl8, 4u);
        let v4_9 = subgroupBroadcast(vl9, 4u);
        let ww0_4 = vec4<f32>(w0_4);
        a0_0 = fma(ww0_4, v4_0, a0_0);
        a0_1 = fma(ww0_4, v4_1, a0_1);
        a0_2 = fma(ww0_4, v4_2, a0_2);
        a0_3 = fma(ww0_4, v4_3, a0_3);
        a0_4 = fma(ww0_4, v4_4, a0_4);
        a0_5 = fma(ww0_4, v4_5, a0_5);
        a0_6 = fma(ww0_4, v4_6, a0_6);
        a0_7 = fma(ww0_4, v4_7, a0_7);
        a0_8 = fma(ww0_4, v4_8, a0_8);
        a0_9 = fma(ww0_4, v4_9, a0_9);
        let ww1_4 = vec4<f32>(w1_4);
        a1_0 = fma(ww1_4, v4_0, a1_0);
        a1_1 = fma(ww1_4, v4_1, a1_1);
        a1_2 = fma(ww1_4, v4_2, a1_2);
        a1_3 = fma(ww1_4, v4_3, a1_3);
        a1_4 = fma(ww1_4, v4_4, a1_4);
        a1_5 = fma(ww1_4, v4_5, a1_5);
        a1_6 = fma(ww1_4, v4_6, a1_6);
        a1_7 = fma(ww1_4, v4_7, a1_7);
        a1_8 = fma(ww1_4, v4_8, a1_8);
        a1_9 = fma(ww1_4, v4_9, a1_9);
        let ww2_4 = vec4<f32>(w2_4);
        a2_0 = fma(ww2_4, v4_0, a2_0);
        a2_1 = fma(ww2_4, v4_1, a2_1);
        a2_2 = fma(ww2_4, v4_2, a2_2);
        a2_3 = fma(ww2_4, v4_3, a2_3);
        a2_4 = fma(ww2_4, v4_4, a2_4);
        a2_5 = fma(ww2_4, v4_5, a2_5);
        a2_6 = fma(ww2_4, v4_6, a2_6);
        a2_7 = fma(ww2_4, v4_7, a2_7);
        a2_8 = fma(ww2_4, v4_8, a2_8);
        a2_9 = fma(ww2_4, v4_9, a2_9);
        let ww3_4 = vec4<f32>(w3_4);
        a3_0 = fma(ww3_4, v4_0, a3_0);
        a3_1 = fma(ww3_4, v4_1, a3_1);
        a3_2 = fma(ww3_4, v4_2, a3_2);
        a3_3 = fma(ww3_4, v4_3, a3_3);
        a3_4 = fma(ww3_4, v4_4, a3_4);
        a3_5 = fma(ww3_4, v4_5, a3_5);
        a3_6 = fma(ww3_4, v4_6, a3_6);
        a3_7 = fma(ww3_4, v4_7, a3_7);
        a3_8 = fma(ww3_4, v4_8, a3_8);
        a3_9 = fma(ww3_4, v4_9, a3_9);
        let v5_0 = subgroupBroadcast(vl0, 5u);
        let v5_1 = subgroupBroadcast(vl1, 5u);
        let v5_2 = subgroupBroadcast(vl2, 5u);
        let v5_3 = subgroupBroadcast(vl3, 5u);
        let v5_4 = subgroupBroadcast(vl4, 5u);
        let v5_5 = subgroupBroadcast(vl5, 5u);
        let v5_6 = subgroupBroadcast(vl6, 5u);
        let v5_7 = subgroupBroadcast(vl7, 5u);
        let v5_8 = subgroupBroadcast(vl8, 5u);
        let v5_9 = subgroupBroadcast(vl9, 5u);
        let ww0_5 = vec4<f32>(w0_5);
        a0_0 = fma(ww0_5, v5_0, a0_0);
        a0_1 = fma(ww0_5, v5_1, a0_1);
        a0_2 = fma(ww0_5, v5_2, a0_2);
        a0_3 = fma(ww0_5, v5_3, a0_3);
        a0_4 = fma(ww0_5, v5_4, a0_4);
        a0_5 = fma(ww0_5, v5_5, a0_5);
        a0_6 = fma(ww0_5, v5_6, a0_6);
        a0_7 = fma(ww0_5, v5_7, a0_7);
        a0_8 = fma(ww0_5, v5_8, a0_8);
        a0_9 = fma(ww0_5, v5_9, a0_9);
        let ww1_5 = vec4<f32>(w1_5);
        a1_0 = fma(ww1_5, v5_0, a1_0);
        a1_1 = fma(ww1_5, v5_1, a1_1);
        a1_2 = fma(ww1_5, v5_2, a1_2);
        a1_3 = fma(ww1_5, v5_3, a1_3);
        a1_4 = fma(ww1_5, v5_4, a1_4);
        a1_5 = fma(ww1_5, v5_5, a1_5);
        a1_6 = fma(ww1_5, v5_6, a1_6);
        a1_7 = fma(ww1_5, v5_7, a1_7);
        a1_8 = fma(ww1_5, v5_8, a1_8);
        a1_9 = fma(ww1_5, v5_9, a1_9);
        let ww2_5 = vec4<f32>(w2_5);
        a2_0 = fma(ww2_5, v5_0, a2_0);
        a2_1 = fma(ww2_5, v5_1, a2_1);
        a2_2 = fma(ww2_5, v5_2, a2_2);
        a2_3 = fma(ww2_5, v5_3, a2_3);
        a2_4 = fma(ww2_5, v5_4, a2_4);
        a2_5 = fma(ww2_5, v5_5, a2_5);
        a2_6 = fma(ww2_5, v5_6, a2_6);
        a2_7 = fma(ww2_5, v5_7, a2_7);
        a2_8 = fma(ww2_5, v5_8, a2_8);
        a2_9 = fma(ww2_5, v5_9, a2_9);
        let ww3_5 = vec4<f32>(w3_5);
        a3_0 = fma(ww3_5, v5_0, a3_0);
        a3_1 = fma(ww3_5, v5_1, a3_1);
        a3_2 = fma(ww3_5, v5_2, a3_2);
        a3_3 = fma(ww3_5, v5_3, a3_3);
        a3_4 = fma(ww3_5, v5_4, a3_4);
        a3_5 = fma(ww3_5, v5_5, a3_5);
        a3_6 = fma(ww3_5, v5_6, a3_6);
        a3_7 = fma(ww3_5, v5_7, a3_7);
        a3_8 = fma(ww3_5, v5_8, a3_8);
        a3_9 = fma(ww3_5, v5_9, a3_9);
        let v6_0 = subgroupBroadcast(vl0, 6u);
        let v6_1 = subgroupBroadcast(vl1, 6u);
        let v6_2 = subgroupBroadcast(vl2, 6u);
        let v6_3 = subgroupBroadcast(vl3, 6u);
        let v6_4 = subgroupBroadcast(vl4, 6u);
        let v6_5 = subgroupBroadcast(vl5, 6u);
        let v6_6 = subgroupBroadcast(vl6, 6u);
        let v6_7 = subgroupBroadcast(vl7, 6u);
        let v6_8 = subgroupBroadcast(vl8, 6u);
        let v6_9 = subgroupBroadcast(vl9, 6u);
        let ww0_6 = vec4<f32>(w0_6);
        a0_0 = fma(ww0_6, v6_0, a0_0);
        a0_1 = fma(ww0_6, v6_1, a0_1);
        a0_2 = fma(ww0_6, v6_2, a0_2);
        a0_3 = fma(ww0_6, v6_3, a0_3);
        a0_4 = fma(ww0_6, v6_4, a0_4);
        a0_5 = fma(ww0_6, v6_5, a0_5);
        a0_6 = fma(ww0_6, v6_6, a0_6);
        a0_7 = fma(ww0_6, v6_7, a0_7);
        a0_8 = fma(ww0_6, v6_8, a0_8);
        a0_9 = fma(ww0_6, v6_9, a0_9);
        let ww1_6 = vec4<f32>(w1_6);
        a1_0 = fma(ww1_6, v6_0, a1_0);
        a1_1 = fma(ww1_6, v6_1, a1_1);
        a1_2 = fma(ww1_6, v6_2, a1_2);
        a1_3 = fma(ww1_6, v6_3, a1_3);
        a1_4 = fma(ww1_6, v6_4, a1_4);
        a1_5 = fma(ww1_6, v6_5, a1_5);
        a1_6 = fma(ww1_6, v6_6, a1_6);
        a1_7 = fma(ww1_6, v6_7, a1_7);
        a1_8 = fma(ww1_6, v6_8, a1_8);
        a1_9 = fma(ww1_6, v6_9, a1_9);
        let ww2_6 = vec4<f32>(w2_6);
        a2_0 = fma(ww2_6, v6_0, a2_0);
        a2_1 = fma(ww2_6, v6_1, a2_1);
        a2_2 = fma(ww2_6, v6_2, a2_2);
        a2_3 = fma(ww2_6, v6_3, a2_3);
        a2_4 = fma(ww2_6, v6_4, a2_4);
        a2_5 = fma(ww2_6, v6_5, a2_5);
        a2_6 = fma(ww2_6, v6_6, a2_6);
        a2_7 = fma(ww2_6, v6_7, a2_7);
        a2_8 = fma(ww2_6, v6_8, a2_8);
        a2_9 = fma(ww2_6, v6_9, a2_9);
        let ww3_6 = vec4<f32>(w3_6);
        a3_0 = fma(ww3_6, v6_0, a3_0);
        a3_1 = fma(ww3_6, v6_1, a3_1);
        a3_2 = fma(ww3_6, v6_2, a3_2);
        a3_3 = fma(ww3_6, v6_3, a3_3);
        a3_4 = fma(ww3_6, v6_4, a3_4);
        a3_5 = fma(ww3_6, v6_5, a3_5);
        a3_6 = fma(ww3_6, v6_6, a3_6);
        a3_7 = fma(ww3_6, v6_7, a3_7);
        a3_8 = fma(ww3_6, v6_8, a3_8);
        a3_9 = fma(ww3_6, v6_9, a3_9);
        let v7_0 = subgroupBroadcast(vl0, 7u);
        let v7_1 = subgroupBroadcast(vl1, 7u);
        let v7_2 = subgroupBroadcast(vl2, 7u);
        let v7_3 = subgroupBroadcast(vl3, 7u);
        let v7_4 = subgroupBroadcast(vl4, 7u);
        let v7_5 = subgroupBroadcast(vl5, 7u);
        let v7_6 = subgroupBroadcast(vl6, 7u);
        let v7_7 = subgroupBroadcast(vl7, 7u);
        let v7_8 = subgroupBroadcast(vl8, 7u);
        let v7_9 = subgroupBroadcast(vl9, 7u);
        let ww0_7 = vec4<f32>(w0_7);
        a0_0 = fma(ww0_7, v7_0, a0_0);
        a0_1 = fma(ww0_7, v7_1, a0_1);
        a0_2 = fma(ww0_7, v7_2, a0_2);
        a0_3 = fma(ww0_7, v7_3, a0_3);
        a0_4 = fma(ww0_7, v7_4, a0_4);
        a0_5 = fma(ww0_7, v7_5, a0_5);
        a0_6 = fma(ww0_7, v7_6, a0_6);
        a0_7 = fma(ww0_7, v7_7, a0_7);
        a0_8 = fma(ww0_7, v7_8, a0_8);
        a0_9 = fma(ww0_7, v7_9, a0_9);
        let ww1_7 = vec4<f32>(w1_7);
        a1_0 = fma(ww1_7, v7_0, a1_0);
        a1_1 = fma(ww1_7, v7_1, a1_1);
        a1_2 = fma(ww1_7, v7_2, a1_2);
        a1_3 = fma(ww1_7, v7_3, a1_3);
        a1_4 = fma(ww1_7, v7_4, a1_4);
        a1_5 = fma(ww1_7, v7_5, a1_5);
        a1_6 = fma(ww1_7, v7_6, a1_6);
        a1_7 = fma(ww1_7, v7_7, a1_7);
        a1_8 = fma(ww1_7, v7_8, a1_8);
        a1_9 = fma(ww1_7, v7_9, a1_9);
        let ww2_7 = vec4<f32>(w2_7);
        a2_0 = fma(ww2_7, v7_0, a2_0);
        a2_1 = fma(ww2_7, v7_1, a2_1);
        a2_2 = fma(ww2_7, v7_2, a2_2);
        a2_3 = fma(ww2_7, v7_3, a2_3);
        a2_4 = fma(ww2_7, v7_4, a2_4);
        a2_5 = fma(ww2_7, v7_5, a2_5);
        a2_6 = fma(ww2_7, v7_6, a2_6);
        a2_7 = fma(ww2_7, v7_7, a2_7);
        a2_8 = fma(ww2_7, v7_8, a2_8);
        a2_9 = fma(ww2_7, v7_9, a2_9);
        let ww3_7 = vec4<f32>(w3_7);
        a3_0 = fma(ww3_7, v7_0, a3_0);
        a3_1 = fma(ww3_7, v7_1, a3_1);
        a3_2 = fma(ww3_7, v7_2, a3_2);
        a3_3 = fma(ww3_7, v7_3, a3_3);
        a3_4 = fma(ww3_7, v7_4, a3_4);
        a3_5 = fma(ww3_7, v7_5, a3_5);
        a3_6 = fma(ww3_7, v7_6, a3_6);
        a3_7 = fma(ww3_7, v7_7, a3_7);
        a3_8 = fma(ww3_7, v7_8, a3_8);
        a3_9 = fma(ww3_7, v7_9, a3_9);
    }
    if (lq0 < p.l) {
        let inv = 1.0 / sum0;
        o4[qb0 + 0u] = a0_0 * inv;
        o4[qb0 + 1u] = a0_1 * inv;
        o4[qb0 + 2u] = a0_2 * inv;
        o4[qb0 + 3u] = a0_3 * inv;
        o4[qb0 + 4u] = a0_4 * inv;
        o4[qb0 + 5u] = a0_5 * inv;
        o4[qb0 + 6u] = a0_6 * inv;
        o4[qb0 + 7u] = a0_7 * inv;
        o4[qb0 + 8u] = a0_8 * inv;
        o4[qb0 + 9u] = a0_9 * inv;
    }
    if (lq1 < p.l) {
        let inv = 1.0 / sum1;
        o4[qb1 + 0u] = a1_0 * inv;
        o4[qb1 + 1u] = a1_1 * inv;
        o4[qb1 + 2u] = a1_2 * inv;
        o4[qb1 + 3u] = a1_3 * inv;
        o4[qb1 + 4u] = a1_4 * inv;
        o4[qb1 + 5u] = a1_5 * inv;
        o4[qb1 + 6u] = a1_6 * inv;
        o4[qb1 + 7u] = a1_7 * inv;
        o4[qb1 + 8u] = a1_8 * inv;
        o4[qb1 + 9u] = a1_9 * inv;
    }
    if (lq2 < p.l) {
        let inv = 1.0 / sum2;
        o4[qb2 + 0u] = a2_0 * inv;
        o4[qb2 + 1u] = a2_1 * inv;
        o4[qb2 + 2u] = a2_2 * inv;
        o4[qb2 + 3u] = a2_3 * inv;
        o4[qb2 + 4u] = a2_4 * inv;
        o4[qb2 + 5u] = a2_5 * inv;
        o4[qb2 + 6u] = a2_6 * inv;
        o4[qb2 + 7u] = a2_7 * inv;
        o4[qb2 + 8u] = a2_8 * inv;
        o4[qb2 + 9u] = a2_9 * inv;
    }
    if (lq3 < p.l) {
        let inv = 1.0 / sum3;
        o4[qb3 + 0u] = a3_0 * inv;
        o4[qb3 + 1u] = a3_1 * inv;
        o4[qb3 + 2u] = a3_2 * inv;
        o4[qb3 + 3u] = a3_3 * inv;
        o4[qb3 + 4u] = a3_4 * inv;
        o4[qb3 + 5u] = a3_5 * inv;
        o4[qb3 + 6u] = a3_6 * inv;
        o4[qb3 + 7u] = a3_7 * inv;
        o4[qb3 + 8u] = a3_8 * inv;
        o4[qb3 + 9u] = a3_9 * inv;
    }
}

@compute @workgroup_size(8)
fn row_stats_sg_10(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let lane = lid.x;
    let r0 = wid.x * 32u;
    let lq0 = r0 + 0u + lane;
    let lc0 = min(lq0, p.l - 1u);
    let qb0 = (bh * p.l + lc0) * 10u;
    let qq0_0 = q4[qb0 + 0u] * p.scale;
    let qq0_1 = q4[qb0 + 1u] * p.scale;
    let qq0_2 = q4[qb0 + 2u] * p.scale;
    let qq0_3 = q4[qb0 + 3u] * p.scale;
    let qq0_4 = q4[qb0 + 4u] * p.scale;
    let qq0_5 = q4[qb0 + 5u] * p.scale;
    let qq0_6 = q4[qb0 + 6u] * p.scale;
    let qq0_7 = q4[qb0 + 7u] * p.scale;
    let qq0_8 = q4[qb0 + 8u] * p.scale;
    let qq0_9 = q4[qb0 + 9u] * p.scale;
    var m0 = NEG_INF;
    var sum0 = 0.0;
    let lq1 = r0 + 8u + lane;
    let lc1 = min(lq1, p.l - 1u);
    let qb1 = (bh * p.l + lc1) * 10u;
    let qq1_0 = q4[qb1 + 0u] * p.scale;
    let qq1_1 = q4[qb1 + 1u] * p.scale;
    let qq1_2 = q4[qb1 + 2u] * p.scale;
    let qq1_3 = q4[qb1 + 3u] * p.scale;
    let qq1_4 = q4[qb1 + 4u] * p.scale;
    let qq1_5 = q4[qb1 + 5u] * p.scale;
    let qq1_6 = q4[qb1 + 6u] * p.scale;
    let qq1_7 = q4[qb1 + 7u] * p.scale;
    let qq1_8 = q4[qb1 + 8u] * p.scale;
    let qq1_9 = q4[qb1 + 9u] * p.scale;
    var m1 = NEG_INF;
    var sum1 = 0.0;
    let lq2 = r0 + 16u + lane;
    let lc2 = min(lq2, p.l - 1u);
    let qb2 = (bh * p.l + lc2) * 10u;
    let qq2_0 = q4[qb2 + 0u] * p.scale;
    let qq2_1 = q4[qb2 + 1u] * p.scale;
    let qq2_2 = q4[qb2 + 2u] * p.scale;
    let qq2_3 = q4[qb2 + 3u] * p.scale;
    let qq2_4 = q4[qb2 + 4u] * p.scale;
    let qq2_5 = q4[qb2 + 5u] * p.scale;
    let qq2_6 = q4[qb2 + 6u] * p.scale;
    let qq2_7 = q4[qb2 + 7u] * p.scale;
    let qq2_8 = q4[qb2 + 8u] * p.scale;
    let qq2_9 = q4[qb2 + 9u] * p.scale;
    var m2 = NEG_INF;
    var sum2 = 0.0;
    let lq3 = r0 + 24u + lane;
    let lc3 = min(lq3, p.l - 1u);
    let qb3 = (bh * p.l + lc3) * 10u;
    let qq3_0 = q4[qb3 + 0u] * p.scale;
    let qq3_1 = q4[qb3 + 1u] * p.scale;
    let qq3_2 = q4[qb3 + 2u] * p.scale;
    let qq3_3 = q4[qb3 + 3u] * p.scale;
    let qq3_4 = q4[qb3 + 4u] * p.scale;
    let qq3_5 = q4[qb3 + 5u] * p.scale;
    let qq3_6 = q4[qb3 + 6u] * p.scale;
    let qq3_7 = q4[qb3 + 7u] * p.scale;
    let qq3_8 = q4[qb3 + 8u] * p.scale;
    let qq3_9 = q4[qb3 + 9u] * p.scale;
    var m3 = NEG_INF;
    var sum3 = 0.0;
    var s0_0 = 0.0; var s0_1 = 0.0; var s0_2 = 0.0; var s0_3 = 0.0; var s0_4 = 0.0; var s0_5 = 0.0; var s0_6 = 0.0; var s0_7 = 0.0; var s1_0 = 0.0; var s1_1 = 0.0; var s1_2 = 0.0; var s1_3 = 0.0; var s1_4 = 0.0; var s1_5 = 0.0; var s1_6 = 0.0; var s1_7 = 0.0; var s2_0 = 0.0; var s2_1 = 0.0; var s2_2 = 0.0; var s2_3 = 0.0; var s2_4 = 0.0; var s2_5 = 0.0; var s2_6 = 0.0; var s2_7 = 0.0; var s3_0 = 0.0; var s3_1 = 0.0; var s3_2 = 0.0; var s3_3 = 0.0; var s3_4 = 0.0; var s3_5 = 0.0; var s3_6 = 0.0; var s3_7 = 0.0;
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, r0 + 32u); }
    for (var s0 = 0u; s0 < send; s0 += 8u) {
        let kb = (bh * p.s + min(s0 + lane, p.s - 1u)) * 10u;
        let kl0 = k4[kb + 0u];
        let kl1 = k4[kb + 1u];
        let kl2 = k4[kb + 2u];
        let kl3 = k4[kb + 3u];
        let kl4 = k4[kb + 4u];
        let kl5 = k4[kb + 5u];
        let kl6 = k4[kb + 6u];
        let kl7 = k4[kb + 7u];
        let kl8 = k4[kb + 8u];
        let kl9 = k4[kb + 9u];
        let k0_0 = subgroupBroadcast(kl0, 0u);
        let k0_1 = subgroupBroadcast(kl1, 0u);
        let k0_2 = subgroupBroadcast(kl2, 0u);
        let k0_3 = subgroupBroadcast(kl3, 0u);
        let k0_4 = subgroupBroadcast(kl4, 0u);
        let k0_5 = subgroupBroadcast(kl5, 0u);
        let k0_6 = subgroupBroadcast(kl6, 0u);
        let k0_7 = subgroupBroadcast(kl7, 0u);
        let k0_8 = subgroupBroadcast(kl8, 0u);
        let k0_9 = subgroupBroadcast(kl9, 0u);
        {
            var dv = qq0_0 * k0_0;
            dv = fma(qq0_1, k0_1, dv);
            dv = fma(qq0_2, k0_2, dv);
            dv = fma(qq0_3, k0_3, dv);
            dv = fma(qq0_4, k0_4, dv);
            dv = fma(qq0_5, k0_5, dv);
            dv = fma(qq0_6, k0_6, dv);
            dv = fma(qq0_7, k0_7, dv);
            dv = fma(qq0_8, k0_8, dv);
            dv = fma(qq0_9, k0_9, dv);
            s0_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc0)) { s0_0 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k0_0;
            dv = fma(qq1_1, k0_1, dv);
            dv = fma(qq1_2, k0_2, dv);
            dv = fma(qq1_3, k0_3, dv);
            dv = fma(qq1_4, k0_4, dv);
            dv = fma(qq1_5, k0_5, dv);
            dv = fma(qq1_6, k0_6, dv);
            dv = fma(qq1_7, k0_7, dv);
            dv = fma(qq1_8, k0_8, dv);
            dv = fma(qq1_9, k0_9, dv);
            s1_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc1)) { s1_0 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k0_0;
            dv = fma(qq2_1, k0_1, dv);
            dv = fma(qq2_2, k0_2, dv);
            dv = fma(qq2_3, k0_3, dv);
            dv = fma(qq2_4, k0_4, dv);
            dv = fma(qq2_5, k0_5, dv);
            dv = fma(qq2_6, k0_6, dv);
            dv = fma(qq2_7, k0_7, dv);
            dv = fma(qq2_8, k0_8, dv);
            dv = fma(qq2_9, k0_9, dv);
            s2_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc2)) { s2_0 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k0_0;
            dv = fma(qq3_1, k0_1, dv);
            dv = fma(qq3_2, k0_2, dv);
            dv = fma(qq3_3, k0_3, dv);
            dv = fma(qq3_4, k0_4, dv);
            dv = fma(qq3_5, k0_5, dv);
            dv = fma(qq3_6, k0_6, dv);
            dv = fma(qq3_7, k0_7, dv);
            dv = fma(qq3_8, k0_8, dv);
            dv = fma(qq3_9, k0_9, dv);
            s3_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc3)) { s3_0 = NEG_INF; }
        }
        let k1_0 = subgroupBroadcast(kl0, 1u);
        let k1_1 = subgroupBroadcast(kl1, 1u);
        let k1_2 = subgroupBroadcast(kl2, 1u);
        let k1_3 = subgroupBroadcast(kl3, 1u);
        let k1_4 = subgroupBroadcast(kl4, 1u);
        let k1_5 = subgroupBroadcast(kl5, 1u);
        let k1_6 = subgroupBroadcast(kl6, 1u);
        let k1_7 = subgroupBroadcast(kl7, 1u);
        let k1_8 = subgroupBroadcast(kl8, 1u);
        let k1_9 = subgroupBroadcast(kl9, 1u);
        {
            var dv = qq0_0 * k1_0;
            dv = fma(qq0_1, k1_1, dv);
            dv = fma(qq0_2, k1_2, dv);
            dv = fma(qq0_3, k1_3, dv);
            dv = fma(qq0_4, k1_4, dv);
            dv = fma(qq0_5, k1_5, dv);
            dv = fma(qq0_6, k1_6, dv);
            dv = fma(qq0_7, k1_7, dv);
            dv = fma(qq0_8, k1_8, dv);
            dv = fma(qq0_9, k1_9, dv);
            s0_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc0)) { s0_1 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k1_0;
            dv = fma(qq1_1, k1_1, dv);
            dv = fma(qq1_2, k1_2, dv);
            dv = fma(qq1_3, k1_3, dv);
            dv = fma(qq1_4, k1_4, dv);
            dv = fma(qq1_5, k1_5, dv);
            dv = fma(qq1_6, k1_6, dv);
            dv = fma(qq1_7, k1_7, dv);
            dv = fma(qq1_8, k1_8, dv);
            dv = fma(qq1_9, k1_9, dv);
            s1_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc1)) { s1_1 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k1_0;
            dv = fma(qq2_1, k1_1, dv);
            dv = fma(qq2_2, k1_2, dv);
            dv = fma(qq2_3, k1_3, dv);
            dv = fma(qq2_4, k1_4, dv);
            dv = fma(qq2_5, k1_5, dv);
            dv = fma(qq2_6, k1_6, dv);
            dv = fma(qq2_7, k1_7, dv);
            dv = fma(qq2_8, k1_8, dv);
            dv = fma(qq2_9, k1_9, dv);
            s2_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc2)) { s2_1 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k1_0;
            dv = fma(qq3_1, k1_1, dv);
            dv = fma(qq3_2, k1_2, dv);
            dv = fma(qq3_3, k1_3, dv);
            dv = fma(qq3_4, k1_4, dv);
            dv = fma(qq3_5, k1_5, dv);
            dv = fma(qq3_6, k1_6, dv);
            dv = fma(qq3_7, k1_7, dv);
            dv = fma(qq3_8, k1_8, dv);
            dv = fma(qq3_9, k1_9, dv);
            s3_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc3)) { s3_1 = NEG_INF; }
        }
        let k2_0 = subgroupBroadcast(kl0, 2u);
        let k2_1 = subgroupBroadcast(kl1, 2u);
        let k2_2 = subgroupBroadcast(kl2, 2u);
        let k2_3 = subgroupBroadcast(kl3, 2u);
        let k2_4 = subgroupBroadcast(kl4, 2u);
        let k2_5 = subgroupBroadcast(kl5, 2u);
        let k2_6 = subgroupBroadcast(kl6, 2u);
        let k2_7 = subgroupBroadcast(kl7, 2u);
        let k2_8 = subgroupBroadcast(kl8, 2u);
        let k2_9 = subgroupBroadcast(kl9, 2u);
        {
            var dv = qq0_0 * k2_0;
            dv = fma(qq0_1, k2_1, dv);
            dv = fma(qq0_2, k2_2, dv);
            dv = fma(qq0_3, k2_3, dv);
            dv = fma(qq0_4, k2_4, dv);
            dv = fma(qq0_5, k2_5, dv);
            dv = fma(qq0_6, k2_6, dv);
            dv = fma(qq0_7, k2_7, dv);
            dv = fma(qq0_8, k2_8, dv);
            dv = fma(qq0_9, k2_9, dv);
            s0_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc0)) { s0_2 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k2_0;
            dv = fma(qq1_1, k2_1, dv);
            dv = fma(qq1_2, k2_2, dv);
            dv = fma(qq1_3, k2_3, dv);
            dv = fma(qq1_4, k2_4, dv);
            dv = fma(qq1_5, k2_5, dv);
            dv = fma(qq1_6, k2_6, dv);
            dv = fma(qq1_7, k2_7, dv);
            dv = fma(qq1_8, k2_8, dv);
            dv = fma(qq1_9, k2_9, dv);
            s1_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc1)) { s1_2 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k2_0;
            dv = fma(qq2_1, k2_1, dv);
            dv = fma(qq2_2, k2_2, dv);
            dv = fma(qq2_3, k2_3, dv);
            dv = fma(qq2_4, k2_4, dv);
            dv = fma(qq2_5, k2_5, dv);
            dv = fma(qq2_6, k2_6, dv);
            dv = fma(qq2_7, k2_7, dv);
            dv = fma(qq2_8, k2_8, dv);
            dv = fma(qq2_9, k2_9, dv);
            s2_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc2)) { s2_2 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k2_0;
            dv = fma(qq3_1, k2_1, dv);
            dv = fma(qq3_2, k2_2, dv);
            dv = fma(qq3_3, k2_3, dv);
            dv = fma(qq3_4, k2_4, dv);
            dv = fma(qq3_5, k2_5, dv);
            dv = fma(qq3_6, k2_6, dv);
            dv = fma(qq3_7, k2_7, dv);
            dv = fma(qq3_8, k2_8, dv);
            dv = fma(qq3_9, k2_9, dv);
            s3_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc3)) { s3_2 = NEG_INF; }
        }
        let k3_0 = subgroupBroadcast(kl0, 3u);
        let k3_1 = subgroupBroadcast(kl1, 3u);
        let k3_2 = subgroupBroadcast(kl2, 3u);
        let k3_3 = subgroupBroadcast(kl3, 3u);
        let k3_4 = subgroupBroadcast(kl4, 3u);
        let k3_5 = subgroupBroadcast(kl5, 3u);
        let k3_6 = subgroupBroadcast(kl6, 3u);
        let k3_7 = subgroupBroadcast(kl7, 3u);
        let k3_8 = subgroupBroadcast(kl8, 3u);
        let k3_9 = subgroupBroadcast(kl9, 3u);
        {
            var dv = qq0_0 * k3_0;
            dv = fma(qq0_1, k3_1, dv);
            dv = fma(qq0_2, k3_2, dv);
            dv = fma(qq0_3, k3_3, dv);
            dv = fma(qq0_4, k3_4, dv);
            dv = fma(qq0_5, k3_5, dv);
            dv = fma(qq0_6, k3_6, dv);
            dv = fma(qq0_7, k3_7, dv);
            dv = fma(qq0_8, k3_8, dv);
            dv = fma(qq0_9, k3_9, dv);
            s0_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc0)) { s0_3 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k3_0;
            dv = fma(qq1_1, k3_1, dv);
            dv = fma(qq1_2, k3_2, dv);
            dv = fma(qq1_3, k3_3, dv);
            dv = fma(qq1_4, k3_4, dv);
            dv = fma(qq1_5, k3_5, dv);
            dv = fma(qq1_6, k3_6, dv);
            dv = fma(qq1_7, k3_7, dv);
            dv = fma(qq1_8, k3_8, dv);
            dv = fma(qq1_9, k3_9, dv);
            s1_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc1)) { s1_3 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k3_0;
            dv = fma(qq2_1, k3_1, dv);
            dv = fma(qq2_2, k3_2, dv);
            dv = fma(qq2_3, k3_3, dv);
            dv = fma(qq2_4, k3_4, dv);
            dv = fma(qq2_5, k3_5, dv);
            dv = fma(qq2_6, k3_6, dv);
            dv = fma(qq2_7, k3_7, dv);
            dv = fma(qq2_8, k3_8, dv);
            dv = fma(qq2_9, k3_9, dv);
            s2_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc2)) { s2_3 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k3_0;
            dv = fma(qq3_1, k3_1, dv);
            dv = fma(qq3_2, k3_2, dv);
            dv = fma(qq3_3, k3_3, dv);
            dv = fma(qq3_4, k3_4, dv);
            dv = fma(qq3_5, k3_5, dv);
            dv = fma(qq3_6, k3_6, dv);
            dv = fma(qq3_7, k3_7, dv);
            dv = fma(qq3_8, k3_8, dv);
            dv = fma(qq3_9, k3_9, dv);
            s3_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc3)) { s3_3 = NEG_INF; }
        }
        let k4_0 = subgroupBroadcast(kl0, 4u);
        let k4_1 = subgroupBroadcast(kl1, 4u);
        let k4_2 = subgroupBroadcast(kl2, 4u);
        let k4_3 = subgroupBroadcast(kl3, 4u);
        let k4_4 = subgroupBroadcast(kl4, 4u);
        let k4_5 = subgroupBroadcast(kl5, 4u);
        let k4_6 = subgroupBroadcast(kl6, 4u);
        let k4_7 = subgroupBroadcast(kl7, 4u);
        let k4_8 = subgroupBroadcast(kl8, 4u);
        let k4_9 = subgroupBroadcast(kl9, 4u);
        {
            var dv = qq0_0 * k4_0;
            dv = fma(qq0_1, k4_1, dv);
            dv = fma(qq0_2, k4_2, dv);
            dv = fma(qq0_3, k4_3, dv);
            dv = fma(qq0_4, k4_4, dv);
            dv = fma(qq0_5, k4_5, dv);
            dv = fma(qq0_6, k4_6, dv);
            dv = fma(qq0_7, k4_7, dv);
            dv = fma(qq0_8, k4_8, dv);
            dv = fma(qq0_9, k4_9, dv);
            s0_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc0)) { s0_4 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k4_0;
            dv = fma(qq1_1, k4_1, dv);
            dv = fma(qq1_2, k4_2, dv);
            dv = fma(qq1_3, k4_3, dv);
            dv = fma(qq1_4, k4_4, dv);
            dv = fma(qq1_5, k4_5, dv);
            dv = fma(qq1_6, k4_6, dv);
            dv = fma(qq1_7, k4_7, dv);
            dv = fma(qq1_8, k4_8, dv);
            dv = fma(qq1_9, k4_9, dv);
            s1_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc1)) { s1_4 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k4_0;
            dv = fma(qq2_1, k4_1, dv);
            dv = fma(qq2_2, k4_2, dv);
            dv = fma(qq2_3, k4_3, dv);
            dv = fma(qq2_4, k4_4, dv);
            dv = fma(qq2_5, k4_5, dv);
            dv = fma(qq2_6, k4_6, dv);
            dv = fma(qq2_7, k4_7, dv);
            dv = fma(qq2_8, k4_8, dv);
            dv = fma(qq2_9, k4_9, dv);
            s2_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc2)) { s2_4 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k4_0;
            dv = fma(qq3_1, k4_1, dv);
            dv = fma(qq3_2, k4_2, dv);
            dv = fma(qq3_3, k4_3, dv);
            dv = fma(qq3_4, k4_4, dv);
            dv = fma(qq3_5, k4_5, dv);
            dv = fma(qq3_6, k4_6, dv);
            dv = fma(qq3_7, k4_7, dv);
            dv = fma(qq3_8, k4_8, dv);
            dv = fma(qq3_9, k4_9, dv);
            s3_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc3)) { s3_4 = NEG_INF; }
        }
        let k5_0 = subgroupBroadcast(kl0, 5u);
        let k5_1 = subgroupBroadcast(kl1, 5u);
        let k5_2 = subgroupBroadcast(kl2, 5u);
        let k5_3 = subgroupBroadcast(kl3, 5u);
        let k5_4 = subgroupBroadcast(kl4, 5u);
        let k5_5 = subgroupBroadcast(kl5, 5u);
        let k5_6 = subgroupBroadcast(kl6, 5u);
        let k5_7 = subgroupBroadcast(kl7, 5u);
        let k5_8 = subgroupBroadcast(kl8, 5u);
        let k5_9 = subgroupBroadcast(kl9, 5u);
        {
            var dv = qq0_0 * k5_0;
            dv = fma(qq0_1, k5_1, dv);
            dv = fma(qq0_2, k5_2, dv);
            dv = fma(qq0_3, k5_3, dv);
            dv = fma(qq0_4, k5_4, dv);
            dv = fma(qq0_5, k5_5, dv);
            dv = fma(qq0_6, k5_6, dv);
            dv = fma(qq0_7, k5_7, dv);
            dv = fma(qq0_8, k5_8, dv);
            dv = fma(qq0_9, k5_9, dv);
            s0_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc0)) { s0_5 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k5_0;
            dv = fma(qq1_1, k5_1, dv);
            dv = fma(qq1_2, k5_2, dv);
            dv = fma(qq1_3, k5_3, dv);
            dv = fma(qq1_4, k5_4, dv);
            dv = fma(qq1_5, k5_5, dv);
            dv = fma(qq1_6, k5_6, dv);
            dv = fma(qq1_7, k5_7, dv);
            dv = fma(qq1_8, k5_8, dv);
            dv = fma(qq1_9, k5_9, dv);
            s1_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc1)) { s1_5 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k5_0;
            dv = fma(qq2_1, k5_1, dv);
            dv = fma(qq2_2, k5_2, dv);
            dv = fma(qq2_3, k5_3, dv);
            dv = fma(qq2_4, k5_4, dv);
            dv = fma(qq2_5, k5_5, dv);
            dv = fma(qq2_6, k5_6, dv);
            dv = fma(qq2_7, k5_7, dv);
            dv = fma(qq2_8, k5_8, dv);
            dv = fma(qq2_9, k5_9, dv);
            s2_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc2)) { s2_5 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k5_0;
            dv = fma(qq3_1, k5_1, dv);
            dv = fma(qq3_2, k5_2, dv);
            dv = fma(qq3_3, k5_3, dv);
            dv = fma(qq3_4, k5_4, dv);
            dv = fma(qq3_5, k5_5, dv);
            dv = fma(qq3_6, k5_6, dv);
            dv = fma(qq3_7, k5_7, dv);
            dv = fma(qq3_8, k5_8, dv);
            dv = fma(qq3_9, k5_9, dv);
            s3_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc3)) { s3_5 = NEG_INF; }
        }
        let k6_0 = subgroupBroadcast(kl0, 6u);
        let k6_1 = subgroupBroadcast(kl1, 6u);
        let k6_2 = subgroupBroadcast(kl2, 6u);
        let k6_3 = subgroupBroadcast(kl3, 6u);
        let k6_4 = subgroupBroadcast(kl4, 6u);
        let k6_5 = subgroupBroadcast(kl5, 6u);
        let k6_6 = subgroupBroadcast(kl6, 6u);
        let k6_7 = subgroupBroadcast(kl7, 6u);
        let k6_8 = subgroupBroadcast(kl8, 6u);
        let k6_9 = subgroupBroadcast(kl9, 6u);
        {
            var dv = qq0_0 * k6_0;
            dv = fma(qq0_1, k6_1, dv);
            dv = fma(qq0_2, k6_2, dv);
            dv = fma(qq0_3, k6_3, dv);
            dv = fma(qq0_4, k6_4, dv);
            dv = fma(qq0_5, k6_5, dv);
            dv = fma(qq0_6, k6_6, dv);
            dv = fma(qq0_7, k6_7, dv);
            dv = fma(qq0_8, k6_8, dv);
            dv = fma(qq0_9, k6_9, dv);
            s0_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc0)) { s0_6 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k6_0;
            dv = fma(qq1_1, k6_1, dv);
            dv = fma(qq1_2, k6_2, dv);
            dv = fma(qq1_3, k6_3, dv);
            dv = fma(qq1_4, k6_4, dv);
            dv = fma(qq1_5, k6_5, dv);
            dv = fma(qq1_6, k6_6, dv);
            dv = fma(qq1_7, k6_7, dv);
            dv = fma(qq1_8, k6_8, dv);
            dv = fma(qq1_9, k6_9, dv);
            s1_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc1)) { s1_6 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k6_0;
            dv = fma(qq2_1, k6_1, dv);
            dv = fma(qq2_2, k6_2, dv);
            dv = fma(qq2_3, k6_3, dv);
            dv = fma(qq2_4, k6_4, dv);
            dv = fma(qq2_5, k6_5, dv);
            dv = fma(qq2_6, k6_6, dv);
            dv = fma(qq2_7, k6_7, dv);
            dv = fma(qq2_8, k6_8, dv);
            dv = fma(qq2_9, k6_9, dv);
            s2_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc2)) { s2_6 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k6_0;
            dv = fma(qq3_1, k6_1, dv);
            dv = fma(qq3_2, k6_2, dv);
            dv = fma(qq3_3, k6_3, dv);
            dv = fma(qq3_4, k6_4, dv);
            dv = fma(qq3_5, k6_5, dv);
            dv = fma(qq3_6, k6_6, dv);
            dv = fma(qq3_7, k6_7, dv);
            dv = fma(qq3_8, k6_8, dv);
            dv = fma(qq3_9, k6_9, dv);
            s3_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc3)) { s3_6 = NEG_INF; }
        }
        let k7_0 = subgroupBroadcast(kl0, 7u);
        let k7_1 = subgroupBroadcast(kl1, 7u);
        let k7_2 = subgroupBroadcast(kl2, 7u);
        let k7_3 = subgroupBroadcast(kl3, 7u);
        let k7_4 = subgroupBroadcast(kl4, 7u);
        let k7_5 = subgroupBroadcast(kl5, 7u);
        let k7_6 = subgroupBroadcast(kl6, 7u);
        let k7_7 = subgroupBroadcast(kl7, 7u);
        let k7_8 = subgroupBroadcast(kl8, 7u);
        let k7_9 = subgroupBroadcast(kl9, 7u);
        {
            var dv = qq0_0 * k7_0;
            dv = fma(qq0_1, k7_1, dv);
            dv = fma(qq0_2, k7_2, dv);
            dv = fma(qq0_3, k7_3, dv);
            dv = fma(qq0_4, k7_4, dv);
            dv = fma(qq0_5, k7_5, dv);
            dv = fma(qq0_6, k7_6, dv);
            dv = fma(qq0_7, k7_7, dv);
            dv = fma(qq0_8, k7_8, dv);
            dv = fma(qq0_9, k7_9, dv);
            s0_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc0)) { s0_7 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k7_0;
            dv = fma(qq1_1, k7_1, dv);
            dv = fma(qq1_2, k7_2, dv);
            dv = fma(qq1_3, k7_3, dv);
            dv = fma(qq1_4, k7_4, dv);
            dv = fma(qq1_5, k7_5, dv);
            dv = fma(qq1_6, k7_6, dv);
            dv = fma(qq1_7, k7_7, dv);
            dv = fma(qq1_8, k7_8, dv);
            dv = fma(qq1_9, k7_9, dv);
            s1_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc1)) { s1_7 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k7_0;
            dv = fma(qq2_1, k7_1, dv);
            dv = fma(qq2_2, k7_2, dv);
            dv = fma(qq2_3, k7_3, dv);
            dv = fma(qq2_4, k7_4, dv);
            dv = fma(qq2_5, k7_5, dv);
            dv = fma(qq2_6, k7_6, dv);
            dv = fma(qq2_7, k7_7, dv);
            dv = fma(qq2_8, k7_8, dv);
            dv = fma(qq2_9, k7_9, dv);
            s2_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc2)) { s2_7 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k7_0;
            dv = fma(qq3_1, k7_1, dv);
            dv = fma(qq3_2, k7_2, dv);
            dv = fma(qq3_3, k7_3, dv);
            dv = fma(qq3_4, k7_4, dv);
            dv = fma(qq3_5, k7_5, dv);
            dv = fma(qq3_6, k7_6, dv);
            dv = fma(qq3_7, k7_7, dv);
            dv = fma(qq3_8, k7_8, dv);
            dv = fma(qq3_9, k7_9, dv);
            s3_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc3)) { s3_7 = NEG_INF; }
        }
        let mb0 = max(m0, max(max(max(max(max(max(max(s0_0, s0_1), s0_2), s0_3), s0_4), s0_5), s0_6), s0_7));
        sum0 = sum0 * exp(m0 - mb0) + exp(s0_0 - mb0) + exp(s0_1 - mb0) + exp(s0_2 - mb0) + exp(s0_3 - mb0) + exp(s0_4 - mb0) + exp(s0_5 - mb0) + exp(s0_6 - mb0) + exp(s0_7 - mb0);
        m0 = mb0;
        let mb1 = max(m1, max(max(max(max(max(max(max(s1_0, s1_1), s1_2), s1_3), s1_4), s1_5), s1_6), s1_7));
        sum1 = sum1 * exp(m1 - mb1) + exp(s1_0 - mb1) + exp(s1_1 - mb1) + exp(s1_2 - mb1) + exp(s1_3 - mb1) + exp(s1_4 - mb1) + exp(s1_5 - mb1) + exp(s1_6 - mb1) + exp(s1_7 - mb1);
        m1 = mb1;
        let mb2 = max(m2, max(max(max(max(max(max(max(s2_0, s2_1), s2_2), s2_3), s2_4), s2_5), s2_6), s2_7));
        sum2 = sum2 * exp(m2 - mb2) + exp(s2_0 - mb2) + exp(s2_1 - mb2) + exp(s2_2 - mb2) + exp(s2_3 - mb2) + exp(s2_4 - mb2) + exp(s2_5 - mb2) + exp(s2_6 - mb2) + exp(s2_7 - mb2);
        m2 = mb2;
        let mb3 = max(m3, max(max(max(max(max(max(max(s3_0, s3_1), s3_2), s3_3), s3_4), s3_5), s3_6), s3_7));
        sum3 = sum3 * exp(m3 - mb3) + exp(s3_0 - mb3) + exp(s3_1 - mb3) + exp(s3_2 - mb3) + exp(s3_3 - mb3) + exp(s3_4 - mb3) + exp(s3_5 - mb3) + exp(s3_6 - mb3) + exp(s3_7 - mb3);
        m3 = mb3;
    }
    if (lq0 < p.l) {
        var dd = o4[qb0 + 0u] * v4[qb0 + 0u];
        dd = fma(o4[qb0 + 1u], v4[qb0 + 1u], dd);
        dd = fma(o4[qb0 + 2u], v4[qb0 + 2u], dd);
        dd = fma(o4[qb0 + 3u], v4[qb0 + 3u], dd);
        dd = fma(o4[qb0 + 4u], v4[qb0 + 4u], dd);
        dd = fma(o4[qb0 + 5u], v4[qb0 + 5u], dd);
        dd = fma(o4[qb0 + 6u], v4[qb0 + 6u], dd);
        dd = fma(o4[qb0 + 7u], v4[qb0 + 7u], dd);
        dd = fma(o4[qb0 + 8u], v4[qb0 + 8u], dd);
        dd = fma(o4[qb0 + 9u], v4[qb0 + 9u], dd);
        let qi = bh * p.l + lq0;
        b6[2u * qi] = m0 + log(sum0);
        b6[2u * qi + 1u] = dd.x + dd.y + dd.z + dd.w;
    }
    if (lq1 < p.l) {
        var dd = o4[qb1 + 0u] * v4[qb1 + 0u];
        dd = fma(o4[qb1 + 1u], v4[qb1 + 1u], dd);
        dd = fma(o4[qb1 + 2u], v4[qb1 + 2u], dd);
        dd = fma(o4[qb1 + 3u], v4[qb1 + 3u], dd);
        dd = fma(o4[qb1 + 4u], v4[qb1 + 4u], dd);
        dd = fma(o4[qb1 + 5u], v4[qb1 + 5u], dd);
        dd = fma(o4[qb1 + 6u], v4[qb1 + 6u], dd);
        dd = fma(o4[qb1 + 7u], v4[qb1 + 7u], dd);
        dd = fma(o4[qb1 + 8u], v4[qb1 + 8u], dd);
        dd = fma(o4[qb1 + 9u], v4[qb1 + 9u], dd);
        let qi = bh * p.l + lq1;
        b6[2u * qi] = m1 + log(sum1);
        b6[2u * qi + 1u] = dd.x + dd.y + dd.z + dd.w;
    }
    if (lq2 < p.l) {
        var dd = o4[qb2 + 0u] * v4[qb2 + 0u];
        dd = fma(o4[qb2 + 1u], v4[qb2 + 1u], dd);
        dd = fma(o4[qb2 + 2u], v4[qb2 + 2u], dd);
        dd = fma(o4[qb2 + 3u], v4[qb2 + 3u], dd);
        dd = fma(o4[qb2 + 4u], v4[qb2 + 4u], dd);
        dd = fma(o4[qb2 + 5u], v4[qb2 + 5u], dd);
        dd = fma(o4[qb2 + 6u], v4[qb2 + 6u], dd);
        dd = fma(o4[qb2 + 7u], v4[qb2 + 7u], dd);
        dd = fma(o4[qb2 + 8u], v4[qb2 + 8u], dd);
        dd = fma(o4[qb2 + 9u], v4[qb2 + 9u], dd);
        let qi = bh * p.l + lq2;
        b6[2u * qi] = m2 + log(sum2);
        b6[2u * qi + 1u] = dd.x + dd.y + dd.z + dd.w;
    }
    if (lq3 < p.l) {
        var dd = o4[qb3 + 0u] * v4[qb3 + 0u];
        dd = fma(o4[qb3 + 1u], v4[qb3 + 1u], dd);
        dd = fma(o4[qb3 + 2u], v4[qb3 + 2u], dd);
        dd = fma(o4[qb3 + 3u], v4[qb3 + 3u], dd);
        dd = fma(o4[qb3 + 4u], v4[qb3 + 4u], dd);
        dd = fma(o4[qb3 + 5u], v4[qb3 + 5u], dd);
        dd = fma(o4[qb3 + 6u], v4[qb3 + 6u], dd);
        dd = fma(o4[qb3 + 7u], v4[qb3 + 7u], dd);
        dd = fma(o4[qb3 + 8u], v4[qb3 + 8u], dd);
        dd = fma(o4[qb3 + 9u], v4[qb3 + 9u], dd);
        let qi = bh * p.l + lq3;
        b6[2u * qi] = m3 + log(sum3);
        b6[2u * qi + 1u] = dd.x + dd.y + dd.z + dd.w;
    }
}

@compute @workgroup_size(8)
fn backward_q_sg_10(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let lane = lid.x;
    let r0 = wid.x * 16u;
    let lq0 = r0 + 0u + lane;
    let lc0 = min(lq0, p.l - 1u);
    let qi0 = bh * p.l + lc0;
    let lse0 = b6[2u * qi0];
    let dd0 = b6[2u * qi0 + 1u];
    let qq0_0 = q4[qi0 * 10u + 0u] * p.scale;
    let go0_0 = o4[qi0 * 10u + 0u];
    var g0_0 = vec4<f32>(0.0);
    let qq0_1 = q4[qi0 * 10u + 1u] * p.scale;
    let go0_1 = o4[qi0 * 10u + 1u];
    var g0_1 = vec4<f32>(0.0);
    let qq0_2 = q4[qi0 * 10u + 2u] * p.scale;
    let go0_2 = o4[qi0 * 10u + 2u];
    var g0_2 = vec4<f32>(0.0);
    let qq0_3 = q4[qi0 * 10u + 3u] * p.scale;
    let go0_3 = o4[qi0 * 10u + 3u];
    var g0_3 = vec4<f32>(0.0);
    let qq0_4 = q4[qi0 * 10u + 4u] * p.scale;
    let go0_4 = o4[qi0 * 10u + 4u];
    var g0_4 = vec4<f32>(0.0);
    let qq0_5 = q4[qi0 * 10u + 5u] * p.scale;
    let go0_5 = o4[qi0 * 10u + 5u];
    var g0_5 = vec4<f32>(0.0);
    let qq0_6 = q4[qi0 * 10u + 6u] * p.scale;
    let go0_6 = o4[qi0 * 10u + 6u];
    var g0_6 = vec4<f32>(0.0);
    let qq0_7 = q4[qi0 * 10u + 7u] * p.scale;
    let go0_7 = o4[qi0 * 10u + 7u];
    var g0_7 = vec4<f32>(0.0);
    let qq0_8 = q4[qi0 * 10u + 8u] * p.scale;
    let go0_8 = o4[qi0 * 10u + 8u];
    var g0_8 = vec4<f32>(0.0);
    let qq0_9 = q4[qi0 * 10u + 9u] * p.scale;
    let go0_9 = o4[qi0 * 10u + 9u];
    var g0_9 = vec4<f32>(0.0);
    let lq1 = r0 + 8u + lane;
    let lc1 = min(lq1, p.l - 1u);
    let qi1 = bh * p.l + lc1;
    let lse1 = b6[2u * qi1];
    let dd1 = b6[2u * qi1 + 1u];
    let qq1_0 = q4[qi1 * 10u + 0u] * p.scale;
    let go1_0 = o4[qi1 * 10u + 0u];
    var g1_0 = vec4<f32>(0.0);
    let qq1_1 = q4[qi1 * 10u + 1u] * p.scale;
    let go1_1 = o4[qi1 * 10u + 1u];
    var g1_1 = vec4<f32>(0.0);
    let qq1_2 = q4[qi1 * 10u + 2u] * p.scale;
    let go1_2 = o4[qi1 * 10u + 2u];
    var g1_2 = vec4<f32>(0.0);
    let qq1_3 = q4[qi1 * 10u + 3u] * p.scale;
    let go1_3 = o4[qi1 * 10u + 3u];
    var g1_3 = vec4<f32>(0.0);
    let qq1_4 = q4[qi1 * 10u + 4u] * p.scale;
    let go1_4 = o4[qi1 * 10u + 4u];
    var g1_4 = vec4<f32>(0.0);
    let qq1_5 = q4[qi1 * 10u + 5u] * p.scale;
    let go1_5 = o4[qi1 * 10u + 5u];
    var g1_5 = vec4<f32>(0.0);
    let qq1_6 = q4[qi1 * 10u + 6u] * p.scale;
    let go1_6 = o4[qi1 * 10u + 6u];
    var g1_6 = vec4<f32>(0.0);
    let qq1_7 = q4[qi1 * 10u + 7u] * p.scale;
    let go1_7 = o4[qi1 * 10u + 7u];
    var g1_7 = vec4<f32>(0.0);
    let qq1_8 = q4[qi1 * 10u + 8u] * p.scale;
    let go1_8 = o4[qi1 * 10u + 8u];
    var g1_8 = vec4<f32>(0.0);
    let qq1_9 = q4[qi1 * 10u + 9u] * p.scale;
    let go1_9 = o4[qi1 * 10u + 9u];
    var g1_9 = vec4<f32>(0.0);
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, r0 + 16u); }
    for (var s0 = 0u; s0 < send; s0 += 8u) {
        let kb = (bh * p.s + min(s0 + lane, p.s - 1u)) * 10u;
        let kl0 = k4[kb + 0u];
        let vl0 = v4[kb + 0u];
        let kl1 = k4[kb + 1u];
        let vl1 = v4[kb + 1u];
        let kl2 = k4[kb + 2u];
        let vl2 = v4[kb + 2u];
        let kl3 = k4[kb + 3u];
        let vl3 = v4[kb + 3u];
        let kl4 = k4[kb + 4u];
        let vl4 = v4[kb + 4u];
        let kl5 = k4[kb + 5u];
        let vl5 = v4[kb + 5u];
        let kl6 = k4[kb + 6u];
        let vl6 = v4[kb + 6u];
        let kl7 = k4[kb + 7u];
        let vl7 = v4[kb + 7u];
        let kl8 = k4[kb + 8u];
        let vl8 = v4[kb + 8u];
        let kl9 = k4[kb + 9u];
        let vl9 = v4[kb + 9u];
        let k0_0 = subgroupBroadcast(kl0, 0u);
        let v0_0 = subgroupBroadcast(vl0, 0u);
        let k0_1 = subgroupBroadcast(kl1, 0u);
        let v0_1 = subgroupBroadcast(vl1, 0u);
        let k0_2 = subgroupBroadcast(kl2, 0u);
        let v0_2 = subgroupBroadcast(vl2, 0u);
        let k0_3 = subgroupBroadcast(kl3, 0u);
        let v0_3 = subgroupBroadcast(vl3, 0u);
        let k0_4 = subgroupBroadcast(kl4, 0u);
        let v0_4 = subgroupBroadcast(vl4, 0u);
        let k0_5 = subgroupBroadcast(kl5, 0u);
        let v0_5 = subgroupBroadcast(vl5, 0u);
        let k0_6 = subgroupBroadcast(kl6, 0u);
        let v0_6 = subgroupBroadcast(vl6, 0u);
        let k0_7 = subgroupBroadcast(kl7, 0u);
        let v0_7 = subgroupBroadcast(vl7, 0u);
        let k0_8 = subgroupBroadcast(kl8, 0u);
        let v0_8 = subgroupBroadcast(vl8, 0u);
        let k0_9 = subgroupBroadcast(kl9, 0u);
        let v0_9 = subgroupBroadcast(vl9, 0u);
        {
            var sv = qq0_0 * k0_0;
            sv = fma(qq0_1, k0_1, sv);
            sv = fma(qq0_2, k0_2, sv);
            sv = fma(qq0_3, k0_3, sv);
            sv = fma(qq0_4, k0_4, sv);
            sv = fma(qq0_5, k0_5, sv);
            sv = fma(qq0_6, k0_6, sv);
            sv = fma(qq0_7, k0_7, sv);
            sv = fma(qq0_8, k0_8, sv);
            sv = fma(qq0_9, k0_9, sv);
            var dp = go0_0 * v0_0;
            dp = fma(go0_1, v0_1, dp);
            dp = fma(go0_2, v0_2, dp);
            dp = fma(go0_3, v0_3, dp);
            dp = fma(go0_4, v0_4, dp);
            dp = fma(go0_5, v0_5, dp);
            dp = fma(go0_6, v0_6, dp);
            dp = fma(go0_7, v0_7, dp);
            dp = fma(go0_8, v0_8, dp);
            dp = fma(go0_9, v0_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k0_0, g0_0);
            g0_1 = fma(ds, k0_1, g0_1);
            g0_2 = fma(ds, k0_2, g0_2);
            g0_3 = fma(ds, k0_3, g0_3);
            g0_4 = fma(ds, k0_4, g0_4);
            g0_5 = fma(ds, k0_5, g0_5);
            g0_6 = fma(ds, k0_6, g0_6);
            g0_7 = fma(ds, k0_7, g0_7);
            g0_8 = fma(ds, k0_8, g0_8);
            g0_9 = fma(ds, k0_9, g0_9);
        }
        {
            var sv = qq1_0 * k0_0;
            sv = fma(qq1_1, k0_1, sv);
            sv = fma(qq1_2, k0_2, sv);
            sv = fma(qq1_3, k0_3, sv);
            sv = fma(qq1_4, k0_4, sv);
            sv = fma(qq1_5, k0_5, sv);
            sv = fma(qq1_6, k0_6, sv);
            sv = fma(qq1_7, k0_7, sv);
            sv = fma(qq1_8, k0_8, sv);
            sv = fma(qq1_9, k0_9, sv);
            var dp = go1_0 * v0_0;
            dp = fma(go1_1, v0_1, dp);
            dp = fma(go1_2, v0_2, dp);
            dp = fma(go1_3, v0_3, dp);
            dp = fma(go1_4, v0_4, dp);
            dp = fma(go1_5, v0_5, dp);
            dp = fma(go1_6, v0_6, dp);
            dp = fma(go1_7, v0_7, dp);
            dp = fma(go1_8, v0_8, dp);
            dp = fma(go1_9, v0_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k0_0, g1_0);
            g1_1 = fma(ds, k0_1, g1_1);
            g1_2 = fma(ds, k0_2, g1_2);
            g1_3 = fma(ds, k0_3, g1_3);
            g1_4 = fma(ds, k0_4, g1_4);
            g1_5 = fma(ds, k0_5, g1_5);
            g1_6 = fma(ds, k0_6, g1_6);
            g1_7 = fma(ds, k0_7, g1_7);
            g1_8 = fma(ds, k0_8, g1_8);
            g1_9 = fma(ds, k0_9, g1_9);
        }
        let k1_0 = subgroupBroadcast(kl0, 1u);
        let v1_0 = subgroupBroadcast(vl0, 1u);
        let k1_1 = subgroupBroadcast(kl1, 1u);
        let v1_1 = subgroupBroadcast(vl1, 1u);
        let k1_2 = subgroupBroadcast(kl2, 1u);
        let v1_2 = subgroupBroadcast(vl2, 1u);
        let k1_3 = subgroupBroadcast(kl3, 1u);
        let v1_3 = subgroupBroadcast(vl3, 1u);
        let k1_4 = subgroupBroadcast(kl4, 1u);
        let v1_4 = subgroupBroadcast(vl4, 1u);
        let k1_5 = subgroupBroadcast(kl5, 1u);
        let v1_5 = subgroupBroadcast(vl5, 1u);
        let k1_6 = subgroupBroadcast(kl6, 1u);
        let v1_6 = subgroupBroadcast(vl6, 1u);
        let k1_7 = subgroupBroadcast(kl7, 1u);
        let v1_7 = subgroupBroadcast(vl7, 1u);
        let k1_8 = subgroupBroadcast(kl8, 1u);
        let v1_8 = subgroupBroadcast(vl8, 1u);
        let k1_9 = subgroupBroadcast(kl9, 1u);
        let v1_9 = subgroupBroadcast(vl9, 1u);
        {
            var sv = qq0_0 * k1_0;
            sv = fma(qq0_1, k1_1, sv);
            sv = fma(qq0_2, k1_2, sv);
            sv = fma(qq0_3, k1_3, sv);
            sv = fma(qq0_4, k1_4, sv);
            sv = fma(qq0_5, k1_5, sv);
            sv = fma(qq0_6, k1_6, sv);
            sv = fma(qq0_7, k1_7, sv);
            sv = fma(qq0_8, k1_8, sv);
            sv = fma(qq0_9, k1_9, sv);
            var dp = go0_0 * v1_0;
            dp = fma(go0_1, v1_1, dp);
            dp = fma(go0_2, v1_2, dp);
            dp = fma(go0_3, v1_3, dp);
            dp = fma(go0_4, v1_4, dp);
            dp = fma(go0_5, v1_5, dp);
            dp = fma(go0_6, v1_6, dp);
            dp = fma(go0_7, v1_7, dp);
            dp = fma(go0_8, v1_8, dp);
            dp = fma(go0_9, v1_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k1_0, g0_0);
            g0_1 = fma(ds, k1_1, g0_1);
            g0_2 = fma(ds, k1_2, g0_2);
            g0_3 = fma(ds, k1_3, g0_3);
            g0_4 = fma(ds, k1_4, g0_4);
            g0_5 = fma(ds, k1_5, g0_5);
            g0_6 = fma(ds, k1_6, g0_6);
            g0_7 = fma(ds, k1_7, g0_7);
            g0_8 = fma(ds, k1_8, g0_8);
            g0_9 = fma(ds, k1_9, g0_9);
        }
        {
            var sv = qq1_0 * k1_0;
            sv = fma(qq1_1, k1_1, sv);
            sv = fma(qq1_2, k1_2, sv);
            sv = fma(qq1_3, k1_3, sv);
            sv = fma(qq1_4, k1_4, sv);
            sv = fma(qq1_5, k1_5, sv);
            sv = fma(qq1_6, k1_6, sv);
            sv = fma(qq1_7, k1_7, sv);
            sv = fma(qq1_8, k1_8, sv);
            sv = fma(qq1_9, k1_9, sv);
            var dp = go1_0 * v1_0;
            dp = fma(go1_1, v1_1, dp);
            dp = fma(go1_2, v1_2, dp);
            dp = fma(go1_3, v1_3, dp);
            dp = fma(go1_4, v1_4, dp);
            dp = fma(go1_5, v1_5, dp);
            dp = fma(go1_6, v1_6, dp);
            dp = fma(go1_7, v1_7, dp);
            dp = fma(go1_8, v1_8, dp);
            dp = fma(go1_9, v1_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k1_0, g1_0);
            g1_1 = fma(ds, k1_1, g1_1);
            g1_2 = fma(ds, k1_2, g1_2);
            g1_3 = fma(ds, k1_3, g1_3);
            g1_4 = fma(ds, k1_4, g1_4);
            g1_5 = fma(ds, k1_5, g1_5);
            g1_6 = fma(ds, k1_6, g1_6);
            g1_7 = fma(ds, k1_7, g1_7);
            g1_8 = fma(ds, k1_8, g1_8);
            g1_9 = fma(ds, k1_9, g1_9);
        }
        let k2_0 = subgroupBroadcast(kl0, 2u);
        let v2_0 = subgroupBroadcast(vl0, 2u);
        let k2_1 = subgroupBroadcast(kl1, 2u);
        let v2_1 = subgroupBroadcast(vl1, 2u);
        let k2_2 = subgroupBroadcast(kl2, 2u);
        let v2_2 = subgroupBroadcast(vl2, 2u);
        let k2_3 = subgroupBroadcast(kl3, 2u);
        let v2_3 = subgroupBroadcast(vl3, 2u);
        let k2_4 = subgroupBroadcast(kl4, 2u);
        let v2_4 = subgroupBroadcast(vl4, 2u);
        let k2_5 = subgroupBroadcast(kl5, 2u);
        let v2_5 = subgroupBroadcast(vl5, 2u);
        let k2_6 = subgroupBroadcast(kl6, 2u);
        let v2_6 = subgroupBroadcast(vl6, 2u);
        let k2_7 = subgroupBroadcast(kl7, 2u);
        let v2_7 = subgroupBroadcast(vl7, 2u);
        let k2_8 = subgroupBroadcast(kl8, 2u);
        let v2_8 = subgroupBroadcast(vl8, 2u);
        let k2_9 = subgroupBroadcast(kl9, 2u);
        let v2_9 = subgroupBroadcast(vl9, 2u);
        {
            var sv = qq0_0 * k2_0;
            sv = fma(qq0_1, k2_1, sv);
            sv = fma(qq0_2, k2_2, sv);
            sv = fma(qq0_3, k2_3, sv);
            sv = fma(qq0_4, k2_4, sv);
            sv = fma(qq0_5, k2_5, sv);
            sv = fma(qq0_6, k2_6, sv);
            sv = fma(qq0_7, k2_7, sv);
            sv = fma(qq0_8, k2_8, sv);
            sv = fma(qq0_9, k2_9, sv);
            var dp = go0_0 * v2_0;
            dp = fma(go0_1, v2_1, dp);
            dp = fma(go0_2, v2_2, dp);
            dp = fma(go0_3, v2_3, dp);
            dp = fma(go0_4, v2_4, dp);
            dp = fma(go0_5, v2_5, dp);
            dp = fma(go0_6, v2_6, dp);
            dp = fma(go0_7, v2_7, dp);
            dp = fma(go0_8, v2_8, dp);
            dp = fma(go0_9, v2_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k2_0, g0_0);
            g0_1 = fma(ds, k2_1, g0_1);
            g0_2 = fma(ds, k2_2, g0_2);
            g0_3 = fma(ds, k2_3, g0_3);
            g0_4 = fma(ds, k2_4, g0_4);
            g0_5 = fma(ds, k2_5, g0_5);
            g0_6 = fma(ds, k2_6, g0_6);
            g0_7 = fma(ds, k2_7, g0_7);
            g0_8 = fma(ds, k2_8, g0_8);
            g0_9 = fma(ds, k2_9, g0_9);
        }
        {
            var sv = qq1_0 * k2_0;
            sv = fma(qq1_1, k2_1, sv);
            sv = fma(qq1_2, k2_2, sv);
            sv = fma(qq1_3, k2_3, sv);
            sv = fma(qq1_4, k2_4, sv);
            sv = fma(qq1_5, k2_5, sv);
            sv = fma(qq1_6, k2_6, sv);
            sv = fma(qq1_7, k2_7, sv);
            sv = fma(qq1_8, k2_8, sv);
            sv = fma(qq1_9, k2_9, sv);
            var dp = go1_0 * v2_0;
            dp = fma(go1_1, v2_1, dp);
            dp = fma(go1_2, v2_2, dp);
            dp = fma(go1_3, v2_3, dp);
            dp = fma(go1_4, v2_4, dp);
            dp = fma(go1_5, v2_5, dp);
            dp = fma(go1_6, v2_6, dp);
            dp = fma(go1_7, v2_7, dp);
            dp = fma(go1_8, v2_8, dp);
            dp = fma(go1_9, v2_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k2_0, g1_0);
            g1_1 = fma(ds, k2_1, g1_1);
            g1_2 = fma(ds, k2_2, g1_2);
            g1_3 = fma(ds, k2_3, g1_3);
            g1_4 = fma(ds, k2_4, g1_4);
            g1_5 = fma(ds, k2_5, g1_5);
            g1_6 = fma(ds, k2_6, g1_6);
            g1_7 = fma(ds, k2_7, g1_7);
            g1_8 = fma(ds, k2_8, g1_8);
            g1_9 = fma(ds, k2_9, g1_9);
        }
        let k3_0 = subgroupBroadcast(kl0, 3u);
        let v3_0 = subgroupBroadcast(vl0, 3u);
        let k3_1 = subgroupBroadcast(kl1, 3u);
        let v3_1 = subgroupBroadcast(vl1, 3u);
        let k3_2 = subgroupBroadcast(kl2, 3u);
        let v3_2 = subgroupBroadcast(vl2, 3u);
        let k3_3 = subgroupBroadcast(kl3, 3u);
        let v3_3 = subgroupBroadcast(vl3, 3u);
        let k3_4 = subgroupBroadcast(kl4, 3u);
        let v3_4 = subgroupBroadcast(vl4, 3u);
        let k3_5 = subgroupBroadcast(kl5, 3u);
        let v3_5 = subgroupBroadcast(vl5, 3u);
        let k3_6 = subgroupBroadcast(kl6, 3u);
        let v3_6 = subgroupBroadcast(vl6, 3u);
        let k3_7 = subgroupBroadcast(kl7, 3u);
        let v3_7 = subgroupBroadcast(vl7, 3u);
        let k3_8 = subgroupBroadcast(kl8, 3u);
        let v3_8 = subgroupBroadcast(vl8, 3u);
        let k3_9 = subgroupBroadcast(kl9, 3u);
        let v3_9 = subgroupBroadcast(vl9, 3u);
        {
            var sv = qq0_0 * k3_0;
            sv = fma(qq0_1, k3_1, sv);
            sv = fma(qq0_2, k3_2, sv);
            sv = fma(qq0_3, k3_3, sv);
            sv = fma(qq0_4, k3_4, sv);
            sv = fma(qq0_5, k3_5, sv);
            sv = fma(qq0_6, k3_6, sv);
            sv = fma(qq0_7, k3_7, sv);
            sv = fma(qq0_8, k3_8, sv);
            sv = fma(qq0_9, k3_9, sv);
            var dp = go0_0 * v3_0;
            dp = fma(go0_1, v3_1, dp);
            dp = fma(go0_2, v3_2, dp);
            dp = fma(go0_3, v3_3, dp);
            dp = fma(go0_4, v3_4, dp);
            dp = fma(go0_5, v3_5, dp);
            dp = fma(go0_6, v3_6, dp);
            dp = fma(go0_7, v3_7, dp);
            dp = fma(go0_8, v3_8, dp);
            dp = fma(go0_9, v3_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k3_0, g0_0);
            g0_1 = fma(ds, k3_1, g0_1);
            g0_2 = fma(ds, k3_2, g0_2);
            g0_3 = fma(ds, k3_3, g0_3);
            g0_4 = fma(ds, k3_4, g0_4);
            g0_5 = fma(ds, k3_5, g0_5);
            g0_6 = fma(ds, k3_6, g0_6);
            g0_7 = fma(ds, k3_7, g0_7);
            g0_8 = fma(ds, k3_8, g0_8);
            g0_9 = fma(ds, k3_9, g0_9);
        }
        {
            var sv = qq1_0 * k3_0;
            sv = fma(qq1_1, k3_1, sv);
            sv = fma(qq1_2, k3_2, sv);
            sv = fma(qq1_3, k3_3, sv);
            sv = fma(qq1_4, k3_4, sv);
            sv = fma(qq1_5, k3_5, sv);
            sv = fma(qq1_6, k3_6, sv);
            sv = fma(qq1_7, k3_7, sv);
            sv = fma(qq1_8, k3_8, sv);
            sv = fma(qq1_9, k3_9, sv);
            var dp = go1_0 * v3_0;
            dp = fma(go1_1, v3_1, dp);
            dp = fma(go1_2, v3_2, dp);
            dp = fma(go1_3, v3_3, dp);
            dp = fma(go1_4, v3_4, dp);
            dp = fma(go1_5, v3_5, dp);
            dp = fma(go1_6, v3_6, dp);
            dp = fma(go1_7, v3_7, dp);
            dp = fma(go1_8, v3_8, dp);
            dp = fma(go1_9, v3_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k3_0, g1_0);
            g1_1 = fma(ds, k3_1, g1_1);
            g1_2 = fma(ds, k3_2, g1_2);
            g1_3 = fma(ds, k3_3, g1_3);
            g1_4 = fma(ds, k3_4, g1_4);
            g1_5 = fma(ds, k3_5, g1_5);
            g1_6 = fma(ds, k3_6, g1_6);
            g1_7 = fma(ds, k3_7, g1_7);
            g1_8 = fma(ds, k3_8, g1_8);
            g1_9 = fma(ds, k3_9, g1_9);
        }
        let k4_0 = subgroupBroadcast(kl0, 4u);
        let v4_0 = subgroupBroadcast(vl0, 4u);
        let k4_1 = subgroupBroadcast(kl1, 4u);
        let v4_1 = subgroupBroadcast(vl1, 4u);
        let k4_2 = subgroupBroadcast(kl2, 4u);
        let v4_2 = subgroupBroadcast(vl2, 4u);
        let k4_3 = subgroupBroadcast(kl3, 4u);
        let v4_3 = subgroupBroadcast(vl3, 4u);
        let k4_4 = subgroupBroadcast(kl4, 4u);
        let v4_4 = subgroupBroadcast(vl4, 4u);
        let k4_5 = subgroupBroadcast(kl5, 4u);
        let v4_5 = subgroupBroadcast(vl5, 4u);
        let k4_6 = subgroupBroadcast(kl6, 4u);
        let v4_6 = subgroupBroadcast(vl6, 4u);
        let k4_7 = subgroupBroadcast(kl7, 4u);
        let v4_7 = subgroupBroadcast(vl7, 4u);
        let k4_8 = subgroupBroadcast(kl8, 4u);
        let v4_8 = subgroupBroadcast(vl8, 4u);
        let k4_9 = subgroupBroadcast(kl9, 4u);
        let v4_9 = subgroupBroadcast(vl9, 4u);
        {
            var sv = qq0_0 * k4_0;
            sv = fma(qq0_1, k4_1, sv);
            sv = fma(qq0_2, k4_2, sv);
            sv = fma(qq0_3, k4_3, sv);
            sv = fma(qq0_4, k4_4, sv);
            sv = fma(qq0_5, k4_5, sv);
            sv = fma(qq0_6, k4_6, sv);
            sv = fma(qq0_7, k4_7, sv);
            sv = fma(qq0_8, k4_8, sv);
            sv = fma(qq0_9, k4_9, sv);
            var dp = go0_0 * v4_0;
            dp = fma(go0_1, v4_1, dp);
            dp = fma(go0_2, v4_2, dp);
            dp = fma(go0_3, v4_3, dp);
            dp = fma(go0_4, v4_4, dp);
            dp = fma(go0_5, v4_5, dp);
            dp = fma(go0_6, v4_6, dp);
            dp = fma(go0_7, v4_7, dp);
            dp = fma(go0_8, v4_8, dp);
            dp = fma(go0_9, v4_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k4_0, g0_0);
            g0_1 = fma(ds, k4_1, g0_1);
            g0_2 = fma(ds, k4_2, g0_2);
            g0_3 = fma(ds, k4_3, g0_3);
            g0_4 = fma(ds, k4_4, g0_4);
            g0_5 = fma(ds, k4_5, g0_5);
            g0_6 = fma(ds, k4_6, g0_6);
            g0_7 = fma(ds, k4_7, g0_7);
            g0_8 = fma(ds, k4_8, g0_8);
            g0_9 = fma(ds, k4_9, g0_9);
        }
        {
            var sv = qq1_0 * k4_0;
            sv = fma(qq1_1, k4_1, sv);
            sv = fma(qq1_2, k4_2, sv);
            sv = fma(qq1_3, k4_3, sv);
            sv = fma(qq1_4, k4_4, sv);
            sv = fma(qq1_5, k4_5, sv);
            sv = fma(qq1_6, k4_6, sv);
            sv = fma(qq1_7, k4_7, sv);
            sv = fma(qq1_8, k4_8, sv);
            sv = fma(qq1_9, k4_9, sv);
            var dp = go1_0 * v4_0;
            dp = fma(go1_1, v4_1, dp);
            dp = fma(go1_2, v4_2, dp);
            dp = fma(go1_3, v4_3, dp);
            dp = fma(go1_4, v4_4, dp);
            dp = fma(go1_5, v4_5, dp);
            dp = fma(go1_6, v4_6, dp);
            dp = fma(go1_7, v4_7, dp);
            dp = fma(go1_8, v4_8, dp);
            dp = fma(go1_9, v4_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k4_0, g1_0);
            g1_1 = fma(ds, k4_1, g1_1);
            g1_2 = fma(ds, k4_2, g1_2);
            g1_3 = fma(ds, k4_3, g1_3);
            g1_4 = fma(ds, k4_4, g1_4);
            g1_5 = fma(ds, k4_5, g1_5);
            g1_6 = fma(ds, k4_6, g1_6);
            g1_7 = fma(ds, k4_7, g1_7);
            g1_8 = fma(ds, k4_8, g1_8);
            g1_9 = fma(ds, k4_9, g1_9);
        }
        let k5_0 = subgroupBroadcast(kl0, 5u);
        let v5_0 = subgroupBroadcast(vl0, 5u);
        let k5_1 = subgroupBroadcast(kl1, 5u);
        let v5_1 = subgroupBroadcast(vl1, 5u);
        let k5_2 = subgroupBroadcast(kl2, 5u);
        let v5_2 = subgroupBroadcast(vl2, 5u);
        let k5_3 = subgroupBroadcast(kl3, 5u);
        let v5_3 = subgroupBroadcast(vl3, 5u);
        let k5_4 = subgroupBroadcast(kl4, 5u);
        let v5_4 = subgroupBroadcast(vl4, 5u);
        let k5_5 = subgroupBroadcast(kl5, 5u);
        let v5_5 = subgroupBroadcast(vl5, 5u);
        let k5_6 = subgroupBroadcast(kl6, 5u);
        let v5_6 = subgroupBroadcast(vl6, 5u);
        let k5_7 = subgroupBroadcast(kl7, 5u);
        let v5_7 = subgroupBroadcast(vl7, 5u);
        let k5_8 = subgroupBroadcast(kl8, 5u);
        let v5_8 = subgroupBroadcast(vl8, 5u);
        let k5_9 = subgroupBroadcast(kl9, 5u);
        let v5_9 = subgroupBroadcast(vl9, 5u);
        {
            var sv = qq0_0 * k5_0;
            sv = fma(qq0_1, k5_1, sv);
            sv = fma(qq0_2, k5_2, sv);
            sv = fma(qq0_3, k5_3, sv);
            sv = fma(qq0_4, k5_4, sv);
            sv = fma(qq0_5, k5_5, sv);
            sv = fma(qq0_6, k5_6, sv);
            sv = fma(qq0_7, k5_7, sv);
            sv = fma(qq0_8, k5_8, sv);
            sv = fma(qq0_9, k5_9, sv);
            var dp = go0_0 * v5_0;
            dp = fma(go0_1, v5_1, dp);
            dp = fma(go0_2, v5_2, dp);
            dp = fma(go0_3, v5_3, dp);
            dp = fma(go0_4, v5_4, dp);
            dp = fma(go0_5, v5_5, dp);
            dp = fma(go0_6, v5_6, dp);
            dp = fma(go0_7, v5_7, dp);
            dp = fma(go0_8, v5_8, dp);
            dp = fma(go0_9, v5_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k5_0, g0_0);
            g0_1 = fma(ds, k5_1, g0_1);
            g0_2 = fma(ds, k5_2, g0_2);
            g0_3 = fma(ds, k5_3, g0_3);
            g0_4 = fma(ds, k5_4, g0_4);
            g0_5 = fma(ds, k5_5, g0_5);
            g0_6 = fma(ds, k5_6, g0_6);
            g0_7 = fma(ds, k5_7, g0_7);
            g0_8 = fma(ds, k5_8, g0_8);
            g0_9 = fma(ds, k5_9, g0_9);
        }
        {
            var sv = qq1_0 * k5_0;
            sv = fma(qq1_1, k5_1, sv);
            sv = fma(qq1_2, k5_2, sv);
            sv = fma(qq1_3, k5_3, sv);
            sv = fma(qq1_4, k5_4, sv);
            sv = fma(qq1_5, k5_5, sv);
            sv = fma(qq1_6, k5_6, sv);
            sv = fma(qq1_7, k5_7, sv);
            sv = fma(qq1_8, k5_8, sv);
            sv = fma(qq1_9, k5_9, sv);
            var dp = go1_0 * v5_0;
            dp = fma(go1_1, v5_1, dp);
            dp = fma(go1_2, v5_2, dp);
            dp = fma(go1_3, v5_3, dp);
            dp = fma(go1_4, v5_4, dp);
            dp = fma(go1_5, v5_5, dp);
            dp = fma(go1_6, v5_6, dp);
            dp = fma(go1_7, v5_7, dp);
            dp = fma(go1_8, v5_8, dp);
            dp = fma(go1_9, v5_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k5_0, g1_0);
            g1_1 = fma(ds, k5_1, g1_1);
            g1_2 = fma(ds, k5_2, g1_2);
            g1_3 = fma(ds, k5_3, g1_3);
            g1_4 = fma(ds, k5_4, g1_4);
            g1_5 = fma(ds, k5_5, g1_5);
            g1_6 = fma(ds, k5_6, g1_6);
            g1_7 = fma(ds, k5_7, g1_7);
            g1_8 = fma(ds, k5_8, g1_8);
            g1_9 = fma(ds, k5_9, g1_9);
        }
        let k6_0 = subgroupBroadcast(kl0, 6u);
        let v6_0 = subgroupBroadcast(vl0, 6u);
        let k6_1 = subgroupBroadcast(kl1, 6u);
        let v6_1 = subgroupBroadcast(vl1, 6u);
        let k6_2 = subgroupBroadcast(kl2, 6u);
        let v6_2 = subgroupBroadcast(vl2, 6u);
        let k6_3 = subgroupBroadcast(kl3, 6u);
        let v6_3 = subgroupBroadcast(vl3, 6u);
        let k6_4 = subgroupBroadcast(kl4, 6u);
        let v6_4 = subgroupBroadcast(vl4, 6u);
        let k6_5 = subgroupBroadcast(kl5, 6u);
        let v6_5 = subgroupBroadcast(vl5, 6u);
        let k6_6 = subgroupBroadcast(kl6, 6u);
        let v6_6 = subgroupBroadcast(vl6, 6u);
        let k6_7 = subgroupBroadcast(kl7, 6u);
        let v6_7 = subgroupBroadcast(vl7, 6u);
        let k6_8 = subgroupBroadcast(kl8, 6u);
        let v6_8 = subgroupBroadcast(vl8, 6u);
        let k6_9 = subgroupBroadcast(kl9, 6u);
        let v6_9 = subgroupBroadcast(vl9, 6u);
        {
            var sv = qq0_0 * k6_0;
            sv = fma(qq0_1, k6_1, sv);
            sv = fma(qq0_2, k6_2, sv);
            sv = fma(qq0_3, k6_3, sv);
            sv = fma(qq0_4, k6_4, sv);
            sv = fma(qq0_5, k6_5, sv);
            sv = fma(qq0_6, k6_6, sv);
            sv = fma(qq0_7, k6_7, sv);
            sv = fma(qq0_8, k6_8, sv);
            sv = fma(qq0_9, k6_9, sv);
            var dp = go0_0 * v6_0;
            dp = fma(go0_1, v6_1, dp);
            dp = fma(go0_2, v6_2, dp);
            dp = fma(go0_3, v6_3, dp);
            dp = fma(go0_4, v6_4, dp);
            dp = fma(go0_5, v6_5, dp);
            dp = fma(go0_6, v6_6, dp);
            dp = fma(go0_7, v6_7, dp);
            dp = fma(go0_8, v6_8, dp);
            dp = fma(go0_9, v6_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k6_0, g0_0);
            g0_1 = fma(ds, k6_1, g0_1);
            g0_2 = fma(ds, k6_2, g0_2);
            g0_3 = fma(ds, k6_3, g0_3);
            g0_4 = fma(ds, k6_4, g0_4);
            g0_5 = fma(ds, k6_5, g0_5);
            g0_6 = fma(ds, k6_6, g0_6);
            g0_7 = fma(ds, k6_7, g0_7);
            g0_8 = fma(ds, k6_8, g0_8);
            g0_9 = fma(ds, k6_9, g0_9);
        }
        {
            var sv = qq1_0 * k6_0;
            sv = fma(qq1_1, k6_1, sv);
            sv = fma(qq1_2, k6_2, sv);
            sv = fma(qq1_3, k6_3, sv);
            sv = fma(qq1_4, k6_4, sv);
            sv = fma(qq1_5, k6_5, sv);
            sv = fma(qq1_6, k6_6, sv);
            sv = fma(qq1_7, k6_7, sv);
            sv = fma(qq1_8, k6_8, sv);
            sv = fma(qq1_9, k6_9, sv);
            var dp = go1_0 * v6_0;
            dp = fma(go1_1, v6_1, dp);
            dp = fma(go1_2, v6_2, dp);
            dp = fma(go1_3, v6_3, dp);
            dp = fma(go1_4, v6_4, dp);
            dp = fma(go1_5, v6_5, dp);
            dp = fma(go1_6, v6_6, dp);
            dp = fma(go1_7, v6_7, dp);
            dp = fma(go1_8, v6_8, dp);
            dp = fma(go1_9, v6_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k6_0, g1_0);
            g1_1 = fma(ds, k6_1, g1_1);
            g1_2 = fma(ds, k6_2, g1_2);
            g1_3 = fma(ds, k6_3, g1_3);
            g1_4 = fma(ds, k6_4, g1_4);
            g1_5 = fma(ds, k6_5, g1_5);
            g1_6 = fma(ds, k6_6, g1_6);
            g1_7 = fma(ds, k6_7, g1_7);
            g1_8 = fma(ds, k6_8, g1_8);
            g1_9 = fma(ds, k6_9, g1_9);
        }
        let k7_0 = subgroupBroadcast(kl0, 7u);
        let v7_0 = subgroupBroadcast(vl0, 7u);
        let k7_1 = subgroupBroadcast(kl1, 7u);
        let v7_1 = subgroupBroadcast(vl1, 7u);
        let k7_2 = subgroupBroadcast(kl2, 7u);
        let v7_2 = subgroupBroadcast(vl2, 7u);
        let k7_3 = subgroupBroadcast(kl3, 7u);
        let v7_3 = subgroupBroadcast(vl3, 7u);
        let k7_4 = subgroupBroadcast(kl4, 7u);
        let v7_4 = subgroupBroadcast(vl4, 7u);
        let k7_5 = subgroupBroadcast(kl5, 7u);
        let v7_5 = subgroupBroadcast(vl5, 7u);
        let k7_6 = subgroupBroadcast(kl6, 7u);
        let v7_6 = subgroupBroadcast(vl6, 7u);
        let k7_7 = subgroupBroadcast(kl7, 7u);
        let v7_7 = subgroupBroadcast(vl7, 7u);
        let k7_8 = subgroupBroadcast(kl8, 7u);
        let v7_8 = subgroupBroadcast(vl8, 7u);
        let k7_9 = subgroupBroadcast(kl9, 7u);
        let v7_9 = subgroupBroadcast(vl9, 7u);
        {
            var sv = qq0_0 * k7_0;
            sv = fma(qq0_1, k7_1, sv);
            sv = fma(qq0_2, k7_2, sv);
            sv = fma(qq0_3, k7_3, sv);
            sv = fma(qq0_4, k7_4, sv);
            sv = fma(qq0_5, k7_5, sv);
            sv = fma(qq0_6, k7_6, sv);
            sv = fma(qq0_7, k7_7, sv);
            sv = fma(qq0_8, k7_8, sv);
            sv = fma(qq0_9, k7_9, sv);
            var dp = go0_0 * v7_0;
            dp = fma(go0_1, v7_1, dp);
            dp = fma(go0_2, v7_2, dp);
            dp = fma(go0_3, v7_3, dp);
            dp = fma(go0_4, v7_4, dp);
            dp = fma(go0_5, v7_5, dp);
            dp = fma(go0_6, v7_6, dp);
            dp = fma(go0_7, v7_7, dp);
            dp = fma(go0_8, v7_8, dp);
            dp = fma(go0_9, v7_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k7_0, g0_0);
            g0_1 = fma(ds, k7_1, g0_1);
            g0_2 = fma(ds, k7_2, g0_2);
            g0_3 = fma(ds, k7_3, g0_3);
            g0_4 = fma(ds, k7_4, g0_4);
            g0_5 = fma(ds, k7_5, g0_5);
            g0_6 = fma(ds, k7_6, g0_6);
            g0_7 = fma(ds, k7_7, g0_7);
            g0_8 = fma(ds, k7_8, g0_8);
            g0_9 = fma(ds, k7_9, g0_9);
        }
        {
            var sv = qq1_0 * k7_0;
            sv = fma(qq1_1, k7_1, sv);
            sv = fma(qq1_2, k7_2, sv);
            sv = fma(qq1_3, k7_3, sv);
            sv = fma(qq1_4, k7_4, sv);
            sv = fma(qq1_5, k7_5, sv);
            sv = fma(qq1_6, k7_6, sv);
            sv = fma(qq1_7, k7_7, sv);
            sv = fma(qq1_8, k7_8, sv);
            sv = fma(qq1_9, k7_9, sv);
            var dp = go1_0 * v7_0;
            dp = fma(go1_1, v7_1, dp);
            dp = fma(go1_2, v7_2, dp);
            dp = fma(go1_3, v7_3, dp);
            dp = fma(go1_4, v7_4, dp);
            dp = fma(go1_5, v7_5, dp);
            dp = fma(go1_6, v7_6, dp);
            dp = fma(go1_7, v7_7, dp);
            dp = fma(go1_8, v7_8, dp);
            dp = fma(go1_9, v7_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k7_0, g1_0);
            g1_1 = fma(ds, k7_1, g1_1);
            g1_2 = fma(ds, k7_2, g1_2);
            g1_3 = fma(ds, k7_3, g1_3);
            g1_4 = fma(ds, k7_4, g1_4);
            g1_5 = fma(ds, k7_5, g1_5);
            g1_6 = fma(ds, k7_6, g1_6);
            g1_7 = fma(ds, k7_7, g1_7);
            g1_8 = fma(ds, k7_8, g1_8);
            g1_9 = fma(ds, k7_9, g1_9);
        }
    }
    if (lq0 < p.l) {
        out4[qi0 * 10u + 0u] = g0_0;
        out4[qi0 * 10u + 1u] = g0_1;
        out4[qi0 * 10u + 2u] = g0_2;
        out4[qi0 * 10u + 3u] = g0_3;
        out4[qi0 * 10u + 4u] = g0_4;
        out4[qi0 * 10u + 5u] = g0_5;
        out4[qi0 * 10u + 6u] = g0_6;
        out4[qi0 * 10u + 7u] = g0_7;
        out4[qi0 * 10u + 8u] = g0_8;
        out4[qi0 * 10u + 9u] = g0_9;
    }
    if (lq1 < p.l) {
        out4[qi1 * 10u + 0u] = g1_0;
        out4[qi1 * 10u + 1u] = g1_1;
        out4[qi1 * 10u + 2u] = g1_2;
        out4[qi1 * 10u + 3u] = g1_3;
        out4[qi1 * 10u + 4u] = g1_4;
        out4[qi1 * 10u + 5u] = g1_5;
        out4[qi1 * 10u + 6u] = g1_6;
        out4[qi1 * 10u + 7u] = g1_7;
        out4[qi1 * 10u + 8u] = g1_8;
        out4[qi1 * 10u + 9u] = g1_9;
    }
}

@compute @workgroup_size(8)
fn backward_kv_sg_10(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let lane = lid.x;
    let r0 = wid.x * 16u;
    let sq0 = r0 + 0u + lane;
    let sc0 = min(sq0, p.s - 1u);
    let ki0 = bh * p.s + sc0;
    let kk0_0 = k4[ki0 * 10u + 0u] * p.scale;
    let vv0_0 = v4[ki0 * 10u + 0u];
    var dk0_0 = vec4<f32>(0.0);
    var dv0_0 = vec4<f32>(0.0);
    let kk0_1 = k4[ki0 * 10u + 1u] * p.scale;
    let vv0_1 = v4[ki0 * 10u + 1u];
    var dk0_1 = vec4<f32>(0.0);
    var dv0_1 = vec4<f32>(0.0);
    let kk0_2 = k4[ki0 * 10u + 2u] * p.scale;
    let vv0_2 = v4[ki0 * 10u + 2u];
    var dk0_2 = vec4<f32>(0.0);
    var dv0_2 = vec4<f32>(0.0);
    let kk0_3 = k4[ki0 * 10u + 3u] * p.scale;
    let vv0_3 = v4[ki0 * 10u + 3u];
    var dk0_3 = vec4<f32>(0.0);
    var dv0_3 = vec4<f32>(0.0);
    let kk0_4 = k4[ki0 * 10u + 4u] * p.scale;
    let vv0_4 = v4[ki0 * 10u + 4u];
    var dk0_4 = vec4<f32>(0.0);
    var dv0_4 = vec4<f32>(0.0);
    let kk0_5 = k4[ki0 * 10u + 5u] * p.scale;
    let vv0_5 = v4[ki0 * 10u + 5u];
    var dk0_5 = vec4<f32>(0.0);
    var dv0_5 = vec4<f32>(0.0);
    let kk0_6 = k4[ki0 * 10u + 6u] * p.scale;
    let vv0_6 = v4[ki0 * 10u + 6u];
    var dk0_6 = vec4<f32>(0.0);
    var dv0_6 = vec4<f32>(0.0);
    let kk0_7 = k4[ki0 * 10u + 7u] * p.scale;
    let vv0_7 = v4[ki0 * 10u + 7u];
    var dk0_7 = vec4<f32>(0.0);
    var dv0_7 = vec4<f32>(0.0);
    let kk0_8 = k4[ki0 * 10u + 8u] * p.scale;
    let vv0_8 = v4[ki0 * 10u + 8u];
    var dk0_8 = vec4<f32>(0.0);
    var dv0_8 = vec4<f32>(0.0);
    let kk0_9 = k4[ki0 * 10u + 9u] * p.scale;
    let vv0_9 = v4[ki0 * 10u + 9u];
    var dk0_9 = vec4<f32>(0.0);
    var dv0_9 = vec4<f32>(0.0);
    let sq1 = r0 + 8u + lane;
    let sc1 = min(sq1, p.s - 1u);
    let ki1 = bh * p.s + sc1;
    let kk1_0 = k4[ki1 * 10u + 0u] * p.scale;
    let vv1_0 = v4[ki1 * 10u + 0u];
    var dk1_0 = vec4<f32>(0.0);
    var dv1_0 = vec4<f32>(0.0);
    let kk1_1 = k4[ki1 * 10u + 1u] * p.scale;
    let vv1_1 = v4[ki1 * 10u + 1u];
    var dk1_1 = vec4<f32>(0.0);
    var dv1_1 = vec4<f32>(0.0);
    let kk1_2 = k4[ki1 * 10u + 2u] * p.scale;
    let vv1_2 = v4[ki1 * 10u + 2u];
    var dk1_2 = vec4<f32>(0.0);
    var dv1_2 = vec4<f32>(0.0);
    let kk1_3 = k4[ki1 * 10u + 3u] * p.scale;
    let vv1_3 = v4[ki1 * 10u + 3u];
    var dk1_3 = vec4<f32>(0.0);
    var dv1_3 = vec4<f32>(0.0);
    let kk1_4 = k4[ki1 * 10u + 4u] * p.scale;
    let vv1_4 = v4[ki1 * 10u + 4u];
    var dk1_4 = vec4<f32>(0.0);
    var dv1_4 = vec4<f32>(0.0);
    let kk1_5 = k4[ki1 * 10u + 5u] * p.scale;
    let vv1_5 = v4[ki1 * 10u + 5u];
    var dk1_5 = vec4<f32>(0.0);
    var dv1_5 = vec4<f32>(0.0);
    let kk1_6 = k4[ki1 * 10u + 6u] * p.scale;
    let vv1_6 = v4[ki1 * 10u + 6u];
    var dk1_6 = vec4<f32>(0.0);
    var dv1_6 = vec4<f32>(0.0);
    let kk1_7 = k4[ki1 * 10u + 7u] * p.scale;
    let vv1_7 = v4[ki1 * 10u + 7u];
    var dk1_7 = vec4<f32>(0.0);
    var dv1_7 = vec4<f32>(0.0);
    let kk1_8 = k4[ki1 * 10u + 8u] * p.scale;
    let vv1_8 = v4[ki1 * 10u + 8u];
    var dk1_8 = vec4<f32>(0.0);
    var dv1_8 = vec4<f32>(0.0);
    let kk1_9 = k4[ki1 * 10u + 9u] * p.scale;
    let vv1_9 = v4[ki1 * 10u + 9u];
    var dk1_9 = vec4<f32>(0.0);
    var dv1_9 = vec4<f32>(0.0);
    var lstart = 0u;
    if (CAUSAL == 1u) { lstart = r0; }
    for (var l0 = lstart; l0 < p.l; l0 += 8u) {
        let ql = bh * p.l + min(l0 + lane, p.l - 1u);
        let lsel = b6[2u * ql];
        let ddl = b6[2u * ql + 1u];
        let ql0 = q4[ql * 10u + 0u];
        let gl0 = o4[ql * 10u + 0u];
        let ql1 = q4[ql * 10u + 1u];
        let gl1 = o4[ql * 10u + 1u];
        let ql2 = q4[ql * 10u + 2u];
        let gl2 = o4[ql * 10u + 2u];
        let ql3 = q4[ql * 10u + 3u];
        let gl3 = o4[ql * 10u + 3u];
        let ql4 = q4[ql * 10u + 4u];
        let gl4 = o4[ql * 10u + 4u];
        let ql5 = q4[ql * 10u + 5u];
        let gl5 = o4[ql * 10u + 5u];
        let ql6 = q4[ql * 10u + 6u];
        let gl6 = o4[ql * 10u + 6u];
        let ql7 = q4[ql * 10u + 7u];
        let gl7 = o4[ql * 10u + 7u];
        let ql8 = q4[ql * 10u + 8u];
        let gl8 = o4[ql * 10u + 8u];
        let ql9 = q4[ql * 10u + 9u];
        let gl9 = o4[ql * 10u + 9u];
        let lse0 = subgroupBroadcast(lsel, 0u);
        let dd0 = subgroupBroadcast(ddl, 0u);
        let q0_0 = subgroupBroadcast(ql0, 0u);
        let g0_0 = subgroupBroadcast(gl0, 0u);
        let q0_1 = subgroupBroadcast(ql1, 0u);
        let g0_1 = subgroupBroadcast(gl1, 0u);
        let q0_2 = subgroupBroadcast(ql2, 0u);
        let g0_2 = subgroupBroadcast(gl2, 0u);
        let q0_3 = subgroupBroadcast(ql3, 0u);
        let g0_3 = subgroupBroadcast(gl3, 0u);
        let q0_4 = subgroupBroadcast(ql4, 0u);
        let g0_4 = subgroupBroadcast(gl4, 0u);
        let q0_5 = subgroupBroadcast(ql5, 0u);
        let g0_5 = subgroupBroadcast(gl5, 0u);
        let q0_6 = subgroupBroadcast(ql6, 0u);
        let g0_6 = subgroupBroadcast(gl6, 0u);
        let q0_7 = subgroupBroadcast(ql7, 0u);
        let g0_7 = subgroupBroadcast(gl7, 0u);
        let q0_8 = subgroupBroadcast(ql8, 0u);
        let g0_8 = subgroupBroadcast(gl8, 0u);
        let q0_9 = subgroupBroadcast(ql9, 0u);
        let g0_9 = subgroupBroadcast(gl9, 0u);
        {
            var sv = q0_0 * kk0_0;
            sv = fma(q0_1, kk0_1, sv);
            sv = fma(q0_2, kk0_2, sv);
            sv = fma(q0_3, kk0_3, sv);
            sv = fma(q0_4, kk0_4, sv);
            sv = fma(q0_5, kk0_5, sv);
            sv = fma(q0_6, kk0_6, sv);
            sv = fma(q0_7, kk0_7, sv);
            sv = fma(q0_8, kk0_8, sv);
            sv = fma(q0_9, kk0_9, sv);
            var dp = g0_0 * vv0_0;
            dp = fma(g0_1, vv0_1, dp);
            dp = fma(g0_2, vv0_2, dp);
            dp = fma(g0_3, vv0_3, dp);
            dp = fma(g0_4, vv0_4, dp);
            dp = fma(g0_5, vv0_5, dp);
            dp = fma(g0_6, vv0_6, dp);
            dp = fma(g0_7, vv0_7, dp);
            dp = fma(g0_8, vv0_8, dp);
            dp = fma(g0_9, vv0_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (l0 + 0u >= p.l || (CAUSAL == 1u && sc0 > l0 + 0u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q0_0, dk0_0);
            dv0_0 = fma(pv, g0_0, dv0_0);
            dk0_1 = fma(ds, q0_1, dk0_1);
            dv0_1 = fma(pv, g0_1, dv0_1);
            dk0_2 = fma(ds, q0_2, dk0_2);
            dv0_2 = fma(pv, g0_2, dv0_2);
            dk0_3 = fma(ds, q0_3, dk0_3);
            dv0_3 = fma(pv, g0_3, dv0_3);
            dk0_4 = fma(ds, q0_4, dk0_4);
            dv0_4 = fma(pv, g0_4, dv0_4);
            dk0_5 = fma(ds, q0_5, dk0_5);
            dv0_5 = fma(pv, g0_5, dv0_5);
            dk0_6 = fma(ds, q0_6, dk0_6);
            dv0_6 = fma(pv, g0_6, dv0_6);
            dk0_7 = fma(ds, q0_7, dk0_7);
            dv0_7 = fma(pv, g0_7, dv0_7);
            dk0_8 = fma(ds, q0_8, dk0_8);
            dv0_8 = fma(pv, g0_8, dv0_8);
            dk0_9 = fma(ds, q0_9, dk0_9);
            dv0_9 = fma(pv, g0_9, dv0_9);
        }
        {
            var sv = q0_0 * kk1_0;
            sv = fma(q0_1, kk1_1, sv);
            sv = fma(q0_2, kk1_2, sv);
            sv = fma(q0_3, kk1_3, sv);
            sv = fma(q0_4, kk1_4, sv);
            sv = fma(q0_5, kk1_5, sv);
            sv = fma(q0_6, kk1_6, sv);
            sv = fma(q0_7, kk1_7, sv);
            sv = fma(q0_8, kk1_8, sv);
            sv = fma(q0_9, kk1_9, sv);
            var dp = g0_0 * vv1_0;
            dp = fma(g0_1, vv1_1, dp);
            dp = fma(g0_2, vv1_2, dp);
            dp = fma(g0_3, vv1_3, dp);
            dp = fma(g0_4, vv1_4, dp);
            dp = fma(g0_5, vv1_5, dp);
            dp = fma(g0_6, vv1_6, dp);
            dp = fma(g0_7, vv1_7, dp);
            dp = fma(g0_8, vv1_8, dp);
            dp = fma(g0_9, vv1_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (l0 + 0u >= p.l || (CAUSAL == 1u && sc1 > l0 + 0u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q0_0, dk1_0);
            dv1_0 = fma(pv, g0_0, dv1_0);
            dk1_1 = fma(ds, q0_1, dk1_1);
            dv1_1 = fma(pv, g0_1, dv1_1);
            dk1_2 = fma(ds, q0_2, dk1_2);
            dv1_2 = fma(pv, g0_2, dv1_2);
            dk1_3 = fma(ds, q0_3, dk1_3);
            dv1_3 = fma(pv, g0_3, dv1_3);
            dk1_4 = fma(ds, q0_4, dk1_4);
            dv1_4 = fma(pv, g0_4, dv1_4);
            dk1_5 = fma(ds, q0_5, dk1_5);
            dv1_5 = fma(pv, g0_5, dv1_5);
            dk1_6 = fma(ds, q0_6, dk1_6);
            dv1_6 = fma(pv, g0_6, dv1_6);
            dk1_7 = fma(ds, q0_7, dk1_7);
            dv1_7 = fma(pv, g0_7, dv1_7);
            dk1_8 = fma(ds, q0_8, dk1_8);
            dv1_8 = fma(pv, g0_8, dv1_8);
            dk1_9 = fma(ds, q0_9, dk1_9);
            dv1_9 = fma(pv, g0_9, dv1_9);
        }
        let lse1 = subgroupBroadcast(lsel, 1u);
        let dd1 = subgroupBroadcast(ddl, 1u);
        let q1_0 = subgroupBroadcast(ql0, 1u);
        let g1_0 = subgroupBroadcast(gl0, 1u);
        let q1_1 = subgroupBroadcast(ql1, 1u);
        let g1_1 = subgroupBroadcast(gl1, 1u);
        let q1_2 = subgroupBroadcast(ql2, 1u);
        let g1_2 = subgroupBroadcast(gl2, 1u);
        let q1_3 = subgroupBroadcast(ql3, 1u);
        let g1_3 = subgroupBroadcast(gl3, 1u);
        let q1_4 = subgroupBroadcast(ql4, 1u);
        let g1_4 = subgroupBroadcast(gl4, 1u);
        let q1_5 = subgroupBroadcast(ql5, 1u);
        let g1_5 = subgroupBroadcast(gl5, 1u);
        let q1_6 = subgroupBroadcast(ql6, 1u);
        let g1_6 = subgroupBroadcast(gl6, 1u);
        let q1_7 = subgroupBroadcast(ql7, 1u);
        let g1_7 = subgroupBroadcast(gl7, 1u);
        let q1_8 = subgroupBroadcast(ql8, 1u);
        let g1_8 = subgroupBroadcast(gl8, 1u);
        let q1_9 = subgroupBroadcast(ql9, 1u);
        let g1_9 = subgroupBroadcast(gl9, 1u);
        {
            var sv = q1_0 * kk0_0;
            sv = fma(q1_1, kk0_1, sv);
            sv = fma(q1_2, kk0_2, sv);
            sv = fma(q1_3, kk0_3, sv);
            sv = fma(q1_4, kk0_4, sv);
            sv = fma(q1_5, kk0_5, sv);
            sv = fma(q1_6, kk0_6, sv);
            sv = fma(q1_7, kk0_7, sv);
            sv = fma(q1_8, kk0_8, sv);
            sv = fma(q1_9, kk0_9, sv);
            var dp = g1_0 * vv0_0;
            dp = fma(g1_1, vv0_1, dp);
            dp = fma(g1_2, vv0_2, dp);
            dp = fma(g1_3, vv0_3, dp);
            dp = fma(g1_4, vv0_4, dp);
            dp = fma(g1_5, vv0_5, dp);
            dp = fma(g1_6, vv0_6, dp);
            dp = fma(g1_7, vv0_7, dp);
            dp = fma(g1_8, vv0_8, dp);
            dp = fma(g1_9, vv0_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (l0 + 1u >= p.l || (CAUSAL == 1u && sc0 > l0 + 1u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q1_0, dk0_0);
            dv0_0 = fma(pv, g1_0, dv0_0);
            dk0_1 = fma(ds, q1_1, dk0_1);
            dv0_1 = fma(pv, g1_1, dv0_1);
            dk0_2 = fma(ds, q1_2, dk0_2);
            dv0_2 = fma(pv, g1_2, dv0_2);
            dk0_3 = fma(ds, q1_3, dk0_3);
            dv0_3 = fma(pv, g1_3, dv0_3);
            dk0_4 = fma(ds, q1_4, dk0_4);
            dv0_4 = fma(pv, g1_4, dv0_4);
            dk0_5 = fma(ds, q1_5, dk0_5);
            dv0_5 = fma(pv, g1_5, dv0_5);
            dk0_6 = fma(ds, q1_6, dk0_6);
            dv0_6 = fma(pv, g1_6, dv0_6);
            dk0_7 = fma(ds, q1_7, dk0_7);
            dv0_7 = fma(pv, g1_7, dv0_7);
            dk0_8 = fma(ds, q1_8, dk0_8);
            dv0_8 = fma(pv, g1_8, dv0_8);
            dk0_9 = fma(ds, q1_9, dk0_9);
            dv0_9 = fma(pv, g1_9, dv0_9);
        }
        {
            var sv = q1_0 * kk1_0;
            sv = fma(q1_1, kk1_1, sv);
            sv = fma(q1_2, kk1_2, sv);
            sv = fma(q1_3, kk1_3, sv);
            sv = fma(q1_4, kk1_4, sv);
            sv = fma(q1_5, kk1_5, sv);
            sv = fma(q1_6, kk1_6, sv);
            sv = fma(q1_7, kk1_7, sv);
            sv = fma(q1_8, kk1_8, sv);
            sv = fma(q1_9, kk1_9, sv);
            var dp = g1_0 * vv1_0;
            dp = fma(g1_1, vv1_1, dp);
            dp = fma(g1_2, vv1_2, dp);
            dp = fma(g1_3, vv1_3, dp);
            dp = fma(g1_4, vv1_4, dp);
            dp = fma(g1_5, vv1_5, dp);
            dp = fma(g1_6, vv1_6, dp);
            dp = fma(g1_7, vv1_7, dp);
            dp = fma(g1_8, vv1_8, dp);
            dp = fma(g1_9, vv1_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (l0 + 1u >= p.l || (CAUSAL == 1u && sc1 > l0 + 1u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q1_0, dk1_0);
            dv1_0 = fma(pv, g1_0, dv1_0);
            dk1_1 = fma(ds, q1_1, dk1_1);
            dv1_1 = fma(pv, g1_1, dv1_1);
            dk1_2 = fma(ds, q1_2, dk1_2);
            dv1_2 = fma(pv, g1_2, dv1_2);
            dk1_3 = fma(ds, q1_3, dk1_3);
            dv1_3 = fma(pv, g1_3, dv1_3);
            dk1_4 = fma(ds, q1_4, dk1_4);
            dv1_4 = fma(pv, g1_4, dv1_4);
            dk1_5 = fma(ds, q1_5, dk1_5);
            dv1_5 = fma(pv, g1_5, dv1_5);
            dk1_6 = fma(ds, q1_6, dk1_6);
            dv1_6 = fma(pv, g1_6, dv1_6);
            dk1_7 = fma(ds, q1_7, dk1_7);
            dv1_7 = fma(pv, g1_7, dv1_7);
            dk1_8 = fma(ds, q1_8, dk1_8);
            dv1_8 = fma(pv, g1_8, dv1_8);
            dk1_9 = fma(ds, q1_9, dk1_9);
            dv1_9 = fma(pv, g1_9, dv1_9);
        }
        let lse2 = subgroupBroadcast(lsel, 2u);
        let dd2 = subgroupBroadcast(ddl, 2u);
        let q2_0 = subgroupBroadcast(ql0, 2u);
        let g2_0 = subgroupBroadcast(gl0, 2u);
        let q2_1 = subgroupBroadcast(ql1, 2u);
        let g2_1 = subgroupBroadcast(gl1, 2u);
        let q2_2 = subgroupBroadcast(ql2, 2u);
        let g2_2 = subgroupBroadcast(gl2, 2u);
        let q2_3 = subgroupBroadcast(ql3, 2u);
        let g2_3 = subgroupBroadcast(gl3, 2u);
        let q2_4 = subgroupBroadcast(ql4, 2u);
        let g2_4 = subgroupBroadcast(gl4, 2u);
        let q2_5 = subgroupBroadcast(ql5, 2u);
        let g2_5 = subgroupBroadcast(gl5, 2u);
        let q2_6 = subgroupBroadcast(ql6, 2u);
        let g2_6 = subgroupBroadcast(gl6, 2u);
        let q2_7 = subgroupBroadcast(ql7, 2u);
        let g2_7 = subgroupBroadcast(gl7, 2u);
        let q2_8 = subgroupBroadcast(ql8, 2u);
        let g2_8 = subgroupBroadcast(gl8, 2u);
        let q2_9 = subgroupBroadcast(ql9, 2u);
        let g2_9 = subgroupBroadcast(gl9, 2u);
        {
            var sv = q2_0 * kk0_0;
            sv = fma(q2_1, kk0_1, sv);
            sv = fma(q2_2, kk0_2, sv);
            sv = fma(q2_3, kk0_3, sv);
            sv = fma(q2_4, kk0_4, sv);
            sv = fma(q2_5, kk0_5, sv);
            sv = fma(q2_6, kk0_6, sv);
            sv = fma(q2_7, kk0_7, sv);
            sv = fma(q2_8, kk0_8, sv);
            sv = fma(q2_9, kk0_9, sv);
            var dp = g2_0 * vv0_0;
            dp = fma(g2_1, vv0_1, dp);
            dp = fma(g2_2, vv0_2, dp);
            dp = fma(g2_3, vv0_3, dp);
            dp = fma(g2_4, vv0_4, dp);
            dp = fma(g2_5, vv0_5, dp);
            dp = fma(g2_6, vv0_6, dp);
            dp = fma(g2_7, vv0_7, dp);
            dp = fma(g2_8, vv0_8, dp);
            dp = fma(g2_9, vv0_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse2);
            if (l0 + 2u >= p.l || (CAUSAL == 1u && sc0 > l0 + 2u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd2) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q2_0, dk0_0);
            dv0_0 = fma(pv, g2_0, dv0_0);
            dk0_1 = fma(ds, q2_1, dk0_1);
            dv0_1 = fma(pv, g2_1, dv0_1);
            dk0_2 = fma(ds, q2_2, dk0_2);
            dv0_2 = fma(pv, g2_2, dv0_2);
            dk0_3 = fma(ds, q2_3, dk0_3);
            dv0_3 = fma(pv, g2_3, dv0_3);
            dk0_4 = fma(ds, q2_4, dk0_4);
            dv0_4 = fma(pv, g2_4, dv0_4);
            dk0_5 = fma(ds, q2_5, dk0_5);
            dv0_5 = fma(pv, g2_5, dv0_5);
            dk0_6 = fma(ds, q2_6, dk0_6);
            dv0_6 = fma(pv, g2_6, dv0_6);
            dk0_7 = fma(ds, q2_7, dk0_7);
            dv0_7 = fma(pv, g2_7, dv0_7);
            dk0_8 = fma(ds, q2_8, dk0_8);
            dv0_8 = fma(pv, g2_8, dv0_8);
            dk0_9 = fma(ds, q2_9, dk0_9);
            dv0_9 = fma(pv, g2_9, dv0_9);
        }
        {
            var sv = q2_0 * kk1_0;
            sv = fma(q2_1, kk1_1, sv);
            sv = fma(q2_2, kk1_2, sv);
            sv = fma(q2_3, kk1_3, sv);
            sv = fma(q2_4, kk1_4, sv);
            sv = fma(q2_5, kk1_5, sv);
            sv = fma(q2_6, kk1_6, sv);
            sv = fma(q2_7, kk1_7, sv);
            sv = fma(q2_8, kk1_8, sv);
            sv = fma(q2_9, kk1_9, sv);
            var dp = g2_0 * vv1_0;
            dp = fma(g2_1, vv1_1, dp);
            dp = fma(g2_2, vv1_2, dp);
            dp = fma(g2_3, vv1_3, dp);
            dp = fma(g2_4, vv1_4, dp);
            dp = fma(g2_5, vv1_5, dp);
            dp = fma(g2_6, vv1_6, dp);
            dp = fma(g2_7, vv1_7, dp);
            dp = fma(g2_8, vv1_8, dp);
            dp = fma(g2_9, vv1_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse2);
            if (l0 + 2u >= p.l || (CAUSAL == 1u && sc1 > l0 + 2u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd2) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q2_0, dk1_0);
            dv1_0 = fma(pv, g2_0, dv1_0);
            dk1_1 = fma(ds, q2_1, dk1_1);
            dv1_1 = fma(pv, g2_1, dv1_1);
            dk1_2 = fma(ds, q2_2, dk1_2);
            dv1_2 = fma(pv, g2_2, dv1_2);
            dk1_3 = fma(ds, q2_3, dk1_3);
            dv1_3 = fma(pv, g2_3, dv1_3);
            dk1_4 = fma(ds, q2_4, dk1_4);
            dv1_4 = fma(pv, g2_4, dv1_4);
            dk1_5 = fma(ds, q2_5, dk1_5);
            dv1_5 = fma(pv, g2_5, dv1_5);
            dk1_6 = fma(ds, q2_6, dk1_6);
            dv1_6 = fma(pv, g2_6, dv1_6);
            dk1_7 = fma(ds, q2_7, dk1_7);
            dv1_7 = fma(pv, g2_7, dv1_7);
            dk1_8 = fma(ds, q2_8, dk1_8);
            dv1_8 = fma(pv, g2_8, dv1_8);
            dk1_9 = fma(ds, q2_9, dk1_9);
            dv1_9 = fma(pv, g2_9, dv1_9);
        }
        let lse3 = subgroupBroadcast(lsel, 3u);
        let dd3 = subgroupBroadcast(ddl, 3u);
        let q3_0 = subgroupBroadcast(ql0, 3u);
        let g3_0 = subgroupBroadcast(gl0, 3u);
        let q3_1 = subgroupBroadcast(ql1, 3u);
        let g3_1 = subgroupBroadcast(gl1, 3u);
        let q3_2 = subgroupBroadcast(ql2, 3u);
        let g3_2 = subgroupBroadcast(gl2, 3u);
        let q3_3 = subgroupBroadcast(ql3, 3u);
        let g3_3 = subgroupBroadcast(gl3, 3u);
        let q3_4 = subgroupBroadcast(ql4, 3u);
        let g3_4 = subgroupBroadcast(gl4, 3u);
        let q3_5 = subgroupBroadcast(ql5, 3u);
        let g3_5 = subgroupBroadcast(gl5, 3u);
        let q3_6 = subgroupBroadcast(ql6, 3u);
        let g3_6 = subgroupBroadcast(gl6, 3u);
        let q3_7 = subgroupBroadcast(ql7, 3u);
        let g3_7 = subgroupBroadcast(gl7, 3u);
        let q3_8 = subgroupBroadcast(ql8, 3u);
        let g3_8 = subgroupBroadcast(gl8, 3u);
        let q3_9 = subgroupBroadcast(ql9, 3u);
        let g3_9 = subgroupBroadcast(gl9, 3u);
        {
            var sv = q3_0 * kk0_0;
            sv = fma(q3_1, kk0_1, sv);
            sv = fma(q3_2, kk0_2, sv);
            sv = fma(q3_3, kk0_3, sv);
            sv = fma(q3_4, kk0_4, sv);
            sv = fma(q3_5, kk0_5, sv);
            sv = fma(q3_6, kk0_6, sv);
            sv = fma(q3_7, kk0_7, sv);
            sv = fma(q3_8, kk0_8, sv);
            sv = fma(q3_9, kk0_9, sv);
            var dp = g3_0 * vv0_0;
            dp = fma(g3_1, vv0_1, dp);
            dp = fma(g3_2, vv0_2, dp);
            dp = fma(g3_3, vv0_3, dp);
            dp = fma(g3_4, vv0_4, dp);
            dp = fma(g3_5, vv0_5, dp);
            dp = fma(g3_6, vv0_6, dp);
            dp = fma(g3_7, vv0_7, dp);
            dp = fma(g3_8, vv0_8, dp);
            dp = fma(g3_9, vv0_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse3);
            if (l0 + 3u >= p.l || (CAUSAL == 1u && sc0 > l0 + 3u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd3) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q3_0, dk0_0);
            dv0_0 = fma(pv, g3_0, dv0_0);
            dk0_1 = fma(ds, q3_1, dk0_1);
            dv0_1 = fma(pv, g3_1, dv0_1);
            dk0_2 = fma(ds, q3_2, dk0_2);
            dv0_2 = fma(pv, g3_2, dv0_2);
            dk0_3 = fma(ds, q3_3, dk0_3);
            dv0_3 = fma(pv, g3_3, dv0_3);
            dk0_4 = fma(ds, q3_4, dk0_4);
            dv0_4 = fma(pv, g3_4, dv0_4);
            dk0_5 = fma(ds, q3_5, dk0_5);
            dv0_5 = fma(pv, g3_5, dv0_5);
            dk0_6 = fma(ds, q3_6, dk0_6);
            dv0_6 = fma(pv, g3_6, dv0_6);
            dk0_7 = fma(ds, q3_7, dk0_7);
            dv0_7 = fma(pv, g3_7, dv0_7);
            dk0_8 = fma(ds, q3_8, dk0_8);
            dv0_8 = fma(pv, g3_8, dv0_8);
            dk0_9 = fma(ds, q3_9, dk0_9);
            dv0_9 = fma(pv, g3_9, dv0_9);
        }
        {
            var sv = q3_0 * kk1_0;
            sv = fma(q3_1, kk1_1, sv);
            sv = fma(q3_2, kk1_2, sv);
            sv = fma(q3_3, kk1_3, sv);
            sv = fma(q3_4, kk1_4, sv);
            sv = fma(q3_5, kk1_5, sv);
            sv = fma(q3_6, kk1_6, sv);
            sv = fma(q3_7, kk1_7, sv);
            sv = fma(q3_8, kk1_8, sv);
            sv = fma(q3_9, kk1_9, sv);
            var dp = g3_0 * vv1_0;
            dp = fma(g3_1, vv1_1, dp);
            dp = fma(g3_2, vv1_2, dp);
            dp = fma(g3_3, vv1_3, dp);
            dp = fma(g3_4, vv1_4, dp);
            dp = fma(g3_5, vv1_5, dp);
            dp = fma(g3_6, vv1_6, dp);
            dp = fma(g3_7, vv1_7, dp);
            dp = fma(g3_8, vv1_8, dp);
            dp = fma(g3_9, vv1_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse3);
            if (l0 + 3u >= p.l || (CAUSAL == 1u && sc1 > l0 + 3u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd3) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q3_0, dk1_0);
            dv1_0 = fma(pv, g3_0, dv1_0);
            dk1_1 = fma(ds, q3_1, dk1_1);
            dv1_1 = fma(pv, g3_1, dv1_1);
            dk1_2 = fma(ds, q3_2, dk1_2);
            dv1_2 = fma(pv, g3_2, dv1_2);
            dk1_3 = fma(ds, q3_3, dk1_3);
            dv1_3 = fma(pv, g3_3, dv1_3);
            dk1_4 = fma(ds, q3_4, dk1_4);
            dv1_4 = fma(pv, g3_4, dv1_4);
            dk1_5 = fma(ds, q3_5, dk1_5);
            dv1_5 = fma(pv, g3_5, dv1_5);
            dk1_6 = fma(ds, q3_6, dk1_6);
            dv1_6 = fma(pv, g3_6, dv1_6);
            dk1_7 = fma(ds, q3_7, dk1_7);
            dv1_7 = fma(pv, g3_7, dv1_7);
            dk1_8 = fma(ds, q3_8, dk1_8);
            dv1_8 = fma(pv, g3_8, dv1_8);
            dk1_9 = fma(ds, q3_9, dk1_9);
            dv1_9 = fma(pv, g3_9, dv1_9);
        }
        let lse4 = subgroupBroadcast(lsel, 4u);
        let dd4 = subgroupBroadcast(ddl, 4u);
        let q4_0 = subgroupBroadcast(ql0, 4u);
        let g4_0 = subgroupBroadcast(gl0, 4u);
        let q4_1 = subgroupBroadcast(ql1, 4u);
        let g4_1 = subgroupBroadcast(gl1, 4u);
        let q4_2 = subgroupBroadcast(ql2, 4u);
        let g4_2 = subgroupBroadcast(gl2, 4u);
        let q4_3 = subgroupBroadcast(ql3, 4u);
        let g4_3 = subgroupBroadcast(gl3, 4u);
        let q4_4 = subgroupBroadcast(ql4, 4u);
        let g4_4 = subgroupBroadcast(gl4, 4u);
        let q4_5 = subgroupBroadcast(ql5, 4u);
        let g4_5 = subgroupBroadcast(gl5, 4u);
        let q4_6 = subgroupBroadcast(ql6, 4u);
        let g4_6 = subgroupBroadcast(gl6, 4u);
        let q4_7 = subgroupBroadcast(ql7, 4u);
        let g4_7 = subgroupBroadcast(gl7, 4u);
        let q4_8 = subgroupBroadcast(ql8, 4u);
        let g4_8 = subgroupBroadcast(gl8, 4u);
        let q4_9 = subgroupBroadcast(ql9, 4u);
        let g4_9 = subgroupBroadcast(gl9, 4u);
        {
            var sv = q4_0 * kk0_0;
            sv = fma(q4_1, kk0_1, sv);
            sv = fma(q4_2, kk0_2, sv);
            sv = fma(q4_3, kk0_3, sv);
            sv = fma(q4_4, kk0_4, sv);
            sv = fma(q4_5, kk0_5, sv);
            sv = fma(q4_6, kk0_6, sv);
            sv = fma(q4_7, kk0_7, sv);
            sv = fma(q4_8, kk0_8, sv);
            sv = fma(q4_9, kk0_9, sv);
            var dp = g4_0 * vv0_0;
            dp = fma(g4_1, vv0_1, dp);
            dp = fma(g4_2, vv0_2, dp);
            dp = fma(g4_3, vv0_3, dp);
            dp = fma(g4_4, vv0_4, dp);
            dp = fma(g4_5, vv0_5, dp);
            dp = fma(g4_6, vv0_6, dp);
            dp = fma(g4_7, vv0_7, dp);
            dp = fma(g4_8, vv0_8, dp);
            dp = fma(g4_9, vv0_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse4);
            if (l0 + 4u >= p.l || (CAUSAL == 1u && sc0 > l0 + 4u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd4) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q4_0, dk0_0);
            dv0_0 = fma(pv, g4_0, dv0_0);
            dk0_1 = fma(ds, q4_1, dk0_1);
            dv0_1 = fma(pv, g4_1, dv0_1);
            dk0_2 = fma(ds, q4_2, dk0_2);
            dv0_2 = fma(pv, g4_2, dv0_2);
            dk0_3 = fma(ds, q4_3, dk0_3);
            dv0_3 = fma(pv, g4_3, dv0_3);
            dk0_4 = fma(ds, q4_4, dk0_4);
            dv0_4 = fma(pv, g4_4, dv0_4);
            dk0_5 = fma(ds, q4_5, dk0_5);
            dv0_5 = fma(pv, g4_5, dv0_5);
            dk0_6 = fma(ds, q4_6, dk0_6);
            dv0_6 = fma(pv, g4_6, dv0_6);
            dk0_7 = fma(ds, q4_7, dk0_7);
            dv0_7 = fma(pv, g4_7, dv0_7);
            dk0_8 = fma(ds, q4_8, dk0_8);
            dv0_8 = fma(pv, g4_8, dv0_8);
            dk0_9 = fma(ds, q4_9, dk0_9);
            dv0_9 = fma(pv, g4_9, dv0_9);
        }
        {
            var sv = q4_0 * kk1_0;
            sv = fma(q4_1, kk1_1, sv);
            sv = fma(q4_2, kk1_2, sv);
            sv = fma(q4_3, kk1_3, sv);
            sv = fma(q4_4, kk1_4, sv);
            sv = fma(q4_5, kk1_5, sv);
            sv = fma(q4_6, kk1_6, sv);
            sv = fma(q4_7, kk1_7, sv);
            sv = fma(q4_8, kk1_8, sv);
            sv = fma(q4_9, kk1_9, sv);
            var dp = g4_0 * vv1_0;
            dp = fma(g4_1, vv1_1, dp);
            dp = fma(g4_2, vv1_2, dp);
            dp = fma(g4_3, vv1_3, dp);
            dp = fma(g4_4, vv1_4, dp);
            dp = fma(g4_5, vv1_5, dp);
            dp = fma(g4_6, vv1_6, dp);
            dp = fma(g4_7, vv1_7, dp);
            dp = fma(g4_8, vv1_8, dp);
            dp = fma(g4_9, vv1_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse4);
            if (l0 + 4u >= p.l || (CAUSAL == 1u && sc1 > l0 + 4u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd4) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q4_0, dk1_0);
            dv1_0 = fma(pv, g4_0, dv1_0);
            dk1_1 = fma(ds, q4_1, dk1_1);
            dv1_1 = fma(pv, g4_1, dv1_1);
            dk1_2 = fma(ds, q4_2, dk1_2);
            dv1_2 = fma(pv, g4_2, dv1_2);
            dk1_3 = fma(ds, q4_3, dk1_3);
            dv1_3 = fma(pv, g4_3, dv1_3);
            dk1_4 = fma(ds, q4_4, dk1_4);
            dv1_4 = fma(pv, g4_4, dv1_4);
            dk1_5 = fma(ds, q4_5, dk1_5);
            dv1_5 = fma(pv, g4_5, dv1_5);
            dk1_6 = fma(ds, q4_6, dk1_6);
            dv1_6 = fma(pv, g4_6, dv1_6);
            dk1_7 = fma(ds, q4_7, dk1_7);
            dv1_7 = fma(pv, g4_7, dv1_7);
            dk1_8 = fma(ds, q4_8, dk1_8);
            dv1_8 = fma(pv, g4_8, dv1_8);
            dk1_9 = fma(ds, q4_9, dk1_9);
            dv1_9 = fma(pv, g4_9, dv1_9);
        }
        let lse5 = subgroupBroadcast(lsel, 5u);
        let dd5 = subgroupBroadcast(ddl, 5u);
        let q5_0 = subgroupBroadcast(ql0, 5u);
        let g5_0 = subgroupBroadcast(gl0, 5u);
        let q5_1 = subgroupBroadcast(ql1, 5u);
        let g5_1 = subgroupBroadcast(gl1, 5u);
        let q5_2 = subgroupBroadcast(ql2, 5u);
        let g5_2 = subgroupBroadcast(gl2, 5u);
        let q5_3 = subgroupBroadcast(ql3, 5u);
        let g5_3 = subgroupBroadcast(gl3, 5u);
        let q5_4 = subgroupBroadcast(ql4, 5u);
        let g5_4 = subgroupBroadcast(gl4, 5u);
        let q5_5 = subgroupBroadcast(ql5, 5u);
        let g5_5 = subgroupBroadcast(gl5, 5u);
        let q5_6 = subgroupBroadcast(ql6, 5u);
        let g5_6 = subgroupBroadcast(gl6, 5u);
        let q5_7 = subgroupBroadcast(ql7, 5u);
        let g5_7 = subgroupBroadcast(gl7, 5u);
        let q5_8 = subgroupBroadcast(ql8, 5u);
        let g5_8 = subgroupBroadcast(gl8, 5u);
        let q5_9 = subgroupBroadcast(ql9, 5u);
        let g5_9 = subgroupBroadcast(gl9, 5u);
        {
            var sv = q5_0 * kk0_0;
            sv = fma(q5_1, kk0_1, sv);
            sv = fma(q5_2, kk0_2, sv);
            sv = fma(q5_3, kk0_3, sv);
            sv = fma(q5_4, kk0_4, sv);
            sv = fma(q5_5, kk0_5, sv);
            sv = fma(q5_6, kk0_6, sv);
            sv = fma(q5_7, kk0_7, sv);
            sv = fma(q5_8, kk0_8, sv);
            sv = fma(q5_9, kk0_9, sv);
            var dp = g5_0 * vv0_0;
            dp = fma(g5_1, vv0_1, dp);
            dp = fma(g5_2, vv0_2, dp);
            dp = fma(g5_3, vv0_3, dp);
            dp = fma(g5_4, vv0_4, dp);
            dp = fma(g5_5, vv0_5, dp);
            dp = fma(g5_6, vv0_6, dp);
            dp = fma(g5_7, vv0_7, dp);
            dp = fma(g5_8, vv0_8, dp);
            dp = fma(g5_9, vv0_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse5);
            if (l0 + 5u >= p.l || (CAUSAL == 1u && sc0 > l0 + 5u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd5) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q5_0, dk0_0);
            dv0_0 = fma(pv, g5_0, dv0_0);
            dk0_1 = fma(ds, q5_1, dk0_1);
            dv0_1 = fma(pv, g5_1, dv0_1);
            dk0_2 = fma(ds, q5_2, dk0_2);
            dv0_2 = fma(pv, g5_2, dv0_2);
            dk0_3 = fma(ds, q5_3, dk0_3);
            dv0_3 = fma(pv, g5_3, dv0_3);
            dk0_4 = fma(ds, q5_4, dk0_4);
            dv0_4 = fma(pv, g5_4, dv0_4);
            dk0_5 = fma(ds, q5_5, dk0_5);
            dv0_5 = fma(pv, g5_5, dv0_5);
            dk0_6 = fma(ds, q5_6, dk0_6);
            dv0_6 = fma(pv, g5_6, dv0_6);
            dk0_7 = fma(ds, q5_7, dk0_7);
            dv0_7 = fma(pv, g5_7, dv0_7);
            dk0_8 = fma(ds, q5_8, dk0_8);
            dv0_8 = fma(pv, g5_8, dv0_8);
            dk0_9 = fma(ds, q5_9, dk0_9);
            dv0_9 = fma(pv, g5_9, dv0_9);
        }
        {
            var sv = q5_0 * kk1_0;
            sv = fma(q5_1, kk1_1, sv);
            sv = fma(q5_2, kk1_2, sv);
            sv = fma(q5_3, kk1_3, sv);
            sv = fma(q5_4, kk1_4, sv);
            sv = fma(q5_5, kk1_5, sv);
            sv = fma(q5_6, kk1_6, sv);
            sv = fma(q5_7, kk1_7, sv);
            sv = fma(q5_8, kk1_8, sv);
            sv = fma(q5_9, kk1_9, sv);
            var dp = g5_0 * vv1_0;
            dp = fma(g5_1, vv1_1, dp);
            dp = fma(g5_2, vv1_2, dp);
            dp = fma(g5_3, vv1_3, dp);
            dp = fma(g5_4, vv1_4, dp);
            dp = fma(g5_5, vv1_5, dp);
            dp = fma(g5_6, vv1_6, dp);
            dp = fma(g5_7, vv1_7, dp);
            dp = fma(g5_8, vv1_8, dp);
            dp = fma(g5_9, vv1_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse5);
            if (l0 + 5u >= p.l || (CAUSAL == 1u && sc1 > l0 + 5u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd5) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q5_0, dk1_0);
            dv1_0 = fma(pv, g5_0, dv1_0);
            dk1_1 = fma(ds, q5_1, dk1_1);
            dv1_1 = fma(pv, g5_1, dv1_1);
            dk1_2 = fma(ds, q5_2, dk1_2);
            dv1_2 = fma(pv, g5_2, dv1_2);
            dk1_3 = fma(ds, q5_3, dk1_3);
            dv1_3 = fma(pv, g5_3, dv1_3);
            dk1_4 = fma(ds, q5_4, dk1_4);
            dv1_4 = fma(pv, g5_4, dv1_4);
            dk1_5 = fma(ds, q5_5, dk1_5);
            dv1_5 = fma(pv, g5_5, dv1_5);
            dk1_6 = fma(ds, q5_6, dk1_6);
            dv1_6 = fma(pv, g5_6, dv1_6);
            dk1_7 = fma(ds, q5_7, dk1_7);
            dv1_7 = fma(pv, g5_7, dv1_7);
            dk1_8 = fma(ds, q5_8, dk1_8);
            dv1_8 = fma(pv, g5_8, dv1_8);
            dk1_9 = fma(ds, q5_9, dk1_9);
            dv1_9 = fma(pv, g5_9, dv1_9);
        }
        let lse6 = subgroupBroadcast(lsel, 6u);
        let dd6 = subgroupBroadcast(ddl, 6u);
        let q6_0 = subgroupBroadcast(ql0, 6u);
        let g6_0 = subgroupBroadcast(gl0, 6u);
        let q6_1 = subgroupBroadcast(ql1, 6u);
        let g6_1 = subgroupBroadcast(gl1, 6u);
        let q6_2 = subgroupBroadcast(ql2, 6u);
        let g6_2 = subgroupBroadcast(gl2, 6u);
        let q6_3 = subgroupBroadcast(ql3, 6u);
        let g6_3 = subgroupBroadcast(gl3, 6u);
        let q6_4 = subgroupBroadcast(ql4, 6u);
        let g6_4 = subgroupBroadcast(gl4, 6u);
        let q6_5 = subgroupBroadcast(ql5, 6u);
        let g6_5 = subgroupBroadcast(gl5, 6u);
        let q6_6 = subgroupBroadcast(ql6, 6u);
        let g6_6 = subgroupBroadcast(gl6, 6u);
        let q6_7 = subgroupBroadcast(ql7, 6u);
        let g6_7 = subgroupBroadcast(gl7, 6u);
        let q6_8 = subgroupBroadcast(ql8, 6u);
        let g6_8 = subgroupBroadcast(gl8, 6u);
        let q6_9 = subgroupBroadcast(ql9, 6u);
        let g6_9 = subgroupBroadcast(gl9, 6u);
        {
            var sv = q6_0 * kk0_0;
            sv = fma(q6_1, kk0_1, sv);
            sv = fma(q6_2, kk0_2, sv);
            sv = fma(q6_3, kk0_3, sv);
            sv = fma(q6_4, kk0_4, sv);
            sv = fma(q6_5, kk0_5, sv);
            sv = fma(q6_6, kk0_6, sv);
            sv = fma(q6_7, kk0_7, sv);
            sv = fma(q6_8, kk0_8, sv);
            sv = fma(q6_9, kk0_9, sv);
            var dp = g6_0 * vv0_0;
            dp = fma(g6_1, vv0_1, dp);
            dp = fma(g6_2, vv0_2, dp);
            dp = fma(g6_3, vv0_3, dp);
            dp = fma(g6_4, vv0_4, dp);
            dp = fma(g6_5, vv0_5, dp);
            dp = fma(g6_6, vv0_6, dp);
            dp = fma(g6_7, vv0_7, dp);
            dp = fma(g6_8, vv0_8, dp);
            dp = fma(g6_9, vv0_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse6);
            if (l0 + 6u >= p.l || (CAUSAL == 1u && sc0 > l0 + 6u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd6) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q6_0, dk0_0);
            dv0_0 = fma(pv, g6_0, dv0_0);
            dk0_1 = fma(ds, q6_1, dk0_1);
            dv0_1 = fma(pv, g6_1, dv0_1);
            dk0_2 = fma(ds, q6_2, dk0_2);
            dv0_2 = fma(pv, g6_2, dv0_2);
            dk0_3 = fma(ds, q6_3, dk0_3);
            dv0_3 = fma(pv, g6_3, dv0_3);
            dk0_4 = fma(ds, q6_4, dk0_4);
            dv0_4 = fma(pv, g6_4, dv0_4);
            dk0_5 = fma(ds, q6_5, dk0_5);
            dv0_5 = fma(pv, g6_5, dv0_5);
            dk0_6 = fma(ds, q6_6, dk0_6);
            dv0_6 = fma(pv, g6_6, dv0_6);
            dk0_7 = fma(ds, q6_7, dk0_7);
            dv0_7 = fma(pv, g6_7, dv0_7);
            dk0_8 = fma(ds, q6_8, dk0_8);
            dv0_8 = fma(pv, g6_8, dv0_8);
            dk0_9 = fma(ds, q6_9, dk0_9);
            dv0_9 = fma(pv, g6_9, dv0_9);
        }
        {
            var sv = q6_0 * kk1_0;
            sv = fma(q6_1, kk1_1, sv);
            sv = fma(q6_2, kk1_2, sv);
            sv = fma(q6_3, kk1_3, sv);
            sv = fma(q6_4, kk1_4, sv);
            sv = fma(q6_5, kk1_5, sv);
            sv = fma(q6_6, kk1_6, sv);
            sv = fma(q6_7, kk1_7, sv);
            sv = fma(q6_8, kk1_8, sv);
            sv = fma(q6_9, kk1_9, sv);
            var dp = g6_0 * vv1_0;
            dp = fma(g6_1, vv1_1, dp);
            dp = fma(g6_2, vv1_2, dp);
            dp = fma(g6_3, vv1_3, dp);
            dp = fma(g6_4, vv1_4, dp);
            dp = fma(g6_5, vv1_5, dp);
            dp = fma(g6_6, vv1_6, dp);
            dp = fma(g6_7, vv1_7, dp);
            dp = fma(g6_8, vv1_8, dp);
            dp = fma(g6_9, vv1_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse6);
            if (l0 + 6u >= p.l || (CAUSAL == 1u && sc1 > l0 + 6u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd6) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q6_0, dk1_0);
            dv1_0 = fma(pv, g6_0, dv1_0);
            dk1_1 = fma(ds, q6_1, dk1_1);
            dv1_1 = fma(pv, g6_1, dv1_1);
            dk1_2 = fma(ds, q6_2, dk1_2);
            dv1_2 = fma(pv, g6_2, dv1_2);
            dk1_3 = fma(ds, q6_3, dk1_3);
            dv1_3 = fma(pv, g6_3, dv1_3);
            dk1_4 = fma(ds, q6_4, dk1_4);
            dv1_4 = fma(pv, g6_4, dv1_4);
            dk1_5 = fma(ds, q6_5, dk1_5);
            dv1_5 = fma(pv, g6_5, dv1_5);
            dk1_6 = fma(ds, q6_6, dk1_6);
            dv1_6 = fma(pv, g6_6, dv1_6);
            dk1_7 = fma(ds, q6_7, dk1_7);
            dv1_7 = fma(pv, g6_7, dv1_7);
            dk1_8 = fma(ds, q6_8, dk1_8);
            dv1_8 = fma(pv, g6_8, dv1_8);
            dk1_9 = fma(ds, q6_9, dk1_9);
            dv1_9 = fma(pv, g6_9, dv1_9);
        }
        let lse7 = subgroupBroadcast(lsel, 7u);
        let dd7 = subgroupBroadcast(ddl, 7u);
        let q7_0 = subgroupBroadcast(ql0, 7u);
        let g7_0 = subgroupBroadcast(gl0, 7u);
        let q7_1 = subgroupBroadcast(ql1, 7u);
        let g7_1 = subgroupBroadcast(gl1, 7u);
        let q7_2 = subgroupBroadcast(ql2, 7u);
        let g7_2 = subgroupBroadcast(gl2, 7u);
        let q7_3 = subgroupBroadcast(ql3, 7u);
        let g7_3 = subgroupBroadcast(gl3, 7u);
        let q7_4 = subgroupBroadcast(ql4, 7u);
        let g7_4 = subgroupBroadcast(gl4, 7u);
        let q7_5 = subgroupBroadcast(ql5, 7u);
        let g7_5 = subgroupBroadcast(gl5, 7u);
        let q7_6 = subgroupBroadcast(ql6, 7u);
        let g7_6 = subgroupBroadcast(gl6, 7u);
        let q7_7 = subgroupBroadcast(ql7, 7u);
        let g7_7 = subgroupBroadcast(gl7, 7u);
        let q7_8 = subgroupBroadcast(ql8, 7u);
        let g7_8 = subgroupBroadcast(gl8, 7u);
        let q7_9 = subgroupBroadcast(ql9, 7u);
        let g7_9 = subgroupBroadcast(gl9, 7u);
        {
            var sv = q7_0 * kk0_0;
            sv = fma(q7_1, kk0_1, sv);
            sv = fma(q7_2, kk0_2, sv);
            sv = fma(q7_3, kk0_3, sv);
            sv = fma(q7_4, kk0_4, sv);
            sv = fma(q7_5, kk0_5, sv);
            sv = fma(q7_6, kk0_6, sv);
            sv = fma(q7_7, kk0_7, sv);
            sv = fma(q7_8, kk0_8, sv);
            sv = fma(q7_9, kk0_9, sv);
            var dp = g7_0 * vv0_0;
            dp = fma(g7_1, vv0_1, dp);
            dp = fma(g7_2, vv0_2, dp);
            dp = fma(g7_3, vv0_3, dp);
            dp = fma(g7_4, vv0_4, dp);
            dp = fma(g7_5, vv0_5, dp);
            dp = fma(g7_6, vv0_6, dp);
            dp = fma(g7_7, vv0_7, dp);
            dp = fma(g7_8, vv0_8, dp);
            dp = fma(g7_9, vv0_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse7);
            if (l0 + 7u >= p.l || (CAUSAL == 1u && sc0 > l0 + 7u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd7) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q7_0, dk0_0);
            dv0_0 = fma(pv, g7_0, dv0_0);
            dk0_1 = fma(ds, q7_1, dk0_1);
            dv0_1 = fma(pv, g7_1, dv0_1);
            dk0_2 = fma(ds, q7_2, dk0_2);
            dv0_2 = fma(pv, g7_2, dv0_2);
            dk0_3 = fma(ds, q7_3, dk0_3);
            dv0_3 = fma(pv, g7_3, dv0_3);
            dk0_4 = fma(ds, q7_4, dk0_4);
            dv0_4 = fma(pv, g7_4, dv0_4);
            dk0_5 = fma(ds, q7_5, dk0_5);
            dv0_5 = fma(pv, g7_5, dv0_5);
            dk0_6 = fma(ds, q7_6, dk0_6);
            dv0_6 = fma(pv, g7_6, dv0_6);
            dk0_7 = fma(ds, q7_7, dk0_7);
            dv0_7 = fma(pv, g7_7, dv0_7);
            dk0_8 = fma(ds, q7_8, dk0_8);
            dv0_8 = fma(pv, g7_8, dv0_8);
            dk0_9 = fma(ds, q7_9, dk0_9);
            dv0_9 = fma(pv, g7_9, dv0_9);
        }
        {
            var sv = q7_0 * kk1_0;
            sv = fma(q7_1, kk1_1, sv);
            sv = fma(q7_2, kk1_2, sv);
            sv = fma(q7_3, kk1_3, sv);
            sv = fma(q7_4, kk1_4, sv);
            sv = fma(q7_5, kk1_5, sv);
            sv = fma(q7_6, kk1_6, sv);
            sv = fma(q7_7, kk1_7, sv);
            sv = fma(q7_8, kk1_8, sv);
            sv = fma(q7_9, kk1_9, sv);
            var dp = g7_0 * vv1_0;
            dp = fma(g7_1, vv1_1, dp);
            dp = fma(g7_2, vv1_2, dp);
            dp = fma(g7_3, vv1_3, dp);
            dp = fma(g7_4, vv1_4, dp);
            dp = fma(g7_5, vv1_5, dp);
            dp = fma(g7_6, vv1_6, dp);
            dp = fma(g7_7, vv1_7, dp);
            dp = fma(g7_8, vv1_8, dp);
            dp = fma(g7_9, vv1_9, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse7);
            if (l0 + 7u >= p.l || (CAUSAL == 1u && sc1 > l0 + 7u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd7) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q7_0, dk1_0);
            dv1_0 = fma(pv, g7_0, dv1_0);
            dk1_1 = fma(ds, q7_1, dk1_1);
            dv1_1 = fma(pv, g7_1, dv1_1);
            dk1_2 = fma(ds, q7_2, dk1_2);
            dv1_2 = fma(pv, g7_2, dv1_2);
            dk1_3 = fma(ds, q7_3, dk1_3);
            dv1_3 = fma(pv, g7_3, dv1_3);
            dk1_4 = fma(ds, q7_4, dk1_4);
            dv1_4 = fma(pv, g7_4, dv1_4);
            dk1_5 = fma(ds, q7_5, dk1_5);
            dv1_5 = fma(pv, g7_5, dv1_5);
            dk1_6 = fma(ds, q7_6, dk1_6);
            dv1_6 = fma(pv, g7_6, dv1_6);
            dk1_7 = fma(ds, q7_7, dk1_7);
            dv1_7 = fma(pv, g7_7, dv1_7);
            dk1_8 = fma(ds, q7_8, dk1_8);
            dv1_8 = fma(pv, g7_8, dv1_8);
            dk1_9 = fma(ds, q7_9, dk1_9);
            dv1_9 = fma(pv, g7_9, dv1_9);
        }
    }
    let vo = p.b * p.h * p.s * 10u;
    if (sq0 < p.s) {
        out4[ki0 * 10u + 0u] = dk0_0;
        out4[vo + ki0 * 10u + 0u] = dv0_0;
        out4[ki0 * 10u + 1u] = dk0_1;
        out4[vo + ki0 * 10u + 1u] = dv0_1;
        out4[ki0 * 10u + 2u] = dk0_2;
        out4[vo + ki0 * 10u + 2u] = dv0_2;
        out4[ki0 * 10u + 3u] = dk0_3;
        out4[vo + ki0 * 10u + 3u] = dv0_3;
        out4[ki0 * 10u + 4u] = dk0_4;
        out4[vo + ki0 * 10u + 4u] = dv0_4;
        out4[ki0 * 10u + 5u] = dk0_5;
        out4[vo + ki0 * 10u + 5u] = dv0_5;
        out4[ki0 * 10u + 6u] = dk0_6;
        out4[vo + ki0 * 10u + 6u] = dv0_6;
        out4[ki0 * 10u + 7u] = dk0_7;
        out4[vo + ki0 * 10u + 7u] = dv0_7;
        out4[ki0 * 10u + 8u] = dk0_8;
        out4[vo + ki0 * 10u + 8u] = dv0_8;
        out4[ki0 * 10u + 9u] = dk0_9;
        out4[vo + ki0 * 10u + 9u] = dv0_9;
    }
    if (sq1 < p.s) {
        out4[ki1 * 10u + 0u] = dk1_0;
        out4[vo + ki1 * 10u + 0u] = dv1_0;
        out4[ki1 * 10u + 1u] = dk1_1;
        out4[vo + ki1 * 10u + 1u] = dv1_1;
        out4[ki1 * 10u + 2u] = dk1_2;
        out4[vo + ki1 * 10u + 2u] = dv1_2;
        out4[ki1 * 10u + 3u] = dk1_3;
        out4[vo + ki1 * 10u + 3u] = dv1_3;
        out4[ki1 * 10u + 4u] = dk1_4;
        out4[vo + ki1 * 10u + 4u] = dv1_4;
        out4[ki1 * 10u + 5u] = dk1_5;
        out4[vo + ki1 * 10u + 5u] = dv1_5;
        out4[ki1 * 10u + 6u] = dk1_6;
        out4[vo + ki1 * 10u + 6u] = dv1_6;
        out4[ki1 * 10u + 7u] = dk1_7;
        out4[vo + ki1 * 10u + 7u] = dv1_7;
        out4[ki1 * 10u + 8u] = dk1_8;
        out4[vo + ki1 * 10u + 8u] = dv1_8;
        out4[ki1 * 10u + 9u] = dk1_9;
        out4[vo + ki1 * 10u + 9u] = dv1_9;
    }
}

@compute @workgroup_size(8)
fn forward_sg_16(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let lane = lid.x;
    let r0 = wid.x * 32u;
    let lq0 = r0 + 0u + lane;
    let lc0 = min(lq0, p.l - 1u);
    let qb0 = (bh * p.l + lc0) * 16u;
    let qq0_0 = q4[qb0 + 0u] * p.scale;
    var a0_0 = vec4<f32>(0.0);
    let qq0_1 = q4[qb0 + 1u] * p.scale;
    var a0_1 = vec4<f32>(0.0);
    let qq0_2 = q4[qb0 + 2u] * p.scale;
    var a0_2 = vec4<f32>(0.0);
    let qq0_3 = q4[qb0 + 3u] * p.scale;
    var a0_3 = vec4<f32>(0.0);
    let qq0_4 = q4[qb0 + 4u] * p.scale;
    var a0_4 = vec4<f32>(0.0);
    let qq0_5 = q4[qb0 + 5u] * p.scale;
    var a0_5 = vec4<f32>(0.0);
    let qq0_6 = q4[qb0 + 6u] * p.scale;
    var a0_6 = vec4<f32>(0.0);
    let qq0_7 = q4[qb0 + 7u] * p.scale;
    var a0_7 = vec4<f32>(0.0);
    let qq0_8 = q4[qb0 + 8u] * p.scale;
    var a0_8 = vec4<f32>(0.0);
    let qq0_9 = q4[qb0 + 9u] * p.scale;
    var a0_9 = vec4<f32>(0.0);
    let qq0_10 = q4[qb0 + 10u] * p.scale;
    var a0_10 = vec4<f32>(0.0);
    let qq0_11 = q4[qb0 + 11u] * p.scale;
    var a0_11 = vec4<f32>(0.0);
    let qq0_12 = q4[qb0 + 12u] * p.scale;
    var a0_12 = vec4<f32>(0.0);
    let qq0_13 = q4[qb0 + 13u] * p.scale;
    var a0_13 = vec4<f32>(0.0);
    let qq0_14 = q4[qb0 + 14u] * p.scale;
    var a0_14 = vec4<f32>(0.0);
    let qq0_15 = q4[qb0 + 15u] * p.scale;
    var a0_15 = vec4<f32>(0.0);
    var m0 = NEG_INF;
    var sum0 = 0.0;
    let lq1 = r0 + 8u + lane;
    let lc1 = min(lq1, p.l - 1u);
    let qb1 = (bh * p.l + lc1) * 16u;
    let qq1_0 = q4[qb1 + 0u] * p.scale;
    var a1_0 = vec4<f32>(0.0);
    let qq1_1 = q4[qb1 + 1u] * p.scale;
    var a1_1 = vec4<f32>(0.0);
    let qq1_2 = q4[qb1 + 2u] * p.scale;
    var a1_2 = vec4<f32>(0.0);
    let qq1_3 = q4[qb1 + 3u] * p.scale;
    var a1_3 = vec4<f32>(0.0);
    let qq1_4 = q4[qb1 + 4u] * p.scale;
    var a1_4 = vec4<f32>(0.0);
    let qq1_5 = q4[qb1 + 5u] * p.scale;
    var a1_5 = vec4<f32>(0.0);
    let qq1_6 = q4[qb1 + 6u] * p.scale;
    var a1_6 = vec4<f32>(0.0);
    let qq1_7 = q4[qb1 + 7u] * p.scale;
    var a1_7 = vec4<f32>(0.0);
    let qq1_8 = q4[qb1 + 8u] * p.scale;
    var a1_8 = vec4<f32>(0.0);
    let qq1_9 = q4[qb1 + 9u] * p.scale;
    var a1_9 = vec4<f32>(0.0);
    let qq1_10 = q4[qb1 + 10u] * p.scale;
    var a1_10 = vec4<f32>(0.0);
    let qq1_11 = q4[qb1 + 11u] * p.scale;
    var a1_11 = vec4<f32>(0.0);
    let qq1_12 = q4[qb1 + 12u] * p.scale;
    var a1_12 = vec4<f32>(0.0);
    let qq1_13 = q4[qb1 + 13u] * p.scale;
    var a1_13 = vec4<f32>(0.0);
    let qq1_14 = q4[qb1 + 14u] * p.scale;
    var a1_14 = vec4<f32>(0.0);
    let qq1_15 = q4[qb1 + 15u] * p.scale;
    var a1_15 = vec4<f32>(0.0);
    var m1 = NEG_INF;
    var sum1 = 0.0;
    let lq2 = r0 + 16u + lane;
    let lc2 = min(lq2, p.l - 1u);
    let qb2 = (bh * p.l + lc2) * 16u;
    let qq2_0 = q4[qb2 + 0u] * p.scale;
    var a2_0 = vec4<f32>(0.0);
    let qq2_1 = q4[qb2 + 1u] * p.scale;
    var a2_1 = vec4<f32>(0.0);
    let qq2_2 = q4[qb2 + 2u] * p.scale;
    var a2_2 = vec4<f32>(0.0);
    let qq2_3 = q4[qb2 + 3u] * p.scale;
    var a2_3 = vec4<f32>(0.0);
    let qq2_4 = q4[qb2 + 4u] * p.scale;
    var a2_4 = vec4<f32>(0.0);
    let qq2_5 = q4[qb2 + 5u] * p.scale;
    var a2_5 = vec4<f32>(0.0);
    let qq2_6 = q4[qb2 + 6u] * p.scale;
    var a2_6 = vec4<f32>(0.0);
    let qq2_7 = q4[qb2 + 7u] * p.scale;
    var a2_7 = vec4<f32>(0.0);
    let qq2_8 = q4[qb2 + 8u] * p.scale;
    var a2_8 = vec4<f32>(0.0);
    let qq2_9 = q4[qb2 + 9u] * p.scale;
    var a2_9 = vec4<f32>(0.0);
    let qq2_10 = q4[qb2 + 10u] * p.scale;
    var a2_10 = vec4<f32>(0.0);
    let qq2_11 = q4[qb2 + 11u] * p.scale;
    var a2_11 = vec4<f32>(0.0);
    let qq2_12 = q4[qb2 + 12u] * p.scale;
    var a2_12 = vec4<f32>(0.0);
    let qq2_13 = q4[qb2 + 13u] * p.scale;
    var a2_13 = vec4<f32>(0.0);
    let qq2_14 = q4[qb2 + 14u] * p.scale;
    var a2_14 = vec4<f32>(0.0);
    let qq2_15 = q4[qb2 + 15u] * p.scale;
    var a2_15 = vec4<f32>(0.0);
    var m2 = NEG_INF;
    var sum2 = 0.0;
    let lq3 = r0 + 24u + lane;
    let lc3 = min(lq3, p.l - 1u);
    let qb3 = (bh * p.l + lc3) * 16u;
    let qq3_0 = q4[qb3 + 0u] * p.scale;
    var a3_0 = vec4<f32>(0.0);
    let qq3_1 = q4[qb3 + 1u] * p.scale;
    var a3_1 = vec4<f32>(0.0);
    let qq3_2 = q4[qb3 + 2u] * p.scale;
    var a3_2 = vec4<f32>(0.0);
    let qq3_3 = q4[qb3 + 3u] * p.scale;
    var a3_3 = vec4<f32>(0.0);
    let qq3_4 = q4[qb3 + 4u] * p.scale;
    var a3_4 = vec4<f32>(0.0);
    let qq3_5 = q4[qb3 + 5u] * p.scale;
    var a3_5 = vec4<f32>(0.0);
    let qq3_6 = q4[qb3 + 6u] * p.scale;
    var a3_6 = vec4<f32>(0.0);
    let qq3_7 = q4[qb3 + 7u] * p.scale;
    var a3_7 = vec4<f32>(0.0);
    let qq3_8 = q4[qb3 + 8u] * p.scale;
    var a3_8 = vec4<f32>(0.0);
    let qq3_9 = q4[qb3 + 9u] * p.scale;
    var a3_9 = vec4<f32>(0.0);
    let qq3_10 = q4[qb3 + 10u] * p.scale;
    var a3_10 = vec4<f32>(0.0);
    let qq3_11 = q4[qb3 + 11u] * p.scale;
    var a3_11 = vec4<f32>(0.0);
    let qq3_12 = q4[qb3 + 12u] * p.scale;
    var a3_12 = vec4<f32>(0.0);
    let qq3_13 = q4[qb3 + 13u] * p.scale;
    var a3_13 = vec4<f32>(0.0);
    let qq3_14 = q4[qb3 + 14u] * p.scale;
    var a3_14 = vec4<f32>(0.0);
    let qq3_15 = q4[qb3 + 15u] * p.scale;
    var a3_15 = vec4<f32>(0.0);
    var m3 = NEG_INF;
    var sum3 = 0.0;
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, r0 + 32u); }
    var s0_0 = 0.0; var s0_1 = 0.0; var s0_2 = 0.0; var s0_3 = 0.0; var s0_4 = 0.0; var s0_5 = 0.0; var s0_6 = 0.0; var s0_7 = 0.0; var s1_0 = 0.0; var s1_1 = 0.0; var s1_2 = 0.0; var s1_3 = 0.0; var s1_4 = 0.0; var s1_5 = 0.0; var s1_6 = 0.0; var s1_7 = 0.0; var s2_0 = 0.0; var s2_1 = 0.0; var s2_2 = 0.0; var s2_3 = 0.0; var s2_4 = 0.0; var s2_5 = 0.0; var s2_6 = 0.0; var s2_7 = 0.0; var s3_0 = 0.0; var s3_1 = 0.0; var s3_2 = 0.0; var s3_3 = 0.0; var s3_4 = 0.0; var s3_5 = 0.0; var s3_6 = 0.0; var s3_7 = 0.0;
    for (var s0 = 0u; s0 < send; s0 += 8u) {
        let kb = (bh * p.s + min(s0 + lane, p.s - 1u)) * 16u;
        let kl0 = k4[kb + 0u];
        let vl0 = v4[kb + 0u];
        let kl1 = k4[kb + 1u];
        let vl1 = v4[kb + 1u];
        let kl2 = k4[kb + 2u];
        let vl2 = v4[kb + 2u];
        let kl3 = k4[kb + 3u];
        let vl3 = v4[kb + 3u];
        let kl4 = k4[kb + 4u];
        let vl4 = v4[kb + 4u];
        let kl5 = k4[kb + 5u];
        let vl5 = v4[kb + 5u];
        let kl6 = k4[kb + 6u];
        let vl6 = v4[kb + 6u];
        let kl7 = k4[kb + 7u];
        let vl7 = v4[kb + 7u];
        let kl8 = k4[kb + 8u];
        let vl8 = v4[kb + 8u];
        let kl9 = k4[kb + 9u];
        let vl9 = v4[kb + 9u];
        let kl10 = k4[kb + 10u];
        let vl10 = v4[kb + 10u];
        let kl11 = k4[kb + 11u];
        let vl11 = v4[kb + 11u];
        let kl12 = k4[kb + 12u];
        let vl12 = v4[kb + 12u];
        let kl13 = k4[kb + 13u];
        let vl13 = v4[kb + 13u];
        let kl14 = k4[kb + 14u];
        let vl14 = v4[kb + 14u];
        let kl15 = k4[kb + 15u];
        let vl15 = v4[kb + 15u];
        let k0_0 = subgroupBroadcast(kl0, 0u);
        let k0_1 = subgroupBroadcast(kl1, 0u);
        let k0_2 = subgroupBroadcast(kl2, 0u);
        let k0_3 = subgroupBroadcast(kl3, 0u);
        let k0_4 = subgroupBroadcast(kl4, 0u);
        let k0_5 = subgroupBroadcast(kl5, 0u);
        let k0_6 = subgroupBroadcast(kl6, 0u);
        let k0_7 = subgroupBroadcast(kl7, 0u);
        let k0_8 = subgroupBroadcast(kl8, 0u);
        let k0_9 = subgroupBroadcast(kl9, 0u);
        let k0_10 = subgroupBroadcast(kl10, 0u);
        let k0_11 = subgroupBroadcast(kl11, 0u);
        let k0_12 = subgroupBroadcast(kl12, 0u);
        let k0_13 = subgroupBroadcast(kl13, 0u);
        let k0_14 = subgroupBroadcast(kl14, 0u);
        let k0_15 = subgroupBroadcast(kl15, 0u);
        {
            var dv = qq0_0 * k0_0;
            dv = fma(qq0_1, k0_1, dv);
            dv = fma(qq0_2, k0_2, dv);
            dv = fma(qq0_3, k0_3, dv);
            dv = fma(qq0_4, k0_4, dv);
            dv = fma(qq0_5, k0_5, dv);
            dv = fma(qq0_6, k0_6, dv);
            dv = fma(qq0_7, k0_7, dv);
            dv = fma(qq0_8, k0_8, dv);
            dv = fma(qq0_9, k0_9, dv);
            dv = fma(qq0_10, k0_10, dv);
            dv = fma(qq0_11, k0_11, dv);
            dv = fma(qq0_12, k0_12, dv);
            dv = fma(qq0_13, k0_13, dv);
            dv = fma(qq0_14, k0_14, dv);
            dv = fma(qq0_15, k0_15, dv);
            s0_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc0)) { s0_0 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k0_0;
            dv = fma(qq1_1, k0_1, dv);
            dv = fma(qq1_2, k0_2, dv);
            dv = fma(qq1_3, k0_3, dv);
            dv = fma(qq1_4, k0_4, dv);
            dv = fma(qq1_5, k0_5, dv);
            dv = fma(qq1_6, k0_6, dv);
            dv = fma(qq1_7, k0_7, dv);
            dv = fma(qq1_8, k0_8, dv);
            dv = fma(qq1_9, k0_9, dv);
            dv = fma(qq1_10, k0_10, dv);
            dv = fma(qq1_11, k0_11, dv);
            dv = fma(qq1_12, k0_12, dv);
            dv = fma(qq1_13, k0_13, dv);
            dv = fma(qq1_14, k0_14, dv);
            dv = fma(qq1_15, k0_15, dv);
            s1_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc1)) { s1_0 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k0_0;
            dv = fma(qq2_1, k0_1, dv);
            dv = fma(qq2_2, k0_2, dv);
            dv = fma(qq2_3, k0_3, dv);
            dv = fma(qq2_4, k0_4, dv);
            dv = fma(qq2_5, k0_5, dv);
            dv = fma(qq2_6, k0_6, dv);
            dv = fma(qq2_7, k0_7, dv);
            dv = fma(qq2_8, k0_8, dv);
            dv = fma(qq2_9, k0_9, dv);
            dv = fma(qq2_10, k0_10, dv);
            dv = fma(qq2_11, k0_11, dv);
            dv = fma(qq2_12, k0_12, dv);
            dv = fma(qq2_13, k0_13, dv);
            dv = fma(qq2_14, k0_14, dv);
            dv = fma(qq2_15, k0_15, dv);
            s2_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc2)) { s2_0 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k0_0;
            dv = fma(qq3_1, k0_1, dv);
            dv = fma(qq3_2, k0_2, dv);
            dv = fma(qq3_3, k0_3, dv);
            dv = fma(qq3_4, k0_4, dv);
            dv = fma(qq3_5, k0_5, dv);
            dv = fma(qq3_6, k0_6, dv);
            dv = fma(qq3_7, k0_7, dv);
            dv = fma(qq3_8, k0_8, dv);
            dv = fma(qq3_9, k0_9, dv);
            dv = fma(qq3_10, k0_10, dv);
            dv = fma(qq3_11, k0_11, dv);
            dv = fma(qq3_12, k0_12, dv);
            dv = fma(qq3_13, k0_13, dv);
            dv = fma(qq3_14, k0_14, dv);
            dv = fma(qq3_15, k0_15, dv);
            s3_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc3)) { s3_0 = NEG_INF; }
        }
        let k1_0 = subgroupBroadcast(kl0, 1u);
        let k1_1 = subgroupBroadcast(kl1, 1u);
        let k1_2 = subgroupBroadcast(kl2, 1u);
        let k1_3 = subgroupBroadcast(kl3, 1u);
        let k1_4 = subgroupBroadcast(kl4, 1u);
        let k1_5 = subgroupBroadcast(kl5, 1u);
        let k1_6 = subgroupBroadcast(kl6, 1u);
        let k1_7 = subgroupBroadcast(kl7, 1u);
        let k1_8 = subgroupBroadcast(kl8, 1u);
        let k1_9 = subgroupBroadcast(kl9, 1u);
        let k1_10 = subgroupBroadcast(kl10, 1u);
        let k1_11 = subgroupBroadcast(kl11, 1u);
        let k1_12 = subgroupBroadcast(kl12, 1u);
        let k1_13 = subgroupBroadcast(kl13, 1u);
        let k1_14 = subgroupBroadcast(kl14, 1u);
        let k1_15 = subgroupBroadcast(kl15, 1u);
        {
            var dv = qq0_0 * k1_0;
            dv = fma(qq0_1, k1_1, dv);
            dv = fma(qq0_2, k1_2, dv);
            dv = fma(qq0_3, k1_3, dv);
            dv = fma(qq0_4, k1_4, dv);
            dv = fma(qq0_5, k1_5, dv);
            dv = fma(qq0_6, k1_6, dv);
            dv = fma(qq0_7, k1_7, dv);
            dv = fma(qq0_8, k1_8, dv);
            dv = fma(qq0_9, k1_9, dv);
            dv = fma(qq0_10, k1_10, dv);
            dv = fma(qq0_11, k1_11, dv);
            dv = fma(qq0_12, k1_12, dv);
            dv = fma(qq0_13, k1_13, dv);
            dv = fma(qq0_14, k1_14, dv);
            dv = fma(qq0_15, k1_15, dv);
            s0_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc0)) { s0_1 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k1_0;
            dv = fma(qq1_1, k1_1, dv);
            dv = fma(qq1_2, k1_2, dv);
            dv = fma(qq1_3, k1_3, dv);
            dv = fma(qq1_4, k1_4, dv);
            dv = fma(qq1_5, k1_5, dv);
            dv = fma(qq1_6, k1_6, dv);
            dv = fma(qq1_7, k1_7, dv);
            dv = fma(qq1_8, k1_8, dv);
            dv = fma(qq1_9, k1_9, dv);
            dv = fma(qq1_10, k1_10, dv);
            dv = fma(qq1_11, k1_11, dv);
            dv = fma(qq1_12, k1_12, dv);
            dv = fma(qq1_13, k1_13, dv);
            dv = fma(qq1_14, k1_14, dv);
            dv = fma(qq1_15, k1_15, dv);
            s1_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc1)) { s1_1 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k1_0;
            dv = fma(qq2_1, k1_1, dv);
            dv = fma(qq2_2, k1_2, dv);
            dv = fma(qq2_3, k1_3, dv);
            dv = fma(qq2_4, k1_4, dv);
            dv = fma(qq2_5, k1_5, dv);
            dv = fma(qq2_6, k1_6, dv);
            dv = fma(qq2_7, k1_7, dv);
            dv = fma(qq2_8, k1_8, dv);
            dv = fma(qq2_9, k1_9, dv);
            dv = fma(qq2_10, k1_10, dv);
            dv = fma(qq2_11, k1_11, dv);
            dv = fma(qq2_12, k1_12, dv);
            dv = fma(qq2_13, k1_13, dv);
            dv = fma(qq2_14, k1_14, dv);
            dv = fma(qq2_15, k1_15, dv);
            s2_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc2)) { s2_1 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k1_0;
            dv = fma(qq3_1, k1_1, dv);
            dv = fma(qq3_2, k1_2, dv);
            dv = fma(qq3_3, k1_3, dv);
            dv = fma(qq3_4, k1_4, dv);
            dv = fma(qq3_5, k1_5, dv);
            dv = fma(qq3_6, k1_6, dv);
            dv = fma(qq3_7, k1_7, dv);
            dv = fma(qq3_8, k1_8, dv);
            dv = fma(qq3_9, k1_9, dv);
            dv = fma(qq3_10, k1_10, dv);
            dv = fma(qq3_11, k1_11, dv);
            dv = fma(qq3_12, k1_12, dv);
            dv = fma(qq3_13, k1_13, dv);
            dv = fma(qq3_14, k1_14, dv);
            dv = fma(qq3_15, k1_15, dv);
            s3_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc3)) { s3_1 = NEG_INF; }
        }
        let k2_0 = subgroupBroadcast(kl0, 2u);
        let k2_1 = subgroupBroadcast(kl1, 2u);
        let k2_2 = subgroupBroadcast(kl2, 2u);
        let k2_3 = subgroupBroadcast(kl3, 2u);
        let k2_4 = subgroupBroadcast(kl4, 2u);
        let k2_5 = subgroupBroadcast(kl5, 2u);
        let k2_6 = subgroupBroadcast(kl6, 2u);
        let k2_7 = subgroupBroadcast(kl7, 2u);
        let k2_8 = subgroupBroadcast(kl8, 2u);
        let k2_9 = subgroupBroadcast(kl9, 2u);
        let k2_10 = subgroupBroadcast(kl10, 2u);
        let k2_11 = subgroupBroadcast(kl11, 2u);
        let k2_12 = subgroupBroadcast(kl12, 2u);
        let k2_13 = subgroupBroadcast(kl13, 2u);
        let k2_14 = subgroupBroadcast(kl14, 2u);
        let k2_15 = subgroupBroadcast(kl15, 2u);
        {
            var dv = qq0_0 * k2_0;
            dv = fma(qq0_1, k2_1, dv);
            dv = fma(qq0_2, k2_2, dv);
            dv = fma(qq0_3, k2_3, dv);
            dv = fma(qq0_4, k2_4, dv);
            dv = fma(qq0_5, k2_5, dv);
            dv = fma(qq0_6, k2_6, dv);
            dv = fma(qq0_7, k2_7, dv);
            dv = fma(qq0_8, k2_8, dv);
            dv = fma(qq0_9, k2_9, dv);
            dv = fma(qq0_10, k2_10, dv);
            dv = fma(qq0_11, k2_11, dv);
            dv = fma(qq0_12, k2_12, dv);
            dv = fma(qq0_13, k2_13, dv);
            dv = fma(qq0_14, k2_14, dv);
            dv = fma(qq0_15, k2_15, dv);
            s0_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc0)) { s0_2 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k2_0;
            dv = fma(qq1_1, k2_1, dv);
            dv = fma(qq1_2, k2_2, dv);
            dv = fma(qq1_3, k2_3, dv);
            dv = fma(qq1_4, k2_4, dv);
            dv = fma(qq1_5, k2_5, dv);
            dv = fma(qq1_6, k2_6, dv);
            dv = fma(qq1_7, k2_7, dv);
            dv = fma(qq1_8, k2_8, dv);
            dv = fma(qq1_9, k2_9, dv);
            dv = fma(qq1_10, k2_10, dv);
            dv = fma(qq1_11, k2_11, dv);
            dv = fma(qq1_12, k2_12, dv);
            dv = fma(qq1_13, k2_13, dv);
            dv = fma(qq1_14, k2_14, dv);
            dv = fma(qq1_15, k2_15, dv);
            s1_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc1)) { s1_2 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k2_0;
            dv = fma(qq2_1, k2_1, dv);
            dv = fma(qq2_2, k2_2, dv);
            dv = fma(qq2_3, k2_3, dv);
            dv = fma(qq2_4, k2_4, dv);
            dv = fma(qq2_5, k2_5, dv);
            dv = fma(qq2_6, k2_6, dv);
            dv = fma(qq2_7, k2_7, dv);
            dv = fma(qq2_8, k2_8, dv);
            dv = fma(qq2_9, k2_9, dv);
            dv = fma(qq2_10, k2_10, dv);
            dv = fma(qq2_11, k2_11, dv);
            dv = fma(qq2_12, k2_12, dv);
            dv = fma(qq2_13, k2_13, dv);
            dv = fma(qq2_14, k2_14, dv);
            dv = fma(qq2_15, k2_15, dv);
            s2_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc2)) { s2_2 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k2_0;
            dv = fma(qq3_1, k2_1, dv);
            dv = fma(qq3_2, k2_2, dv);
            dv = fma(qq3_3, k2_3, dv);
            dv = fma(qq3_4, k2_4, dv);
            dv = fma(qq3_5, k2_5, dv);
            dv = fma(qq3_6, k2_6, dv);
            dv = fma(qq3_7, k2_7, dv);
            dv = fma(qq3_8, k2_8, dv);
            dv = fma(qq3_9, k2_9, dv);
            dv = fma(qq3_10, k2_10, dv);
            dv = fma(qq3_11, k2_11, dv);
            dv = fma(qq3_12, k2_12, dv);
            dv = fma(qq3_13, k2_13, dv);
            dv = fma(qq3_14, k2_14, dv);
            dv = fma(qq3_15, k2_15, dv);
            s3_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc3)) { s3_2 = NEG_INF; }
        }
        let k3_0 = subgroupBroadcast(kl0, 3u);
        let k3_1 = subgroupBroadcast(kl1, 3u);
        let k3_2 = subgroupBroadcast(kl2, 3u);
        let k3_3 = subgroupBroadcast(kl3, 3u);
        let k3_4 = subgroupBroadcast(kl4, 3u);
        let k3_5 = subgroupBroadcast(kl5, 3u);
        let k3_6 = subgroupBroadcast(kl6, 3u);
        let k3_7 = subgroupBroadcast(kl7, 3u);
        let k3_8 = subgroupBroadcast(kl8, 3u);
        let k3_9 = subgroupBroadcast(kl9, 3u);
        let k3_10 = subgroupBroadcast(kl10, 3u);
        let k3_11 = subgroupBroadcast(kl11, 3u);
        let k3_12 = subgroupBroadcast(kl12, 3u);
        let k3_13 = subgroupBroadcast(kl13, 3u);
        let k3_14 = subgroupBroadcast(kl14, 3u);
        let k3_15 = subgroupBroadcast(kl15, 3u);
        {
            var dv = qq0_0 * k3_0;
            dv = fma(qq0_1, k3_1, dv);
            dv = fma(qq0_2, k3_2, dv);
            dv = fma(qq0_3, k3_3, dv);
            dv = fma(qq0_4, k3_4, dv);
            dv = fma(qq0_5, k3_5, dv);
            dv = fma(qq0_6, k3_6, dv);
            dv = fma(qq0_7, k3_7, dv);
            dv = fma(qq0_8, k3_8, dv);
            dv = fma(qq0_9, k3_9, dv);
            dv = fma(qq0_10, k3_10, dv);
            dv = fma(qq0_11, k3_11, dv);
            dv = fma(qq0_12, k3_12, dv);
            dv = fma(qq0_13, k3_13, dv);
            dv = fma(qq0_14, k3_14, dv);
            dv = fma(qq0_15, k3_15, dv);
            s0_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc0)) { s0_3 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k3_0;
            dv = fma(qq1_1, k3_1, dv);
            dv = fma(qq1_2, k3_2, dv);
            dv = fma(qq1_3, k3_3, dv);
            dv = fma(qq1_4, k3_4, dv);
            dv = fma(qq1_5, k3_5, dv);
            dv = fma(qq1_6, k3_6, dv);
            dv = fma(qq1_7, k3_7, dv);
            dv = fma(qq1_8, k3_8, dv);
            dv = fma(qq1_9, k3_9, dv);
            dv = fma(qq1_10, k3_10, dv);
            dv = fma(qq1_11, k3_11, dv);
            dv = fma(qq1_12, k3_12, dv);
            dv = fma(qq1_13, k3_13, dv);
            dv = fma(qq1_14, k3_14, dv);
            dv = fma(qq1_15, k3_15, dv);
            s1_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc1)) { s1_3 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k3_0;
            dv = fma(qq2_1, k3_1, dv);
            dv = fma(qq2_2, k3_2, dv);
            dv = fma(qq2_3, k3_3, dv);
            dv = fma(qq2_4, k3_4, dv);
            dv = fma(qq2_5, k3_5, dv);
            dv = fma(qq2_6, k3_6, dv);
            dv = fma(qq2_7, k3_7, dv);
            dv = fma(qq2_8, k3_8, dv);
            dv = fma(qq2_9, k3_9, dv);
            dv = fma(qq2_10, k3_10, dv);
            dv = fma(qq2_11, k3_11, dv);
            dv = fma(qq2_12, k3_12, dv);
            dv = fma(qq2_13, k3_13, dv);
            dv = fma(qq2_14, k3_14, dv);
            dv = fma(qq2_15, k3_15, dv);
            s2_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc2)) { s2_3 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k3_0;
            dv = fma(qq3_1, k3_1, dv);
            dv = fma(qq3_2, k3_2, dv);
            dv = fma(qq3_3, k3_3, dv);
            dv = fma(qq3_4, k3_4, dv);
            dv = fma(qq3_5, k3_5, dv);
            dv = fma(qq3_6, k3_6, dv);
            dv = fma(qq3_7, k3_7, dv);
            dv = fma(qq3_8, k3_8, dv);
            dv = fma(qq3_9, k3_9, dv);
            dv = fma(qq3_10, k3_10, dv);
            dv = fma(qq3_11, k3_11, dv);
            dv = fma(qq3_12, k3_12, dv);
            dv = fma(qq3_13, k3_13, dv);
            dv = fma(qq3_14, k3_14, dv);
            dv = fma(qq3_15, k3_15, dv);
            s3_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc3)) { s3_3 = NEG_INF; }
        }
        let k4_0 = subgroupBroadcast(kl0, 4u);
        let k4_1 = subgroupBroadcast(kl1, 4u);
        let k4_2 = subgroupBroadcast(kl2, 4u);
        let k4_3 = subgroupBroadcast(kl3, 4u);
        let k4_4 = subgroupBroadcast(kl4, 4u);
        let k4_5 = subgroupBroadcast(kl5, 4u);
        let k4_6 = subgroupBroadcast(kl6, 4u);
        let k4_7 = subgroupBroadcast(kl7, 4u);
        let k4_8 = subgroupBroadcast(kl8, 4u);
        let k4_9 = subgroupBroadcast(kl9, 4u);
        let k4_10 = subgroupBroadcast(kl10, 4u);
        let k4_11 = subgroupBroadcast(kl11, 4u);
        let k4_12 = subgroupBroadcast(kl12, 4u);
        let k4_13 = subgroupBroadcast(kl13, 4u);
        let k4_14 = subgroupBroadcast(kl14, 4u);
        let k4_15 = subgroupBroadcast(kl15, 4u);
        {
            var dv = qq0_0 * k4_0;
            dv = fma(qq0_1, k4_1, dv);
            dv = fma(qq0_2, k4_2, dv);
            dv = fma(qq0_3, k4_3, dv);
            dv = fma(qq0_4, k4_4, dv);
            dv = fma(qq0_5, k4_5, dv);
            dv = fma(qq0_6, k4_6, dv);
            dv = fma(qq0_7, k4_7, dv);
            dv = fma(qq0_8, k4_8, dv);
            dv = fma(qq0_9, k4_9, dv);
            dv = fma(qq0_10, k4_10, dv);
            dv = fma(qq0_11, k4_11, dv);
            dv = fma(qq0_12, k4_12, dv);
            dv = fma(qq0_13, k4_13, dv);
            dv = fma(qq0_14, k4_14, dv);
            dv = fma(qq0_15, k4_15, dv);
            s0_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc0)) { s0_4 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k4_0;
            dv = fma(qq1_1, k4_1, dv);
            dv = fma(qq1_2, k4_2, dv);
            dv = fma(qq1_3, k4_3, dv);
            dv = fma(qq1_4, k4_4, dv);
            dv = fma(qq1_5, k4_5, dv);
            dv = fma(qq1_6, k4_6, dv);
            dv = fma(qq1_7, k4_7, dv);
            dv = fma(qq1_8, k4_8, dv);
            dv = fma(qq1_9, k4_9, dv);
            dv = fma(qq1_10, k4_10, dv);
            dv = fma(qq1_11, k4_11, dv);
            dv = fma(qq1_12, k4_12, dv);
            dv = fma(qq1_13, k4_13, dv);
            dv = fma(qq1_14, k4_14, dv);
            dv = fma(qq1_15, k4_15, dv);
            s1_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc1)) { s1_4 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k4_0;
            dv = fma(qq2_1, k4_1, dv);
            dv = fma(qq2_2, k4_2, dv);
            dv = fma(qq2_3, k4_3, dv);
            dv = fma(qq2_4, k4_4, dv);
            dv = fma(qq2_5, k4_5, dv);
            dv = fma(qq2_6, k4_6, dv);
            dv = fma(qq2_7, k4_7, dv);
            dv = fma(qq2_8, k4_8, dv);
            dv = fma(qq2_9, k4_9, dv);
            dv = fma(qq2_10, k4_10, dv);
            dv = fma(qq2_11, k4_11, dv);
            dv = fma(qq2_12, k4_12, dv);
            dv = fma(qq2_13, k4_13, dv);
            dv = fma(qq2_14, k4_14, dv);
            dv = fma(qq2_15, k4_15, dv);
            s2_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc2)) { s2_4 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k4_0;
            dv = fma(qq3_1, k4_1, dv);
            dv = fma(qq3_2, k4_2, dv);
            dv = fma(qq3_3, k4_3, dv);
            dv = fma(qq3_4, k4_4, dv);
            dv = fma(qq3_5, k4_5, dv);
            dv = fma(qq3_6, k4_6, dv);
            dv = fma(qq3_7, k4_7, dv);
            dv = fma(qq3_8, k4_8, dv);
            dv = fma(qq3_9, k4_9, dv);
            dv = fma(qq3_10, k4_10, dv);
            dv = fma(qq3_11, k4_11, dv);
            dv = fma(qq3_12, k4_12, dv);
            dv = fma(qq3_13, k4_13, dv);
            dv = fma(qq3_14, k4_14, dv);
            dv = fma(qq3_15, k4_15, dv);
            s3_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc3)) { s3_4 = NEG_INF; }
        }
        let k5_0 = subgroupBroadcast(kl0, 5u);
        let k5_1 = subgroupBroadcast(kl1, 5u);
        let k5_2 = subgroupBroadcast(kl2, 5u);
        let k5_3 = subgroupBroadcast(kl3, 5u);
        let k5_4 = subgroupBroadcast(kl4, 5u);
        let k5_5 = subgroupBroadcast(kl5, 5u);
        let k5_6 = subgroupBroadcast(kl6, 5u);
        let k5_7 = subgroupBroadcast(kl7, 5u);
        let k5_8 = subgroupBroadcast(kl8, 5u);
        let k5_9 = subgroupBroadcast(kl9, 5u);
        let k5_10 = subgroupBroadcast(kl10, 5u);
        let k5_11 = subgroupBroadcast(kl11, 5u);
        let k5_12 = subgroupBroadcast(kl12, 5u);
        let k5_13 = subgroupBroadcast(kl13, 5u);
        let k5_14 = subgroupBroadcast(kl14, 5u);
        let k5_15 = subgroupBroadcast(kl15, 5u);
        {
            var dv = qq0_0 * k5_0;
            dv = fma(qq0_1, k5_1, dv);
            dv = fma(qq0_2, k5_2, dv);
            dv = fma(qq0_3, k5_3, dv);
            dv = fma(qq0_4, k5_4, dv);
            dv = fma(qq0_5, k5_5, dv);
            dv = fma(qq0_6, k5_6, dv);
            dv = fma(qq0_7, k5_7, dv);
            dv = fma(qq0_8, k5_8, dv);
            dv = fma(qq0_9, k5_9, dv);
            dv = fma(qq0_10, k5_10, dv);
            dv = fma(qq0_11, k5_11, dv);
            dv = fma(qq0_12, k5_12, dv);
            dv = fma(qq0_13, k5_13, dv);
            dv = fma(qq0_14, k5_14, dv);
            dv = fma(qq0_15, k5_15, dv);
            s0_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc0)) { s0_5 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k5_0;
            dv = fma(qq1_1, k5_1, dv);
            dv = fma(qq1_2, k5_2, dv);
            dv = fma(qq1_3, k5_3, dv);
            dv = fma(qq1_4, k5_4, dv);
            dv = fma(qq1_5, k5_5, dv);
            dv = fma(qq1_6, k5_6, dv);
            dv = fma(qq1_7, k5_7, dv);
            dv = fma(qq1_8, k5_8, dv);
            dv = fma(qq1_9, k5_9, dv);
            dv = fma(qq1_10, k5_10, dv);
            dv = fma(qq1_11, k5_11, dv);
            dv = fma(qq1_12, k5_12, dv);
            dv = fma(qq1_13, k5_13, dv);
            dv = fma(qq1_14, k5_14, dv);
            dv = fma(qq1_15, k5_15, dv);
            s1_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc1)) { s1_5 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k5_0;
            dv = fma(qq2_1, k5_1, dv);
            dv = fma(qq2_2, k5_2, dv);
            dv = fma(qq2_3, k5_3, dv);
            dv = fma(qq2_4, k5_4, dv);
            dv = fma(qq2_5, k5_5, dv);
            dv = fma(qq2_6, k5_6, dv);
            dv = fma(qq2_7, k5_7, dv);
            dv = fma(qq2_8, k5_8, dv);
            dv = fma(qq2_9, k5_9, dv);
            dv = fma(qq2_10, k5_10, dv);
            dv = fma(qq2_11, k5_11, dv);
            dv = fma(qq2_12, k5_12, dv);
            dv = fma(qq2_13, k5_13, dv);
            dv = fma(qq2_14, k5_14, dv);
            dv = fma(qq2_15, k5_15, dv);
            s2_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc2)) { s2_5 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k5_0;
            dv = fma(qq3_1, k5_1, dv);
            dv = fma(qq3_2, k5_2, dv);
            dv = fma(qq3_3, k5_3, dv);
            dv = fma(qq3_4, k5_4, dv);
            dv = fma(qq3_5, k5_5, dv);
            dv = fma(qq3_6, k5_6, dv);
            dv = fma(qq3_7, k5_7, dv);
            dv = fma(qq3_8, k5_8, dv);
            dv = fma(qq3_9, k5_9, dv);
            dv = fma(qq3_10, k5_10, dv);
            dv = fma(qq3_11, k5_11, dv);
            dv = fma(qq3_12, k5_12, dv);
            dv = fma(qq3_13, k5_13, dv);
            dv = fma(qq3_14, k5_14, dv);
            dv = fma(qq3_15, k5_15, dv);
            s3_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc3)) { s3_5 = NEG_INF; }
        }
        let k6_0 = subgroupBroadcast(kl0, 6u);
        let k6_1 = subgroupBroadcast(kl1, 6u);
        let k6_2 = subgroupBroadcast(kl2, 6u);
        let k6_3 = subgroupBroadcast(kl3, 6u);
        let k6_4 = subgroupBroadcast(kl4, 6u);
        let k6_5 = subgroupBroadcast(kl5, 6u);
        let k6_6 = subgroupBroadcast(kl6, 6u);
        let k6_7 = subgroupBroadcast(kl7, 6u);
        let k6_8 = subgroupBroadcast(kl8, 6u);
        let k6_9 = subgroupBroadcast(kl9, 6u);
        let k6_10 = subgroupBroadcast(kl10, 6u);
        let k6_11 = subgroupBroadcast(kl11, 6u);
        let k6_12 = subgroupBroadcast(kl12, 6u);
        let k6_13 = subgroupBroadcast(kl13, 6u);
        let k6_14 = subgroupBroadcast(kl14, 6u);
        let k6_15 = subgroupBroadcast(kl15, 6u);
        {
            var dv = qq0_0 * k6_0;
            dv = fma(qq0_1, k6_1, dv);
            dv = fma(qq0_2, k6_2, dv);
            dv = fma(qq0_3, k6_3, dv);
            dv = fma(qq0_4, k6_4, dv);
            dv = fma(qq0_5, k6_5, dv);
            dv = fma(qq0_6, k6_6, dv);
            dv = fma(qq0_7, k6_7, dv);
            dv = fma(qq0_8, k6_8, dv);
            dv = fma(qq0_9, k6_9, dv);
            dv = fma(qq0_10, k6_10, dv);
            dv = fma(qq0_11, k6_11, dv);
            dv = fma(qq0_12, k6_12, dv);
            dv = fma(qq0_13, k6_13, dv);
            dv = fma(qq0_14, k6_14, dv);
            dv = fma(qq0_15, k6_15, dv);
            s0_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc0)) { s0_6 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k6_0;
            dv = fma(qq1_1, k6_1, dv);
            dv = fma(qq1_2, k6_2, dv);
            dv = fma(qq1_3, k6_3, dv);
            dv = fma(qq1_4, k6_4, dv);
            dv = fma(qq1_5, k6_5, dv);
            dv = fma(qq1_6, k6_6, dv);
            dv = fma(qq1_7, k6_7, dv);
            dv = fma(qq1_8, k6_8, dv);
            dv = fma(qq1_9, k6_9, dv);
            dv = fma(qq1_10, k6_10, dv);
            dv = fma(qq1_11, k6_11, dv);
            dv = fma(qq1_12, k6_12, dv);
            dv = fma(qq1_13, k6_13, dv);
            dv = fma(qq1_14, k6_14, dv);
            dv = fma(qq1_15, k6_15, dv);
            s1_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc1)) { s1_6 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k6_0;
            dv = fma(qq2_1, k6_1, dv);
            dv = fma(qq2_2, k6_2, dv);
            dv = fma(qq2_3, k6_3, dv);
            dv = fma(qq2_4, k6_4, dv);
            dv = fma(qq2_5, k6_5, dv);
            dv = fma(qq2_6, k6_6, dv);
            dv = fma(qq2_7, k6_7, dv);
            dv = fma(qq2_8, k6_8, dv);
            dv = fma(qq2_9, k6_9, dv);
            dv = fma(qq2_10, k6_10, dv);
            dv = fma(qq2_11, k6_11, dv);
            dv = fma(qq2_12, k6_12, dv);
            dv = fma(qq2_13, k6_13, dv);
            dv = fma(qq2_14, k6_14, dv);
            dv = fma(qq2_15, k6_15, dv);
            s2_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc2)) { s2_6 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k6_0;
            dv = fma(qq3_1, k6_1, dv);
            dv = fma(qq3_2, k6_2, dv);
            dv = fma(qq3_3, k6_3, dv);
            dv = fma(qq3_4, k6_4, dv);
            dv = fma(qq3_5, k6_5, dv);
            dv = fma(qq3_6, k6_6, dv);
            dv = fma(qq3_7, k6_7, dv);
            dv = fma(qq3_8, k6_8, dv);
            dv = fma(qq3_9, k6_9, dv);
            dv = fma(qq3_10, k6_10, dv);
            dv = fma(qq3_11, k6_11, dv);
            dv = fma(qq3_12, k6_12, dv);
            dv = fma(qq3_13, k6_13, dv);
            dv = fma(qq3_14, k6_14, dv);
            dv = fma(qq3_15, k6_15, dv);
            s3_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc3)) { s3_6 = NEG_INF; }
        }
        let k7_0 = subgroupBroadcast(kl0, 7u);
        let k7_1 = subgroupBroadcast(kl1, 7u);
        let k7_2 = subgroupBroadcast(kl2, 7u);
        let k7_3 = subgroupBroadcast(kl3, 7u);
        let k7_4 = subgroupBroadcast(kl4, 7u);
        let k7_5 = subgroupBroadcast(kl5, 7u);
        let k7_6 = subgroupBroadcast(kl6, 7u);
        let k7_7 = subgroupBroadcast(kl7, 7u);
        let k7_8 = subgroupBroadcast(kl8, 7u);
        let k7_9 = subgroupBroadcast(kl9, 7u);
        let k7_10 = subgroupBroadcast(kl10, 7u);
        let k7_11 = subgroupBroadcast(kl11, 7u);
        let k7_12 = subgroupBroadcast(kl12, 7u);
        let k7_13 = subgroupBroadcast(kl13, 7u);
        let k7_14 = subgroupBroadcast(kl14, 7u);
        let k7_15 = subgroupBroadcast(kl15, 7u);
        {
            var dv = qq0_0 * k7_0;
            dv = fma(qq0_1, k7_1, dv);
            dv = fma(qq0_2, k7_2, dv);
            dv = fma(qq0_3, k7_3, dv);
            dv = fma(qq0_4, k7_4, dv);
            dv = fma(qq0_5, k7_5, dv);
            dv = fma(qq0_6, k7_6, dv);
            dv = fma(qq0_7, k7_7, dv);
            dv = fma(qq0_8, k7_8, dv);
            dv = fma(qq0_9, k7_9, dv);
            dv = fma(qq0_10, k7_10, dv);
            dv = fma(qq0_11, k7_11, dv);
            dv = fma(qq0_12, k7_12, dv);
            dv = fma(qq0_13, k7_13, dv);
            dv = fma(qq0_14, k7_14, dv);
            dv = fma(qq0_15, k7_15, dv);
            s0_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc0)) { s0_7 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k7_0;
            dv = fma(qq1_1, k7_1, dv);
            dv = fma(qq1_2, k7_2, dv);
            dv = fma(qq1_3, k7_3, dv);
            dv = fma(qq1_4, k7_4, dv);
            dv = fma(qq1_5, k7_5, dv);
            dv = fma(qq1_6, k7_6, dv);
            dv = fma(qq1_7, k7_7, dv);
            dv = fma(qq1_8, k7_8, dv);
            dv = fma(qq1_9, k7_9, dv);
            dv = fma(qq1_10, k7_10, dv);
            dv = fma(qq1_11, k7_11, dv);
            dv = fma(qq1_12, k7_12, dv);
            dv = fma(qq1_13, k7_13, dv);
            dv = fma(qq1_14, k7_14, dv);
            dv = fma(qq1_15, k7_15, dv);
            s1_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc1)) { s1_7 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k7_0;
            dv = fma(qq2_1, k7_1, dv);
            dv = fma(qq2_2, k7_2, dv);
            dv = fma(qq2_3, k7_3, dv);
            dv = fma(qq2_4, k7_4, dv);
            dv = fma(qq2_5, k7_5, dv);
            dv = fma(qq2_6, k7_6, dv);
            dv = fma(qq2_7, k7_7, dv);
            dv = fma(qq2_8, k7_8, dv);
            dv = fma(qq2_9, k7_9, dv);
            dv = fma(qq2_10, k7_10, dv);
            dv = fma(qq2_11, k7_11, dv);
            dv = fma(qq2_12, k7_12, dv);
            dv = fma(qq2_13, k7_13, dv);
            dv = fma(qq2_14, k7_14, dv);
            dv = fma(qq2_15, k7_15, dv);
            s2_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc2)) { s2_7 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k7_0;
            dv = fma(qq3_1, k7_1, dv);
            dv = fma(qq3_2, k7_2, dv);
            dv = fma(qq3_3, k7_3, dv);
            dv = fma(qq3_4, k7_4, dv);
            dv = fma(qq3_5, k7_5, dv);
            dv = fma(qq3_6, k7_6, dv);
            dv = fma(qq3_7, k7_7, dv);
            dv = fma(qq3_8, k7_8, dv);
            dv = fma(qq3_9, k7_9, dv);
            dv = fma(qq3_10, k7_10, dv);
            dv = fma(qq3_11, k7_11, dv);
            dv = fma(qq3_12, k7_12, dv);
            dv = fma(qq3_13, k7_13, dv);
            dv = fma(qq3_14, k7_14, dv);
            dv = fma(qq3_15, k7_15, dv);
            s3_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc3)) { s3_7 = NEG_INF; }
        }
        let mb0 = max(m0, max(max(max(max(max(max(max(s0_0, s0_1), s0_2), s0_3), s0_4), s0_5), s0_6), s0_7));
        let corr0 = exp(m0 - mb0);
        let w0_0 = exp(s0_0 - mb0);
        let w0_1 = exp(s0_1 - mb0);
        let w0_2 = exp(s0_2 - mb0);
        let w0_3 = exp(s0_3 - mb0);
        let w0_4 = exp(s0_4 - mb0);
        let w0_5 = exp(s0_5 - mb0);
        let w0_6 = exp(s0_6 - mb0);
        let w0_7 = exp(s0_7 - mb0);
        sum0 = sum0 * corr0 + w0_0 + w0_1 + w0_2 + w0_3 + w0_4 + w0_5 + w0_6 + w0_7;
        m0 = mb0;
        a0_0 = a0_0 * corr0;
        a0_1 = a0_1 * corr0;
        a0_2 = a0_2 * corr0;
        a0_3 = a0_3 * corr0;
        a0_4 = a0_4 * corr0;
        a0_5 = a0_5 * corr0;
        a0_6 = a0_6 * corr0;
        a0_7 = a0_7 * corr0;
        a0_8 = a0_8 * corr0;
        a0_9 = a0_9 * corr0;
        a0_10 = a0_10 * corr0;
        a0_11 = a0_11 * corr0;
        a0_12 = a0_12 * corr0;
        a0_13 = a0_13 * corr0;
        a0_14 = a0_14 * corr0;
        a0_15 = a0_15 * corr0;
        let mb1 = max(m1, max(max(max(max(max(max(max(s1_0, s1_1), s1_2), s1_3), s1_4), s1_5), s1_6), s1_7));
        let corr1 = exp(m1 - mb1);
        let w1_0 = exp(s1_0 - mb1);
        let w1_1 = exp(s1_1 - mb1);
        let w1_2 = exp(s1_2 - mb1);
        let w1_3 = exp(s1_3 - mb1);
        let w1_4 = exp(s1_4 - mb1);
        let w1_5 = exp(s1_5 - mb1);
        let w1_6 = exp(s1_6 - mb1);
        let w1_7 = exp(s1_7 - mb1);
        sum1 = sum1 * corr1 + w1_0 + w1_1 + w1_2 + w1_3 + w1_4 + w1_5 + w1_6 + w1_7;
        m1 = mb1;
        a1_0 = a1_0 * corr1;
        a1_1 = a1_1 * corr1;
        a1_2 = a1_2 * corr1;
        a1_3 = a1_3 * corr1;
        a1_4 = a1_4 * corr1;
        a1_5 = a1_5 * corr1;
        a1_6 = a1_6 * corr1;
        a1_7 = a1_7 * corr1;
        a1_8 = a1_8 * corr1;
        a1_9 = a1_9 * corr1;
        a1_10 = a1_10 * corr1;
        a1_11 = a1_11 * corr1;
        a1_12 = a1_12 * corr1;
        a1_13 = a1_13 * corr1;
        a1_14 = a1_14 * corr1;
        a1_15 = a1_15 * corr1;
        let mb2 = max(m2, max(max(max(max(max(max(max(s2_0, s2_1), s2_2), s2_3), s2_4), s2_5), s2_6), s2_7));
        let corr2 = exp(m2 - mb2);
        let w2_0 = exp(s2_0 - mb2);
        let w2_1 = exp(s2_1 - mb2);
        let w2_2 = exp(s2_2 - mb2);
        let w2_3 = exp(s2_3 - mb2);
        let w2_4 = exp(s2_4 - mb2);
        let w2_5 = exp(s2_5 - mb2);
        let w2_6 = exp(s2_6 - mb2);
        let w2_7 = exp(s2_7 - mb2);
        sum2 = sum2 * corr2 + w2_0 + w2_1 + w2_2 + w2_3 + w2_4 + w2_5 + w2_6 + w2_7;
        m2 = mb2;
        a2_0 = a2_0 * corr2;
        a2_1 = a2_1 * corr2;
        a2_2 = a2_2 * corr2;
        a2_3 = a2_3 * corr2;
        a2_4 = a2_4 * corr2;
        a2_5 = a2_5 * corr2;
        a2_6 = a2_6 * corr2;
        a2_7 = a2_7 * corr2;
        a2_8 = a2_8 * corr2;
        a2_9 = a2_9 * corr2;
        a2_10 = a2_10 * corr2;
        a2_11 = a2_11 * corr2;
        a2_12 = a2_12 * corr2;
        a2_13 = a2_13 * corr2;
        a2_14 = a2_14 * corr2;
        a2_15 = a2_15 * corr2;
        let mb3 = max(m3, max(max(max(max(max(max(max(s3_0, s3_1), s3_2), s3_3), s3_4), s3_5), s3_6), s3_7));
        let corr3 = exp(m3 - mb3);
        let w3_0 = exp(s3_0 - mb3);
        let w3_1 = exp(s3_1 - mb3);
        let w3_2 = exp(s3_2 - mb3);
        let w3_3 = exp(s3_3 - mb3);
        let w3_4 = exp(s3_4 - mb3);
        let w3_5 = exp(s3_5 - mb3);
        let w3_6 = exp(s3_6 - mb3);
        let w3_7 = exp(s3_7 - mb3);
        sum3 = sum3 * corr3 + w3_0 + w3_1 + w3_2 + w3_3 + w3_4 + w3_5 + w3_6 + w3_7;
        m3 = mb3;
        a3_0 = a3_0 * corr3;
        a3_1 = a3_1 * corr3;
        a3_2 = a3_2 * corr3;
        a3_3 = a3_3 * corr3;
        a3_4 = a3_4 * corr3;
        a3_5 = a3_5 * corr3;
        a3_6 = a3_6 * corr3;
        a3_7 = a3_7 * corr3;
        a3_8 = a3_8 * corr3;
        a3_9 = a3_9 * corr3;
        a3_10 = a3_10 * corr3;
        a3_11 = a3_11 * corr3;
        a3_12 = a3_12 * corr3;
        a3_13 = a3_13 * corr3;
        a3_14 = a3_14 * corr3;
        a3_15 = a3_15 * corr3;
        let v0_0 = subgroupBroadcast(vl0, 0u);
        let v0_1 = subgroupBroadcast(vl1, 0u);
        let v0_2 = subgroupBroadcast(vl2, 0u);
        let v0_3 = subgroupBroadcast(vl3, 0u);
        let v0_4 = subgroupBroadcast(vl4, 0u);
        let v0_5 = subgroupBroadcast(vl5, 0u);
        let v0_6 = subgroupBroadcast(vl6, 0u);
        let v0_7 = subgroupBroadcast(vl7, 0u);
        let v0_8 = subgroupBroadcast(vl8, 0u);
        let v0_9 = subgroupBroadcast(vl9, 0u);
        let v0_10 = subgroupBroadcast(vl10, 0u);
        let v0_11 = subgroupBroadcast(vl11, 0u);
        let v0_12 = subgroupBroadcast(vl12, 0u);
        let v0_13 = subgroupBroadcast(vl13, 0u);
        let v0_14 = subgroupBroadcast(vl14, 0u);
        let v0_15 = subgroupBroadcast(vl15, 0u);
        let ww0_0 = vec4<f32>(w0_0);
        a0_0 = fma(ww0_0, v0_0, a0_0);
        a0_1 = fma(ww0_0, v0_1, a0_1);
        a0_2 = fma(ww0_0, v0_2, a0_2);
        a0_3 = fma(ww0_0, v0_3, a0_3);
        a0_4 = fma(ww0_0, v0_4, a0_4);
        a0_5 = fma(ww0_0, v0_5, a0_5);
        a0_6 = fma(ww0_0, v0_6, a0_6);
        a0_7 = fma(ww0_0, v0_7, a0_7);
        a0_8 = fma(ww0_0, v0_8, a0_8);
        a0_9 = fma(ww0_0, v0_9, a0_9);
        a0_10 = fma(ww0_0, v0_10, a0_10);
        a0_11 = fma(ww0_0, v0_11, a0_11);
        a0_12 = fma(ww0_0, v0_12, a0_12);
        a0_13 = fma(ww0_0, v0_13, a0_13);
        a0_14 = fma(ww0_0, v0_14, a0_14);
        a0_15 = fma(ww0_0, v0_15, a0_15);
        let ww1_0 = vec4<f32>(w1_0);
        a1_0 = fma(ww1_0, v0_0, a1_0);
        a1_1 = fma(ww1_0, v0_1, a1_1);
        a1_2 = fma(ww1_0, v0_2, a1_2);
        a1_3 = fma(ww1_0, v0_3, a1_3);
        a1_4 = fma(ww1_0, v0_4, a1_4);
        a1_5 = fma(ww1_0, v0_5, a1_5);
        a1_6 = fma(ww1_0, v0_6, a1_6);
        a1_7 = fma(ww1_0, v0_7, a1_7);
        a1_8 = fma(ww1_0, v0_8, a1_8);
        a1_9 = fma(ww1_0, v0_9, a1_9);
        a1_10 = fma(ww1_0, v0_10, a1_10);
        a1_11 = fma(ww1_0, v0_11, a1_11);
        a1_12 = fma(ww1_0, v0_12, a1_12);
        a1_13 = fma(ww1_0, v0_13, a1_13);
        a1_14 = fma(ww1_0, v0_14, a1_14);
        a1_15 = fma(ww1_0, v0_15, a1_15);
        let ww2_0 = vec4<f32>(w2_0);
        a2_0 = fma(ww2_0, v0_0, a2_0);
        a2_1 = fma(ww2_0, v0_1, a2_1);
        a2_2 = fma(ww2_0, v0_2, a2_2);
        a2_3 = fma(ww2_0, v0_3, a2_3);
        a2_4 = fma(ww2_0, v0_4, a2_4);
        a2_5 = fma(ww2_0, v0_5, a2_5);
        a2_6 = fma(ww2_0, v0_6, a2_6);
        a2_7 = fma(ww2_0, v0_7, a2_7);
        a2_8 = fma(ww2_0, v0_8, a2_8);
        a2_9 = fma(ww2_0, v0_9, a2_9);
        a2_10 = fma(ww2_0, v0_10, a2_10);
        a2_11 = fma(ww2_0, v0_11, a2_11);
        a2_12 = fma(ww2_0, v0_12, a2_12);
        a2_13 = fma(ww2_0, v0_13, a2_13);
        a2_14 = fma(ww2_0, v0_14, a2_14);
        a2_15 = fma(ww2_0, v0_15, a2_15);
        let ww3_0 = vec4<f32>(w3_0);
        a3_0 = fma(ww3_0, v0_0, a3_0);
        a3_1 = fma(ww3_0, v0_1, a3_1);
        a3_2 = fma(ww3_0, v0_2, a3_2);
        a3_3 = fma(ww3_0, v0_3, a3_3);
        a3_4 = fma(ww3_0, v0_4, a3_4);
        a3_5 = fma(ww3_0, v0_5, a3_5);
        a3_6 = fma(ww3_0, v0_6, a3_6);
        a3_7 = fma(ww3_0, v0_7, a3_7);
        a3_8 = fma(ww3_0, v0_8, a3_8);
        a3_9 = fma(ww3_0, v0_9, a3_9);
        a3_10 = fma(ww3_0, v0_10, a3_10);
        a3_11 = fma(ww3_0, v0_11, a3_11);
        a3_12 = fma(ww3_0, v0_12, a3_12);
        a3_13 = fma(ww3_0, v0_13, a3_13);
        a3_14 = fma(ww3_0, v0_14, a3_14);
        a3_15 = fma(ww3_0, v0_15, a3_15);
        let v1_0 = subgroupBroadcast(vl0, 1u);
        let v1_1 = subgroupBroadcast(vl1, 1u);
        let v1_2 = subgroupBroadcast(vl2, 1u);
        let v1_3 = subgroupBroadcast(vl3, 1u);
        let v1_4 = subgroupBroadcast(vl4, 1u);
        let v1_5 = subgroupBroadcast(vl5, 1u);
        let v1_6 = subgroupBroadcast(vl6, 1u);
        let v1_7 = subgroupBroadcast(vl7, 1u);
        let v1_8 = subgroupBroadcast(vl8, 1u);
        let v1_9 = subgroupBroadcast(vl9, 1u);
        let v1_10 = subgroupBroadcast(vl10, 1u);
        let v1_11 = subgroupBroadcast(vl11, 1u);
        let v1_12 = subgroupBroadcast(vl12, 1u);
        let v1_13 = subgroupBroadcast(vl13, 1u);
        let v1_14 = subgroupBroadcast(vl14, 1u);
        let v1_15 = subgroupBroadcast(vl15, 1u);
        let ww0_1 = vec4<f32>(w0_1);
        a0_0 = fma(ww0_1, v1_0, a0_0);
        a0_1 = fma(ww0_1, v1_1, a0_1);
        a0_2 = fma(ww0_1, v1_2, a0_2);
        a0_3 = fma(ww0_1, v1_3, a0_3);
        a0_4 = fma(ww0_1, v1_4, a0_4);
        a0_5 = fma(ww0_1, v1_5, a0_5);
        a0_6 = fma(ww0_1, v1_6, a0_6);
        a0_7 = fma(ww0_1, v1_7, a0_7);
        a0_8 = fma(ww0_1, v1_8, a0_8);
        a0_9 = fma(ww0_1, v1_9, a0_9);
        a0_10 = fma(ww0_1, v1_10, a0_10);
        a0_11 = fma(ww0_1, v1_11, a0_11);
        a0_12 = fma(ww0_1, v1_12, a0_12);
        a0_13 = fma(ww0_1, v1_13, a0_13);
        a0_14 = fma(ww0_1, v1_14, a0_14);
        a0_15 = fma(ww0_1, v1_15, a0_15);
        let ww1_1 = vec4<f32>(w1_1);
        a1_0 = fma(ww1_1, v1_0, a1_0);
        a1_1 = fma(ww1_1, v1_1, a1_1);
        a1_2 = fma(ww1_1, v1_2, a1_2);
        a1_3 = fma(ww1_1, v1_3, a1_3);
        a1_4 = fma(ww1_1, v1_4, a1_4);
        a1_5 = fma(ww1_1, v1_5, a1_5);
        a1_6 = fma(ww1_1, v1_6, a1_6);
        a1_7 = fma(ww1_1, v1_7, a1_7);
        a1_8 = fma(ww1_1, v1_8, a1_8);
        a1_9 = fma(ww1_1, v1_9, a1_9);
        a1_10 = fma(ww1_1, v1_10, a1_10);
        a1_11 = fma(ww1_1, v1_11, a1_11);
        a1_12 = fma(ww1_1, v1_12, a1_12);
        a1_13 = fma(ww1_1, v1_13, a1_13);
        a1_14 = fma(ww1_1, v1_14, a1_14);
        a1_15 = fma(ww1_1, v1_15, a1_15);
        let ww2_1 = vec4<f32>(w2_1);
        a2_0 = fma(ww2_1, v1_0, a2_0);
        a2_1 = fma(ww2_1, v1_1, a2_1);
        a2_2 = fma(ww2_1, v1_2, a2_2);
        a2_3 = fma(ww2_1, v1_3, a2_3);
        a2_4 = fma(ww2_1, v1_4, a2_4);
        a2_5 = fma(ww2_1, v1_5, a2_5);
        a2_6 = fma(ww2_1, v1_6, a2_6);
        a2_7 = fma(ww2_1, v1_7, a2_7);
        a2_8 = fma(ww2_1, v1_8, a2_8);
        a2_9 = fma(ww2_1, v1_9, a2_9);
        a2_10 = fma(ww2_1, v1_10, a2_10);
        a2_11 = fma(ww2_1, v1_11, a2_11);
        a2_12 = fma(ww2_1, v1_12, a2_12);
        a2_13 = fma(ww2_1, v1_13, a2_13);
        a2_14 = fma(ww2_1, v1_14, a2_14);
        a2_15 = fma(ww2_1, v1_15, a2_15);
        let ww3_1 = vec4<f32>(w3_1);
        a3_0 = fma(ww3_1, v1_0, a3_0);
        a3_1 = fma(ww3_1, v1_1, a3_1);
        a3_2 = fma(ww3_1, v1_2, a3_2);
        a3_3 = fma(ww3_1, v1_3, a3_3);
        a3_4 = fma(ww3_1, v1_4, a3_4);
        a3_5 = fma(ww3_1, v1_5, a3_5);
        a3_6 = fma(ww3_1, v1_6, a3_6);
        a3_7 = fma(ww3_1, v1_7, a3_7);
        a3_8 = fma(ww3_1, v1_8, a3_8);
        a3_9 = fma(ww3_1, v1_9, a3_9);
        a3_10 = fma(ww3_1, v1_10, a3_10);
        a3_11 = fma(ww3_1, v1_11, a3_11);
        a3_12 = fma(ww3_1, v1_12, a3_12);
        a3_13 = fma(ww3_1, v1_13, a3_13);
        a3_14 = fma(ww3_1, v1_14, a3_14);
        a3_15 = fma(ww3_1, v1_15, a3_15);
        let v2_0 = subgroupBroadcast(vl0, 2u);
        let v2_1 = subgroupBroadcast(vl1, 2u);
        let v2_2 = subgroupBroadcast(vl2, 2u);
        let v2_3 = subgroupBroadcast(vl3, 2u);
        let v2_4 = subgroupBroadcast(vl4, 2u);
        let v2_5 = subgroupBroadcast(vl5, 2u);
        let v2_6 = subgroupBroadcast(vl6, 2u);
        let v2_7 = subgroupBroadcast(vl7, 2u);
        let v2_8 = subgroupBroadcast(vl8, 2u);
        let v2_9 = subgroupBroadcast(vl9, 2u);
        let v2_10 = subgroupBroadcast(vl10, 2u);
        let v2_11 = subgroupBroadcast(vl11, 2u);
        let v2_12 = subgroupBroadcast(vl12, 2u);
        let v2_13 = subgroupBroadcast(vl13, 2u);
        let v2_14 = subgroupBroadcast(vl14, 2u);
        let v2_15 = subgroupBroadcast(vl15, 2u);
        let ww0_2 = vec4<f32>(w0_2);
        a0_0 = fma(ww0_2, v2_0, a0_0);
        a0_1 = fma(ww0_2, v2_1, a0_1);
        a0_2 = fma(ww0_2, v2_2, a0_2);
        a0_3 = fma(ww0_2, v2_3, a0_3);
        a0_4 = fma(ww0_2, v2_4, a0_4);
        a0_5 = fma(ww0_2, v2_5, a0_5);
        a0_6 = fma(ww0_2, v2_6, a0_6);
        a0_7 = fma(ww0_2, v2_7, a0_7);
        a0_8 = fma(ww0_2, v2_8, a0_8);
        a0_9 = fma(ww0_2, v2_9, a0_9);
        a0_10 = fma(ww0_2, v2_10, a0_10);
        a0_11 = fma(ww0_2, v2_11, a0_11);
        a0_12 = fma(ww0_2, v2_12, a0_12);
        a0_13 = fma(ww0_2, v2_13, a0_13);
        a0_14 = fma(ww0_2, v2_14, a0_14);
        a0_15 = fma(ww0_2, v2_15, a0_15);
        let ww1_2 = vec4<f32>(w1_2);
        a1_0 = fma(ww1_2, v2_0, a1_0);
        a1_1 = fma(ww1_2, v2_1, a1_1);
        a1_2 = fma(ww1_2, v2_2, a1_2);
        a1_3 = fma(ww1_2, v2_3, a1_3);
        a1_4 = fma(ww1_2, v2_4, a1_4);
        a1_5 = fma(ww1_2, v2_5, a1_5);
        a1_6 = fma(ww1_2, v2_6, a1_6);
        a1_7 = fma(ww1_2, v2_7, a1_7);
        a1_8 = fma(ww1_2, v2_8, a1_8);
        a1_9 = fma(ww1_2, v2_9, a1_9);
        a1_10 = fma(ww1_2, v2_10, a1_10);
        a1_11 = fma(ww1_2, v2_11, a1_11);
        a1_12 = fma(ww1_2, v2_12, a1_12);
        a1_13 = fma(ww1_2, v2_13, a1_13);
        a1_14 = fma(ww1_2, v2_14, a1_14);
        a1_15 = fma(ww1_2, v2_15, a1_15);
        let ww2_2 = vec4<f32>(w2_2);
        a2_0 = fma(ww2_2, v2_0, a2_0);
        a2_1 = fma(ww2_2, v2_1, a2_1);
        a2_2 = fma(ww2_2, v2_2, a2_2);
        a2_3 = fma(ww2_2, v2_3, a2_3);
        a2_4 = fma(ww2_2, v2_4, a2_4);
        a2_5 = fma(ww2_2, v2_5, a2_5);
        a2_6 = fma(ww2_2, v2_6, a2_6);
        a2_7 = fma(ww2_2, v2_7, a2_7);
        a2_8 = fma(ww2_2, v2_8, a2_8);
        a2_9 = fma(ww2_2, v2_9, a2_9);
        a2_10 = fma(ww2_2, v2_10, a2_10);
        a2_11 = fma(ww2_2, v2_11, a2_11);
        a2_12 = fma(ww2_2, v2_12, a2_12);
        a2_13 = fma(ww2_2, v2_13, a2_13);
        a2_14 = fma(ww2_2, v2_14, a2_14);
        a2_15 = fma(ww2_2, v2_15, a2_15);
        let ww3_2 = vec4<f32>(w3_2);
        a3_0 = fma(ww3_2, v2_0, a3_0);
        a3_1 = fma(ww3_2, v2_1, a3_1);
        a3_2 = fma(ww3_2, v2_2, a3_2);
        a3_3 = fma(ww3_2, v2_3, a3_3);
        a3_4 = fma(ww3_2, v2_4, a3_4);
        a3_5 = fma(ww3_2, v2_5, a3_5);
        a3_6 = fma(ww3_2, v2_6, a3_6);
        a3_7 = fma(ww3_2, v2_7, a3_7);
        a3_8 = fma(ww3_2, v2_8, a3_8);
        a3_9 = fma(ww3_2, v2_9, a3_9);
        a3_10 = fma(ww3_2, v2_10, a3_10);
        a3_11 = fma(ww3_2, v2_11, a3_11);
        a3_12 = fma(ww3_2, v2_12, a3_12);
        a3_13 = fma(ww3_2, v2_13, a3_13);
        a3_14 = fma(ww3_2, v2_14, a3_14);
        a3_15 = fma(ww3_2, v2_15, a3_15);
        let v3_0 = subgroupBroadcast(vl0, 3u);
        let v3_1 = subgroupBroadcast(vl1, 3u);
        let v3_2 = subgroupBroadcast(vl2, 3u);
        let v3_3 = subgroupBroadcast(vl3, 3u);
        let v3_4 = subgroupBroadcast(vl4, 3u);
        let v3_5 = subgroupBroadcast(vl5, 3u);
        let v3_6 = subgroupBroadcast(vl6, 3u);
        let v3_7 = subgroupBroadcast(vl7, 3u);
        let v3_8 = subgroupBroadcast(vl8, 3u);
        let v3_9 = subgroupBroadcast(vl9, 3u);
        let v3_10 = subgroupBroadcast(vl10, 3u);
        let v3_11 = subgroupBroadcast(vl11, 3u);
        let v3_12 = subgroupBroadcast(vl12, 3u);
        let v3_13 = subgroupBroadcast(vl13, 3u);
        let v3_14 = subgroupBroadcast(vl14, 3u);
        let v3_15 = subgroupBroadcast(vl15, 3u);
        let ww0_3 = vec4<f32>(w0_3);
        a0_0 = fma(ww0_3, v3_0, a0_0);
        a0_1 = fma(ww0_3, v3_1, a0_1);
        a0_2 = fma(ww0_3, v3_2, a0_2);
        a0_3 = fma(ww0_3, v3_3, a0_3);
        a0_4 = fma(ww0_3, v3_4, a0_4);
        a0_5 = fma(ww0_3, v3_5, a0_5);
        a0_6 = fma(ww0_3, v3_6, a0_6);
        a0_7 = fma(ww0_3, v3_7, a0_7);
        a0_8 = fma(ww0_3, v3_8, a0_8);
        a0_9 = fma(ww0_3, v3_9, a0_9);
        a0_10 = fma(ww0_3, v3_10, a0_10);
        a0_11 = fma(ww0_3, v3_11, a0_11);
        a0_12 = fma(ww0_3, v3_12, a0_12);
        a0_13 = fma(ww0_3, v3_13, a0_13);
        a0_14 = fma(ww0_3, v3_14, a0_14);
        a0_15 = fma(ww0_3, v3_15, a0_15);
        let ww1_3 = vec4<f32>(w1_3);
        a1_0 = fma(ww1_3, v3_0, a1_0);
        a1_1 = fma(ww1_3, v3_1, a1_1);
        a1_2 = fma(ww1_3, v3_2, a1_2);
        a1_3 = fma(ww1_3, v3_3, a1_3);
        a1_4 = fma(ww1_3, v3_4, a1_4);
        a1_5 = fma(ww1_3, v3_5, a1_5);
        a1_6 = fma(ww1_3, v3_6, a1_6);
        a1_7 = fma(ww1_3, v3_7, a1_7);
        a1_8 = fma(ww1_3, v3_8, a1_8);
        a1_9 = fma(ww1_3, v3_9, a1_9);
        a1_10 = fma(ww1_3, v3_10, a1_10);
        a1_11 = fma(ww1_3, v3_11, a1_11);
        a1_12 = fma(ww1_3, v3_12, a1_12);
        a1_13 = fma(ww1_3, v3_13, a1_13);
        a1_14 = fma(ww1_3, v3_14, a1_14);
        a1_15 = fma(ww1_3, v3_15, a1_15);
        let ww2_3 = vec4<f32>(w2_3);
        a2_0 = fma(ww2_3, v3_0, a2_0);
        a2_1 = fma(ww2_3, v3_1, a2_1);
        a2_2 = fma(ww2_3, v3_2, a2_2);
        a2_3 = fma(ww2_3, v3_3, a2_3);
        a2_4 = fma(ww2_3, v3_4, a2_4);
        a2_5 = fma(ww2_3, v3_5, a2_5);
        a2_6 = fma(ww2_3, v3_6, a2_6);
        a2_7 = fma(ww2_3, v3_7, a2_7);
        a2_8 = fma(ww2_3, v3_8, a2_8);
        a2_9 = fma(ww2_3, v3_9, a2_9);
        a2_10 = fma(ww2_3, v3_10, a2_10);
        a2_11 = fma(ww2_3, v3_11, a2_11);
        a2_12 = fma(ww2_3, v3_12, a2_12);
        a2_13 = fma(ww2_3, v3_13, a2_13);
        a2_14 = fma(ww2_3, v3_14, a2_14);
        a2_15 = fma(ww2_3, v3_15, a2_15);
        let ww3_3 = vec4<f32>(w3_3);
        a3_0 = fma(ww3_3, v3_0, a3_0);
        a3_1 = fma(ww3_3, v3_1, a3_1);
        a3_2 = fma(ww3_3, v3_2, a3_2);
        a3_3 = fma(ww3_3, v3_3, a3_3);
        a3_4 = fma(ww3_3, v3_4, a3_4);
        a3_5 = fma(ww3_3, v3_5, a3_5);
        a3_6 = fma(ww3_3, v3_6, a3_6);
        a3_7 = fma(ww3_3, v3_7, a3_7);
        a3_8 = fma(ww3_3, v3_8, a3_8);
        a3_9 = fma(ww3_3, v3_9, a3_9);
        a3_10 = fma(ww3_3, v3_10, a3_10);
        a3_11 = fma(ww3_3, v3_11, a3_11);
        a3_12 = fma(ww3_3, v3_12, a3_12);
        a3_13 = fma(ww3_3, v3_13, a3_13);
        a3_14 = fma(ww3_3, v3_14, a3_14);
        a3_15 = fma(ww3_3, v3_15, a3_15);
        let v4_0 = subgroupBroadcast(vl0, 4u);
        let v4_1 = subgroupBroadcast(vl1, 4u);
        let v4_2 = subgroupBroadcast(vl2, 4u);
        let v4_3 = subgroupBroadcast(vl3, 4u);
        let v4_4 = subgroupBroadcast(vl4, 4u);
        let v4_5 = subgroupBroadcast(vl5, 4u);
        let v4_6 = subgroupBroadcast(vl6, 4u);
        let v4_7 = subgroupBroadcast(vl7, 4u);
        let v4_8 = subgroupBroadcast(vl8, 4u);
        let v4_9 = subgroupBroadcast(vl9, 4u);
        let v4_10 = subgroupBroadcast(vl10, 4u);
        let v4_11 = subgroupBroadcast(vl11, 4u);
        let v4_12 = subgroupBroadcast(vl12, 4u);
        let v4_13 = subgroupBroadcast(vl13, 4u);
        let v4_14 = subgroupBroadcast(vl14, 4u);
        let v4_15 = subgroupBroadcast(vl15, 4u);
        let ww0_4 = vec4<f32>(w0_4);
        a0_0 = fma(ww0_4, v4_0, a0_0);
        a0_1 = fma(ww0_4, v4_1, a0_1);
        a0_2 = fma(ww0_4, v4_2, a0_2);
        a0_3 = fma(ww0_4, v4_3, a0_3);
        a0_4 = fma(ww0_4, v4_4, a0_4);
        a0_5 = fma(ww0_4, v4_5, a0_5);
        a0_6 = fma(ww0_4, v4_6, a0_6);
        a0_7 = fma(ww0_4, v4_7, a0_7);
        a0_8 = fma(ww0_4, v4_8, a0_8);
        a0_9 = fma(ww0_4, v4_9, a0_9);
        a0_10 = fma(ww0_4, v4_10, a0_10);
        a0_11 = fma(ww0_4, v4_11, a0_11);
        a0_12 = fma(ww0_4, v4_12, a0_12);
        a0_13 = fma(ww0_4, v4_13, a0_13);
        a0_14 = fma(ww0_4, v4_14, a0_14);
        a0_15 = fma(ww0_4, v4_15, a0_15);
        let ww1_4 = vec4<f32>(w1_4);
        a1_0 = fma(ww1_4, v4_0, a1_0);
        a1_1 = fma(ww1_4, v4_1, a1_1);
        a1_2 = fma(ww1_4, v4_2, a1_2);
        a1_3 = fma(ww1_4, v4_3, a1_3);
        a1_4 = fma(ww1_4, v4_4, a1_4);
        a1_5 = fma(ww1_4, v4_5, a1_5);
        a1_6 = fma(ww1_4, v4_6, a1_6);
        a1_7 = fma(ww1_4, v4_7, a1_7);
        a1_8 = fma(ww1_4, v4_8, a1_8);
        a1_9 = fma(ww1_4, v4_9, a1_9);
        a1_10 = fma(ww1_4, v4_10, a1_10);
        a1_11 = fma(ww1_4, v4_11, a1_11);
        a1_12 = fma(ww1_4, v4_12, a1_12);
        a1_13 = fma(ww1_4, v4_13, a1_13);
        a1_14 = fma(ww1_4, v4_14, a1_14);
        a1_15 = fma(ww1_4, v4_15, a1_15);
        let ww2_4 = vec4<f32>(w2_4);
        a2_0 = fma(ww2_4, v4_0, a2_0);
        a2_1 = fma(ww2_4, v4_1, a2_1);
        a2_2 = fma(ww2_4, v4_2, a2_2);
        a2_3 = fma(ww2_4, v4_3, a2_3);
        a2_4 = fma(ww2_4, v4_4, a2_4);
        a2_5 = fma(ww2_4, v4_5, a2_5);
        a2_6 = fma(ww2_4, v4_6, a2_6);
        a2_7 = fma(ww2_4, v4_7, a2_7);
        a2_8 = fma(ww2_4, v4_8, a2_8);
        a2_9 = fma(ww2_4, v4_9, a2_9);
        a2_10 = fma(ww2_4, v4_10, a2_10);
        a2_11 = fma(ww2_4, v4_11, a2_11);
        a2_12 = fma(ww2_4, v4_12, a2_12);
        a2_13 = fma(ww2_4, v4_13, a2_13);
        a2_14 = fma(ww2_4, v4_14, a2_14);
        a2_15 = fma(ww2_4, v4_15, a2_15);
        let ww3_4 = vec4<f32>(w3_4);
        a3_0 = fma(ww3_4, v4_0, a3_0);
        a3_1 = fma(ww3_4, v4_1, a3_1);
        a3_2 = fma(ww3_4, v4_2, a3_2);
        a3_3 = fma(ww3_4, v4_3, a3_3);
        a3_4 = fma(ww3_4, v4_4, a3_4);
        a3_5 = fma(ww3_4, v4_5, a3_5);
        a3_6 = fma(ww3_4, v4_6, a3_6);
        a3_7 = fma(ww3_4, v4_7, a3_7);
        a3_8 = fma(ww3_4, v4_8, a3_8);
        a3_9 = fma(ww3_4, v4_9, a3_9);
        a3_10 = fma(ww3_4, v4_10, a3_10);
        a3_11 = fma(ww3_4, v4_11, a3_11);
        a3_12 = fma(ww3_4, v4_12, a3_12);
        a3_13 = fma(ww3_4, v4_13, a3_13);
        a3_14 = fma(ww3_4, v4_14, a3_14);
        a3_15 = fma(ww3_4, v4_15, a3_15);
        let v5_0 = subgroupBroadcast(vl0, 5u);
        let v5_1 = subgroupBroadcast(vl1, 5u);
        let v5_2 = subgroupBroadcast(vl2, 5u);
        let v5_3 = subgroupBroadcast(vl3, 5u);
        let v5_4 = subgroupBroadcast(vl4, 5u);
        let v5_5 = subgroupBroadcast(vl5, 5u);
        let v5_6 = subgroupBroadcast(vl6, 5u);
        let v5_7 = subgroupBroadcast(vl7, 5u);
        let v5_8 = subgroupBroadcast(vl8, 5u);
        let v5_9 = subgroupBroadcast(vl9, 5u);
        let v5_10 = subgroupBroadcast(vl10, 5u);
        let v5_11 = subgroupBroadcast(vl11, 5u);
        let v5_12 = subgroupBroadcast(vl12, 5u);
        let v5_13 = subgroupBroadcast(vl13, 5u);
        let v5_14 = subgroupBroadcast(vl14, 5u);
        let v5_15 = subgroupBroadcast(vl15, 5u);
        let ww0_5 = vec4<f32>(w0_5);
        a0_0 = fma(ww0_5, v5_0, a0_0);
        a0_1 = fma(ww0_5, v5_1, a0_1);
        a0_2 = fma(ww0_5, v5_2, a0_2);
        a0_3 = fma(ww0_5, v5_3, a0_3);
        a0_4 = fma(ww0_5, v5_4, a0_4);
        a0_5 = fma(ww0_5, v5_5, a0_5);
        a0_6 = fma(ww0_5, v5_6, a0_6);
        a0_7 = fma(ww0_5, v5_7, a0_7);
        a0_8 = fma(ww0_5, v5_8, a0_8);
        a0_9 = fma(ww0_5, v5_9, a0_9);
        a0_10 = fma(ww0_5, v5_10, a0_10);
        a0_11 = fma(ww0_5, v5_11, a0_11);
        a0_12 = fma(ww0_5, v5_12, a0_12);
        a0_13 = fma(ww0_5, v5_13, a0_13);
        a0_14 = fma(ww0_5, v5_14, a0_14);
        a0_15 = fma(ww0_5, v5_15, a0_15);
        let ww1_5 = vec4<f32>(w1_5);
        a1_0 = fma(ww1_5, v5_0, a1_0);
        a1_1 = fma(ww1_5, v5_1, a1_1);
        a1_2 = fma(ww1_5, v5_2, a1_2);
        a1_3 = fma(ww1_5, v5_3, a1_3);
        a1_4 = fma(ww1_5, v5_4, a1_4);
        a1_5 = fma(ww1_5, v5_5, a1_5);
        a1_6 = fma(ww1_5, v5_6, a1_6);
        a1_7 = fma(ww1_5, v5_7, a1_7);
        a1_8 = fma(ww1_5, v5_8, a1_8);
        a1_9 = fma(ww1_5, v5_9, a1_9);
        a1_10 = fma(ww1_5, v5_10, a1_10);
        a1_11 = fma(ww1_5, v5_11, a1_11);
        a1_12 = fma(ww1_5, v5_12, a1_12);
        a1_13 = fma(ww1_5, v5_13, a1_13);
        a1_14 = fma(ww1_5, v5_14, a1_14);
        a1_15 = fma(ww1_5, v5_15, a1_15);
        let ww2_5 = vec4<f32>(w2_5);
        a2_0 = fma(ww2_5, v5_0, a2_0);
        a2_1 = fma(ww2_5, v5_1, a2_1);
        a2_2 = fma(ww2_5, v5_2, a2_2);
        a2_3 = fma(ww2_5, v5_3, a2_3);
        a2_4 = fma(ww2_5, v5_4, a2_4);
        a2_5 = fma(ww2_5, v5_5, a2_5);
        a2_6 = fma(ww2_5, v5_6, a2_6);
        a2_7 = fma(ww2_5, v5_7, a2_7);
        a2_8 = fma(ww2_5, v5_8, a2_8);
        a2_9 = fma(ww2_5, v5_9, a2_9);
        a2_10 = fma(ww2_5, v5_10, a2_10);
        a2_11 = fma(ww2_5, v5_11, a2_11);
        a2_12 = fma(ww2_5, v5_12, a2_12);
        a2_13 = fma(ww2_5, v5_13, a2_13);
        a2_14 = fma(ww2_5, v5_14, a2_14);
        a2_15 = fma(ww2_5, v5_15, a2_15);
        let ww3_5 = vec4<f32>(w3_5);
        a3_0 = fma(ww3_5, v5_0, a3_0);
        a3_1 = fma(ww3_5, v5_1, a3_1);
        a3_2 = fma(ww3_5, v5_2, a3_2);
        a3_3 = fma(ww3_5, v5_3, a3_3);
        a3_4 = fma(ww3_5, v5_4, a3_4);
        a3_5 = fma(ww3_5, v5_5, a3_5);
        a3_6 = fma(ww3_5, v5_6, a3_6);
        a3_7 = fma(ww3_5, v5_7, a3_7);
        a3_8 = fma(ww3_5, v5_8, a3_8);
        a3_9 = fma(ww3_5, v5_9, a3_9);
        a3_10 = fma(ww3_5, v5_10, a3_10);
        a3_11 = fma(ww3_5, v5_11, a3_11);
        a3_12 = fma(ww3_5, v5_12, a3_12);
        a3_13 = fma(ww3_5, v5_13, a3_13);
        a3_14 = fma(ww3_5, v5_14, a3_14);
        a3_15 = fma(ww3_5, v5_15, a3_15);
        let v6_0 = subgroupBroadcast(vl0, 6u);
        let v6_1 = subgroupBroadcast(vl1, 6u);
        let v6_2 = subgroupBroadcast(vl2, 6u);
        let v6_3 = subgroupBroadcast(vl3, 6u);
        let v6_4 = subgroupBroadcast(vl4, 6u);
        let v6_5 = subgroupBroadcast(vl5, 6u);
        let v6_6 = subgroupBroadcast(vl6, 6u);
        let v6_7 = subgroupBroadcast(vl7, 6u);
        let v6_8 = subgroupBroadcast(vl8, 6u);
        let v6_9 = subgroupBroadcast(vl9, 6u);
        let v6_10 = subgroupBroadcast(vl10, 6u);
        let v6_11 = subgroupBroadcast(vl11, 6u);
        let v6_12 = subgroupBroadcast(vl12, 6u);
        let v6_13 = subgroupBroadcast(vl13, 6u);
        let v6_14 = subgroupBroadcast(vl14, 6u);
        let v6_15 = subgroupBroadcast(vl15, 6u);
        let ww0_6 = vec4<f32>(w0_6);
        a0_0 = fma(ww0_6, v6_0, a0_0);
        a0_1 = fma(ww0_6, v6_1, a0_1);
        a0_2 = fma(ww0_6, v6_2, a0_2);
        a0_3 = fma(ww0_6, v6_3, a0_3);
        a0_4 = fma(ww0_6, v6_4, a0_4);
        a0_5 = fma(ww0_6, v6_5, a0_5);
        a0_6 = fma(ww0_6, v6_6, a0_6);
        a0_7 = fma(ww0_6, v6_7, a0_7);
        a0_8 = fma(ww0_6, v6_8, a0_8);
        a0_9 = fma(ww0_6, v6_9, a0_9);
        a0_10 = fma(ww0_6, v6_10, a0_10);
        a0_11 = fma(ww0_6, v6_11, a0_11);
        a0_12 = fma(ww0_6, v6_12, a0_12);
        a0_13 = fma(ww0_6, v6_13, a0_13);
        a0_14 = fma(ww0_6, v6_14, a0_14);
        a0_15 = fma(ww0_6, v6_15, a0_15);
        let ww1_6 = vec4<f32>(w1_6);
        a1_0 = fma(ww1_6, v6_0, a1_0);
        a1_1 = fma(ww1_6, v6_1, a1_1);
        a1_2 = fma(ww1_6, v6_2, a1_2);
        a1_3 = fma(ww1_6, v6_3, a1_3);
        a1_4 = fma(ww1_6, v6_4, a1_4);
        a1_5 = fma(ww1_6, v6_5, a1_5);
        a1_6 = fma(ww1_6, v6_6, a1_6);
        a1_7 = fma(ww1_6, v6_7, a1_7);
        a1_8 = fma(ww1_6, v6_8, a1_8);
        a1_9 = fma(ww1_6, v6_9, a1_9);
        a1_10 = fma(ww1_6, v6_10, a1_10);
        a1_11 = fma(ww1_6, v6_11, a1_11);
        a1_12 = fma(ww1_6, v6_12, a1_12);
        a1_13 = fma(ww1_6, v6_13, a1_13);
        a1_14 = fma(ww1_6, v6_14, a1_14);
        a1_15 = fma(ww1_6, v6_15, a1_15);
        let ww2_6 = vec4<f32>(w2_6);
        a2_0 = fma(ww2_6, v6_0, a2_0);
        a2_1 = fma(ww2_6, v6_1, a2_1);
        a2_2 = fma(ww2_6, v6_2, a2_2);
        a2_3 = fma(ww2_6, v6_3, a2_3);
        a2_4 = fma(ww2_6, v6_4, a2_4);
        a2_5 = fma(ww2_6, v6_5, a2_5);
        a2_6 = fma(ww2_6, v6_6, a2_6);
        a2_7 = fma(ww2_6, v6_7, a2_7);
        a2_8 = fma(ww2_6, v6_8, a2_8);
        a2_9 = fma(ww2_6, v6_9, a2_9);
        a2_10 = fma(ww2_6, v6_10, a2_10);
        a2_11 = fma(ww2_6, v6_11, a2_11);
        a2_12 = fma(ww2_6, v6_12, a2_12);
        a2_13 = fma(ww2_6, v6_13, a2_13);
        a2_14 = fma(ww2_6, v6_14, a2_14);
        a2_15 = fma(ww2_6, v6_15, a2_15);
        let ww3_6 = vec4<f32>(w3_6);
        a3_0 = fma(ww3_6, v6_0, a3_0);
        a3_1 = fma(ww3_6, v6_1, a3_1);
        a3_2 = fma(ww3_6, v6_2, a3_2);
        a3_3 = fma(ww3_6, v6_3, a3_3);
        a3_4 = fma(ww3_6, v6_4, a3_4);
        a3_5 = fma(ww3_6, v6_5, a3_5);
        a3_6 = fma(ww3_6, v6_6, a3_6);
        a3_7 = fma(ww3_6, v6_7, a3_7);
        a3_8 = fma(ww3_6, v6_8, a3_8);
        a3_9 = fma(ww3_6, v6_9, a3_9);
        a3_10 = fma(ww3_6, v6_10, a3_10);
        a3_11 = fma(ww3_6, v6_11, a3_11);
        a3_12 = fma(ww3_6, v6_12, a3_12);
        a3_13 = fma(ww3_6, v6_13, a3_13);
        a3_14 = fma(ww3_6, v6_14, a3_14);
        a3_15 = fma(ww3_6, v6_15, a3_15);
        let v7_0 = subgroupBroadcast(vl0, 7u);
        let v7_1 = subgroupBroadcast(vl1, 7u);
        let v7_2 = subgroupBroadcast(vl2, 7u);
        let v7_3 = subgroupBroadcast(vl3, 7u);
        let v7_4 = subgroupBroadcast(vl4, 7u);
        let v7_5 = subgroupBroadcast(vl5, 7u);
        let v7_6 = subgroupBroadcast(vl6, 7u);
        let v7_7 = subgroupBroadcast(vl7, 7u);
        let v7_8 = subgroupBroadcast(vl8, 7u);
        let v7_9 = subgroupBroadcast(vl9, 7u);
        let v7_10 = subgroupBroadcast(vl10, 7u);
        let v7_11 = subgroupBroadcast(vl11, 7u);
        let v7_12 = subgroupBroadcast(vl12, 7u);
        let v7_13 = subgroupBroadcast(vl13, 7u);
        let v7_14 = subgroupBroadcast(vl14, 7u);
        let v7_15 = subgroupBroadcast(vl15, 7u);
        let ww0_7 = vec4<f32>(w0_7);
        a0_0 = fma(ww0_7, v7_0, a0_0);
        a0_1 = fma(ww0_7, v7_1, a0_1);
        a0_2 = fma(ww0_7, v7_2, a0_2);
        a0_3 = fma(ww0_7, v7_3, a0_3);
        a0_4 = fma(ww0_7, v7_4, a0_4);
        a0_5 = fma(ww0_7, v7_5, a0_5);
        a0_6 = fma(ww0_7, v7_6, a0_6);
        a0_7 = fma(ww0_7, v7_7, a0_7);
        a0_8 = fma(ww0_7, v7_8, a0_8);
        a0_9 = fma(ww0_7, v7_9, a0_9);
        a0_10 = fma(ww0_7, v7_10, a0_10);
        a0_11 = fma(ww0_7, v7_11, a0_11);
        a0_12 = fma(ww0_7, v7_12, a0_12);
        a0_13 = fma(ww0_7, v7_13, a0_13);
        a0_14 = fma(ww0_7, v7_14, a0_14);
        a0_15 = fma(ww0_7, v7_15, a0_15);
        let ww1_7 = vec4<f32>(w1_7);
        a1_0 = fma(ww1_7, v7_0, a1_0);
        a1_1 = fma(ww1_7, v7_1, a1_1);
        a1_2 = fma(ww1_7, v7_2, a1_2);
        a1_3 = fma(ww1_7, v7_3, a1_3);
        a1_4 = fma(ww1_7, v7_4, a1_4);
        a1_5 = fma(ww1_7, v7_5, a1_5);
        a1_6 = fma(ww1_7, v7_6, a1_6);
        a1_7 = fma(ww1_7, v7_7, a1_7);
        a1_8 = fma(ww1_7, v7_8, a1_8);
        a1_9 = fma(ww1_7, v7_9, a1_9);
        a1_10 = fma(ww1_7, v7_10, a1_10);
        a1_11 = fma(ww1_7, v7_11, a1_11);
        a1_12 = fma(ww1_7, v7_12, a1_12);
        a1_13 = fma(ww1_7, v7_13, a1_13);
        a1_14 = fma(ww1_7, v7_14, a1_14);
        a1_15 = fma(ww1_7, v7_15, a1_15);
        let ww2_7 = vec4<f32>(w2_7);
        a2_0 = fma(ww2_7, v7_0, a2_0);
        a2_1 = fma(ww2_7, v7_1, a2_1);
        a2_2 = fma(ww2_7, v7_2, a2_2);
        a2_3 = fma(ww2_7, v7_3, a2_3);
        a2_4 = fma(ww2_7, v7_4, a2_4);
        a2_5 = fma(ww2_7, v7_5, a2_5);
        a2_6 = fma(ww2_7, v7_6, a2_6);
        a2_7 = fma(ww2_7, v7_7, a2_7);
        a2_8 = fma(ww2_7, v7_8, a2_8);
        a2_9 = fma(ww2_7, v7_9, a2_9);
        a2_10 = fma(ww2_7, v7_10, a2_10);
        a2_11 = fma(ww2_7, v7_11, a2_11);
        a2_12 = fma(ww2_7, v7_12, a2_12);
        a2_13 = fma(ww2_7, v7_13, a2_13);
        a2_14 = fma(ww2_7, v7_14, a2_14);
        a2_15 = fma(ww2_7, v7_15, a2_15);
        let ww3_7 = vec4<f32>(w3_7);
        a3_0 = fma(ww3_7, v7_0, a3_0);
        a3_1 = fma(ww3_7, v7_1, a3_1);
        a3_2 = fma(ww3_7, v7_2, a3_2);
        a3_3 = fma(ww3_7, v7_3, a3_3);
        a3_4 = fma(ww3_7, v7_4, a3_4);
        a3_5 = fma(ww3_7, v7_5, a3_5);
        a3_6 = fma(ww3_7, v7_6, a3_6);
        a3_7 = fma(ww3_7, v7_7, a3_7);
        a3_8 = fma(ww3_7, v7_8, a3_8);
        a3_9 = fma(ww3_7, v7_9, a3_9);
        a3_10 = fma(ww3_7, v7_10, a3_10);
        a3_11 = fma(ww3_7, v7_11, a3_11);
        a3_12 = fma(ww3_7, v7_12, a3_12);
        a3_13 = fma(ww3_7, v7_13, a3_13);
        a3_14 = fma(ww3_7, v7_14, a3_14);
        a3_15 = fma(ww3_7, v7_15, a3_15);
    }
    if (lq0 < p.l) {
        let inv = 1.0 / sum0;
        o4[qb0 + 0u] = a0_0 * inv;
        o4[qb0 + 1u] = a0_1 * inv;
        o4[qb0 + 2u] = a0_2 * inv;
        o4[qb0 + 3u] = a0_3 * inv;
        o4[qb0 + 4u] = a0_4 * inv;
        o4[qb0 + 5u] = a0_5 * inv;
        o4[qb0 + 6u] = a0_6 * inv;
        o4[qb0 + 7u] = a0_7 * inv;
        o4[qb0 + 8u] = a0_8 * inv;
        o4[qb0 + 9u] = a0_9 * inv;
        o4[qb0 + 10u] = a0_10 * inv;
        o4[qb0 + 11u] = a0_11 * inv;
        o4[qb0 + 12u] = a0_12 * inv;
        o4[qb0 + 13u] = a0_13 * inv;
        o4[qb0 + 14u] = a0_14 * inv;
        o4[qb0 + 15u] = a0_15 * inv;
    }
    if (lq1 < p.l) {
        let inv = 1.0 / sum1;
        o4[qb1 + 0u] = a1_0 * inv;
        o4[qb1 + 1u] = a1_1 * inv;
        o4[qb1 + 2u] = a1_2 * inv;
        o4[qb1 + 3u] = a1_3 * inv;
        o4[qb1 + 4u] = a1_4 * inv;
        o4[qb1 + 5u] = a1_5 * inv;
        o4[qb1 + 6u] = a1_6 * inv;
        o4[qb1 + 7u] = a1_7 * inv;
        o4[qb1 + 8u] = a1_8 * inv;
        o4[qb1 + 9u] = a1_9 * inv;
        o4[qb1 + 10u] = a1_10 * inv;
        o4[qb1 + 11u] = a1_11 * inv;
        o4[qb1 + 12u] = a1_12 * inv;
        o4[qb1 + 13u] = a1_13 * inv;
        o4[qb1 + 14u] = a1_14 * inv;
        o4[qb1 + 15u] = a1_15 * inv;
    }
    if (lq2 < p.l) {
        let inv = 1.0 / sum2;
        o4[qb2 + 0u] = a2_0 * inv;
        o4[qb2 + 1u] = a2_1 * inv;
        o4[qb2 + 2u] = a2_2 * inv;
        o4[qb2 + 3u] = a2_3 * inv;
        o4[qb2 + 4u] = a2_4 * inv;
        o4[qb2 + 5u] = a2_5 * inv;
        o4[qb2 + 6u] = a2_6 * inv;
        o4[qb2 + 7u] = a2_7 * inv;
        o4[qb2 + 8u] = a2_8 * inv;
        o4[qb2 + 9u] = a2_9 * inv;
        o4[qb2 + 10u] = a2_10 * inv;
        o4[qb2 + 11u] = a2_11 * inv;
        o4[qb2 + 12u] = a2_12 * inv;
        o4[qb2 + 13u] = a2_13 * inv;
        o4[qb2 + 14u] = a2_14 * inv;
        o4[qb2 + 15u] = a2_15 * inv;
    }
    if (lq3 < p.l) {
        let inv = 1.0 / sum3;
        o4[qb3 + 0u] = a3_0 * inv;
        o4[qb3 + 1u] = a3_1 * inv;
        o4[qb3 + 2u] = a3_2 * inv;
        o4[qb3 + 3u] = a3_3 * inv;
        o4[qb3 + 4u] = a3_4 * inv;
        o4[qb3 + 5u] = a3_5 * inv;
        o4[qb3 + 6u] = a3_6 * inv;
        o4[qb3 + 7u] = a3_7 * inv;
        o4[qb3 + 8u] = a3_8 * inv;
        o4[qb3 + 9u] = a3_9 * inv;
        o4[qb3 + 10u] = a3_10 * inv;
        o4[qb3 + 11u] = a3_11 * inv;
        o4[qb3 + 12u] = a3_12 * inv;
        o4[qb3 + 13u] = a3_13 * inv;
        o4[qb3 + 14u] = a3_14 * inv;
        o4[qb3 + 15u] = a3_15 * inv;
    }
}

@compute @workgroup_size(8)
fn forward_sg_f16_16(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let lane = lid.x;
    let r0 = wid.x * 32u;
    let lq0 = r0 + 0u + lane;
    let lc0 = min(lq0, p.l - 1u);
    let qb0 = (bh * p.l + lc0) * 16u;
    let qq0_0 = unpack4(qh[qb0 + 0u]) * p.scale;
    var a0_0 = vec4<f32>(0.0);
    let qq0_1 = unpack4(qh[qb0 + 1u]) * p.scale;
    var a0_1 = vec4<f32>(0.0);
    let qq0_2 = unpack4(qh[qb0 + 2u]) * p.scale;
    var a0_2 = vec4<f32>(0.0);
    let qq0_3 = unpack4(qh[qb0 + 3u]) * p.scale;
    var a0_3 = vec4<f32>(0.0);
    let qq0_4 = unpack4(qh[qb0 + 4u]) * p.scale;
    var a0_4 = vec4<f32>(0.0);
    let qq0_5 = unpack4(qh[qb0 + 5u]) * p.scale;
    var a0_5 = vec4<f32>(0.0);
    let qq0_6 = unpack4(qh[qb0 + 6u]) * p.scale;
    var a0_6 = vec4<f32>(0.0);
    let qq0_7 = unpack4(qh[qb0 + 7u]) * p.scale;
    var a0_7 = vec4<f32>(0.0);
    let qq0_8 = unpack4(qh[qb0 + 8u]) * p.scale;
    var a0_8 = vec4<f32>(0.0);
    let qq0_9 = unpack4(qh[qb0 + 9u]) * p.scale;
    var a0_9 = vec4<f32>(0.0);
    let qq0_10 = unpack4(qh[qb0 + 10u]) * p.scale;
    var a0_10 = vec4<f32>(0.0);
    let qq0_11 = unpack4(qh[qb0 + 11u]) * p.scale;
    var a0_11 = vec4<f32>(0.0);
    let qq0_12 = unpack4(qh[qb0 + 12u]) * p.scale;
    var a0_12 = vec4<f32>(0.0);
    let qq0_13 = unpack4(qh[qb0 + 13u]) * p.scale;
    var a0_13 = vec4<f32>(0.0);
    let qq0_14 = unpack4(qh[qb0 + 14u]) * p.scale;
    var a0_14 = vec4<f32>(0.0);
    let qq0_15 = unpack4(qh[qb0 + 15u]) * p.scale;
    var a0_15 = vec4<f32>(0.0);
    var m0 = NEG_INF;
    var sum0 = 0.0;
    let lq1 = r0 + 8u + lane;
    let lc1 = min(lq1, p.l - 1u);
    let qb1 = (bh * p.l + lc1) * 16u;
    let qq1_0 = unpack4(qh[qb1 + 0u]) * p.scale;
    var a1_0 = vec4<f32>(0.0);
    let qq1_1 = unpack4(qh[qb1 + 1u]) * p.scale;
    var a1_1 = vec4<f32>(0.0);
    let qq1_2 = unpack4(qh[qb1 + 2u]) * p.scale;
    var a1_2 = vec4<f32>(0.0);
    let qq1_3 = unpack4(qh[qb1 + 3u]) * p.scale;
    var a1_3 = vec4<f32>(0.0);
    let qq1_4 = unpack4(qh[qb1 + 4u]) * p.scale;
    var a1_4 = vec4<f32>(0.0);
    let qq1_5 = unpack4(qh[qb1 + 5u]) * p.scale;
    var a1_5 = vec4<f32>(0.0);
    let qq1_6 = unpack4(qh[qb1 + 6u]) * p.scale;
    var a1_6 = vec4<f32>(0.0);
    let qq1_7 = unpack4(qh[qb1 + 7u]) * p.scale;
    var a1_7 = vec4<f32>(0.0);
    let qq1_8 = unpack4(qh[qb1 + 8u]) * p.scale;
    var a1_8 = vec4<f32>(0.0);
    let qq1_9 = unpack4(qh[qb1 + 9u]) * p.scale;
    var a1_9 = vec4<f32>(0.0);
    let qq1_10 = unpack4(qh[qb1 + 10u]) * p.scale;
    var a1_10 = vec4<f32>(0.0);
    let qq1_11 = unpack4(qh[qb1 + 11u]) * p.scale;
    var a1_11 = vec4<f32>(0.0);
    let qq1_12 = unpack4(qh[qb1 + 12u]) * p.scale;
    var a1_12 = vec4<f32>(0.0);
    let qq1_13 = unpack4(qh[qb1 + 13u]) * p.scale;
    var a1_13 = vec4<f32>(0.0);
    let qq1_14 = unpack4(qh[qb1 + 14u]) * p.scale;
    var a1_14 = vec4<f32>(0.0);
    let qq1_15 = unpack4(qh[qb1 + 15u]) * p.scale;
    var a1_15 = vec4<f32>(0.0);
    var m1 = NEG_INF;
    var sum1 = 0.0;
    let lq2 = r0 + 16u + lane;
    let lc2 = min(lq2, p.l - 1u);
    let qb2 = (bh * p.l + lc2) * 16u;
    let qq2_0 = unpack4(qh[qb2 + 0u]) * p.scale;
    var a2_0 = vec4<f32>(0.0);
    let qq2_1 = unpack4(qh[qb2 + 1u]) * p.scale;
    var a2_1 = vec4<f32>(0.0);
    let qq2_2 = unpack4(qh[qb2 + 2u]) * p.scale;
    var a2_2 = vec4<f32>(0.0);
    let qq2_3 = unpack4(qh[qb2 + 3u]) * p.scale;
    var a2_3 = vec4<f32>(0.0);
    let qq2_4 = unpack4(qh[qb2 + 4u]) * p.scale;
    var a2_4 = vec4<f32>(0.0);
    let qq2_5 = unpack4(qh[qb2 + 5u]) * p.scale;
    var a2_5 = vec4<f32>(0.0);
    let qq2_6 = unpack4(qh[qb2 + 6u]) * p.scale;
    var a2_6 = vec4<f32>(0.0);
    let qq2_7 = unpack4(qh[qb2 + 7u]) * p.scale;
    var a2_7 = vec4<f32>(0.0);
    let qq2_8 = unpack4(qh[qb2 + 8u]) * p.scale;
    var a2_8 = vec4<f32>(0.0);
    let qq2_9 = unpack4(qh[qb2 + 9u]) * p.scale;
    var a2_9 = vec4<f32>(0.0);
    let qq2_10 = unpack4(qh[qb2 + 10u]) * p.scale;
    var a2_10 = vec4<f32>(0.0);
    let qq2_11 = unpack4(qh[qb2 + 11u]) * p.scale;
    var a2_11 = vec4<f32>(0.0);
    let qq2_12 = unpack4(qh[qb2 + 12u]) * p.scale;
    var a2_12 = vec4<f32>(0.0);
    let qq2_13 = unpack4(qh[qb2 + 13u]) * p.scale;
    var a2_13 = vec4<f32>(0.0);
    let qq2_14 = unpack4(qh[qb2 + 14u]) * p.scale;
    var a2_14 = vec4<f32>(0.0);
    let qq2_15 = unpack4(qh[qb2 + 15u]) * p.scale;
    var a2_15 = vec4<f32>(0.0);
    var m2 = NEG_INF;
    var sum2 = 0.0;
    let lq3 = r0 + 24u + lane;
    let lc3 = min(lq3, p.l - 1u);
    let qb3 = (bh * p.l + lc3) * 16u;
    let qq3_0 = unpack4(qh[qb3 + 0u]) * p.scale;
    var a3_0 = vec4<f32>(0.0);
    let qq3_1 = unpack4(qh[qb3 + 1u]) * p.scale;
    var a3_1 = vec4<f32>(0.0);
    let qq3_2 = unpack4(qh[qb3 + 2u]) * p.scale;
    var a3_2 = vec4<f32>(0.0);
    let qq3_3 = unpack4(qh[qb3 + 3u]) * p.scale;
    var a3_3 = vec4<f32>(0.0);
    let qq3_4 = unpack4(qh[qb3 + 4u]) * p.scale;
    var a3_4 = vec4<f32>(0.0);
    let qq3_5 = unpack4(qh[qb3 + 5u]) * p.scale;
    var a3_5 = vec4<f32>(0.0);
    let qq3_6 = unpack4(qh[qb3 + 6u]) * p.scale;
    var a3_6 = vec4<f32>(0.0);
    let qq3_7 = unpack4(qh[qb3 + 7u]) * p.scale;
    var a3_7 = vec4<f32>(0.0);
    let qq3_8 = unpack4(qh[qb3 + 8u]) * p.scale;
    var a3_8 = vec4<f32>(0.0);
    let qq3_9 = unpack4(qh[qb3 + 9u]) * p.scale;
    var a3_9 = vec4<f32>(0.0);
    let qq3_10 = unpack4(qh[qb3 + 10u]) * p.scale;
    var a3_10 = vec4<f32>(0.0);
    let qq3_11 = unpack4(qh[qb3 + 11u]) * p.scale;
    var a3_11 = vec4<f32>(0.0);
    let qq3_12 = unpack4(qh[qb3 + 12u]) * p.scale;
    var a3_12 = vec4<f32>(0.0);
    let qq3_13 = unpack4(qh[qb3 + 13u]) * p.scale;
    var a3_13 = vec4<f32>(0.0);
    let qq3_14 = unpack4(qh[qb3 + 14u]) * p.scale;
    var a3_14 = vec4<f32>(0.0);
    let qq3_15 = unpack4(qh[qb3 + 15u]) * p.scale;
    var a3_15 = vec4<f32>(0.0);
    var m3 = NEG_INF;
    var sum3 = 0.0;
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, r0 + 32u); }
    var s0_0 = 0.0; var s0_1 = 0.0; var s0_2 = 0.0; var s0_3 = 0.0; var s0_4 = 0.0; var s0_5 = 0.0; var s0_6 = 0.0; var s0_7 = 0.0; var s1_0 = 0.0; var s1_1 = 0.0; var s1_2 = 0.0; var s1_3 = 0.0; var s1_4 = 0.0; var s1_5 = 0.0; var s1_6 = 0.0; var s1_7 = 0.0; var s2_0 = 0.0; var s2_1 = 0.0; var s2_2 = 0.0; var s2_3 = 0.0; var s2_4 = 0.0; var s2_5 = 0.0; var s2_6 = 0.0; var s2_7 = 0.0; var s3_0 = 0.0; var s3_1 = 0.0; var s3_2 = 0.0; var s3_3 = 0.0; var s3_4 = 0.0; var s3_5 = 0.0; var s3_6 = 0.0; var s3_7 = 0.0;
    for (var s0 = 0u; s0 < send; s0 += 8u) {
        let kb = (bh * p.s + min(s0 + lane, p.s - 1u)) * 16u;
        let kl0 = unpack4(kh[kb + 0u]);
        let vl0 = unpack4(vh[kb + 0u]);
        let kl1 = unpack4(kh[kb + 1u]);
        let vl1 = unpack4(vh[kb + 1u]);
        let kl2 = unpack4(kh[kb + 2u]);
        let vl2 = unpack4(vh[kb + 2u]);
        let kl3 = unpack4(kh[kb + 3u]);
        let vl3 = unpack4(vh[kb + 3u]);
        let kl4 = unpack4(kh[kb + 4u]);
        let vl4 = unpack4(vh[kb + 4u]);
        let kl5 = unpack4(kh[kb + 5u]);
        let vl5 = unpack4(vh[kb + 5u]);
        let kl6 = unpack4(kh[kb + 6u]);
        let vl6 = unpack4(vh[kb + 6u]);
        let kl7 = unpack4(kh[kb + 7u]);
        let vl7 = unpack4(vh[kb + 7u]);
        let kl8 = unpack4(kh[kb + 8u]);
        let vl8 = unpack4(vh[kb + 8u]);
        let kl9 = unpack4(kh[kb + 9u]);
        let vl9 = unpack4(vh[kb + 9u]);
        let kl10 = unpack4(kh[kb + 10u]);
        let vl10 = unpack4(vh[kb + 10u]);
        let kl11 = unpack4(kh[kb + 11u]);
        let vl11 = unpack4(vh[kb + 11u]);
        let kl12 = unpack4(kh[kb + 12u]);
        let vl12 = unpack4(vh[kb + 12u]);
        let kl13 = unpack4(kh[kb + 13u]);
        let vl13 = unpack4(vh[kb + 13u]);
        let kl14 = unpack4(kh[kb + 14u]);
        let vl14 = unpack4(vh[kb + 14u]);
        let kl15 = unpack4(kh[kb + 15u]);
        let vl15 = unpack4(vh[kb + 15u]);
        let k0_0 = subgroupBroadcast(kl0, 0u);
        let k0_1 = subgroupBroadcast(kl1, 0u);
        let k0_2 = subgroupBroadcast(kl2, 0u);
        let k0_3 = subgroupBroadcast(kl3, 0u);
        let k0_4 = subgroupBroadcast(kl4, 0u);
        let k0_5 = subgroupBroadcast(kl5, 0u);
        let k0_6 = subgroupBroadcast(kl6, 0u);
        let k0_7 = subgroupBroadcast(kl7, 0u);
        let k0_8 = subgroupBroadcast(kl8, 0u);
        let k0_9 = subgroupBroadcast(kl9, 0u);
        let k0_10 = subgroupBroadcast(kl10, 0u);
        let k0_11 = subgroupBroadcast(kl11, 0u);
        let k0_12 = subgroupBroadcast(kl12, 0u);
        let k0_13 = subgroupBroadcast(kl13, 0u);
        let k0_14 = subgroupBroadcast(kl14, 0u);
        let k0_15 = subgroupBroadcast(kl15, 0u);
        {
            var dv = qq0_0 * k0_0;
            dv = fma(qq0_1, k0_1, dv);
            dv = fma(qq0_2, k0_2, dv);
            dv = fma(qq0_3, k0_3, dv);
            dv = fma(qq0_4, k0_4, dv);
            dv = fma(qq0_5, k0_5, dv);
            dv = fma(qq0_6, k0_6, dv);
            dv = fma(qq0_7, k0_7, dv);
            dv = fma(qq0_8, k0_8, dv);
            dv = fma(qq0_9, k0_9, dv);
            dv = fma(qq0_10, k0_10, dv);
            dv = fma(qq0_11, k0_11, dv);
            dv = fma(qq0_12, k0_12, dv);
            dv = fma(qq0_13, k0_13, dv);
            dv = fma(qq0_14, k0_14, dv);
            dv = fma(qq0_15, k0_15, dv);
            s0_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc0)) { s0_0 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k0_0;
            dv = fma(qq1_1, k0_1, dv);
            dv = fma(qq1_2, k0_2, dv);
            dv = fma(qq1_3, k0_3, dv);
            dv = fma(qq1_4, k0_4, dv);
            dv = fma(qq1_5, k0_5, dv);
            dv = fma(qq1_6, k0_6, dv);
            dv = fma(qq1_7, k0_7, dv);
            dv = fma(qq1_8, k0_8, dv);
            dv = fma(qq1_9, k0_9, dv);
            dv = fma(qq1_10, k0_10, dv);
            dv = fma(qq1_11, k0_11, dv);
            dv = fma(qq1_12, k0_12, dv);
            dv = fma(qq1_13, k0_13, dv);
            dv = fma(qq1_14, k0_14, dv);
            dv = fma(qq1_15, k0_15, dv);
            s1_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc1)) { s1_0 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k0_0;
            dv = fma(qq2_1, k0_1, dv);
            dv = fma(qq2_2, k0_2, dv);
            dv = fma(qq2_3, k0_3, dv);
            dv = fma(qq2_4, k0_4, dv);
            dv = fma(qq2_5, k0_5, dv);
            dv = fma(qq2_6, k0_6, dv);
            dv = fma(qq2_7, k0_7, dv);
            dv = fma(qq2_8, k0_8, dv);
            dv = fma(qq2_9, k0_9, dv);
            dv = fma(qq2_10, k0_10, dv);
            dv = fma(qq2_11, k0_11, dv);
            dv = fma(qq2_12, k0_12, dv);
            dv = fma(qq2_13, k0_13, dv);
            dv = fma(qq2_14, k0_14, dv);
            dv = fma(qq2_15, k0_15, dv);
            s2_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc2)) { s2_0 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k0_0;
            dv = fma(qq3_1, k0_1, dv);
            dv = fma(qq3_2, k0_2, dv);
            dv = fma(qq3_3, k0_3, dv);
            dv = fma(qq3_4, k0_4, dv);
            dv = fma(qq3_5, k0_5, dv);
            dv = fma(qq3_6, k0_6, dv);
            dv = fma(qq3_7, k0_7, dv);
            dv = fma(qq3_8, k0_8, dv);
            dv = fma(qq3_9, k0_9, dv);
            dv = fma(qq3_10, k0_10, dv);
            dv = fma(qq3_11, k0_11, dv);
            dv = fma(qq3_12, k0_12, dv);
            dv = fma(qq3_13, k0_13, dv);
            dv = fma(qq3_14, k0_14, dv);
            dv = fma(qq3_15, k0_15, dv);
            s3_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc3)) { s3_0 = NEG_INF; }
        }
        let k1_0 = subgroupBroadcast(kl0, 1u);
        let k1_1 = subgroupBroadcast(kl1, 1u);
        let k1_2 = subgroupBroadcast(kl2, 1u);
        let k1_3 = subgroupBroadcast(kl3, 1u);
        let k1_4 = subgroupBroadcast(kl4, 1u);
        let k1_5 = subgroupBroadcast(kl5, 1u);
        let k1_6 = subgroupBroadcast(kl6, 1u);
        let k1_7 = subgroupBroadcast(kl7, 1u);
        let k1_8 = subgroupBroadcast(kl8, 1u);
        let k1_9 = subgroupBroadcast(kl9, 1u);
        let k1_10 = subgroupBroadcast(kl10, 1u);
        let k1_11 = subgroupBroadcast(kl11, 1u);
        let k1_12 = subgroupBroadcast(kl12, 1u);
        let k1_13 = subgroupBroadcast(kl13, 1u);
        let k1_14 = subgroupBroadcast(kl14, 1u);
        let k1_15 = subgroupBroadcast(kl15, 1u);
        {
            var dv = qq0_0 * k1_0;
            dv = fma(qq0_1, k1_1, dv);
            dv = fma(qq0_2, k1_2, dv);
            dv = fma(qq0_3, k1_3, dv);
            dv = fma(qq0_4, k1_4, dv);
            dv = fma(qq0_5, k1_5, dv);
            dv = fma(qq0_6, k1_6, dv);
            dv = fma(qq0_7, k1_7, dv);
            dv = fma(qq0_8, k1_8, dv);
            dv = fma(qq0_9, k1_9, dv);
            dv = fma(qq0_10, k1_10, dv);
            dv = fma(qq0_11, k1_11, dv);
            dv = fma(qq0_12, k1_12, dv);
            dv = fma(qq0_13, k1_13, dv);
            dv = fma(qq0_14, k1_14, dv);
            dv = fma(qq0_15, k1_15, dv);
            s0_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc0)) { s0_1 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k1_0;
            dv = fma(qq1_1, k1_1, dv);
            dv = fma(qq1_2, k1_2, dv);
            dv = fma(qq1_3, k1_3, dv);
            dv = fma(qq1_4, k1_4, dv);
            dv = fma(qq1_5, k1_5, dv);
            dv = fma(qq1_6, k1_6, dv);
            dv = fma(qq1_7, k1_7, dv);
            dv = fma(qq1_8, k1_8, dv);
            dv = fma(qq1_9, k1_9, dv);
            dv = fma(qq1_10, k1_10, dv);
            dv = fma(qq1_11, k1_11, dv);
            dv = fma(qq1_12, k1_12, dv);
            dv = fma(qq1_13, k1_13, dv);
            dv = fma(qq1_14, k1_14, dv);
            dv = fma(qq1_15, k1_15, dv);
            s1_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc1)) { s1_1 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k1_0;
            dv = fma(qq2_1, k1_1, dv);
            dv = fma(qq2_2, k1_2, dv);
            dv = fma(qq2_3, k1_3, dv);
            dv = fma(qq2_4, k1_4, dv);
            dv = fma(qq2_5, k1_5, dv);
            dv = fma(qq2_6, k1_6, dv);
            dv = fma(qq2_7, k1_7, dv);
            dv = fma(qq2_8, k1_8, dv);
            dv = fma(qq2_9, k1_9, dv);
            dv = fma(qq2_10, k1_10, dv);
            dv = fma(qq2_11, k1_11, dv);
            dv = fma(qq2_12, k1_12, dv);
            dv = fma(qq2_13, k1_13, dv);
            dv = fma(qq2_14, k1_14, dv);
            dv = fma(qq2_15, k1_15, dv);
            s2_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc2)) { s2_1 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k1_0;
            dv = fma(qq3_1, k1_1, dv);
            dv = fma(qq3_2, k1_2, dv);
            dv = fma(qq3_3, k1_3, dv);
            dv = fma(qq3_4, k1_4, dv);
            dv = fma(qq3_5, k1_5, dv);
            dv = fma(qq3_6, k1_6, dv);
            dv = fma(qq3_7, k1_7, dv);
            dv = fma(qq3_8, k1_8, dv);
            dv = fma(qq3_9, k1_9, dv);
            dv = fma(qq3_10, k1_10, dv);
            dv = fma(qq3_11, k1_11, dv);
            dv = fma(qq3_12, k1_12, dv);
            dv = fma(qq3_13, k1_13, dv);
            dv = fma(qq3_14, k1_14, dv);
            dv = fma(qq3_15, k1_15, dv);
            s3_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc3)) { s3_1 = NEG_INF; }
        }
        let k2_0 = subgroupBroadcast(kl0, 2u);
        let k2_1 = subgroupBroadcast(kl1, 2u);
        let k2_2 = subgroupBroadcast(kl2, 2u);
        let k2_3 = subgroupBroadcast(kl3, 2u);
        let k2_4 = subgroupBroadcast(kl4, 2u);
        let k2_5 = subgroupBroadcast(kl5, 2u);
        let k2_6 = subgroupBroadcast(kl6, 2u);
        let k2_7 = subgroupBroadcast(kl7, 2u);
        let k2_8 = subgroupBroadcast(kl8, 2u);
        let k2_9 = subgroupBroadcast(kl9, 2u);
        let k2_10 = subgroupBroadcast(kl10, 2u);
        let k2_11 = subgroupBroadcast(kl11, 2u);
        let k2_12 = subgroupBroadcast(kl12, 2u);
        let k2_13 = subgroupBroadcast(kl13, 2u);
        let k2_14 = subgroupBroadcast(kl14, 2u);
        let k2_15 = subgroupBroadcast(kl15, 2u);
        {
            var dv = qq0_0 * k2_0;
            dv = fma(qq0_1, k2_1, dv);
            dv = fma(qq0_2, k2_2, dv);
            dv = fma(qq0_3, k2_3, dv);
            dv = fma(qq0_4, k2_4, dv);
            dv = fma(qq0_5, k2_5, dv);
            dv = fma(qq0_6, k2_6, dv);
            dv = fma(qq0_7, k2_7, dv);
            dv = fma(qq0_8, k2_8, dv);
            dv = fma(qq0_9, k2_9, dv);
            dv = fma(qq0_10, k2_10, dv);
            dv = fma(qq0_11, k2_11, dv);
            dv = fma(qq0_12, k2_12, dv);
            dv = fma(qq0_13, k2_13, dv);
            dv = fma(qq0_14, k2_14, dv);
            dv = fma(qq0_15, k2_15, dv);
            s0_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc0)) { s0_2 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k2_0;
            dv = fma(qq1_1, k2_1, dv);
            dv = fma(qq1_2, k2_2, dv);
            dv = fma(qq1_3, k2_3, dv);
            dv = fma(qq1_4, k2_4, dv);
            dv = fma(qq1_5, k2_5, dv);
            dv = fma(qq1_6, k2_6, dv);
            dv = fma(qq1_7, k2_7, dv);
            dv = fma(qq1_8, k2_8, dv);
            dv = fma(qq1_9, k2_9, dv);
            dv = fma(qq1_10, k2_10, dv);
            dv = fma(qq1_11, k2_11, dv);
            dv = fma(qq1_12, k2_12, dv);
            dv = fma(qq1_13, k2_13, dv);
            dv = fma(qq1_14, k2_14, dv);
            dv = fma(qq1_15, k2_15, dv);
            s1_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc1)) { s1_2 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k2_0;
            dv = fma(qq2_1, k2_1, dv);
            dv = fma(qq2_2, k2_2, dv);
            dv = fma(qq2_3, k2_3, dv);
            dv = fma(qq2_4, k2_4, dv);
            dv = fma(qq2_5, k2_5, dv);
            dv = fma(qq2_6, k2_6, dv);
            dv = fma(qq2_7, k2_7, dv);
            dv = fma(qq2_8, k2_8, dv);
            dv = fma(qq2_9, k2_9, dv);
            dv = fma(qq2_10, k2_10, dv);
            dv = fma(qq2_11, k2_11, dv);
            dv = fma(qq2_12, k2_12, dv);
            dv = fma(qq2_13, k2_13, dv);
            dv = fma(qq2_14, k2_14, dv);
            dv = fma(qq2_15, k2_15, dv);
            s2_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc2)) { s2_2 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k2_0;
            dv = fma(qq3_1, k2_1, dv);
            dv = fma(qq3_2, k2_2, dv);
            dv = fma(qq3_3, k2_3, dv);
            dv = fma(qq3_4, k2_4, dv);
            dv = fma(qq3_5, k2_5, dv);
            dv = fma(qq3_6, k2_6, dv);
            dv = fma(qq3_7, k2_7, dv);
            dv = fma(qq3_8, k2_8, dv);
            dv = fma(qq3_9, k2_9, dv);
            dv = fma(qq3_10, k2_10, dv);
            dv = fma(qq3_11, k2_11, dv);
            dv = fma(qq3_12, k2_12, dv);
            dv = fma(qq3_13, k2_13, dv);
            dv = fma(qq3_14, k2_14, dv);
            dv = fma(qq3_15, k2_15, dv);
            s3_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc3)) { s3_2 = NEG_INF; }
        }
        let k3_0 = subgroupBroadcast(kl0, 3u);
        let k3_1 = subgroupBroadcast(kl1, 3u);
        let k3_2 = subgroupBroadcast(kl2, 3u);
        let k3_3 = subgroupBroadcast(kl3, 3u);
        let k3_4 = subgroupBroadcast(kl4, 3u);
        let k3_5 = subgroupBroadcast(kl5, 3u);
        let k3_6 = subgroupBroadcast(kl6, 3u);
        let k3_7 = subgroupBroadcast(kl7, 3u);
        let k3_8 = subgroupBroadcast(kl8, 3u);
        let k3_9 = subgroupBroadcast(kl9, 3u);
        let k3_10 = subgroupBroadcast(kl10, 3u);
        let k3_11 = subgroupBroadcast(kl11, 3u);
        let k3_12 = subgroupBroadcast(kl12, 3u);
        let k3_13 = subgroupBroadcast(kl13, 3u);
        let k3_14 = subgroupBroadcast(kl14, 3u);
        let k3_15 = subgroupBroadcast(kl15, 3u);
        {
            var dv = qq0_0 * k3_0;
            dv = fma(qq0_1, k3_1, dv);
            dv = fma(qq0_2, k3_2, dv);
            dv = fma(qq0_3, k3_3, dv);
            dv = fma(qq0_4, k3_4, dv);
            dv = fma(qq0_5, k3_5, dv);
            dv = fma(qq0_6, k3_6, dv);
            dv = fma(qq0_7, k3_7, dv);
            dv = fma(qq0_8, k3_8, dv);
            dv = fma(qq0_9, k3_9, dv);
            dv = fma(qq0_10, k3_10, dv);
            dv = fma(qq0_11, k3_11, dv);
            dv = fma(qq0_12, k3_12, dv);
            dv = fma(qq0_13, k3_13, dv);
            dv = fma(qq0_14, k3_14, dv);
            dv = fma(qq0_15, k3_15, dv);
            s0_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc0)) { s0_3 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k3_0;
            dv = fma(qq1_1, k3_1, dv);
            dv = fma(qq1_2, k3_2, dv);
            dv = fma(qq1_3, k3_3, dv);
            dv = fma(qq1_4, k3_4, dv);
            dv = fma(qq1_5, k3_5, dv);
            dv = fma(qq1_6, k3_6, dv);
            dv = fma(qq1_7, k3_7, dv);
            dv = fma(qq1_8, k3_8, dv);
            dv = fma(qq1_9, k3_9, dv);
            dv = fma(qq1_10, k3_10, dv);
            dv = fma(qq1_11, k3_11, dv);
            dv = fma(qq1_12, k3_12, dv);
            dv = fma(qq1_13, k3_13, dv);
            dv = fma(qq1_14, k3_14, dv);
            dv = fma(qq1_15, k3_15, dv);
            s1_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc1)) { s1_3 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k3_0;
            dv = fma(qq2_1, k3_1, dv);
            dv = fma(qq2_2, k3_2, dv);
            dv = fma(qq2_3, k3_3, dv);
            dv = fma(qq2_4, k3_4, dv);
            dv = fma(qq2_5, k3_5, dv);
            dv = fma(qq2_6, k3_6, dv);
            dv = fma(qq2_7, k3_7, dv);
            dv = fma(qq2_8, k3_8, dv);
            dv = fma(qq2_9, k3_9, dv);
            dv = fma(qq2_10, k3_10, dv);
            dv = fma(qq2_11, k3_11, dv);
            dv = fma(qq2_12, k3_12, dv);
            dv = fma(qq2_13, k3_13, dv);
            dv = fma(qq2_14, k3_14, dv);
            dv = fma(qq2_15, k3_15, dv);
            s2_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc2)) { s2_3 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k3_0;
            dv = fma(qq3_1, k3_1, dv);
            dv = fma(qq3_2, k3_2, dv);
            dv = fma(qq3_3, k3_3, dv);
            dv = fma(qq3_4, k3_4, dv);
            dv = fma(qq3_5, k3_5, dv);
            dv = fma(qq3_6, k3_6, dv);
            dv = fma(qq3_7, k3_7, dv);
            dv = fma(qq3_8, k3_8, dv);
            dv = fma(qq3_9, k3_9, dv);
            dv = fma(qq3_10, k3_10, dv);
            dv = fma(qq3_11, k3_11, dv);
            dv = fma(qq3_12, k3_12, dv);
            dv = fma(qq3_13, k3_13, dv);
            dv = fma(qq3_14, k3_14, dv);
            dv = fma(qq3_15, k3_15, dv);
            s3_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc3)) { s3_3 = NEG_INF; }
        }
        let k4_0 = subgroupBroadcast(kl0, 4u);
        let k4_1 = subgroupBroadcast(kl1, 4u);
        let k4_2 = subgroupBroadcast(kl2, 4u);
        let k4_3 = subgroupBroadcast(kl3, 4u);
        let k4_4 = subgroupBroadcast(kl4, 4u);
        let k4_5 = subgroupBroadcast(kl5, 4u);
        let k4_6 = subgroupBroadcast(kl6, 4u);
        let k4_7 = subgroupBroadcast(kl7, 4u);
        let k4_8 = subgroupBroadcast(kl8, 4u);
        let k4_9 = subgroupBroadcast(kl9, 4u);
        let k4_10 = subgroupBroadcast(kl10, 4u);
        let k4_11 = subgroupBroadcast(kl11, 4u);
        let k4_12 = subgroupBroadcast(kl12, 4u);
        let k4_13 = subgroupBroadcast(kl13, 4u);
        let k4_14 = subgroupBroadcast(kl14, 4u);
        let k4_15 = subgroupBroadcast(kl15, 4u);
        {
            var dv = qq0_0 * k4_0;
            dv = fma(qq0_1, k4_1, dv);
            dv = fma(qq0_2, k4_2, dv);
            dv = fma(qq0_3, k4_3, dv);
            dv = fma(qq0_4, k4_4, dv);
            dv = fma(qq0_5, k4_5, dv);
            dv = fma(qq0_6, k4_6, dv);
            dv = fma(qq0_7, k4_7, dv);
            dv = fma(qq0_8, k4_8, dv);
            dv = fma(qq0_9, k4_9, dv);
            dv = fma(qq0_10, k4_10, dv);
            dv = fma(qq0_11, k4_11, dv);
            dv = fma(qq0_12, k4_12, dv);
            dv = fma(qq0_13, k4_13, dv);
            dv = fma(qq0_14, k4_14, dv);
            dv = fma(qq0_15, k4_15, dv);
            s0_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc0)) { s0_4 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k4_0;
            dv = fma(qq1_1, k4_1, dv);
            dv = fma(qq1_2, k4_2, dv);
            dv = fma(qq1_3, k4_3, dv);
            dv = fma(qq1_4, k4_4, dv);
            dv = fma(qq1_5, k4_5, dv);
            dv = fma(qq1_6, k4_6, dv);
            dv = fma(qq1_7, k4_7, dv);
            dv = fma(qq1_8, k4_8, dv);
            dv = fma(qq1_9, k4_9, dv);
            dv = fma(qq1_10, k4_10, dv);
            dv = fma(qq1_11, k4_11, dv);
            dv = fma(qq1_12, k4_12, dv);
            dv = fma(qq1_13, k4_13, dv);
            dv = fma(qq1_14, k4_14, dv);
            dv = fma(qq1_15, k4_15, dv);
            s1_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc1)) { s1_4 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k4_0;
            dv = fma(qq2_1, k4_1, dv);
            dv = fma(qq2_2, k4_2, dv);
            dv = fma(qq2_3, k4_3, dv);
            dv = fma(qq2_4, k4_4, dv);
            dv = fma(qq2_5, k4_5, dv);
            dv = fma(qq2_6, k4_6, dv);
            dv = fma(qq2_7, k4_7, dv);
            dv = fma(qq2_8, k4_8, dv);
            dv = fma(qq2_9, k4_9, dv);
            dv = fma(qq2_10, k4_10, dv);
            dv = fma(qq2_11, k4_11, dv);
            dv = fma(qq2_12, k4_12, dv);
            dv = fma(qq2_13, k4_13, dv);
            dv = fma(qq2_14, k4_14, dv);
            dv = fma(qq2_15, k4_15, dv);
            s2_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc2)) { s2_4 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k4_0;
            dv = fma(qq3_1, k4_1, dv);
            dv = fma(qq3_2, k4_2, dv);
            dv = fma(qq3_3, k4_3, dv);
            dv = fma(qq3_4, k4_4, dv);
            dv = fma(qq3_5, k4_5, dv);
            dv = fma(qq3_6, k4_6, dv);
            dv = fma(qq3_7, k4_7, dv);
            dv = fma(qq3_8, k4_8, dv);
            dv = fma(qq3_9, k4_9, dv);
            dv = fma(qq3_10, k4_10, dv);
            dv = fma(qq3_11, k4_11, dv);
            dv = fma(qq3_12, k4_12, dv);
            dv = fma(qq3_13, k4_13, dv);
            dv = fma(qq3_14, k4_14, dv);
            dv = fma(qq3_15, k4_15, dv);
            s3_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc3)) { s3_4 = NEG_INF; }
        }
        let k5_0 = subgroupBroadcast(kl0, 5u);
        let k5_1 = subgroupBroadcast(kl1, 5u);
        let k5_2 = subgroupBroadcast(kl2, 5u);
        let k5_3 = subgroupBroadcast(kl3, 5u);
        let k5_4 = subgroupBroadcast(kl4, 5u);
        let k5_5 = subgroupBroadcast(kl5, 5u);
        let k5_6 = subgroupBroadcast(kl6, 5u);
        let k5_7 = subgroupBroadcast(kl7, 5u);
        let k5_8 = subgroupBroadcast(kl8, 5u);
        let k5_9 = subgroupBroadcast(kl9, 5u);
        let k5_10 = subgroupBroadcast(kl10, 5u);
        let k5_11 = subgroupBroadcast(kl11, 5u);
        let k5_12 = subgroupBroadcast(kl12, 5u);
        let k5_13 = subgroupBroadcast(kl13, 5u);
        let k5_14 = subgroupBroadcast(kl14, 5u);
        let k5_15 = subgroupBroadcast(kl15, 5u);
        {
            var dv = qq0_0 * k5_0;
            dv = fma(qq0_1, k5_1, dv);
            dv = fma(qq0_2, k5_2, dv);
            dv = fma(qq0_3, k5_3, dv);
            dv = fma(qq0_4, k5_4, dv);
            dv = fma(qq0_5, k5_5, dv);
            dv = fma(qq0_6, k5_6, dv);
            dv = fma(qq0_7, k5_7, dv);
            dv = fma(qq0_8, k5_8, dv);
            dv = fma(qq0_9, k5_9, dv);
            dv = fma(qq0_10, k5_10, dv);
            dv = fma(qq0_11, k5_11, dv);
            dv = fma(qq0_12, k5_12, dv);
            dv = fma(qq0_13, k5_13, dv);
            dv = fma(qq0_14, k5_14, dv);
            dv = fma(qq0_15, k5_15, dv);
            s0_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc0)) { s0_5 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k5_0;
            dv = fma(qq1_1, k5_1, dv);
            dv = fma(qq1_2, k5_2, dv);
            dv = fma(qq1_3, k5_3, dv);
            dv = fma(qq1_4, k5_4, dv);
            dv = fma(qq1_5, k5_5, dv);
            dv = fma(qq1_6, k5_6, dv);
            dv = fma(qq1_7, k5_7, dv);
            dv = fma(qq1_8, k5_8, dv);
            dv = fma(qq1_9, k5_9, dv);
            dv = fma(qq1_10, k5_10, dv);
            dv = fma(qq1_11, k5_11, dv);
            dv = fma(qq1_12, k5_12, dv);
            dv = fma(qq1_13, k5_13, dv);
            dv = fma(qq1_14, k5_14, dv);
            dv = fma(qq1_15, k5_15, dv);
            s1_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc1)) { s1_5 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k5_0;
            dv = fma(qq2_1, k5_1, dv);
            dv = fma(qq2_2, k5_2, dv);
            dv = fma(qq2_3, k5_3, dv);
            dv = fma(qq2_4, k5_4, dv);
            dv = fma(qq2_5, k5_5, dv);
            dv = fma(qq2_6, k5_6, dv);
            dv = fma(qq2_7, k5_7, dv);
            dv = fma(qq2_8, k5_8, dv);
            dv = fma(qq2_9, k5_9, dv);
            dv = fma(qq2_10, k5_10, dv);
            dv = fma(qq2_11, k5_11, dv);
            dv = fma(qq2_12, k5_12, dv);
            dv = fma(qq2_13, k5_13, dv);
            dv = fma(qq2_14, k5_14, dv);
            dv = fma(qq2_15, k5_15, dv);
            s2_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc2)) { s2_5 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k5_0;
            dv = fma(qq3_1, k5_1, dv);
            dv = fma(qq3_2, k5_2, dv);
            dv = fma(qq3_3, k5_3, dv);
            dv = fma(qq3_4, k5_4, dv);
            dv = fma(qq3_5, k5_5, dv);
            dv = fma(qq3_6, k5_6, dv);
            dv = fma(qq3_7, k5_7, dv);
            dv = fma(qq3_8, k5_8, dv);
            dv = fma(qq3_9, k5_9, dv);
            dv = fma(qq3_10, k5_10, dv);
            dv = fma(qq3_11, k5_11, dv);
            dv = fma(qq3_12, k5_12, dv);
            dv = fma(qq3_13, k5_13, dv);
            dv = fma(qq3_14, k5_14, dv);
            dv = fma(qq3_15, k5_15, dv);
            s3_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc3)) { s3_5 = NEG_INF; }
        }
        let k6_0 = subgroupBroadcast(kl0, 6u);
        let k6_1 = subgroupBroadcast(kl1, 6u);
        let k6_2 = subgroupBroadcast(kl2, 6u);
        let k6_3 = subgroupBroadcast(kl3, 6u);
        let k6_4 = subgroupBroadcast(kl4, 6u);
        let k6_5 = subgroupBroadcast(kl5, 6u);
        let k6_6 = subgroupBroadcast(kl6, 6u);
        let k6_7 = subgroupBroadcast(kl7, 6u);
        let k6_8 = subgroupBroadcast(kl8, 6u);
        let k6_9 = subgroupBroadcast(kl9, 6u);
        let k6_10 = subgroupBroadcast(kl10, 6u);
        let k6_11 = subgroupBroadcast(kl11, 6u);
        let k6_12 = subgroupBroadcast(kl12, 6u);
        let k6_13 = subgroupBroadcast(kl13, 6u);
        let k6_14 = subgroupBroadcast(kl14, 6u);
        let k6_15 = subgroupBroadcast(kl15, 6u);
        {
            var dv = qq0_0 * k6_0;
            dv = fma(qq0_1, k6_1, dv);
            dv = fma(qq0_2, k6_2, dv);
            dv = fma(qq0_3, k6_3, dv);
            dv = fma(qq0_4, k6_4, dv);
            dv = fma(qq0_5, k6_5, dv);
            dv = fma(qq0_6, k6_6, dv);
            dv = fma(qq0_7, k6_7, dv);
            dv = fma(qq0_8, k6_8, dv);
            dv = fma(qq0_9, k6_9, dv);
            dv = fma(qq0_10, k6_10, dv);
            dv = fma(qq0_11, k6_11, dv);
            dv = fma(qq0_12, k6_12, dv);
            dv = fma(qq0_13, k6_13, dv);
            dv = fma(qq0_14, k6_14, dv);
            dv = fma(qq0_15, k6_15, dv);
            s0_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc0)) { s0_6 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k6_0;
            dv = fma(qq1_1, k6_1, dv);
            dv = fma(qq1_2, k6_2, dv);
            dv = fma(qq1_3, k6_3, dv);
            dv = fma(qq1_4, k6_4, dv);
            dv = fma(qq1_5, k6_5, dv);
            dv = fma(qq1_6, k6_6, dv);
            dv = fma(qq1_7, k6_7, dv);
            dv = fma(qq1_8, k6_8, dv);
            dv = fma(qq1_9, k6_9, dv);
            dv = fma(qq1_10, k6_10, dv);
            dv = fma(qq1_11, k6_11, dv);
            dv = fma(qq1_12, k6_12, dv);
            dv = fma(qq1_13, k6_13, dv);
            dv = fma(qq1_14, k6_14, dv);
            dv = fma(qq1_15, k6_15, dv);
            s1_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc1)) { s1_6 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k6_0;
            dv = fma(qq2_1, k6_1, dv);
            dv = fma(qq2_2, k6_2, dv);
            dv = fma(qq2_3, k6_3, dv);
            dv = fma(qq2_4, k6_4, dv);
            dv = fma(qq2_5, k6_5, dv);
            dv = fma(qq2_6, k6_6, dv);
            dv = fma(qq2_7, k6_7, dv);
            dv = fma(qq2_8, k6_8, dv);
            dv = fma(qq2_9, k6_9, dv);
            dv = fma(qq2_10, k6_10, dv);
            dv = fma(qq2_11, k6_11, dv);
            dv = fma(qq2_12, k6_12, dv);
            dv = fma(qq2_13, k6_13, dv);
            dv = fma(qq2_14, k6_14, dv);
            dv = fma(qq2_15, k6_15, dv);
            s2_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc2)) { s2_6 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k6_0;
            dv = fma(qq3_1, k6_1, dv);
            dv = fma(qq3_2, k6_2, dv);
            dv = fma(qq3_3, k6_3, dv);
            dv = fma(qq3_4, k6_4, dv);
            dv = fma(qq3_5, k6_5, dv);
            dv = fma(qq3_6, k6_6, dv);
            dv = fma(qq3_7, k6_7, dv);
            dv = fma(qq3_8, k6_8, dv);
            dv = fma(qq3_9, k6_9, dv);
            dv = fma(qq3_10, k6_10, dv);
            dv = fma(qq3_11, k6_11, dv);
            dv = fma(qq3_12, k6_12, dv);
            dv = fma(qq3_13, k6_13, dv);
            dv = fma(qq3_14, k6_14, dv);
            dv = fma(qq3_15, k6_15, dv);
            s3_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc3)) { s3_6 = NEG_INF; }
        }
        let k7_0 = subgroupBroadcast(kl0, 7u);
        let k7_1 = subgroupBroadcast(kl1, 7u);
        let k7_2 = subgroupBroadcast(kl2, 7u);
        let k7_3 = subgroupBroadcast(kl3, 7u);
        let k7_4 = subgroupBroadcast(kl4, 7u);
        let k7_5 = subgroupBroadcast(kl5, 7u);
        let k7_6 = subgroupBroadcast(kl6, 7u);
        let k7_7 = subgroupBroadcast(kl7, 7u);
        let k7_8 = subgroupBroadcast(kl8, 7u);
        let k7_9 = subgroupBroadcast(kl9, 7u);
        let k7_10 = subgroupBroadcast(kl10, 7u);
        let k7_11 = subgroupBroadcast(kl11, 7u);
        let k7_12 = subgroupBroadcast(kl12, 7u);
        let k7_13 = subgroupBroadcast(kl13, 7u);
        let k7_14 = subgroupBroadcast(kl14, 7u);
        let k7_15 = subgroupBroadcast(kl15, 7u);
        {
            var dv = qq0_0 * k7_0;
            dv = fma(qq0_1, k7_1, dv);
            dv = fma(qq0_2, k7_2, dv);
            dv = fma(qq0_3, k7_3, dv);
            dv = fma(qq0_4, k7_4, dv);
            dv = fma(qq0_5, k7_5, dv);
            dv = fma(qq0_6, k7_6, dv);
            dv = fma(qq0_7, k7_7, dv);
            dv = fma(qq0_8, k7_8, dv);
            dv = fma(qq0_9, k7_9, dv);
            dv = fma(qq0_10, k7_10, dv);
            dv = fma(qq0_11, k7_11, dv);
            dv = fma(qq0_12, k7_12, dv);
            dv = fma(qq0_13, k7_13, dv);
            dv = fma(qq0_14, k7_14, dv);
            dv = fma(qq0_15, k7_15, dv);
            s0_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc0)) { s0_7 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k7_0;
            dv = fma(qq1_1, k7_1, dv);
            dv = fma(qq1_2, k7_2, dv);
            dv = fma(qq1_3, k7_3, dv);
            dv = fma(qq1_4, k7_4, dv);
            dv = fma(qq1_5, k7_5, dv);
            dv = fma(qq1_6, k7_6, dv);
            dv = fma(qq1_7, k7_7, dv);
            dv = fma(qq1_8, k7_8, dv);
            dv = fma(qq1_9, k7_9, dv);
            dv = fma(qq1_10, k7_10, dv);
            dv = fma(qq1_11, k7_11, dv);
            dv = fma(qq1_12, k7_12, dv);
            dv = fma(qq1_13, k7_13, dv);
            dv = fma(qq1_14, k7_14, dv);
            dv = fma(qq1_15, k7_15, dv);
            s1_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc1)) { s1_7 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k7_0;
            dv = fma(qq2_1, k7_1, dv);
            dv = fma(qq2_2, k7_2, dv);
            dv = fma(qq2_3, k7_3, dv);
            dv = fma(qq2_4, k7_4, dv);
            dv = fma(qq2_5, k7_5, dv);
            dv = fma(qq2_6, k7_6, dv);
            dv = fma(qq2_7, k7_7, dv);
            dv = fma(qq2_8, k7_8, dv);
            dv = fma(qq2_9, k7_9, dv);
            dv = fma(qq2_10, k7_10, dv);
            dv = fma(qq2_11, k7_11, dv);
            dv = fma(qq2_12, k7_12, dv);
            dv = fma(qq2_13, k7_13, dv);
            dv = fma(qq2_14, k7_14, dv);
            dv = fma(qq2_15, k7_15, dv);
            s2_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc2)) { s2_7 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k7_0;
            dv = fma(qq3_1, k7_1, dv);
            dv = fma(qq3_2, k7_2, dv);
            dv = fma(qq3_3, k7_3, dv);
            dv = fma(qq3_4, k7_4, dv);
            dv = fma(qq3_5, k7_5, dv);
            dv = fma(qq3_6, k7_6, dv);
            dv = fma(qq3_7, k7_7, dv);
            dv = fma(qq3_8, k7_8, dv);
            dv = fma(qq3_9, k7_9, dv);
            dv = fma(qq3_10, k7_10, dv);
            dv = fma(qq3_11, k7_11, dv);
            dv = fma(qq3_12, k7_12, dv);
            dv = fma(qq3_13, k7_13, dv);
            dv = fma(qq3_14, k7_14, dv);
            dv = fma(qq3_15, k7_15, dv);
            s3_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc3)) { s3_7 = NEG_INF; }
        }
        let mb0 = max(m0, max(max(max(max(max(max(max(s0_0, s0_1), s0_2), s0_3), s0_4), s0_5), s0_6), s0_7));
        let corr0 = exp(m0 - mb0);
        let w0_0 = exp(s0_0 - mb0);
        let w0_1 = exp(s0_1 - mb0);
        let w0_2 = exp(s0_2 - mb0);
        let w0_3 = exp(s0_3 - mb0);
        let w0_4 = exp(s0_4 - mb0);
        let w0_5 = exp(s0_5 - mb0);
        let w0_6 = exp(s0_6 - mb0);
        let w0_7 = exp(s0_7 - mb0);
        sum0 = sum0 * corr0 + w0_0 + w0_1 + w0_2 + w0_3 + w0_4 + w0_5 + w0_6 + w0_7;
        m0 = mb0;
        a0_0 = a0_0 * corr0;
        a0_1 = a0_1 * corr0;
        a0_2 = a0_2 * corr0;
        a0_3 = a0_3 * corr0;
        a0_4 = a0_4 * corr0;
        a0_5 = a0_5 * corr0;
        a0_6 = a0_6 * corr0;
        a0_7 = a0_7 * corr0;
        a0_8 = a0_8 * corr0;
        a0_9 = a0_9 * corr0;
        a0_10 = a0_10 * corr0;
        a0_11 = a0_11 * corr0;
        a0_12 = a0_12 * corr0;
        a0_13 = a0_13 * corr0;
        a0_14 = a0_14 * corr0;
        a0_15 = a0_15 * corr0;
        let mb1 = max(m1, max(max(max(max(max(max(max(s1_0, s1_1), s1_2), s1_3), s1_4), s1_5), s1_6), s1_7));
        let corr1 = exp(m1 - mb1);
        let w1_0 = exp(s1_0 - mb1);
        let w1_1 = exp(s1_1 - mb1);
        let w1_2 = exp(s1_2 - mb1);
        let w1_3 = exp(s1_3 - mb1);
        let w1_4 = exp(s1_4 - mb1);
        let w1_5 = exp(s1_5 - mb1);
        let w1_6 = exp(s1_6 - mb1);
        let w1_7 = exp(s1_7 - mb1);
        sum1 = sum1 * corr1 + w1_0 + w1_1 + w1_2 + w1_3 + w1_4 + w1_5 + w1_6 + w1_7;
        m1 = mb1;
        a1_0 = a1_0 * corr1;
        a1_1 = a1_1 * corr1;
        a1_2 = a1_2 * corr1;
        a1_3 = a1_3 * corr1;
        a1_4 = a1_4 * corr1;
        a1_5 = a1_5 * corr1;
        a1_6 = a1_6 * corr1;
        a1_7 = a1_7 * corr1;
        a1_8 = a1_8 * corr1;
        a1_9 = a1_9 * corr1;
        a1_10 = a1_10 * corr1;
        a1_11 = a1_11 * corr1;
        a1_12 = a1_12 * corr1;
        a1_13 = a1_13 * corr1;
        a1_14 = a1_14 * corr1;
        a1_15 = a1_15 * corr1;
        let mb2 = max(m2, max(max(max(max(max(max(max(s2_0, s2_1), s2_2), s2_3), s2_4), s2_5), s2_6), s2_7));
        let corr2 = exp(m2 - mb2);
        let w2_0 = exp(s2_0 - mb2);
        let w2_1 = exp(s2_1 - mb2);
        let w2_2 = exp(s2_2 - mb2);
        let w2_3 = exp(s2_3 - mb2);
        let w2_4 = exp(s2_4 - mb2);
        let w2_5 = exp(s2_5 - mb2);
        let w2_6 = exp(s2_6 - mb2);
        let w2_7 = exp(s2_7 - mb2);
        sum2 = sum2 * corr2 + w2_0 + w2_1 + w2_2 + w2_3 + w2_4 + w2_5 + w2_6 + w2_7;
        m2 = mb2;
        a2_0 = a2_0 * corr2;
        a2_1 = a2_1 * corr2;
        a2_2 = a2_2 * corr2;
        a2_3 = a2_3 * corr2;
        a2_4 = a2_4 * corr2;
        a2_5 = a2_5 * corr2;
        a2_6 = a2_6 * corr2;
        a2_7 = a2_7 * corr2;
        a2_8 = a2_8 * corr2;
        a2_9 = a2_9 * corr2;
        a2_10 = a2_10 * corr2;
        a2_11 = a2_11 * corr2;
        a2_12 = a2_12 * corr2;
        a2_13 = a2_13 * corr2;
        a2_14 = a2_14 * corr2;
        a2_15 = a2_15 * corr2;
        let mb3 = max(m3, max(max(max(max(max(max(max(s3_0, s3_1), s3_2), s3_3), s3_4), s3_5), s3_6), s3_7));
        let corr3 = exp(m3 - mb3);
        let w3_0 = exp(s3_0 - mb3);
        let w3_1 = exp(s3_1 - mb3);
        let w3_2 = exp(s3_2 - mb3);
        let w3_3 = exp(s3_3 - mb3);
        let w3_4 = exp(s3_4 - mb3);
        let w3_5 = exp(s3_5 - mb3);
        let w3_6 = exp(s3_6 - mb3);
        let w3_7 = exp(s3_7 - mb3);
        sum3 = sum3 * corr3 + w3_0 + w3_1 + w3_2 + w3_3 + w3_4 + w3_5 + w3_6 + w3_7;
        m3 = mb3;
        a3_0 = a3_0 * corr3;
        a3_1 = a3_1 * corr3;
        a3_2 = a3_2 * corr3;
        a3_3 = a3_3 * corr3;
        a3_4 = a3_4 * corr3;
        a3_5 = a3_5 * corr3;
        a3_6 = a3_6 * corr3;
        a3_7 = a3_7 * corr3;
        a3_8 = a3_8 * corr3;
        a3_9 = a3_9 * corr3;
        a3_10 = a3_10 * corr3;
        a3_11 = a3_11 * corr3;
        a3_12 = a3_12 * corr3;
        a3_13 = a3_13 * corr3;
        a3_14 = a3_14 * corr3;
        a3_15 = a3_15 * corr3;
        let v0_0 = subgroupBroadcast(vl0, 0u);
        let v0_1 = subgroupBroadcast(vl1, 0u);
        let v0_2 = subgroupBroadcast(vl2, 0u);
        let v0_3 = subgroupBroadcast(vl3, 0u);
        let v0_4 = subgroupBroadcast(vl4, 0u);
        let v0_5 = subgroupBroadcast(vl5, 0u);
        let v0_6 = subgroupBroadcast(vl6, 0u);
        let v0_7 = subgroupBroadcast(vl7, 0u);
        let v0_8 = subgroupBroadcast(vl8, 0u);
        let v0_9 = subgroupBroadcast(vl9, 0u);
        let v0_10 = subgroupBroadcast(vl10, 0u);
        let v0_11 = subgroupBroadcast(vl11, 0u);
        let v0_12 = subgroupBroadcast(vl12, 0u);
        let v0_13 = subgroupBroadcast(vl13, 0u);
        let v0_14 = subgroupBroadcast(vl14, 0u);
        let v0_15 = subgroupBroadcast(vl15, 0u);
        let ww0_0 = vec4<f32>(w0_0);
        a0_0 = fma(ww0_0, v0_0, a0_0);
        a0_1 = fma(ww0_0, v0_1, a0_1);
        a0_2 = fma(ww0_0, v0_2, a0_2);
        a0_3 = fma(ww0_0, v0_3, a0_3);
        a0_4 = fma(ww0_0, v0_4, a0_4);
        a0_5 = fma(ww0_0, v0_5, a0_5);
        a0_6 = fma(ww0_0, v0_6, a0_6);
        a0_7 = fma(ww0_0, v0_7, a0_7);
        a0_8 = fma(ww0_0, v0_8, a0_8);
        a0_9 = fma(ww0_0, v0_9, a0_9);
        a0_10 = fma(ww0_0, v0_10, a0_10);
        a0_11 = fma(ww0_0, v0_11, a0_11);
        a0_12 = fma(ww0_0, v0_12, a0_12);
        a0_13 = fma(ww0_0, v0_13, a0_13);
        a0_14 = fma(ww0_0, v0_14, a0_14);
        a0_15 = fma(ww0_0, v0_15, a0_15);
        let ww1_0 = vec4<f32>(w1_0);
        a1_0 = fma(ww1_0, v0_0, a1_0);
        a1_1 = fma(ww1_0, v0_1, a1_1);
        a1_2 = fma(ww1_0, v0_2, a1_2);
        a1_3 = fma(ww1_0, v0_3, a1_3);
        a1_4 = fma(ww1_0, v0_4, a1_4);
        a1_5 = fma(ww1_0, v0_5, a1_5);
        a1_6 = fma(ww1_0, v0_6, a1_6);
        a1_7 = fma(ww1_0, v0_7, a1_7);
        a1_8 = fma(ww1_0, v0_8, a1_8);
        a1_9 = fma(ww1_0, v0_9, a1_9);
        a1_10 = fma(ww1_0, v0_10, a1_10);
        a1_11 = fma(ww1_0, v0_11, a1_11);
        a1_12 = fma(ww1_0, v0_12, a1_12);
        a1_13 = fma(ww1_0, v0_13, a1_13);
        a1_14 = fma(ww1_0, v0_14, a1_14);
        a1_15 = fma(ww1_0, v0_15, a1_15);
        let ww2_0 = vec4<f32>(w2_0);
        a2_0 = fma(ww2_0, v0_0, a2_0);
        a2_1 = fma(ww2_0, v0_1, a2_1);
        a2_2 = fma(ww2_0, v0_2, a2_2);
        a2_3 = fma(ww2_0, v0_3, a2_3);
        a2_4 = fma(ww2_0, v0_4, a2_4);
        a2_5 = fma(ww2_0, v0_5, a2_5);
        a2_6 = fma(ww2_0, v0_6, a2_6);
        a2_7 = fma(ww2_0, v0_7, a2_7);
        a2_8 = fma(ww2_0, v0_8, a2_8);
        a2_9 = fma(ww2_0, v0_9, a2_9);
        a2_10 = fma(ww2_0, v0_10, a2_10);
        a2_11 = fma(ww2_0, v0_11, a2_11);
        a2_12 = fma(ww2_0, v0_12, a2_12);
        a2_13 = fma(ww2_0, v0_13, a2_13);
        a2_14 = fma(ww2_0, v0_14, a2_14);
        a2_15 = fma(ww2_0, v0_15, a2_15);
        let ww3_0 = vec4<f32>(w3_0);
        a3_0 = fma(ww3_0, v0_0, a3_0);
        a3_1 = fma(ww3_0, v0_1, a3_1);
        a3_2 = fma(ww3_0, v0_2, a3_2);
        a3_3 = fma(ww3_0, v0_3, a3_3);
        a3_4 = fma(ww3_0, v0_4, a3_4);
        a3_5 = fma(ww3_0, v0_5, a3_5);
        a3_6 = fma(ww3_0, v0_6, a3_6);
        a3_7 = fma(ww3_0, v0_7, a3_7);
        a3_8 = fma(ww3_0, v0_8, a3_8);
        a3_9 = fma(ww3_0, v0_9, a3_9);
        a3_10 = fma(ww3_0, v0_10, a3_10);
        a3_11 = fma(ww3_0, v0_11, a3_11);
        a3_12 = fma(ww3_0, v0_12, a3_12);
        a3_13 = fma(ww3_0, v0_13, a3_13);
        a3_14 = fma(ww3_0, v0_14, a3_14);
        a3_15 = fma(ww3_0, v0_15, a3_15);
        let v1_0 = subgroupBroadcast(vl0, 1u);
        let v1_1 = subgroupBroadcast(vl1, 1u);
        let v1_2 = subgroupBroadcast(vl2, 1u);
        let v1_3 = subgroupBroadcast(vl3, 1u);
        let v1_4 = subgroupBroadcast(vl4, 1u);
        let v1_5 = subgroupBroadcast(vl5, 1u);
        let v1_6 = subgroupBroadcast(vl6, 1u);
        let v1_7 = subgroupBroadcast(vl7, 1u);
        let v1_8 = subgroupBroadcast(vl8, 1u);
        let v1_9 = subgroupBroadcast(vl9, 1u);
        let v1_10 = subgroupBroadcast(vl10, 1u);
        let v1_11 = subgroupBroadcast(vl11, 1u);
        let v1_12 = subgroupBroadcast(vl12, 1u);
        let v1_13 = subgroupBroadcast(vl13, 1u);
        let v1_14 = subgroupBroadcast(vl14, 1u);
        let v1_15 = subgroupBroadcast(vl15, 1u);
        let ww0_1 = vec4<f32>(w0_1);
        a0_0 = fma(ww0_1, v1_0, a0_0);
        a0_1 = fma(ww0_1, v1_1, a0_1);
        a0_2 = fma(ww0_1, v1_2, a0_2);
        a0_3 = fma(ww0_1, v1_3, a0_3);
        a0_4 = fma(ww0_1, v1_4, a0_4);
        a0_5 = fma(ww0_1, v1_5, a0_5);
        a0_6 = fma(ww0_1, v1_6, a0_6);
        a0_7 = fma(ww0_1, v1_7, a0_7);
        a0_8 = fma(ww0_1, v1_8, a0_8);
        a0_9 = fma(ww0_1, v1_9, a0_9);
        a0_10 = fma(ww0_1, v1_10, a0_10);
        a0_11 = fma(ww0_1, v1_11, a0_11);
        a0_12 = fma(ww0_1, v1_12, a0_12);
        a0_13 = fma(ww0_1, v1_13, a0_13);
        a0_14 = fma(ww0_1, v1_14, a0_14);
        a0_15 = fma(ww0_1, v1_15, a0_15);
        let ww1_1 = vec4<f32>(w1_1);
        a1_0 = fma(ww1_1, v1_0, a1_0);
        a1_1 = fma(ww1_1, v1_1, a1_1);
        a1_2 = fma(ww1_1, v1_2, a1_2);
        a1_3 = fma(ww1_1, v1_3, a1_3);
        a1_4 = fma(ww1_1, v1_4, a1_4);
        a1_5 = fma(ww1_1, v1_5, a1_5);
        a1_6 = fma(ww1_1, v1_6, a1_6);
        a1_7 = fma(ww1_1, v1_7, a1_7);
        a1_8 = fma(ww1_1, v1_8, a1_8);
        a1_9 = fma(ww1_1, v1_9, a1_9);
        a1_10 = fma(ww1_1, v1_10, a1_10);
        a1_11 = fma(ww1_1, v1_11, a1_11);
        a1_12 = fma(ww1_1, v1_12, a1_12);
        a1_13 = fma(ww1_1, v1_13, a1_13);
        a1_14 = fma(ww1_1, v1_14, a1_14);
        a1_15 = fma(ww1_1, v1_15, a1_15);
        let ww2_1 = vec4<f32>(w2_1);
        a2_0 = fma(ww2_1, v1_0, a2_0);
        a2_1 = fma(ww2_1, v1_1, a2_1);
        a2_2 = fma(ww2_1, v1_2, a2_2);
        a2_3 = fma(ww2_1, v1_3, a2_3);
        a2_4 = fma(ww2_1, v1_4, a2_4);
        a2_5 = fma(ww2_1, v1_5, a2_5);
        a2_6 = fma(ww2_1, v1_6, a2_6);
        a2_7 = fma(ww2_1, v1_7, a2_7);
        a2_8 = fma(ww2_1, v1_8, a2_8);
        a2_9 = fma(ww2_1, v1_9, a2_9);
        a2_10 = fma(ww2_1, v1_10, a2_10);
        a2_11 = fma(ww2_1, v1_11, a2_11);
        a2_12 = fma(ww2_1, v1_12, a2_12);
        a2_13 = fma(ww2_1, v1_13, a2_13);
        a2_14 = fma(ww2_1, v1_14, a2_14);
        a2_15 = fma(ww2_1, v1_15, a2_15);
        let ww3_1 = vec4<f32>(w3_1);
        a3_0 = fma(ww3_1, v1_0, a3_0);
        a3_1 = fma(ww3_1, v1_1, a3_1);
        a3_2 = fma(ww3_1, v1_2, a3_2);
        a3_3 = fma(ww3_1, v1_3, a3_3);
        a3_4 = fma(ww3_1, v1_4, a3_4);
        a3_5 = fma(ww3_1, v1_5, a3_5);
        a3_6 = fma(ww3_1, v1_6, a3_6);
        a3_7 = fma(ww3_1, v1_7, a3_7);
        a3_8 = fma(ww3_1, v1_8, a3_8);
        a3_9 = fma(ww3_1, v1_9, a3_9);
        a3_10 = fma(ww3_1, v1_10, a3_10);
        a3_11 = fma(ww3_1, v1_11, a3_11);
        a3_12 = fma(ww3_1, v1_12, a3_12);
        a3_13 = fma(ww3_1, v1_13, a3_13);
        a3_14 = fma(ww3_1, v1_14, a3_14);
        a3_15 = fma(ww3_1, v1_15, a3_15);
        let v2_0 = subgroupBroadcast(vl0, 2u);
        let v2_1 = subgroupBroadcast(vl1, 2u);
        let v2_2 = subgroupBroadcast(vl2, 2u);
        let v2_3 = subgroupBroadcast(vl3, 2u);
        let v2_4 = subgroupBroadcast(vl4, 2u);
        let v2_5 = subgroupBroadcast(vl5, 2u);
        let v2_6 = subgroupBroadcast(vl6, 2u);
        let v2_7 = subgroupBroadcast(vl7, 2u);
        let v2_8 = subgroupBroadcast(vl8, 2u);
        let v2_9 = subgroupBroadcast(vl9, 2u);
        let v2_10 = subgroupBroadcast(vl10, 2u);
        let v2_11 = subgroupBroadcast(vl11, 2u);
        let v2_12 = subgroupBroadcast(vl12, 2u);
        let v2_13 = subgroupBroadcast(vl13, 2u);
        let v2_14 = subgroupBroadcast(vl14, 2u);
        let v2_15 = subgroupBroadcast(vl15, 2u);
        let ww0_2 = vec4<f32>(w0_2);
        a0_0 = fma(ww0_2, v2_0, a0_0);
        a0_1 = fma(ww0_2, v2_1, a0_1);
        a0_2 = fma(ww0_2, v2_2, a0_2);
        a0_3 = fma(ww0_2, v2_3, a0_3);
        a0_4 = fma(ww0_2, v2_4, a0_4);
        a0_5 = fma(ww0_2, v2_5, a0_5);
        a0_6 = fma(ww0_2, v2_6, a0_6);
        a0_7 = fma(ww0_2, v2_7, a0_7);
        a0_8 = fma(ww0_2, v2_8, a0_8);
        a0_9 = fma(ww0_2, v2_9, a0_9);
        a0_10 = fma(ww0_2, v2_10, a0_10);
        a0_11 = fma(ww0_2, v2_11, a0_11);
        a0_12 = fma(ww0_2, v2_12, a0_12);
        a0_13 = fma(ww0_2, v2_13, a0_13);
        a0_14 = fma(ww0_2, v2_14, a0_14);
        a0_15 = fma(ww0_2, v2_15, a0_15);
        let ww1_2 = vec4<f32>(w1_2);
        a1_0 = fma(ww1_2, v2_0, a1_0);
        a1_1 = fma(ww1_2, v2_1, a1_1);
        a1_2 = fma(ww1_2, v2_2, a1_2);
        a1_3 = fma(ww1_2, v2_3, a1_3);
        a1_4 = fma(ww1_2, v2_4, a1_4);
        a1_5 = fma(ww1_2, v2_5, a1_5);
        a1_6 = fma(ww1_2, v2_6, a1_6);
        a1_7 = fma(ww1_2, v2_7, a1_7);
        a1_8 = fma(ww1_2, v2_8, a1_8);
        a1_9 = fma(ww1_2, v2_9, a1_9);
        a1_10 = fma(ww1_2, v2_10, a1_10);
        a1_11 = fma(ww1_2, v2_11, a1_11);
        a1_12 = fma(ww1_2, v2_12, a1_12);
        a1_13 = fma(ww1_2, v2_13, a1_13);
        a1_14 = fma(ww1_2, v2_14, a1_14);
        a1_15 = fma(ww1_2, v2_15, a1_15);
        let ww2_2 = vec4<f32>(w2_2);
        a2_0 = fma(ww2_2, v2_0, a2_0);
        a2_1 = fma(ww2_2, v2_1, a2_1);
        a2_2 = fma(ww2_2, v2_2, a2_2);
        a2_3 = fma(ww2_2, v2_3, a2_3);
        a2_4 = fma(ww2_2, v2_4, a2_4);
        a2_5 = fma(ww2_2, v2_5, a2_5);
        a2_6 = fma(ww2_2, v2_6, a2_6);
        a2_7 = fma(ww2_2, v2_7, a2_7);
        a2_8 = fma(ww2_2, v2_8, a2_8);
        a2_9 = fma(ww2_2, v2_9, a2_9);
        a2_10 = fma(ww2_2, v2_10, a2_10);
        a2_11 = fma(ww2_2, v2_11, a2_11);
        a2_12 = fma(ww2_2, v2_12, a2_12);
        a2_13 = fma(ww2_2, v2_13, a2_13);
        a2_14 = fma(ww2_2, v2_14, a2_14);
        a2_15 = fma(ww2_2, v2_15, a2_15);
        let ww3_2 = vec4<f32>(w3_2);
        a3_0 = fma(ww3_2, v2_0, a3_0);
        a3_1 = fma(ww3_2, v2_1, a3_1);
        a3_2 = fma(ww3_2, v2_2, a3_2);
        a3_3 = fma(ww3_2, v2_3, a3_3);
        a3_4 = fma(ww3_2, v2_4, a3_4);
        a3_5 = fma(ww3_2, v2_5, a3_5);
        a3_6 = fma(ww3_2, v2_6, a3_6);
        a3_7 = fma(ww3_2, v2_7, a3_7);
        a3_8 = fma(ww3_2, v2_8, a3_8);
        a3_9 = fma(ww3_2, v2_9, a3_9);
        a3_10 = fma(ww3_2, v2_10, a3_10);
        a3_11 = fma(ww3_2, v2_11, a3_11);
        a3_12 = fma(ww3_2, v2_12, a3_12);
        a3_13 = fma(ww3_2, v2_13, a3_13);
        a3_14 = fma(ww3_2, v2_14, a3_14);
        a3_15 = fma(ww3_2, v2_15, a3_15);
        let v3_0 = subgroupBroadcast(vl0, 3u);
        let v3_1 = subgroupBroadcast(vl1, 3u);
        let v3_2 = subgroupBroadcast(vl2, 3u);
        let v3_3 = subgroupBroadcast(vl3, 3u);
        let v3_4 = subgroupBroadcast(vl4, 3u);
        let v3_5 = subgroupBroadcast(vl5, 3u);
        let v3_6 = subgroupBroadcast(vl6, 3u);
        let v3_7 = subgroupBroadcast(vl7, 3u);
        let v3_8 = subgroupBroadcast(vl8, 3u);
        let v3_9 = subgroupBroadcast(vl9, 3u);
        let v3_10 = subgroupBroadcast(vl10, 3u);
        let v3_11 = subgroupBroadcast(vl11, 3u);
        let v3_12 = subgroupBroadcast(vl12, 3u);
        let v3_13 = subgroupBroadcast(vl13, 3u);
        let v3_14 = subgroupBroadcast(vl14, 3u);
        let v3_15 = subgroupBroadcast(vl15, 3u);
        let ww0_3 = vec4<f32>(w0_3);
        a0_0 = fma(ww0_3, v3_0, a0_0);
        a0_1 = fma(ww0_3, v3_1, a0_1);
        a0_2 = fma(ww0_3, v3_2, a0_2);
        a0_3 = fma(ww0_3, v3_3, a0_3);
        a0_4 = fma(ww0_3, v3_4, a0_4);
        a0_5 = fma(ww0_3, v3_5, a0_5);
        a0_6 = fma(ww0_3, v3_6, a0_6);
        a0_7 = fma(ww0_3, v3_7, a0_7);
        a0_8 = fma(ww0_3, v3_8, a0_8);
        a0_9 = fma(ww0_3, v3_9, a0_9);
        a0_10 = fma(ww0_3, v3_10, a0_10);
        a0_11 = fma(ww0_3, v3_11, a0_11);
        a0_12 = fma(ww0_3, v3_12, a0_12);
        a0_13 = fma(ww0_3, v3_13, a0_13);
        a0_14 = fma(ww0_3, v3_14, a0_14);
        a0_15 = fma(ww0_3, v3_15, a0_15);
        let ww1_3 = vec4<f32>(w1_3);
        a1_0 = fma(ww1_3, v3_0, a1_0);
        a1_1 = fma(ww1_3, v3_1, a1_1);
        a1_2 = fma(ww1_3, v3_2, a1_2);
        a1_3 = fma(ww1_3, v3_3, a1_3);
        a1_4 = fma(ww1_3, v3_4, a1_4);
        a1_5 = fma(ww1_3, v3_5, a1_5);
        a1_6 = fma(ww1_3, v3_6, a1_6);
        a1_7 = fma(ww1_3, v3_7, a1_7);
        a1_8 = fma(ww1_3, v3_8, a1_8);
        a1_9 = fma(ww1_3, v3_9, a1_9);
        a1_10 = fma(ww1_3, v3_10, a1_10);
        a1_11 = fma(ww1_3, v3_11, a1_11);
        a1_12 = fma(ww1_3, v3_12, a1_12);
        a1_13 = fma(ww1_3, v3_13, a1_13);
        a1_14 = fma(ww1_3, v3_14, a1_14);
        a1_15 = fma(ww1_3, v3_15, a1_15);
        let ww2_3 = vec4<f32>(w2_3);
        a2_0 = fma(ww2_3, v3_0, a2_0);
        a2_1 = fma(ww2_3, v3_1, a2_1);
        a2_2 = fma(ww2_3, v3_2, a2_2);
        a2_3 = fma(ww2_3, v3_3, a2_3);
        a2_4 = fma(ww2_3, v3_4, a2_4);
        a2_5 = fma(ww2_3, v3_5, a2_5);
        a2_6 = fma(ww2_3, v3_6, a2_6);
        a2_7 = fma(ww2_3, v3_7, a2_7);
        a2_8 = fma(ww2_3, v3_8, a2_8);
        a2_9 = fma(ww2_3, v3_9, a2_9);
        a2_10 = fma(ww2_3, v3_10, a2_10);
        a2_11 = fma(ww2_3, v3_11, a2_11);
        a2_12 = fma(ww2_3, v3_12, a2_12);
        a2_13 = fma(ww2_3, v3_13, a2_13);
        a2_14 = fma(ww2_3, v3_14, a2_14);
        a2_15 = fma(ww2_3, v3_15, a2_15);
        let ww3_3 = vec4<f32>(w3_3);
        a3_0 = fma(ww3_3, v3_0, a3_0);
        a3_1 = fma(ww3_3, v3_1, a3_1);
        a3_2 = fma(ww3_3, v3_2, a3_2);
        a3_3 = fma(ww3_3, v3_3, a3_3);
        a3_4 = fma(ww3_3, v3_4, a3_4);
        a3_5 = fma(ww3_3, v3_5, a3_5);
        a3_6 = fma(ww3_3, v3_6, a3_6);
        a3_7 = fma(ww3_3, v3_7, a3_7);
        a3_8 = fma(ww3_3, v3_8, a3_8);
        a3_9 = fma(ww3_3, v3_9, a3_9);
        a3_10 = fma(ww3_3, v3_10, a3_10);
        a3_11 = fma(ww3_3, v3_11, a3_11);
        a3_12 = fma(ww3_3, v3_12, a3_12);
        a3_13 = fma(ww3_3, v3_13, a3_13);
        a3_14 = fma(ww3_3, v3_14, a3_14);
        a3_15 = fma(ww3_3, v3_15, a3_15);
        let v4_0 = subgroupBroadcast(vl0, 4u);
        let v4_1 = subgroupBroadcast(vl1, 4u);
        let v4_2 = subgroupBroadcast(vl2, 4u);
        let v4_3 = subgroupBroadcast(vl3, 4u);
        let v4_4 = subgroupBroadcast(vl4, 4u);
        let v4_5 = subgroupBroadcast(vl5, 4u);
        let v4_6 = subgroupBroadcast(vl6, 4u);
        let v4_7 = subgroupBroadcast(vl7, 4u);
        let v4_8 = subgroupBroadcast(vl8, 4u);
        let v4_9 = subgroupBroadcast(vl9, 4u);
        let v4_10 = subgroupBroadcast(vl10, 4u);
        let v4_11 = subgroupBroadcast(vl11, 4u);
        let v4_12 = subgroupBroadcast(vl12, 4u);
        let v4_13 = subgroupBroadcast(vl13, 4u);
        let v4_14 = subgroupBroadcast(vl14, 4u);
        let v4_15 = subgroupBroadcast(vl15, 4u);
        let ww0_4 = vec4<f32>(w0_4);
        a0_0 = fma(ww0_4, v4_0, a0_0);
        a0_1 = fma(ww0_4, v4_1, a0_1);
        a0_2 = fma(ww0_4, v4_2, a0_2);
        a0_3 = fma(ww0_4, v4_3, a0_3);
        a0_4 = fma(ww0_4, v4_4, a0_4);
        a0_5 = fma(ww0_4, v4_5, a0_5);
        a0_6 = fma(ww0_4, v4_6, a0_6);
        a0_7 = fma(ww0_4, v4_7, a0_7);
        a0_8 = fma(ww0_4, v4_8, a0_8);
        a0_9 = fma(ww0_4, v4_9, a0_9);
        a0_10 = fma(ww0_4, v4_10, a0_10);
        a0_11 = fma(ww0_4, v4_11, a0_11);
        a0_12 = fma(ww0_4, v4_12, a0_12);
        a0_13 = fma(ww0_4, v4_13, a0_13);
        a0_14 = fma(ww0_4, v4_14, a0_14);
        a0_15 = fma(ww0_4, v4_15, a0_15);
        let ww1_4 = vec4<f32>(w1_4);
        a1_0 = fma(ww1_4, v4_0, a1_0);
        a1_1 = fma(ww1_4, v4_1, a1_1);
        a1_2 = fma(ww1_4, v4_2, a1_2);
        a1_3 = fma(ww1_4, v4_3, a1_3);
        a1_4 = fma(ww1_4, v4_4, a1_4);
        a1_5 = fma(ww1_4, v4_5, a1_5);
        a1_6 = fma(ww1_4, v4_6, a1_6);
        a1_7 = fma(ww1_4, v4_7, a1_7);
        a1_8 = fma(ww1_4, v4_8, a1_8);
        a1_9 = fma(ww1_4, v4_9, a1_9);
        a1_10 = fma(ww1_4, v4_10, a1_10);
        a1_11 = fma(ww1_4, v4_11, a1_11);
        a1_12 = fma(ww1_4, v4_12, a1_12);
        a1_13 = fma(ww1_4, v4_13, a1_13);
        a1_14 = fma(ww1_4, v4_14, a1_14);
        a1_15 = fma(ww1_4, v4_15, a1_15);
        let ww2_4 = vec4<f32>(w2_4);
        a2_0 = fma(ww2_4, v4_0, a2_0);
        a2_1 = fma(ww2_4, v4_1, a2_1);
        a2_2 = fma(ww2_4, v4_2, a2_2);
        a2_3 = fma(ww2_4, v4_3, a2_3);
        a2_4 = fma(ww2_4, v4_4, a2_4);
        a2_5 = fma(ww2_4, v4_5, a2_5);
        a2_6 = fma(ww2_4, v4_6, a2_6);
        a2_7 = fma(ww2_4, v4_7, a2_7);
        a2_8 = fma(ww2_4, v4_8, a2_8);
        a2_9 = fma(ww2_4, v4_9, a2_9);
        a2_10 = fma(ww2_4, v4_10, a2_10);
        a2_11 = fma(ww2_4, v4_11, a2_11);
        a2_12 = fma(ww2_4, v4_12, a2_12);
        a2_13 = fma(ww2_4, v4_13, a2_13);
        a2_14 = fma(ww2_4, v4_14, a2_14);
        a2_15 = fma(ww2_4, v4_15, a2_15);
        let ww3_4 = vec4<f32>(w3_4);
        a3_0 = fma(ww3_4, v4_0, a3_0);
        a3_1 = fma(ww3_4, v4_1, a3_1);
        a3_2 = fma(ww3_4, v4_2, a3_2);
        a3_3 = fma(ww3_4, v4_3, a3_3);
        a3_4 = fma(ww3_4, v4_4, a3_4);
        a3_5 = fma(ww3_4, v4_5, a3_5);
        a3_6 = fma(ww3_4, v4_6, a3_6);
        a3_7 = fma(ww3_4, v4_7, a3_7);
        a3_8 = fma(ww3_4, v4_8, a3_8);
        a3_9 = fma(ww3_4, v4_9, a3_9);
        a3_10 = fma(ww3_4, v4_10, a3_10);
        a3_11 = fma(ww3_4, v4_11, a3_11);
        a3_12 = fma(ww3_4, v4_12, a3_12);
        a3_13 = fma(ww3_4, v4_13, a3_13);
        a3_14 = fma(ww3_4, v4_14, a3_14);
        a3_15 = fma(ww3_4, v4_15, a3_15);
        let v5_0 = subgroupBroadcast(vl0, 5u);
        let v5_1 = subgroupBroadcast(vl1, 5u);
        let v5_2 = subgroupBroadcast(vl2, 5u);
        let v5_3 = subgroupBroadcast(vl3, 5u);
        let v5_4 = subgroupBroadcast(vl4, 5u);
        let v5_5 = subgroupBroadcast(vl5, 5u);
        let v5_6 = subgroupBroadcast(vl6, 5u);
        let v5_7 = subgroupBroadcast(vl7, 5u);
        let v5_8 = subgroupBroadcast(vl8, 5u);
        let v5_9 = subgroupBroadcast(vl9, 5u);
        let v5_10 = subgroupBroadcast(vl10, 5u);
        let v5_11 = subgroupBroadcast(vl11, 5u);
        let v5_12 = subgroupBroadcast(vl12, 5u);
        let v5_13 = subgroupBroadcast(vl13, 5u);
        let v5_14 = subgroupBroadcast(vl14, 5u);
        let v5_15 = subgroupBroadcast(vl15, 5u);
        let ww0_5 = vec4<f32>(w0_5);
        a0_0 = fma(ww0_5, v5_0, a0_0);
        a0_1 = fma(ww0_5, v5_1, a0_1);
        a0_2 = fma(ww0_5, v5_2, a0_2);
        a0_3 = fma(ww0_5, v5_3, a0_3);
        a0_4 = fma(ww0_5, v5_4, a0_4);
        a0_5 = fma(ww0_5, v5_5, a0_5);
        a0_6 = fma(ww0_5, v5_6, a0_6);
        a0_7 = fma(ww0_5, v5_7, a0_7);
        a0_8 = fma(ww0_5, v5_8, a0_8);
        a0_9 = fma(ww0_5, v5_9, a0_9);
        a0_10 = fma(ww0_5, v5_10, a0_10);
        a0_11 = fma(ww0_5, v5_11, a0_11);
        a0_12 = fma(ww0_5, v5_12, a0_12);
        a0_13 = fma(ww0_5, v5_13, a0_13);
        a0_14 = fma(ww0_5, v5_14, a0_14);
        a0_15 = fma(ww0_5, v5_15, a0_15);
        let ww1_5 = vec4<f32>(w1_5);
        a1_0 = fma(ww1_5, v5_0, a1_0);
        a1_1 = fma(ww1_5, v5_1, a1_1);
        a1_2 = fma(ww1_5, v5_2, a1_2);
        a1_3 = fma(ww1_5, v5_3, a1_3);
        a1_4 = fma(ww1_5, v5_4, a1_4);
        a1_5 = fma(ww1_5, v5_5, a1_5);
        a1_6 = fma(ww1_5, v5_6, a1_6);
        a1_7 = fma(ww1_5, v5_7, a1_7);
        a1_8 = fma(ww1_5, v5_8, a1_8);
        a1_9 = fma(ww1_5, v5_9, a1_9);
        a1_10 = fma(ww1_5, v5_10, a1_10);
        a1_11 = fma(ww1_5, v5_11, a1_11);
        a1_12 = fma(ww1_5, v5_12, a1_12);
        a1_13 = fma(ww1_5, v5_13, a1_13);
        a1_14 = fma(ww1_5, v5_14, a1_14);
        a1_15 = fma(ww1_5, v5_15, a1_15);
        let ww2_5 = vec4<f32>(w2_5);
        a2_0 = fma(ww2_5, v5_0, a2_0);
        a2_1 = fma(ww2_5, v5_1, a2_1);
        a2_2 = fma(ww2_5, v5_2, a2_2);
        a2_3 = fma(ww2_5, v5_3, a2_3);
        a2_4 = fma(ww2_5, v5_4, a2_4);
        a2_5 = fma(ww2_5, v5_5, a2_5);
        a2_6 = fma(ww2_5, v5_6, a2_6);
        a2_7 = fma(ww2_5, v5_7, a2_7);
        a2_8 = fma(ww2_5, v5_8, a2_8);
        a2_9 = fma(ww2_5, v5_9, a2_9);
        a2_10 = fma(ww2_5, v5_10, a2_10);
        a2_11 = fma(ww2_5, v5_11, a2_11);
        a2_12 = fma(ww2_5, v5_12, a2_12);
        a2_13 = fma(ww2_5, v5_13, a2_13);
        a2_14 = fma(ww2_5, v5_14, a2_14);
        a2_15 = fma(ww2_5, v5_15, a2_15);
        let ww3_5 = vec4<f32>(w3_5);
        a3_0 = fma(ww3_5, v5_0, a3_0);
        a3_1 = fma(ww3_5, v5_1, a3_1);
        a3_2 = fma(ww3_5, v5_2, a3_2);
        a3_3 = fma(ww3_5, v5_3, a3_3);
        a3_4 = fma(ww3_5, v5_4, a3_4);
        a3_5 = fma(ww3_5, v5_5, a3_5);
        a3_6 = fma(ww3_5, v5_6, a3_6);
        a3_7 = fma(ww3_5, v5_7, a3_7);
        a3_8 = fma(ww3_5, v5_8, a3_8);
        a3_9 = fma(ww3_5, v5_9, a3_9);
        a3_10 = fma(ww3_5, v5_10, a3_10);
        a3_11 = fma(ww3_5, v5_11, a3_11);
        a3_12 = fma(ww3_5, v5_12, a3_12);
        a3_13 = fma(ww3_5, v5_13, a3_13);
        a3_14 = fma(ww3_5, v5_14, a3_14);
        a3_15 = fma(ww3_5, v5_15, a3_15);
        let v6_0 = subgroupBroadcast(vl0, 6u);
        let v6_1 = subgroupBroadcast(vl1, 6u);
        let v6_2 = subgroupBroadcast(vl2, 6u);
        let v6_3 = subgroupBroadcast(vl3, 6u);
        let v6_4 = subgroupBroadcast(vl4, 6u);
        let v6_5 = subgroupBroadcast(vl5, 6u);
        let v6_6 = subgroupBroadcast(vl6, 6u);
        let v6_7 = subgroupBroadcast(vl7, 6u);
        let v6_8 = subgroupBroadcast(vl8, 6u);
        let v6_9 = subgroupBroadcast(vl9, 6u);
        let v6_10 = subgroupBroadcast(vl10, 6u);
        let v6_11 = subgroupBroadcast(vl11, 6u);
        let v6_12 = subgroupBroadcast(vl12, 6u);
        let v6_13 = subgroupBroadcast(vl13, 6u);
        let v6_14 = subgroupBroadcast(vl14, 6u);
        let v6_15 = subgroupBroadcast(vl15, 6u);
        let ww0_6 = vec4<f32>(w0_6);
        a0_0 = fma(ww0_6, v6_0, a0_0);
        a0_1 = fma(ww0_6, v6_1, a0_1);
        a0_2 = fma(ww0_6, v6_2, a0_2);
        a0_3 = fma(ww0_6, v6_3, a0_3);
        a0_4 = fma(ww0_6, v6_4, a0_4);
        a0_5 = fma(ww0_6, v6_5, a0_5);
        a0_6 = fma(ww0_6, v6_6, a0_6);
        a0_7 = fma(ww0_6, v6_7, a0_7);
        a0_8 = fma(ww0_6, v6_8, a0_8);
        a0_9 = fma(ww0_6, v6_9, a0_9);
        a0_10 = fma(ww0_6, v6_10, a0_10);
        a0_11 = fma(ww0_6, v6_11, a0_11);
        a0_12 = fma(ww0_6, v6_12, a0_12);
        a0_13 = fma(ww0_6, v6_13, a0_13);
        a0_14 = fma(ww0_6, v6_14, a0_14);
        a0_15 = fma(ww0_6, v6_15, a0_15);
        let ww1_6 = vec4<f32>(w1_6);
        a1_0 = fma(ww1_6, v6_0, a1_0);
        a1_1 = fma(ww1_6, v6_1, a1_1);
        a1_2 = fma(ww1_6, v6_2, a1_2);
        a1_3 = fma(ww1_6, v6_3, a1_3);
        a1_4 = fma(ww1_6, v6_4, a1_4);
        a1_5 = fma(ww1_6, v6_5, a1_5);
        a1_6 = fma(ww1_6, v6_6, a1_6);
        a1_7 = fma(ww1_6, v6_7, a1_7);
        a1_8 = fma(ww1_6, v6_8, a1_8);
        a1_9 = fma(ww1_6, v6_9, a1_9);
        a1_10 = fma(ww1_6, v6_10, a1_10);
        a1_11 = fma(ww1_6, v6_11, a1_11);
        a1_12 = fma(ww1_6, v6_12, a1_12);
        a1_13 = fma(ww1_6, v6_13, a1_13);
        a1_14 = fma(ww1_6, v6_14, a1_14);
        a1_15 = fma(ww1_6, v6_15, a1_15);
        let ww2_6 = vec4<f32>(w2_6);
        a2_0 = fma(ww2_6, v6_0, a2_0);
        a2_1 = fma(ww2_6, v6_1, a2_1);
        a2_2 = fma(ww2_6, v6_2, a2_2);
        a2_3 = fma(ww2_6, v6_3, a2_3);
        a2_4 = fma(ww2_6, v6_4, a2_4);
        a2_5 = fma(ww2_6, v6_5, a2_5);
        a2_6 = fma(ww2_6, v6_6, a2_6);
        a2_7 = fma(ww2_6, v6_7, a2_7);
        a2_8 = fma(ww2_6, v6_8, a2_8);
        a2_9 = fma(ww2_6, v6_9, a2_9);
        a2_10 = fma(ww2_6, v6_10, a2_10);
        a2_11 = fma(ww2_6, v6_11, a2_11);
        a2_12 = fma(ww2_6, v6_12, a2_12);
        a2_13 = fma(ww2_6, v6_13, a2_13);
        a2_14 = fma(ww2_6, v6_14, a2_14);
        a2_15 = fma(ww2_6, v6_15, a2_15);
        let ww3_6 = vec4<f32>(w3_6);
        a3_0 = fma(ww3_6, v6_0, a3_0);
        a3_1 = fma(ww3_6, v6_1, a3_1);
        a3_2 = fma(ww3_6, v6_2, a3_2);
        a3_3 = fma(ww3_6, v6_3, a3_3);
        a3_4 = fma(ww3_6, v6_4, a3_4);
        a3_5 = fma(ww3_6, v6_5, a3_5);
        a3_6 = fma(ww3_6, v6_6, a3_6);
        a3_7 = fma(ww3_6, v6_7, a3_7);
        a3_8 = fma(ww3_6, v6_8, a3_8);
        a3_9 = fma(ww3_6, v6_9, a3_9);
        a3_10 = fma(ww3_6, v6_10, a3_10);
        a3_11 = fma(ww3_6, v6_11, a3_11);
        a3_12 = fma(ww3_6, v6_12, a3_12);
        a3_13 = fma(ww3_6, v6_13, a3_13);
        a3_14 = fma(ww3_6, v6_14, a3_14);
        a3_15 = fma(ww3_6, v6_15, a3_15);
        let v7_0 = subgroupBroadcast(vl0, 7u);
        let v7_1 = subgroupBroadcast(vl1, 7u);
        let v7_2 = subgroupBroadcast(vl2, 7u);
        let v7_3 = subgroupBroadcast(vl3, 7u);
        let v7_4 = subgroupBroadcast(vl4, 7u);
        let v7_5 = subgroupBroadcast(vl5, 7u);
        let v7_6 = subgroupBroadcast(vl6, 7u);
        let v7_7 = subgroupBroadcast(vl7, 7u);
        let v7_8 = subgroupBroadcast(vl8, 7u);
        let v7_9 = subgroupBroadcast(vl9, 7u);
        let v7_10 = subgroupBroadcast(vl10, 7u);
        let v7_11 = subgroupBroadcast(vl11, 7u);
        let v7_12 = subgroupBroadcast(vl12, 7u);
        let v7_13 = subgroupBroadcast(vl13, 7u);
        let v7_14 = subgroupBroadcast(vl14, 7u);
        let v7_15 = subgroupBroadcast(vl15, 7u);
        let ww0_7 = vec4<f32>(w0_7);
        a0_0 = fma(ww0_7, v7_0, a0_0);
        a0_1 = fma(ww0_7, v7_1, a0_1);
        a0_2 = fma(ww0_7, v7_2, a0_2);
        a0_3 = fma(ww0_7, v7_3, a0_3);
        a0_4 = fma(ww0_7, v7_4, a0_4);
        a0_5 = fma(ww0_7, v7_5, a0_5);
        a0_6 = fma(ww0_7, v7_6, a0_6);
        a0_7 = fma(ww0_7, v7_7, a0_7);
        a0_8 = fma(ww0_7, v7_8, a0_8);
        a0_9 = fma(ww0_7, v7_9, a0_9);
        a0_10 = fma(ww0_7, v7_10, a0_10);
        a0_11 = fma(ww0_7, v7_11, a0_11);
        a0_12 = fma(ww0_7, v7_12, a0_12);
        a0_13 = fma(ww0_7, v7_13, a0_13);
        a0_14 = fma(ww0_7, v7_14, a0_14);
        a0_15 = fma(ww0_7, v7_15, a0_15);
        let ww1_7 = vec4<f32>(w1_7);
        a1_0 = fma(ww1_7, v7_0, a1_0);
        a1_1 = fma(ww1_7, v7_1, a1_1);
        a1_2 = fma(ww1_7, v7_2, a1_2);
        a1_3 = fma(ww1_7, v7_3, a1_3);
        a1_4 = fma(ww1_7, v7_4, a1_4);
        a1_5 = fma(ww1_7, v7_5, a1_5);
        a1_6 = fma(ww1_7, v7_6, a1_6);
        a1_7 = fma(ww1_7, v7_7, a1_7);
        a1_8 = fma(ww1_7, v7_8, a1_8);
        a1_9 = fma(ww1_7, v7_9, a1_9);
        a1_10 = fma(ww1_7, v7_10, a1_10);
        a1_11 = fma(ww1_7, v7_11, a1_11);
        a1_12 = fma(ww1_7, v7_12, a1_12);
        a1_13 = fma(ww1_7, v7_13, a1_13);
        a1_14 = fma(ww1_7, v7_14, a1_14);
        a1_15 = fma(ww1_7, v7_15, a1_15);
        let ww2_7 = vec4<f32>(w2_7);
        a2_0 = fma(ww2_7, v7_0, a2_0);
        a2_1 = fma(ww2_7, v7_1, a2_1);
        a2_2 = fma(ww2_7, v7_2, a2_2);
        a2_3 = fma(ww2_7, v7_3, a2_3);
        a2_4 = fma(ww2_7, v7_4, a2_4);
        a2_5 = fma(ww2_7, v7_5, a2_5);
        a2_6 = fma(ww2_7, v7_6, a2_6);
        a2_7 = fma(ww2_7, v7_7, a2_7);
        a2_8 = fma(ww2_7, v7_8, a2_8);
        a2_9 = fma(ww2_7, v7_9, a2_9);
        a2_10 = fma(ww2_7, v7_10, a2_10);
        a2_11 = fma(ww2_7, v7_11, a2_11);
        a2_12 = fma(ww2_7, v7_12, a2_12);
        a2_13 = fma(ww2_7, v7_13, a2_13);
        a2_14 = fma(ww2_7, v7_14, a2_14);
        a2_15 = fma(ww2_7, v7_15, a2_15);
        let ww3_7 = vec4<f32>(w3_7);
        a3_0 = fma(ww3_7, v7_0, a3_0);
        a3_1 = fma(ww3_7, v7_1, a3_1);
        a3_2 = fma(ww3_7, v7_2, a3_2);
        a3_3 = fma(ww3_7, v7_3, a3_3);
        a3_4 = fma(ww3_7, v7_4, a3_4);
        a3_5 = fma(ww3_7, v7_5, a3_5);
        a3_6 = fma(ww3_7, v7_6, a3_6);
        a3_7 = fma(ww3_7, v7_7, a3_7);
        a3_8 = fma(ww3_7, v7_8, a3_8);
        a3_9 = fma(ww3_7, v7_9, a3_9);
        a3_10 = fma(ww3_7, v7_10, a3_10);
        a3_11 = fma(ww3_7, v7_11, a3_11);
        a3_12 = fma(ww3_7, v7_12, a3_12);
        a3_13 = fma(ww3_7, v7_13, a3_13);
        a3_14 = fma(ww3_7, v7_14, a3_14);
        a3_15 = fma(ww3_7, v7_15, a3_15);
    }
    if (lq0 < p.l) {
        let inv = 1.0 / sum0;
        o4[qb0 + 0u] = a0_0 * inv;
        o4[qb0 + 1u] = a0_1 * inv;
        o4[qb0 + 2u] = a0_2 * inv;
        o4[qb0 + 3u] = a0_3 * inv;
        o4[qb0 + 4u] = a0_4 * inv;
        o4[qb0 + 5u] = a0_5 * inv;
        o4[qb0 + 6u] = a0_6 * inv;
        o4[qb0 + 7u] = a0_7 * inv;
        o4[qb0 + 8u] = a0_8 * inv;
        o4[qb0 + 9u] = a0_9 * inv;
        o4[qb0 + 10u] = a0_10 * inv;
        o4[qb0 + 11u] = a0_11 * inv;
        o4[qb0 + 12u] = a0_12 * inv;
        o4[qb0 + 13u] = a0_13 * inv;
        o4[qb0 + 14u] = a0_14 * inv;
        o4[qb0 + 15u] = a0_15 * inv;
    }
    if (lq1 < p.l) {
        let inv = 1.0 / sum1;
        o4[qb1 + 0u] = a1_0 * inv;
        o4[qb1 + 1u] = a1_1 * inv;
        o4[qb1 + 2u] = a1_2 * inv;
        o4[qb1 + 3u] = a1_3 * inv;
        o4[qb1 + 4u] = a1_4 * inv;
        o4[qb1 + 5u] = a1_5 * inv;
        o4[qb1 + 6u] = a1_6 * inv;
        o4[qb1 + 7u] = a1_7 * inv;
        o4[qb1 + 8u] = a1_8 * inv;
        o4[qb1 + 9u] = a1_9 * inv;
        o4[qb1 + 10u] = a1_10 * inv;
        o4[qb1 + 11u] = a1_11 * inv;
        o4[qb1 + 12u] = a1_12 * inv;
        o4[qb1 + 13u] = a1_13 * inv;
        o4[qb1 + 14u] = a1_14 * inv;
        o4[qb1 + 15u] = a1_15 * inv;
    }
    if (lq2 < p.l) {
        let inv = 1.0 / sum2;
        o4[qb2 + 0u] = a2_0 * inv;
        o4[qb2 + 1u] = a2_1 * inv;
        o4[qb2 + 2u] = a2_2 * inv;
        o4[qb2 + 3u] = a2_3 * inv;
        o4[qb2 + 4u] = a2_4 * inv;
        o4[qb2 + 5u] = a2_5 * inv;
        o4[qb2 + 6u] = a2_6 * inv;
        o4[qb2 + 7u] = a2_7 * inv;
        o4[qb2 + 8u] = a2_8 * inv;
        o4[qb2 + 9u] = a2_9 * inv;
        o4[qb2 + 10u] = a2_10 * inv;
        o4[qb2 + 11u] = a2_11 * inv;
        o4[qb2 + 12u] = a2_12 * inv;
        o4[qb2 + 13u] = a2_13 * inv;
        o4[qb2 + 14u] = a2_14 * inv;
        o4[qb2 + 15u] = a2_15 * inv;
    }
    if (lq3 < p.l) {
        let inv = 1.0 / sum3;
        o4[qb3 + 0u] = a3_0 * inv;
        o4[qb3 + 1u] = a3_1 * inv;
        o4[qb3 + 2u] = a3_2 * inv;
        o4[qb3 + 3u] = a3_3 * inv;
        o4[qb3 + 4u] = a3_4 * inv;
        o4[qb3 + 5u] = a3_5 * inv;
        o4[qb3 + 6u] = a3_6 * inv;
        o4[qb3 + 7u] = a3_7 * inv;
        o4[qb3 + 8u] = a3_8 * inv;
        o4[qb3 + 9u] = a3_9 * inv;
        o4[qb3 + 10u] = a3_10 * inv;
        o4[qb3 + 11u] = a3_11 * inv;
        o4[qb3 + 12u] = a3_12 * inv;
        o4[qb3 + 13u] = a3_13 * inv;
        o4[qb3 + 14u] = a3_14 * inv;
        o4[qb3 + 15u] = a3_15 * inv;
    }
}

@compute @workgroup_size(8)
fn row_stats_sg_16(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let lane = lid.x;
    let r0 = wid.x * 32u;
    let lq0 = r0 + 0u + lane;
    let lc0 = min(lq0, p.l - 1u);
    let qb0 = (bh * p.l + lc0) * 16u;
    let qq0_0 = q4[qb0 + 0u] * p.scale;
    let qq0_1 = q4[qb0 + 1u] * p.scale;
    let qq0_2 = q4[qb0 + 2u] * p.scale;
    let qq0_3 = q4[qb0 + 3u] * p.scale;
    let qq0_4 = q4[qb0 + 4u] * p.scale;
    let qq0_5 = q4[qb0 + 5u] * p.scale;
    let qq0_6 = q4[qb0 + 6u] * p.scale;
    let qq0_7 = q4[qb0 + 7u] * p.scale;
    let qq0_8 = q4[qb0 + 8u] * p.scale;
    let qq0_9 = q4[qb0 + 9u] * p.scale;
    let qq0_10 = q4[qb0 + 10u] * p.scale;
    let qq0_11 = q4[qb0 + 11u] * p.scale;
    let qq0_12 = q4[qb0 + 12u] * p.scale;
    let qq0_13 = q4[qb0 + 13u] * p.scale;
    let qq0_14 = q4[qb0 + 14u] * p.scale;
    let qq0_15 = q4[qb0 + 15u] * p.scale;
    var m0 = NEG_INF;
    var sum0 = 0.0;
    let lq1 = r0 + 8u + lane;
    let lc1 = min(lq1, p.l - 1u);
    let qb1 = (bh * p.l + lc1) * 16u;
    let qq1_0 = q4[qb1 + 0u] * p.scale;
    let qq1_1 = q4[qb1 + 1u] * p.scale;
    let qq1_2 = q4[qb1 + 2u] * p.scale;
    let qq1_3 = q4[qb1 + 3u] * p.scale;
    let qq1_4 = q4[qb1 + 4u] * p.scale;
    let qq1_5 = q4[qb1 + 5u] * p.scale;
    let qq1_6 = q4[qb1 + 6u] * p.scale;
    let qq1_7 = q4[qb1 + 7u] * p.scale;
    let qq1_8 = q4[qb1 + 8u] * p.scale;
    let qq1_9 = q4[qb1 + 9u] * p.scale;
    let qq1_10 = q4[qb1 + 10u] * p.scale;
    let qq1_11 = q4[qb1 + 11u] * p.scale;
    let qq1_12 = q4[qb1 + 12u] * p.scale;
    let qq1_13 = q4[qb1 + 13u] * p.scale;
    let qq1_14 = q4[qb1 + 14u] * p.scale;
    let qq1_15 = q4[qb1 + 15u] * p.scale;
    var m1 = NEG_INF;
    var sum1 = 0.0;
    let lq2 = r0 + 16u + lane;
    let lc2 = min(lq2, p.l - 1u);
    let qb2 = (bh * p.l + lc2) * 16u;
    let qq2_0 = q4[qb2 + 0u] * p.scale;
    let qq2_1 = q4[qb2 + 1u] * p.scale;
    let qq2_2 = q4[qb2 + 2u] * p.scale;
    let qq2_3 = q4[qb2 + 3u] * p.scale;
    let qq2_4 = q4[qb2 + 4u] * p.scale;
    let qq2_5 = q4[qb2 + 5u] * p.scale;
    let qq2_6 = q4[qb2 + 6u] * p.scale;
    let qq2_7 = q4[qb2 + 7u] * p.scale;
    let qq2_8 = q4[qb2 + 8u] * p.scale;
    let qq2_9 = q4[qb2 + 9u] * p.scale;
    let qq2_10 = q4[qb2 + 10u] * p.scale;
    let qq2_11 = q4[qb2 + 11u] * p.scale;
    let qq2_12 = q4[qb2 + 12u] * p.scale;
    let qq2_13 = q4[qb2 + 13u] * p.scale;
    let qq2_14 = q4[qb2 + 14u] * p.scale;
    let qq2_15 = q4[qb2 + 15u] * p.scale;
    var m2 = NEG_INF;
    var sum2 = 0.0;
    let lq3 = r0 + 24u + lane;
    let lc3 = min(lq3, p.l - 1u);
    let qb3 = (bh * p.l + lc3) * 16u;
    let qq3_0 = q4[qb3 + 0u] * p.scale;
    let qq3_1 = q4[qb3 + 1u] * p.scale;
    let qq3_2 = q4[qb3 + 2u] * p.scale;
    let qq3_3 = q4[qb3 + 3u] * p.scale;
    let qq3_4 = q4[qb3 + 4u] * p.scale;
    let qq3_5 = q4[qb3 + 5u] * p.scale;
    let qq3_6 = q4[qb3 + 6u] * p.scale;
    let qq3_7 = q4[qb3 + 7u] * p.scale;
    let qq3_8 = q4[qb3 + 8u] * p.scale;
    let qq3_9 = q4[qb3 + 9u] * p.scale;
    let qq3_10 = q4[qb3 + 10u] * p.scale;
    let qq3_11 = q4[qb3 + 11u] * p.scale;
    let qq3_12 = q4[qb3 + 12u] * p.scale;
    let qq3_13 = q4[qb3 + 13u] * p.scale;
    let qq3_14 = q4[qb3 + 14u] * p.scale;
    let qq3_15 = q4[qb3 + 15u] * p.scale;
    var m3 = NEG_INF;
    var sum3 = 0.0;
    var s0_0 = 0.0; var s0_1 = 0.0; var s0_2 = 0.0; var s0_3 = 0.0; var s0_4 = 0.0; var s0_5 = 0.0; var s0_6 = 0.0; var s0_7 = 0.0; var s1_0 = 0.0; var s1_1 = 0.0; var s1_2 = 0.0; var s1_3 = 0.0; var s1_4 = 0.0; var s1_5 = 0.0; var s1_6 = 0.0; var s1_7 = 0.0; var s2_0 = 0.0; var s2_1 = 0.0; var s2_2 = 0.0; var s2_3 = 0.0; var s2_4 = 0.0; var s2_5 = 0.0; var s2_6 = 0.0; var s2_7 = 0.0; var s3_0 = 0.0; var s3_1 = 0.0; var s3_2 = 0.0; var s3_3 = 0.0; var s3_4 = 0.0; var s3_5 = 0.0; var s3_6 = 0.0; var s3_7 = 0.0;
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, r0 + 32u); }
    for (var s0 = 0u; s0 < send; s0 += 8u) {
        let kb = (bh * p.s + min(s0 + lane, p.s - 1u)) * 16u;
        let kl0 = k4[kb + 0u];
        let kl1 = k4[kb + 1u];
        let kl2 = k4[kb + 2u];
        let kl3 = k4[kb + 3u];
        let kl4 = k4[kb + 4u];
        let kl5 = k4[kb + 5u];
        let kl6 = k4[kb + 6u];
        let kl7 = k4[kb + 7u];
        let kl8 = k4[kb + 8u];
        let kl9 = k4[kb + 9u];
        let kl10 = k4[kb + 10u];
        let kl11 = k4[kb + 11u];
        let kl12 = k4[kb + 12u];
        let kl13 = k4[kb + 13u];
        let kl14 = k4[kb + 14u];
        let kl15 = k4[kb + 15u];
        let k0_0 = subgroupBroadcast(kl0, 0u);
        let k0_1 = subgroupBroadcast(kl1, 0u);
        let k0_2 = subgroupBroadcast(kl2, 0u);
        let k0_3 = subgroupBroadcast(kl3, 0u);
        let k0_4 = subgroupBroadcast(kl4, 0u);
        let k0_5 = subgroupBroadcast(kl5, 0u);
        let k0_6 = subgroupBroadcast(kl6, 0u);
        let k0_7 = subgroupBroadcast(kl7, 0u);
        let k0_8 = subgroupBroadcast(kl8, 0u);
        let k0_9 = subgroupBroadcast(kl9, 0u);
        let k0_10 = subgroupBroadcast(kl10, 0u);
        let k0_11 = subgroupBroadcast(kl11, 0u);
        let k0_12 = subgroupBroadcast(kl12, 0u);
        let k0_13 = subgroupBroadcast(kl13, 0u);
        let k0_14 = subgroupBroadcast(kl14, 0u);
        let k0_15 = subgroupBroadcast(kl15, 0u);
        {
            var dv = qq0_0 * k0_0;
            dv = fma(qq0_1, k0_1, dv);
            dv = fma(qq0_2, k0_2, dv);
            dv = fma(qq0_3, k0_3, dv);
            dv = fma(qq0_4, k0_4, dv);
            dv = fma(qq0_5, k0_5, dv);
            dv = fma(qq0_6, k0_6, dv);
            dv = fma(qq0_7, k0_7, dv);
            dv = fma(qq0_8, k0_8, dv);
            dv = fma(qq0_9, k0_9, dv);
            dv = fma(qq0_10, k0_10, dv);
            dv = fma(qq0_11, k0_11, dv);
            dv = fma(qq0_12, k0_12, dv);
            dv = fma(qq0_13, k0_13, dv);
            dv = fma(qq0_14, k0_14, dv);
            dv = fma(qq0_15, k0_15, dv);
            s0_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc0)) { s0_0 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k0_0;
            dv = fma(qq1_1, k0_1, dv);
            dv = fma(qq1_2, k0_2, dv);
            dv = fma(qq1_3, k0_3, dv);
            dv = fma(qq1_4, k0_4, dv);
            dv = fma(qq1_5, k0_5, dv);
            dv = fma(qq1_6, k0_6, dv);
            dv = fma(qq1_7, k0_7, dv);
            dv = fma(qq1_8, k0_8, dv);
            dv = fma(qq1_9, k0_9, dv);
            dv = fma(qq1_10, k0_10, dv);
            dv = fma(qq1_11, k0_11, dv);
            dv = fma(qq1_12, k0_12, dv);
            dv = fma(qq1_13, k0_13, dv);
            dv = fma(qq1_14, k0_14, dv);
            dv = fma(qq1_15, k0_15, dv);
            s1_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc1)) { s1_0 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k0_0;
            dv = fma(qq2_1, k0_1, dv);
            dv = fma(qq2_2, k0_2, dv);
            dv = fma(qq2_3, k0_3, dv);
            dv = fma(qq2_4, k0_4, dv);
            dv = fma(qq2_5, k0_5, dv);
            dv = fma(qq2_6, k0_6, dv);
            dv = fma(qq2_7, k0_7, dv);
            dv = fma(qq2_8, k0_8, dv);
            dv = fma(qq2_9, k0_9, dv);
            dv = fma(qq2_10, k0_10, dv);
            dv = fma(qq2_11, k0_11, dv);
            dv = fma(qq2_12, k0_12, dv);
            dv = fma(qq2_13, k0_13, dv);
            dv = fma(qq2_14, k0_14, dv);
            dv = fma(qq2_15, k0_15, dv);
            s2_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc2)) { s2_0 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k0_0;
            dv = fma(qq3_1, k0_1, dv);
            dv = fma(qq3_2, k0_2, dv);
            dv = fma(qq3_3, k0_3, dv);
            dv = fma(qq3_4, k0_4, dv);
            dv = fma(qq3_5, k0_5, dv);
            dv = fma(qq3_6, k0_6, dv);
            dv = fma(qq3_7, k0_7, dv);
            dv = fma(qq3_8, k0_8, dv);
            dv = fma(qq3_9, k0_9, dv);
            dv = fma(qq3_10, k0_10, dv);
            dv = fma(qq3_11, k0_11, dv);
            dv = fma(qq3_12, k0_12, dv);
            dv = fma(qq3_13, k0_13, dv);
            dv = fma(qq3_14, k0_14, dv);
            dv = fma(qq3_15, k0_15, dv);
            s3_0 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc3)) { s3_0 = NEG_INF; }
        }
        let k1_0 = subgroupBroadcast(kl0, 1u);
        let k1_1 = subgroupBroadcast(kl1, 1u);
        let k1_2 = subgroupBroadcast(kl2, 1u);
        let k1_3 = subgroupBroadcast(kl3, 1u);
        let k1_4 = subgroupBroadcast(kl4, 1u);
        let k1_5 = subgroupBroadcast(kl5, 1u);
        let k1_6 = subgroupBroadcast(kl6, 1u);
        let k1_7 = subgroupBroadcast(kl7, 1u);
        let k1_8 = subgroupBroadcast(kl8, 1u);
        let k1_9 = subgroupBroadcast(kl9, 1u);
        let k1_10 = subgroupBroadcast(kl10, 1u);
        let k1_11 = subgroupBroadcast(kl11, 1u);
        let k1_12 = subgroupBroadcast(kl12, 1u);
        let k1_13 = subgroupBroadcast(kl13, 1u);
        let k1_14 = subgroupBroadcast(kl14, 1u);
        let k1_15 = subgroupBroadcast(kl15, 1u);
        {
            var dv = qq0_0 * k1_0;
            dv = fma(qq0_1, k1_1, dv);
            dv = fma(qq0_2, k1_2, dv);
            dv = fma(qq0_3, k1_3, dv);
            dv = fma(qq0_4, k1_4, dv);
            dv = fma(qq0_5, k1_5, dv);
            dv = fma(qq0_6, k1_6, dv);
            dv = fma(qq0_7, k1_7, dv);
            dv = fma(qq0_8, k1_8, dv);
            dv = fma(qq0_9, k1_9, dv);
            dv = fma(qq0_10, k1_10, dv);
            dv = fma(qq0_11, k1_11, dv);
            dv = fma(qq0_12, k1_12, dv);
            dv = fma(qq0_13, k1_13, dv);
            dv = fma(qq0_14, k1_14, dv);
            dv = fma(qq0_15, k1_15, dv);
            s0_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc0)) { s0_1 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k1_0;
            dv = fma(qq1_1, k1_1, dv);
            dv = fma(qq1_2, k1_2, dv);
            dv = fma(qq1_3, k1_3, dv);
            dv = fma(qq1_4, k1_4, dv);
            dv = fma(qq1_5, k1_5, dv);
            dv = fma(qq1_6, k1_6, dv);
            dv = fma(qq1_7, k1_7, dv);
            dv = fma(qq1_8, k1_8, dv);
            dv = fma(qq1_9, k1_9, dv);
            dv = fma(qq1_10, k1_10, dv);
            dv = fma(qq1_11, k1_11, dv);
            dv = fma(qq1_12, k1_12, dv);
            dv = fma(qq1_13, k1_13, dv);
            dv = fma(qq1_14, k1_14, dv);
            dv = fma(qq1_15, k1_15, dv);
            s1_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc1)) { s1_1 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k1_0;
            dv = fma(qq2_1, k1_1, dv);
            dv = fma(qq2_2, k1_2, dv);
            dv = fma(qq2_3, k1_3, dv);
            dv = fma(qq2_4, k1_4, dv);
            dv = fma(qq2_5, k1_5, dv);
            dv = fma(qq2_6, k1_6, dv);
            dv = fma(qq2_7, k1_7, dv);
            dv = fma(qq2_8, k1_8, dv);
            dv = fma(qq2_9, k1_9, dv);
            dv = fma(qq2_10, k1_10, dv);
            dv = fma(qq2_11, k1_11, dv);
            dv = fma(qq2_12, k1_12, dv);
            dv = fma(qq2_13, k1_13, dv);
            dv = fma(qq2_14, k1_14, dv);
            dv = fma(qq2_15, k1_15, dv);
            s2_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc2)) { s2_1 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k1_0;
            dv = fma(qq3_1, k1_1, dv);
            dv = fma(qq3_2, k1_2, dv);
            dv = fma(qq3_3, k1_3, dv);
            dv = fma(qq3_4, k1_4, dv);
            dv = fma(qq3_5, k1_5, dv);
            dv = fma(qq3_6, k1_6, dv);
            dv = fma(qq3_7, k1_7, dv);
            dv = fma(qq3_8, k1_8, dv);
            dv = fma(qq3_9, k1_9, dv);
            dv = fma(qq3_10, k1_10, dv);
            dv = fma(qq3_11, k1_11, dv);
            dv = fma(qq3_12, k1_12, dv);
            dv = fma(qq3_13, k1_13, dv);
            dv = fma(qq3_14, k1_14, dv);
            dv = fma(qq3_15, k1_15, dv);
            s3_1 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc3)) { s3_1 = NEG_INF; }
        }
        let k2_0 = subgroupBroadcast(kl0, 2u);
        let k2_1 = subgroupBroadcast(kl1, 2u);
        let k2_2 = subgroupBroadcast(kl2, 2u);
        let k2_3 = subgroupBroadcast(kl3, 2u);
        let k2_4 = subgroupBroadcast(kl4, 2u);
        let k2_5 = subgroupBroadcast(kl5, 2u);
        let k2_6 = subgroupBroadcast(kl6, 2u);
        let k2_7 = subgroupBroadcast(kl7, 2u);
        let k2_8 = subgroupBroadcast(kl8, 2u);
        let k2_9 = subgroupBroadcast(kl9, 2u);
        let k2_10 = subgroupBroadcast(kl10, 2u);
        let k2_11 = subgroupBroadcast(kl11, 2u);
        let k2_12 = subgroupBroadcast(kl12, 2u);
        let k2_13 = subgroupBroadcast(kl13, 2u);
        let k2_14 = subgroupBroadcast(kl14, 2u);
        let k2_15 = subgroupBroadcast(kl15, 2u);
        {
            var dv = qq0_0 * k2_0;
            dv = fma(qq0_1, k2_1, dv);
            dv = fma(qq0_2, k2_2, dv);
            dv = fma(qq0_3, k2_3, dv);
            dv = fma(qq0_4, k2_4, dv);
            dv = fma(qq0_5, k2_5, dv);
            dv = fma(qq0_6, k2_6, dv);
            dv = fma(qq0_7, k2_7, dv);
            dv = fma(qq0_8, k2_8, dv);
            dv = fma(qq0_9, k2_9, dv);
            dv = fma(qq0_10, k2_10, dv);
            dv = fma(qq0_11, k2_11, dv);
            dv = fma(qq0_12, k2_12, dv);
            dv = fma(qq0_13, k2_13, dv);
            dv = fma(qq0_14, k2_14, dv);
            dv = fma(qq0_15, k2_15, dv);
            s0_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc0)) { s0_2 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k2_0;
            dv = fma(qq1_1, k2_1, dv);
            dv = fma(qq1_2, k2_2, dv);
            dv = fma(qq1_3, k2_3, dv);
            dv = fma(qq1_4, k2_4, dv);
            dv = fma(qq1_5, k2_5, dv);
            dv = fma(qq1_6, k2_6, dv);
            dv = fma(qq1_7, k2_7, dv);
            dv = fma(qq1_8, k2_8, dv);
            dv = fma(qq1_9, k2_9, dv);
            dv = fma(qq1_10, k2_10, dv);
            dv = fma(qq1_11, k2_11, dv);
            dv = fma(qq1_12, k2_12, dv);
            dv = fma(qq1_13, k2_13, dv);
            dv = fma(qq1_14, k2_14, dv);
            dv = fma(qq1_15, k2_15, dv);
            s1_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc1)) { s1_2 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k2_0;
            dv = fma(qq2_1, k2_1, dv);
            dv = fma(qq2_2, k2_2, dv);
            dv = fma(qq2_3, k2_3, dv);
            dv = fma(qq2_4, k2_4, dv);
            dv = fma(qq2_5, k2_5, dv);
            dv = fma(qq2_6, k2_6, dv);
            dv = fma(qq2_7, k2_7, dv);
            dv = fma(qq2_8, k2_8, dv);
            dv = fma(qq2_9, k2_9, dv);
            dv = fma(qq2_10, k2_10, dv);
            dv = fma(qq2_11, k2_11, dv);
            dv = fma(qq2_12, k2_12, dv);
            dv = fma(qq2_13, k2_13, dv);
            dv = fma(qq2_14, k2_14, dv);
            dv = fma(qq2_15, k2_15, dv);
            s2_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc2)) { s2_2 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k2_0;
            dv = fma(qq3_1, k2_1, dv);
            dv = fma(qq3_2, k2_2, dv);
            dv = fma(qq3_3, k2_3, dv);
            dv = fma(qq3_4, k2_4, dv);
            dv = fma(qq3_5, k2_5, dv);
            dv = fma(qq3_6, k2_6, dv);
            dv = fma(qq3_7, k2_7, dv);
            dv = fma(qq3_8, k2_8, dv);
            dv = fma(qq3_9, k2_9, dv);
            dv = fma(qq3_10, k2_10, dv);
            dv = fma(qq3_11, k2_11, dv);
            dv = fma(qq3_12, k2_12, dv);
            dv = fma(qq3_13, k2_13, dv);
            dv = fma(qq3_14, k2_14, dv);
            dv = fma(qq3_15, k2_15, dv);
            s3_2 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc3)) { s3_2 = NEG_INF; }
        }
        let k3_0 = subgroupBroadcast(kl0, 3u);
        let k3_1 = subgroupBroadcast(kl1, 3u);
        let k3_2 = subgroupBroadcast(kl2, 3u);
        let k3_3 = subgroupBroadcast(kl3, 3u);
        let k3_4 = subgroupBroadcast(kl4, 3u);
        let k3_5 = subgroupBroadcast(kl5, 3u);
        let k3_6 = subgroupBroadcast(kl6, 3u);
        let k3_7 = subgroupBroadcast(kl7, 3u);
        let k3_8 = subgroupBroadcast(kl8, 3u);
        let k3_9 = subgroupBroadcast(kl9, 3u);
        let k3_10 = subgroupBroadcast(kl10, 3u);
        let k3_11 = subgroupBroadcast(kl11, 3u);
        let k3_12 = subgroupBroadcast(kl12, 3u);
        let k3_13 = subgroupBroadcast(kl13, 3u);
        let k3_14 = subgroupBroadcast(kl14, 3u);
        let k3_15 = subgroupBroadcast(kl15, 3u);
        {
            var dv = qq0_0 * k3_0;
            dv = fma(qq0_1, k3_1, dv);
            dv = fma(qq0_2, k3_2, dv);
            dv = fma(qq0_3, k3_3, dv);
            dv = fma(qq0_4, k3_4, dv);
            dv = fma(qq0_5, k3_5, dv);
            dv = fma(qq0_6, k3_6, dv);
            dv = fma(qq0_7, k3_7, dv);
            dv = fma(qq0_8, k3_8, dv);
            dv = fma(qq0_9, k3_9, dv);
            dv = fma(qq0_10, k3_10, dv);
            dv = fma(qq0_11, k3_11, dv);
            dv = fma(qq0_12, k3_12, dv);
            dv = fma(qq0_13, k3_13, dv);
            dv = fma(qq0_14, k3_14, dv);
            dv = fma(qq0_15, k3_15, dv);
            s0_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc0)) { s0_3 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k3_0;
            dv = fma(qq1_1, k3_1, dv);
            dv = fma(qq1_2, k3_2, dv);
            dv = fma(qq1_3, k3_3, dv);
            dv = fma(qq1_4, k3_4, dv);
            dv = fma(qq1_5, k3_5, dv);
            dv = fma(qq1_6, k3_6, dv);
            dv = fma(qq1_7, k3_7, dv);
            dv = fma(qq1_8, k3_8, dv);
            dv = fma(qq1_9, k3_9, dv);
            dv = fma(qq1_10, k3_10, dv);
            dv = fma(qq1_11, k3_11, dv);
            dv = fma(qq1_12, k3_12, dv);
            dv = fma(qq1_13, k3_13, dv);
            dv = fma(qq1_14, k3_14, dv);
            dv = fma(qq1_15, k3_15, dv);
            s1_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc1)) { s1_3 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k3_0;
            dv = fma(qq2_1, k3_1, dv);
            dv = fma(qq2_2, k3_2, dv);
            dv = fma(qq2_3, k3_3, dv);
            dv = fma(qq2_4, k3_4, dv);
            dv = fma(qq2_5, k3_5, dv);
            dv = fma(qq2_6, k3_6, dv);
            dv = fma(qq2_7, k3_7, dv);
            dv = fma(qq2_8, k3_8, dv);
            dv = fma(qq2_9, k3_9, dv);
            dv = fma(qq2_10, k3_10, dv);
            dv = fma(qq2_11, k3_11, dv);
            dv = fma(qq2_12, k3_12, dv);
            dv = fma(qq2_13, k3_13, dv);
            dv = fma(qq2_14, k3_14, dv);
            dv = fma(qq2_15, k3_15, dv);
            s2_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc2)) { s2_3 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k3_0;
            dv = fma(qq3_1, k3_1, dv);
            dv = fma(qq3_2, k3_2, dv);
            dv = fma(qq3_3, k3_3, dv);
            dv = fma(qq3_4, k3_4, dv);
            dv = fma(qq3_5, k3_5, dv);
            dv = fma(qq3_6, k3_6, dv);
            dv = fma(qq3_7, k3_7, dv);
            dv = fma(qq3_8, k3_8, dv);
            dv = fma(qq3_9, k3_9, dv);
            dv = fma(qq3_10, k3_10, dv);
            dv = fma(qq3_11, k3_11, dv);
            dv = fma(qq3_12, k3_12, dv);
            dv = fma(qq3_13, k3_13, dv);
            dv = fma(qq3_14, k3_14, dv);
            dv = fma(qq3_15, k3_15, dv);
            s3_3 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc3)) { s3_3 = NEG_INF; }
        }
        let k4_0 = subgroupBroadcast(kl0, 4u);
        let k4_1 = subgroupBroadcast(kl1, 4u);
        let k4_2 = subgroupBroadcast(kl2, 4u);
        let k4_3 = subgroupBroadcast(kl3, 4u);
        let k4_4 = subgroupBroadcast(kl4, 4u);
        let k4_5 = subgroupBroadcast(kl5, 4u);
        let k4_6 = subgroupBroadcast(kl6, 4u);
        let k4_7 = subgroupBroadcast(kl7, 4u);
        let k4_8 = subgroupBroadcast(kl8, 4u);
        let k4_9 = subgroupBroadcast(kl9, 4u);
        let k4_10 = subgroupBroadcast(kl10, 4u);
        let k4_11 = subgroupBroadcast(kl11, 4u);
        let k4_12 = subgroupBroadcast(kl12, 4u);
        let k4_13 = subgroupBroadcast(kl13, 4u);
        let k4_14 = subgroupBroadcast(kl14, 4u);
        let k4_15 = subgroupBroadcast(kl15, 4u);
        {
            var dv = qq0_0 * k4_0;
            dv = fma(qq0_1, k4_1, dv);
            dv = fma(qq0_2, k4_2, dv);
            dv = fma(qq0_3, k4_3, dv);
            dv = fma(qq0_4, k4_4, dv);
            dv = fma(qq0_5, k4_5, dv);
            dv = fma(qq0_6, k4_6, dv);
            dv = fma(qq0_7, k4_7, dv);
            dv = fma(qq0_8, k4_8, dv);
            dv = fma(qq0_9, k4_9, dv);
            dv = fma(qq0_10, k4_10, dv);
            dv = fma(qq0_11, k4_11, dv);
            dv = fma(qq0_12, k4_12, dv);
            dv = fma(qq0_13, k4_13, dv);
            dv = fma(qq0_14, k4_14, dv);
            dv = fma(qq0_15, k4_15, dv);
            s0_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc0)) { s0_4 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k4_0;
            dv = fma(qq1_1, k4_1, dv);
            dv = fma(qq1_2, k4_2, dv);
            dv = fma(qq1_3, k4_3, dv);
            dv = fma(qq1_4, k4_4, dv);
            dv = fma(qq1_5, k4_5, dv);
            dv = fma(qq1_6, k4_6, dv);
            dv = fma(qq1_7, k4_7, dv);
            dv = fma(qq1_8, k4_8, dv);
            dv = fma(qq1_9, k4_9, dv);
            dv = fma(qq1_10, k4_10, dv);
            dv = fma(qq1_11, k4_11, dv);
            dv = fma(qq1_12, k4_12, dv);
            dv = fma(qq1_13, k4_13, dv);
            dv = fma(qq1_14, k4_14, dv);
            dv = fma(qq1_15, k4_15, dv);
            s1_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc1)) { s1_4 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k4_0;
            dv = fma(qq2_1, k4_1, dv);
            dv = fma(qq2_2, k4_2, dv);
            dv = fma(qq2_3, k4_3, dv);
            dv = fma(qq2_4, k4_4, dv);
            dv = fma(qq2_5, k4_5, dv);
            dv = fma(qq2_6, k4_6, dv);
            dv = fma(qq2_7, k4_7, dv);
            dv = fma(qq2_8, k4_8, dv);
            dv = fma(qq2_9, k4_9, dv);
            dv = fma(qq2_10, k4_10, dv);
            dv = fma(qq2_11, k4_11, dv);
            dv = fma(qq2_12, k4_12, dv);
            dv = fma(qq2_13, k4_13, dv);
            dv = fma(qq2_14, k4_14, dv);
            dv = fma(qq2_15, k4_15, dv);
            s2_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc2)) { s2_4 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k4_0;
            dv = fma(qq3_1, k4_1, dv);
            dv = fma(qq3_2, k4_2, dv);
            dv = fma(qq3_3, k4_3, dv);
            dv = fma(qq3_4, k4_4, dv);
            dv = fma(qq3_5, k4_5, dv);
            dv = fma(qq3_6, k4_6, dv);
            dv = fma(qq3_7, k4_7, dv);
            dv = fma(qq3_8, k4_8, dv);
            dv = fma(qq3_9, k4_9, dv);
            dv = fma(qq3_10, k4_10, dv);
            dv = fma(qq3_11, k4_11, dv);
            dv = fma(qq3_12, k4_12, dv);
            dv = fma(qq3_13, k4_13, dv);
            dv = fma(qq3_14, k4_14, dv);
            dv = fma(qq3_15, k4_15, dv);
            s3_4 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc3)) { s3_4 = NEG_INF; }
        }
        let k5_0 = subgroupBroadcast(kl0, 5u);
        let k5_1 = subgroupBroadcast(kl1, 5u);
        let k5_2 = subgroupBroadcast(kl2, 5u);
        let k5_3 = subgroupBroadcast(kl3, 5u);
        let k5_4 = subgroupBroadcast(kl4, 5u);
        let k5_5 = subgroupBroadcast(kl5, 5u);
        let k5_6 = subgroupBroadcast(kl6, 5u);
        let k5_7 = subgroupBroadcast(kl7, 5u);
        let k5_8 = subgroupBroadcast(kl8, 5u);
        let k5_9 = subgroupBroadcast(kl9, 5u);
        let k5_10 = subgroupBroadcast(kl10, 5u);
        let k5_11 = subgroupBroadcast(kl11, 5u);
        let k5_12 = subgroupBroadcast(kl12, 5u);
        let k5_13 = subgroupBroadcast(kl13, 5u);
        let k5_14 = subgroupBroadcast(kl14, 5u);
        let k5_15 = subgroupBroadcast(kl15, 5u);
        {
            var dv = qq0_0 * k5_0;
            dv = fma(qq0_1, k5_1, dv);
            dv = fma(qq0_2, k5_2, dv);
            dv = fma(qq0_3, k5_3, dv);
            dv = fma(qq0_4, k5_4, dv);
            dv = fma(qq0_5, k5_5, dv);
            dv = fma(qq0_6, k5_6, dv);
            dv = fma(qq0_7, k5_7, dv);
            dv = fma(qq0_8, k5_8, dv);
            dv = fma(qq0_9, k5_9, dv);
            dv = fma(qq0_10, k5_10, dv);
            dv = fma(qq0_11, k5_11, dv);
            dv = fma(qq0_12, k5_12, dv);
            dv = fma(qq0_13, k5_13, dv);
            dv = fma(qq0_14, k5_14, dv);
            dv = fma(qq0_15, k5_15, dv);
            s0_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc0)) { s0_5 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k5_0;
            dv = fma(qq1_1, k5_1, dv);
            dv = fma(qq1_2, k5_2, dv);
            dv = fma(qq1_3, k5_3, dv);
            dv = fma(qq1_4, k5_4, dv);
            dv = fma(qq1_5, k5_5, dv);
            dv = fma(qq1_6, k5_6, dv);
            dv = fma(qq1_7, k5_7, dv);
            dv = fma(qq1_8, k5_8, dv);
            dv = fma(qq1_9, k5_9, dv);
            dv = fma(qq1_10, k5_10, dv);
            dv = fma(qq1_11, k5_11, dv);
            dv = fma(qq1_12, k5_12, dv);
            dv = fma(qq1_13, k5_13, dv);
            dv = fma(qq1_14, k5_14, dv);
            dv = fma(qq1_15, k5_15, dv);
            s1_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc1)) { s1_5 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k5_0;
            dv = fma(qq2_1, k5_1, dv);
            dv = fma(qq2_2, k5_2, dv);
            dv = fma(qq2_3, k5_3, dv);
            dv = fma(qq2_4, k5_4, dv);
            dv = fma(qq2_5, k5_5, dv);
            dv = fma(qq2_6, k5_6, dv);
            dv = fma(qq2_7, k5_7, dv);
            dv = fma(qq2_8, k5_8, dv);
            dv = fma(qq2_9, k5_9, dv);
            dv = fma(qq2_10, k5_10, dv);
            dv = fma(qq2_11, k5_11, dv);
            dv = fma(qq2_12, k5_12, dv);
            dv = fma(qq2_13, k5_13, dv);
            dv = fma(qq2_14, k5_14, dv);
            dv = fma(qq2_15, k5_15, dv);
            s2_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc2)) { s2_5 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k5_0;
            dv = fma(qq3_1, k5_1, dv);
            dv = fma(qq3_2, k5_2, dv);
            dv = fma(qq3_3, k5_3, dv);
            dv = fma(qq3_4, k5_4, dv);
            dv = fma(qq3_5, k5_5, dv);
            dv = fma(qq3_6, k5_6, dv);
            dv = fma(qq3_7, k5_7, dv);
            dv = fma(qq3_8, k5_8, dv);
            dv = fma(qq3_9, k5_9, dv);
            dv = fma(qq3_10, k5_10, dv);
            dv = fma(qq3_11, k5_11, dv);
            dv = fma(qq3_12, k5_12, dv);
            dv = fma(qq3_13, k5_13, dv);
            dv = fma(qq3_14, k5_14, dv);
            dv = fma(qq3_15, k5_15, dv);
            s3_5 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc3)) { s3_5 = NEG_INF; }
        }
        let k6_0 = subgroupBroadcast(kl0, 6u);
        let k6_1 = subgroupBroadcast(kl1, 6u);
        let k6_2 = subgroupBroadcast(kl2, 6u);
        let k6_3 = subgroupBroadcast(kl3, 6u);
        let k6_4 = subgroupBroadcast(kl4, 6u);
        let k6_5 = subgroupBroadcast(kl5, 6u);
        let k6_6 = subgroupBroadcast(kl6, 6u);
        let k6_7 = subgroupBroadcast(kl7, 6u);
        let k6_8 = subgroupBroadcast(kl8, 6u);
        let k6_9 = subgroupBroadcast(kl9, 6u);
        let k6_10 = subgroupBroadcast(kl10, 6u);
        let k6_11 = subgroupBroadcast(kl11, 6u);
        let k6_12 = subgroupBroadcast(kl12, 6u);
        let k6_13 = subgroupBroadcast(kl13, 6u);
        let k6_14 = subgroupBroadcast(kl14, 6u);
        let k6_15 = subgroupBroadcast(kl15, 6u);
        {
            var dv = qq0_0 * k6_0;
            dv = fma(qq0_1, k6_1, dv);
            dv = fma(qq0_2, k6_2, dv);
            dv = fma(qq0_3, k6_3, dv);
            dv = fma(qq0_4, k6_4, dv);
            dv = fma(qq0_5, k6_5, dv);
            dv = fma(qq0_6, k6_6, dv);
            dv = fma(qq0_7, k6_7, dv);
            dv = fma(qq0_8, k6_8, dv);
            dv = fma(qq0_9, k6_9, dv);
            dv = fma(qq0_10, k6_10, dv);
            dv = fma(qq0_11, k6_11, dv);
            dv = fma(qq0_12, k6_12, dv);
            dv = fma(qq0_13, k6_13, dv);
            dv = fma(qq0_14, k6_14, dv);
            dv = fma(qq0_15, k6_15, dv);
            s0_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc0)) { s0_6 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k6_0;
            dv = fma(qq1_1, k6_1, dv);
            dv = fma(qq1_2, k6_2, dv);
            dv = fma(qq1_3, k6_3, dv);
            dv = fma(qq1_4, k6_4, dv);
            dv = fma(qq1_5, k6_5, dv);
            dv = fma(qq1_6, k6_6, dv);
            dv = fma(qq1_7, k6_7, dv);
            dv = fma(qq1_8, k6_8, dv);
            dv = fma(qq1_9, k6_9, dv);
            dv = fma(qq1_10, k6_10, dv);
            dv = fma(qq1_11, k6_11, dv);
            dv = fma(qq1_12, k6_12, dv);
            dv = fma(qq1_13, k6_13, dv);
            dv = fma(qq1_14, k6_14, dv);
            dv = fma(qq1_15, k6_15, dv);
            s1_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc1)) { s1_6 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k6_0;
            dv = fma(qq2_1, k6_1, dv);
            dv = fma(qq2_2, k6_2, dv);
            dv = fma(qq2_3, k6_3, dv);
            dv = fma(qq2_4, k6_4, dv);
            dv = fma(qq2_5, k6_5, dv);
            dv = fma(qq2_6, k6_6, dv);
            dv = fma(qq2_7, k6_7, dv);
            dv = fma(qq2_8, k6_8, dv);
            dv = fma(qq2_9, k6_9, dv);
            dv = fma(qq2_10, k6_10, dv);
            dv = fma(qq2_11, k6_11, dv);
            dv = fma(qq2_12, k6_12, dv);
            dv = fma(qq2_13, k6_13, dv);
            dv = fma(qq2_14, k6_14, dv);
            dv = fma(qq2_15, k6_15, dv);
            s2_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc2)) { s2_6 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k6_0;
            dv = fma(qq3_1, k6_1, dv);
            dv = fma(qq3_2, k6_2, dv);
            dv = fma(qq3_3, k6_3, dv);
            dv = fma(qq3_4, k6_4, dv);
            dv = fma(qq3_5, k6_5, dv);
            dv = fma(qq3_6, k6_6, dv);
            dv = fma(qq3_7, k6_7, dv);
            dv = fma(qq3_8, k6_8, dv);
            dv = fma(qq3_9, k6_9, dv);
            dv = fma(qq3_10, k6_10, dv);
            dv = fma(qq3_11, k6_11, dv);
            dv = fma(qq3_12, k6_12, dv);
            dv = fma(qq3_13, k6_13, dv);
            dv = fma(qq3_14, k6_14, dv);
            dv = fma(qq3_15, k6_15, dv);
            s3_6 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc3)) { s3_6 = NEG_INF; }
        }
        let k7_0 = subgroupBroadcast(kl0, 7u);
        let k7_1 = subgroupBroadcast(kl1, 7u);
        let k7_2 = subgroupBroadcast(kl2, 7u);
        let k7_3 = subgroupBroadcast(kl3, 7u);
        let k7_4 = subgroupBroadcast(kl4, 7u);
        let k7_5 = subgroupBroadcast(kl5, 7u);
        let k7_6 = subgroupBroadcast(kl6, 7u);
        let k7_7 = subgroupBroadcast(kl7, 7u);
        let k7_8 = subgroupBroadcast(kl8, 7u);
        let k7_9 = subgroupBroadcast(kl9, 7u);
        let k7_10 = subgroupBroadcast(kl10, 7u);
        let k7_11 = subgroupBroadcast(kl11, 7u);
        let k7_12 = subgroupBroadcast(kl12, 7u);
        let k7_13 = subgroupBroadcast(kl13, 7u);
        let k7_14 = subgroupBroadcast(kl14, 7u);
        let k7_15 = subgroupBroadcast(kl15, 7u);
        {
            var dv = qq0_0 * k7_0;
            dv = fma(qq0_1, k7_1, dv);
            dv = fma(qq0_2, k7_2, dv);
            dv = fma(qq0_3, k7_3, dv);
            dv = fma(qq0_4, k7_4, dv);
            dv = fma(qq0_5, k7_5, dv);
            dv = fma(qq0_6, k7_6, dv);
            dv = fma(qq0_7, k7_7, dv);
            dv = fma(qq0_8, k7_8, dv);
            dv = fma(qq0_9, k7_9, dv);
            dv = fma(qq0_10, k7_10, dv);
            dv = fma(qq0_11, k7_11, dv);
            dv = fma(qq0_12, k7_12, dv);
            dv = fma(qq0_13, k7_13, dv);
            dv = fma(qq0_14, k7_14, dv);
            dv = fma(qq0_15, k7_15, dv);
            s0_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc0)) { s0_7 = NEG_INF; }
        }
        {
            var dv = qq1_0 * k7_0;
            dv = fma(qq1_1, k7_1, dv);
            dv = fma(qq1_2, k7_2, dv);
            dv = fma(qq1_3, k7_3, dv);
            dv = fma(qq1_4, k7_4, dv);
            dv = fma(qq1_5, k7_5, dv);
            dv = fma(qq1_6, k7_6, dv);
            dv = fma(qq1_7, k7_7, dv);
            dv = fma(qq1_8, k7_8, dv);
            dv = fma(qq1_9, k7_9, dv);
            dv = fma(qq1_10, k7_10, dv);
            dv = fma(qq1_11, k7_11, dv);
            dv = fma(qq1_12, k7_12, dv);
            dv = fma(qq1_13, k7_13, dv);
            dv = fma(qq1_14, k7_14, dv);
            dv = fma(qq1_15, k7_15, dv);
            s1_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc1)) { s1_7 = NEG_INF; }
        }
        {
            var dv = qq2_0 * k7_0;
            dv = fma(qq2_1, k7_1, dv);
            dv = fma(qq2_2, k7_2, dv);
            dv = fma(qq2_3, k7_3, dv);
            dv = fma(qq2_4, k7_4, dv);
            dv = fma(qq2_5, k7_5, dv);
            dv = fma(qq2_6, k7_6, dv);
            dv = fma(qq2_7, k7_7, dv);
            dv = fma(qq2_8, k7_8, dv);
            dv = fma(qq2_9, k7_9, dv);
            dv = fma(qq2_10, k7_10, dv);
            dv = fma(qq2_11, k7_11, dv);
            dv = fma(qq2_12, k7_12, dv);
            dv = fma(qq2_13, k7_13, dv);
            dv = fma(qq2_14, k7_14, dv);
            dv = fma(qq2_15, k7_15, dv);
            s2_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc2)) { s2_7 = NEG_INF; }
        }
        {
            var dv = qq3_0 * k7_0;
            dv = fma(qq3_1, k7_1, dv);
            dv = fma(qq3_2, k7_2, dv);
            dv = fma(qq3_3, k7_3, dv);
            dv = fma(qq3_4, k7_4, dv);
            dv = fma(qq3_5, k7_5, dv);
            dv = fma(qq3_6, k7_6, dv);
            dv = fma(qq3_7, k7_7, dv);
            dv = fma(qq3_8, k7_8, dv);
            dv = fma(qq3_9, k7_9, dv);
            dv = fma(qq3_10, k7_10, dv);
            dv = fma(qq3_11, k7_11, dv);
            dv = fma(qq3_12, k7_12, dv);
            dv = fma(qq3_13, k7_13, dv);
            dv = fma(qq3_14, k7_14, dv);
            dv = fma(qq3_15, k7_15, dv);
            s3_7 = dv.x + dv.y + dv.z + dv.w;
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc3)) { s3_7 = NEG_INF; }
        }
        let mb0 = max(m0, max(max(max(max(max(max(max(s0_0, s0_1), s0_2), s0_3), s0_4), s0_5), s0_6), s0_7));
        sum0 = sum0 * exp(m0 - mb0) + exp(s0_0 - mb0) + exp(s0_1 - mb0) + exp(s0_2 - mb0) + exp(s0_3 - mb0) + exp(s0_4 - mb0) + exp(s0_5 - mb0) + exp(s0_6 - mb0) + exp(s0_7 - mb0);
        m0 = mb0;
        let mb1 = max(m1, max(max(max(max(max(max(max(s1_0, s1_1), s1_2), s1_3), s1_4), s1_5), s1_6), s1_7));
        sum1 = sum1 * exp(m1 - mb1) + exp(s1_0 - mb1) + exp(s1_1 - mb1) + exp(s1_2 - mb1) + exp(s1_3 - mb1) + exp(s1_4 - mb1) + exp(s1_5 - mb1) + exp(s1_6 - mb1) + exp(s1_7 - mb1);
        m1 = mb1;
        let mb2 = max(m2, max(max(max(max(max(max(max(s2_0, s2_1), s2_2), s2_3), s2_4), s2_5), s2_6), s2_7));
        sum2 = sum2 * exp(m2 - mb2) + exp(s2_0 - mb2) + exp(s2_1 - mb2) + exp(s2_2 - mb2) + exp(s2_3 - mb2) + exp(s2_4 - mb2) + exp(s2_5 - mb2) + exp(s2_6 - mb2) + exp(s2_7 - mb2);
        m2 = mb2;
        let mb3 = max(m3, max(max(max(max(max(max(max(s3_0, s3_1), s3_2), s3_3), s3_4), s3_5), s3_6), s3_7));
        sum3 = sum3 * exp(m3 - mb3) + exp(s3_0 - mb3) + exp(s3_1 - mb3) + exp(s3_2 - mb3) + exp(s3_3 - mb3) + exp(s3_4 - mb3) + exp(s3_5 - mb3) + exp(s3_6 - mb3) + exp(s3_7 - mb3);
        m3 = mb3;
    }
    if (lq0 < p.l) {
        var dd = o4[qb0 + 0u] * v4[qb0 + 0u];
        dd = fma(o4[qb0 + 1u], v4[qb0 + 1u], dd);
        dd = fma(o4[qb0 + 2u], v4[qb0 + 2u], dd);
        dd = fma(o4[qb0 + 3u], v4[qb0 + 3u], dd);
        dd = fma(o4[qb0 + 4u], v4[qb0 + 4u], dd);
        dd = fma(o4[qb0 + 5u], v4[qb0 + 5u], dd);
        dd = fma(o4[qb0 + 6u], v4[qb0 + 6u], dd);
        dd = fma(o4[qb0 + 7u], v4[qb0 + 7u], dd);
        dd = fma(o4[qb0 + 8u], v4[qb0 + 8u], dd);
        dd = fma(o4[qb0 + 9u], v4[qb0 + 9u], dd);
        dd = fma(o4[qb0 + 10u], v4[qb0 + 10u], dd);
        dd = fma(o4[qb0 + 11u], v4[qb0 + 11u], dd);
        dd = fma(o4[qb0 + 12u], v4[qb0 + 12u], dd);
        dd = fma(o4[qb0 + 13u], v4[qb0 + 13u], dd);
        dd = fma(o4[qb0 + 14u], v4[qb0 + 14u], dd);
        dd = fma(o4[qb0 + 15u], v4[qb0 + 15u], dd);
        let qi = bh * p.l + lq0;
        b6[2u * qi] = m0 + log(sum0);
        b6[2u * qi + 1u] = dd.x + dd.y + dd.z + dd.w;
    }
    if (lq1 < p.l) {
        var dd = o4[qb1 + 0u] * v4[qb1 + 0u];
        dd = fma(o4[qb1 + 1u], v4[qb1 + 1u], dd);
        dd = fma(o4[qb1 + 2u], v4[qb1 + 2u], dd);
        dd = fma(o4[qb1 + 3u], v4[qb1 + 3u], dd);
        dd = fma(o4[qb1 + 4u], v4[qb1 + 4u], dd);
        dd = fma(o4[qb1 + 5u], v4[qb1 + 5u], dd);
        dd = fma(o4[qb1 + 6u], v4[qb1 + 6u], dd);
        dd = fma(o4[qb1 + 7u], v4[qb1 + 7u], dd);
        dd = fma(o4[qb1 + 8u], v4[qb1 + 8u], dd);
        dd = fma(o4[qb1 + 9u], v4[qb1 + 9u], dd);
        dd = fma(o4[qb1 + 10u], v4[qb1 + 10u], dd);
        dd = fma(o4[qb1 + 11u], v4[qb1 + 11u], dd);
        dd = fma(o4[qb1 + 12u], v4[qb1 + 12u], dd);
        dd = fma(o4[qb1 + 13u], v4[qb1 + 13u], dd);
        dd = fma(o4[qb1 + 14u], v4[qb1 + 14u], dd);
        dd = fma(o4[qb1 + 15u], v4[qb1 + 15u], dd);
        let qi = bh * p.l + lq1;
        b6[2u * qi] = m1 + log(sum1);
        b6[2u * qi + 1u] = dd.x + dd.y + dd.z + dd.w;
    }
    if (lq2 < p.l) {
        var dd = o4[qb2 + 0u] * v4[qb2 + 0u];
        dd = fma(o4[qb2 + 1u], v4[qb2 + 1u], dd);
        dd = fma(o4[qb2 + 2u], v4[qb2 + 2u], dd);
        dd = fma(o4[qb2 + 3u], v4[qb2 + 3u], dd);
        dd = fma(o4[qb2 + 4u], v4[qb2 + 4u], dd);
        dd = fma(o4[qb2 + 5u], v4[qb2 + 5u], dd);
        dd = fma(o4[qb2 + 6u], v4[qb2 + 6u], dd);
        dd = fma(o4[qb2 + 7u], v4[qb2 + 7u], dd);
        dd = fma(o4[qb2 + 8u], v4[qb2 + 8u], dd);
        dd = fma(o4[qb2 + 9u], v4[qb2 + 9u], dd);
        dd = fma(o4[qb2 + 10u], v4[qb2 + 10u], dd);
        dd = fma(o4[qb2 + 11u], v4[qb2 + 11u], dd);
        dd = fma(o4[qb2 + 12u], v4[qb2 + 12u], dd);
        dd = fma(o4[qb2 + 13u], v4[qb2 + 13u], dd);
        dd = fma(o4[qb2 + 14u], v4[qb2 + 14u], dd);
        dd = fma(o4[qb2 + 15u], v4[qb2 + 15u], dd);
        let qi = bh * p.l + lq2;
        b6[2u * qi] = m2 + log(sum2);
        b6[2u * qi + 1u] = dd.x + dd.y + dd.z + dd.w;
    }
    if (lq3 < p.l) {
        var dd = o4[qb3 + 0u] * v4[qb3 + 0u];
        dd = fma(o4[qb3 + 1u], v4[qb3 + 1u], dd);
        dd = fma(o4[qb3 + 2u], v4[qb3 + 2u], dd);
        dd = fma(o4[qb3 + 3u], v4[qb3 + 3u], dd);
        dd = fma(o4[qb3 + 4u], v4[qb3 + 4u], dd);
        dd = fma(o4[qb3 + 5u], v4[qb3 + 5u], dd);
        dd = fma(o4[qb3 + 6u], v4[qb3 + 6u], dd);
        dd = fma(o4[qb3 + 7u], v4[qb3 + 7u], dd);
        dd = fma(o4[qb3 + 8u], v4[qb3 + 8u], dd);
        dd = fma(o4[qb3 + 9u], v4[qb3 + 9u], dd);
        dd = fma(o4[qb3 + 10u], v4[qb3 + 10u], dd);
        dd = fma(o4[qb3 + 11u], v4[qb3 + 11u], dd);
        dd = fma(o4[qb3 + 12u], v4[qb3 + 12u], dd);
        dd = fma(o4[qb3 + 13u], v4[qb3 + 13u], dd);
        dd = fma(o4[qb3 + 14u], v4[qb3 + 14u], dd);
        dd = fma(o4[qb3 + 15u], v4[qb3 + 15u], dd);
        let qi = bh * p.l + lq3;
        b6[2u * qi] = m3 + log(sum3);
        b6[2u * qi + 1u] = dd.x + dd.y + dd.z + dd.w;
    }
}

@compute @workgroup_size(8)
fn backward_q_sg_16(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let lane = lid.x;
    let r0 = wid.x * 16u;
    let lq0 = r0 + 0u + lane;
    let lc0 = min(lq0, p.l - 1u);
    let qi0 = bh * p.l + lc0;
    let lse0 = b6[2u * qi0];
    let dd0 = b6[2u * qi0 + 1u];
    let qq0_0 = q4[qi0 * 16u + 0u] * p.scale;
    let go0_0 = o4[qi0 * 16u + 0u];
    var g0_0 = vec4<f32>(0.0);
    let qq0_1 = q4[qi0 * 16u + 1u] * p.scale;
    let go0_1 = o4[qi0 * 16u + 1u];
    var g0_1 = vec4<f32>(0.0);
    let qq0_2 = q4[qi0 * 16u + 2u] * p.scale;
    let go0_2 = o4[qi0 * 16u + 2u];
    var g0_2 = vec4<f32>(0.0);
    let qq0_3 = q4[qi0 * 16u + 3u] * p.scale;
    let go0_3 = o4[qi0 * 16u + 3u];
    var g0_3 = vec4<f32>(0.0);
    let qq0_4 = q4[qi0 * 16u + 4u] * p.scale;
    let go0_4 = o4[qi0 * 16u + 4u];
    var g0_4 = vec4<f32>(0.0);
    let qq0_5 = q4[qi0 * 16u + 5u] * p.scale;
    let go0_5 = o4[qi0 * 16u + 5u];
    var g0_5 = vec4<f32>(0.0);
    let qq0_6 = q4[qi0 * 16u + 6u] * p.scale;
    let go0_6 = o4[qi0 * 16u + 6u];
    var g0_6 = vec4<f32>(0.0);
    let qq0_7 = q4[qi0 * 16u + 7u] * p.scale;
    let go0_7 = o4[qi0 * 16u + 7u];
    var g0_7 = vec4<f32>(0.0);
    let qq0_8 = q4[qi0 * 16u + 8u] * p.scale;
    let go0_8 = o4[qi0 * 16u + 8u];
    var g0_8 = vec4<f32>(0.0);
    let qq0_9 = q4[qi0 * 16u + 9u] * p.scale;
    let go0_9 = o4[qi0 * 16u + 9u];
    var g0_9 = vec4<f32>(0.0);
    let qq0_10 = q4[qi0 * 16u + 10u] * p.scale;
    let go0_10 = o4[qi0 * 16u + 10u];
    var g0_10 = vec4<f32>(0.0);
    let qq0_11 = q4[qi0 * 16u + 11u] * p.scale;
    let go0_11 = o4[qi0 * 16u + 11u];
    var g0_11 = vec4<f32>(0.0);
    let qq0_12 = q4[qi0 * 16u + 12u] * p.scale;
    let go0_12 = o4[qi0 * 16u + 12u];
    var g0_12 = vec4<f32>(0.0);
    let qq0_13 = q4[qi0 * 16u + 13u] * p.scale;
    let go0_13 = o4[qi0 * 16u + 13u];
    var g0_13 = vec4<f32>(0.0);
    let qq0_14 = q4[qi0 * 16u + 14u] * p.scale;
    let go0_14 = o4[qi0 * 16u + 14u];
    var g0_14 = vec4<f32>(0.0);
    let qq0_15 = q4[qi0 * 16u + 15u] * p.scale;
    let go0_15 = o4[qi0 * 16u + 15u];
    var g0_15 = vec4<f32>(0.0);
    let lq1 = r0 + 8u + lane;
    let lc1 = min(lq1, p.l - 1u);
    let qi1 = bh * p.l + lc1;
    let lse1 = b6[2u * qi1];
    let dd1 = b6[2u * qi1 + 1u];
    let qq1_0 = q4[qi1 * 16u + 0u] * p.scale;
    let go1_0 = o4[qi1 * 16u + 0u];
    var g1_0 = vec4<f32>(0.0);
    let qq1_1 = q4[qi1 * 16u + 1u] * p.scale;
    let go1_1 = o4[qi1 * 16u + 1u];
    var g1_1 = vec4<f32>(0.0);
    let qq1_2 = q4[qi1 * 16u + 2u] * p.scale;
    let go1_2 = o4[qi1 * 16u + 2u];
    var g1_2 = vec4<f32>(0.0);
    let qq1_3 = q4[qi1 * 16u + 3u] * p.scale;
    let go1_3 = o4[qi1 * 16u + 3u];
    var g1_3 = vec4<f32>(0.0);
    let qq1_4 = q4[qi1 * 16u + 4u] * p.scale;
    let go1_4 = o4[qi1 * 16u + 4u];
    var g1_4 = vec4<f32>(0.0);
    let qq1_5 = q4[qi1 * 16u + 5u] * p.scale;
    let go1_5 = o4[qi1 * 16u + 5u];
    var g1_5 = vec4<f32>(0.0);
    let qq1_6 = q4[qi1 * 16u + 6u] * p.scale;
    let go1_6 = o4[qi1 * 16u + 6u];
    var g1_6 = vec4<f32>(0.0);
    let qq1_7 = q4[qi1 * 16u + 7u] * p.scale;
    let go1_7 = o4[qi1 * 16u + 7u];
    var g1_7 = vec4<f32>(0.0);
    let qq1_8 = q4[qi1 * 16u + 8u] * p.scale;
    let go1_8 = o4[qi1 * 16u + 8u];
    var g1_8 = vec4<f32>(0.0);
    let qq1_9 = q4[qi1 * 16u + 9u] * p.scale;
    let go1_9 = o4[qi1 * 16u + 9u];
    var g1_9 = vec4<f32>(0.0);
    let qq1_10 = q4[qi1 * 16u + 10u] * p.scale;
    let go1_10 = o4[qi1 * 16u + 10u];
    var g1_10 = vec4<f32>(0.0);
    let qq1_11 = q4[qi1 * 16u + 11u] * p.scale;
    let go1_11 = o4[qi1 * 16u + 11u];
    var g1_11 = vec4<f32>(0.0);
    let qq1_12 = q4[qi1 * 16u + 12u] * p.scale;
    let go1_12 = o4[qi1 * 16u + 12u];
    var g1_12 = vec4<f32>(0.0);
    let qq1_13 = q4[qi1 * 16u + 13u] * p.scale;
    let go1_13 = o4[qi1 * 16u + 13u];
    var g1_13 = vec4<f32>(0.0);
    let qq1_14 = q4[qi1 * 16u + 14u] * p.scale;
    let go1_14 = o4[qi1 * 16u + 14u];
    var g1_14 = vec4<f32>(0.0);
    let qq1_15 = q4[qi1 * 16u + 15u] * p.scale;
    let go1_15 = o4[qi1 * 16u + 15u];
    var g1_15 = vec4<f32>(0.0);
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, r0 + 16u); }
    for (var s0 = 0u; s0 < send; s0 += 8u) {
        let kb = (bh * p.s + min(s0 + lane, p.s - 1u)) * 16u;
        let kl0 = k4[kb + 0u];
        let vl0 = v4[kb + 0u];
        let kl1 = k4[kb + 1u];
        let vl1 = v4[kb + 1u];
        let kl2 = k4[kb + 2u];
        let vl2 = v4[kb + 2u];
        let kl3 = k4[kb + 3u];
        let vl3 = v4[kb + 3u];
        let kl4 = k4[kb + 4u];
        let vl4 = v4[kb + 4u];
        let kl5 = k4[kb + 5u];
        let vl5 = v4[kb + 5u];
        let kl6 = k4[kb + 6u];
        let vl6 = v4[kb + 6u];
        let kl7 = k4[kb + 7u];
        let vl7 = v4[kb + 7u];
        let kl8 = k4[kb + 8u];
        let vl8 = v4[kb + 8u];
        let kl9 = k4[kb + 9u];
        let vl9 = v4[kb + 9u];
        let kl10 = k4[kb + 10u];
        let vl10 = v4[kb + 10u];
        let kl11 = k4[kb + 11u];
        let vl11 = v4[kb + 11u];
        let kl12 = k4[kb + 12u];
        let vl12 = v4[kb + 12u];
        let kl13 = k4[kb + 13u];
        let vl13 = v4[kb + 13u];
        let kl14 = k4[kb + 14u];
        let vl14 = v4[kb + 14u];
        let kl15 = k4[kb + 15u];
        let vl15 = v4[kb + 15u];
        let k0_0 = subgroupBroadcast(kl0, 0u);
        let v0_0 = subgroupBroadcast(vl0, 0u);
        let k0_1 = subgroupBroadcast(kl1, 0u);
        let v0_1 = subgroupBroadcast(vl1, 0u);
        let k0_2 = subgroupBroadcast(kl2, 0u);
        let v0_2 = subgroupBroadcast(vl2, 0u);
        let k0_3 = subgroupBroadcast(kl3, 0u);
        let v0_3 = subgroupBroadcast(vl3, 0u);
        let k0_4 = subgroupBroadcast(kl4, 0u);
        let v0_4 = subgroupBroadcast(vl4, 0u);
        let k0_5 = subgroupBroadcast(kl5, 0u);
        let v0_5 = subgroupBroadcast(vl5, 0u);
        let k0_6 = subgroupBroadcast(kl6, 0u);
        let v0_6 = subgroupBroadcast(vl6, 0u);
        let k0_7 = subgroupBroadcast(kl7, 0u);
        let v0_7 = subgroupBroadcast(vl7, 0u);
        let k0_8 = subgroupBroadcast(kl8, 0u);
        let v0_8 = subgroupBroadcast(vl8, 0u);
        let k0_9 = subgroupBroadcast(kl9, 0u);
        let v0_9 = subgroupBroadcast(vl9, 0u);
        let k0_10 = subgroupBroadcast(kl10, 0u);
        let v0_10 = subgroupBroadcast(vl10, 0u);
        let k0_11 = subgroupBroadcast(kl11, 0u);
        let v0_11 = subgroupBroadcast(vl11, 0u);
        let k0_12 = subgroupBroadcast(kl12, 0u);
        let v0_12 = subgroupBroadcast(vl12, 0u);
        let k0_13 = subgroupBroadcast(kl13, 0u);
        let v0_13 = subgroupBroadcast(vl13, 0u);
        let k0_14 = subgroupBroadcast(kl14, 0u);
        let v0_14 = subgroupBroadcast(vl14, 0u);
        let k0_15 = subgroupBroadcast(kl15, 0u);
        let v0_15 = subgroupBroadcast(vl15, 0u);
        {
            var sv = qq0_0 * k0_0;
            sv = fma(qq0_1, k0_1, sv);
            sv = fma(qq0_2, k0_2, sv);
            sv = fma(qq0_3, k0_3, sv);
            sv = fma(qq0_4, k0_4, sv);
            sv = fma(qq0_5, k0_5, sv);
            sv = fma(qq0_6, k0_6, sv);
            sv = fma(qq0_7, k0_7, sv);
            sv = fma(qq0_8, k0_8, sv);
            sv = fma(qq0_9, k0_9, sv);
            sv = fma(qq0_10, k0_10, sv);
            sv = fma(qq0_11, k0_11, sv);
            sv = fma(qq0_12, k0_12, sv);
            sv = fma(qq0_13, k0_13, sv);
            sv = fma(qq0_14, k0_14, sv);
            sv = fma(qq0_15, k0_15, sv);
            var dp = go0_0 * v0_0;
            dp = fma(go0_1, v0_1, dp);
            dp = fma(go0_2, v0_2, dp);
            dp = fma(go0_3, v0_3, dp);
            dp = fma(go0_4, v0_4, dp);
            dp = fma(go0_5, v0_5, dp);
            dp = fma(go0_6, v0_6, dp);
            dp = fma(go0_7, v0_7, dp);
            dp = fma(go0_8, v0_8, dp);
            dp = fma(go0_9, v0_9, dp);
            dp = fma(go0_10, v0_10, dp);
            dp = fma(go0_11, v0_11, dp);
            dp = fma(go0_12, v0_12, dp);
            dp = fma(go0_13, v0_13, dp);
            dp = fma(go0_14, v0_14, dp);
            dp = fma(go0_15, v0_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k0_0, g0_0);
            g0_1 = fma(ds, k0_1, g0_1);
            g0_2 = fma(ds, k0_2, g0_2);
            g0_3 = fma(ds, k0_3, g0_3);
            g0_4 = fma(ds, k0_4, g0_4);
            g0_5 = fma(ds, k0_5, g0_5);
            g0_6 = fma(ds, k0_6, g0_6);
            g0_7 = fma(ds, k0_7, g0_7);
            g0_8 = fma(ds, k0_8, g0_8);
            g0_9 = fma(ds, k0_9, g0_9);
            g0_10 = fma(ds, k0_10, g0_10);
            g0_11 = fma(ds, k0_11, g0_11);
            g0_12 = fma(ds, k0_12, g0_12);
            g0_13 = fma(ds, k0_13, g0_13);
            g0_14 = fma(ds, k0_14, g0_14);
            g0_15 = fma(ds, k0_15, g0_15);
        }
        {
            var sv = qq1_0 * k0_0;
            sv = fma(qq1_1, k0_1, sv);
            sv = fma(qq1_2, k0_2, sv);
            sv = fma(qq1_3, k0_3, sv);
            sv = fma(qq1_4, k0_4, sv);
            sv = fma(qq1_5, k0_5, sv);
            sv = fma(qq1_6, k0_6, sv);
            sv = fma(qq1_7, k0_7, sv);
            sv = fma(qq1_8, k0_8, sv);
            sv = fma(qq1_9, k0_9, sv);
            sv = fma(qq1_10, k0_10, sv);
            sv = fma(qq1_11, k0_11, sv);
            sv = fma(qq1_12, k0_12, sv);
            sv = fma(qq1_13, k0_13, sv);
            sv = fma(qq1_14, k0_14, sv);
            sv = fma(qq1_15, k0_15, sv);
            var dp = go1_0 * v0_0;
            dp = fma(go1_1, v0_1, dp);
            dp = fma(go1_2, v0_2, dp);
            dp = fma(go1_3, v0_3, dp);
            dp = fma(go1_4, v0_4, dp);
            dp = fma(go1_5, v0_5, dp);
            dp = fma(go1_6, v0_6, dp);
            dp = fma(go1_7, v0_7, dp);
            dp = fma(go1_8, v0_8, dp);
            dp = fma(go1_9, v0_9, dp);
            dp = fma(go1_10, v0_10, dp);
            dp = fma(go1_11, v0_11, dp);
            dp = fma(go1_12, v0_12, dp);
            dp = fma(go1_13, v0_13, dp);
            dp = fma(go1_14, v0_14, dp);
            dp = fma(go1_15, v0_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 0u >= p.s || (CAUSAL == 1u && s0 + 0u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k0_0, g1_0);
            g1_1 = fma(ds, k0_1, g1_1);
            g1_2 = fma(ds, k0_2, g1_2);
            g1_3 = fma(ds, k0_3, g1_3);
            g1_4 = fma(ds, k0_4, g1_4);
            g1_5 = fma(ds, k0_5, g1_5);
            g1_6 = fma(ds, k0_6, g1_6);
            g1_7 = fma(ds, k0_7, g1_7);
            g1_8 = fma(ds, k0_8, g1_8);
            g1_9 = fma(ds, k0_9, g1_9);
            g1_10 = fma(ds, k0_10, g1_10);
            g1_11 = fma(ds, k0_11, g1_11);
            g1_12 = fma(ds, k0_12, g1_12);
            g1_13 = fma(ds, k0_13, g1_13);
            g1_14 = fma(ds, k0_14, g1_14);
            g1_15 = fma(ds, k0_15, g1_15);
        }
        let k1_0 = subgroupBroadcast(kl0, 1u);
        let v1_0 = subgroupBroadcast(vl0, 1u);
        let k1_1 = subgroupBroadcast(kl1, 1u);
        let v1_1 = subgroupBroadcast(vl1, 1u);
        let k1_2 = subgroupBroadcast(kl2, 1u);
        let v1_2 = subgroupBroadcast(vl2, 1u);
        let k1_3 = subgroupBroadcast(kl3, 1u);
        let v1_3 = subgroupBroadcast(vl3, 1u);
        let k1_4 = subgroupBroadcast(kl4, 1u);
        let v1_4 = subgroupBroadcast(vl4, 1u);
        let k1_5 = subgroupBroadcast(kl5, 1u);
        let v1_5 = subgroupBroadcast(vl5, 1u);
        let k1_6 = subgroupBroadcast(kl6, 1u);
        let v1_6 = subgroupBroadcast(vl6, 1u);
        let k1_7 = subgroupBroadcast(kl7, 1u);
        let v1_7 = subgroupBroadcast(vl7, 1u);
        let k1_8 = subgroupBroadcast(kl8, 1u);
        let v1_8 = subgroupBroadcast(vl8, 1u);
        let k1_9 = subgroupBroadcast(kl9, 1u);
        let v1_9 = subgroupBroadcast(vl9, 1u);
        let k1_10 = subgroupBroadcast(kl10, 1u);
        let v1_10 = subgroupBroadcast(vl10, 1u);
        let k1_11 = subgroupBroadcast(kl11, 1u);
        let v1_11 = subgroupBroadcast(vl11, 1u);
        let k1_12 = subgroupBroadcast(kl12, 1u);
        let v1_12 = subgroupBroadcast(vl12, 1u);
        let k1_13 = subgroupBroadcast(kl13, 1u);
        let v1_13 = subgroupBroadcast(vl13, 1u);
        let k1_14 = subgroupBroadcast(kl14, 1u);
        let v1_14 = subgroupBroadcast(vl14, 1u);
        let k1_15 = subgroupBroadcast(kl15, 1u);
        let v1_15 = subgroupBroadcast(vl15, 1u);
        {
            var sv = qq0_0 * k1_0;
            sv = fma(qq0_1, k1_1, sv);
            sv = fma(qq0_2, k1_2, sv);
            sv = fma(qq0_3, k1_3, sv);
            sv = fma(qq0_4, k1_4, sv);
            sv = fma(qq0_5, k1_5, sv);
            sv = fma(qq0_6, k1_6, sv);
            sv = fma(qq0_7, k1_7, sv);
            sv = fma(qq0_8, k1_8, sv);
            sv = fma(qq0_9, k1_9, sv);
            sv = fma(qq0_10, k1_10, sv);
            sv = fma(qq0_11, k1_11, sv);
            sv = fma(qq0_12, k1_12, sv);
            sv = fma(qq0_13, k1_13, sv);
            sv = fma(qq0_14, k1_14, sv);
            sv = fma(qq0_15, k1_15, sv);
            var dp = go0_0 * v1_0;
            dp = fma(go0_1, v1_1, dp);
            dp = fma(go0_2, v1_2, dp);
            dp = fma(go0_3, v1_3, dp);
            dp = fma(go0_4, v1_4, dp);
            dp = fma(go0_5, v1_5, dp);
            dp = fma(go0_6, v1_6, dp);
            dp = fma(go0_7, v1_7, dp);
            dp = fma(go0_8, v1_8, dp);
            dp = fma(go0_9, v1_9, dp);
            dp = fma(go0_10, v1_10, dp);
            dp = fma(go0_11, v1_11, dp);
            dp = fma(go0_12, v1_12, dp);
            dp = fma(go0_13, v1_13, dp);
            dp = fma(go0_14, v1_14, dp);
            dp = fma(go0_15, v1_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k1_0, g0_0);
            g0_1 = fma(ds, k1_1, g0_1);
            g0_2 = fma(ds, k1_2, g0_2);
            g0_3 = fma(ds, k1_3, g0_3);
            g0_4 = fma(ds, k1_4, g0_4);
            g0_5 = fma(ds, k1_5, g0_5);
            g0_6 = fma(ds, k1_6, g0_6);
            g0_7 = fma(ds, k1_7, g0_7);
            g0_8 = fma(ds, k1_8, g0_8);
            g0_9 = fma(ds, k1_9, g0_9);
            g0_10 = fma(ds, k1_10, g0_10);
            g0_11 = fma(ds, k1_11, g0_11);
            g0_12 = fma(ds, k1_12, g0_12);
            g0_13 = fma(ds, k1_13, g0_13);
            g0_14 = fma(ds, k1_14, g0_14);
            g0_15 = fma(ds, k1_15, g0_15);
        }
        {
            var sv = qq1_0 * k1_0;
            sv = fma(qq1_1, k1_1, sv);
            sv = fma(qq1_2, k1_2, sv);
            sv = fma(qq1_3, k1_3, sv);
            sv = fma(qq1_4, k1_4, sv);
            sv = fma(qq1_5, k1_5, sv);
            sv = fma(qq1_6, k1_6, sv);
            sv = fma(qq1_7, k1_7, sv);
            sv = fma(qq1_8, k1_8, sv);
            sv = fma(qq1_9, k1_9, sv);
            sv = fma(qq1_10, k1_10, sv);
            sv = fma(qq1_11, k1_11, sv);
            sv = fma(qq1_12, k1_12, sv);
            sv = fma(qq1_13, k1_13, sv);
            sv = fma(qq1_14, k1_14, sv);
            sv = fma(qq1_15, k1_15, sv);
            var dp = go1_0 * v1_0;
            dp = fma(go1_1, v1_1, dp);
            dp = fma(go1_2, v1_2, dp);
            dp = fma(go1_3, v1_3, dp);
            dp = fma(go1_4, v1_4, dp);
            dp = fma(go1_5, v1_5, dp);
            dp = fma(go1_6, v1_6, dp);
            dp = fma(go1_7, v1_7, dp);
            dp = fma(go1_8, v1_8, dp);
            dp = fma(go1_9, v1_9, dp);
            dp = fma(go1_10, v1_10, dp);
            dp = fma(go1_11, v1_11, dp);
            dp = fma(go1_12, v1_12, dp);
            dp = fma(go1_13, v1_13, dp);
            dp = fma(go1_14, v1_14, dp);
            dp = fma(go1_15, v1_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 1u >= p.s || (CAUSAL == 1u && s0 + 1u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k1_0, g1_0);
            g1_1 = fma(ds, k1_1, g1_1);
            g1_2 = fma(ds, k1_2, g1_2);
            g1_3 = fma(ds, k1_3, g1_3);
            g1_4 = fma(ds, k1_4, g1_4);
            g1_5 = fma(ds, k1_5, g1_5);
            g1_6 = fma(ds, k1_6, g1_6);
            g1_7 = fma(ds, k1_7, g1_7);
            g1_8 = fma(ds, k1_8, g1_8);
            g1_9 = fma(ds, k1_9, g1_9);
            g1_10 = fma(ds, k1_10, g1_10);
            g1_11 = fma(ds, k1_11, g1_11);
            g1_12 = fma(ds, k1_12, g1_12);
            g1_13 = fma(ds, k1_13, g1_13);
            g1_14 = fma(ds, k1_14, g1_14);
            g1_15 = fma(ds, k1_15, g1_15);
        }
        let k2_0 = subgroupBroadcast(kl0, 2u);
        let v2_0 = subgroupBroadcast(vl0, 2u);
        let k2_1 = subgroupBroadcast(kl1, 2u);
        let v2_1 = subgroupBroadcast(vl1, 2u);
        let k2_2 = subgroupBroadcast(kl2, 2u);
        let v2_2 = subgroupBroadcast(vl2, 2u);
        let k2_3 = subgroupBroadcast(kl3, 2u);
        let v2_3 = subgroupBroadcast(vl3, 2u);
        let k2_4 = subgroupBroadcast(kl4, 2u);
        let v2_4 = subgroupBroadcast(vl4, 2u);
        let k2_5 = subgroupBroadcast(kl5, 2u);
        let v2_5 = subgroupBroadcast(vl5, 2u);
        let k2_6 = subgroupBroadcast(kl6, 2u);
        let v2_6 = subgroupBroadcast(vl6, 2u);
        let k2_7 = subgroupBroadcast(kl7, 2u);
        let v2_7 = subgroupBroadcast(vl7, 2u);
        let k2_8 = subgroupBroadcast(kl8, 2u);
        let v2_8 = subgroupBroadcast(vl8, 2u);
        let k2_9 = subgroupBroadcast(kl9, 2u);
        let v2_9 = subgroupBroadcast(vl9, 2u);
        let k2_10 = subgroupBroadcast(kl10, 2u);
        let v2_10 = subgroupBroadcast(vl10, 2u);
        let k2_11 = subgroupBroadcast(kl11, 2u);
        let v2_11 = subgroupBroadcast(vl11, 2u);
        let k2_12 = subgroupBroadcast(kl12, 2u);
        let v2_12 = subgroupBroadcast(vl12, 2u);
        let k2_13 = subgroupBroadcast(kl13, 2u);
        let v2_13 = subgroupBroadcast(vl13, 2u);
        let k2_14 = subgroupBroadcast(kl14, 2u);
        let v2_14 = subgroupBroadcast(vl14, 2u);
        let k2_15 = subgroupBroadcast(kl15, 2u);
        let v2_15 = subgroupBroadcast(vl15, 2u);
        {
            var sv = qq0_0 * k2_0;
            sv = fma(qq0_1, k2_1, sv);
            sv = fma(qq0_2, k2_2, sv);
            sv = fma(qq0_3, k2_3, sv);
            sv = fma(qq0_4, k2_4, sv);
            sv = fma(qq0_5, k2_5, sv);
            sv = fma(qq0_6, k2_6, sv);
            sv = fma(qq0_7, k2_7, sv);
            sv = fma(qq0_8, k2_8, sv);
            sv = fma(qq0_9, k2_9, sv);
            sv = fma(qq0_10, k2_10, sv);
            sv = fma(qq0_11, k2_11, sv);
            sv = fma(qq0_12, k2_12, sv);
            sv = fma(qq0_13, k2_13, sv);
            sv = fma(qq0_14, k2_14, sv);
            sv = fma(qq0_15, k2_15, sv);
            var dp = go0_0 * v2_0;
            dp = fma(go0_1, v2_1, dp);
            dp = fma(go0_2, v2_2, dp);
            dp = fma(go0_3, v2_3, dp);
            dp = fma(go0_4, v2_4, dp);
            dp = fma(go0_5, v2_5, dp);
            dp = fma(go0_6, v2_6, dp);
            dp = fma(go0_7, v2_7, dp);
            dp = fma(go0_8, v2_8, dp);
            dp = fma(go0_9, v2_9, dp);
            dp = fma(go0_10, v2_10, dp);
            dp = fma(go0_11, v2_11, dp);
            dp = fma(go0_12, v2_12, dp);
            dp = fma(go0_13, v2_13, dp);
            dp = fma(go0_14, v2_14, dp);
            dp = fma(go0_15, v2_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k2_0, g0_0);
            g0_1 = fma(ds, k2_1, g0_1);
            g0_2 = fma(ds, k2_2, g0_2);
            g0_3 = fma(ds, k2_3, g0_3);
            g0_4 = fma(ds, k2_4, g0_4);
            g0_5 = fma(ds, k2_5, g0_5);
            g0_6 = fma(ds, k2_6, g0_6);
            g0_7 = fma(ds, k2_7, g0_7);
            g0_8 = fma(ds, k2_8, g0_8);
            g0_9 = fma(ds, k2_9, g0_9);
            g0_10 = fma(ds, k2_10, g0_10);
            g0_11 = fma(ds, k2_11, g0_11);
            g0_12 = fma(ds, k2_12, g0_12);
            g0_13 = fma(ds, k2_13, g0_13);
            g0_14 = fma(ds, k2_14, g0_14);
            g0_15 = fma(ds, k2_15, g0_15);
        }
        {
            var sv = qq1_0 * k2_0;
            sv = fma(qq1_1, k2_1, sv);
            sv = fma(qq1_2, k2_2, sv);
            sv = fma(qq1_3, k2_3, sv);
            sv = fma(qq1_4, k2_4, sv);
            sv = fma(qq1_5, k2_5, sv);
            sv = fma(qq1_6, k2_6, sv);
            sv = fma(qq1_7, k2_7, sv);
            sv = fma(qq1_8, k2_8, sv);
            sv = fma(qq1_9, k2_9, sv);
            sv = fma(qq1_10, k2_10, sv);
            sv = fma(qq1_11, k2_11, sv);
            sv = fma(qq1_12, k2_12, sv);
            sv = fma(qq1_13, k2_13, sv);
            sv = fma(qq1_14, k2_14, sv);
            sv = fma(qq1_15, k2_15, sv);
            var dp = go1_0 * v2_0;
            dp = fma(go1_1, v2_1, dp);
            dp = fma(go1_2, v2_2, dp);
            dp = fma(go1_3, v2_3, dp);
            dp = fma(go1_4, v2_4, dp);
            dp = fma(go1_5, v2_5, dp);
            dp = fma(go1_6, v2_6, dp);
            dp = fma(go1_7, v2_7, dp);
            dp = fma(go1_8, v2_8, dp);
            dp = fma(go1_9, v2_9, dp);
            dp = fma(go1_10, v2_10, dp);
            dp = fma(go1_11, v2_11, dp);
            dp = fma(go1_12, v2_12, dp);
            dp = fma(go1_13, v2_13, dp);
            dp = fma(go1_14, v2_14, dp);
            dp = fma(go1_15, v2_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 2u >= p.s || (CAUSAL == 1u && s0 + 2u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k2_0, g1_0);
            g1_1 = fma(ds, k2_1, g1_1);
            g1_2 = fma(ds, k2_2, g1_2);
            g1_3 = fma(ds, k2_3, g1_3);
            g1_4 = fma(ds, k2_4, g1_4);
            g1_5 = fma(ds, k2_5, g1_5);
            g1_6 = fma(ds, k2_6, g1_6);
            g1_7 = fma(ds, k2_7, g1_7);
            g1_8 = fma(ds, k2_8, g1_8);
            g1_9 = fma(ds, k2_9, g1_9);
            g1_10 = fma(ds, k2_10, g1_10);
            g1_11 = fma(ds, k2_11, g1_11);
            g1_12 = fma(ds, k2_12, g1_12);
            g1_13 = fma(ds, k2_13, g1_13);
            g1_14 = fma(ds, k2_14, g1_14);
            g1_15 = fma(ds, k2_15, g1_15);
        }
        let k3_0 = subgroupBroadcast(kl0, 3u);
        let v3_0 = subgroupBroadcast(vl0, 3u);
        let k3_1 = subgroupBroadcast(kl1, 3u);
        let v3_1 = subgroupBroadcast(vl1, 3u);
        let k3_2 = subgroupBroadcast(kl2, 3u);
        let v3_2 = subgroupBroadcast(vl2, 3u);
        let k3_3 = subgroupBroadcast(kl3, 3u);
        let v3_3 = subgroupBroadcast(vl3, 3u);
        let k3_4 = subgroupBroadcast(kl4, 3u);
        let v3_4 = subgroupBroadcast(vl4, 3u);
        let k3_5 = subgroupBroadcast(kl5, 3u);
        let v3_5 = subgroupBroadcast(vl5, 3u);
        let k3_6 = subgroupBroadcast(kl6, 3u);
        let v3_6 = subgroupBroadcast(vl6, 3u);
        let k3_7 = subgroupBroadcast(kl7, 3u);
        let v3_7 = subgroupBroadcast(vl7, 3u);
        let k3_8 = subgroupBroadcast(kl8, 3u);
        let v3_8 = subgroupBroadcast(vl8, 3u);
        let k3_9 = subgroupBroadcast(kl9, 3u);
        let v3_9 = subgroupBroadcast(vl9, 3u);
        let k3_10 = subgroupBroadcast(kl10, 3u);
        let v3_10 = subgroupBroadcast(vl10, 3u);
        let k3_11 = subgroupBroadcast(kl11, 3u);
        let v3_11 = subgroupBroadcast(vl11, 3u);
        let k3_12 = subgroupBroadcast(kl12, 3u);
        let v3_12 = subgroupBroadcast(vl12, 3u);
        let k3_13 = subgroupBroadcast(kl13, 3u);
        let v3_13 = subgroupBroadcast(vl13, 3u);
        let k3_14 = subgroupBroadcast(kl14, 3u);
        let v3_14 = subgroupBroadcast(vl14, 3u);
        let k3_15 = subgroupBroadcast(kl15, 3u);
        let v3_15 = subgroupBroadcast(vl15, 3u);
        {
            var sv = qq0_0 * k3_0;
            sv = fma(qq0_1, k3_1, sv);
            sv = fma(qq0_2, k3_2, sv);
            sv = fma(qq0_3, k3_3, sv);
            sv = fma(qq0_4, k3_4, sv);
            sv = fma(qq0_5, k3_5, sv);
            sv = fma(qq0_6, k3_6, sv);
            sv = fma(qq0_7, k3_7, sv);
            sv = fma(qq0_8, k3_8, sv);
            sv = fma(qq0_9, k3_9, sv);
            sv = fma(qq0_10, k3_10, sv);
            sv = fma(qq0_11, k3_11, sv);
            sv = fma(qq0_12, k3_12, sv);
            sv = fma(qq0_13, k3_13, sv);
            sv = fma(qq0_14, k3_14, sv);
            sv = fma(qq0_15, k3_15, sv);
            var dp = go0_0 * v3_0;
            dp = fma(go0_1, v3_1, dp);
            dp = fma(go0_2, v3_2, dp);
            dp = fma(go0_3, v3_3, dp);
            dp = fma(go0_4, v3_4, dp);
            dp = fma(go0_5, v3_5, dp);
            dp = fma(go0_6, v3_6, dp);
            dp = fma(go0_7, v3_7, dp);
            dp = fma(go0_8, v3_8, dp);
            dp = fma(go0_9, v3_9, dp);
            dp = fma(go0_10, v3_10, dp);
            dp = fma(go0_11, v3_11, dp);
            dp = fma(go0_12, v3_12, dp);
            dp = fma(go0_13, v3_13, dp);
            dp = fma(go0_14, v3_14, dp);
            dp = fma(go0_15, v3_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k3_0, g0_0);
            g0_1 = fma(ds, k3_1, g0_1);
            g0_2 = fma(ds, k3_2, g0_2);
            g0_3 = fma(ds, k3_3, g0_3);
            g0_4 = fma(ds, k3_4, g0_4);
            g0_5 = fma(ds, k3_5, g0_5);
            g0_6 = fma(ds, k3_6, g0_6);
            g0_7 = fma(ds, k3_7, g0_7);
            g0_8 = fma(ds, k3_8, g0_8);
            g0_9 = fma(ds, k3_9, g0_9);
            g0_10 = fma(ds, k3_10, g0_10);
            g0_11 = fma(ds, k3_11, g0_11);
            g0_12 = fma(ds, k3_12, g0_12);
            g0_13 = fma(ds, k3_13, g0_13);
            g0_14 = fma(ds, k3_14, g0_14);
            g0_15 = fma(ds, k3_15, g0_15);
        }
        {
            var sv = qq1_0 * k3_0;
            sv = fma(qq1_1, k3_1, sv);
            sv = fma(qq1_2, k3_2, sv);
            sv = fma(qq1_3, k3_3, sv);
            sv = fma(qq1_4, k3_4, sv);
            sv = fma(qq1_5, k3_5, sv);
            sv = fma(qq1_6, k3_6, sv);
            sv = fma(qq1_7, k3_7, sv);
            sv = fma(qq1_8, k3_8, sv);
            sv = fma(qq1_9, k3_9, sv);
            sv = fma(qq1_10, k3_10, sv);
            sv = fma(qq1_11, k3_11, sv);
            sv = fma(qq1_12, k3_12, sv);
            sv = fma(qq1_13, k3_13, sv);
            sv = fma(qq1_14, k3_14, sv);
            sv = fma(qq1_15, k3_15, sv);
            var dp = go1_0 * v3_0;
            dp = fma(go1_1, v3_1, dp);
            dp = fma(go1_2, v3_2, dp);
            dp = fma(go1_3, v3_3, dp);
            dp = fma(go1_4, v3_4, dp);
            dp = fma(go1_5, v3_5, dp);
            dp = fma(go1_6, v3_6, dp);
            dp = fma(go1_7, v3_7, dp);
            dp = fma(go1_8, v3_8, dp);
            dp = fma(go1_9, v3_9, dp);
            dp = fma(go1_10, v3_10, dp);
            dp = fma(go1_11, v3_11, dp);
            dp = fma(go1_12, v3_12, dp);
            dp = fma(go1_13, v3_13, dp);
            dp = fma(go1_14, v3_14, dp);
            dp = fma(go1_15, v3_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 3u >= p.s || (CAUSAL == 1u && s0 + 3u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k3_0, g1_0);
            g1_1 = fma(ds, k3_1, g1_1);
            g1_2 = fma(ds, k3_2, g1_2);
            g1_3 = fma(ds, k3_3, g1_3);
            g1_4 = fma(ds, k3_4, g1_4);
            g1_5 = fma(ds, k3_5, g1_5);
            g1_6 = fma(ds, k3_6, g1_6);
            g1_7 = fma(ds, k3_7, g1_7);
            g1_8 = fma(ds, k3_8, g1_8);
            g1_9 = fma(ds, k3_9, g1_9);
            g1_10 = fma(ds, k3_10, g1_10);
            g1_11 = fma(ds, k3_11, g1_11);
            g1_12 = fma(ds, k3_12, g1_12);
            g1_13 = fma(ds, k3_13, g1_13);
            g1_14 = fma(ds, k3_14, g1_14);
            g1_15 = fma(ds, k3_15, g1_15);
        }
        let k4_0 = subgroupBroadcast(kl0, 4u);
        let v4_0 = subgroupBroadcast(vl0, 4u);
        let k4_1 = subgroupBroadcast(kl1, 4u);
        let v4_1 = subgroupBroadcast(vl1, 4u);
        let k4_2 = subgroupBroadcast(kl2, 4u);
        let v4_2 = subgroupBroadcast(vl2, 4u);
        let k4_3 = subgroupBroadcast(kl3, 4u);
        let v4_3 = subgroupBroadcast(vl3, 4u);
        let k4_4 = subgroupBroadcast(kl4, 4u);
        let v4_4 = subgroupBroadcast(vl4, 4u);
        let k4_5 = subgroupBroadcast(kl5, 4u);
        let v4_5 = subgroupBroadcast(vl5, 4u);
        let k4_6 = subgroupBroadcast(kl6, 4u);
        let v4_6 = subgroupBroadcast(vl6, 4u);
        let k4_7 = subgroupBroadcast(kl7, 4u);
        let v4_7 = subgroupBroadcast(vl7, 4u);
        let k4_8 = subgroupBroadcast(kl8, 4u);
        let v4_8 = subgroupBroadcast(vl8, 4u);
        let k4_9 = subgroupBroadcast(kl9, 4u);
        let v4_9 = subgroupBroadcast(vl9, 4u);
        let k4_10 = subgroupBroadcast(kl10, 4u);
        let v4_10 = subgroupBroadcast(vl10, 4u);
        let k4_11 = subgroupBroadcast(kl11, 4u);
        let v4_11 = subgroupBroadcast(vl11, 4u);
        let k4_12 = subgroupBroadcast(kl12, 4u);
        let v4_12 = subgroupBroadcast(vl12, 4u);
        let k4_13 = subgroupBroadcast(kl13, 4u);
        let v4_13 = subgroupBroadcast(vl13, 4u);
        let k4_14 = subgroupBroadcast(kl14, 4u);
        let v4_14 = subgroupBroadcast(vl14, 4u);
        let k4_15 = subgroupBroadcast(kl15, 4u);
        let v4_15 = subgroupBroadcast(vl15, 4u);
        {
            var sv = qq0_0 * k4_0;
            sv = fma(qq0_1, k4_1, sv);
            sv = fma(qq0_2, k4_2, sv);
            sv = fma(qq0_3, k4_3, sv);
            sv = fma(qq0_4, k4_4, sv);
            sv = fma(qq0_5, k4_5, sv);
            sv = fma(qq0_6, k4_6, sv);
            sv = fma(qq0_7, k4_7, sv);
            sv = fma(qq0_8, k4_8, sv);
            sv = fma(qq0_9, k4_9, sv);
            sv = fma(qq0_10, k4_10, sv);
            sv = fma(qq0_11, k4_11, sv);
            sv = fma(qq0_12, k4_12, sv);
            sv = fma(qq0_13, k4_13, sv);
            sv = fma(qq0_14, k4_14, sv);
            sv = fma(qq0_15, k4_15, sv);
            var dp = go0_0 * v4_0;
            dp = fma(go0_1, v4_1, dp);
            dp = fma(go0_2, v4_2, dp);
            dp = fma(go0_3, v4_3, dp);
            dp = fma(go0_4, v4_4, dp);
            dp = fma(go0_5, v4_5, dp);
            dp = fma(go0_6, v4_6, dp);
            dp = fma(go0_7, v4_7, dp);
            dp = fma(go0_8, v4_8, dp);
            dp = fma(go0_9, v4_9, dp);
            dp = fma(go0_10, v4_10, dp);
            dp = fma(go0_11, v4_11, dp);
            dp = fma(go0_12, v4_12, dp);
            dp = fma(go0_13, v4_13, dp);
            dp = fma(go0_14, v4_14, dp);
            dp = fma(go0_15, v4_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k4_0, g0_0);
            g0_1 = fma(ds, k4_1, g0_1);
            g0_2 = fma(ds, k4_2, g0_2);
            g0_3 = fma(ds, k4_3, g0_3);
            g0_4 = fma(ds, k4_4, g0_4);
            g0_5 = fma(ds, k4_5, g0_5);
            g0_6 = fma(ds, k4_6, g0_6);
            g0_7 = fma(ds, k4_7, g0_7);
            g0_8 = fma(ds, k4_8, g0_8);
            g0_9 = fma(ds, k4_9, g0_9);
            g0_10 = fma(ds, k4_10, g0_10);
            g0_11 = fma(ds, k4_11, g0_11);
            g0_12 = fma(ds, k4_12, g0_12);
            g0_13 = fma(ds, k4_13, g0_13);
            g0_14 = fma(ds, k4_14, g0_14);
            g0_15 = fma(ds, k4_15, g0_15);
        }
        {
            var sv = qq1_0 * k4_0;
            sv = fma(qq1_1, k4_1, sv);
            sv = fma(qq1_2, k4_2, sv);
            sv = fma(qq1_3, k4_3, sv);
            sv = fma(qq1_4, k4_4, sv);
            sv = fma(qq1_5, k4_5, sv);
            sv = fma(qq1_6, k4_6, sv);
            sv = fma(qq1_7, k4_7, sv);
            sv = fma(qq1_8, k4_8, sv);
            sv = fma(qq1_9, k4_9, sv);
            sv = fma(qq1_10, k4_10, sv);
            sv = fma(qq1_11, k4_11, sv);
            sv = fma(qq1_12, k4_12, sv);
            sv = fma(qq1_13, k4_13, sv);
            sv = fma(qq1_14, k4_14, sv);
            sv = fma(qq1_15, k4_15, sv);
            var dp = go1_0 * v4_0;
            dp = fma(go1_1, v4_1, dp);
            dp = fma(go1_2, v4_2, dp);
            dp = fma(go1_3, v4_3, dp);
            dp = fma(go1_4, v4_4, dp);
            dp = fma(go1_5, v4_5, dp);
            dp = fma(go1_6, v4_6, dp);
            dp = fma(go1_7, v4_7, dp);
            dp = fma(go1_8, v4_8, dp);
            dp = fma(go1_9, v4_9, dp);
            dp = fma(go1_10, v4_10, dp);
            dp = fma(go1_11, v4_11, dp);
            dp = fma(go1_12, v4_12, dp);
            dp = fma(go1_13, v4_13, dp);
            dp = fma(go1_14, v4_14, dp);
            dp = fma(go1_15, v4_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 4u >= p.s || (CAUSAL == 1u && s0 + 4u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k4_0, g1_0);
            g1_1 = fma(ds, k4_1, g1_1);
            g1_2 = fma(ds, k4_2, g1_2);
            g1_3 = fma(ds, k4_3, g1_3);
            g1_4 = fma(ds, k4_4, g1_4);
            g1_5 = fma(ds, k4_5, g1_5);
            g1_6 = fma(ds, k4_6, g1_6);
            g1_7 = fma(ds, k4_7, g1_7);
            g1_8 = fma(ds, k4_8, g1_8);
            g1_9 = fma(ds, k4_9, g1_9);
            g1_10 = fma(ds, k4_10, g1_10);
            g1_11 = fma(ds, k4_11, g1_11);
            g1_12 = fma(ds, k4_12, g1_12);
            g1_13 = fma(ds, k4_13, g1_13);
            g1_14 = fma(ds, k4_14, g1_14);
            g1_15 = fma(ds, k4_15, g1_15);
        }
        let k5_0 = subgroupBroadcast(kl0, 5u);
        let v5_0 = subgroupBroadcast(vl0, 5u);
        let k5_1 = subgroupBroadcast(kl1, 5u);
        let v5_1 = subgroupBroadcast(vl1, 5u);
        let k5_2 = subgroupBroadcast(kl2, 5u);
        let v5_2 = subgroupBroadcast(vl2, 5u);
        let k5_3 = subgroupBroadcast(kl3, 5u);
        let v5_3 = subgroupBroadcast(vl3, 5u);
        let k5_4 = subgroupBroadcast(kl4, 5u);
        let v5_4 = subgroupBroadcast(vl4, 5u);
        let k5_5 = subgroupBroadcast(kl5, 5u);
        let v5_5 = subgroupBroadcast(vl5, 5u);
        let k5_6 = subgroupBroadcast(kl6, 5u);
        let v5_6 = subgroupBroadcast(vl6, 5u);
        let k5_7 = subgroupBroadcast(kl7, 5u);
        let v5_7 = subgroupBroadcast(vl7, 5u);
        let k5_8 = subgroupBroadcast(kl8, 5u);
        let v5_8 = subgroupBroadcast(vl8, 5u);
        let k5_9 = subgroupBroadcast(kl9, 5u);
        let v5_9 = subgroupBroadcast(vl9, 5u);
        let k5_10 = subgroupBroadcast(kl10, 5u);
        let v5_10 = subgroupBroadcast(vl10, 5u);
        let k5_11 = subgroupBroadcast(kl11, 5u);
        let v5_11 = subgroupBroadcast(vl11, 5u);
        let k5_12 = subgroupBroadcast(kl12, 5u);
        let v5_12 = subgroupBroadcast(vl12, 5u);
        let k5_13 = subgroupBroadcast(kl13, 5u);
        let v5_13 = subgroupBroadcast(vl13, 5u);
        let k5_14 = subgroupBroadcast(kl14, 5u);
        let v5_14 = subgroupBroadcast(vl14, 5u);
        let k5_15 = subgroupBroadcast(kl15, 5u);
        let v5_15 = subgroupBroadcast(vl15, 5u);
        {
            var sv = qq0_0 * k5_0;
            sv = fma(qq0_1, k5_1, sv);
            sv = fma(qq0_2, k5_2, sv);
            sv = fma(qq0_3, k5_3, sv);
            sv = fma(qq0_4, k5_4, sv);
            sv = fma(qq0_5, k5_5, sv);
            sv = fma(qq0_6, k5_6, sv);
            sv = fma(qq0_7, k5_7, sv);
            sv = fma(qq0_8, k5_8, sv);
            sv = fma(qq0_9, k5_9, sv);
            sv = fma(qq0_10, k5_10, sv);
            sv = fma(qq0_11, k5_11, sv);
            sv = fma(qq0_12, k5_12, sv);
            sv = fma(qq0_13, k5_13, sv);
            sv = fma(qq0_14, k5_14, sv);
            sv = fma(qq0_15, k5_15, sv);
            var dp = go0_0 * v5_0;
            dp = fma(go0_1, v5_1, dp);
            dp = fma(go0_2, v5_2, dp);
            dp = fma(go0_3, v5_3, dp);
            dp = fma(go0_4, v5_4, dp);
            dp = fma(go0_5, v5_5, dp);
            dp = fma(go0_6, v5_6, dp);
            dp = fma(go0_7, v5_7, dp);
            dp = fma(go0_8, v5_8, dp);
            dp = fma(go0_9, v5_9, dp);
            dp = fma(go0_10, v5_10, dp);
            dp = fma(go0_11, v5_11, dp);
            dp = fma(go0_12, v5_12, dp);
            dp = fma(go0_13, v5_13, dp);
            dp = fma(go0_14, v5_14, dp);
            dp = fma(go0_15, v5_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k5_0, g0_0);
            g0_1 = fma(ds, k5_1, g0_1);
            g0_2 = fma(ds, k5_2, g0_2);
            g0_3 = fma(ds, k5_3, g0_3);
            g0_4 = fma(ds, k5_4, g0_4);
            g0_5 = fma(ds, k5_5, g0_5);
            g0_6 = fma(ds, k5_6, g0_6);
            g0_7 = fma(ds, k5_7, g0_7);
            g0_8 = fma(ds, k5_8, g0_8);
            g0_9 = fma(ds, k5_9, g0_9);
            g0_10 = fma(ds, k5_10, g0_10);
            g0_11 = fma(ds, k5_11, g0_11);
            g0_12 = fma(ds, k5_12, g0_12);
            g0_13 = fma(ds, k5_13, g0_13);
            g0_14 = fma(ds, k5_14, g0_14);
            g0_15 = fma(ds, k5_15, g0_15);
        }
        {
            var sv = qq1_0 * k5_0;
            sv = fma(qq1_1, k5_1, sv);
            sv = fma(qq1_2, k5_2, sv);
            sv = fma(qq1_3, k5_3, sv);
            sv = fma(qq1_4, k5_4, sv);
            sv = fma(qq1_5, k5_5, sv);
            sv = fma(qq1_6, k5_6, sv);
            sv = fma(qq1_7, k5_7, sv);
            sv = fma(qq1_8, k5_8, sv);
            sv = fma(qq1_9, k5_9, sv);
            sv = fma(qq1_10, k5_10, sv);
            sv = fma(qq1_11, k5_11, sv);
            sv = fma(qq1_12, k5_12, sv);
            sv = fma(qq1_13, k5_13, sv);
            sv = fma(qq1_14, k5_14, sv);
            sv = fma(qq1_15, k5_15, sv);
            var dp = go1_0 * v5_0;
            dp = fma(go1_1, v5_1, dp);
            dp = fma(go1_2, v5_2, dp);
            dp = fma(go1_3, v5_3, dp);
            dp = fma(go1_4, v5_4, dp);
            dp = fma(go1_5, v5_5, dp);
            dp = fma(go1_6, v5_6, dp);
            dp = fma(go1_7, v5_7, dp);
            dp = fma(go1_8, v5_8, dp);
            dp = fma(go1_9, v5_9, dp);
            dp = fma(go1_10, v5_10, dp);
            dp = fma(go1_11, v5_11, dp);
            dp = fma(go1_12, v5_12, dp);
            dp = fma(go1_13, v5_13, dp);
            dp = fma(go1_14, v5_14, dp);
            dp = fma(go1_15, v5_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 5u >= p.s || (CAUSAL == 1u && s0 + 5u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k5_0, g1_0);
            g1_1 = fma(ds, k5_1, g1_1);
            g1_2 = fma(ds, k5_2, g1_2);
            g1_3 = fma(ds, k5_3, g1_3);
            g1_4 = fma(ds, k5_4, g1_4);
            g1_5 = fma(ds, k5_5, g1_5);
            g1_6 = fma(ds, k5_6, g1_6);
            g1_7 = fma(ds, k5_7, g1_7);
            g1_8 = fma(ds, k5_8, g1_8);
            g1_9 = fma(ds, k5_9, g1_9);
            g1_10 = fma(ds, k5_10, g1_10);
            g1_11 = fma(ds, k5_11, g1_11);
            g1_12 = fma(ds, k5_12, g1_12);
            g1_13 = fma(ds, k5_13, g1_13);
            g1_14 = fma(ds, k5_14, g1_14);
            g1_15 = fma(ds, k5_15, g1_15);
        }
        let k6_0 = subgroupBroadcast(kl0, 6u);
        let v6_0 = subgroupBroadcast(vl0, 6u);
        let k6_1 = subgroupBroadcast(kl1, 6u);
        let v6_1 = subgroupBroadcast(vl1, 6u);
        let k6_2 = subgroupBroadcast(kl2, 6u);
        let v6_2 = subgroupBroadcast(vl2, 6u);
        let k6_3 = subgroupBroadcast(kl3, 6u);
        let v6_3 = subgroupBroadcast(vl3, 6u);
        let k6_4 = subgroupBroadcast(kl4, 6u);
        let v6_4 = subgroupBroadcast(vl4, 6u);
        let k6_5 = subgroupBroadcast(kl5, 6u);
        let v6_5 = subgroupBroadcast(vl5, 6u);
        let k6_6 = subgroupBroadcast(kl6, 6u);
        let v6_6 = subgroupBroadcast(vl6, 6u);
        let k6_7 = subgroupBroadcast(kl7, 6u);
        let v6_7 = subgroupBroadcast(vl7, 6u);
        let k6_8 = subgroupBroadcast(kl8, 6u);
        let v6_8 = subgroupBroadcast(vl8, 6u);
        let k6_9 = subgroupBroadcast(kl9, 6u);
        let v6_9 = subgroupBroadcast(vl9, 6u);
        let k6_10 = subgroupBroadcast(kl10, 6u);
        let v6_10 = subgroupBroadcast(vl10, 6u);
        let k6_11 = subgroupBroadcast(kl11, 6u);
        let v6_11 = subgroupBroadcast(vl11, 6u);
        let k6_12 = subgroupBroadcast(kl12, 6u);
        let v6_12 = subgroupBroadcast(vl12, 6u);
        let k6_13 = subgroupBroadcast(kl13, 6u);
        let v6_13 = subgroupBroadcast(vl13, 6u);
        let k6_14 = subgroupBroadcast(kl14, 6u);
        let v6_14 = subgroupBroadcast(vl14, 6u);
        let k6_15 = subgroupBroadcast(kl15, 6u);
        let v6_15 = subgroupBroadcast(vl15, 6u);
        {
            var sv = qq0_0 * k6_0;
            sv = fma(qq0_1, k6_1, sv);
            sv = fma(qq0_2, k6_2, sv);
            sv = fma(qq0_3, k6_3, sv);
            sv = fma(qq0_4, k6_4, sv);
            sv = fma(qq0_5, k6_5, sv);
            sv = fma(qq0_6, k6_6, sv);
            sv = fma(qq0_7, k6_7, sv);
            sv = fma(qq0_8, k6_8, sv);
            sv = fma(qq0_9, k6_9, sv);
            sv = fma(qq0_10, k6_10, sv);
            sv = fma(qq0_11, k6_11, sv);
            sv = fma(qq0_12, k6_12, sv);
            sv = fma(qq0_13, k6_13, sv);
            sv = fma(qq0_14, k6_14, sv);
            sv = fma(qq0_15, k6_15, sv);
            var dp = go0_0 * v6_0;
            dp = fma(go0_1, v6_1, dp);
            dp = fma(go0_2, v6_2, dp);
            dp = fma(go0_3, v6_3, dp);
            dp = fma(go0_4, v6_4, dp);
            dp = fma(go0_5, v6_5, dp);
            dp = fma(go0_6, v6_6, dp);
            dp = fma(go0_7, v6_7, dp);
            dp = fma(go0_8, v6_8, dp);
            dp = fma(go0_9, v6_9, dp);
            dp = fma(go0_10, v6_10, dp);
            dp = fma(go0_11, v6_11, dp);
            dp = fma(go0_12, v6_12, dp);
            dp = fma(go0_13, v6_13, dp);
            dp = fma(go0_14, v6_14, dp);
            dp = fma(go0_15, v6_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k6_0, g0_0);
            g0_1 = fma(ds, k6_1, g0_1);
            g0_2 = fma(ds, k6_2, g0_2);
            g0_3 = fma(ds, k6_3, g0_3);
            g0_4 = fma(ds, k6_4, g0_4);
            g0_5 = fma(ds, k6_5, g0_5);
            g0_6 = fma(ds, k6_6, g0_6);
            g0_7 = fma(ds, k6_7, g0_7);
            g0_8 = fma(ds, k6_8, g0_8);
            g0_9 = fma(ds, k6_9, g0_9);
            g0_10 = fma(ds, k6_10, g0_10);
            g0_11 = fma(ds, k6_11, g0_11);
            g0_12 = fma(ds, k6_12, g0_12);
            g0_13 = fma(ds, k6_13, g0_13);
            g0_14 = fma(ds, k6_14, g0_14);
            g0_15 = fma(ds, k6_15, g0_15);
        }
        {
            var sv = qq1_0 * k6_0;
            sv = fma(qq1_1, k6_1, sv);
            sv = fma(qq1_2, k6_2, sv);
            sv = fma(qq1_3, k6_3, sv);
            sv = fma(qq1_4, k6_4, sv);
            sv = fma(qq1_5, k6_5, sv);
            sv = fma(qq1_6, k6_6, sv);
            sv = fma(qq1_7, k6_7, sv);
            sv = fma(qq1_8, k6_8, sv);
            sv = fma(qq1_9, k6_9, sv);
            sv = fma(qq1_10, k6_10, sv);
            sv = fma(qq1_11, k6_11, sv);
            sv = fma(qq1_12, k6_12, sv);
            sv = fma(qq1_13, k6_13, sv);
            sv = fma(qq1_14, k6_14, sv);
            sv = fma(qq1_15, k6_15, sv);
            var dp = go1_0 * v6_0;
            dp = fma(go1_1, v6_1, dp);
            dp = fma(go1_2, v6_2, dp);
            dp = fma(go1_3, v6_3, dp);
            dp = fma(go1_4, v6_4, dp);
            dp = fma(go1_5, v6_5, dp);
            dp = fma(go1_6, v6_6, dp);
            dp = fma(go1_7, v6_7, dp);
            dp = fma(go1_8, v6_8, dp);
            dp = fma(go1_9, v6_9, dp);
            dp = fma(go1_10, v6_10, dp);
            dp = fma(go1_11, v6_11, dp);
            dp = fma(go1_12, v6_12, dp);
            dp = fma(go1_13, v6_13, dp);
            dp = fma(go1_14, v6_14, dp);
            dp = fma(go1_15, v6_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 6u >= p.s || (CAUSAL == 1u && s0 + 6u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k6_0, g1_0);
            g1_1 = fma(ds, k6_1, g1_1);
            g1_2 = fma(ds, k6_2, g1_2);
            g1_3 = fma(ds, k6_3, g1_3);
            g1_4 = fma(ds, k6_4, g1_4);
            g1_5 = fma(ds, k6_5, g1_5);
            g1_6 = fma(ds, k6_6, g1_6);
            g1_7 = fma(ds, k6_7, g1_7);
            g1_8 = fma(ds, k6_8, g1_8);
            g1_9 = fma(ds, k6_9, g1_9);
            g1_10 = fma(ds, k6_10, g1_10);
            g1_11 = fma(ds, k6_11, g1_11);
            g1_12 = fma(ds, k6_12, g1_12);
            g1_13 = fma(ds, k6_13, g1_13);
            g1_14 = fma(ds, k6_14, g1_14);
            g1_15 = fma(ds, k6_15, g1_15);
        }
        let k7_0 = subgroupBroadcast(kl0, 7u);
        let v7_0 = subgroupBroadcast(vl0, 7u);
        let k7_1 = subgroupBroadcast(kl1, 7u);
        let v7_1 = subgroupBroadcast(vl1, 7u);
        let k7_2 = subgroupBroadcast(kl2, 7u);
        let v7_2 = subgroupBroadcast(vl2, 7u);
        let k7_3 = subgroupBroadcast(kl3, 7u);
        let v7_3 = subgroupBroadcast(vl3, 7u);
        let k7_4 = subgroupBroadcast(kl4, 7u);
        let v7_4 = subgroupBroadcast(vl4, 7u);
        let k7_5 = subgroupBroadcast(kl5, 7u);
        let v7_5 = subgroupBroadcast(vl5, 7u);
        let k7_6 = subgroupBroadcast(kl6, 7u);
        let v7_6 = subgroupBroadcast(vl6, 7u);
        let k7_7 = subgroupBroadcast(kl7, 7u);
        let v7_7 = subgroupBroadcast(vl7, 7u);
        let k7_8 = subgroupBroadcast(kl8, 7u);
        let v7_8 = subgroupBroadcast(vl8, 7u);
        let k7_9 = subgroupBroadcast(kl9, 7u);
        let v7_9 = subgroupBroadcast(vl9, 7u);
        let k7_10 = subgroupBroadcast(kl10, 7u);
        let v7_10 = subgroupBroadcast(vl10, 7u);
        let k7_11 = subgroupBroadcast(kl11, 7u);
        let v7_11 = subgroupBroadcast(vl11, 7u);
        let k7_12 = subgroupBroadcast(kl12, 7u);
        let v7_12 = subgroupBroadcast(vl12, 7u);
        let k7_13 = subgroupBroadcast(kl13, 7u);
        let v7_13 = subgroupBroadcast(vl13, 7u);
        let k7_14 = subgroupBroadcast(kl14, 7u);
        let v7_14 = subgroupBroadcast(vl14, 7u);
        let k7_15 = subgroupBroadcast(kl15, 7u);
        let v7_15 = subgroupBroadcast(vl15, 7u);
        {
            var sv = qq0_0 * k7_0;
            sv = fma(qq0_1, k7_1, sv);
            sv = fma(qq0_2, k7_2, sv);
            sv = fma(qq0_3, k7_3, sv);
            sv = fma(qq0_4, k7_4, sv);
            sv = fma(qq0_5, k7_5, sv);
            sv = fma(qq0_6, k7_6, sv);
            sv = fma(qq0_7, k7_7, sv);
            sv = fma(qq0_8, k7_8, sv);
            sv = fma(qq0_9, k7_9, sv);
            sv = fma(qq0_10, k7_10, sv);
            sv = fma(qq0_11, k7_11, sv);
            sv = fma(qq0_12, k7_12, sv);
            sv = fma(qq0_13, k7_13, sv);
            sv = fma(qq0_14, k7_14, sv);
            sv = fma(qq0_15, k7_15, sv);
            var dp = go0_0 * v7_0;
            dp = fma(go0_1, v7_1, dp);
            dp = fma(go0_2, v7_2, dp);
            dp = fma(go0_3, v7_3, dp);
            dp = fma(go0_4, v7_4, dp);
            dp = fma(go0_5, v7_5, dp);
            dp = fma(go0_6, v7_6, dp);
            dp = fma(go0_7, v7_7, dp);
            dp = fma(go0_8, v7_8, dp);
            dp = fma(go0_9, v7_9, dp);
            dp = fma(go0_10, v7_10, dp);
            dp = fma(go0_11, v7_11, dp);
            dp = fma(go0_12, v7_12, dp);
            dp = fma(go0_13, v7_13, dp);
            dp = fma(go0_14, v7_14, dp);
            dp = fma(go0_15, v7_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc0)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            g0_0 = fma(ds, k7_0, g0_0);
            g0_1 = fma(ds, k7_1, g0_1);
            g0_2 = fma(ds, k7_2, g0_2);
            g0_3 = fma(ds, k7_3, g0_3);
            g0_4 = fma(ds, k7_4, g0_4);
            g0_5 = fma(ds, k7_5, g0_5);
            g0_6 = fma(ds, k7_6, g0_6);
            g0_7 = fma(ds, k7_7, g0_7);
            g0_8 = fma(ds, k7_8, g0_8);
            g0_9 = fma(ds, k7_9, g0_9);
            g0_10 = fma(ds, k7_10, g0_10);
            g0_11 = fma(ds, k7_11, g0_11);
            g0_12 = fma(ds, k7_12, g0_12);
            g0_13 = fma(ds, k7_13, g0_13);
            g0_14 = fma(ds, k7_14, g0_14);
            g0_15 = fma(ds, k7_15, g0_15);
        }
        {
            var sv = qq1_0 * k7_0;
            sv = fma(qq1_1, k7_1, sv);
            sv = fma(qq1_2, k7_2, sv);
            sv = fma(qq1_3, k7_3, sv);
            sv = fma(qq1_4, k7_4, sv);
            sv = fma(qq1_5, k7_5, sv);
            sv = fma(qq1_6, k7_6, sv);
            sv = fma(qq1_7, k7_7, sv);
            sv = fma(qq1_8, k7_8, sv);
            sv = fma(qq1_9, k7_9, sv);
            sv = fma(qq1_10, k7_10, sv);
            sv = fma(qq1_11, k7_11, sv);
            sv = fma(qq1_12, k7_12, sv);
            sv = fma(qq1_13, k7_13, sv);
            sv = fma(qq1_14, k7_14, sv);
            sv = fma(qq1_15, k7_15, sv);
            var dp = go1_0 * v7_0;
            dp = fma(go1_1, v7_1, dp);
            dp = fma(go1_2, v7_2, dp);
            dp = fma(go1_3, v7_3, dp);
            dp = fma(go1_4, v7_4, dp);
            dp = fma(go1_5, v7_5, dp);
            dp = fma(go1_6, v7_6, dp);
            dp = fma(go1_7, v7_7, dp);
            dp = fma(go1_8, v7_8, dp);
            dp = fma(go1_9, v7_9, dp);
            dp = fma(go1_10, v7_10, dp);
            dp = fma(go1_11, v7_11, dp);
            dp = fma(go1_12, v7_12, dp);
            dp = fma(go1_13, v7_13, dp);
            dp = fma(go1_14, v7_14, dp);
            dp = fma(go1_15, v7_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (s0 + 7u >= p.s || (CAUSAL == 1u && s0 + 7u > lc1)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            g1_0 = fma(ds, k7_0, g1_0);
            g1_1 = fma(ds, k7_1, g1_1);
            g1_2 = fma(ds, k7_2, g1_2);
            g1_3 = fma(ds, k7_3, g1_3);
            g1_4 = fma(ds, k7_4, g1_4);
            g1_5 = fma(ds, k7_5, g1_5);
            g1_6 = fma(ds, k7_6, g1_6);
            g1_7 = fma(ds, k7_7, g1_7);
            g1_8 = fma(ds, k7_8, g1_8);
            g1_9 = fma(ds, k7_9, g1_9);
            g1_10 = fma(ds, k7_10, g1_10);
            g1_11 = fma(ds, k7_11, g1_11);
            g1_12 = fma(ds, k7_12, g1_12);
            g1_13 = fma(ds, k7_13, g1_13);
            g1_14 = fma(ds, k7_14, g1_14);
            g1_15 = fma(ds, k7_15, g1_15);
        }
    }
    if (lq0 < p.l) {
        out4[qi0 * 16u + 0u] = g0_0;
        out4[qi0 * 16u + 1u] = g0_1;
        out4[qi0 * 16u + 2u] = g0_2;
        out4[qi0 * 16u + 3u] = g0_3;
        out4[qi0 * 16u + 4u] = g0_4;
        out4[qi0 * 16u + 5u] = g0_5;
        out4[qi0 * 16u + 6u] = g0_6;
        out4[qi0 * 16u + 7u] = g0_7;
        out4[qi0 * 16u + 8u] = g0_8;
        out4[qi0 * 16u + 9u] = g0_9;
        out4[qi0 * 16u + 10u] = g0_10;
        out4[qi0 * 16u + 11u] = g0_11;
        out4[qi0 * 16u + 12u] = g0_12;
        out4[qi0 * 16u + 13u] = g0_13;
        out4[qi0 * 16u + 14u] = g0_14;
        out4[qi0 * 16u + 15u] = g0_15;
    }
    if (lq1 < p.l) {
        out4[qi1 * 16u + 0u] = g1_0;
        out4[qi1 * 16u + 1u] = g1_1;
        out4[qi1 * 16u + 2u] = g1_2;
        out4[qi1 * 16u + 3u] = g1_3;
        out4[qi1 * 16u + 4u] = g1_4;
        out4[qi1 * 16u + 5u] = g1_5;
        out4[qi1 * 16u + 6u] = g1_6;
        out4[qi1 * 16u + 7u] = g1_7;
        out4[qi1 * 16u + 8u] = g1_8;
        out4[qi1 * 16u + 9u] = g1_9;
        out4[qi1 * 16u + 10u] = g1_10;
        out4[qi1 * 16u + 11u] = g1_11;
        out4[qi1 * 16u + 12u] = g1_12;
        out4[qi1 * 16u + 13u] = g1_13;
        out4[qi1 * 16u + 14u] = g1_14;
        out4[qi1 * 16u + 15u] = g1_15;
    }
}

@compute @workgroup_size(8)
fn backward_kv_sg_16(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    if (bh >= p.b * p.h) { return; }
    let lane = lid.x;
    let r0 = wid.x * 16u;
    let sq0 = r0 + 0u + lane;
    let sc0 = min(sq0, p.s - 1u);
    let ki0 = bh * p.s + sc0;
    let kk0_0 = k4[ki0 * 16u + 0u] * p.scale;
    let vv0_0 = v4[ki0 * 16u + 0u];
    var dk0_0 = vec4<f32>(0.0);
    var dv0_0 = vec4<f32>(0.0);
    let kk0_1 = k4[ki0 * 16u + 1u] * p.scale;
    let vv0_1 = v4[ki0 * 16u + 1u];
    var dk0_1 = vec4<f32>(0.0);
    var dv0_1 = vec4<f32>(0.0);
    let kk0_2 = k4[ki0 * 16u + 2u] * p.scale;
    let vv0_2 = v4[ki0 * 16u + 2u];
    var dk0_2 = vec4<f32>(0.0);
    var dv0_2 = vec4<f32>(0.0);
    let kk0_3 = k4[ki0 * 16u + 3u] * p.scale;
    let vv0_3 = v4[ki0 * 16u + 3u];
    var dk0_3 = vec4<f32>(0.0);
    var dv0_3 = vec4<f32>(0.0);
    let kk0_4 = k4[ki0 * 16u + 4u] * p.scale;
    let vv0_4 = v4[ki0 * 16u + 4u];
    var dk0_4 = vec4<f32>(0.0);
    var dv0_4 = vec4<f32>(0.0);
    let kk0_5 = k4[ki0 * 16u + 5u] * p.scale;
    let vv0_5 = v4[ki0 * 16u + 5u];
    var dk0_5 = vec4<f32>(0.0);
    var dv0_5 = vec4<f32>(0.0);
    let kk0_6 = k4[ki0 * 16u + 6u] * p.scale;
    let vv0_6 = v4[ki0 * 16u + 6u];
    var dk0_6 = vec4<f32>(0.0);
    var dv0_6 = vec4<f32>(0.0);
    let kk0_7 = k4[ki0 * 16u + 7u] * p.scale;
    let vv0_7 = v4[ki0 * 16u + 7u];
    var dk0_7 = vec4<f32>(0.0);
    var dv0_7 = vec4<f32>(0.0);
    let kk0_8 = k4[ki0 * 16u + 8u] * p.scale;
    let vv0_8 = v4[ki0 * 16u + 8u];
    var dk0_8 = vec4<f32>(0.0);
    var dv0_8 = vec4<f32>(0.0);
    let kk0_9 = k4[ki0 * 16u + 9u] * p.scale;
    let vv0_9 = v4[ki0 * 16u + 9u];
    var dk0_9 = vec4<f32>(0.0);
    var dv0_9 = vec4<f32>(0.0);
    let kk0_10 = k4[ki0 * 16u + 10u] * p.scale;
    let vv0_10 = v4[ki0 * 16u + 10u];
    var dk0_10 = vec4<f32>(0.0);
    var dv0_10 = vec4<f32>(0.0);
    let kk0_11 = k4[ki0 * 16u + 11u] * p.scale;
    let vv0_11 = v4[ki0 * 16u + 11u];
    var dk0_11 = vec4<f32>(0.0);
    var dv0_11 = vec4<f32>(0.0);
    let kk0_12 = k4[ki0 * 16u + 12u] * p.scale;
    let vv0_12 = v4[ki0 * 16u + 12u];
    var dk0_12 = vec4<f32>(0.0);
    var dv0_12 = vec4<f32>(0.0);
    let kk0_13 = k4[ki0 * 16u + 13u] * p.scale;
    let vv0_13 = v4[ki0 * 16u + 13u];
    var dk0_13 = vec4<f32>(0.0);
    var dv0_13 = vec4<f32>(0.0);
    let kk0_14 = k4[ki0 * 16u + 14u] * p.scale;
    let vv0_14 = v4[ki0 * 16u + 14u];
    var dk0_14 = vec4<f32>(0.0);
    var dv0_14 = vec4<f32>(0.0);
    let kk0_15 = k4[ki0 * 16u + 15u] * p.scale;
    let vv0_15 = v4[ki0 * 16u + 15u];
    var dk0_15 = vec4<f32>(0.0);
    var dv0_15 = vec4<f32>(0.0);
    let sq1 = r0 + 8u + lane;
    let sc1 = min(sq1, p.s - 1u);
    let ki1 = bh * p.s + sc1;
    let kk1_0 = k4[ki1 * 16u + 0u] * p.scale;
    let vv1_0 = v4[ki1 * 16u + 0u];
    var dk1_0 = vec4<f32>(0.0);
    var dv1_0 = vec4<f32>(0.0);
    let kk1_1 = k4[ki1 * 16u + 1u] * p.scale;
    let vv1_1 = v4[ki1 * 16u + 1u];
    var dk1_1 = vec4<f32>(0.0);
    var dv1_1 = vec4<f32>(0.0);
    let kk1_2 = k4[ki1 * 16u + 2u] * p.scale;
    let vv1_2 = v4[ki1 * 16u + 2u];
    var dk1_2 = vec4<f32>(0.0);
    var dv1_2 = vec4<f32>(0.0);
    let kk1_3 = k4[ki1 * 16u + 3u] * p.scale;
    let vv1_3 = v4[ki1 * 16u + 3u];
    var dk1_3 = vec4<f32>(0.0);
    var dv1_3 = vec4<f32>(0.0);
    let kk1_4 = k4[ki1 * 16u + 4u] * p.scale;
    let vv1_4 = v4[ki1 * 16u + 4u];
    var dk1_4 = vec4<f32>(0.0);
    var dv1_4 = vec4<f32>(0.0);
    let kk1_5 = k4[ki1 * 16u + 5u] * p.scale;
    let vv1_5 = v4[ki1 * 16u + 5u];
    var dk1_5 = vec4<f32>(0.0);
    var dv1_5 = vec4<f32>(0.0);
    let kk1_6 = k4[ki1 * 16u + 6u] * p.scale;
    let vv1_6 = v4[ki1 * 16u + 6u];
    var dk1_6 = vec4<f32>(0.0);
    var dv1_6 = vec4<f32>(0.0);
    let kk1_7 = k4[ki1 * 16u + 7u] * p.scale;
    let vv1_7 = v4[ki1 * 16u + 7u];
    var dk1_7 = vec4<f32>(0.0);
    var dv1_7 = vec4<f32>(0.0);
    let kk1_8 = k4[ki1 * 16u + 8u] * p.scale;
    let vv1_8 = v4[ki1 * 16u + 8u];
    var dk1_8 = vec4<f32>(0.0);
    var dv1_8 = vec4<f32>(0.0);
    let kk1_9 = k4[ki1 * 16u + 9u] * p.scale;
    let vv1_9 = v4[ki1 * 16u + 9u];
    var dk1_9 = vec4<f32>(0.0);
    var dv1_9 = vec4<f32>(0.0);
    let kk1_10 = k4[ki1 * 16u + 10u] * p.scale;
    let vv1_10 = v4[ki1 * 16u + 10u];
    var dk1_10 = vec4<f32>(0.0);
    var dv1_10 = vec4<f32>(0.0);
    let kk1_11 = k4[ki1 * 16u + 11u] * p.scale;
    let vv1_11 = v4[ki1 * 16u + 11u];
    var dk1_11 = vec4<f32>(0.0);
    var dv1_11 = vec4<f32>(0.0);
    let kk1_12 = k4[ki1 * 16u + 12u] * p.scale;
    let vv1_12 = v4[ki1 * 16u + 12u];
    var dk1_12 = vec4<f32>(0.0);
    var dv1_12 = vec4<f32>(0.0);
    let kk1_13 = k4[ki1 * 16u + 13u] * p.scale;
    let vv1_13 = v4[ki1 * 16u + 13u];
    var dk1_13 = vec4<f32>(0.0);
    var dv1_13 = vec4<f32>(0.0);
    let kk1_14 = k4[ki1 * 16u + 14u] * p.scale;
    let vv1_14 = v4[ki1 * 16u + 14u];
    var dk1_14 = vec4<f32>(0.0);
    var dv1_14 = vec4<f32>(0.0);
    let kk1_15 = k4[ki1 * 16u + 15u] * p.scale;
    let vv1_15 = v4[ki1 * 16u + 15u];
    var dk1_15 = vec4<f32>(0.0);
    var dv1_15 = vec4<f32>(0.0);
    var lstart = 0u;
    if (CAUSAL == 1u) { lstart = r0; }
    for (var l0 = lstart; l0 < p.l; l0 += 8u) {
        let ql = bh * p.l + min(l0 + lane, p.l - 1u);
        let lsel = b6[2u * ql];
        let ddl = b6[2u * ql + 1u];
        let ql0 = q4[ql * 16u + 0u];
        let gl0 = o4[ql * 16u + 0u];
        let ql1 = q4[ql * 16u + 1u];
        let gl1 = o4[ql * 16u + 1u];
        let ql2 = q4[ql * 16u + 2u];
        let gl2 = o4[ql * 16u + 2u];
        let ql3 = q4[ql * 16u + 3u];
        let gl3 = o4[ql * 16u + 3u];
        let ql4 = q4[ql * 16u + 4u];
        let gl4 = o4[ql * 16u + 4u];
        let ql5 = q4[ql * 16u + 5u];
        let gl5 = o4[ql * 16u + 5u];
        let ql6 = q4[ql * 16u + 6u];
        let gl6 = o4[ql * 16u + 6u];
        let ql7 = q4[ql * 16u + 7u];
        let gl7 = o4[ql * 16u + 7u];
        let ql8 = q4[ql * 16u + 8u];
        let gl8 = o4[ql * 16u + 8u];
        let ql9 = q4[ql * 16u + 9u];
        let gl9 = o4[ql * 16u + 9u];
        let ql10 = q4[ql * 16u + 10u];
        let gl10 = o4[ql * 16u + 10u];
        let ql11 = q4[ql * 16u + 11u];
        let gl11 = o4[ql * 16u + 11u];
        let ql12 = q4[ql * 16u + 12u];
        let gl12 = o4[ql * 16u + 12u];
        let ql13 = q4[ql * 16u + 13u];
        let gl13 = o4[ql * 16u + 13u];
        let ql14 = q4[ql * 16u + 14u];
        let gl14 = o4[ql * 16u + 14u];
        let ql15 = q4[ql * 16u + 15u];
        let gl15 = o4[ql * 16u + 15u];
        let lse0 = subgroupBroadcast(lsel, 0u);
        let dd0 = subgroupBroadcast(ddl, 0u);
        let q0_0 = subgroupBroadcast(ql0, 0u);
        let g0_0 = subgroupBroadcast(gl0, 0u);
        let q0_1 = subgroupBroadcast(ql1, 0u);
        let g0_1 = subgroupBroadcast(gl1, 0u);
        let q0_2 = subgroupBroadcast(ql2, 0u);
        let g0_2 = subgroupBroadcast(gl2, 0u);
        let q0_3 = subgroupBroadcast(ql3, 0u);
        let g0_3 = subgroupBroadcast(gl3, 0u);
        let q0_4 = subgroupBroadcast(ql4, 0u);
        let g0_4 = subgroupBroadcast(gl4, 0u);
        let q0_5 = subgroupBroadcast(ql5, 0u);
        let g0_5 = subgroupBroadcast(gl5, 0u);
        let q0_6 = subgroupBroadcast(ql6, 0u);
        let g0_6 = subgroupBroadcast(gl6, 0u);
        let q0_7 = subgroupBroadcast(ql7, 0u);
        let g0_7 = subgroupBroadcast(gl7, 0u);
        let q0_8 = subgroupBroadcast(ql8, 0u);
        let g0_8 = subgroupBroadcast(gl8, 0u);
        let q0_9 = subgroupBroadcast(ql9, 0u);
        let g0_9 = subgroupBroadcast(gl9, 0u);
        let q0_10 = subgroupBroadcast(ql10, 0u);
        let g0_10 = subgroupBroadcast(gl10, 0u);
        let q0_11 = subgroupBroadcast(ql11, 0u);
        let g0_11 = subgroupBroadcast(gl11, 0u);
        let q0_12 = subgroupBroadcast(ql12, 0u);
        let g0_12 = subgroupBroadcast(gl12, 0u);
        let q0_13 = subgroupBroadcast(ql13, 0u);
        let g0_13 = subgroupBroadcast(gl13, 0u);
        let q0_14 = subgroupBroadcast(ql14, 0u);
        let g0_14 = subgroupBroadcast(gl14, 0u);
        let q0_15 = subgroupBroadcast(ql15, 0u);
        let g0_15 = subgroupBroadcast(gl15, 0u);
        {
            var sv = q0_0 * kk0_0;
            sv = fma(q0_1, kk0_1, sv);
            sv = fma(q0_2, kk0_2, sv);
            sv = fma(q0_3, kk0_3, sv);
            sv = fma(q0_4, kk0_4, sv);
            sv = fma(q0_5, kk0_5, sv);
            sv = fma(q0_6, kk0_6, sv);
            sv = fma(q0_7, kk0_7, sv);
            sv = fma(q0_8, kk0_8, sv);
            sv = fma(q0_9, kk0_9, sv);
            sv = fma(q0_10, kk0_10, sv);
            sv = fma(q0_11, kk0_11, sv);
            sv = fma(q0_12, kk0_12, sv);
            sv = fma(q0_13, kk0_13, sv);
            sv = fma(q0_14, kk0_14, sv);
            sv = fma(q0_15, kk0_15, sv);
            var dp = g0_0 * vv0_0;
            dp = fma(g0_1, vv0_1, dp);
            dp = fma(g0_2, vv0_2, dp);
            dp = fma(g0_3, vv0_3, dp);
            dp = fma(g0_4, vv0_4, dp);
            dp = fma(g0_5, vv0_5, dp);
            dp = fma(g0_6, vv0_6, dp);
            dp = fma(g0_7, vv0_7, dp);
            dp = fma(g0_8, vv0_8, dp);
            dp = fma(g0_9, vv0_9, dp);
            dp = fma(g0_10, vv0_10, dp);
            dp = fma(g0_11, vv0_11, dp);
            dp = fma(g0_12, vv0_12, dp);
            dp = fma(g0_13, vv0_13, dp);
            dp = fma(g0_14, vv0_14, dp);
            dp = fma(g0_15, vv0_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (l0 + 0u >= p.l || (CAUSAL == 1u && sc0 > l0 + 0u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q0_0, dk0_0);
            dv0_0 = fma(pv, g0_0, dv0_0);
            dk0_1 = fma(ds, q0_1, dk0_1);
            dv0_1 = fma(pv, g0_1, dv0_1);
            dk0_2 = fma(ds, q0_2, dk0_2);
            dv0_2 = fma(pv, g0_2, dv0_2);
            dk0_3 = fma(ds, q0_3, dk0_3);
            dv0_3 = fma(pv, g0_3, dv0_3);
            dk0_4 = fma(ds, q0_4, dk0_4);
            dv0_4 = fma(pv, g0_4, dv0_4);
            dk0_5 = fma(ds, q0_5, dk0_5);
            dv0_5 = fma(pv, g0_5, dv0_5);
            dk0_6 = fma(ds, q0_6, dk0_6);
            dv0_6 = fma(pv, g0_6, dv0_6);
            dk0_7 = fma(ds, q0_7, dk0_7);
            dv0_7 = fma(pv, g0_7, dv0_7);
            dk0_8 = fma(ds, q0_8, dk0_8);
            dv0_8 = fma(pv, g0_8, dv0_8);
            dk0_9 = fma(ds, q0_9, dk0_9);
            dv0_9 = fma(pv, g0_9, dv0_9);
            dk0_10 = fma(ds, q0_10, dk0_10);
            dv0_10 = fma(pv, g0_10, dv0_10);
            dk0_11 = fma(ds, q0_11, dk0_11);
            dv0_11 = fma(pv, g0_11, dv0_11);
            dk0_12 = fma(ds, q0_12, dk0_12);
            dv0_12 = fma(pv, g0_12, dv0_12);
            dk0_13 = fma(ds, q0_13, dk0_13);
            dv0_13 = fma(pv, g0_13, dv0_13);
            dk0_14 = fma(ds, q0_14, dk0_14);
            dv0_14 = fma(pv, g0_14, dv0_14);
            dk0_15 = fma(ds, q0_15, dk0_15);
            dv0_15 = fma(pv, g0_15, dv0_15);
        }
        {
            var sv = q0_0 * kk1_0;
            sv = fma(q0_1, kk1_1, sv);
            sv = fma(q0_2, kk1_2, sv);
            sv = fma(q0_3, kk1_3, sv);
            sv = fma(q0_4, kk1_4, sv);
            sv = fma(q0_5, kk1_5, sv);
            sv = fma(q0_6, kk1_6, sv);
            sv = fma(q0_7, kk1_7, sv);
            sv = fma(q0_8, kk1_8, sv);
            sv = fma(q0_9, kk1_9, sv);
            sv = fma(q0_10, kk1_10, sv);
            sv = fma(q0_11, kk1_11, sv);
            sv = fma(q0_12, kk1_12, sv);
            sv = fma(q0_13, kk1_13, sv);
            sv = fma(q0_14, kk1_14, sv);
            sv = fma(q0_15, kk1_15, sv);
            var dp = g0_0 * vv1_0;
            dp = fma(g0_1, vv1_1, dp);
            dp = fma(g0_2, vv1_2, dp);
            dp = fma(g0_3, vv1_3, dp);
            dp = fma(g0_4, vv1_4, dp);
            dp = fma(g0_5, vv1_5, dp);
            dp = fma(g0_6, vv1_6, dp);
            dp = fma(g0_7, vv1_7, dp);
            dp = fma(g0_8, vv1_8, dp);
            dp = fma(g0_9, vv1_9, dp);
            dp = fma(g0_10, vv1_10, dp);
            dp = fma(g0_11, vv1_11, dp);
            dp = fma(g0_12, vv1_12, dp);
            dp = fma(g0_13, vv1_13, dp);
            dp = fma(g0_14, vv1_14, dp);
            dp = fma(g0_15, vv1_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse0);
            if (l0 + 0u >= p.l || (CAUSAL == 1u && sc1 > l0 + 0u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd0) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q0_0, dk1_0);
            dv1_0 = fma(pv, g0_0, dv1_0);
            dk1_1 = fma(ds, q0_1, dk1_1);
            dv1_1 = fma(pv, g0_1, dv1_1);
            dk1_2 = fma(ds, q0_2, dk1_2);
            dv1_2 = fma(pv, g0_2, dv1_2);
            dk1_3 = fma(ds, q0_3, dk1_3);
            dv1_3 = fma(pv, g0_3, dv1_3);
            dk1_4 = fma(ds, q0_4, dk1_4);
            dv1_4 = fma(pv, g0_4, dv1_4);
            dk1_5 = fma(ds, q0_5, dk1_5);
            dv1_5 = fma(pv, g0_5, dv1_5);
            dk1_6 = fma(ds, q0_6, dk1_6);
            dv1_6 = fma(pv, g0_6, dv1_6);
            dk1_7 = fma(ds, q0_7, dk1_7);
            dv1_7 = fma(pv, g0_7, dv1_7);
            dk1_8 = fma(ds, q0_8, dk1_8);
            dv1_8 = fma(pv, g0_8, dv1_8);
            dk1_9 = fma(ds, q0_9, dk1_9);
            dv1_9 = fma(pv, g0_9, dv1_9);
            dk1_10 = fma(ds, q0_10, dk1_10);
            dv1_10 = fma(pv, g0_10, dv1_10);
            dk1_11 = fma(ds, q0_11, dk1_11);
            dv1_11 = fma(pv, g0_11, dv1_11);
            dk1_12 = fma(ds, q0_12, dk1_12);
            dv1_12 = fma(pv, g0_12, dv1_12);
            dk1_13 = fma(ds, q0_13, dk1_13);
            dv1_13 = fma(pv, g0_13, dv1_13);
            dk1_14 = fma(ds, q0_14, dk1_14);
            dv1_14 = fma(pv, g0_14, dv1_14);
            dk1_15 = fma(ds, q0_15, dk1_15);
            dv1_15 = fma(pv, g0_15, dv1_15);
        }
        let lse1 = subgroupBroadcast(lsel, 1u);
        let dd1 = subgroupBroadcast(ddl, 1u);
        let q1_0 = subgroupBroadcast(ql0, 1u);
        let g1_0 = subgroupBroadcast(gl0, 1u);
        let q1_1 = subgroupBroadcast(ql1, 1u);
        let g1_1 = subgroupBroadcast(gl1, 1u);
        let q1_2 = subgroupBroadcast(ql2, 1u);
        let g1_2 = subgroupBroadcast(gl2, 1u);
        let q1_3 = subgroupBroadcast(ql3, 1u);
        let g1_3 = subgroupBroadcast(gl3, 1u);
        let q1_4 = subgroupBroadcast(ql4, 1u);
        let g1_4 = subgroupBroadcast(gl4, 1u);
        let q1_5 = subgroupBroadcast(ql5, 1u);
        let g1_5 = subgroupBroadcast(gl5, 1u);
        let q1_6 = subgroupBroadcast(ql6, 1u);
        let g1_6 = subgroupBroadcast(gl6, 1u);
        let q1_7 = subgroupBroadcast(ql7, 1u);
        let g1_7 = subgroupBroadcast(gl7, 1u);
        let q1_8 = subgroupBroadcast(ql8, 1u);
        let g1_8 = subgroupBroadcast(gl8, 1u);
        let q1_9 = subgroupBroadcast(ql9, 1u);
        let g1_9 = subgroupBroadcast(gl9, 1u);
        let q1_10 = subgroupBroadcast(ql10, 1u);
        let g1_10 = subgroupBroadcast(gl10, 1u);
        let q1_11 = subgroupBroadcast(ql11, 1u);
        let g1_11 = subgroupBroadcast(gl11, 1u);
        let q1_12 = subgroupBroadcast(ql12, 1u);
        let g1_12 = subgroupBroadcast(gl12, 1u);
        let q1_13 = subgroupBroadcast(ql13, 1u);
        let g1_13 = subgroupBroadcast(gl13, 1u);
        let q1_14 = subgroupBroadcast(ql14, 1u);
        let g1_14 = subgroupBroadcast(gl14, 1u);
        let q1_15 = subgroupBroadcast(ql15, 1u);
        let g1_15 = subgroupBroadcast(gl15, 1u);
        {
            var sv = q1_0 * kk0_0;
            sv = fma(q1_1, kk0_1, sv);
            sv = fma(q1_2, kk0_2, sv);
            sv = fma(q1_3, kk0_3, sv);
            sv = fma(q1_4, kk0_4, sv);
            sv = fma(q1_5, kk0_5, sv);
            sv = fma(q1_6, kk0_6, sv);
            sv = fma(q1_7, kk0_7, sv);
            sv = fma(q1_8, kk0_8, sv);
            sv = fma(q1_9, kk0_9, sv);
            sv = fma(q1_10, kk0_10, sv);
            sv = fma(q1_11, kk0_11, sv);
            sv = fma(q1_12, kk0_12, sv);
            sv = fma(q1_13, kk0_13, sv);
            sv = fma(q1_14, kk0_14, sv);
            sv = fma(q1_15, kk0_15, sv);
            var dp = g1_0 * vv0_0;
            dp = fma(g1_1, vv0_1, dp);
            dp = fma(g1_2, vv0_2, dp);
            dp = fma(g1_3, vv0_3, dp);
            dp = fma(g1_4, vv0_4, dp);
            dp = fma(g1_5, vv0_5, dp);
            dp = fma(g1_6, vv0_6, dp);
            dp = fma(g1_7, vv0_7, dp);
            dp = fma(g1_8, vv0_8, dp);
            dp = fma(g1_9, vv0_9, dp);
            dp = fma(g1_10, vv0_10, dp);
            dp = fma(g1_11, vv0_11, dp);
            dp = fma(g1_12, vv0_12, dp);
            dp = fma(g1_13, vv0_13, dp);
            dp = fma(g1_14, vv0_14, dp);
            dp = fma(g1_15, vv0_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (l0 + 1u >= p.l || (CAUSAL == 1u && sc0 > l0 + 1u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q1_0, dk0_0);
            dv0_0 = fma(pv, g1_0, dv0_0);
            dk0_1 = fma(ds, q1_1, dk0_1);
            dv0_1 = fma(pv, g1_1, dv0_1);
            dk0_2 = fma(ds, q1_2, dk0_2);
            dv0_2 = fma(pv, g1_2, dv0_2);
            dk0_3 = fma(ds, q1_3, dk0_3);
            dv0_3 = fma(pv, g1_3, dv0_3);
            dk0_4 = fma(ds, q1_4, dk0_4);
            dv0_4 = fma(pv, g1_4, dv0_4);
            dk0_5 = fma(ds, q1_5, dk0_5);
            dv0_5 = fma(pv, g1_5, dv0_5);
            dk0_6 = fma(ds, q1_6, dk0_6);
            dv0_6 = fma(pv, g1_6, dv0_6);
            dk0_7 = fma(ds, q1_7, dk0_7);
            dv0_7 = fma(pv, g1_7, dv0_7);
            dk0_8 = fma(ds, q1_8, dk0_8);
            dv0_8 = fma(pv, g1_8, dv0_8);
            dk0_9 = fma(ds, q1_9, dk0_9);
            dv0_9 = fma(pv, g1_9, dv0_9);
            dk0_10 = fma(ds, q1_10, dk0_10);
            dv0_10 = fma(pv, g1_10, dv0_10);
            dk0_11 = fma(ds, q1_11, dk0_11);
            dv0_11 = fma(pv, g1_11, dv0_11);
            dk0_12 = fma(ds, q1_12, dk0_12);
            dv0_12 = fma(pv, g1_12, dv0_12);
            dk0_13 = fma(ds, q1_13, dk0_13);
            dv0_13 = fma(pv, g1_13, dv0_13);
            dk0_14 = fma(ds, q1_14, dk0_14);
            dv0_14 = fma(pv, g1_14, dv0_14);
            dk0_15 = fma(ds, q1_15, dk0_15);
            dv0_15 = fma(pv, g1_15, dv0_15);
        }
        {
            var sv = q1_0 * kk1_0;
            sv = fma(q1_1, kk1_1, sv);
            sv = fma(q1_2, kk1_2, sv);
            sv = fma(q1_3, kk1_3, sv);
            sv = fma(q1_4, kk1_4, sv);
            sv = fma(q1_5, kk1_5, sv);
            sv = fma(q1_6, kk1_6, sv);
            sv = fma(q1_7, kk1_7, sv);
            sv = fma(q1_8, kk1_8, sv);
            sv = fma(q1_9, kk1_9, sv);
            sv = fma(q1_10, kk1_10, sv);
            sv = fma(q1_11, kk1_11, sv);
            sv = fma(q1_12, kk1_12, sv);
            sv = fma(q1_13, kk1_13, sv);
            sv = fma(q1_14, kk1_14, sv);
            sv = fma(q1_15, kk1_15, sv);
            var dp = g1_0 * vv1_0;
            dp = fma(g1_1, vv1_1, dp);
            dp = fma(g1_2, vv1_2, dp);
            dp = fma(g1_3, vv1_3, dp);
            dp = fma(g1_4, vv1_4, dp);
            dp = fma(g1_5, vv1_5, dp);
            dp = fma(g1_6, vv1_6, dp);
            dp = fma(g1_7, vv1_7, dp);
            dp = fma(g1_8, vv1_8, dp);
            dp = fma(g1_9, vv1_9, dp);
            dp = fma(g1_10, vv1_10, dp);
            dp = fma(g1_11, vv1_11, dp);
            dp = fma(g1_12, vv1_12, dp);
            dp = fma(g1_13, vv1_13, dp);
            dp = fma(g1_14, vv1_14, dp);
            dp = fma(g1_15, vv1_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse1);
            if (l0 + 1u >= p.l || (CAUSAL == 1u && sc1 > l0 + 1u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd1) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q1_0, dk1_0);
            dv1_0 = fma(pv, g1_0, dv1_0);
            dk1_1 = fma(ds, q1_1, dk1_1);
            dv1_1 = fma(pv, g1_1, dv1_1);
            dk1_2 = fma(ds, q1_2, dk1_2);
            dv1_2 = fma(pv, g1_2, dv1_2);
            dk1_3 = fma(ds, q1_3, dk1_3);
            dv1_3 = fma(pv, g1_3, dv1_3);
            dk1_4 = fma(ds, q1_4, dk1_4);
            dv1_4 = fma(pv, g1_4, dv1_4);
            dk1_5 = fma(ds, q1_5, dk1_5);
            dv1_5 = fma(pv, g1_5, dv1_5);
            dk1_6 = fma(ds, q1_6, dk1_6);
            dv1_6 = fma(pv, g1_6, dv1_6);
            dk1_7 = fma(ds, q1_7, dk1_7);
            dv1_7 = fma(pv, g1_7, dv1_7);
            dk1_8 = fma(ds, q1_8, dk1_8);
            dv1_8 = fma(pv, g1_8, dv1_8);
            dk1_9 = fma(ds, q1_9, dk1_9);
            dv1_9 = fma(pv, g1_9, dv1_9);
            dk1_10 = fma(ds, q1_10, dk1_10);
            dv1_10 = fma(pv, g1_10, dv1_10);
            dk1_11 = fma(ds, q1_11, dk1_11);
            dv1_11 = fma(pv, g1_11, dv1_11);
            dk1_12 = fma(ds, q1_12, dk1_12);
            dv1_12 = fma(pv, g1_12, dv1_12);
            dk1_13 = fma(ds, q1_13, dk1_13);
            dv1_13 = fma(pv, g1_13, dv1_13);
            dk1_14 = fma(ds, q1_14, dk1_14);
            dv1_14 = fma(pv, g1_14, dv1_14);
            dk1_15 = fma(ds, q1_15, dk1_15);
            dv1_15 = fma(pv, g1_15, dv1_15);
        }
        let lse2 = subgroupBroadcast(lsel, 2u);
        let dd2 = subgroupBroadcast(ddl, 2u);
        let q2_0 = subgroupBroadcast(ql0, 2u);
        let g2_0 = subgroupBroadcast(gl0, 2u);
        let q2_1 = subgroupBroadcast(ql1, 2u);
        let g2_1 = subgroupBroadcast(gl1, 2u);
        let q2_2 = subgroupBroadcast(ql2, 2u);
        let g2_2 = subgroupBroadcast(gl2, 2u);
        let q2_3 = subgroupBroadcast(ql3, 2u);
        let g2_3 = subgroupBroadcast(gl3, 2u);
        let q2_4 = subgroupBroadcast(ql4, 2u);
        let g2_4 = subgroupBroadcast(gl4, 2u);
        let q2_5 = subgroupBroadcast(ql5, 2u);
        let g2_5 = subgroupBroadcast(gl5, 2u);
        let q2_6 = subgroupBroadcast(ql6, 2u);
        let g2_6 = subgroupBroadcast(gl6, 2u);
        let q2_7 = subgroupBroadcast(ql7, 2u);
        let g2_7 = subgroupBroadcast(gl7, 2u);
        let q2_8 = subgroupBroadcast(ql8, 2u);
        let g2_8 = subgroupBroadcast(gl8, 2u);
        let q2_9 = subgroupBroadcast(ql9, 2u);
        let g2_9 = subgroupBroadcast(gl9, 2u);
        let q2_10 = subgroupBroadcast(ql10, 2u);
        let g2_10 = subgroupBroadcast(gl10, 2u);
        let q2_11 = subgroupBroadcast(ql11, 2u);
        let g2_11 = subgroupBroadcast(gl11, 2u);
        let q2_12 = subgroupBroadcast(ql12, 2u);
        let g2_12 = subgroupBroadcast(gl12, 2u);
        let q2_13 = subgroupBroadcast(ql13, 2u);
        let g2_13 = subgroupBroadcast(gl13, 2u);
        let q2_14 = subgroupBroadcast(ql14, 2u);
        let g2_14 = subgroupBroadcast(gl14, 2u);
        let q2_15 = subgroupBroadcast(ql15, 2u);
        let g2_15 = subgroupBroadcast(gl15, 2u);
        {
            var sv = q2_0 * kk0_0;
            sv = fma(q2_1, kk0_1, sv);
            sv = fma(q2_2, kk0_2, sv);
            sv = fma(q2_3, kk0_3, sv);
            sv = fma(q2_4, kk0_4, sv);
            sv = fma(q2_5, kk0_5, sv);
            sv = fma(q2_6, kk0_6, sv);
            sv = fma(q2_7, kk0_7, sv);
            sv = fma(q2_8, kk0_8, sv);
            sv = fma(q2_9, kk0_9, sv);
            sv = fma(q2_10, kk0_10, sv);
            sv = fma(q2_11, kk0_11, sv);
            sv = fma(q2_12, kk0_12, sv);
            sv = fma(q2_13, kk0_13, sv);
            sv = fma(q2_14, kk0_14, sv);
            sv = fma(q2_15, kk0_15, sv);
            var dp = g2_0 * vv0_0;
            dp = fma(g2_1, vv0_1, dp);
            dp = fma(g2_2, vv0_2, dp);
            dp = fma(g2_3, vv0_3, dp);
            dp = fma(g2_4, vv0_4, dp);
            dp = fma(g2_5, vv0_5, dp);
            dp = fma(g2_6, vv0_6, dp);
            dp = fma(g2_7, vv0_7, dp);
            dp = fma(g2_8, vv0_8, dp);
            dp = fma(g2_9, vv0_9, dp);
            dp = fma(g2_10, vv0_10, dp);
            dp = fma(g2_11, vv0_11, dp);
            dp = fma(g2_12, vv0_12, dp);
            dp = fma(g2_13, vv0_13, dp);
            dp = fma(g2_14, vv0_14, dp);
            dp = fma(g2_15, vv0_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse2);
            if (l0 + 2u >= p.l || (CAUSAL == 1u && sc0 > l0 + 2u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd2) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q2_0, dk0_0);
            dv0_0 = fma(pv, g2_0, dv0_0);
            dk0_1 = fma(ds, q2_1, dk0_1);
            dv0_1 = fma(pv, g2_1, dv0_1);
            dk0_2 = fma(ds, q2_2, dk0_2);
            dv0_2 = fma(pv, g2_2, dv0_2);
            dk0_3 = fma(ds, q2_3, dk0_3);
            dv0_3 = fma(pv, g2_3, dv0_3);
            dk0_4 = fma(ds, q2_4, dk0_4);
            dv0_4 = fma(pv, g2_4, dv0_4);
            dk0_5 = fma(ds, q2_5, dk0_5);
            dv0_5 = fma(pv, g2_5, dv0_5);
            dk0_6 = fma(ds, q2_6, dk0_6);
            dv0_6 = fma(pv, g2_6, dv0_6);
            dk0_7 = fma(ds, q2_7, dk0_7);
            dv0_7 = fma(pv, g2_7, dv0_7);
            dk0_8 = fma(ds, q2_8, dk0_8);
            dv0_8 = fma(pv, g2_8, dv0_8);
            dk0_9 = fma(ds, q2_9, dk0_9);
            dv0_9 = fma(pv, g2_9, dv0_9);
            dk0_10 = fma(ds, q2_10, dk0_10);
            dv0_10 = fma(pv, g2_10, dv0_10);
            dk0_11 = fma(ds, q2_11, dk0_11);
            dv0_11 = fma(pv, g2_11, dv0_11);
            dk0_12 = fma(ds, q2_12, dk0_12);
            dv0_12 = fma(pv, g2_12, dv0_12);
            dk0_13 = fma(ds, q2_13, dk0_13);
            dv0_13 = fma(pv, g2_13, dv0_13);
            dk0_14 = fma(ds, q2_14, dk0_14);
            dv0_14 = fma(pv, g2_14, dv0_14);
            dk0_15 = fma(ds, q2_15, dk0_15);
            dv0_15 = fma(pv, g2_15, dv0_15);
        }
        {
            var sv = q2_0 * kk1_0;
            sv = fma(q2_1, kk1_1, sv);
            sv = fma(q2_2, kk1_2, sv);
            sv = fma(q2_3, kk1_3, sv);
            sv = fma(q2_4, kk1_4, sv);
            sv = fma(q2_5, kk1_5, sv);
            sv = fma(q2_6, kk1_6, sv);
            sv = fma(q2_7, kk1_7, sv);
            sv = fma(q2_8, kk1_8, sv);
            sv = fma(q2_9, kk1_9, sv);
            sv = fma(q2_10, kk1_10, sv);
            sv = fma(q2_11, kk1_11, sv);
            sv = fma(q2_12, kk1_12, sv);
            sv = fma(q2_13, kk1_13, sv);
            sv = fma(q2_14, kk1_14, sv);
            sv = fma(q2_15, kk1_15, sv);
            var dp = g2_0 * vv1_0;
            dp = fma(g2_1, vv1_1, dp);
            dp = fma(g2_2, vv1_2, dp);
            dp = fma(g2_3, vv1_3, dp);
            dp = fma(g2_4, vv1_4, dp);
            dp = fma(g2_5, vv1_5, dp);
            dp = fma(g2_6, vv1_6, dp);
            dp = fma(g2_7, vv1_7, dp);
            dp = fma(g2_8, vv1_8, dp);
            dp = fma(g2_9, vv1_9, dp);
            dp = fma(g2_10, vv1_10, dp);
            dp = fma(g2_11, vv1_11, dp);
            dp = fma(g2_12, vv1_12, dp);
            dp = fma(g2_13, vv1_13, dp);
            dp = fma(g2_14, vv1_14, dp);
            dp = fma(g2_15, vv1_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse2);
            if (l0 + 2u >= p.l || (CAUSAL == 1u && sc1 > l0 + 2u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd2) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q2_0, dk1_0);
            dv1_0 = fma(pv, g2_0, dv1_0);
            dk1_1 = fma(ds, q2_1, dk1_1);
            dv1_1 = fma(pv, g2_1, dv1_1);
            dk1_2 = fma(ds, q2_2, dk1_2);
            dv1_2 = fma(pv, g2_2, dv1_2);
            dk1_3 = fma(ds, q2_3, dk1_3);
            dv1_3 = fma(pv, g2_3, dv1_3);
            dk1_4 = fma(ds, q2_4, dk1_4);
            dv1_4 = fma(pv, g2_4, dv1_4);
            dk1_5 = fma(ds, q2_5, dk1_5);
            dv1_5 = fma(pv, g2_5, dv1_5);
            dk1_6 = fma(ds, q2_6, dk1_6);
            dv1_6 = fma(pv, g2_6, dv1_6);
            dk1_7 = fma(ds, q2_7, dk1_7);
            dv1_7 = fma(pv, g2_7, dv1_7);
            dk1_8 = fma(ds, q2_8, dk1_8);
            dv1_8 = fma(pv, g2_8, dv1_8);
            dk1_9 = fma(ds, q2_9, dk1_9);
            dv1_9 = fma(pv, g2_9, dv1_9);
            dk1_10 = fma(ds, q2_10, dk1_10);
            dv1_10 = fma(pv, g2_10, dv1_10);
            dk1_11 = fma(ds, q2_11, dk1_11);
            dv1_11 = fma(pv, g2_11, dv1_11);
            dk1_12 = fma(ds, q2_12, dk1_12);
            dv1_12 = fma(pv, g2_12, dv1_12);
            dk1_13 = fma(ds, q2_13, dk1_13);
            dv1_13 = fma(pv, g2_13, dv1_13);
            dk1_14 = fma(ds, q2_14, dk1_14);
            dv1_14 = fma(pv, g2_14, dv1_14);
            dk1_15 = fma(ds, q2_15, dk1_15);
            dv1_15 = fma(pv, g2_15, dv1_15);
        }
        let lse3 = subgroupBroadcast(lsel, 3u);
        let dd3 = subgroupBroadcast(ddl, 3u);
        let q3_0 = subgroupBroadcast(ql0, 3u);
        let g3_0 = subgroupBroadcast(gl0, 3u);
        let q3_1 = subgroupBroadcast(ql1, 3u);
        let g3_1 = subgroupBroadcast(gl1, 3u);
        let q3_2 = subgroupBroadcast(ql2, 3u);
        let g3_2 = subgroupBroadcast(gl2, 3u);
        let q3_3 = subgroupBroadcast(ql3, 3u);
        let g3_3 = subgroupBroadcast(gl3, 3u);
        let q3_4 = subgroupBroadcast(ql4, 3u);
        let g3_4 = subgroupBroadcast(gl4, 3u);
        let q3_5 = subgroupBroadcast(ql5, 3u);
        let g3_5 = subgroupBroadcast(gl5, 3u);
        let q3_6 = subgroupBroadcast(ql6, 3u);
        let g3_6 = subgroupBroadcast(gl6, 3u);
        let q3_7 = subgroupBroadcast(ql7, 3u);
        let g3_7 = subgroupBroadcast(gl7, 3u);
        let q3_8 = subgroupBroadcast(ql8, 3u);
        let g3_8 = subgroupBroadcast(gl8, 3u);
        let q3_9 = subgroupBroadcast(ql9, 3u);
        let g3_9 = subgroupBroadcast(gl9, 3u);
        let q3_10 = subgroupBroadcast(ql10, 3u);
        let g3_10 = subgroupBroadcast(gl10, 3u);
        let q3_11 = subgroupBroadcast(ql11, 3u);
        let g3_11 = subgroupBroadcast(gl11, 3u);
        let q3_12 = subgroupBroadcast(ql12, 3u);
        let g3_12 = subgroupBroadcast(gl12, 3u);
        let q3_13 = subgroupBroadcast(ql13, 3u);
        let g3_13 = subgroupBroadcast(gl13, 3u);
        let q3_14 = subgroupBroadcast(ql14, 3u);
        let g3_14 = subgroupBroadcast(gl14, 3u);
        let q3_15 = subgroupBroadcast(ql15, 3u);
        let g3_15 = subgroupBroadcast(gl15, 3u);
        {
            var sv = q3_0 * kk0_0;
            sv = fma(q3_1, kk0_1, sv);
            sv = fma(q3_2, kk0_2, sv);
            sv = fma(q3_3, kk0_3, sv);
            sv = fma(q3_4, kk0_4, sv);
            sv = fma(q3_5, kk0_5, sv);
            sv = fma(q3_6, kk0_6, sv);
            sv = fma(q3_7, kk0_7, sv);
            sv = fma(q3_8, kk0_8, sv);
            sv = fma(q3_9, kk0_9, sv);
            sv = fma(q3_10, kk0_10, sv);
            sv = fma(q3_11, kk0_11, sv);
            sv = fma(q3_12, kk0_12, sv);
            sv = fma(q3_13, kk0_13, sv);
            sv = fma(q3_14, kk0_14, sv);
            sv = fma(q3_15, kk0_15, sv);
            var dp = g3_0 * vv0_0;
            dp = fma(g3_1, vv0_1, dp);
            dp = fma(g3_2, vv0_2, dp);
            dp = fma(g3_3, vv0_3, dp);
            dp = fma(g3_4, vv0_4, dp);
            dp = fma(g3_5, vv0_5, dp);
            dp = fma(g3_6, vv0_6, dp);
            dp = fma(g3_7, vv0_7, dp);
            dp = fma(g3_8, vv0_8, dp);
            dp = fma(g3_9, vv0_9, dp);
            dp = fma(g3_10, vv0_10, dp);
            dp = fma(g3_11, vv0_11, dp);
            dp = fma(g3_12, vv0_12, dp);
            dp = fma(g3_13, vv0_13, dp);
            dp = fma(g3_14, vv0_14, dp);
            dp = fma(g3_15, vv0_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse3);
            if (l0 + 3u >= p.l || (CAUSAL == 1u && sc0 > l0 + 3u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd3) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q3_0, dk0_0);
            dv0_0 = fma(pv, g3_0, dv0_0);
            dk0_1 = fma(ds, q3_1, dk0_1);
            dv0_1 = fma(pv, g3_1, dv0_1);
            dk0_2 = fma(ds, q3_2, dk0_2);
            dv0_2 = fma(pv, g3_2, dv0_2);
            dk0_3 = fma(ds, q3_3, dk0_3);
            dv0_3 = fma(pv, g3_3, dv0_3);
            dk0_4 = fma(ds, q3_4, dk0_4);
            dv0_4 = fma(pv, g3_4, dv0_4);
            dk0_5 = fma(ds, q3_5, dk0_5);
            dv0_5 = fma(pv, g3_5, dv0_5);
            dk0_6 = fma(ds, q3_6, dk0_6);
            dv0_6 = fma(pv, g3_6, dv0_6);
            dk0_7 = fma(ds, q3_7, dk0_7);
            dv0_7 = fma(pv, g3_7, dv0_7);
            dk0_8 = fma(ds, q3_8, dk0_8);
            dv0_8 = fma(pv, g3_8, dv0_8);
            dk0_9 = fma(ds, q3_9, dk0_9);
            dv0_9 = fma(pv, g3_9, dv0_9);
            dk0_10 = fma(ds, q3_10, dk0_10);
            dv0_10 = fma(pv, g3_10, dv0_10);
            dk0_11 = fma(ds, q3_11, dk0_11);
            dv0_11 = fma(pv, g3_11, dv0_11);
            dk0_12 = fma(ds, q3_12, dk0_12);
            dv0_12 = fma(pv, g3_12, dv0_12);
            dk0_13 = fma(ds, q3_13, dk0_13);
            dv0_13 = fma(pv, g3_13, dv0_13);
            dk0_14 = fma(ds, q3_14, dk0_14);
            dv0_14 = fma(pv, g3_14, dv0_14);
            dk0_15 = fma(ds, q3_15, dk0_15);
            dv0_15 = fma(pv, g3_15, dv0_15);
        }
        {
            var sv = q3_0 * kk1_0;
            sv = fma(q3_1, kk1_1, sv);
            sv = fma(q3_2, kk1_2, sv);
            sv = fma(q3_3, kk1_3, sv);
            sv = fma(q3_4, kk1_4, sv);
            sv = fma(q3_5, kk1_5, sv);
            sv = fma(q3_6, kk1_6, sv);
            sv = fma(q3_7, kk1_7, sv);
            sv = fma(q3_8, kk1_8, sv);
            sv = fma(q3_9, kk1_9, sv);
            sv = fma(q3_10, kk1_10, sv);
            sv = fma(q3_11, kk1_11, sv);
            sv = fma(q3_12, kk1_12, sv);
            sv = fma(q3_13, kk1_13, sv);
            sv = fma(q3_14, kk1_14, sv);
            sv = fma(q3_15, kk1_15, sv);
            var dp = g3_0 * vv1_0;
            dp = fma(g3_1, vv1_1, dp);
            dp = fma(g3_2, vv1_2, dp);
            dp = fma(g3_3, vv1_3, dp);
            dp = fma(g3_4, vv1_4, dp);
            dp = fma(g3_5, vv1_5, dp);
            dp = fma(g3_6, vv1_6, dp);
            dp = fma(g3_7, vv1_7, dp);
            dp = fma(g3_8, vv1_8, dp);
            dp = fma(g3_9, vv1_9, dp);
            dp = fma(g3_10, vv1_10, dp);
            dp = fma(g3_11, vv1_11, dp);
            dp = fma(g3_12, vv1_12, dp);
            dp = fma(g3_13, vv1_13, dp);
            dp = fma(g3_14, vv1_14, dp);
            dp = fma(g3_15, vv1_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse3);
            if (l0 + 3u >= p.l || (CAUSAL == 1u && sc1 > l0 + 3u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd3) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q3_0, dk1_0);
            dv1_0 = fma(pv, g3_0, dv1_0);
            dk1_1 = fma(ds, q3_1, dk1_1);
            dv1_1 = fma(pv, g3_1, dv1_1);
            dk1_2 = fma(ds, q3_2, dk1_2);
            dv1_2 = fma(pv, g3_2, dv1_2);
            dk1_3 = fma(ds, q3_3, dk1_3);
            dv1_3 = fma(pv, g3_3, dv1_3);
            dk1_4 = fma(ds, q3_4, dk1_4);
            dv1_4 = fma(pv, g3_4, dv1_4);
            dk1_5 = fma(ds, q3_5, dk1_5);
            dv1_5 = fma(pv, g3_5, dv1_5);
            dk1_6 = fma(ds, q3_6, dk1_6);
            dv1_6 = fma(pv, g3_6, dv1_6);
            dk1_7 = fma(ds, q3_7, dk1_7);
            dv1_7 = fma(pv, g3_7, dv1_7);
            dk1_8 = fma(ds, q3_8, dk1_8);
            dv1_8 = fma(pv, g3_8, dv1_8);
            dk1_9 = fma(ds, q3_9, dk1_9);
            dv1_9 = fma(pv, g3_9, dv1_9);
            dk1_10 = fma(ds, q3_10, dk1_10);
            dv1_10 = fma(pv, g3_10, dv1_10);
            dk1_11 = fma(ds, q3_11, dk1_11);
            dv1_11 = fma(pv, g3_11, dv1_11);
            dk1_12 = fma(ds, q3_12, dk1_12);
            dv1_12 = fma(pv, g3_12, dv1_12);
            dk1_13 = fma(ds, q3_13, dk1_13);
            dv1_13 = fma(pv, g3_13, dv1_13);
            dk1_14 = fma(ds, q3_14, dk1_14);
            dv1_14 = fma(pv, g3_14, dv1_14);
            dk1_15 = fma(ds, q3_15, dk1_15);
            dv1_15 = fma(pv, g3_15, dv1_15);
        }
        let lse4 = subgroupBroadcast(lsel, 4u);
        let dd4 = subgroupBroadcast(ddl, 4u);
        let q4_0 = subgroupBroadcast(ql0, 4u);
        let g4_0 = subgroupBroadcast(gl0, 4u);
        let q4_1 = subgroupBroadcast(ql1, 4u);
        let g4_1 = subgroupBroadcast(gl1, 4u);
        let q4_2 = subgroupBroadcast(ql2, 4u);
        let g4_2 = subgroupBroadcast(gl2, 4u);
        let q4_3 = subgroupBroadcast(ql3, 4u);
        let g4_3 = subgroupBroadcast(gl3, 4u);
        let q4_4 = subgroupBroadcast(ql4, 4u);
        let g4_4 = subgroupBroadcast(gl4, 4u);
        let q4_5 = subgroupBroadcast(ql5, 4u);
        let g4_5 = subgroupBroadcast(gl5, 4u);
        let q4_6 = subgroupBroadcast(ql6, 4u);
        let g4_6 = subgroupBroadcast(gl6, 4u);
        let q4_7 = subgroupBroadcast(ql7, 4u);
        let g4_7 = subgroupBroadcast(gl7, 4u);
        let q4_8 = subgroupBroadcast(ql8, 4u);
        let g4_8 = subgroupBroadcast(gl8, 4u);
        let q4_9 = subgroupBroadcast(ql9, 4u);
        let g4_9 = subgroupBroadcast(gl9, 4u);
        let q4_10 = subgroupBroadcast(ql10, 4u);
        let g4_10 = subgroupBroadcast(gl10, 4u);
        let q4_11 = subgroupBroadcast(ql11, 4u);
        let g4_11 = subgroupBroadcast(gl11, 4u);
        let q4_12 = subgroupBroadcast(ql12, 4u);
        let g4_12 = subgroupBroadcast(gl12, 4u);
        let q4_13 = subgroupBroadcast(ql13, 4u);
        let g4_13 = subgroupBroadcast(gl13, 4u);
        let q4_14 = subgroupBroadcast(ql14, 4u);
        let g4_14 = subgroupBroadcast(gl14, 4u);
        let q4_15 = subgroupBroadcast(ql15, 4u);
        let g4_15 = subgroupBroadcast(gl15, 4u);
        {
            var sv = q4_0 * kk0_0;
            sv = fma(q4_1, kk0_1, sv);
            sv = fma(q4_2, kk0_2, sv);
            sv = fma(q4_3, kk0_3, sv);
            sv = fma(q4_4, kk0_4, sv);
            sv = fma(q4_5, kk0_5, sv);
            sv = fma(q4_6, kk0_6, sv);
            sv = fma(q4_7, kk0_7, sv);
            sv = fma(q4_8, kk0_8, sv);
            sv = fma(q4_9, kk0_9, sv);
            sv = fma(q4_10, kk0_10, sv);
            sv = fma(q4_11, kk0_11, sv);
            sv = fma(q4_12, kk0_12, sv);
            sv = fma(q4_13, kk0_13, sv);
            sv = fma(q4_14, kk0_14, sv);
            sv = fma(q4_15, kk0_15, sv);
            var dp = g4_0 * vv0_0;
            dp = fma(g4_1, vv0_1, dp);
            dp = fma(g4_2, vv0_2, dp);
            dp = fma(g4_3, vv0_3, dp);
            dp = fma(g4_4, vv0_4, dp);
            dp = fma(g4_5, vv0_5, dp);
            dp = fma(g4_6, vv0_6, dp);
            dp = fma(g4_7, vv0_7, dp);
            dp = fma(g4_8, vv0_8, dp);
            dp = fma(g4_9, vv0_9, dp);
            dp = fma(g4_10, vv0_10, dp);
            dp = fma(g4_11, vv0_11, dp);
            dp = fma(g4_12, vv0_12, dp);
            dp = fma(g4_13, vv0_13, dp);
            dp = fma(g4_14, vv0_14, dp);
            dp = fma(g4_15, vv0_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse4);
            if (l0 + 4u >= p.l || (CAUSAL == 1u && sc0 > l0 + 4u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd4) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q4_0, dk0_0);
            dv0_0 = fma(pv, g4_0, dv0_0);
            dk0_1 = fma(ds, q4_1, dk0_1);
            dv0_1 = fma(pv, g4_1, dv0_1);
            dk0_2 = fma(ds, q4_2, dk0_2);
            dv0_2 = fma(pv, g4_2, dv0_2);
            dk0_3 = fma(ds, q4_3, dk0_3);
            dv0_3 = fma(pv, g4_3, dv0_3);
            dk0_4 = fma(ds, q4_4, dk0_4);
            dv0_4 = fma(pv, g4_4, dv0_4);
            dk0_5 = fma(ds, q4_5, dk0_5);
            dv0_5 = fma(pv, g4_5, dv0_5);
            dk0_6 = fma(ds, q4_6, dk0_6);
            dv0_6 = fma(pv, g4_6, dv0_6);
            dk0_7 = fma(ds, q4_7, dk0_7);
            dv0_7 = fma(pv, g4_7, dv0_7);
            dk0_8 = fma(ds, q4_8, dk0_8);
            dv0_8 = fma(pv, g4_8, dv0_8);
            dk0_9 = fma(ds, q4_9, dk0_9);
            dv0_9 = fma(pv, g4_9, dv0_9);
            dk0_10 = fma(ds, q4_10, dk0_10);
            dv0_10 = fma(pv, g4_10, dv0_10);
            dk0_11 = fma(ds, q4_11, dk0_11);
            dv0_11 = fma(pv, g4_11, dv0_11);
            dk0_12 = fma(ds, q4_12, dk0_12);
            dv0_12 = fma(pv, g4_12, dv0_12);
            dk0_13 = fma(ds, q4_13, dk0_13);
            dv0_13 = fma(pv, g4_13, dv0_13);
            dk0_14 = fma(ds, q4_14, dk0_14);
            dv0_14 = fma(pv, g4_14, dv0_14);
            dk0_15 = fma(ds, q4_15, dk0_15);
            dv0_15 = fma(pv, g4_15, dv0_15);
        }
        {
            var sv = q4_0 * kk1_0;
            sv = fma(q4_1, kk1_1, sv);
            sv = fma(q4_2, kk1_2, sv);
            sv = fma(q4_3, kk1_3, sv);
            sv = fma(q4_4, kk1_4, sv);
            sv = fma(q4_5, kk1_5, sv);
            sv = fma(q4_6, kk1_6, sv);
            sv = fma(q4_7, kk1_7, sv);
            sv = fma(q4_8, kk1_8, sv);
            sv = fma(q4_9, kk1_9, sv);
            sv = fma(q4_10, kk1_10, sv);
            sv = fma(q4_11, kk1_11, sv);
            sv = fma(q4_12, kk1_12, sv);
            sv = fma(q4_13, kk1_13, sv);
            sv = fma(q4_14, kk1_14, sv);
            sv = fma(q4_15, kk1_15, sv);
            var dp = g4_0 * vv1_0;
            dp = fma(g4_1, vv1_1, dp);
            dp = fma(g4_2, vv1_2, dp);
            dp = fma(g4_3, vv1_3, dp);
            dp = fma(g4_4, vv1_4, dp);
            dp = fma(g4_5, vv1_5, dp);
            dp = fma(g4_6, vv1_6, dp);
            dp = fma(g4_7, vv1_7, dp);
            dp = fma(g4_8, vv1_8, dp);
            dp = fma(g4_9, vv1_9, dp);
            dp = fma(g4_10, vv1_10, dp);
            dp = fma(g4_11, vv1_11, dp);
            dp = fma(g4_12, vv1_12, dp);
            dp = fma(g4_13, vv1_13, dp);
            dp = fma(g4_14, vv1_14, dp);
            dp = fma(g4_15, vv1_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse4);
            if (l0 + 4u >= p.l || (CAUSAL == 1u && sc1 > l0 + 4u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd4) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q4_0, dk1_0);
            dv1_0 = fma(pv, g4_0, dv1_0);
            dk1_1 = fma(ds, q4_1, dk1_1);
            dv1_1 = fma(pv, g4_1, dv1_1);
            dk1_2 = fma(ds, q4_2, dk1_2);
            dv1_2 = fma(pv, g4_2, dv1_2);
            dk1_3 = fma(ds, q4_3, dk1_3);
            dv1_3 = fma(pv, g4_3, dv1_3);
            dk1_4 = fma(ds, q4_4, dk1_4);
            dv1_4 = fma(pv, g4_4, dv1_4);
            dk1_5 = fma(ds, q4_5, dk1_5);
            dv1_5 = fma(pv, g4_5, dv1_5);
            dk1_6 = fma(ds, q4_6, dk1_6);
            dv1_6 = fma(pv, g4_6, dv1_6);
            dk1_7 = fma(ds, q4_7, dk1_7);
            dv1_7 = fma(pv, g4_7, dv1_7);
            dk1_8 = fma(ds, q4_8, dk1_8);
            dv1_8 = fma(pv, g4_8, dv1_8);
            dk1_9 = fma(ds, q4_9, dk1_9);
            dv1_9 = fma(pv, g4_9, dv1_9);
            dk1_10 = fma(ds, q4_10, dk1_10);
            dv1_10 = fma(pv, g4_10, dv1_10);
            dk1_11 = fma(ds, q4_11, dk1_11);
            dv1_11 = fma(pv, g4_11, dv1_11);
            dk1_12 = fma(ds, q4_12, dk1_12);
            dv1_12 = fma(pv, g4_12, dv1_12);
            dk1_13 = fma(ds, q4_13, dk1_13);
            dv1_13 = fma(pv, g4_13, dv1_13);
            dk1_14 = fma(ds, q4_14, dk1_14);
            dv1_14 = fma(pv, g4_14, dv1_14);
            dk1_15 = fma(ds, q4_15, dk1_15);
            dv1_15 = fma(pv, g4_15, dv1_15);
        }
        let lse5 = subgroupBroadcast(lsel, 5u);
        let dd5 = subgroupBroadcast(ddl, 5u);
        let q5_0 = subgroupBroadcast(ql0, 5u);
        let g5_0 = subgroupBroadcast(gl0, 5u);
        let q5_1 = subgroupBroadcast(ql1, 5u);
        let g5_1 = subgroupBroadcast(gl1, 5u);
        let q5_2 = subgroupBroadcast(ql2, 5u);
        let g5_2 = subgroupBroadcast(gl2, 5u);
        let q5_3 = subgroupBroadcast(ql3, 5u);
        let g5_3 = subgroupBroadcast(gl3, 5u);
        let q5_4 = subgroupBroadcast(ql4, 5u);
        let g5_4 = subgroupBroadcast(gl4, 5u);
        let q5_5 = subgroupBroadcast(ql5, 5u);
        let g5_5 = subgroupBroadcast(gl5, 5u);
        let q5_6 = subgroupBroadcast(ql6, 5u);
        let g5_6 = subgroupBroadcast(gl6, 5u);
        let q5_7 = subgroupBroadcast(ql7, 5u);
        let g5_7 = subgroupBroadcast(gl7, 5u);
        let q5_8 = subgroupBroadcast(ql8, 5u);
        let g5_8 = subgroupBroadcast(gl8, 5u);
        let q5_9 = subgroupBroadcast(ql9, 5u);
        let g5_9 = subgroupBroadcast(gl9, 5u);
        let q5_10 = subgroupBroadcast(ql10, 5u);
        let g5_10 = subgroupBroadcast(gl10, 5u);
        let q5_11 = subgroupBroadcast(ql11, 5u);
        let g5_11 = subgroupBroadcast(gl11, 5u);
        let q5_12 = subgroupBroadcast(ql12, 5u);
        let g5_12 = subgroupBroadcast(gl12, 5u);
        let q5_13 = subgroupBroadcast(ql13, 5u);
        let g5_13 = subgroupBroadcast(gl13, 5u);
        let q5_14 = subgroupBroadcast(ql14, 5u);
        let g5_14 = subgroupBroadcast(gl14, 5u);
        let q5_15 = subgroupBroadcast(ql15, 5u);
        let g5_15 = subgroupBroadcast(gl15, 5u);
        {
            var sv = q5_0 * kk0_0;
            sv = fma(q5_1, kk0_1, sv);
            sv = fma(q5_2, kk0_2, sv);
            sv = fma(q5_3, kk0_3, sv);
            sv = fma(q5_4, kk0_4, sv);
            sv = fma(q5_5, kk0_5, sv);
            sv = fma(q5_6, kk0_6, sv);
            sv = fma(q5_7, kk0_7, sv);
            sv = fma(q5_8, kk0_8, sv);
            sv = fma(q5_9, kk0_9, sv);
            sv = fma(q5_10, kk0_10, sv);
            sv = fma(q5_11, kk0_11, sv);
            sv = fma(q5_12, kk0_12, sv);
            sv = fma(q5_13, kk0_13, sv);
            sv = fma(q5_14, kk0_14, sv);
            sv = fma(q5_15, kk0_15, sv);
            var dp = g5_0 * vv0_0;
            dp = fma(g5_1, vv0_1, dp);
            dp = fma(g5_2, vv0_2, dp);
            dp = fma(g5_3, vv0_3, dp);
            dp = fma(g5_4, vv0_4, dp);
            dp = fma(g5_5, vv0_5, dp);
            dp = fma(g5_6, vv0_6, dp);
            dp = fma(g5_7, vv0_7, dp);
            dp = fma(g5_8, vv0_8, dp);
            dp = fma(g5_9, vv0_9, dp);
            dp = fma(g5_10, vv0_10, dp);
            dp = fma(g5_11, vv0_11, dp);
            dp = fma(g5_12, vv0_12, dp);
            dp = fma(g5_13, vv0_13, dp);
            dp = fma(g5_14, vv0_14, dp);
            dp = fma(g5_15, vv0_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse5);
            if (l0 + 5u >= p.l || (CAUSAL == 1u && sc0 > l0 + 5u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd5) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q5_0, dk0_0);
            dv0_0 = fma(pv, g5_0, dv0_0);
            dk0_1 = fma(ds, q5_1, dk0_1);
            dv0_1 = fma(pv, g5_1, dv0_1);
            dk0_2 = fma(ds, q5_2, dk0_2);
            dv0_2 = fma(pv, g5_2, dv0_2);
            dk0_3 = fma(ds, q5_3, dk0_3);
            dv0_3 = fma(pv, g5_3, dv0_3);
            dk0_4 = fma(ds, q5_4, dk0_4);
            dv0_4 = fma(pv, g5_4, dv0_4);
            dk0_5 = fma(ds, q5_5, dk0_5);
            dv0_5 = fma(pv, g5_5, dv0_5);
            dk0_6 = fma(ds, q5_6, dk0_6);
            dv0_6 = fma(pv, g5_6, dv0_6);
            dk0_7 = fma(ds, q5_7, dk0_7);
            dv0_7 = fma(pv, g5_7, dv0_7);
            dk0_8 = fma(ds, q5_8, dk0_8);
            dv0_8 = fma(pv, g5_8, dv0_8);
            dk0_9 = fma(ds, q5_9, dk0_9);
            dv0_9 = fma(pv, g5_9, dv0_9);
            dk0_10 = fma(ds, q5_10, dk0_10);
            dv0_10 = fma(pv, g5_10, dv0_10);
            dk0_11 = fma(ds, q5_11, dk0_11);
            dv0_11 = fma(pv, g5_11, dv0_11);
            dk0_12 = fma(ds, q5_12, dk0_12);
            dv0_12 = fma(pv, g5_12, dv0_12);
            dk0_13 = fma(ds, q5_13, dk0_13);
            dv0_13 = fma(pv, g5_13, dv0_13);
            dk0_14 = fma(ds, q5_14, dk0_14);
            dv0_14 = fma(pv, g5_14, dv0_14);
            dk0_15 = fma(ds, q5_15, dk0_15);
            dv0_15 = fma(pv, g5_15, dv0_15);
        }
        {
            var sv = q5_0 * kk1_0;
            sv = fma(q5_1, kk1_1, sv);
            sv = fma(q5_2, kk1_2, sv);
            sv = fma(q5_3, kk1_3, sv);
            sv = fma(q5_4, kk1_4, sv);
            sv = fma(q5_5, kk1_5, sv);
            sv = fma(q5_6, kk1_6, sv);
            sv = fma(q5_7, kk1_7, sv);
            sv = fma(q5_8, kk1_8, sv);
            sv = fma(q5_9, kk1_9, sv);
            sv = fma(q5_10, kk1_10, sv);
            sv = fma(q5_11, kk1_11, sv);
            sv = fma(q5_12, kk1_12, sv);
            sv = fma(q5_13, kk1_13, sv);
            sv = fma(q5_14, kk1_14, sv);
            sv = fma(q5_15, kk1_15, sv);
            var dp = g5_0 * vv1_0;
            dp = fma(g5_1, vv1_1, dp);
            dp = fma(g5_2, vv1_2, dp);
            dp = fma(g5_3, vv1_3, dp);
            dp = fma(g5_4, vv1_4, dp);
            dp = fma(g5_5, vv1_5, dp);
            dp = fma(g5_6, vv1_6, dp);
            dp = fma(g5_7, vv1_7, dp);
            dp = fma(g5_8, vv1_8, dp);
            dp = fma(g5_9, vv1_9, dp);
            dp = fma(g5_10, vv1_10, dp);
            dp = fma(g5_11, vv1_11, dp);
            dp = fma(g5_12, vv1_12, dp);
            dp = fma(g5_13, vv1_13, dp);
            dp = fma(g5_14, vv1_14, dp);
            dp = fma(g5_15, vv1_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse5);
            if (l0 + 5u >= p.l || (CAUSAL == 1u && sc1 > l0 + 5u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd5) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q5_0, dk1_0);
            dv1_0 = fma(pv, g5_0, dv1_0);
            dk1_1 = fma(ds, q5_1, dk1_1);
            dv1_1 = fma(pv, g5_1, dv1_1);
            dk1_2 = fma(ds, q5_2, dk1_2);
            dv1_2 = fma(pv, g5_2, dv1_2);
            dk1_3 = fma(ds, q5_3, dk1_3);
            dv1_3 = fma(pv, g5_3, dv1_3);
            dk1_4 = fma(ds, q5_4, dk1_4);
            dv1_4 = fma(pv, g5_4, dv1_4);
            dk1_5 = fma(ds, q5_5, dk1_5);
            dv1_5 = fma(pv, g5_5, dv1_5);
            dk1_6 = fma(ds, q5_6, dk1_6);
            dv1_6 = fma(pv, g5_6, dv1_6);
            dk1_7 = fma(ds, q5_7, dk1_7);
            dv1_7 = fma(pv, g5_7, dv1_7);
            dk1_8 = fma(ds, q5_8, dk1_8);
            dv1_8 = fma(pv, g5_8, dv1_8);
            dk1_9 = fma(ds, q5_9, dk1_9);
            dv1_9 = fma(pv, g5_9, dv1_9);
            dk1_10 = fma(ds, q5_10, dk1_10);
            dv1_10 = fma(pv, g5_10, dv1_10);
            dk1_11 = fma(ds, q5_11, dk1_11);
            dv1_11 = fma(pv, g5_11, dv1_11);
            dk1_12 = fma(ds, q5_12, dk1_12);
            dv1_12 = fma(pv, g5_12, dv1_12);
            dk1_13 = fma(ds, q5_13, dk1_13);
            dv1_13 = fma(pv, g5_13, dv1_13);
            dk1_14 = fma(ds, q5_14, dk1_14);
            dv1_14 = fma(pv, g5_14, dv1_14);
            dk1_15 = fma(ds, q5_15, dk1_15);
            dv1_15 = fma(pv, g5_15, dv1_15);
        }
        let lse6 = subgroupBroadcast(lsel, 6u);
        let dd6 = subgroupBroadcast(ddl, 6u);
        let q6_0 = subgroupBroadcast(ql0, 6u);
        let g6_0 = subgroupBroadcast(gl0, 6u);
        let q6_1 = subgroupBroadcast(ql1, 6u);
        let g6_1 = subgroupBroadcast(gl1, 6u);
        let q6_2 = subgroupBroadcast(ql2, 6u);
        let g6_2 = subgroupBroadcast(gl2, 6u);
        let q6_3 = subgroupBroadcast(ql3, 6u);
        let g6_3 = subgroupBroadcast(gl3, 6u);
        let q6_4 = subgroupBroadcast(ql4, 6u);
        let g6_4 = subgroupBroadcast(gl4, 6u);
        let q6_5 = subgroupBroadcast(ql5, 6u);
        let g6_5 = subgroupBroadcast(gl5, 6u);
        let q6_6 = subgroupBroadcast(ql6, 6u);
        let g6_6 = subgroupBroadcast(gl6, 6u);
        let q6_7 = subgroupBroadcast(ql7, 6u);
        let g6_7 = subgroupBroadcast(gl7, 6u);
        let q6_8 = subgroupBroadcast(ql8, 6u);
        let g6_8 = subgroupBroadcast(gl8, 6u);
        let q6_9 = subgroupBroadcast(ql9, 6u);
        let g6_9 = subgroupBroadcast(gl9, 6u);
        let q6_10 = subgroupBroadcast(ql10, 6u);
        let g6_10 = subgroupBroadcast(gl10, 6u);
        let q6_11 = subgroupBroadcast(ql11, 6u);
        let g6_11 = subgroupBroadcast(gl11, 6u);
        let q6_12 = subgroupBroadcast(ql12, 6u);
        let g6_12 = subgroupBroadcast(gl12, 6u);
        let q6_13 = subgroupBroadcast(ql13, 6u);
        let g6_13 = subgroupBroadcast(gl13, 6u);
        let q6_14 = subgroupBroadcast(ql14, 6u);
        let g6_14 = subgroupBroadcast(gl14, 6u);
        let q6_15 = subgroupBroadcast(ql15, 6u);
        let g6_15 = subgroupBroadcast(gl15, 6u);
        {
            var sv = q6_0 * kk0_0;
            sv = fma(q6_1, kk0_1, sv);
            sv = fma(q6_2, kk0_2, sv);
            sv = fma(q6_3, kk0_3, sv);
            sv = fma(q6_4, kk0_4, sv);
            sv = fma(q6_5, kk0_5, sv);
            sv = fma(q6_6, kk0_6, sv);
            sv = fma(q6_7, kk0_7, sv);
            sv = fma(q6_8, kk0_8, sv);
            sv = fma(q6_9, kk0_9, sv);
            sv = fma(q6_10, kk0_10, sv);
            sv = fma(q6_11, kk0_11, sv);
            sv = fma(q6_12, kk0_12, sv);
            sv = fma(q6_13, kk0_13, sv);
            sv = fma(q6_14, kk0_14, sv);
            sv = fma(q6_15, kk0_15, sv);
            var dp = g6_0 * vv0_0;
            dp = fma(g6_1, vv0_1, dp);
            dp = fma(g6_2, vv0_2, dp);
            dp = fma(g6_3, vv0_3, dp);
            dp = fma(g6_4, vv0_4, dp);
            dp = fma(g6_5, vv0_5, dp);
            dp = fma(g6_6, vv0_6, dp);
            dp = fma(g6_7, vv0_7, dp);
            dp = fma(g6_8, vv0_8, dp);
            dp = fma(g6_9, vv0_9, dp);
            dp = fma(g6_10, vv0_10, dp);
            dp = fma(g6_11, vv0_11, dp);
            dp = fma(g6_12, vv0_12, dp);
            dp = fma(g6_13, vv0_13, dp);
            dp = fma(g6_14, vv0_14, dp);
            dp = fma(g6_15, vv0_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse6);
            if (l0 + 6u >= p.l || (CAUSAL == 1u && sc0 > l0 + 6u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd6) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q6_0, dk0_0);
            dv0_0 = fma(pv, g6_0, dv0_0);
            dk0_1 = fma(ds, q6_1, dk0_1);
            dv0_1 = fma(pv, g6_1, dv0_1);
            dk0_2 = fma(ds, q6_2, dk0_2);
            dv0_2 = fma(pv, g6_2, dv0_2);
            dk0_3 = fma(ds, q6_3, dk0_3);
            dv0_3 = fma(pv, g6_3, dv0_3);
            dk0_4 = fma(ds, q6_4, dk0_4);
            dv0_4 = fma(pv, g6_4, dv0_4);
            dk0_5 = fma(ds, q6_5, dk0_5);
            dv0_5 = fma(pv, g6_5, dv0_5);
            dk0_6 = fma(ds, q6_6, dk0_6);
            dv0_6 = fma(pv, g6_6, dv0_6);
            dk0_7 = fma(ds, q6_7, dk0_7);
            dv0_7 = fma(pv, g6_7, dv0_7);
            dk0_8 = fma(ds, q6_8, dk0_8);
            dv0_8 = fma(pv, g6_8, dv0_8);
            dk0_9 = fma(ds, q6_9, dk0_9);
            dv0_9 = fma(pv, g6_9, dv0_9);
            dk0_10 = fma(ds, q6_10, dk0_10);
            dv0_10 = fma(pv, g6_10, dv0_10);
            dk0_11 = fma(ds, q6_11, dk0_11);
            dv0_11 = fma(pv, g6_11, dv0_11);
            dk0_12 = fma(ds, q6_12, dk0_12);
            dv0_12 = fma(pv, g6_12, dv0_12);
            dk0_13 = fma(ds, q6_13, dk0_13);
            dv0_13 = fma(pv, g6_13, dv0_13);
            dk0_14 = fma(ds, q6_14, dk0_14);
            dv0_14 = fma(pv, g6_14, dv0_14);
            dk0_15 = fma(ds, q6_15, dk0_15);
            dv0_15 = fma(pv, g6_15, dv0_15);
        }
        {
            var sv = q6_0 * kk1_0;
            sv = fma(q6_1, kk1_1, sv);
            sv = fma(q6_2, kk1_2, sv);
            sv = fma(q6_3, kk1_3, sv);
            sv = fma(q6_4, kk1_4, sv);
            sv = fma(q6_5, kk1_5, sv);
            sv = fma(q6_6, kk1_6, sv);
            sv = fma(q6_7, kk1_7, sv);
            sv = fma(q6_8, kk1_8, sv);
            sv = fma(q6_9, kk1_9, sv);
            sv = fma(q6_10, kk1_10, sv);
            sv = fma(q6_11, kk1_11, sv);
            sv = fma(q6_12, kk1_12, sv);
            sv = fma(q6_13, kk1_13, sv);
            sv = fma(q6_14, kk1_14, sv);
            sv = fma(q6_15, kk1_15, sv);
            var dp = g6_0 * vv1_0;
            dp = fma(g6_1, vv1_1, dp);
            dp = fma(g6_2, vv1_2, dp);
            dp = fma(g6_3, vv1_3, dp);
            dp = fma(g6_4, vv1_4, dp);
            dp = fma(g6_5, vv1_5, dp);
            dp = fma(g6_6, vv1_6, dp);
            dp = fma(g6_7, vv1_7, dp);
            dp = fma(g6_8, vv1_8, dp);
            dp = fma(g6_9, vv1_9, dp);
            dp = fma(g6_10, vv1_10, dp);
            dp = fma(g6_11, vv1_11, dp);
            dp = fma(g6_12, vv1_12, dp);
            dp = fma(g6_13, vv1_13, dp);
            dp = fma(g6_14, vv1_14, dp);
            dp = fma(g6_15, vv1_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse6);
            if (l0 + 6u >= p.l || (CAUSAL == 1u && sc1 > l0 + 6u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd6) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q6_0, dk1_0);
            dv1_0 = fma(pv, g6_0, dv1_0);
            dk1_1 = fma(ds, q6_1, dk1_1);
            dv1_1 = fma(pv, g6_1, dv1_1);
            dk1_2 = fma(ds, q6_2, dk1_2);
            dv1_2 = fma(pv, g6_2, dv1_2);
            dk1_3 = fma(ds, q6_3, dk1_3);
            dv1_3 = fma(pv, g6_3, dv1_3);
            dk1_4 = fma(ds, q6_4, dk1_4);
            dv1_4 = fma(pv, g6_4, dv1_4);
            dk1_5 = fma(ds, q6_5, dk1_5);
            dv1_5 = fma(pv, g6_5, dv1_5);
            dk1_6 = fma(ds, q6_6, dk1_6);
            dv1_6 = fma(pv, g6_6, dv1_6);
            dk1_7 = fma(ds, q6_7, dk1_7);
            dv1_7 = fma(pv, g6_7, dv1_7);
            dk1_8 = fma(ds, q6_8, dk1_8);
            dv1_8 = fma(pv, g6_8, dv1_8);
            dk1_9 = fma(ds, q6_9, dk1_9);
            dv1_9 = fma(pv, g6_9, dv1_9);
            dk1_10 = fma(ds, q6_10, dk1_10);
            dv1_10 = fma(pv, g6_10, dv1_10);
            dk1_11 = fma(ds, q6_11, dk1_11);
            dv1_11 = fma(pv, g6_11, dv1_11);
            dk1_12 = fma(ds, q6_12, dk1_12);
            dv1_12 = fma(pv, g6_12, dv1_12);
            dk1_13 = fma(ds, q6_13, dk1_13);
            dv1_13 = fma(pv, g6_13, dv1_13);
            dk1_14 = fma(ds, q6_14, dk1_14);
            dv1_14 = fma(pv, g6_14, dv1_14);
            dk1_15 = fma(ds, q6_15, dk1_15);
            dv1_15 = fma(pv, g6_15, dv1_15);
        }
        let lse7 = subgroupBroadcast(lsel, 7u);
        let dd7 = subgroupBroadcast(ddl, 7u);
        let q7_0 = subgroupBroadcast(ql0, 7u);
        let g7_0 = subgroupBroadcast(gl0, 7u);
        let q7_1 = subgroupBroadcast(ql1, 7u);
        let g7_1 = subgroupBroadcast(gl1, 7u);
        let q7_2 = subgroupBroadcast(ql2, 7u);
        let g7_2 = subgroupBroadcast(gl2, 7u);
        let q7_3 = subgroupBroadcast(ql3, 7u);
        let g7_3 = subgroupBroadcast(gl3, 7u);
        let q7_4 = subgroupBroadcast(ql4, 7u);
        let g7_4 = subgroupBroadcast(gl4, 7u);
        let q7_5 = subgroupBroadcast(ql5, 7u);
        let g7_5 = subgroupBroadcast(gl5, 7u);
        let q7_6 = subgroupBroadcast(ql6, 7u);
        let g7_6 = subgroupBroadcast(gl6, 7u);
        let q7_7 = subgroupBroadcast(ql7, 7u);
        let g7_7 = subgroupBroadcast(gl7, 7u);
        let q7_8 = subgroupBroadcast(ql8, 7u);
        let g7_8 = subgroupBroadcast(gl8, 7u);
        let q7_9 = subgroupBroadcast(ql9, 7u);
        let g7_9 = subgroupBroadcast(gl9, 7u);
        let q7_10 = subgroupBroadcast(ql10, 7u);
        let g7_10 = subgroupBroadcast(gl10, 7u);
        let q7_11 = subgroupBroadcast(ql11, 7u);
        let g7_11 = subgroupBroadcast(gl11, 7u);
        let q7_12 = subgroupBroadcast(ql12, 7u);
        let g7_12 = subgroupBroadcast(gl12, 7u);
        let q7_13 = subgroupBroadcast(ql13, 7u);
        let g7_13 = subgroupBroadcast(gl13, 7u);
        let q7_14 = subgroupBroadcast(ql14, 7u);
        let g7_14 = subgroupBroadcast(gl14, 7u);
        let q7_15 = subgroupBroadcast(ql15, 7u);
        let g7_15 = subgroupBroadcast(gl15, 7u);
        {
            var sv = q7_0 * kk0_0;
            sv = fma(q7_1, kk0_1, sv);
            sv = fma(q7_2, kk0_2, sv);
            sv = fma(q7_3, kk0_3, sv);
            sv = fma(q7_4, kk0_4, sv);
            sv = fma(q7_5, kk0_5, sv);
            sv = fma(q7_6, kk0_6, sv);
            sv = fma(q7_7, kk0_7, sv);
            sv = fma(q7_8, kk0_8, sv);
            sv = fma(q7_9, kk0_9, sv);
            sv = fma(q7_10, kk0_10, sv);
            sv = fma(q7_11, kk0_11, sv);
            sv = fma(q7_12, kk0_12, sv);
            sv = fma(q7_13, kk0_13, sv);
            sv = fma(q7_14, kk0_14, sv);
            sv = fma(q7_15, kk0_15, sv);
            var dp = g7_0 * vv0_0;
            dp = fma(g7_1, vv0_1, dp);
            dp = fma(g7_2, vv0_2, dp);
            dp = fma(g7_3, vv0_3, dp);
            dp = fma(g7_4, vv0_4, dp);
            dp = fma(g7_5, vv0_5, dp);
            dp = fma(g7_6, vv0_6, dp);
            dp = fma(g7_7, vv0_7, dp);
            dp = fma(g7_8, vv0_8, dp);
            dp = fma(g7_9, vv0_9, dp);
            dp = fma(g7_10, vv0_10, dp);
            dp = fma(g7_11, vv0_11, dp);
            dp = fma(g7_12, vv0_12, dp);
            dp = fma(g7_13, vv0_13, dp);
            dp = fma(g7_14, vv0_14, dp);
            dp = fma(g7_15, vv0_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse7);
            if (l0 + 7u >= p.l || (CAUSAL == 1u && sc0 > l0 + 7u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd7) * p.scale);
            let pv = vec4<f32>(pr);
            dk0_0 = fma(ds, q7_0, dk0_0);
            dv0_0 = fma(pv, g7_0, dv0_0);
            dk0_1 = fma(ds, q7_1, dk0_1);
            dv0_1 = fma(pv, g7_1, dv0_1);
            dk0_2 = fma(ds, q7_2, dk0_2);
            dv0_2 = fma(pv, g7_2, dv0_2);
            dk0_3 = fma(ds, q7_3, dk0_3);
            dv0_3 = fma(pv, g7_3, dv0_3);
            dk0_4 = fma(ds, q7_4, dk0_4);
            dv0_4 = fma(pv, g7_4, dv0_4);
            dk0_5 = fma(ds, q7_5, dk0_5);
            dv0_5 = fma(pv, g7_5, dv0_5);
            dk0_6 = fma(ds, q7_6, dk0_6);
            dv0_6 = fma(pv, g7_6, dv0_6);
            dk0_7 = fma(ds, q7_7, dk0_7);
            dv0_7 = fma(pv, g7_7, dv0_7);
            dk0_8 = fma(ds, q7_8, dk0_8);
            dv0_8 = fma(pv, g7_8, dv0_8);
            dk0_9 = fma(ds, q7_9, dk0_9);
            dv0_9 = fma(pv, g7_9, dv0_9);
            dk0_10 = fma(ds, q7_10, dk0_10);
            dv0_10 = fma(pv, g7_10, dv0_10);
            dk0_11 = fma(ds, q7_11, dk0_11);
            dv0_11 = fma(pv, g7_11, dv0_11);
            dk0_12 = fma(ds, q7_12, dk0_12);
            dv0_12 = fma(pv, g7_12, dv0_12);
            dk0_13 = fma(ds, q7_13, dk0_13);
            dv0_13 = fma(pv, g7_13, dv0_13);
            dk0_14 = fma(ds, q7_14, dk0_14);
            dv0_14 = fma(pv, g7_14, dv0_14);
            dk0_15 = fma(ds, q7_15, dk0_15);
            dv0_15 = fma(pv, g7_15, dv0_15);
        }
        {
            var sv = q7_0 * kk1_0;
            sv = fma(q7_1, kk1_1, sv);
            sv = fma(q7_2, kk1_2, sv);
            sv = fma(q7_3, kk1_3, sv);
            sv = fma(q7_4, kk1_4, sv);
            sv = fma(q7_5, kk1_5, sv);
            sv = fma(q7_6, kk1_6, sv);
            sv = fma(q7_7, kk1_7, sv);
            sv = fma(q7_8, kk1_8, sv);
            sv = fma(q7_9, kk1_9, sv);
            sv = fma(q7_10, kk1_10, sv);
            sv = fma(q7_11, kk1_11, sv);
            sv = fma(q7_12, kk1_12, sv);
            sv = fma(q7_13, kk1_13, sv);
            sv = fma(q7_14, kk1_14, sv);
            sv = fma(q7_15, kk1_15, sv);
            var dp = g7_0 * vv1_0;
            dp = fma(g7_1, vv1_1, dp);
            dp = fma(g7_2, vv1_2, dp);
            dp = fma(g7_3, vv1_3, dp);
            dp = fma(g7_4, vv1_4, dp);
            dp = fma(g7_5, vv1_5, dp);
            dp = fma(g7_6, vv1_6, dp);
            dp = fma(g7_7, vv1_7, dp);
            dp = fma(g7_8, vv1_8, dp);
            dp = fma(g7_9, vv1_9, dp);
            dp = fma(g7_10, vv1_10, dp);
            dp = fma(g7_11, vv1_11, dp);
            dp = fma(g7_12, vv1_12, dp);
            dp = fma(g7_13, vv1_13, dp);
            dp = fma(g7_14, vv1_14, dp);
            dp = fma(g7_15, vv1_15, dp);
            var pr = exp(sv.x + sv.y + sv.z + sv.w - lse7);
            if (l0 + 7u >= p.l || (CAUSAL == 1u && sc1 > l0 + 7u)) { pr = 0.0; }
            let ds = vec4<f32>(pr * (dp.x + dp.y + dp.z + dp.w - dd7) * p.scale);
            let pv = vec4<f32>(pr);
            dk1_0 = fma(ds, q7_0, dk1_0);
            dv1_0 = fma(pv, g7_0, dv1_0);
            dk1_1 = fma(ds, q7_1, dk1_1);
            dv1_1 = fma(pv, g7_1, dv1_1);
            dk1_2 = fma(ds, q7_2, dk1_2);
            dv1_2 = fma(pv, g7_2, dv1_2);
            dk1_3 = fma(ds, q7_3, dk1_3);
            dv1_3 = fma(pv, g7_3, dv1_3);
            dk1_4 = fma(ds, q7_4, dk1_4);
            dv1_4 = fma(pv, g7_4, dv1_4);
            dk1_5 = fma(ds, q7_5, dk1_5);
            dv1_5 = fma(pv, g7_5, dv1_5);
            dk1_6 = fma(ds, q7_6, dk1_6);
            dv1_6 = fma(pv, g7_6, dv1_6);
            dk1_7 = fma(ds, q7_7, dk1_7);
            dv1_7 = fma(pv, g7_7, dv1_7);
            dk1_8 = fma(ds, q7_8, dk1_8);
            dv1_8 = fma(pv, g7_8, dv1_8);
            dk1_9 = fma(ds, q7_9, dk1_9);
            dv1_9 = fma(pv, g7_9, dv1_9);
            dk1_10 = fma(ds, q7_10, dk1_10);
            dv1_10 = fma(pv, g7_10, dv1_10);
            dk1_11 = fma(ds, q7_11, dk1_11);
            dv1_11 = fma(pv, g7_11, dv1_11);
            dk1_12 = fma(ds, q7_12, dk1_12);
            dv1_12 = fma(pv, g7_12, dv1_12);
            dk1_13 = fma(ds, q7_13, dk1_13);
            dv1_13 = fma(pv, g7_13, dv1_13);
            dk1_14 = fma(ds, q7_14, dk1_14);
            dv1_14 = fma(pv, g7_14, dv1_14);
            dk1_15 = fma(ds, q7_15, dk1_15);
            dv1_15 = fma(pv, g7_15, dv1_15);
        }
    }
    let vo = p.b * p.h * p.s * 16u;
    if (sq0 < p.s) {
        out4[ki0 * 16u + 0u] = dk0_0;
        out4[vo + ki0 * 16u + 0u] = dv0_0;
        out4[ki0 * 16u + 1u] = dk0_1;
        out4[vo + ki0 * 16u + 1u] = dv0_1;
        out4[ki0 * 16u + 2u] = dk0_2;
        out4[vo + ki0 * 16u + 2u] = dv0_2;
        out4[ki0 * 16u + 3u] = dk0_3;
        out4[vo + ki0 * 16u + 3u] = dv0_3;
        out4[ki0 * 16u + 4u] = dk0_4;
        out4[vo + ki0 * 16u + 4u] = dv0_4;
        out4[ki0 * 16u + 5u] = dk0_5;
        out4[vo + ki0 * 16u + 5u] = dv0_5;
        out4[ki0 * 16u + 6u] = dk0_6;
        out4[vo + ki0 * 16u + 6u] = dv0_6;
        out4[ki0 * 16u + 7u] = dk0_7;
        out4[vo + ki0 * 16u + 7u] = dv0_7;
        out4[ki0 * 16u + 8u] = dk0_8;
        out4[vo + ki0 * 16u + 8u] = dv0_8;
        out4[ki0 * 16u + 9u] = dk0_9;
        out4[vo + ki0 * 16u + 9u] = dv0_9;
        out4[ki0 * 16u + 10u] = dk0_10;
        out4[vo + ki0 * 16u + 10u] = dv0_10;
        out4[ki0 * 16u + 11u] = dk0_11;
        out4[vo + ki0 * 16u + 11u] = dv0_11;
        out4[ki0 * 16u + 12u] = dk0_12;
        out4[vo + ki0 * 16u + 12u] = dv0_12;
        out4[ki0 * 16u + 13u] = dk0_13;
        out4[vo + ki0 * 16u + 13u] = dv0_13;
        out4[ki0 * 16u + 14u] = dk0_14;
        out4[vo + ki0 * 16u + 14u] = dv0_14;
        out4[ki0 * 16u + 15u] = dk0_15;
        out4[vo + ki0 * 16u + 15u] = dv0_15;
    }
    if (sq1 < p.s) {
        out4[ki1 * 16u + 0u] = dk1_0;
        out4[vo + ki1 * 16u + 0u] = dv1_0;
        out4[ki1 * 16u + 1u] = dk1_1;
        out4[vo + ki1 * 16u + 1u] = dv1_1;
        out4[ki1 * 16u + 2u] = dk1_2;
        out4[vo + ki1 * 16u + 2u] = dv1_2;
        out4[ki1 * 16u + 3u] = dk1_3;
        out4[vo + ki1 * 16u + 3u] = dv1_3;
        out4[ki1 * 16u + 4u] = dk1_4;
        out4[vo + ki1 * 16u + 4u] = dv1_4;
        out4[ki1 * 16u + 5u] = dk1_5;
        out4[vo + ki1 * 16u + 5u] = dv1_5;
        out4[ki1 * 16u + 6u] = dk1_6;
        out4[vo + ki1 * 16u + 6u] = dv1_6;
        out4[ki1 * 16u + 7u] = dk1_7;
        out4[vo + ki1 * 16u + 7u] = dv1_7;
        out4[ki1 * 16u + 8u] = dk1_8;
        out4[vo + ki1 * 16u + 8u] = dv1_8;
        out4[ki1 * 16u + 9u] = dk1_9;
        out4[vo + ki1 * 16u + 9u] = dv1_9;
        out4[ki1 * 16u + 10u] = dk1_10;
        out4[vo + ki1 * 16u + 10u] = dv1_10;
        out4[ki1 * 16u + 11u] = dk1_11;
        out4[vo + ki1 * 16u + 11u] = dv1_11;
        out4[ki1 * 16u + 12u] = dk1_12;
        out4[vo + ki1 * 16u + 12u] = dv1_12;
        out4[ki1 * 16u + 13u] = dk1_13;
        out4[vo + ki1 * 16u + 13u] = dv1_13;
        out4[ki1 * 16u + 14u] = dk1_14;
        out4[vo + ki1 * 16u + 14u] = dv1_14;
        out4[ki1 * 16u + 15u] = dk1_15;
        out4[vo + ki1 * 16u + 15u] = dv1_15;
    }
}

// #end generated sg
// #endif
