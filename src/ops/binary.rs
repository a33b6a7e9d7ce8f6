//! Elementwise binary ops with PyTorch broadcasting (shaders/binary.wgsl). The backward computes
//! grad * df on the output's grid and sums it onto each input's shape with the reduce kernels; for
//! shapes over 3 coalesced dims one kernel sums each gradient element over its broadcast dims.
use super::{check_rank, pack8};
use crate::error::{shape_err, Result};
use crate::gpu::entries;
use crate::graph::{grid, BufView, EncodeCtx, Kernel};
use crate::tensor::{strides, Tensor};
use std::rc::Rc;

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BinaryOp {
    /// input + alpha * other
    Add {
        alpha: f32,
    },
    /// input - alpha * other
    Sub {
        alpha: f32,
    },
    Mul,
    Div,
    Pow,
    Maximum,
    Minimum,
    /// 1.0 where equal, else 0.0 (no gradient).
    Eq,
}

impl BinaryOp {
    fn code(self) -> (u32, f32) {
        match self {
            BinaryOp::Add { alpha } => (0, alpha),
            BinaryOp::Sub { alpha } => (1, alpha),
            BinaryOp::Mul => (2, 1.0),
            BinaryOp::Div => (3, 1.0),
            BinaryOp::Pow => (4, 1.0),
            BinaryOp::Maximum => (5, 1.0),
            BinaryOp::Minimum => (6, 1.0),
            BinaryOp::Eq => (7, 1.0),
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            BinaryOp::Add { .. } => "add",
            BinaryOp::Sub { .. } => "sub",
            BinaryOp::Mul => "mul",
            BinaryOp::Div => "div",
            BinaryOp::Pow => "pow",
            BinaryOp::Maximum => "maximum",
            BinaryOp::Minimum => "minimum",
            BinaryOp::Eq => "eq",
        }
    }
}

/// The broadcast shape of two shapes (numpy/PyTorch rules), or an error naming both.
pub fn broadcast_shape(op: &str, a: &[usize], b: &[usize]) -> Result<Vec<usize>> {
    let r = a.len().max(b.len());
    let mut out = vec![0; r];
    for i in 0..r {
        let da = if i + a.len() >= r { a[i + a.len() - r] } else { 1 };
        let db = if i + b.len() >= r { b[i + b.len() - r] } else { 1 };
        out[i] = if da == db || db == 1 {
            da
        } else if da == 1 {
            db
        } else {
            return shape_err(op, format!("shapes {a:?} and {b:?} do not broadcast (dim {i}: {da} vs {db})"));
        };
    }
    Ok(out)
}

/// Strides of `shape` aligned to the rank of `out`, 0 on broadcast dims.
pub(crate) fn broadcast_strides(shape: &[usize], out: &[usize]) -> Vec<usize> {
    let r = out.len();
    let s = strides(shape);
    (0..r)
        .map(|i| {
            if i + shape.len() < r {
                0
            } else {
                let j = i + shape.len() - r;
                if shape[j] == 1 && out[i] != 1 {
                    0
                } else {
                    s[j]
                }
            }
        })
        .collect()
}

pub(crate) fn aligned_shape(shape: &[usize], rank: usize) -> Vec<usize> {
    let mut v = vec![1; rank - shape.len()];
    v.extend_from_slice(shape);
    v
}

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct Params {
    n: u32,
    rank: u32,
    which: u32,
    alpha: f32,
    shape: [u32; 8],
    sa: [u32; 8],
    sb: [u32; 8],
    tshape: [u32; 8],
}

struct Binary {
    op: BinaryOp,
    a: Vec<usize>,
    b: Vec<usize>,
    out: Vec<usize>,
}

