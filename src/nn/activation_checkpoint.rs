//! Activation checkpointing (torch.utils.checkpoint): a block runs forward without keeping its
//! intermediates; its backward recomputes the block with autodiff on and backpropagates through
//! the recomputation. The saved state per block is its inputs.
use super::params::Params;
use crate::error::Result;
use crate::graph::{BufView, EncodeCtx, Kernel};
use crate::tensor::Tensor;
use std::rc::Rc;

type BlockFn = dyn Fn(&[Tensor]) -> Result<Tensor>;

/// The checkpointed output: an alias of the no-grad result (input 0) whose backward recomputes.
struct Checkpoint {
    f: Rc<BlockFn>,
}

impl Kernel for Checkpoint {
    fn name(&self) -> &'static str {
        "checkpoint"
    }
    fn encode(&self, _: &mut EncodeCtx, _: &[BufView], _: &BufView) -> Result<()> {
        Ok(())
    }
    fn is_alias(&self) -> bool {
        true
    }
    fn backward(&self, inputs: &[Tensor], _: &Tensor, grad: &Tensor) -> Result<Vec<Option<Tensor>>> {
        let dev = grad.device().clone();
        let xs: Vec<Tensor> = inputs[1..].iter().map(|t| t.detach().requires_grad_(t.requires_grad())).collect();
        let y = dev.enable_grad(|| (self.f)(&xs))?;
        let mut out = vec![None];
        if y.requires_grad() {
            y.backward_with(grad)?;
        }
        let grads: Vec<Option<Tensor>> = xs.iter().map(|x| x.grad()).collect();
        // Realize this block's gradients now, so that its recomputed activations are freed before
        // the next block's are made (one submission per checkpointed block in the backward).
        let ready: Vec<&Tensor> = grads.iter().flatten().collect();
        dev.run(&ready)?;
        out.extend(grads);
        Ok(out)
    }
}

/// `f(inputs)` under checkpointing when autodiff records and some input requires grad; plain
/// `f(inputs)` otherwise.
pub fn checkpoint(inputs: &[Tensor], f: Rc<BlockFn>) -> Result<Tensor> {
    let dev = inputs[0].device().clone();
    if !dev.grad_enabled() || !inputs.iter().any(|t| t.requires_grad()) {
        return f(inputs);
    }
    let y = dev.no_grad(|| f(inputs))?;
    let shape = y.shape().to_vec();
    let mut ins = vec![y];
    ins.extend(inputs.iter().cloned());
    Tensor::record(Rc::new(Checkpoint { f }), ins, shape)
}

/// Checkpoints a block that reads the parameters of `p` under `prefix` (e.g.
/// "down_blocks.0.resnets.1."): they become inputs of the checkpoint, so their gradients flow.
pub fn checkpoint_block(
    p: &Params,
    prefix: &str,
    inputs: &[Tensor],
    f: impl Fn(&Params, &[Tensor]) -> Result<Tensor> + 'static,
) -> Result<Tensor> {
    let (names, tensors): (Vec<String>, Vec<Tensor>) =
        p.iter().filter(|(k, _)| k.starts_with(prefix)).map(|(k, t)| (k.clone(), t.clone())).unzip();
    let n = inputs.len();
    let mut all = inputs.to_vec();
    all.extend(tensors);
    let block = move |ts: &[Tensor]| {
        let mut sub = Params::default();
        for (k, t) in names.iter().zip(&ts[n..]) {
            sub.set(k, t.clone());
        }
        f(&sub, &ts[..n])
    };
    checkpoint(&all, Rc::new(block))
}
