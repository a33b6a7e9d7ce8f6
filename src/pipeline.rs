//! The inference pipeline as a library: load a model folder (`GeoStereo::load`, or the bundled
//! model), predict a rectified pair (`GeoStereo::predict`): disparity, the normal branch's normals,
//! N_init, and with intrinsics depth and a point cloud. The CLI's predict and eval, the training
//! report and the benchmark all run this; the CLI only reads and writes files.
//!
//! The pair is padded (replicated borders) to the model's stride and the results cropped back, so
//! any size works. The normal branch is deterministic in its default one-step mode and seeded in
//! DDIM mode, so a prediction is reproducible.
//!
//! ```no_run
//! use geostereo::pipeline::{GeoStereo, Options};
//! use geostereo::io::image::read_rgb;
//! # fn main() -> geostereo::Result<()> {
//! let model = GeoStereo::bundled()?;
//! let (left, right) = (read_rgb("im0.png")?, read_rgb("im1.png")?);
//! let p = model.predict(&left, &right, &Options::default())?;
//! println!("disparity {}x{}, mean {}", p.disparity.width, p.disparity.height,
//!          p.disparity.data.iter().sum::<f32>() / p.disparity.data.len() as f32);
//! let normals = &p.normals.data; // (3, H, W) unit vectors, OpenCV camera frame
//! # let _ = normals; Ok(())
//! # }
//! ```
use crate::error::{Error, Result};
use crate::geometry::{depth_from_disparity, point_cloud, Intrinsics, PointCloud, PLANE_TEMPERATURE, PLANE_WINDOW};
use crate::io::pfm::FloatImage;
pub use crate::models::diffusion::normal::Sampling;
use crate::models::diffusion::normal::{l2_normalize, n_init, NormalBranch, NormalParams};
use crate::models::geostereo::{load_normal, load_stereo};
use crate::models::stereo::StereoBranch;
use crate::nn::Params;
use crate::ops::stereo::coupling::PlaneFits;
use crate::ops::PadMode;
use crate::tensor::Tensor;
use crate::Device;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The bundled default model's stereo weights (trained by this engine, see assets/model/README.md);
/// its normal branch is `assets/model/normal/`.
pub const BUNDLED: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/model/stereo.safetensors");

/// The seed of the normal branch's sampling noise in DDIM mode unless asked otherwise.
pub const NOISE_SEED: u64 = 0x5a3d;

/// The largest side the normal branch runs at by default. It trains on 64 x 128 scenes; on
/// synthetic 256 x 384 scenes the bundled branch is more accurate at half size than at full size
/// (mean of `synthetic:16`, `:hard`, `:floor` 21.18 against 21.75 degrees; at a quarter size
/// 20.82, but worse on two of the three), at a quarter of the cost.
pub const AUTO_MAX_SIDE: usize = 200;

/// A loaded model's weights: the stereo branch and, when the model folder has one, the normal
/// branch (all frozen).
pub struct Model {
    pub stereo: StereoBranch,
    pub stereo_params: Params,
    pub normal: Option<(NormalBranch, NormalParams)>,
}

impl Model {
    /// A stereo branch alone with its weights (frozen); normals are N_init.
    pub fn stereo_only(stereo: StereoBranch, p: &Params) -> Model {
        Model { stereo, stereo_params: p.frozen(), normal: None }
    }

    /// This model with its light stereo branch's `argmin_radius` set for the run (None: the
    /// weights' config), as predict's and eval's `--argmin-radius`.
    pub fn with_argmin_radius(mut self, radius: Option<usize>) -> Result<Model> {
        if let Some(r) = radius {
            self.stereo.set_argmin_radius(r)?;
        }
        Ok(self)
    }

