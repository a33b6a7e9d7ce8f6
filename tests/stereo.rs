//! Geometry tests of the stereo couplings on analytic inputs: D2N on planes and spheres rendered
//! into disparity, the warp on a synthetic pair with known disparity, and the gradient of a loss
//! on N_init and I_{r->l} reaching the disparity (finite differences of the f64 references).
mod common;
use common::reference::{eval, RefTensor};
use common::{device, entries_run, uniform};
use geostereo::ops::registry::{self, resolve_attrs};
use geostereo::Tensor;
use std::collections::BTreeMap;

const MAX_DISP: f32 = 64.0;

fn ncoord(i: usize, n: usize) -> f64 {
    2.0 * i as f64 / (n - 1) as f64 - 1.0
}

/// Disparity whose pseudo-depth Z = -log(D / max_disp) is `z(x, y)` (the inverse of D2N's first step).
fn render(h: usize, w: usize, z: impl Fn(f64, f64) -> f64) -> Vec<f32> {
    let mut d = Vec::with_capacity(h * w);
    for v in 0..h {
        for u in 0..w {
            d.push((MAX_DISP as f64 * (-z(ncoord(u, w), ncoord(v, h))).exp()) as f32);
        }
    }
    d
}

/// Angle in radians between the predicted normal at pixel q and `want`.
fn angle(n: &[f32], hw: usize, q: usize, want: [f64; 3]) -> f64 {
    let g = [n[q] as f64, n[hw + q] as f64, n[2 * hw + q] as f64];
    let cross = [g[1] * want[2] - g[2] * want[1], g[2] * want[0] - g[0] * want[2], g[0] * want[1] - g[1] * want[0]];
    let c = (cross[0].powi(2) + cross[1].powi(2) + cross[2].powi(2)).sqrt();
    c.atan2(g[0] * want[0] + g[1] * want[1] + g[2] * want[2])
}

fn normalize(v: [f64; 3]) -> [f64; 3] {
    let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    [v[0] / l, v[1] / l, v[2] / l]
}

/// A plane n . P = c in D2N's pseudo-3-D space: P = Z (x, y, 1), so Z = c / (n . (x, y, 1)).
/// Without the box filter both difference points of every tangent lie on the plane, so the normal
/// is exact up to rounding; the box filter bends the surface a little (Z is not linear in u).
#[test]
fn d2n_recovers_plane_normals() {
    let dev = device();
    let (h, w) = (97, 129);
    for (n, k) in [(normalize([0.3, -0.2, -1.0]), 1), (normalize([-0.25, 0.35, -1.0]), 3), (normalize([0.0, 0.0, -1.0]), 5)] {
        let disp = render(h, w, |x, y| -2.0 / (n[0] * x + n[1] * y + n[2]));
        let d = Tensor::from_slice(&dev, &disp, &[1, 1, h, w]).unwrap();
        let out = d.d2n(MAX_DISP, 1e-3, k).unwrap().to_vec().unwrap();
        let mut worst: f64 = 0.0;
        let m = k / 2 + 1;
        for v in m..h - m {
            for u in m..w - m {
                worst = worst.max(angle(&out, h * w, v * w + u, n));
            }
        }
        assert!(worst < 1e-3, "plane {n:?}, kernel {k}: worst interior error {worst} rad");
    }
}

