// Cost volumes of the stereo branch. left / right features (B, C, H, W); disparity d pairs left
// pixel w with right pixel w - d. Every backward is a gather over the outputs that read an input
// element (no atomics): a left element is read by its own pixel's D disparities, a right element
// at w' by the left pixels w' + d.
//   group_corr (B, G, D, H, W): mean over the C / G channels of a group of left * right; 0 where
//     w < d. (The cosine variant normalizes the group vectors with ordinary ops first.) When the
//     row is short next to D, the op runs it as a batched matmul (all pairs of a row, on the
//     tuned GEMM) and takes the band w2 = w - d with `band`; else group_corr_forward gathers.
//   band (B, G, D, H, W) from all-pairs rows (B, G, H, W, W): a[.., w, w - d] * p.f0.
//   concat_volume (B, 2C, D, H, W): left in the first C channels, right shifted by d in the
//     others (0 where w < d).
//   corr_lookup (B, 2r + 1, H, W): a row volume (B, H, W, W2) sampled linearly at coords + k - r
//     (k = 0 .. 2r) along its last axis, zero outside [0, W2 - 1] (RAFT-Stereo's lookup).
@group(0) @binding(0) var<uniform> p: StereoP;
@group(0) @binding(1) var<storage, read_write> b1: array<f32>;
@group(0) @binding(2) var<storage, read_write> b2: array<f32>;
@group(0) @binding(3) var<storage, read_write> b3: array<f32>;
@group(0) @binding(4) var<storage, read_write> b4: array<f32>;

fn feat(bb: u32, ch: u32, hh: u32, ww: u32) -> u32 {
    return ((bb * p.c + ch) * p.h + hh) * p.w + ww;
}

// (b, c, h, w) of element e of a (B, C, H, W) feature map.
fn bchw(e: u32) -> vec4<u32> {
    return vec4<u32>(e / (p.w * p.h * p.c), (e / (p.w * p.h)) % p.c, (e / p.w) % p.h, e % p.w);
}

// b1 = left, b2 = right, b3 = out (B, G, D, H, W). One invocation: a tile of 8 disparities x 4
// pixels of a row, so that each channel's 4 left and 11 right values feed 32 products (the plain
// gather read 2 per product; on lavapipe a storage read is a per-lane load).
const CORR_TD: u32 = 8u;
const CORR_TW: u32 = 4u;
@compute @workgroup_size(64)
fn group_corr_forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    let wq = (p.w + CORR_TW - 1u) / CORR_TW;
    let dq = (p.d + CORR_TD - 1u) / CORR_TD;
    if (e >= p.b * p.g * dq * p.h * wq) { return; }
    let w0 = (e % wq) * CORR_TW;
    let hh = (e / wq) % p.h;
    let d0 = ((e / (wq * p.h)) % dq) * CORR_TD;
    let gi = (e / (wq * p.h * dq)) % p.g;
    let bb = e / (wq * p.h * dq * p.g);
    let cpg = p.c / p.g;
    // acc[dj * CORR_TW + wi]: disparity d0 + dj at pixel w0 + wi, which reads right pixel
    // w0 + wi - d0 - dj = (w0 - d0 - 7) + r[wi - dj + 7].
    var acc: array<f32, 32>;
    for (var k = 0u; k < 32u; k++) { acc[k] = 0.0; }
    for (var j = 0u; j < cpg; j++) {
        let row = ((bb * p.c + gi * cpg + j) * p.h + hh) * p.w;
        var l: array<f32, 4>;
        for (var wi = 0u; wi < CORR_TW; wi++) {
            l[wi] = select(0.0, b1[row + min(w0 + wi, p.w - 1u)], w0 + wi < p.w);
        }
        var r: array<f32, 11>;
        for (var k = 0u; k < CORR_TW + CORR_TD - 1u; k++) {
            // Right pixel w0 - d0 - 7 + k; outside the row it only meets outputs written as 0.
            let x = i32(w0) - i32(d0) - i32(CORR_TD - 1u) + i32(k);
            r[k] = select(0.0, b2[row + u32(clamp(x, 0, i32(p.w) - 1))], x >= 0 && x < i32(p.w));
        }
        for (var dj = 0u; dj < CORR_TD; dj++) {
            for (var wi = 0u; wi < CORR_TW; wi++) {
                acc[dj * CORR_TW + wi] = fma(l[wi], r[wi + CORR_TD - 1u - dj], acc[dj * CORR_TW + wi]);
            }
        }
    }
    for (var dj = 0u; dj < CORR_TD; dj++) {
        let dd = d0 + dj;
        if (dd >= p.d) { break; }
        for (var wi = 0u; wi < CORR_TW; wi++) {
            let ww = w0 + wi;
            if (ww >= p.w) { break; }
            let o = (((bb * p.g + gi) * p.d + dd) * p.h + hh) * p.w + ww;
            b3[o] = select(acc[dj * CORR_TW + wi] / f32(cpg), 0.0, dd > ww);
        }
    }
}

