//! Images in and out: PNG (8 / 16 bit) and JPEG as (3, H, W) floats in [0, 1] (grayscale as three
//! channels, alpha dropped), KITTI's 16-bit disparity PNGs,
//! and the visualizations (colour-mapped disparity, normal maps as round(255 (n + 1) / 2)).
use super::pfm::FloatImage;
use crate::error::{Error, Result};
use std::path::Path;

fn open(path: &Path) -> Result<image::DynamicImage> {
    let ps = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| Error::Io { path: ps.clone(), msg: e.to_string() })?;
    decode(&ps, &bytes)
}

/// The largest image side and decoded size accepted: a header may claim any size, and the decoder
/// allocates what it claims.
const MAX_SIDE: u32 = 16384;
const MAX_DECODED_BYTES: u64 = 1 << 30;

/// Decodes image bytes (`ps` names them in errors) within `MAX_SIDE` and `MAX_DECODED_BYTES`.
pub fn decode(ps: &str, bytes: &[u8]) -> Result<image::DynamicImage> {
    let fail = |e: image::ImageError| Error::Format { path: ps.to_string(), msg: format!("not a readable image: {e}") };
    let mut r = image::ImageReader::new(std::io::Cursor::new(bytes)).with_guessed_format().map_err(|e| fail(e.into()))?;
    let mut limits = image::Limits::default();
    limits.max_image_width = Some(MAX_SIDE);
    limits.max_image_height = Some(MAX_SIDE);
    limits.max_alloc = Some(MAX_DECODED_BYTES);
    r.limits(limits);
    r.decode().map_err(fail)
}

/// An RGB (or gray, or RGBA: alpha dropped) 8- or 16-bit image as (3, H, W) in [0, 1].
pub fn read_rgb(path: impl AsRef<Path>) -> Result<FloatImage> {
    let img = open(path.as_ref())?.to_rgb32f();
    let (w, h) = (img.width() as usize, img.height() as usize);
    let mut data = vec![0.0f32; 3 * w * h];
    for (i, p) in img.pixels().enumerate() {
        for c in 0..3 {
            data[c * w * h + i] = p.0[c].clamp(0.0, 1.0);
        }
    }
    Ok(FloatImage { channels: 3, height: h, width: w, data })
}

/// KITTI's disparity PNG: 16-bit gray, d = value / 256, 0 = no ground truth (+inf here).
pub fn read_kitti_disparity(path: impl AsRef<Path>) -> Result<FloatImage> {
    let path = path.as_ref();
    let img = open(path)?;
    if !matches!(img, image::DynamicImage::ImageLuma16(_)) {
        return Err(Error::Format { path: path.display().to_string(), msg: "a KITTI disparity PNG must be 16-bit grayscale".into() });
    }
    let g = img.to_luma16();
    let data = g.pixels().map(|p| if p.0[0] == 0 { f32::INFINITY } else { p.0[0] as f32 / 256.0 }).collect();
    Ok(FloatImage { channels: 1, height: g.height() as usize, width: g.width() as usize, data })
}

fn write_rgb8(path: &Path, w: usize, h: usize, rgb: Vec<u8>) -> Result<()> {
    let ps = path.display().to_string();
    let img = image::RgbImage::from_raw(w as u32, h as u32, rgb)
        .ok_or_else(|| Error::Argument { op: "png".into(), msg: "pixel count does not match the size".into() })?;
    let mut bytes = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut bytes), image::ImageFormat::Png).map_err(|e| Error::Io { path: ps, msg: e.to_string() })?;
    super::safetensors::write_atomic(path, &bytes)
}

/// Writes (3, H, W) floats in [0, 1] as an 8-bit RGB PNG, atomically.
pub fn write_rgb(path: impl AsRef<Path>, img: &FloatImage) -> Result<()> {
    let (w, h) = (img.width, img.height);
    if img.channels != 3 || img.data.len() != 3 * w * h {
        return Err(Error::Argument { op: "png".into(), msg: format!("an RGB PNG needs 3 channels, got {}", img.channels) });
    }
    let mut rgb = vec![0u8; 3 * w * h];
    for i in 0..w * h {
        for c in 0..3 {
            rgb[3 * i + c] = (img.data[c * w * h + i].clamp(0.0, 1.0) * 255.0).round() as u8;
        }
    }
    write_rgb8(path.as_ref(), w, h, rgb)
}

/// Anchors of the disparity colour map (dark blue far -> red near), linearly interpolated.
const MAP: [[f32; 3]; 6] =
    [[0.05, 0.03, 0.30], [0.10, 0.35, 0.85], [0.10, 0.75, 0.80], [0.55, 0.90, 0.25], [0.98, 0.70, 0.10], [0.80, 0.10, 0.05]];