/// A sphere |P - (0, 0, z0)| = R seen from the origin: Z is the near root of
/// Z^2 (x^2 + y^2 + 1) - 2 Z z0 + z0^2 - R^2 = 0 and the true normal (P - C) / R faces the camera.
#[test]
fn d2n_recovers_sphere_normals() {
    let dev = device();
    let (h, w, z0, r) = (257, 257, 6.0f64, 3.0f64);
    let depth = |x: f64, y: f64| {
        let a = x * x + y * y + 1.0;
        let disc = (z0 * z0 - a * (z0 * z0 - r * r)).max(0.0);
        (z0 - disc.sqrt()) / a
    };
    let disp = render(h, w, depth);
    let d = Tensor::from_slice(&dev, &disp, &[1, 1, h, w]).unwrap();
    for k in [1, 3] {
        let out = d.d2n(MAX_DISP, 1e-3, k).unwrap().to_vec().unwrap();
        let mut worst: f64 = 0.0;
        let mut n_checked = 0;
        for v in 0..h {
            for u in 0..w {
                let (x, y) = (ncoord(u, w), ncoord(v, h));
                if x * x + y * y > 0.1 {
                    continue; // keep away from the silhouette, where the surface turns edge-on
                }
                let z = depth(x, y);
                let want = [x * z / r, y * z / r, (z - z0) / r];
                worst = worst.max(angle(&out, h * w, v * w + u, want));
                n_checked += 1;
            }
        }
        assert!(n_checked > 1000);
        assert!(worst < 1e-3, "sphere, kernel {k}: worst interior error {worst} rad");
    }
}

/// Right image sampled from a smooth texture t(x, v); the left image is t(u - D(u, v), v) for a
/// slanted disparity. The warp must reproduce the left image where the sample is visible (the
/// residual is linear interpolation's, |t''| / 8 per pixel), and the mask must be exact.
#[test]
fn warp_reproduces_the_left_image_where_visible() {
    let dev = device();
    let (c, h, w) = (2, 9, 64);
    let tex = |ch: usize, x: f64, v: usize| (0.21 * x + 0.5 * v as f64 + ch as f64).sin() + 0.3 * (0.07 * x).cos();
    let disp_at = |u: usize, v: usize| 4.3 + 0.09 * u as f64 + 0.2 * v as f64;
    let mut right = Vec::new();
    let mut left = Vec::new();
    for ch in 0..c {
        for v in 0..h {
            for x in 0..w {
                right.push(tex(ch, x as f64, v) as f32);
                left.push(tex(ch, x as f64 - disp_at(x, v), v) as f32);
            }
        }
    }
    let disp: Vec<f32> = (0..h * w).map(|q| disp_at(q % w, q / w) as f32).collect();
    let img = Tensor::from_slice(&dev, &right, &[1, c, h, w]).unwrap();
    let d = Tensor::from_slice(&dev, &disp, &[1, 1, h, w]).unwrap();
    let (out, mask) = img.warp_right_to_left(&d).unwrap();
    let (out, mask) = (out.to_vec().unwrap(), mask.to_vec().unwrap());
    let mut visible = 0;
    for q in 0..h * w {
        let sx = (q % w) as f64 - disp[q] as f64;
        let inside = (0.0..=(w - 1) as f64).contains(&sx);
        assert_eq!(mask[q], if inside { 1.0 } else { 0.0 }, "mask at {q}");
        if !inside {
            continue;
        }
        visible += 1;
        for ch in 0..c {
            let i = ch * h * w + q;
            assert!((out[i] - left[i]).abs() < 0.01, "pixel {q} channel {ch}: {} vs {}", out[i], left[i]);
        }
    }
    assert!(visible > h * w / 2);
}

