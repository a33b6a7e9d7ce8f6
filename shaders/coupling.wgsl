// The couplings from disparity to the normal branch (paper section 3.3).
//   d2n_normals: smoothed pseudo-depth Z (B, 1, H, W) -> unit normals (B, 3, H, W): P = Z (x, y, 1)
//     with x = 2u / (W - 1) - 1, y = 2v / (H - 1) - 1; t_x, t_y central differences of P (one-sided
//     at the borders, 0 along a size-1 axis); n = t_x x t_y / max(|.|, 1e-12), negated where
//     n_z > 0 so that it faces the camera (OpenCV frame: x right, y down, z forward).
//     The op d2n (src/ops/stereo/coupling.rs) makes Z from the disparity with ordinary ops.
//   plane_normals: window moments (B, 4, H, W) of a disparity -> unit normals (B, 3, H, W): at each
//     pixel the planes fitted in nine windows (centred on it and half a window away in each of the
//     eight directions, those inside the image) vote with weights exp(-rms / temperature)
//     of their fit residual, so at a depth edge the windows on one side decide; a plane
//     d = c + a du + b dv has the normal -(a fx, b fy, d(u, v) + doffs + a (cx - u) + b (cy - v)).
//     The op plane_normals (src/ops/stereo/coupling.rs) makes the moments with ordinary ops.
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

// b1 = window moments (B, 4, H, W): c (the mean disparity), a, b (the least-squares slopes along
// u and v) and the mean squared disparity of the window centred at each pixel, all of the
// disparity less a constant mu; b2 = [fx, fy, cx, cy, doffs, mu]; p.r = half the window (the candidates' offset), p.f0 = the
// temperature, p.f1 = (sum of du^2 over the window) / (its pixel count).
struct PlaneFit {
    // The plane's unnormalized normal (before the sign), its length and its unit vector.
    m: vec3<f32>,
    len: f32,
    n: vec3<f32>,
    // The fit's mean squared residual and its root (kept from 0 for the gradient).
    var_: f32,
    rms: f32,
    // The moments it came from.
    a: f32,
    b: f32,
    c: f32,
    valid: bool,
}

// Candidate j's window centre relative to the pixel: (du, dv) in {-r, 0, r}^2; 4 is the pixel's own.
fn plane_shift(j: u32) -> vec2<i32> {
    let o = i32(p.r);
    return vec2<i32>((i32(j % 3u) - 1) * o, (i32(j / 3u) - 1) * o);
}

fn plane_moment(bb: u32, ch: u32, y: u32, x: u32) -> f32 {
    return b1[((bb * 4u + ch) * p.h + y) * p.w + x];
}

// The plane of candidate j's window, evaluated at pixel (v, u).
fn plane_fit(bb: u32, v: u32, u: u32, j: u32) -> PlaneFit {
    var f: PlaneFit;
    let s = plane_shift(j);
    let qx = i32(u) + s.x;
    let qy = i32(v) + s.y;
    // The pixel's own window, and the shifted ones that lie inside the image (past its border
    // the replicated values bend the fit, by little in pixels on a shallow slope).
    let o = i32(p.r);
    f.valid = j == 4u || (qx >= o && qy >= o && qx + o < i32(p.w) && qy + o < i32(p.h));
    if (!f.valid) { return f; }
    f.c = plane_moment(bb, 0u, u32(qy), u32(qx));
    f.a = plane_moment(bb, 1u, u32(qy), u32(qx));
    f.b = plane_moment(bb, 2u, u32(qy), u32(qx));
    let e2 = plane_moment(bb, 3u, u32(qy), u32(qx));
    f.var_ = e2 - f.c * f.c - (f.a * f.a + f.b * f.b) * p.f1;
    f.rms = sqrt(max(f.var_, 0.0) + 1e-6);
    let ux = b2[2] - f32(qx);
    let vy = b2[3] - f32(qy);
    f.m = vec3<f32>(f.a * b2[0], f.b * b2[1], f.c + b2[4] + b2[5] + f.a * ux + f.b * vy);
    f.len = length(f.m);
    f.n = f.m / max(f.len, 1e-12);
    return f;
}

// The weighted sum of the nine candidates' unit normals at (v, u) (weights exp(-(rms - best) / T)).
struct PlaneVote {
    fits: array<PlaneFit, 9>,
    e: array<f32, 9>,
    s: vec3<f32>,
}

