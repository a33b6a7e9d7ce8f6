//! Stereo-specific kernels (paper sections 3.3 and 3.4): cost volumes and the correlation lookup
//! (shaders/cost_volume.wgsl), disparity heads (shaders/disparity.wgsl), the ConvGRU gate
//! (shaders/gru.wgsl) and the geometry couplings D2N and the right-to-left warp
//! (shaders/coupling.wgsl), and classical matching on a network's disparity (census costs,
//! SGM; shaders/matching.wgsl). Every kernel here is a `Launch`: one entry point, one invocation per
//! output element (or row), the inputs bound in order and the output last.
pub mod cost_volume;
pub mod coupling;
pub mod disparity;
pub mod gru;
pub mod matching;

use crate::error::Result;
use crate::tensor::Tensor;

/// Mirrors `StereoP` in shaders/prelude.wgsl; each entry point documents the fields it reads.
#[repr(C)]
#[derive(Clone, Copy, Default, bytemuck::Pod, bytemuck::Zeroable)]
pub(crate) struct Params {
    pub b: u32,
    pub c: u32,
    pub h: u32,
    pub w: u32,
    pub d: u32,
    pub g: u32,
    pub h2: u32,
    pub w2: u32,
    pub r: u32,
    pub s: u32,
    pub k: u32,
    pub flag: u32,
    pub f0: f32,
    pub f1: f32,
    pub pad: [u32; 2],
}

/// Every stereo kernel: one launch with the shared parameter block.
pub(crate) type Launch = crate::graph::Launch<Params>;

/// `Some(f())` when `t` needs a gradient.
pub(crate) fn if_grad(t: &Tensor, f: impl FnOnce() -> Result<Tensor>) -> Result<Option<Tensor>> {
    if t.requires_grad() {
        f().map(Some)
    } else {
        Ok(None)
    }
}
