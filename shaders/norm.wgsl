// group_norm, layer_norm and instance_norm as one family: the input is viewed as R rows of M
// elements (a row is one (sample, group), or one layer-norm vector); a row is S-element blocks of
// M / S affine channels (GroupNorm: S = H * W; LayerNorm: S = 1). Affine index of element j of row
// r: (r % G) * (M / S) + j / S. Statistics use Welford per chunk, combined in a fixed order, so the
// results are deterministic; they are their own (rows, 2) tensor, which the backward reads.
override HAS_W: u32 = 0u;
override HAS_B: u32 = 0u;
// The forward's epilogue (Kernel::with_epilogue): the prelude's `activation` of code ACT (0: none).
override ACT: u32 = 0u;
override SLOPE: f32 = 0.0;

struct P {
    rows: u32, m: u32, s: u32, g: u32,
    chunk: u32, nchunks: u32, eps: f32, cpr: u32,  // cpr = m / s, affine channels per row
    sub: u32, kpc: u32, _p0: u32, _p1: u32,        // S > 1 backward: kpc pieces of sub per S-block
}
@group(0) @binding(0) var<uniform> p: P;
@group(0) @binding(1) var<storage, read_write> b1: array<f32>;
@group(0) @binding(2) var<storage, read_write> b2: array<f32>;
@group(0) @binding(3) var<storage, read_write> b3: array<f32>;
@group(0) @binding(4) var<storage, read_write> b4: array<f32>;
@group(0) @binding(5) var<storage, read_write> b5: array<f32>;
@group(0) @binding(6) var<storage, read_write> b6: array<f32>;
// Vec4 views of x and y (stats4, forward_blocks4).
@group(0) @binding(7) var<storage, read_write> x4: array<vec4<f32>>;
@group(0) @binding(8) var<storage, read_write> y4: array<vec4<f32>>;

// r % g without a division when g == 1 (layer_norm) or g == rows (batch_norm's channels-first
// view): SIMD CPU lanes divide one lane at a time.
fn aff(r: u32, c: u32) -> u32 {
    var g = r;
    if (p.g == 1u) { g = 0u; } else if (p.g != p.rows) { g = r % p.g; }
    return g * p.cpr + c;
}

// Invocation i of a per-chunk pass: its row and element range [j0, j1).
fn row_chunk(i: u32) -> vec3<u32> {
    let j0 = (i % p.nchunks) * p.chunk;
    return vec3<u32>(i / p.nchunks, j0, min(j0 + p.chunk, p.m));
}

// b1 = x, b5 = partial (rows * nchunks, 3) = (count, mean, M2), over chunks of any length. Sums
// are shifted by the chunk's first value (no per-element division, and no cancellation for data
// far from zero); chunks are combined with Chan's formula below.
@compute @workgroup_size(64)
fn stats(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let i = lin_id(gid, nwg, 64u);
    if (i >= p.rows * p.nchunks) { return; }
    let rc = row_chunk(i);
    let r = rc.x;
    let j0 = rc.y;
    let j1 = rc.z;
    let base = r * p.m;
    let shift = b1[base + min(j0, p.m - 1u)];
    var s1 = 0.0;
    var s2 = 0.0;
    for (var j = j0; j < j1; j++) {
        let d = b1[base + j] - shift;
        s1 += d;
        s2 = fma(d, d, s2);
    }
    let cnt = f32(j1 - j0);
    let dm = s1 / max(cnt, 1.0);
    b5[3u * i] = cnt;
    b5[3u * i + 1u] = shift + dm;
    b5[3u * i + 2u] = max(s2 - cnt * dm * dm, 0.0);
}

