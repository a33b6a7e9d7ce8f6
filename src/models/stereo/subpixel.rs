//! The sub-pixel matching step of classical stereo (SGM's), on a network's disparity: the sum of
//! absolute differences of the grey views over a `WINDOW` x `WINDOW` box at D + k for the whole
//! k with |k| <= `RADIUS`, and the equiangular vertex around the best k (`Tensor::subpixel_argmin`).
//! The light branch's volume has 4-px bins and its soft-argmin locks towards them; this step
//! needs no training, so it transfers to real textures as it is. Then the separable 11-tap median
//! (`Tensor::median_blur` over 1 x 11, then 11 x 1): the vertex fit is per pixel and noisy, a
//! median keeps edges, and the separable one is within 0.02 px of the 11 x 11 median at a tenth of
//! its time. Chosen on generated scenes (assets/training/README.md, "Pixel locking and the
//! sub-pixel step"): radius 2, a 7 x 7 window, the median's 11 taps.
use crate::error::Result;
use crate::ops::conv::Padding;
use crate::ops::PadMode;
use crate::tensor::Tensor;

pub const RADIUS: i32 = 2;
pub const WINDOW: usize = 7;
pub const MEDIAN: usize = 11;

/// `disp` (B, 1, H, W) of the pair `left`, `right` ((B, 3, H, W) in [0, 1]) moved by at most
/// RADIUS + 1/2 px to the vertex of its local matching cost, then median-filtered and clamped at 0.
/// A pixel whose window samples outside the right view counts those samples at the largest
/// difference, 1.
pub fn refine(left: &Tensor, right: &Tensor, disp: &Tensor) -> Result<Tensor> {
    let dev = left.device();
    let k = (2 * RADIUS + 1) as usize;
    // Grey as the sum of the channel slices and the box as two depthwise strips: on lavapipe both
    // are several times faster than a channel reduction, a 1x1 conv or a 7x7 average pool.
    let grey = |x: &Tensor| -> Result<Tensor> {
        let c = |i: i64| x.slice(1, i, i + 1, 1);
        c(0)?.add(&c(1)?)?.add(&c(2)?)?.mul_scalar(1.0 / 3.0)
    };
    let (gl, gr) = (grey(left)?, grey(right)?);
    // |l - r| at D + o inside the view, 1 outside, for every offset in one pass.
    let diffs = gl.warp_costs(&gr, disp, RADIUS as usize)?;
    let r = (WINDOW / 2) as i64;
    let strip = |shape: [usize; 2]| Tensor::full(dev, &[k, 1, shape[0], shape[1]], 1.0 / WINDOW as f32);
    let costs = diffs
        .pad(&[r, r, r, r], PadMode::Replicate, 0.0)?
        .conv2d(&strip([1, WINDOW])?, None, [1, 1], Padding::Valid, [1, 1], k)?
        .conv2d(&strip([WINDOW, 1])?, None, [1, 1], Padding::Valid, [1, 1], k)?;
    disp.add(&costs.subpixel_argmin()?)?.median_blur([1, MEDIAN])?.median_blur([MEDIAN, 1])?.clamp(Some(0.0), None)
}
