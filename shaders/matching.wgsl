// Classical matching on a network's disparity: the census costs of a band of whole disparities
// around it, and semi-global aggregation (SGM) of those costs along one scanline direction.
//
// The band: at pixel (y, x) with disparity D, candidate k (0 .. K - 1, K = 2 p.r + 1) is the
// whole disparity round(max(D, 0)) + k - p.r (round: half to even, as WGSL's, numpy's and
// PyTorch's). Neighbouring pixels' bands are offset by the difference of their bases.
@group(0) @binding(0) var<uniform> p: StereoP;
@group(0) @binding(1) var<storage, read_write> b1: array<f32>;
@group(0) @binding(2) var<storage, read_write> b2: array<f32>;
@group(0) @binding(3) var<storage, read_write> b3: array<f32>;
@group(0) @binding(4) var<storage, read_write> b4: array<f32>;
@group(0) @binding(5) var<storage, read_write> b5: array<f32>;

fn band_base(d: f32) -> i32 {
    return i32(round(max(d, 0.0)));
}

// census_costs: left and right grey views (B, 1, H, W), disparity (B, 1, H, W); out (B, K, H, W)
// = the Hamming distance between the census bit strings of the left pixel and of the right pixel
// (y, x - d), divided by the bit count, or 1 where x - d is outside the view. The census of a
// pixel: one bit per other pixel of its (2 p.s + 1)^2 window (p.s <= 3: at most 48 bits, in
// row-major order), set where that neighbour is darker than the centre; borders replicated.
// Two passes: census_words writes each view's bit strings, 24 bits to a word (B, 2, H, W) (whole
// numbers below 2^24, exact in an f32), then census_costs_forward compares them: 2 K + 3 loads a
// pixel instead of K + 1 windows. Piecewise constant in every input: no backward.

// b1 = grey view (B, 1, H, W), b2 = out (B, 2, H, W). One invocation per CENSUS_RUN pixels of a
// row: each window row is loaded once for all of them (CENSUS_RUN + 2 p.s floats, not
// CENSUS_RUN (2 p.s + 1)).
const CENSUS_RUN: u32 = 8u;

@compute @workgroup_size(64)
fn census_words(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    let runs = (p.w + CENSUS_RUN - 1u) / CENSUS_RUN;
    if (e >= p.b * p.h * runs) { return; }
    let row = e / runs;  // bb * H + y
    let y = i32(row % p.h);
    let plane = row - u32(y);
    let x0 = i32((e % runs) * CENSUS_RUN);
    let s = i32(p.s);
    var centre: array<f32, CENSUS_RUN>;
    for (var j = 0u; j < CENSUS_RUN; j++) {
        centre[j] = b1[row * p.w + u32(min(x0 + i32(j), i32(p.w) - 1))];
    }
    var lo: array<u32, CENSUS_RUN>;
    var hi: array<u32, CENSUS_RUN>;
    var seg: array<f32, CENSUS_RUN + 6u>;  // CENSUS_RUN + 2 p.s, p.s <= 3
    var n = 0u;
    for (var dy = -s; dy <= s; dy++) {
        let yy = u32(clamp(y + dy, 0, i32(p.h) - 1));
        for (var t = 0; t < i32(CENSUS_RUN) + 2 * s; t++) {
            seg[t] = b1[(plane + yy) * p.w + u32(clamp(x0 - s + t, 0, i32(p.w) - 1))];
        }
        for (var dx = -s; dx <= s; dx++) {
            if (dy == 0 && dx == 0) { continue; }
            for (var j = 0u; j < CENSUS_RUN; j++) {
                let bit = select(0u, 1u, seg[i32(j) + dx + s] < centre[j]);
                if (n < 24u) { lo[j] |= bit << n; } else { hi[j] |= bit << (n - 24u); }
            }
            n++;
        }
    }
    let hw = p.h * p.w;
    let bb = row / p.h;
    for (var j = 0u; j < CENSUS_RUN; j++) {
        let x = u32(x0) + j;
        if (x < p.w) {
            let q = u32(y) * p.w + x;
            b2[(bb * 2u) * hw + q] = f32(lo[j]);
            b2[(bb * 2u + 1u) * hw + q] = f32(hi[j]);
        }
    }
}

