// dtype conversion for f16 storage: two halves packed per u32 (pack2x16float / unpack2x16float are
// core WGSL, so no device feature is needed). Each is the other's backward.
// forward_f16: b1 = f32 input (as bits), b2 = packed f16 output; one invocation per pair.
// forward_f32: b1 = packed f16 input, b2 = f32 output (as bits); one invocation per element.

struct P { n: u32, pad0: u32, pad1: u32, pad2: u32 }
@group(0) @binding(0) var<uniform> p: P;
@group(0) @binding(1) var<storage, read_write> b1: array<u32>;
@group(0) @binding(2) var<storage, read_write> b2: array<u32>;

@compute @workgroup_size(256)
fn forward_f16(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let i = lin_id(gid, nwg, 256u);
    if (2u * i >= p.n) { return; }
    let x0 = bitcast<f32>(b1[2u * i]);
    var x1 = 0.0;
    if (2u * i + 1u < p.n) { x1 = bitcast<f32>(b1[2u * i + 1u]); }
    b2[i] = pack2x16float(vec2<f32>(x0, x1));
}

@compute @workgroup_size(256)
fn forward_f32(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let i = lin_id(gid, nwg, 256u);
    if (i >= p.n) { return; }
    b2[i] = bitcast<u32>(unpack2x16float(b1[i / 2u])[i % 2u]);
}
