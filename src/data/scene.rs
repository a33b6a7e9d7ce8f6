//! Ray-traced synthetic stereo scenes: a slanted textured background plane and 1 to N spheres,
//! oriented boxes and capped cylinders at random poses, seen by a rectified pinhole pair. Every
//! pixel of each view casts its own rays, so both views, both disparities, the normals and the
//! occlusion masks are exact. The hard cases of the paper are in the mix: low light (dim, noisy,
//! independently in each view), weak texture, specular highlights and mirror-like reflections
//! (view-dependent: the views disagree there), transparent-looking objects (blended with what is
//! behind them; the ground truth is the transparent surface, as in Booster-style labels).
use super::synthetic::Pair;
use super::texture::{Albedo, Noise, Rng};
use crate::geometry::Intrinsics;
use glam::DVec3;

/// What goes into a scene; `Default` is the training mix.
#[derive(Debug, Clone, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SceneConfig {
    /// Objects in front of the background: at least / at most.
    pub min_objects: usize,
    pub max_objects: usize,
    /// Probability that a surface is a photograph (else value noise).
    pub photo: f32,
    /// Per scene: probability of low light, of weak texture everywhere.
    pub low_light: f32,
    pub weak_texture: f32,
    /// Per object: probability of a specular highlight, of a mirror-like reflection, of transparency.
    pub specular: f32,
    pub reflective: f32,
    pub transparent: f32,
    /// Supersampling per axis for the colours (anti-aliased edges, as a camera integrates).
    pub supersample: usize,
    /// Per object: probability that it is a thin structure (a rod or wire: a long cylinder of a
    /// few pixels' radius).
    pub thin: f32,
    /// Per surface: probability of a procedural pattern (stripes, checks, dots over noise).
    pub pattern: f32,
    /// Per scene: the disparity range is a uniform fraction in [min_range, 1] of the maximum
    /// (a range of baselines and depths; 1 keeps every scene's range at the maximum).
    pub min_range: f32,
    /// Per scene: fy = fx (1 + U(-stretch, stretch)), an anisotropic image scale.
    pub stretch: f32,
    /// Per scene: probability of a ground plane (a floor, table or road) seen at a grazing
    /// angle: zero disparity at a horizon row, the nearest disparities at the bottom row.
    pub floor: f32,
}

impl Default for SceneConfig {
    fn default() -> SceneConfig {
        SceneConfig {
            min_objects: 1,
            max_objects: 5,
            photo: 0.6,
            low_light: 0.15,
            weak_texture: 0.1,
            specular: 0.3,
            reflective: 0.1,
            transparent: 0.1,
            supersample: 2,
            thin: 0.0,
            pattern: 0.0,
            min_range: 1.0,
            stretch: 0.0,
            floor: 0.0,
        }
    }
}

impl SceneConfig {
    /// Easy scenes: Lambertian, well lit, textured.
    pub fn easy() -> SceneConfig {
        SceneConfig { low_light: 0.0, weak_texture: 0.0, specular: 0.0, reflective: 0.0, transparent: 0.0, ..Default::default() }
    }
    /// Dense scenes closer to real ones: 10 to 30 objects (clutter), thin structures, patterns,
    /// a range of disparity ranges and aspect ratios; the hard cases as in the default mix but
    /// fewer mirrors and transparent surfaces (they hurt in published data ablations).
    pub fn dense() -> SceneConfig {
        SceneConfig {
            min_objects: 10,
            max_objects: 30,
            reflective: 0.04,
            transparent: 0.04,
            thin: 0.25,
            pattern: 0.2,
            min_range: 0.35,
            stretch: 0.1,
            ..Default::default()
        }
    }
}

