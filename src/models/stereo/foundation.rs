//! `foundation`: a FoundationStereo-like branch. A CNN feature pyramid (1/4 .. 1/2^n), the hybrid
//! volume at 1/4 (cosine group-wise correlation beside a concatenation volume of reduced
//! features), a 3-D hourglass of axial-planar convs (3x3 in the image plane, then 3 along
//! disparity) with feature attention at every scale and a small transformer along disparity at
//! the coarsest (upsampling: 1x1x1 conv, then trilinear x2), soft-argmin D_init, then RAFT-Stereo's multi-level ConvGRU with a context network
//! and a correlation pyramid lookup, each iterate convex-upsampled to full resolution.
use super::{normalize_image, SpxHead, StereoOutput};
use crate::error::Result;
use crate::nn::{Act, Conv2d, Conv3d, Conv3dBlock, ConvBlock, Init, Linear, Norm, Params, Specs};
use crate::tensor::Tensor;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FoundationConfig {
    /// Disparity range in full-resolution pixels (the volume holds max_disp / 4).
    pub max_disp: usize,
    /// Feature widths at 1/2 (stem), 1/4, 1/8, ...
    pub features: Vec<usize>,
    /// Groups of the cosine correlation half of the volume.
    pub corr_groups: usize,
    /// Channels per view of the concatenation half.
    pub concat_dim: usize,
    /// Hourglass widths at the volume's 1/1, 1/2, ... (each further entry halves D, H and W).
    pub volume: Vec<usize>,
    /// Heads and layers of the disparity transformer at the coarsest hourglass scale.
    pub heads: usize,
    pub transformer_layers: usize,
    /// ConvGRU hidden widths at 1/4, 1/8, ...
    pub hidden: Vec<usize>,
    /// Motion encoder width.
    pub motion: usize,
    /// Correlation pyramid levels and lookup radius.
    pub corr_levels: usize,
    pub corr_radius: usize,
    /// GRU iterations.
    pub iters: usize,
    /// GroupNorm groups (at most).
    pub norm_groups: usize,
}

impl FoundationConfig {
    pub fn tiny() -> FoundationConfig {
        FoundationConfig {
            max_disp: 32,
            features: vec![8, 16, 24, 32],
            corr_groups: 4,
            concat_dim: 4,
            volume: vec![8, 16, 16],
            heads: 2,
            transformer_layers: 1,
            hidden: vec![16, 16],
            motion: 16,
            corr_levels: 2,
            corr_radius: 2,
            iters: 3,
            norm_groups: 4,
        }
    }
    pub fn small() -> FoundationConfig {
        FoundationConfig {
            max_disp: 192,
            features: vec![32, 64, 96, 128],
            corr_groups: 8,
            concat_dim: 12, // keeps the hybrid volume at 640x480 under 128 MiB (one binding)
            volume: vec![16, 32, 64],
            heads: 4,
            transformer_layers: 1,
            hidden: vec![64, 64],
            motion: 64,
            corr_levels: 2,
            corr_radius: 4,
            iters: 4,
            norm_groups: 8,
        }
    }
    fn scales(&self) -> usize {
        self.features.len() - 1
    }
    pub(crate) fn validate(&self) -> std::result::Result<(), String> {
        let d = self.max_disp / 4;
        let nv = self.volume.len();
        if self.features.len() < 2 || nv == 0 || self.hidden.is_empty() || self.corr_levels == 0 {
            return Err("foundation needs at least 2 feature widths and one volume, hidden and correlation level".into());
        }
        if nv > self.scales() || self.hidden.len() > self.scales() {
            return Err(format!(
                "volume ({nv}) and hidden ({}) may not have more scales than the features past the stem ({})",
                self.hidden.len(),
                self.scales()
            ));
        }
        if !self.max_disp.is_multiple_of(4) || d == 0 || !d.is_multiple_of(1 << (nv - 1)) {
            return Err(format!(
                "max_disp / 4 = {d} must be a positive multiple of {} (the hourglass halves it {} times)",
                1 << (nv - 1),
                nv - 1
            ));
        }
        let all = self.features.iter().chain(&self.volume).chain(&self.hidden).chain([
            &self.motion,
            &self.corr_groups,
            &self.concat_dim,
            &self.heads,
            &self.norm_groups,
        ]);
        if all.into_iter().any(|&c| c == 0) || self.motion < 2 {
            return Err("widths, groups and heads must be positive (motion at least 2)".into());
        }
        if !self.features[1].is_multiple_of(self.corr_groups) {
            return Err(format!("corr_groups {} must divide the 1/4 feature width {}", self.corr_groups, self.features[1]));
        }
        if !self.volume[nv - 1].is_multiple_of(self.heads) {
            return Err(format!("heads {} must divide the coarsest volume width {}", self.heads, self.volume[nv - 1]));
        }
        Ok(())
    }
    pub fn size_multiple(&self) -> usize {
        let levels = self.volume.len().max(self.hidden.len()).max(self.corr_levels);
        (1usize << self.features.len()).max(4 << (levels - 1))
    }
}