// b1 = left words, b2 = right words (B, 2, H, W), b3 = disparity, b4 = out. One invocation per
// pixel writes its K costs.
@compute @workgroup_size(64)
fn census_costs_forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    let hw = p.h * p.w;
    if (e >= p.b * hw) { return; }
    let bb = e / hw;
    let q = e % hw;
    let x = i32(q % p.w);
    let w0 = (bb * 2u) * hw;
    let w1 = w0 + hw;
    let cl = vec2<u32>(u32(b1[w0 + q]), u32(b1[w1 + q]));
    let nbits = f32((2u * p.s + 1u) * (2u * p.s + 1u) - 1u);
    let base = band_base(b3[e]) - i32(p.r);
    let k = 2u * p.r + 1u;
    for (var i = 0u; i < k; i++) {
        let xr = x - (base + i32(i));
        var cost = 1.0;
        if (xr >= 0 && xr < i32(p.w)) {
            let j = q - u32(x) + u32(xr);
            let cr = vec2<u32>(u32(b2[w0 + j]), u32(b2[w1 + j]));
            cost = f32(countOneBits(cl.x ^ cr.x) + countOneBits(cl.y ^ cr.y)) / nbits;
        }
        b4[(bb * k + i) * hw + q] = cost;
    }
}

// sgm_path: the path costs of SGM along one direction (p.flag: 0 left to right, 1 right to left,
// 2 top to bottom, 3 bottom to top) for band costs C (B, K, H, W) (b1) at the bands of the
// disparity (b2): L(x0, k) = C(x0, k) at a line's first pixel, then
//   L(x, k) = C(x, k) + min(L'(d), L'(d - 1) + P1, L'(d + 1) + P1, m + P2) - m,
// where L'(d) is the previous pixel's L at the same whole disparity d as candidate k (absent
// outside its band), m the minimum of the previous pixel's L, P1 = p.f0, P2 = p.f1.
// One invocation per line; K <= SGM_MAX_K (the private arrays' size).
const SGM_MAX_K: u32 = 33u;

// The number of lines of direction p.flag (rows or columns of every batch) and their length.
fn sgm_lines() -> u32 {
    return p.b * select(p.h, p.w, p.flag >= 2u);
}

fn sgm_len() -> u32 {
    return select(p.w, p.h, p.flag >= 2u);
}

// The pixel (offset in a (B, 1, H, W) plane) of position t along line l.
fn sgm_pixel(l: u32, t: u32) -> u32 {
    let n = sgm_len();
    let tt = select(t, n - 1u - t, p.flag == 1u || p.flag == 3u);
    if (p.flag < 2u) {
        return l * p.w + tt;  // l = bb * H + y
    }
    let bb = l / p.w;
    return (bb * p.h + tt) * p.w + l % p.w;
}

// The index the min of L(x, k)'s recurrence takes in the previous pixel's candidates (prev, its
// minimum m at index im; j is the previous candidate at candidate k's disparity, maybe outside
// 0 .. K - 1): the same disparity, then the one below, then the one above, then the minimum
// (+ P2); ties to the earlier of that order (the backward's routing; the forward takes the value).
fn sgm_choice(prev: ptr<function, array<f32, SGM_MAX_K>>, j: i32, m: f32, im: u32) -> u32 {
    var best = m + p.f1;
    var idx = i32(im);
    let k = i32(p.d);
    if (j + 1 >= 0 && j + 1 < k) {
        let v = (*prev)[j + 1] + p.f0;
        if (v <= best) { best = v; idx = j + 1; }
    }
    if (j - 1 >= 0 && j - 1 < k) {
        let v = (*prev)[j - 1] + p.f0;
        if (v <= best) { best = v; idx = j - 1; }
    }
    if (j >= 0 && j < k) {
        let v = (*prev)[j];
        if (v <= best) { best = v; idx = j; }
    }
    return u32(idx);
}

// One step of the forward recurrence, in place: `path` holds the previous pixel's path costs
// (band base `prev_base`; none at a line's start) and leaves with those of pixel q of batch bb
// (band base `base`). The previous band is first shifted onto this one (sh[t] =
// path[t + base - prev_base - 1], a large value outside it): K + 2 reads at a per-pixel index,
// then the minima at indices the same for every lane (a CPU gathers a per-lane index lane by
// lane). In place, so no copy of the band from pixel to pixel (the private arrays hold
// SGM_MAX_K values whatever K is).
const SGM_FAR: f32 = 1e30;

