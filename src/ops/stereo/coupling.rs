//! The couplings from the stereo branch to the normal branch (shaders/coupling.wgsl), all
//! differentiable w.r.t. the disparity: D2N (disparity to normals), the calibrated normals of
//! planes fitted to the disparity, and the right-to-left warp; and the fusion of normals with
//! those plane fits.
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

fn plane_fit_backward(k: &Launch, ins: &[Tensor], _: &Tensor, g: &Tensor) -> Result<Vec<Option<Tensor>>> {
    let (moments, camera) = (&ins[0], &ins[1]);
    let gm = if_grad(moments, || {
        k.sibling(entries::coupling::PLANE_FIT_BACKWARD, k.n)
            .record(vec![moments.clone(), camera.clone(), g.clone()], moments.shape().to_vec())
    })?;
    Ok(vec![gm, None])
}

fn plane_vote_backward(k: &Launch, ins: &[Tensor], _: &Tensor, g: &Tensor) -> Result<Vec<Option<Tensor>>> {
    let planes = &ins[0];
    Ok(vec![if_grad(planes, || {
        // Each pixel's vote gradient once, then each plane gathers it from the nine pixels it votes for.
        let terms = k
            .sibling(entries::coupling::PLANE_VOTE_BACKWARD_PIXEL, k.n)
            .record(vec![planes.clone(), g.clone()], planes.shape().to_vec())?;
        k.sibling(entries::coupling::PLANE_VOTE_BACKWARD, k.n).record(vec![planes.clone(), terms], planes.shape().to_vec())
    })?])
}

/// The pinhole camera of a rectified pair as `plane_normals` takes it: focal lengths and
/// principal point in pixels, Middlebury's doffs (the principal points' x difference, pixels).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    pub fx: f32,
    pub fy: f32,
    pub cx: f32,
    pub cy: f32,
    pub doffs: f32,
}