    /// The stereo weights at `weights` (a weights file, a stereo stage's checkpoint, or a model
    /// folder holding `stereo.safetensors`) and the normal branch of their folder
    /// (`<folder>/normal/`, see `models::geostereo`) when it has one and `with_normal`.
    pub fn load(dev: &Device, weights: &Path, with_normal: bool) -> Result<Model> {
        let file = if weights.is_dir() { weights.join("stereo.safetensors") } else { weights.to_path_buf() };
        if !file.is_file() {
            return Err(Error::Io { path: file.display().to_string(), msg: "no such weights file (pass --weights FILE)".into() });
        }
        let (stereo, p) = load_stereo(dev, &file)?;
        let dir = file.parent().unwrap_or(Path::new(".")).join("normal");
        let normal = if with_normal && dir.join("unet/config.json").is_file() {
            let (_, b, np) = load_normal(dev, &dir)?;
            Some((b, NormalParams { unet: np.unet.frozen(), vae: np.vae.frozen() }))
        } else {
            None
        };
        Ok(Model { normal, ..Model::stereo_only(stereo, &p) })
    }

    /// The model's parameter count (both branches).
    pub fn num_parameters(&self) -> usize {
        self.stereo_params.num_elements() + self.normal.as_ref().map_or(0, |(_, p)| p.unet.num_elements() + p.vae.num_elements())
    }
}

/// How to run a model on a pair.
#[derive(Debug, Clone)]
pub struct Options {
    /// Skip the normal branch (normals are N_init).
    pub stereo_only: bool,
    /// How the normal branch samples (default: the deterministic one step).
    pub sampling: Sampling,
    /// The normal branch's input downscale (a power of 2); None: `auto_downscale` of the size.
    pub normal_downscale: Option<usize>,
    /// The largest disparity expected, in input pixels; beyond the stereo branch's range the branch
    /// runs on the pair downscaled by `stereo_downscale`. None: the branch's range.
    pub max_disp: Option<usize>,
    /// The left-right consistency check and fill (`Tensor::lr_consistency_fill`) with this
    /// largest difference in pixels: the stereo branch also runs on the mirrored pair for the
    /// right view's disparity (twice its time). None: the left view's disparity as it comes.
    pub lr_check: Option<f32>,
    /// The sub-pixel matching step on the disparity (`models::stereo::subpixel`). N_init and the
    /// normal branch take the disparity after it: D2N of the stepped and median-filtered
    /// disparity is 3-11 degrees better on generated scenes than of the branch's own.
    pub subpixel: bool,
    /// The normal branch's normals smoothed where the left view has no texture above its noise
    /// (`models::textureless`).
    pub smooth_textureless: bool,
    /// With intrinsics the prediction has depth and a point cloud.
    pub intrinsics: Option<Intrinsics>,
    /// Points beyond this depth (metres) are dropped from the point cloud.
    pub z_far: f32,
}

impl Default for Options {
    fn default() -> Options {
        Options {
            stereo_only: false,
            sampling: Sampling::OneStep,
            normal_downscale: None,
            max_disp: None,
            lr_check: None,
            subpixel: true,
            smooth_textureless: true,
            intrinsics: None,
            z_far: f32::INFINITY,
        }
    }
}

/// `Options` resolved for a model and an input size: what `forward_at` runs.
#[derive(Debug, Clone, Copy)]
pub struct Plan {
    pub sampling: Sampling,
    /// The normal branch runs on the pair downscaled by this power of 2 (2x2 box filter; the
    /// disparity divided by it) and its normals are upsampled back (bilinear, renormalized).
    /// N_init is always computed at the full size.
    pub normal_downscale: usize,
    /// The stereo branch runs on the pair downscaled by this power of 2 (2x2 box filter), its
    /// disparity upsampled back (bilinear) and multiplied by it: k times the branch's range.
    pub stereo_downscale: usize,
    /// Run the normal branch (the model has one and the options did not skip it).
    pub normals: bool,
    /// `Options::lr_check`.
    pub lr_check: Option<f32>,
    /// `Options::subpixel`.
    pub subpixel: bool,
    /// `Options::smooth_textureless`.
    pub smooth_textureless: bool,
    /// The camera of the plane-fit normals: `Options::intrinsics` or `Intrinsics::assumed`.
    pub camera: crate::ops::stereo::coupling::Camera,
    /// The unpadded input's (H, W): the textureless smoothing looks at these pixels only, so
    /// that the replicated padding (whose second differences are 0) does not lower the noise
    /// estimate (by 6 % on Motorcycle's 741x500 padded to 768x512) or enter the box means.
    pub size: [usize; 2],
}

