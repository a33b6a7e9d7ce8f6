//! Middlebury 2014 folders (im0.png, im1.png, disp0.pfm or disp0GT.pfm, calib.txt) and KITTI 2015
//! layouts (image_2/NAME_10.png, image_3/NAME_10.png, disp_occ_0/NAME_10.png, disp_noc_0/NAME_10.png).
use crate::error::{Error, Result};
use crate::geometry::Intrinsics;
use crate::io::image;
use crate::io::pfm::{self, FloatImage};
use std::path::{Path, PathBuf};

/// One rectified pair with what a dataset knows about it.
pub struct StereoSample {
    pub name: String,
    pub left: FloatImage,
    pub right: FloatImage,
    /// Left-view disparity, +inf where unknown.
    pub disparity: Option<FloatImage>,
    /// 1 where the pixel is visible in the right view (non-occluded), when the dataset says.
    pub nonoccluded: Option<Vec<f32>>,
    /// Ground-truth unit normals (3, H, W) of the left view, when the dataset has them
    /// (normals0.pfm / .npy / .png in a Middlebury-layout folder written by `data::write`).
    pub normals: Option<FloatImage>,
    pub intrinsics: Option<Intrinsics>,
}

fn check_pair(name: &str, l: &FloatImage, r: &FloatImage) -> Result<()> {
    if (l.width, l.height) != (r.width, r.height) {
        return Err(Error::Shape {
            op: "stereo pair".into(),
            msg: format!("{name}: left is {}x{}, right {}x{}", l.width, l.height, r.width, r.height),
        });
    }
    Ok(())
}

/// A Middlebury 2014 scene folder. The ground truth and calibration are optional (test scenes
/// have none); a ground truth of another size than the images is an error.
/// The non-occluded mask of a dense left disparity alone (when a scene has no mask0nocc.png,
/// as scikit-image's Motorcycle): a right-view z-buffer per row keeps the largest disparity that
/// lands on each right pixel; a left pixel is non-occluded if it lands inside the right view and
/// within 1 px of that disparity. Invalid (non-finite) disparities are 0.
pub fn nonoccluded_from_disparity(d: &[f32], width: usize, height: usize) -> Vec<f32> {
    let mut mask = vec![0.0; d.len()];
    let mut zbuf = vec![f32::NEG_INFINITY; width];
    for v in 0..height {
        let row = &d[v * width..(v + 1) * width];
        zbuf.fill(f32::NEG_INFINITY);
        let target = |u: usize| {
            let x = (u as f32 - row[u]).round();
            (row[u].is_finite() && x >= 0.0).then_some(x as usize)
        };
        for (u, &du) in row.iter().enumerate() {
            if let Some(x) = target(u) {
                zbuf[x] = zbuf[x].max(du);
            }
        }
        for (u, &du) in row.iter().enumerate() {
            if let Some(x) = target(u) {
                mask[v * width + u] = (du >= zbuf[x] - 1.0) as u8 as f32;
            }
        }
    }
    mask
}

pub fn read_middlebury(dir: impl AsRef<Path>) -> Result<StereoSample> {
    let dir = dir.as_ref();
    let name = dir.file_name().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| dir.display().to_string());
    let (left, right) = (image::read_rgb(dir.join("im0.png"))?, image::read_rgb(dir.join("im1.png"))?);
    check_pair(&name, &left, &right)?;
    let gt = ["disp0.pfm", "disp0GT.pfm"].iter().map(|f| dir.join(f)).find(|p| p.is_file());
    let disparity = gt.as_ref().map(pfm::read).transpose()?;
    if let (Some(d), Some(p)) = (&disparity, &gt) {
        if (d.width, d.height, d.channels) != (left.width, left.height, 1) {
            return Err(Error::Format {
                path: p.display().to_string(),
                msg: format!("disparity is {}x{}x{}, the images {}x{}", d.width, d.height, d.channels, left.width, left.height),
            });
        }
    }
    let calib = dir.join("calib.txt");
    let intrinsics = if calib.is_file() { Some(Intrinsics::load(&calib)?) } else { None };
    let mask = dir.join("mask0nocc.png");
    let nonoccluded = if mask.is_file() {
        // Middlebury's mask: 255 non-occluded, 128 occluded, 0 unknown.
        let m = image::read_rgb(&mask)?;
        Some(m.data[..m.width * m.height].iter().map(|v| (*v > 0.9) as u8 as f32).collect())
    } else {
        disparity.as_ref().map(|d| nonoccluded_from_disparity(&d.data, d.width, d.height))
    };
    let normals = ["normals0.pfm", "normals0.npy", "normals0.png"]
        .iter()
        .map(|f| dir.join(f))
        .find(|p| p.is_file())
        .map(image::read_normals)
        .transpose()?;
    if let Some(n) = &normals {
        if (n.width, n.height) != (left.width, left.height) {
            return Err(Error::Format {
                path: dir.display().to_string(),
                msg: format!("normals0 is {}x{}, the images {}x{}", n.width, n.height, left.width, left.height),
            });
        }
    }
    Ok(StereoSample { name, left, right, disparity, nonoccluded, normals, intrinsics })
}

/// The scenes of a KITTI 2015 training folder (`image_2`, `image_3`, `disp_occ_0`, `disp_noc_0`).
pub fn read_kitti(root: impl AsRef<Path>) -> Result<Vec<StereoSample>> {
    let root = root.as_ref();
    kitti_names(root)?.iter().map(|n| read_kitti_pair(root, n)).collect()
}

/// The `*_10.png` pair names of a KITTI 2015 root (image_2 / image_3), sorted; nothing is read.
pub fn kitti_names(root: &Path) -> Result<Vec<String>> {
    let dir = root.join("image_2");
    let rd = std::fs::read_dir(&dir).map_err(|e| Error::Io { path: dir.display().to_string(), msg: e.to_string() })?;
    let mut names: Vec<String> =
        rd.filter_map(|e| e.ok()).map(|e| e.file_name().to_string_lossy().into_owned()).filter(|n| n.ends_with("_10.png")).collect();
    names.sort();
    if names.is_empty() {
        return Err(Error::Format {
            path: dir.display().to_string(),
            msg: "no *_10.png pairs (expected KITTI 2015's image_2 / image_3 layout)".into(),
        });
    }
    Ok(names)
}

/// One KITTI 2015 pair `name` (e.g. 000000_10.png) of `root` with its ground truth where present.
pub fn read_kitti_pair(root: &Path, n: &str) -> Result<StereoSample> {
    let p = |sub: &str| -> PathBuf { root.join(sub).join(n) };
    let (left, right) = (image::read_rgb(p("image_2"))?, image::read_rgb(p("image_3"))?);
    check_pair(n, &left, &right)?;
    let disparity = if p("disp_occ_0").is_file() { Some(image::read_kitti_disparity(p("disp_occ_0"))?) } else { None };
    let nonoccluded = if p("disp_noc_0").is_file() {
        Some(image::read_kitti_disparity(p("disp_noc_0"))?.data.iter().map(|v| v.is_finite() as u8 as f32).collect())
    } else {
        None
    };
    Ok(StereoSample { name: n.trim_end_matches(".png").to_string(), left, right, disparity, nonoccluded, normals: None, intrinsics: None })
}
