//! `geostereo predict`: disparity, normals, depth and a point cloud from a rectified pair.
//! The pair is padded (replicated borders) to the model's stride and the results cropped back,
//! so any image size works. Normals come from the normal branch when the model folder has one
//! (N_init, D2N of the predicted disparity, is written beside them), else they are N_init.
use crate::error::{Error, Result};
use crate::geometry::{depth_from_disparity, point_cloud, Intrinsics};
use crate::io::image;
use crate::io::pfm::{self, FloatImage};
pub use crate::models::diffusion::normal::Sampling;
use crate::models::diffusion::normal::{geometry, l2_normalize, NormalBranch, NormalParams};
use crate::models::stereo::StereoBranch;
use crate::nn::Params;
use crate::ops::PadMode;
use crate::tensor::Tensor;
use crate::Device;
use std::path::{Path, PathBuf};
use std::time::Instant;

#[derive(Debug, Clone)]
pub struct PredictArgs {
    pub left: PathBuf,
    pub right: PathBuf,
    /// Stereo weights (safetensors with `geostereo.config` metadata); None: the bundled model.
    pub weights: Option<PathBuf>,
    pub intrinsics: Option<PathBuf>,
    pub out: PathBuf,
    pub z_far: f32,
    pub ascii_ply: bool,
    /// Skip the normal branch (normals are N_init).
    pub stereo_only: bool,
    /// How the normal branch samples (default: the deterministic one step).
    pub sampling: Sampling,
    /// The normal branch's input downscale (a power of 2); None: `auto_downscale` of the size.
    pub normal_downscale: Option<usize>,
    /// The largest disparity expected, in input pixels; beyond the stereo branch's range the
    /// stereo branch runs on a downscaled pair (`stereo_downscale`). None: the branch's range.
    pub max_disp: Option<usize>,
}

/// The bundled default model (trained by this engine, see assets/model/README.md).
pub const BUNDLED: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/model/stereo.safetensors");

