// conv2d as in torch.nn.functional.conv2d (stride, padding, dilation, groups, bias), as three
// kernels (forward, backward-data, backward-weight), each direct (no im2col buffer).
// input (N, Cin, H, W), weight (Cout, Cin / groups, KH, KW), output (N, Cout, OH, OW).
// forward: one invocation computes COB output channels x 4 output pixels along a row; lanes run
// along the row, so weight loads are the same for every lane of a subgroup. forward_tiled (GPUs)
// is the workgroup-memory implicit GEMM; forward_dw the depthwise kernel (both below).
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

// forward_tiled (discrete and integrated GPUs): the same sum as an implicit GEMM through
// workgroup memory, out[co][pix] = sum_k weight[co][k] x[k][pix] for one (sample, group), with
// k = (cin, ky, kx) and pix = (oh, ow). A 64 x 64 tile of the output per workgroup of 16 x 16
// invocations, 4 channels x 4 pixels each; 16-deep slices of the weights and of the gathered
// input taps (0 in the padding) are loaded once per workgroup instead of once per output.
// Grid: x = ceil(OH OW / 64), y = ceil(Cout_g / 64), z = N groups.
const CT: u32 = 64u;
const CK: u32 = 16u;
var<workgroup> tw: array<vec4<f32>, 256>; // [k][co / 4] of the weight slice: CK x CT
var<workgroup> tx: array<vec4<f32>, 256>; // [k][pix / 4] of the input-tap slice: CK x CT

@compute @workgroup_size(16, 16)
fn forward_tiled(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let cin_g = p.cin / p.groups;
    let cout_g = p.cout / p.groups;
    let kk2 = p.kh * p.kw;
    let kdim = cin_g * kk2;
    let npix = p.oh * p.ow;
    let n = wid.z / p.groups;
    let g = wid.z % p.groups;
    let co0 = wid.y * CT;
    let px0 = wid.x * CT;
    let t = lid.y * 16u + lid.x;
    var acc: array<vec4<f32>, 4>;
    for (var i = 0u; i < 4u; i++) { acc[i] = vec4<f32>(0.0); }
    // What this invocation loads: weights of 4 channels at one k (neighbours along k, contiguous
    // in memory), and one tap k of 4 neighbouring pixels.
    let wk = t % 16u;
    let wc = (t / 16u) * 4u;
    let xk = t / 16u;
    let xp = (t % 16u) * 4u;
    var ohs: vec4<i32>;
    var ows: vec4<i32>;
    for (var j = 0u; j < 4u; j++) {
        let pix = px0 + xp + j;
        ohs[j] = select(-1, i32(pix / p.ow), pix < npix);
        ows[j] = i32(pix % p.ow);
    }
    let xplane = (n * p.cin + g * cin_g) * p.h;
    for (var k0 = 0u; k0 < kdim; k0 += CK) {
        var wv = vec4<f32>(0.0);
        let kw_ = k0 + wk;
        for (var j = 0u; j < 4u; j++) {
            let co = co0 + wc + j;
            if (co < cout_g && kw_ < kdim) { wv[j] = b2[(g * cout_g + co) * kdim + kw_]; }
        }
        tw[wk * 16u + wc / 4u] = wv;
        var xv = vec4<f32>(0.0);
        let kx_ = k0 + xk;
        if (kx_ < kdim) {
            let cl = kx_ / kk2;
            let ky = (kx_ % kk2) / p.kw;
            let kx = kx_ % p.kw;
            for (var j = 0u; j < 4u; j++) {
                let ih = ohs[j] * i32(p.sh) - i32(p.ph) + i32(ky * p.dh);
                let iw = ows[j] * i32(p.sw) - i32(p.pw) + i32(kx * p.dw);
                if (ohs[j] >= 0 && ih >= 0 && ih < i32(p.h) && iw >= 0 && iw < i32(p.w)) {
                    xv[j] = b1[((xplane + cl * p.h) + u32(ih)) * p.w + u32(iw)];
                }
            }
        }
        tx[xk * 16u + xp / 4u] = xv;
        workgroupBarrier();
        for (var kk = 0u; kk < CK; kk++) {
            let a = tw[kk * 16u + lid.y];
            let b = tx[kk * 16u + lid.x];
            acc[0] = fma(vec4<f32>(a.x), b, acc[0]);
            acc[1] = fma(vec4<f32>(a.y), b, acc[1]);
            acc[2] = fma(vec4<f32>(a.z), b, acc[2]);
            acc[3] = fma(vec4<f32>(a.w), b, acc[3]);
        }
        workgroupBarrier();
    }
    for (var i = 0u; i < 4u; i++) {
        let co = co0 + lid.y * 4u + i;
        if (co >= cout_g) { continue; }
        let cg = g * cout_g + co;
        var bv = 0.0;
        if (HAS_BIAS == 1u) { bv = b3[cg]; }
        let obase = (n * p.cout + cg) * npix;
        for (var j = 0u; j < 4u; j++) {
            let pix = px0 + lid.x * 4u + j;
            if (pix < npix) { b4[obase + pix] = acc[i][j] + bv; }
        }
    }
}

