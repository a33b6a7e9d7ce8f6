// conv2d as in torch.nn.functional.conv2d (stride, padding, dilation, groups, bias), as three
// kernels (forward, backward-data, backward-weight), each direct (no im2col buffer).
// input (N, Cin, H, W), weight (Cout, Cin / groups, KH, KW), output (N, Cout, OH, OW).
// forward: one invocation computes COB output channels x 4 output pixels along a row; lanes run
// along the row, so weight loads are the same for every lane of a subgroup.
override COB: u32 = 1u;      // 4 when Cout / groups is a multiple of 4, else 1
override HAS_BIAS: u32 = 0u;

struct P {
    n: u32, cin: u32, h: u32, w: u32,
    cout: u32, oh: u32, ow: u32, groups: u32,
    kh: u32, kw: u32, sh: u32, sw: u32,
    ph: u32, pw: u32, dh: u32, dw: u32,
    chunk: u32, nchunks: u32, pad0: u32, pad1: u32,
}
@group(0) @binding(0) var<uniform> p: P;
@group(0) @binding(1) var<storage, read_write> b1: array<f32>;
@group(0) @binding(2) var<storage, read_write> b2: array<f32>;
@group(0) @binding(3) var<storage, read_write> b3: array<f32>;
@group(0) @binding(4) var<storage, read_write> b4: array<f32>;

// b1 = input, b2 = weight, b3 = bias (or a dummy), b4 = output.
// Grid: x = ceil(OW / 4), y = Cout / COB, z = N * OH.
@compute @workgroup_size(8)
fn forward(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let ow0 = gid.x * 4u;
    if (ow0 >= p.ow) { return; }
    let co0 = wid.y * COB;
    let n = wid.z / p.oh;
    let oh = wid.z % p.oh;
    let cin_g = p.cin / p.groups;
    let cout_g = p.cout / p.groups;
    let g = co0 / cout_g;
    var acc: array<vec4<f32>, 4>;
    for (var j = 0u; j < 4u; j++) { acc[j] = vec4<f32>(0.0); }
    let ih0 = i32(oh * p.sh) - i32(p.ph);
    let iw0 = vec4<i32>(i32(ow0 * p.sw), i32((ow0 + 1u) * p.sw), i32((ow0 + 2u) * p.sw), i32((ow0 + 3u) * p.sw)) - vec4<i32>(i32(p.pw));
    for (var cl = 0u; cl < cin_g; cl++) {
        let ci = g * cin_g + cl;
        let xbase = (n * p.cin + ci) * p.h;
        for (var ky = 0u; ky < p.kh; ky++) {
            let ih = ih0 + i32(ky * p.dh);
            if (ih < 0 || ih >= i32(p.h)) { continue; }
            let xrow = (xbase + u32(ih)) * p.w;
            for (var kx = 0u; kx < p.kw; kx++) {
                let iw = iw0 + vec4<i32>(i32(kx * p.dw));
                let ok = (iw >= vec4<i32>(0)) & (iw < vec4<i32>(i32(p.w)));
                let cw = vec4<u32>(clamp(iw, vec4<i32>(0), vec4<i32>(i32(p.w) - 1)));
                let xv = select(vec4<f32>(0.0), vec4<f32>(b1[xrow + cw.x], b1[xrow + cw.y], b1[xrow + cw.z], b1[xrow + cw.w]), ok);
                let widx = ((co0 * cin_g + cl) * p.kh + ky) * p.kw + kx;
                let wstride = cin_g * p.kh * p.kw;
                for (var j = 0u; j < COB; j++) {
                    acc[j] = fma(vec4<f32>(b2[widx + j * wstride]), xv, acc[j]);
                }
            }
        }
    }
    for (var j = 0u; j < COB; j++) {
        let co = co0 + j;
        var bv = 0.0;
        if (HAS_BIAS == 1u) { bv = b3[co]; }
        let obase = ((n * p.cout + co) * p.oh + oh) * p.ow;
        for (var q = 0u; q < 4u; q++) {
            if (ow0 + q < p.ow) { b4[obase + ow0 + q] = acc[j][q] + bv; }
        }
    }
}

// Depthwise (groups == Cin == Cout), width stride 1: like `forward` with COB = 1, but along kx
// the 4-pixel input window slides by one, so an interior invocation loads one new value per tap
// instead of four (border invocations take the checked path), and each invocation does DW_ROWS
// output rows (lavapipe pays per workgroup; depthwise work per row is small).
// Grid: x = ceil(OW / 4) / 8, y = Cout, z = N * ceil(OH / DW_ROWS).
const DW_ROWS: u32 = 4u;
@compute @workgroup_size(8)
fn forward_dw(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let ow0 = gid.x * 4u;
    if (ow0 >= p.ow) { return; }
    let c = wid.y;
    let rows = (p.oh + DW_ROWS - 1u) / DW_ROWS;
    let n = wid.z / rows;
    let oh0 = (wid.z % rows) * DW_ROWS;
    let iw0 = i32(ow0) - i32(p.pw);
    let span = i32((p.kw - 1u) * p.dw) + 3;
    let interior = p.dw == 1u && iw0 >= 0 && iw0 + span < i32(p.w);
    let xbase = (n * p.cin + c) * p.h;
    var bv = 0.0;
    if (HAS_BIAS == 1u) { bv = b3[c]; }
    for (var oh = oh0; oh < min(oh0 + DW_ROWS, p.oh); oh++) {
        var acc = vec4<f32>(0.0);
        let ih0 = i32(oh * p.sh) - i32(p.ph);
        for (var ky = 0u; ky < p.kh; ky++) {
            let ih = ih0 + i32(ky * p.dh);
            if (ih < 0 || ih >= i32(p.h)) { continue; }
            let xrow = (xbase + u32(ih)) * p.w;
            let wrow = (c * p.kh + ky) * p.kw;
            if (interior) {
                let s = xrow + u32(iw0);
                var win = vec4<f32>(b1[s], b1[s + 1u], b1[s + 2u], b1[s + 3u]);
                acc = fma(vec4<f32>(b2[wrow]), win, acc);
                for (var kx = 1u; kx < p.kw; kx++) {
                    win = vec4<f32>(win.yzw, b1[s + kx + 3u]);
                    acc = fma(vec4<f32>(b2[wrow + kx]), win, acc);
                }
            } else {
                for (var kx = 0u; kx < p.kw; kx++) {
                    let iw = vec4<i32>(iw0) + vec4<i32>(0, 1, 2, 3) + vec4<i32>(i32(kx * p.dw));
                    let ok = (iw >= vec4<i32>(0)) & (iw < vec4<i32>(i32(p.w)));
                    let cw = vec4<u32>(clamp(iw, vec4<i32>(0), vec4<i32>(i32(p.w) - 1)));
                    let xv = select(vec4<f32>(0.0), vec4<f32>(b1[xrow + cw.x], b1[xrow + cw.y], b1[xrow + cw.z], b1[xrow + cw.w]), ok);
                    acc = fma(vec4<f32>(b2[wrow + kx]), xv, acc);
                }
            }
        }
        let obase = ((n * p.cout + c) * p.oh + oh) * p.ow;
        for (var q = 0u; q < 4u; q++) {
            if (ow0 + q < p.ow) { b4[obase + ow0 + q] = acc[q] + bv; }
        }
    }
}

// Backward w.r.t. the input: b1 = grad of output, b2 = weight, b4 = grad of input. Each input
// element gathers the output positions it fed (oh * s - p + k * d == ih), in a fixed order.
// Grid: folded over N * Cin * H * W.
@compute @workgroup_size(64)
fn backward_data(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let i = lin_id(gid, nwg, 64u);
    if (i >= p.n * p.cin * p.h * p.w) { return; }
    let iw = i % p.w;
    let ih = (i / p.w) % p.h;
    let ci = (i / (p.w * p.h)) % p.cin;
    let n = i / (p.w * p.h * p.cin);
    let cin_g = p.cin / p.groups;
    let cout_g = p.cout / p.groups;
    let g = ci / cin_g;
    let cl = ci % cin_g;
    var acc = 0.0;
    for (var ky = 0u; ky < p.kh; ky++) {
        let ty = i32(ih + p.ph) - i32(ky * p.dh);
        if (ty < 0 || ty % i32(p.sh) != 0) { continue; }
        let oh = u32(ty) / p.sh;
        if (oh >= p.oh) { continue; }
        for (var kx = 0u; kx < p.kw; kx++) {
            let tx = i32(iw + p.pw) - i32(kx * p.dw);
            if (tx < 0 || tx % i32(p.sw) != 0) { continue; }
            let ow = u32(tx) / p.sw;
            if (ow >= p.ow) { continue; }
            for (var cj = 0u; cj < cout_g; cj++) {
                let co = g * cout_g + cj;
                acc += b1[((n * p.cout + co) * p.oh + oh) * p.ow + ow] * b2[((co * cin_g + cl) * p.kh + ky) * p.kw + kx];
            }
        }
    }
    b4[i] = acc;
}

// Backward w.r.t. the weight: b1 = grad of output, b2 = input, b4 = partial sums (nchunks, weight
// numel): chunk c sums the (n, oh) rows c * chunk .. (c + 1) * chunk; the chunks are then summed
// by the reduce kernel in a fixed order. Grid: folded over nchunks * weight numel.
@compute @workgroup_size(64)
fn backward_weight(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let cin_g = p.cin / p.groups;
    let wn = p.cout * cin_g * p.kh * p.kw;
    let i = lin_id(gid, nwg, 64u);
    if (i >= wn * p.nchunks) { return; }
    let c = i / wn;
    let wi = i % wn;
    let kx = wi % p.kw;
    let ky = (wi / p.kw) % p.kh;
    let cl = (wi / (p.kw * p.kh)) % cin_g;
    let co = wi / (p.kw * p.kh * cin_g);
    let ci = (co / (p.cout / p.groups)) * cin_g + cl;
    let r0 = c * p.chunk;
    let r1 = min(r0 + p.chunk, p.n * p.oh);
    var acc = 0.0;
    for (var r = r0; r < r1; r++) {
        let n = r / p.oh;
        let oh = r % p.oh;
        let ih = i32(oh * p.sh + ky * p.dh) - i32(p.ph);
        if (ih < 0 || ih >= i32(p.h)) { continue; }
        let grow = ((n * p.cout + co) * p.oh + oh) * p.ow;
        let xrow = ((n * p.cin + ci) * p.h + u32(ih)) * p.w;
        for (var ow = 0u; ow < p.ow; ow++) {
            let iw = i32(ow * p.sw + kx * p.dw) - i32(p.pw);
            if (iw >= 0 && iw < i32(p.w)) {
                acc += b1[grow + ow] * b2[xrow + u32(iw)];
            }
        }
    }
    b4[i] = acc;
}

