// Data movement: strided gather (permute, transpose, expand, slice), the slice backward, copy into
// a region (concat), and 1-D padding along one dim (constant, replicate, reflect) with its backward.

struct P {
    n: u32, rank: u32, base: u32, mode: u32,
    // gather: output shape / input strides. slice backward: input shape / start / step / sliced shape.
    s0: array<vec4<u32>, 2>,
    s1: array<vec4<u32>, 2>,
    s2: array<vec4<u32>, 2>,
    s3: array<vec4<u32>, 2>,
    // copy_into and pad: the tensors viewed as (outer, len, inner)
    outer: u32, len_in: u32, len_out: u32, inner: u32,
    offset: i32, pad_lo: i32, pad_hi: i32, value: f32,
}
@group(0) @binding(0) var<uniform> p: P;
@group(0) @binding(1) var<storage, read_write> b1: array<f32>;
@group(0) @binding(2) var<storage, read_write> b2: array<f32>;

// The gathers' rank is an override (not p.rank) so that their loops have a constant trip count
// and unroll, which turns the dynamic indexing of s0 / s1 into constants (6x faster on lavapipe).
override RANK: u32 = 4u;

// b1 = input, b2 = output: out[i] = in[base + sum_k coord_k(i; s0) * s1[k]]
@compute @workgroup_size(256)
fn gather(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let i = lin_id(gid, nwg, 256u);
    if (i >= p.n) { return; }
    var rem = i;
    var off = p.base;
    for (var k = i32(RANK) - 1; k >= 0; k--) {
        let d = at8(p.s0, u32(k));
        off += (rem % d) * at8(p.s1, u32(k));
        rem = rem / d;
    }
    b2[i] = b1[off];
}

// gather over at most 3 (coalesced) dims, coordinates straight from the grid: no integer division,
// which CPU SIMD lanes do one lane at a time. s0 = (d0, d1, d2) with d2 innermost, s1 = strides;
// the output starts at element p.offset (one dispatch per leading index of a longer gather).
@compute @workgroup_size(64)
fn gather3(@builtin(global_invocation_id) gid: vec3<u32>) {
    let d = vec3<u32>(at8(p.s0, 0u), at8(p.s0, 1u), at8(p.s0, 2u));
    if (gid.x >= d.z || gid.y >= d.y || gid.z >= d.x) { return; }
    let src = p.base + gid.z * at8(p.s1, 0u) + gid.y * at8(p.s1, 1u) + gid.x * at8(p.s1, 2u);
    b2[u32(p.offset) + (gid.z * d.y + gid.y) * d.z + gid.x] = b1[src];
}

// gather over 4 to 8 (coalesced) dims: x runs along the innermost dim (with FOLD, along the last
// two, split by one division), y along the next, z over the leading dims flattened. Those are split
// from workgroup_id.z, which is uniform, so their divisions happen once per workgroup, not per lane.
override FOLD: u32 = 0u;
@compute @workgroup_size(64)
fn gather_nd(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let r = RANK;
    let inner = 1u + FOLD; // dims covered by x
    let dx = at8(p.s0, r - 1u);
    var ix = gid.x;
    var off = p.base;
    var extent = dx;
    if (FOLD == 1u) {
        let dy = at8(p.s0, r - 2u);
        extent = dx * dy;
        if (ix >= extent) { return; }
        off += (ix / dx) * at8(p.s1, r - 2u) + (ix % dx) * at8(p.s1, r - 1u);
    } else {
        if (ix >= dx) { return; }
        off += ix * at8(p.s1, r - 1u);
    }
    let ky = r - 1u - inner; // the dim on the grid's y
    let dyy = at8(p.s0, ky);
    off += wid.y * at8(p.s1, ky);
    var rem = wid.z;
    for (var k = i32(ky) - 1; k >= 0; k--) {
        let d = at8(p.s0, u32(k));
        off += (rem % d) * at8(p.s1, u32(k));
        rem = rem / d;
    }
    b2[(wid.z * dyy + wid.y) * extent + ix] = b1[off];
}

