//! The ConvGRU's fused gate (shaders/gru.wgsl): h' = (1 - sigmoid(z)) h + sigmoid(z) tanh(q), one
//! kernel instead of five elementwise ones per GRU step. The z, r and q convolutions are convs.
use crate::error::{shape_err, Result};
use crate::graph::{grid, BufView, EncodeCtx, Kernel};
use crate::tensor::Tensor;
use std::rc::Rc;

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct Params {
    n: u32,
    pad: [u32; 3],
}

struct Gate {
    n: usize,
    backward: bool,
}

impl Kernel for Gate {
    fn name(&self) -> &'static str {
        if self.backward {
            "conv_gru_backward"
        } else {
            "conv_gru"
        }
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let mut bufs: Vec<&BufView> = ins.iter().collect();
        bufs.push(out);
        let entry = if self.backward { "backward" } else { "forward" };
        ctx.dispatch(self.name(), "gru", entry, &[], &bufs, &Params { n: self.n as u32, pad: [0; 3] }, grid(self.n.max(1) as u64, 64))
    }
    fn backward(&self, inputs: &[Tensor], _: &Tensor, grad: &Tensor) -> Result<Vec<Option<Tensor>>> {
        if self.backward {
            return crate::error::arg_err("conv_gru_backward", "second-order gradients are not supported");
        }
        let n = self.n as i64;
        let mut ins = inputs.to_vec();
        ins.push(grad.clone());
        let all = Tensor::record(Rc::new(Gate { n: self.n, backward: true }), ins, vec![3 * self.n])?;
        let shape = inputs[0].shape();
        (0..3)
            .map(|i| {
                if inputs[i].requires_grad() {
                    Ok(Some(all.slice(0, i as i64 * n, (i as i64 + 1) * n, 1)?.reshape(shape)?))
                } else {
                    Ok(None)
                }
            })
            .collect()
    }
}

impl Tensor {
    /// ConvGRU update from the hidden state (self) and the pre-activations `z` (update gate) and
    /// `q` (candidate): (1 - sigmoid(z)) h + sigmoid(z) tanh(q). All three share one shape.
    pub fn conv_gru(&self, z: &Tensor, q: &Tensor) -> Result<Tensor> {
        if z.shape() != self.shape() || q.shape() != self.shape() {
            return shape_err("conv_gru", format!("h {:?}, z {:?} and q {:?} must have one shape", self.shape(), z.shape(), q.shape()));
        }
        crate::ops::check_rank("conv_gru", self.shape())?;
        Tensor::record(Rc::new(Gate { n: self.numel(), backward: false }), vec![self.clone(), z.clone(), q.clone()], self.shape().to_vec())
    }
}
