//! Seeded synthetic stereo pairs with exact ground truth. `plane_and_box` is the simplest scene (a
//! textured slanted plane behind a fronto-parallel box, solved in closed form: a right pixel u'
//! shows the surface whose left-view point maps to it, the nearer one where both do); the
//! ray-traced scenes of many shapes and the hard cases are in `scene`.
use super::texture::{Noise, Rng};

/// One rectified pair: images (3, H, W) in [0, 1], row-major; disparity (H, W) of the left view
/// in pixels; `visible` 1 where the left pixel is seen in the right view (not occluded, inside).
pub struct Pair {
    pub height: usize,
    pub width: usize,
    pub left: Vec<f32>,
    pub right: Vec<f32>,
    pub disparity: Vec<f32>,
    /// Right-view disparity (H, W): the right pixel u' shows the left pixel u' + d.
    pub disparity_right: Vec<f32>,
    pub visible: Vec<f32>,
    /// Unit surface normals (3, H, W) in the OpenCV camera frame, facing the camera (n_z < 0).
    pub normals: Vec<f32>,
    /// The pinhole camera that makes the disparities metric: Z = f B / d.
    pub intrinsics: crate::geometry::Intrinsics,
}

/// A plane d = d0 + a u + b v behind a box of disparity `box_d` over [x0, x1) x [y0, y1) of the
/// left view, disparities within [2, max_disp - 4].
pub fn plane_and_box(height: usize, width: usize, max_disp: f32, seed: u64) -> Pair {
    let mut rng = Rng::new(seed);
    let (hf, wf) = (height as f32, width as f32);
    let lo = 2.0f32;
    let hi = (max_disp - 4.0).max(lo + 1.0);
    // Plane: disparity at three corners within [lo, 0.6 hi], solved for d0, a, b.
    let (c00, c10, c01) = (rng.range(lo, 0.6 * hi), rng.range(lo, 0.6 * hi), rng.range(lo, 0.6 * hi));
    let (d0, a, b) = (c00, (c10 - c00) / wf, (c01 - c00) / hf);
    let box_d = rng.range(0.7 * hi, hi);
    let (bw, bh) = (rng.range(0.25, 0.4) * wf, rng.range(0.3, 0.5) * hf);
    let (x0, y0) = (rng.range(0.35 * wf, wf - bw), rng.range(0.1 * hf, hf - bh - 0.1 * hf));
    let (x1, y1) = (x0 + bw, y0 + bh);
    let (back, front) = (Noise::new(&mut rng), Noise::new(&mut rng));
    let in_box = |x: f32, y: f32| x >= x0 && x < x1 && y >= y0 && y < y1;
    let n = height * width;
    let (mut left, mut right) = (vec![0.0; 3 * n], vec![0.0; 3 * n]);
    let (mut disparity, mut visible, mut disparity_right) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    for v in 0..height {
        let y = v as f32;
        for u in 0..width {
            let x = u as f32;
            let i = v * width + u;
            // Left view: the box where it is, else the plane.
            let (c, d) = if in_box(x, y) { (front.at(x - x0, y - y0), box_d) } else { (back.at(x, y), d0 + a * x + b * y) };
            disparity[i] = d;
            let xr = x - d;
            let occluded = !in_box(x, y) && in_box(xr + box_d, y);
            visible[i] = (xr >= 0.0 && !occluded) as u8 as f32;
            // Right view: the box if u' + box_d falls in it, else the plane point u = (u' + d0 + b v) / (1 - a).
            let cr = if in_box(x + box_d, y) {
                disparity_right[i] = box_d;
                front.at(x + box_d - x0, y - y0)
            } else {
                let ul = (x + d0 + b * y) / (1.0 - a);
                disparity_right[i] = ul - x; // the right view's disparity: x_left = x_right + d
                back.at(ul, y)
            };
            for k in 0..3 {
                left[k * n + i] = c[k];
                right[k * n + i] = cr[k];
            }
        }
    }
    // The camera: f = 0.8 W, principal point at the centre, baseline 0.1 m. A disparity plane
    // d = d0 + a u + b v is the 3-D plane a f X + b f Y + (d0 + a cx + b cy) Z = f B, whose normal
    // is (a f, b f, d0 + a cx + b cy); the box is fronto-parallel.
    let k = crate::geometry::Intrinsics {
        fx: 0.8 * wf as f64,
        fy: 0.8 * wf as f64,
        cx: (wf as f64 - 1.0) / 2.0,
        cy: (hf as f64 - 1.0) / 2.0,
        baseline: 0.1,
        doffs: 0.0,
    };
    let plane = {
        let n = [a as f64 * k.fx, b as f64 * k.fy, d0 as f64 + a as f64 * k.cx + b as f64 * k.cy];
        let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        let sign = if n[2] > 0.0 { -1.0 } else { 1.0 };
        n.map(|v| (sign * v / len) as f32)
    };
    let mut normals = vec![0.0; 3 * n];
    for v in 0..height {
        for u in 0..width {
            let i = v * width + u;
            let nv = if in_box(u as f32, v as f32) { [0.0, 0.0, -1.0] } else { plane };
            for c in 0..3 {
                normals[c * n + i] = nv[c];
            }
        }
    }
    Pair { height, width, left, right, disparity, disparity_right, visible, normals, intrinsics: k }
}

impl Pair {
    /// The `height` x `width` window at (x0, y0): a crop of every map, the principal point moved,
    /// and pixels whose right-view match leaves the window marked not visible.
    pub fn crop(&self, x0: usize, y0: usize, height: usize, width: usize) -> Pair {
        assert!(x0 + width <= self.width && y0 + height <= self.height, "crop inside the pair");
        let win = |src: &[f32], channels: usize| {
            let mut out = Vec::with_capacity(channels * height * width);
            for c in 0..channels {
                for v in 0..height {
                    let row = c * self.height * self.width + (y0 + v) * self.width + x0;
                    out.extend_from_slice(&src[row..row + width]);
                }
            }
            out
        };
        Pair {
            height,
            width,
            left: win(&self.left, 3),
            right: win(&self.right, 3),
            disparity: win(&self.disparity, 1),
            disparity_right: win(&self.disparity_right, 1),
            visible: win(&self.visible, 1),
            normals: win(&self.normals, 3),
            intrinsics: self.intrinsics,
        }
        .windowed(x0, y0)
    }

    /// Maps already cut to a window at (x0, y0) of a larger view made a pair of their own: the
    /// principal point moved, and pixels whose right-view match leaves the window not visible.
    pub(crate) fn windowed(mut self, x0: usize, y0: usize) -> Pair {
        let width = self.width;
        for (i, vis) in self.visible.iter_mut().enumerate() {
            if ((i % width) as f32) < self.disparity[i] {
                *vis = 0.0;
            }
        }
        let k = self.intrinsics;
        self.intrinsics = crate::geometry::Intrinsics { cx: k.cx - x0 as f64, cy: k.cy - y0 as f64, ..k };
        self
    }
}
