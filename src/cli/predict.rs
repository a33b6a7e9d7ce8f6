//! `geostereo predict`: reads a rectified pair (and intrinsics), runs `pipeline::GeoStereo`, and
//! writes disparity, normals (and N_init beside the normal branch's), depth and a point cloud.
//! Every output is written only after the whole prediction succeeded.
use crate::error::{Error, Result};
use crate::geometry::Intrinsics;
use crate::io::image;
use crate::io::pfm;
use crate::pipeline::{weights_or_bundled, GeoStereo, Model, Options};
pub use crate::pipeline::{Sampling, NOISE_SEED};
use crate::progress::spinner;
use crate::Device;
use std::path::PathBuf;
use std::time::Instant;

#[derive(Debug, Clone)]
pub struct PredictArgs {
    pub left: PathBuf,
    pub right: PathBuf,
    /// A model folder or its stereo weights; None: the bundled model.
    pub weights: Option<PathBuf>,
    pub intrinsics: Option<PathBuf>,
    pub out: PathBuf,
    pub ascii_ply: bool,
    /// Also write overview.png: left | disparity | normals (| N_init beside the branch's).
    pub overview: bool,
    /// How to run the model (its `intrinsics` come from the file above).
    pub options: Options,
    /// The light branch's argmin_radius for this run (None: the weights' config).
    pub argmin_radius: Option<usize>,
}

/// Wall-clock seconds of each stage, in order, and the files written.
pub struct Report {
    pub stages: Vec<(&'static str, f64)>,
    pub files: Vec<PathBuf>,
}

pub fn predict(dev: &Device, a: &PredictArgs) -> Result<Report> {
    let t = Instant::now();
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
    let options = Options { intrinsics: a.intrinsics.as_ref().map(Intrinsics::load).transpose()?, ..a.options.clone() };
    let spin = spinner("loading the model");
    let m = Model::load(dev, &weights_or_bundled(a.weights.as_ref()), !options.stereo_only)?.with_argmin_radius(a.argmin_radius)?;
    let model = GeoStereo::new(dev, m);
    let mut stages = vec![("read inputs and model", t.elapsed().as_secs_f64())];
    if let Some(s) = &spin {
        s.set_message(if model.model().normal.is_some() && !options.stereo_only { "stereo and normal branches" } else { "stereo branch" });
    }
    let p = model.predict(&left, &right, &options)?;
    stages.extend(p.timings.iter().copied());
    if let Some(s) = &spin {
        s.set_message("writing outputs");
    }

    let t = Instant::now();
    std::fs::create_dir_all(&a.out).map_err(|e| Error::Io { path: a.out.display().to_string(), msg: e.to_string() })?;
    let mut files = Vec::new();
    let mut out = |name: &str| {
        let p = a.out.join(name);
        files.push(p.clone());
        p
    };
    pfm::write(out("disparity.pfm"), &p.disparity)?;
    image::write_disparity_png(out("disparity.png"), &p.disparity, Some(p.max_disp))?;
    pfm::write(out("normals.pfm"), &p.normals)?;
    image::write_normals_png(out("normals.png"), &p.normals)?;
    if p.from_normal_branch {
        pfm::write(out("normals_init.pfm"), &p.normals_init)?;
        image::write_normals_png(out("normals_init.png"), &p.normals_init)?;
    }
    pfm::write(out("normals_plane.pfm"), &p.normals_plane)?;
    image::write_normals_png(out("normals_plane.png"), &p.normals_plane)?;
    if a.overview {
        let (d, n) = (image::disparity_rgb(&p.disparity, Some(p.max_disp)), image::normals_rgb(&p.normals));
        let n0 = image::normals_rgb(&p.normals_init);
        let parts: Vec<&pfm::FloatImage> = if p.from_normal_branch { vec![&left, &d, &n, &n0] } else { vec![&left, &d, &n] };
        image::write_rgb(out("overview.png"), &image::hconcat(&parts)?)?;
    }
    if let (Some(depth), Some(points)) = (&p.depth, &p.points) {
        pfm::write(out("depth.pfm"), depth)?;
        points.write_ply(out("points.ply"), a.ascii_ply)?;
    }
    stages.push(("write outputs", t.elapsed().as_secs_f64()));
    if let Some(s) = spin {
        s.finish_and_clear();
    }
    Ok(Report { stages, files })
}
