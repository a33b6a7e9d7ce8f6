// Prelude shared by every kernel family (prepended at build time).
// Binding 0 of each module is its uniform parameter block; storage buffers are bound at 1..=n.
// Grids are folded into x and y (no dimension over 65535): see `grid` in src/graph/kernel.rs.

fn lin_id(gid: vec3<u32>, nwg: vec3<u32>, wg: u32) -> u32 {
    return gid.x + gid.y * nwg.x * wg;
}

// The equiangular vertex through costs (a, c0, c) at offsets (-1, 0, 1) around a minimum c0:
// (a - c) / (2 s), s = max(a - c0, c - c0), clipped to [-1/2, 1/2], 0 where s is not positive
// (the unbiased sub-pixel fit of absolute-difference costs).
fn equiangular(a: f32, c0: f32, c: f32) -> f32 {
    let s = max(a - c0, c - c0);
    if (!(s > 0.0)) { return 0.0; }
    return clamp(0.5 * (a - c) / s, -0.5, 0.5);
}

// Element i of an 8-entry index array packed as two vec4 (uniform arrays need a 16-byte stride).
fn at8(a: array<vec4<u32>, 2>, i: u32) -> u32 {
    return a[i / 4u][i % 4u];
}

// x^e with PyTorch's results for negative bases and integer exponents, and for zero.
fn powf_(x: f32, e: f32) -> f32 {
    if (e == 0.0) {
        return 1.0;
    }
    if (x == 0.0) {
        return select(bitcast<f32>(0x7f800000u), 0.0, e > 0.0);
    }
    if (x < 0.0) {
        if (e == round(e)) {
            let r = pow(-x, e);
            let odd = abs(e - 2.0 * floor(e / 2.0)) == 1.0;
            return select(r, -r, odd);
        }
        return bitcast<f32>(0x7fc00000u);
    }
    return pow(x, e);
}

// tanh without overflow for large |x|.
fn tanh_(x: f32) -> f32 {
    let t = exp(-2.0 * abs(x));
    return sign(x) * (1.0 - t) / (1.0 + t);
}

fn sigmoid_(x: f32) -> f32 {
    if (x >= 0.0) {
        return 1.0 / (1.0 + exp(-x));
    }
    let e = exp(x);
    return e / (1.0 + e);
}

// The activations that unary.wgsl runs and other kernels apply before their store
// (Kernel::with_epilogue), by UnaryOp's code (src/ops/unary.rs): 1 relu, 2 relu6, 3 leaky_relu
// (alpha = negative_slope), 6 silu; any other code is the identity.
fn activation(op: u32, x: f32, alpha: f32) -> f32 {
    switch op {
        case 1u: { return max(x, 0.0); }
        case 2u: { return clamp(x, 0.0, 6.0); }
        case 3u: { return select(x * alpha, x, x > 0.0); }
        case 6u: { return x * sigmoid_(x); }
        default: { return x; }
    }
}

// Parameters of the stereo families (cost_volume, disparity, gru, geometry): one layout, the fields
// each kernel reads documented at its entry point (src/ops/stereo/mod.rs mirrors it).
struct StereoP {
    b: u32, c: u32, h: u32, w: u32,
    d: u32, g: u32, h2: u32, w2: u32,
    r: u32, s: u32, k: u32, flag: u32,
    f0: f32, f1: f32, pad0: u32, pad1: u32,
}

// Four halves of f16 storage (packed two per u32) as a vec4.
fn unpack4(v: vec2<u32>) -> vec4<f32> {
    return vec4<f32>(unpack2x16float(v.x), unpack2x16float(v.y));
}

// acc + a.x b0 + a.y b1 + a.z b2 + a.w b3: one k-step of four of the register-tiled GEMMs.
fn mac(acc: vec4<f32>, a: vec4<f32>, b0: vec4<f32>, b1: vec4<f32>, b2: vec4<f32>, b3: vec4<f32>) -> vec4<f32> {
    return fma(vec4<f32>(a.x), b0, fma(vec4<f32>(a.y), b1, fma(vec4<f32>(a.z), b2, fma(vec4<f32>(a.w), b3, acc))));
}