impl Binary {
    fn params(&self, n: usize, which: u32, tshape: &[usize]) -> Params {
        Params {
            n: n as u32,
            rank: self.out.len() as u32,
            which,
            alpha: self.op.code().1,
            shape: pack8(&self.out),
            sa: pack8(&broadcast_strides(&self.a, &self.out)),
            sb: pack8(&broadcast_strides(&self.b, &self.out)),
            tshape: pack8(&aligned_shape(tshape, self.out.len())),
        }
    }
    fn same(&self) -> bool {
        self.a == self.out && self.b == self.out
    }
    /// Parameters and workgroups of the 3-D grid entries (forward3, backward3): the output's dims
    /// that are contiguous for both inputs coalesced, at most 3 of them, coordinates from the grid.
    /// None when they do not fit.
    fn grid3(&self, which: u32) -> Option<(Params, [u32; 3])> {
        let (sa, sb) = (broadcast_strides(&self.a, &self.out), broadcast_strides(&self.b, &self.out));
        let (mut shape, mut ta, mut tb) = (Vec::new(), Vec::new(), Vec::new());
        for k in 0..self.out.len() {
            let d = self.out[k];
            if d == 1 {
                continue;
            }
            if let Some(last) = shape.len().checked_sub(1) {
                if ta[last] == sa[k] * d && tb[last] == sb[k] * d {
                    shape[last] *= d;
                    ta[last] = sa[k];
                    tb[last] = sb[k];
                    continue;
                }
            }
            shape.push(d);
            ta.push(sa[k]);
            tb.push(sb[k]);
        }
        if shape.len() > 3 {
            return None;
        }
        while shape.len() < 3 {
            shape.insert(0, 1);
            ta.insert(0, 0);
            tb.insert(0, 0);
        }
        if shape[0] > 65535 || shape[1] > 65535 || shape[2] > 65535 * 64 {
            return None;
        }
        let p = Params {
            n: crate::tensor::numel(&self.out) as u32,
            rank: 3,
            which,
            alpha: self.op.code().1,
            shape: pack8(&shape),
            sa: pack8(&ta),
            sb: pack8(&tb),
            tshape: [0; 8],
        };
        Some((p, [(shape[2] as u32).div_ceil(64), shape[1] as u32, shape[0] as u32]))
    }
}

impl Kernel for Binary {
    fn name(&self) -> &'static str {
        self.op.name()
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let n = crate::tensor::numel(&self.out);
        let c = [("OP", self.op.code().0 as f64), ("SAME", if self.same() { 1.0 } else { 0.0 })];
        if self.same() {
            // Same shapes: windows past the binding limit.
            let entries = [entries::binary::FORWARD, entries::binary::FORWARD_VEC4];
            let bufs = [&ins[0], &ins[1], out];
            return super::unary::elementwise(ctx, self.name(), entries, &c, &bufs, n as u64, |len| {
                self.params(len as usize, 0, &self.out)
            });
        }
        if let Some((p, groups)) = self.grid3(0) {
            return ctx.dispatch(self.name(), entries::binary::FORWARD3, &c, &[&ins[0], &ins[1], out], &p, groups);
        }
        let p = self.params(n, 0, &self.out);
        ctx.dispatch(self.name(), entries::binary::FORWARD, &c, &[&ins[0], &ins[1], out], &p, grid(n as u64, 256))
    }
    fn backward(&self, inputs: &[Tensor], _: &Tensor, grad: &Tensor) -> Result<Vec<Option<Tensor>>> {
        if self.op == BinaryOp::Eq {
            return Ok(vec![None, None]);
        }
        let mut out = Vec::new();
        for which in 0..2u32 {
            if !inputs[which as usize].requires_grad() {
                out.push(None);
                continue;
            }
            // d(input + other) / d input = 1: the output gradient itself, summed onto the
            // input's shape where it was broadcast (no copy of it through a kernel).
            let shape = inputs[which as usize].shape();
            let passes = match self.op {
                BinaryOp::Add { alpha } => which == 0 || alpha == 1.0,
                BinaryOp::Sub { .. } => which == 0,
                _ => false,
            };
            if passes {
                out.push(Some(grad.sum_to_shape(shape)?));
                continue;
            }
            let fwd = Binary { op: self.op, a: self.a.clone(), b: self.b.clone(), out: self.out.clone() };
            // With broadcasting, the gradient is grad * df on the output's grid (fast 3-D
            // coordinates), then summed onto the input's shape by the reduce kernels; only shapes
            // that do not coalesce to 3 dims take the per-element kernel that sums in place.
            let full = !fwd.same() && fwd.grid3(which).is_some();
            let shape = inputs[which as usize].shape().to_vec();
            let ins = vec![inputs[0].clone(), inputs[1].clone(), grad.clone()];
            let g = if full {
                Tensor::record(Rc::new(BinaryBackward { fwd, which, full }), ins, self.out.clone())?.sum_to_shape(&shape)?
            } else {
                Tensor::record(Rc::new(BinaryBackward { fwd, which, full }), ins, shape)?
            };
            out.push(Some(g));
        }
        Ok(out)
    }
}

