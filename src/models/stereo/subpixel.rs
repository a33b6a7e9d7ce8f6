//! The matching step of classical stereo on a network's disparity, in two levels.
//!
//! The coarse level searches the whole range: census costs (`COARSE_CENSUS` x `COARSE_CENSUS`)
//! of the grey views box-filtered by `coarse_grid`'s factor (2 for the bundled 64 px range) over every
//! whole disparity, plus the network's disparity as a truncated prior (`Tensor::disparity_prior`:
//! `PRIOR_WEIGHT` x min(|k - D| / `PRIOR_TRUNCATION`, 1)), SGM's aggregation along the four
//! scanlines, the vertex, a separable 5-tap median, upsampled back. The prior keeps the network's
//! answer where the images do not decide (textureless, periodic, occluded); strong matching
//! evidence overrides it where the network is far off (background seen through a wheel or a
//! railing that the branch fills with the foreground's disparity: the band alone cannot reach it).
//! Next to the network's own depth edges, where it fattens and blurs, the prior's weight ramps
//! down to 0 (`prior_weight`) and the census costs decide alone.
//!
//! The fine level is a band around the coarse disparity: census costs of the grey views over the
//! whole disparities round(D) - `BAND` ..= round(D) + `BAND` (`Tensor::census_costs`,
//! `CENSUS` x `CENSUS` windows), SGM along the four scanlines (`Tensor::sgm_aggregate`,
//! penalties `P1`, `P2`), the equiangular vertex around the best candidate
//! (`Tensor::subpixel_argmin`; both in `Tensor::sgm_disparity`, which takes the vertex inside the
//! last pass at inference), then the separable 11-tap median and the colour-guided outlier filter
//! (`GUIDED_*`: a pixel more than 1 px from the weighted median of the pixels coloured like it
//! takes that median).
//!
//! The classical parts need no training, so they transfer to real textures as they are: census
//! depends on the order of intensities only, and SGM's smoothness keeps the choice coherent along
//! surfaces. The light branch's volume has 4-px bins and its soft-argmin locks towards them; the
//! vertex fit undoes that, and the median removes the fit's per-pixel noise while keeping edges.
//! Chosen on generated scenes (assets/training/README.md, "The matching step" and "The coarse
//! level"): band 5, census 7 x 7, P1 0.04, P2 0.8 (in units of the normalized Hamming distance),
//! the median's 11 taps; the coarse level's prior 0.3 truncated at 4 px of the coarse level.
use crate::error::Result;
use crate::tensor::Tensor;

pub const BAND: usize = 5;
pub const CENSUS: usize = 7;
pub const P1: f32 = 0.04;
pub const P2: f32 = 0.8;
pub const MEDIAN: usize = 11;
/// The coarse level's census window, median and the network's prior (weight, truncation in pixels
/// of the coarse level).
pub const COARSE_CENSUS: usize = 5;
pub const COARSE_MEDIAN: usize = 5;
pub const PRIOR_WEIGHT: f32 = 0.3;
pub const PRIOR_TRUNCATION: f32 = 4.0;
/// Where the network's disparity jumps (max - min over `JUMP_WINDOW` x `JUMP_WINDOW` coarse
/// pixels) by more than `JUMP_LOW` coarse px, its prior weakens, and it is gone from `JUMP_HIGH` on.
pub const JUMP_WINDOW: usize = 3;
pub const JUMP_LOW: f32 = 2.0;
pub const JUMP_HIGH: f32 = 6.0;
/// The coarse level searches at most this many whole disparities either side of the middle of its
/// range (SGM's band holds 2 x 16 + 1 candidates).
pub const COARSE_HALF_RANGE: usize = 16;
/// Columns whose network match lands closer than this to the right view's left edge keep the
/// network's disparity as the band's centre (the coarse level's windows reach 2 x 2 px beyond).
pub const BORDER: f32 = 4.0;