// conv_transpose2d's bias: b1 = output (N, Cout, H, W) updated in place, b3 = bias.
@compute @workgroup_size(64)
fn add_channel_bias(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let i = lin_id(gid, nwg, 64u);
    if (i >= p.n * p.cin * p.h * p.w) { return; }
    b1[i] += b3[(i / (p.h * p.w)) % p.cin];
}

// #ifdef SUBGROUPS
// forward_sg (generated by shaders/gen/conv2d_sg.py; edit that, not this): an implicit GEMM
// per (sample, group): C[co, pix] = sum_k W[co, k] X[k, pix], k = (ci, ky, kx), nothing
// materialized. The tile is matmul's forward_sg: lane l loads weight rows co0 + l + 8 q as vec4
// along k and shares them by subgroupBroadcast; it owns 8 consecutive output pixels, whose
// input samples it gathers with the zero padding masked. Needs (Cin / groups) KH KW % 4 == 0.
// wid.x = output-channel tile (fastest, so the pixel tile stays in cache), wid.y = pixel tile,
// wid.z = sample x group. b1 = input, b2 = weight (read as vec4 through `wv`), b3 = bias, b4 = out.
@group(0) @binding(5) var<storage, read_write> wv: array<vec4<f32>>;

// The 8 input samples of a lane for one k, zero where the tap falls in the padding.
fn taps(base: vec4<i32>, ohs: vec4<i32>, ows: vec4<i32>, dy: i32, dx: i32, off: i32) -> vec4<f32> {
    let ih = ohs + vec4<i32>(dy);
    let iw = ows + vec4<i32>(dx);
    let ok = (ih >= vec4<i32>(0)) & (ih < vec4<i32>(i32(p.h))) & (iw >= vec4<i32>(0)) & (iw < vec4<i32>(i32(p.w)));
    let a = vec4<u32>(select(vec4<i32>(0), base + vec4<i32>(off), ok));
    return select(vec4<f32>(0.0), vec4<f32>(b1[a.x], b1[a.y], b1[a.z], b1[a.w]), ok);
}

