// Disparity heads. soft_argmin: softmax over D of logits (B, D, H, W), then sum_d d p_d -> (B, 1, H, W);
// with a radius r (p.r > 0), over the window [k - r, k + r] (clipped to 0 .. D - 1) around the first
// maximum k only: the expectation of a multi-modal distribution is pulled towards the middle of
// the range, the window's is not.
// context_upsample: disparity (B, 1, h, w) and weights (B, 9, H, W) (the op takes the mask's
// softmax with the softmax op), H = s h, W = s w; output s * sum_k w_k n_k, with n_k the 3x3
// zero-padded neighbourhood (F.unfold's order, k = 3 ky + kx) of the low-resolution cell
// (Y / s, X / s). Backwards are gathers.
// lr_fill: the left-right consistency check and fill of a predicted disparity (below).
// subpixel_argmin: the sub-pixel vertex around the minimum of a few costs (below).
// median_blur: the median of a square window with replicated borders (below).
@group(0) @binding(0) var<uniform> p: StereoP;
@group(0) @binding(1) var<storage, read_write> b1: array<f32>;
@group(0) @binding(2) var<storage, read_write> b2: array<f32>;
@group(0) @binding(3) var<storage, read_write> b3: array<f32>;
@group(0) @binding(4) var<storage, read_write> b4: array<f32>;

// (lo, hi, max) of the soft-argmin's window at pixel (bb, q) of the logits in b1: the first
// maximum over D, then p.r candidates either side of it (p.r == 0: all of D).
fn argmax_window(bb: u32, q: u32) -> vec3<f32> {
    let hw = p.h * p.w;
    var m = b1[bb * p.d * hw + q];
    var k = 0u;
    for (var dd = 1u; dd < p.d; dd++) {
        let v = b1[(bb * p.d + dd) * hw + q];
        if (v > m) { m = v; k = dd; }
    }
    if (p.r == 0u) { return vec3<f32>(0.0, f32(p.d - 1u), m); }
    return vec3<f32>(f32(max(i32(k) - i32(p.r), 0)), f32(min(k + p.r, p.d - 1u)), m);
}

// b1 = logits (B, D, H, W), b2 = out (B, 1, H, W).
@compute @workgroup_size(64)
fn soft_argmin_forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    let hw = p.h * p.w;
    if (e >= p.b * hw) { return; }
    let bb = e / hw;
    let q = e % hw;
    let win = argmax_window(bb, q);
    var acc = 0.0;
    var s = 0.0;
    for (var dd = u32(win.x); dd <= u32(win.y); dd++) {
        let x = exp(b1[(bb * p.d + dd) * hw + q] - win.z);
        acc = fma(f32(dd), x, acc);
        s += x;
    }
    b2[e] = acc / s;
}

// b1 = logits, b2 = grad output, b3 = forward output; b4 = grad logits = g p_d (d - out) inside
// the window (p_d the window's softmax), zero outside it (the argmax is piecewise constant). One
// invocation per pixel: the window and its softmax sum are found once for all D gradients.
@compute @workgroup_size(64)
fn soft_argmin_backward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    let hw = p.h * p.w;
    if (e >= p.b * hw) { return; }
    let bb = e / hw;
    let q = e % hw;
    let win = argmax_window(bb, q);
    let lo = u32(win.x);
    let hi = u32(win.y);
    var s = 0.0;
    for (var dd = lo; dd <= hi; dd++) { s += exp(b1[(bb * p.d + dd) * hw + q] - win.z); }
    let g = b2[e] / s;
    let out = b3[e];
    for (var dd = 0u; dd < p.d; dd++) {
        let i = (bb * p.d + dd) * hw + q;
        var v = 0.0;
        if (dd >= lo && dd <= hi) { v = g * exp(b1[i] - win.z) * (f32(dd) - out); }
        b4[i] = v;
    }
}

