//! softmax and log_softmax along a dim (shaders/softmax.wgsl); the backward uses the saved output.
use crate::error::{arg_err, Result};
use crate::gpu::entries;
use crate::graph::{grid, BufView, EncodeCtx, Kernel};
use crate::tensor::{norm_dim, numel, Tensor};
use std::rc::Rc;

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct Params {
    n: u32,
    d: u32,
    inner: u32,
    pad: u32,
}

struct Softmax {
    shape: Vec<usize>,
    dim: usize,
    log: bool,
}

impl Softmax {
    fn params(&self) -> Params {
        let d = self.shape[self.dim];
        let inner = numel(&self.shape[self.dim + 1..]);
        let outer = numel(&self.shape[..self.dim]);
        Params { n: (outer * inner) as u32, d: d as u32, inner: inner.max(1) as u32, pad: 0 }
    }
    fn consts(&self) -> [(&'static str, f64); 1] {
        [("LOG", if self.log { 1.0 } else { 0.0 })]
    }
}

impl Kernel for Softmax {
    fn name(&self) -> &'static str {
        if self.log {
            "log_softmax"
        } else {
            "softmax"
        }
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let p = self.params();
        if p.inner.is_multiple_of(4) {
            let b = [&ins[0], out, &ins[0], &ins[0], out];
            return ctx.dispatch(self.name(), entries::softmax::FORWARD4, &self.consts(), &b, &p, grid(p.n as u64 / 4, 64));
        }
        ctx.dispatch(self.name(), entries::softmax::FORWARD, &self.consts(), &[&ins[0], out], &p, grid(p.n as u64, 64))
    }
    fn backward(&self, _: &[Tensor], output: &Tensor, grad: &Tensor) -> Result<Vec<Option<Tensor>>> {
        let k = Rc::new(SoftmaxBackward(Softmax { shape: self.shape.clone(), dim: self.dim, log: self.log }));
        Ok(vec![Some(Tensor::record(k, vec![output.clone(), grad.clone()], self.shape.clone())?)])
    }
}

struct SoftmaxBackward(Softmax);

impl Kernel for SoftmaxBackward {
    fn name(&self) -> &'static str {
        "softmax_backward"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let p = self.0.params();
        ctx.dispatch("softmax_backward", entries::softmax::BACKWARD, &self.0.consts(), &[&ins[0], &ins[1], out], &p, grid(p.n as u64, 64))
    }
}

impl Tensor {
    fn softmax_impl(&self, dim: i64, log: bool) -> Result<Tensor> {
        let name = if log { "log_softmax" } else { "softmax" };
        super::check_rank(name, self.shape())?;
        if self.rank() == 0 {
            // As PyTorch: a 0-d tensor is softmaxed over itself (dim 0 or -1).
            if !(dim == 0 || dim == -1) {
                return arg_err(name, format!("dim {dim} is out of range for a 0-d tensor (expected 0 or -1)"));
            }
            return self.reshape(&[1])?.softmax_impl(0, log)?.reshape(&[]);
        }
        let d = norm_dim(name, dim, self.rank())?;
        Tensor::record(Rc::new(Softmax { shape: self.shape().to_vec(), dim: d, log }), vec![self.clone()], self.shape().to_vec())
    }
    /// torch.softmax(input, dim)
    pub fn softmax(&self, dim: i64) -> Result<Tensor> {
        self.softmax_impl(dim, false)
    }
    /// torch.log_softmax(input, dim)
    pub fn log_softmax(&self, dim: i64) -> Result<Tensor> {
        self.softmax_impl(dim, true)
    }
}
