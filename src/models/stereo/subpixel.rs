//! The matching step of classical stereo on a network's disparity: census costs of the grey
//! views over a band of whole disparities round(D) - `BAND` ..= round(D) + `BAND`
//! (`Tensor::census_costs`, `CENSUS` x `CENSUS` windows), semi-global aggregation of that band
//! along the four scanlines (`Tensor::sgm_aggregate`, penalties `P1`, `P2`), the equiangular
//! vertex around the best candidate (`Tensor::subpixel_argmin`; both in `Tensor::sgm_disparity`,
//! which takes the vertex inside the last pass at inference), then the separable 11-tap median.
//! The network places the band (its errors are mostly within a few pixels, and it knows where
//! the textureless and occluded regions go); the classical part needs no training, so it transfers
//! to real textures as it is: census depends on the order of intensities only, and SGM's
//! smoothness keeps the band's choice coherent along surfaces. The light branch's volume has 4-px
//! bins and its soft-argmin locks towards them; the vertex fit undoes that, and the median removes
//! the fit's per-pixel noise while keeping edges. Chosen on generated scenes
//! (assets/training/README.md, "The matching step"): band 5, census 7 x 7, P1 0.04, P2 0.8 (in
//! units of the normalized Hamming distance), the median's 11 taps.
use crate::error::Result;
use crate::tensor::Tensor;

pub const BAND: usize = 5;
pub const CENSUS: usize = 7;
pub const P1: f32 = 0.04;
pub const P2: f32 = 0.8;
pub const MEDIAN: usize = 11;

/// `disp` (B, 1, H, W) of the pair `left`, `right` ((B, 3, H, W) in [0, 1]) moved by at most
/// BAND + 1/2 px to the vertex of its aggregated matching cost, then median-filtered and clamped
/// at 0.
pub fn refine(left: &Tensor, right: &Tensor, disp: &Tensor) -> Result<Tensor> {
    // Grey as the sum of the channel slices: on lavapipe several times faster than a channel
    // reduction or a 1x1 conv.
    let grey = |x: &Tensor| -> Result<Tensor> {
        let c = |i: i64| x.slice(1, i, i + 1, 1);
        c(0)?.add(&c(1)?)?.add(&c(2)?)?.mul_scalar(1.0 / 3.0)
    };
    let (gl, gr) = (grey(left)?, grey(right)?);
    // round(max(D, 0)) + the vertex of the aggregated band (`Tensor::sgm_disparity`).
    let stepped = gl.census_costs(&gr, disp, BAND, CENSUS / 2)?.sgm_disparity(disp, P1, P2)?;
    stepped.median_blur([1, MEDIAN])?.median_blur([MEDIAN, 1])?.clamp(Some(0.0), None)
}
