//! group_norm, layer_norm, instance_norm (shaders/norm.wgsl) with PyTorch's semantics (biased
//! variance, eps inside the square root). One kernel family: the input is R rows of M elements,
//! each row S-element blocks of M / S affine channels.
use crate::error::{arg_err, shape_err, Result};
use crate::gpu::entries;
use crate::graph::{BufView, EncodeCtx, Epilogue, Kernel};
use crate::tensor::{numel, Tensor};
use std::rc::Rc;

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct Params {
    rows: u32,
    m: u32,
    s: u32,
    g: u32,
    chunk: u32,
    nchunks: u32,
    eps: f32,
    cpr: u32,
    sub: u32,
    kpc: u32,
    _pad: [u32; 2],
}

/// Elements a statistics invocation sums (a loop per lane): small enough that a batch of one
/// still spreads over every core, large enough that the combining pass stays short.
const PIECE: usize = 256;

#[derive(Clone, Copy)]
struct Layout {
    rows: usize,
    m: usize,
    s: usize,
    g: usize,
    eps: f32,
    has_w: bool,
    has_b: bool,
}

impl Layout {
    fn params(&self) -> Params {
        // Few rows: split each into chunks so that enough invocations run.
        let chunk = if self.rows < 1024 { PIECE.min(self.m) } else { self.m }.max(1);
        let sub = PIECE.min(self.s).max(1);
        Params {
            rows: self.rows as u32,
            m: self.m as u32,
            s: self.s as u32,
            g: self.g as u32,
            chunk: chunk as u32,
            nchunks: self.m.div_ceil(chunk).max(1) as u32,
            eps: self.eps,
            cpr: (self.m / self.s) as u32,
            sub: sub as u32,
            kpc: self.s.div_ceil(sub) as u32,
            _pad: [0; 2],
        }
    }
    fn consts(&self) -> [(&'static str, f64); 2] {
        [("HAS_W", self.has_w as u32 as f64), ("HAS_B", self.has_b as u32 as f64)]
    }
    /// Grid of `forward` and `backward` (workgroups of 256; for S > 1 each invocation does 4
    /// elements: forward_blocks, backward_blocks).
    fn forward_groups(&self) -> [u32; 3] {
        if self.s == 1 {
            let yz = crate::graph::grid(self.rows as u64, 1);
            [(self.m as u32).div_ceil(256), yz[0], yz[1]]
        } else {
            [(self.s as u32).div_ceil(1024), (self.m / self.s) as u32, self.rows as u32]
        }
    }
    /// Affine parameters: G groups x M / S channels.
    fn affine_len(&self) -> usize {
        self.g * (self.m / self.s)
    }
    /// The views of a backward pass over inputs (x, stats, [weight], grad y): the statistics,
    /// a dummy binding, the weight (the dummy without one), grad y, and room for the backward's
    /// row means (rows, 2).
    fn backward_views(&self, ctx: &mut EncodeCtx, ins: &[BufView]) -> [BufView; 5] {
        let d = ctx.temp(16);
        let means = ctx.temp(self.rows as u64 * 8);
        let (w, gy) = if self.has_w { (ins[2].clone(), ins[3].clone()) } else { (d.clone(), ins[2].clone()) };
        [ins[1].clone(), d, w, gy, means]
    }
}

/// The statistics (rows, 2) = (mean, rstd) of a norm's input: Welford per chunk, then Chan's
/// combination in chunk order. Recorded without a gradient: the norm's backward accounts for them.
struct NormStats {
    l: Layout,
}

impl Kernel for NormStats {
    fn name(&self) -> &'static str {
        "norm_stats"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let p = self.l.params();
        let partial = ctx.temp(p.rows as u64 * p.nchunks as u64 * 12);
        let d = ctx.temp(16);
        let c = self.l.consts();
        let n = p.rows as u64 * p.nchunks as u64;
        if self.l.m.is_multiple_of(4) {
            let b = [&ins[0], &d, &d, &d, &partial, &d, &ins[0]];
            ctx.dispatch("norm_stats", entries::norm::STATS4, &c, &b, &p, crate::graph::grid(n, 64))?;
        } else {
            ctx.dispatch("norm_stats", entries::norm::STATS, &c, &[&ins[0], &d, &d, &d, &partial], &p, crate::graph::grid(n, 64))?;
        }
        ctx.dispatch(
            "norm_stats",
            entries::norm::STATS_COMBINE,
            &c,
            &[&partial, &d, &d, &d, out],
            &p,
            crate::graph::grid(p.rows as u64, 64),
        )
    }
}

