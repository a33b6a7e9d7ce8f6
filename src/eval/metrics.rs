//! Disparity metrics (EPE, KITTI's D1, bad-2) over valid pixels, optionally only non-occluded
//! ones, and normal metrics (mean / median angular error, share under 11.25, 22.5, 30 degrees).

/// Disparity errors over the pixels where the ground truth is finite (and `mask` is non-zero).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DisparityMetrics {
    /// Mean |d - gt| in pixels.
    pub epe: f64,
    /// % of pixels with |d - gt| > 3 px and > 5 % of gt (KITTI 2015's D1).
    pub d1: f64,
    /// % of pixels with |d - gt| > 2 px.
    pub bad2: f64,
    pub pixels: usize,
}

/// KITTI 2015's outlier rule: |d - gt| > 3 px and > 5 % of gt.
pub fn is_d1_outlier(e: f64, gt: f32) -> bool {
    e > 3.0 && e > 0.05 * gt.abs() as f64
}

/// |d - gt| per pixel (+inf for a non-finite prediction), NaN where the ground truth is unknown.
pub fn disparity_error_map(pred: &[f32], gt: &[f32]) -> Vec<f32> {
    pred.iter()
        .zip(gt)
        .map(|(&p, &g)| {
            if !g.is_finite() {
                f32::NAN
            } else if p.is_finite() {
                (p - g).abs()
            } else {
                f32::INFINITY
            }
        })
        .collect()
}

pub fn disparity(pred: &[f32], gt: &[f32], mask: Option<&[f32]>) -> DisparityMetrics {
    let (mut sum, mut d1, mut bad2, mut n) = (0f64, 0usize, 0usize, 0usize);
    for (i, (&p, &g)) in pred.iter().zip(gt).enumerate() {
        if !g.is_finite() || mask.is_some_and(|m| m[i] <= 0.0) {
            continue;
        }
        // A non-finite prediction counts as the worst error (it is never "inside" a threshold).
        let e = if p.is_finite() { (p - g).abs() as f64 } else { f64::INFINITY };
        n += 1;
        sum += if e.is_finite() { e } else { g.abs() as f64 };
        d1 += is_d1_outlier(e, g) as usize;
        bad2 += (e > 2.0) as usize;
    }
    let pct = |k: usize| if n == 0 { 0.0 } else { 100.0 * k as f64 / n as f64 };
    DisparityMetrics { epe: if n == 0 { 0.0 } else { sum / n as f64 }, d1: pct(d1), bad2: pct(bad2), pixels: n }
}

/// Angular errors of normals (3, H, W) in degrees over pixels with a finite, non-zero ground truth
/// (and `mask` non-zero). Vectors are normalized first.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct NormalMetrics {
    pub mean: f64,
    pub median: f64,
    pub within_11_25: f64,
    pub within_22_5: f64,
    pub within_30: f64,
    pub pixels: usize,
}

/// The angle in degrees between the normals (3, H, W) at each pixel, NaN where the ground truth is
/// non-finite or zero or `mask` is zero; a non-finite or zero prediction scores 180.
pub fn angular_error_map(pred: &[f32], gt: &[f32], mask: Option<&[f32]>) -> Vec<f32> {
    let hw = gt.len() / 3;
    (0..hw)
        .map(|i| {
            if mask.is_some_and(|m| m[i] <= 0.0) {
                return f32::NAN;
            }
            let g = [gt[i], gt[hw + i], gt[2 * hw + i]].map(|v| v as f64);
            let p = [pred[i], pred[hw + i], pred[2 * hw + i]].map(|v| v as f64);
            let (ng, np) = (g.iter().map(|v| v * v).sum::<f64>().sqrt(), p.iter().map(|v| v * v).sum::<f64>().sqrt());
            if !ng.is_finite() || ng < 1e-9 {
                return f32::NAN;
            }
            let cos = if np.is_finite() && np > 1e-9 { (0..3).map(|k| g[k] * p[k]).sum::<f64>() / (ng * np) } else { -1.0 };
            cos.clamp(-1.0, 1.0).acos().to_degrees() as f32
        })
        .collect()
}

pub fn normals(pred: &[f32], gt: &[f32], mask: Option<&[f32]>) -> NormalMetrics {
    let mut errs: Vec<f64> = angular_error_map(pred, gt, mask).into_iter().filter(|e| !e.is_nan()).map(|e| e as f64).collect();
    if errs.is_empty() {
        return NormalMetrics::default();
    }
    errs.sort_by(|a, b| a.partial_cmp(b).expect("finite angles"));
    let n = errs.len();
    let within = |t: f64| 100.0 * errs.iter().filter(|e| **e < t).count() as f64 / n as f64;
    let median = if n % 2 == 1 { errs[n / 2] } else { 0.5 * (errs[n / 2 - 1] + errs[n / 2]) };
    NormalMetrics {
        mean: errs.iter().sum::<f64>() / n as f64,
        median,
        within_11_25: within(11.25),
        within_22_5: within(22.5),
        within_30: within(30.0),
        pixels: n,
    }
}
