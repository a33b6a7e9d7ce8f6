// softmax / log_softmax along one dim, the input viewed as (outer, D, inner). LOG = 1 for log_softmax.
// One invocation per (outer, inner) row: max, sum of exp, write; the backward reuses the output.
override LOG: u32 = 0u;

struct P { n: u32, d: u32, inner: u32, pad: u32 }
@group(0) @binding(0) var<uniform> p: P;
@group(0) @binding(1) var<storage, read_write> b1: array<f32>;
@group(0) @binding(2) var<storage, read_write> b2: array<f32>;
@group(0) @binding(3) var<storage, read_write> b3: array<f32>;

fn row_base(id: u32) -> u32 {
    return (id / p.inner) * p.d * p.inner + id % p.inner;
}

// b1 = input, b2 = output
@compute @workgroup_size(64)
fn forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let id = lin_id(gid, nwg, 64u);
    if (id >= p.n) { return; }
    let base = row_base(id);
    var m = -3.4028235e38;
    for (var k = 0u; k < p.d; k++) { m = max(m, b1[base + k * p.inner]); }
    var s = 0.0;
    for (var k = 0u; k < p.d; k++) { s += exp(b1[base + k * p.inner] - m); }
    if (LOG == 1u) {
        let ls = log(s);
        for (var k = 0u; k < p.d; k++) { let i = base + k * p.inner; b2[i] = b1[i] - m - ls; }
    } else {
        let inv = 1.0 / s;
        for (var k = 0u; k < p.d; k++) { let i = base + k * p.inner; b2[i] = exp(b1[i] - m) * inv; }
    }
}

// `forward` over 4 neighbouring rows where inner % 4 == 0: x (binding 4) and y (binding 5) as
// vec4s, a quarter of the loads. Grid: outer * inner / 4 invocations.
@group(0) @binding(4) var<storage, read_write> x4: array<vec4<f32>>;
@group(0) @binding(5) var<storage, read_write> y4: array<vec4<f32>>;

@compute @workgroup_size(64)
fn forward4(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let id = lin_id(gid, nwg, 64u);
    if (id >= p.n / 4u) { return; }
    let inner4 = p.inner / 4u;
    let base = (id / inner4) * p.d * inner4 + id % inner4;
    var m = vec4<f32>(-3.4028235e38);
    for (var k = 0u; k < p.d; k++) { m = max(m, x4[base + k * inner4]); }
    var s = vec4<f32>(0.0);
    for (var k = 0u; k < p.d; k++) { s += exp(x4[base + k * inner4] - m); }
    if (LOG == 1u) {
        let ls = log(s);
        for (var k = 0u; k < p.d; k++) { let i = base + k * inner4; y4[i] = x4[i] - m - ls; }
    } else {
        let inv = vec4<f32>(1.0) / s;
        for (var k = 0u; k < p.d; k++) { let i = base + k * inner4; y4[i] = exp(x4[i] - m) * inv; }
    }
}

// b1 = output y, b2 = grad of output, b3 = grad of input.
// softmax: gx = y * (gy - sum(gy * y)); log_softmax: gx = gy - exp(y) * sum(gy).
@compute @workgroup_size(64)
fn backward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let id = lin_id(gid, nwg, 64u);
    if (id >= p.n) { return; }
    let base = row_base(id);
    var s = 0.0;
    for (var k = 0u; k < p.d; k++) {
        let i = base + k * p.inner;
        s += select(b2[i] * b1[i], b2[i], LOG == 1u);
    }
    for (var k = 0u; k < p.d; k++) {
        let i = base + k * p.inner;
        if (LOG == 1u) { b3[i] = b2[i] - exp(b1[i]) * s; } else { b3[i] = b1[i] * (b2[i] - s); }
    }
}