/// conv-norm-act, conv-norm, plus the input, then the activation.
#[derive(Debug, Clone)]
struct ResBlock(ConvBlock, ConvBlock);

impl ResBlock {
    fn new(s: &mut Specs, name: &str, c: usize, g: usize) -> ResBlock {
        ResBlock(
            ConvBlock::new(s, &format!("{name}.conv1"), c, c, 3, 1, g, Act::LeakyRelu),
            ConvBlock::new(s, &format!("{name}.conv2"), c, c, 3, 1, g, Act::None),
        )
    }
    fn forward(&self, p: &Params, x: &Tensor) -> Result<Tensor> {
        x.add(&self.1.forward(p, &self.0.forward(p, x)?)?)?.leaky_relu(0.01)
    }
}

/// FoundationStereo's axial-planar 3-D conv: 1x3x3 over the image plane, then 3x1x1 along D.
#[derive(Debug, Clone)]
struct Axial(Conv3dBlock, Conv3dBlock);

impl Axial {
    fn new(s: &mut Specs, name: &str, cin: usize, cout: usize, g: usize) -> Axial {
        Axial(
            Conv3dBlock::new(s, &format!("{name}.spatial"), cin, cout, [1, 3, 3], [1; 3], g, Act::LeakyRelu),
            Conv3dBlock::new(s, &format!("{name}.disparity"), cout, cout, [3, 1, 1], [1; 3], g, Act::LeakyRelu),
        )
    }
    fn forward(&self, p: &Params, x: &Tensor) -> Result<Tensor> {
        self.1.forward(p, &self.0.forward(p, x)?)
    }
}

/// Feature attention: the volume (B, C, D, h, w) times sigmoid of an image-feature map (B, C, h, w)
/// broadcast along D.
#[derive(Debug, Clone)]
struct FeatureAtt(ConvBlock, Conv2d);

impl FeatureAtt {
    fn new(s: &mut Specs, name: &str, cv: usize, feat: usize, g: usize) -> FeatureAtt {
        let mid = (feat / 2).max(1);
        FeatureAtt(
            ConvBlock::new(s, &format!("{name}.conv1"), feat, mid, 1, 1, g, Act::LeakyRelu),
            Conv2d::new(s, &format!("{name}.conv2"), mid, cv, 1, 1),
        )
    }
    fn forward(&self, p: &Params, cv: &Tensor, feat: &Tensor) -> Result<Tensor> {
        let a = self.1.forward(p, &self.0.forward(p, feat)?)?.sigmoid()?;
        let s = a.shape().to_vec();
        cv.mul(&a.reshape(&[s[0], s[1], 1, s[2], s[3]])?)
    }
}

/// A pre-norm transformer over the D disparities of every pixel (tokens: disparities, width C),
/// with a learned position embedding along D.
#[derive(Debug, Clone)]
struct DispTransformer {
    pos: String,
    heads: usize,
    layers: Vec<[Linear; 6]>,
    norms: Vec<(Norm, Norm)>,
}

