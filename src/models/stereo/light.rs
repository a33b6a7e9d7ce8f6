//! `light`: a LightStereo-like branch. MobileNetV2 inverted-residual backbone with an FPN down to
//! 1/4, a cosine correlation at 1/4 whose D disparities are 2-D channels, a 2-D aggregation U-Net
//! of MSCA blocks (SegNeXt's strip-convolution attention), soft-argmin, and convex context
//! upsampling; D_final is the upsampled D_init, or with `refine` its full-resolution refinement.
use super::refine::{Refine, RefineConfig};
use super::{normalize_image, SpxHead, StereoOutput};
use crate::error::Result;
use crate::nn::{Act, Conv2d, ConvBlock, Init, Params, Specs};
use crate::tensor::Tensor;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LightConfig {
    /// Disparity range in full-resolution pixels (a multiple of 4; the volume holds max_disp / 4).
    pub max_disp: usize,
    /// Backbone widths at 1/2 (the stem), 1/4, 1/8, ...: each further entry halves the resolution.
    pub backbone: Vec<usize>,
    /// Inverted-residual expansion ratio.
    pub expand: usize,
    /// FPN width: the channels of the 1/4 matching feature.
    pub fpn: usize,
    /// Aggregation U-Net widths at 1/4, 1/8, ...
    pub aggregation: Vec<usize>,
    /// MSCA strip lengths (each adds a depthwise 1 x k then k x 1 conv).
    pub strips: Vec<usize>,
    /// GroupNorm groups (at most).
    pub norm_groups: usize,
    /// Instance norm (one group per channel) in the feature extractor (backbone and FPN), so
    /// that the matching features do not depend on a view's global contrast and colour.
    #[serde(default)]
    pub instance_features: bool,
    /// The correlation volume, scaled by a learned temperature, is added to the aggregated
    /// logits: the soft-argmin follows the matching cost from the first step (an untrained
    /// aggregation alone predicts the mean disparity, and training from scratch sat there).
    #[serde(default)]
    pub cost_skip: bool,
    /// A classical cost group beside the learned correlation: ZNCC of the grey images over
    /// `zncc_window` x `zncc_window` windows on the 1/4 grid (0: none). It needs no training to
    /// transfer to real textures.
    #[serde(default)]
    pub zncc_window: usize,
    /// D_init's soft-argmin over `argmin_radius` candidates either side of the most likely one
    /// (0: over all D). The full expectation of a two-peaked distribution lands between the peaks,
    /// pulled towards the middle of the range (near pixels too far, far ones too near); the
    /// window's follows the stronger peak. Changes no weights, so it can be set on a trained branch.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub argmin_radius: usize,
    /// A full-resolution residual refinement of the upsampled D_init (`refine`): D_final.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub refine: Option<RefineConfig>,
}

fn is_zero(x: &usize) -> bool {
    *x == 0
}

impl LightConfig {
    pub fn tiny() -> LightConfig {
        LightConfig {
            max_disp: 32,
            backbone: vec![8, 12, 16, 24],
            expand: 2,
            fpn: 16,
            aggregation: vec![16, 24],
            strips: vec![7],
            norm_groups: 4,
            instance_features: false,
            cost_skip: false,
            zncc_window: 0,
            argmin_radius: 0,
            refine: None,
        }
    }
    pub fn small() -> LightConfig {
        LightConfig {
            max_disp: 192,
            backbone: vec![16, 24, 32, 64, 96],
            expand: 4,
            fpn: 48,
            aggregation: vec![48, 64, 96],
            strips: vec![7, 11, 21],
            norm_groups: 8,
            instance_features: true,
            cost_skip: true,
            zncc_window: 8,
            argmin_radius: 0,
            refine: None,
        }
    }
    pub(crate) fn validate(&self) -> std::result::Result<(), String> {
        if self.max_disp < 8 || !self.max_disp.is_multiple_of(4) {
            return Err(format!("max_disp {} must be a multiple of 4, at least 8", self.max_disp));
        }
        if self.backbone.len() < 2 || self.aggregation.is_empty() || self.expand == 0 || self.fpn == 0 || self.norm_groups == 0 {
            return Err("light needs at least 2 backbone widths, 1 aggregation width, expand, fpn and norm_groups > 0".into());
        }
        if self.backbone.iter().chain(&self.aggregation).any(|&c| c == 0) || self.strips.iter().any(|k| k % 2 == 0) {
            return Err("widths must be positive and strip lengths odd".into());
        }
        if self.zncc_window != 0 && (self.zncc_window < 4 || !self.zncc_window.is_multiple_of(2)) {
            return Err(format!("zncc_window {} must be 0 (none) or even and at least 4", self.zncc_window));
        }
        self.refine.as_ref().map_or(Ok(()), RefineConfig::validate)
    }
    pub fn size_multiple(&self) -> usize {
        (1usize << self.backbone.len()).max(4 << (self.aggregation.len() - 1))
    }
}

