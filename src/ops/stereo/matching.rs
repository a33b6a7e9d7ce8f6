//! Classical matching on a network's disparity (shaders/matching.wgsl): census costs over a band
//! of whole disparities around it, and their semi-global aggregation (SGM, Hirschmüller 2008)
//! along the four scanline directions. Neither has a PyTorch op; the fixtures' reference is the
//! same recurrence written with PyTorch's ops (tests/fixtures/generate.py).
use super::{if_grad, Launch, Params};
use crate::error::{arg_err, shape_err, Result};
use crate::gpu::entries;
use crate::ops::dims4;
use crate::tensor::Tensor;

/// The most candidates of a band (the kernels' private arrays): radius <= 16.
pub const MAX_BAND: usize = 33;
/// The largest census half-window (7 x 7: 48 bits in two words).
pub const MAX_CENSUS_RADIUS: usize = 3;
/// Pixels of a row per invocation of the census pass (shaders/matching.wgsl's CENSUS_RUN).
const CENSUS_RUN: usize = 8;

/// Census costs are piecewise constant in the views and the disparity: their gradients are zero.
fn census_costs_backward(_: &Launch, ins: &[Tensor], _: &Tensor, _: &Tensor) -> Result<Vec<Option<Tensor>>> {
    Ok(vec![None; ins.len()])
}

fn sgm_path_backward(k: &Launch, ins: &[Tensor], out: &Tensor, g: &Tensor) -> Result<Vec<Option<Tensor>>> {
    let (costs, disp) = (&ins[0], &ins[1]);
    let gc = if_grad(costs, || {
        k.sibling(entries::matching::SGM_PATH_BACKWARD, k.n)
            .record(vec![costs.clone(), disp.clone(), out.clone(), g.clone()], costs.shape().to_vec())
    })?;
    // The bands are piecewise constant in the disparity.
    Ok(vec![gc, None])
}

/// The costs' gradient is the output's; the disparity's and the weights' come from their own
/// kernels (the disparity's times the weights where weighted).
fn disparity_prior_backward(k: &Launch, ins: &[Tensor], _: &Tensor, g: &Tensor) -> Result<Vec<Option<Tensor>>> {
    let (costs, disp, weights) = (&ins[0], &ins[1], ins.get(2));
    let per_pixel = |entry| k.sibling(entry, disp.numel()).record(vec![disp.clone(), g.clone()], disp.shape().to_vec());
    let gd = if_grad(disp, || {
        let gd = per_pixel(entries::matching::DISPARITY_PRIOR_BACKWARD)?;
        match weights {
            Some(w) => gd.mul(w),
            None => Ok(gd),
        }
    })?;
    let mut grads = vec![costs.requires_grad().then(|| g.clone()), gd];
    if let Some(w) = weights {
        grads.push(if_grad(w, || per_pixel(entries::matching::DISPARITY_PRIOR_WEIGHTS_BACKWARD))?);
    }
    Ok(grads)
}

/// The band's disparity (B, 1, H, W) of costs (B, K, H, W) with K odd, at most MAX_BAND.
fn band_dims(op: &str, costs: &Tensor, disparity: &Tensor) -> Result<[usize; 4]> {
    let [b, k, h, w] = dims4(op, "costs", costs)?;
    if k.is_multiple_of(2) || k > MAX_BAND {
        return shape_err(op, format!("costs must be (B, K, H, W) with K odd and at most {MAX_BAND}, got {:?}", costs.shape()));
    }
    if disparity.shape() != [b, 1, h, w] {
        return shape_err(op, format!("disparity must be (B, 1, H, W) = {:?}, got {:?}", [b, 1, h, w], disparity.shape()));
    }
    Ok([b, k, h, w])
}

/// The forward launch of `sgm_path` (shapes and arguments checked): one invocation per line.
fn path_launch(costs: &Tensor, disparity: &Tensor, direction: u32, p1: f32, p2: f32) -> Result<Launch> {
    let op = "sgm_path";
    let [b, k, h, w] = band_dims(op, costs, disparity)?;
    if direction > 3 {
        return arg_err(op, format!("direction must be 0 ..= 3, got {direction}"));
    }
    if !(p1.is_finite() && p2.is_finite() && p1 >= 0.0 && p2 >= 0.0) {
        return arg_err(op, format!("p1 and p2 must be finite and >= 0, got {p1} and {p2}"));
    }
    let lines = b * if direction >= 2 { w } else { h };
    let p = Params { b: b as u32, d: k as u32, h: h as u32, w: w as u32, flag: direction, f0: p1, f1: p2, ..Default::default() };
    Ok(Launch::new(op, entries::matching::SGM_PATH_FORWARD, p, lines))
}

