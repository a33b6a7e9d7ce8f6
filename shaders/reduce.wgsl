// Reductions over a set of dims: OP 0 = sum (times `scale`, so mean is sum with scale 1/R), 1 = max.
// The input is viewed as kept dims x reduced dims (Rust coalesces contiguous dims first). Each
// invocation reduces one chunk of one output element sequentially: deterministic. Long reductions
// with few outputs use nchunks > 1 and a second pass over the partial results.
override OP: u32 = 0u;

struct P {
    n: u32, rank_k: u32, rank_r: u32, count: u32,
    chunk: u32, nchunks: u32, scale: f32, pad: u32,
    kshape: array<vec4<u32>, 2>,
    kstride: array<vec4<u32>, 2>,
    rshape: array<vec4<u32>, 2>,
    rstride: array<vec4<u32>, 2>,
}
@group(0) @binding(0) var<uniform> p: P;
@group(0) @binding(1) var<storage, read_write> b1: array<f32>;
@group(0) @binding(2) var<storage, read_write> b2: array<f32>;

// Invocation id's chunk: its output's first input element and the reduced range r0 .. r1.
struct Chunk { base: u32, r0: u32, r1: u32 }

fn chunk_of(id: u32) -> Chunk {
    let r0 = (id % p.nchunks) * p.chunk;
    return Chunk(kept_base(id / p.nchunks), r0, min(p.count, r0 + p.chunk));
}

// The first input element of output o.
fn kept_base(o: u32) -> u32 {
    var rem = o;
    var base = 0u;
    for (var k = i32(p.rank_k) - 1; k >= 0; k--) {
        let d = at8(p.kshape, u32(k));
        base += (rem % d) * at8(p.kstride, u32(k));
        rem = rem / d;
    }
    return base;
}

// b1 = input, b2 = output (n = outputs x nchunks)
@compute @workgroup_size(64)
fn forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let id = lin_id(gid, nwg, 64u);
    if (id >= p.n) { return; }
    let ch = chunk_of(id);
    var acc = select(0.0, -3.4028235e38, OP == 1u);
    if (p.rank_r == 1u) {
        let s = at8(p.rstride, 0u);
        for (var r = ch.r0; r < ch.r1; r++) {
            let v = b1[ch.base + r * s];
            if (OP == 1u) { acc = max(acc, v); } else { acc += v; }
        }
    } else if (p.rank_r == 2u) {
        // Two reduced dims (e.g. N and H * W of a bias gradient): counters instead of a
        // division per element.
        let d1 = at8(p.rshape, 1u);
        let s0 = at8(p.rstride, 0u);
        let s1 = at8(p.rstride, 1u);
        var i0 = ch.r0 / d1;
        var i1 = ch.r0 % d1;
        for (var r = ch.r0; r < ch.r1; r++) {
            let v = b1[ch.base + i0 * s0 + i1 * s1];
            if (OP == 1u) { acc = max(acc, v); } else { acc += v; }
            i1++;
            if (i1 == d1) { i1 = 0u; i0++; }
        }
    } else {
        for (var r = ch.r0; r < ch.r1; r++) {
            var rr = r;
            var off = ch.base;
            for (var k = i32(p.rank_r) - 1; k >= 0; k--) {
                let d = at8(p.rshape, u32(k));
                off += (rr % d) * at8(p.rstride, u32(k));
                rr = rr / d;
            }
            let v = b1[off];
            if (OP == 1u) { acc = max(acc, v); } else { acc += v; }
        }
    }
    if (OP == 0u) { acc *= p.scale; }
    b2[id] = acc;
}

// `forward` where each output's reduced range is one contiguous run (rank_r 1, stride 1) and
// count, chunk and the kept strides are multiples of 4: the same chunks read as vec4s through
// b3 (the input's vec4 view; lavapipe pays per load, whatever its width), as 4 running results
// combined in a fixed order at the end.
@group(0) @binding(3) var<storage, read_write> b3: array<vec4<f32>>;

@compute @workgroup_size(64)
fn forward_vec4(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let id = lin_id(gid, nwg, 64u);
    if (id >= p.n) { return; }
    let ch = chunk_of(id);
    var acc = vec4<f32>(select(0.0, -3.4028235e38, OP == 1u));
    for (var r = ch.r0; r < ch.r1; r += 4u) {
        let v = b3[(ch.base + r) / 4u];
        if (OP == 1u) { acc = max(acc, v); } else { acc += v; }
    }
    var res = (acc.x + acc.y) + (acc.z + acc.w);
    if (OP == 1u) { res = max(max(acc.x, acc.y), max(acc.z, acc.w)); } else { res *= p.scale; }
    b2[id] = res;
}