// The output's (d0, d1, d2) of gather_t and gather_t4, and whether invocation gid's block (d0
// index gid.z, d1 and d2 from 4 gid.x and 4 gid.y) is inside it.
fn t_dims() -> vec3<u32> {
    return vec3<u32>(at8(p.s0, 0u), at8(p.s0, 1u), at8(p.s0, 2u));
}

fn t_inside(gid: vec3<u32>, d: vec3<u32>) -> bool {
    return gid.x * 4u < d.y && gid.y * 4u < d.z && gid.z < d.x;
}

// A batched 2-D transpose-like gather: output (d0, d1, d2) where the source is contiguous along d1
// (s1[1] == 1) but strided along d2. Each invocation moves a 4 x 4 block so that both the reads
// (along d1, across lanes) and the writes (4 consecutive floats) stay in cache lines.
@compute @workgroup_size(64)
fn gather_t(@builtin(global_invocation_id) gid: vec3<u32>) {
    let d = t_dims();
    if (!t_inside(gid, d)) { return; }
    let i1 = gid.x * 4u;
    let i2 = gid.y * 4u;
    let t0 = at8(p.s1, 0u);
    let t2 = at8(p.s1, 2u);
    for (var a = 0u; a < 4u; a++) {
        if (i1 + a >= d.y) { break; }
        let o = u32(p.offset) + (gid.z * d.y + i1 + a) * d.z;
        for (var b = 0u; b < 4u; b++) {
            if (i2 + b >= d.z) { break; }
            b2[o + i2 + b] = b1[p.base + gid.z * t0 + (i1 + a) + (i2 + b) * t2];
        }
    }
}

// gather_t where d1, d2, the strides t0 (unless d0 is 1) and t2, base and offset are all multiples
// of 4 and both views start on 16 bytes: the block is 4 vec4 reads (4 rows of d2's 4 positions, along d1)
// and 4 vec4 writes, transposed in registers: a quarter of the scalar kernel's per-lane address
// work and accesses.
@group(0) @binding(1) var<storage, read_write> v1: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read_write> v2: array<vec4<f32>>;

@compute @workgroup_size(64)
fn gather_t4(@builtin(global_invocation_id) gid: vec3<u32>) {
    let d = t_dims();
    if (!t_inside(gid, d)) { return; }
    let i1 = gid.x * 4u;
    let i2 = gid.y * 4u;
    let t2 = at8(p.s1, 2u);
    let src = (p.base + gid.z * at8(p.s1, 0u) + i1 + i2 * t2) / 4u;
    let r0 = v1[src];
    let r1 = v1[src + t2 / 4u];
    let r2 = v1[src + 2u * (t2 / 4u)];
    let r3 = v1[src + 3u * (t2 / 4u)];
    let o = (u32(p.offset) + (gid.z * d.y + i1) * d.z + i2) / 4u;
    let row = d.z / 4u;
    v2[o] = vec4<f32>(r0.x, r1.x, r2.x, r3.x);
    v2[o + row] = vec4<f32>(r0.y, r1.y, r2.y, r3.y);
    v2[o + 2u * row] = vec4<f32>(r0.z, r1.z, r2.z, r3.z);
    v2[o + 3u * row] = vec4<f32>(r0.w, r1.w, r2.w, r3.w);
}

// Backward of slice: b1 = grad of the slice, b2 = grad of the input (shape s0). Element j of the
// input takes the slice's gradient if it was selected (start s1, step s2, sliced shape s3), else 0.
@compute @workgroup_size(256)
fn slice_backward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let j = lin_id(gid, nwg, 256u);
    if (j >= p.n) { return; }
    var rem = j;
    var off = 0u;
    var stride = 1u;
    var hit = true;
    for (var k = i32(RANK) - 1; k >= 0; k--) {
        let d = at8(p.s0, u32(k));
        let c = rem % d;
        rem = rem / d;
        let st = at8(p.s1, u32(k));
        let step = at8(p.s2, u32(k));
        let len = at8(p.s3, u32(k));
        if (c < st || (c - st) % step != 0u || (c - st) / step >= len) {
            hit = false;
        } else {
            off += ((c - st) / step) * stride;
        }
        stride *= len;
    }
    b2[j] = select(0.0, b1[off], hit);
}

