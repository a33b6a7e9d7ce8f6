// Elementwise binary ops with PyTorch broadcasting. OP: 0 add, 1 sub, 2 mul, 3 div, 4 pow,
// 5 maximum, 6 minimum, 7 eq (no gradient). add and sub scale `other` by alpha, as torch.add does.
// SAME = 1 when both inputs have the output's shape (no index arithmetic).
override OP: u32 = 0u;
override SAME: u32 = 0u;

struct P {
    n: u32, rank: u32, which: u32, alpha: f32,
    shape: array<vec4<u32>, 2>,   // output shape
    sa: array<vec4<u32>, 2>,      // element strides of input (0 on broadcast dims)
    sb: array<vec4<u32>, 2>,      // element strides of other
    tshape: array<vec4<u32>, 2>,  // backward: shape of the input whose gradient is computed (rank-aligned)
}
@group(0) @binding(0) var<uniform> p: P;
@group(0) @binding(1) var<storage, read_write> b1: array<f32>;
@group(0) @binding(2) var<storage, read_write> b2: array<f32>;
@group(0) @binding(3) var<storage, read_write> b3: array<f32>;
@group(0) @binding(4) var<storage, read_write> b4: array<f32>;

fn f(a: f32, b: f32) -> f32 {
    switch OP {
        case 0u: { return a + p.alpha * b; }
        case 1u: { return a - p.alpha * b; }
        case 2u: { return a * b; }
        case 3u: { return a / b; }
        case 4u: { return powf_(a, b); }
        case 5u: { return max(a, b); }
        case 6u: { return min(a, b); }
        case 7u: { return select(0.0, 1.0, a == b); }
        default: { return a; }
    }
}

// d f / d a (which = 0) or d f / d b (which = 1); ties of maximum/minimum split the gradient, as in PyTorch.
fn df(a: f32, b: f32, which: u32) -> f32 {
    let w = which == 0u;
    switch OP {
        case 0u: { return select(p.alpha, 1.0, w); }
        case 1u: { return select(-p.alpha, 1.0, w); }
        case 2u: { return select(a, b, w); }
        case 3u: { return select(-a / (b * b), 1.0 / b, w); }
        case 4u: {
            if (w) { return select(b * powf_(a, b - 1.0), 0.0, b == 0.0); }
            if (a == 0.0 && b >= 0.0) { return 0.0; }
            return powf_(a, b) * log(a);
        }
        case 5u: {
            let s = select(select(0.0, 1.0, b > a), select(0.0, 1.0, a > b), w);
            return select(s, 0.5, a == b);
        }
        case 6u: {
            let s = select(select(0.0, 1.0, b < a), select(0.0, 1.0, a < b), w);
            return select(s, 0.5, a == b);
        }
        default: { return 0.0; }
    }
}

// b1 = input, b2 = other, b3 = output
@compute @workgroup_size(256)
fn forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let i = lin_id(gid, nwg, 256u);
    if (i >= p.n) { return; }
    if (SAME == 1u) {
        b3[i] = f(b1[i], b2[i]);
        return;
    }
    var rem = i;
    var oa = 0u;
    var ob = 0u;
    for (var k = i32(p.rank) - 1; k >= 0; k--) {
        let d = at8(p.shape, u32(k));
        let c = rem % d;
        rem = rem / d;
        oa += c * at8(p.sa, u32(k));
        ob += c * at8(p.sb, u32(k));
    }
    b3[i] = f(b1[oa], b2[ob]);
}

// The same over at most 3 coalesced dims, coordinates from the grid (shape = (d0, d1, d2), d2
// innermost): no per-element loop over dims, which CPU SIMD lanes run slowly.
@compute @workgroup_size(64)
fn forward3(@builtin(global_invocation_id) gid: vec3<u32>) {
    let d = vec3<u32>(at8(p.shape, 0u), at8(p.shape, 1u), at8(p.shape, 2u));
    if (gid.x >= d.z || gid.y >= d.y || gid.z >= d.x) { return; }
    let oa = gid.z * at8(p.sa, 0u) + gid.y * at8(p.sa, 1u) + gid.x * at8(p.sa, 2u);
    let ob = gid.z * at8(p.sb, 0u) + gid.y * at8(p.sb, 1u) + gid.x * at8(p.sb, 2u);
    b3[(gid.z * d.y + gid.y) * d.z + gid.x] = f(b1[oa], b2[ob]);
}