enum Shape {
    /// n . p = offset; (e1, e2) span the plane for the texture.
    Plane {
        n: DVec3,
        offset: f64,
        e1: DVec3,
        e2: DVec3,
    },
    Sphere {
        c: DVec3,
        r: f64,
    },
    /// Centre, orthonormal axes, half sizes along them.
    Cuboid {
        c: DVec3,
        axes: [DVec3; 3],
        half: [f64; 3],
    },
    /// Centre, axes (axes[2] along the cylinder), radius, half height.
    Cylinder {
        c: DVec3,
        axes: [DVec3; 3],
        r: f64,
        hh: f64,
    },
}

struct Object {
    shape: Shape,
    albedo: Albedo,
    /// Texels per metre.
    tex_scale: f64,
    specular: f32,
    shininess: f32,
    reflect: f32,
    alpha: f32,
}

struct Hit {
    t: f64,
    obj: usize,
    n: DVec3,
    /// Surface coordinate in metres.
    uv: [f64; 2],
}

/// The ray o + t d (t > 1e-9) against a shape: the nearest t, outward normal, surface coordinate.
fn intersect(s: &Shape, o: DVec3, d: DVec3) -> Option<(f64, DVec3, [f64; 2])> {
    const EPS: f64 = 1e-9;
    match s {
        Shape::Plane { n, offset, e1, e2 } => {
            let den = n.dot(d);
            if den.abs() < 1e-12 {
                return None;
            }
            let t = (offset - n.dot(o)) / den;
            (t > EPS).then(|| {
                let p = o + t * d;
                (t, *n, [p.dot(*e1), p.dot(*e2)])
            })
        }
        Shape::Sphere { c, r } => {
            let oc = o - *c;
            let (b, cc) = (oc.dot(d), oc.length_squared() - r * r);
            let a = d.length_squared();
            let disc = b * b - a * cc;
            if disc < 0.0 {
                return None;
            }
            let sq = disc.sqrt();
            let t = [(-b - sq) / a, (-b + sq) / a].into_iter().find(|&t| t > EPS)?;
            let p = o + t * d;
            let n = (p - *c) / *r;
            // Longitude measured from the direction to the camera, so the seam is at the back.
            let lon = n.x.atan2(-n.z);
            Some((t, n, [lon * r, n.y.clamp(-1.0, 1.0).asin() * r]))
        }
        Shape::Cuboid { c, axes, half } => {
            // Slabs in the box's frame.
            let (ol, dl) = (o - *c, d);
            let (mut t0, mut t1, mut a0) = (f64::NEG_INFINITY, f64::INFINITY, 0usize);
            let (mut a1, mut s0, mut s1) = (0usize, 1.0, 1.0);
            for k in 0..3 {
                let (oo, dd) = (ol.dot(axes[k]), dl.dot(axes[k]));
                if dd.abs() < 1e-12 {
                    if oo.abs() > half[k] {
                        return None;
                    }
                    continue;
                }
                let (mut ta, mut tb) = ((-half[k] - oo) / dd, (half[k] - oo) / dd);
                let mut sa = -1.0;
                if ta > tb {
                    std::mem::swap(&mut ta, &mut tb);
                    sa = 1.0;
                }
                if ta > t0 {
                    (t0, a0, s0) = (ta, k, sa);
                }
                if tb < t1 {
                    (t1, a1, s1) = (tb, k, -sa);
                }
            }
            if t0 > t1 {
                return None;
            }
            let (t, k, s) = if t0 > EPS {
                (t0, a0, s0)
            } else if t1 > EPS {
                (t1, a1, s1)
            } else {
                return None;
            };
            let q = o + t * d - *c;
            let (i, j) = ((k + 1) % 3, (k + 2) % 3);
            // Each face its own patch of texture.
            let face = (2 * k + (s > 0.0) as usize) as f64 * 7.3;
            Some((t, s * axes[k], [q.dot(axes[i]) + face, q.dot(axes[j]) + face * 0.7]))
        }
        Shape::Cylinder { c, axes, r, hh } => {
            let (ol, dl) = (o - *c, d);
            let (ox, oy, oz) = (ol.dot(axes[0]), ol.dot(axes[1]), ol.dot(axes[2]));
            let (dx, dy, dz) = (dl.dot(axes[0]), dl.dot(axes[1]), dl.dot(axes[2]));
            let mut best: Option<(f64, DVec3, [f64; 2])> = None;
            let mut offer = |t: f64, n: DVec3, uv: [f64; 2]| {
                if t > EPS && best.as_ref().is_none_or(|b| t < b.0) {
                    best = Some((t, n, uv));
                }
            };
            let a = dx * dx + dy * dy;
            if a > 1e-12 {
                let b = ox * dx + oy * dy;
                let disc = b * b - a * (ox * ox + oy * oy - r * r);
                if disc >= 0.0 {
                    for t in [(-b - disc.sqrt()) / a, (-b + disc.sqrt()) / a] {
                        let z = oz + t * dz;
                        if z.abs() <= *hh {
                            let (x, y) = (ox + t * dx, oy + t * dy);
                            offer(t, (x * axes[0] + y * axes[1]) / *r, [y.atan2(x) * r, z]);
                        }
                    }
                }
            }
            if dz.abs() > 1e-12 {
                for s in [-1.0, 1.0] {
                    let t = (s * hh - oz) / dz;
                    let (x, y) = (ox + t * dx, oy + t * dy);
                    if x * x + y * y <= r * r {
                        offer(t, s * axes[2], [x + 11.0 * s, y]);
                    }
                }
            }
            best
        }
    }
}