fn fuse_plane_fits_backward(k: &Launch, ins: &[Tensor], _: &Tensor, g: &Tensor) -> Result<Vec<Option<Tensor>>> {
    let all = vec![ins[0].clone(), ins[1].clone(), g.clone()];
    // One entry; p.flag picks the input (0 the normals, 1 the plane fits).
    let grad = |t: &Tensor, flag| {
        if_grad(t, || {
            let mut s = k.sibling(entries::coupling::FUSE_PLANE_FITS_BACKWARD, k.n);
            s.p.flag = flag;
            s.record(all.clone(), t.shape().to_vec())
        })
    };
    Ok(vec![grad(&ins[0], 0)?, grad(&ins[1], 1)?])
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

/// What `Tensor::plane_fits` gives: the voted normals (B, 3, H, W) and each pixel's smallest fit
/// residual (B, 1, H, W, pixels of disparity; no gradient).
pub struct PlaneFits {
    pub normals: Tensor,
    pub residual: Tensor,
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

    /// Calibrated normals of a disparity (self, (B, 1, H, W), pixels): in a `window` x `window`
    /// box around each pixel a plane d = c + a du + b dv is fitted by least squares (replicated
    /// borders); a plane in disparity is a plane in space (d + doffs = fx B / Z), whose normal
    /// is -(a fx, b fy, d + doffs + a (cx - u) + b (cy - v)) normalized. Nine windows vote at each
    /// pixel, its own and those of the eight centred half a window away that lie inside the image,
    /// weighted by exp(-rms / temperature) of their fit residual in pixels: at a depth edge the
    /// windows on one side of it are planar and decide. Unlike `d2n` the normals are the
    /// surface's in the OpenCV camera frame (what the eval's pseudo ground truth measures).
    /// Output (B, 3, H, W), unit, facing the camera; the gradient reaches the disparity.
    pub fn plane_normals(&self, camera: Camera, window: usize, temperature: f32) -> Result<Tensor> {
        Ok(self.plane_fits(camera, window, temperature)?.normals)
    }

    /// `plane_normals` and, beside them, each pixel's fit residual: the smallest RMS residual (in
    /// pixels of disparity) among the windows that vote there, (B, 1, H, W), without a gradient.
    /// Small where the disparity around the pixel is a plane, so its plane fit can be trusted.
    pub fn plane_fits(&self, camera: Camera, window: usize, temperature: f32) -> Result<PlaneFits> {
        let op = "plane_normals";
        let [b, one, h, w] = dims4(op, "disparity", self)?;
        if one != 1 {
            return shape_err(op, format!("disparity must be (B, 1, H, W), got {:?}", self.shape()));
        }
        if window < 3 || window.is_multiple_of(2) {
            return arg_err(op, format!("window must be odd and at least 3, got {window}"));
        }
        if !(temperature > 0.0 && temperature.is_finite()) {
            return arg_err(op, format!("temperature must be finite and > 0, got {temperature}"));
        }
        let Camera { fx, fy, cx, cy, doffs } = camera;
        if ![fx, fy, cx, cy, doffs].iter().all(|v| v.is_finite()) || fx <= 0.0 || fy <= 0.0 {
            return arg_err(op, format!("the camera must be finite with fx, fy > 0, got {camera:?}"));
        }
        // The window's moments by two separable depthwise convolutions with replicated borders:
        // along u of [D, D, D, D^2] the box mean, the ramp du / sum du^2, the box and the box;
        // along v (on the transposed map: the depthwise kernels run a row fastest, several times
        // a column pass) the box, the box, the ramp and the box: [c, a, b, mean D^2].
        let r = window / 2;
        let ramp: Vec<f32> = (0..window).map(|i| i as f32 - r as f32).collect();
        let s2: f32 = ramp.iter().map(|x| x * x).sum();
        let boxw = vec![1.0 / window as f32; window];
        let ramp: Vec<f32> = ramp.iter().map(|x| x / s2).collect();
        let dev = self.device();
        let taps = |rows: &[&[f32]]| Tensor::from_slice(dev, &rows.concat(), &[4, 1, 1, window]);
        let (wu, wv) = (taps(&[&boxw, &ramp, &boxw, &boxw])?, taps(&[&boxw, &boxw, &ramp, &boxw])?);
        let pr = r as i64;
        // The fit is the same for D - mu (mu added back through the camera): centring keeps
        // f32's cancellation in mean D^2 - c^2 small. Padding commutes with squaring: one channel.
        let mu = self.detach().mean()?.reshape(&[1])?;
        let d = self.sub(&mu)?.pad(&[pr, pr, pr, pr], PadMode::Replicate, 0.0)?;
        let x = Tensor::cat(&[d.clone(), d.clone(), d.clone(), d.mul(&d)?], 1)?;
        let valid = crate::ops::conv::Padding::Valid;
        let transpose = |t: Tensor| t.permute(&[0, 1, 3, 2]);
        let moments =
            transpose(transpose(x.conv2d(&wu, None, [1, 1], valid.clone(), [1, 1], 4)?)?.conv2d(&wv, None, [1, 1], valid, [1, 1], 4)?)?;
        let cam = Tensor::cat(&[Tensor::from_slice(dev, &[fx, fy, cx, cy, doffs], &[5])?, mu], 0)?;
        let p =
            Params { b: b as u32, h: h as u32, w: w as u32, r: r as u32, f0: temperature, f1: s2 / window as f32, ..Default::default() };
        // Each window's plane once (its normal is the same wherever it is evaluated), then the
        // vote over nine of them at each pixel.
        let planes = Launch::new(op, entries::coupling::PLANE_FIT_FORWARD, p, b * h * w)
            .with_backward(plane_fit_backward)
            .record(vec![moments, cam], vec![b, 4, h, w])?;
        let vote = Launch::new(op, entries::coupling::PLANE_VOTE_FORWARD, p, b * h * w);
        let residual = vote.sibling(entries::coupling::PLANE_VOTE_RESIDUAL, b * h * w).record(vec![planes.detach()], vec![b, 1, h, w])?;
        let normals = vote.with_backward(plane_vote_backward).record(vec![planes], vec![b, 3, h, w])?;
        Ok(PlaneFits { normals, residual })
    }

    /// Normals (self, (B, 3, H, W)) fused with plane fits (B, 3, H, W) where the two agree, per
    /// pixel: `F.normalize(w * plane + (1 - w) * self, dim=1, eps=eps)` with
    /// w = exp((self . plane - 1) / scale) (about exp(-(angle / t)^2) for unit vectors, scale =
    /// t^2 / 2 in radians). One kernel (the composed ops took ~8x as long at 512x768); gradients
    /// to both inputs.
    pub fn fuse_plane_fits(&self, plane: &Tensor, scale: f32, eps: f32) -> Result<Tensor> {
        let op = "fuse_plane_fits";
        let [b, c, h, w] = dims4(op, "normals", self)?;
        if c != 3 {
            return shape_err(op, format!("normals must be (B, 3, H, W), got {:?}", self.shape()));
        }
        if plane.shape() != self.shape() {
            return shape_err(op, format!("plane must be the normals' shape {:?}, got {:?}", self.shape(), plane.shape()));
        }
        if !(scale > 0.0 && scale.is_finite() && eps > 0.0 && eps.is_finite()) {
            return arg_err(op, format!("scale and eps must be finite and > 0, got {scale} and {eps}"));
        }
        let p = Params { b: b as u32, h: h as u32, w: w as u32, f0: scale, f1: eps, ..Default::default() };
        Launch::new(op, entries::coupling::FUSE_PLANE_FITS_FORWARD, p, b * h * w)
            .with_backward(fuse_plane_fits_backward)
            .record(vec![self.clone(), plane.clone()], self.shape().to_vec())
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