// Depthwise (groups == Cin == Cout), width stride 1: like `forward` with COB = 1, but along kx
// the 4-pixel input window slides by one, so an invocation loads one new value per tap instead
// of four, each load masked at the borders (a branch between interior and border invocations
// would diverge in every SIMD group of a narrow map and run both sides), and each invocation does
// DW_ROWS output rows (lavapipe pays per workgroup; depthwise work per row is small); a workgroup
// is 8 x 8 such invocations (32 columns x 32 rows), so that small maps are few workgroups.
// Grid: x = ceil(OW / 4) / 8, y = ceil(OH / DW_ROWS) / 8, z = N * Cout.
const DW_ROWS: u32 = 4u;

// b1[xrow + iw], or 0 outside the row.
fn x_at(xrow: u32, iw: i32) -> f32 {
    let v = b1[xrow + u32(clamp(iw, 0, i32(p.w) - 1))];
    return select(0.0, v, iw >= 0 && iw < i32(p.w));
}

@compute @workgroup_size(8, 8)
fn forward_dw(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let ow0 = gid.x * 4u;
    let oh0 = gid.y * DW_ROWS;
    if (ow0 >= p.ow || oh0 >= p.oh) { return; }
    let c = wid.z % p.cout;
    let n = wid.z / p.cout;
    let iw0 = i32(ow0) - i32(p.pw);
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
            if (p.dw == 1u) {
                var win = vec4<f32>(x_at(xrow, iw0), x_at(xrow, iw0 + 1), x_at(xrow, iw0 + 2), x_at(xrow, iw0 + 3));
                acc = fma(vec4<f32>(b2[wrow]), win, acc);
                for (var kx = 1u; kx < p.kw; kx++) {
                    win = vec4<f32>(win.yzw, x_at(xrow, iw0 + i32(kx) + 3));
                    acc = fma(vec4<f32>(b2[wrow + kx]), win, acc);
                }
            } else {
                for (var kx = 0u; kx < p.kw; kx++) {
                    let iw = iw0 + i32(kx * p.dw);
                    let xv = vec4<f32>(x_at(xrow, iw), x_at(xrow, iw + 1), x_at(xrow, iw + 2), x_at(xrow, iw + 3));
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

// forward_dw where the rows hold a multiple of 4 floats (W % 4 == 0, OW % 4 == 0) and the taps
// are one apart along x: the same grid and results, with every load a vec4. lavapipe pays a
// per-lane loop for each load whatever its width, and runs every instruction of a loop or branch
// under masks whether or not a lane takes it. Per tap row and output row an invocation loads the
// aligned vec4s under its 4-pixel window once and slides the window along kx in registers, loads
// each tap once for its DW_ROWS (= 4, unrolled by hand: indexed local arrays live in memory
// there) rows and stores vec4s. The cost there follows the floats loaded, vec4s or not: this
// pays for KW = 1 and KW >= 7 (strips: 11x1 -25 %, 1x11 -20 %, 1x21 -30 % in geostereo-bench),
// not for 3x3, whose 6-float windows take 3 aligned vec4s (forward_dw3 below does those).
// wv (binding 5) views the input and gv (binding 6) the output as vec4s here (the subgroup
// kernels of generated/conv2d_sg.wgsl read packed weights and output gradients through them).
@group(0) @binding(5) var<storage, read_write> wv: array<vec4<f32>>;
@group(0) @binding(6) var<storage, read_write> gv: array<vec4<f32>>;

// The 4 floats starting `s` (0..3) into the 8 of lo, hi.
fn shift4(lo: vec4<f32>, hi: vec4<f32>, s: u32) -> vec4<f32> {
    let v1 = vec4<f32>(lo.yzw, hi.x);
    let v2 = vec4<f32>(lo.zw, hi.xy);
    let v3 = vec4<f32>(lo.w, hi.xyz);
    return select(select(select(v3, v2, s == 2u), v1, s == 1u), lo, s == 0u);
}

// An invocation's window: it starts at column a4 * 4 + r (r in 0..3), so tap kx lies r + kx
// floats past vec4 a4 of a row; xbase = the first row of its (sample, channel) plane.
struct Dw4 { r: u32, a4: i32, w4: i32, xbase: u32, ih0: i32 }

fn dw4_window(ow0: u32, oh0: u32, c: u32, n: u32) -> Dw4 {
    let s0 = i32(ow0) - i32(p.pw);
    let r = u32(((s0 % 4) + 4) % 4);
    return Dw4(r, (s0 - i32(r)) / 4, i32(p.w / 4u), (n * p.cin + c) * p.h, i32(oh0 * p.sh) - i32(p.ph));
}

// The first vec4 of the input rows of tap row ky for the 4 output rows, and whether each lies in the map.
struct Dw4Rows { base: vec4<u32>, inside: vec4<bool> }

fn dw4_rows(d: Dw4, ky: u32) -> Dw4Rows {
    let ih = vec4<i32>(d.ih0 + i32(ky * p.dh)) + vec4<i32>(0, 1, 2, 3) * i32(p.sh);
    let inside = ih >= vec4<i32>(0) & ih < vec4<i32>(i32(p.h));
    let base = (vec4<u32>(d.xbase) + vec4<u32>(clamp(ih, vec4<i32>(0), vec4<i32>(i32(p.h) - 1)))) * u32(d.w4);
    return Dw4Rows(base, inside);
}

// Vec4 `iv` of the input row starting at vec4 `base`, or zeros off the row or the map.
fn row4_at(base: u32, iv: i32, w4: i32, inside: bool) -> vec4<f32> {
    let v = wv[base + u32(clamp(iv, 0, w4 - 1))];
    return select(vec4<f32>(0.0), v, inside && iv >= 0 && iv < w4);
}

// Vec4 `iv` of the 4 rows of `rw`.
struct Win4 { q0: vec4<f32>, q1: vec4<f32>, q2: vec4<f32>, q3: vec4<f32> }

fn win4_at(rw: Dw4Rows, d: Dw4, iv: i32) -> Win4 {
    return Win4(row4_at(rw.base.x, iv, d.w4, rw.inside.x), row4_at(rw.base.y, iv, d.w4, rw.inside.y),
        row4_at(rw.base.z, iv, d.w4, rw.inside.z), row4_at(rw.base.w, iv, d.w4, rw.inside.w));
}

// Adds the bias and stores the rows of the 4 that exist.
fn dw4_store(gid: vec3<u32>, oh0: u32, c: u32, n: u32, acc0: vec4<f32>, acc1: vec4<f32>, acc2: vec4<f32>, acc3: vec4<f32>) {
    var bv = vec4<f32>(0.0);
    if (HAS_BIAS == 1u) { bv = vec4<f32>(b3[c]); }
    let ow4 = p.ow / 4u;
    let o = ((n * p.cout + c) * p.oh + oh0) * ow4 + gid.x;
    let rows = p.oh - oh0;
    gv[o] = acc0 + bv;
    if (rows > 1u) { gv[o + ow4] = acc1 + bv; }
    if (rows > 2u) { gv[o + 2u * ow4] = acc2 + bv; }
    if (rows > 3u) { gv[o + 3u * ow4] = acc3 + bv; }
}

@compute @workgroup_size(8, 8)
fn forward_dw4(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let ow0 = gid.x * 4u;
    let oh0 = gid.y * DW_ROWS;
    if (ow0 >= p.ow || oh0 >= p.oh) { return; }
    let c = wid.z % p.cout;
    let n = wid.z / p.cout;
    let d = dw4_window(ow0, oh0, c, n);
    // Group j holds the taps r + kx in 4j .. 4j + 3; the last needs its successor only if a tap
    // lies past its first float.
    let ngroups = (d.r + p.kw + 3u) / 4u;
    let last_hi = (d.r + p.kw - 1u) % 4u != 0u;
    var acc0 = vec4<f32>(0.0);
    var acc1 = vec4<f32>(0.0);
    var acc2 = vec4<f32>(0.0);
    var acc3 = vec4<f32>(0.0);
    for (var ky = 0u; ky < p.kh; ky++) {
        let rw = dw4_rows(d, ky);
        var lo = win4_at(rw, d, d.a4);
        let wrow = (c * p.kh + ky) * p.kw;
        for (var j = 0u; j < ngroups; j++) {
            var hi = Win4(vec4<f32>(0.0), vec4<f32>(0.0), vec4<f32>(0.0), vec4<f32>(0.0));
            if (j + 1u < ngroups || last_hi) { hi = win4_at(rw, d, d.a4 + i32(j) + 1); }
            for (var s = 0u; s < 4u; s++) {
                let kx = i32(4u * j + s) - i32(d.r);
                if (kx < 0 || kx >= i32(p.kw)) { continue; }
                let wk = vec4<f32>(b2[wrow + u32(kx)]);
                acc0 = fma(wk, shift4(lo.q0, hi.q0, s), acc0);
                acc1 = fma(wk, shift4(lo.q1, hi.q1, s), acc1);
                acc2 = fma(wk, shift4(lo.q2, hi.q2, s), acc2);
                acc3 = fma(wk, shift4(lo.q3, hi.q3, s), acc3);
            }
            lo = hi;
        }
    }
    dw4_store(gid, oh0, c, n, acc0, acc1, acc2, acc3);
}

// forward_dw3: the 3x3 depthwise conv with padding 1 and stride 1 (MobileNet blocks, and their
// input gradients, convs of the same shape) over rows of whole vec4s. An invocation makes 8 x 4
// outputs from 6 input rows of the 10 floats under them (a float, two vec4s, a float), each
// loaded once: 2.2 floats loaded per output against forward_dw's 6.75, lavapipe's cost.
// Grid: x = ceil(OW / 8) / 8, y = ceil(OH / 4) / 8, z = N * C.
struct Row10 { a: f32, v0: vec4<f32>, v1: vec4<f32>, b: f32 }
struct Acc8 { lo: vec4<f32>, hi: vec4<f32> }

// Columns ow0 - 1 .. ow0 + 8 of input row ih of the plane starting at float `plane` (zeros
// outside the map).
fn row10(plane: u32, ih: i32, ow0: u32) -> Row10 {
    let inside = ih >= 0 && ih < i32(p.h);
    let base = plane + u32(clamp(ih, 0, i32(p.h) - 1)) * p.w;
    let c4 = (base + ow0) / 4u;
    let last4 = (base + p.w) / 4u - 1u;
    let a = b1[base + min(ow0, p.w) - 1u];
    // backward_weight_dw3's invocations past the map (ow0 >= W) read within the row too.
    let v0 = wv[min(c4, last4)];
    let v1 = wv[min(c4 + 1u, last4)];
    let b = b1[base + min(ow0 + 8u, p.w - 1u)];
    return Row10(
        select(0.0, a, inside && ow0 > 0u && ow0 <= p.w),
        select(vec4<f32>(0.0), v0, inside && ow0 < p.w),
        select(vec4<f32>(0.0), v1, inside && ow0 + 4u < p.w),
        select(0.0, b, inside && ow0 + 8u < p.w),
    );
}

// The 6 input rows under output rows oh0 .. oh0 + 3 (padding 1).
struct Rows6 { r0: Row10, r1: Row10, r2: Row10, r3: Row10, r4: Row10, r5: Row10 }

fn rows6(plane: u32, oh0: u32, ow0: u32) -> Rows6 {
    let ih = i32(oh0) - 1;
    return Rows6(row10(plane, ih, ow0), row10(plane, ih + 1, ow0), row10(plane, ih + 2, ow0), row10(plane, ih + 3, ow0),
        row10(plane, ih + 4, ow0), row10(plane, ih + 5, ow0));
}

// One tap row (w = its 3 taps) of one input row into the 8 outputs: output ow0 + j reads
// column ow0 - 1 + j + kx.
fn taps3(acc: Acc8, r: Row10, w: vec3<f32>) -> Acc8 {
    let l0 = vec4<f32>(r.a, r.v0.xyz);
    let h0 = vec4<f32>(r.v0.w, r.v1.xyz);
    let l2 = vec4<f32>(r.v0.yzw, r.v1.x);
    let h2 = vec4<f32>(r.v1.yzw, r.b);
    let lo = fma(vec4<f32>(w.z), l2, fma(vec4<f32>(w.y), r.v0, fma(vec4<f32>(w.x), l0, acc.lo)));
    let hi = fma(vec4<f32>(w.z), h2, fma(vec4<f32>(w.y), r.v1, fma(vec4<f32>(w.x), h0, acc.hi)));
    return Acc8(lo, hi);
}

// The 3 tap rows of channel c's 3x3 depthwise kernel.
fn taps3x3(c: u32) -> array<vec3<f32>, 3> {
    let wb = c * 9u;
    return array<vec3<f32>, 3>(vec3<f32>(b2[wb], b2[wb + 1u], b2[wb + 2u]), vec3<f32>(b2[wb + 3u], b2[wb + 4u], b2[wb + 5u]),
        vec3<f32>(b2[wb + 6u], b2[wb + 7u], b2[wb + 8u]));
}

@compute @workgroup_size(8, 8)
fn forward_dw3(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let ow0 = gid.x * 8u;
    let oh0 = gid.y * 4u;
    if (ow0 >= p.ow || oh0 >= p.oh) { return; }
    let c = wid.z % p.cout;
    let n = wid.z / p.cout;
    let plane = (n * p.cin + c) * p.h * p.w;
    let w = taps3x3(c);
    let w0 = w[0];
    let w1 = w[1];
    let w2 = w[2];
    let r = rows6(plane, oh0, ow0);
    var bv = vec4<f32>(0.0);
    if (HAS_BIAS == 1u) { bv = vec4<f32>(b3[c]); }
    let z = Acc8(bv, bv);
    let a0 = taps3(taps3(taps3(z, r.r0, w0), r.r1, w1), r.r2, w2);
    let a1 = taps3(taps3(taps3(z, r.r1, w0), r.r2, w1), r.r3, w2);
    let a2 = taps3(taps3(taps3(z, r.r2, w0), r.r3, w1), r.r4, w2);
    let a3 = taps3(taps3(taps3(z, r.r3, w0), r.r4, w1), r.r5, w2);
    let o = (((n * p.cout + c) * p.oh + oh0) * p.ow + ow0) / 4u;
    let ow4 = p.ow / 4u;
    let rows = p.oh - oh0;
    let hi = ow0 + 4u < p.ow;
    gv[o] = a0.lo;
    if (hi) { gv[o + 1u] = a0.hi; }
    if (rows > 1u) {
        gv[o + ow4] = a1.lo;
        if (hi) { gv[o + ow4 + 1u] = a1.hi; }
    }
    if (rows > 2u) {
        gv[o + 2u * ow4] = a2.lo;
        if (hi) { gv[o + 2u * ow4 + 1u] = a2.hi; }
    }
    if (rows > 3u) {
        gv[o + 3u * ow4] = a3.lo;
        if (hi) { gv[o + 3u * ow4 + 1u] = a3.hi; }
    }
}

// forward_dw3s2: the 3x3 depthwise conv with padding 1 and stride 2 (the downsampling MobileNet
// blocks) over rows of whole vec4s (W % 4 == 0, so OW = W / 2; OW % 4 == 0). An invocation makes
// 4 x 4 outputs; each of its 9 input rows (columns 2 ow0 - 1 .. 2 ow0 + 7: a float and two
// aligned vec4s) is loaded once: 1.7 floats per output against forward's 9 scalar loads, in
// workgroups of 64 instead of forward's 8. Grid: x = ceil(OW / 4) / 8, y = ceil(OH / 4) / 8, z = N * C.
struct Row9 { a: f32, v0: vec4<f32>, v1: vec4<f32> }

// Columns 2 ow0 - 1 .. 2 ow0 + 7 of input row ih of the plane starting at float `plane`.
fn row9(plane: u32, ih: i32, ow0: u32) -> Row9 {
    let inside = ih >= 0 && ih < i32(p.h);
    let base = plane + u32(clamp(ih, 0, i32(p.h) - 1)) * p.w;
    let c4 = (base + 2u * ow0) / 4u;
    let a = b1[base + max(2u * ow0, 1u) - 1u];
    return Row9(select(0.0, a, inside && ow0 > 0u), select(vec4<f32>(0.0), wv[c4], inside), select(vec4<f32>(0.0), wv[c4 + 1u], inside));
}

// One tap row (w = its 3 taps) of one input row into the 4 outputs: output ow0 + q reads
// column 2 (ow0 + q) - 1 + kx.
fn taps3s2(acc: vec4<f32>, r: Row9, w: vec3<f32>) -> vec4<f32> {
    let t0 = vec4<f32>(r.a, r.v0.y, r.v0.w, r.v1.y);
    let t1 = vec4<f32>(r.v0.x, r.v0.z, r.v1.x, r.v1.z);
    let t2 = vec4<f32>(r.v0.y, r.v0.w, r.v1.y, r.v1.w);
    return fma(vec4<f32>(w.z), t2, fma(vec4<f32>(w.y), t1, fma(vec4<f32>(w.x), t0, acc)));
}

@compute @workgroup_size(8, 8)
fn forward_dw3s2(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let ow0 = gid.x * 4u;
    let oh0 = gid.y * 4u;
    if (ow0 >= p.ow || oh0 >= p.oh) { return; }
    let c = wid.z % p.cout;
    let n = wid.z / p.cout;
    let w = taps3x3(c);
    let ih = 2 * i32(oh0) - 1;
    let plane = (n * p.cin + c) * p.h * p.w;
    let r0 = row9(plane, ih, ow0);
    let r1 = row9(plane, ih + 1, ow0);
    let r2 = row9(plane, ih + 2, ow0);
    let r3 = row9(plane, ih + 3, ow0);
    let r4 = row9(plane, ih + 4, ow0);
    let r5 = row9(plane, ih + 5, ow0);
    let r6 = row9(plane, ih + 6, ow0);
    let r7 = row9(plane, ih + 7, ow0);
    let r8 = row9(plane, ih + 8, ow0);
    var bv = vec4<f32>(0.0);
    if (HAS_BIAS == 1u) { bv = vec4<f32>(b3[c]); }
    let ow4 = p.ow / 4u;
    let o = (((n * p.cout + c) * p.oh + oh0) * p.ow + ow0) / 4u;
    let rows = p.oh - oh0;
    gv[o] = taps3s2(taps3s2(taps3s2(bv, r0, w[0]), r1, w[1]), r2, w[2]);
    if (rows > 1u) { gv[o + ow4] = taps3s2(taps3s2(taps3s2(bv, r2, w[0]), r3, w[1]), r4, w[2]); }
    if (rows > 2u) { gv[o + 2u * ow4] = taps3s2(taps3s2(taps3s2(bv, r4, w[0]), r5, w[1]), r6, w[2]); }
    if (rows > 3u) { gv[o + 3u * ow4] = taps3s2(taps3s2(taps3s2(bv, r6, w[0]), r7, w[1]), r8, w[2]); }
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

// backward_weight_dw4: the weight gradient of forward_dw4's convs (strips over vec4 rows). An
// invocation takes forward_dw4's 4 x 4 outputs of one channel: their output gradients (a vec4 a
// row) against the same sliding input windows, one sum per tap written to its own chunk of b4 =
// partial sums (N * nx * ny chunks, weight numel; those past the map write zeros), which the
// reduce kernel adds in a fixed order. wv = input, gv = output gradient as vec4s. Grid: forward_dw4's.
@compute @workgroup_size(8, 8)
fn backward_weight_dw4(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let ow0 = gid.x * 4u;
    let oh0 = gid.y * DW_ROWS;
    let c = wid.z % p.cout;
    let n = wid.z / p.cout;
    let d = dw4_window(ow0, oh0, c, n);
    let ngroups = (d.r + p.kw + 3u) / 4u;
    let last_hi = (d.r + p.kw - 1u) % 4u != 0u;
    let inside = ow0 < p.ow && oh0 < p.oh;
    let ow4 = p.ow / 4u;
    let o = ((n * p.cout + c) * p.oh + oh0) * ow4 + gid.x;
    let last = arrayLength(&gv) - 1u;
    let g0 = select(vec4<f32>(0.0), gv[min(o, last)], inside);
    let g1 = select(vec4<f32>(0.0), gv[min(o + ow4, last)], inside && oh0 + 1u < p.oh);
    let g2 = select(vec4<f32>(0.0), gv[min(o + 2u * ow4, last)], inside && oh0 + 2u < p.oh);
    let g3 = select(vec4<f32>(0.0), gv[min(o + 3u * ow4, last)], inside && oh0 + 3u < p.oh);
    let wn = p.cout * p.kh * p.kw;
    let base = ((n * nwg.y * 8u + gid.y) * nwg.x * 8u + gid.x) * wn + c * p.kh * p.kw;
    for (var ky = 0u; ky < p.kh; ky++) {
        let rw = dw4_rows(d, ky);
        var lo = win4_at(rw, d, d.a4);
        for (var j = 0u; j < ngroups; j++) {
            var hi = Win4(vec4<f32>(0.0), vec4<f32>(0.0), vec4<f32>(0.0), vec4<f32>(0.0));
            if (j + 1u < ngroups || last_hi) { hi = win4_at(rw, d, d.a4 + i32(j) + 1); }
            for (var s = 0u; s < 4u; s++) {
                let kx = i32(4u * j + s) - i32(d.r);
                if (kx < 0 || kx >= i32(p.kw)) { continue; }
                let t = dot(g0, shift4(lo.q0, hi.q0, s)) + dot(g1, shift4(lo.q1, hi.q1, s)) + dot(g2, shift4(lo.q2, hi.q2, s))
                    + dot(g3, shift4(lo.q3, hi.q3, s));
                b4[base + ky * p.kw + u32(kx)] = t;
            }
            lo = hi;
        }
    }
}

// backward_weight_dw3: the weight gradient of forward_dw3's convs. An invocation takes
// forward_dw3's 8 x 4 outputs of one channel, loads their output gradients (two vec4s a row) and
// the 6 input rows under them once, and writes its 9 sums to its own chunk of b4 = partial sums
// (N * nx * ny chunks, weight numel; nx x ny = the grid's invocations per plane, those past the
// map writing zeros), which the reduce kernel adds in a fixed order. b1 = input (row10's scalars),
// wv = input and gv = output gradient as vec4s. Grid: forward_dw3's.
fn grad8(o: u32, row_ok: bool, hi: bool) -> Acc8 {
    let last = arrayLength(&gv) - 1u;
    return Acc8(select(vec4<f32>(0.0), gv[min(o, last)], row_ok), select(vec4<f32>(0.0), gv[min(o + 1u, last)], row_ok && hi));
}

// The 3 taps (kx) of one output-gradient row against one input row: sum_j g[j] x[ow0 - 1 + j + kx].
fn wtaps3(g: Acc8, r: Row10) -> vec3<f32> {
    let t0 = dot(g.lo, vec4<f32>(r.a, r.v0.xyz)) + dot(g.hi, vec4<f32>(r.v0.w, r.v1.xyz));
    let t1 = dot(g.lo, r.v0) + dot(g.hi, r.v1);
    let t2 = dot(g.lo, vec4<f32>(r.v0.yzw, r.v1.x)) + dot(g.hi, vec4<f32>(r.v1.yzw, r.b));
    return vec3<f32>(t0, t1, t2);
}

@compute @workgroup_size(8, 8)
fn backward_weight_dw3(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let ow0 = gid.x * 8u;
    let oh0 = gid.y * 4u;
    let c = wid.z % p.cout;
    let n = wid.z / p.cout;
    let inside = ow0 < p.ow && oh0 < p.oh;
    let plane = (n * p.cin + c) * p.h * p.w;
    let r = rows6(plane, oh0, ow0);
    let ow4 = p.ow / 4u;
    let o = (((n * p.cout + c) * p.oh + oh0) * p.ow + ow0) / 4u;
    let hi = ow0 + 4u < p.ow;
    let g0 = grad8(o, inside, hi);
    let g1 = grad8(o + ow4, inside && oh0 + 1u < p.oh, hi);
    let g2 = grad8(o + 2u * ow4, inside && oh0 + 2u < p.oh, hi);
    let g3 = grad8(o + 3u * ow4, inside && oh0 + 3u < p.oh, hi);
    let t0 = wtaps3(g0, r.r0) + wtaps3(g1, r.r1) + wtaps3(g2, r.r2) + wtaps3(g3, r.r3);
    let t1 = wtaps3(g0, r.r1) + wtaps3(g1, r.r2) + wtaps3(g2, r.r3) + wtaps3(g3, r.r4);
    let t2 = wtaps3(g0, r.r2) + wtaps3(g1, r.r3) + wtaps3(g2, r.r4) + wtaps3(g3, r.r5);
    let nx = nwg.x * 8u;
    let ny = nwg.y * 8u;
    let base = ((n * ny + gid.y) * nx + gid.x) * p.cout * 9u + c * 9u;
    b4[base] = t0.x;
    b4[base + 1u] = t0.y;
    b4[base + 2u] = t0.z;
    b4[base + 3u] = t1.x;
    b4[base + 4u] = t1.y;
    b4[base + 5u] = t1.z;
    b4[base + 6u] = t2.x;
    b4[base + 7u] = t2.y;
    b4[base + 8u] = t2.z;
}

// The output gradient spread out for a strided conv's input gradient: b1 = (N, Cout, OH, OW),
// b4 = (N, Cout, H, W) (h, w: the spread extent) with b4[y, x] = b1[y / sh, x / sw] where both
// divide, else 0. Grid: folded over N * Cout * H * W.
@compute @workgroup_size(64)
fn spread(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let i = lin_id(gid, nwg, 64u);
    if (i >= p.n * p.cout * p.h * p.w) { return; }
    let x = i % p.w;
    let y = (i / p.w) % p.h;
    let nc = i / (p.w * p.h);
    let qy = y / p.sh;
    let qx = x / p.sw;
    var v = 0.0;
    if (y % p.sh == 0u && x % p.sw == 0u && qy < p.oh && qx < p.ow) {
        v = b1[(nc * p.oh + qy) * p.ow + qx];
    }
    b4[i] = v;
}

// conv_transpose2d's bias: b1 = output (N, Cout, H, W) updated in place, b3 = bias.
@compute @workgroup_size(64)
fn add_channel_bias(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let i = lin_id(gid, nwg, 64u);
    if (i >= p.n * p.cin * p.h * p.w) { return; }
    b1[i] += b3[(i / (p.h * p.w)) % p.cin];
}

// pack_input / pack_weight: the operands of the subgroup kernel forward_tex as rgba32float
// textures, four input channels per texel. On lavapipe a texel fetch is one vectorized gather
// while every storage-buffer element is a per-lane load (about 20x the cost), so the GEMM reads
// textures and only these packs pay the buffer loads, once per element.
// pack_input: b1 = input (N, Cin, H, W) -> texel (x, y, layer (n G + g) C4 + c4) =
// input[n, g Cin_g + 4 c4 + j, y, x] for j < 4, zero past Cin_g (C4 = ceil(Cin_g / 4)).
// Grid: x = column (64 per workgroup), y = row, z = layer: no per-lane division.
@group(0) @binding(24) var packed: texture_storage_2d_array<rgba32float, write>;

// Four channels c.. c + 3 at one position, zero past cin_g; the loads stay unconditional (the
// missing channels read channel c again) so that no lane branches.
fn pack4(base: u32, stride: u32, c: u32, cin_g: u32) -> vec4<f32> {
    let ok = (vec4<u32>(c) + vec4<u32>(0u, 1u, 2u, 3u)) < vec4<u32>(cin_g);
    let at = vec4<u32>(base) + select(vec4<u32>(0u), vec4<u32>(0u, 1u, 2u, 3u) * stride, ok);
    return select(vec4<f32>(0.0), vec4<f32>(b1[at.x], b1[at.y], b1[at.z], b1[at.w]), ok);
}

@compute @workgroup_size(64)
fn pack_input(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    if (gid.x >= p.w) { return; }
    let hw = p.h * p.w;
    let cin_g = p.cin / p.groups;
    let c4n = (cin_g + 3u) / 4u;
    let ng = wid.z / c4n;
    let c = (wid.z % c4n) * 4u;
    let n = ng / p.groups;
    let g = ng % p.groups;
    let base = (n * p.cin + g * cin_g + c) * hw + gid.y * p.w + gid.x;
    textureStore(packed, gid.xy, wid.z, pack4(base, hw, c, cin_g));
}

// pack_input_tex: pack_input from the input copied as it lies into `xt` (copy_buffer_to_texture,
// a memcpy: texel (x4, y, n Cin + ci) = input[n, ci, y, 4 x4 .. 4 x4 + 3]; needs W % 64 == 0 for
// the copy's 256-byte rows): 4 texel fetches give 4 pixels x 4 channels, written transposed as
// 4 packed texels. No buffer loads at all. Grid: x = W / 4 (64 per workgroup), y = row, z = layer.
@group(0) @binding(16) var xt: texture_2d_array<f32>;

@compute @workgroup_size(64)
fn pack_input_tex(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    if (gid.x * 4u >= p.w) { return; }
    let cin_g = p.cin / p.groups;
    let c4n = (cin_g + 3u) / 4u;
    let ng = wid.z / c4n;
    let c = (wid.z % c4n) * 4u;
    let l0 = (ng / p.groups) * p.cin + (ng % p.groups) * cin_g + c;
    let last = l0 - c + cin_g - 1u;
    let ok = (vec4<u32>(c) + vec4<u32>(0u, 1u, 2u, 3u)) < vec4<u32>(cin_g);
    let xy = vec2<i32>(gid.xy);
    let t0 = textureLoad(xt, xy, i32(l0), 0);
    let t1 = select(vec4<f32>(0.0), textureLoad(xt, xy, i32(min(l0 + 1u, last)), 0), ok.y);
    let t2 = select(vec4<f32>(0.0), textureLoad(xt, xy, i32(min(l0 + 2u, last)), 0), ok.z);
    let t3 = select(vec4<f32>(0.0), textureLoad(xt, xy, i32(min(l0 + 3u, last)), 0), ok.w);
    let x = gid.x * 4u;
    textureStore(packed, vec2<u32>(x, gid.y), wid.z, vec4<f32>(t0.x, t1.x, t2.x, t3.x));
    textureStore(packed, vec2<u32>(x + 1u, gid.y), wid.z, vec4<f32>(t0.y, t1.y, t2.y, t3.y));
    textureStore(packed, vec2<u32>(x + 2u, gid.y), wid.z, vec4<f32>(t0.z, t1.z, t2.z, t3.z));
    textureStore(packed, vec2<u32>(x + 3u, gid.y), wid.z, vec4<f32>(t0.w, t1.w, t2.w, t3.w));
}

// pack_weight: b1 = weight (Cout, Cin_g, KH, KW) -> texel (t C4 + c4, co, 0) =
// weight[co, 4 c4 + j, t] (t = ky KW + kx), zero past Cin_g. Grid: x = KH KW C4 (64 per
// workgroup), y = Cout.
@compute @workgroup_size(64)
fn pack_weight(@builtin(global_invocation_id) gid: vec3<u32>) {
    let cin_g = p.cin / p.groups;
    let c4n = (cin_g + 3u) / 4u;
    let taps = p.kh * p.kw;
    if (gid.x >= taps * c4n) { return; }
    let t = gid.x / c4n;
    let c = (gid.x % c4n) * 4u;
    let co = gid.y;
    textureStore(packed, vec2<u32>(gid.x, co), 0u, pack4((co * cin_g + c) * taps + t, taps, c, cin_g));
}