/// L = sum(A * d2n(D)) + sum(B * warp(I, D)): the gradient that reaches D through both couplings
/// (GPU, f32) against central differences of the f64 references.
#[test]
fn losses_on_n_init_and_the_warp_reach_the_disparity() {
    let dev = device();
    let (c, h, w) = (3, 6, 9);
    let mut uniform7 = uniform(7);
    let mut rnd = || uniform7() as f64;
    // A slanted disparity whose sample position u - D has its fraction in [0.2, 0.8] (the warp's
    // kinks are at integer positions): D = u - (floor(u - D0) + fraction).
    let disp: Vec<f64> = (0..h * w)
        .map(|q| {
            let (u, v) = ((q % w) as f64, (q / w) as f64);
            let d0 = 3.1 + 0.4 * u + 0.3 * v + 0.5 * rnd();
            u - ((u - d0).floor() + 0.2 + 0.6 * rnd())
        })
        .collect();
    let img: Vec<f64> = (0..c * h * w).map(|_| rnd() * 2.0 - 1.0).collect();
    let wa: Vec<f64> = (0..3 * h * w).map(|_| rnd() * 2.0 - 1.0).collect();
    let wb: Vec<f64> = (0..c * h * w).map(|_| rnd() * 2.0 - 1.0).collect();
    let f32s = |v: &[f64]| v.iter().map(|&x| x as f32).collect::<Vec<f32>>();

    let d = Tensor::from_slice(&dev, &f32s(&disp), &[1, 1, h, w]).unwrap().requires_grad_(true);
    let i = Tensor::from_slice(&dev, &f32s(&img), &[1, c, h, w]).unwrap();
    let a = Tensor::from_slice(&dev, &f32s(&wa), &[1, 3, h, w]).unwrap();
    let b = Tensor::from_slice(&dev, &f32s(&wb), &[1, c, h, w]).unwrap();
    let n = d.d2n(24.0, 1e-3, 3).unwrap();
    let (warped, _) = i.warp_right_to_left(&d).unwrap();
    let loss = n.mul(&a).unwrap().sum().unwrap().add(&warped.mul(&b).unwrap().sum().unwrap()).unwrap();
    loss.backward().unwrap();
    let got = d.grad().unwrap().to_vec().unwrap();

    let attrs = |op: &str, kv: &[(&str, &str)]| {
        let m: BTreeMap<String, String> = kv.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect();
        resolve_attrs(registry::find(op).unwrap(), &m).unwrap()
    };
    let (ad, aw) = (attrs("d2n", &[("max_disp", "24"), ("kernel_size", "3")]), attrs("warp_right_to_left", &[]));
    let f = |dv: &[f64]| -> f64 {
        let dt = RefTensor::new(vec![1, 1, h, w], dv.to_vec());
        let nd = eval("d2n", &BTreeMap::from([("disparity".to_string(), dt.clone())]), &ad).unwrap();
        let ins = BTreeMap::from([("image".to_string(), RefTensor::new(vec![1, c, h, w], img.clone())), ("disparity".to_string(), dt)]);
        let wp = eval("warp_right_to_left", &ins, &aw).unwrap();
        nd.data.iter().zip(&wa).map(|(x, y)| x * y).sum::<f64>() + wp.data.iter().zip(&wb).map(|(x, y)| x * y).sum::<f64>()
    };
    let eps = 1e-5;
    for q in 0..h * w {
        let mut p = disp.clone();
        p[q] += eps;
        let lp = f(&p);
        p[q] -= 2.0 * eps;
        let fd = (lp - f(&p)) / (2.0 * eps);
        assert!((got[q] as f64 - fd).abs() <= 1e-3 * (1.0 + fd.abs()), "d L / d D[{q}]: {} vs finite difference {fd}", got[q]);
    }
    assert!(got.iter().any(|g| g.abs() > 1e-3), "the gradient is zero everywhere");
}

