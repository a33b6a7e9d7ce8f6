// Batched matmul C = A @ B (+ bias along N) with PyTorch batch broadcasting.
// A (batch.., M, K), B (batch.., K, N), C (batch.., M, N), bias (N). Transposed operands for the
// backward are materialized by the layout kernels first, so one NN kernel serves every pass but
// one: backward_a (shaders/generated/matmul_backward_a.wgsl) reads B along N for a small
// broadcast A's gradient.
// All buffers are vec4 arrays. Four forward kernels, picked per device and shape in src/ops/matmul.rs:
// - forward_sg (CPU adapters with subgroups, K % 4 == 0, N % 4 == 0): shaders/generated/matmul_sg.wgsl.
// - forward_vec4 (K % 4 == 0, N % 4 == 0): an 8 x 8 register block per invocation, 8 x 8 groups.
// - forward_tiled (GPUs, any shape): 64 x 64 tiles through workgroup memory; see below.
// - forward: the scalar fallback for any shape, 4 x 4 per invocation.
override HAS_BIAS: u32 = 0u;

struct P {
    m: u32, n: u32, k: u32, rank_b: u32,
    bshape: array<vec4<u32>, 2>,   // output batch shape
    sa: array<vec4<u32>, 2>,       // A batch strides in elements (0 = broadcast)
    sb: array<vec4<u32>, 2>,       // B batch strides
}
@group(0) @binding(0) var<uniform> p: P;
@group(0) @binding(1) var<storage, read_write> a: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read_write> b: array<vec4<f32>>;
@group(0) @binding(3) var<storage, read_write> c: array<vec4<f32>>;
@group(0) @binding(4) var<storage, read_write> bias: array<vec4<f32>>;

fn lda(i: u32) -> f32 { return a[i >> 2u][i & 3u]; }
fn ldb(i: u32) -> f32 { return b[i >> 2u][i & 3u]; }
fn ldbias(i: u32) -> f32 { return bias[i >> 2u][i & 3u]; }

// Element offsets of batch z in A and B.
fn batch_offsets(z: u32) -> vec2<u32> {
    var rem = z;
    var oa = 0u;
    var ob = 0u;
    for (var k = i32(p.rank_b) - 1; k >= 0; k--) {
        let d = at8(p.bshape, u32(k));
        let cc = rem % d;
        rem = rem / d;
        oa += cc * at8(p.sa, u32(k));
        ob += cc * at8(p.sb, u32(k));
    }
    return vec2<u32>(oa, ob);
}

const BM: u32 = 8u;

@compute @workgroup_size(8, 8)
fn forward_vec4(@builtin(global_invocation_id) gid: vec3<u32>) {
    let n0 = gid.x * 8u;
    let m0 = gid.y * BM;
    if (n0 >= p.n || m0 >= p.m) { return; }
    let z = gid.z;
    let off = batch_offsets(z);
    let n4 = p.n / 4u;
    let k4 = p.k / 4u;
    let a0 = off.x / 4u;
    let b0 = off.y / 4u + n0 / 4u;
    let c1ok = n0 + 4u < p.n;
    let cb = select(0u, 1u, c1ok);
    var acc0: array<vec4<f32>, 8>;
    var acc1: array<vec4<f32>, 8>;
    var arow: array<u32, 8>;
    for (var r = 0u; r < BM; r++) {
        acc0[r] = vec4<f32>(0.0);
        acc1[r] = vec4<f32>(0.0);
        arow[r] = a0 + min(m0 + r, p.m - 1u) * k4;
    }
    for (var kk = 0u; kk < k4; kk++) {
        let bi = b0 + kk * 4u * n4;
        let bx0 = b[bi];
        let bx1 = b[bi + cb];
        let by0 = b[bi + n4];
        let by1 = b[bi + n4 + cb];
        let bz0 = b[bi + 2u * n4];
        let bz1 = b[bi + 2u * n4 + cb];
        let bw0 = b[bi + 3u * n4];
        let bw1 = b[bi + 3u * n4 + cb];
        for (var r = 0u; r < BM; r++) {
            let av = a[arow[r] + kk];
            acc0[r] = fma(vec4<f32>(av.x), bx0, fma(vec4<f32>(av.y), by0, fma(vec4<f32>(av.z), bz0, fma(vec4<f32>(av.w), bw0, acc0[r]))));
            acc1[r] = fma(vec4<f32>(av.x), bx1, fma(vec4<f32>(av.y), by1, fma(vec4<f32>(av.z), bz1, fma(vec4<f32>(av.w), bw1, acc1[r]))));
        }
    }
    var bias0 = vec4<f32>(0.0);
    var bias1 = vec4<f32>(0.0);
    if (HAS_BIAS == 1u) {
        bias0 = bias[n0 / 4u];
        if (c1ok) { bias1 = bias[n0 / 4u + 1u]; }
    }
    let cbase = (z * p.m * p.n) / 4u + n0 / 4u;
    for (var r = 0u; r < BM; r++) {
        let m = m0 + r;
        if (m < p.m) {
            c[cbase + m * n4] = acc0[r] + bias0;
            if (c1ok) { c[cbase + m * n4 + 1u] = acc1[r] + bias1; }
        }
    }
}

