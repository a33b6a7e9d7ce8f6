// Sliding-window ops over (N, C, H, W): avg_pool2d, max_pool2d, adaptive_avg_pool2d, unfold, each
// with its backward. Every backward is a gather: an input element visits the windows that can
// contain it (a range per dim, from the stride) and adds their contributions in a fixed order.
// Grids are folded 1-D over the elements computed (outputs forward, inputs backward).

struct P {
    nc: u32, h: u32, w: u32, c: u32,
    oh: u32, ow: u32, kh: u32, kw: u32,
    sh: u32, sw: u32, ph: u32, pw: u32,
    dh: u32, dw: u32, flags: u32, divisor: u32,
}
// flags: bit 0 count_include_pad (avg), bit 1 divisor_override set
@group(0) @binding(0) var<uniform> p: P;
@group(0) @binding(1) var<storage, read_write> b1: array<f32>;
@group(0) @binding(2) var<storage, read_write> b2: array<f32>;
@group(0) @binding(3) var<storage, read_write> b3: array<f32>;

// ---- avg_pool2d

fn avg_divisor(oy: u32, ox: u32) -> f32 {
    if ((p.flags & 2u) != 0u) { return f32(p.divisor); }
    let hs = i32(oy * p.sh) - i32(p.ph);
    let ws = i32(ox * p.sw) - i32(p.pw);
    var he = min(hs + i32(p.kh), i32(p.h + p.ph));
    var we = min(ws + i32(p.kw), i32(p.w + p.pw));
    if ((p.flags & 1u) != 0u) { return f32((he - hs) * (we - ws)); }
    he = min(he, i32(p.h));
    we = min(we, i32(p.w));
    return f32((he - max(hs, 0)) * (we - max(ws, 0)));
}

// b1 = input, b2 = output (N C, OH, OW)
@compute @workgroup_size(64)
fn avg_forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.nc * p.oh * p.ow) { return; }
    let ox = e % p.ow;
    let oy = (e / p.ow) % p.oh;
    let nc = e / (p.ow * p.oh);
    let hs = i32(oy * p.sh) - i32(p.ph);
    let ws = i32(ox * p.sw) - i32(p.pw);
    var acc = 0.0;
    for (var y = max(hs, 0); y < min(hs + i32(p.kh), i32(p.h)); y++) {
        for (var x = max(ws, 0); x < min(ws + i32(p.kw), i32(p.w)); x++) {
            acc += b1[(nc * p.h + u32(y)) * p.w + u32(x)];
        }
    }
    b2[e] = acc / avg_divisor(oy, ox);
}

// Output rows (or columns) whose windows (start o s - pad, extent k d) can contain index i.
fn win_range(i: u32, pad: u32, k: u32, d: u32, s: u32, n_out: u32) -> vec2<i32> {
    let t = i32(i + pad);
    let lo = max((t - i32((k - 1u) * d) + i32(s) - 1) / i32(s), 0);
    let hi = min(t / i32(s), i32(n_out) - 1);
    return vec2<i32>(lo, hi);
}

// b1 = grad of output, b2 = grad of input
@compute @workgroup_size(64)
fn avg_backward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.nc * p.h * p.w) { return; }
    let x = e % p.w;
    let y = (e / p.w) % p.h;
    let nc = e / (p.w * p.h);
    let ry = win_range(y, p.ph, p.kh, 1u, p.sh, p.oh);
    let rx = win_range(x, p.pw, p.kw, 1u, p.sw, p.ow);
    var acc = 0.0;
    for (var oy = ry.x; oy <= ry.y; oy++) {
        for (var ox = rx.x; ox <= rx.y; ox++) {
            acc += b1[(nc * p.oh + u32(oy)) * p.ow + u32(ox)] / avg_divisor(u32(oy), u32(ox));
        }
    }
    b2[e] = acc;
}

// ---- max_pool2d (padding counts as -inf; ties go to the first maximum in scan order, as in PyTorch)

fn argmax_of(nc: u32, oy: u32, ox: u32) -> i32 {
    var best = -1;
    var bv = 0.0;
    for (var ky = 0u; ky < p.kh; ky++) {
        let y = i32(oy * p.sh + ky * p.dh) - i32(p.ph);
        if (y < 0 || y >= i32(p.h)) { continue; }
        for (var kx = 0u; kx < p.kw; kx++) {
            let x = i32(ox * p.sw + kx * p.dw) - i32(p.pw);
            if (x < 0 || x >= i32(p.w)) { continue; }
            let idx = y * i32(p.w) + x;
            let v = b1[nc * p.h * p.w + u32(idx)];
            if (best < 0 || v > bv) { best = idx; bv = v; }
        }
    }
    return best;
}

// b1 = input, b2 = output
@compute @workgroup_size(64)
fn max_forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.nc * p.oh * p.ow) { return; }
    let ox = e % p.ow;
    let oy = (e / p.ow) % p.oh;
    let nc = e / (p.ow * p.oh);
    let a = argmax_of(nc, oy, ox);
    b2[e] = select(-3.4028235e38, b1[nc * p.h * p.w + u32(max(a, 0))], a >= 0);
}

// b1 = input, b2 = grad of output, b3 = grad of input
@compute @workgroup_size(64)
fn max_backward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.nc * p.h * p.w) { return; }
    let x = e % p.w;
    let y = (e / p.w) % p.h;
    let nc = e / (p.w * p.h);
    let me = i32(y * p.w + x);
    let ry = win_range(y, p.ph, p.kh, p.dh, p.sh, p.oh);
    let rx = win_range(x, p.pw, p.kw, p.dw, p.sw, p.ow);
    var acc = 0.0;
    for (var oy = ry.x; oy <= ry.y; oy++) {
        for (var ox = rx.x; ox <= rx.y; ox++) {
            if (argmax_of(nc, u32(oy), u32(ox)) == me) { acc += b2[(nc * p.oh + u32(oy)) * p.ow + u32(ox)]; }
        }
    }
    b3[e] = acc;
}