/// Mis-shaped inputs are typed errors that name the op and the tensor, never a panic.
#[test]
fn bad_stereo_inputs_are_errors_that_name_the_op() {
    let dev = device();
    let t = |s: &[usize]| Tensor::zeros(&dev, s).unwrap();
    let cases: Vec<(geostereo::Result<Tensor>, &str)> = vec![
        (t(&[1, 4, 3, 5]).group_corr(&t(&[1, 4, 3, 6]), 2, 4, false), "group_corr"),
        (t(&[1, 4, 3, 5]).group_corr(&t(&[1, 4, 3, 5]), 3, 4, false), "group_corr"),
        (t(&[1, 4, 3, 5]).concat_volume(&t(&[1, 4, 3, 5]), 0), "concat_volume"),
        (t(&[1, 3, 5, 7]).corr_lookup(&t(&[1, 1, 3, 4]), 2), "corr_lookup"),
        (t(&[1, 4, 3]).soft_argmin(), "soft_argmin"),
        (t(&[2, 3]).conv_gru(&t(&[2, 3]), &t(&[3, 2])), "conv_gru"),
        (t(&[1, 1, 3, 4]).context_upsample(&t(&[1, 9, 7, 16])), "context_upsample"),
        (t(&[1, 1, 3, 4]).context_upsample(&t(&[1, 8, 6, 8])), "context_upsample"),
        (t(&[1, 2, 3, 4]).d2n(64.0, 1e-3, 3), "d2n"),
        (t(&[1, 1, 3, 4]).d2n(64.0, 1e-3, 4), "d2n"),
        (t(&[1, 1, 3, 4]).d2n(0.0, 1e-3, 3), "d2n"),
        (t(&[1, 3, 4, 5]).warp_right_to_left(&t(&[1, 1, 4, 6])).map(|r| r.0), "warp_right_to_left"),
        (t(&[1, 1, 3, 4]).census_costs(&t(&[1, 1, 3, 5]), &t(&[1, 1, 3, 4]), 2, 3), "census_costs"),
        (t(&[1, 1, 3, 4]).census_costs(&t(&[1, 1, 3, 4]), &t(&[1, 1, 3, 4]), 2, 4), "census_costs"),
        (t(&[1, 1, 3, 4]).census_costs(&t(&[1, 1, 3, 4]), &t(&[1, 1, 3, 4]), 17, 3), "census_costs"),
        (t(&[1, 4, 3, 4]).sgm_path(&t(&[1, 1, 3, 4]), 0, 0.1, 1.0), "sgm_path"),
        (t(&[1, 5, 3, 4]).sgm_path(&t(&[1, 1, 4, 3]), 0, 0.1, 1.0), "sgm_path"),
        (t(&[1, 5, 3, 4]).sgm_path(&t(&[1, 1, 3, 4]), 4, 0.1, 1.0), "sgm_path"),
        (t(&[1, 5, 3, 4]).sgm_aggregate(&t(&[1, 1, 3, 4]), f32::NAN, 1.0), "sgm_path"),
        (t(&[1, 5, 3, 4]).disparity_prior(&t(&[1, 5, 3, 4]), 0.3, 4.0, None), "disparity_prior"),
        (t(&[1, 5, 3]).disparity_prior(&t(&[1, 1, 3]), 0.3, 4.0, None), "disparity_prior"),
        (t(&[1, 5, 3, 4]).disparity_prior(&t(&[1, 1, 3, 4]), 0.3, 0.0, None), "disparity_prior"),
        (t(&[1, 5, 3, 4]).disparity_prior(&t(&[1, 1, 3, 4]), f32::INFINITY, 4.0, None), "disparity_prior"),
        (t(&[1, 5, 3, 4]).disparity_prior(&t(&[1, 1, 3, 4]), 0.3, 4.0, Some(&t(&[1, 5, 3, 4]))), "disparity_prior"),
        (t(&[2, 5, 3, 4]).disparity_prior(&t(&[2, 1, 3, 4]), 0.3, 4.0, Some(&t(&[1, 1, 3, 4]))), "disparity_prior"),
    ];
    for (i, (r, op)) in cases.into_iter().enumerate() {
        let e = r.expect_err(&format!("case {i} should fail")).to_string();
        assert!(e.starts_with(op), "case {i}: '{e}' does not name {op}");
    }
}