/// A scene in the left camera's frame (OpenCV: x right, y down, z forward), metres.
pub struct Scene {
    height: usize,
    width: usize,
    k: Intrinsics,
    objects: Vec<Object>,
    light: DVec3,
    ambient: f32,
    env: Noise,
    /// Low light: gain and noise standard deviation.
    dim: Option<(f32, f32)>,
    seed: u64,
    supersample: usize,
}

/// SplitMix64's finalizer: neighbouring seeds give unrelated scenes.
fn splitmix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9e3779b97f4a7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58476d1ce4e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d049bb133111eb);
    z ^ (z >> 31)
}

/// A random rotation's axes (Gram-Schmidt of random vectors).
fn random_axes(rng: &mut Rng) -> [DVec3; 3] {
    let mut v = || DVec3::new(rng.normal() as f64, rng.normal() as f64, rng.normal() as f64);
    let a = v().try_normalize().unwrap_or(DVec3::X);
    let b = v().reject_from(a).try_normalize().unwrap_or(a.any_orthonormal_vector());
    [a, b, a.cross(b)]
}

impl Scene {
    /// The scene of `seed` for a `height` x `width` view, disparities within [2, max_disp - 4].
    pub fn new(height: usize, width: usize, max_disp: f32, seed: u64, cfg: &SceneConfig) -> Scene {
        let mut rng = Rng::new(splitmix(seed ^ 0x5ce2e));
        // The draws of the options that are off by default come from their own stream, so the
        // default mix renders the same scenes as before they existed.
        let mut extra = Rng::new(splitmix(seed ^ 0xde25e));
        let range = if cfg.min_range < 1.0 { extra.range(cfg.min_range.max(0.0), 1.0) as f64 } else { 1.0 };
        let aspect = if cfg.stretch > 0.0 { 1.0 + extra.range(-cfg.stretch, cfg.stretch) as f64 } else { 1.0 };
        let (hf, wf) = (height as f64, width as f64);
        let k = Intrinsics {
            fx: 0.8 * wf,
            fy: 0.8 * wf * aspect,
            cx: (wf - 1.0) / 2.0,
            cy: (hf - 1.0) / 2.0,
            baseline: 0.1 * range,
            doffs: 0.0,
        };
        let fb = k.fx * k.baseline;
        let (lo, hi) = (2.0f64, (max_disp as f64 * range - 4.0).max(3.0));
        let weak = rng.chance(cfg.weak_texture);
        let contrast = |rng: &mut Rng| if weak { rng.range(0.05, 0.2) } else { 1.0 };
        // Background: disparity d0 + a u + b v with corners within [lo, 0.55 hi], i.e. the plane
        // a f X + b f Y + (d0 + a cx + b cy) Z = f B.
        let (c00, c10, c01) =
            (rng.range(lo as f32, 0.55 * hi as f32), rng.range(lo as f32, 0.55 * hi as f32), rng.range(lo as f32, 0.55 * hi as f32));
        let (d0, a, b) = (c00 as f64, (c10 - c00) as f64 / wf, (c01 - c00) as f64 / hf);
        let n = DVec3::new(a * k.fx, b * k.fy, d0 + a * k.cx + b * k.cy);
        let (len, zc) = (n.length(), fb / ((c00 + c10 + c01) as f64 / 3.0));
        let e1 = DVec3::Y.cross(n).try_normalize().unwrap_or(DVec3::X);
        let c = contrast(&mut rng);
        let mut objects = vec![Object {
            shape: Shape::Plane { n: n / len, offset: fb / len, e1, e2: n.cross(e1) / len },
            albedo: Albedo::random(&mut rng, cfg.photo, c, cfg.pattern),
            tex_scale: k.fx / zc / rng.range(0.6, 2.0) as f64,
            specular: 0.0,
            shininess: 1.0,
            reflect: 0.0,
            alpha: 1.0,
        }];
        // (Drawn only when asked for, so that mixes without floors render as before.)
        if cfg.floor > 0.0 && extra.chance(cfg.floor) {
            // Disparity b (v - horizon) + a (u - cx): a slight roll, the bottom row at 0.65-0.9 of
            // the range, scaled down where a bottom corner would leave it.
            let horizon = extra.range(-0.3, 0.6) as f64 * hf;
            let bottom = extra.range(0.65, 0.9) as f64 * hi;
            let b = bottom / (hf - 1.0 - horizon);
            let a = extra.range(-0.1, 0.1) as f64 * b;
            let corner = bottom + a.abs() * (wf - 1.0) / 2.0;
            let s = (hi / corner).min(1.0);
            let (a, b) = (a * s, b * s);
            let d0 = -b * horizon - a * k.cx;
            let n = DVec3::new(a * k.fx, b * k.fy, d0 + a * k.cx + b * k.cy);
            let len = n.length();
            let e1 = DVec3::X.cross(n).try_normalize().unwrap_or(DVec3::Z);
            let (c, z_mid) = (contrast(&mut extra), fb / (0.5 * bottom * s)); // the depth half-way down
            objects.push(Object {
                shape: Shape::Plane { n: n / len, offset: fb / len, e1, e2: n.cross(e1) / len },
                albedo: Albedo::random(&mut extra, cfg.photo, c, cfg.pattern),
                tex_scale: k.fx / z_mid / extra.range(0.6, 2.0) as f64,
                specular: 0.0,
                shininess: 1.0,
                reflect: 0.0,
                alpha: 1.0,
            });
        }
        let count = cfg.min_objects + rng.below(cfg.max_objects.saturating_sub(cfg.min_objects) + 1);
        let zmin = fb / hi;
        for _ in 0..count {
            let dc = rng.range(0.3, 0.85) as f64 * hi;
            let z = fb / dc;
            let (u, v) = (rng.range(-0.1, 1.1) as f64 * wf, rng.range(-0.1, 1.1) as f64 * hf);
            let centre = DVec3::new((u - k.cx) * z / k.fx, (v - k.cy) * z / k.fy, z);
            let size = rng.range(0.06, 0.22) as f64 * wf * z / k.fx;
            let axes = random_axes(&mut rng);
            let (shape, bound) = match rng.below(3) {
                0 => (Shape::Sphere { c: centre, r: size }, 1.0),
                1 => {
                    let half = [rng.range(0.4, 1.0), rng.range(0.4, 1.0), rng.range(0.4, 1.0)].map(|h| h as f64);
                    let b = (half[0] * half[0] + half[1] * half[1] + half[2] * half[2]).sqrt();
                    (Shape::Cuboid { c: centre, axes, half }, b)
                }
                _ => {
                    let (r, hh) = (rng.range(0.35, 0.8) as f64, rng.range(0.5, 1.4) as f64);
                    (Shape::Cylinder { c: centre, axes, r, hh }, (r * r + hh * hh).sqrt())
                }
            };
            // A thin structure instead: a rod whose radius is 1-4 % of its length, any orientation.
            let (shape, bound) = if extra.chance(cfg.thin) {
                let (r, hh) = (extra.range(0.02, 0.08) as f64, extra.range(1.2, 3.0) as f64);
                (Shape::Cylinder { c: centre, axes, r: r * hh, hh }, (r * r * hh * hh + hh * hh).sqrt())
            } else {
                (shape, bound)
            };
            // Scale so that the nearest point stays within the disparity range.
            let s = size.min((z - zmin) / bound);
            let shape = match shape {
                Shape::Sphere { c, .. } => Shape::Sphere { c, r: s },
                Shape::Cuboid { c, axes, half } => Shape::Cuboid { c, axes, half: half.map(|h| h * s) },
                Shape::Cylinder { c, axes, r, hh } => Shape::Cylinder { c, axes, r: r * s, hh: hh * s },
                p => p,
            };
            let c = contrast(&mut rng);
            let specular = if rng.chance(cfg.specular) { rng.range(0.3, 0.9) } else { 0.0 };
            objects.push(Object {
                shape,
                albedo: Albedo::random(&mut rng, cfg.photo, c, cfg.pattern),
                tex_scale: k.fx / z / rng.range(0.5, 2.0) as f64,
                specular,
                shininess: rng.range(10.0, 80.0),
                reflect: if rng.chance(cfg.reflective) { rng.range(0.4, 0.85) } else { 0.0 },
                alpha: if rng.chance(cfg.transparent) { rng.range(0.15, 0.5) } else { 1.0 },
            });
        }
        let light = DVec3::new(rng.range(-0.6, 0.6) as f64, rng.range(-0.9, -0.1) as f64, -1.0).normalize();
        let ambient = rng.range(0.35, 0.6);
        let env = Noise::new(&mut rng);
        let dim = rng.chance(cfg.low_light).then(|| (rng.range(0.2, 0.45), rng.range(0.005, 0.02)));
        Scene { height, width, k, objects, light, ambient, env, dim, seed, supersample: cfg.supersample.max(1) }
    }