fn sgm_advance(path: ptr<function, array<f32, SGM_MAX_K>>, start: bool, base: i32, prev_base: i32, bb: u32, q: u32) {
    let hw = p.h * p.w;
    let k = p.d;
    if (start) {
        for (var i = 0u; i < k; i++) { (*path)[i] = b1[(bb * k + i) * hw + q]; }
        return;
    }
    var m = (*path)[0];
    for (var i = 1u; i < k; i++) { m = min(m, (*path)[i]); }
    var sh: array<f32, SGM_MAX_K + 2u>;
    let shift = base - prev_base - 1;
    for (var t = 0u; t < k + 2u; t++) {
        let j = i32(t) + shift;
        sh[t] = select(SGM_FAR, (*path)[clamp(j, 0, i32(k) - 1)], j >= 0 && j < i32(k));
    }
    let jump = m + p.f1;
    for (var i = 0u; i < k; i++) {
        let best = min(min(sh[i + 1u], min(sh[i], sh[i + 2u]) + p.f0), jump);
        (*path)[i] = b1[(bb * k + i) * hw + q] + best - m;
    }
}

// Position t of line l: the path costs there into `path` (from the previous position's);
// returns the pixel.
fn sgm_visit(l: u32, t: u32, path: ptr<function, array<f32, SGM_MAX_K>>, prev_base: ptr<function, i32>) -> u32 {
    let hw = p.h * p.w;
    let px = sgm_pixel(l, t);
    let base = band_base(b2[px]);
    sgm_advance(path, t == 0u, base, *prev_base, px / hw, px % hw);
    *prev_base = base;
    return px;
}

// b1 = costs, b2 = disparity, b3 = out (B, K, H, W).
@compute @workgroup_size(64)
fn sgm_path_forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let l = lin_id(gid, nwg, 64u);
    if (l >= sgm_lines()) { return; }
    let hw = p.h * p.w;
    var cur: array<f32, SGM_MAX_K>;
    var prev_base = 0;
    for (var t = 0u; t < sgm_len(); t++) {
        let px = sgm_visit(l, t, &cur, &prev_base);
        for (var i = 0u; i < p.d; i++) { b3[((px / hw) * p.d + i) * hw + px % hw] = cur[i]; }
    }
}

// b1 = costs, b2 = disparity, b3 = the sum of other directions' path costs, b4 = out = b3 + L
// (the aggregation of several directions without a pass per sum).
@compute @workgroup_size(64)
fn sgm_path_accumulate(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let l = lin_id(gid, nwg, 64u);
    if (l >= sgm_lines()) { return; }
    let hw = p.h * p.w;
    var cur: array<f32, SGM_MAX_K>;
    var prev_base = 0;
    for (var t = 0u; t < sgm_len(); t++) {
        let px = sgm_visit(l, t, &cur, &prev_base);
        for (var i = 0u; i < p.d; i++) {
            let at = ((px / hw) * p.d + i) * hw + px % hw;
            b4[at] = b3[at] + cur[i];
        }
    }
}

// b1 = costs, b2 = disparity, b3 = the sum of the other directions' path costs, b4 = out
// (B, 1, H, W): the aggregation's last direction and its disparity in one pass (inference: no
// gradient), round(max(D, 0)) + subpixel_argmin of b3 + L, without writing the sum.
@compute @workgroup_size(64)
fn sgm_path_vertex(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let l = lin_id(gid, nwg, 64u);
    if (l >= sgm_lines()) { return; }
    let hw = p.h * p.w;
    var cur: array<f32, SGM_MAX_K>;
    var prev_base = 0;
    for (var t = 0u; t < sgm_len(); t++) {
        let px = sgm_visit(l, t, &cur, &prev_base);
        let at = (px / hw) * p.d * hw + px % hw;
        // subpixel_argmin's rule: the first minimum, clamped to the inner candidates.
        var m = b3[at] + cur[0];
        var k = 0u;
        var sum: array<f32, SGM_MAX_K>;
        sum[0] = m;
        for (var i = 1u; i < p.d; i++) {
            let v = b3[at + i * hw] + cur[i];
            sum[i] = v;
            if (v < m) { m = v; k = i; }
        }
        let i = clamp(k, 1u, p.d - 2u);
        let delta = equiangular(sum[i - 1u], sum[i], sum[i + 1u]);
        b4[px] = f32(band_base(b2[px])) + (f32(i) - f32((p.d - 1u) / 2u) + delta);
    }
}