/// Wall-clock seconds of each stage, in order.
pub struct Report {
    pub stages: Vec<(&'static str, f64)>,
    pub files: Vec<PathBuf>,
}

pub use crate::models::geostereo::load_stereo;

fn to_tensor(dev: &Device, im: &FloatImage) -> Result<Tensor> {
    Tensor::from_slice(dev, &im.data, &[1, im.channels, im.height, im.width])
}

/// The seed of the normal branch's sampling noise in DDIM mode unless asked otherwise.
pub const NOISE_SEED: u64 = 0x5a3d;

/// A loaded model: the stereo branch and, when the model folder has one, the normal branch.
pub struct Model {
    pub stereo: StereoBranch,
    pub stereo_params: Params,
    pub normal: Option<(NormalBranch, NormalParams)>,
    /// How the normal branch turns its conditioning into normals.
    pub sampling: Sampling,
    /// The normal branch runs on the pair downscaled by this power of 2 (2x2 box filter; the
    /// disparity divided by it) and its normals are upsampled back (bilinear, renormalized); None:
    /// `auto_downscale` of the input size. N_init is always computed at the full size.
    pub normal_downscale: Option<usize>,
    /// The stereo branch runs on the pair downscaled by this power of 2 (2x2 box filter), its
    /// disparity upsampled back (bilinear) and multiplied by it: k times the branch's range.
    pub stereo_downscale: usize,
}

impl Model {
    /// A stereo branch alone with its weights (frozen), at its own range, normals from N_init.
    pub fn stereo_only(stereo: StereoBranch, p: &Params) -> Model {
        Model { stereo, stereo_params: p.frozen(), normal: None, sampling: Sampling::OneStep, normal_downscale: None, stereo_downscale: 1 }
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

/// The largest side the normal branch runs at by default: it was trained on crops of about 100 x
/// 200 and is as accurate at half the size of synthetic 256 x 384 scenes (see the README), at a
/// quarter of the cost.
pub const AUTO_MAX_SIDE: usize = 400;

/// The smallest power of 2 that brings the larger side of (h, w) to at most `AUTO_MAX_SIDE`.
pub fn auto_downscale(h: usize, w: usize) -> usize {
    let mut k = 1;
    while h.max(w) > AUTO_MAX_SIDE * k && k < 8 {
        k *= 2;
    }
    k
}

/// The stereo weights at `weights` and the normal branch of the folder they are in
/// (`<folder>/normal/`, see `models::geostereo`) when it has one and `with_normal`.
pub fn load_model(dev: &Device, weights: &Path, with_normal: bool) -> Result<Model> {
    if !weights.is_file() {
        return Err(Error::Io { path: weights.display().to_string(), msg: "no such weights file (pass --weights FILE)".into() });
    }
    let (stereo, p) = load_stereo(dev, weights)?;
    let dir = weights.parent().unwrap_or(Path::new(".")).join("normal");
    let normal = if with_normal && dir.join("unet/config.json").is_file() {
        let (_, b, np) = crate::models::geostereo::load_normal(dev, &dir)?;
        Some((b, NormalParams { unet: np.unet.frozen(), vae: np.vae.frozen() }))
    } else {
        None
    };
    Ok(Model { normal, ..Model::stereo_only(stereo, &p) })
}

/// What a model predicts for one pair, each (C, H, W) row-major at the input's size.
pub struct Inference {
    pub disparity: Vec<f32>,
    /// D2N of the disparity.
    pub n_init: Vec<f32>,
    /// The normal branch's normals (None without one).
    pub normals: Option<Vec<f32>>,
}

/// The model's graph on a padded pair (1, 3, H, W) (H, W multiples of the stride), recorded in
/// inference mode: [D_final clamped at 0, N_init, the normal branch's normals (with one)].
pub fn forward(dev: &Device, m: &Model, l: &Tensor, r: &Tensor) -> Result<Vec<Tensor>> {
    let [_, _, h, w] = crate::ops::dims4("predict", "left image", l)?;
    forward_at(dev, m, l, r, m.normal_downscale.unwrap_or_else(|| auto_downscale(h, w)))
}

/// `forward` with the normal branch's downscale `k` given (`infer` takes it from the unpadded size).
pub fn forward_at(dev: &Device, m: &Model, l: &Tensor, r: &Tensor, k: usize) -> Result<Vec<Tensor>> {
    if !k.is_power_of_two() {
        return Err(Error::Argument { op: "predict".into(), msg: format!("the normal branch's downscale must be a power of 2, got {k}") });
    }
    let s = m.stereo_downscale;
    if !s.is_power_of_two() {
        return Err(Error::Argument { op: "predict".into(), msg: format!("the stereo branch's downscale must be a power of 2, got {s}") });
    }
    let max_disp = (m.stereo.config().max_disp() * s) as f32;
    let [_, _, h, w] = crate::ops::dims4("predict", "left image", l)?;
    let pool = |x: &Tensor, k: usize| x.avg_pool2d([k, k], None, [0, 0], false, true, None);
    dev.no_grad(|| {
        let d = if s == 1 {
            m.stereo.forward(&m.stereo_params, l, r)?.d_final
        } else {
            let small = m.stereo.forward(&m.stereo_params, &pool(l, s)?, &pool(r, s)?)?.d_final;
            small.interpolate(Some(&[h, w]), None, "bilinear", Some(false))?.mul_scalar(s as f32)?
        };
        let d = d.clamp(Some(0.0), None)?;
        let Some((b, np)) = &m.normal else {
            let n_init = geometry(r, &d, max_disp)?.0;
            return Ok(vec![d, n_init]);
        };
        if k == 1 {
            let (normals, n_init) = b.predict(np, [l, r, &d], max_disp, m.sampling)?;
            return Ok(vec![d, n_init, normals]);
        }
        let ds = pool(&d, k)?.mul_scalar(1.0 / k as f32)?;
        let (small, _) = b.predict(np, [&pool(l, k)?, &pool(r, k)?, &ds], max_disp / k as f32, m.sampling)?;
        let normals = l2_normalize(&small.interpolate(Some(&[h, w]), None, "bilinear", Some(false))?, 1e-6)?;
        Ok(vec![d.clone(), geometry(r, &d, max_disp)?.0, normals])
    })
}

/// The multiple of the input size that `forward` needs: the stereo branch's and, with a normal
/// branch, its own times its downscale `k`.
pub fn size_multiple(m: &Model, k: usize) -> usize {
    let lcm = |a: usize, b: usize| {
        let (mut x, mut y) = (a, b);
        while y != 0 {
            (x, y) = (y, x % y);
        }
        a / x * b
    };
    let stereo = m.stereo.config().size_multiple().max(8) * m.stereo_downscale;
    match &m.normal {
        Some((b, _)) => lcm(stereo, b.size_multiple() * k),
        None => stereo,
    }
}

/// Runs a model on a pair of equal size: padded with replicated borders to the model's stride,
/// run in inference mode, cropped back. The normal branch is deterministic in its default
/// one-step mode and seeded in DDIM mode, so a prediction is reproducible.
pub fn infer(dev: &Device, m: &Model, left: &FloatImage, right: &FloatImage) -> Result<Inference> {
    let (h, w) = (left.height, left.width);
    // The downscale follows the input's size, not the padded one's.
    let k = m.normal_downscale.unwrap_or_else(|| auto_downscale(h, w));
    let mult = size_multiple(m, k);
    let (ph, pw) = (h.next_multiple_of(mult), w.next_multiple_of(mult));
    let pad = |x: Tensor| x.pad(&[0, (pw - w) as i64, 0, (ph - h) as i64], PadMode::Replicate, 0.0);
    let (l, r) = (pad(to_tensor(dev, left)?)?, pad(to_tensor(dev, right)?)?);
    let crop = |x: Tensor| x.slice(2, 0, h as i64, 1)?.slice(3, 0, w as i64, 1);
    let outs = dev.no_grad(|| -> Result<Vec<Tensor>> { forward_at(dev, m, &l, &r, k)?.into_iter().map(crop).collect() })?;
    let mut v = dev.read(&outs.iter().collect::<Vec<_>>())?.into_iter();
    Ok(Inference { disparity: v.next().expect("disparity"), n_init: v.next().expect("N_init"), normals: v.next() })
}

pub fn predict(dev: &Device, a: &PredictArgs) -> Result<Report> {
    let mut stages = Vec::new();
    let mut t = Instant::now();
    let mut lap = |name: &'static str, stages: &mut Vec<(&'static str, f64)>| {
        stages.push((name, t.elapsed().as_secs_f64()));
        t = Instant::now();
    };
    let (left, right) = (image::read_rgb(&a.left)?, image::read_rgb(&a.right)?);
    if (left.width, left.height) != (right.width, right.height) {
        return Err(Error::Shape {
            op: "predict".into(),
            msg: format!(
                "{} is {}x{} but {} is {}x{}",
                a.left.display(),
                left.width,
                left.height,
                a.right.display(),
                right.width,
                right.height
            ),
        });
    }
    let k = a.intrinsics.as_ref().map(Intrinsics::load).transpose()?;
    let wpath = a.weights.clone().unwrap_or_else(|| PathBuf::from(BUNDLED));
    let mut model = load_model(dev, &wpath, !a.stereo_only)?;
    model.sampling = a.sampling;
    model.normal_downscale = a.normal_downscale;
    if let Some(md) = a.max_disp {
        model.stereo_downscale = stereo_downscale(model.stereo.config().max_disp(), md)?;
    }
    lap("read inputs and model", &mut stages);

    let (h, w) = (left.height, left.width);
    let max_disp = (model.stereo.config().max_disp() * model.stereo_downscale) as f32;
    let inf = infer(dev, &model, &left, &right)?;
    lap(if model.normal.is_some() { "stereo branch, D2N, warp and normal branch" } else { "stereo branch and D2N" }, &mut stages);

    std::fs::create_dir_all(&a.out).map_err(|e| Error::Io { path: a.out.display().to_string(), msg: e.to_string() })?;
    let mut files = Vec::new();
    let mut out = |name: &str| {
        let p = a.out.join(name);
        files.push(p.clone());
        p
    };
    let d = FloatImage { channels: 1, height: h, width: w, data: inf.disparity };
    let n_init = FloatImage { channels: 3, height: h, width: w, data: inf.n_init };
    pfm::write(out("disparity.pfm"), &d)?;
    image::write_disparity_png(out("disparity.png"), &d, Some(max_disp))?;
    match inf.normals {
        Some(nv) => {
            let n = FloatImage { channels: 3, height: h, width: w, data: nv };
            pfm::write(out("normals.pfm"), &n)?;
            image::write_normals_png(out("normals.png"), &n)?;
            pfm::write(out("normals_init.pfm"), &n_init)?;
            image::write_normals_png(out("normals_init.png"), &n_init)?;
        }
        None => {
            pfm::write(out("normals.pfm"), &n_init)?;
            image::write_normals_png(out("normals.png"), &n_init)?;
        }
    }
    if let Some(k) = k {
        let depth = depth_from_disparity(&d.data, &k);
        pfm::write(out("depth.pfm"), &FloatImage { channels: 1, height: h, width: w, data: depth.clone() })?;
        let rgb: Vec<[u8; 3]> = (0..h * w).map(|i| [0, 1, 2].map(|c| (left.data[c * h * w + i] * 255.0).round() as u8)).collect();
        point_cloud(&depth, &rgb, w, &k, a.z_far).write_ply(out("points.ply"), a.ascii_ply)?;
    }
    lap("write outputs", &mut stages);
    Ok(Report { stages, files })
}
