//! UNet2DConditionModel (SD 1.x / 2.x): conv_in, sinusoidal timestep embedding and its MLP,
//! CrossAttn / plain down blocks with skips, the cross-attention mid block, up blocks, conv_out.
use super::blocks::{timestep_embedding, Downsample, ResnetBlock, Transformer2d, Upsample};
use super::config::UNetConfig;
use crate::error::{shape_err, Result};
use crate::nn::{checkpoint_block, Conv2d, Linear, Norm, Params, Specs};
use crate::tensor::Tensor;

struct Block {
    name: String,
    resnets: Vec<ResnetBlock>,
    attentions: Vec<Transformer2d>,
    down: Option<Downsample>,
    up: Option<Upsample>,
}

pub struct UNet {
    pub config: UNetConfig,
    /// Recompute each resnet and transformer in the backward instead of keeping its activations
    /// (torch's gradient checkpointing; a submission per block in the backward).
    pub checkpoint: bool,
    pub specs: Specs,
    conv_in: Conv2d,
    time_1: Linear,
    time_2: Linear,
    down: Vec<Block>,
    mid: Block,
    up: Vec<Block>,
    norm_out: Norm,
    conv_out: Conv2d,
}

impl UNet {
    pub fn new(config: UNetConfig) -> UNet {
        let mut s = Specs::default();
        let c = &config;
        let (g, eps) = (c.norm_num_groups, c.norm_eps as f32);
        let boc = &c.block_out_channels;
        let n = boc.len();
        let temb = c.time_embed_dim;
        let conv_in = Conv2d::new(&mut s, "conv_in", c.in_channels, boc[0], c.conv_in_kernel, 1);
        let time_1 = Linear::new(&mut s, "time_embedding.linear_1", boc[0], temb, true);
        let time_2 = Linear::new(&mut s, "time_embedding.linear_2", temb, temb, true);
        let tf = |s: &mut Specs, name: String, ch: usize, i: usize| {
            Transformer2d::new(
                s,
                &name,
                ch,
                c.heads[i],
                c.transformer_layers_per_block[i],
                c.cross_attention_dim[i],
                g,
                c.use_linear_projection,
            )
        };
        let mut down = Vec::new();
        let mut out_ch = boc[0];
        for (i, &ch) in boc.iter().enumerate() {
            let in_ch = out_ch;
            out_ch = ch;
            let name = format!("down_blocks.{i}");
            let mut b = Block { name: name.clone(), resnets: Vec::new(), attentions: Vec::new(), down: None, up: None };
            for j in 0..c.layers_per_block[i] {
                let cin = if j == 0 { in_ch } else { out_ch };
                b.resnets.push(ResnetBlock::new(&mut s, &format!("{name}.resnets.{j}"), cin, out_ch, Some(temb), g, eps));
                if c.down_attn[i] {
                    b.attentions.push(tf(&mut s, format!("{name}.attentions.{j}"), out_ch, i));
                }
            }
            if i + 1 < n {
                b.down = Some(Downsample::new(&mut s, &format!("{name}.downsamplers.0"), out_ch, c.downsample_padding));
            }
            down.push(b);
        }
        let top = boc[n - 1];
        let mid = Block {
            name: "mid_block".into(),
            resnets: (0..2).map(|j| ResnetBlock::new(&mut s, &format!("mid_block.resnets.{j}"), top, top, Some(temb), g, eps)).collect(),
            attentions: vec![tf(&mut s, "mid_block.attentions.0".into(), top, n - 1)],
            down: None,
            up: None,
        };
        let mut up = Vec::new();
        let rev: Vec<usize> = boc.iter().rev().copied().collect();
        let mut out_ch = rev[0];
        for (i, &ch) in rev.iter().enumerate() {
            let prev = out_ch;
            out_ch = ch;
            let in_ch = rev[(i + 1).min(n - 1)];
            let bi = n - 1 - i; // the matching down block's config index
            let name = format!("up_blocks.{i}");
            let layers = c.layers_per_block[bi] + 1;
            let mut b = Block { name: name.clone(), resnets: Vec::new(), attentions: Vec::new(), down: None, up: None };
            for j in 0..layers {
                let skip = if j == layers - 1 { in_ch } else { out_ch };
                let cin = if j == 0 { prev } else { out_ch };
                b.resnets.push(ResnetBlock::new(&mut s, &format!("{name}.resnets.{j}"), cin + skip, out_ch, Some(temb), g, eps));
                if c.up_attn[i] {
                    b.attentions.push(tf(&mut s, format!("{name}.attentions.{j}"), out_ch, bi));
                }
            }
            if i + 1 < n {
                b.up = Some(Upsample::new(&mut s, &format!("{name}.upsamplers.0"), out_ch));
            }
            up.push(b);
        }
        let norm_out = Norm::group_exact(&mut s, "conv_norm_out", boc[0], g, eps);
        let conv_out = Conv2d::new(&mut s, "conv_out", boc[0], c.out_channels, c.conv_out_kernel, 1);
        UNet { config, checkpoint: false, specs: s, conv_in, time_1, time_2, down, mid, up, norm_out, conv_out }
    }