impl DispTransformer {
    fn new(s: &mut Specs, name: &str, c: usize, d: usize, heads: usize, layers: usize) -> DispTransformer {
        let pos = s.add(format!("{name}.pos"), vec![1, d, c], Init::Normal(0.02));
        let mut ls = Vec::new();
        let mut norms = Vec::new();
        for i in 0..layers {
            let n = format!("{name}.layers.{i}");
            let lin = |s: &mut Specs, part: &str, a: usize, b: usize| Linear::new(s, &format!("{n}.{part}"), a, b, true);
            ls.push([
                lin(s, "q", c, c),
                lin(s, "k", c, c),
                lin(s, "v", c, c),
                lin(s, "out", c, c),
                lin(s, "fc1", c, 2 * c),
                lin(s, "fc2", 2 * c, c),
            ]);
            norms.push((Norm::layer(s, &format!("{n}.norm1"), c), Norm::layer(s, &format!("{n}.norm2"), c)));
        }
        DispTransformer { pos, heads, layers: ls, norms }
    }
    fn forward(&self, p: &Params, x: &Tensor) -> Result<Tensor> {
        let [b, c, d, h, w] = [x.shape()[0], x.shape()[1], x.shape()[2], x.shape()[3], x.shape()[4]];
        let (n, dh) = (b * h * w, c / self.heads);
        let mut t = x.permute(&[0, 3, 4, 2, 1])?.reshape(&[n, d, c])?.add(p.get(&self.pos)?)?;
        let split = |y: Tensor| y.reshape(&[n, d, self.heads, dh])?.permute(&[0, 2, 1, 3]);
        for ([q, k, v, out, fc1, fc2], (n1, n2)) in self.layers.iter().zip(&self.norms) {
            let y = n1.forward(p, &t)?;
            let a = split(q.forward(p, &y)?)?.scaled_dot_product_attention(
                &split(k.forward(p, &y)?)?,
                &split(v.forward(p, &y)?)?,
                None,
                false,
                None,
            )?;
            t = t.add(&out.forward(p, &a.permute(&[0, 2, 1, 3])?.reshape(&[n, d, c])?)?)?;
            t = t.add(&fc2.forward(p, &fc1.forward(p, &n2.forward(p, &t)?)?.gelu("none")?)?)?;
        }
        t.reshape(&[b, h, w, d, c])?.permute(&[0, 4, 3, 1, 2])
    }
}

/// One ConvGRU level: z, r and q convs over [h, inputs], plus the context's constant terms.
#[derive(Debug, Clone)]
struct GruLevel {
    z: Conv2d,
    r: Conv2d,
    q: Conv2d,
}

impl GruLevel {
    fn new(s: &mut Specs, name: &str, hid: usize, input: usize) -> GruLevel {
        let conv = |s: &mut Specs, g: &str| Conv2d::new(s, &format!("{name}.conv{g}"), hid + input, hid, 3, 1);
        GruLevel { z: conv(s, "z"), r: conv(s, "r"), q: conv(s, "q") }
    }
    fn forward(&self, p: &Params, h: &Tensor, ctx: &[Tensor; 3], inputs: &[Tensor]) -> Result<Tensor> {
        let x = Tensor::cat(inputs, 1)?;
        let hx = Tensor::cat(&[h.clone(), x.clone()], 1)?;
        let z = self.z.forward(p, &hx)?.add(&ctx[0])?;
        let r = self.r.forward(p, &hx)?.add(&ctx[1])?.sigmoid()?;
        let q = self.q.forward(p, &Tensor::cat(&[r.mul(h)?, x], 1)?)?.add(&ctx[2])?;
        h.conv_gru(&z, &q)
    }
}

/// Context of one GRU level: the initial hidden state (tanh) and the input's z, r, q terms.
#[derive(Debug, Clone)]
struct Context {
    hidden: Conv2d,
    input: Conv2d,
    zrq: [Conv2d; 3],
}

impl Context {
    fn new(s: &mut Specs, name: &str, feat: usize, hid: usize) -> Context {
        let c = |s: &mut Specs, part: &str, a: usize| Conv2d::new(s, &format!("{name}.{part}"), a, hid, 3, 1);
        Context { hidden: c(s, "hidden", feat), input: c(s, "input", feat), zrq: [c(s, "z", hid), c(s, "r", hid), c(s, "q", hid)] }
    }
    fn forward(&self, p: &Params, f: &Tensor) -> Result<(Tensor, [Tensor; 3])> {
        let h = self.hidden.forward(p, f)?.tanh()?;
        let inp = self.input.forward(p, f)?.relu()?;
        let [a, b, c] = &self.zrq;
        Ok((h, [a.forward(p, &inp)?, b.forward(p, &inp)?, c.forward(p, &inp)?]))
    }
}