impl Plan {
    /// The plan for an unpadded (h, w) input: the downscales follow the input's size, not the
    /// padded one's.
    pub fn new(m: &Model, o: &Options, h: usize, w: usize) -> Result<Plan> {
        if let Some(v) = o.lr_check.filter(|v| !(v.is_finite() && *v >= 0.0)) {
            return Err(Error::Argument { op: "predict".into(), msg: format!("lr_check must be a number >= 0, got {v}") });
        }
        let stereo_downscale = match o.max_disp {
            Some(md) => stereo_downscale(m.stereo.config().max_disp(), md)?,
            None => 1,
        };
        Ok(Plan {
            sampling: o.sampling,
            normal_downscale: o.normal_downscale.unwrap_or_else(|| auto_downscale(h, w)),
            stereo_downscale,
            normals: m.normal.is_some() && !o.stereo_only,
            lr_check: o.lr_check,
            subpixel: o.subpixel,
            smooth_textureless: o.smooth_textureless,
            camera: o.intrinsics.unwrap_or_else(|| Intrinsics::assumed(h, w)).camera(),
            size: [h, w],
        })
    }

    /// The disparity range the plan covers, in input pixels.
    pub fn max_disp(&self, m: &Model) -> f32 {
        (m.stereo.config().max_disp() * self.stereo_downscale) as f32
    }

    /// N_init's D2N range: the disparity range times the normal branch's headroom when the plan
    /// runs the branch (its N_init is the branch's), else the range.
    pub fn d2n_max_disp(&self, m: &Model) -> f32 {
        let headroom = m.normal.as_ref().filter(|_| self.normals).map_or(1.0, |(b, _)| b.d2n_headroom);
        self.max_disp(m) * headroom
    }
}

/// The smallest power of 2 (at most 8) by which a pair must be downscaled so that disparities
/// up to `max_disp` input pixels fall in a branch's range `branch_max_disp`.
pub fn stereo_downscale(branch_max_disp: usize, max_disp: usize) -> Result<usize> {
    let k = max_disp.div_ceil(branch_max_disp.max(1)).max(1).next_power_of_two();
    if k > 8 {
        return Err(Error::Argument {
            op: "predict".into(),
            msg: format!("--max-disp {max_disp} is more than 8 times the stereo branch's range of {branch_max_disp} px"),
        });
    }
    Ok(k)
}

/// The smallest power of 2 that brings the larger side of (h, w) to at most `AUTO_MAX_SIDE`.
pub fn auto_downscale(h: usize, w: usize) -> usize {
    let mut k = 1;
    while h.max(w) > AUTO_MAX_SIDE * k && k < 8 {
        k *= 2;
    }
    k
}

/// What a model predicts for one pair, each (C, H, W) row-major at the input's size.
pub struct Inference {
    pub disparity: Vec<f32>,
    /// D2N of the disparity.
    pub n_init: Vec<f32>,
    /// The calibrated normals of planes fitted to the disparity (`Tensor::plane_normals`).
    pub plane_normals: Vec<f32>,
    /// The normal branch's normals (None without one, or when the plan skips it).
    pub normals: Option<Vec<f32>>,
    /// The disparity range the plan covered, in input pixels.
    pub max_disp: f32,
    /// The range N_init's D2N used (`Plan::d2n_max_disp`).
    pub d2n_max_disp: f32,
}