// Low-resolution disparity (b1, (B, 1, h2, w2)) at (y, x), zero outside.
fn low(bb: u32, y: i32, x: i32) -> f32 {
    if (y < 0 || y >= i32(p.h2) || x < 0 || x >= i32(p.w2)) { return 0.0; }
    return b1[(bb * p.h2 + u32(y)) * p.w2 + u32(x)];
}

// Output pixel e of the upsampling: b1 = disparity (B, 1, h2, w2), b2 = the weights (B, 9, H, W)
// (the mask's softmax), or with `logits` the mask itself, its softmax over the 9 taken here as
// softmax's kernel computes it (where no gradient is tracked: the softmax pass saved); s = p.s.
fn context_upsample_at(e: u32, logits: bool) -> f32 {
    let hw = p.h * p.w;
    let bb = e / hw;
    let q = e % hw;
    let cy = i32((q / p.w) / p.s);
    let cx = i32((q % p.w) / p.s);
    var m = -3.4028235e38;
    var inv = 1.0;
    if (logits) {
        for (var k = 0u; k < 9u; k++) { m = max(m, b2[(bb * 9u + k) * hw + q]); }
        var sum = 0.0;
        for (var k = 0u; k < 9u; k++) { sum += exp(b2[(bb * 9u + k) * hw + q] - m); }
        inv = 1.0 / sum;
    }
    var acc = 0.0;
    for (var k = 0u; k < 9u; k++) {
        let x = b2[(bb * 9u + k) * hw + q];
        let wk = select(x, exp(x - m) * inv, logits);
        acc = fma(wk, low(bb, cy + i32(k / 3u) - 1, cx + i32(k % 3u) - 1), acc);
    }
    return acc * f32(p.s);
}

// b3 = out (B, 1, H, W).
@compute @workgroup_size(64)
fn context_upsample_forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.b * p.h * p.w) { return; }
    b3[e] = context_upsample_at(e, false);
}

@compute @workgroup_size(64)
fn context_upsample_logits_forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.b * p.h * p.w) { return; }
    b3[e] = context_upsample_at(e, true);
}

// b1 = disparity, b2 = weights, b3 = grad output; b4 = grad disparity (B, 1, h2, w2). Low-res
// element (y, x) is neighbour k of the cells (y - ky + 1, x - kx + 1): gather their s x s pixels.
@compute @workgroup_size(64)
fn context_upsample_backward_disparity(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.b * p.h2 * p.w2) { return; }
    let x = i32(e % p.w2);
    let y = i32((e / p.w2) % p.h2);
    let bb = e / (p.w2 * p.h2);
    let hw = p.h * p.w;
    var acc = 0.0;
    for (var k = 0u; k < 9u; k++) {
        let cy = y - i32(k / 3u) + 1;
        let cx = x - i32(k % 3u) + 1;
        if (cy < 0 || cy >= i32(p.h2) || cx < 0 || cx >= i32(p.w2)) { continue; }
        for (var i = 0u; i < p.s; i++) {
            for (var j = 0u; j < p.s; j++) {
                let q = (u32(cy) * p.s + i) * p.w + u32(cx) * p.s + j;
                acc = fma(b3[bb * hw + q], b2[(bb * 9u + k) * hw + q], acc);
            }
        }
    }
    b4[e] = acc * f32(p.s);
}

// b1 = disparity, b2 = weights, b3 = grad output; b4 = grad weights = g s n_k.
@compute @workgroup_size(64)
fn context_upsample_backward_weights(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    let hw = p.h * p.w;
    if (e >= p.b * 9u * hw) { return; }
    let q = e % hw;
    let k = (e / hw) % 9u;
    let bb = e / (hw * 9u);
    let cy = i32((q / p.w) / p.s);
    let cx = i32((q % p.w) / p.s);
    b4[e] = b3[bb * hw + q] * f32(p.s) * low(bb, cy + i32(k / 3u) - 1, cx + i32(k % 3u) - 1);
}

