//! Device probes used by geostereo-bench to state results as a share of the measured peak.
use crate::error::Result;
use crate::graph::{grid, BufView, EncodeCtx, Kernel};
use crate::tensor::Tensor;
use std::rc::Rc;

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct Params {
    n: u32,
    iters: u32,
    pad0: u32,
    pad1: u32,
}

struct Probe {
    entry: &'static str,
    n: u32,
    iters: u32,
}

impl Kernel for Probe {
    fn name(&self) -> &'static str {
        self.entry
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let p = Params { n: self.n, iters: self.iters, pad0: 0, pad1: 0 };
        let wg = if self.iters > 0 { 8 } else { 64 };
        ctx.dispatch(self.entry, "peak", self.entry, &[], &[&ins[0], out], &p, grid(self.n as u64, wg))
    }
    fn backward(&self, _: &[Tensor], _: &Tensor, _: &Tensor) -> Result<Vec<Option<Tensor>>> {
        Ok(vec![None])
    }
}

/// `invocations` x `iters` rounds of 32 vec4 FMAs (256 FLOP each) on a small input; returns the
/// (invocations x 4) output, and the FLOP count.
pub fn fma_probe(x: &Tensor, invocations: u32, iters: u32) -> Result<(Tensor, f64)> {
    let t = Tensor::record(Rc::new(Probe { entry: "fma_peak", n: invocations, iters }), vec![x.clone()], vec![invocations as usize * 4])?;
    Ok((t, invocations as f64 * iters as f64 * 256.0))
}

/// A plain vec4 copy of `x` (numel a multiple of 4).
pub fn copy_probe(x: &Tensor) -> Result<Tensor> {
    let n = (x.numel() / 4) as u32;
    Tensor::record(Rc::new(Probe { entry: "copy_peak", n, iters: 0 }), vec![x.clone()], x.shape().to_vec())
}
