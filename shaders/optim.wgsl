// AdamW (torch.optim.AdamW, amsgrad=False, maximize=False) as one elementwise pass over a
// parameter and its moments, writing both into one flat output whose parts are views:
//   adamw: (grad, state, scale, param) -> [param' (n) | padding | state' (2, n) at `at`]
// with state = [m; v] and g = grad * scale[0] (gradient clipping),
// and gradient clipping's sum of squares, one dispatch per four gradients:
//   grad_sq_sum:   (grad0, grad1, grad2, grad3, total) -> total + sum of their squares
// An optimizer step is not differentiated: there is no backward entry point.
struct OptimP {
    // adamw: (n, where state' starts in its output, -, -); grad_sq_sum: its gradients' lengths
    n: vec4<u32>,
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
@group(0) @binding(6) var<storage, read_write> b6: array<f32>;

// b1 = grad, b2 = state (m; v), b3 = scale (1 element), b4 = param, b5 = [param' | state'].
@compute @workgroup_size(64)
fn adamw(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let e = lin_id(gid, nwg, 64u);
    if (e >= p.n.x) { return; }
    let g = b1[e] * b3[0];
    let m = p.beta1 * b2[e] + (1.0 - p.beta1) * g;
    let v = p.beta2 * b2[p.n.x + e] + (1.0 - p.beta2) * g * g;
    b5[p.n.y + e] = m;
    b5[p.n.y + p.n.x + e] = v;
    // Decoupled weight decay first, as PyTorch: param *= 1 - lr * weight_decay.
    let x = b4[e] * (1.0 - p.lr_wd);
    b5[e] = x - p.step_size * m / (sqrt(v) / p.bc2_sqrt + p.eps);
}

// b1..b4 = four gradients (lengths p.n; 0 for an unused slot), b5 = the running total (1 element),
// b6 = b5 + the sum of their squares. One workgroup: lane l sums elements l, l + 64, ... of each
// gradient in turn, then a tree over the lanes; the order is fixed.
var<workgroup> sq_part: array<f32, 64>;

@compute @workgroup_size(64)
fn grad_sq_sum(@builtin(local_invocation_index) l: u32) {
    var acc = 0.0;
    for (var e = l; e < p.n.x; e += 64u) { acc = fma(b1[e], b1[e], acc); }
    for (var e = l; e < p.n.y; e += 64u) { acc = fma(b2[e], b2[e], acc); }
    for (var e = l; e < p.n.z; e += 64u) { acc = fma(b3[e], b3[e], acc); }
    for (var e = l; e < p.n.w; e += 64u) { acc = fma(b4[e], b4[e], acc); }
    sq_part[l] = acc;
    workgroupBarrier();
    for (var s = 32u; s > 0u; s = s / 2u) {
        if (l < s) { sq_part[l] += sq_part[l + s]; }
        workgroupBarrier();
    }
    if (l == 0u) { b6[0] = b5[0] + sq_part[0]; }
}