/// MobileNetV2's inverted residual: 1x1 expand, 3x3 depthwise (stride), 1x1 project (+ identity).
#[derive(Debug, Clone)]
struct InvertedResidual {
    expand: ConvBlock,
    depthwise: ConvBlock,
    project: ConvBlock,
    residual: bool,
}

impl InvertedResidual {
    fn new(s: &mut Specs, name: &str, cin: usize, cout: usize, stride: usize, ratio: usize, g: usize) -> Self {
        let hid = cin * ratio;
        let dw = Conv2d::with(s, &format!("{name}.depthwise.conv"), hid, hid, [3, 3], stride, hid, false);
        InvertedResidual {
            expand: ConvBlock::new(s, &format!("{name}.expand"), cin, hid, 1, 1, g, Act::Relu6),
            depthwise: ConvBlock::from_conv(s, &format!("{name}.depthwise"), dw, hid, g, Act::Relu6),
            project: ConvBlock::new(s, &format!("{name}.project"), hid, cout, 1, 1, g, Act::None),
            residual: stride == 1 && cin == cout,
        }
    }
    fn forward(&self, p: &Params, x: &Tensor) -> Result<Tensor> {
        let y = self.project.forward(p, &self.depthwise.forward(p, &self.expand.forward(p, x)?)?)?;
        if self.residual {
            y.add(x)
        } else {
            Ok(y)
        }
    }
}

/// SegNeXt's multi-scale convolutional attention: a = 1x1(dw5x5(x) + sum_k dw_kx1(dw_1xk(dw5x5(x)))),
/// then x + proj(a * x).
#[derive(Debug, Clone)]
struct Msca {
    local: Conv2d,
    strips: Vec<(Conv2d, Conv2d)>,
    mix: Conv2d,
    proj: ConvBlock,
}

impl Msca {
    fn new(s: &mut Specs, name: &str, c: usize, strips: &[usize], g: usize) -> Msca {
        let local = Conv2d::with(s, &format!("{name}.local"), c, c, [5, 5], 1, c, true);
        let strips = strips
            .iter()
            .map(|&k| {
                let h = Conv2d::with(s, &format!("{name}.strip{k}.horizontal"), c, c, [1, k], 1, c, true);
                let v = Conv2d::with(s, &format!("{name}.strip{k}.vertical"), c, c, [k, 1], 1, c, true);
                (h, v)
            })
            .collect();
        let mix = Conv2d::new(s, &format!("{name}.mix"), c, c, 1, 1);
        let proj = ConvBlock::new(s, &format!("{name}.proj"), c, c, 1, 1, g, Act::None);
        Msca { local, strips, mix, proj }
    }
    fn forward(&self, p: &Params, x: &Tensor) -> Result<Tensor> {
        let a0 = self.local.forward(p, x)?;
        let mut a = a0.clone();
        for (h, v) in &self.strips {
            a = a.add(&v.forward(p, &h.forward(p, &a0)?)?)?;
        }
        let a = self.mix.forward(p, &a)?;
        x.add(&self.proj.forward(p, &a.mul(x)?)?)
    }
}

