//! conv2d (shaders/conv2d.wgsl) with PyTorch's semantics: stride, padding (ints or "same" /
//! "valid"), dilation, groups, bias. Three kernels, as Burn splits them: forward, backward-data,
//! backward-weight; the bias gradient is a reduction of the output gradient.
use crate::error::{arg_err, shape_err, Result};
use crate::gpu::{entries, TexBindings};
use crate::graph::{grid, BufView, EncodeCtx, Kernel};
use crate::tensor::{DType, Tensor};
use std::rc::Rc;

#[repr(C)]
#[derive(Clone, Copy, Default, bytemuck::Pod, bytemuck::Zeroable)]
struct Params {
    n: u32,
    cin: u32,
    h: u32,
    w: u32,
    cout: u32,
    oh: u32,
    ow: u32,
    groups: u32,
    kh: u32,
    kw: u32,
    sh: u32,
    sw: u32,
    ph: u32,
    pw: u32,
    dh: u32,
    dw: u32,
    chunk: u32,
    nchunks: u32,
    pad0: u32,
    pad1: u32,
}

/// Geometry of one conv2d call (symmetric padding; "same" with an even kernel pads first).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Conv2dSpec {
    pub stride: [usize; 2],
    pub padding: [usize; 2],
    pub dilation: [usize; 2],
    pub groups: usize,
}

impl Default for Conv2dSpec {
    fn default() -> Self {
        Conv2dSpec { stride: [1, 1], padding: [0, 0], dilation: [1, 1], groups: 1 }
    }
}

#[derive(Clone)]
struct Geo {
    x: [usize; 4],
    wt: [usize; 4],
    out: [usize; 4],
    spec: Conv2dSpec,
}

impl Geo {
    fn params(&self) -> Params {
        let s = &self.spec;
        Params {
            n: self.x[0] as u32,
            cin: self.x[1] as u32,
            h: self.x[2] as u32,
            w: self.x[3] as u32,
            cout: self.wt[0] as u32,
            oh: self.out[2] as u32,
            ow: self.out[3] as u32,
            groups: s.groups as u32,
            kh: self.wt[2] as u32,
            kw: self.wt[3] as u32,
            sh: s.stride[0] as u32,
            sw: s.stride[1] as u32,
            ph: s.padding[0] as u32,
            pw: s.padding[1] as u32,
            dh: s.dilation[0] as u32,
            dw: s.dilation[1] as u32,
            ..Default::default()
        }
    }
}

struct Conv2d {
    geo: Geo,
    bias: bool,
    /// Whether the device runs the subgroup kernels (decides the backward's chunking).
    simd: bool,
    /// Input and weight are f16 storage (forward_sg_f16); accumulation and output are f32.
    f16: bool,
}

/// Output channels per workgroup of forward_tex (TEX_RB x 8 in shaders/gen/conv2d_sg.py).
const TEX_ROWS: usize = 16;