fn check_elementwise(op: &str, l: &Layout) -> Result<()> {
    if l.s > 1 && (l.rows > 65535 || l.m / l.s > 65535 || l.s > 65535 * 64) {
        return shape_err(op, format!("{} rows of {} channels is over the 65535 grid limit", l.rows, l.m / l.s));
    }
    Ok(())
}

struct Norm {
    name: &'static str,
    l: Layout,
    /// An activation applied before the store (`Kernel::with_epilogue`; inference only).
    act: Option<Epilogue>,
}

impl Kernel for Norm {
    fn name(&self) -> &'static str {
        self.name
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let l = &self.l;
        let d = ctx.temp(16);
        let w = if l.has_w { &ins[2] } else { &d };
        let b = if l.has_b { &ins[2 + l.has_w as usize] } else { &d };
        let [hw, hb] = l.consts();
        let [act, slope] = Epilogue::constants(self.act);
        let c = [hw, hb, act, slope];
        if l.s == 1 {
            return ctx.dispatch(self.name, entries::norm::FORWARD, &c, &[&ins[0], &ins[1], w, b, out], &l.params(), l.forward_groups());
        }
        if l.s.is_multiple_of(4) {
            // Channel blocks of whole vec4s: x and y through vec4 views (bindings 7 and 8).
            let groups = [(l.s as u32 / 4).div_ceil(1024), (l.m / l.s) as u32, l.rows as u32];
            return ctx.dispatch(
                self.name,
                entries::norm::FORWARD_BLOCKS4,
                &c,
                &[&ins[0], &ins[1], w, b, out, &d, &ins[0], out],
                &l.params(),
                groups,
            );
        }
        ctx.dispatch(self.name, entries::norm::FORWARD_BLOCKS, &c, &[&ins[0], &ins[1], w, b, out], &l.params(), l.forward_groups())
    }
    fn with_epilogue(&self, e: Epilogue) -> Option<Rc<dyn Kernel>> {
        match self.act {
            None => Some(Rc::new(Norm { name: self.name, l: self.l, act: Some(e) })),
            Some(_) => None,
        }
    }
    fn backward(&self, inputs: &[Tensor], _: &Tensor, grad: &Tensor) -> Result<Vec<Option<Tensor>>> {
        // inputs: x, the statistics (no gradient: the formulas below account for them), [weight], [bias].
        let l = self.l;
        if self.act.is_some() {
            return Err(crate::error::Error::Device(format!("internal: {} with a fused activation has no backward", self.name)));
        }
        let (x, stats) = (&inputs[0], &inputs[1]);
        if l.s > 1 && x.requires_grad() {
            return NormBackwardBlocks::record(l, inputs, grad);
        }
        let mut out = Vec::new();
        out.push(if x.requires_grad() {
            let mut ins = vec![x.clone(), stats.clone()];
            if l.has_w {
                ins.push(inputs[2].clone());
            }
            ins.push(grad.clone());
            Some(Tensor::record(Rc::new(NormBackward { l }), ins, x.shape().to_vec())?)
        } else {
            None
        });
        out.push(None);
        if l.has_w || l.has_b {
            let np = l.affine_len();
            let both = Tensor::record(Rc::new(NormAffineBackward { l }), vec![x.clone(), stats.clone(), grad.clone()], vec![2, np])?;
            if l.has_w {
                out.push(Some(both.slice(0, 0, 1, 1)?.reshape(inputs[2].shape())?));
            }
            if l.has_b {
                let b = &inputs[2 + l.has_w as usize];
                out.push(Some(both.slice(0, 1, 2, 1)?.reshape(b.shape())?));
            }
        }
        Ok(out)
    }
}

