//! A full-resolution residual refinement of the upsampled disparity (StereoNet's edge-aware
//! refinement, fed also a small full-resolution cost volume around the disparity). The light
//! branch's volume has 4-px bins at 1/4 resolution, and a peaked soft-argmin over them locks
//! towards whole bins: slanted surfaces come out as terraces, which D2N turns into wrong normals.
//! This stage sees every pixel and the photometric error of the right view warped by D + k.
use super::normalize_image;
use crate::error::Result;
use crate::nn::{Act, Conv2d, ConvBlock, Init, Params, Specs};
use crate::tensor::Tensor;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RefineConfig {
    /// Channels of every full-resolution layer.
    pub width: usize,
    /// One residual 3x3 conv block per entry, at that dilation (StereoNet: 1, 2, 4, 8, 1, 1).
    pub dilations: Vec<usize>,
    /// The photometric error of the right view warped by D + k, for every whole k with |k| <=
    /// `radius`, is an input: the evidence for a correction below the volume's 4-px bins.
    #[serde(default = "two")]
    pub radius: usize,
}

fn two() -> usize {
    2
}

impl RefineConfig {
    pub(crate) fn validate(&self) -> std::result::Result<(), String> {
        if self.width == 0 || self.dilations.contains(&0) {
            return Err("refine needs width > 0 and dilations > 0".into());
        }
        Ok(())
    }
}

/// Inputs besides the 2 radius + 1 errors: the left view (3), the mask of the warp by D (1) and
/// D over max_disp (1).
const INPUTS: usize = 5;

#[derive(Debug, Clone)]
pub(crate) struct Refine {
    input: ConvBlock,
    blocks: Vec<ConvBlock>,
    output: Conv2d,
    max_disp: f32,
    radius: i64,
}

impl Refine {
    pub fn new(s: &mut Specs, name: &str, c: &RefineConfig, norm_groups: usize, max_disp: usize) -> Refine {
        let w = c.width;
        let cin = INPUTS + 2 * c.radius + 1;
        let input = ConvBlock::new(s, &format!("{name}.input"), cin, w, 3, 1, norm_groups, Act::LeakyRelu);
        let blocks = c
            .dilations
            .iter()
            .enumerate()
            .map(|(i, &d)| {
                let mut conv = Conv2d::with(s, &format!("{name}.block{i}.conv"), w, w, [3, 3], 1, 1, false);
                (conv.dilation, conv.padding) = ([d, d], [d, d]);
                ConvBlock::from_conv(s, &format!("{name}.block{i}"), conv, w, norm_groups, Act::LeakyRelu)
            })
            .collect();
        let output = Conv2d::new(s, &format!("{name}.output"), w, 1, 3, 1);
        // A zero residual at the start: a branch trained without this stage keeps its output.
        for p in s.0.iter_mut().filter(|p| p.name.starts_with(&format!("{name}.output."))) {
            p.init = Init::Const(0.0);
        }
        Refine { input, blocks, output, max_disp: max_disp as f32, radius: c.radius as i64 }
    }

    /// D_final = D + residual(left, errors at D + k, mask, D) for `disp` (B, 1, H, W) in pixels;
    /// an error is the channel mean of |left - right warped by D + k| (the warp is 0 outside).
    pub fn forward(&self, p: &Params, left: &Tensor, right: &Tensor, disp: &Tensor) -> Result<Tensor> {
        let (left, right) = (normalize_image(left)?, normalize_image(right)?);
        let mut inputs = vec![left.clone(), right.warp_right_to_left(disp)?.1, disp.mul_scalar(1.0 / self.max_disp)?];
        for k in -self.radius..=self.radius {
            let warped = right.warp_right_to_left(&disp.add_scalar(k as f32)?)?.0;
            inputs.push(left.sub(&warped)?.abs()?.mean_dims(&[1], true)?);
        }
        let x = Tensor::cat(&inputs, 1)?;
        let mut x = self.input.forward(p, &x)?;
        for b in &self.blocks {
            x = x.add(&b.forward(p, &x)?)?;
        }
        disp.add(&self.output.forward(p, &x)?)
    }
}