// b1 = left, b2 = right, b3 = grad output; b4 = grad left (B, C, H, W).
@compute @workgroup_size(64)
fn group_corr_backward_left(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.b * p.c * p.h * p.w) { return; }
    let i = bchw(e);
    let bb = i.x;
    let ch = i.y;
    let hh = i.z;
    let ww = i.w;
    let cpg = p.c / p.g;
    let gi = ch / cpg;
    let dn = min(p.d, ww + 1u);
    var acc = 0.0;
    for (var dd = 0u; dd < dn; dd++) {
        let o = (((bb * p.g + gi) * p.d + dd) * p.h + hh) * p.w + ww;
        acc = fma(b3[o], b2[feat(bb, ch, hh, ww - dd)], acc);
    }
    b4[e] = acc / f32(cpg);
}

// As above; b4 = grad right. Right pixel w' is read by left pixels w' + d < W.
@compute @workgroup_size(64)
fn group_corr_backward_right(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.b * p.c * p.h * p.w) { return; }
    let i = bchw(e);
    let bb = i.x;
    let ch = i.y;
    let hh = i.z;
    let ww = i.w;
    let cpg = p.c / p.g;
    let gi = ch / cpg;
    let dn = min(p.d, p.w - ww);
    var acc = 0.0;
    for (var dd = 0u; dd < dn; dd++) {
        let o = (((bb * p.g + gi) * p.d + dd) * p.h + hh) * p.w + ww + dd;
        acc = fma(b3[o], b1[feat(bb, ch, hh, ww + dd)], acc);
    }
    b4[e] = acc / f32(cpg);
}

// b1 = left, b2 = right, b3 = out (B, 2C, D, H, W). Grid: x = w, y = h, z = (b, channel, d); y and z
// are read from workgroup_id, which the compiler knows is uniform (no per-lane division).
@compute @workgroup_size(64)
fn concat_volume_forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let ww = gid.x;
    let hh = wid.y;
    if (ww >= p.w) { return; }
    let dd = wid.z % p.d;
    let ch = (wid.z / p.d) % (2u * p.c);
    let bb = wid.z / (p.d * 2u * p.c);
    let e = (wid.z * p.h + hh) * p.w + ww;
    if (ch < p.c) {
        b3[e] = b1[feat(bb, ch, hh, ww)];
    } else if (dd > ww) {
        b3[e] = 0.0;
    } else {
        b3[e] = b2[feat(bb, ch - p.c, hh, ww - dd)];
    }
}

// b1 = grad output (B, 2C, D, H, W); b2 = grad left (flag 0) or grad right (flag 1), (B, C, H, W).
@compute @workgroup_size(64)
fn concat_volume_backward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.b * p.c * p.h * p.w) { return; }
    let i = bchw(e);
    let bb = i.x;
    let ch = i.y;
    let hh = i.z;
    let ww = i.w;
    var acc = 0.0;
    if (p.flag == 0u) {
        for (var dd = 0u; dd < p.d; dd++) {
            acc += b1[(((bb * 2u * p.c + ch) * p.d + dd) * p.h + hh) * p.w + ww];
        }
    } else {
        let dn = min(p.d, p.w - ww);
        for (var dd = 0u; dd < dn; dd++) {
            acc += b1[(((bb * 2u * p.c + p.c + ch) * p.d + dd) * p.h + hh) * p.w + ww + dd];
        }
    }
    b2[e] = acc;
}

// Row `row` = (b, h, w) of the volume (B, H, W, W2) at integer position x, zero outside.
fn vol_at(row: u32, x: i32) -> f32 {
    if (x < 0 || x >= i32(p.w2)) { return 0.0; }
    return b1[row * p.w2 + u32(x)];
}