/// The model's graph on a padded pair (1, 3, H, W) (H, W multiples of `size_multiple`), recorded
/// in inference mode: [D_final clamped at 0, N_init, the plane-fit normals, the normal branch's
/// normals (when planned)].
pub fn forward_at(dev: &Device, m: &Model, l: &Tensor, r: &Tensor, plan: &Plan) -> Result<Vec<Tensor>> {
    let (k, s) = (plan.normal_downscale, plan.stereo_downscale);
    if !k.is_power_of_two() {
        return Err(Error::Argument { op: "predict".into(), msg: format!("the normal branch's downscale must be a power of 2, got {k}") });
    }
    if !s.is_power_of_two() {
        return Err(Error::Argument { op: "predict".into(), msg: format!("the stereo branch's downscale must be a power of 2, got {s}") });
    }
    let max_disp = plan.max_disp(m);
    let [_, _, h, w] = crate::ops::dims4("predict", "left image", l)?;
    let pool = |x: &Tensor, k: usize| x.avg_pool2d([k, k], None, [0, 0], false, true, None);
    dev.no_grad(|| {
        let disparity = |l: &Tensor, r: &Tensor| -> Result<Tensor> {
            dev.scope("stereo branch", || {
                let d = if s == 1 {
                    m.stereo.forward(&m.stereo_params, l, r)?.d_final
                } else {
                    let small = m.stereo.forward(&m.stereo_params, &pool(l, s)?, &pool(r, s)?)?.d_final;
                    small.interpolate(Some(&[h, w]), None, "bilinear", Some(false))?.mul_scalar(s as f32)?
                };
                d.clamp(Some(0.0), None)
            })
        };
        let mut d = disparity(l, r)?;
        if let Some(max_diff) = plan.lr_check {
            // The mirrored pair (right mirrored as the left view) has the right view's disparity, mirrored.
            let right_view = disparity(&r.flip(&[3])?, &l.flip(&[3])?)?.flip(&[3])?;
            d = dev.scope("lr check", || d.lr_consistency_fill(&right_view, max_diff))?;
        }
        if plan.subpixel {
            d = dev.scope("sub-pixel step", || crate::models::stereo::subpixel::refine(l, r, &d, max_disp))?;
        }
        let plane = dev.scope("plane fits", || d.plane_fits(plan.camera, PLANE_WINDOW, PLANE_TEMPERATURE))?;
        let Some((b, np)) = m.normal.as_ref().filter(|_| plan.normals) else {
            let n_init = dev.scope("D2N", || n_init(&d, max_disp))?;
            return Ok(vec![d, n_init, plane.normals]);
        };
        dev.scope("normal branch", || {
            let (mut normals, n_init) = branch_at(b, np, [l, r, &d], Some(&plane), max_disp, k, plan.sampling)?;
            if plan.smooth_textureless {
                normals =
                    dev.scope("textureless smoothing", || crate::models::textureless::smooth_textureless(l, &normals, Some(plan.size)))?;
            }
            Ok(vec![d.clone(), n_init, plane.normals.clone(), normals])
        })
    })
}

/// The normal branch on [left, right, disparity] at a downscale `k` (a power of 2; 1: at the
/// pair's size), `plane` the plane fits at the pair's size (their normals pooled for the branch):
/// (its normals upsampled back, the plane fits' where the disparity is planar (`trust_planar`),
/// N_init at the pair's size). What predict and the normal stage's validation run.
pub fn branch_at(
    b: &NormalBranch,
    np: &NormalParams,
    [l, r, d]: [&Tensor; 3],
    plane: Option<&PlaneFits>,
    max_disp: f32,
    k: usize,
    sampling: Sampling,
) -> Result<(Tensor, Tensor)> {
    let plane_normals = plane.map(|p| &p.normals);
    if k == 1 {
        return b.predict(np, [l, r, d], plane_normals, max_disp, sampling);
    }
    let small = downscale_for_normals([l, r, d], k)?;
    let small_plane = plane_normals.map(|n| pool_normals(n, k)).transpose()?;
    let (normals, _) = b.predict(np, [&small[0], &small[1], &small[2]], small_plane.as_ref(), max_disp / k as f32, sampling)?;
    let n_init = l.device().scope("N_init at full size", || b.init_normals(d, max_disp, plane_normals))?;
    let [_, _, h, w] = crate::ops::dims4("normal branch", "left image", l)?;
    let up = upscale_normals(&normals, [h, w])?;
    let up = match (plane, plane_fusion()?) {
        // Upsampling blurs the branch's normals across edges and fine structure, where the
        // full-size plane fits are sharp and, where the disparity is planar, right.
        (Some(plane), PlaneFusion::Gate) => trust_planar(&up, plane)?,
        (Some(plane), PlaneFusion::FuseThenGate(s)) => trust_planar(&up.fuse_plane_fits(&plane.normals, s, 1e-6)?, plane)?,
        _ => up,
    };
    Ok((up, n_init))
}

