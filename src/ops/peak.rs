//! Device probes used by geostereo-bench to state results as a share of the measured peak.
use crate::error::Result;
use crate::gpu::entries;
use crate::graph::{grid, Launch};
use crate::tensor::Tensor;

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct Params {
    n: u32,
    iters: u32,
    pad0: u32,
    pad1: u32,
}

/// `invocations` x `iters` rounds of 32 vec4 FMAs (256 FLOP each) on a small input; returns the
/// (invocations x 4) output, and the FLOP count.
pub fn fma_probe(x: &Tensor, invocations: u32, iters: u32) -> Result<(Tensor, f64)> {
    let p = Params { n: invocations, iters, pad0: 0, pad1: 0 };
    let t = Launch::new("fma_peak", entries::peak::FMA_PEAK, p, invocations as usize)
        .with_grid(grid(invocations as u64, 8))
        .record(vec![x.clone()], vec![invocations as usize * 4])?;
    Ok((t, invocations as f64 * iters as f64 * 256.0))
}

/// A plain vec4 copy of `x` (numel a multiple of 4).
pub fn copy_probe(x: &Tensor) -> Result<Tensor> {
    let n = (x.numel() / 4) as u32;
    Launch::new("copy_peak", entries::peak::COPY_PEAK, Params { n, iters: 0, pad0: 0, pad1: 0 }, n as usize)
        .record(vec![x.clone()], x.shape().to_vec())
}