/// The input gradient for S == 1 (layer norm); S > 1 takes `NormBackwardBlocks`.
struct NormBackward {
    l: Layout,
}

impl Kernel for NormBackward {
    fn name(&self) -> &'static str {
        "norm_backward"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let l = &self.l;
        let (p, c) = (l.params(), l.consts());
        let [stats, d, w, gy, means] = l.backward_views(ctx, ins);
        let partial = ctx.temp(p.rows as u64 * p.nchunks as u64 * 8);
        let n = p.rows as u64 * p.nchunks as u64;
        ctx.dispatch(
            "norm_backward",
            entries::norm::BACKWARD_STATS,
            &c,
            &[&ins[0], &stats, &w, &gy, &partial],
            &p,
            crate::graph::grid(n, 64),
        )?;
        ctx.dispatch(
            "norm_backward",
            entries::norm::BACKWARD_COMBINE,
            &c,
            &[&partial, &d, &d, &d, &means],
            &p,
            crate::graph::grid(p.rows as u64, 64),
        )?;
        ctx.dispatch("norm_backward", entries::norm::BACKWARD, &c, &[&ins[0], &stats, &w, &gy, out, &means], &p, l.forward_groups())
    }
}

/// The backward for S > 1 in one kernel: input gradient and affine gradients from one pass of
/// per-channel sums, the statistics computed once. The result is one flat tensor (grad x, padded
/// to the binding alignment, then grad weight and grad bias), returned as views.
struct NormBackwardBlocks {
    l: Layout,
    /// Elements of x, rounded up so that the affine part starts on an aligned offset.
    at: usize,
}

impl NormBackwardBlocks {
    fn record(l: Layout, inputs: &[Tensor], grad: &Tensor) -> Result<Vec<Option<Tensor>>> {
        let x = &inputs[0];
        let align = (x.device().limits().min_storage_buffer_offset_alignment as usize / 4).max(4);
        let at = x.numel().next_multiple_of(align);
        let np = l.affine_len();
        let affine = l.has_w || l.has_b;
        let mut ins = vec![x.clone(), inputs[1].clone()];
        if l.has_w {
            ins.push(inputs[2].clone());
        }
        ins.push(grad.clone());
        let total = if affine { at + 2 * np } else { x.numel() };
        let flat = Tensor::record(Rc::new(NormBackwardBlocks { l, at }), ins, vec![total])?;
        // x, the statistics (none: see Norm::backward), [weight], [bias]
        let mut out = vec![Some(flat.slice(0, 0, x.numel() as i64, 1)?.reshape(x.shape())?), None];
        if l.has_w {
            out.push(Some(flat.slice(0, at as i64, (at + np) as i64, 1)?.reshape(inputs[2].shape())?));
        }
        if l.has_b {
            let b = &inputs[2 + l.has_w as usize];
            out.push(Some(flat.slice(0, (at + np) as i64, (at + 2 * np) as i64, 1)?.reshape(b.shape())?));
        }
        Ok(out)
    }
}

impl Kernel for NormBackwardBlocks {
    fn name(&self) -> &'static str {
        "norm_backward"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let l = &self.l;
        let (p, c) = (l.params(), l.consts());
        let [stats, d, w, gy, means] = l.backward_views(ctx, ins);
        let np = l.affine_len();
        let n = p.rows as u64 * p.cpr as u64 * p.kpc as u64;
        let partial = ctx.temp(n * 8);
        let blocks = crate::graph::grid(n, 64);
        ctx.dispatch("norm_backward", entries::norm::BACKWARD_STATS_CHANNELS, &c, &[&ins[0], &stats, &d, &gy, &partial], &p, blocks)?;
        let rows = crate::graph::grid(p.rows as u64, 64);
        ctx.dispatch("norm_backward", entries::norm::BACKWARD_COMBINE_CHANNELS, &c, &[&partial, &d, &w, &d, &means], &p, rows)?;
        let gx = out.window(0, 4 * (l.rows * l.m) as u64);
        if l.has_w || l.has_b {
            let affine = out.window(4 * self.at as u64, 8 * np as u64);
            let groups = crate::graph::grid(np as u64, 64);
            ctx.dispatch("norm_backward", entries::norm::BACKWARD_AFFINE_CHANNELS, &c, &[&partial, &d, &d, &d, &affine], &p, groups)?;
        }
        ctx.dispatch("norm_backward", entries::norm::BACKWARD_BLOCKS, &c, &[&ins[0], &stats, &w, &gy, &gx, &means], &p, l.forward_groups())
    }
}