/// Where the disparity is planar, the plane fits are more accurate than anything the branch
/// learned at its downscale: below `PLANAR_RESIDUAL[0]` px of fit residual (the best of the
/// windows that vote at a pixel, `Tensor::plane_fits`) they replace the branch's upsampled
/// normals, above `PLANAR_RESIDUAL[1]` they leave them, linearly in between. Chosen on the
/// held-out generated sets at 512x768 (hard thresholds 0.07-0.2 and ramps within 0.05 degrees of
/// each other; better alone than after `fuse_plane_fits`; assets/training/README.md, "Trusting
/// the plane fits where the disparity is planar").
pub const PLANAR_RESIDUAL: [f32; 2] = [0.05, 0.2];

/// `normals` (B, 3, H, W) with the plane fits' normals where the disparity is planar
/// (`PLANAR_RESIDUAL`), normalized; what predict gives a downscaled branch's upsampled normals.
pub fn trust_planar(normals: &Tensor, plane: &PlaneFits) -> Result<Tensor> {
    let [lo, hi] = PLANAR_RESIDUAL;
    let g = plane.residual.ramp(hi, lo, 1.0)?;
    l2_normalize(&normals.lerp(&plane.normals, &g)?, 1e-6)
}

/// `Tensor::fuse_plane_fits`' scale as v9's first bundle ran it before the planar gate
/// (GEOSTEREO_PLANE_FUSION=0.0152): the plane fits' weight exp(-(1 - cos) / s), about
/// exp(-(angle / 10 degrees)^2), chosen then on the held-out generated sets (assets/training/README.md,
/// "The branch's normals and the full-size plane fits").
pub const PLANE_FUSION_SCALE: f32 = 0.0152;

/// How a downscaled branch's upsampled normals meet the full-size plane fits.
enum PlaneFusion {
    /// As they are (GEOSTEREO_PLANE_FUSION=0).
    Off,
    /// `trust_planar` (the default).
    Gate,
    /// `fuse_plane_fits` at this scale, then `trust_planar` (GEOSTEREO_PLANE_FUSION=scale > 0).
    FuseThenGate(f32),
}

/// GEOSTEREO_PLANE_FUSION, for measuring the rules against each other.
fn plane_fusion() -> Result<PlaneFusion> {
    let Ok(v) = std::env::var("GEOSTEREO_PLANE_FUSION") else {
        return Ok(PlaneFusion::Gate);
    };
    match v.trim().parse::<f32>() {
        Ok(0.0) => Ok(PlaneFusion::Off),
        Ok(s) if s > 0.0 && s.is_finite() => Ok(PlaneFusion::FuseThenGate(s)),
        _ => crate::error::arg_err("GEOSTEREO_PLANE_FUSION", format!("must be 0 (off) or a finite scale > 0, got {v:?}")),
    }
}

/// The normal branch's inputs at a downscale `k` (a power of 2): the pair by a k x k box filter,
/// the disparity too and divided by k (pixels of the smaller view). The normal and joint stages'
/// `normal_downscale` trains on what this gives.
pub fn downscale_for_normals([left, right, disparity]: [&Tensor; 3], k: usize) -> Result<[Tensor; 3]> {
    let pool = |x: &Tensor| x.avg_pool2d([k, k], None, [0, 0], false, true, None);
    Ok([pool(left)?, pool(right)?, pool(disparity)?.mul_scalar(1.0 / k as f32)?])
}

/// Unit normals (B, 3, H, W) at a downscale `k`: a k x k box filter, renormalized (the plane-fit
/// N_init of a downscaled normal branch, and the ground truth it trains against).
pub fn pool_normals(normals: &Tensor, k: usize) -> Result<Tensor> {
    l2_normalize(&normals.avg_pool2d([k, k], None, [0, 0], false, true, None)?, 1e-6)
}

