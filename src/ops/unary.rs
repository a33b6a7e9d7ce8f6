//! Elementwise unary ops (shaders/unary.wgsl). Large tensors are processed in windows of at most
//! max_storage_buffer_binding_size, so they work past the binding limit.
use crate::error::{arg_err, Result};
use crate::gpu::{entries, Entry};
use crate::graph::{grid, BufView, EncodeCtx, Epilogue, Kernel};
use crate::tensor::Tensor;
use std::rc::Rc;

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum UnaryOp {
    Neg,
    Relu,
    Relu6,
    LeakyRelu {
        negative_slope: f32,
    },
    /// GELU with the exact erf form (`approximate='none'`).
    Gelu,
    /// GELU with the tanh approximation (`approximate='tanh'`).
    GeluTanh,
    Silu,
    Sigmoid,
    Tanh,
    Exp,
    Log,
    Sqrt,
    Pow {
        exponent: f32,
    },
    Clamp {
        min: f32,
        max: f32,
    },
    Abs,
    /// torch.round: to the nearest whole number, halves to even; zero gradient.
    Round,
    /// alpha * x + beta (scalar multiply and add).
    Affine {
        alpha: f32,
        beta: f32,
    },
}

impl UnaryOp {
    fn code(self) -> (u32, f32, f32) {
        use UnaryOp::*;
        match self {
            Neg => (0, 0.0, 0.0),
            Relu => (1, 0.0, 0.0),
            Relu6 => (2, 0.0, 0.0),
            LeakyRelu { negative_slope } => (3, negative_slope, 0.0),
            Gelu => (4, 0.0, 0.0),
            GeluTanh => (5, 0.0, 0.0),
            Silu => (6, 0.0, 0.0),
            Sigmoid => (7, 0.0, 0.0),
            Tanh => (8, 0.0, 0.0),
            Exp => (9, 0.0, 0.0),
            Log => (10, 0.0, 0.0),
            Sqrt => (11, 0.0, 0.0),
            Pow { exponent } => (12, exponent, 0.0),
            Clamp { min, max } => (13, min, max),
            Abs => (14, 0.0, 0.0),
            Affine { alpha, beta } => (15, alpha, beta),
            Round => (16, 0.0, 0.0),
        }
    }

    /// The activations another kernel may apply before its store (the prelude's `activation`).
    pub(crate) fn epilogue(self) -> Option<Epilogue> {
        let (code, alpha, _) = self.code();
        matches!(self, UnaryOp::Relu | UnaryOp::Relu6 | UnaryOp::LeakyRelu { .. } | UnaryOp::Silu).then_some(Epilogue { code, alpha })
    }

    pub fn name(self) -> &'static str {
        use UnaryOp::*;
        match self {
            Neg => "neg",
            Relu => "relu",
            Relu6 => "relu6",
            LeakyRelu { .. } => "leaky_relu",
            Gelu | GeluTanh => "gelu",
            Silu => "silu",
            Sigmoid => "sigmoid",
            Tanh => "tanh",
            Exp => "exp",
            Log => "log",
            Sqrt => "sqrt",
            Pow { .. } => "pow",
            Clamp { .. } => "clamp",
            Abs => "abs",
            Affine { .. } => "affine",
            Round => "round",
        }
    }
}

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct Params {
    n: u32,
    alpha: f32,
    beta: f32,
    pad: u32,
}

/// Splits `n` f32 elements into windows that fit one binding and start on an aligned offset.
pub(crate) fn windows(ctx: &EncodeCtx, n: u64) -> Vec<(u64, u64)> {
    let align_el = ctx.offset_alignment().max(4) / 4;
    let max_el = (ctx.max_binding() / 4) / align_el * align_el;
    let mut out = Vec::new();
    let mut start = 0;
    while start < n || (n == 0 && out.is_empty()) {
        let len = (n - start).min(max_el);
        out.push((start, len));
        start += len;
        if n == 0 {
            break;
        }
    }
    out
}

/// Records an elementwise kernel over `n` f32 elements of same-shaped `bufs` (the output last),
/// in windows that fit one binding: the `vec4` entry where a window is whole vec4s on 16-byte
/// aligned views, else the scalar one. `params` gives a window's uniform from its length.
#[allow(clippy::too_many_arguments)]
pub(crate) fn elementwise<P: bytemuck::Pod>(
    ctx: &mut EncodeCtx,
    label: &'static str,
    [scalar, vec4]: [Entry; 2],
    constants: &[(&'static str, f64)],
    bufs: &[&BufView],
    n: u64,
    params: impl Fn(u64) -> P,
) -> Result<()> {
    for (s, len) in windows(ctx, n) {
        let (o, b) = (s * 4, (len * 4).max(4));
        let views: Vec<BufView> = bufs.iter().map(|v| v.window(o, b)).collect();
        let refs: Vec<&BufView> = views.iter().collect();
        let wide = len.is_multiple_of(4) && views.iter().all(|v| v.offset.is_multiple_of(16));
        let (entry, groups) = if wide { (vec4, grid(len / 4, 256)) } else { (scalar, grid(len, 256)) };
        ctx.dispatch(label, entry, constants, &refs, &params(len), groups)?;
    }
    Ok(())
}

struct Unary {
    op: UnaryOp,
    n: usize,
}

impl Kernel for Unary {
    fn name(&self) -> &'static str {
        self.op.name()
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let (code, alpha, beta) = self.op.code();
        let entries = [entries::unary::FORWARD, entries::unary::FORWARD_VEC4];
        elementwise(ctx, self.name(), entries, &[("OP", code as f64)], &[&ins[0], out], self.n as u64, |len| Params {
            n: len as u32,
            alpha,
            beta,
            pad: 0,
        })
    }
    fn backward(&self, inputs: &[Tensor], _: &Tensor, grad: &Tensor) -> Result<Vec<Option<Tensor>>> {
        let k = Rc::new(UnaryBackward { op: self.op, n: self.n });
        Ok(vec![Some(Tensor::record(k, vec![inputs[0].clone(), grad.clone()], inputs[0].shape().to_vec())?)])
    }
}

/// gx = gy * f'(x): its own kernel (the `backward` entry point), itself differentiable only to
/// first order.
struct UnaryBackward {
    op: UnaryOp,
    n: usize,
}

impl Kernel for UnaryBackward {
    fn name(&self) -> &'static str {
        "unary_backward"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let (code, alpha, beta) = self.op.code();
        let entries = [entries::unary::BACKWARD, entries::unary::BACKWARD_VEC4];
        elementwise(ctx, "unary_backward", entries, &[("OP", code as f64)], &[&ins[0], &ins[1], out], self.n as u64, |len| Params {
            n: len as u32,
            alpha,
            beta,
            pad: 0,
        })
    }
}