impl Conv2d {
    /// The subgroup implicit GEMM on packed textures (pack_input or the copy + pack_input_tex,
    /// pack_weight, forward_tex);
    /// false where the textures or the grid would pass the device's limits.
    fn encode_tex(&self, ctx: &mut EncodeCtx, ins: &[BufView], bias: &BufView, out: &BufView) -> Result<bool> {
        let g = &self.geo;
        let (groups, cout) = (g.spec.groups, g.wt[0]);
        let c4n = g.wt[1].div_ceil(4);
        let (taps, layers, npix) = (g.wt[2] * g.wt[3], g.x[0] * groups * c4n, g.out[2] * g.out[3]);
        let fits = ctx.texture_fits(g.x[3], g.x[2], layers) && ctx.texture_fits(taps * c4n, cout, 1);
        // Narrow groups (depthwise) would use 1 of the tile's 16 rows: forward_dw does better.
        if !fits
            || (groups > 1 && cout / groups < 8)
            || g.x[2] > 65535
            || g.out[0] * groups > 65535
            || npix.div_ceil(64) > 65535
            || (taps * c4n).div_ceil(64) > 65535
            || cout > 65535
        {
            return Ok(false);
        }
        let xt = ctx.temp_texture(g.x[3], g.x[2], layers);
        let wt = ctx.temp_texture(taps * c4n, cout, 1);
        let params = g.params();
        let write = |t| (TexBindings { read: 0, write: true }, [t]);
        // The input copied as it lies (a memcpy) and transposed texture to texture where the
        // copy's rules allow; else packed from the buffer (a per-lane load per element).
        let whole = g.x[0] * g.x[1];
        let raw = if g.x[3].is_multiple_of(4) { ctx.copy_to_texture(&ins[0], g.x[3] / 4, g.x[2], whole) } else { None };
        match raw {
            Some(raw) => {
                let grid = [(g.x[3] / 4).div_ceil(64) as u32, g.x[2] as u32, layers as u32];
                let tex = (TexBindings { read: 1, write: true }, &[&raw, &xt][..]);
                ctx.dispatch_textures("conv2d", entries::conv2d::PACK_INPUT_TEX, &[], &[&ins[0]], tex, &params, grid)?;
            }
            None => {
                let (kind, views) = write(&xt);
                let grid = [g.x[3].div_ceil(64) as u32, g.x[2] as u32, layers as u32];
                ctx.dispatch_textures("conv2d", entries::conv2d::PACK_INPUT, &[], &[&ins[0]], (kind, &views), &params, grid)?;
            }
        }
        let (kind, views) = write(&wt);
        let wgrid = [(taps * c4n).div_ceil(64) as u32, cout as u32, 1];
        ctx.dispatch_textures("conv2d", entries::conv2d::PACK_WEIGHT, &[], &[&ins[1]], (kind, &views), &params, wgrid)?;
        let c = [("HAS_BIAS", if self.bias { 1.0 } else { 0.0 })];
        let cout_g = cout / groups;
        let fgrid = [cout_g.div_ceil(TEX_ROWS) as u32, npix.div_ceil(64) as u32, (g.out[0] * groups) as u32];
        let b = [&ins[0], &ins[1], bias, out];
        ctx.dispatch_textures(
            "conv2d",
            entries::conv2d::FORWARD_TEX,
            &c,
            &b,
            (TexBindings { read: 2, write: false }, &[&xt, &wt]),
            &params,
            fgrid,
        )?;
        Ok(true)
    }
}