// lr_fill: the left-right consistency check and fill of SGM's post-processing (OpenCV's
// disp12MaxDiff). b1 = the left view's disparity (B, 1, H, W), b2 = the right view's (pixel x of
// the right view is seen at x + d in the left). A left pixel u is inconsistent when u - d_L(u)
// falls outside its row or |d_L(u) - d_R(u - d_L(u))| > p.f0 (d_R linearly interpolated). Each run
// of inconsistent pixels takes the smaller of the two consistent disparities bounding it in its
// row (the background behind an occlusion or a fattened edge; the left one on a tie), the one
// that exists at a row's end, and keeps d_L where its row has no consistent pixel. One
// invocation per row; the output (forward) or the gradient (backward) is written in one scan.
fn lr_inconsistent(base: u32, u: u32) -> bool {
    let x = f32(u) - b1[base + u];
    if (!(x >= 0.0 && x <= f32(p.w - 1u))) { return true; }
    let i0 = u32(floor(x));
    let i1 = min(i0 + 1u, p.w - 1u);
    let dr = mix(b2[base + i0], b2[base + i1], x - floor(x));
    return abs(b1[base + u] - dr) > p.f0;
}

// The end (exclusive) of the run of inconsistent pixels that starts at u.
fn lr_run_end(base: u32, u: u32) -> u32 {
    var e = u;
    while (e < p.w && lr_inconsistent(base, e)) { e++; }
    return e;
}

// The pixel a run [u, e) takes its disparity from, after the consistent pixel `last` (-1: none);
// -1 where neither bound exists.
fn lr_source(base: u32, last: i32, e: u32) -> i32 {
    if (e == p.w) { return last; }
    if (last < 0 || b1[base + e] < b1[base + u32(last)]) { return i32(e); }
    return last;
}

// b1 = left disparity, b2 = right disparity, b3 = out (B, 1, H, W).
@compute @workgroup_size(64)
fn lr_fill_forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let row = lin_id(gid, nwg, 64u);
    if (row >= p.b * p.h) { return; }
    let base = row * p.w;
    var last = -1;
    var u = 0u;
    // Each step: the (possibly empty) inconsistent run [u, e), then the consistent pixel e.
    while (u < p.w) {
        let e = lr_run_end(base, u);
        let src = lr_source(base, last, e);
        for (var j = u; j < e; j++) {
            b3[base + j] = select(b1[base + j], b1[base + u32(max(src, 0))], src >= 0);
        }
        if (e == p.w) { break; }
        b3[base + e] = b1[base + e];
        last = i32(e);
        u = e + 1u;
    }
}

// b1 = left disparity, b2 = right disparity, b3 = grad output; b4 = grad left disparity: a pixel's
// own gradient where it is kept, plus the summed gradient of each run that copies it (the check
// itself is piecewise constant: no gradient reaches the right disparity).
@compute @workgroup_size(64)
fn lr_fill_backward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let row = lin_id(gid, nwg, 64u);
    if (row >= p.b * p.h) { return; }
    let base = row * p.w;
    for (var j = 0u; j < p.w; j++) { b4[base + j] = 0.0; }
    var last = -1;
    var u = 0u;
    while (u < p.w) {
        let e = lr_run_end(base, u);
        let src = lr_source(base, last, e);
        var s = 0.0;
        for (var j = u; j < e; j++) {
            if (src < 0) { b4[base + j] = b3[base + j]; } else { s += b3[base + j]; }
        }
        if (src >= 0) { b4[base + u32(src)] += s; }
        if (e == p.w) { break; }
        b4[base + e] += b3[base + e];
        last = i32(e);
        u = e + 1u;
    }
}

