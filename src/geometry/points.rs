//! Depth Z = f B / (d + doffs) and coloured point clouds, written as PLY.
use super::Intrinsics;
use crate::error::{Error, Result};
use std::path::Path;

/// Depth (metres) of each pixel of a left-view disparity map; +inf where the disparity is not
/// finite or d + doffs <= 0 (no intersection in front of the camera).
pub fn depth_from_disparity(disparity: &[f32], k: &Intrinsics) -> Vec<f32> {
    disparity
        .iter()
        .map(|&d| {
            let den = d as f64 + k.doffs;
            if d.is_finite() && den > 0.0 {
                (k.fx * k.baseline / den) as f32
            } else {
                f32::INFINITY
            }
        })
        .collect()
}

/// Points (metres, OpenCV camera frame) with 8-bit colours.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PointCloud {
    pub xyz: Vec<[f32; 3]>,
    pub rgb: Vec<[u8; 3]>,
}

/// Back-projects every pixel with finite depth in (0, z_far]: X = (u - cx) Z / fx, Y = (v - cy) Z / fy.
/// `rgb` is the left image, row-major `h * w` triples. Invalid pixels and those past z_far are dropped.
pub fn point_cloud(depth: &[f32], rgb: &[[u8; 3]], w: usize, k: &Intrinsics, z_far: f32) -> PointCloud {
    let mut pc = PointCloud::default();
    for (q, &z) in depth.iter().enumerate() {
        if !(z.is_finite() && z > 0.0 && z <= z_far) {
            continue;
        }
        let (u, v) = ((q % w) as f64, (q / w) as f64);
        let zf = z as f64;
        pc.xyz.push([((u - k.cx) * zf / k.fx) as f32, ((v - k.cy) * zf / k.fy) as f32, z]);
        pc.rgb.push(rgb.get(q).copied().unwrap_or([255, 255, 255]));
    }
    pc
}

impl PointCloud {
    /// The PLY bytes: binary little-endian by default, ASCII on request. Vertices carry
    /// float x, y, z and uchar red, green, blue.
    pub fn to_ply(&self, ascii: bool) -> Vec<u8> {
        let fmt = if ascii { "ascii" } else { "binary_little_endian" };
        let mut out = format!(
            "ply\nformat {fmt} 1.0\ncomment geostereo point cloud, OpenCV camera frame, metres\nelement vertex {}\n\
             property float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n",
            self.xyz.len()
        )
        .into_bytes();
        for (p, c) in self.xyz.iter().zip(&self.rgb) {
            if ascii {
                out.extend(format!("{} {} {} {} {} {}\n", p[0], p[1], p[2], c[0], c[1], c[2]).bytes());
            } else {
                for v in p {
                    out.extend(v.to_le_bytes());
                }
                out.extend(c);
            }
        }
        out
    }

    /// Writes the PLY atomically (no half-written file on error).
    pub fn write_ply(&self, path: impl AsRef<Path>, ascii: bool) -> Result<()> {
        crate::io::safetensors::write_atomic(path.as_ref(), &self.to_ply(ascii))
    }

    /// Reads back a PLY written by `to_ply` (either encoding); for tests and tools.
    pub fn read_ply(path: impl AsRef<Path>) -> Result<PointCloud> {
        let path = path.as_ref();
        let ps = path.display().to_string();
        let bytes = std::fs::read(path).map_err(|e| Error::Io { path: ps.clone(), msg: e.to_string() })?;
        let bad = |m: &str| Error::Format { path: ps.clone(), msg: m.to_string() };
        let end = bytes.windows(11).position(|w| w == b"end_header\n").ok_or_else(|| bad("no end_header"))? + 11;
        let head = std::str::from_utf8(&bytes[..end]).map_err(|_| bad("header is not text"))?;
        let n: usize = head
            .lines()
            .find_map(|l| l.strip_prefix("element vertex "))
            .and_then(|v| v.trim().parse().ok())
            .ok_or_else(|| bad("no vertex count"))?;
        let mut pc = PointCloud::default();
        if head.contains("format ascii") {
            let body = std::str::from_utf8(&bytes[end..]).map_err(|_| bad("body is not text"))?;
            for line in body.lines().take(n) {
                let v: Vec<&str> = line.split_whitespace().collect();
                if v.len() != 6 {
                    return Err(bad("a vertex line needs 6 values"));
                }
                let f = |i: usize| v[i].parse::<f32>().map_err(|_| bad("bad coordinate"));
                let c = |i: usize| v[i].parse::<u8>().map_err(|_| bad("bad colour"));
                pc.xyz.push([f(0)?, f(1)?, f(2)?]);
                pc.rgb.push([c(3)?, c(4)?, c(5)?]);
            }
        } else {
            let body = &bytes[end..];
            if body.len() != n * 15 {
                return Err(bad("binary body size does not match the vertex count"));
            }
            for r in body.chunks_exact(15) {
                let f = |i: usize| f32::from_le_bytes([r[i], r[i + 1], r[i + 2], r[i + 3]]);
                pc.xyz.push([f(0), f(4), f(8)]);
                pc.rgb.push([r[12], r[13], r[14]]);
            }
        }
        if pc.xyz.len() != n {
            return Err(bad("fewer vertices than the header says"));
        }
        Ok(pc)
    }
}