    fn trace(&self, o: DVec3, d: DVec3, skip: Option<usize>) -> Option<Hit> {
        let mut best: Option<Hit> = None;
        for (i, ob) in self.objects.iter().enumerate() {
            if Some(i) == skip {
                continue;
            }
            if let Some((t, n, uv)) = intersect(&ob.shape, o, d) {
                if best.as_ref().is_none_or(|b| t < b.t) {
                    best = Some(Hit { t, obj: i, n, uv });
                }
            }
        }
        best
    }

    /// Environment colour in direction `d` (what mirrors reflect).
    fn environment(&self, d: DVec3) -> [f32; 3] {
        let d = d.normalize();
        self.env.at((d.x.atan2(d.z) * 60.0) as f32, (d.y.asin() * 60.0) as f32)
    }

    /// The colour seen along o + t d: Lambertian shading (view-independent) plus the
    /// view-dependent terms, blended over what is behind for transparent surfaces.
    fn shade(&self, o: DVec3, d: DVec3, skip: Option<usize>, depth: usize) -> [f32; 3] {
        let Some(h) = self.trace(o, d, skip) else { return self.environment(d) };
        let ob = &self.objects[h.obj];
        let dn = d.normalize();
        let n = if h.n.dot(dn) > 0.0 { -h.n } else { h.n };
        let a = ob.albedo.at((h.uv[0] * ob.tex_scale) as f32, (h.uv[1] * ob.tex_scale) as f32);
        let lambert = self.ambient + (1.0 - self.ambient) * (n.dot(self.light).max(0.0) as f32);
        let mut c = a.map(|v| v * lambert);
        if ob.specular > 0.0 {
            let hv = (self.light - dn).normalize();
            let s = ob.specular * (n.dot(hv).max(0.0) as f32).powf(ob.shininess);
            c = c.map(|v| v + s);
        }
        if ob.reflect > 0.0 {
            let e = self.environment(dn - 2.0 * dn.dot(n) * n);
            c = [0, 1, 2].map(|k| c[k] * (1.0 - ob.reflect) + e[k] * ob.reflect);
        }
        if ob.alpha < 1.0 && depth < 2 {
            let behind = self.shade(o + h.t * d, d, Some(h.obj), depth + 1);
            c = [0, 1, 2].map(|k| c[k] * ob.alpha + behind[k] * (1.0 - ob.alpha));
        }
        c
    }

