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

// forward_tiled (discrete and integrated GPUs; D, Dv multiples of 4 up to 64, any mask):
// flash-style. A workgroup owns 64 query rows of one head (one per invocation, its query row and
// output accumulators in registers) and walks the keys in blocks of 32 that it loads into
// workgroup memory together, so K and V are read from global memory once per 64 queries instead
// of once per query. The online softmax is the streaming one above.
// Grid: x = ceil(L / 64), heads folded over y and z (as the lanes kernels).
const FQ: u32 = 64u;
const FK: u32 = 32u;
var<workgroup> fk: array<vec4<f32>, 512>; // [key][d / 4] of a key block: FK x 16
var<workgroup> fv: array<vec4<f32>, 512>; // [key][dv / 4] of its values

@compute @workgroup_size(64)
fn forward_tiled(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let bh = wid.y + wid.z * 65535u;
    let heads = bh < p.b * p.h;  // uniform: no return before the barriers
    let l = wid.x * FQ + lid.x;
    let lc = min(l, p.l - 1u);
    let bhc = min(bh, p.b * p.h - 1u);
    let qi = bhc * p.l + lc;
    let d4 = p.d / 4u;
    let dv4 = p.dv / 4u;
    var qr: array<vec4<f32>, 16>;
    var acc: array<vec4<f32>, 16>;
    for (var j = 0u; j < d4; j++) { qr[j] = q4[qi * d4 + j]; }
    for (var j = 0u; j < dv4; j++) { acc[j] = vec4<f32>(0.0); }
    let bb = bhc / p.h;
    let hh = bhc % p.h;
    var m = NEG_INF;
    var sum = 0.0;
    var send = p.s;
    if (CAUSAL == 1u) { send = min(p.s, wid.x * FQ + FQ); }  // keys past the block's last row are all masked
    for (var s0 = 0u; s0 < send; s0 += FK) {
        for (var i = lid.x; i < FK * 16u; i += FQ) {
            let t = i / 16u;
            let j = i % 16u;
            let s = s0 + t;
            var kv = vec4<f32>(0.0);
            var vv = vec4<f32>(0.0);
            if (heads && s < p.s) {
                let row = bhc * p.s + s;
                if (j < d4) { kv = k4[row * d4 + j]; }
                if (j < dv4) { vv = v4[row * dv4 + j]; }
            }
            fk[i] = kv;
            fv[i] = vv;
        }
        workgroupBarrier();
        let n = min(FK, send - s0);
        for (var t = 0u; t < n; t++) {
            let s = s0 + t;
            var dot = vec4<f32>(0.0);
            for (var j = 0u; j < d4; j++) { dot = fma(qr[j], fk[t * 16u + j], dot); }
            var sc = (dot.x + dot.y + dot.z + dot.w) * p.scale;
            if (HAS_MASK == 1u) { sc += mask[bb * p.ms.x + hh * p.ms.y + lc * p.ms.z + s * p.ms.w]; }
            sc = max(sc, NEG_INF);
            if ((CAUSAL == 1u && s > lc) || sc <= NEG_INF) { continue; }
            let mn = max(m, sc);
            let corr = exp(m - mn);
            let w = exp(sc - mn);
            sum = sum * corr + w;
            for (var j = 0u; j < dv4; j++) { acc[j] = fma(vec4<f32>(w), fv[t * 16u + j], acc[j] * corr); }
            m = mn;
        }
        workgroupBarrier();
    }
    if (heads && l < p.l) {
        let ob = (bh * p.l + l) * p.dv;
        for (var j = 0u; j < dv4; j++) {
            let o = acc[j] / sum;
            b5[ob + 4u * j] = o.x;
            b5[ob + 4u * j + 1u] = o.y;
            b5[ob + 4u * j + 2u] = o.z;
            b5[ob + 4u * j + 3u] = o.w;
        }
    }
}