pub struct Light {
    pub config: LightConfig,
    pub specs: Specs,
    stem: ConvBlock,
    stages: Vec<(InvertedResidual, InvertedResidual)>,
    lateral: Vec<Conv2d>,
    smooth: ConvBlock,
    agg_in: ConvBlock,
    down: Vec<(ConvBlock, Msca)>,
    up: Vec<(ConvBlock, Msca)>,
    head: Conv2d,
    spx: SpxHead,
    /// The learned temperatures of the cost skip: (correlation, ZNCC).
    skip: Option<(String, Option<String>)>,
    refine: Option<Refine>,
}

/// The skip's starting temperature: cosines in [-1, 1] times 10 make a peaked softmax over D.
const SKIP_TEMPERATURE: f32 = 10.0;

impl Light {
    pub fn new(config: LightConfig) -> Light {
        let mut s = Specs::default();
        let c = &config;
        let g = c.norm_groups;
        // GroupNorm with at most usize::MAX groups is one group per channel: instance norm.
        let gf = if c.instance_features { usize::MAX } else { g };
        let b = &c.backbone;
        let stem = ConvBlock::new(&mut s, "backbone.stem", 3, b[0], 3, 2, gf, Act::Relu6);
        let stages = (1..b.len())
            .map(|i| {
                let n = format!("backbone.stage{i}");
                (
                    InvertedResidual::new(&mut s, &format!("{n}.0"), b[i - 1], b[i], 2, c.expand, gf),
                    InvertedResidual::new(&mut s, &format!("{n}.1"), b[i], b[i], 1, c.expand, gf),
                )
            })
            .collect();
        // Laterals of the 1/4 .. coarsest stages (backbone[1..]).
        let lateral = (1..b.len()).map(|i| Conv2d::new(&mut s, &format!("fpn.lateral{i}"), b[i], c.fpn, 1, 1)).collect();
        let smooth = ConvBlock::new(&mut s, "fpn.smooth", c.fpn, c.fpn, 3, 1, gf, Act::LeakyRelu);
        let d = c.max_disp / 4;
        let a = &c.aggregation;
        let volumes = if c.zncc_window > 0 { 2 * d } else { d };
        let agg_in = ConvBlock::new(&mut s, "aggregation.input", volumes + c.fpn, a[0], 3, 1, g, Act::LeakyRelu);
        let down = (1..a.len())
            .map(|i| {
                let n = format!("aggregation.down{i}");
                (
                    ConvBlock::new(&mut s, &format!("{n}.conv"), a[i - 1], a[i], 3, 2, g, Act::LeakyRelu),
                    Msca::new(&mut s, &format!("{n}.msca"), a[i], &c.strips, g),
                )
            })
            .collect();
        let up = (1..a.len())
            .rev()
            .map(|i| {
                let n = format!("aggregation.up{i}");
                (
                    ConvBlock::new(&mut s, &format!("{n}.conv"), a[i], a[i - 1], 1, 1, g, Act::LeakyRelu),
                    Msca::new(&mut s, &format!("{n}.msca"), a[i - 1], &c.strips, g),
                )
            })
            .collect();
        let head = Conv2d::new(&mut s, "aggregation.head", a[0], d, 3, 1);
        let spx = SpxHead::new(&mut s, "spx", c.fpn);
        let temperature = |s: &mut Specs, n: &str| s.add(format!("aggregation.{n}"), vec![1], Init::Const(SKIP_TEMPERATURE));
        let skip = c.cost_skip.then(|| {
            let corr = temperature(&mut s, "corr_temperature");
            (corr, (c.zncc_window > 0).then(|| temperature(&mut s, "zncc_temperature")))
        });
        let refine = c.refine.as_ref().map(|r| Refine::new(&mut s, "refine", r, g, c.max_disp));
        Light { config, specs: s, stem, stages, lateral, smooth, agg_in, down, up, head, spx, skip, refine }
    }