/// sum + L: the sum's gradient passes through; the costs' is the path's backward, on the path
/// costs L recomputed (the accumulating pass keeps only the sum).
fn sgm_accumulate_backward(k: &Launch, ins: &[Tensor], _: &Tensor, g: &Tensor) -> Result<Vec<Option<Tensor>>> {
    let (costs, disp, sum) = (&ins[0], &ins[1], &ins[2]);
    let gc = if_grad(costs, || {
        let path = k.sibling(entries::matching::SGM_PATH_FORWARD, k.n).record(vec![costs.clone(), disp.clone()], costs.shape().to_vec())?;
        k.sibling(entries::matching::SGM_PATH_BACKWARD, k.n)
            .record(vec![costs.clone(), disp.clone(), path, g.clone()], costs.shape().to_vec())
    })?;
    Ok(vec![gc, None, sum.requires_grad().then(|| g.clone())])
}

/// `sum` plus the path costs along `direction` in one pass.
fn accumulate(costs: &Tensor, disparity: &Tensor, sum: Tensor, direction: u32, p1: f32, p2: f32) -> Result<Tensor> {
    let launch = Launch { entry: entries::matching::SGM_PATH_ACCUMULATE, ..path_launch(costs, disparity, direction, p1, p2)? };
    launch.with_backward(sgm_accumulate_backward).record(vec![costs.clone(), disparity.clone(), sum], costs.shape().to_vec())
}

/// The sum of the path costs of directions 0 .. n: the first pass writes its path, each later one
/// adds its own to the sum (no separate additions).
fn sum_paths(costs: &Tensor, disparity: &Tensor, n: u32, p1: f32, p2: f32) -> Result<Tensor> {
    let mut sum = costs.sgm_path(disparity, 0, p1, p2)?;
    for direction in 1..n {
        sum = accumulate(costs, disparity, sum, direction, p1, p2)?;
    }
    Ok(sum)
}

impl Tensor {
    /// Census matching costs of the left grey view (self, (B, 1, H, W)) against the right one
    /// (the same shape) over the band of whole disparities round(max(D, 0)) + k - radius,
    /// k = 0 .. 2 radius, around `disparity` (B, 1, H, W): the Hamming distance between the census
    /// bit strings of the left pixel (y, x) and the right pixel (y, x - d) over the bit count, 1
    /// where x - d leaves the view. A pixel's census has one bit per other pixel of its
    /// (2 census_radius + 1)^2 window (borders replicated), set where that pixel is darker than the
    /// centre: it depends on the order of intensities only, so it survives the gain, offset and
    /// gamma differences of real cameras. Output (B, 2 radius + 1, H, W); no gradient (piecewise
    /// constant).
    pub fn census_costs(&self, right: &Tensor, disparity: &Tensor, radius: usize, census_radius: usize) -> Result<Tensor> {
        let op = "census_costs";
        let [b, one, h, w] = dims4(op, "left", self)?;
        if one != 1 || right.shape() != self.shape() || disparity.shape() != self.shape() {
            return shape_err(
                op,
                format!(
                    "left, right and disparity must all be (B, 1, H, W); got {:?}, {:?} and {:?}",
                    self.shape(),
                    right.shape(),
                    disparity.shape()
                ),
            );
        }
        if 2 * radius + 1 > MAX_BAND {
            return arg_err(op, format!("radius must be at most {}, got {radius}", (MAX_BAND - 1) / 2));
        }
        if census_radius == 0 || census_radius > MAX_CENSUS_RADIUS {
            return arg_err(op, format!("census_radius must be 1 ..= {MAX_CENSUS_RADIUS}, got {census_radius}"));
        }
        let p = Params { b: b as u32, h: h as u32, w: w as u32, r: radius as u32, s: census_radius as u32, ..Default::default() };
        // Each view's census once (24 bits to a word), then the band's comparisons.
        let words = |view: &Tensor| {
            Launch::new(op, entries::matching::CENSUS_WORDS, p, b * h * w.div_ceil(CENSUS_RUN))
                .with_backward(census_costs_backward)
                .record(vec![view.clone()], vec![b, 2, h, w])
        };
        Launch::new(op, entries::matching::CENSUS_COSTS_FORWARD, p, b * h * w)
            .with_backward(census_costs_backward)
            .record(vec![words(self)?, words(right)?, disparity.clone()], vec![b, 2 * radius + 1, h, w])
    }