pub struct Foundation {
    pub config: FoundationConfig,
    pub specs: Specs,
    stem: (ConvBlock, ResBlock),
    stages: Vec<(ConvBlock, ResBlock)>,
    lateral: Option<Conv2d>,
    reduce: Conv2d,
    vol_stem: Axial,
    vol_att: Vec<FeatureAtt>,
    down: Vec<(Conv3dBlock, Axial)>,
    transformer: DispTransformer,
    up: Vec<(Conv3d, Axial)>,
    classifier: Conv3d,
    spx: SpxHead,
    context: Vec<Context>,
    gru: Vec<GruLevel>,
    motion_corr: Conv2d,
    motion_disp: Conv2d,
    motion_out: Conv2d,
    delta: (Conv2d, Conv2d),
    mask: (Conv2d, Conv2d),
}

impl Foundation {
    pub fn new(config: FoundationConfig) -> Foundation {
        let mut s = Specs::default();
        let c = &config;
        let (g, f, v, hid) = (c.norm_groups, &c.features, &c.volume, &c.hidden);
        let stem = (
            ConvBlock::new(&mut s, "features.stem.conv", 3, f[0], 3, 2, g, Act::LeakyRelu),
            ResBlock::new(&mut s, "features.stem.res", f[0], g),
        );
        let stages = (1..f.len())
            .map(|i| {
                let n = format!("features.stage{i}");
                (
                    ConvBlock::new(&mut s, &format!("{n}.down"), f[i - 1], f[i], 3, 2, g, Act::LeakyRelu),
                    ResBlock::new(&mut s, &format!("{n}.res"), f[i], g),
                )
            })
            .collect();
        let lateral = (f.len() > 2).then(|| Conv2d::new(&mut s, "features.lateral", f[2], f[1], 1, 1));
        let reduce = Conv2d::new(&mut s, "volume.reduce", f[1], c.concat_dim, 1, 1);
        let vol_stem = Axial::new(&mut s, "volume.stem", c.corr_groups + 2 * c.concat_dim, v[0], g);
        let vol_att = (0..v.len()).map(|i| FeatureAtt::new(&mut s, &format!("volume.att{i}"), v[i], f[i + 1], g)).collect();
        let down = (1..v.len())
            .map(|i| {
                let n = format!("volume.down{i}");
                (
                    Conv3dBlock::new(&mut s, &format!("{n}.conv"), v[i - 1], v[i], [3; 3], [2; 3], g, Act::LeakyRelu),
                    Axial::new(&mut s, &format!("{n}.axial"), v[i], v[i], g),
                )
            })
            .collect();
        let d_low = (c.max_disp / 4) >> (v.len() - 1);
        let transformer = DispTransformer::new(&mut s, "volume.transformer", v[v.len() - 1], d_low, c.heads, c.transformer_layers);
        let up = (1..v.len())
            .rev()
            .map(|i| {
                let n = format!("volume.up{i}");
                (
                    Conv3d::new(&mut s, &format!("{n}.proj"), v[i], v[i - 1], [1; 3], [1; 3], false),
                    Axial::new(&mut s, &format!("{n}.axial"), v[i - 1], v[i - 1], g),
                )
            })
            .collect();
        let classifier = Conv3d::new(&mut s, "volume.classifier", v[0], 1, [3; 3], [1; 3], true);
        let spx = SpxHead::new(&mut s, "spx", f[1]);
        let context = (0..hid.len()).map(|i| Context::new(&mut s, &format!("context.{i}"), f[i + 1], hid[i])).collect();
        let corr_ch = c.corr_levels * (2 * c.corr_radius + 1);
        let gru = (0..hid.len())
            .map(|i| {
                let input = match i {
                    0 => c.motion,
                    _ => hid[i - 1],
                } + hid.get(i + 1).copied().unwrap_or(0);
                GruLevel::new(&mut s, &format!("update.gru{i}"), hid[i], input)
            })
            .collect();
        let m = c.motion;
        let motion_corr = Conv2d::new(&mut s, "update.motion.corr", corr_ch, m, 1, 1);
        let motion_disp = Conv2d::new(&mut s, "update.motion.disp", 1, m, 3, 1);
        let motion_out = Conv2d::new(&mut s, "update.motion.out", 2 * m, m - 1, 3, 1);
        let delta =
            (Conv2d::new(&mut s, "update.delta.conv1", hid[0], hid[0], 3, 1), Conv2d::new(&mut s, "update.delta.conv2", hid[0], 1, 3, 1));
        let mask = (
            Conv2d::new(&mut s, "update.mask.conv1", hid[0], hid[0], 3, 1),
            Conv2d::new(&mut s, "update.mask.conv2", hid[0], 9 * 16, 1, 1),
        );
        Foundation {
            config,
            specs: s,
            stem,
            stages,
            lateral,
            reduce,
            vol_stem,
            vol_att,
            down,
            transformer,
            up,
            classifier,
            spx,
            context,
            gru,
            motion_corr,
            motion_disp,
            motion_out,
            delta,
            mask,
        }
    }

