// conv_gru's fused gate: h' = (1 - sigmoid(z)) h + sigmoid(z) tanh(q) over same-shaped h, z, q
// (the pre-activations; the z and q convolutions are ordinary convs). The backward writes the
// three gradients into one (3, n) buffer.
// The element count n is p.b (c = h = w = 1).
@group(0) @binding(0) var<uniform> p: StereoP;
@group(0) @binding(1) var<storage, read_write> h: array<f32>;
@group(0) @binding(2) var<storage, read_write> z: array<f32>;
@group(0) @binding(3) var<storage, read_write> q: array<f32>;
@group(0) @binding(4) var<storage, read_write> b4: array<f32>;
@group(0) @binding(5) var<storage, read_write> b5: array<f32>;

// b4 = h'
@compute @workgroup_size(64)
fn forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.b) { return; }
    let s = sigmoid_(z[e]);
    b4[e] = (1.0 - s) * h[e] + s * tanh_(q[e]);
}

// b4 = grad h', b5 = (grad h, grad z, grad q)
@compute @workgroup_size(64)
fn backward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.b) { return; }
    let g = b4[e];
    let s = sigmoid_(z[e]);
    let t = tanh_(q[e]);
    b5[e] = g * (1.0 - s);
    b5[p.b + e] = g * (t - h[e]) * s * (1.0 - s);
    b5[2u * p.b + e] = g * s * (1.0 - t * t);
}
