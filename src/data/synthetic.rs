//! Seeded synthetic stereo pairs with exact ground truth: a textured slanted plane behind a
//! textured fronto-parallel box. Both textures are procedural (value noise and a sinusoid), so the
//! right view is rendered exactly: a right pixel u' shows the surface whose left-view point maps
//! to it, the nearer one (the box) where both do.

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

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f32 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 40) as f32 / (1u64 << 24) as f32
    }
    fn range(&mut self, a: f32, b: f32) -> f32 {
        a + (b - a) * self.next()
    }
}

/// Colour texture: value noise (random values on grids of 5 to 32 pixels, bilinearly
/// interpolated, summed over octaves) plus one sinusoid; aperiodic, so that matching is unique.
struct Texture {
    octaves: Vec<(f32, usize, Vec<[f32; 3]>)>, // (cell size, grid width, values)
    wave: [f32; 6],                            // fx, fy, phase, r, g, b amplitudes
    base: [f32; 3],
}

const GRID: usize = 64;

impl Texture {
    fn new(rng: &mut Rng) -> Texture {
        let octaves = [5.0f32, 12.0, 32.0]
            .iter()
            .map(|&cell| {
                let cell = cell * rng.range(0.8, 1.25);
                let amp = rng.range(0.08, 0.2);
                let vals = (0..GRID * GRID).map(|_| [0, 1, 2].map(|_| (rng.next() - 0.5) * amp)).collect();
                (cell, GRID, vals)
            })
            .collect();
        let (f, a) = (rng.range(0.05, 0.4), rng.range(0.0, std::f32::consts::TAU));
        let wave = [
            f * a.cos(),
            f * a.sin(),
            rng.range(0.0, std::f32::consts::TAU),
            rng.range(0.0, 0.06),
            rng.range(0.0, 0.06),
            rng.range(0.0, 0.06),
        ];
        Texture { octaves, wave, base: [rng.range(0.3, 0.7), rng.range(0.3, 0.7), rng.range(0.3, 0.7)] }
    }
    fn at(&self, x: f32, y: f32) -> [f32; 3] {
        let mut c = self.base;
        for (cell, n, vals) in &self.octaves {
            let (gx, gy) = ((x / cell).rem_euclid(*n as f32 - 1.0), (y / cell).rem_euclid(*n as f32 - 1.0));
            let (ix, iy) = (gx.floor() as usize, gy.floor() as usize);
            let (fx, fy) = (gx - ix as f32, gy - iy as f32);
            let v = |i: usize, j: usize| vals[(j.min(n - 1)) * n + i.min(n - 1)];
            let (a, b, cc, d) = (v(ix, iy), v(ix + 1, iy), v(ix, iy + 1), v(ix + 1, iy + 1));
            for k in 0..3 {
                c[k] += (a[k] * (1.0 - fx) + b[k] * fx) * (1.0 - fy) + (cc[k] * (1.0 - fx) + d[k] * fx) * fy;
            }
        }
        let w = &self.wave;
        let s = (w[0] * x + w[1] * y + w[2]).sin();
        for k in 0..3 {
            c[k] += w[3 + k] * s;
        }
        c.map(|v| v.clamp(0.0, 1.0))
    }
}

/// A plane d = d0 + a u + b v behind a box of disparity `box_d` over [x0, x1) x [y0, y1) of the
/// left view, disparities within [2, max_disp - 4].
pub fn plane_and_box(height: usize, width: usize, max_disp: f32, seed: u64) -> Pair {
    let mut rng = Rng(seed.wrapping_mul(0x9e3779b97f4a7c15) ^ 0x5eed);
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
    let (back, front) = (Texture::new(&mut rng), Texture::new(&mut rng));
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
