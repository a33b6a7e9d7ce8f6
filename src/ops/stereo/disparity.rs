//! Disparity heads (shaders/disparity.wgsl): soft-argmin over a disparity axis, the convex
//! 3x3 context upsampling of FoundationStereo / LightStereo, the left-right consistency fill
//! of SGM's post-processing, the sub-pixel vertex of a few matching costs, a median filter and
//! the joint weighted median.
use super::{if_grad, Launch, Params};
use crate::error::{arg_err, shape_err, Result};
use crate::gpu::entries;
use crate::ops::dims4;
use crate::tensor::Tensor;

fn soft_argmin_backward(k: &Launch, ins: &[Tensor], out: &Tensor, g: &Tensor) -> Result<Vec<Option<Tensor>>> {
    let gi = if_grad(&ins[0], || {
        k.sibling(entries::disparity::SOFT_ARGMIN_BACKWARD, out.numel())
            .record(vec![ins[0].clone(), g.clone(), out.clone()], ins[0].shape().to_vec())
    })?;
    Ok(vec![gi])
}

fn context_upsample_backward(k: &Launch, ins: &[Tensor], _: &Tensor, g: &Tensor) -> Result<Vec<Option<Tensor>>> {
    let (d, wt) = (&ins[0], &ins[1]);
    let all = vec![d.clone(), wt.clone(), g.clone()];
    let gd = if_grad(d, || {
        k.sibling(entries::disparity::CONTEXT_UPSAMPLE_BACKWARD_DISPARITY, d.numel()).record(all.clone(), d.shape().to_vec())
    })?;
    let gw = if_grad(wt, || {
        k.sibling(entries::disparity::CONTEXT_UPSAMPLE_BACKWARD_WEIGHTS, wt.numel()).record(all.clone(), wt.shape().to_vec())
    })?;
    Ok(vec![gd, gw])
}

fn lr_fill_backward(k: &Launch, ins: &[Tensor], _: &Tensor, g: &Tensor) -> Result<Vec<Option<Tensor>>> {
    let gd = if_grad(&ins[0], || {
        let rows = ins[0].shape()[0] * ins[0].shape()[2];
        k.sibling(entries::disparity::LR_FILL_BACKWARD, rows)
            .record(vec![ins[0].clone(), ins[1].clone(), g.clone()], ins[0].shape().to_vec())
    })?;
    // The check is piecewise constant in the right disparity.
    Ok(vec![gd, None])
}

fn subpixel_argmin_backward(k: &Launch, ins: &[Tensor], out: &Tensor, g: &Tensor) -> Result<Vec<Option<Tensor>>> {
    let gc = if_grad(&ins[0], || {
        k.sibling(entries::disparity::SUBPIXEL_ARGMIN_BACKWARD, out.numel())
            .record(vec![ins[0].clone(), g.clone()], ins[0].shape().to_vec())
    })?;
    Ok(vec![gc])
}

fn median_blur_backward(k: &Launch, ins: &[Tensor], out: &Tensor, g: &Tensor) -> Result<Vec<Option<Tensor>>> {
    let gi = if_grad(&ins[0], || {
        k.sibling(entries::disparity::MEDIAN_BLUR_BACKWARD, out.numel())
            .record(vec![ins[0].clone(), out.clone(), g.clone()], ins[0].shape().to_vec())
    })?;
    Ok(vec![gi])
}

fn weighted_median_backward(k: &Launch, ins: &[Tensor], out: &Tensor, g: &Tensor) -> Result<Vec<Option<Tensor>>> {
    // median_blur's backward over the square window (p.s = p.r): the pixel the output came from.
    Ok(vec![median_blur_backward(k, &ins[..1], out, g)?.remove(0), None])
}

/// The most values of a `median_blur` window (the kernel's private array).
pub const MEDIAN_MAX_WINDOW: usize = 225;

/// The largest radius of a `weighted_median_filter` window (the kernel's private arrays hold
/// (2 r + 1)^2 = 441 values and weights).
pub const WEIGHTED_MEDIAN_MAX_RADIUS: usize = 10;

impl Tensor {
    /// Soft-argmin over dim 1 of logits (B, D, H, W): softmax over D, then sum_d d p_d -> (B, 1, H, W).
    pub fn soft_argmin(&self) -> Result<Tensor> {
        self.soft_argmin_window(0)
    }

    /// Soft-argmin over the window of `radius` candidates either side of the first maximum over
    /// dim 1 (clipped to the axis): softmax over the window, then sum_d d p_d -> (B, 1, H, W). A
    /// multi-modal distribution's full expectation is pulled towards the middle of the range; the
    /// window's is not. Radius 0 is the full soft_argmin; the gradient is zero outside the window.
    pub fn soft_argmin_window(&self, radius: usize) -> Result<Tensor> {
        let [b, d, h, w] = dims4("soft_argmin", "input", self)?;
        if d == 0 {
            return shape_err("soft_argmin", "the disparity axis (dim 1) is empty");
        }
        // A window as wide as the axis is the whole axis.
        let r = if radius >= d { 0 } else { radius };
        let p = Params { b: b as u32, d: d as u32, h: h as u32, w: w as u32, r: r as u32, ..Default::default() };
        // One invocation per pixel, forward and backward (the backward writes all D gradients).
        Launch::new("soft_argmin", entries::disparity::SOFT_ARGMIN_FORWARD, p, b * h * w)
            .with_backward(soft_argmin_backward)
            .record(vec![self.clone()], vec![b, 1, h, w])
    }