// subpixel_argmin: costs (B, K, H, W), K odd >= 3, over the offsets k - (K - 1) / 2. At each
// pixel: the first minimum i over K, clamped to 1 .. K - 2 so that it has two neighbours, then
// the vertex of the equiangular fit through (i - 1, i, i + 1) (two lines of opposite slopes, the
// unbiased sub-pixel fit of absolute-difference costs): delta = (c- - c+) / (2 s) with
// s = max(c- - c0, c+ - c0), clipped to [-1/2, 1/2] (0 where s is not positive). Output
// i - (K - 1) / 2 + delta. The vertex at pixel (bb, q) of the costs in b1: i, delta, and the
// derivative of delta by (c-, c0, c+), zero where delta is clipped or 0 (the argmin itself is
// piecewise constant).
struct Vertex { i: u32, delta: f32, grad: vec3<f32> }

fn subpixel_vertex(bb: u32, q: u32) -> Vertex {
    let hw = p.h * p.w;
    var m = b1[bb * p.d * hw + q];
    var k = 0u;
    for (var dd = 1u; dd < p.d; dd++) {
        let v = b1[(bb * p.d + dd) * hw + q];
        if (v < m) { m = v; k = dd; }
    }
    let i = clamp(k, 1u, p.d - 2u);
    let a = b1[(bb * p.d + i - 1u) * hw + q];
    let c0 = b1[(bb * p.d + i) * hw + q];
    let c = b1[(bb * p.d + i + 1u) * hw + q];
    let delta = equiangular(a, c0, c);
    // Its derivative where the fit is not flat (s > 0) nor clipped (|a - c| <= s).
    let s = max(a - c0, c - c0);
    if (!(s > 0.0) || abs(a - c) > s) { return Vertex(i, delta, vec3<f32>(0.0)); }
    // delta = (a - c) / (2 s), s = a - c0 or c - c0 (the larger).
    var g = vec3<f32>(s, a - c, c0 - a);
    if (a - c0 >= c - c0) { g = vec3<f32>(c - c0, a - c, -s); }
    return Vertex(i, delta, g / (2.0 * s * s));
}

// b1 = costs (B, K, H, W), b2 = out (B, 1, H, W).
@compute @workgroup_size(64)
fn subpixel_argmin_forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    let hw = p.h * p.w;
    if (e >= p.b * hw) { return; }
    let v = subpixel_vertex(e / hw, e % hw);
    b2[e] = f32(v.i) - f32((p.d - 1u) / 2u) + v.delta;
}

// b1 = costs, b2 = grad output; b3 = grad costs: the vertex's derivative at its three costs,
// zero elsewhere. One invocation per pixel writes all K gradients.
@compute @workgroup_size(64)
fn subpixel_argmin_backward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    let hw = p.h * p.w;
    if (e >= p.b * hw) { return; }
    let bb = e / hw;
    let q = e % hw;
    let v = subpixel_vertex(bb, q);
    let g = v.grad * b2[e];
    for (var dd = 0u; dd < p.d; dd++) {
        var x = 0.0;
        if (dd + 1u == v.i) { x = g.x; }
        if (dd == v.i) { x = g.y; }
        if (dd == v.i + 1u) { x = g.z; }
        b3[(bb * p.d + dd) * hw + q] = x;
    }
}

// median_blur: a median filter with replicated borders on (N, 1, H, W) planes (p.b = N): the
// median of the (2 p.r + 1) x (2 p.s + 1) window (rows x columns) around each pixel, at most 225
// values (OpenCV's medianBlur is the square case). The backward routes each output's gradient
// to the pixel its median came from: the first window position, in row-major order, holding that
// value (a border pixel stands for all its replicated positions).

// The window's dilation: p.k for weighted_median_filter, 1 for median_blur (p.k = 0).
fn median_dilation() -> i32 {
    return i32(max(p.k, 1u));
}

// Window row dy (0 .. 2r) around row y as the offset sy W of its plane, and window column dx
// (0 .. 2s) around column x: clamped into the plane (replicated borders).
fn window_row(y: u32, dy: u32) -> u32 {
    return u32(clamp(i32(y) + (i32(dy) - i32(p.r)) * median_dilation(), 0, i32(p.h) - 1)) * p.w;
}