/// The colour-guided outlier filter after the median (`Tensor::weighted_median_filter` on the
/// left view): a 5 x 5 window of taps 4 px apart, colour distances at sigma 0.12 (of RGB in
/// [0, 1]); a pixel keeps its disparity unless the window's weighted median is more than 1 px
/// from it. Fattened foreground at a depth edge takes the disparity of the pixels coloured like
/// it; slanted surfaces keep their sub-pixel values (the plane fits need them).
pub const GUIDED_RADIUS: usize = 2;
pub const GUIDED_DILATION: usize = 4;
pub const GUIDED_SIGMA: f32 = 0.12;
pub const GUIDED_MAX_DIFF: f32 = 1.0;

/// Rows of context a strip carries above and below the rows it keeps (`refine_in_strips`): the
/// census, median and guided windows need 3, 5 and 8, the vertical SGM paths as many as they can get.
pub const STRIP_OVERLAP: usize = 32;

/// The disparity (B, 1, H, W) of the pair `left`, `right` ((B, 3, H, W) in [0, 1]) that the
/// two levels find with the network's `disp` as the coarse level's prior, over 0 ..= `max_disp`,
/// clamped at 0. A pair whose band costs would exceed the device's largest storage binding
/// (full-size Middlebury pairs on lavapipe's 128 MiB) runs in horizontal strips that do fit (the
/// coarse level's costs are smaller than the band's).
pub fn refine(left: &Tensor, right: &Tensor, disp: &Tensor, max_disp: f32) -> Result<Tensor> {
    let [b, _, _, w] = crate::ops::dims4("subpixel::refine", "left", left)?;
    let limit = left.device().limits().max_storage_buffer_binding_size as usize;
    refine_in_strips(left, right, disp, max_disp, limit / (b * (2 * BAND + 1) * w * 4).max(1))
}

/// The coarse level's grid for a range of `max_disp` px: its downscale f, the smallest power of 2
/// (at least 2) at which the range fits `COARSE_HALF_RANGE` either side of its middle, and that
/// half range (coarse pixels; candidates 0 ..= 2 half).
pub fn coarse_grid(max_disp: f32) -> (usize, usize) {
    let half = |f: usize| (max_disp / (2 * f) as f32).ceil() as usize;
    let mut f = 2;
    while half(f) > COARSE_HALF_RANGE {
        f *= 2;
    }
    (f, half(f))
}

/// `refine` over strips of at most `max_rows` rows (STRIP_OVERLAP of them context on each
/// inner side), each keeping its middle rows: the vertical SGM paths see only their strip, so
/// the result is the whole-image step's up to those paths' reach across the strip borders.
pub fn refine_in_strips(left: &Tensor, right: &Tensor, disp: &Tensor, max_disp: f32, max_rows: usize) -> Result<Tensor> {
    if !(max_disp.is_finite() && max_disp > 0.0) {
        return crate::error::arg_err("subpixel::refine", format!("max_disp must be > 0, got {max_disp}"));
    }
    let h = left.shape()[2];
    if h <= max_rows || max_rows <= 2 * STRIP_OVERLAP {
        // One pass (which reports the device limit if even a minimal strip is over it).
        return refine_strip(left, right, disp, max_disp);
    }
    let keep = max_rows - 2 * STRIP_OVERLAP;
    let mut parts = Vec::new();
    let mut y0 = 0;
    while y0 < h {
        let y1 = (y0 + keep).min(h);
        let (a, z) = (y0.saturating_sub(STRIP_OVERLAP), (y1 + STRIP_OVERLAP).min(h));
        let rows = |t: &Tensor| t.slice(2, a as i64, z as i64, 1);
        let strip = refine_strip(&rows(left)?, &rows(right)?, &rows(disp)?, max_disp)?;
        parts.push(strip.slice(2, (y0 - a) as i64, (y1 - a) as i64, 1)?);
        y0 = y1;
    }
    Tensor::cat(&parts, 2)
}