// b1 = costs, b2 = disparity, b3 = forward output L, b4 = grad output; b5 = grad costs. The
// reverse sweep of a line: the total gradient of L at a pixel is its own output gradient plus,
// through the next pixel's recurrence, +G(k) at the index each next candidate k chose and -G(k)
// at the minimum's index, with G the next pixel's total; the gradient of C is that total.
@compute @workgroup_size(64)
fn sgm_path_backward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let l = lin_id(gid, nwg, 64u);
    if (l >= sgm_lines()) { return; }
    let hw = p.h * p.w;
    let k = p.d;
    let n = sgm_len();
    var next_g: array<f32, SGM_MAX_K>;
    var next_base = 0;
    for (var s = 0u; s < n; s++) {
        let t = n - 1u - s;
        let px = sgm_pixel(l, t);
        let bb = px / hw;
        let q = px % hw;
        let base = band_base(b2[px]);
        // tot: this pixel's total gradient; here: its path costs (the next pixel's previous ones).
        var tot: array<f32, SGM_MAX_K>;
        var here: array<f32, SGM_MAX_K>;
        for (var i = 0u; i < k; i++) {
            tot[i] = b4[(bb * k + i) * hw + q];
            here[i] = b3[(bb * k + i) * hw + q];
        }
        if (s > 0u) {
            var m = here[0];
            var im = 0u;
            for (var i = 1u; i < k; i++) {
                if (here[i] < m) { m = here[i]; im = i; }
            }
            for (var i = 0u; i < k; i++) {
                // The next pixel's candidate i sits at index i + next_base - base here.
                let idx = sgm_choice(&here, i32(i) + next_base - base, m, im);
                tot[idx] += next_g[i];
                tot[im] -= next_g[i];
            }
        }
        for (var i = 0u; i < k; i++) {
            b5[(bb * k + i) * hw + q] = tot[i];
        }
        for (var i = 0u; i < k; i++) { next_g[i] = tot[i]; }
        next_base = base;
    }
}

// disparity_prior: whole-range costs C (B, K, H, W) (b1), candidate k at disparity k, plus a
// truncated L1 prior towards a disparity D (B, 1, H, W) (b2): out = C + p.f0 w min(|k - D| / p.f1,
// 1), with w = 1 (disparity_prior_forward, out b3) or a weight per pixel (B, 1, H, W)
// (disparity_prior_weighted_forward: b3 = w, out b4). One invocation per pixel writes its K costs
// (D and w read once).
fn prior_term(k: u32, d: f32) -> f32 {
    return min(abs(f32(k) - d) / p.f1, 1.0);
}

@compute @workgroup_size(64)
fn disparity_prior_forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    let hw = p.h * p.w;
    if (e >= p.b * hw) { return; }
    let q = e % hw;
    let bb = e / hw;
    let d = b2[e];
    for (var k = 0u; k < p.d; k++) {
        let i = (bb * p.d + k) * hw + q;
        b3[i] = b1[i] + p.f0 * prior_term(k, d);
    }
}

@compute @workgroup_size(64)
fn disparity_prior_weighted_forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    let hw = p.h * p.w;
    if (e >= p.b * hw) { return; }
    let q = e % hw;
    let bb = e / hw;
    let d = b2[e];
    let a = p.f0 * b3[e];
    for (var k = 0u; k < p.d; k++) {
        let i = (bb * p.d + k) * hw + q;
        b4[i] = b1[i] + a * prior_term(k, d);
    }
}

// The prior's gradients from the output's gradient g (B, K, H, W), one invocation per pixel, both
// entries with b1 = D, b2 = g, b3 = the gradient (B, 1, H, W): for D (disparity_prior_backward),
// -p.f0 / p.f1 sum_k g(k) sign(k - D) over the candidates where |k - D| / p.f1 <= 1 (a clamp
// passes the gradient at its bound, as PyTorch's), times w where weighted (an elementwise product
// outside the kernel); for w (disparity_prior_weights_backward), p.f0 sum_k g(k) min(|k - D| /
// p.f1, 1). (The costs' gradient is the output's: no kernel.) Returns (D's, w's) at pixel e.
fn prior_grads(e: u32) -> vec2<f32> {
    let hw = p.h * p.w;
    let q = e % hw;
    let bb = e / hw;
    let d = b1[e];
    var acc = vec2<f32>(0.0);
    for (var k = 0u; k < p.d; k++) {
        let g = b2[(bb * p.d + k) * hw + q];
        let diff = f32(k) - d;
        if (abs(diff) / p.f1 <= 1.0) {
            acc.x += g * sign(diff);
        }
        acc.y += g * prior_term(k, d);
    }
    return vec2<f32>(-p.f0 / p.f1 * acc.x, p.f0 * acc.y);
}

@compute @workgroup_size(64)
fn disparity_prior_backward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.b * p.h * p.w) { return; }
    b3[e] = prior_grads(e).x;
}

@compute @workgroup_size(64)
fn disparity_prior_weights_backward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.b * p.h * p.w) { return; }
    b3[e] = prior_grads(e).y;
}
