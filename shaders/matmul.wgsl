// Batched matmul C = A @ B (+ bias along N) with PyTorch batch broadcasting.
// A (batch.., M, K), B (batch.., K, N), C (batch.., M, N), bias (N). Transposed operands for the
// backward are materialized by the layout kernels first, so one NN kernel serves every pass.
// All buffers are vec4 arrays; `forward_vec4` needs K % 4 == 0 and N % 4 == 0 and computes an
// 8 x 8 register block per invocation (lavapipe runs invocations as SIMD lanes, so a big block and
// vec4 loads cut the loads per FMA; shared-memory tiling was slower there). `forward` is the
// scalar fallback for any shape, 4 x 4 per invocation.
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
