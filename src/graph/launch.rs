//! `Launch<P>`: the kernel of every op that is one dispatch of one entry point, one invocation per
//! output element (or row), the inputs bound in order and the output last, with the uniform block
//! `P` at binding 0. It owns the boilerplate a hand-written `Kernel` would repeat (binding list,
//! workgroup grid, pipeline key); an op supplies the entry, its parameters and, when it is
//! differentiable, a function that records its backward (usually sibling launches).
use super::{grid, BufView, EncodeCtx, Kernel};
use crate::error::Result;
use crate::gpu::Entry;
use crate::tensor::Tensor;
use std::rc::Rc;

/// The gradients of a launch's inputs, recorded from its inputs, output and output gradient.
pub type Backward<P> = fn(&Launch<P>, &[Tensor], &Tensor, &Tensor) -> Result<Vec<Option<Tensor>>>;

/// One dispatch of `entry` over `n` invocations (workgroups of 64, or `grid`).
#[derive(Clone, Copy)]
pub struct Launch<P: bytemuck::Pod> {
    pub name: &'static str,
    pub entry: Entry,
    pub p: P,
    pub n: usize,
    /// Workgroups of an entry that takes its coordinates from a 3-D grid; None: n / 64 folded
    /// over x and y.
    pub grid: Option<[u32; 3]>,
    /// None: a gradient kernel itself (no second-order gradients) or a non-differentiable result.
    pub backward: Option<Backward<P>>,
}

impl<P: bytemuck::Pod> Launch<P> {
    pub fn new(name: &'static str, entry: Entry, p: P, n: usize) -> Launch<P> {
        Launch { name, entry, p, n, grid: None, backward: None }
    }
    pub fn with_backward(mut self, f: Backward<P>) -> Launch<P> {
        self.backward = Some(f);
        self
    }
    /// The workgroups of an entry that takes its coordinates from a 3-D grid.
    pub fn with_grid(mut self, groups: [u32; 3]) -> Launch<P> {
        self.grid = Some(groups);
        self
    }
    /// Another entry over `n` invocations, parameters kept (a backward kernel of the same family).
    pub fn sibling(&self, entry: Entry, n: usize) -> Launch<P> {
        Launch { entry, n, grid: None, backward: None, ..*self }
    }
    /// Records this launch on `inputs` with an output of `shape`.
    pub fn record(self, inputs: Vec<Tensor>, shape: Vec<usize>) -> Result<Tensor> {
        Tensor::record(Rc::new(self), inputs, shape)
    }
}

impl<P: bytemuck::Pod> Kernel for Launch<P> {
    fn name(&self) -> &'static str {
        self.name
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let mut bufs: Vec<&BufView> = ins.iter().collect();
        bufs.push(out);
        let groups = self.grid.unwrap_or_else(|| grid(self.n.max(1) as u64, 64));
        ctx.dispatch(self.name, self.entry, &[], &bufs, &self.p, groups)
    }
    fn backward(&self, inputs: &[Tensor], output: &Tensor, grad: &Tensor) -> Result<Vec<Option<Tensor>>> {
        match self.backward {
            Some(f) => f(self, inputs, output, grad),
            None => super::kernel::no_second_order(self.name),
        }
    }
}