@compute @workgroup_size(8)
fn forward_sg(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let lane = lid.x;
    let cin_g = p.cin / p.groups;
    let cout_g = p.cout / p.groups;
    let n = wid.z / p.groups;
    let gi = wid.z % p.groups;
    let c0 = wid.x * 32u;
    let pix0 = (wid.y * 8u + lane) * 8u;
    let npix = p.oh * p.ow;
    let kk4 = cin_g * p.kh * p.kw / 4u;
    // weight rows (vec4 index) of this lane's A rows
    let arow0 = (gi * cout_g + min(c0 + 0u + lane, cout_g - 1u)) * kk4;
    let arow1 = (gi * cout_g + min(c0 + 8u + lane, cout_g - 1u)) * kk4;
    let arow2 = (gi * cout_g + min(c0 + 16u + lane, cout_g - 1u)) * kk4;
    let arow3 = (gi * cout_g + min(c0 + 24u + lane, cout_g - 1u)) * kk4;
    // per pixel: input offset of the tap (0, 0) and the strided output coordinates
    let pp0 = vec4<u32>(min(pix0 + 0u, npix - 1u), min(pix0 + 1u, npix - 1u), min(pix0 + 2u, npix - 1u), min(pix0 + 3u, npix - 1u));
    let ohs0 = vec4<i32>((pp0 / vec4<u32>(p.ow)) * vec4<u32>(p.sh)) - vec4<i32>(i32(p.ph));
    let ows0 = vec4<i32>((pp0 % vec4<u32>(p.ow)) * vec4<u32>(p.sw)) - vec4<i32>(i32(p.pw));
    let base0 = ohs0 * vec4<i32>(i32(p.w)) + ows0;
    let pp1 = vec4<u32>(min(pix0 + 4u, npix - 1u), min(pix0 + 5u, npix - 1u), min(pix0 + 6u, npix - 1u), min(pix0 + 7u, npix - 1u));
    let ohs1 = vec4<i32>((pp1 / vec4<u32>(p.ow)) * vec4<u32>(p.sh)) - vec4<i32>(i32(p.ph));
    let ows1 = vec4<i32>((pp1 % vec4<u32>(p.ow)) * vec4<u32>(p.sw)) - vec4<i32>(i32(p.pw));
    let base1 = ohs1 * vec4<i32>(i32(p.w)) + ows1;
    var acc0_0_0 = vec4<f32>(0.0); var acc0_0_1 = vec4<f32>(0.0);
    var acc0_1_0 = vec4<f32>(0.0); var acc0_1_1 = vec4<f32>(0.0);
    var acc0_2_0 = vec4<f32>(0.0); var acc0_2_1 = vec4<f32>(0.0);
    var acc0_3_0 = vec4<f32>(0.0); var acc0_3_1 = vec4<f32>(0.0);
    var acc0_4_0 = vec4<f32>(0.0); var acc0_4_1 = vec4<f32>(0.0);
    var acc0_5_0 = vec4<f32>(0.0); var acc0_5_1 = vec4<f32>(0.0);
    var acc0_6_0 = vec4<f32>(0.0); var acc0_6_1 = vec4<f32>(0.0);
    var acc0_7_0 = vec4<f32>(0.0); var acc0_7_1 = vec4<f32>(0.0);
    var acc1_0_0 = vec4<f32>(0.0); var acc1_0_1 = vec4<f32>(0.0);
    var acc1_1_0 = vec4<f32>(0.0); var acc1_1_1 = vec4<f32>(0.0);
    var acc1_2_0 = vec4<f32>(0.0); var acc1_2_1 = vec4<f32>(0.0);
    var acc1_3_0 = vec4<f32>(0.0); var acc1_3_1 = vec4<f32>(0.0);
    var acc1_4_0 = vec4<f32>(0.0); var acc1_4_1 = vec4<f32>(0.0);
    var acc1_5_0 = vec4<f32>(0.0); var acc1_5_1 = vec4<f32>(0.0);
    var acc1_6_0 = vec4<f32>(0.0); var acc1_6_1 = vec4<f32>(0.0);
    var acc1_7_0 = vec4<f32>(0.0); var acc1_7_1 = vec4<f32>(0.0);
    var acc2_0_0 = vec4<f32>(0.0); var acc2_0_1 = vec4<f32>(0.0);
    var acc2_1_0 = vec4<f32>(0.0); var acc2_1_1 = vec4<f32>(0.0);
    var acc2_2_0 = vec4<f32>(0.0); var acc2_2_1 = vec4<f32>(0.0);
    var acc2_3_0 = vec4<f32>(0.0); var acc2_3_1 = vec4<f32>(0.0);
    var acc2_4_0 = vec4<f32>(0.0); var acc2_4_1 = vec4<f32>(0.0);
    var acc2_5_0 = vec4<f32>(0.0); var acc2_5_1 = vec4<f32>(0.0);
    var acc2_6_0 = vec4<f32>(0.0); var acc2_6_1 = vec4<f32>(0.0);
    var acc2_7_0 = vec4<f32>(0.0); var acc2_7_1 = vec4<f32>(0.0);
    var acc3_0_0 = vec4<f32>(0.0); var acc3_0_1 = vec4<f32>(0.0);
    var acc3_1_0 = vec4<f32>(0.0); var acc3_1_1 = vec4<f32>(0.0);
    var acc3_2_0 = vec4<f32>(0.0); var acc3_2_1 = vec4<f32>(0.0);
    var acc3_3_0 = vec4<f32>(0.0); var acc3_3_1 = vec4<f32>(0.0);
    var acc3_4_0 = vec4<f32>(0.0); var acc3_4_1 = vec4<f32>(0.0);
    var acc3_5_0 = vec4<f32>(0.0); var acc3_5_1 = vec4<f32>(0.0);
    var acc3_6_0 = vec4<f32>(0.0); var acc3_6_1 = vec4<f32>(0.0);
    var acc3_7_0 = vec4<f32>(0.0); var acc3_7_1 = vec4<f32>(0.0);
    // k = (ci, ky, kx) advanced by counters: no division in the loop
    var ci = 0u;
    var ky = 0u;
    var kx = 0u;
    let xbase = i32((n * p.cin + gi * cin_g) * p.h * p.w);
    for (var kk = 0u; kk < kk4; kk++) {
        let dy0 = i32(ky * p.dh);
        let dx0 = i32(kx * p.dw);
        let off0 = xbase + i32(ci * p.h * p.w) + dy0 * i32(p.w) + dx0;
        let b00 = taps(base0, ohs0, ows0, dy0, dx0, off0);
        let b01 = taps(base1, ohs1, ows1, dy0, dx0, off0);
        kx += 1u;
        if (kx == p.kw) { kx = 0u; ky += 1u; if (ky == p.kh) { ky = 0u; ci += 1u; } }
        let dy1 = i32(ky * p.dh);
        let dx1 = i32(kx * p.dw);
        let off1 = xbase + i32(ci * p.h * p.w) + dy1 * i32(p.w) + dx1;
        let b10 = taps(base0, ohs0, ows0, dy1, dx1, off1);
        let b11 = taps(base1, ohs1, ows1, dy1, dx1, off1);
        kx += 1u;
        if (kx == p.kw) { kx = 0u; ky += 1u; if (ky == p.kh) { ky = 0u; ci += 1u; } }
        let dy2 = i32(ky * p.dh);
        let dx2 = i32(kx * p.dw);
        let off2 = xbase + i32(ci * p.h * p.w) + dy2 * i32(p.w) + dx2;
        let b20 = taps(base0, ohs0, ows0, dy2, dx2, off2);
        let b21 = taps(base1, ohs1, ows1, dy2, dx2, off2);
        kx += 1u;
        if (kx == p.kw) { kx = 0u; ky += 1u; if (ky == p.kh) { ky = 0u; ci += 1u; } }
        let dy3 = i32(ky * p.dh);
        let dx3 = i32(kx * p.dw);
        let off3 = xbase + i32(ci * p.h * p.w) + dy3 * i32(p.w) + dx3;
        let b30 = taps(base0, ohs0, ows0, dy3, dx3, off3);
        let b31 = taps(base1, ohs1, ows1, dy3, dx3, off3);
        kx += 1u;
        if (kx == p.kw) { kx = 0u; ky += 1u; if (ky == p.kh) { ky = 0u; ci += 1u; } }
        let av0 = wv[arow0 + kk];
        let r0_0 = subgroupBroadcast(av0, 0u);
        let r1_0 = subgroupBroadcast(av0, 1u);
        let r2_0 = subgroupBroadcast(av0, 2u);
        let r3_0 = subgroupBroadcast(av0, 3u);
        let r4_0 = subgroupBroadcast(av0, 4u);
        let r5_0 = subgroupBroadcast(av0, 5u);
        let r6_0 = subgroupBroadcast(av0, 6u);
        let r7_0 = subgroupBroadcast(av0, 7u);
        acc0_0_0 = mac(acc0_0_0, r0_0, b00, b10, b20, b30);
        acc0_0_1 = mac(acc0_0_1, r0_0, b01, b11, b21, b31);
        acc0_1_0 = mac(acc0_1_0, r1_0, b00, b10, b20, b30);
        acc0_1_1 = mac(acc0_1_1, r1_0, b01, b11, b21, b31);
        acc0_2_0 = mac(acc0_2_0, r2_0, b00, b10, b20, b30);
        acc0_2_1 = mac(acc0_2_1, r2_0, b01, b11, b21, b31);
        acc0_3_0 = mac(acc0_3_0, r3_0, b00, b10, b20, b30);
        acc0_3_1 = mac(acc0_3_1, r3_0, b01, b11, b21, b31);
        acc0_4_0 = mac(acc0_4_0, r4_0, b00, b10, b20, b30);
        acc0_4_1 = mac(acc0_4_1, r4_0, b01, b11, b21, b31);
        acc0_5_0 = mac(acc0_5_0, r5_0, b00, b10, b20, b30);
        acc0_5_1 = mac(acc0_5_1, r5_0, b01, b11, b21, b31);
        acc0_6_0 = mac(acc0_6_0, r6_0, b00, b10, b20, b30);
        acc0_6_1 = mac(acc0_6_1, r6_0, b01, b11, b21, b31);
        acc0_7_0 = mac(acc0_7_0, r7_0, b00, b10, b20, b30);
        acc0_7_1 = mac(acc0_7_1, r7_0, b01, b11, b21, b31);
        let av1 = wv[arow1 + kk];
        let r0_1 = subgroupBroadcast(av1, 0u);
        let r1_1 = subgroupBroadcast(av1, 1u);
        let r2_1 = subgroupBroadcast(av1, 2u);
        let r3_1 = subgroupBroadcast(av1, 3u);
        let r4_1 = subgroupBroadcast(av1, 4u);
        let r5_1 = subgroupBroadcast(av1, 5u);
        let r6_1 = subgroupBroadcast(av1, 6u);
        let r7_1 = subgroupBroadcast(av1, 7u);
        acc1_0_0 = mac(acc1_0_0, r0_1, b00, b10, b20, b30);
        acc1_0_1 = mac(acc1_0_1, r0_1, b01, b11, b21, b31);
        acc1_1_0 = mac(acc1_1_0, r1_1, b00, b10, b20, b30);
        acc1_1_1 = mac(acc1_1_1, r1_1, b01, b11, b21, b31);
        acc1_2_0 = mac(acc1_2_0, r2_1, b00, b10, b20, b30);
        acc1_2_1 = mac(acc1_2_1, r2_1, b01, b11, b21, b31);
        acc1_3_0 = mac(acc1_3_0, r3_1, b00, b10, b20, b30);
        acc1_3_1 = mac(acc1_3_1, r3_1, b01, b11, b21, b31);
        acc1_4_0 = mac(acc1_4_0, r4_1, b00, b10, b20, b30);
        acc1_4_1 = mac(acc1_4_1, r4_1, b01, b11, b21, b31);
        acc1_5_0 = mac(acc1_5_0, r5_1, b00, b10, b20, b30);
        acc1_5_1 = mac(acc1_5_1, r5_1, b01, b11, b21, b31);
        acc1_6_0 = mac(acc1_6_0, r6_1, b00, b10, b20, b30);
        acc1_6_1 = mac(acc1_6_1, r6_1, b01, b11, b21, b31);
        acc1_7_0 = mac(acc1_7_0, r7_1, b00, b10, b20, b30);
        acc1_7_1 = mac(acc1_7_1, r7_1, b01, b11, b21, b31);
        let av2 = wv[arow2 + kk];
        let r0_2 = subgroupBroadcast(av2, 0u);
        let r1_2 = subgroupBroadcast(av2, 1u);
        let r2_2 = subgroupBroadcast(av2, 2u);
        let r3_2 = subgroupBroadcast(av2, 3u);
        let r4_2 = subgroupBroadcast(av2, 4u);
        let r5_2 = subgroupBroadcast(av2, 5u);
        let r6_2 = subgroupBroadcast(av2, 6u);
        let r7_2 = subgroupBroadcast(av2, 7u);
        acc2_0_0 = mac(acc2_0_0, r0_2, b00, b10, b20, b30);
        acc2_0_1 = mac(acc2_0_1, r0_2, b01, b11, b21, b31);
        acc2_1_0 = mac(acc2_1_0, r1_2, b00, b10, b20, b30);
        acc2_1_1 = mac(acc2_1_1, r1_2, b01, b11, b21, b31);
        acc2_2_0 = mac(acc2_2_0, r2_2, b00, b10, b20, b30);
        acc2_2_1 = mac(acc2_2_1, r2_2, b01, b11, b21, b31);
        acc2_3_0 = mac(acc2_3_0, r3_2, b00, b10, b20, b30);
        acc2_3_1 = mac(acc2_3_1, r3_2, b01, b11, b21, b31);
        acc2_4_0 = mac(acc2_4_0, r4_2, b00, b10, b20, b30);
        acc2_4_1 = mac(acc2_4_1, r4_2, b01, b11, b21, b31);
        acc2_5_0 = mac(acc2_5_0, r5_2, b00, b10, b20, b30);
        acc2_5_1 = mac(acc2_5_1, r5_2, b01, b11, b21, b31);
        acc2_6_0 = mac(acc2_6_0, r6_2, b00, b10, b20, b30);
        acc2_6_1 = mac(acc2_6_1, r6_2, b01, b11, b21, b31);
        acc2_7_0 = mac(acc2_7_0, r7_2, b00, b10, b20, b30);
        acc2_7_1 = mac(acc2_7_1, r7_2, b01, b11, b21, b31);
        let av3 = wv[arow3 + kk];
        let r0_3 = subgroupBroadcast(av3, 0u);
        let r1_3 = subgroupBroadcast(av3, 1u);
        let r2_3 = subgroupBroadcast(av3, 2u);
        let r3_3 = subgroupBroadcast(av3, 3u);
        let r4_3 = subgroupBroadcast(av3, 4u);
        let r5_3 = subgroupBroadcast(av3, 5u);
        let r6_3 = subgroupBroadcast(av3, 6u);
        let r7_3 = subgroupBroadcast(av3, 7u);
        acc3_0_0 = mac(acc3_0_0, r0_3, b00, b10, b20, b30);
        acc3_0_1 = mac(acc3_0_1, r0_3, b01, b11, b21, b31);
        acc3_1_0 = mac(acc3_1_0, r1_3, b00, b10, b20, b30);
        acc3_1_1 = mac(acc3_1_1, r1_3, b01, b11, b21, b31);
        acc3_2_0 = mac(acc3_2_0, r2_3, b00, b10, b20, b30);
        acc3_2_1 = mac(acc3_2_1, r2_3, b01, b11, b21, b31);
        acc3_3_0 = mac(acc3_3_0, r3_3, b00, b10, b20, b30);
        acc3_3_1 = mac(acc3_3_1, r3_3, b01, b11, b21, b31);
        acc3_4_0 = mac(acc3_4_0, r4_3, b00, b10, b20, b30);
        acc3_4_1 = mac(acc3_4_1, r4_3, b01, b11, b21, b31);
        acc3_5_0 = mac(acc3_5_0, r5_3, b00, b10, b20, b30);
        acc3_5_1 = mac(acc3_5_1, r5_3, b01, b11, b21, b31);
        acc3_6_0 = mac(acc3_6_0, r6_3, b00, b10, b20, b30);
        acc3_6_1 = mac(acc3_6_1, r6_3, b01, b11, b21, b31);
        acc3_7_0 = mac(acc3_7_0, r7_3, b00, b10, b20, b30);
        acc3_7_1 = mac(acc3_7_1, r7_3, b01, b11, b21, b31);
    }
    for (var j = 0u; j < 4u; j++) {
        let px0 = pix0 + 0u + j;
        let px1 = pix0 + 4u + j;
        if (c0 + 0u < cout_g) {
            let co = gi * cout_g + c0 + 0u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc0_0_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc0_0_1[j] + bv; }
        }
        if (c0 + 1u < cout_g) {
            let co = gi * cout_g + c0 + 1u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc0_1_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc0_1_1[j] + bv; }
        }
        if (c0 + 2u < cout_g) {
            let co = gi * cout_g + c0 + 2u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc0_2_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc0_2_1[j] + bv; }
        }
        if (c0 + 3u < cout_g) {
            let co = gi * cout_g + c0 + 3u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc0_3_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc0_3_1[j] + bv; }
        }
        if (c0 + 4u < cout_g) {
            let co = gi * cout_g + c0 + 4u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc0_4_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc0_4_1[j] + bv; }
        }
        if (c0 + 5u < cout_g) {
            let co = gi * cout_g + c0 + 5u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc0_5_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc0_5_1[j] + bv; }
        }
        if (c0 + 6u < cout_g) {
            let co = gi * cout_g + c0 + 6u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc0_6_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc0_6_1[j] + bv; }
        }
        if (c0 + 7u < cout_g) {
            let co = gi * cout_g + c0 + 7u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc0_7_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc0_7_1[j] + bv; }
        }
        if (c0 + 8u < cout_g) {
            let co = gi * cout_g + c0 + 8u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc1_0_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc1_0_1[j] + bv; }
        }
        if (c0 + 9u < cout_g) {
            let co = gi * cout_g + c0 + 9u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc1_1_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc1_1_1[j] + bv; }
        }
        if (c0 + 10u < cout_g) {
            let co = gi * cout_g + c0 + 10u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc1_2_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc1_2_1[j] + bv; }
        }
        if (c0 + 11u < cout_g) {
            let co = gi * cout_g + c0 + 11u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc1_3_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc1_3_1[j] + bv; }
        }
        if (c0 + 12u < cout_g) {
            let co = gi * cout_g + c0 + 12u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc1_4_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc1_4_1[j] + bv; }
        }
        if (c0 + 13u < cout_g) {
            let co = gi * cout_g + c0 + 13u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc1_5_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc1_5_1[j] + bv; }
        }
        if (c0 + 14u < cout_g) {
            let co = gi * cout_g + c0 + 14u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc1_6_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc1_6_1[j] + bv; }
        }
        if (c0 + 15u < cout_g) {
            let co = gi * cout_g + c0 + 15u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc1_7_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc1_7_1[j] + bv; }
        }
        if (c0 + 16u < cout_g) {
            let co = gi * cout_g + c0 + 16u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc2_0_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc2_0_1[j] + bv; }
        }
        if (c0 + 17u < cout_g) {
            let co = gi * cout_g + c0 + 17u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc2_1_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc2_1_1[j] + bv; }
        }
        if (c0 + 18u < cout_g) {
            let co = gi * cout_g + c0 + 18u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc2_2_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc2_2_1[j] + bv; }
        }
        if (c0 + 19u < cout_g) {
            let co = gi * cout_g + c0 + 19u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc2_3_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc2_3_1[j] + bv; }
        }
        if (c0 + 20u < cout_g) {
            let co = gi * cout_g + c0 + 20u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc2_4_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc2_4_1[j] + bv; }
        }
        if (c0 + 21u < cout_g) {
            let co = gi * cout_g + c0 + 21u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc2_5_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc2_5_1[j] + bv; }
        }
        if (c0 + 22u < cout_g) {
            let co = gi * cout_g + c0 + 22u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc2_6_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc2_6_1[j] + bv; }
        }
        if (c0 + 23u < cout_g) {
            let co = gi * cout_g + c0 + 23u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc2_7_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc2_7_1[j] + bv; }
        }
        if (c0 + 24u < cout_g) {
            let co = gi * cout_g + c0 + 24u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc3_0_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc3_0_1[j] + bv; }
        }
        if (c0 + 25u < cout_g) {
            let co = gi * cout_g + c0 + 25u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc3_1_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc3_1_1[j] + bv; }
        }
        if (c0 + 26u < cout_g) {
            let co = gi * cout_g + c0 + 26u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc3_2_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc3_2_1[j] + bv; }
        }
        if (c0 + 27u < cout_g) {
            let co = gi * cout_g + c0 + 27u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc3_3_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc3_3_1[j] + bv; }
        }
        if (c0 + 28u < cout_g) {
            let co = gi * cout_g + c0 + 28u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc3_4_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc3_4_1[j] + bv; }
        }
        if (c0 + 29u < cout_g) {
            let co = gi * cout_g + c0 + 29u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc3_5_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc3_5_1[j] + bv; }
        }
        if (c0 + 30u < cout_g) {
            let co = gi * cout_g + c0 + 30u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc3_6_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc3_6_1[j] + bv; }
        }
        if (c0 + 31u < cout_g) {
            let co = gi * cout_g + c0 + 31u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc3_7_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc3_7_1[j] + bv; }
        }
    }
}

