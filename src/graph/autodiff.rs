//! Reverse-mode autodiff over the recorded nodes. Each kernel's `backward` records the gradient ops
//! (its own backward kernels); gradients of a tensor used several times are summed; leaves that
//! require grad accumulate into `.grad()` across calls, as in PyTorch. The graph is freed as it is
//! walked (PyTorch's retain_graph=False), releasing the saved activations.
use crate::error::{shape_err, Result};
use crate::tensor::Tensor;
use std::collections::{HashMap, HashSet};

fn topo(root: &Tensor) -> Vec<Tensor> {
    let mut order = Vec::new();
    let mut seen = HashSet::new();
    let mut stack = vec![(root.clone(), false)];
    while let Some((t, expanded)) = stack.pop() {
        if expanded {
            order.push(t);
            continue;
        }
        if !seen.insert(t.id()) {
            continue;
        }
        let inputs: Vec<Tensor> = t.0.grad_fn.borrow().as_ref().map(|n| n.inputs.clone()).unwrap_or_default();
        stack.push((t, true));
        for i in inputs.into_iter().rev() {
            if i.requires_grad() && !seen.contains(&i.id()) {
                stack.push((i, false));
            }
        }
    }
    order
}

impl Tensor {
    /// Backward from a one-element tensor (the loss), seeding its gradient with 1.
    pub fn backward(&self) -> Result<()> {
        if self.numel() != 1 {
            return shape_err("backward", format!("implicit gradient needs a one-element output, got {:?}", self.shape()));
        }
        let seed = Tensor::ones(self.device(), self.shape())?;
        self.backward_with(&seed)
    }

    /// Backward with an explicit upstream gradient of this tensor's shape.
    pub fn backward_with(&self, grad: &Tensor) -> Result<()> {
        if grad.shape() != self.shape() {
            return shape_err("backward", format!("gradient {:?} for output {:?}", grad.shape(), self.shape()));
        }
        if !self.requires_grad() {
            return Err(crate::Error::Argument {
                op: "backward".into(),
                msg: "the tensor does not require grad (no input was marked requires_grad, or it was made under no_grad)".into(),
            });
        }
        // Gradients are f32 on the device whatever the tensor's dtype (see ops/cast.rs).
        let grad = &grad.to_dtype(crate::DType::F32)?;
        let dev = self.device().clone();
        dev.no_grad(|| {
            let order = topo(self);
            let mut grads: HashMap<u64, Tensor> = HashMap::new();
            grads.insert(self.id(), grad.clone());
            for t in order.iter().rev() {
                let Some(g) = grads.remove(&t.id()) else { continue };
                let node = t.0.grad_fn.borrow_mut().take();
                let Some(node) = node else {
                    // A leaf: accumulate.
                    let mut slot = t.0.grad.borrow_mut();
                    *slot = Some(match slot.take() {
                        Some(prev) => prev.add(&g)?,
                        None => g,
                    });
                    continue;
                };
                let gins = node.kernel.backward(&node.inputs, t, &g)?;
                for (inp, gi) in node.inputs.iter().zip(gins) {
                    let Some(gi) = gi else { continue };
                    if !inp.requires_grad() {
                        continue;
                    }
                    if gi.shape() != inp.shape() {
                        return shape_err(
                            node.kernel.name(),
                            format!("internal: backward gave gradient {:?} for input {:?}", gi.shape(), inp.shape()),
                        );
                    }
                    let acc = match grads.remove(&inp.id()) {
                        Some(prev) => prev.add(&gi)?,
                        None => gi,
                    };
                    grads.insert(inp.id(), acc);
                }
            }
            Ok(())
        })
    }
}