/// SGM's aggregation (each direction adding to the sum in its own pass) is the sum of the four
/// `sgm_path`s (each checked against PyTorch by its fixtures), forward and backward: the costs'
/// gradient of the sum is the sum of the paths' gradients.
#[test]
fn sgm_aggregate_sums_the_four_paths() {
    let dev = device();
    let (k, h, w) = (5, 7, 6);
    let mut rnd = uniform(11);
    let costs: Vec<f32> = (0..2 * k * h * w).map(|_| rnd()).collect();
    let disp: Vec<f32> = (0..2 * h * w).map(|_| rnd() * 6.0).collect();
    let gout: Vec<f32> = (0..2 * k * h * w).map(|_| rnd() - 0.5).collect();
    let d = Tensor::from_slice(&dev, &disp, &[2, 1, h, w]).unwrap();
    let g = Tensor::from_slice(&dev, &gout, &[2, k, h, w]).unwrap();
    let run = |f: &dyn Fn(&Tensor) -> Tensor| -> (Vec<f32>, Vec<f32>) {
        let c = Tensor::from_slice(&dev, &costs, &[2, k, h, w]).unwrap().requires_grad_(true);
        let out = f(&c);
        out.mul(&g).unwrap().sum().unwrap().backward().unwrap();
        (out.to_vec().unwrap(), c.grad().unwrap().to_vec().unwrap())
    };
    let (p1, p2) = (0.1, 0.6);
    let (agg, agg_grad) = run(&|c| c.sgm_aggregate(&d, p1, p2).unwrap());
    let (sum, sum_grad) = run(&|c| {
        let path = |dir| c.sgm_path(&d, dir, p1, p2).unwrap();
        path(0).add(&path(1)).unwrap().add(&path(2)).unwrap().add(&path(3)).unwrap()
    });
    for (name, a, b) in [("forward", &agg, &sum), ("gradient", &agg_grad, &sum_grad)] {
        for (i, (x, y)) in a.iter().zip(b.iter()).enumerate() {
            assert!((x - y).abs() <= 1e-5 * (1.0 + y.abs()), "{name}[{i}]: {x} vs {y}");
        }
    }
    assert!(agg_grad.iter().any(|v| v.abs() > 0.1), "the gradient is zero everywhere");
}

/// `sgm_disparity` without a tracked gradient takes the vertex inside the last direction's pass
/// (the vertical paths along the rows of the transposed costs); with one it composes round,
/// sgm_aggregate and subpixel_argmin: both give the same disparity, on odd sizes and on whole
/// 4 x 4 blocks (the transposes' two kernels).
#[test]
fn sgm_disparity_fused_and_composed_agree() {
    let dev = device();
    for (k, h, w) in [(7, 9, 13), (5, 8, 12)] {
        let mut rnd = uniform(5);
        let costs: Vec<f32> = (0..2 * k * h * w).map(|_| rnd()).collect();
        let disp: Vec<f32> = (0..2 * h * w).map(|_| rnd() * 9.0 - 1.0).collect();
        let d = Tensor::from_slice(&dev, &disp, &[2, 1, h, w]).unwrap();
        let c = |grad| Tensor::from_slice(&dev, &costs, &[2, k, h, w]).unwrap().requires_grad_(grad);
        let run = |grad| {
            let mut out = Vec::new();
            let ran = entries_run(&dev, || out = c(grad).sgm_disparity(&d, 0.1, 0.7).unwrap().to_vec().unwrap());
            (out, ran.iter().any(|e| e == "sgm_path:sgm_path_vertex"), ran.iter().any(|e| e.starts_with("subpixel_argmin:")))
        };
        let (fused, vertex_pass, separate) = run(false);
        assert!(vertex_pass && !separate, "untracked: the vertex in the last pass");
        let (composed, vertex_pass, separate) = run(true);
        assert!(!vertex_pass && separate, "tracked: sgm_aggregate, then subpixel_argmin");
        for (i, (a, b)) in fused.iter().zip(&composed).enumerate() {
            assert!((a - b).abs() <= 1e-5, "{h}x{w}, pixel {i}: fused {a}, composed {b}");
        }
        // Every disparity is its band's base plus a vertex within the inner candidates.
        for (i, v) in fused.iter().enumerate() {
            let base = disp[i].max(0.0).round_ties_even();
            assert!((v - base).abs() <= ((k - 3) / 2) as f32 + 0.5 + 1e-5, "{h}x{w}, pixel {i}: {v} from base {base}");
        }
        let e = c(false).sgm_disparity(&Tensor::zeros(&dev, &[2, 1, h, w + 1]).unwrap(), 0.1, 0.7);
        assert!(e.is_err_and(|e| e.to_string().starts_with("sgm_disparity")));
    }
}