// `stats` where M % 4 == 0 (so every chunk starts and ends on a vec4): x through its vec4 view
// (binding 7), four running sums per lane added at the end: a quarter of the loads.
@compute @workgroup_size(64)
fn stats4(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let i = lin_id(gid, nwg, 64u);
    if (i >= p.rows * p.nchunks) { return; }
    let rc = row_chunk(i);
    let base = rc.x * p.m;
    let shift = b1[base + min(rc.y, p.m - 1u)];
    var s1 = vec4<f32>(0.0);
    var s2 = vec4<f32>(0.0);
    for (var j = (base + rc.y) / 4u; j < (base + rc.z) / 4u; j++) {
        let d = x4[j] - vec4<f32>(shift);
        s1 += d;
        s2 = fma(d, d, s2);
    }
    let cnt = f32(rc.z - rc.y);
    let dm = (s1.x + s1.y + s1.z + s1.w) / max(cnt, 1.0);
    b5[3u * i] = cnt;
    b5[3u * i + 1u] = shift + dm;
    b5[3u * i + 2u] = max((s2.x + s2.y + s2.z + s2.w) - cnt * dm * dm, 0.0);
}

// b1 = partial from `stats`, b5 = (rows, 2) = (mean, rstd), Chan's combination in chunk order.
@compute @workgroup_size(64)
fn stats_combine(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let r = lin_id(gid, nwg, 64u);
    if (r >= p.rows) { return; }
    var cnt = 0.0;
    var mean = 0.0;
    var m2 = 0.0;
    for (var c = 0u; c < p.nchunks; c++) {
        let k = 3u * (r * p.nchunks + c);
        let nb = b1[k];
        if (nb == 0.0) { continue; }
        let d = b1[k + 1u] - mean;
        let tot = cnt + nb;
        mean += d * nb / tot;
        m2 += b1[k + 2u] + d * d * cnt * nb / tot;
        cnt = tot;
    }
    b5[2u * r] = mean;
    b5[2u * r + 1u] = 1.0 / sqrt(m2 / max(cnt, 1.0) + p.eps);
}

fn act(v: f32) -> f32 {
    return activation(ACT, v, SLOPE);
}

fn act4(v: vec4<f32>) -> vec4<f32> {
    return vec4<f32>(act(v.x), act(v.y), act(v.z), act(v.w));
}

// b1 = x, b2 = stats (rows, 2), b3 = weight, b4 = bias, b5 = y, for S == 1 (layer_norm).
// Grid: x = element / 256, y = row (folded with z).
@compute @workgroup_size(256)
fn forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let r = wid.y + wid.z * nwg.y;
    let c = gid.x;
    if (c >= p.m || r >= p.rows) { return; }
    let i = r * p.m + c;
    var v = (b1[i] - b2[2u * r]) * b2[2u * r + 1u];
    let a = aff(r, c);
    if (HAS_W == 1u) { v *= b3[a]; }
    if (HAS_B == 1u) { v += b4[a]; }
    b5[i] = act(v);
}

// The same for S > 1 (group, instance, batch norm): an invocation does 4 elements 256 apart (lanes
// stay on consecutive elements) with the row's statistics and the channel's affine loaded once and
// folded into one scale and shift (loads that are the same for every lane still cost a gather on
// SIMD CPUs: 2x faster at (1, 320, 64, 64)). Grid: x = s / 1024, y = channel in row, z = row.
// Row r's statistics and channel c's affine folded into y = x * scale + shift.
fn block_scale_shift(r: u32, c: u32) -> vec2<f32> {
    let rstd = b2[2u * r + 1u];
    var scale = rstd;
    var shift = -b2[2u * r] * rstd;
    let a = aff(r, c);
    if (HAS_W == 1u) { let w = b3[a]; scale *= w; shift *= w; }
    if (HAS_B == 1u) { shift += b4[a]; }
    return vec2<f32>(scale, shift);
}

@compute @workgroup_size(256)
fn forward_blocks(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let r = wid.z;
    let c = wid.y;
    let ss = block_scale_shift(r, c);
    let base = r * p.m + c * p.s;
    for (var k = 0u; k < 4u; k++) {
        let s = wid.x * 1024u + k * 256u + lid.x;
        if (s < p.s) { b5[base + s] = act(fma(b1[base + s], ss.x, ss.y)); }
    }
}