    /// The predicted output for `sample` (B, in_channels, H, W) at `timestep` (one value, or one per
    /// batch element) with `encoder_hidden_states` (B, L, cross_attention_dim).
    pub fn forward(&self, p: &Params, sample: &Tensor, timestep: &[f32], encoder_hidden_states: &Tensor) -> Result<Tensor> {
        let op = "unet";
        let c = &self.config;
        let [b, cin, h, w] = crate::ops::dims4(op, "sample", sample)?;
        if cin != c.in_channels {
            return shape_err(op, format!("sample has {cin} channels, the config's in_channels is {}", c.in_channels));
        }
        let ctx = encoder_hidden_states;
        if ctx.rank() != 3 || ctx.shape()[0] != b || c.cross_attention_dim.iter().any(|&d| d != ctx.shape()[2]) {
            return shape_err(
                op,
                format!("encoder_hidden_states must be (B = {b}, L, {}), got {:?}", c.cross_attention_dim[0], ctx.shape()),
            );
        }
        let ts: Vec<f32> = match timestep.len() {
            1 => vec![timestep[0]; b],
            n if n == b => timestep.to_vec(),
            n => return shape_err(op, format!("timestep has {n} values for a batch of {b} (give 1 or {b})")),
        };
        let boc = &c.block_out_channels;
        let emb = Tensor::from_slice(sample.device(), &timestep_embedding(&ts, boc[0], c.flip_sin_to_cos, c.freq_shift), &[b, boc[0]])?;
        let temb = self.time_2.forward(p, &self.time_1.forward(p, &emb)?.silu()?)?;
        let temb = temb.silu()?; // every resnet applies SiLU before its projection
                                 // diffusers interpolates to the skip's size when H or W is not a multiple of 2^(blocks - 1).
        let factor = 1usize << (boc.len() - 1);
        let odd_size = !h.is_multiple_of(factor) || !w.is_multiple_of(factor);

        let mut x = if c.center_input_sample { sample.mul_scalar(2.0)?.add_scalar(-1.0)? } else { sample.clone() };
        x = self.conv_in.forward(p, &x)?;
        let mut skips = vec![x.clone()];
        for blk in &self.down {
            for j in 0..blk.resnets.len() {
                x = self.resnet(p, blk, j, &x, &temb)?;
                if j < blk.attentions.len() {
                    x = self.attention(p, blk, j, &x, ctx)?;
                }
                skips.push(x.clone());
            }
            if let Some(d) = &blk.down {
                x = d.forward(p, &x)?;
                skips.push(x.clone());
            }
        }
        x = self.resnet(p, &self.mid, 0, &x, &temb)?;
        x = self.attention(p, &self.mid, 0, &x, ctx)?;
        x = self.resnet(p, &self.mid, 1, &x, &temb)?;
        for blk in &self.up {
            for j in 0..blk.resnets.len() {
                let skip = skips.pop().expect("a skip per up resnet");
                x = self.resnet(p, blk, j, &Tensor::cat(&[x, skip], 1)?, &temb)?;
                if j < blk.attentions.len() {
                    x = self.attention(p, blk, j, &x, ctx)?;
                }
            }
            if let Some(u) = &blk.up {
                let size = skips.last().map(|t| t.shape()[2..].to_vec());
                x = u.forward(p, &x, if odd_size { size.as_deref() } else { None })?;
            }
        }
        let x = self.norm_out.forward(p, &x)?.silu()?;
        self.conv_out.forward(p, &x)
    }

    fn resnet(&self, p: &Params, blk: &Block, j: usize, x: &Tensor, temb: &Tensor) -> Result<Tensor> {
        if !self.checkpoint {
            return blk.resnets[j].forward(p, x, Some(temb));
        }
        let r = blk.resnets[j].clone();
        checkpoint_block(p, &format!("{}.resnets.{j}.", blk.name), &[x.clone(), temb.clone()], move |p, t| r.forward(p, &t[0], Some(&t[1])))
    }

    fn attention(&self, p: &Params, blk: &Block, j: usize, x: &Tensor, ctx: &Tensor) -> Result<Tensor> {
        if !self.checkpoint {
            return blk.attentions[j].forward(p, x, ctx);
        }
        let a = blk.attentions[j].clone();
        checkpoint_block(p, &format!("{}.attentions.{j}.", blk.name), &[x.clone(), ctx.clone()], move |p, t| a.forward(p, &t[0], &t[1]))
    }
}
