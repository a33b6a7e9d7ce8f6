//! PFM (portable float map): `Pf` one channel or `PF` three, a scale whose sign gives the byte
//! order (negative: little-endian), rows stored bottom to top. Middlebury and SceneFlow store
//! disparities this way (+inf marks invalid pixels in Middlebury's).
use crate::error::{Error, Result};
use std::path::Path;

/// A float image, channel-planar (C, H, W), rows top to bottom.
#[derive(Debug, Clone, PartialEq)]
pub struct FloatImage {
    pub channels: usize,
    pub height: usize,
    pub width: usize,
    pub data: Vec<f32>,
}

fn bad(path: &str, msg: impl Into<String>) -> Error {
    Error::Format { path: path.to_string(), msg: msg.into() }
}

/// Reads a PFM file; any malformed header or short data is an error naming the file.
pub fn read(path: impl AsRef<Path>) -> Result<FloatImage> {
    let path = path.as_ref();
    let ps = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| Error::Io { path: ps.clone(), msg: e.to_string() })?;
    parse(&ps, &bytes)
}

pub fn parse(ps: &str, bytes: &[u8]) -> Result<FloatImage> {
    // Three whitespace-separated header tokens (type, "W H", scale), then one whitespace byte.
    let mut tokens = Vec::new();
    let mut i = 0;
    while tokens.len() < 4 {
        while i < bytes.len() && bytes[i].is_ascii_whitespace() {
            i += 1;
        }
        let start = i;
        while i < bytes.len() && !bytes[i].is_ascii_whitespace() {
            i += 1;
        }
        if start == i || i - start > 32 {
            return Err(bad(ps, "not a PFM file (truncated or malformed header)"));
        }
        tokens.push(std::str::from_utf8(&bytes[start..i]).map_err(|_| bad(ps, "not a PFM file (header is not text)"))?.to_string());
    }
    i += 1; // the single whitespace byte after the scale
    let channels: usize = match tokens[0].as_str() {
        "Pf" => 1,
        "PF" => 3,
        other => return Err(bad(ps, format!("not a PFM file (magic '{other}', expected PF or Pf)"))),
    };
    let num = |s: &str, what: &str| {
        s.parse::<usize>().ok().filter(|v| *v > 0).ok_or_else(|| bad(ps, format!("bad {what} '{s}' in the PFM header")))
    };
    let (width, height) = (num(&tokens[1], "width")?, num(&tokens[2], "height")?);
    let scale: f32 = tokens[3].parse().map_err(|_| bad(ps, format!("bad scale '{}' in the PFM header", tokens[3])))?;
    if scale == 0.0 || !scale.is_finite() {
        return Err(bad(ps, "PFM scale must be a non-zero number"));
    }
    // Sizes from the header are untrusted: checked against the data before anything is allocated.
    let n = channels.checked_mul(width).and_then(|v| v.checked_mul(height)).filter(|n| n.checked_mul(4).is_some());
    let n = n.ok_or_else(|| bad(ps, format!("PFM header size {width}x{height}x{channels} is too large")))?;
    let data = bytes
        .get(i..)
        .filter(|d| d.len() >= 4 * n)
        .ok_or_else(|| bad(ps, format!("PFM data is short: {width}x{height}x{channels} floats need {} bytes", 4 * n)))?;
    let mut out = vec![0.0f32; n];
    let plane = width * height;
    for row in 0..height {
        let y = height - 1 - row; // stored bottom to top
        for x in 0..width {
            for c in 0..channels {
                let k = 4 * ((row * width + x) * channels + c);
                let b: [u8; 4] = data[k..k + 4].try_into().expect("4 bytes");
                out[c * plane + y * width + x] = if scale < 0.0 { f32::from_le_bytes(b) } else { f32::from_be_bytes(b) };
            }
        }
    }
    Ok(FloatImage { channels, height, width, data: out })
}

/// Writes a 1- or 3-channel PFM (little-endian), atomically.
pub fn write(path: impl AsRef<Path>, img: &FloatImage) -> Result<()> {
    let path = path.as_ref();
    if !(img.channels == 1 || img.channels == 3) || img.data.len() != img.channels * img.height * img.width {
        return Err(Error::Argument {
            op: "pfm".into(),
            msg: format!("{} channels of {}x{} with {} values cannot be a PFM", img.channels, img.width, img.height, img.data.len()),
        });
    }
    let mut bytes = format!("{}\n{} {}\n-1.0\n", if img.channels == 3 { "PF" } else { "Pf" }, img.width, img.height).into_bytes();
    let plane = img.width * img.height;
    for row in 0..img.height {
        let y = img.height - 1 - row;
        for x in 0..img.width {
            for c in 0..img.channels {
                bytes.extend_from_slice(&img.data[c * plane + y * img.width + x].to_le_bytes());
            }
        }
    }
    super::safetensors::write_atomic(path, &bytes)
}
