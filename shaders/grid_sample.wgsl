// grid_sample (2-D) with torch.nn.functional.grid_sample's semantics: MODE 0 bilinear, 1 nearest
// (round half to even); PAD 0 zeros, 1 border; ALIGN = align_corners. input (N, C, H, W), grid
// (N, Ho, Wo, 2) holding (x, y) in [-1, 1], output (N, C, Ho, Wo).
// The input gradient is a scatter with no bounded inverse, so one invocation owns a whole (n, c)
// plane of it and adds the samples' contributions in output order: deterministic without atomics.
override MODE: u32 = 0u;
override PAD: u32 = 0u;
override ALIGN: u32 = 0u;

struct P { n: u32, c: u32, h: u32, w: u32, ho: u32, wo: u32, pad0: u32, pad1: u32 }
@group(0) @binding(0) var<uniform> p: P;
@group(0) @binding(1) var<storage, read_write> img: array<f32>;
@group(0) @binding(2) var<storage, read_write> grd: array<f32>;
@group(0) @binding(3) var<storage, read_write> b3: array<f32>;
@group(0) @binding(4) var<storage, read_write> b4: array<f32>;

// Source coordinate and d(coordinate)/d(grid value) for one axis of size `size`.
fn unnorm(g: f32, size: u32) -> vec2<f32> {
    let s = f32(size);
    var c: f32;
    var d: f32;
    if (ALIGN == 1u) { c = (g + 1.0) * 0.5 * (s - 1.0); d = 0.5 * (s - 1.0); }
    else { c = ((g + 1.0) * s - 1.0) * 0.5; d = 0.5 * s; }
    if (PAD == 1u) {
        if (c <= 0.0 || c >= s - 1.0) { d = 0.0; }
        c = clamp(c, 0.0, s - 1.0);
    }
    return vec2<f32>(c, d);
}

fn tap(n: u32, ch: u32, y: i32, x: i32) -> f32 {
    if (y < 0 || y >= i32(p.h) || x < 0 || x >= i32(p.w)) { return 0.0; }
    return img[((n * p.c + ch) * p.h + u32(y)) * p.w + u32(x)];
}

// b3 = output
@compute @workgroup_size(64)
fn forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.n * p.c * p.ho * p.wo) { return; }
    let pix = e % (p.ho * p.wo);
    let ch = (e / (p.ho * p.wo)) % p.c;
    let n = e / (p.ho * p.wo * p.c);
    let gi = (n * p.ho * p.wo + pix) * 2u;
    let ix = unnorm(grd[gi], p.w).x;
    let iy = unnorm(grd[gi + 1u], p.h).x;
    if (MODE == 1u) {
        b3[e] = tap(n, ch, i32(round(iy)), i32(round(ix)));
        return;
    }
    let x0 = floor(ix);
    let y0 = floor(iy);
    let fx = ix - x0;
    let fy = iy - y0;
    let xi = i32(x0);
    let yi = i32(y0);
    b3[e] = tap(n, ch, yi, xi) * (1.0 - fx) * (1.0 - fy) + tap(n, ch, yi, xi + 1) * fx * (1.0 - fy)
          + tap(n, ch, yi + 1, xi) * (1.0 - fx) * fy + tap(n, ch, yi + 1, xi + 1) * fx * fy;
}

// b3 = grad of output, b4 = grad of input; one invocation per (n, c) plane.
@compute @workgroup_size(64)
fn backward_input(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let plane = lin_id(gid, nwg, 64u);
    if (plane >= p.n * p.c) { return; }
    let n = plane / p.c;
    let base = plane * p.h * p.w;
    for (var i = 0u; i < p.h * p.w; i++) { b4[base + i] = 0.0; }
    for (var pix = 0u; pix < p.ho * p.wo; pix++) {
        let g = b3[plane * p.ho * p.wo + pix];
        let gi = (n * p.ho * p.wo + pix) * 2u;
        let ix = unnorm(grd[gi], p.w).x;
        let iy = unnorm(grd[gi + 1u], p.h).x;
        if (MODE == 1u) {
            let x = i32(round(ix));
            let y = i32(round(iy));
            if (x >= 0 && x < i32(p.w) && y >= 0 && y < i32(p.h)) { b4[base + u32(y) * p.w + u32(x)] += g; }
            continue;
        }
        let x0 = floor(ix);
        let y0 = floor(iy);
        let fx = ix - x0;
        let fy = iy - y0;
        for (var k = 0u; k < 4u; k++) {
            let dx = i32(k & 1u);
            let dy = i32(k >> 1u);
            let x = i32(x0) + dx;
            let y = i32(y0) + dy;
            if (x < 0 || x >= i32(p.w) || y < 0 || y >= i32(p.h)) { continue; }
            let wx = select(1.0 - fx, fx, dx == 1);
            let wy = select(1.0 - fy, fy, dy == 1);
            b4[base + u32(y) * p.w + u32(x)] += g * wx * wy;
        }
    }
}

// b3 = grad of output, b4 = grad of grid (N, Ho, Wo, 2); one invocation per sample point.
@compute @workgroup_size(64)
fn backward_grid(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.n * p.ho * p.wo) { return; }
    let n = e / (p.ho * p.wo);
    let pix = e % (p.ho * p.wo);
    if (MODE == 1u) { b4[2u * e] = 0.0; b4[2u * e + 1u] = 0.0; return; }
    let ux = unnorm(grd[2u * e], p.w);
    let uy = unnorm(grd[2u * e + 1u], p.h);
    let x0 = floor(ux.x);
    let y0 = floor(uy.x);
    let fx = ux.x - x0;
    let fy = uy.x - y0;
    let xi = i32(x0);
    let yi = i32(y0);
    var gx = 0.0;
    var gy = 0.0;
    for (var ch = 0u; ch < p.c; ch++) {
        let g = b3[(n * p.c + ch) * p.ho * p.wo + pix];
        let v00 = tap(n, ch, yi, xi);
        let v01 = tap(n, ch, yi, xi + 1);
        let v10 = tap(n, ch, yi + 1, xi);
        let v11 = tap(n, ch, yi + 1, xi + 1);
        gx += g * ((v01 - v00) * (1.0 - fy) + (v11 - v10) * fy);
        gy += g * ((v10 - v00) * (1.0 - fx) + (v11 - v01) * fx);
    }
    b4[2u * e] = gx * ux.y;
    b4[2u * e + 1u] = gy * uy.y;
}