impl Kernel for Conv2d {
    fn name(&self) -> &'static str {
        "conv2d"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let g = &self.geo;
        let cout_g = g.wt[0] / g.spec.groups;
        let cob = if cout_g.is_multiple_of(4) { 4 } else { 1 };
        let z = g.out[0] * g.out[2];
        if z > 65535 {
            return shape_err("conv2d", format!("batch x output rows = {z} is over 65535"));
        }
        let dummy;
        let bias = if self.bias {
            &ins[2]
        } else {
            dummy = ctx.temp(16);
            &dummy
        };
        let c = [("COB", cob as f64), ("HAS_BIAS", if self.bias { 1.0 } else { 0.0 })];
        let kdim = g.wt[1] * g.wt[2] * g.wt[3];
        let npix = g.out[2] * g.out[3];
        if !self.f16 && ctx.simd_subgroups() && ctx.texture_kernels() && self.encode_tex(ctx, ins, bias, out)? {
            return Ok(());
        }
        // f16 storage was chosen at record time for the subgroup kernel: it must run there.
        if (self.f16 || ctx.simd_subgroups()) && kdim.is_multiple_of(4) && g.out[0] * g.spec.groups <= 65535 {
            // Implicit GEMM (shaders/gen/conv2d_sg.py): 32 output channels x 64 pixels per workgroup.
            let wv = ins[1].padded16();
            let groups = [cout_g.div_ceil(32) as u32, npix.div_ceil(64) as u32, (g.out[0] * g.spec.groups) as u32];
            if self.f16 {
                // Bindings 7 and 8 are the f16 views of input and weight; 6 belongs to backward_weight_sg.
                let d = ctx.temp(16);
                let b = [&ins[0], &ins[1], bias, out, &wv, &d, &ins[0], &wv];
                return ctx.dispatch("conv2d", entries::conv2d::FORWARD_SG_F16, &c, &b, &g.params(), groups);
            }
            return ctx.dispatch("conv2d", entries::conv2d::FORWARD_SG, &c, &[&ins[0], &ins[1], bias, out, &wv], &g.params(), groups);
        }
        if ctx.tiled_kernels() && cout_g >= 16 && g.out[0] * g.spec.groups <= 65535 && npix.div_ceil(64) <= 65535 {
            // Workgroup-memory implicit GEMM (GPUs): 64 output channels x 64 pixels per workgroup;
            // narrow groups (depthwise) would leave most of the tile idle and keep the direct kernels.
            let groups = [npix.div_ceil(64) as u32, cout_g.div_ceil(64) as u32, (g.out[0] * g.spec.groups) as u32];
            return ctx.dispatch("conv2d", entries::conv2d::FORWARD_TILED, &c, &[&ins[0], &ins[1], bias, out], &g.params(), groups);
        }
        let groups = [(g.out[3].div_ceil(4) as u32).div_ceil(8), (g.wt[0] / cob) as u32, z as u32];
        if depthwise(g) {
            // Depthwise: 4 output rows per invocation (DW_ROWS in the shader), 8 x 8 invocations.
            let dw = [groups[0], (g.out[2].div_ceil(4) as u32).div_ceil(8), (g.out[0] * g.wt[0]) as u32];
            if dw3_applies(g) {
                let (gx, gy) = dw3_groups(g);
                let b = [&ins[0], &ins[1], bias, out, &ins[0], out];
                return ctx.dispatch("conv2d", entries::conv2d::FORWARD_DW3, &c, &b, &g.params(), [gx, gy, dw[2]]);
            }
            if dw4_applies(g) {
                // Rows of whole vec4s: forward_dw4 reads and writes them through vec4 views.
                let b = [&ins[0], &ins[1], bias, out, &ins[0], out];
                return ctx.dispatch("conv2d", entries::conv2d::FORWARD_DW4, &c, &b, &g.params(), dw);
            }
            return ctx.dispatch("conv2d", entries::conv2d::FORWARD_DW, &c, &[&ins[0], &ins[1], bias, out], &g.params(), dw);
        }
        if dw3s2_applies(g) {
            let dw = [(g.out[3].div_ceil(4) as u32).div_ceil(8), (g.out[2].div_ceil(4) as u32).div_ceil(8), (g.out[0] * g.wt[0]) as u32];
            let b = [&ins[0], &ins[1], bias, out, &ins[0], out];
            return ctx.dispatch("conv2d", entries::conv2d::FORWARD_DW3S2, &c, &b, &g.params(), dw);
        }
        ctx.dispatch("conv2d", entries::conv2d::FORWARD, &c, &[&ins[0], &ins[1], bias, out], &g.params(), groups)
    }
    fn accepts_f16(&self) -> bool {
        self.f16
    }
    fn backward(&self, inputs: &[Tensor], _: &Tensor, grad: &Tensor) -> Result<Vec<Option<Tensor>>> {
        let g = &self.geo;
        // Gradients are f32; f16 operands are widened for the backward kernels (which inputs need
        // a gradient is asked of the originals: the widened copies are recorded without autodiff).
        let wide = &super::cast::widen_all(inputs)?;
        let gx = if !inputs[0].requires_grad() {
            None
        } else if let Some(gx) = backward_data_as_conv(g, grad, &wide[1])? {
            Some(gx)
        } else {
            Some(Tensor::record(Rc::new(ConvBackwardData { geo: g.clone() }), vec![grad.clone(), wide[1].clone()], g.x.to_vec())?)
        };
        let gw = if inputs[1].requires_grad() { Some(weight_grad(g, self.simd, grad, &wide[0])?) } else { None };
        let mut out = vec![gx, gw];
        if self.bias {
            out.push(if inputs[2].requires_grad() { Some(grad.sum_dims(&[0, 2, 3], false)?) } else { None });
        }
        Ok(out)
    }
}

