//! The synthetic scenes are consistent stereo pairs: warping the right view by the exact left
//! disparity reproduces the left view wherever the left pixel is visible.
mod common;
use common::device;
use geostereo::data::scene::{self, Generator, Scene, SceneConfig};
use geostereo::data::synthetic;
use geostereo::Tensor;

/// Warps the right view by the exact left disparity; asserts it reproduces the left view over
/// the visible pixels (mean absolute error under 0.02).
fn assert_right_warps_onto_left(dev: &geostereo::Device, p: &synthetic::Pair, what: &str) {
    let (h, w) = (p.height, p.width);
    let r = Tensor::from_slice(dev, &p.right, &[1, 3, h, w]).unwrap();
    let d = Tensor::from_slice(dev, &p.disparity, &[1, 1, h, w]).unwrap();
    let v = r.warp_right_to_left(&d).unwrap().0.to_vec().unwrap();
    let (mut err, mut n) = (0f64, 0usize);
    for c in 0..3 {
        for i in 0..h * w {
            if p.visible[i] > 0.0 {
                err += (v[c * h * w + i] - p.left[c * h * w + i]).abs() as f64;
                n += 1;
            }
        }
    }
    assert!(n > h * w, "{what}: too few visible pixels ({n})");
    let mean = err / n as f64;
    assert!(mean < 0.02, "{what}: mean |warp(right) - left| over visible pixels is {mean}");
}

