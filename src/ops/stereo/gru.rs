//! The ConvGRU's fused gate (shaders/gru.wgsl): h' = (1 - sigmoid(z)) h + sigmoid(z) tanh(q), one
//! kernel instead of five elementwise ones per GRU step. The z, r and q convolutions are convs.
use super::{Launch, Params};
use crate::error::{shape_err, Result};
use crate::gpu::entries;
use crate::tensor::Tensor;

fn conv_gru_backward(k: &Launch, ins: &[Tensor], _: &Tensor, g: &Tensor) -> Result<Vec<Option<Tensor>>> {
    // One kernel writes the three gradients (h, z, q) into one (3 n) buffer.
    let n = k.n;
    let mut all = ins.to_vec();
    all.push(g.clone());
    let three = k.sibling(entries::gru::BACKWARD, n).record(all, vec![3 * n])?;
    let shape = ins[0].shape();
    (0..3)
        .map(|i| match ins[i].requires_grad() {
            true => Ok(Some(three.slice(0, (i * n) as i64, ((i + 1) * n) as i64, 1)?.reshape(shape)?)),
            false => Ok(None),
        })
        .collect()
}

impl Tensor {
    /// ConvGRU update from the hidden state (self) and the pre-activations `z` (update gate) and
    /// `q` (candidate): (1 - sigmoid(z)) h + sigmoid(z) tanh(q). All three share one shape.
    pub fn conv_gru(&self, z: &Tensor, q: &Tensor) -> Result<Tensor> {
        if z.shape() != self.shape() || q.shape() != self.shape() {
            return shape_err("conv_gru", format!("h {:?}, z {:?} and q {:?} must have one shape", self.shape(), z.shape(), q.shape()));
        }
        crate::ops::check_rank("conv_gru", self.shape())?;
        let n = self.numel();
        // Elementwise: the element count travels in `b` (c = h = w = 1).
        let p = Params { b: n as u32, c: 1, h: 1, w: 1, ..Default::default() };
        Launch::new("conv_gru", entries::gru::FORWARD, p, n)
            .with_backward(conv_gru_backward)
            .record(vec![self.clone(), z.clone(), q.clone()], self.shape().to_vec())
    }
}
