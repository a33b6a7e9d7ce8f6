//! Stereo-specific kernels (paper sections 3.3 and 3.4): cost volumes and the correlation lookup
//! (shaders/cost_volume.wgsl), disparity heads (shaders/disparity.wgsl), the ConvGRU gate
//! (shaders/gru.wgsl) and the geometry couplings D2N and the right-to-left warp
//! (shaders/geometry.wgsl). Every kernel here is a `Launch`: one entry point, one invocation per
//! output element (or row), the inputs bound in order and the output last.
pub mod cost_volume;
pub mod disparity;
pub mod geometry;
pub mod gru;

use crate::error::{arg_err, Result};
use crate::graph::{grid, BufView, EncodeCtx, Kernel};
use crate::tensor::Tensor;
use std::rc::Rc;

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

/// The gradients of a launch's inputs, recorded from its inputs, output and output gradient.
pub(crate) type Backward = fn(&Launch, &[Tensor], &Tensor, &Tensor) -> Result<Vec<Option<Tensor>>>;

/// One dispatch of `entry` in `shader` over `n` invocations (workgroups of 64).
#[derive(Clone)]
pub(crate) struct Launch {
    pub name: &'static str,
    pub shader: &'static str,
    pub entry: &'static str,
    pub p: Params,
    pub n: usize,
    /// Workgroups of a 3-D-grid entry (coordinates from the grid); None: n / 64 folded over x, y.
    pub grid: Option<[u32; 3]>,
    /// None: a gradient kernel itself (no second-order gradients) or a non-differentiable result.
    pub backward: Option<Backward>,
}

impl Launch {
    pub fn new(name: &'static str, shader: &'static str, entry: &'static str, p: Params, n: usize) -> Launch {
        Launch { name, shader, entry, p, n, grid: None, backward: None }
    }
    pub fn with_backward(mut self, f: Backward) -> Launch {
        self.backward = Some(f);
        self
    }
    /// The workgroups of an entry that takes its coordinates from a 3-D grid.
    pub fn with_grid(mut self, groups: [u32; 3]) -> Launch {
        self.grid = Some(groups);
        self
    }
    /// The same kernel family's entry `entry` over `n` invocations, parameters kept.
    pub fn sibling(&self, entry: &'static str, n: usize) -> Launch {
        Launch { entry, n, grid: None, backward: None, ..self.clone() }
    }
    pub fn record(self, inputs: Vec<Tensor>, shape: Vec<usize>) -> Result<Tensor> {
        Tensor::record(Rc::new(self), inputs, shape)
    }
}

impl Kernel for Launch {
    fn name(&self) -> &'static str {
        self.name
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let mut bufs: Vec<&BufView> = ins.iter().collect();
        bufs.push(out);
        let groups = self.grid.unwrap_or_else(|| grid(self.n.max(1) as u64, 64));
        ctx.dispatch(self.name, self.shader, self.entry, &[], &bufs, &self.p, groups)
    }
    fn backward(&self, inputs: &[Tensor], output: &Tensor, grad: &Tensor) -> Result<Vec<Option<Tensor>>> {
        match self.backward {
            Some(f) => f(self, inputs, output, grad),
            None => arg_err(self.name, "this result has no gradient (second-order gradients are not supported)"),
        }
    }
}

/// `Some(f())` when `t` needs a gradient.
pub(crate) fn if_grad(t: &Tensor, f: impl FnOnce() -> Result<Tensor>) -> Result<Option<Tensor>> {
    if t.requires_grad() {
        f().map(Some)
    } else {
        Ok(None)
    }
}
