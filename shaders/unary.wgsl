// Elementwise unary ops. OP selects the function (see UnaryOp in src/ops/unary.rs);
// alpha and beta carry its scalar arguments (negative_slope, exponent, min, max, ...).
override OP: u32 = 0u;

struct P { n: u32, alpha: f32, beta: f32, pad: u32 }
@group(0) @binding(0) var<uniform> p: P;
@group(0) @binding(1) var<storage, read_write> b1: array<f32>;
@group(0) @binding(2) var<storage, read_write> b2: array<f32>;
@group(0) @binding(3) var<storage, read_write> b3: array<f32>;

const SQRT_2_OVER_PI: f32 = 0.7978845608028654;
const INV_SQRT_2: f32 = 0.7071067811865476;
const INV_SQRT_2PI: f32 = 0.3989422804014327;

// erf via Numerical Recipes' erfc (fractional error < 1.2e-7): WGSL has no erf.
fn erf_(x: f32) -> f32 {
    let z = abs(x);
    let t = 1.0 / (1.0 + 0.5 * z);
    let r = t * exp(-z * z - 1.26551223 + t * (1.00002368 + t * (0.37409196 + t * (0.09678418 +
        t * (-0.18628806 + t * (0.27886807 + t * (-1.13520398 + t * (1.48851587 +
        t * (-0.82215223 + t * 0.17087277)))))))));
    return select(r - 1.0, 1.0 - r, x >= 0.0);
}

fn f(x: f32) -> f32 {
    switch OP {
        case 0u: { return -x; }
        case 1u, 2u, 3u, 6u: { return activation(OP, x, p.alpha); }
        case 4u: { return 0.5 * x * (1.0 + erf_(x * INV_SQRT_2)); }
        case 5u: { return 0.5 * x * (1.0 + tanh_(SQRT_2_OVER_PI * (x + 0.044715 * x * x * x))); }
        case 7u: { return sigmoid_(x); }
        case 8u: { return tanh_(x); }
        case 9u: { return exp(x); }
        case 10u: { return log(x); }
        case 11u: { return sqrt(x); }
        case 12u: { return powf_(x, p.alpha); }
        case 13u: { return min(max(x, p.alpha), p.beta); }
        case 14u: { return abs(x); }
        case 15u: { return p.alpha * x + p.beta; }
        case 16u: { return round(x); }
        default: { return x; }
    }
}

// d f / d x, matching PyTorch's choices at the kinks.
fn df(x: f32) -> f32 {
    switch OP {
        case 0u: { return -1.0; }
        case 1u: { return select(0.0, 1.0, x > 0.0); }
        case 2u: { return select(0.0, 1.0, x > 0.0 && x < 6.0); }
        case 3u: { return select(p.alpha, 1.0, x > 0.0); }
        case 4u: { return 0.5 * (1.0 + erf_(x * INV_SQRT_2)) + x * INV_SQRT_2PI * exp(-0.5 * x * x); }
        case 5u: {
            let u = SQRT_2_OVER_PI * (x + 0.044715 * x * x * x);
            let t = tanh_(u);
            return 0.5 * (1.0 + t) + 0.5 * x * (1.0 - t * t) * SQRT_2_OVER_PI * (1.0 + 3.0 * 0.044715 * x * x);
        }
        case 6u: { let s = sigmoid_(x); return s * (1.0 + x * (1.0 - s)); }
        case 7u: { let s = sigmoid_(x); return s * (1.0 - s); }
        case 8u: { let t = tanh_(x); return 1.0 - t * t; }
        case 9u: { return exp(x); }
        case 10u: { return 1.0 / x; }
        case 11u: { return 0.5 / sqrt(x); }
        case 12u: { return select(p.alpha * powf_(x, p.alpha - 1.0), 0.0, p.alpha == 0.0); }
        case 13u: { return select(0.0, 1.0, x >= p.alpha && x <= p.beta); }
        case 14u: { return sign(x); }
        case 15u: { return p.alpha; }
        case 16u: { return 0.0; }
        default: { return 1.0; }
    }
}

// b1 = input, b2 = output
@compute @workgroup_size(256)
fn forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let i = lin_id(gid, nwg, 256u);
    if (i >= p.n) { return; }
    b2[i] = f(b1[i]);
}

// b1 = input, b2 = grad of output, b3 = grad of input
@compute @workgroup_size(256)
fn backward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let i = lin_id(gid, nwg, 256u);
    if (i >= p.n) { return; }
    b3[i] = b2[i] * df(b1[i]);
}

// The same as vec4s (n a multiple of 4, views 16-byte aligned): a SIMD CPU moves 16 bytes per
// lane per access instead of 4, 1.5-2.5x faster on lavapipe. The same bindings, typed vec4.
@group(0) @binding(1) var<storage, read_write> v1: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read_write> v2: array<vec4<f32>>;
@group(0) @binding(3) var<storage, read_write> v3: array<vec4<f32>>;

fn f4(x: vec4<f32>) -> vec4<f32> {
    return vec4<f32>(f(x.x), f(x.y), f(x.z), f(x.w));
}

fn df4(x: vec4<f32>) -> vec4<f32> {
    return vec4<f32>(df(x.x), df(x.y), df(x.z), df(x.w));
}

@compute @workgroup_size(256)
fn forward_vec4(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let i = lin_id(gid, nwg, 256u);
    if (i >= p.n / 4u) { return; }
    v2[i] = f4(v1[i]);
}

@compute @workgroup_size(256)
fn backward_vec4(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let i = lin_id(gid, nwg, 256u);
    if (i >= p.n / 4u) { return; }
    v3[i] = v2[i] * df4(v1[i]);
}