fn plane_vote(bb: u32, v: u32, u: u32) -> PlaneVote {
    var pv: PlaneVote;
    var best = 3.4e38;
    for (var j = 0u; j < 9u; j++) {
        pv.fits[j] = plane_fit(bb, v, u, j);
        if (pv.fits[j].valid) { best = min(best, pv.fits[j].rms); }
    }
    pv.s = vec3<f32>(0.0);
    for (var j = 0u; j < 9u; j++) {
        pv.e[j] = select(0.0, exp(-(pv.fits[j].rms - best) / p.f0), pv.fits[j].valid);
        pv.s += pv.e[j] * pv.fits[j].n;
    }
    return pv;
}

// b1 = moments, b2 = camera, b3 = normals (B, 3, H, W): -s / |s|, facing the camera; a pixel
// whose candidates all have zero normals (zero disparity: infinitely far) faces it head-on.
@compute @workgroup_size(64)
fn plane_normals_forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    let hw = p.h * p.w;
    if (e >= p.b * hw) { return; }
    let bb = e / hw;
    let q = e % hw;
    let pv = plane_vote(bb, q / p.w, q % p.w);
    let len = length(pv.s);
    var n = vec3<f32>(0.0, 0.0, -1.0);
    if (len > 1e-12) { n = -pv.s / len; }
    b3[(bb * 3u) * hw + q] = n.x;
    b3[(bb * 3u + 1u) * hw + q] = n.y;
    b3[(bb * 3u + 2u) * hw + q] = n.z;
}

// b1 = moments, b2 = camera, b3 = grad normals; b4 = grad moments. The moments at q enter the
// candidate j of pixel q - shift(j) only: each of those pixels' vote is recomputed and the
// gradient of its candidate j gathered.
@compute @workgroup_size(64)
fn plane_normals_backward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    let hw = p.h * p.w;
    if (e >= p.b * hw) { return; }
    let bb = e / hw;
    let qv = i32((e % hw) / p.w);
    let qu = i32(e % p.w);
    var ga = 0.0;
    var gb = 0.0;
    var gc = 0.0;
    var ge2 = 0.0;
    for (var j = 0u; j < 9u; j++) {
        let s = plane_shift(j);
        let pu = qu - s.x;
        let pv_ = qv - s.y;
        if (pu < 0 || pv_ < 0 || pu >= i32(p.w) || pv_ >= i32(p.h)) { continue; }
        let pix = u32(pv_) * p.w + u32(pu);
        let vote = plane_vote(bb, u32(pv_), u32(pu));
        let len = length(vote.s);
        if (len <= 1e-12) { continue; }
        let o = vote.s / len;
        let g = vec3<f32>(b3[(bb * 3u) * hw + pix], b3[(bb * 3u + 1u) * hw + pix], b3[(bb * 3u + 2u) * hw + pix]);
        // out = -s / |s|: d out / d s = -(I - o o^T) / |s|.
        let gs = -(g - o * dot(o, g)) / len;
        let f = vote.fits[j];
        // s = sum e_k n_k with e_k = exp(-rms_k / T) up to a common factor (the output is
        // invariant to it, so the best candidate's shift carries no gradient).
        let grms = -vote.e[j] * dot(gs, f.n) / p.f0;
        let gvar = select(0.0, grms * 0.5 / f.rms, f.var_ > 0.0);
        var gm = vec3<f32>(0.0);
        if (f.len > 1e-12) {
            let gn = vote.e[j] * gs;
            gm = (gn - f.n * dot(f.n, gn)) / f.len;
        }
        let ux = b2[2] - f32(qu);
        let vy = b2[3] - f32(qv);
        ga += gm.x * b2[0] + gm.z * ux - 2.0 * f.a * p.f1 * gvar;
        gb += gm.y * b2[1] + gm.z * vy - 2.0 * f.b * p.f1 * gvar;
        gc += gm.z - 2.0 * f.c * gvar;
        ge2 += gvar;
    }
    let i = u32(qv) * p.w + u32(qu);
    b4[(bb * 4u) * hw + i] = gc;
    b4[(bb * 4u + 1u) * hw + i] = ga;
    b4[(bb * 4u + 2u) * hw + i] = gb;
    b4[(bb * 4u + 3u) * hw + i] = ge2;
}