    /// Features at 1/4, 1/8, ... of a batch; the 1/4 one gets the next scale added (nearest x2).
    fn features(&self, p: &Params, img: &Tensor) -> Result<Vec<Tensor>> {
        let mut x = self.stem.1.forward(p, &self.stem.0.forward(p, &normalize_image(img)?)?)?;
        let mut scales = Vec::new();
        for (down, res) in &self.stages {
            x = res.forward(p, &down.forward(p, &x)?)?;
            scales.push(x.clone());
        }
        if let Some(lateral) = &self.lateral {
            let up = lateral.forward(p, &scales[1])?.interpolate(None, Some(&[2.0, 2.0]), "nearest", None)?;
            scales[0] = scales[0].add(&up)?;
        }
        Ok(scales)
    }

    fn aggregate(&self, p: &Params, fl: &[Tensor], fr4: &Tensor) -> Result<Tensor> {
        let c = &self.config;
        let d = c.max_disp / 4;
        let gwc = fl[0].group_corr(fr4, c.corr_groups, d, true)?;
        let cat = self.reduce.forward(p, &fl[0])?.concat_volume(&self.reduce.forward(p, fr4)?, d)?;
        let mut x = self.vol_att[0].forward(p, &self.vol_stem.forward(p, &Tensor::cat(&[gwc, cat], 1)?)?, &fl[0])?;
        let mut skips = Vec::new();
        for (i, (down, axial)) in self.down.iter().enumerate() {
            skips.push(x.clone());
            x = self.vol_att[i + 1].forward(p, &axial.forward(p, &down.forward(p, &x)?)?, &fl[i + 1])?;
        }
        x = self.transformer.forward(p, &x)?;
        // Up: trilinear x2 and a 1x1x1 conv where FoundationStereo has ConvTranspose3d(k 4, s 2):
        // the strided transposed conv runs on the direct backward-data kernel, ~10x slower here.
        for (proj, axial) in &self.up {
            let skip = skips.pop().unwrap();
            let up = proj.forward(p, &x)?.interpolate(Some(&skip.shape()[2..]), None, "trilinear", Some(false))?;
            x = axial.forward(p, &skip.add(&up)?)?;
        }
        let cost = self.classifier.forward(p, &x)?;
        let s = cost.shape().to_vec();
        cost.reshape(&[s[0], s[2], s[3], s[4]])
    }