/// The input gradient as a convolution: of the output gradient with the flipped,
/// channel-transposed weight and padding d (k - 1) - p, so that it runs on the fast forward
/// kernel. With stride s > 1 the gradient is first spread out s apart with zeros between
/// (s^2 times the multiply-adds, still far ahead of the gather kernel), which only pays where
/// the fast subgroup forward runs. None when that does not apply (strides without subgroups,
/// or padding beyond the kernel's reach).
fn backward_data_as_conv(g: &Geo, grad: &Tensor, weight: &Tensor) -> Result<Option<Tensor>> {
    let s = &g.spec;
    let (kh, kw) = (g.wt[2], g.wt[3]);
    let reach = [s.dilation[0] * (kh - 1), s.dilation[1] * (kw - 1)];
    let strided = s.stride != [1, 1];
    if (strided && !grad.device().simd_subgroups()) || s.padding[0] > reach[0] || s.padding[1] > reach[1] {
        return Ok(None);
    }
    let spread = if strided {
        // (N, C, OH, OW) -> zeros s apart -> cropped or padded to the extent whose stride-1
        // convolution is x-shaped: H - d (k - 1) + 2 p.
        let [n, c, ..] = g.out;
        let hd = g.x[2] + 2 * s.padding[0] - reach[0];
        let wd = g.x[3] + 2 * s.padding[1] - reach[1];
        Tensor::record(Rc::new(Spread { geo: g.clone(), hw: [hd, wd] }), vec![grad.clone()], vec![n, c, hd, wd])?
    } else {
        grad.clone()
    };
    let (gr, cout_g, cin_g) = (s.groups, g.wt[0] / s.groups, g.wt[1]);
    let wt =
        weight.reshape(&[gr, cout_g, cin_g, kh, kw])?.permute(&[0, 2, 1, 3, 4])?.flip(&[3, 4])?.reshape(&[gr * cin_g, cout_g, kh, kw])?;
    let pad = Padding::Explicit([reach[0] - s.padding[0], reach[1] - s.padding[1]]);
    let gx = spread.conv2d(&wt, None, [1, 1], pad, s.dilation, gr)?;
    if gx.shape() != g.x {
        return Ok(None);
    }
    Ok(Some(gx))
}

/// Zeros between the output gradient's elements, `stride` apart, over an `hw` extent
/// (shaders/conv2d.wgsl `spread`); its backward takes every stride-th element back.
struct Spread {
    geo: Geo,
    hw: [usize; 2],
}

impl Kernel for Spread {
    fn name(&self) -> &'static str {
        "conv2d_spread"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let p = Params { h: self.hw[0] as u32, w: self.hw[1] as u32, ..self.geo.params() };
        let n = self.geo.out[0] * self.geo.out[1] * self.hw[0] * self.hw[1];
        let dummy = ctx.temp(16);
        ctx.dispatch(self.name(), entries::conv2d::SPREAD, &[], &[&ins[0], &dummy, &dummy, out], &p, grid(n as u64, 64))
    }
    fn backward(&self, _: &[Tensor], _: &Tensor, grad: &Tensor) -> Result<Vec<Option<Tensor>>> {
        let [sh, sw] = self.geo.spec.stride;
        let [oh, ow] = [self.geo.out[2] as i64, self.geo.out[3] as i64];
        Ok(vec![Some(grad.slice(2, 0, oh * sh as i64, sh)?.slice(3, 0, ow * sw as i64, sw)?)])
    }
}

/// The depthwise kernels' case: groups == Cin == Cout, width stride 1, N * C within a grid's z.
fn depthwise(g: &Geo) -> bool {
    g.spec.groups == g.x[1] && g.wt[0] == g.x[1] && g.spec.stride[1] == 1 && g.out[0] * g.wt[0] <= 65535
}

/// Input and output rows of whole vec4s (the depthwise vec4 kernels' views).
fn vec4_rows(g: &Geo) -> bool {
    g.x[3].is_multiple_of(4) && g.out[3].is_multiple_of(4)
}

/// forward_dw3 and backward_weight_dw3: depthwise 3x3, padding 1, stride 1, over vec4 rows.
fn dw3_applies(g: &Geo) -> bool {
    let s = &g.spec;
    depthwise(g) && vec4_rows(g) && g.wt[2..] == [3, 3] && s.padding == [1, 1] && s.stride == [1, 1] && s.dilation == [1, 1]
}

/// forward_dw3s2: depthwise 3x3, padding 1, stride 2, over vec4 rows (MobileNet's downsampling
/// blocks; its gradients keep the general kernels).
fn dw3s2_applies(g: &Geo) -> bool {
    let s = &g.spec;
    let dw = s.groups == g.x[1] && g.wt[0] == g.x[1] && g.out[0] * g.wt[0] <= 65535;
    dw && vec4_rows(g) && g.wt[2..] == [3, 3] && s.padding == [1, 1] && s.stride == [2, 2] && s.dilation == [1, 1]
}

/// forward_dw4 and backward_weight_dw4: depthwise strips (KW = 1 or >= 7), width dilation 1,
/// over vec4 rows.
fn dw4_applies(g: &Geo) -> bool {
    let strip = g.wt[3] == 1 || g.wt[3] >= 7;
    depthwise(g) && strip && vec4_rows(g) && g.spec.dilation[1] == 1
}

/// forward_dw4's workgroups along x and y: 8 x 8 invocations of 4 x 4 outputs.
fn dw4_groups(g: &Geo) -> (u32, u32) {
    ((g.out[3].div_ceil(4) as u32).div_ceil(8), (g.out[2].div_ceil(4) as u32).div_ceil(8))
}