/// The normal branch's normals (B, 3, h, w) at a downscale, back at (H, W): bilinear, unit length.
/// Also for a `pixel_residual` branch: adding its upsampled change to the full-size N_init instead
/// re-adds the full-size plane fits' noise that the pooled ones average out (0.1-1.0 degrees worse
/// on every held-out generated set at 256x384 and 512x768; assets/training/README.md).
pub fn upscale_normals(normals: &Tensor, [h, w]: [usize; 2]) -> Result<Tensor> {
    l2_normalize(&normals.interpolate(Some(&[h, w]), None, "bilinear", Some(false))?, 1e-6)
}

/// The multiple of the input size that `forward_at` needs: the stereo branch's times its downscale
/// and, with the normal branch planned, the branch's own times its downscale.
pub fn size_multiple(m: &Model, plan: &Plan) -> usize {
    let lcm = |a: usize, b: usize| {
        let (mut x, mut y) = (a, b);
        while y != 0 {
            (x, y) = (y, x % y);
        }
        a / x * b
    };
    let stereo = m.stereo.config().size_multiple().max(8) * plan.stereo_downscale;
    match m.normal.as_ref().filter(|_| plan.normals) {
        Some((b, _)) => lcm(stereo, b.size_multiple() * plan.normal_downscale),
        None => stereo,
    }
}

/// Checks one input image: 3 channels, finite values; `what` names it in errors.
fn check_image(what: &str, im: &FloatImage) -> Result<()> {
    let n = im.channels * im.height * im.width;
    if im.channels != 3 || im.height == 0 || im.width == 0 || im.data.len() != n {
        return Err(Error::Shape {
            op: "predict".into(),
            msg: format!(
                "{what} must be 3 x H x W with H, W > 0 ({} values), got {} x {} x {} ({} values)",
                n,
                im.channels,
                im.height,
                im.width,
                im.data.len()
            ),
        });
    }
    if let Some(i) = im.data.iter().position(|v| !v.is_finite()) {
        return Err(Error::NonFinite { what: format!("{what} (value {i} is {})", im.data[i]) });
    }
    Ok(())
}

/// Runs a model on a pair of equal size ((3, H, W) in [0, 1]): padded with replicated borders to
/// the model's stride, run in inference mode, cropped back.
pub fn infer(dev: &Device, m: &Model, left: &FloatImage, right: &FloatImage, o: &Options) -> Result<Inference> {
    check_image("the left image", left)?;
    check_image("the right image", right)?;
    let (h, w) = (left.height, left.width);
    if (right.height, right.width) != (h, w) {
        return Err(Error::Shape {
            op: "predict".into(),
            msg: format!("the left image is {w}x{h} but the right image is {}x{}", right.width, right.height),
        });
    }
    let plan = Plan::new(m, o, h, w)?;
    let mult = size_multiple(m, &plan);
    let (ph, pw) = (h.next_multiple_of(mult), w.next_multiple_of(mult));
    let to_tensor = |im: &FloatImage| Tensor::from_slice(dev, &im.data, &[1, 3, h, w]);
    let pad = |x: Tensor| x.pad(&[0, (pw - w) as i64, 0, (ph - h) as i64], PadMode::Replicate, 0.0);
    let (l, r) = (pad(to_tensor(left)?)?, pad(to_tensor(right)?)?);
    let crop = |x: Tensor| x.slice(2, 0, h as i64, 1)?.slice(3, 0, w as i64, 1);
    let outs = dev.no_grad(|| -> Result<Vec<Tensor>> { forward_at(dev, m, &l, &r, &plan)?.into_iter().map(crop).collect() })?;
    let mut v = dev.read(&outs.iter().collect::<Vec<_>>())?.into_iter();
    Ok(Inference {
        disparity: v.next().expect("disparity"),
        n_init: v.next().expect("N_init"),
        plane_normals: v.next().expect("plane-fit normals"),
        normals: v.next(),
        max_disp: plan.max_disp(m),
        d2n_max_disp: plan.d2n_max_disp(m),
    })
}

