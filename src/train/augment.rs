//! Augmentation of training pairs, as in the stereo recipes that generalize from synthetic data:
//! colour jitter drawn per image (so the views disagree photometrically, as real cameras do),
//! patches of the right view erased (occlusions the left view cannot match) and a small vertical
//! shift of the right view (imperfect rectification). The ground truth is left as it is. Every
//! draw is a function of (seed, step), so a resumed run sees the same data.
use crate::data::texture::Rng;

/// What to apply; all zero is no augmentation (validation).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Augment {
    /// Brightness and contrast amplitude, per image.
    pub jitter: f32,
    /// Per-channel gain and gamma amplitude, per image.
    pub colour: f32,
    /// Probability that one or two rectangles of the right view are filled with its mean colour.
    pub erase: f32,
    /// The right view moves vertically by up to this many pixels (bilinear).
    pub y_shift: f32,
}

/// Xorshift draws in [-1, 1) from a seed (the jitter's stream since the first recipe).
fn symmetric(seed: u64) -> impl FnMut() -> f32 {
    let mut s = seed.wrapping_mul(0x9e3779b97f4a7c15) | 1;
    move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 40) as f32 / (1u64 << 24) as f32 * 2.0 - 1.0
    }
}

/// Brightness and contrast (`amp`), then per-channel gain and gamma (`colour`), clamped to [0, 1].
/// Channel-major (3, H, W) data.
pub fn jitter(img: &[f32], amp: f32, colour: f32, seed: u64) -> Vec<f32> {
    if amp == 0.0 && colour == 0.0 {
        return img.to_vec();
    }
    let mut r = symmetric(seed);
    let (b, c) = (r() * amp, 1.0 + r() * amp);
    let (gain, gamma) = if colour > 0.0 { ([0; 3].map(|_| 1.0 + r() * colour), (r() * colour).exp()) } else { ([1.0; 3], 1.0) };
    let n = img.len() / 3;
    img.iter()
        .enumerate()
        .map(|(i, v)| {
            let v = ((v - 0.5) * c + 0.5 + b).clamp(0.0, 1.0);
            (v.powf(gamma) * gain[(i / n).min(2)]).clamp(0.0, 1.0)
        })
        .collect()
}

/// With probability `p`: one or two rectangles (5-25 % of each side) of the (3, H, W) image
/// filled with its mean colour.
pub fn erase(img: &mut [f32], height: usize, width: usize, p: f32, seed: u64) {
    let mut rng = Rng::new(seed ^ 0xe7a5e);
    if p <= 0.0 || !rng.chance(p) {
        return;
    }
    let n = height * width;
    let mean: Vec<f32> = (0..3).map(|k| img[k * n..(k + 1) * n].iter().sum::<f32>() / n.max(1) as f32).collect();
    for _ in 0..1 + rng.below(2) {
        let (bw, bh) = ((rng.range(0.05, 0.25) * width as f32) as usize, (rng.range(0.05, 0.25) * height as f32) as usize);
        let (x0, y0) = (rng.below(width - bw.min(width) + 1), rng.below(height - bh.min(height) + 1));
        for (k, m) in mean.iter().enumerate() {
            for y in y0..(y0 + bh).min(height) {
                img[k * n + y * width + x0..k * n + y * width + (x0 + bw).min(width)].fill(*m);
            }
        }
    }
}

/// The (3, H, W) image moved down by `dy` pixels (up when negative), bilinear, edge rows repeated.
pub fn shift_rows(img: &[f32], height: usize, width: usize, dy: f32) -> Vec<f32> {
    if dy == 0.0 {
        return img.to_vec();
    }
    let n = height * width;
    let mut out = vec![0.0; img.len()];
    for y in 0..height {
        let src = (y as f32 - dy).clamp(0.0, (height - 1) as f32);
        let (y0, f) = (src.floor() as usize, src.fract());
        let y1 = (y0 + 1).min(height - 1);
        for k in 0..img.len() / n {
            for x in 0..width {
                let (a, b) = (img[k * n + y0 * width + x], img[k * n + y1 * width + x]);
                out[k * n + y * width + x] = a + (b - a) * f;
            }
        }
    }
    out
}

impl Augment {
    /// The augmented left and right images of one pair at `step`.
    pub fn apply(&self, left: &[f32], right: &[f32], height: usize, width: usize, step: usize) -> (Vec<f32>, Vec<f32>) {
        let l = jitter(left, self.jitter, self.colour, 2 * step as u64);
        let mut r = jitter(right, self.jitter, self.colour, 2 * step as u64 + 1);
        if self.y_shift > 0.0 {
            let mut rng = Rng::new(step as u64 ^ 0x5b1f7);
            r = shift_rows(&r, height, width, rng.range(-self.y_shift, self.y_shift));
        }
        erase(&mut r, height, width, self.erase, step as u64);
        (l, r)
    }
}