fn window_col(x: u32, dx: u32) -> u32 {
    return u32(clamp(i32(x) + (i32(dx) - i32(p.s)) * median_dilation(), 0, i32(p.w) - 1));
}

// The input index of window position (dy, dx) around pixel (y, x) of plane n.
fn median_source(n: u32, y: u32, x: u32, dy: u32, dx: u32) -> u32 {
    return n * p.h * p.w + window_row(y, dy) + window_col(x, dx);
}

// b1 = input, b2 = out. A selection sort up to the middle of the window's values.
@compute @workgroup_size(64)
fn median_blur_forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    let hw = p.h * p.w;
    if (e >= p.b * hw) { return; }
    let n = e / hw;
    let y = (e % hw) / p.w;
    let x = e % p.w;
    let kh = 2u * p.r + 1u;
    let kw = 2u * p.s + 1u;
    var a: array<f32, 225>;
    for (var dy = 0u; dy < kh; dy++) {
        for (var dx = 0u; dx < kw; dx++) { a[dy * kw + dx] = b1[median_source(n, y, x, dy, dx)]; }
    }
    let len = kh * kw;
    let mid = len / 2u;
    for (var i = 0u; i <= mid; i++) {
        var m = i;
        for (var j = i + 1u; j < len; j++) {
            if (a[j] < a[m]) { m = j; }
        }
        let t = a[i];
        a[i] = a[m];
        a[m] = t;
    }
    b2[e] = a[mid];
}

// Tap j of a one-row (p.s > 0) or one-column window around pixel (y, x) of plane n: position j
// along it, no division per tap.
fn median_tap(n: u32, y: u32, x: u32, j: u32) -> f32 {
    let along_row = p.s > 0u;
    return b1[median_source(n, y, x, select(j, 0u, along_row), select(0u, j, along_row))];
}

// Compare-exchange: (a, b) = (min, max).
fn cx(a: ptr<function, f32>, b: ptr<function, f32>) {
    let lo = min(*a, *b);
    *b = max(*a, *b);
    *a = lo;
}

// b1 = input, b2 = out: windows of exactly 11 values (the separable median's 1 x 11 and 11 x 1).
// The same selection as median_blur_forward as compare-exchanges written out (registers and
// min / max instead of a private array indexed per lane), and without the two integer
// divisions per tap of a general window (per lane on a CPU).
@compute @workgroup_size(64)
fn median_blur_forward11(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    let hw = p.h * p.w;
    if (e >= p.b * hw) { return; }
    let n = e / hw;
    let y = (e % hw) / p.w;
    let x = e % p.w;
    // Written out: LLVM keeps a looped version in memory. After row i, v_i is the i-th smallest.
    var v0 = median_tap(n, y, x, 0u); var v1 = median_tap(n, y, x, 1u); var v2 = median_tap(n, y, x, 2u);
    var v3 = median_tap(n, y, x, 3u); var v4 = median_tap(n, y, x, 4u); var v5 = median_tap(n, y, x, 5u);
    var v6 = median_tap(n, y, x, 6u); var v7 = median_tap(n, y, x, 7u); var v8 = median_tap(n, y, x, 8u);
    var v9 = median_tap(n, y, x, 9u); var v10 = median_tap(n, y, x, 10u);
    cx(&v0, &v1); cx(&v0, &v2); cx(&v0, &v3); cx(&v0, &v4); cx(&v0, &v5);
    cx(&v0, &v6); cx(&v0, &v7); cx(&v0, &v8); cx(&v0, &v9); cx(&v0, &v10);
    cx(&v1, &v2); cx(&v1, &v3); cx(&v1, &v4); cx(&v1, &v5); cx(&v1, &v6);
    cx(&v1, &v7); cx(&v1, &v8); cx(&v1, &v9); cx(&v1, &v10);
    cx(&v2, &v3); cx(&v2, &v4); cx(&v2, &v5); cx(&v2, &v6); cx(&v2, &v7);
    cx(&v2, &v8); cx(&v2, &v9); cx(&v2, &v10);
    cx(&v3, &v4); cx(&v3, &v5); cx(&v3, &v6); cx(&v3, &v7); cx(&v3, &v8);
    cx(&v3, &v9); cx(&v3, &v10);
    cx(&v4, &v5); cx(&v4, &v6); cx(&v4, &v7); cx(&v4, &v8); cx(&v4, &v9);
    cx(&v4, &v10);
    cx(&v5, &v6); cx(&v5, &v7); cx(&v5, &v8); cx(&v5, &v9); cx(&v5, &v10);
    b2[e] = v5;
}