struct NormAffineBackward {
    l: Layout,
}

impl Kernel for NormAffineBackward {
    fn name(&self) -> &'static str {
        "norm_affine_backward"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let l = &self.l;
        let d = ctx.temp(16);
        let np = l.affine_len();
        ctx.dispatch(
            "norm_affine_backward",
            entries::norm::BACKWARD_AFFINE,
            &l.consts(),
            &[&ins[0], &ins[1], &d, &ins[2], out],
            &l.params(),
            crate::graph::grid(np as u64, 64),
        )
    }
}

fn record_norm(
    name: &'static str,
    x: &Tensor,
    l: Layout,
    weight: Option<&Tensor>,
    bias: Option<&Tensor>,
    affine_shape: &[usize],
) -> Result<Tensor> {
    if !(l.eps.is_finite() && l.eps >= 0.0) {
        return arg_err(name, format!("eps must be a non-negative number, got {}", l.eps));
    }
    for (what, t) in [("weight", weight), ("bias", bias)] {
        if let Some(t) = t {
            if t.shape() != affine_shape {
                return shape_err(name, format!("{what} has shape {:?}, expected {affine_shape:?}", t.shape()));
            }
        }
    }
    check_elementwise(name, &l)?;
    let l = Layout { has_w: weight.is_some(), has_b: bias.is_some(), ..l };
    // The statistics are a tensor of their own, kept for the backward instead of recomputed.
    let stats = x.device().no_grad(|| Tensor::record(Rc::new(NormStats { l }), vec![x.clone()], vec![l.rows, 2]))?;
    let mut ins = vec![x.clone(), stats];
    ins.extend(weight.cloned());
    ins.extend(bias.cloned());
    Tensor::record(Rc::new(Norm { name, l, act: None }), ins, x.shape().to_vec())
}

impl Tensor {
    /// torch.nn.functional.group_norm(input, num_groups, weight, bias, eps)
    pub fn group_norm(&self, num_groups: usize, weight: Option<&Tensor>, bias: Option<&Tensor>, eps: f32) -> Result<Tensor> {
        let x = self.shape();
        if x.len() < 2 {
            return shape_err("group_norm", format!("input must be (N, C, *), got {x:?}"));
        }
        if num_groups == 0 || !x[1].is_multiple_of(num_groups) {
            return arg_err("group_norm", format!("num_groups={num_groups} must divide the {} channels", x[1]));
        }
        let s = numel(&x[2..]);
        let l = Layout { rows: x[0] * num_groups, m: x[1] / num_groups * s, s: s.max(1), g: num_groups, eps, has_w: false, has_b: false };
        if s == 0 {
            return shape_err("group_norm", format!("input {x:?} has no elements per channel"));
        }
        record_norm("group_norm", self, l, weight, bias, &[x[1]])
    }

    /// torch.nn.functional.instance_norm with use_input_stats=True (statistics per sample and channel).
    pub fn instance_norm(&self, weight: Option<&Tensor>, bias: Option<&Tensor>, eps: f32) -> Result<Tensor> {
        if self.rank() < 3 {
            return shape_err("instance_norm", format!("input must be (N, C, *spatial), got {:?}", self.shape()));
        }
        let c = self.shape()[1];
        self.group_norm(c, weight, bias, eps).map_err(|e| match e {
            crate::Error::Shape { msg, .. } => crate::Error::Shape { op: "instance_norm".into(), msg },
            other => other,
        })
    }

