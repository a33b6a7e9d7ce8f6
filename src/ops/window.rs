//! Sliding-window ops (shaders/window.wgsl) with PyTorch's semantics: avg_pool2d, max_pool2d,
//! adaptive_avg_pool2d, unfold; and pixel_shuffle / pixel_unshuffle, which are pure data movement
//! (reshape + permute). Every backward is a deterministic gather.
use crate::error::{arg_err, shape_err, Result};
use crate::gpu::{entries, Entry};
use crate::graph::{grid, BufView, EncodeCtx, Kernel};
use crate::tensor::Tensor;
use std::rc::Rc;

#[repr(C)]
#[derive(Clone, Copy, Default, bytemuck::Pod, bytemuck::Zeroable)]
struct Params {
    nc: u32,
    h: u32,
    w: u32,
    c: u32,
    oh: u32,
    ow: u32,
    kh: u32,
    kw: u32,
    sh: u32,
    sw: u32,
    ph: u32,
    pw: u32,
    dh: u32,
    dw: u32,
    flags: u32,
    divisor: u32,
}

#[derive(Clone, Copy, PartialEq, Debug)]
enum Kind {
    Avg,
    Max,
    Adaptive,
    Unfold,
}

impl Kind {
    fn name(self) -> &'static str {
        match self {
            Kind::Avg => "avg_pool2d",
            Kind::Max => "max_pool2d",
            Kind::Adaptive => "adaptive_avg_pool2d",
            Kind::Unfold => "unfold",
        }
    }
    fn entries(self) -> (Entry, Entry) {
        match self {
            Kind::Avg => (entries::window::AVG_FORWARD, entries::window::AVG_BACKWARD),
            Kind::Max => (entries::window::MAX_FORWARD, entries::window::MAX_BACKWARD),
            Kind::Adaptive => (entries::window::ADAPTIVE_FORWARD, entries::window::ADAPTIVE_BACKWARD),
            Kind::Unfold => (entries::window::UNFOLD_FORWARD, entries::window::UNFOLD_BACKWARD),
        }
    }
}

#[derive(Clone)]
struct Window {
    kind: Kind,
    x: [usize; 4],
    p: Params,
    out: Vec<usize>,
}

impl Kernel for Window {
    fn name(&self) -> &'static str {
        self.kind.name()
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let n: usize = self.out.iter().product();
        let d = ctx.temp(16);
        let rows = self.p.nc * self.p.kh * self.p.kw;
        if self.kind == Kind::Unfold && rows <= 65535 && self.p.oh <= 65535 {
            let groups = [self.p.ow.div_ceil(64), self.p.oh, rows];
            return ctx.dispatch(self.name(), entries::window::UNFOLD_FORWARD3, &[], &[&ins[0], out, &d], &self.p, groups);
        }
        ctx.dispatch(self.name(), self.kind.entries().0, &[], &[&ins[0], out, &d], &self.p, grid(n as u64, 64))
    }
    fn backward(&self, inputs: &[Tensor], _: &Tensor, grad: &Tensor) -> Result<Vec<Option<Tensor>>> {
        let ins = if self.kind == Kind::Max { vec![inputs[0].clone(), grad.clone()] } else { vec![grad.clone()] };
        Ok(vec![Some(Tensor::record(Rc::new(WindowBackward(self.clone())), ins, self.x.to_vec())?)])
    }
}

struct WindowBackward(Window);

impl Kernel for WindowBackward {
    fn name(&self) -> &'static str {
        "window_backward"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let w = &self.0;
        let n: usize = w.x.iter().product();
        let d = ctx.temp(16);
        let bufs: [&BufView; 3] = if w.kind == Kind::Max { [&ins[0], &ins[1], out] } else { [&ins[0], out, &d] };
        ctx.dispatch("window_backward", w.kind.entries().1, &[], &bufs, &w.p, grid(n as u64, 64))
    }
}

/// PyTorch's pooling_output_shape.
fn pooled(op: &str, n: usize, k: usize, s: usize, p: usize, d: usize, ceil: bool) -> Result<usize> {
    let span = n as i64 + 2 * p as i64 - (d * (k - 1)) as i64 - 1;
    if span < 0 {
        return shape_err(op, format!("kernel {k} (dilation {d}) does not fit input size {n} with padding {p}"));
    }
    let mut o = (span + if ceil { s as i64 - 1 } else { 0 }) / s as i64 + 1;
    if ceil && (o - 1) * s as i64 >= n as i64 + p as i64 {
        o -= 1;
    }
    Ok(o as usize)
}

#[allow(clippy::too_many_arguments)]
fn sliding(op: &str, x: [usize; 4], k: [usize; 2], s: [usize; 2], p: [usize; 2], d: [usize; 2], ceil: bool) -> Result<Params> {
    if k.contains(&0) || s.contains(&0) || d.contains(&0) {
        return arg_err(op, "kernel_size, stride and dilation must be positive");
    }
    // Pooling pads with the identity of its reduction, so PyTorch caps the padding; unfold does not.
    if op != "unfold" && (p[0] * 2 > k[0] || p[1] * 2 > k[1]) {
        return arg_err(op, format!("padding {p:?} should be at most half of kernel_size {k:?}"));
    }
    let oh = pooled(op, x[2], k[0], s[0], p[0], d[0], ceil)?;
    let ow = pooled(op, x[3], k[1], s[1], p[1], d[1], ceil)?;
    Ok(Params {
        nc: (x[0] * x[1]) as u32,
        h: x[2] as u32,
        w: x[3] as u32,
        c: x[1] as u32,
        oh: oh as u32,
        ow: ow as u32,
        kh: k[0] as u32,
        kw: k[1] as u32,
        sh: s[0] as u32,
        sw: s[1] as u32,
        ph: p[0] as u32,
        pw: p[1] as u32,
        dh: d[0] as u32,
        dw: d[1] as u32,
        ..Default::default()
    })
}