// b1 = a part (outer, len_in, inner), b2 = the whole (outer, len_out, inner): copy at `offset`.
// The (outer, len, inner) kernels take their coordinates from the grid when it fits, since SIMD
// CPU lanes divide one lane at a time: GRID3 = 1: x = inner, y = len, z = outer; GRID3 = 2 (inner
// == 1, e.g. padding the last dim): x = len, outer folded over y and z.
override GRID3: u32 = 0u;

fn coords(gid: vec3<u32>, nwg: vec3<u32>, len: u32) -> vec4<u32> {
    // (outer, l, inner, valid)
    if (GRID3 == 1u) {
        return vec4<u32>(gid.z, gid.y, gid.x, select(0u, 1u, gid.x < p.inner));
    }
    if (GRID3 == 2u) {
        let o = gid.y + gid.z * nwg.y;
        return vec4<u32>(o, gid.x, 0u, select(0u, 1u, gid.x < len && o < p.outer));
    }
    let i = lin_id(gid, nwg, 64u);
    return vec4<u32>(i / (p.inner * len), (i / p.inner) % len, i % p.inner, select(0u, 1u, i < p.n));
}

@compute @workgroup_size(64)
fn copy_into(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let c = coords(gid, nwg, p.len_in);
    if (c.w == 0u) { return; }
    b2[(c.x * p.len_out + c.y + u32(p.offset)) * p.inner + c.z] = b1[(c.x * p.len_in + c.y) * p.inner + c.z];
}

// Source index along the padded dim for output position `o`, or -1 for the constant value.
// mode 0 constant, 1 replicate, 2 reflect (PyTorch's, without repeating the edge).
fn pad_src(o: i32) -> i32 {
    let x = o - p.pad_lo;
    let n = i32(p.len_in);
    if (p.mode == 0u) {
        return select(-1, x, x >= 0 && x < n);
    }
    if (p.mode == 1u) {
        return clamp(x, 0, n - 1);
    }
    var r = x;
    if (r < 0) { r = -r; }
    if (r >= n) { r = 2 * (n - 1) - r; }
    return r;
}

// b1 = input (outer, len_in, inner), b2 = output (outer, len_out, inner)
@compute @workgroup_size(64)
fn pad_forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let c = coords(gid, nwg, p.len_out);
    if (c.w == 0u) { return; }
    let s = pad_src(i32(c.y));
    let v = select(p.value, b1[(c.x * p.len_in + u32(max(s, 0))) * p.inner + c.z], s >= 0);
    b2[(c.x * p.len_out + c.y) * p.inner + c.z] = v;
}

// b1 = grad of output (outer, len_out, inner), b2 = grad of input (outer, len_in, inner).
// Each input element gathers every output position that was copied from it, in a fixed order.
@compute @workgroup_size(64)
fn pad_backward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let c = coords(gid, nwg, p.len_in);
    if (c.w == 0u) { return; }
    let inn = c.z;
    let x = i32(c.y);
    let row = c.x * p.len_out;
    let i = (c.x * p.len_in + c.y) * p.inner + c.z;
    var acc = 0.0;
    let direct = x + p.pad_lo;
    if (direct >= 0 && direct < i32(p.len_out)) {
        acc += b1[(row + u32(direct)) * p.inner + inn];
    }
    if (p.mode != 0u) {
        // Only the padded borders can map to x besides the direct position.
        for (var q = 0; q < min(p.pad_lo, i32(p.len_out)); q++) {
            if (pad_src(q) == x) { acc += b1[(row + u32(q)) * p.inner + inn]; }
        }
        for (var q = max(p.pad_lo + i32(p.len_in), 0); q < i32(p.len_out); q++) {
            if (pad_src(q) == x) { acc += b1[(row + u32(q)) * p.inner + inn]; }
        }
    }
    b2[i] = acc;
}