fn refine_strip(left: &Tensor, right: &Tensor, disp: &Tensor, max_disp: f32) -> Result<Tensor> {
    let (gl, gr) = (super::grey(left)?, super::grey(right)?);
    // Where the network's match falls outside the right view (the left border's occluded
    // columns) the right view cannot decide: the coarse level's answer there would be the best of
    // mismatches, so the band stays around the network's disparity there (the coarse one from
    // BORDER px inside the view on, over a one-pixel ramp).
    let w = left.shape()[3];
    let xs: Vec<f32> = (0..w).map(|x| x as f32).collect();
    let inside = Tensor::from_slice(left.device(), &xs, &[1, 1, 1, w])?.sub(disp)?.ramp(BORDER, BORDER + 1.0, 1.0)?;
    let centre = disp.add(&coarse(&gl, &gr, disp, max_disp)?.sub(disp)?.mul(&inside)?)?;
    // round(max(D, 0)) + the vertex of the aggregated band (`Tensor::sgm_disparity`).
    let stepped = gl.census_costs(&gr, &centre, BAND, CENSUS / 2)?.sgm_disparity(&centre, P1, P2)?;
    let smoothed = stepped.median_blur([1, MEDIAN])?.median_blur([MEDIAN, 1])?;
    smoothed.weighted_median_filter(left, GUIDED_RADIUS, GUIDED_SIGMA, GUIDED_DILATION, GUIDED_MAX_DIFF)?.clamp(Some(0.0), None)
}

/// The coarse level on grey views (B, 1, H, W): every whole disparity of the range at
/// `coarse_grid`, the network's `disp` as the prior; back at (H, W) in input pixels.
fn coarse(gl: &Tensor, gr: &Tensor, disp: &Tensor, max_disp: f32) -> Result<Tensor> {
    let [b, _, h, w] = crate::ops::dims4("subpixel::refine", "left", gl)?;
    let (f, half) = coarse_grid(max_disp);
    // Replicated borders up to a multiple of f, then f x f boxes (the disparity in coarse pixels).
    let (ph, pw) = (h.next_multiple_of(f), w.next_multiple_of(f));
    let small = |x: &Tensor| {
        x.pad(&[0, (pw - w) as i64, 0, (ph - h) as i64], crate::ops::PadMode::Replicate, 0.0)?.avg_pool2d(
            [f, f],
            None,
            [0, 0],
            false,
            true,
            None,
        )
    };
    let (sl, sr, sd) = (small(gl)?, small(gr)?, small(disp)?.mul_scalar(1.0 / f as f32)?);
    // The band's middle at `half` everywhere: candidate k is disparity k, 0 ..= 2 half.
    let middle = Tensor::full(gl.device(), &[b, 1, ph / f, pw / f], half as f32)?;
    let census = sl.census_costs(&sr, &middle, half, COARSE_CENSUS / 2)?;
    let costs = census.disparity_prior(&sd, 1.0, PRIOR_TRUNCATION, Some(&prior_weight(&sd)?))?;
    let d = costs.sgm_disparity(&middle, P1, P2)?.median_blur([1, COARSE_MEDIAN])?.median_blur([COARSE_MEDIAN, 1])?;
    d.interpolate(Some(&[ph, pw]), None, "nearest", None)?.mul_scalar(f as f32)?.slice(2, 0, h as i64, 1)?.slice(3, 0, w as i64, 1)
}

/// The prior's weight per pixel of the coarse level: `PRIOR_WEIGHT`, ramped down to 0 where the
/// network's own disparity `sd` (B, 1, h, w) jumps by `JUMP_LOW` ..= `JUMP_HIGH` coarse px within
/// the `JUMP_WINDOW` x `JUMP_WINDOW` window: next to its depth edges the network fattens and blurs,
/// so there the census costs decide alone.
pub fn prior_weight(sd: &Tensor) -> Result<Tensor> {
    let r = JUMP_WINDOW / 2;
    let max = |x: &Tensor| x.max_pool2d([JUMP_WINDOW, JUMP_WINDOW], Some([1, 1]), [r, r], [1, 1], false);
    let jump = max(sd)?.add(&max(&sd.neg()?)?)?;
    jump.ramp(JUMP_HIGH, JUMP_LOW, PRIOR_WEIGHT)
}
