//! Where the left view has no texture above its noise, no matcher sees the surface, and the
//! normals of its disparity (the branch's, the plane fits', N_init) are noise: predict replaces
//! them there by a wide box mean of the same normals, the large-scale shape that the textured
//! surroundings do constrain. A textured pixel keeps its normal; the weight between is a ramp of
//! a texture measure (`texture_confidence`), the way OpenCV's block matcher gates matches with
//! its texture threshold, except that the output stays dense.
//!
//! The rule and its constants come from `assets/training/texture-fallback/prototype.py` on
//! held-out generated scenes (seed 770001; 16 of each of hard, scenes, floor and dense at
//! 256x384, 8 at 512x768): mean normal error 16.96 -> 15.09, 12.05 -> 11.53, 11.28 -> 10.86 and
//! 22.09 -> 21.51 degrees at 256x384 (assets/training/README.md, "Normals where the view has no
//! texture").
use crate::error::{Error, Result};
use crate::models::diffusion::normal::l2_normalize;
use crate::tensor::Tensor;

/// The window (pixels) of the local standard deviation that measures texture.
pub const TEXTURE_WINDOW: usize = 33;
/// The texture (local standard deviation above the noise, in multiples of the noise) below which
/// the smoothed normals replace the predicted ones, and above which the predicted ones stay.
pub const TEXTURE_RAMP: [f32; 2] = [2.0, 5.0];
/// The window (pixels) of the box mean of the normals used where there is no texture.
pub const SMOOTH_WINDOW: usize = 65;
/// The box means run at 1 / `BOX_SCALE` of the size: on `BOX_SCALE`-pixel cell means, with a
/// box of `window / BOX_SCALE` taps (rounded to odd), upsampled back (bilinear). At full size the
/// 65-tap windows cost 0.4 s of predict at 512x768 on lavapipe; the quarter size measures the same
/// or better on the held-out sets (15.09 against 15.13 degrees on hard; no set worse, none better by more than 0.09).
pub const BOX_SCALE: usize = 4;
/// The smallest noise level (of [0, 1] images) assumed, so that a synthetic image without any
/// noise still has a finite texture measure.
pub const MIN_NOISE: f32 = 1e-4;

/// About an f x f box mean of x (B, C, H, W) at stride 1 over the pixels inside the image, at
/// 1 / `BOX_SCALE` of the size: the cell means (partial cells at the bottom and right over their
/// pixels) and their box mean of `f / BOX_SCALE` taps rounded to odd (two 1-D passes, the same as
/// one 2-D pass with count_include_pad=False), (B, C, ceil(H / BOX_SCALE), ceil(W / BOX_SCALE)).
pub fn box_mean_small(x: &Tensor, f: usize) -> Result<Tensor> {
    let (k, t) = (BOX_SCALE, (f / BOX_SCALE) | 1);
    let r = t / 2;
    let cells = x.avg_pool2d([k, k], None, [0, 0], true, false, None)?;
    cells.avg_pool2d([1, t], Some([1, 1]), [0, r], false, false, None)?.avg_pool2d([t, 1], Some([1, 1]), [r, 0], false, false, None)
}

/// x at the size (H, W) (bilinear, align_corners=False).
fn upsample(x: &Tensor, [h, w]: [usize; 2]) -> Result<Tensor> {
    x.interpolate(Some(&[h, w]), None, "bilinear", Some(false))
}

/// The standard deviation of white noise in a grey image (B, 1, H, W) (H, W >= 3), one per batch
/// item (B, 1, 1, 1): Immerkaer's estimator (1996), the mean absolute response to the 3 x 3 mask
/// [1 -2 1; -2 4 -2; 1 -2 1] (which cancels every locally linear image) times sqrt(pi / 2) / 6.
/// The mask is the outer product of two second differences, taken as one along x and one along
/// y (six shifted slices: a fifth of a 1-channel conv2d's time on lavapipe).
pub fn noise_sigma(grey: &Tensor) -> Result<Tensor> {
    let [_, c, h, w] = crate::ops::dims4("noise_sigma", "grey image", grey)?;
    if c != 1 || h < 3 || w < 3 {
        return Err(Error::Shape {
            op: "noise_sigma".into(),
            msg: format!("the grey image must be (B, 1, H, W) with H, W >= 3, got {:?}", grey.shape()),
        });
    }
    let second_difference = |x: &Tensor, dim: i64, n: i64| -> Result<Tensor> {
        let [a, b, c] = [0, 1, 2].map(|k| x.slice(dim, k, n - 2 + k, 1));
        a?.add(&c?)?.sub(&b?.mul_scalar(2.0)?)
    };
    let response = second_difference(&second_difference(grey, 3, w as i64)?, 2, h as i64)?.abs()?;
    response.mean_dims(&[2, 3], true)?.mul_scalar((std::f32::consts::PI / 2.0).sqrt() / 6.0)
}