// forward_blocks where S % 4 == 0: x and y through their vec4 views, an invocation doing 4
// vec4s 256 apart (lavapipe's cost follows the loads, whatever their width).
// Grid: x = (S / 4) / 1024, y = channel in row, z = row.
@compute @workgroup_size(256)
fn forward_blocks4(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let r = wid.z;
    let c = wid.y;
    let ss = block_scale_shift(r, c);
    let s4 = p.s / 4u;
    let base = (r * p.m + c * p.s) / 4u;
    for (var k = 0u; k < 4u; k++) {
        let s = wid.x * 1024u + k * 256u + lid.x;
        if (s < s4) { y4[base + s] = act4(fma(x4[base + s], vec4<f32>(ss.x), vec4<f32>(ss.y))); }
    }
}

// S == 1 (layer norm; S > 1 takes backward_stats_channels, whose pieces stay within a channel):
// b1 = x, b2 = stats, b3 = weight, b4 = grad y, b5 = partial (rows * nchunks, 2) of
// (sum gxhat, sum gxhat * xhat) with gxhat = gy * w, over chunks of any length.
@compute @workgroup_size(64)
fn backward_stats(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let i = lin_id(gid, nwg, 64u);
    if (i >= p.rows * p.nchunks) { return; }
    let rc = row_chunk(i);
    let r = rc.x;
    let mean = b2[2u * r];
    let rstd = b2[2u * r + 1u];
    var sa = 0.0;
    var sb = 0.0;
    for (var j = rc.y; j < rc.z; j++) {
        var w = 1.0;
        if (HAS_W == 1u) { w = b3[aff(r, j)]; }
        let k = r * p.m + j;
        let gx = b4[k] * w;
        sa += gx;
        sb += gx * (b1[k] - mean) * rstd;
    }
    b5[2u * i] = sa;
    b5[2u * i + 1u] = sb;
}

// b1 = partial from `backward_stats`, b5 = (rows, 2): the row means of gxhat and gxhat * xhat.
@compute @workgroup_size(64)
fn backward_combine(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let r = lin_id(gid, nwg, 64u);
    if (r >= p.rows) { return; }
    var sa = 0.0;
    var sb = 0.0;
    for (var c = 0u; c < p.nchunks; c++) {
        sa += b1[2u * (r * p.nchunks + c)];
        sb += b1[2u * (r * p.nchunks + c) + 1u];
    }
    b5[2u * r] = sa / f32(p.m);
    b5[2u * r + 1u] = sb / f32(p.m);
}

// b1 = x, b2 = stats, b3 = weight, b4 = grad y, b5 = grad x, b6 = the backward's row means:
// gx = rstd * (gxhat - mean(gxhat) - xhat * mean(gxhat * xhat)), for S == 1 (grid as forward).
@compute @workgroup_size(256)
fn backward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let r = wid.y + wid.z * nwg.y;
    let c = gid.x;
    if (c >= p.m || r >= p.rows) { return; }
    let i = r * p.m + c;
    let rstd = b2[2u * r + 1u];
    let xhat = (b1[i] - b2[2u * r]) * rstd;
    var w = 1.0;
    if (HAS_W == 1u) { w = b3[aff(r, c)]; }
    let ma = b6[2u * r];
    let mb = b6[2u * r + 1u];
    b5[i] = rstd * (b4[i] * w - ma - xhat * mb);
}

// `backward` for S > 1 the way forward_blocks is: gx = a gy + b x + c with the row's and the
// channel's constants loaded once per invocation, 4 elements 256 apart. Grid: as forward_blocks.
@compute @workgroup_size(256)
fn backward_blocks(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let r = wid.z;
    let c = wid.y;
    let mean = b2[2u * r];
    let rstd = b2[2u * r + 1u];
    let ma = b6[2u * r];
    let mb = b6[2u * r + 1u];
    var w = 1.0;
    if (HAS_W == 1u) { w = b3[aff(r, c)]; }
    let a = rstd * w;
    let bx = -rstd * rstd * mb;
    let cst = rstd * (mean * rstd * mb - ma);
    let base = r * p.m + c * p.s;
    for (var k = 0u; k < 4u; k++) {
        let s = wid.x * 1024u + k * 256u + lid.x;
        if (s < p.s) { b5[base + s] = fma(a, b4[base + s], fma(bx, b1[base + s], cst)); }
    }
}

