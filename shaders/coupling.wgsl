// The couplings from disparity to the normal branch (paper section 3.3).
//   d2n_normals: smoothed pseudo-depth Z (B, 1, H, W) -> unit normals (B, 3, H, W): P = Z (x, y, 1)
//     with x = 2u / (W - 1) - 1, y = 2v / (H - 1) - 1; t_x, t_y central differences of P (one-sided
//     at the borders, 0 along a size-1 axis); n = t_x x t_y / max(|.|, 1e-12), negated where
//     n_z > 0 so that it faces the camera (OpenCV frame: x right, y down, z forward).
//     The op d2n (src/ops/stereo/coupling.rs) makes Z from the disparity with ordinary ops.
//   plane_fit: window moments (B, 4, H, W) of a disparity -> each window's plane, (B, 4, H, W):
//     its unit normal m / |m| with m = (a fx, b fy, d + doffs + a (cx - u) + b (cy - v)) for the
//     plane d = c + a du + b dv (one normal wherever it is evaluated: take the centre), and the
//     RMS residual of the fit.
//   plane_vote: those planes -> unit normals (B, 3, H, W): at each pixel nine windows (its own and
//     those centred half a window away that lie inside the image) vote with weights
//     exp(-rms / temperature), so at a depth edge the windows on one side decide; -sum / |sum|
//     faces the camera. The op plane_normals (src/ops/stereo/coupling.rs) makes the moments.
//   warp: out(u, v) = I_r(u - D(u, v), v), linear along the row, zero outside; mask = 1 where
//     0 <= u - D <= W - 1.
//   fuse_plane_fits: normals N and plane fits P (B, 3, H, W) -> normalize(w P + (1 - w) N) with
//     w = exp((N.P - 1) / s) per pixel (F.normalize's max(|.|, eps)): the plane fits where the
//     two agree, N where they part.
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

// plane_fit: b1 = window moments (B, 4, H, W): c (the mean disparity less mu), a, b (the
// least-squares slopes along u and v) and the mean squared disparity less mu of the window
// centred at each pixel; b2 = [fx, fy, cx, cy, doffs, mu]; p.f1 = (sum of du^2 over the window) /
// (its pixel count).
struct PlaneFit {
    // m, its length, its unit vector; the mean squared residual and its root (kept from 0).
    m: vec3<f32>,
    len: f32,
    n: vec3<f32>,
    var_: f32,
    rms: f32,
    a: f32,
    b: f32,
    c: f32,
}

fn plane_moment(i: u32, ch: u32) -> f32 {
    let hw = p.h * p.w;
    return b1[((i / hw) * 4u + ch) * hw + i % hw];
}

// The plane of the window centred at flat pixel e (batch-major).
fn plane_fit(e: u32) -> PlaneFit {
    var f: PlaneFit;
    f.c = plane_moment(e, 0u);
    f.a = plane_moment(e, 1u);
    f.b = plane_moment(e, 2u);
    f.var_ = plane_moment(e, 3u) - f.c * f.c - (f.a * f.a + f.b * f.b) * p.f1;
    f.rms = sqrt(max(f.var_, 0.0) + 1e-6);
    let q = e % (p.h * p.w);
    let ux = b2[2] - f32(q % p.w);
    let vy = b2[3] - f32(q / p.w);
    f.m = vec3<f32>(f.a * b2[0], f.b * b2[1], f.c + b2[4] + b2[5] + f.a * ux + f.b * vy);
    f.len = length(f.m);
    f.n = f.m / max(f.len, 1e-12);
    return f;
}

// b3 = planes (B, 4, H, W): the unit normal (before the sign) and the RMS residual.
@compute @workgroup_size(64)
fn plane_fit_forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    let hw = p.h * p.w;
    if (e >= p.b * hw) { return; }
    let f = plane_fit(e);
    let o = (e / hw) * 4u * hw + e % hw;
    b3[o] = f.n.x;
    b3[o + hw] = f.n.y;
    b3[o + 2u * hw] = f.n.z;
    b3[o + 3u * hw] = f.rms;
}

// b3 = grad planes; b4 = grad moments (per window: the fit is local).
@compute @workgroup_size(64)
fn plane_fit_backward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    let hw = p.h * p.w;
    if (e >= p.b * hw) { return; }
    let f = plane_fit(e);
    let o = (e / hw) * 4u * hw + e % hw;
    let gn = vec3<f32>(b3[o], b3[o + hw], b3[o + 2u * hw]);
    let gvar = select(0.0, b3[o + 3u * hw] * 0.5 / f.rms, f.var_ > 0.0);
    var gm = vec3<f32>(0.0);
    if (f.len > 1e-12) { gm = (gn - f.n * dot(f.n, gn)) / f.len; }
    let q = e % hw;
    let ux = b2[2] - f32(q % p.w);
    let vy = b2[3] - f32(q / p.w);
    b4[o] = gm.z - 2.0 * f.c * gvar;
    b4[o + hw] = gm.x * b2[0] + gm.z * ux - 2.0 * f.a * p.f1 * gvar;
    b4[o + 2u * hw] = gm.y * b2[1] + gm.z * vy - 2.0 * f.b * p.f1 * gvar;
    b4[o + 3u * hw] = gvar;
}