// forward_sg_f16: the same tile with the input and weight in f16 storage (xh: two halves per
// u32, wh: four per vec2<u32>), unpacked to f32 on load; products, sums and the output are f32.
@group(0) @binding(7) var<storage, read_write> xh: array<u32>;
@group(0) @binding(8) var<storage, read_write> wh: array<vec2<u32>>;

fn xh_at(i: u32) -> f32 {
    let v = unpack2x16float(xh[i >> 1u]);
    return select(v.x, v.y, (i & 1u) == 1u);
}

fn taps_f16(base: vec4<i32>, ohs: vec4<i32>, ows: vec4<i32>, dy: i32, dx: i32, off: i32) -> vec4<f32> {
    let ih = ohs + vec4<i32>(dy);
    let iw = ows + vec4<i32>(dx);
    let ok = (ih >= vec4<i32>(0)) & (ih < vec4<i32>(i32(p.h))) & (iw >= vec4<i32>(0)) & (iw < vec4<i32>(i32(p.w)));
    let a = vec4<u32>(select(vec4<i32>(0), base + vec4<i32>(off), ok));
    return select(vec4<f32>(0.0), vec4<f32>(xh_at(a.x), xh_at(a.y), xh_at(a.z), xh_at(a.w)), ok);
}

@compute @workgroup_size(8)
fn forward_sg_f16(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let lane = lid.x;
    let cin_g = p.cin / p.groups;
    let cout_g = p.cout / p.groups;
    let n = wid.z / p.groups;
    let gi = wid.z % p.groups;
    let c0 = wid.x * 32u;
    let pix0 = (wid.y * 8u + lane) * 8u;
    let npix = p.oh * p.ow;
    let kk4 = cin_g * p.kh * p.kw / 4u;
    // weight rows (vec4 index) of this lane's A rows
    let arow0 = (gi * cout_g + min(c0 + 0u + lane, cout_g - 1u)) * kk4;
    let arow1 = (gi * cout_g + min(c0 + 8u + lane, cout_g - 1u)) * kk4;
    let arow2 = (gi * cout_g + min(c0 + 16u + lane, cout_g - 1u)) * kk4;
    let arow3 = (gi * cout_g + min(c0 + 24u + lane, cout_g - 1u)) * kk4;
    // per pixel: input offset of the tap (0, 0) and the strided output coordinates
    let pp0 = vec4<u32>(min(pix0 + 0u, npix - 1u), min(pix0 + 1u, npix - 1u), min(pix0 + 2u, npix - 1u), min(pix0 + 3u, npix - 1u));
    let ohs0 = vec4<i32>((pp0 / vec4<u32>(p.ow)) * vec4<u32>(p.sh)) - vec4<i32>(i32(p.ph));
    let ows0 = vec4<i32>((pp0 % vec4<u32>(p.ow)) * vec4<u32>(p.sw)) - vec4<i32>(i32(p.pw));
    let base0 = ohs0 * vec4<i32>(i32(p.w)) + ows0;
    let pp1 = vec4<u32>(min(pix0 + 4u, npix - 1u), min(pix0 + 5u, npix - 1u), min(pix0 + 6u, npix - 1u), min(pix0 + 7u, npix - 1u));
    let ohs1 = vec4<i32>((pp1 / vec4<u32>(p.ow)) * vec4<u32>(p.sh)) - vec4<i32>(i32(p.ph));
    let ows1 = vec4<i32>((pp1 % vec4<u32>(p.ow)) * vec4<u32>(p.sw)) - vec4<i32>(i32(p.pw));
    let base1 = ohs1 * vec4<i32>(i32(p.w)) + ows1;
    var acc0_0_0 = vec4<f32>(0.0); var acc0_0_1 = vec4<f32>(0.0);
    var acc0_1_0 = vec4<f32>(0.0); var acc0_1_1 = vec4<f32>(0.0);
    var acc0_2_0 = vec4<f32>(0.0); var acc0_2_1 = vec4<f32>(0.0);
    var acc0_3_0 = vec4<f32>(0.0); var acc0_3_1 = vec4<f32>(0.0);
    var acc0_4_0 = vec4<f32>(0.0); var acc0_4_1 = vec4<f32>(0.0);
    var acc0_5_0 = vec4<f32>(0.0); var acc0_5_1 = vec4<f32>(0.0);
    var acc0_6_0 = vec4<f32>(0.0); var acc0_6_1 = vec4<f32>(0.0);
    var acc0_7_0 = vec4<f32>(0.0); var acc0_7_1 = vec4<f32>(0.0);
    var acc1_0_0 = vec4<f32>(0.0); var acc1_0_1 = vec4<f32>(0.0);
    var acc1_1_0 = vec4<f32>(0.0); var acc1_1_1 = vec4<f32>(0.0);
    var acc1_2_0 = vec4<f32>(0.0); var acc1_2_1 = vec4<f32>(0.0);
    var acc1_3_0 = vec4<f32>(0.0); var acc1_3_1 = vec4<f32>(0.0);
    var acc1_4_0 = vec4<f32>(0.0); var acc1_4_1 = vec4<f32>(0.0);
    var acc1_5_0 = vec4<f32>(0.0); var acc1_5_1 = vec4<f32>(0.0);
    var acc1_6_0 = vec4<f32>(0.0); var acc1_6_1 = vec4<f32>(0.0);
    var acc1_7_0 = vec4<f32>(0.0); var acc1_7_1 = vec4<f32>(0.0);
    var acc2_0_0 = vec4<f32>(0.0); var acc2_0_1 = vec4<f32>(0.0);
    var acc2_1_0 = vec4<f32>(0.0); var acc2_1_1 = vec4<f32>(0.0);
    var acc2_2_0 = vec4<f32>(0.0); var acc2_2_1 = vec4<f32>(0.0);
    var acc2_3_0 = vec4<f32>(0.0); var acc2_3_1 = vec4<f32>(0.0);
    var acc2_4_0 = vec4<f32>(0.0); var acc2_4_1 = vec4<f32>(0.0);
    var acc2_5_0 = vec4<f32>(0.0); var acc2_5_1 = vec4<f32>(0.0);
    var acc2_6_0 = vec4<f32>(0.0); var acc2_6_1 = vec4<f32>(0.0);
    var acc2_7_0 = vec4<f32>(0.0); var acc2_7_1 = vec4<f32>(0.0);
    var acc3_0_0 = vec4<f32>(0.0); var acc3_0_1 = vec4<f32>(0.0);
    var acc3_1_0 = vec4<f32>(0.0); var acc3_1_1 = vec4<f32>(0.0);
    var acc3_2_0 = vec4<f32>(0.0); var acc3_2_1 = vec4<f32>(0.0);
    var acc3_3_0 = vec4<f32>(0.0); var acc3_3_1 = vec4<f32>(0.0);
    var acc3_4_0 = vec4<f32>(0.0); var acc3_4_1 = vec4<f32>(0.0);
    var acc3_5_0 = vec4<f32>(0.0); var acc3_5_1 = vec4<f32>(0.0);
    var acc3_6_0 = vec4<f32>(0.0); var acc3_6_1 = vec4<f32>(0.0);
    var acc3_7_0 = vec4<f32>(0.0); var acc3_7_1 = vec4<f32>(0.0);
    // k = (ci, ky, kx) advanced by counters: no division in the loop
    var ci = 0u;
    var ky = 0u;
    var kx = 0u;
    let xbase = i32((n * p.cin + gi * cin_g) * p.h * p.w);
    for (var kk = 0u; kk < kk4; kk++) {
        let dy0 = i32(ky * p.dh);
        let dx0 = i32(kx * p.dw);
        let off0 = xbase + i32(ci * p.h * p.w) + dy0 * i32(p.w) + dx0;
        let b00 = taps_f16(base0, ohs0, ows0, dy0, dx0, off0);
        let b01 = taps_f16(base1, ohs1, ows1, dy0, dx0, off0);
        kx += 1u;
        if (kx == p.kw) { kx = 0u; ky += 1u; if (ky == p.kh) { ky = 0u; ci += 1u; } }
        let dy1 = i32(ky * p.dh);
        let dx1 = i32(kx * p.dw);
        let off1 = xbase + i32(ci * p.h * p.w) + dy1 * i32(p.w) + dx1;
        let b10 = taps_f16(base0, ohs0, ows0, dy1, dx1, off1);
        let b11 = taps_f16(base1, ohs1, ows1, dy1, dx1, off1);
        kx += 1u;
        if (kx == p.kw) { kx = 0u; ky += 1u; if (ky == p.kh) { ky = 0u; ci += 1u; } }
        let dy2 = i32(ky * p.dh);
        let dx2 = i32(kx * p.dw);
        let off2 = xbase + i32(ci * p.h * p.w) + dy2 * i32(p.w) + dx2;
        let b20 = taps_f16(base0, ohs0, ows0, dy2, dx2, off2);
        let b21 = taps_f16(base1, ohs1, ows1, dy2, dx2, off2);
        kx += 1u;
        if (kx == p.kw) { kx = 0u; ky += 1u; if (ky == p.kh) { ky = 0u; ci += 1u; } }
        let dy3 = i32(ky * p.dh);
        let dx3 = i32(kx * p.dw);
        let off3 = xbase + i32(ci * p.h * p.w) + dy3 * i32(p.w) + dx3;
        let b30 = taps_f16(base0, ohs0, ows0, dy3, dx3, off3);
        let b31 = taps_f16(base1, ohs1, ows1, dy3, dx3, off3);
        kx += 1u;
        if (kx == p.kw) { kx = 0u; ky += 1u; if (ky == p.kh) { ky = 0u; ci += 1u; } }
        let av0 = unpack4(wh[arow0 + kk]);
        let r0_0 = subgroupBroadcast(av0, 0u);
        let r1_0 = subgroupBroadcast(av0, 1u);
        let r2_0 = subgroupBroadcast(av0, 2u);
        let r3_0 = subgroupBroadcast(av0, 3u);
        let r4_0 = subgroupBroadcast(av0, 4u);
        let r5_0 = subgroupBroadcast(av0, 5u);
        let r6_0 = subgroupBroadcast(av0, 6u);
        let r7_0 = subgroupBroadcast(av0, 7u);
        acc0_0_0 = mac(acc0_0_0, r0_0, b00, b10, b20, b30);
        acc0_0_1 = mac(acc0_0_1, r0_0, b01, b11, b21, b31);
        acc0_1_0 = mac(acc0_1_0, r1_0, b00, b10, b20, b30);
        acc0_1_1 = mac(acc0_1_1, r1_0, b01, b11, b21, b31);
        acc0_2_0 = mac(acc0_2_0, r2_0, b00, b10, b20, b30);
        acc0_2_1 = mac(acc0_2_1, r2_0, b01, b11, b21, b31);
        acc0_3_0 = mac(acc0_3_0, r3_0, b00, b10, b20, b30);
        acc0_3_1 = mac(acc0_3_1, r3_0, b01, b11, b21, b31);
        acc0_4_0 = mac(acc0_4_0, r4_0, b00, b10, b20, b30);
        acc0_4_1 = mac(acc0_4_1, r4_0, b01, b11, b21, b31);
        acc0_5_0 = mac(acc0_5_0, r5_0, b00, b10, b20, b30);
        acc0_5_1 = mac(acc0_5_1, r5_0, b01, b11, b21, b31);
        acc0_6_0 = mac(acc0_6_0, r6_0, b00, b10, b20, b30);
        acc0_6_1 = mac(acc0_6_1, r6_0, b01, b11, b21, b31);
        acc0_7_0 = mac(acc0_7_0, r7_0, b00, b10, b20, b30);
        acc0_7_1 = mac(acc0_7_1, r7_0, b01, b11, b21, b31);
        let av1 = unpack4(wh[arow1 + kk]);
        let r0_1 = subgroupBroadcast(av1, 0u);
        let r1_1 = subgroupBroadcast(av1, 1u);
        let r2_1 = subgroupBroadcast(av1, 2u);
        let r3_1 = subgroupBroadcast(av1, 3u);
        let r4_1 = subgroupBroadcast(av1, 4u);
        let r5_1 = subgroupBroadcast(av1, 5u);
        let r6_1 = subgroupBroadcast(av1, 6u);
        let r7_1 = subgroupBroadcast(av1, 7u);
        acc1_0_0 = mac(acc1_0_0, r0_1, b00, b10, b20, b30);
        acc1_0_1 = mac(acc1_0_1, r0_1, b01, b11, b21, b31);
        acc1_1_0 = mac(acc1_1_0, r1_1, b00, b10, b20, b30);
        acc1_1_1 = mac(acc1_1_1, r1_1, b01, b11, b21, b31);
        acc1_2_0 = mac(acc1_2_0, r2_1, b00, b10, b20, b30);
        acc1_2_1 = mac(acc1_2_1, r2_1, b01, b11, b21, b31);
        acc1_3_0 = mac(acc1_3_0, r3_1, b00, b10, b20, b30);
        acc1_3_1 = mac(acc1_3_1, r3_1, b01, b11, b21, b31);
        acc1_4_0 = mac(acc1_4_0, r4_1, b00, b10, b20, b30);
        acc1_4_1 = mac(acc1_4_1, r4_1, b01, b11, b21, b31);
        acc1_5_0 = mac(acc1_5_0, r5_1, b00, b10, b20, b30);
        acc1_5_1 = mac(acc1_5_1, r5_1, b01, b11, b21, b31);
        acc1_6_0 = mac(acc1_6_0, r6_1, b00, b10, b20, b30);
        acc1_6_1 = mac(acc1_6_1, r6_1, b01, b11, b21, b31);
        acc1_7_0 = mac(acc1_7_0, r7_1, b00, b10, b20, b30);
        acc1_7_1 = mac(acc1_7_1, r7_1, b01, b11, b21, b31);
        let av2 = unpack4(wh[arow2 + kk]);
        let r0_2 = subgroupBroadcast(av2, 0u);
        let r1_2 = subgroupBroadcast(av2, 1u);
        let r2_2 = subgroupBroadcast(av2, 2u);
        let r3_2 = subgroupBroadcast(av2, 3u);
        let r4_2 = subgroupBroadcast(av2, 4u);
        let r5_2 = subgroupBroadcast(av2, 5u);
        let r6_2 = subgroupBroadcast(av2, 6u);
        let r7_2 = subgroupBroadcast(av2, 7u);
        acc2_0_0 = mac(acc2_0_0, r0_2, b00, b10, b20, b30);
        acc2_0_1 = mac(acc2_0_1, r0_2, b01, b11, b21, b31);
        acc2_1_0 = mac(acc2_1_0, r1_2, b00, b10, b20, b30);
        acc2_1_1 = mac(acc2_1_1, r1_2, b01, b11, b21, b31);
        acc2_2_0 = mac(acc2_2_0, r2_2, b00, b10, b20, b30);
        acc2_2_1 = mac(acc2_2_1, r2_2, b01, b11, b21, b31);
        acc2_3_0 = mac(acc2_3_0, r3_2, b00, b10, b20, b30);
        acc2_3_1 = mac(acc2_3_1, r3_2, b01, b11, b21, b31);
        acc2_4_0 = mac(acc2_4_0, r4_2, b00, b10, b20, b30);
        acc2_4_1 = mac(acc2_4_1, r4_2, b01, b11, b21, b31);
        acc2_5_0 = mac(acc2_5_0, r5_2, b00, b10, b20, b30);
        acc2_5_1 = mac(acc2_5_1, r5_2, b01, b11, b21, b31);
        acc2_6_0 = mac(acc2_6_0, r6_2, b00, b10, b20, b30);
        acc2_6_1 = mac(acc2_6_1, r6_2, b01, b11, b21, b31);
        acc2_7_0 = mac(acc2_7_0, r7_2, b00, b10, b20, b30);
        acc2_7_1 = mac(acc2_7_1, r7_2, b01, b11, b21, b31);
        let av3 = unpack4(wh[arow3 + kk]);
        let r0_3 = subgroupBroadcast(av3, 0u);
        let r1_3 = subgroupBroadcast(av3, 1u);
        let r2_3 = subgroupBroadcast(av3, 2u);
        let r3_3 = subgroupBroadcast(av3, 3u);
        let r4_3 = subgroupBroadcast(av3, 4u);
        let r5_3 = subgroupBroadcast(av3, 5u);
        let r6_3 = subgroupBroadcast(av3, 6u);
        let r7_3 = subgroupBroadcast(av3, 7u);
        acc3_0_0 = mac(acc3_0_0, r0_3, b00, b10, b20, b30);
        acc3_0_1 = mac(acc3_0_1, r0_3, b01, b11, b21, b31);
        acc3_1_0 = mac(acc3_1_0, r1_3, b00, b10, b20, b30);
        acc3_1_1 = mac(acc3_1_1, r1_3, b01, b11, b21, b31);
        acc3_2_0 = mac(acc3_2_0, r2_3, b00, b10, b20, b30);
        acc3_2_1 = mac(acc3_2_1, r2_3, b01, b11, b21, b31);
        acc3_3_0 = mac(acc3_3_0, r3_3, b00, b10, b20, b30);
        acc3_3_1 = mac(acc3_3_1, r3_3, b01, b11, b21, b31);
        acc3_4_0 = mac(acc3_4_0, r4_3, b00, b10, b20, b30);
        acc3_4_1 = mac(acc3_4_1, r4_3, b01, b11, b21, b31);
        acc3_5_0 = mac(acc3_5_0, r5_3, b00, b10, b20, b30);
        acc3_5_1 = mac(acc3_5_1, r5_3, b01, b11, b21, b31);
        acc3_6_0 = mac(acc3_6_0, r6_3, b00, b10, b20, b30);
        acc3_6_1 = mac(acc3_6_1, r6_3, b01, b11, b21, b31);
        acc3_7_0 = mac(acc3_7_0, r7_3, b00, b10, b20, b30);
        acc3_7_1 = mac(acc3_7_1, r7_3, b01, b11, b21, b31);
    }
    for (var j = 0u; j < 4u; j++) {
        let px0 = pix0 + 0u + j;
        let px1 = pix0 + 4u + j;
        if (c0 + 0u < cout_g) {
            let co = gi * cout_g + c0 + 0u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc0_0_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc0_0_1[j] + bv; }
        }
        if (c0 + 1u < cout_g) {
            let co = gi * cout_g + c0 + 1u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc0_1_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc0_1_1[j] + bv; }
        }
        if (c0 + 2u < cout_g) {
            let co = gi * cout_g + c0 + 2u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc0_2_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc0_2_1[j] + bv; }
        }
        if (c0 + 3u < cout_g) {
            let co = gi * cout_g + c0 + 3u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc0_3_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc0_3_1[j] + bv; }
        }
        if (c0 + 4u < cout_g) {
            let co = gi * cout_g + c0 + 4u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc0_4_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc0_4_1[j] + bv; }
        }
        if (c0 + 5u < cout_g) {
            let co = gi * cout_g + c0 + 5u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc0_5_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc0_5_1[j] + bv; }
        }
        if (c0 + 6u < cout_g) {
            let co = gi * cout_g + c0 + 6u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc0_6_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc0_6_1[j] + bv; }
        }
        if (c0 + 7u < cout_g) {
            let co = gi * cout_g + c0 + 7u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc0_7_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc0_7_1[j] + bv; }
        }
        if (c0 + 8u < cout_g) {
            let co = gi * cout_g + c0 + 8u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc1_0_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc1_0_1[j] + bv; }
        }
        if (c0 + 9u < cout_g) {
            let co = gi * cout_g + c0 + 9u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc1_1_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc1_1_1[j] + bv; }
        }
        if (c0 + 10u < cout_g) {
            let co = gi * cout_g + c0 + 10u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc1_2_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc1_2_1[j] + bv; }
        }
        if (c0 + 11u < cout_g) {
            let co = gi * cout_g + c0 + 11u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc1_3_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc1_3_1[j] + bv; }
        }
        if (c0 + 12u < cout_g) {
            let co = gi * cout_g + c0 + 12u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc1_4_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc1_4_1[j] + bv; }
        }
        if (c0 + 13u < cout_g) {
            let co = gi * cout_g + c0 + 13u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc1_5_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc1_5_1[j] + bv; }
        }
        if (c0 + 14u < cout_g) {
            let co = gi * cout_g + c0 + 14u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc1_6_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc1_6_1[j] + bv; }
        }
        if (c0 + 15u < cout_g) {
            let co = gi * cout_g + c0 + 15u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc1_7_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc1_7_1[j] + bv; }
        }
        if (c0 + 16u < cout_g) {
            let co = gi * cout_g + c0 + 16u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc2_0_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc2_0_1[j] + bv; }
        }
        if (c0 + 17u < cout_g) {
            let co = gi * cout_g + c0 + 17u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc2_1_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc2_1_1[j] + bv; }
        }
        if (c0 + 18u < cout_g) {
            let co = gi * cout_g + c0 + 18u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc2_2_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc2_2_1[j] + bv; }
        }
        if (c0 + 19u < cout_g) {
            let co = gi * cout_g + c0 + 19u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc2_3_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc2_3_1[j] + bv; }
        }
        if (c0 + 20u < cout_g) {
            let co = gi * cout_g + c0 + 20u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc2_4_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc2_4_1[j] + bv; }
        }
        if (c0 + 21u < cout_g) {
            let co = gi * cout_g + c0 + 21u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc2_5_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc2_5_1[j] + bv; }
        }
        if (c0 + 22u < cout_g) {
            let co = gi * cout_g + c0 + 22u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc2_6_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc2_6_1[j] + bv; }
        }
        if (c0 + 23u < cout_g) {
            let co = gi * cout_g + c0 + 23u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc2_7_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc2_7_1[j] + bv; }
        }
        if (c0 + 24u < cout_g) {
            let co = gi * cout_g + c0 + 24u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc3_0_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc3_0_1[j] + bv; }
        }
        if (c0 + 25u < cout_g) {
            let co = gi * cout_g + c0 + 25u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc3_1_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc3_1_1[j] + bv; }
        }
        if (c0 + 26u < cout_g) {
            let co = gi * cout_g + c0 + 26u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc3_2_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc3_2_1[j] + bv; }
        }
        if (c0 + 27u < cout_g) {
            let co = gi * cout_g + c0 + 27u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc3_3_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc3_3_1[j] + bv; }
        }
        if (c0 + 28u < cout_g) {
            let co = gi * cout_g + c0 + 28u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc3_4_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc3_4_1[j] + bv; }
        }
        if (c0 + 29u < cout_g) {
            let co = gi * cout_g + c0 + 29u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc3_5_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc3_5_1[j] + bv; }
        }
        if (c0 + 30u < cout_g) {
            let co = gi * cout_g + c0 + 30u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc3_6_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc3_6_1[j] + bv; }
        }
        if (c0 + 31u < cout_g) {
            let co = gi * cout_g + c0 + 31u;
            var bv = 0.0;
            if (HAS_BIAS == 1u) { bv = b3[co]; }
            let ob = (n * p.cout + co) * npix;
            if (px0 < npix) { b4[ob + px0] = acc3_7_0[j] + bv; }
            if (px1 < npix) { b4[ob + px1] = acc3_7_1[j] + bv; }
        }
    }
}