// ---- adaptive_avg_pool2d: window [floor(o H / OH), ceil((o + 1) H / OH))

fn ad_start(o: u32, n_in: u32, n_out: u32) -> u32 { return (o * n_in) / n_out; }
fn ad_end(o: u32, n_in: u32, n_out: u32) -> u32 { return ((o + 1u) * n_in + n_out - 1u) / n_out; }

@compute @workgroup_size(64)
fn adaptive_forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.nc * p.oh * p.ow) { return; }
    let ox = e % p.ow;
    let oy = (e / p.ow) % p.oh;
    let nc = e / (p.ow * p.oh);
    let y0 = ad_start(oy, p.h, p.oh);
    let y1 = ad_end(oy, p.h, p.oh);
    let x0 = ad_start(ox, p.w, p.ow);
    let x1 = ad_end(ox, p.w, p.ow);
    var acc = 0.0;
    for (var y = y0; y < y1; y++) {
        for (var x = x0; x < x1; x++) { acc += b1[(nc * p.h + y) * p.w + x]; }
    }
    b2[e] = acc / f32((y1 - y0) * (x1 - x0));
}

@compute @workgroup_size(64)
fn adaptive_backward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.nc * p.h * p.w) { return; }
    let x = e % p.w;
    let y = (e / p.w) % p.h;
    let nc = e / (p.w * p.h);
    var acc = 0.0;
    // Windows containing y start at or before it: o from floor(y OH / H) - 1 up to the last o with start <= y.
    for (var oy = max(i32((y * p.oh) / p.h) - 1, 0); oy < i32(p.oh); oy++) {
        if (ad_start(u32(oy), p.h, p.oh) > y) { break; }
        if (ad_end(u32(oy), p.h, p.oh) <= y) { continue; }
        for (var ox = max(i32((x * p.ow) / p.w) - 1, 0); ox < i32(p.ow); ox++) {
            if (ad_start(u32(ox), p.w, p.ow) > x) { break; }
            if (ad_end(u32(ox), p.w, p.ow) <= x) { continue; }
            let cnt = (ad_end(u32(oy), p.h, p.oh) - ad_start(u32(oy), p.h, p.oh)) * (ad_end(u32(ox), p.w, p.ow) - ad_start(u32(ox), p.w, p.ow));
            acc += b1[(nc * p.oh + u32(oy)) * p.ow + u32(ox)] / f32(cnt);
        }
    }
    b2[e] = acc;
}

// ---- unfold: output (N, C kh kw, OH OW), zero where the tap is in the padding

// Output row `row` ((n c) kh kw) at output position (oy, ox): the tap's input value, 0 in the
// padding.
fn unfold_at(row: u32, oy: u32, ox: u32) -> f32 {
    let kx = row % p.kw;
    let ky = (row / p.kw) % p.kh;
    let nc = row / (p.kw * p.kh);
    let y = i32(oy * p.sh + ky * p.dh) - i32(p.ph);
    let x = i32(ox * p.sw + kx * p.dw) - i32(p.pw);
    let ok = y >= 0 && y < i32(p.h) && x >= 0 && x < i32(p.w);
    return select(0.0, b1[(nc * p.h + u32(max(y, 0))) * p.w + u32(max(x, 0))], ok);
}

@compute @workgroup_size(64)
fn unfold_forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    let l = p.oh * p.ow;
    if (e >= p.nc * p.kh * p.kw * l) { return; }
    let li = e % l;
    b2[e] = unfold_at(e / l, li / p.ow, li % p.ow);
}

// The same on a 3-D grid (x: the output column, y: its row, z: the (n c) kh kw row), where it
// fits the grid's limits: the row's tap and channel are the same for the whole workgroup, and no
// invocation splits a flat index into row and position (the ZNCC's windows 41-44 -> 34-35 ms).
@compute @workgroup_size(64)
fn unfold_forward3(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    if (gid.x >= p.ow) { return; }
    b2[(wid.z * p.oh + wid.y) * p.ow + gid.x] = unfold_at(wid.z, wid.y, gid.x);
}

// b1 = grad of output (N, C kh kw, L), b2 = grad of input (fold)
@compute @workgroup_size(64)
fn unfold_backward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.nc * p.h * p.w) { return; }
    let x = e % p.w;
    let y = (e / p.w) % p.h;
    let nc = e / (p.w * p.h);
    let l = p.oh * p.ow;
    var acc = 0.0;
    for (var ky = 0u; ky < p.kh; ky++) {
        let ty = i32(y + p.ph) - i32(ky * p.dh);
        if (ty < 0 || ty % i32(p.sh) != 0 || u32(ty) / p.sh >= p.oh) { continue; }
        for (var kx = 0u; kx < p.kw; kx++) {
            let tx = i32(x + p.pw) - i32(kx * p.dw);
            if (tx < 0 || tx % i32(p.sw) != 0 || u32(tx) / p.sw >= p.ow) { continue; }
            let li = (u32(ty) / p.sh) * p.ow + u32(tx) / p.sw;
            acc += b1[((nc * p.kh + ky) * p.kw + kx) * l + li];
        }
    }
    b2[e] = acc;
}