struct BinaryBackward {
    fwd: Binary,
    which: u32,
    /// The result has the output's shape (backward3); else the input's own (backward).
    full: bool,
}

impl Kernel for BinaryBackward {
    fn name(&self) -> &'static str {
        "binary_backward"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let f = &self.fwd;
        let t = if self.which == 0 { &f.a } else { &f.b };
        let n = crate::tensor::numel(t);
        let same = f.same();
        let c = [("OP", f.op.code().0 as f64), ("SAME", if same { 1.0 } else { 0.0 })];
        if let Some((p, groups)) = f.grid3(self.which).filter(|_| self.full) {
            return ctx.dispatch("binary_backward", entries::binary::BACKWARD3, &c, &[&ins[0], &ins[1], &ins[2], out], &p, groups);
        }
        if same {
            let entries = [entries::binary::BACKWARD, entries::binary::BACKWARD_VEC4];
            let bufs = [&ins[0], &ins[1], &ins[2], out];
            return super::unary::elementwise(ctx, "binary_backward", entries, &c, &bufs, n as u64, |len| {
                f.params(len as usize, self.which, t)
            });
        }
        let p = f.params(n, self.which, t);
        ctx.dispatch("binary_backward", entries::binary::BACKWARD, &c, &[&ins[0], &ins[1], &ins[2], out], &p, grid(n as u64, 256))
    }
}

impl Tensor {
    pub fn binary(&self, other: &Tensor, op: BinaryOp) -> Result<Tensor> {
        check_rank(op.name(), self.shape())?;
        check_rank(op.name(), other.shape())?;
        let out = broadcast_shape(op.name(), self.shape(), other.shape())?;
        let k = Binary { op, a: self.shape().to_vec(), b: other.shape().to_vec(), out: out.clone() };
        Tensor::record(Rc::new(k), vec![self.clone(), other.clone()], out)
    }
    pub fn add(&self, other: &Tensor) -> Result<Tensor> {
        self.binary(other, BinaryOp::Add { alpha: 1.0 })
    }
    pub fn sub(&self, other: &Tensor) -> Result<Tensor> {
        self.binary(other, BinaryOp::Sub { alpha: 1.0 })
    }
    pub fn mul(&self, other: &Tensor) -> Result<Tensor> {
        self.binary(other, BinaryOp::Mul)
    }
    pub fn div(&self, other: &Tensor) -> Result<Tensor> {
        self.binary(other, BinaryOp::Div)
    }
    pub fn pow(&self, exponent: &Tensor) -> Result<Tensor> {
        self.binary(exponent, BinaryOp::Pow)
    }
    pub fn maximum(&self, other: &Tensor) -> Result<Tensor> {
        self.binary(other, BinaryOp::Maximum)
    }
    pub fn minimum(&self, other: &Tensor) -> Result<Tensor> {
        self.binary(other, BinaryOp::Minimum)
    }
    pub fn eq_mask(&self, other: &Tensor) -> Result<Tensor> {
        self.binary(other, BinaryOp::Eq)
    }
    /// torch.lerp(input, end, weight) with a tensor weight: input + weight * (end - input), all
    /// three broadcast. Composed of sub, mul and add (their kernels and gradients).
    pub fn lerp(&self, end: &Tensor, weight: &Tensor) -> Result<Tensor> {
        self.add(&end.sub(self)?.mul(weight)?)
    }
}
