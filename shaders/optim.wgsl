// AdamW (torch.optim.AdamW, amsgrad=False, maximize=False) as one elementwise pass over a
// parameter and its moments, writing both into one flat output whose parts are views:
//   adamw: (grad, state, scale, param) -> [param' (n) | padding | state' (2, n) at `at`]
// with state = [m; v] and g = grad * scale[0] (gradient clipping),
// and gradient clipping's sum of squares, one dispatch per parameter:
//   grad_sq_sum:   (grad, total)        -> total + sum(grad^2)
// An optimizer step is not differentiated: there is no backward entry point.
struct OptimP {
    n: u32, at: u32, pad1: u32, pad2: u32,  // at: where state' starts in adamw's output
    beta1: f32, beta2: f32, lr_wd: f32, eps: f32,
    // lr / (1 - beta1^t) and sqrt(1 - beta2^t): PyTorch's step_size and bias_correction2_sqrt
    step_size: f32, bc2_sqrt: f32, pad3: f32, pad4: f32,
}
@group(0) @binding(0) var<uniform> p: OptimP;
@group(0) @binding(1) var<storage, read_write> b1: array<f32>;
@group(0) @binding(2) var<storage, read_write> b2: array<f32>;
@group(0) @binding(3) var<storage, read_write> b3: array<f32>;
@group(0) @binding(4) var<storage, read_write> b4: array<f32>;
@group(0) @binding(5) var<storage, read_write> b5: array<f32>;

// b1 = grad, b2 = state (m; v), b3 = scale (1 element), b4 = param, b5 = [param' | state'].
@compute @workgroup_size(64)
fn adamw(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.n) { return; }
    let g = b1[e] * b3[0];
    let m = p.beta1 * b2[e] + (1.0 - p.beta1) * g;
    let v = p.beta2 * b2[p.n + e] + (1.0 - p.beta2) * g * g;
    b5[p.at + e] = m;
    b5[p.at + p.n + e] = v;
    // Decoupled weight decay first, as PyTorch: param *= 1 - lr * weight_decay.
    let x = b4[e] * (1.0 - p.lr_wd);
    b5[e] = x - p.step_size * m / (sqrt(v) / p.bc2_sqrt + p.eps);
}

// b1 = grad (n), b2 = the running total (1 element), b3 = b2 + sum of b1^2. One workgroup: lane l
// sums elements l, l + 64, ..., then a tree over the lanes; the order is fixed.
var<workgroup> sq_part: array<f32, 64>;

@compute @workgroup_size(64)
fn grad_sq_sum(@builtin(local_invocation_index) l: u32) {
    var acc = 0.0;
    for (var e = l; e < p.n; e += 64u) {
        let g = b1[e];
        acc = fma(g, g, acc);
    }
    sq_part[l] = acc;
    workgroupBarrier();
    for (var s = 32u; s > 0u; s = s / 2u) {
        if (l < s) { sq_part[l] += sq_part[l + s]; }
        workgroupBarrier();
    }
    if (l == 0u) { b3[0] = b2[0] + sq_part[0]; }
}