// b1 = x, b2 = stats, b4 = grad y, b5 = (2, P): grad weight then grad bias, P = G * M / S affine
// parameters; each sums over its rows (r % G fixed) and S-blocks in a fixed order.
@compute @workgroup_size(64)
fn backward_affine(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let cpr = p.m / p.s;
    let np = p.g * cpr;
    let a = lin_id(gid, nwg, 64u);
    if (a >= np) { return; }
    let g = a / cpr;
    let c = a % cpr;
    var gw = 0.0;
    var gb = 0.0;
    for (var r = g; r < p.rows; r += p.g) {
        let mean = b2[2u * r];
        let rstd = b2[2u * r + 1u];
        for (var s = 0u; s < p.s; s++) {
            let k = r * p.m + c * p.s + s;
            gw += b4[k] * (b1[k] - mean) * rstd;
            gb += b4[k];
        }
    }
    b5[a] = gw;
    b5[np + a] = gb;
}

// S > 1 (group, instance, batch norm): one pass over (x, gy) for both the input gradient's row
// means and the affine gradients. An invocation sums one piece (`sub` elements) of one S-block so
// that small batches still fill the device (a whole block per lane left one core idle).
// b1 = x, b2 = stats, b4 = grad y, b5 = partial (rows * cpr * kpc, 2) = (sum gy, sum gy * xhat),
// unweighted, in (row, channel, piece) order.
@compute @workgroup_size(64)
fn backward_stats_channels(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let i = lin_id(gid, nwg, 64u);
    if (i >= p.rows * p.cpr * p.kpc) { return; }
    let rc = i / p.kpc;
    let r = rc / p.cpr;
    let j0 = (i - rc * p.kpc) * p.sub;
    let j1 = min(j0 + p.sub, p.s);
    let mean = b2[2u * r];
    let base = rc * p.s;
    var sa = 0.0;
    var sb = 0.0;
    for (var j = j0; j < j1; j++) {
        let gy = b4[base + j];
        sa += gy;
        sb = fma(gy, b1[base + j] - mean, sb);
    }
    b5[2u * i] = sa;
    b5[2u * i + 1u] = sb * b2[2u * r + 1u];
}

// b1 = the partial of backward_stats_channels, b3 = weight, b5 = (rows, 2): the row means of
// gxhat = gy * w and gxhat * xhat (as backward_combine), channels in order.
@compute @workgroup_size(64)
fn backward_combine_channels(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let r = lin_id(gid, nwg, 64u);
    if (r >= p.rows) { return; }
    var sa = 0.0;
    var sb = 0.0;
    for (var c = 0u; c < p.cpr; c++) {
        var w = 1.0;
        if (HAS_W == 1u) { w = b3[aff(r, c)]; }
        var ca = 0.0;
        var cb = 0.0;
        let k0 = (r * p.cpr + c) * p.kpc;
        for (var k = k0; k < k0 + p.kpc; k++) {
            ca += b1[2u * k];
            cb += b1[2u * k + 1u];
        }
        sa = fma(w, ca, sa);
        sb = fma(w, cb, sb);
    }
    b5[2u * r] = sa / f32(p.m);
    b5[2u * r + 1u] = sb / f32(p.m);
}

// b1 = the partial of backward_stats_channels, b5 = (2, P) grad weight then grad bias (as
// backward_affine), each summed over its rows (r % G fixed) in order.
@compute @workgroup_size(64)
fn backward_affine_channels(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let np = p.g * p.cpr;
    let a = lin_id(gid, nwg, 64u);
    if (a >= np) { return; }
    let g = a / p.cpr;
    let c = a % p.cpr;
    var gw = 0.0;
    var gb = 0.0;
    for (var r = g; r < p.rows; r += p.g) {
        let k0 = (r * p.cpr + c) * p.kpc;
        for (var k = k0; k < k0 + p.kpc; k++) {
            gb += b1[2u * k];
            gw += b1[2u * k + 1u];
        }
    }
    b5[a] = gw;
    b5[np + a] = gb;
}
