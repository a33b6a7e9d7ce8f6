//! Optimizers (shaders/optim.wgsl). An update is functional, like the rest of the graph: it
//! records new parameter tensors from the old ones and their gradients, so the whole training step
//! (forward, backward, clipping, update) realizes in one submission.
use crate::error::{arg_err, Result};
use crate::gpu::entries;
use crate::graph::Launch;
use crate::nn::Params;
use crate::tensor::Tensor;
use std::collections::BTreeMap;

/// Mirrors `OptimP` in shaders/optim.wgsl.
#[repr(C)]
#[derive(Clone, Copy, Default, bytemuck::Pod, bytemuck::Zeroable)]
struct OptimP {
    /// adamw: (elements, where the moments start in its output (an aligned offset), -, -);
    /// grad_sq_sum: the lengths of its four gradients.
    n: [u32; 4],
    beta1: f32,
    beta2: f32,
    lr_wd: f32,
    eps: f32,
    step_size: f32,
    bc2_sqrt: f32,
    pad2: [f32; 2],
}

/// torch.optim.AdamW(lr, betas, eps, weight_decay) with amsgrad = False.
pub struct AdamW {
    pub lr: f32,
    pub betas: (f32, f32),
    pub eps: f32,
    pub weight_decay: f32,
    /// Steps taken (PyTorch's `state['step']`).
    pub step: u64,
    /// Per parameter name: the moments (2, n) = [exp_avg; exp_avg_sq].
    state: BTreeMap<String, Tensor>,
}

impl AdamW {
    pub fn new(lr: f32) -> AdamW {
        AdamW { lr, betas: (0.9, 0.999), eps: 1e-8, weight_decay: 1e-2, step: 0, state: BTreeMap::new() }
    }

    /// One update of every parameter that has a gradient; the gradients are multiplied by
    /// `grad_scale` (a 1-element tensor, e.g. from `clip_grad_norm`) first. Parameters without a
    /// gradient are left as they are (and their moments do not move, as in PyTorch).
    pub fn step(&mut self, params: &mut Params, grad_scale: Option<&Tensor>) -> Result<()> {
        let first = params.iter().next().map(|(_, t)| t.device().clone());
        let Some(dev) = first else { return Ok(()) };
        self.step += 1;
        let t = self.step as i32;
        let (b1, b2) = self.betas;
        let base = OptimP {
            beta1: b1,
            beta2: b2,
            lr_wd: self.lr * self.weight_decay,
            eps: self.eps,
            step_size: self.lr / (1.0 - b1.powi(t)),
            bc2_sqrt: (1.0 - b2.powi(t)).sqrt(),
            ..Default::default()
        };
        let one;
        let scale = match grad_scale {
            Some(s) if s.numel() == 1 => s.clone(),
            Some(s) => return arg_err("adamw", format!("grad_scale must have one element, got shape {:?}", s.shape())),
            None => {
                one = Tensor::scalar(&dev, 1.0)?;
                one
            }
        };
        // The moments' offset in each update's output must be a storage-binding offset.
        let align = (dev.limits().min_storage_buffer_offset_alignment as usize / 4).max(4);
        let updates: Vec<(String, Tensor)> =
            params.iter().filter(|(_, t)| t.grad().is_some()).map(|(k, t)| (k.clone(), t.clone())).collect();
        dev.no_grad(|| -> Result<()> {
            for (name, param) in updates {
                let grad = param.grad().expect("filtered on grad");
                let n = param.numel();
                let at = n.next_multiple_of(align);
                let p = OptimP { n: [n as u32, at as u32, 0, 0], ..base };
                let state = match self.state.get(&name) {
                    Some(s) => s.clone(),
                    None => Tensor::zeros(&dev, &[2, n])?,
                };
                // One pass for the moments and the parameter (no backward: an optimizer step is
                // not differentiated); both results are views of its output.
                let inputs = vec![grad.reshape(&[n])?, state, scale.clone(), param.reshape(&[n])?];
                let flat = Launch::new("adamw", entries::optim::ADAMW, p, n).record(inputs, vec![at + 2 * n])?;
                self.state.insert(name.clone(), flat.slice(0, at as i64, (at + 2 * n) as i64, 1)?.reshape(&[2, n])?);
                let new = flat.slice(0, 0, n as i64, 1)?;
                params.set(&name, new.reshape(param.shape())?.requires_grad_(true));
            }
            Ok(())
        })
    }

    /// The moments (2, n) = [exp_avg; exp_avg_sq] of every parameter updated so far, by name.
    pub fn state(&self) -> &BTreeMap<String, Tensor> {
        &self.state
    }

    /// Restores the moments of parameter `name` (from a checkpoint), shape (2, n).
    pub fn set_state(&mut self, name: &str, moments: Tensor) {
        self.state.insert(name.to_string(), moments);
    }
}

/// torch.nn.utils.clip_grad_norm_(max_norm) without a readback: returns (total_norm, scale) as
/// 1-element tensors, scale = min(1, max_norm / (total_norm + 1e-6)), to pass to `AdamW::step`.
pub fn clip_grad_norm(params: &Params, max_norm: f32) -> Result<Option<(Tensor, Tensor)>> {
    let grads: Vec<Tensor> = params.iter().filter_map(|(_, t)| t.grad()).collect();
    let Some(first) = grads.first() else { return Ok(None) };
    let dev = first.device().clone();
    dev.no_grad(|| {
        // One dispatch per four gradients (not pow, sum and add per gradient: clipping was a
        // third of a small model's dispatches); an unused slot repeats a gradient with length 0.
        let mut total = Tensor::scalar(&dev, 0.0)?;
        for four in grads.chunks(4) {
            let flat = four.iter().map(|g| g.reshape(&[g.numel()])).collect::<Result<Vec<_>>>()?;
            let n: [u32; 4] = std::array::from_fn(|k| flat.get(k).map_or(0, |g| g.numel() as u32));
            let mut ins: Vec<Tensor> = (0..4).map(|k| flat.get(k).unwrap_or(&flat[0]).clone()).collect();
            ins.push(total);
            let p = OptimP { n, ..Default::default() };
            total = Launch::new("grad_norm", entries::optim::GRAD_SQ_SUM, p, 64).with_grid([1, 1, 1]).record(ins, vec![])?;
        }
        let norm = total.sqrt()?;
        let scale = norm.add_scalar(1e-6)?.pow_scalar(-1.0)?.mul_scalar(max_norm)?.clamp(None, Some(1.0))?;
        Ok(Some((norm, scale)))
    })
}
