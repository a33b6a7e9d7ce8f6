// The couplings from disparity to the normal branch (paper section 3.3).
//   d2n_normals: smoothed pseudo-depth Z (B, 1, H, W) -> unit normals (B, 3, H, W): P = Z (x, y, 1)
//     with x = 2u / (W - 1) - 1, y = 2v / (H - 1) - 1; t_x, t_y central differences of P (one-sided
//     at the borders, 0 along a size-1 axis); n = t_x x t_y / max(|.|, 1e-12), negated where
//     n_z > 0 so that it faces the camera (OpenCV frame: x right, y down, z forward).
//     The op d2n (src/ops/stereo/coupling.rs) makes Z from the disparity with ordinary ops.
//   warp: out(u, v) = I_r(u - D(u, v), v), linear along the row, zero outside; mask = 1 where
//     0 <= u - D <= W - 1.
@group(0) @binding(0) var<uniform> p: StereoP;
@group(0) @binding(1) var<storage, read_write> b1: array<f32>;
@group(0) @binding(2) var<storage, read_write> b2: array<f32>;
@group(0) @binding(3) var<storage, read_write> b3: array<f32>;
@group(0) @binding(4) var<storage, read_write> b4: array<f32>;

fn ncoord(i: u32, n: u32) -> f32 {
    if (n < 2u) { return 0.0; }
    return 2.0 * f32(i) / f32(n - 1u) - 1.0;
}

// P at (v, u) from Z in b1.
fn point(bb: u32, v: u32, u: u32) -> vec3<f32> {
    let z = b1[(bb * p.h + v) * p.w + u];
    return z * vec3<f32>(ncoord(u, p.w), ncoord(v, p.h), 1.0);
}

fn tangent_x(bb: u32, v: u32, u: u32) -> vec3<f32> {
    if (p.w < 2u) { return vec3<f32>(0.0); }
    if (u == 0u) { return point(bb, v, 1u) - point(bb, v, 0u); }
    if (u == p.w - 1u) { return point(bb, v, u) - point(bb, v, u - 1u); }
    return 0.5 * (point(bb, v, u + 1u) - point(bb, v, u - 1u));
}

fn tangent_y(bb: u32, v: u32, u: u32) -> vec3<f32> {
    if (p.h < 2u) { return vec3<f32>(0.0); }
    if (v == 0u) { return point(bb, 1u, u) - point(bb, 0u, u); }
    if (v == p.h - 1u) { return point(bb, v, u) - point(bb, v - 1u, u); }
    return 0.5 * (point(bb, v + 1u, u) - point(bb, v - 1u, u));
}

// d t(at) / d P(src) along an axis of size n: the difference stencil's coefficient.
fn stencil(at: u32, src: u32, n: u32) -> f32 {
    if (n < 2u) { return 0.0; }
    if (at == 0u) { return select(select(0.0, -1.0, src == 0u), 1.0, src == 1u); }
    if (at == n - 1u) { return select(select(0.0, -1.0, src == n - 2u), 1.0, src == n - 1u); }
    return select(select(0.0, -0.5, src + 1u == at), 0.5, src == at + 1u);
}

// b1 = Z (B, 1, H, W), b2 = normals (B, 3, H, W)
@compute @workgroup_size(64)
fn d2n_forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    let hw = p.h * p.w;
    if (e >= p.b * hw) { return; }
    let bb = e / hw;
    let v = (e % hw) / p.w;
    let u = e % p.w;
    let raw = cross(tangent_x(bb, v, u), tangent_y(bb, v, u));
    var n = raw / max(length(raw), 1e-12);
    if (raw.z > 0.0) { n = -n; }
    b2[(bb * 3u) * hw + v * p.w + u] = n.x;
    b2[(bb * 3u + 1u) * hw + v * p.w + u] = n.y;
    b2[(bb * 3u + 2u) * hw + v * p.w + u] = n.z;
}

// Gradient of the loss w.r.t. the raw cross product at (v, u), from the normal's gradient in b2.
fn raw_grad(bb: u32, v: u32, u: u32, raw: vec3<f32>) -> vec3<f32> {
    let hw = p.h * p.w;
    let q = v * p.w + u;
    let gn = vec3<f32>(b2[(bb * 3u) * hw + q], b2[(bb * 3u + 1u) * hw + q], b2[(bb * 3u + 2u) * hw + q]);
    let s = select(1.0, -1.0, raw.z > 0.0);
    let len = length(raw);
    if (len <= 1e-12) { return s * gn / 1e-12; }
    let r = raw / len;
    return s * (gn - r * dot(r, gn)) / len;
}

