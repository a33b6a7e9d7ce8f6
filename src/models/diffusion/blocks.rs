//! diffusers' building blocks with their state_dict names: ResnetBlock2D, Attention (self, cross,
//! and the VAE's spatial form), BasicTransformerBlock (GEGLU feed-forward), Transformer2DModel,
//! Downsample2D, Upsample2D, and the sinusoidal timestep embedding.
use crate::error::Result;
use crate::nn::{Conv2d, Linear, Norm, Params, Specs};
use crate::tensor::Tensor;

/// diffusers' get_timestep_embedding for `timesteps` (one per batch element), in f32 as PyTorch
/// computes it: exp(-ln(10000) i / (half - shift)) t, then [sin, cos] (or [cos, sin] with flip).
pub fn timestep_embedding(timesteps: &[f32], dim: usize, flip_sin_to_cos: bool, freq_shift: f64) -> Vec<f32> {
    let half = dim / 2;
    let mut out = vec![0.0f32; timesteps.len() * dim];
    for (b, &t) in timesteps.iter().enumerate() {
        for i in 0..half {
            let exponent = -(10000f32.ln()) * i as f32 / (half as f32 - freq_shift as f32);
            let arg = t * exponent.exp();
            let (sin, cos) = (arg.sin(), arg.cos());
            let row = &mut out[b * dim..(b + 1) * dim];
            if flip_sin_to_cos {
                row[i] = cos;
                row[half + i] = sin;
            } else {
                row[i] = sin;
                row[half + i] = cos;
            }
        }
    }
    out
}

/// ResnetBlock2D (time_embedding_norm = "default", SiLU, output_scale_factor 1).
#[derive(Debug, Clone)]
pub struct ResnetBlock {
    norm1: Norm,
    conv1: Conv2d,
    time_emb_proj: Option<Linear>,
    norm2: Norm,
    conv2: Conv2d,
    conv_shortcut: Option<Conv2d>,
}

impl ResnetBlock {
    pub fn new(s: &mut Specs, name: &str, cin: usize, cout: usize, temb: Option<usize>, groups: usize, eps: f32) -> ResnetBlock {
        ResnetBlock {
            norm1: Norm::group_exact(s, &format!("{name}.norm1"), cin, groups, eps),
            conv1: Conv2d::new(s, &format!("{name}.conv1"), cin, cout, 3, 1),
            time_emb_proj: temb.map(|t| Linear::new(s, &format!("{name}.time_emb_proj"), t, cout, true)),
            norm2: Norm::group_exact(s, &format!("{name}.norm2"), cout, groups, eps),
            conv2: Conv2d::new(s, &format!("{name}.conv2"), cout, cout, 3, 1),
            conv_shortcut: (cin != cout).then(|| Conv2d::new(s, &format!("{name}.conv_shortcut"), cin, cout, 1, 1)),
        }
    }

    /// `temb_act`: SiLU of the time embedding (B, T), computed once per U-Net call.
    pub fn forward(&self, p: &Params, x: &Tensor, temb_act: Option<&Tensor>) -> Result<Tensor> {
        let mut h = self.conv1.forward(p, &self.norm1.forward(p, x)?.silu()?)?;
        if let (Some(proj), Some(t)) = (&self.time_emb_proj, temb_act) {
            let e = proj.forward(p, t)?;
            let (b, c) = (e.shape()[0], e.shape()[1]);
            h = h.add(&e.reshape(&[b, c, 1, 1])?)?;
        }
        let h = self.conv2.forward(p, &self.norm2.forward(p, &h)?.silu()?)?;
        let skip = match &self.conv_shortcut {
            Some(c) => c.forward(p, x)?,
            None => x.clone(),
        };
        skip.add(&h)
    }
}

/// diffusers' Attention: q from the input, k and v from the context (or the input), scaled
/// dot-product attention over `heads` heads, then to_out.0.
#[derive(Debug, Clone)]
pub struct Attention {
    to_q: Linear,
    to_k: Linear,
    to_v: Linear,
    to_out: Linear,
    heads: usize,
}

impl Attention {
    pub fn new(s: &mut Specs, name: &str, dim: usize, context_dim: usize, heads: usize, dim_head: usize, qkv_bias: bool) -> Attention {
        let inner = heads * dim_head;
        Attention {
            to_q: Linear::new(s, &format!("{name}.to_q"), dim, inner, qkv_bias),
            to_k: Linear::new(s, &format!("{name}.to_k"), context_dim, inner, qkv_bias),
            to_v: Linear::new(s, &format!("{name}.to_v"), context_dim, inner, qkv_bias),
            to_out: Linear::new(s, &format!("{name}.to_out.0"), inner, dim, true),
            heads,
        }
    }

