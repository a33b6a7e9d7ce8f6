//! `geostereo eval`: disparity metrics of a stereo model on Middlebury-layout scene folders,
//! KITTI 2015-layout folders or generated synthetic scenes, as a table or JSON.
use crate::data::middlebury;
use crate::data::scene::Generator;
use crate::error::{Error, Result};
use crate::eval::metrics::{self, DisparityMetrics, NormalMetrics};
use crate::eval::pseudo_normals;
use crate::io::pfm::FloatImage;
use crate::pipeline::{infer, weights_or_bundled, Inference, Model, Options};
use crate::Device;
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, Default)]
pub struct EvalArgs {
    /// A Middlebury scene folder, a folder of them, a KITTI root (image_2 / image_3), or
    /// `synthetic:N[:KIND]` for N held-out generated scenes (KIND: scenes, easy, hard, dense, floor, plane-box).
    pub data: String,
    pub weights: Option<PathBuf>,
    /// Evaluate the stereo branch alone (normals: N_init only).
    pub stereo_only: bool,
    /// The normal branch's input downscale, as predict's (None: auto).
    pub normal_downscale: Option<usize>,
    /// The largest disparity, as predict's `--max-disp`; generated scenes are rendered with
    /// disparities up to it (None: the stereo branch's range).
    pub max_disp: Option<usize>,
    /// The light branch's argmin_radius, as predict's (None: the weights' config).
    pub argmin_radius: Option<usize>,
    /// The left-right consistency fill's largest difference, as predict's `--lr-check`.
    pub lr_check: Option<f32>,
    /// Leaves out predict's sub-pixel step (`Options::subpixel`).
    pub no_subpixel: bool,
    /// Leaves out predict's smoothing of the normals where the view has no texture
    /// (`Options::smooth_textureless`).
    pub no_textureless_smoothing: bool,
    /// Writes per-scene pictures (`maps`) and the summary (table and JSON) into this folder.
    pub out: Option<PathBuf>,
}

/// The largest disparity error and angular error the error maps show (the colour map's top).
pub const MAP_MAX_PX: f32 = 4.0;
pub const MAP_MAX_DEG: f32 = 60.0;

/// One scene's pictures in `dir`: the predicted disparity, |d - gt| (0 .. `MAP_MAX_PX`, black
/// where there is no ground truth), the D1 outliers in red over the grey left image, and the
/// angular errors of N_init and the normal branch (0 .. `MAP_MAX_DEG`) where there are normals.
fn maps(
    dir: &Path,
    s: &middlebury::StereoSample,
    inf: &Inference,
    gt: &FloatImage,
    normals: Option<(&[f32], Option<&[f32]>)>,
) -> Result<()> {
    use crate::io::image::{disparity_rgb, write_disparity_png, write_rgb};
    std::fs::create_dir_all(dir).map_err(|e| Error::Io { path: dir.display().to_string(), msg: e.to_string() })?;
    let (h, w) = (gt.height, gt.width);
    let one = |data: Vec<f32>| FloatImage { channels: 1, height: h, width: w, data };
    write_disparity_png(dir.join("disparity.png"), &one(inf.disparity.clone()), None)?;
    let err = metrics::disparity_error_map(&inf.disparity, &gt.data);
    write_rgb(dir.join("disparity_error.png"), &disparity_rgb(&one(err.clone()), Some(MAP_MAX_PX)))?;
    let hw = h * w;
    let mut bad = vec![0.0; 3 * hw];
    for i in 0..hw {
        let grey = (0..3).map(|c| s.left.data[c * hw + i]).sum::<f32>() / 3.0 * 0.6;
        let outlier = !err[i].is_nan() && metrics::is_d1_outlier(err[i] as f64, gt.data[i]);
        let rgb = if outlier {
            [1.0, 0.1, 0.1]
        } else if err[i].is_nan() {
            [0.0; 3]
        } else {
            [grey; 3]
        };
        for c in 0..3 {
            bad[c * hw + i] = rgb[c];
        }
    }
    write_rgb(dir.join("bad_pixels.png"), &FloatImage { channels: 3, height: h, width: w, data: bad })?;
    if let Some((g, mask)) = normals {
        let angle = |n: &[f32]| disparity_rgb(&one(metrics::angular_error_map(n, g, mask)), Some(MAP_MAX_DEG));
        write_rgb(dir.join("normal_init_error.png"), &angle(&inf.n_init))?;
        if let Some(n) = &inf.normals {
            write_rgb(dir.join("normal_error.png"), &angle(n))?;
        }
    }
    Ok(())
}