    fn ray(&self, x: f64, y: f64) -> DVec3 {
        DVec3::new((x - self.k.cx) / self.k.fx, (y - self.k.cy) / self.k.fy, 1.0)
    }

    /// Renders the view: both images, both disparities, visibility, normals (crops: `Pair::crop`).
    pub fn render(&self) -> Pair {
        self.render_window(0, 0, self.height, self.width)
    }

    /// The `height` x `width` window at (x0, y0) of the view, rendered alone: the pixels of
    /// `render()` there (visibility still judged in the whole right view; the maps are not yet
    /// cropped: `Pair::crop` of the whole render equals `windowed(x0, y0)` of this).
    fn render_window(&self, x0: usize, y0: usize, height: usize, width: usize) -> Pair {
        let k = self.k;
        let fb = k.fx * k.baseline;
        let right_o = DVec3::new(k.baseline, 0.0, 0.0);
        let n = height * width;
        let (mut left, mut right) = (vec![0.0; 3 * n], vec![0.0; 3 * n]);
        let (mut disparity, mut disparity_right, mut visible) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let mut normals = vec![0.0; 3 * n];
        let ss = self.supersample;
        let colour = |o: DVec3, x: f64, y: f64| {
            let mut c = [0.0f32; 3];
            for j in 0..ss {
                for i in 0..ss {
                    let (dx, dy) = ((i as f64 + 0.5) / ss as f64 - 0.5, (j as f64 + 0.5) / ss as f64 - 0.5);
                    let s = self.shade(o, self.ray(x + dx, y + dy), None, 0);
                    (0..3).for_each(|q| c[q] += s[q]);
                }
            }
            c.map(|v| v / (ss * ss) as f32)
        };
        for v in 0..height {
            let y = (y0 + v) as f64;
            for u in 0..width {
                let x = (x0 + u) as f64;
                let i = v * width + u;
                let cl = colour(DVec3::ZERO, x, y);
                let cr = colour(right_o, x, y);
                for q in 0..3 {
                    left[q * n + i] = cl[q];
                    right[q * n + i] = cr[q];
                }
                if let Some(h) = self.trace(DVec3::ZERO, self.ray(x, y), None) {
                    let z = h.t; // the ray's z component is 1
                    let d = fb / z;
                    disparity[i] = d as f32;
                    let nn = if h.n.dot(self.ray(x, y)) > 0.0 { -h.n } else { h.n };
                    for q in 0..3 {
                        normals[q * n + i] = nn[q] as f32;
                    }
                    // Seen by the right camera: its ray through u - d meets the same point.
                    let xr = x - d;
                    let seen = xr >= 0.0 && self.trace(right_o, self.ray(xr, y), None).is_some_and(|r| r.t > z * (1.0 - 1e-6));
                    visible[i] = seen as u8 as f32;
                }
                if let Some(h) = self.trace(right_o, self.ray(x, y), None) {
                    disparity_right[i] = (fb / h.t) as f32;
                }
            }
        }
        if let Some((gain, sigma)) = self.dim {
            // The noise of the whole view in its order (channel, row, column), the window's taken.
            let mut rng = Rng::new(self.seed ^ 0xd1);
            for img in [&mut left, &mut right] {
                for c in 0..3 {
                    for y in 0..self.height {
                        for x in 0..self.width {
                            let z = rng.normal();
                            if (y0..y0 + height).contains(&y) && (x0..x0 + width).contains(&x) {
                                let p = &mut img[c * n + (y - y0) * width + x - x0];
                                *p = (*p * gain + sigma * z).clamp(0.0, 1.0);
                            }
                        }
                    }
                }
            }
        } else {
            left.iter_mut().chain(right.iter_mut()).for_each(|p| *p = p.clamp(0.0, 1.0));
        }
        Pair { height, width, left, right, disparity, disparity_right, visible, normals, intrinsics: k }
    }
}