    /// x (B, L, dim), context (B, Lk, context_dim) or None for self-attention.
    pub fn forward(&self, p: &Params, x: &Tensor, context: Option<&Tensor>) -> Result<Tensor> {
        let ctx = context.unwrap_or(x);
        let heads = |t: Tensor| -> Result<Tensor> {
            let (b, l, c) = (t.shape()[0], t.shape()[1], t.shape()[2]);
            t.reshape(&[b, l, self.heads, c / self.heads])?.permute(&[0, 2, 1, 3])
        };
        let q = heads(self.to_q.forward(p, x)?)?;
        let k = heads(self.to_k.forward(p, ctx)?)?;
        let v = heads(self.to_v.forward(p, ctx)?)?;
        let a = q.scaled_dot_product_attention(&k, &v, None, false, None)?;
        let (b, l) = (x.shape()[0], x.shape()[1]);
        let inner = a.shape()[1] * a.shape()[3];
        self.to_out.forward(p, &a.permute(&[0, 2, 1, 3])?.reshape(&[b, l, inner])?)
    }
}

/// The VAE mid block's attention (diffusers' Attention with group_norm and residual_connection):
/// x (B, C, H, W) + to_out(attention(group_norm(x) as (B, HW, C))).
#[derive(Debug, Clone)]
pub struct SpatialAttention {
    group_norm: Norm,
    attn: Attention,
}

impl SpatialAttention {
    pub fn new(s: &mut Specs, name: &str, c: usize, groups: usize, eps: f32) -> SpatialAttention {
        SpatialAttention {
            group_norm: Norm::group_exact(s, &format!("{name}.group_norm"), c, groups, eps),
            attn: Attention::new(s, name, c, c, 1, c, true),
        }
    }
    pub fn forward(&self, p: &Params, x: &Tensor) -> Result<Tensor> {
        let [b, c, h, w] = crate::ops::dims4("attention", "input", x)?;
        let t = self.group_norm.forward(p, x)?.reshape(&[b, c, h * w])?.transpose(1, 2)?;
        let y = self.attn.forward(p, &t, None)?.transpose(1, 2)?.reshape(&[b, c, h, w])?;
        x.add(&y)
    }
}

/// BasicTransformerBlock: pre-LayerNorm self-attention, cross-attention and GEGLU feed-forward,
/// each residual.
#[derive(Debug, Clone)]
pub struct TransformerBlock {
    norm1: Norm,
    attn1: Attention,
    norm2: Norm,
    attn2: Attention,
    norm3: Norm,
    ff_proj: Linear,
    ff_out: Linear,
    inner: usize,
}

impl TransformerBlock {
    pub fn new(s: &mut Specs, name: &str, dim: usize, context_dim: usize, heads: usize, dim_head: usize) -> TransformerBlock {
        let inner = 4 * dim;
        TransformerBlock {
            norm1: Norm::layer(s, &format!("{name}.norm1"), dim),
            attn1: Attention::new(s, &format!("{name}.attn1"), dim, dim, heads, dim_head, false),
            norm2: Norm::layer(s, &format!("{name}.norm2"), dim),
            attn2: Attention::new(s, &format!("{name}.attn2"), dim, context_dim, heads, dim_head, false),
            norm3: Norm::layer(s, &format!("{name}.norm3"), dim),
            ff_proj: Linear::new(s, &format!("{name}.ff.net.0.proj"), dim, 2 * inner, true),
            ff_out: Linear::new(s, &format!("{name}.ff.net.2"), inner, dim, true),
            inner,
        }
    }
    pub fn forward(&self, p: &Params, x: &Tensor, context: &Tensor) -> Result<Tensor> {
        let h = x.add(&self.attn1.forward(p, &self.norm1.forward(p, x)?, None)?)?;
        let h = h.add(&self.attn2.forward(p, &self.norm2.forward(p, &h)?, Some(context))?)?;
        // GEGLU: the projection's first half times GELU (exact) of its second half.
        let y = self.ff_proj.forward(p, &self.norm3.forward(p, &h)?)?;
        let last = y.rank() as i64 - 1;
        let (a, g) = (y.slice(last, 0, self.inner as i64, 1)?, y.slice(last, self.inner as i64, 2 * self.inner as i64, 1)?);
        h.add(&self.ff_out.forward(p, &a.mul(&g.gelu("none")?)?)?)
    }
}