/// forward_dw3's workgroups along x and y: 8 x 8 invocations of 8 x 4 outputs.
fn dw3_groups(g: &Geo) -> (u32, u32) {
    ((g.out[3].div_ceil(8) as u32).div_ceil(8), (g.out[2].div_ceil(4) as u32).div_ceil(8))
}

/// The weight gradient of the conv2d `g` from its output gradient and input: the chunked
/// backward-weight kernel, then an ordered sum over the chunks.
fn weight_grad(g: &Geo, simd: bool, grad: &Tensor, input: &Tensor) -> Result<Tensor> {
    let wn: usize = g.wt.iter().product();
    let npix = g.out[2] * g.out[3];
    let kd = g.wt[1] * g.wt[2] * g.wt[3];
    let kind = if dw3_applies(g) {
        WeightKernel::Dw3
    } else if dw4_applies(g) {
        WeightKernel::Dw4
    } else if ConvBackwardWeight::use_sg(g, simd) {
        WeightKernel::Sg
    } else {
        WeightKernel::Direct
    };
    let (chunk, nchunks) = if matches!(kind, WeightKernel::Dw3 | WeightKernel::Dw4) {
        // One chunk per invocation of the forward kernel's grid.
        let (gx, gy) = if kind == WeightKernel::Dw3 { dw3_groups(g) } else { dw4_groups(g) };
        (1, g.out[0] * (gx * 8 * gy * 8) as usize)
    } else if kind == WeightKernel::Sg {
        // GEMM tiles of 32 x 64; split the (sample, pixel / 4) range so that >= 16 workgroups run.
        let tiles = (g.wt[0] / g.spec.groups).div_ceil(32) * kd.div_ceil(64) * g.spec.groups;
        let total = g.out[0] * npix / 4;
        let want = 16usize.div_ceil(tiles).clamp(1, total.max(1));
        let chunk = total.div_ceil(want).max(1);
        (chunk, total.div_ceil(chunk).max(1))
    } else {
        let rows = g.out[0] * g.out[2];
        let nchunks = 4096usize.div_ceil(wn.max(1)).clamp(1, rows.max(1));
        let chunk = rows.div_ceil(nchunks);
        (chunk, rows.div_ceil(chunk.max(1)).max(1))
    };
    let k = ConvBackwardWeight { geo: g.clone(), chunk, nchunks, kind };
    let partial = Tensor::record(Rc::new(k), vec![grad.clone(), input.clone()], vec![nchunks, wn])?;
    partial.sum_dims(&[0], false)?.reshape(&g.wt)
}

struct ConvBackwardData {
    geo: Geo,
}

impl Kernel for ConvBackwardData {
    fn name(&self) -> &'static str {
        "conv2d_backward_data"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let n: usize = self.geo.x.iter().product();
        let dummy = ctx.temp(16);
        ctx.dispatch(
            self.name(),
            entries::conv2d::BACKWARD_DATA,
            &[],
            &[&ins[0], &ins[1], &dummy, out],
            &self.geo.params(),
            grid(n as u64, 64),
        )
    }
}

/// The weight-gradient kernels: the direct one, the subgroup implicit GEMM, the depthwise 3x3s'
/// and strips' over vec4 rows.
#[derive(Clone, Copy, PartialEq, Eq)]
enum WeightKernel {
    Direct,
    Sg,
    Dw3,
    Dw4,
}

struct ConvBackwardWeight {
    geo: Geo,
    chunk: usize,
    nchunks: usize,
    kind: WeightKernel,
}

impl ConvBackwardWeight {
    fn use_sg(g: &Geo, simd: bool) -> bool {
        // The subgroup kernel computes 32 output channels x 64 (cin, ky, kx) per workgroup: with
        // fewer than 1/8 of them used (depthwise, strips, the RGB stem) the direct kernel is faster.
        let used = (g.wt[0] / g.spec.groups).min(32) * (g.wt[1] * g.wt[2] * g.wt[3]).min(64);
        // the grid's z is groups x chunks (at most 16 chunks)
        simd && 8 * used >= 32 * 64 && (g.out[2] * g.out[3]).is_multiple_of(4) && g.spec.groups <= 4000
    }
}

