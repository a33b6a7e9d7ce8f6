//! `geostereo predict`: disparity, normals, depth and a point cloud from a rectified pair.
//! The pair is padded (replicated borders) to the model's stride and the results cropped back,
//! so any image size works. Normals are N_init, D2N of the predicted disparity (the normal
//! branch's refinement is used once a model with one is given).
use crate::error::{Error, Result};
use crate::geometry::{depth_from_disparity, point_cloud, Intrinsics};
use crate::io::image;
use crate::io::pfm::{self, FloatImage};
use crate::io::safetensors;
use crate::models::stereo::{StereoBranch, StereoConfig};
use crate::nn::Params;
use crate::ops::PadMode;
use crate::tensor::Tensor;
use crate::Device;
use std::path::{Path, PathBuf};
use std::time::Instant;

pub struct PredictArgs {
    pub left: PathBuf,
    pub right: PathBuf,
    /// Stereo weights (safetensors with `geostereo.config` metadata); None: the bundled model.
    pub weights: Option<PathBuf>,
    pub intrinsics: Option<PathBuf>,
    pub out: PathBuf,
    pub z_far: f32,
    pub ascii_ply: bool,
}

/// The bundled default model (trained by this engine, see assets/model/README.md).
pub const BUNDLED: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/model/stereo.safetensors");

/// Wall-clock seconds of each stage, in order.
pub struct Report {
    pub stages: Vec<(&'static str, f64)>,
    pub files: Vec<PathBuf>,
}

/// A stereo model from a weights file whose metadata carries its config.
pub fn load_stereo(dev: &Device, path: &Path) -> Result<(StereoBranch, Params)> {
    let what = path.display().to_string();
    let (host, meta) = safetensors::read(path)?;
    let cfg = meta.get("geostereo.config").ok_or_else(|| Error::Format {
        path: what.clone(),
        msg: "no geostereo.config in the metadata (not a stereo weights file written by this engine)".into(),
    })?;
    let net = StereoBranch::new(&StereoConfig::from_json(&what, cfg)?);
    let p = Params::from_host(dev, &what, host, net.specs())?;
    Ok((net, p))
}

fn to_tensor(dev: &Device, im: &FloatImage) -> Result<Tensor> {
    Tensor::from_slice(dev, &im.data, &[1, im.channels, im.height, im.width])
}

/// Disparity (H W) and N_init normals (3 H W) of a pair of equal size: padded with replicated
/// borders to the model's stride, run in inference mode, cropped back.
pub fn infer(dev: &Device, net: &StereoBranch, params: &Params, left: &FloatImage, right: &FloatImage) -> Result<[Vec<f32>; 2]> {
    let (h, w) = (left.height, left.width);
    let m = net.config().size_multiple();
    let (ph, pw) = (h.next_multiple_of(m), w.next_multiple_of(m));
    let pad = |x: Tensor| x.pad(&[0, (pw - w) as i64, 0, (ph - h) as i64], PadMode::Replicate, 0.0);
    let (l, r) = (pad(to_tensor(dev, left)?)?, pad(to_tensor(dev, right)?)?);
    let max_disp = net.config().max_disp() as f32;
    let (disp, normals) = dev.no_grad(|| -> Result<(Tensor, Tensor)> {
        let d = net.forward(params, &l, &r)?.d_final.clamp(Some(0.0), None)?;
        let n = d.d2n(max_disp, 1e-3, 3)?;
        let crop = |x: Tensor| x.slice(2, 0, h as i64, 1)?.slice(3, 0, w as i64, 1);
        Ok((crop(d)?, crop(n)?))
    })?;
    let mut v = dev.read(&[&disp, &normals])?;
    let n = v.pop().expect("normals");
    Ok([v.pop().expect("disparity"), n])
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
    if !wpath.is_file() {
        return Err(Error::Io { path: wpath.display().to_string(), msg: "no such weights file (pass --weights FILE)".into() });
    }
    let (net, params) = load_stereo(dev, &wpath)?;
    let params = params.frozen();
    lap("read inputs and model", &mut stages);

    let (h, w) = (left.height, left.width);
    let max_disp = net.config().max_disp() as f32;
    let vals = infer(dev, &net, &params, &left, &right)?;
    lap("stereo branch and D2N", &mut stages);

    std::fs::create_dir_all(&a.out).map_err(|e| Error::Io { path: a.out.display().to_string(), msg: e.to_string() })?;
    let mut files = Vec::new();
    let mut out = |name: &str| {
        let p = a.out.join(name);
        files.push(p.clone());
        p
    };
    let [dv, nv] = vals;
    let d = FloatImage { channels: 1, height: h, width: w, data: dv };
    let n = FloatImage { channels: 3, height: h, width: w, data: nv };
    pfm::write(out("disparity.pfm"), &d)?;
    image::write_disparity_png(out("disparity.png"), &d, Some(max_disp))?;
    pfm::write(out("normals.pfm"), &n)?;
    image::write_normals_png(out("normals.png"), &n)?;
    if let Some(k) = k {
        let depth = depth_from_disparity(&d.data, &k);
        pfm::write(out("depth.pfm"), &FloatImage { channels: 1, height: h, width: w, data: depth.clone() })?;
        let rgb: Vec<[u8; 3]> = (0..h * w).map(|i| [0, 1, 2].map(|c| (left.data[c * h * w + i] * 255.0).round() as u8)).collect();
        point_cloud(&depth, &rgb, w, &k, a.z_far).write_ply(out("points.ply"), a.ascii_ply)?;
    }
    lap("write outputs", &mut stages);
    Ok(Report { stages, files })
}
