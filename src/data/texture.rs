//! Surface colour for the synthetic scenes: procedural value noise and photographs (public-domain
//! images from scikit-image, embedded at build time: assets/textures/), both functions of a
//! surface coordinate so that every view renders the same surface exactly.
use std::sync::OnceLock;

/// A small seeded generator (LCG); the scenes depend only on the seed.
pub(crate) struct Rng(pub u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed.wrapping_mul(0x9e3779b97f4a7c15) ^ 0x5eed)
    }
    pub fn next(&mut self) -> f32 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 40) as f32 / (1u64 << 24) as f32
    }
    pub fn range(&mut self, a: f32, b: f32) -> f32 {
        a + (b - a) * self.next()
    }
    pub fn chance(&mut self, p: f32) -> bool {
        self.next() < p
    }
    pub fn below(&mut self, n: usize) -> usize {
        ((self.next() * n as f32) as usize).min(n - 1)
    }
    /// A standard normal sample (Box-Muller).
    pub fn normal(&mut self) -> f32 {
        let (a, b) = (self.next().max(1e-7), self.next());
        (-2.0 * a.ln()).sqrt() * (std::f32::consts::TAU * b).cos()
    }
}

/// Value noise: random values on grids of 5 to 32 pixels, bilinearly interpolated, summed over
/// octaves, plus one sinusoid; aperiodic, so that matching is unique.
pub(crate) struct Noise {
    octaves: Vec<(f32, Vec<[f32; 3]>)>, // (cell size, GRID x GRID values)
    wave: [f32; 6],                     // fx, fy, phase, r, g, b amplitudes
    base: [f32; 3],
}

const GRID: usize = 64;