/// Disparity of the plane n . P = c (P in metres, the OpenCV frame) seen by a rectified camera:
/// 1 / Z is affine in (u, v) on a plane, so d = fx B / Z - doffs is too.
fn plane_disparity(cam: &geostereo::ops::stereo::coupling::Camera, baseline: f64, n: [f64; 3], c: f64, u: f64, v: f64) -> f64 {
    let ray = [(u - cam.cx as f64) / cam.fx as f64, (v - cam.cy as f64) / cam.fy as f64, 1.0];
    let z = c / (n[0] * ray[0] + n[1] * ray[1] + n[2]);
    cam.fx as f64 * baseline / z - cam.doffs as f64
}

/// Calibrated plane fits recover a slanted plane's true normal everywhere, and beside a depth edge
/// (a box in front of the plane) each side keeps its own surface's normal up to the edge: the
/// window on the far side of the edge fits worse and loses the vote.
#[test]
fn plane_normals_recover_planes_and_keep_edges() {
    let dev = device();
    let cam = geostereo::ops::stereo::coupling::Camera { fx: 120.0, fy: 110.0, cx: 60.3, cy: 41.7, doffs: 2.5 };
    let (h, w, win) = (84, 121, 9);
    let (back, front) = (normalize([0.35, -0.3, -1.0]), normalize([-0.2, 0.1, -1.0]));
    let disp: Vec<f32> = (0..h * w)
        .map(|i| {
            let (u, v) = ((i % w) as f64, (i / w) as f64);
            let in_box = u >= 70.0;
            let (n, c) = if in_box { (front, -0.8) } else { (back, -2.0) };
            plane_disparity(&cam, 0.1, n, c, u, v) as f32
        })
        .collect();
    let d = Tensor::from_slice(&dev, &disp, &[1, 1, h, w]).unwrap();
    let out = d.plane_normals(cam, win, 0.2).unwrap().to_vec().unwrap();
    let (mut worst_back, mut worst_front): (f64, f64) = (0.0, 0.0);
    // Windows past the image's border see replicated values, which are off the plane.
    let r = win / 2;
    for v in r..h - r {
        for u in r..w - r {
            // Within a pixel of the edge the nearest window on the right side still straddles it.
            if (68..=71).contains(&u) {
                continue;
            }
            let e = angle(&out, h * w, v * w + u, if u >= 70 { front } else { back });
            if u >= 70 {
                worst_front = worst_front.max(e);
            } else {
                worst_back = worst_back.max(e);
            }
        }
    }
    assert!(worst_back.to_degrees() < 0.5 && worst_front.to_degrees() < 0.5, "worst errors {worst_back} / {worst_front} rad");
    // D2N knows no camera: the same disparity's D2N is degrees off on the slanted plane.
    let d2n = d.d2n(MAX_DISP, 1e-3, 3).unwrap().to_vec().unwrap();
    assert!(angle(&d2n, h * w, 40 * w + 30, back).to_degrees() > 5.0);
}

