//! The synthetic scenes are consistent stereo pairs: warping the right view by the exact left
//! disparity reproduces the left view wherever the left pixel is visible.
mod common;
use common::device;
use geostereo::data::synthetic;
use geostereo::Tensor;

#[test]
fn synthetic_right_views_warp_onto_the_left_views() {
    let dev = device();
    for seed in 0..4 {
        let p = synthetic::plane_and_box(48, 96, 40.0, seed);
        let (h, w) = (p.height, p.width);
        let r = Tensor::from_slice(&dev, &p.right, &[1, 3, h, w]).unwrap();
        let d = Tensor::from_slice(&dev, &p.disparity, &[1, 1, h, w]).unwrap();
        let (warped, _) = r.warp_right_to_left(&d).unwrap();
        let v = warped.to_vec().unwrap();
        let (mut err, mut n) = (0f64, 0usize);
        for c in 0..3 {
            for i in 0..h * w {
                if p.visible[i] > 0.0 {
                    err += (v[c * h * w + i] - p.left[c * h * w + i]).abs() as f64;
                    n += 1;
                }
            }
        }
        let mean = err / n as f64;
        assert!(n > h * w, "seed {seed}: too few visible pixels");
        assert!(mean < 0.02, "seed {seed}: mean |warp(right) - left| over visible pixels is {mean}");
    }
}

/// The ground-truth normals are those of the metric surface the disparities describe: back-project
/// Z = f B / d and take the cross product of the central differences inside the plane region.
#[test]
fn synthetic_normals_match_the_back_projected_surface() {
    for seed in 0..4 {
        let p = synthetic::plane_and_box(48, 96, 40.0, seed);
        let (h, w, k) = (p.height, p.width, p.intrinsics);
        let pt = |u: usize, v: usize| -> [f64; 3] {
            let z = k.fx * k.baseline / p.disparity[v * w + u] as f64;
            [(u as f64 - k.cx) * z / k.fx, (v as f64 - k.cy) * z / k.fy, z]
        };
        let box_d = p.disparity.iter().fold(0f32, |m, d| m.max(*d));
        let mut checked = 0;
        for v in 1..h - 1 {
            for u in 1..w - 1 {
                let near = [(u - 1, v), (u + 1, v), (u, v - 1), (u, v + 1), (u, v)];
                if near.iter().any(|&(x, y)| p.disparity[y * w + x] == box_d) {
                    continue; // the box and its border
                }
                let (a, b, c, d) = (pt(u + 1, v), pt(u - 1, v), pt(u, v + 1), pt(u, v - 1));
                let tx = [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
                let ty = [c[0] - d[0], c[1] - d[1], c[2] - d[2]];
                let mut n = [tx[1] * ty[2] - tx[2] * ty[1], tx[2] * ty[0] - tx[0] * ty[2], tx[0] * ty[1] - tx[1] * ty[0]];
                let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
                let s = if n[2] > 0.0 { -1.0 } else { 1.0 };
                n = n.map(|x| s * x / len);
                let i = v * w + u;
                let g = [p.normals[i], p.normals[h * w + i], p.normals[2 * h * w + i]];
                let dot: f64 = (0..3).map(|c| n[c] * g[c] as f64).sum();
                assert!(dot > 1.0 - 1e-6, "seed {seed} ({u}, {v}): normal {g:?} vs surface {n:?}");
                assert!(g[2] < 0.0, "normals face the camera");
                checked += 1;
            }
        }
        assert!(checked > h * w / 3, "seed {seed}: only {checked} plane pixels checked");
    }
}

/// Both views' disparities agree where the left pixel is visible: d_r(u - d_l(u)) = d_l(u)
/// (sampled linearly along the right row).
#[test]
fn left_and_right_disparities_are_consistent() {
    for seed in 0..4 {
        let p = synthetic::plane_and_box(48, 96, 40.0, seed);
        let w = p.width;
        let mut checked = 0;
        for v in 0..p.height {
            for u in 0..w {
                let i = v * w + u;
                let xr = u as f32 - p.disparity[i];
                if p.visible[i] == 0.0 || xr < 0.0 || xr > (w - 2) as f32 {
                    continue;
                }
                let (j, f) = (xr.floor() as usize, xr - xr.floor());
                let (a, b) = (p.disparity_right[v * w + j], p.disparity_right[v * w + j + 1]);
                if (a - b).abs() > 1.0 {
                    continue; // a depth edge between the two samples
                }
                let dr = a * (1.0 - f) + b * f;
                assert!((dr - p.disparity[i]).abs() < 1e-2, "seed {seed} ({u}, {v}): left {} right {dr}", p.disparity[i]);
                checked += 1;
            }
        }
        assert!(checked > p.height * w / 3, "seed {seed}: only {checked} pixels checked");
    }
}
