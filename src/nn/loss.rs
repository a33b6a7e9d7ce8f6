//! Losses with PyTorch's semantics (reduction = 'mean'), composed of differentiable ops.
use crate::error::{shape_err, Result};
use crate::tensor::Tensor;

fn same_shape(op: &str, input: &Tensor, target: &Tensor) -> Result<()> {
    if input.shape() != target.shape() {
        return shape_err(op, format!("input {:?} and target {:?} must have the same shape", input.shape(), target.shape()));
    }
    Ok(())
}

/// F.l1_loss(input, target): mean |input - target|.
pub fn l1_loss(input: &Tensor, target: &Tensor) -> Result<Tensor> {
    same_shape("l1_loss", input, target)?;
    input.sub(target)?.abs()?.mean()
}

/// F.mse_loss(input, target): mean (input - target)^2.
pub fn mse_loss(input: &Tensor, target: &Tensor) -> Result<Tensor> {
    same_shape("mse_loss", input, target)?;
    input.sub(target)?.pow_scalar(2.0)?.mean()
}

/// F.smooth_l1_loss(input, target, beta): 0.5 x^2 / beta where |x| < beta, else |x| - beta / 2,
/// written as 0.5 m^2 / beta + (|x| - m) with m = min(|x|, beta).
pub fn smooth_l1_loss(input: &Tensor, target: &Tensor, beta: f32) -> Result<Tensor> {
    same_shape("smooth_l1_loss", input, target)?;
    if beta.is_nan() || beta < 0.0 {
        return crate::error::arg_err("smooth_l1_loss", format!("beta must be >= 0, got {beta}"));
    }
    if beta == 0.0 {
        return input.sub(target)?.abs()?.mean(); // PyTorch: beta 0 is the L1 loss
    }
    let a = input.sub(target)?.abs()?;
    let m = a.clamp(None, Some(beta))?;
    m.pow_scalar(2.0)?.mul_scalar(0.5 / beta)?.add(&a.sub(&m)?)?.mean()
}

/// F.cosine_similarity(x1, x2, dim=1, eps): x1 . x2 / (max(||x1||, eps) max(||x2||, eps)), the
/// channel dimension reduced (kept out of the result, as PyTorch does).
pub fn cosine_similarity(x1: &Tensor, x2: &Tensor, eps: f32) -> Result<Tensor> {
    same_shape("cosine_similarity", x1, x2)?;
    let norm = |x: &Tensor| x.pow_scalar(2.0)?.sum_dims(&[1], false)?.sqrt()?.clamp(Some(eps), None);
    x1.mul(x2)?.sum_dims(&[1], false)?.div(&norm(x1)?.mul(&norm(x2)?)?)
}

/// The angular loss of normal estimation: mean over pixels of 1 - cos(input, target), the
/// channel dimension (dim 1) holding the vectors; neither needs to be normalized.
pub fn angular_loss(input: &Tensor, target: &Tensor) -> Result<Tensor> {
    same_shape("angular_loss", input, target)?;
    cosine_similarity(input, target, 1e-8)?.mul_scalar(-1.0)?.add_scalar(1.0)?.mean()
}
