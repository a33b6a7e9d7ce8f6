// 1-D resampling along one dim, the tensor viewed as (outer, len, inner): interpolate is the
// composition over its spatial dims (nearest, linear and cubic are separable, as in PyTorch).
// MODE 0 nearest, 1 linear, 2 cubic (A = -0.75, taps clamped to the edge). `scale` is PyTorch's
// coordinate scale (in / out, 1 / scale_factor, or (in - 1) / (out - 1) with align_corners).
override MODE: u32 = 1u;
override ALIGN: u32 = 0u;

struct P { outer: u32, lin: u32, lout: u32, inner: u32, scale: f32, pad0: u32, pad1: u32, pad2: u32 }
@group(0) @binding(0) var<uniform> p: P;
@group(0) @binding(1) var<storage, read_write> b1: array<f32>;
@group(0) @binding(2) var<storage, read_write> b2: array<f32>;

struct Taps { idx: vec4<i32>, w: vec4<f32> }

fn cubic1(x: f32) -> f32 { return ((-0.75 + 2.0) * x - (-0.75 + 3.0)) * x * x + 1.0; }
fn cubic2(x: f32) -> f32 { return ((-0.75 * x - 5.0 * -0.75) * x + 8.0 * -0.75) * x - 4.0 * -0.75; }

// The (up to 4) source taps of output position j.
fn taps(j: u32) -> Taps {
    let n = i32(p.lin);
    var t: Taps;
    t.w = vec4<f32>(0.0);
    t.idx = vec4<i32>(0);
    if (MODE == 0u) {
        t.idx.x = min(i32(floor(f32(j) * p.scale)), n - 1);
        t.w.x = 1.0;
        return t;
    }
    var src: f32;
    if (ALIGN == 1u) { src = p.scale * f32(j); } else { src = p.scale * (f32(j) + 0.5) - 0.5; }
    if (MODE == 1u) {
        src = max(src, 0.0);
        let i0 = min(i32(floor(src)), n - 1);
        let l = src - f32(i0);
        t.idx = vec4<i32>(i0, min(i0 + 1, n - 1), 0, 0);
        t.w = vec4<f32>(1.0 - l, l, 0.0, 0.0);
        return t;
    }
    let f = floor(src);
    let x = src - f;
    let i = i32(f);
    t.idx = clamp(vec4<i32>(i - 1, i, i + 1, i + 2), vec4<i32>(0), vec4<i32>(n - 1));
    t.w = vec4<f32>(cubic2(x + 1.0), cubic1(x), cubic1(1.0 - x), cubic2(2.0 - x));
    return t;
}

// b1 = input (outer, lin, inner), b2 = output (outer, lout, inner)
@compute @workgroup_size(64)
fn forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.outer * p.lout * p.inner) { return; }
    let i = e % p.inner;
    let j = (e / p.inner) % p.lout;
    let o = e / (p.inner * p.lout);
    let t = taps(j);
    let base = o * p.lin * p.inner + i;
    var acc = 0.0;
    for (var k = 0u; k < 4u; k++) {
        if (t.w[k] != 0.0) { acc += t.w[k] * b1[base + u32(t.idx[k]) * p.inner]; }
    }
    b2[e] = acc;
}

// b1 = grad of output (outer, lout, inner), b2 = grad of input (outer, lin, inner). Each input
// position gathers, in order, the output positions whose taps include it (a window around
// its image under the inverse map), so no atomics are needed.
@compute @workgroup_size(64)
fn backward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.outer * p.lin * p.inner) { return; }
    let i = e % p.inner;
    let x = i32((e / p.inner) % p.lin);
    let o = e / (p.inner * p.lin);
    // Output positions j reach source coordinates near scale * j: invert with margin for taps,
    // clamping and the half-pixel offset. Edge inputs also collect clamped taps, so widen there.
    var lo = 0;
    var hi = i32(p.lout) - 1;
    if (p.scale > 0.0) {
        let c_lo = (f32(x) - 3.0) / p.scale - 2.0;
        let c_hi = (f32(x) + 3.0) / p.scale + 2.0;
        if (x > 2) { lo = max(i32(floor(c_lo)), 0); }
        if (x < i32(p.lin) - 3) { hi = min(i32(ceil(c_hi)), i32(p.lout) - 1); }
    }
    let base = o * p.lout * p.inner + i;
    var acc = 0.0;
    for (var j = lo; j <= hi; j++) {
        let t = taps(u32(j));
        var w = 0.0;
        for (var k = 0u; k < 4u; k++) {
            if (t.idx[k] == x) { w += t.w[k]; }
        }
        if (w != 0.0) { acc += w * b1[base + u32(j) * p.inner]; }
    }
    b2[e] = acc;
}