@compute @workgroup_size(8, 8)
fn forward(@builtin(global_invocation_id) gid: vec3<u32>) {
    let n0 = gid.x * 4u;
    let m0 = gid.y * 4u;
    if (n0 >= p.n || m0 >= p.m) { return; }
    let z = gid.z;
    let off = batch_offsets(z);
    var acc: array<vec4<f32>, 4>;
    for (var r = 0u; r < 4u; r++) { acc[r] = vec4<f32>(0.0); }
    var rows: array<u32, 4>;
    for (var r = 0u; r < 4u; r++) { rows[r] = off.x + min(m0 + r, p.m - 1u) * p.k; }
    var cols: vec4<u32>;
    for (var j = 0u; j < 4u; j++) { cols[j] = min(n0 + j, p.n - 1u); }
    for (var kk = 0u; kk < p.k; kk++) {
        let bi = off.y + kk * p.n;
        let bv = vec4<f32>(ldb(bi + cols.x), ldb(bi + cols.y), ldb(bi + cols.z), ldb(bi + cols.w));
        for (var r = 0u; r < 4u; r++) {
            acc[r] = fma(vec4<f32>(lda(rows[r] + kk)), bv, acc[r]);
        }
    }
    let cbase = z * p.m * p.n;
    for (var r = 0u; r < 4u; r++) {
        let m = m0 + r;
        if (m >= p.m) { continue; }
        for (var j = 0u; j < 4u; j++) {
            let n = n0 + j;
            if (n < p.n) {
                var v = acc[r][j];
                if (HAS_BIAS == 1u) { v += ldbias(n); }
                let ci = cbase + m * p.n + n;
                c[ci >> 2u][ci & 3u] = v;
            }
        }
    }
}

// forward_tiled (discrete and integrated GPUs; any shape): a 64 x 64 tile of C per workgroup of
// 16 x 16 invocations, each 4 x 4 of it. A and B pass through workgroup memory in 16-deep slices,
// so each element of A and B is read from global memory once per tile row / column instead of
// once per output: the access pattern GPUs need and lavapipe does not (it has no shared memory
// advantage, and runs forward_sg there). Out-of-range elements load as 0.
const TT: u32 = 64u;
const TK: u32 = 16u;
var<workgroup> ta: array<vec4<f32>, 256>; // [k][m / 4] of the A slice: TK x TT
var<workgroup> tb: array<vec4<f32>, 256>; // [k][n / 4] of the B slice: TK x TT

@compute @workgroup_size(16, 16)
fn forward_tiled(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let z = wid.z;
    let off = batch_offsets(z);
    let m0 = wid.y * TT;
    let n0 = wid.x * TT;
    let t = lid.y * 16u + lid.x;
    var acc: array<vec4<f32>, 4>;
    for (var r = 0u; r < 4u; r++) { acc[r] = vec4<f32>(0.0); }
    for (var k0 = 0u; k0 < p.k; k0 += TK) {
        // 256 invocations load one vec4 of each slice, neighbours reading neighbouring addresses:
        // A (row-major) along k, 4 rows each; B (row-major) along n, 4 columns each.
        let ak = t % 16u;
        let am = (t / 16u) * 4u;
        var av = vec4<f32>(0.0);
        for (var j = 0u; j < 4u; j++) {
            let gm = m0 + am + j;
            let gk = k0 + ak;
            if (gm < p.m && gk < p.k) { av[j] = lda(off.x + gm * p.k + gk); }
        }
        ta[ak * 16u + am / 4u] = av;
        let bn = (t % 16u) * 4u;
        let bk = t / 16u;
        var bv = vec4<f32>(0.0);
        for (var j = 0u; j < 4u; j++) {
            let gn = n0 + bn + j;
            let gk = k0 + bk;
            if (gn < p.n && gk < p.k) { bv[j] = ldb(off.y + gk * p.n + gn); }
        }
        tb[bk * 16u + bn / 4u] = bv;
        workgroupBarrier();
        for (var kk = 0u; kk < TK; kk++) {
            let a4 = ta[kk * 16u + lid.y];
            let b4 = tb[kk * 16u + lid.x];
            acc[0] = fma(vec4<f32>(a4.x), b4, acc[0]);
            acc[1] = fma(vec4<f32>(a4.y), b4, acc[1]);
            acc[2] = fma(vec4<f32>(a4.z), b4, acc[2]);
            acc[3] = fma(vec4<f32>(a4.w), b4, acc[3]);
        }
        workgroupBarrier();
    }
    let cbase = z * p.m * p.n;
    for (var r = 0u; r < 4u; r++) {
        let m = m0 + lid.y * 4u + r;
        if (m >= p.m) { continue; }
        for (var j = 0u; j < 4u; j++) {
            let n = n0 + lid.x * 4u + j;
            if (n < p.n) {
                var v = acc[r][j];
                if (HAS_BIAS == 1u) { v += ldbias(n); }
                let ci = cbase + m * p.n + n;
                c[ci >> 2u][ci & 3u] = v;
            }
        }
    }
}