// backward_weight_sg: the weight gradient as an implicit GEMM per group,
// GW[co, k] = sum over (sample, pixel) of GY[co, pix] X[pix, k], k = (ci, ky, kx). Lane l loads
// output-gradient rows co0 + l + 8 q as vec4 along the pixels (needs OH OW % 4 == 0) and shares
// them by broadcast; it owns 8 consecutive k and gathers their input taps. The (sample, pixel)
// range is split into `nchunks` chunks (wid.z = group x chunk) whose partial sums the reduce
// kernel adds in order. b1 = input, gv = grad output as vec4, b4 = partial (nchunks, weight).
@group(0) @binding(6) var<storage, read_write> gv: array<vec4<f32>>;

// The input samples of one output pixel (oy, ox) for a lane's 4 k, zero in the padding.
fn taps_k(chan: vec4<i32>, dy: vec4<i32>, dx: vec4<i32>, oy: i32, ox: i32, xb: i32) -> vec4<f32> {
    let ih = vec4<i32>(oy) + dy;
    let iw = vec4<i32>(ox) + dx;
    let ok = (ih >= vec4<i32>(0)) & (ih < vec4<i32>(i32(p.h))) & (iw >= vec4<i32>(0)) & (iw < vec4<i32>(i32(p.w)));
    let a = vec4<u32>(select(vec4<i32>(0), vec4<i32>(xb) + chan + ih * vec4<i32>(i32(p.w)) + iw, ok));
    return select(vec4<f32>(0.0), vec4<f32>(b1[a.x], b1[a.y], b1[a.z], b1[a.w]), ok);
}