impl Kernel for ConvBackwardWeight {
    fn name(&self) -> &'static str {
        "conv2d_backward_weight"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let wn: usize = self.geo.wt.iter().product();
        let p = Params { chunk: self.chunk as u32, nchunks: self.nchunks as u32, ..self.geo.params() };
        let dummy = ctx.temp(16);
        if matches!(self.kind, WeightKernel::Dw3 | WeightKernel::Dw4) {
            let g = &self.geo;
            let ((gx, gy), entry) = match self.kind {
                WeightKernel::Dw3 => (dw3_groups(g), entries::conv2d::BACKWARD_WEIGHT_DW3),
                _ => (dw4_groups(g), entries::conv2d::BACKWARD_WEIGHT_DW4),
            };
            let bufs = [&ins[1], &dummy, &dummy, out, &ins[1], &ins[0]];
            return ctx.dispatch(self.name(), entry, &[], &bufs, &p, [gx, gy, (g.out[0] * g.wt[0]) as u32]);
        }
        if self.kind == WeightKernel::Sg {
            let g = &self.geo;
            let kd = g.wt[1] * g.wt[2] * g.wt[3];
            let gv = ins[0].padded16();
            let groups = [(g.wt[0] / g.spec.groups).div_ceil(32) as u32, kd.div_ceil(64) as u32, (g.spec.groups * self.nchunks) as u32];
            let bufs = [&ins[1], &dummy, &dummy, out, &dummy, &gv];
            return ctx.dispatch(self.name(), entries::conv2d::BACKWARD_WEIGHT_SG, &[("COB", 1.0), ("HAS_BIAS", 0.0)], &bufs, &p, groups);
        }
        ctx.dispatch(
            self.name(),
            entries::conv2d::BACKWARD_WEIGHT,
            &[],
            &[&ins[0], &ins[1], &dummy, out],
            &p,
            grid((wn * self.nchunks) as u64, 64),
        )
    }
}

/// conv_transpose2d's forward is conv2d's input gradient; its backward reuses conv2d's forward
/// (for the input) and weight-gradient kernel (with the roles of input and gradient swapped).
struct ConvTranspose2d {
    /// The geometry of the conv2d whose input gradient this is: its `x` is our output.
    geo: Geo,
    bias: bool,
    simd: bool,
}

impl Kernel for ConvTranspose2d {
    fn name(&self) -> &'static str {
        "conv_transpose2d"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        ConvBackwardData { geo: self.geo.clone() }.encode(ctx, &ins[..2], out)?;
        if self.bias {
            // Bias along channels, in place after the data pass (same command stream, ordered).
            let g = &self.geo;
            let p = g.params();
            let dummy = ctx.temp(16);
            let n = g.x.iter().product::<usize>();
            ctx.dispatch(
                "conv_transpose2d",
                entries::conv2d::ADD_CHANNEL_BIAS,
                &[],
                &[out, &dummy, &ins[2], &dummy],
                &p,
                grid(n as u64, 64),
            )?;
        }
        Ok(())
    }
    fn backward(&self, inputs: &[Tensor], _: &Tensor, grad: &Tensor) -> Result<Vec<Option<Tensor>>> {
        let g = &self.geo;
        let s = g.spec;
        let gx = if inputs[0].requires_grad() {
            // With output_padding >= stride (allowed while below the dilation) the conv covers
            // extra rows or columns of the gradient that no input pixel reached: cropped.
            let x = inputs[0].shape();
            let full = grad.conv2d(&inputs[1], None, s.stride, Padding::Explicit(s.padding), s.dilation, s.groups)?;
            Some(full.slice(2, 0, x[2] as i64, 1)?.slice(3, 0, x[3] as i64, 1)?)
        } else {
            None
        };
        // conv2d's weight gradient with (output gradient, input) = (our input, our output gradient).
        let gw = if inputs[1].requires_grad() { Some(weight_grad(g, self.simd, &inputs[0], grad)?) } else { None };
        let mut out = vec![gx, gw];
        if self.bias {
            out.push(if inputs[2].requires_grad() { Some(grad.sum_dims(&[0, 2, 3], false)?) } else { None });
        }
        Ok(out)
    }
}

/// PyTorch's `padding` argument of conv2d.
#[derive(Debug, Clone, PartialEq)]
pub enum Padding {
    Explicit([usize; 2]),
    Same,
    Valid,
}