/// The plane fits' residual (what predict's gate trusts the plane fits by) is the smallest RMS
/// residual of the windows that vote at each pixel, as the f64 reference fits them directly: near
/// zero on a plane up to a depth edge, and the noise's RMS where the disparity is noisy. Two
/// batches, odd sizes, the registry's extra output `residual`.
#[test]
fn plane_fits_residual_matches_the_reference() {
    let dev = device();
    let cam = geostereo::ops::stereo::coupling::Camera { fx: 90.0, fy: 95.0, cx: 30.0, cy: 18.0, doffs: 1.5 };
    let (h, w, win) = (37, 61, 7);
    let mut rng = uniform(17);
    let noise: Vec<f32> = (0..2 * h * w).map(|_| rng() - 0.5).collect();
    let disp: Vec<f32> = (0..2 * h * w)
        .map(|i| {
            let (u, v, bb) = ((i % w) as f64, ((i / w) % h) as f64, i / (h * w));
            let plane = if u < 25.0 { 20.0 + 0.1 * u - 0.05 * v } else { 31.0 - 0.08 * u + 0.02 * v * bb as f64 };
            let noisy = u >= 45.0;
            (plane + if noisy { noise[i] as f64 } else { 0.0 }) as f32
        })
        .collect();
    let d = Tensor::from_slice(&dev, &disp, &[2, 1, h, w]).unwrap();
    let fits = d.plane_fits(cam, win, 0.2).unwrap();
    let got = fits.residual.to_vec().unwrap();
    assert_eq!(fits.residual.shape(), &[2, 1, h, w]);
    let want = common::reference::stereo::plane_residual(&RefTensor::new(vec![2, 1, h, w], disp.iter().map(|&v| v as f64).collect()), win);
    // The op's mean squared residual is E[(D - mu)^2] less the fit's share, in f32: accurate to some
    // tens of roundings of the centred second moment, so compare squares (rms^2 = var + 1e-6).
    let mu = disp.iter().map(|&v| v as f64).sum::<f64>() / disp.len() as f64;
    let second = disp.iter().map(|&v| (v as f64 - mu).powi(2)).fold(0.0, f64::max);
    let tol = 32.0 * f32::EPSILON as f64 * second;
    for (i, (g, r)) in got.iter().zip(&want.data).enumerate() {
        assert!(((*g as f64).powi(2) - r * r).abs() < tol, "residual[{i}] = {g}, reference {r} (squares within {tol:e})");
    }
    // On the left plane, away from the edge, the fit is exact (far inside the gate's trusted
    // range); in the noisy columns it is not.
    let (plane_px, noisy_px) = (10 * w + 8, h * w + 20 * w + 53);
    assert!(got[plane_px] < 0.01 && got[noisy_px] > 0.1, "{} / {}", got[plane_px], got[noisy_px]);
    // The kernel runner gives the same residual beside the normals.
    let attrs: BTreeMap<String, String> =
        [("fx", "90"), ("fy", "95"), ("cx", "30"), ("cy", "18"), ("doffs", "1.5"), ("window", "7"), ("temperature", "0.2")]
            .iter()
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect();
    let ins = BTreeMap::from([("disparity".to_string(), geostereo::io::safetensors::HostTensor { shape: vec![2, 1, h, w], data: disp })]);
    let run = registry::run_op(&dev, "plane_normals", &ins, &attrs, None).unwrap();
    assert_eq!(run["residual"].data, got);
}

#[test]
fn plane_normals_reject_bad_arguments() {
    let dev = device();
    let cam = geostereo::ops::stereo::coupling::Camera { fx: 100.0, fy: 100.0, cx: 5.0, cy: 5.0, doffs: 0.0 };
    let d = Tensor::from_slice(&dev, &[10.0; 2 * 36], &[1, 2, 6, 6]).unwrap();
    let e = d.plane_normals(cam, 3, 0.2).unwrap_err().to_string();
    assert!(e.starts_with("plane_normals") && e.contains("(B, 1, H, W)"), "{e}");
    let d = Tensor::from_slice(&dev, &[10.0; 36], &[1, 1, 6, 6]).unwrap();
    for (c, win, t, want) in [
        (cam, 4, 0.2, "window must be odd"),
        (cam, 1, 0.2, "window must be odd and at least 3"),
        (cam, 3, 0.0, "temperature"),
        (cam, 3, f32::NAN, "temperature"),
        (geostereo::ops::stereo::coupling::Camera { fx: -1.0, ..cam }, 3, 0.2, "fx, fy > 0"),
        (geostereo::ops::stereo::coupling::Camera { cx: f32::INFINITY, ..cam }, 3, 0.2, "finite"),
    ] {
        let e = d.plane_normals(c, win, t).unwrap_err().to_string();
        assert!(e.starts_with("plane_normals") && e.contains(want), "{e}");
    }
}

