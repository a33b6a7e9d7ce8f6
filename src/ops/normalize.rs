//! torch.nn.functional.normalize (shaders/normalize.wgsl): x / max(||x||_2, eps) along a dim, in
//! one pass instead of the five kernels of its composition (square, sum, sqrt, clamp, divide).
use crate::error::{arg_err, Result};
use crate::gpu::entries;
use crate::graph::{grid, BufView, EncodeCtx, Kernel, Launch};
use crate::tensor::{norm_dim, numel, Tensor};
use std::rc::Rc;

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct Params {
    n: u32,
    d: u32,
    inner: u32,
    eps: f32,
}

struct Normalize {
    shape: Vec<usize>,
    dim: usize,
    eps: f32,
}

impl Normalize {
    fn params(&self) -> Params {
        let inner = numel(&self.shape[self.dim + 1..]);
        let outer = numel(&self.shape[..self.dim]);
        Params { n: (outer * inner) as u32, d: self.shape[self.dim] as u32, inner: inner.max(1) as u32, eps: self.eps }
    }
}

impl Kernel for Normalize {
    fn name(&self) -> &'static str {
        "normalize"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let p = self.params();
        if p.inner.is_multiple_of(4) {
            let b = [&ins[0], out, &ins[0], &ins[0], out];
            return ctx.dispatch("normalize", entries::normalize::FORWARD4, &[], &b, &p, grid(p.n as u64 / 4, 64));
        }
        ctx.dispatch("normalize", entries::normalize::FORWARD, &[], &[&ins[0], out], &p, grid(p.n as u64, 64))
    }
    fn backward(&self, inputs: &[Tensor], _: &Tensor, grad: &Tensor) -> Result<Vec<Option<Tensor>>> {
        let p = self.params();
        let k = Launch::new("normalize_backward", entries::normalize::BACKWARD, p, p.n as usize);
        Ok(vec![Some(k.record(vec![inputs[0].clone(), grad.clone()], self.shape.clone())?)])
    }
}

impl Tensor {
    /// torch.nn.functional.normalize(input, p, dim, eps): input / max(||input||_p, eps) along
    /// `dim`; p = 2 (the Euclidean norm) is the one implemented.
    pub fn normalize(&self, p: f32, dim: i64, eps: f32) -> Result<Tensor> {
        super::check_rank("normalize", self.shape())?;
        if p != 2.0 {
            return arg_err("normalize", format!("p={p}: only the Euclidean norm (p=2) is implemented"));
        }
        if !(eps.is_finite() && eps >= 0.0) {
            return arg_err("normalize", format!("eps must be a non-negative number, got {eps}"));
        }
        if self.rank() == 0 {
            // As PyTorch: a 0-d tensor is normalized over itself (dim 0 or -1).
            if !(dim == 0 || dim == -1) {
                return arg_err("normalize", format!("dim {dim} is out of range for a 0-d tensor (expected 0 or -1)"));
            }
            return self.reshape(&[1])?.normalize(p, 0, eps)?.reshape(&[]);
        }
        let d = norm_dim("normalize", dim, self.rank())?;
        let k = Normalize { shape: self.shape().to_vec(), dim: d, eps };
        Tensor::record(Rc::new(k), vec![self.clone()], self.shape().to_vec())
    }
}