// b1 = Z, b2 = grad normals; b3 = grad Z. P(v, u) enters t_x at (v, u - 1 .. u + 1) and t_y at
// (v - 1 .. v + 1, u); each of those pixels' tangents is recomputed and its gradient gathered.
@compute @workgroup_size(64)
fn d2n_backward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    let hw = p.h * p.w;
    if (e >= p.b * hw) { return; }
    let bb = e / hw;
    let v = (e % hw) / p.w;
    let u = e % p.w;
    var gp = vec3<f32>(0.0);
    for (var k = 0u; k < 3u; k++) {
        let pu = i32(u) + i32(k) - 1;
        if (pu >= 0 && pu < i32(p.w)) {
            let c = stencil(u32(pu), u, p.w);
            if (c != 0.0) {
                let tx = tangent_x(bb, v, u32(pu));
                let ty = tangent_y(bb, v, u32(pu));
                gp += c * cross(ty, raw_grad(bb, v, u32(pu), cross(tx, ty)));
            }
        }
        let pv = i32(v) + i32(k) - 1;
        if (pv >= 0 && pv < i32(p.h)) {
            let c = stencil(u32(pv), v, p.h);
            if (c != 0.0) {
                let tx = tangent_x(bb, u32(pv), u);
                let ty = tangent_y(bb, u32(pv), u);
                gp += c * cross(raw_grad(bb, u32(pv), u, cross(tx, ty)), tx);
            }
        }
    }
    b3[e] = dot(gp, vec3<f32>(ncoord(u, p.w), ncoord(v, p.h), 1.0));
}

// The right image (b1, (B, C, H, W)) at integer column x of row (bb, ch, v), zero outside.
fn img(bb: u32, ch: u32, v: u32, x: i32) -> f32 {
    if (x < 0 || x >= i32(p.w)) { return 0.0; }
    return b1[((bb * p.c + ch) * p.h + v) * p.w + u32(x)];
}

// The sample column u - D for left pixel (bb, v, u), D in b2 (B, 1, H, W).
fn src_x(bb: u32, v: u32, u: u32) -> f32 {
    return f32(u) - clamp(b2[(bb * p.h + v) * p.w + u], -1048576.0, 1048576.0);
}

// b1 = image, b2 = disparity, b3 = out (B, C, H, W)
@compute @workgroup_size(64)
fn warp_forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.b * p.c * p.h * p.w) { return; }
    let u = e % p.w;
    let v = (e / p.w) % p.h;
    let ch = (e / (p.w * p.h)) % p.c;
    let bb = e / (p.w * p.h * p.c);
    let x = src_x(bb, v, u);
    let x0 = floor(x);
    let a = x - x0;
    b3[e] = img(bb, ch, v, i32(x0)) * (1.0 - a) + img(bb, ch, v, i32(x0) + 1) * a;
}

// b2 = disparity, b3 = mask (B, 1, H, W)
@compute @workgroup_size(64)
fn warp_mask(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.b * p.h * p.w) { return; }
    let u = e % p.w;
    let v = (e / p.w) % p.h;
    let bb = e / (p.w * p.h);
    let x = src_x(bb, v, u);
    b3[e] = select(0.0, 1.0, x >= 0.0 && x <= f32(p.w - 1u));
}

// b2 = disparity, b3 = grad out; b4 = grad image. The samples of a row land anywhere in the
// same row of the image, so one invocation owns a (b, c, v) row and adds them in column order.
@compute @workgroup_size(64)
fn warp_backward_image(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let row = lin_id(gid, nwg, 64u);
    if (row >= p.b * p.c * p.h) { return; }
    let v = row % p.h;
    let bb = row / (p.h * p.c);
    let base = row * p.w;
    for (var x = 0u; x < p.w; x++) { b4[base + x] = 0.0; }
    for (var u = 0u; u < p.w; u++) {
        let x = src_x(bb, v, u);
        let x0 = floor(x);
        let a = x - x0;
        let g = b3[base + u];
        let i0 = i32(x0);
        if (i0 >= 0 && i0 < i32(p.w)) { b4[base + u32(i0)] += g * (1.0 - a); }
        if (i0 + 1 >= 0 && i0 + 1 < i32(p.w)) { b4[base + u32(i0 + 1)] += g * a; }
    }
}

// b1 = image, b2 = disparity, b3 = grad out; b4 = grad disparity = -sum_c g (I(x0 + 1) - I(x0)).
@compute @workgroup_size(64)
fn warp_backward_disparity(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.b * p.h * p.w) { return; }
    let u = e % p.w;
    let v = (e / p.w) % p.h;
    let bb = e / (p.w * p.h);
    let i0 = i32(floor(src_x(bb, v, u)));
    var acc = 0.0;
    for (var ch = 0u; ch < p.c; ch++) {
        let g = b3[((bb * p.c + ch) * p.h + v) * p.w + u];
        acc = fma(g, img(bb, ch, v, i0 + 1) - img(bb, ch, v, i0), acc);
    }
    b4[e] = -acc;
}
