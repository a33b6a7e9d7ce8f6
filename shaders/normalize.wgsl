// torch.nn.functional.normalize with p = 2 along one dim, the input viewed as (outer, D, inner):
// y = x / max(||x||, eps), the norm over D. One invocation per (outer, inner) column (forward,
// backward), or per 4 neighbouring columns where inner % 4 == 0 (forward4: vec4 loads, a quarter
// of them; lavapipe's cost follows the loads).

struct P { n: u32, d: u32, inner: u32, eps: f32 }
@group(0) @binding(0) var<uniform> p: P;
@group(0) @binding(1) var<storage, read_write> b1: array<f32>;
@group(0) @binding(2) var<storage, read_write> b2: array<f32>;
@group(0) @binding(3) var<storage, read_write> b3: array<f32>;
@group(0) @binding(4) var<storage, read_write> x4: array<vec4<f32>>;
@group(0) @binding(5) var<storage, read_write> y4: array<vec4<f32>>;

fn column_base(id: u32, inner: u32) -> u32 {
    return (id / inner) * p.d * inner + id % inner;
}

// b1 = x, b2 = y. Grid: outer * inner invocations.
@compute @workgroup_size(64)
fn forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let id = lin_id(gid, nwg, 64u);
    if (id >= p.n) { return; }
    let base = column_base(id, p.inner);
    var s = 0.0;
    for (var k = 0u; k < p.d; k++) { let v = b1[base + k * p.inner]; s = fma(v, v, s); }
    let inv = 1.0 / max(sqrt(s), p.eps);
    for (var k = 0u; k < p.d; k++) { let i = base + k * p.inner; b2[i] = b1[i] * inv; }
}

// x4 = x, y4 = y as vec4s (inner % 4 == 0). Grid: outer * inner / 4 invocations.
@compute @workgroup_size(64)
fn forward4(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let id = lin_id(gid, nwg, 64u);
    let inner4 = p.inner / 4u;
    if (id >= p.n / 4u) { return; }
    let base = column_base(id, inner4);
    var s = vec4<f32>(0.0);
    for (var k = 0u; k < p.d; k++) { let v = x4[base + k * inner4]; s = fma(v, v, s); }
    let inv = vec4<f32>(1.0) / max(sqrt(s), vec4<f32>(p.eps));
    for (var k = 0u; k < p.d; k++) { let i = base + k * inner4; y4[i] = x4[i] * inv; }
}

// b1 = x, b2 = grad y, b3 = grad x. Where ||x|| > eps, y = x / ||x|| and
// gx = gy / ||x|| - x (x . gy) / ||x||^3; else the divisor is the constant eps: gx = gy / eps.
@compute @workgroup_size(64)
fn backward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let id = lin_id(gid, nwg, 64u);
    if (id >= p.n) { return; }
    let base = column_base(id, p.inner);
    var s = 0.0;
    var t = 0.0;
    for (var k = 0u; k < p.d; k++) {
        let i = base + k * p.inner;
        s = fma(b1[i], b1[i], s);
        t = fma(b1[i], b2[i], t);
    }
    let norm = sqrt(s);
    let inv = 1.0 / max(norm, p.eps);
    let c = select(0.0, t * inv * inv * inv, norm > p.eps);
    for (var k = 0u; k < p.d; k++) { let i = base + k * p.inner; b3[i] = b2[i] * inv - b1[i] * c; }
}