pub struct SceneResult {
    pub name: String,
    pub all: DisparityMetrics,
    /// Over non-occluded pixels, where the dataset marks them.
    pub noc: Option<DisparityMetrics>,
    /// N_init (D2N of the predicted disparity) against ground-truth normals, where there are any.
    pub n_init: Option<NormalMetrics>,
    /// D2N of the ground-truth disparity, scored as N_init: the best N_init a perfect disparity
    /// gives with the paper's D2N (which knows no intrinsics), beside the autoencoder's bound.
    pub n_init_of_gt: Option<NormalMetrics>,
    /// The normal branch's normals against the ground truth (a model with a normal branch).
    pub normals: Option<NormalMetrics>,
    /// The plane-fit normals of the predicted disparity (`Tensor::plane_normals`, the scene's
    /// intrinsics) against the ground truth.
    pub plane: Option<NormalMetrics>,
    /// The normal columns are against pseudo ground truth (`eval::pseudo_normals`: plane fits
    /// of the ground-truth disparity, on its locally planar pixels only).
    pub pseudo_normals: bool,
}

/// The scenes `eval` scores: listed up front, each read (or rendered) only when asked for, so
/// memory stays flat in the number of scenes.
pub enum Scenes {
    /// `count` generated scenes of `gen` with disparities up to `max_disp`.
    Synthetic {
        gen: Generator,
        count: usize,
        max_disp: f32,
    },
    Kitti {
        root: PathBuf,
        names: Vec<String>,
    },
    Middlebury(Vec<PathBuf>),
}

impl Scenes {
    /// The scenes of `data` (see `EvalArgs::data`); generated scenes for `max_disp`.
    pub fn open(data: &str, max_disp: f32) -> Result<Scenes> {
        if let Some(spec) = data.strip_prefix("synthetic:") {
            let (n, kind) = spec.split_once(':').unwrap_or((spec, "scenes"));
            let count: usize = n.parse().map_err(|_| Error::Argument { op: "eval".into(), msg: format!("synthetic:{n} needs a count") })?;
            let gen = Generator::named(kind).ok_or_else(|| Error::Argument {
                op: "eval".into(),
                msg: format!("unknown synthetic kind '{kind}' (kinds: {})", Generator::NAMES.join(", ")),
            })?;
            return Ok(Scenes::Synthetic { gen, count, max_disp });
        }
        let dir = Path::new(data);
        if dir.join("image_2").is_dir() {
            return Ok(Scenes::Kitti { root: dir.to_path_buf(), names: middlebury::kitti_names(dir)? });
        }
        if dir.join("im0.png").is_file() {
            return Ok(Scenes::Middlebury(vec![dir.to_path_buf()]));
        }
        let rd = std::fs::read_dir(dir).map_err(|e| Error::Io { path: data.to_string(), msg: e.to_string() })?;
        let mut subs: Vec<PathBuf> = rd.filter_map(|e| e.ok()).map(|e| e.path()).filter(|p| p.join("im0.png").is_file()).collect();
        subs.sort();
        if subs.is_empty() {
            return Err(Error::Format {
                path: data.to_string(),
                msg: "neither a Middlebury scene (im0.png), a folder of scenes, nor a KITTI root (image_2)".into(),
            });
        }
        Ok(Scenes::Middlebury(subs))
    }

