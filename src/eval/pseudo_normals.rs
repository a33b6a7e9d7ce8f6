//! Pseudo ground-truth normals of a real pair from its ground-truth disparity and intrinsics, for
//! datasets that have disparities but no normals (Middlebury, KITTI): in a window around each
//! pixel a plane d = a u + b v + c is fitted to the disparity by least squares (a plane in space
//! is a plane in disparity, since d + doffs = f B / Z and 1 / Z is affine in (u, v) on a plane);
//! only windows whose disparities are all known and whose fit residual is small are kept, so the
//! metric is taken on locally planar surfaces only. The plane's normal follows in closed form:
//! with c' the plane's disparity at the window centre (u0, v0) plus doffs,
//! n ~ -(a fx, b fy, c' + a (cx - u0) + b (cy - v0)), oriented to face the camera (n . P < 0).
use crate::geometry::Intrinsics;

/// The window's side in pixels (odd).
pub const WINDOW: usize = 9;
/// The largest RMS residual of the plane fit, in pixels of disparity, for a window to count as planar.
pub const MAX_RMS: f64 = 0.1;

/// Unit normals (3, H, W) in the OpenCV camera frame and a mask (1 where the window is planar,
/// else 0, with a zero normal) from a disparity (H, W) with non-finite values where unknown.
pub fn from_disparity(disp: &[f32], height: usize, width: usize, k: &Intrinsics) -> (Vec<f32>, Vec<f32>) {
    let hw = height * width;
    let (mut normals, mut mask) = (vec![0f32; 3 * hw], vec![0f32; hw]);
    let r = (WINDOW / 2) as i64;
    // The centred coordinates of a full window are symmetric: sum du = sum dv = sum du dv = 0.
    let s2: f64 = (-r..=r).map(|x| (x * x) as f64).sum::<f64>() * WINDOW as f64;
    let n = (WINDOW * WINDOW) as f64;
    for v0 in r..height as i64 - r {
        'px: for u0 in r..width as i64 - r {
            let (mut sd, mut sud, mut svd) = (0f64, 0f64, 0f64);
            for dv in -r..=r {
                for du in -r..=r {
                    let d = disp[((v0 + dv) * width as i64 + u0 + du) as usize] as f64;
                    if !d.is_finite() || d <= 0.0 {
                        continue 'px;
                    }
                    sd += d;
                    sud += du as f64 * d;
                    svd += dv as f64 * d;
                }
            }
            let (a, b, c) = (sud / s2, svd / s2, sd / n);
            let mut res = 0f64;
            for dv in -r..=r {
                for du in -r..=r {
                    let d = disp[((v0 + dv) * width as i64 + u0 + du) as usize] as f64;
                    res += (d - c - a * du as f64 - b * dv as f64).powi(2);
                }
            }
            if (res / n).sqrt() > MAX_RMS {
                continue;
            }
            let m = [a * k.fx, b * k.fy, c + k.doffs + a * (k.cx - u0 as f64) + b * (k.cy - v0 as f64)];
            let len = m.iter().map(|x| x * x).sum::<f64>().sqrt();
            if !(len > 0.0 && len.is_finite()) {
                continue;
            }
            let i = v0 as usize * width + u0 as usize;
            for ch in 0..3 {
                normals[ch * hw + i] = (-m[ch] / len) as f32;
            }
            mask[i] = 1.0;
        }
    }
    (normals, mask)
}
