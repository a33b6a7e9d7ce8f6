//! A full-resolution residual refinement of the upsampled disparity (StereoNet's edge-aware
//! refinement, fed also the right view warped by the disparity). The light branch's volume has
//! 4-px bins at 1/4 resolution, and a peaked soft-argmin over them locks towards whole bins:
//! slanted surfaces come out as terraces, which D2N turns into wrong normals. This stage sees
//! every pixel and the photometric evidence of the current disparity.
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
}

impl RefineConfig {
    pub(crate) fn validate(&self) -> std::result::Result<(), String> {
        if self.width == 0 || self.dilations.contains(&0) {
            return Err("refine needs width > 0 and dilations > 0".into());
        }
        Ok(())
    }
}

/// Inputs: the left view (3), the right view warped into the left by the disparity, zero where
/// it samples outside (3), that mask (1) and the disparity over max_disp (1).
const INPUTS: usize = 8;

#[derive(Debug, Clone)]
pub(crate) struct Refine {
    input: ConvBlock,
    blocks: Vec<ConvBlock>,
    output: Conv2d,
    max_disp: f32,
}

impl Refine {
    pub fn new(s: &mut Specs, name: &str, c: &RefineConfig, norm_groups: usize, max_disp: usize) -> Refine {
        let w = c.width;
        let input = ConvBlock::new(s, &format!("{name}.input"), INPUTS, w, 3, 1, norm_groups, Act::LeakyRelu);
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
        Refine { input, blocks, output, max_disp: max_disp as f32 }
    }

    /// D_final = D + residual(left, warped right, mask, D) for `disp` (B, 1, H, W) in pixels.
    pub fn forward(&self, p: &Params, left: &Tensor, right: &Tensor, disp: &Tensor) -> Result<Tensor> {
        let (left, right) = (normalize_image(left)?, normalize_image(right)?);
        let (warped, mask) = right.warp_right_to_left(disp)?;
        let x = Tensor::cat(&[left, warped, mask, disp.mul_scalar(1.0 / self.max_disp)?], 1)?;
        let mut x = self.input.forward(p, &x)?;
        for b in &self.blocks {
            x = x.add(&b.forward(p, &x)?)?;
        }
        disp.add(&self.output.forward(p, &x)?)
    }
}
