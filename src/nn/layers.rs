//! Layers with PyTorch's parameter names and shapes (`<name>.weight`, `<name>.bias`), so a
//! state_dict of the same architecture maps one to one. Each layer declares its parameters in
//! `Specs` when built and reads them from `Params` in `forward`.
use super::params::{Init, Params, Specs};
use crate::error::Result;
use crate::ops::conv::Padding;
use crate::tensor::Tensor;

/// The activation after a conv or norm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Act {
    None,
    Relu,
    Relu6,
    LeakyRelu,
    Silu,
    Gelu,
}

impl Act {
    pub fn apply(self, x: Tensor) -> Result<Tensor> {
        match self {
            Act::None => Ok(x),
            Act::Relu => x.relu(),
            Act::Relu6 => x.relu6(),
            Act::LeakyRelu => x.leaky_relu(0.01),
            Act::Silu => x.silu(),
            Act::Gelu => x.gelu("none"),
        }
    }
}

fn fan_in_bound(fan_in: usize) -> Init {
    Init::Uniform(1.0 / (fan_in.max(1) as f32).sqrt())
}

/// nn.Conv2d (weight (Cout, Cin / groups, KH, KW)).
#[derive(Debug, Clone)]
pub struct Conv2d {
    weight: String,
    bias: Option<String>,
    pub stride: [usize; 2],
    pub padding: [usize; 2],
    pub dilation: [usize; 2],
    pub groups: usize,
}

impl Conv2d {
    /// A `k` x `k` conv with "same" padding for stride 1 (k / 2), and a bias.
    pub fn new(s: &mut Specs, name: &str, cin: usize, cout: usize, k: usize, stride: usize) -> Conv2d {
        Self::with(s, name, cin, cout, [k, k], stride, 1, true)
    }

    /// The general form: a `kernel` of any (odd) size, padded to keep the size at stride 1.
    #[allow(clippy::too_many_arguments)]
    pub fn with(
        s: &mut Specs,
        name: &str,
        cin: usize,
        cout: usize,
        kernel: [usize; 2],
        stride: usize,
        groups: usize,
        bias: bool,
    ) -> Conv2d {
        let fan_in = cin / groups * kernel[0] * kernel[1];
        let weight = s.add(format!("{name}.weight"), vec![cout, cin / groups, kernel[0], kernel[1]], fan_in_bound(fan_in));
        let bias = bias.then(|| s.add(format!("{name}.bias"), vec![cout], fan_in_bound(fan_in)));
        Conv2d { weight, bias, stride: [stride; 2], padding: [kernel[0] / 2, kernel[1] / 2], dilation: [1, 1], groups }
    }

    pub fn forward(&self, p: &Params, x: &Tensor) -> Result<Tensor> {
        let b = match &self.bias {
            Some(n) => Some(p.get(n)?),
            None => None,
        };
        let w = p.get(&self.weight)?;
        // f16 weights: the input goes f16 too, so that the f16-storage kernel runs.
        let x = if w.dtype() == crate::DType::F16 { &x.to_dtype(crate::DType::F16)? } else { x };
        x.conv2d(w, b, self.stride, Padding::Explicit(self.padding), self.dilation, self.groups)
    }
}

/// nn.Conv3d (weight (Cout, Cin, KD, KH, KW)).
#[derive(Debug, Clone)]
pub struct Conv3d {
    weight: String,
    bias: Option<String>,
    pub stride: [usize; 3],
    pub padding: [usize; 3],
}

impl Conv3d {
    pub fn new(s: &mut Specs, name: &str, cin: usize, cout: usize, kernel: [usize; 3], stride: [usize; 3], bias: bool) -> Conv3d {
        let fan_in = cin * kernel.iter().product::<usize>();
        let weight = s.add(format!("{name}.weight"), vec![cout, cin, kernel[0], kernel[1], kernel[2]], fan_in_bound(fan_in));
        let bias = bias.then(|| s.add(format!("{name}.bias"), vec![cout], fan_in_bound(fan_in)));
        Conv3d { weight, bias, stride, padding: kernel.map(|k| k / 2) }
    }

    pub fn forward(&self, p: &Params, x: &Tensor) -> Result<Tensor> {
        let b = match &self.bias {
            Some(n) => Some(p.get(n)?),
            None => None,
        };
        x.conv3d(p.get(&self.weight)?, b, self.stride, self.padding, [1, 1, 1], 1)
    }
}

/// nn.Linear (weight (out, in)).
#[derive(Debug, Clone)]
pub struct Linear {
    weight: String,
    bias: Option<String>,
}

