//! dtype conversion (shaders/cast.wgsl): `Tensor::to_dtype`, PyTorch's `Tensor.to(dtype)`.
//! Gradients on the device are f32 whatever the tensor's dtype (f16 is storage only, and every op
//! that adds gradients takes f32), so the backward of a cast hands the gradient on as f32; ops
//! that read f16 directly (matmul, conv2d, attention) give f32 gradients too.
use crate::error::Result;
use crate::gpu::entries;
use crate::graph::{grid, BufView, EncodeCtx, Kernel};
use crate::tensor::{DType, Tensor};
use std::rc::Rc;

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct Params {
    n: u32,
    pad: [u32; 3],
}

struct Cast {
    to: DType,
    n: usize,
}

impl Kernel for Cast {
    fn name(&self) -> &'static str {
        "to"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let p = Params { n: self.n as u32, pad: [0; 3] };
        match self.to {
            DType::F16 => ctx.dispatch("to", entries::cast::FORWARD_F16, &[], &[&ins[0], out], &p, grid(self.n.div_ceil(2) as u64, 256)),
            DType::F32 => ctx.dispatch("to", entries::cast::FORWARD_F32, &[], &[&ins[0], out], &p, grid(self.n as u64, 256)),
        }
    }
    fn backward(&self, _: &[Tensor], _: &Tensor, grad: &Tensor) -> Result<Vec<Option<Tensor>>> {
        Ok(vec![Some(grad.to_dtype(DType::F32)?)])
    }
    fn accepts_f16(&self) -> bool {
        true
    }
}

impl Tensor {
    /// The tensor stored as `dtype` (itself when it already is), like PyTorch's `Tensor.to(dtype)`.
    pub fn to_dtype(&self, dtype: DType) -> Result<Tensor> {
        if self.dtype() == dtype {
            return Ok(self.clone());
        }
        super::check_rank("to", self.shape())?;
        Tensor::record_as(Rc::new(Cast { to: dtype, n: self.numel() }), vec![self.clone()], self.shape().to_vec(), dtype)
    }
}

/// The tensors with every f16 one widened to f32 (for the backward of ops that read f16 storage).
pub(crate) fn widen_all(ts: &[Tensor]) -> Result<Vec<Tensor>> {
    ts.iter().map(|t| t.to_dtype(DType::F32)).collect()
}