@compute @workgroup_size(8)
fn backward_weight_sg(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let lane = lid.x;
    let cin_g = p.cin / p.groups;
    let cout_g = p.cout / p.groups;
    let kd = cin_g * p.kh * p.kw;
    let gi = wid.z / p.nchunks;
    let chunk = wid.z % p.nchunks;
    let c0 = wid.x * 32u;
    let k0 = (wid.y * 8u + lane) * 8u;
    let npix = p.oh * p.ow;
    let np4 = npix / 4u;
    let total = p.n * np4;
    let q0 = min(chunk * p.chunk, total);
    let q1 = min(q0 + p.chunk, total);
    let crow0 = gi * cout_g + min(c0 + 0u + lane, cout_g - 1u);
    let crow1 = gi * cout_g + min(c0 + 8u + lane, cout_g - 1u);
    let crow2 = gi * cout_g + min(c0 + 16u + lane, cout_g - 1u);
    let crow3 = gi * cout_g + min(c0 + 24u + lane, cout_g - 1u);
    let kv0 = vec4<u32>(min(k0 + 0u, kd - 1u), min(k0 + 1u, kd - 1u), min(k0 + 2u, kd - 1u), min(k0 + 3u, kd - 1u));
    let kxv0 = kv0 % vec4<u32>(p.kw);
    let kyv0 = (kv0 / vec4<u32>(p.kw)) % vec4<u32>(p.kh);
    let civ0 = kv0 / vec4<u32>(p.kw * p.kh);
    let chan0 = vec4<i32>((civ0 + vec4<u32>(gi * cin_g)) * vec4<u32>(p.h * p.w));
    let dy0 = vec4<i32>(kyv0 * vec4<u32>(p.dh)) - vec4<i32>(i32(p.ph));
    let dx0 = vec4<i32>(kxv0 * vec4<u32>(p.dw)) - vec4<i32>(i32(p.pw));
    let kv1 = vec4<u32>(min(k0 + 4u, kd - 1u), min(k0 + 5u, kd - 1u), min(k0 + 6u, kd - 1u), min(k0 + 7u, kd - 1u));
    let kxv1 = kv1 % vec4<u32>(p.kw);
    let kyv1 = (kv1 / vec4<u32>(p.kw)) % vec4<u32>(p.kh);
    let civ1 = kv1 / vec4<u32>(p.kw * p.kh);
    let chan1 = vec4<i32>((civ1 + vec4<u32>(gi * cin_g)) * vec4<u32>(p.h * p.w));
    let dy1 = vec4<i32>(kyv1 * vec4<u32>(p.dh)) - vec4<i32>(i32(p.ph));
    let dx1 = vec4<i32>(kxv1 * vec4<u32>(p.dw)) - vec4<i32>(i32(p.pw));
    var acc0_0_0 = vec4<f32>(0.0); var acc0_0_1 = vec4<f32>(0.0);
    var acc0_1_0 = vec4<f32>(0.0); var acc0_1_1 = vec4<f32>(0.0);
    var acc0_2_0 = vec4<f32>(0.0); var acc0_2_1 = vec4<f32>(0.0);
    var acc0_3_0 = vec4<f32>(0.0); var acc0_3_1 = vec4<f32>(0.0);
    var acc0_4_0 = vec4<f32>(0.0); var acc0_4_1 = vec4<f32>(0.0);
    var acc0_5_0 = vec4<f32>(0.0); var acc0_5_1 = vec4<f32>(0.0);
    var acc0_6_0 = vec4<f32>(0.0); var acc0_6_1 = vec4<f32>(0.0);
    var acc0_7_0 = vec4<f32>(0.0); var acc0_7_1 = vec4<f32>(0.0);
    var acc1_0_0 = vec4<f32>(0.0); var acc1_0_1 = vec4<f32>(0.0);
    var acc1_1_0 = vec4<f32>(0.0); var acc1_1_1 = vec4<f32>(0.0);
    var acc1_2_0 = vec4<f32>(0.0); var acc1_2_1 = vec4<f32>(0.0);
    var acc1_3_0 = vec4<f32>(0.0); var acc1_3_1 = vec4<f32>(0.0);
    var acc1_4_0 = vec4<f32>(0.0); var acc1_4_1 = vec4<f32>(0.0);
    var acc1_5_0 = vec4<f32>(0.0); var acc1_5_1 = vec4<f32>(0.0);
    var acc1_6_0 = vec4<f32>(0.0); var acc1_6_1 = vec4<f32>(0.0);
    var acc1_7_0 = vec4<f32>(0.0); var acc1_7_1 = vec4<f32>(0.0);
    var acc2_0_0 = vec4<f32>(0.0); var acc2_0_1 = vec4<f32>(0.0);
    var acc2_1_0 = vec4<f32>(0.0); var acc2_1_1 = vec4<f32>(0.0);
    var acc2_2_0 = vec4<f32>(0.0); var acc2_2_1 = vec4<f32>(0.0);
    var acc2_3_0 = vec4<f32>(0.0); var acc2_3_1 = vec4<f32>(0.0);
    var acc2_4_0 = vec4<f32>(0.0); var acc2_4_1 = vec4<f32>(0.0);
    var acc2_5_0 = vec4<f32>(0.0); var acc2_5_1 = vec4<f32>(0.0);
    var acc2_6_0 = vec4<f32>(0.0); var acc2_6_1 = vec4<f32>(0.0);
    var acc2_7_0 = vec4<f32>(0.0); var acc2_7_1 = vec4<f32>(0.0);
    var acc3_0_0 = vec4<f32>(0.0); var acc3_0_1 = vec4<f32>(0.0);
    var acc3_1_0 = vec4<f32>(0.0); var acc3_1_1 = vec4<f32>(0.0);
    var acc3_2_0 = vec4<f32>(0.0); var acc3_2_1 = vec4<f32>(0.0);
    var acc3_3_0 = vec4<f32>(0.0); var acc3_3_1 = vec4<f32>(0.0);
    var acc3_4_0 = vec4<f32>(0.0); var acc3_4_1 = vec4<f32>(0.0);
    var acc3_5_0 = vec4<f32>(0.0); var acc3_5_1 = vec4<f32>(0.0);
    var acc3_6_0 = vec4<f32>(0.0); var acc3_6_1 = vec4<f32>(0.0);
    var acc3_7_0 = vec4<f32>(0.0); var acc3_7_1 = vec4<f32>(0.0);
    for (var qq = q0; qq < q1; qq++) {
        let n = qq / np4;
        let pq = (qq % np4) * 4u;
        let xb = i32(n * p.cin * p.h * p.w);
        let oy0 = i32(((pq + 0u) / p.ow) * p.sh);
        let ox0 = i32(((pq + 0u) % p.ow) * p.sw);
        let b00 = taps_k(chan0, dy0, dx0, oy0, ox0, xb);
        let b01 = taps_k(chan1, dy1, dx1, oy0, ox0, xb);
        let oy1 = i32(((pq + 1u) / p.ow) * p.sh);
        let ox1 = i32(((pq + 1u) % p.ow) * p.sw);
        let b10 = taps_k(chan0, dy0, dx0, oy1, ox1, xb);
        let b11 = taps_k(chan1, dy1, dx1, oy1, ox1, xb);
        let oy2 = i32(((pq + 2u) / p.ow) * p.sh);
        let ox2 = i32(((pq + 2u) % p.ow) * p.sw);
        let b20 = taps_k(chan0, dy0, dx0, oy2, ox2, xb);
        let b21 = taps_k(chan1, dy1, dx1, oy2, ox2, xb);
        let oy3 = i32(((pq + 3u) / p.ow) * p.sh);
        let ox3 = i32(((pq + 3u) % p.ow) * p.sw);
        let b30 = taps_k(chan0, dy0, dx0, oy3, ox3, xb);
        let b31 = taps_k(chan1, dy1, dx1, oy3, ox3, xb);
        let av0 = gv[((n * p.cout + crow0) * npix + pq) / 4u];
        let r0_0 = subgroupBroadcast(av0, 0u);
        let r1_0 = subgroupBroadcast(av0, 1u);
        let r2_0 = subgroupBroadcast(av0, 2u);
        let r3_0 = subgroupBroadcast(av0, 3u);
        let r4_0 = subgroupBroadcast(av0, 4u);
        let r5_0 = subgroupBroadcast(av0, 5u);
        let r6_0 = subgroupBroadcast(av0, 6u);
        let r7_0 = subgroupBroadcast(av0, 7u);
        acc0_0_0 = mac(acc0_0_0, r0_0, b00, b10, b20, b30);
        acc0_0_1 = mac(acc0_0_1, r0_0, b01, b11, b21, b31);
        acc0_1_0 = mac(acc0_1_0, r1_0, b00, b10, b20, b30);
        acc0_1_1 = mac(acc0_1_1, r1_0, b01, b11, b21, b31);
        acc0_2_0 = mac(acc0_2_0, r2_0, b00, b10, b20, b30);
        acc0_2_1 = mac(acc0_2_1, r2_0, b01, b11, b21, b31);
        acc0_3_0 = mac(acc0_3_0, r3_0, b00, b10, b20, b30);
        acc0_3_1 = mac(acc0_3_1, r3_0, b01, b11, b21, b31);
        acc0_4_0 = mac(acc0_4_0, r4_0, b00, b10, b20, b30);
        acc0_4_1 = mac(acc0_4_1, r4_0, b01, b11, b21, b31);
        acc0_5_0 = mac(acc0_5_0, r5_0, b00, b10, b20, b30);
        acc0_5_1 = mac(acc0_5_1, r5_0, b01, b11, b21, b31);
        acc0_6_0 = mac(acc0_6_0, r6_0, b00, b10, b20, b30);
        acc0_6_1 = mac(acc0_6_1, r6_0, b01, b11, b21, b31);
        acc0_7_0 = mac(acc0_7_0, r7_0, b00, b10, b20, b30);
        acc0_7_1 = mac(acc0_7_1, r7_0, b01, b11, b21, b31);
        let av1 = gv[((n * p.cout + crow1) * npix + pq) / 4u];
        let r0_1 = subgroupBroadcast(av1, 0u);
        let r1_1 = subgroupBroadcast(av1, 1u);
        let r2_1 = subgroupBroadcast(av1, 2u);
        let r3_1 = subgroupBroadcast(av1, 3u);
        let r4_1 = subgroupBroadcast(av1, 4u);
        let r5_1 = subgroupBroadcast(av1, 5u);
        let r6_1 = subgroupBroadcast(av1, 6u);
        let r7_1 = subgroupBroadcast(av1, 7u);
        acc1_0_0 = mac(acc1_0_0, r0_1, b00, b10, b20, b30);
        acc1_0_1 = mac(acc1_0_1, r0_1, b01, b11, b21, b31);
        acc1_1_0 = mac(acc1_1_0, r1_1, b00, b10, b20, b30);
        acc1_1_1 = mac(acc1_1_1, r1_1, b01, b11, b21, b31);
        acc1_2_0 = mac(acc1_2_0, r2_1, b00, b10, b20, b30);
        acc1_2_1 = mac(acc1_2_1, r2_1, b01, b11, b21, b31);
        acc1_3_0 = mac(acc1_3_0, r3_1, b00, b10, b20, b30);
        acc1_3_1 = mac(acc1_3_1, r3_1, b01, b11, b21, b31);
        acc1_4_0 = mac(acc1_4_0, r4_1, b00, b10, b20, b30);
        acc1_4_1 = mac(acc1_4_1, r4_1, b01, b11, b21, b31);
        acc1_5_0 = mac(acc1_5_0, r5_1, b00, b10, b20, b30);
        acc1_5_1 = mac(acc1_5_1, r5_1, b01, b11, b21, b31);
        acc1_6_0 = mac(acc1_6_0, r6_1, b00, b10, b20, b30);
        acc1_6_1 = mac(acc1_6_1, r6_1, b01, b11, b21, b31);
        acc1_7_0 = mac(acc1_7_0, r7_1, b00, b10, b20, b30);
        acc1_7_1 = mac(acc1_7_1, r7_1, b01, b11, b21, b31);
        let av2 = gv[((n * p.cout + crow2) * npix + pq) / 4u];
        let r0_2 = subgroupBroadcast(av2, 0u);
        let r1_2 = subgroupBroadcast(av2, 1u);
        let r2_2 = subgroupBroadcast(av2, 2u);
        let r3_2 = subgroupBroadcast(av2, 3u);
        let r4_2 = subgroupBroadcast(av2, 4u);
        let r5_2 = subgroupBroadcast(av2, 5u);
        let r6_2 = subgroupBroadcast(av2, 6u);
        let r7_2 = subgroupBroadcast(av2, 7u);
        acc2_0_0 = mac(acc2_0_0, r0_2, b00, b10, b20, b30);
        acc2_0_1 = mac(acc2_0_1, r0_2, b01, b11, b21, b31);
        acc2_1_0 = mac(acc2_1_0, r1_2, b00, b10, b20, b30);
        acc2_1_1 = mac(acc2_1_1, r1_2, b01, b11, b21, b31);
        acc2_2_0 = mac(acc2_2_0, r2_2, b00, b10, b20, b30);
        acc2_2_1 = mac(acc2_2_1, r2_2, b01, b11, b21, b31);
        acc2_3_0 = mac(acc2_3_0, r3_2, b00, b10, b20, b30);
        acc2_3_1 = mac(acc2_3_1, r3_2, b01, b11, b21, b31);
        acc2_4_0 = mac(acc2_4_0, r4_2, b00, b10, b20, b30);
        acc2_4_1 = mac(acc2_4_1, r4_2, b01, b11, b21, b31);
        acc2_5_0 = mac(acc2_5_0, r5_2, b00, b10, b20, b30);
        acc2_5_1 = mac(acc2_5_1, r5_2, b01, b11, b21, b31);
        acc2_6_0 = mac(acc2_6_0, r6_2, b00, b10, b20, b30);
        acc2_6_1 = mac(acc2_6_1, r6_2, b01, b11, b21, b31);
        acc2_7_0 = mac(acc2_7_0, r7_2, b00, b10, b20, b30);
        acc2_7_1 = mac(acc2_7_1, r7_2, b01, b11, b21, b31);
        let av3 = gv[((n * p.cout + crow3) * npix + pq) / 4u];
        let r0_3 = subgroupBroadcast(av3, 0u);
        let r1_3 = subgroupBroadcast(av3, 1u);
        let r2_3 = subgroupBroadcast(av3, 2u);
        let r3_3 = subgroupBroadcast(av3, 3u);
        let r4_3 = subgroupBroadcast(av3, 4u);
        let r5_3 = subgroupBroadcast(av3, 5u);
        let r6_3 = subgroupBroadcast(av3, 6u);
        let r7_3 = subgroupBroadcast(av3, 7u);
        acc3_0_0 = mac(acc3_0_0, r0_3, b00, b10, b20, b30);
        acc3_0_1 = mac(acc3_0_1, r0_3, b01, b11, b21, b31);
        acc3_1_0 = mac(acc3_1_0, r1_3, b00, b10, b20, b30);
        acc3_1_1 = mac(acc3_1_1, r1_3, b01, b11, b21, b31);
        acc3_2_0 = mac(acc3_2_0, r2_3, b00, b10, b20, b30);
        acc3_2_1 = mac(acc3_2_1, r2_3, b01, b11, b21, b31);
        acc3_3_0 = mac(acc3_3_0, r3_3, b00, b10, b20, b30);
        acc3_3_1 = mac(acc3_3_1, r3_3, b01, b11, b21, b31);
        acc3_4_0 = mac(acc3_4_0, r4_3, b00, b10, b20, b30);
        acc3_4_1 = mac(acc3_4_1, r4_3, b01, b11, b21, b31);
        acc3_5_0 = mac(acc3_5_0, r5_3, b00, b10, b20, b30);
        acc3_5_1 = mac(acc3_5_1, r5_3, b01, b11, b21, b31);
        acc3_6_0 = mac(acc3_6_0, r6_3, b00, b10, b20, b30);
        acc3_6_1 = mac(acc3_6_1, r6_3, b01, b11, b21, b31);
        acc3_7_0 = mac(acc3_7_0, r7_3, b00, b10, b20, b30);
        acc3_7_1 = mac(acc3_7_1, r7_3, b01, b11, b21, b31);
    }
    let wn = p.cout * kd;
    for (var j = 0u; j < 4u; j++) {
        let kk0 = k0 + 0u + j;
        let kk1 = k0 + 4u + j;
        if (c0 + 0u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 0u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc0_0_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc0_0_1[j]; }
        }
        if (c0 + 1u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 1u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc0_1_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc0_1_1[j]; }
        }
        if (c0 + 2u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 2u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc0_2_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc0_2_1[j]; }
        }
        if (c0 + 3u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 3u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc0_3_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc0_3_1[j]; }
        }
        if (c0 + 4u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 4u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc0_4_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc0_4_1[j]; }
        }
        if (c0 + 5u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 5u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc0_5_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc0_5_1[j]; }
        }
        if (c0 + 6u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 6u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc0_6_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc0_6_1[j]; }
        }
        if (c0 + 7u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 7u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc0_7_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc0_7_1[j]; }
        }
        if (c0 + 8u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 8u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc1_0_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc1_0_1[j]; }
        }
        if (c0 + 9u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 9u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc1_1_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc1_1_1[j]; }
        }
        if (c0 + 10u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 10u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc1_2_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc1_2_1[j]; }
        }
        if (c0 + 11u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 11u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc1_3_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc1_3_1[j]; }
        }
        if (c0 + 12u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 12u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc1_4_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc1_4_1[j]; }
        }
        if (c0 + 13u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 13u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc1_5_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc1_5_1[j]; }
        }
        if (c0 + 14u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 14u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc1_6_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc1_6_1[j]; }
        }
        if (c0 + 15u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 15u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc1_7_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc1_7_1[j]; }
        }
        if (c0 + 16u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 16u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc2_0_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc2_0_1[j]; }
        }
        if (c0 + 17u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 17u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc2_1_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc2_1_1[j]; }
        }
        if (c0 + 18u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 18u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc2_2_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc2_2_1[j]; }
        }
        if (c0 + 19u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 19u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc2_3_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc2_3_1[j]; }
        }
        if (c0 + 20u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 20u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc2_4_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc2_4_1[j]; }
        }
        if (c0 + 21u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 21u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc2_5_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc2_5_1[j]; }
        }
        if (c0 + 22u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 22u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc2_6_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc2_6_1[j]; }
        }
        if (c0 + 23u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 23u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc2_7_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc2_7_1[j]; }
        }
        if (c0 + 24u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 24u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc3_0_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc3_0_1[j]; }
        }
        if (c0 + 25u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 25u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc3_1_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc3_1_1[j]; }
        }
        if (c0 + 26u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 26u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc3_2_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc3_2_1[j]; }
        }
        if (c0 + 27u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 27u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc3_3_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc3_3_1[j]; }
        }
        if (c0 + 28u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 28u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc3_4_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc3_4_1[j]; }
        }
        if (c0 + 29u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 29u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc3_5_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc3_5_1[j]; }
        }
        if (c0 + 30u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 30u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc3_6_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc3_6_1[j]; }
        }
        if (c0 + 31u < cout_g) {
            let ob = chunk * wn + (gi * cout_g + c0 + 31u) * kd;
            if (kk0 < kd) { b4[ob + kk0] = acc3_7_0[j]; }
            if (kk1 < kd) { b4[ob + kk1] = acc3_7_1[j]; }
        }
    }
}
// #endif