    /// Context upsampling of a low-resolution disparity (self, (B, 1, h, w)) with mask logits
    /// (B, 9, H, W), H = s h and W = s w: s * sum_k softmax(mask)_k n_k, with n_k the zero-padded 3x3
    /// neighbourhood (F.unfold's order) of the pixel's low-resolution cell. Output (B, 1, H, W).
    pub fn context_upsample(&self, mask: &Tensor) -> Result<Tensor> {
        let op = "context_upsample";
        let [b, one, h2, w2] = dims4(op, "disparity", self)?;
        let [bm, nine, h, w] = dims4(op, "mask", mask)?;
        if one != 1 || nine != 9 || bm != b {
            return shape_err(
                op,
                format!("disparity must be (B, 1, h, w) and mask (B, 9, H, W); got {:?} and {:?}", self.shape(), mask.shape()),
            );
        }
        if h2 == 0 || w2 == 0 || h % h2 != 0 || w % w2 != 0 || h / h2 != w / w2 || h < h2 {
            return shape_err(op, format!("mask size {h}x{w} must be the disparity size {h2}x{w2} times one integer factor"));
        }
        let p = Params { b: b as u32, h: h as u32, w: w as u32, h2: h2 as u32, w2: w2 as u32, s: (h / h2) as u32, ..Default::default() };
        if !(self.device().grad_enabled() && (self.requires_grad() || mask.requires_grad())) {
            // Nothing to differentiate: the softmax inside the kernel, one pass over the mask.
            let k = Launch::new(op, entries::disparity::CONTEXT_UPSAMPLE_LOGITS_FORWARD, p, b * h * w);
            return k.record(vec![self.clone(), mask.clone()], vec![b, 1, h, w]);
        }
        // The weights are the softmax op's (its own backward); the kernel is the convex combination.
        let weights = mask.softmax(1)?;
        Launch::new(op, entries::disparity::CONTEXT_UPSAMPLE_FORWARD, p, b * h * w)
            .with_backward(context_upsample_backward)
            .record(vec![self.clone(), weights], vec![b, 1, h, w])
    }

    /// The left-right consistency check and fill of SGM's post-processing (OpenCV's
    /// `disp12MaxDiff`) on a left disparity (self, (B, 1, H, W)) and the right view's
    /// (`right_disparity`, the same shape; right pixel x is seen at x + d in the left view): a
    /// pixel u is inconsistent where u - d(u) leaves its row or differs from the right disparity
    /// there (linearly interpolated) by more than `max_diff` pixels. Each run of inconsistent pixels
    /// in a row takes the smaller disparity of the consistent pixels bounding it (the background
    /// behind an occlusion or a fattened edge). The gradient reaches the left disparity only.
    pub fn lr_consistency_fill(&self, right_disparity: &Tensor, max_diff: f32) -> Result<Tensor> {
        let op = "lr_consistency_fill";
        let [b, one, h, w] = dims4(op, "disparity", self)?;
        if one != 1 || right_disparity.shape() != self.shape() {
            return shape_err(
                op,
                format!(
                    "disparity and right_disparity must both be (B, 1, H, W); got {:?} and {:?}",
                    self.shape(),
                    right_disparity.shape()
                ),
            );
        }
        if !(max_diff.is_finite() && max_diff >= 0.0) {
            return Err(crate::error::Error::Argument { op: op.into(), msg: format!("max_diff must be finite and >= 0, got {max_diff}") });
        }
        let p = Params { b: b as u32, h: h as u32, w: w as u32, f0: max_diff, ..Default::default() };
        Launch::new(op, entries::disparity::LR_FILL_FORWARD, p, b * h)
            .with_backward(lr_fill_backward)
            .record(vec![self.clone(), right_disparity.clone()], vec![b, 1, h, w])
    }

    /// The sub-pixel offset of the minimum of matching costs (self, (B, K, H, W), K odd >= 3, at
    /// the offsets -(K - 1) / 2 ..= (K - 1) / 2): the first minimum over K, clamped to the inner
    /// K - 2 candidates, plus the vertex of the equiangular fit through it and its neighbours
    /// (the sub-pixel step for absolute-difference costs; a parabola is biased towards whole
    /// steps there): (c- - c+) / (2 max(c- - c0, c+ - c0)), clipped to +-1/2, 0 where that max is
    /// not positive. Output (B, 1, H, W); the gradient reaches the three costs of an unclipped vertex.
    pub fn subpixel_argmin(&self) -> Result<Tensor> {
        let op = "subpixel_argmin";
        let [b, k, h, w] = dims4(op, "costs", self)?;
        if k < 3 || k.is_multiple_of(2) {
            return shape_err(op, format!("costs must be (B, K, H, W) with K odd and at least 3, got {:?}", self.shape()));
        }
        let p = Params { b: b as u32, d: k as u32, h: h as u32, w: w as u32, ..Default::default() };
        Launch::new(op, entries::disparity::SUBPIXEL_ARGMIN_FORWARD, p, b * h * w)
            .with_backward(subpixel_argmin_backward)
            .record(vec![self.clone()], vec![b, 1, h, w])
    }

