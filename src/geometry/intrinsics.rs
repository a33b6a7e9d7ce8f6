//! Pinhole intrinsics of a rectified pair, read from the two file formats stereo users bring.
use crate::error::{Error, Result};
use std::path::Path;

/// Rectified pinhole stereo camera: focal lengths and principal point (pixels), the baseline
/// (metres) and Middlebury's doffs (the principal points' x difference, pixels; 0 for K.txt).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Intrinsics {
    pub fx: f64,
    pub fy: f64,
    pub cx: f64,
    pub cy: f64,
    pub baseline: f64,
    pub doffs: f64,
}

fn bad(path: &Path, msg: impl Into<String>) -> Error {
    Error::Format { path: path.display().to_string(), msg: msg.into() }
}

fn numbers(path: &Path, s: &str) -> Result<Vec<f64>> {
    s.split(|c: char| c.is_whitespace() || c == ',' || c == ';' || c == '[' || c == ']')
        .filter(|t| !t.is_empty())
        .map(|t| t.parse::<f64>().map_err(|_| bad(path, format!("'{t}' is not a number"))))
        .collect()
}

impl Intrinsics {
    /// Reads `path`: Middlebury calib.txt when it has a `cam0=` line, else FoundationStereo's K.txt.
    pub fn load(path: impl AsRef<Path>) -> Result<Intrinsics> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| Error::Io { path: path.display().to_string(), msg: e.to_string() })?;
        if text.lines().any(|l| l.trim_start().starts_with("cam0")) {
            Self::parse_middlebury(path, &text)
        } else {
            Self::parse_k_txt(path, &text)
        }
    }

    /// FoundationStereo's K.txt: line 1 the 3x3 K flattened row-major, line 2 the baseline in metres.
    pub fn parse_k_txt(path: &Path, text: &str) -> Result<Intrinsics> {
        let mut lines = text.lines().filter(|l| !l.trim().is_empty());
        let k = numbers(path, lines.next().unwrap_or(""))?;
        if k.len() != 9 {
            return Err(bad(path, format!("line 1 must hold the 9 entries of K, found {}", k.len())));
        }
        let b = numbers(path, lines.next().unwrap_or(""))?;
        if b.len() != 1 {
            return Err(bad(path, "line 2 must hold the baseline in metres"));
        }
        Self::checked(path, Intrinsics { fx: k[0], fy: k[4], cx: k[2], cy: k[5], baseline: b[0], doffs: 0.0 })
    }

    /// Middlebury 2014 calib.txt: `cam0=[f 0 cx; 0 f cy; 0 0 1]`, `doffs=`, `baseline=` (mm).
    pub fn parse_middlebury(path: &Path, text: &str) -> Result<Intrinsics> {
        let field = |key: &str| text.lines().find_map(|l| l.trim().strip_prefix(key).and_then(|r| r.trim_start().strip_prefix('=')));
        let cam = numbers(path, field("cam0").ok_or_else(|| bad(path, "missing cam0="))?)?;
        if cam.len() != 9 {
            return Err(bad(path, format!("cam0 must be a 3x3 matrix, found {} numbers", cam.len())));
        }
        let one = |key: &str| -> Result<f64> {
            let v = numbers(path, field(key).ok_or_else(|| bad(path, format!("missing {key}=")))?)?;
            v.first().copied().ok_or_else(|| bad(path, format!("{key}= has no value")))
        };
        let (doffs, baseline_mm) = (one("doffs")?, one("baseline")?);
        Self::checked(path, Intrinsics { fx: cam[0], fy: cam[4], cx: cam[2], cy: cam[5], baseline: baseline_mm / 1000.0, doffs })
    }

    fn checked(path: &Path, k: Intrinsics) -> Result<Intrinsics> {
        let ok = [k.fx, k.fy, k.cx, k.cy, k.baseline, k.doffs].iter().all(|v| v.is_finite());
        if !ok || k.fx <= 0.0 || k.fy <= 0.0 || k.baseline <= 0.0 {
            return Err(bad(path, format!("needs positive finite focal lengths and baseline, got {k:?}")));
        }
        Ok(k)
    }

    /// The intrinsics of the same camera with the images scaled by `s` (e.g. 0.25 for a quarter).
    pub fn scaled(&self, s: f64) -> Intrinsics {
        Intrinsics { fx: self.fx * s, fy: self.fy * s, cx: self.cx * s, cy: self.cy * s, doffs: self.doffs * s, ..*self }
    }
}

impl Intrinsics {
    /// The camera of `plane_normals`.
    pub fn camera(&self) -> crate::ops::stereo::coupling::Camera {
        crate::ops::stereo::coupling::Camera {
            fx: self.fx as f32,
            fy: self.fy as f32,
            cx: self.cx as f32,
            cy: self.cy as f32,
            doffs: self.doffs as f32,
        }
    }

    /// The camera assumed for an (h, w) pair without intrinsics: focal length w (a 53 degree
    /// horizontal field of view, between KITTI's 81 and Middlebury's 41), centred, doffs 0.
    /// Normals depend on it only through the field of view; depth needs the real one.
    pub fn assumed(h: usize, w: usize) -> Intrinsics {
        let f = w as f64;
        Intrinsics { fx: f, fy: f, cx: (w as f64 - 1.0) / 2.0, cy: (h as f64 - 1.0) / 2.0, baseline: 1.0, doffs: 0.0 }
    }
}