impl Tensor {
    pub fn unary(&self, op: UnaryOp) -> Result<Tensor> {
        super::check_rank(op.name(), self.shape())?;
        if let Some(t) = op.epilogue().map(|e| self.fused_epilogue(e)).transpose()?.flatten() {
            return Ok(t);
        }
        Tensor::record(Rc::new(Unary { op, n: self.numel() }), vec![self.clone()], self.shape().to_vec())
    }
    pub fn neg(&self) -> Result<Tensor> {
        self.unary(UnaryOp::Neg)
    }
    pub fn relu(&self) -> Result<Tensor> {
        self.unary(UnaryOp::Relu)
    }
    pub fn relu6(&self) -> Result<Tensor> {
        self.unary(UnaryOp::Relu6)
    }
    pub fn leaky_relu(&self, negative_slope: f32) -> Result<Tensor> {
        self.unary(UnaryOp::LeakyRelu { negative_slope })
    }
    /// `approximate` is "none" or "tanh", as in torch.nn.functional.gelu.
    pub fn gelu(&self, approximate: &str) -> Result<Tensor> {
        match approximate {
            "none" => self.unary(UnaryOp::Gelu),
            "tanh" => self.unary(UnaryOp::GeluTanh),
            other => arg_err("gelu", format!("approximate must be 'none' or 'tanh', got '{other}'")),
        }
    }
    pub fn silu(&self) -> Result<Tensor> {
        self.unary(UnaryOp::Silu)
    }
    pub fn sigmoid(&self) -> Result<Tensor> {
        self.unary(UnaryOp::Sigmoid)
    }
    pub fn tanh(&self) -> Result<Tensor> {
        self.unary(UnaryOp::Tanh)
    }
    pub fn exp(&self) -> Result<Tensor> {
        self.unary(UnaryOp::Exp)
    }
    pub fn log(&self) -> Result<Tensor> {
        self.unary(UnaryOp::Log)
    }
    pub fn sqrt(&self) -> Result<Tensor> {
        self.unary(UnaryOp::Sqrt)
    }
    pub fn abs(&self) -> Result<Tensor> {
        self.unary(UnaryOp::Abs)
    }
    pub fn round(&self) -> Result<Tensor> {
        self.unary(UnaryOp::Round)
    }
    /// Elementwise power with a scalar exponent (torch.pow(input, exponent: float)).
    pub fn pow_scalar(&self, exponent: f32) -> Result<Tensor> {
        self.unary(UnaryOp::Pow { exponent })
    }
    /// torch.clamp(input, min, max); a missing bound is None.
    pub fn clamp(&self, min: Option<f32>, max: Option<f32>) -> Result<Tensor> {
        if min.is_none() && max.is_none() {
            return arg_err("clamp", "at least one of min or max must be given");
        }
        self.unary(UnaryOp::Clamp { min: min.unwrap_or(f32::MIN), max: max.unwrap_or(f32::MAX) })
    }
    pub fn mul_scalar(&self, s: f32) -> Result<Tensor> {
        self.unary(UnaryOp::Affine { alpha: s, beta: 0.0 })
    }
    pub fn add_scalar(&self, s: f32) -> Result<Tensor> {
        self.unary(UnaryOp::Affine { alpha: 1.0, beta: s })
    }
    /// 0 up to `start`, `height` from `end` on, linear in between (`end` < `start` ramps down):
    /// clamp((x - start) / (end - start), 0, 1) * height in two dispatches (one affine, one
    /// clamp). Not a PyTorch op: the soft gates of the matching step and the planar normals.
    pub fn ramp(&self, start: f32, end: f32, height: f32) -> Result<Tensor> {
        if !(start.is_finite() && end.is_finite() && height.is_finite() && start != end) {
            return arg_err("ramp", format!("start and end must be finite and differ, height finite; got {start}, {end}, {height}"));
        }
        let alpha = height / (end - start);
        self.unary(UnaryOp::Affine { alpha, beta: -start * alpha })?.clamp(Some(height.min(0.0)), Some(height.max(0.0)))
    }
}