    pub fn forward(&self, p: &Params, left: &Tensor, right: &Tensor) -> Result<StereoOutput> {
        let b = left.shape()[0] as i64;
        let dev = left.device();
        let both = dev.scope("features", || self.features(p, &Tensor::cat(&[left.clone(), right.clone()], 0)?))?;
        let fl: Vec<Tensor> = both.iter().map(|t| t.slice(0, 0, b, 1)).collect::<Result<_>>()?;
        let fr4 = both[0].slice(0, b, 2 * b, 1)?;
        let d_init_low = dev.scope("hybrid volume and 3-D aggregation", || self.aggregate(p, &fl, &fr4)?.soft_argmin())?;
        let d_init = dev.scope("soft-argmin and upsampling", || self.spx.upsample(p, &fl[0], &d_init_low))?;
        dev.scope("ConvGRU refinement", || self.refine(p, left, &fl, &fr4, d_init_low, d_init))
    }

    /// The ConvGRU iterations over the correlation pyramid, from D_init.
    fn refine(&self, p: &Params, left: &Tensor, fl: &[Tensor], fr4: &Tensor, d_init_low: Tensor, d_init: Tensor) -> Result<StereoOutput> {
        let c = &self.config;
        let b = left.shape()[0] as i64;

        // RAFT-Stereo's correlation pyramid: pooling along the right image's W.
        let [_, _, h, w] = crate::ops::dims4("foundation", "features", &fl[0])?;
        let mut pyramid = vec![fl[0].corr_volume_1d(fr4)?];
        for _ in 1..c.corr_levels {
            let last = pyramid.last().unwrap();
            let w2 = last.shape()[3];
            let pooled = last.reshape(&[b as usize, 1, h * w, w2])?.avg_pool2d([1, 2], None, [0, 0], false, true, None)?;
            pyramid.push(pooled.reshape(&[b as usize, h, w, w2 / 2])?);
        }
        let xs: Vec<f32> = (0..h * w).map(|i| (i % w) as f32).collect();
        let x_grid = Tensor::from_slice(left.device(), &xs, &[1, 1, h, w])?;

        let mut net = Vec::new();
        let mut ctx = Vec::new();
        for (i, cx) in self.context.iter().enumerate() {
            let (hh, zrq) = cx.forward(p, &fl[i])?;
            net.push(hh);
            ctx.push(zrq);
        }
        let levels = net.len();
        let mut disp = d_init_low.clone();
        let mut iterates = Vec::new();
        for _ in 0..c.iters {
            // As RAFT-Stereo: the lookup position does not carry gradients across iterations.
            let dd = disp.detach();
            let coords = x_grid.sub(&dd)?;
            let mut taps = Vec::new();
            for (l, vol) in pyramid.iter().enumerate() {
                taps.push(vol.corr_lookup(&coords.mul_scalar(1.0 / (1 << l) as f32)?, c.corr_radius)?);
            }
            for i in (1..levels).rev() {
                let mut ins = vec![net[i - 1].avg_pool2d([3, 3], Some([2, 2]), [1, 1], false, true, None)?];
                if i + 1 < levels {
                    ins.push(net[i + 1].interpolate(Some(&net[i].shape()[2..]), None, "bilinear", Some(true))?);
                }
                net[i] = self.gru[i].forward(p, &net[i], &ctx[i], &ins)?;
            }
            let cm = self.motion_corr.forward(p, &Tensor::cat(&taps, 1)?)?.relu()?;
            let dm = self.motion_disp.forward(p, &dd)?.relu()?;
            let motion = self.motion_out.forward(p, &Tensor::cat(&[cm, dm], 1)?)?.relu()?;
            let mut ins = vec![Tensor::cat(&[motion, dd.clone()], 1)?];
            if levels > 1 {
                ins.push(net[1].interpolate(Some(&net[0].shape()[2..]), None, "bilinear", Some(true))?);
            }
            net[0] = self.gru[0].forward(p, &net[0], &ctx[0], &ins)?;
            let delta = self.delta.1.forward(p, &self.delta.0.forward(p, &net[0])?.relu()?)?;
            disp = dd.add(&delta)?;
            let mask = self.mask.1.forward(p, &self.mask.0.forward(p, &net[0])?.relu()?)?.mul_scalar(0.25)?;
            iterates.push(disp.context_upsample(&mask.pixel_shuffle(4)?)?);
        }
        let d_final = iterates.last().cloned().unwrap_or_else(|| d_init.clone());
        Ok(StereoOutput { d_init_low, d_init, d_final, iterates })
    }
}
