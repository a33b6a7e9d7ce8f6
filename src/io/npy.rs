//! NumPy .npy arrays (version 1-3, little-endian float32 or float64, C order): normal maps and
//! disparities saved from Python.
use crate::error::{Error, Result};
use std::path::Path;

/// The array's shape and values as f32.
pub fn read(path: impl AsRef<Path>) -> Result<(Vec<usize>, Vec<f32>)> {
    let path = path.as_ref();
    let ps = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| Error::Io { path: ps.clone(), msg: e.to_string() })?;
    parse(&ps, &bytes)
}

pub fn parse(ps: &str, b: &[u8]) -> Result<(Vec<usize>, Vec<f32>)> {
    let bad = |m: String| Error::Format { path: ps.to_string(), msg: m };
    if b.len() < 10 || &b[..6] != b"\x93NUMPY" {
        return Err(bad("not a .npy file (no \\x93NUMPY magic)".into()));
    }
    let (hlen, start): (usize, usize) = match b[6] {
        1 => (u16::from_le_bytes([b[8], b[9]]) as usize, 10),
        2 | 3 if b.len() >= 12 => (u32::from_le_bytes([b[8], b[9], b[10], b[11]]) as usize, 12),
        v => return Err(bad(format!("unsupported .npy version {v}"))),
    };
    let header = b
        .get(start..start.saturating_add(hlen))
        .and_then(|h| std::str::from_utf8(h).ok())
        .ok_or_else(|| bad("truncated .npy header".into()))?;
    let field = |key: &str| -> Option<&str> {
        let i = header.find(&format!("'{key}'"))? + key.len() + 2;
        Some(header[i..].trim_start().strip_prefix(':')?.trim_start())
    };
    let descr = field("descr").and_then(|s| s.split('\'').nth(1)).ok_or_else(|| bad("no descr in the .npy header".into()))?;
    let width: usize = match descr {
        "<f4" => 4,
        "<f8" => 8,
        other => return Err(bad(format!("dtype {other} is not supported (little-endian float32 or float64)"))),
    };
    if field("fortran_order").is_some_and(|s| s.starts_with("True")) {
        return Err(bad("Fortran-order arrays are not supported".into()));
    }
    let shape_s = field("shape")
        .and_then(|s| s.strip_prefix('('))
        .and_then(|s| s.split(')').next())
        .ok_or_else(|| bad("no shape in the .npy header".into()))?;
    let shape: Vec<usize> = shape_s
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(|s| s.parse().map_err(|_| bad(format!("bad shape entry '{s}'"))))
        .collect::<Result<_>>()?;
    // The shape is untrusted: its byte count is checked against the data before any allocation.
    let bytes = shape.iter().try_fold(width, |acc, &d| acc.checked_mul(d)).ok_or_else(|| bad(format!("shape {shape:?} is too large")))?;
    let n = bytes / width;
    let data = b
        .get(start.saturating_add(hlen)..)
        .filter(|d| d.len() >= bytes)
        .ok_or_else(|| bad(format!("data is short for shape {shape:?}")))?;
    let vals = data
        .chunks_exact(width)
        .take(n)
        .map(|c| if width == 4 { f32::from_le_bytes(c.try_into().unwrap()) } else { f64::from_le_bytes(c.try_into().unwrap()) as f32 })
        .collect();
    Ok((shape, vals))
}
