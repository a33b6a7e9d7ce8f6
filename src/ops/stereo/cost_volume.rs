//! Cost volumes (shaders/cost_volume.wgsl): group-wise correlation and concatenation volumes over
//! disparities 0 .. max_disp - 1, and RAFT-Stereo's linear lookup in a row correlation volume.
use super::{if_grad, Launch, Params};
use crate::error::{arg_err, shape_err, Result};
use crate::gpu::entries;
use crate::ops::dims4;
use crate::tensor::Tensor;

fn pair_dims(op: &str, left: &Tensor, right: &Tensor) -> Result<[usize; 4]> {
    let l = dims4(op, "left", left)?;
    let r = dims4(op, "right", right)?;
    if l != r {
        return shape_err(op, format!("left {:?} and right {:?} must have the same shape", left.shape(), right.shape()));
    }
    Ok(l)
}

fn group_corr_backward(k: &Launch, ins: &[Tensor], _: &Tensor, g: &Tensor) -> Result<Vec<Option<Tensor>>> {
    let n = ins[0].numel();
    let all = vec![ins[0].clone(), ins[1].clone(), g.clone()];
    let gl =
        if_grad(&ins[0], || k.sibling(entries::cost_volume::GROUP_CORR_BACKWARD_LEFT, n).record(all.clone(), ins[0].shape().to_vec()))?;
    let gr =
        if_grad(&ins[1], || k.sibling(entries::cost_volume::GROUP_CORR_BACKWARD_RIGHT, n).record(all.clone(), ins[1].shape().to_vec()))?;
    Ok(vec![gl, gr])
}

/// group_corr takes the matmul route when W <= BAND_RATIO x max_disp.
const BAND_RATIO: usize = 4;

fn band_backward(k: &Launch, ins: &[Tensor], _: &Tensor, g: &Tensor) -> Result<Vec<Option<Tensor>>> {
    let p = &k.p;
    let groups = [p.w.div_ceil(64), p.w, p.b * p.g * p.h];
    Ok(vec![if_grad(&ins[0], || {
        k.sibling(entries::cost_volume::BAND_BACKWARD, ins[0].numel()).with_grid(groups).record(vec![g.clone()], ins[0].shape().to_vec())
    })?])
}

fn concat_volume_backward(k: &Launch, ins: &[Tensor], _: &Tensor, g: &Tensor) -> Result<Vec<Option<Tensor>>> {
    let n = ins[0].numel();
    let side = |flag: u32| {
        let mut s = k.sibling(entries::cost_volume::CONCAT_VOLUME_BACKWARD, n);
        s.p.flag = flag;
        s.record(vec![g.clone()], ins[0].shape().to_vec())
    };
    Ok(vec![if_grad(&ins[0], || side(0))?, if_grad(&ins[1], || side(1))?])
}

fn corr_lookup_backward(k: &Launch, ins: &[Tensor], _: &Tensor, g: &Tensor) -> Result<Vec<Option<Tensor>>> {
    let all = vec![ins[0].clone(), ins[1].clone(), g.clone()];
    let gv = if_grad(&ins[0], || {
        k.sibling(entries::cost_volume::CORR_LOOKUP_BACKWARD_VOLUME, ins[0].numel()).record(all.clone(), ins[0].shape().to_vec())
    })?;
    let gc = if_grad(&ins[1], || {
        k.sibling(entries::cost_volume::CORR_LOOKUP_BACKWARD_COORDS, ins[1].numel()).record(all.clone(), ins[1].shape().to_vec())
    })?;
    Ok(vec![gv, gc])
}