impl Tensor {
    fn window(&self, kind: Kind, x: [usize; 4], p: Params, out: Vec<usize>) -> Result<Tensor> {
        Tensor::record(Rc::new(Window { kind, x, p, out: out.clone() }), vec![self.clone()], out)
    }

    /// torch.nn.functional.avg_pool2d(input, kernel_size, stride=kernel_size, padding, ceil_mode,
    /// count_include_pad, divisor_override)
    pub fn avg_pool2d(
        &self,
        kernel_size: [usize; 2],
        stride: Option<[usize; 2]>,
        padding: [usize; 2],
        ceil_mode: bool,
        count_include_pad: bool,
        divisor_override: Option<usize>,
    ) -> Result<Tensor> {
        if let Some(y) =
            super::unbatched(self, 4, |x| x.avg_pool2d(kernel_size, stride, padding, ceil_mode, count_include_pad, divisor_override))?
        {
            return Ok(y);
        }
        let x = super::dims4("avg_pool2d", "input", self)?;
        let mut p = sliding("avg_pool2d", x, kernel_size, stride.unwrap_or(kernel_size), padding, [1, 1], ceil_mode)?;
        if divisor_override == Some(0) {
            return arg_err("avg_pool2d", "divisor_override must be non-zero");
        }
        p.flags = count_include_pad as u32 | if divisor_override.is_some() { 2 } else { 0 };
        p.divisor = divisor_override.unwrap_or(0) as u32;
        self.window(Kind::Avg, x, p, vec![x[0], x[1], p.oh as usize, p.ow as usize])
    }

    /// torch.nn.functional.max_pool2d(input, kernel_size, stride=kernel_size, padding, dilation, ceil_mode)
    pub fn max_pool2d(
        &self,
        kernel_size: [usize; 2],
        stride: Option<[usize; 2]>,
        padding: [usize; 2],
        dilation: [usize; 2],
        ceil_mode: bool,
    ) -> Result<Tensor> {
        if let Some(y) = super::unbatched(self, 4, |x| x.max_pool2d(kernel_size, stride, padding, dilation, ceil_mode))? {
            return Ok(y);
        }
        let x = super::dims4("max_pool2d", "input", self)?;
        let p = sliding("max_pool2d", x, kernel_size, stride.unwrap_or(kernel_size), padding, dilation, ceil_mode)?;
        self.window(Kind::Max, x, p, vec![x[0], x[1], p.oh as usize, p.ow as usize])
    }

    /// torch.nn.functional.adaptive_avg_pool2d(input, output_size)
    pub fn adaptive_avg_pool2d(&self, output_size: [usize; 2]) -> Result<Tensor> {
        if let Some(y) = super::unbatched(self, 4, |x| x.adaptive_avg_pool2d(output_size))? {
            return Ok(y);
        }
        let x = super::dims4("adaptive_avg_pool2d", "input", self)?;
        if output_size.contains(&0) || x[2] == 0 || x[3] == 0 {
            return shape_err("adaptive_avg_pool2d", format!("output_size {output_size:?} for input {x:?}"));
        }
        let p = Params {
            nc: (x[0] * x[1]) as u32,
            h: x[2] as u32,
            w: x[3] as u32,
            c: x[1] as u32,
            oh: output_size[0] as u32,
            ow: output_size[1] as u32,
            ..Default::default()
        };
        self.window(Kind::Adaptive, x, p, vec![x[0], x[1], output_size[0], output_size[1]])
    }

    /// torch.nn.functional.unfold(input, kernel_size, dilation, padding, stride): (N, C kh kw, L).
    pub fn unfold(&self, kernel_size: [usize; 2], dilation: [usize; 2], padding: [usize; 2], stride: [usize; 2]) -> Result<Tensor> {
        let x = super::dims4("unfold", "input", self)?;
        let p = sliding("unfold", x, kernel_size, stride, padding, dilation, false)?;
        let (oh, ow) = (p.oh as usize, p.ow as usize);
        self.window(Kind::Unfold, x, p, vec![x[0], x[1] * kernel_size[0] * kernel_size[1], oh * ow])
    }

    /// torch.nn.functional.pixel_shuffle(input, upscale_factor): (N, C r^2, H, W) -> (N, C, H r, W r).
    pub fn pixel_shuffle(&self, upscale_factor: usize) -> Result<Tensor> {
        let [n, c, h, w] = super::dims4("pixel_shuffle", "input", self)?;
        let r = upscale_factor;
        if r == 0 || c % (r * r) != 0 {
            return shape_err("pixel_shuffle", format!("{c} channels are not divisible by upscale_factor^2 = {}", r * r));
        }
        self.reshape(&[n, c / (r * r), r, r, h, w])?.permute(&[0, 1, 4, 2, 5, 3])?.reshape(&[n, c / (r * r), h * r, w * r])
    }

    /// torch.nn.functional.pixel_unshuffle(input, downscale_factor): the inverse of pixel_shuffle.
    pub fn pixel_unshuffle(&self, downscale_factor: usize) -> Result<Tensor> {
        let [n, c, h, w] = super::dims4("pixel_unshuffle", "input", self)?;
        let r = downscale_factor;
        if r == 0 || h % r != 0 || w % r != 0 {
            return shape_err("pixel_unshuffle", format!("spatial size {h}x{w} is not divisible by downscale_factor {r}"));
        }
        self.reshape(&[n, c, h / r, r, w / r, r])?.permute(&[0, 1, 3, 5, 2, 4])?.reshape(&[n, c * r * r, h / r, w / r])
    }
}