/// Checks that `image` is (B, 3, H, W) and returns (H, W).
fn check_image(op: &str, image: &Tensor) -> Result<[usize; 2]> {
    let [_, c, h, w] = crate::ops::dims4(op, "image", image)?;
    if c != 3 {
        return Err(Error::Shape { op: op.into(), msg: format!("the image must be (B, 3, H, W), got {:?}", image.shape()) });
    }
    Ok([h, w])
}

/// The texture confidence (B, 1, H, W) in [0, 1] of an image (B, 3, H, W) in [0, 1]: the local
/// standard deviation of its grey (channel mean) over `TEXTURE_WINDOW` (`box_mean_small`), less
/// the noise (`noise_sigma`) in quadrature, in multiples of the noise, through `TEXTURE_RAMP`, at
/// 1 / `BOX_SCALE` of the size and upsampled back.
pub fn texture_confidence(image: &Tensor) -> Result<Tensor> {
    check_image("texture_confidence", image)?;
    confidence_of_grey(&crate::models::stereo::grey(image)?)
}

/// `texture_confidence` of a grey image (B, 1, H, W).
fn confidence_of_grey(grey: &Tensor) -> Result<Tensor> {
    let [_, _, h, w] = crate::ops::dims4("texture_confidence", "grey image", grey)?;
    let sigma = noise_sigma(grey)?.clamp(Some(MIN_NOISE), None)?;
    let mean = box_mean_small(grey, TEXTURE_WINDOW)?;
    let var = box_mean_small(&grey.mul(grey)?, TEXTURE_WINDOW)?.sub(&mean.mul(&mean)?)?;
    let texture = var.sub(&sigma.mul(&sigma)?)?.relu()?.sqrt()?.div(&sigma)?;
    let [lo, hi] = TEXTURE_RAMP;
    upsample(&texture.ramp(lo, hi, 1.0)?, [h, w])
}

/// `normals` (B, 3, H, W) of the pair whose left view is `image` (B, 3, H, W), blended by the
/// texture confidence (`texture_confidence`) with their box mean over `SMOOTH_WINDOW`
/// (`box_mean_small`, upsampled back, renormalized) and renormalized.
///
/// `valid` (h, w): only the top-left h x w pixels are the pair (the rest padding, as predict
/// pads to the model's stride). The rule then sees those pixels alone (replicated padding has
/// no noise and would lower the noise estimate) and the padding takes their edge's values.
/// None: every pixel.
pub fn smooth_textureless(image: &Tensor, normals: &Tensor, valid: Option<[usize; 2]>) -> Result<Tensor> {
    let op = "smooth_textureless";
    let [ph, pw] = check_image(op, image)?;
    if normals.shape() != image.shape() {
        return Err(Error::Shape {
            op: op.into(),
            msg: format!("the normals must be (B, 3, H, W) like the image {:?}, got {:?}", image.shape(), normals.shape()),
        });
    }
    let [h, w] = valid.unwrap_or([ph, pw]);
    if h == 0 || w == 0 || h > ph || w > pw {
        return Err(Error::Shape { op: op.into(), msg: format!("the valid region {h}x{w} must lie inside the image's {ph}x{pw}") });
    }
    // The grey from the whole image (its channel slices are views of the buffer), then cropped.
    let crop = |x: &Tensor| if (h, w) == (ph, pw) { Ok(x.clone()) } else { x.slice(2, 0, h as i64, 1)?.slice(3, 0, w as i64, 1) };
    let (grey, normals) = (crop(&crate::models::stereo::grey(image)?)?, crop(normals)?);
    let c = confidence_of_grey(&grey)?;
    let smooth = l2_normalize(&upsample(&box_mean_small(&normals, SMOOTH_WINDOW)?, [h, w])?, 1e-6)?;
    let out = l2_normalize(&smooth.lerp(&normals, &c)?, 1e-6)?;
    if (h, w) == (ph, pw) {
        return Ok(out);
    }
    out.pad(&[0, (pw - w) as i64, 0, (ph - h) as i64], crate::ops::PadMode::Replicate, 0.0)
}