// b1 = input, b2 = forward output, b3 = grad output; b4 = grad input. One invocation per input
// pixel gathers over the outputs whose windows can hold it, each found by rescanning its window
// (O((kh kw)^2) a pixel: for tests and small planes; inference needs no backward).
@compute @workgroup_size(64)
fn median_blur_backward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    let hw = p.h * p.w;
    if (e >= p.b * hw) { return; }
    let n = e / hw;
    let y = (e % hw) / p.w;
    let x = e % p.w;
    let kw = 2u * p.s + 1u;
    let len = (2u * p.r + 1u) * kw;
    let ry = i32(p.r) * median_dilation();
    let rx = i32(p.s) * median_dilation();
    var acc = 0.0;
    for (var oy = max(i32(y) - ry, 0); oy <= min(i32(y) + ry, i32(p.h) - 1); oy++) {
        for (var ox = max(i32(x) - rx, 0); ox <= min(i32(x) + rx, i32(p.w) - 1); ox++) {
            let o = (n * p.h + u32(oy)) * p.w + u32(ox);
            let m = b2[o];
            var src = 0xffffffffu;
            for (var j = 0u; j < len && src == 0xffffffffu; j++) {
                let s = median_source(n, u32(oy), u32(ox), j / kw, j % kw);
                if (b1[s] == m) { src = s; }
            }
            if (src == e) { acc += b3[o]; }
        }
    }
    b4[e] = acc;
}

// weighted_median_filter: the joint weighted median (OpenCV's ximgproc::weightedMedianFilter with
// its WMF_EXP weights, computed exactly where OpenCV quantizes) of (N, C, H, W) planes (p.b =
// N C, p.c = C) guided by a joint image (N, G, H, W) (p.g = G <= 4). Window position q of the
// (2 p.r + 1)^2 window around pixel x (borders replicated, as median_source) weighs
// exp(-|J_q - J_x|^2 p.f0), p.f0 = 1 / (2 sigma^2), its taps p.k (the dilation) pixels apart; the
// output is the smallest window value v whose weight of values <= v reaches half the window's
// weight; with max_diff > 0 (p.f1), pixels whose median is within it of their own value keep
// that value. The backward is median_blur_backward's with p.s = p.r (the first window position
// holding the output).

// The most window positions (r <= 10: WEIGHTED_MEDIAN_MAX_RADIUS).
const WMF_MAX: u32 = 441u;

// The weight of the first `len` values of `v` that are <= t.
fn wmf_below(v: ptr<function, array<f32, WMF_MAX>>, wt: ptr<function, array<f32, WMF_MAX>>, len: u32, t: f32) -> f32 {
    var s = 0.0;
    for (var j = 0u; j < len; j++) { s += select(0.0, (*wt)[j], (*v)[j] <= t); }
    return s;
}