    /// A median filter on every (H, W) plane of self ((N, C, H, W)): the median of the
    /// kernel_size = (kh, kw) window around each pixel, borders replicated; kh and kw odd, at most
    /// 225 values (OpenCV's `medianBlur(src, k)` is (k, k); (1, k) then (k, 1) is the separable
    /// median). The gradient goes to the pixel each median came from (the first window position
    /// holding it).
    pub fn median_blur(&self, kernel_size: [usize; 2]) -> Result<Tensor> {
        let op = "median_blur";
        let [n, c, h, w] = dims4(op, "input", self)?;
        let [kh, kw] = kernel_size;
        if kh.is_multiple_of(2) || kw.is_multiple_of(2) || kh * kw > MEDIAN_MAX_WINDOW {
            return Err(crate::error::Error::Argument {
                op: op.into(),
                msg: format!("kernel_size must be odd with at most {MEDIAN_MAX_WINDOW} values, got {kernel_size:?}"),
            });
        }
        let p = Params { b: (n * c) as u32, h: h as u32, w: w as u32, r: (kh / 2) as u32, s: (kw / 2) as u32, ..Default::default() };
        // The separable median's 11-value windows take the kernel over constant indices.
        let entry = if kh * kw == 11 { entries::disparity::MEDIAN_BLUR_FORWARD11 } else { entries::disparity::MEDIAN_BLUR_FORWARD };
        Launch::new(op, entry, p, n * c * h * w).with_backward(median_blur_backward).record(vec![self.clone()], vec![n, c, h, w])
    }

    /// The joint weighted median filter (OpenCV's `ximgproc::weightedMedianFilter(joint, src, r,
    /// sigma)` with WMF_EXP weights, exactly where OpenCV quantizes) of every (H, W) plane of self
    /// ((N, C, H, W)) guided by `joint` ((N, G, H, W), G <= 4): in the (2 r + 1) x (2 r + 1) window
    /// around a pixel (borders replicated), a position weighs exp(-|J_q - J_p|^2 / (2 sigma^2))
    /// by its joint vector's distance from the pixel's, and the output is the smallest window
    /// value at which the weight of the values up to it reaches half the window's. Edges of the
    /// joint image stay edges of the output (a disparity's fattened foreground gives way to the
    /// background it is coloured like). The window's taps are `dilation` pixels apart (1:
    /// OpenCV's; 2 reaches as far as 2 r with a quarter of the taps). With `max_diff` > 0 a pixel
    /// whose median m is within it of its own value x (x - max_diff < m <= x + max_diff) keeps x:
    /// an outlier filter that leaves a slanted surface's sub-pixel values alone, and a faster one
    /// (the selection runs only where it replaces). r <= 10; the gradient goes to the pixel each
    /// output came from (as `median_blur`'s), none to the joint image.
    pub fn weighted_median_filter(&self, joint: &Tensor, r: usize, sigma: f32, dilation: usize, max_diff: f32) -> Result<Tensor> {
        let op = "weighted_median_filter";
        let [n, c, h, w] = dims4(op, "input", self)?;
        let [nj, g, hj, wj] = dims4(op, "joint", joint)?;
        if (nj, hj, wj) != (n, h, w) || !(1..=4).contains(&g) {
            return shape_err(
                op,
                format!(
                    "joint must be (N, G, H, W) with the input's N, H, W and 1 <= G <= 4; got {:?} for input {:?}",
                    joint.shape(),
                    self.shape()
                ),
            );
        }
        if r > WEIGHTED_MEDIAN_MAX_RADIUS {
            return arg_err(op, format!("r must be at most {WEIGHTED_MEDIAN_MAX_RADIUS}, got {r}"));
        }
        if !(sigma.is_finite() && sigma > 0.0) {
            return arg_err(op, format!("sigma must be finite and > 0, got {sigma}"));
        }
        if !(max_diff.is_finite() && max_diff >= 0.0) {
            return arg_err(op, format!("max_diff must be finite and >= 0, got {max_diff}"));
        }
        if dilation == 0 {
            return arg_err(op, "dilation must be >= 1, got 0");
        }
        let p = Params {
            b: (n * c) as u32,
            c: c as u32,
            g: g as u32,
            h: h as u32,
            w: w as u32,
            r: r as u32,
            s: r as u32,
            k: dilation as u32,
            f0: 1.0 / (2.0 * sigma * sigma),
            f1: max_diff,
            ..Default::default()
        };
        Launch::new(op, entries::disparity::WEIGHTED_MEDIAN_FILTER_FORWARD, p, n * c * h * w)
            .with_backward(weighted_median_backward)
            .record(vec![self.clone(), joint.clone()], vec![n, c, h, w])
    }
}