    pub fn len(&self) -> usize {
        match self {
            Scenes::Synthetic { count, .. } => *count,
            Scenes::Kitti { names, .. } => names.len(),
            Scenes::Middlebury(dirs) => dirs.len(),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Scene `k`, read from disk or rendered now.
    pub fn get(&self, k: usize) -> Result<middlebury::StereoSample> {
        match self {
            Scenes::Synthetic { gen, max_disp, .. } => {
                let p = gen.pair(256, 384, *max_disp, 0x5eed_0000 + k as u64);
                let im = |c: usize, d: &[f32]| FloatImage { channels: c, height: p.height, width: p.width, data: d.to_vec() };
                Ok(middlebury::StereoSample {
                    name: format!("synthetic-{k}"),
                    left: im(3, &p.left),
                    right: im(3, &p.right),
                    disparity: Some(im(1, &p.disparity)),
                    nonoccluded: Some(p.visible.clone()),
                    normals: Some(im(3, &p.normals)),
                    intrinsics: Some(p.intrinsics),
                })
            }
            Scenes::Kitti { root, names } => middlebury::read_kitti_pair(root, &names[k]),
            Scenes::Middlebury(dirs) => middlebury::read_middlebury(&dirs[k]),
        }
    }

    /// Every scene in order, one at a time.
    pub fn iter(&self) -> impl Iterator<Item = Result<middlebury::StereoSample>> + '_ {
        (0..self.len()).map(|k| self.get(k))
    }
}

pub fn eval(dev: &Device, a: &EvalArgs) -> Result<Vec<SceneResult>> {
    let m = Model::load(dev, &weights_or_bundled(a.weights.as_ref()), !a.stereo_only)?.with_argmin_radius(a.argmin_radius)?;
    let o = Options {
        stereo_only: a.stereo_only,
        normal_downscale: a.normal_downscale,
        max_disp: a.max_disp,
        lr_check: a.lr_check,
        subpixel: !a.no_subpixel,
        smooth_textureless: !a.no_textureless_smoothing,
        ..Default::default()
    };
    let branch_max = m.stereo.config().max_disp();
    let mut out = Vec::new();
    let scenes = Scenes::open(&a.data, a.max_disp.unwrap_or(branch_max) as f32)?;
    let mut progress = crate::progress::Progress::new("eval", scenes.len() as u64, 0);
    for (k, s) in scenes.iter().enumerate() {
        let s = s?;
        progress.set(k as u64, &s.name);
        let Some(gt) = &s.disparity else { continue };
        let inf = infer(dev, &m, &s.left, &s.right, &Options { intrinsics: s.intrinsics, ..o.clone() })?;
        let d = &inf.disparity;
        let all = metrics::disparity(d, &gt.data, None);
        let noc = s.nonoccluded.as_ref().map(|m| metrics::disparity(d, &gt.data, Some(m)));
        // Ground-truth normals, else pseudo ground truth from the disparity where the scene has intrinsics.
        let pseudo = match (&s.normals, &s.intrinsics) {
            (None, Some(k)) => Some(pseudo_normals::from_disparity(&gt.data, gt.height, gt.width, k)),
            _ => None,
        };
        let (gt_n, mask) = match (&s.normals, &pseudo) {
            (Some(g), _) => (Some(&g.data), None),
            (None, Some((n, m))) => (Some(n), Some(m.as_slice())),
            _ => (None, None),
        };
        if let Some(out) = &a.out {
            maps(&out.join(&s.name), &s, &inf, gt, gt_n.map(|g| (g.as_slice(), mask)))?;
        }
        let n_init = gt_n.map(|g| metrics::normals(&inf.n_init, g, mask));
        let n_init_of_gt = gt_n.map(|g| Ok(metrics::normals(&d2n_of_ground_truth(dev, gt, inf.d2n_max_disp)?, g, mask))).transpose()?;
        let normals = gt_n.zip(inf.normals.as_ref()).map(|(g, n)| metrics::normals(n, g, mask));
        let plane = gt_n.map(|g| metrics::normals(&inf.plane_normals, g, mask));
        out.push(SceneResult { name: s.name.clone(), all, noc, n_init, n_init_of_gt, normals, plane, pseudo_normals: pseudo.is_some() });
    }
    progress.set(scenes.len() as u64, "done");
    progress.finish();
    if out.is_empty() {
        return Err(Error::Format { path: a.data.clone(), msg: "no scene with a ground-truth disparity".into() });
    }
    if let Some(dir) = &a.out {
        crate::io::safetensors::write_atomic(&dir.join("summary.txt"), table(&out).as_bytes())?;
        crate::io::safetensors::write_atomic(&dir.join("summary.json"), (json(&out) + "\n").as_bytes())?;
    }
    Ok(out)
}

/// N_init of a ground-truth disparity (1, H, W), its unknown (non-finite) pixels taken as 0.
fn d2n_of_ground_truth(dev: &Device, gt: &FloatImage, max_disp: f32) -> Result<Vec<f32>> {
    let known: Vec<f32> = gt.data.iter().map(|&v| if v.is_finite() { v } else { 0.0 }).collect();
    let d = crate::Tensor::from_slice(dev, &known, &[1, 1, gt.height, gt.width])?;
    dev.no_grad(|| crate::models::diffusion::normal::n_init(&d, max_disp))?.to_vec()
}

pub fn table(rs: &[SceneResult]) -> String {
    let mut s = format!(
        "{:<20} {:>9} {:>8} {:>8} {:>9} {:>8} {:>8} {:>9} {:>9} {:>9} {:>9} {:>8} {:>8} {:>9} {:>9}\n",
        "scene",
        "EPE all",
        "D1 all",
        "bad2",
        "EPE noc",
        "D1 noc",
        "bad2",
        "Ninit",
        "Ninit(gt)",
        "N mean",
        "N median",
        "N <11.25",
        "N <30",
        "fit mean",
        "fit med"
    );
    let f = |m: Option<&DisparityMetrics>| {
        m.map_or(format!("{:>9} {:>8} {:>8}", "-", "-", "-"), |m| format!("{:>9.3} {:>7.2}% {:>7.2}%", m.epe, m.d1, m.bad2))
    };
    let deg = |m: Option<f64>| m.map_or(format!("{:>9}", "-"), |v| format!("{v:>8.2}°"));
    for r in rs {
        let n = r.normals.as_ref();
        let pct = |v: Option<f64>| v.map_or(format!("{:>8}", "-"), |v| format!("{v:>7.1}%"));
        s += &format!(
            "{:<20} {} {} {} {} {} {} {} {} {} {}\n",
            r.name,
            f(Some(&r.all)),
            f(r.noc.as_ref()),
            deg(r.n_init.map(|m| m.mean)),
            deg(r.n_init_of_gt.map(|m| m.mean)),
            deg(n.map(|m| m.mean)),
            deg(n.map(|m| m.median)),
            pct(n.map(|m| m.within_11_25)),
            pct(n.map(|m| m.within_30)),
            deg(r.plane.map(|m| m.mean)),
            deg(r.plane.map(|m| m.median))
        );
    }
    if let Some(r) = rs.iter().find(|r| r.pseudo_normals) {
        let px = r.n_init.map_or(0, |m| m.pixels);
        s += &format!(
            "normals of {} scored against pseudo ground truth: plane fits of its disparity in {w}x{w} windows, {px} planar pixels (RMS residual <= {} px)\n",
            if rs.len() > 1 { "real scenes" } else { r.name.as_str() },
            pseudo_normals::MAX_RMS,
            w = pseudo_normals::WINDOW
        );
    }
    if rs.len() > 1 {
        let mean = |get: &dyn Fn(&SceneResult) -> Option<f64>| {
            let v: Vec<f64> = rs.iter().filter_map(get).collect();
            if v.is_empty() {
                "-".to_string()
            } else {
                format!("{:.3}", v.iter().sum::<f64>() / v.len() as f64)
            }
        };
        s += &format!(
            "mean of {} scenes: EPE all {}, D1 all {} %, EPE noc {}, D1 noc {} %, N_init mean error {} degrees (of the ground-truth disparity {}), normal branch mean error {} degrees, plane fits' mean error {} degrees\n",
            rs.len(),
            mean(&|r| Some(r.all.epe)),
            mean(&|r| Some(r.all.d1)),
            mean(&|r| r.noc.map(|m| m.epe)),
            mean(&|r| r.noc.map(|m| m.d1)),
            mean(&|r| r.n_init.map(|m| m.mean)),
            mean(&|r| r.n_init_of_gt.map(|m| m.mean)),
            mean(&|r| r.normals.map(|m| m.mean)),
            mean(&|r| r.plane.map(|m| m.mean))
        );
    }
    s
}

pub fn json(rs: &[SceneResult]) -> String {
    let m =
        |m: &DisparityMetrics| format!("{{\"epe\": {:.4}, \"d1\": {:.4}, \"bad2\": {:.4}, \"pixels\": {}}}", m.epe, m.d1, m.bad2, m.pixels);
    let items: Vec<String> = rs
        .iter()
        .map(|r| {
            let nm = |n: Option<NormalMetrics>| {
                n.map_or("null".into(), |n| {
                    format!(
                        "{{\"mean\": {:.4}, \"median\": {:.4}, \"within_11_25\": {:.4}, \"within_22_5\": {:.4}, \"within_30\": {:.4}}}",
                        n.mean, n.median, n.within_11_25, n.within_22_5, n.within_30
                    )
                })
            };
            format!(
                "{{\"scene\": {}, \"all\": {}, \"noc\": {}, \"n_init\": {}, \"n_init_of_gt\": {}, \"normals\": {}, \"plane\": {}, \"pseudo_normals\": {}}}",
                serde_json::Value::from(r.name.clone()),
                m(&r.all),
                r.noc.as_ref().map_or("null".into(), m),
                nm(r.n_init),
                nm(r.n_init_of_gt),
                nm(r.normals),
                nm(r.plane),
                r.pseudo_normals
            )
        })
        .collect();
    format!("[{}]", items.join(", "))
}