// plane_vote: b1 = planes (B, 4, H, W); p.r = half the window (the candidates' offset), p.f0 = the
// temperature. Candidate j of pixel (v, u): the window centred at (v, u) + ((j / 3 - 1) r,
// (j % 3 - 1) r); 4 is the pixel's own, the others count where the whole window is inside the
// image (past its border replicated values bend the fit, by little residual on a shallow slope).
fn vote_centre(v: u32, u: u32, j: u32) -> vec2<i32> {
    let o = i32(p.r);
    return vec2<i32>(i32(u) + (i32(j % 3u) - 1) * o, i32(v) + (i32(j / 3u) - 1) * o);
}

fn vote_valid(q: vec2<i32>, j: u32) -> bool {
    let o = i32(p.r);
    return j == 4u || (q.x >= o && q.y >= o && q.x + o < i32(p.w) && q.y + o < i32(p.h));
}

// A candidate's unit normal (xyz) and residual (w) from the plane map.
fn vote_plane(bb: u32, q: vec2<i32>) -> vec4<f32> {
    let hw = p.h * p.w;
    let o = bb * 4u * hw + u32(q.y) * p.w + u32(q.x);
    return vec4<f32>(b1[o], b1[o + hw], b1[o + 2u * hw], b1[o + 3u * hw]);
}

// The smallest residual among pixel (v, u)'s candidates.
fn vote_best(bb: u32, v: u32, u: u32) -> f32 {
    var best = 3.4e38;
    for (var j = 0u; j < 9u; j++) {
        let q = vote_centre(v, u, j);
        if (vote_valid(q, j)) { best = min(best, vote_plane(bb, q).w); }
    }
    return best;
}

// sum_j exp(-(rms_j - best) / T) n_j at pixel (v, u), best = vote_best.
fn vote_sum(bb: u32, v: u32, u: u32, best: f32) -> vec3<f32> {
    var s = vec3<f32>(0.0);
    for (var j = 0u; j < 9u; j++) {
        let q = vote_centre(v, u, j);
        if (vote_valid(q, j)) {
            let c = vote_plane(bb, q);
            s += exp(-(c.w - best) / p.f0) * c.xyz;
        }
    }
    return s;
}

// b2 = normals (B, 3, H, W): -s / |s|; a pixel whose candidates all have zero normals (zero
// disparity: infinitely far) faces the camera head-on.
@compute @workgroup_size(64)
fn plane_vote_forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    let hw = p.h * p.w;
    if (e >= p.b * hw) { return; }
    let bb = e / hw;
    let q = e % hw;
    let s = vote_sum(bb, q / p.w, q % p.w, vote_best(bb, q / p.w, q % p.w));
    let len = length(s);
    var n = vec3<f32>(0.0, 0.0, -1.0);
    if (len > 1e-12) { n = -s / len; }
    b2[(bb * 3u) * hw + q] = n.x;
    b2[(bb * 3u + 1u) * hw + q] = n.y;
    b2[(bb * 3u + 2u) * hw + q] = n.z;
}

// b2 = (B, 1, H, W): the smallest residual among each pixel's candidates (`vote_best`), in
// pixels: how planar the disparity is around it. A gate, so it has no backward.
@compute @workgroup_size(64)
fn plane_vote_residual(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    let hw = p.h * p.w;
    if (e >= p.b * hw) { return; }
    let q = e % hw;
    b2[e] = vote_best(e / hw, q / p.w, q % p.w);
}

// b1 = planes, b2 = grad normals; b3 = (B, 4, H, W): at each pixel the gradient of its vote's
// weighted sum s (xyz) and its best residual (w), the two things each of its nine candidates
// needs (the first pass of the backward: once per pixel instead of once per candidate).
@compute @workgroup_size(64)
fn plane_vote_backward_pixel(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    let hw = p.h * p.w;
    if (e >= p.b * hw) { return; }
    let bb = e / hw;
    let q = e % hw;
    let v = q / p.w;
    let u = q % p.w;
    let best = vote_best(bb, v, u);
    let s = vote_sum(bb, v, u, best);
    let len = length(s);
    var gs = vec3<f32>(0.0);
    if (len > 1e-12) {
        let out = s / len;
        let g = vec3<f32>(b2[(bb * 3u) * hw + q], b2[(bb * 3u + 1u) * hw + q], b2[(bb * 3u + 2u) * hw + q]);
        // out = -s / |s|: d out / d s = -(I - o o^T) / |s|. The weights up to a common factor
        // (the output is invariant to it, so the best candidate's shift carries no gradient).
        gs = -(g - out * dot(out, g)) / len;
    }
    let o = bb * 4u * hw + q;
    b3[o] = gs.x;
    b3[o + hw] = gs.y;
    b3[o + 2u * hw] = gs.z;
    b3[o + 3u * hw] = best;
}