/// Scene `seed` rendered whole.
pub fn scene(height: usize, width: usize, max_disp: f32, seed: u64, cfg: &SceneConfig) -> Pair {
    Scene::new(height, width, max_disp, seed, cfg).render()
}

/// Scene `seed` (of `size` = (height, width)) cropped to the `window` (x0, y0, height, width):
/// `scene(..).crop(..)`, rendering only the window's pixels.
pub fn scene_window(size: (usize, usize), max_disp: f32, seed: u64, cfg: &SceneConfig, window: [usize; 4]) -> Pair {
    let [x0, y0, h, w] = window;
    assert!(x0 + w <= size.1 && y0 + h <= size.0, "window inside the scene");
    Scene::new(size.0, size.1, max_disp, seed, cfg).render_window(x0, y0, h, w).windowed(x0, y0)
}

/// The named generators: `scenes` (the first training mix), `easy` (no hard cases), `hard` (every
/// hard case likely), `dense` (`SceneConfig::dense`), `plane-box` (the closed-form scene).
#[derive(Debug, Clone)]
pub enum Generator {
    PlaneAndBox,
    Scenes(SceneConfig),
}

impl Generator {
    pub const NAMES: [&'static str; 6] = ["scenes", "easy", "hard", "dense", "floor", "plane-box"];

    pub fn named(name: &str) -> Option<Generator> {
        Some(match name {
            "scenes" => Generator::Scenes(SceneConfig::default()),
            "easy" => Generator::Scenes(SceneConfig::easy()),
            "hard" => Generator::Scenes(SceneConfig {
                low_light: 0.5,
                weak_texture: 0.4,
                specular: 0.7,
                reflective: 0.4,
                transparent: 0.3,
                ..Default::default()
            }),
            "dense" => Generator::Scenes(SceneConfig::dense()),
            // The default mix over a ground plane in most scenes.
            "floor" => Generator::Scenes(SceneConfig { floor: 0.8, ..Default::default() }),
            "plane-box" => Generator::PlaneAndBox,
            _ => return None,
        })
    }

    pub fn pair(&self, height: usize, width: usize, max_disp: f32, seed: u64) -> Pair {
        match self {
            Generator::PlaneAndBox => super::synthetic::plane_and_box(height, width, max_disp, seed),
            Generator::Scenes(c) => scene(height, width, max_disp, seed, c),
        }
    }

    /// `pair(size.0, size.1, ..).crop(window)` with window = [x0, y0, height, width]; ray-traced
    /// scenes render only the window (training crops: a third of the rendering on average).
    pub fn pair_window(&self, size: (usize, usize), max_disp: f32, seed: u64, window: [usize; 4]) -> Pair {
        let [x0, y0, h, w] = window;
        match self {
            Generator::PlaneAndBox => self.pair(size.0, size.1, max_disp, seed).crop(x0, y0, h, w),
            Generator::Scenes(c) => scene_window(size, max_disp, seed, c, window),
        }
    }
}