/// Everything predicted for one pair, at the input's size.
#[derive(Debug, Clone)]
pub struct Prediction {
    /// (1, H, W) pixels of the left view, x_right = x_left - d.
    pub disparity: FloatImage,
    /// (3, H, W) unit normals in the OpenCV camera frame: the normal branch's, or N_init when the
    /// model has none or the options skip it (`from_normal_branch` says which).
    pub normals: FloatImage,
    pub from_normal_branch: bool,
    /// (3, H, W) N_init, D2N of the disparity.
    pub normals_init: FloatImage,
    /// (3, H, W) the calibrated normals of planes fitted to the disparity
    /// (`Tensor::plane_normals`; the camera of `Options::intrinsics`, else an assumed one).
    pub normals_plane: FloatImage,
    /// (1, H, W) metres, with intrinsics.
    pub depth: Option<FloatImage>,
    /// With intrinsics: the left image's pixels with finite depth up to `z_far`.
    pub points: Option<PointCloud>,
    /// The disparity range the prediction covers (for colour maps).
    pub max_disp: f32,
    /// Wall-clock seconds of each stage, in order.
    pub timings: Vec<(&'static str, f64)>,
}

/// A model ready to predict, with the device it runs on.
pub struct GeoStereo {
    dev: Device,
    model: Model,
}

impl GeoStereo {
    /// The model at `weights` (a model folder or its stereo.safetensors) on the default device
    /// (`GEOSTEREO_ADAPTER` / `GEOSTEREO_BACKEND` pick it).
    pub fn load(weights: impl AsRef<Path>) -> Result<GeoStereo> {
        GeoStereo::load_on(&Device::new()?, weights)
    }

    /// The bundled model on the default device.
    pub fn bundled() -> Result<GeoStereo> {
        GeoStereo::load(BUNDLED)
    }

    /// The model at `weights` on `dev`.
    pub fn load_on(dev: &Device, weights: impl AsRef<Path>) -> Result<GeoStereo> {
        Ok(GeoStereo { dev: dev.clone(), model: Model::load(dev, weights.as_ref(), true)? })
    }

    /// A loaded model on `dev`.
    pub fn new(dev: &Device, model: Model) -> GeoStereo {
        GeoStereo { dev: dev.clone(), model }
    }

    pub fn device(&self) -> &Device {
        &self.dev
    }

    pub fn model(&self) -> &Model {
        &self.model
    }

    /// Predicts a rectified pair of equal size ((3, H, W) in [0, 1], `io::image::read_rgb` reads
    /// one from a file).
    pub fn predict(&self, left: &FloatImage, right: &FloatImage, o: &Options) -> Result<Prediction> {
        let t = Instant::now();
        let inf = infer(&self.dev, &self.model, left, right, o)?;
        let branch = inf.normals.is_some();
        let mut timings =
            vec![(if branch { "stereo branch, D2N, warp and normal branch" } else { "stereo branch and D2N" }, t.elapsed().as_secs_f64())];
        let (h, w) = (left.height, left.width);
        let im = |channels, data| FloatImage { channels, height: h, width: w, data };
        let normals_init = im(3, inf.n_init);
        let normals_plane = im(3, inf.plane_normals);
        let normals = match inf.normals {
            Some(n) => im(3, n),
            None => normals_init.clone(),
        };
        let (depth, points) = match &o.intrinsics {
            Some(k) => {
                let t = Instant::now();
                let depth = depth_from_disparity(&inf.disparity, k);
                let rgb: Vec<[u8; 3]> =
                    (0..h * w).map(|i| [0, 1, 2].map(|c| (left.data[c * h * w + i].clamp(0.0, 1.0) * 255.0).round() as u8)).collect();
                let points = point_cloud(&depth, &rgb, w, k, o.z_far);
                timings.push(("depth and point cloud", t.elapsed().as_secs_f64()));
                (Some(im(1, depth)), Some(points))
            }
            None => (None, None),
        };
        let max_disp = inf.max_disp;
        Ok(Prediction {
            disparity: im(1, inf.disparity),
            normals,
            from_normal_branch: branch,
            normals_init,
            normals_plane,
            depth,
            points,
            max_disp,
            timings,
        })
    }
}

/// The weights path a command uses: `weights` or the bundled model.
pub fn weights_or_bundled(weights: Option<&PathBuf>) -> PathBuf {
    weights.cloned().unwrap_or_else(|| PathBuf::from(BUNDLED))
}