impl Linear {
    pub fn new(s: &mut Specs, name: &str, cin: usize, cout: usize, bias: bool) -> Linear {
        let weight = s.add(format!("{name}.weight"), vec![cout, cin], fan_in_bound(cin));
        let bias = bias.then(|| s.add(format!("{name}.bias"), vec![cout], fan_in_bound(cin)));
        Linear { weight, bias }
    }
    pub fn forward(&self, p: &Params, x: &Tensor) -> Result<Tensor> {
        let b = match &self.bias {
            Some(n) => Some(p.get(n)?),
            None => None,
        };
        x.linear(p.get(&self.weight)?, b)
    }
}

/// nn.GroupNorm / nn.LayerNorm with affine weight and bias.
#[derive(Debug, Clone)]
pub struct Norm {
    weight: String,
    bias: String,
    /// Some(groups): GroupNorm over (N, C, *); None: LayerNorm over the last dim.
    groups: Option<usize>,
    dim: usize,
    pub eps: f32,
}

impl Norm {
    /// GroupNorm with at most `groups` groups (the largest divisor of `c` not above it).
    pub fn group(s: &mut Specs, name: &str, c: usize, groups: usize) -> Norm {
        let g = (1..=groups.min(c)).rev().find(|g| c.is_multiple_of(*g)).unwrap_or(1);
        Self::make(s, name, c, Some(g))
    }
    /// nn.GroupNorm(groups, c, eps) exactly (groups must divide c; configs are checked before).
    pub fn group_exact(s: &mut Specs, name: &str, c: usize, groups: usize, eps: f32) -> Norm {
        Norm { eps, ..Self::make(s, name, c, Some(groups)) }
    }
    pub fn layer(s: &mut Specs, name: &str, c: usize) -> Norm {
        Self::make(s, name, c, None)
    }
    fn make(s: &mut Specs, name: &str, c: usize, groups: Option<usize>) -> Norm {
        let weight = s.add(format!("{name}.weight"), vec![c], Init::Const(1.0));
        let bias = s.add(format!("{name}.bias"), vec![c], Init::Const(0.0));
        Norm { weight, bias, groups, dim: c, eps: 1e-5 }
    }
    pub fn forward(&self, p: &Params, x: &Tensor) -> Result<Tensor> {
        let (w, b) = (p.get(&self.weight)?, p.get(&self.bias)?);
        match self.groups {
            Some(g) => x.group_norm(g, Some(w), Some(b), self.eps),
            None => x.layer_norm(&[self.dim], Some(w), Some(b), self.eps),
        }
    }
}

/// conv -> GroupNorm -> activation (the BasicConv of the stereo networks, with GroupNorm in place
/// of BatchNorm: the engine trains at batch 1, where batch statistics are the image's own).
#[derive(Debug, Clone)]
pub struct ConvBlock {
    pub conv: Conv2d,
    norm: Option<Norm>,
    act: Act,
}

impl ConvBlock {
    #[allow(clippy::too_many_arguments)]
    pub fn new(s: &mut Specs, name: &str, cin: usize, cout: usize, k: usize, stride: usize, norm_groups: usize, act: Act) -> ConvBlock {
        let conv = Conv2d::with(s, &format!("{name}.conv"), cin, cout, [k, k], stride, 1, false);
        let norm = Some(Norm::group(s, &format!("{name}.norm"), cout, norm_groups));
        ConvBlock { conv, norm, act }
    }
    /// A block of an explicit conv (depthwise, strip kernels) followed by norm and activation.
    pub fn from_conv(s: &mut Specs, name: &str, conv: Conv2d, cout: usize, norm_groups: usize, act: Act) -> ConvBlock {
        ConvBlock { conv, norm: Some(Norm::group(s, &format!("{name}.norm"), cout, norm_groups)), act }
    }
    pub fn forward(&self, p: &Params, x: &Tensor) -> Result<Tensor> {
        let mut y = self.conv.forward(p, x)?;
        if let Some(n) = &self.norm {
            y = n.forward(p, &y)?;
        }
        self.act.apply(y)
    }
}

/// conv3d -> GroupNorm -> activation.
#[derive(Debug, Clone)]
pub struct Conv3dBlock {
    conv: Conv3d,
    norm: Norm,
    act: Act,
}

impl Conv3dBlock {
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        s: &mut Specs,
        name: &str,
        cin: usize,
        cout: usize,
        kernel: [usize; 3],
        stride: [usize; 3],
        norm_groups: usize,
        act: Act,
    ) -> Self {
        let conv = Conv3d::new(s, &format!("{name}.conv"), cin, cout, kernel, stride, false);
        Conv3dBlock { conv, norm: Norm::group(s, &format!("{name}.norm"), cout, norm_groups), act }
    }
    pub fn forward(&self, p: &Params, x: &Tensor) -> Result<Tensor> {
        self.act.apply(self.norm.forward(p, &self.conv.forward(p, x)?)?)
    }
}