    /// torch.nn.functional.layer_norm(input, normalized_shape, weight, bias, eps)
    pub fn layer_norm(&self, normalized_shape: &[usize], weight: Option<&Tensor>, bias: Option<&Tensor>, eps: f32) -> Result<Tensor> {
        let x = self.shape();
        let k = normalized_shape.len();
        if k == 0 || k > x.len() || x[x.len() - k..] != *normalized_shape {
            return shape_err("layer_norm", format!("normalized_shape {normalized_shape:?} is not the trailing shape of input {x:?}"));
        }
        let m = numel(normalized_shape);
        if m == 0 {
            return shape_err("layer_norm", "normalized_shape has no elements");
        }
        let l = Layout { rows: self.numel() / m, m, s: 1, g: 1, eps, has_w: false, has_b: false };
        record_norm("layer_norm", self, l, weight, bias, normalized_shape)
    }
}

impl Tensor {
    /// torch.nn.functional.batch_norm(input, running_mean, running_var, weight, bias, training,
    /// momentum, eps) over (N, C, *). Returns the output and, in training mode, the updated running
    /// statistics (PyTorch updates them in place: mean with the batch mean, var with the unbiased
    /// batch variance, both by `momentum`); in eval mode they are returned unchanged.
    #[allow(clippy::too_many_arguments)]
    pub fn batch_norm(
        &self,
        running_mean: Option<&Tensor>,
        running_var: Option<&Tensor>,
        weight: Option<&Tensor>,
        bias: Option<&Tensor>,
        training: bool,
        momentum: f32,
        eps: f32,
    ) -> Result<(Tensor, Option<Tensor>, Option<Tensor>)> {
        let op = "batch_norm";
        let x = self.shape().to_vec();
        if x.len() < 2 {
            return shape_err(op, format!("input must be (N, C, *), got {x:?}"));
        }
        let c = x[1];
        for (what, t) in [("running_mean", running_mean), ("running_var", running_var), ("weight", weight), ("bias", bias)] {
            if let Some(t) = t {
                if t.shape() != [c] {
                    return shape_err(op, format!("{what} has shape {:?}, expected [{c}]", t.shape()));
                }
            }
        }
        let per_channel = |t: &Tensor| -> Result<Tensor> {
            let mut s = vec![1; x.len()];
            s[1] = c;
            t.reshape(&s)
        };
        if !training {
            let (Some(rm), Some(rv)) = (running_mean, running_var) else {
                return arg_err(op, "eval mode needs running_mean and running_var");
            };
            let mut y = self.sub(&per_channel(rm)?)?.div(&per_channel(rv)?.add_scalar(eps)?.sqrt()?)?;
            if let Some(w) = weight {
                y = y.mul(&per_channel(w)?)?;
            }
            if let Some(b) = bias {
                y = y.add(&per_channel(b)?)?;
            }
            return Ok((y, running_mean.cloned(), running_var.cloned()));
        }
        let count = self.numel() / c.max(1);
        if count <= 1 {
            return shape_err(op, format!("expected more than 1 value per channel when training, got input {x:?}"));
        }
        // Channels first, so that each channel is one contiguous row of the norm kernels.
        let xt = self.transpose(0, 1)?.reshape(&[c, count])?;
        let l = Layout { rows: c, m: count, s: count, g: c, eps, has_w: false, has_b: false };
        let yt = record_norm(op, &xt, l, weight, bias, &[c])?;
        let mut tshape = x.clone();
        tshape.swap(0, 1);
        let y = yt.reshape(&tshape)?.transpose(0, 1)?;
        let (mut rm, mut rv) = (None, None);
        if running_mean.is_some() || running_var.is_some() {
            let stats = self.device().no_grad(|| -> Result<(Tensor, Tensor)> {
                let mean = xt.mean_dims(&[1], false)?;
                let var = xt.sub(&mean.reshape(&[c, 1])?)?.pow_scalar(2.0)?.sum_dims(&[1], false)?.mul_scalar(1.0 / (count - 1) as f32)?;
                Ok((mean, var))
            })?;
            let upd = |old: &Tensor, new: &Tensor| -> Result<Tensor> {
                self.device().no_grad(|| old.mul_scalar(1.0 - momentum)?.add(&new.mul_scalar(momentum)?))
            };
            rm = running_mean.map(|t| upd(t, &stats.0)).transpose()?;
            rv = running_var.map(|t| upd(t, &stats.1)).transpose()?;
        }
        Ok((y, rm, rv))
    }
}