impl Noise {
    pub fn new(rng: &mut Rng) -> Noise {
        let octaves = [5.0f32, 12.0, 32.0]
            .iter()
            .map(|&cell| {
                let cell = cell * rng.range(0.8, 1.25);
                let amp = rng.range(0.08, 0.2);
                (cell, (0..GRID * GRID).map(|_| [0, 1, 2].map(|_| (rng.next() - 0.5) * amp)).collect())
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
        Noise { octaves, wave, base: [rng.range(0.3, 0.7), rng.range(0.3, 0.7), rng.range(0.3, 0.7)] }
    }

    pub fn at(&self, x: f32, y: f32) -> [f32; 3] {
        let mut c = self.base;
        let n = GRID;
        for (cell, vals) in &self.octaves {
            let (gx, gy) = ((x / cell).rem_euclid(n as f32 - 1.0), (y / cell).rem_euclid(n as f32 - 1.0));
            let (ix, iy) = (gx.floor() as usize, gy.floor() as usize);
            let (fx, fy) = (gx - ix as f32, gy - iy as f32);
            let v = |i: usize, j: usize| vals[j.min(n - 1) * n + i.min(n - 1)];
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

/// An RGB photograph in linear [0, 1] values, row-major.
pub(crate) struct Photo {
    size: usize,
    data: Vec<[f32; 3]>,
}

macro_rules! photos {
    ($($name:literal),*) => { [$(include_bytes!(concat!(env!("CARGO_MANIFEST_DIR"), "/assets/textures/", $name, ".png")) as &[u8]),*] };
}

/// The embedded photographs (decoded once).
fn photos() -> &'static [Photo] {
    static P: OnceLock<Vec<Photo>> = OnceLock::new();
    P.get_or_init(|| {
        photos!(
            "astronaut",
            "brick",
            "chelsea",
            "coffee",
            "grass",
            "gravel",
            "hubble_deep_field",
            "ihc",
            "retina",
            "rocket",
            "camera",
            "text"
        )
        .iter()
        .map(|bytes| {
            // The files are committed and checked by a test: a bad one is a build defect.
            let im = image::load_from_memory(bytes).expect("embedded texture decodes").to_rgb8();
            let size = im.width() as usize;
            Photo { size, data: im.pixels().map(|p| p.0.map(|v| v as f32 / 255.0)).collect() }
        })
        .collect()
    })
}

/// The number of embedded photographs.
pub fn photo_count() -> usize {
    photos().len()
}

impl Photo {
    /// Bilinear sample at texel (x, y), mirrored repeat (no seams).
    fn at(&self, x: f32, y: f32) -> [f32; 3] {
        let n = self.size as f32;
        let mirror = |t: f32| {
            let m = t.rem_euclid(2.0 * n - 2.0);
            if m > n - 1.0 {
                2.0 * n - 2.0 - m
            } else {
                m
            }
        };
        let (x, y) = (mirror(x), mirror(y));
        let (ix, iy) = ((x.floor() as usize).min(self.size - 2), (y.floor() as usize).min(self.size - 2));
        let (fx, fy) = (x - ix as f32, y - iy as f32);
        let p = |i: usize, j: usize| self.data[j * self.size + i];
        let (a, b, c, d) = (p(ix, iy), p(ix + 1, iy), p(ix, iy + 1), p(ix + 1, iy + 1));
        [0, 1, 2].map(|k| (a[k] * (1.0 - fx) + b[k] * fx) * (1.0 - fy) + (c[k] * (1.0 - fx) + d[k] * fx) * fy)
    }
}

/// The albedo of one surface: `at(x, y)` of a surface coordinate in texels.
pub(crate) enum Albedo {
    Noise(Box<Noise>),
    /// A photograph rotated by `rot` (cos, sin), offset, its contrast about its mean scaled, tinted.
    Photo {
        index: usize,
        rot: [f32; 2],
        offset: [f32; 2],
        contrast: f32,
        tint: [f32; 3],
    },
    /// Two colours in a pattern (`kind` 0 stripes, 1 checks, 2 dots) of period `period` texels,
    /// rotated by `rot`, with a value noise's detail over it (aperiodic, as printed and woven
    /// surfaces are not quite).
    Pattern {
        noise: Box<Noise>,
        kind: usize,
        period: f32,
        rot: [f32; 2],
        colours: [[f32; 3]; 2],
    },
}

impl Albedo {
    /// A random albedo: a procedural pattern with probability `p_pattern`, else a photograph
    /// with probability `p_photo`, else value noise; `contrast` scales the texture about its
    /// mean (weak texture below 0.2).
    pub fn random(rng: &mut Rng, p_photo: f32, contrast: f32, p_pattern: f32) -> Albedo {
        // No draw when patterns are off: the other albedos stay what they were.
        if p_pattern > 0.0 && rng.chance(p_pattern) {
            let a = rng.range(0.0, std::f32::consts::TAU);
            let colour = |rng: &mut Rng| [0; 3].map(|_| 0.5 + (rng.next() - 0.5) * contrast);
            return Albedo::Pattern {
                noise: Box::new(Noise::new(rng)),
                kind: rng.below(3),
                period: rng.range(3.0, 24.0),
                rot: [a.cos(), a.sin()],
                colours: [colour(rng), colour(rng)],
            };
        }
        if rng.chance(p_photo) {
            let a = rng.range(0.0, std::f32::consts::TAU);
            Albedo::Photo {
                index: rng.below(photo_count()),
                rot: [a.cos(), a.sin()],
                offset: [rng.range(0.0, 256.0), rng.range(0.0, 256.0)],
                contrast: contrast * rng.range(0.7, 1.2),
                tint: [rng.range(0.6, 1.2), rng.range(0.6, 1.2), rng.range(0.6, 1.2)],
            }
        } else {
            let mut n = Noise::new(rng);
            if contrast < 1.0 {
                for (_, vals) in &mut n.octaves {
                    vals.iter_mut().for_each(|v| *v = v.map(|c| c * contrast));
                }
                n.wave[3..].iter_mut().for_each(|a| *a *= contrast);
            }
            Albedo::Noise(Box::new(n))
        }
    }

    pub fn at(&self, x: f32, y: f32) -> [f32; 3] {
        match self {
            Albedo::Noise(n) => n.at(x, y),
            Albedo::Photo { index, rot, offset, contrast, tint } => {
                let (u, v) = (rot[0] * x - rot[1] * y + offset[0], rot[1] * x + rot[0] * y + offset[1]);
                let c = photos()[*index].at(u, v);
                let mean = (c[0] + c[1] + c[2]) / 3.0;
                [0, 1, 2].map(|k| ((mean + (c[k] - mean) * 0.8 - 0.45) * contrast + 0.45).clamp(0.0, 1.0) * tint[k])
            }
            Albedo::Pattern { noise, kind, period, rot, colours } => {
                let (u, v) = ((rot[0] * x - rot[1] * y) / period, (rot[1] * x + rot[0] * y) / period);
                let t = match kind {
                    0 => (u.fract().abs() < 0.5) as u8 as f32,
                    1 => ((u.floor() + v.floor()).rem_euclid(2.0) < 1.0) as u8 as f32,
                    _ => {
                        let (du, dv) = (u.rem_euclid(1.0) - 0.5, v.rem_euclid(1.0) - 0.5);
                        (du * du + dv * dv < 0.09) as u8 as f32
                    }
                };
                let n = noise.at(x, y);
                [0, 1, 2].map(|k| (colours[0][k] * (1.0 - t) + colours[1][k] * t + 0.6 * (n[k] - noise.base[k])).clamp(0.0, 1.0))
            }
        }
    }
}
