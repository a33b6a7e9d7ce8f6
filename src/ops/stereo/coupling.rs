//! The couplings from the stereo branch to the normal branch (shaders/coupling.wgsl), both
//! differentiable w.r.t. the disparity: D2N (disparity to normals) and the right-to-left warp.
use super::{if_grad, Launch, Params};
use crate::error::{arg_err, shape_err, Result};
use crate::gpu::entries;
use crate::ops::dims4;
use crate::ops::PadMode;
use crate::tensor::Tensor;

fn d2n_backward(k: &Launch, ins: &[Tensor], _: &Tensor, g: &Tensor) -> Result<Vec<Option<Tensor>>> {
    Ok(vec![if_grad(&ins[0], || {
        k.sibling(entries::coupling::D2N_BACKWARD, ins[0].numel()).record(vec![ins[0].clone(), g.clone()], ins[0].shape().to_vec())
    })?])
}

fn warp_backward(k: &Launch, ins: &[Tensor], _: &Tensor, g: &Tensor) -> Result<Vec<Option<Tensor>>> {
    let (img, disp) = (&ins[0], &ins[1]);
    let all = vec![img.clone(), disp.clone(), g.clone()];
    let [b, c, h, _] = dims4("warp_right_to_left", "image", img)?;
    let gi = if_grad(img, || k.sibling(entries::coupling::WARP_BACKWARD_IMAGE, b * c * h).record(all.clone(), img.shape().to_vec()))?;
    let gd =
        if_grad(disp, || k.sibling(entries::coupling::WARP_BACKWARD_DISPARITY, disp.numel()).record(all.clone(), disp.shape().to_vec()))?;
    Ok(vec![gi, gd])
}

impl Tensor {
    /// Disparity to normals (paper eq. 4-6): D_bar = clip(D / max_disp, eps, 1), Z = -log D_bar,
    /// Z smoothed by a kernel_size x kernel_size box with replicated borders, P = Z (x, y, 1) on
    /// x = 2u / (W - 1) - 1, y = 2v / (H - 1) - 1, central differences (one-sided at the borders),
    /// n = normalize(t_x x t_y) turned to face the camera (n_z < 0, OpenCV frame).
    /// Input (B, 1, H, W) disparity; output (B, 3, H, W).
    pub fn d2n(&self, max_disp: f32, eps: f32, kernel_size: usize) -> Result<Tensor> {
        let op = "d2n";
        let [b, one, h, w] = dims4(op, "disparity", self)?;
        if one != 1 {
            return shape_err(op, format!("disparity must be (B, 1, H, W), got {:?}", self.shape()));
        }
        if !(max_disp > 0.0 && max_disp.is_finite() && eps > 0.0 && eps < 1.0) {
            return arg_err(op, format!("need max_disp > 0 and 0 < eps < 1, got max_disp={max_disp}, eps={eps}"));
        }
        if kernel_size.is_multiple_of(2) {
            return arg_err(op, format!("kernel_size must be odd (a centred box), got {kernel_size}"));
        }
        let mut z = self.mul_scalar(1.0 / max_disp)?.clamp(Some(eps), Some(1.0))?.log()?.neg()?;
        if kernel_size > 1 {
            let r = (kernel_size / 2) as i64;
            z = z.pad(&[r, r, r, r], PadMode::Replicate, 0.0)?.avg_pool2d([kernel_size; 2], Some([1, 1]), [0, 0], false, true, None)?;
        }
        let p = Params { b: b as u32, h: h as u32, w: w as u32, ..Default::default() };
        Launch::new(op, entries::coupling::D2N_FORWARD, p, b * h * w).with_backward(d2n_backward).record(vec![z], vec![b, 3, h, w])
    }

    /// Warps the right image (self, (B, C, H, W)) into the left view with the left disparity
    /// (B, 1, H, W): output(u, v) = I_r(u - D(u, v), v), linear along the row, zero outside; and
    /// the mask (B, 1, H, W), 1 where 0 <= u - D <= W - 1. Gradients to the image and the disparity
    /// (the mask has none).
    pub fn warp_right_to_left(&self, disparity: &Tensor) -> Result<(Tensor, Tensor)> {
        let op = "warp_right_to_left";
        let [b, c, h, w] = dims4(op, "image", self)?;
        if disparity.shape() != [b, 1, h, w] {
            return shape_err(
                op,
                format!("disparity must be (B, 1, H, W) = {:?} for image {:?}, got {:?}", [b, 1, h, w], self.shape(), disparity.shape()),
            );
        }
        let p = Params { b: b as u32, c: c as u32, h: h as u32, w: w as u32, ..Default::default() };
        let k = Launch::new(op, entries::coupling::WARP_FORWARD, p, b * c * h * w);
        let mask = k.sibling(entries::coupling::WARP_MASK, b * h * w).record(vec![self.detach(), disparity.detach()], vec![b, 1, h, w])?;
        let out = k.with_backward(warp_backward).record(vec![self.clone(), disparity.clone()], vec![b, c, h, w])?;
        Ok((out, mask))
    }
}