impl Tensor {
    /// torch.nn.functional.conv_transpose2d(input, weight, bias, stride, padding, output_padding,
    /// groups, dilation); weight is (Cin, Cout / groups, KH, KW).
    #[allow(clippy::too_many_arguments)]
    pub fn conv_transpose2d(
        &self,
        weight: &Tensor,
        bias: Option<&Tensor>,
        stride: [usize; 2],
        padding: [usize; 2],
        output_padding: [usize; 2],
        groups: usize,
        dilation: [usize; 2],
    ) -> Result<Tensor> {
        let op = "conv_transpose2d";
        if let Some(y) = super::unbatched(self, 4, |x| x.conv_transpose2d(weight, bias, stride, padding, output_padding, groups, dilation))?
        {
            return Ok(y);
        }
        let (x, w) = (self.shape(), weight.shape());
        if x.len() != 4 || w.len() != 4 {
            return shape_err(op, format!("input and weight must be 4-D, got {x:?} and {w:?}"));
        }
        if groups == 0 || x[1] % groups != 0 || w[0] != x[1] {
            return shape_err(
                op,
                format!("weight {w:?} must be (in_channels={}, out_channels / groups, KH, KW) with groups={groups} dividing it", x[1]),
            );
        }
        if stride.contains(&0) || dilation.contains(&0) {
            return arg_err(op, "stride and dilation must be positive");
        }
        for i in 0..2 {
            if output_padding[i] >= stride[i] && output_padding[i] >= dilation[i] {
                return arg_err(op, format!("output_padding {output_padding:?} must be smaller than stride or dilation"));
            }
        }
        let cout = w[1] * groups;
        if let Some(b) = bias {
            if b.shape() != [cout] {
                return shape_err(op, format!("bias {:?} for {cout} output channels", b.shape()));
            }
        }
        let size = |i: usize| {
            (x[2 + i] as i64 - 1) * stride[i] as i64 - 2 * padding[i] as i64
                + (dilation[i] * (w[2 + i] - 1)) as i64
                + output_padding[i] as i64
                + 1
        };
        let (oh, ow) = (size(0), size(1));
        if oh <= 0 || ow <= 0 {
            return shape_err(op, format!("output size ({oh}, {ow}) is not positive"));
        }
        let out = [x[0], cout, oh as usize, ow as usize];
        // The conv2d that maps `out`-shaped tensors to `x`-shaped ones.
        let geo = Geo {
            x: out,
            wt: [w[0], w[1], w[2], w[3]],
            out: [x[0], x[1], x[2], x[3]],
            spec: Conv2dSpec { stride, padding, dilation, groups },
        };
        super::check_rank(op, &out)?;
        // Stride 1: a convolution with the flipped weight, on the fast forward kernel.
        if let Some(y) = backward_data_as_conv(&geo, self, weight)? {
            return match bias {
                Some(b) => y.add(&b.reshape(&[cout, 1, 1])?),
                None => Ok(y),
            };
        }
        let mut inputs = vec![self.clone(), weight.clone()];
        inputs.extend(bias.cloned());
        let simd = self.device().simd_subgroups();
        Tensor::record(Rc::new(ConvTranspose2d { geo, bias: bias.is_some(), simd }), inputs, out.to_vec())
    }