/// Transformer2DModel's proj_in / proj_out: a Linear on tokens (use_linear_projection) or a
/// 1x1 conv on the image.
#[derive(Debug, Clone)]
enum Proj {
    Linear(Linear),
    Conv(Conv2d),
}

/// Transformer2DModel for continuous inputs: GroupNorm (eps 1e-6), proj_in, transformer blocks,
/// proj_out, plus the input.
#[derive(Debug, Clone)]
pub struct Transformer2d {
    norm: Norm,
    proj_in: Proj,
    blocks: Vec<TransformerBlock>,
    proj_out: Proj,
}

impl Transformer2d {
    #[allow(clippy::too_many_arguments)]
    pub fn new(s: &mut Specs, name: &str, c: usize, heads: usize, layers: usize, context_dim: usize, groups: usize, linear: bool) -> Self {
        let norm = Norm::group_exact(s, &format!("{name}.norm"), c, groups, 1e-6);
        let proj = |s: &mut Specs, part: &str| match linear {
            true => Proj::Linear(Linear::new(s, &format!("{name}.{part}"), c, c, true)),
            false => Proj::Conv(Conv2d::new(s, &format!("{name}.{part}"), c, c, 1, 1)),
        };
        let proj_in = proj(s, "proj_in");
        let blocks = (0..layers)
            .map(|i| TransformerBlock::new(s, &format!("{name}.transformer_blocks.{i}"), c, context_dim, heads, c / heads))
            .collect();
        let proj_out = proj(s, "proj_out");
        Transformer2d { norm, proj_in, blocks, proj_out }
    }
    pub fn forward(&self, p: &Params, x: &Tensor, context: &Tensor) -> Result<Tensor> {
        let [b, c, h, w] = crate::ops::dims4("transformer", "input", x)?;
        let tokens = |t: &Tensor| t.permute(&[0, 2, 3, 1])?.reshape(&[b, h * w, c]);
        let image = |t: &Tensor| t.reshape(&[b, h, w, c])?.permute(&[0, 3, 1, 2]);
        let n = self.norm.forward(p, x)?;
        let mut t = match &self.proj_in {
            Proj::Linear(l) => l.forward(p, &tokens(&n)?)?,
            Proj::Conv(conv) => tokens(&conv.forward(p, &n)?)?,
        };
        for blk in &self.blocks {
            t = blk.forward(p, &t, context)?;
        }
        let y = match &self.proj_out {
            Proj::Linear(l) => image(&l.forward(p, &t)?)?,
            Proj::Conv(conv) => conv.forward(p, &image(&t)?)?,
        };
        x.add(&y)
    }
}

/// Downsample2D with a conv: stride 2 with `padding` (the VAE's padding 0 pads right and bottom by 1 first).
#[derive(Debug, Clone)]
pub struct Downsample {
    conv: Conv2d,
    pad_first: bool,
}

impl Downsample {
    pub fn new(s: &mut Specs, name: &str, c: usize, padding: usize) -> Downsample {
        let mut conv = Conv2d::new(s, &format!("{name}.conv"), c, c, 3, 2);
        conv.padding = [padding; 2];
        Downsample { conv, pad_first: padding == 0 }
    }
    pub fn forward(&self, p: &Params, x: &Tensor) -> Result<Tensor> {
        if self.pad_first {
            return self.conv.forward(p, &x.pad(&[0, 1, 0, 1], crate::ops::PadMode::Constant, 0.0)?);
        }
        self.conv.forward(p, x)
    }
}

/// Upsample2D with a conv: nearest x2 (or to `size`), then a 3x3 conv.
#[derive(Debug, Clone)]
pub struct Upsample {
    conv: Conv2d,
}

impl Upsample {
    pub fn new(s: &mut Specs, name: &str, c: usize) -> Upsample {
        Upsample { conv: Conv2d::new(s, &format!("{name}.conv"), c, c, 3, 1) }
    }
    pub fn forward(&self, p: &Params, x: &Tensor, size: Option<&[usize]>) -> Result<Tensor> {
        let up = match size {
            Some(sz) => x.interpolate(Some(sz), None, "nearest", None)?,
            None => x.interpolate(None, Some(&[2.0, 2.0]), "nearest", None)?,
        };
        self.conv.forward(p, &up)
    }
}