impl Tensor {
    /// Group-wise correlation volume (B, G, D, H, W) of left (self) and right features (B, C, H, W):
    /// out[b, g, d, h, w] = mean over the channels c of group g of left[b, c, h, w] right[b, c, h, w - d],
    /// 0 where w < d. With `normalize`, the cosine of the two group vectors instead (each divided by
    /// max(norm, 1e-12), as F.normalize).
    pub fn group_corr(&self, right: &Tensor, groups: usize, max_disp: usize, normalize: bool) -> Result<Tensor> {
        let op = "group_corr";
        let [b, c, h, w] = pair_dims(op, self, right)?;
        if groups == 0 || c % groups != 0 {
            return arg_err(op, format!("groups={groups} must divide the {c} channels"));
        }
        if max_disp == 0 {
            return arg_err(op, "max_disp must be positive");
        }
        if normalize {
            // The cosine: unit group vectors (F.normalize), then the sum over the group = cpg x mean.
            let cpg = c / groups;
            let unit = |t: &Tensor| t.reshape(&[b, groups, cpg, h, w])?.normalize(2.0, 2, 1e-12)?.reshape(&[b, c, h, w]);
            return unit(self)?.group_corr(&unit(right)?, groups, max_disp, false)?.mul_scalar(cpg as f32);
        }
        let cpg = c / groups;
        let p = Params {
            b: b as u32,
            c: c as u32,
            h: h as u32,
            w: w as u32,
            d: max_disp as u32,
            g: groups as u32,
            f0: 1.0 / cpg as f32,
            ..Default::default()
        };
        let shape = vec![b, groups, max_disp, h, w];
        let band_grid = [(w as u32).div_ceil(64), h as u32, (b * groups * max_disp) as u32];
        let band_fits = w <= 65535 && h <= 65535 && b * groups * max_disp.max(h) <= 65535;
        if w <= BAND_RATIO * max_disp && band_fits {
            // All pairs of each row on the tuned GEMM, (W, C/G) @ (C/G, W), then the band: W / D
            // times the flops of the band alone but at matmul speed, for an all-pairs buffer at
            // most BAND_RATIO times the volume.
            let l = self.reshape(&[b, groups, cpg, h, w])?.permute(&[0, 1, 3, 4, 2])?;
            let r = right.reshape(&[b, groups, cpg, h, w])?.permute(&[0, 1, 3, 2, 4])?;
            let rows = l.matmul(&r)?;
            return Launch::new(op, entries::cost_volume::BAND_FORWARD, p, shape.iter().product())
                .with_grid(band_grid)
                .with_backward(band_backward)
                .record(vec![rows], shape);
        }
        // One invocation per tile of 8 disparities x 4 pixels (shaders/cost_volume.wgsl).
        let tiles = b * groups * max_disp.div_ceil(8) * h * w.div_ceil(4);
        Launch::new(op, entries::cost_volume::GROUP_CORR_FORWARD, p, tiles)
            .with_backward(group_corr_backward)
            .record(vec![self.clone(), right.clone()], shape)
    }

    /// Concatenation volume (B, 2C, D, H, W): left (self) in channels 0 .. C at every disparity,
    /// right[b, c, h, w - d] in channels C .. 2C (0 where w < d).
    pub fn concat_volume(&self, right: &Tensor, max_disp: usize) -> Result<Tensor> {
        let op = "concat_volume";
        let [b, c, h, w] = pair_dims(op, self, right)?;
        if max_disp == 0 {
            return arg_err(op, "max_disp must be positive");
        }
        let p = Params { b: b as u32, c: c as u32, h: h as u32, w: w as u32, d: max_disp as u32, ..Default::default() };
        let shape = vec![b, 2 * c, max_disp, h, w];
        let z = b * 2 * c * max_disp;
        if z > 65535 || h > 65535 {
            return shape_err(op, format!("batch x 2C x max_disp = {z} and H = {h} must be at most 65535 (grid limit)"));
        }
        Launch::new(op, entries::cost_volume::CONCAT_VOLUME_FORWARD, p, shape.iter().product())
            .with_grid([(w as u32).div_ceil(64), h as u32, z as u32])
            .with_backward(concat_volume_backward)
            .record(vec![self.clone(), right.clone()], shape)
    }

    /// Linear lookup (RAFT-Stereo) in a row correlation volume (self, (B, H, W, W2)) at
    /// `coords` (B, 1, H, W) + k - radius for k = 0 .. 2 radius, along W2, zero outside
    /// [0, W2 - 1]: output (B, 2 radius + 1, H, W). Gradients to the volume and to the coordinates.
    pub fn corr_lookup(&self, coords: &Tensor, radius: usize) -> Result<Tensor> {
        let op = "corr_lookup";
        let [b, h, w, w2] = match self.shape() {
            [b, h, w, w2] => [*b, *h, *w, *w2],
            s => return shape_err(op, format!("volume must be 4-D (B, H, W, W2), got {s:?}")),
        };
        if coords.shape() != [b, 1, h, w] {
            return shape_err(
                op,
                format!("coords must be (B, 1, H, W) = {:?} for volume {:?}, got {:?}", [b, 1, h, w], self.shape(), coords.shape()),
            );
        }
        let p = Params { b: b as u32, h: h as u32, w: w as u32, w2: w2 as u32, r: radius as u32, ..Default::default() };
        let shape = vec![b, 2 * radius + 1, h, w];
        Launch::new(op, entries::cost_volume::CORR_LOOKUP_FORWARD, p, shape.iter().product())
            .with_backward(corr_lookup_backward)
            .record(vec![self.clone(), coords.clone()], shape)
    }

    /// All-pairs row correlation (RAFT-Stereo): (B, H, W, W) with
    /// out[b, h, w1, w2] = sum_c left[b, c, h, w1] right[b, c, h, w2] / sqrt(C), as a batched matmul.
    pub fn corr_volume_1d(&self, right: &Tensor) -> Result<Tensor> {
        let [_, c, _, _] = pair_dims("corr_volume_1d", self, right)?;
        let l = self.permute(&[0, 2, 3, 1])?; // (B, H, W, C)
        let r = right.permute(&[0, 2, 1, 3])?; // (B, H, C, W)
        l.matmul(&r)?.mul_scalar(1.0 / (c as f32).sqrt())
    }
}
