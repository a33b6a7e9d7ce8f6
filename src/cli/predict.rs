//! `geostereo predict`: reads a rectified pair (and intrinsics), runs `pipeline::GeoStereo`, and
//! writes disparity, normals (and N_init beside the normal branch's), depth and a point cloud.
//! Every output is written only after the whole prediction succeeded, and the set of them is
//! all or nothing: each goes to a temporary name first, and only once all are written do they
//! take their names (`Staged`).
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
    let mut out = Staged::new(&a.out);
    // Encoding the PNGs dominates; the files are independent, so they are written side by side.
    type Write<'a> = Box<dyn Fn(&std::path::Path) -> Result<()> + Sync + 'a>;
    let mut writes: Vec<(&str, Write)> = Vec::new();
    let mut add = |name, w| writes.push((name, w));
    add("disparity.pfm", Box::new(|f| pfm::write(f, &p.disparity)));
    add("disparity.png", Box::new(|f| image::write_disparity_png(f, &p.disparity, Some(p.max_disp))));
    add("normals.pfm", Box::new(|f| pfm::write(f, &p.normals)));
    add("normals.png", Box::new(|f| image::write_normals_png(f, &p.normals)));
    if p.from_normal_branch {
        add("normals_init.pfm", Box::new(|f| pfm::write(f, &p.normals_init)));
        add("normals_init.png", Box::new(|f| image::write_normals_png(f, &p.normals_init)));
    }
    add("normals_plane.pfm", Box::new(|f| pfm::write(f, &p.normals_plane)));
    add("normals_plane.png", Box::new(|f| image::write_normals_png(f, &p.normals_plane)));
    if a.overview {
        let (left, p) = (&left, &p);
        add(
            "overview.png",
            Box::new(move |f| {
                let (d, n) = (image::disparity_rgb(&p.disparity, Some(p.max_disp)), image::normals_rgb(&p.normals));
                let n0 = image::normals_rgb(&p.normals_init);
                let parts: Vec<&pfm::FloatImage> = if p.from_normal_branch { vec![left, &d, &n, &n0] } else { vec![left, &d, &n] };
                image::write_rgb(f, &image::hconcat(&parts)?)
            }),
        );
    }
    if let (Some(depth), Some(points)) = (&p.depth, &p.points) {
        add("depth.pfm", Box::new(move |f| pfm::write(f, depth)));
        add("points.ply", Box::new(move |f| points.write_ply(f, a.ascii_ply)));
    }
    let writes: Vec<(PathBuf, Write)> = writes.into_iter().map(|(name, w)| (out.path(name), w)).collect();
    let written = crate::parallel::in_parallel(&writes, crate::parallel::cores(), |(f, w)| w(f));
    written.into_iter().collect::<Result<Vec<()>>>()?;
    let files = out.commit()?;
    stages.push(("write outputs", t.elapsed().as_secs_f64()));
    if let Some(s) = spin {
        s.finish_and_clear();
    }
    Ok(Report { stages, files })
}

/// predict's outputs in the folder `dir`, written under temporary names (`.NAME.partPID`) and
/// renamed to their own names only once every one is written. A failure while writing (a full
/// disk, say) or an output name taken by a folder (checked before the first rename) leaves none of
/// them, and no temporary file (`Drop`).
struct Staged {
    dir: PathBuf,
    /// (temporary path, final path) of each output, in the order they were written.
    files: Vec<(PathBuf, PathBuf)>,
}

impl Staged {
    fn new(dir: &std::path::Path) -> Staged {
        Staged { dir: dir.to_path_buf(), files: Vec::new() }
    }

    /// The temporary path to write output `name` to.
    fn path(&mut self, name: &str) -> PathBuf {
        let tmp = self.dir.join(format!(".{name}.part{}", std::process::id()));
        self.files.push((tmp.clone(), self.dir.join(name)));
        tmp
    }

    /// Every output under its own name; returns those names.
    fn commit(mut self) -> Result<Vec<PathBuf>> {
        if let Some((_, taken)) = self.files.iter().find(|(_, target)| target.is_dir()) {
            return Err(Error::Io { path: taken.display().to_string(), msg: "an output's name is taken by a folder".into() });
        }
        for (tmp, target) in &self.files {
            std::fs::rename(tmp, target).map_err(|e| Error::Io { path: target.display().to_string(), msg: e.to_string() })?;
        }
        Ok(std::mem::take(&mut self.files).into_iter().map(|(_, f)| f).collect())
    }
}

impl Drop for Staged {
    fn drop(&mut self) {
        for (tmp, _) in &self.files {
            let _ = std::fs::remove_file(tmp);
        }
    }
}