// b1 = planes, b2 = plane_vote_backward_pixel's map; b3 = grad planes. The plane at q is
// candidate j of pixel q - shift(j) only: its gradient gathered from those pixels' terms.
@compute @workgroup_size(64)
fn plane_vote_backward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    let hw = p.h * p.w;
    if (e >= p.b * hw) { return; }
    let bb = e / hw;
    let qu = i32(e % p.w);
    let qv = i32((e % hw) / p.w);
    let o = i32(p.r);
    let mine = vote_plane(bb, vec2<i32>(qu, qv));
    var gn = vec3<f32>(0.0);
    var grms = 0.0;
    for (var j = 0u; j < 9u; j++) {
        let pu = qu - (i32(j % 3u) - 1) * o;
        let pv = qv - (i32(j / 3u) - 1) * o;
        if (pu < 0 || pv < 0 || pu >= i32(p.w) || pv >= i32(p.h)) { continue; }
        if (!vote_valid(vec2<i32>(qu, qv), j)) { continue; }
        let at = bb * 4u * hw + u32(pv) * p.w + u32(pu);
        let gs = vec3<f32>(b2[at], b2[at + hw], b2[at + 2u * hw]);
        let w = exp(-(mine.w - b2[at + 3u * hw]) / p.f0);
        gn += w * gs;
        grms += -w * dot(gs, mine.xyz) / p.f0;
    }
    let i = bb * 4u * hw + u32(qv) * p.w + u32(qu);
    b3[i] = gn.x;
    b3[i + hw] = gn.y;
    b3[i + 2u * hw] = gn.z;
    b3[i + 3u * hw] = grms;
}

// fuse_plane_fits at pixel e of (B, 3, H, W): N from b1, P from b2, s = p.f0, eps = p.f1.
struct Fusion { n: vec3<f32>, pl: vec3<f32>, w: f32, m: vec3<f32>, len: f32 }

fn fusion(e: u32) -> Fusion {
    let i = fusion_at(e);
    let hw = p.h * p.w;
    let n = vec3<f32>(b1[i], b1[i + hw], b1[i + 2u * hw]);
    let pl = vec3<f32>(b2[i], b2[i + hw], b2[i + 2u * hw]);
    let w = exp((dot(n, pl) - 1.0) / p.f0);
    let m = n + w * (pl - n);
    return Fusion(n, pl, w, m, max(length(m), p.f1));
}

// The flat index of channel 0 of pixel e in (B, 3, H, W).
fn fusion_at(e: u32) -> u32 {
    let hw = p.h * p.w;
    return (e / hw) * 3u * hw + e % hw;
}

// b1 = N, b2 = P, b3 = out (B, 3, H, W); one invocation per pixel.
@compute @workgroup_size(64)
fn fuse_plane_fits_forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.b * p.h * p.w) { return; }
    let f = fusion(e);
    let i = fusion_at(e);
    let hw = p.h * p.w;
    let v = f.m / f.len;
    b3[i] = v.x; b3[i + hw] = v.y; b3[i + 2u * hw] = v.z;
}

// The gradient of m = N + w (P - N) from the output's (b3): (g - u (u.g)) / |m| with u = m / |m|,
// or g / eps where |m| <= eps (the clamp's branch, as PyTorch's max).
fn fusion_grad_m(e: u32, f: Fusion) -> vec3<f32> {
    let i = fusion_at(e);
    let hw = p.h * p.w;
    let g = vec3<f32>(b3[i], b3[i + hw], b3[i + 2u * hw]);
    if (f.len <= p.f1) { return g / p.f1; }
    let u = f.m / f.len;
    return (g - u * dot(u, g)) / f.len;
}

// b1 = N, b2 = P, b3 = grad out; b4 = grad N (p.flag 0) = (1 - w) gm + (gm.(P - N)) (w / s) P,
// or grad P (p.flag 1) = w gm + (gm.(P - N)) (w / s) N.
@compute @workgroup_size(64)
fn fuse_plane_fits_backward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.b * p.h * p.w) { return; }
    let f = fusion(e);
    let gm = fusion_grad_m(e, f);
    let to_plane = p.flag == 1u;
    let own = select(1.0 - f.w, f.w, to_plane);
    let v = own * gm + dot(gm, f.pl - f.n) * (f.w / p.f0) * select(f.pl, f.n, to_plane);
    let i = fusion_at(e);
    let hw = p.h * p.w;
    b4[i] = v.x; b4[i + hw] = v.y; b4[i + 2u * hw] = v.z;
}
