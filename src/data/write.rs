//! Writes generated scenes to disk in the Middlebury 2014 layout (im0.png, im1.png, disp0.pfm,
//! disp1.pfm, calib.txt, mask0nocc.png) plus normals0.pfm, so that `geostereo eval` and other tools read them.
use super::scene::Generator;
use crate::error::{Error, Result};
use crate::io::image;
use crate::io::pfm::{self, FloatImage};
use std::path::Path;

/// Scenes `seed .. seed + count` of `gen` of size `height` x `width` into `dir/scene-NNNN/`.
pub fn write_synthetic(dir: &Path, gen: &Generator, count: usize, height: usize, width: usize, max_disp: f32, seed: u64) -> Result<()> {
    let mut progress = crate::progress::Progress::new("synth", count as u64, 0);
    for k in 0..count {
        progress.set(k as u64, &format!("scene-{k:04}"));
        let p = gen.pair(height, width, max_disp, seed + k as u64);
        let d = dir.join(format!("scene-{k:04}"));
        std::fs::create_dir_all(&d).map_err(|e| Error::Io { path: d.display().to_string(), msg: e.to_string() })?;
        let rgb = |data: &[f32]| FloatImage { channels: 3, height, width, data: data.to_vec() };
        image::write_rgb(d.join("im0.png"), &rgb(&p.left))?;
        image::write_rgb(d.join("im1.png"), &rgb(&p.right))?;
        pfm::write(d.join("disp0.pfm"), &FloatImage { channels: 1, height, width, data: p.disparity.clone() })?;
        pfm::write(d.join("disp1.pfm"), &FloatImage { channels: 1, height, width, data: p.disparity_right.clone() })?;
        pfm::write(d.join("normals0.pfm"), &FloatImage { channels: 3, height, width, data: p.normals.clone() })?;
        // Middlebury's mask: 255 where the left pixel is visible in the right view.
        image::write_rgb(d.join("mask0nocc.png"), &rgb(&p.visible.repeat(3)))?;
        let k = p.intrinsics;
        let calib = format!(
            "cam0=[{f} 0 {cx}; 0 {f} {cy}; 0 0 1]\ncam1=[{f} 0 {cx}; 0 {f} {cy}; 0 0 1]\ndoffs=0\nbaseline={b}\nwidth={width}\nheight={height}\nndisp={nd}\n",
            f = k.fx,
            cx = k.cx,
            cy = k.cy,
            b = k.baseline * 1000.0,
            nd = max_disp as usize
        );
        crate::io::safetensors::write_atomic(&d.join("calib.txt"), calib.as_bytes())?;
    }
    progress.set(count as u64, "done");
    Ok(())
}
