//! One file per kernel family: shape rules, dispatch, and the backward each op registers.
//! Every public op here has a forward and a backward WGSL entry point in shaders/<family>.wgsl.
pub mod attention;
pub mod binary;
pub mod cast;
pub mod conv;
pub mod conv3d;
pub mod grid_sample;
pub mod layout;
pub mod matmul;
pub mod norm;
pub mod normalize;
pub mod peak;
pub mod reduce;
pub mod registry;
pub mod resample;
pub mod softmax;
pub mod stereo;
pub mod unary;
pub mod window;

pub use binary::BinaryOp;
pub use layout::PadMode;
pub use unary::UnaryOp;

/// Packs up to 8 dims into the shaders' `array<vec4<u32>, 2>`.
pub(crate) fn pack8(v: &[usize]) -> [u32; 8] {
    let mut a = [0u32; 8];
    for (i, x) in v.iter().enumerate() {
        a[i] = *x as u32;
    }
    a
}

pub(crate) const MAX_RANK: usize = 8;

/// PyTorch's unbatched form of a batched op: an input one dim short of `batched_rank` runs as a
/// batch of one and the batch dim is dropped again. None when the input is not unbatched.
pub(crate) fn unbatched(
    x: &crate::Tensor,
    batched_rank: usize,
    f: impl FnOnce(&crate::Tensor) -> crate::Result<crate::Tensor>,
) -> crate::Result<Option<crate::Tensor>> {
    if x.rank() + 1 != batched_rank {
        return Ok(None);
    }
    let y = f(&x.unsqueeze0()?)?;
    Ok(Some(y.reshape(&y.shape()[1..])?))
}

pub(crate) fn check_rank(op: &str, shape: &[usize]) -> crate::Result<()> {
    if shape.len() > MAX_RANK {
        return crate::error::shape_err(op, format!("rank {} is over the supported {MAX_RANK}", shape.len()));
    }
    if shape.iter().any(|&d| d > u32::MAX as usize) || crate::tensor::numel(shape) > u32::MAX as usize {
        return crate::error::shape_err(op, format!("shape {shape:?} has more than 2^32 elements"));
    }
    Ok(())
}

/// The dims of `t`, which must be 4-D (B, C, H, W); the error names the op and the argument.
pub(crate) fn dims4(op: &str, name: &str, t: &crate::Tensor) -> crate::Result<[usize; 4]> {
    match t.shape() {
        [b, c, h, w] => Ok([*b, *c, *h, *w]),
        s => crate::error::shape_err(op, format!("{name} must be 4-D (B, C, H, W), got {s:?}")),
    }
}