fn colour(t: f32) -> [f32; 3] {
    let x = t.clamp(0.0, 1.0) * (MAP.len() - 1) as f32;
    let i = (x.floor() as usize).min(MAP.len() - 2);
    let f = x - i as f32;
    [0, 1, 2].map(|c| MAP[i][c] * (1.0 - f) + MAP[i + 1][c] * f)
}

/// A disparity map (1, H, W) colour-mapped over [0, max] (max: the largest finite value when
/// None) as (3, H, W) in [0, 1]; invalid (non-finite) pixels are black. Error maps use it too.
pub fn disparity_rgb(disp: &FloatImage, max: Option<f32>) -> FloatImage {
    let top = max.unwrap_or_else(|| disp.data.iter().filter(|v| v.is_finite()).fold(1e-6f32, |m, v| m.max(*v)));
    let hw = disp.data.len();
    let mut data = vec![0.0; 3 * hw];
    for (i, &d) in disp.data.iter().enumerate() {
        let c = if d.is_finite() { colour(d / top) } else { [0.0; 3] };
        for k in 0..3 {
            data[k * hw + i] = c[k];
        }
    }
    FloatImage { channels: 3, height: disp.height, width: disp.width, data }
}

/// Unit normals (3, H, W) as colours (n + 1) / 2, R = x, G = y, B = z.
pub fn normals_rgb(n: &FloatImage) -> FloatImage {
    FloatImage { data: n.data.iter().map(|v| (v + 1.0) / 2.0).collect(), ..n.clone() }
}

/// RGB images (3, H, W) of one height side by side.
pub fn hconcat(images: &[&FloatImage]) -> Result<FloatImage> {
    let h = images.first().map_or(0, |i| i.height);
    if let Some(bad) = images.iter().find(|i| i.height != h || i.channels != 3) {
        return Err(Error::Shape {
            op: "png".into(),
            msg: format!("side-by-side images must be 3 x {h} x W, got {} x {} x {}", bad.channels, bad.height, bad.width),
        });
    }
    let w: usize = images.iter().map(|i| i.width).sum();
    let mut data = vec![0.0; 3 * h * w];
    let mut x0 = 0;
    for im in images {
        for c in 0..3 {
            for y in 0..h {
                let src = &im.data[(c * h + y) * im.width..(c * h + y + 1) * im.width];
                data[(c * h + y) * w + x0..(c * h + y) * w + x0 + im.width].copy_from_slice(src);
            }
        }
        x0 += im.width;
    }
    Ok(FloatImage { channels: 3, height: h, width: w, data })
}

/// Colour-maps a disparity map (1, H, W) over [0, max] into a PNG (see `disparity_rgb`).
pub fn write_disparity_png(path: impl AsRef<Path>, disp: &FloatImage, max: Option<f32>) -> Result<()> {
    write_rgb(path, &disparity_rgb(disp, max))
}

/// Writes unit normals (3, H, W) as round(255 (n + 1) / 2) per component, R = x, G = y, B = z.
pub fn write_normals_png(path: impl AsRef<Path>, n: &FloatImage) -> Result<()> {
    write_rgb(path, &normals_rgb(n))
}

/// A normal map (3, H, W) from .pfm (3 channels), .npy ((H, W, 3) or (3, H, W)) or .png
/// (round(255 (n + 1) / 2) per component, mapped back and normalized).
pub fn read_normals(path: impl AsRef<Path>) -> Result<FloatImage> {
    let path = path.as_ref();
    let ps = path.display().to_string();
    let bad = |msg: String| Error::Format { path: ps.clone(), msg };
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
    let im = match ext.as_str() {
        "pfm" => super::pfm::read(path)?,
        "npy" => {
            let (shape, data) = super::npy::read(path)?;
            match shape[..] {
                [3, h, w] => FloatImage { channels: 3, height: h, width: w, data },
                [h, w, 3] => {
                    let mut planar = vec![0.0; data.len()];
                    for i in 0..h * w {
                        for c in 0..3 {
                            planar[c * h * w + i] = data[3 * i + c];
                        }
                    }
                    FloatImage { channels: 3, height: h, width: w, data: planar }
                }
                _ => return Err(bad(format!("a normal map must be (3, H, W) or (H, W, 3), got {shape:?}"))),
            }
        }
        "png" => {
            let mut m = read_rgb(path)?;
            let n = m.width * m.height;
            for i in 0..n {
                let v = [0, 1, 2].map(|c| m.data[c * n + i] * 2.0 - 1.0);
                let len = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt().max(1e-6);
                for (c, vc) in v.iter().enumerate() {
                    m.data[c * n + i] = vc / len;
                }
            }
            m
        }
        other => return Err(bad(format!("unknown normal map format '.{other}' (pfm, npy or png)"))),
    };
    if im.channels != 3 {
        return Err(bad(format!("a normal map needs 3 channels, got {}", im.channels)));
    }
    Ok(im)
}