// The joint vector of pixel offset q (y W + x) of joint image jb (at most 4 channels).
fn wmf_joint(jb: u32, q: u32) -> vec4<f32> {
    // Uniform branches, not a loop indexing the vector (a per-lane store to memory on a CPU).
    let hw = p.h * p.w;
    var v = vec4<f32>(b2[jb + q], 0.0, 0.0, 0.0);
    if (p.g > 1u) { v.y = b2[jb + hw + q]; }
    if (p.g > 2u) { v.z = b2[jb + 2u * hw + q]; }
    if (p.g > 3u) { v.w = b2[jb + 3u * hw + q]; }
    return v;
}

// The value and the weight exp(-|J_q - J_x|^2 p.f0) of pixel offset q: plane nb of the input,
// joint image jb, the centre's joint vector cj.
fn wmf_tap(nb: u32, jb: u32, q: u32, cj: vec4<f32>) -> vec2<f32> {
    let d = wmf_joint(jb, q) - cj;
    return vec2<f32>(b1[nb + q], exp(-dot(d, d) * p.f0));
}

// b1 = input, b2 = joint, b3 = out.
@compute @workgroup_size(64)
fn weighted_median_filter_forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    let hw = p.h * p.w;
    if (e >= p.b * hw) { return; }
    let n = e / hw;
    let y = (e % hw) / p.w;
    let x = e % p.w;
    let nb = n * hw;
    let jb = (n / p.c) * p.g * hw;
    let cj = wmf_joint(jb, e - nb);
    let k = 2u * p.r + 1u;
    let len = k * k;
    // One pass for the window's weight and, with p.f1 = max_diff > 0, the weights below
    // x -+ max_diff: a pixel whose median m lies in (x - max_diff, x + max_diff] keeps its own
    // value x, and the selection below runs only where it does not (near edges).
    let own = b1[e];
    var total = 0.0;
    var below_lo = 0.0;
    var below_hi = 0.0;
    for (var dy = 0u; dy < k; dy++) {
        let row = window_row(y, dy);
        for (var dx = 0u; dx < k; dx++) {
            let t = wmf_tap(nb, jb, row + window_col(x, dx), cj);
            total += t.y;
            below_lo += select(0.0, t.y, t.x <= own - p.f1);
            below_hi += select(0.0, t.y, t.x <= own + p.f1);
        }
    }
    let half = 0.5 * total;
    if (p.f1 > 0.0 && below_lo < half && below_hi >= half) {
        b3[e] = own;
        return;
    }
    // The taps again, kept this time: the first pass stores nothing, so the pixels that stop
    // there (93 % of Motorcycle's in predict) skip the private arrays.
    var v: array<f32, WMF_MAX>;
    var wt: array<f32, WMF_MAX>;
    var lo = own;
    var hi = own;
    for (var dy = 0u; dy < k; dy++) {
        let row = window_row(y, dy);
        for (var dx = 0u; dx < k; dx++) {
            let t = wmf_tap(nb, jb, row + window_col(x, dx), cj);
            v[dy * k + dx] = t.x;
            wt[dy * k + dx] = t.y;
            lo = min(lo, t.x);
            hi = max(hi, t.x);
        }
    }
    if (wmf_below(&v, &wt, len, lo) >= half) {
        b3[e] = lo;
        return;
    }
    // Bisection on the value narrows (lo, hi], which holds the answer (the weight below lo is
    // short of half, below hi it is not), to a few window values ...
    for (var i = 0u; i < 8u; i++) {
        let mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) { break; }
        if (wmf_below(&v, &wt, len, mid) >= half) { hi = mid; } else { lo = mid; }
    }
    // ... then the window values above lo in increasing order, up to the first that reaches half.
    var out = hi;
    for (var i = 0u; i < len; i++) {
        var c = hi;
        for (var j = 0u; j < len; j++) {
            if (v[j] > lo && v[j] < c) { c = v[j]; }
        }
        if (c >= hi || wmf_below(&v, &wt, len, c) >= half) {
            out = c;
            break;
        }
        lo = c;
    }
    b3[e] = out;
}