    /// ZNCC of `zncc_window`-sized windows of the grey images, centred on the 1/4 grid:
    /// (B, D, H / 4, W / 4) in [-1, 1] (0 where the window is flat or w < d).
    fn zncc(&self, left: &Tensor, right: &Tensor, d: usize) -> Result<Tensor> {
        let k = self.config.zncc_window;
        let windows = |img: &Tensor| -> Result<Tensor> {
            let [b, _, h, w] = crate::ops::dims4("light", "image", img)?;
            let grey = super::grey(img)?;
            let x = grey.unfold([k, k], [1, 1], [(k - 4) / 2, (k - 4) / 2], [4, 4])?.reshape(&[b, k * k, h / 4, w / 4])?;
            x.sub(&x.mean_dims(&[1], true)?)
        };
        let [b, _, h, w] = crate::ops::dims4("light", "left", left)?;
        windows(left)?.group_corr(&windows(right)?, 1, d, true)?.reshape(&[b, d, h / 4, w / 4])
    }

    /// The 1/4 FPN features of a batch of images.
    fn features(&self, p: &Params, img: &Tensor) -> Result<Tensor> {
        let mut x = self.stem.forward(p, &normalize_image(img)?)?;
        let mut scales = Vec::new();
        for (a, b) in &self.stages {
            x = b.forward(p, &a.forward(p, &x)?)?;
            scales.push(x.clone());
        }
        let mut top = self.lateral.last().unwrap().forward(p, scales.last().unwrap())?;
        for i in (0..scales.len() - 1).rev() {
            let up = top.interpolate(None, Some(&[2.0, 2.0]), "nearest", None)?;
            top = self.lateral[i].forward(p, &scales[i])?.add(&up)?;
        }
        self.smooth.forward(p, &top)
    }

    pub fn forward(&self, p: &Params, left: &Tensor, right: &Tensor) -> Result<StereoOutput> {
        let d = self.config.max_disp / 4;
        let dev = left.device();
        let (fl, fr) = dev.scope("features", || super::pair_features(left, right, |x| self.features(p, x)))?;
        let [b, _, h, w] = crate::ops::dims4("light", "features", &fl)?;
        let (corr, zncc) = dev.scope("cost volume", || -> Result<_> {
            let corr = fl.group_corr(&fr, 1, d, true)?.reshape(&[b, d, h, w])?;
            let zncc = if self.config.zncc_window > 0 { Some(self.zncc(left, right, d)?) } else { None };
            Ok((corr, zncc))
        })?;
        let logits = dev.scope("aggregation", || -> Result<_> {
            let volumes: Vec<Tensor> = [Some(corr.clone()), zncc.clone(), Some(fl.clone())].into_iter().flatten().collect();
            let mut x = self.agg_in.forward(p, &Tensor::cat(&volumes, 1)?)?;
            let mut skips = Vec::new();
            for (conv, msca) in &self.down {
                skips.push(x.clone());
                x = msca.forward(p, &conv.forward(p, &x)?)?;
            }
            for (conv, msca) in &self.up {
                let skip = skips.pop().unwrap();
                let up = conv.forward(p, &x)?.interpolate(Some(&skip.shape()[2..]), None, "bilinear", Some(false))?;
                x = msca.forward(p, &skip.add(&up)?)?;
            }
            let mut logits = self.head.forward(p, &x)?;
            if let Some((tc, tz)) = &self.skip {
                logits = logits.add(&corr.mul(p.get(tc)?)?)?;
                if let (Some(tz), Some(z)) = (tz, &zncc) {
                    logits = logits.add(&z.mul(p.get(tz)?)?)?;
                }
            }
            Ok(logits)
        })?;
        let (d_init_low, d_init) = dev.scope("soft-argmin and upsampling", || -> Result<_> {
            let d_init_low = logits.soft_argmin_window(self.config.argmin_radius)?;
            let d_init = self.spx.upsample(p, &fl, &d_init_low)?;
            Ok((d_init_low, d_init))
        })?;
        match &self.refine {
            Some(r) => {
                let d_final = dev.scope("refinement", || r.forward(p, left, right, &d_init))?;
                Ok(StereoOutput { d_init_low, d_final: d_final.clone(), d_init, iterates: vec![d_final] })
            }
            None => Ok(StereoOutput { d_init_low, d_final: d_init.clone(), d_init, iterates: Vec::new() }),
        }
    }
}