// The lookup coordinate, kept in a range where floor and i32 are exact.
fn lookup_coord(bb: u32, hh: u32, ww: u32) -> f32 {
    return clamp(b2[(bb * p.h + hh) * p.w + ww], -1048576.0, 1048576.0);
}

// b1 = volume (B, H, W, W2), b2 = coords (B, 1, H, W), b3 = out (B, 2r + 1, H, W)
@compute @workgroup_size(64)
fn corr_lookup_forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    let nk = 2u * p.r + 1u;
    if (e >= p.b * nk * p.h * p.w) { return; }
    let ww = e % p.w;
    let hh = (e / p.w) % p.h;
    let kk = (e / (p.w * p.h)) % nk;
    let bb = e / (p.w * p.h * nk);
    let x = lookup_coord(bb, hh, ww) + f32(kk) - f32(p.r);
    let x0 = floor(x);
    let a = x - x0;
    let row = (bb * p.h + hh) * p.w + ww;
    b3[e] = vol_at(row, i32(x0)) * (1.0 - a) + vol_at(row, i32(x0) + 1) * a;
}

// b1 = volume, b2 = coords, b3 = grad output; b4 = grad volume (B, H, W, W2). Every tap of a pixel
// has the same fraction a, so element x2 is tap x2 - floor(c) + r (weight 1 - a) and the tap before.
@compute @workgroup_size(64)
fn corr_lookup_backward_volume(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.b * p.h * p.w * p.w2) { return; }
    let x2 = i32(e % p.w2);
    let row = e / p.w2;
    let ww = row % p.w;
    let hh = (row / p.w) % p.h;
    let bb = row / (p.w * p.h);
    let c = lookup_coord(bb, hh, ww);
    let f = floor(c);
    let a = c - f;
    let k1 = x2 - i32(f) + i32(p.r);
    let nk = i32(2u * p.r + 1u);
    var acc = 0.0;
    let g0 = (bb * u32(nk) * p.h + hh) * p.w + ww;
    if (k1 >= 0 && k1 < nk) { acc += b3[g0 + u32(k1) * p.h * p.w] * (1.0 - a); }
    if (k1 - 1 >= 0 && k1 - 1 < nk) { acc += b3[g0 + u32(k1 - 1) * p.h * p.w] * a; }
    b4[e] = acc;
}

// b1 = volume, b2 = coords, b3 = grad output; b4 = grad coords (B, 1, H, W).
@compute @workgroup_size(64)
fn corr_lookup_backward_coords(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.b * p.h * p.w) { return; }
    let ww = e % p.w;
    let hh = (e / p.w) % p.h;
    let bb = e / (p.w * p.h);
    let f = i32(floor(lookup_coord(bb, hh, ww)));
    let nk = 2u * p.r + 1u;
    var acc = 0.0;
    for (var kk = 0u; kk < nk; kk++) {
        let x0 = f + i32(kk) - i32(p.r);
        let g = b3[((bb * nk + kk) * p.h + hh) * p.w + ww];
        acc = fma(g, vol_at(e, x0 + 1) - vol_at(e, x0), acc);
    }
    b4[e] = acc;
}

// b1 = all-pairs rows (B, G, H, W, W), b2 = out (B, G, D, H, W) = b1[b, g, h, w, w - d] * p.f0
// (0 where w < d). Grid: x = w, y = h, z = (b, g, d).
@compute @workgroup_size(64)
fn band_forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let ww = gid.x;
    let hh = wid.y;
    if (ww >= p.w) { return; }
    let dd = wid.z % p.d;
    let bg = wid.z / p.d;
    let e = (wid.z * p.h + hh) * p.w + ww;
    if (dd > ww) { b2[e] = 0.0; return; }
    b2[e] = b1[((bg * p.h + hh) * p.w + ww) * p.w + ww - dd] * p.f0;
}

// b1 = grad out (B, G, D, H, W); b2 = grad rows (B, G, H, W, W): the band's entries, 0 elsewhere.
// Grid: x = w2, y = w1, z = (b, g, h).
@compute @workgroup_size(64)
fn band_backward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let w2 = gid.x;
    let w1 = wid.y;
    if (w2 >= p.w) { return; }
    let hh = wid.z % p.h;
    let bg = wid.z / p.h;
    var v = 0.0;
    if (w1 >= w2 && w1 - w2 < p.d) { v = b1[((bg * p.d + w1 - w2) * p.h + hh) * p.w + w1] * p.f0; }
    b2[(wid.z * p.w + w1) * p.w + w2] = v;
}