    /// torch.nn.functional.conv2d(input, weight, bias, stride, padding, dilation, groups)
    pub fn conv2d(
        &self,
        weight: &Tensor,
        bias: Option<&Tensor>,
        stride: [usize; 2],
        padding: Padding,
        dilation: [usize; 2],
        groups: usize,
    ) -> Result<Tensor> {
        let op = "conv2d";
        if let Some(y) = super::unbatched(self, 4, |x| x.conv2d(weight, bias, stride, padding.clone(), dilation, groups))? {
            return Ok(y);
        }
        let (x, w) = (self.shape(), weight.shape());
        if x.len() != 4 {
            return shape_err(op, format!("input must be 4-D (N, C, H, W), got {x:?}"));
        }
        if w.len() != 4 {
            return shape_err(op, format!("weight must be 4-D (Cout, Cin/groups, KH, KW), got {w:?}"));
        }
        if groups == 0 || x[1] % groups != 0 || w[0] % groups != 0 {
            return arg_err(op, format!("groups={groups} must divide in_channels={} and out_channels={}", x[1], w[0]));
        }
        if w[1] * groups != x[1] {
            return shape_err(
                op,
                format!("weight {w:?} expects {} input channels with groups={groups}, input has {}", w[1] * groups, x[1]),
            );
        }
        if stride.contains(&0) || dilation.contains(&0) {
            return arg_err(op, "stride and dilation must be positive");
        }
        if let Some(b) = bias {
            if b.shape() != [w[0]] {
                return shape_err(op, format!("bias {:?} for {} output channels", b.shape(), w[0]));
            }
        }
        let mut input = self.clone();
        let pad = match padding {
            Padding::Explicit(p) => p,
            Padding::Valid => [0, 0],
            Padding::Same => {
                if stride != [1, 1] {
                    return arg_err(op, "padding='same' is not supported for strided convolutions");
                }
                // Total d (k - 1); an odd total puts the extra row/column at the end, as PyTorch does.
                let tot = [dilation[0] * (w[2] - 1), dilation[1] * (w[3] - 1)];
                if tot[0] % 2 == 1 || tot[1] % 2 == 1 {
                    input = input.to_dtype(DType::F32)?.pad(
                        &[0, (tot[1] % 2) as i64, 0, (tot[0] % 2) as i64],
                        super::PadMode::Constant,
                        0.0,
                    )?;
                }
                [tot[0] / 2, tot[1] / 2]
            }
        };
        let xs = input.shape().to_vec();
        let span = |i: usize, k: usize| (xs[2 + i] + 2 * pad[i]) as i64 - (dilation[i] * (k - 1) + 1) as i64;
        let (sh, sw) = (span(0, w[2]), span(1, w[3]));
        if sh < 0 || sw < 0 {
            return shape_err(op, format!("kernel {:?} (dilation {dilation:?}) is larger than the padded input {:?}", &w[2..], &xs[2..]));
        }
        let out = [xs[0], w[0], sh as usize / stride[0] + 1, sw as usize / stride[1] + 1];
        let geo = Geo {
            x: [xs[0], xs[1], xs[2], xs[3]],
            wt: [w[0], w[1], w[2], w[3]],
            out,
            spec: Conv2dSpec { stride, padding: pad, dilation, groups },
        };
        // The subgroup kernel needs the reduction Cin KH KW to be a multiple of 4; an RGB input
        // layer (3 x 3 x 3 = 27) would take the portable kernel, several times slower on CPUs.
        // Zero input channels (with zero weights) up to the next such Cin are exact and take it.
        let taps = w[2] * w[3];
        if self.device().simd_subgroups() && groups == 1 && taps > 1 && !(w[1] * taps).is_multiple_of(4) {
            let cp = (w[1]..w[1] + 4).find(|c| (c * taps).is_multiple_of(4)).expect("within 3 channels");
            let zeros = |t: &Tensor| t.to_dtype(DType::F32)?.pad(&[0, 0, 0, 0, 0, (cp - w[1]) as i64], super::PadMode::Constant, 0.0);
            return zeros(&input)?.conv2d(&zeros(weight)?, bias, stride, Padding::Explicit(pad), dilation, 1);
        }
        // A pointwise conv is a batched matmul: (Cout, Cin) @ (N, Cin, H W), on the tuned matmul.
        if w[2] == 1 && w[3] == 1 && stride == [1, 1] && pad == [0, 0] && groups == 1 {
            let y = weight.reshape(&[w[0], w[1]])?.matmul(&input.reshape(&[xs[0], xs[1], xs[2] * xs[3]])?)?;
            let y = match bias {
                Some(b) => y.add(&b.reshape(&[w[0], 1])?)?,
                None => y,
            };
            return y.reshape(&out);
        }
        let mut inputs = vec![input, weight.clone()];
        if let Some(b) = bias {
            inputs.push(b.clone());
        }
        super::check_rank(op, &out)?;
        // f16 storage runs on forward_sg_f16 when input and weight are both f16 and the subgroup
        // kernel applies (a pointwise conv went to matmul's f16 kernel above); else both are widened.
        let simd = self.device().simd_subgroups();
        let halves = inputs[0].dtype() == DType::F16 && inputs[1].dtype() == DType::F16;
        let f16 = halves && simd && (w[1] * w[2] * w[3]) % 4 == 0 && xs[0] * groups <= 65535;
        if !f16 {
            inputs[0] = inputs[0].to_dtype(DType::F32)?;
            inputs[1] = inputs[1].to_dtype(DType::F32)?;
        }
        self.device().count_flops(2.0 * (out.iter().product::<usize>() * w[1] * w[2] * w[3]) as f64);
        Tensor::record(Rc::new(Conv2d { geo, bias: bias.is_some(), simd, f16 }), inputs, out.to_vec())
    }
}
