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

/// Rows of context a strip carries above and below the rows it keeps (`refine_in_strips`): the
/// census and median windows need 3 and 5, the vertical SGM paths as many as they can get.
pub const STRIP_OVERLAP: usize = 32;

/// `disp` (B, 1, H, W) of the pair `left`, `right` ((B, 3, H, W) in [0, 1]) moved by at most
/// BAND + 1/2 px to the vertex of its aggregated matching cost, then median-filtered and clamped
/// at 0. A pair whose band costs would exceed the device's largest storage binding (full-size
/// Middlebury pairs on lavapipe's 128 MiB) runs in horizontal strips that do fit.
pub fn refine(left: &Tensor, right: &Tensor, disp: &Tensor) -> Result<Tensor> {
    let [b, _, _, w] = crate::ops::dims4("subpixel::refine", "left", left)?;
    let limit = left.device().limits().max_storage_buffer_binding_size as usize;
    refine_in_strips(left, right, disp, limit / (b * (2 * BAND + 1) * w * 4).max(1))
}

/// `refine` over strips of at most `max_rows` rows (STRIP_OVERLAP of them context on each
/// inner side), each keeping its middle rows: the vertical SGM paths see only their strip, so
/// the result is the whole-image step's up to those paths' reach across the strip borders.
pub fn refine_in_strips(left: &Tensor, right: &Tensor, disp: &Tensor, max_rows: usize) -> Result<Tensor> {
    let h = left.shape()[2];
    if h <= max_rows || max_rows <= 2 * STRIP_OVERLAP {
        // One pass (which reports the device limit if even a minimal strip is over it).
        return refine_strip(left, right, disp);
    }
    let keep = max_rows - 2 * STRIP_OVERLAP;
    let mut parts = Vec::new();
    let mut y0 = 0;
    while y0 < h {
        let y1 = (y0 + keep).min(h);
        let (a, z) = (y0.saturating_sub(STRIP_OVERLAP), (y1 + STRIP_OVERLAP).min(h));
        let rows = |t: &Tensor| t.slice(2, a as i64, z as i64, 1);
        let strip = refine_strip(&rows(left)?, &rows(right)?, &rows(disp)?)?;
        parts.push(strip.slice(2, (y0 - a) as i64, (y1 - a) as i64, 1)?);
        y0 = y1;
    }
    Tensor::cat(&parts, 2)
}

fn refine_strip(left: &Tensor, right: &Tensor, disp: &Tensor) -> Result<Tensor> {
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