// b1 = input, b2 = other, b3 = grad of output, b4 = grad of the input selected by `which`, in its own
// (rank-aligned) shape `tshape`. Each invocation sums over the dims that input was broadcast along,
// in a fixed order: deterministic, no atomics. p.n = number of elements of that input.
@compute @workgroup_size(256)
fn backward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let j = lin_id(gid, nwg, 256u);
    if (j >= p.n) { return; }
    if (SAME == 1u) {
        b4[j] = b3[j] * df(b1[j], b2[j], p.which);
        return;
    }
    // Coordinates of j in tshape, and the number of output elements that reduce onto it.
    var tc: array<u32, 8>;
    var rem = j;
    var count = 1u;
    for (var k = i32(p.rank) - 1; k >= 0; k--) {
        let t = at8(p.tshape, u32(k));
        tc[k] = rem % t;
        rem = rem / t;
        let d = at8(p.shape, u32(k));
        if (t == 1u && d > 1u) { count *= d; }
    }
    var acc = 0.0;
    for (var r = 0u; r < count; r++) {
        var rr = r;
        var oi = 0u;
        var ostride = 1u;
        var oa = 0u;
        var ob = 0u;
        for (var k = i32(p.rank) - 1; k >= 0; k--) {
            let d = at8(p.shape, u32(k));
            var c = tc[k];
            if (at8(p.tshape, u32(k)) == 1u && d > 1u) {
                c = rr % d;
                rr = rr / d;
            }
            oi += c * ostride;
            ostride *= d;
            oa += c * at8(p.sa, u32(k));
            ob += c * at8(p.sb, u32(k));
        }
        acc += b3[oi] * df(b1[oa], b2[ob], p.which);
    }
    b4[j] = acc;
}

// b3 = grad of output, b4 = grad * d f / d (input `which`) over the output's shape, on forward3's
// grid; the caller sums it onto the input's shape (deterministic reduce kernels).
@compute @workgroup_size(64)
fn backward3(@builtin(global_invocation_id) gid: vec3<u32>) {
    let d = vec3<u32>(at8(p.shape, 0u), at8(p.shape, 1u), at8(p.shape, 2u));
    if (gid.x >= d.z || gid.y >= d.y || gid.z >= d.x) { return; }
    let oa = gid.z * at8(p.sa, 0u) + gid.y * at8(p.sa, 1u) + gid.x * at8(p.sa, 2u);
    let ob = gid.z * at8(p.sb, 0u) + gid.y * at8(p.sb, 1u) + gid.x * at8(p.sb, 2u);
    let o = (gid.z * d.y + gid.y) * d.z + gid.x;
    b4[o] = b3[o] * df(b1[oa], b2[ob], p.which);
}

// Same shapes as vec4s (n a multiple of 4, views 16-byte aligned; see unary.wgsl): the same
// bindings, typed vec4.
@group(0) @binding(1) var<storage, read_write> v1: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read_write> v2: array<vec4<f32>>;
@group(0) @binding(3) var<storage, read_write> v3: array<vec4<f32>>;
@group(0) @binding(4) var<storage, read_write> v4: array<vec4<f32>>;

@compute @workgroup_size(256)
fn forward_vec4(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let i = lin_id(gid, nwg, 256u);
    if (i >= p.n / 4u) { return; }
    let a = v1[i];
    let b = v2[i];
    v3[i] = vec4<f32>(f(a.x, b.x), f(a.y, b.y), f(a.z, b.z), f(a.w, b.w));
}

@compute @workgroup_size(256)
fn backward_vec4(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let i = lin_id(gid, nwg, 256u);
    if (i >= p.n / 4u) { return; }
    let a = v1[i];
    let b = v2[i];
    let w = p.which;
    v4[i] = v3[i] * vec4<f32>(df(a.x, b.x, w), df(a.y, b.y, w), df(a.z, b.z, w), df(a.w, b.w, w));
}