#[test]
fn synthetic_right_views_warp_onto_the_left_views() {
    let dev = device();
    for seed in 0..4 {
        assert_right_warps_onto_left(&dev, &synthetic::plane_and_box(48, 96, 40.0, seed), &format!("plane-box {seed}"));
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

fn lambertian() -> SceneConfig {
    SceneConfig { supersample: 1, ..SceneConfig::easy() }
}

/// Ray-traced scenes of many shapes are consistent pairs too: warping the right view by the
/// exact disparity gives the left view (Lambertian, well lit: the views agree).
#[test]
fn ray_traced_scenes_warp_onto_the_left_views() {
    let dev = device();
    for seed in 0..6 {
        assert_right_warps_onto_left(&dev, &scene::scene(48, 96, 40.0, seed, &lambertian()), &format!("scene {seed}"));
    }
    // Dense scenes: clutter, thin rods, patterns, a drawn disparity range and aspect ratio.
    let dense = SceneConfig {
        specular: 0.0,
        reflective: 0.0,
        transparent: 0.0,
        low_light: 0.0,
        weak_texture: 0.0,
        supersample: 1,
        ..SceneConfig::dense()
    };
    for seed in 0..3 {
        assert_right_warps_onto_left(&dev, &scene::scene(48, 96, 40.0, seed, &dense), &format!("dense scene {seed}"));
    }
}

/// The options that are off by default draw from their own stream: the default mix renders
/// exactly what it rendered before they existed (evaluation sets stay comparable), and the
/// dense mix has what it says.
#[test]
fn dense_scenes_add_clutter_without_changing_the_default_mix() {
    let base = SceneConfig::default();
    let off = SceneConfig { thin: 0.0, pattern: 0.0, min_range: 1.0, stretch: 0.0, ..SceneConfig::default() };
    for seed in 0..3 {
        let (a, b) = (scene::scene(32, 48, 40.0, seed, &base), scene::scene(32, 48, 40.0, seed, &off));
        assert!(a.left == b.left && a.disparity == b.disparity, "seed {seed}");
    }
    // A drawn range: some dense scenes' largest disparity well below the maximum, none above;
    // a drawn aspect: fy differs from fx.
    let (mut low, mut stretched) = (0, 0);
    for seed in 0..8 {
        let p = scene::scene(48, 96, 64.0, seed, &SceneConfig::dense());
        let top = p.disparity.iter().cloned().fold(0.0f32, f32::max);
        assert!(top <= 64.0, "seed {seed}: disparity {top} above the maximum");
        low += (top < 40.0) as usize;
        stretched += ((p.intrinsics.fy / p.intrinsics.fx - 1.0).abs() > 1e-3) as usize;
    }
    assert!(low >= 1 && stretched >= 6, "{low} scenes with a reduced range, {stretched} stretched, of 8");
}

/// A floor: the nearest disparities are at the bottom of the view and fall towards a horizon,
/// row by row, as on a ground plane.
#[test]
fn floor_scenes_put_a_ground_plane_under_the_view() {
    let floor = SceneConfig { floor: 1.0, min_objects: 0, max_objects: 0, ..SceneConfig::default() };
    let median = |p: &geostereo::data::synthetic::Pair, v: usize| {
        let mut row: Vec<f32> = p.disparity[v * p.width..(v + 1) * p.width].to_vec();
        row.sort_by(f32::total_cmp);
        row[row.len() / 2]
    };
    for seed in 0..6 {
        let p = scene::scene(48, 96, 64.0, seed, &floor);
        let top = p.disparity.iter().cloned().fold(0.0f32, f32::max);
        assert!(top <= 64.0, "seed {seed}: disparity {top} above the maximum");
        let (bottom, mid) = (median(&p, 47), median(&p, 36));
        assert!(bottom > 0.45 * 60.0 && bottom > mid + 2.0, "seed {seed}: bottom row {bottom}, row 36 {mid}");
        // On the floor the disparity is affine in the row: equal steps between rows.
        let (a, b, c) = (median(&p, 47), median(&p, 46), median(&p, 45));
        assert!(((a - b) - (b - c)).abs() < 0.05 * (a - c).abs() + 1e-3, "seed {seed}: rows {a} {b} {c}");
    }
}

/// Every generator: disparities within (0, max_disp], both disparities consistent, unit normals
/// facing the camera that match the back-projected surface wherever it is locally smooth.
#[test]
fn ray_traced_ground_truth_is_exact() {
    for name in Generator::NAMES {
        let gen = Generator::named(name).unwrap();
        for seed in 0..4 {
            let p = gen.pair(40, 72, 40.0, seed);
            let (h, w, k) = (p.height, p.width, p.intrinsics);
            assert!(p.disparity.iter().all(|&d| d > 0.0 && d <= 40.0), "{name} {seed}: disparity out of range");
            let visible = p.visible.iter().filter(|&&v| v > 0.0).count();
            assert!(visible > h * w / 2 && visible < h * w, "{name} {seed}: {visible} visible pixels");
            let pt = |u: usize, v: usize| -> [f64; 3] {
                let z = k.fx * k.baseline / p.disparity[v * w + u] as f64;
                [(u as f64 - k.cx) * z / k.fx, (v as f64 - k.cy) * z / k.fy, z]
            };
            let (mut smooth, mut agree) = (0, 0);
            for v in 1..h - 1 {
                for u in 1..w - 1 {
                    let i = v * w + u;
                    let g = [p.normals[i], p.normals[h * w + i], p.normals[2 * h * w + i]].map(|x| x as f64);
                    let ray = [(u as f64 - k.cx) / k.fx, (v as f64 - k.cy) / k.fy, 1.0];
                    assert!((g.iter().map(|x| x * x).sum::<f64>() - 1.0).abs() < 1e-5, "{name} {seed}: normal not unit");
                    assert!(g.iter().zip(ray).map(|(a, b)| a * b).sum::<f64>() < 0.0, "{name} {seed}: normal faces away");
                    let d = |x: usize, y: usize| p.disparity[y * w + x] as f64;
                    let second = (d(u + 1, v) + d(u - 1, v) - 2.0 * d(u, v)).abs().max((d(u, v + 1) + d(u, v - 1) - 2.0 * d(u, v)).abs());
                    if second > 1e-3 {
                        continue; // an edge, a crease or strong curvature
                    }
                    let (a, b, c, e) = (pt(u + 1, v), pt(u - 1, v), pt(u, v + 1), pt(u, v - 1));
                    let tx = [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
                    let ty = [c[0] - e[0], c[1] - e[1], c[2] - e[2]];
                    let n = [tx[1] * ty[2] - tx[2] * ty[1], tx[2] * ty[0] - tx[0] * ty[2], tx[0] * ty[1] - tx[1] * ty[0]];
                    let len = n.iter().map(|x| x * x).sum::<f64>().sqrt();
                    let dot: f64 = (0..3).map(|c| n[c] * g[c]).sum::<f64>().abs() / len;
                    smooth += 1;
                    agree += (dot > 0.999) as usize;
                }
            }
            // Dense scenes are mostly edges and thin structures at this size.
            let least = if name == "dense" { h * w / 8 } else { h * w / 3 };
            assert!(smooth > least, "{name} {seed}: only {smooth} smooth pixels");
            assert!(agree as f64 > 0.97 * smooth as f64, "{name} {seed}: normals agree at {agree} of {smooth} smooth pixels");
        }
    }
}

/// A crop is a window of the same scene: every array equals the full render's, the principal
/// point moves by the window's origin, and a left pixel whose match leaves the window is not visible.
#[test]
fn scene_crops_are_windows_of_the_full_view() {
    let s = Scene::new(36, 60, 32.0, 9, &SceneConfig::default());
    let full = s.render();
    let c = full.crop(11, 5, 20, 30);
    assert_eq!((c.intrinsics.cx, c.intrinsics.cy), (full.intrinsics.cx - 11.0, full.intrinsics.cy - 5.0));
    for v in 0..20 {
        for u in 0..30 {
            let (i, j) = (v * 30 + u, (v + 5) * 60 + u + 11);
            assert_eq!(c.disparity[i], full.disparity[j]);
            assert_eq!(c.disparity_right[i], full.disparity_right[j]);
            assert_eq!(c.left[i], full.left[j]);
            assert_eq!(c.right[2 * 600 + i], full.right[2 * 2160 + j]);
            assert_eq!(c.normals[600 + i], full.normals[2160 + j]);
            let inside = u as f32 - c.disparity[i] >= 0.0;
            assert_eq!(c.visible[i], if inside { full.visible[j] } else { 0.0 }, "({u}, {v})");
        }
    }
    let again = Scene::new(36, 60, 32.0, 9, &SceneConfig::default()).render();
    assert_eq!(again.left, full.left, "seeded: the same scene twice");
    assert_ne!(scene::scene(36, 60, 32.0, 10, &SceneConfig::default()).left, full.left);
}

/// Training crops render only their window: the same bits as rendering the whole view and
/// cropping it, for every generator, low light's noise included.
#[test]
fn rendering_a_window_equals_cropping_the_whole_render() {
    let dark = Generator::Scenes(SceneConfig { low_light: 1.0, ..SceneConfig::default() });
    let gens = Generator::NAMES.iter().map(|n| Generator::named(n).expect("a named generator")).chain([dark]);
    for (g, gen) in gens.enumerate() {
        for (seed, window) in [(3u64, [7, 4, 20, 30]), (4, [0, 0, 36, 60]), (5, [29, 15, 21, 31])] {
            let [x0, y0, h, w] = window;
            let crop = gen.pair(36, 60, 24.0, seed).crop(x0, y0, h, w);
            let win = gen.pair_window((36, 60), 24.0, seed, window);
            let maps = |p: &geostereo::data::synthetic::Pair| {
                [p.left.clone(), p.right.clone(), p.disparity.clone(), p.disparity_right.clone(), p.visible.clone(), p.normals.clone()]
            };
            assert_eq!((win.height, win.width), (h, w));
            assert!(maps(&win) == maps(&crop), "generator {g}, seed {seed}, window {window:?}");
            assert_eq!(
                (win.intrinsics.cx, win.intrinsics.cy, win.intrinsics.fx),
                (crop.intrinsics.cx, crop.intrinsics.cy, crop.intrinsics.fx)
            );
        }
    }
}

/// The hard cases change what the views see, not the geometry: the same seed gives the same
/// disparity with and without them, and low light darkens the images.
#[test]
fn hard_cases_keep_the_geometry() {
    let easy = SceneConfig::easy();
    let dark = SceneConfig { low_light: 1.0, ..SceneConfig::easy() };
    for seed in 0..3 {
        let (a, b) = (scene::scene(32, 48, 32.0, seed, &easy), scene::scene(32, 48, 32.0, seed, &dark));
        assert_eq!(a.disparity, b.disparity);
        let mean = |x: &[f32]| x.iter().sum::<f32>() / x.len() as f32;
        assert!(mean(&b.left) < 0.6 * mean(&a.left), "seed {seed}: low light is not darker");
    }
}

/// The non-occluded mask derived from the left disparity alone agrees with the exact visibility
/// of the synthetic scenes on nearly every pixel.
#[test]
fn nonoccluded_mask_from_the_left_disparity_matches_exact_visibility() {
    for seed in 0..4 {
        let p = scene::scene(48, 96, 40.0, seed, &SceneConfig::easy());
        let m = geostereo::data::middlebury::nonoccluded_from_disparity(&p.disparity, p.width, p.height);
        let agree = m.iter().zip(&p.visible).filter(|(a, b)| a == b).count();
        assert!(agree as f64 > 0.97 * m.len() as f64, "seed {seed}: {agree} of {} agree", m.len());
        assert!(m.contains(&0.0) && m.contains(&1.0));
    }
}

/// Pseudo ground-truth normals (plane fits of a disparity, for real pairs without normals) agree
/// with the ray tracer's exact normals on the pixels they keep, and keep the planar surfaces.
#[test]
fn pseudo_normals_from_the_disparity_match_the_exact_normals() {
    use geostereo::eval::{metrics, pseudo_normals};
    let gen = Generator::named("easy").unwrap();
    for seed in [3u64, 4] {
        let mut p = gen.pair(96, 160, 48.0, seed);
        // As in a Middlebury calib.txt: a disparity offset, so that Z = f B / (d + doffs).
        let doffs = 7.0;
        p.disparity.iter_mut().for_each(|d| *d -= doffs as f32);
        p.intrinsics.doffs = doffs;
        let (n, mask) = pseudo_normals::from_disparity(&p.disparity, p.height, p.width, &p.intrinsics);
        let kept = mask.iter().filter(|m| **m > 0.0).count();
        assert!(kept * 3 > p.height * p.width, "seed {seed}: only {kept} planar pixels kept");
        let m = metrics::normals(&n, &p.normals, Some(&mask));
        assert!(m.mean < 2.0 && m.within_11_25 > 98.0, "seed {seed}: pseudo normals {m:?}");
        // A step in depth is not a plane: its windows are dropped.
        let mut step = p.disparity.clone();
        for v in 0..p.height {
            for u in p.width / 2..p.width {
                step[v * p.width + u] += 3.0;
            }
        }
        let (_, m2) = pseudo_normals::from_disparity(&step, p.height, p.width, &p.intrinsics);
        let r = pseudo_normals::WINDOW / 2;
        for v in 0..p.height {
            for u in p.width / 2 - r..p.width / 2 + r {
                assert_eq!(m2[v * p.width + u], 0.0, "window across the step kept at ({u}, {v})");
            }
        }
    }
}