    /// Whole-range matching costs (self, (B, K, H, W): candidate k is the disparity k) plus a
    /// truncated L1 prior towards `disparity` (B, 1, H, W):
    /// C + weight * w * min(|k - D| / truncation, 1), with w = 1 or, given `weights` (B, 1, H, W),
    /// each pixel's own. A soft preference for another estimate's disparity that strong matching
    /// evidence (a cost lower by more than weight * w) overrides. The gradient reaches every input.
    pub fn disparity_prior(&self, disparity: &Tensor, weight: f32, truncation: f32, weights: Option<&Tensor>) -> Result<Tensor> {
        let op = "disparity_prior";
        let [b, k, h, w] = dims4(op, "costs", self)?;
        for (name, t) in std::iter::once(("disparity", disparity)).chain(weights.map(|w| ("weights", w))) {
            if t.shape() != [b, 1, h, w] {
                return shape_err(op, format!("{name} must be (B, 1, H, W) = {:?}, got {:?}", [b, 1, h, w], t.shape()));
            }
        }
        if !(weight.is_finite() && truncation.is_finite() && truncation > 0.0) {
            return arg_err(op, format!("weight must be finite and truncation finite and > 0, got {weight} and {truncation}"));
        }
        let p = Params { b: b as u32, d: k as u32, h: h as u32, w: w as u32, f0: weight, f1: truncation, ..Default::default() };
        let entry = match weights {
            None => entries::matching::DISPARITY_PRIOR_FORWARD,
            Some(_) => entries::matching::DISPARITY_PRIOR_WEIGHTED_FORWARD,
        };
        let mut inputs = vec![self.clone(), disparity.clone()];
        inputs.extend(weights.cloned());
        Launch::new(op, entry, p, b * h * w).with_backward(disparity_prior_backward).record(inputs, self.shape().to_vec())
    }

    /// SGM's path costs of band costs (self, (B, K, H, W), K odd <= 33, the bands of `disparity`
    /// as in `census_costs`) along one scanline direction (`direction`: 0 left to right, 1 right to
    /// left, 2 top to bottom, 3 bottom to top): L = C at a line's first pixel, then
    /// L(x, k) = C(x, k) + min(L'(d), L'(d - 1) + p1, L'(d + 1) + p1, m + p2) - m, with L' the
    /// previous pixel's path costs at candidate k's whole disparity d (absent outside its band) and
    /// m their minimum. The gradient reaches the costs.
    pub fn sgm_path(&self, disparity: &Tensor, direction: u32, p1: f32, p2: f32) -> Result<Tensor> {
        path_launch(self, disparity, direction, p1, p2)?
            .with_backward(sgm_path_backward)
            .record(vec![self.clone(), disparity.clone()], self.shape().to_vec())
    }

    /// The disparity of SGM's aggregation of band costs (self, (B, K, H, W), K >= 3) around
    /// `disparity`: round(max(D, 0)) + subpixel_argmin(sgm_aggregate(costs)), (B, 1, H, W). With no
    /// gradient to track, the last direction's pass takes the vertex itself (the summed costs are
    /// never written); else the ops compose, and the gradient reaches the costs.
    pub fn sgm_disparity(&self, disparity: &Tensor, p1: f32, p2: f32) -> Result<Tensor> {
        let [_, k, _, _] = band_dims("sgm_disparity", self, disparity)?;
        if k < 3 {
            return shape_err("sgm_disparity", format!("costs need at least 3 candidates for a vertex, got {:?}", self.shape()));
        }
        if self.device().grad_enabled() && self.requires_grad() {
            return disparity.clamp(Some(0.0), None)?.round()?.add(&self.sgm_aggregate(disparity, p1, p2)?.subpixel_argmin()?);
        }
        // The vertical paths step from row to row, so a line's every step touches K new cache
        // lines of each tensor (on lavapipe three times the horizontal paths' time). On the
        // transposed costs they run along rows: the same recurrence along the same lines in the
        // same order, so the same sums and the same disparity, for four transposes.
        let t = |x: &Tensor| x.transpose(2, 3);
        let sum = t(&sum_paths(self, disparity, 2, p1, p2)?)?;
        let (costs, disp) = (t(self)?, t(disparity)?);
        // Top to bottom (2) is left to right (0) there, bottom to top (3) right to left (1).
        let sum = accumulate(&costs, &disp, sum, 0, p1, p2)?;
        let launch = Launch { entry: entries::matching::SGM_PATH_VERTEX, ..path_launch(&costs, &disp, 1, p1, p2)? };
        let shape = disp.shape().to_vec();
        t(&launch.record(vec![costs, disp, sum], shape)?)
    }

    /// Semi-global aggregation of band costs (self, (B, K, H, W)) over the four scanline
    /// directions: the sum of their `sgm_path`s, each direction adding its path costs to the sum
    /// of the ones before in its own pass (no separate additions).
    pub fn sgm_aggregate(&self, disparity: &Tensor, p1: f32, p2: f32) -> Result<Tensor> {
        sum_paths(self, disparity, 4, p1, p2)
    }
}