/// predict's colour-guided outlier filter (`subpixel::GUIDED_*`) on a depth edge whose
/// foreground disparity is fattened 3 px past the colour edge: the fattened columns take the
/// background's disparity, the rest of the foreground and a slanted background keep their own
/// values exactly (their medians are within `GUIDED_MAX_DIFF`). Bad arguments are typed errors.
#[test]
fn the_guided_filter_moves_a_fattened_edge_back_to_the_colour_edge() {
    use geostereo::models::stereo::subpixel::{GUIDED_DILATION, GUIDED_MAX_DIFF, GUIDED_RADIUS, GUIDED_SIGMA};
    let dev = device();
    let (h, w, edge, fat) = (24usize, 48usize, 20usize, 3usize);
    let background = |x: usize| 2.0 + 0.05 * x as f32;
    let mut disp = vec![0.0f32; h * w];
    let mut rgb = vec![0.0f32; 3 * h * w];
    for y in 0..h {
        for x in 0..w {
            disp[y * w + x] = if x < edge + fat { 12.0 } else { background(x) };
            let colour = if x < edge { [0.8, 0.3, 0.2] } else { [0.2, 0.4, 0.7] };
            for c in 0..3 {
                rgb[(c * h + y) * w + x] = colour[c];
            }
        }
    }
    let d = Tensor::from_slice(&dev, &disp, &[1, 1, h, w]).unwrap();
    let left = Tensor::from_slice(&dev, &rgb, &[1, 3, h, w]).unwrap();
    let out = d.weighted_median_filter(&left, GUIDED_RADIUS, GUIDED_SIGMA, GUIDED_DILATION, GUIDED_MAX_DIFF).unwrap().to_vec().unwrap();
    for y in 0..h {
        for x in 0..w {
            let got = out[y * w + x];
            if x < edge {
                assert_eq!(got, 12.0, "foreground ({y}, {x})");
            } else if x < edge + fat {
                // The background's weighted median: one of its window values, within the
                // window's reach (8 px) of the slant's value here.
                assert!((got - background(x)).abs() <= 0.05 * 8.0 + 1e-6, "fattened ({y}, {x}): {got}");
            } else {
                assert_eq!(got, background(x), "background ({y}, {x})");
            }
        }
    }
    // Bad arguments name what is wrong.
    let bad = |e: geostereo::Result<Tensor>, want: &str| {
        let msg = format!("{:?}", e.expect_err("an error"));
        assert!(msg.contains(want) && msg.contains("weighted_median_filter"), "{msg}");
    };
    let grey = Tensor::from_slice(&dev, &rgb[..h * w], &[1, 1, h, w]).unwrap();
    let other = Tensor::from_slice(&dev, &rgb[..h * (w - 1)], &[1, 1, h, w - 1]).unwrap();
    let five = Tensor::from_slice(&dev, &vec![0.0; 5 * h * w], &[1, 5, h, w]).unwrap();
    bad(d.weighted_median_filter(&other, 2, 0.1, 1, 0.0), "joint must be (N, G, H, W)");
    bad(d.weighted_median_filter(&five, 2, 0.1, 1, 0.0), "1 <= G <= 4");
    bad(d.weighted_median_filter(&grey, 11, 0.1, 1, 0.0), "r must be at most 10");
    bad(d.weighted_median_filter(&grey, 2, 0.0, 1, 0.0), "sigma must be finite and > 0");
    bad(d.weighted_median_filter(&grey, 2, f32::NAN, 1, 0.0), "sigma must be finite and > 0");
    bad(d.weighted_median_filter(&grey, 2, 0.1, 0, 0.0), "dilation must be >= 1");
    bad(d.weighted_median_filter(&grey, 2, 0.1, 1, -1.0), "max_diff must be finite and >= 0");
}
