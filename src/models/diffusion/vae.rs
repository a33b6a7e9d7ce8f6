//! AutoencoderKL (SD's VAE): the encoder to the latent distribution's mean, and the decoder.
//! Scaling by `scaling_factor` is the caller's (as in diffusers, where pipelines apply it).
use super::blocks::{Downsample, ResnetBlock, SpatialAttention, Upsample};
use super::config::VaeConfig;
use crate::error::{shape_err, Result};
use crate::nn::{Conv2d, Norm, Params, Specs};
use crate::tensor::Tensor;

/// UNetMidBlock2D without a time embedding: resnet, attention, resnet.
struct Mid {
    r0: ResnetBlock,
    attn: Option<SpatialAttention>,
    r1: ResnetBlock,
}

impl Mid {
    fn new(s: &mut Specs, name: &str, c: usize, g: usize, attn: bool) -> Mid {
        Mid {
            r0: ResnetBlock::new(s, &format!("{name}.resnets.0"), c, c, None, g, 1e-6),
            attn: attn.then(|| SpatialAttention::new(s, &format!("{name}.attentions.0"), c, g, 1e-6)),
            r1: ResnetBlock::new(s, &format!("{name}.resnets.1"), c, c, None, g, 1e-6),
        }
    }
    fn forward(&self, p: &Params, x: &Tensor) -> Result<Tensor> {
        let mut x = self.r0.forward(p, x, None)?;
        if let Some(a) = &self.attn {
            x = a.forward(p, &x)?;
        }
        self.r1.forward(p, &x, None)
    }
}

/// diffusers' VAE tiling (`enable_tiling`): images are encoded in overlapping tiles of
/// `sample` pixels (latents decoded in tiles of sample / 2^(blocks - 1)), neighbours blended
/// linearly over `overlap` of a tile. diffusers' defaults: sample = config.sample_size, overlap 0.25.
/// Tiles keep every activation under the device's binding limit (128 MiB on lavapipe: an SD VAE
/// decode at 512 x 512 has 256 x 512 x 512 activations, 256 MiB).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tiling {
    pub sample: usize,
    pub overlap: f64,
}

/// diffusers' blend_v / blend_h: the first `extent` rows (or columns) of `b` fade in from the last
/// ones of `a`, with weights y / extent.
fn blend(a: &Tensor, b: &Tensor, extent: usize, dim: usize) -> Result<Tensor> {
    let e = extent.min(a.shape()[dim]).min(b.shape()[dim]);
    if e == 0 {
        return Ok(b.clone());
    }
    let mut shape = vec![1usize; 4];
    shape[dim] = e;
    let r: Vec<f32> = (0..e).map(|y| (y as f64 / e as f64) as f32).collect();
    let inv: Vec<f32> = (0..e).map(|y| (1.0 - y as f64 / e as f64) as f32).collect();
    let dev = b.device();
    let (r, inv) = (Tensor::from_slice(dev, &r, &shape)?, Tensor::from_slice(dev, &inv, &shape)?);
    let (d, n) = (dim as i64, a.shape()[dim] as i64);
    let top = a.slice(d, n - e as i64, n, 1)?.mul(&inv)?.add(&b.slice(d, 0, e as i64, 1)?.mul(&r)?)?;
    Tensor::cat(&[top, b.slice(d, e as i64, b.shape()[dim] as i64, 1)?], d)
}

/// diffusers' tiled encode / decode: `f` maps input tiles of `tile_in` to output tiles of
/// `tile_out`; tiles start every tile_in (1 - overlap), are blended over tile_out overlap and cut
/// to tile_out (1 - overlap).
fn tiled(x: &Tensor, tile_in: usize, tile_out: usize, overlap: f64, f: impl Fn(&Tensor) -> Result<Tensor>) -> Result<Tensor> {
    let step = ((tile_in as f64 * (1.0 - overlap)) as usize).max(1);
    let extent = (tile_out as f64 * overlap) as usize;
    let limit = tile_out - extent;
    let (h, w) = (x.shape()[2], x.shape()[3]);
    let mut rows: Vec<Vec<Tensor>> = Vec::new();
    for i in (0..h).step_by(step) {
        let mut row: Vec<Tensor> = Vec::new();
        for j in (0..w).step_by(step) {
            let t = x.slice(2, i as i64, (i + tile_in) as i64, 1)?.slice(3, j as i64, (j + tile_in) as i64, 1)?;
            let mut t = f(&t)?;
            if let Some(up) = rows.last() {
                t = blend(&up[row.len()], &t, extent, 2)?;
            }
            if let Some(left) = row.last() {
                t = blend(left, &t, extent, 3)?;
            }
            row.push(t);
        }
        rows.push(row);
    }
    let cut = |t: &Tensor| t.slice(2, 0, limit as i64, 1)?.slice(3, 0, limit as i64, 1);
    let rows = rows.iter().map(|r| Tensor::cat(&r.iter().map(cut).collect::<Result<Vec<_>>>()?, 3)).collect::<Result<Vec<_>>>()?;
    Tensor::cat(&rows, 2)
}

pub struct Vae {
    pub config: VaeConfig,
    /// Tile encode / decode when set and the input is larger than a tile (diffusers' use_tiling).
    pub tiling: Option<Tiling>,
    pub specs: Specs,
    enc_in: Conv2d,
    enc_down: Vec<(Vec<ResnetBlock>, Option<Downsample>)>,
    enc_mid: Mid,
    enc_norm: Norm,
    enc_out: Conv2d,
    quant: Option<Conv2d>,
    post_quant: Option<Conv2d>,
    dec_in: Conv2d,
    dec_mid: Mid,
    dec_up: Vec<(Vec<ResnetBlock>, Option<Upsample>)>,
    dec_norm: Norm,
    dec_out: Conv2d,
}

impl Vae {
    pub fn new(config: VaeConfig) -> Vae {
        let mut s = Specs::default();
        let c = &config;
        let (g, boc, n, lat) = (c.norm_num_groups, &c.block_out_channels, c.block_out_channels.len(), c.latent_channels);
        let enc_in = Conv2d::new(&mut s, "encoder.conv_in", c.in_channels, boc[0], 3, 1);
        let mut enc_down = Vec::new();
        let mut out_ch = boc[0];
        for (i, &ch) in boc.iter().enumerate() {
            let in_ch = out_ch;
            out_ch = ch;
            let name = format!("encoder.down_blocks.{i}");
            let res = (0..c.layers_per_block)
                .map(|j| {
                    ResnetBlock::new(&mut s, &format!("{name}.resnets.{j}"), if j == 0 { in_ch } else { out_ch }, out_ch, None, g, 1e-6)
                })
                .collect();
            let down = (i + 1 < n).then(|| Downsample::new(&mut s, &format!("{name}.downsamplers.0"), out_ch, 0));
            enc_down.push((res, down));
        }
        let top = boc[n - 1];
        let enc_mid = Mid::new(&mut s, "encoder.mid_block", top, g, c.mid_block_add_attention);
        let enc_norm = Norm::group_exact(&mut s, "encoder.conv_norm_out", top, g, 1e-6);
        let enc_out = Conv2d::new(&mut s, "encoder.conv_out", top, 2 * lat, 3, 1);
        let quant = c.use_quant_conv.then(|| Conv2d::new(&mut s, "quant_conv", 2 * lat, 2 * lat, 1, 1));
        let post_quant = c.use_post_quant_conv.then(|| Conv2d::new(&mut s, "post_quant_conv", lat, lat, 1, 1));
        let dec_in = Conv2d::new(&mut s, "decoder.conv_in", lat, top, 3, 1);
        let dec_mid = Mid::new(&mut s, "decoder.mid_block", top, g, c.mid_block_add_attention);
        let rev: Vec<usize> = boc.iter().rev().copied().collect();
        let mut dec_up = Vec::new();
        let mut out_ch = rev[0];
        for (i, &ch) in rev.iter().enumerate() {
            let prev = out_ch;
            out_ch = ch;
            let name = format!("decoder.up_blocks.{i}");
            let res = (0..c.layers_per_block + 1)
                .map(|j| {
                    ResnetBlock::new(&mut s, &format!("{name}.resnets.{j}"), if j == 0 { prev } else { out_ch }, out_ch, None, g, 1e-6)
                })
                .collect();
            let up = (i + 1 < n).then(|| Upsample::new(&mut s, &format!("{name}.upsamplers.0"), out_ch));
            dec_up.push((res, up));
        }
        let dec_norm = Norm::group_exact(&mut s, "decoder.conv_norm_out", boc[0], g, 1e-6);
        let dec_out = Conv2d::new(&mut s, "decoder.conv_out", boc[0], c.out_channels, 3, 1);
        Vae {
            config,
            tiling: None,
            specs: s,
            enc_in,
            enc_down,
            enc_mid,
            enc_norm,
            enc_out,
            quant,
            post_quant,
            dec_in,
            dec_mid,
            dec_up,
            dec_norm,
            dec_out,
        }
    }

    /// The mean of the latent distribution of `sample` (B, in_channels, H, W), H and W multiples of
    /// 2^(blocks - 1): (B, latent_channels, H / 2^(blocks - 1), W / 2^(blocks - 1)), unscaled.
    pub fn encode(&self, p: &Params, sample: &Tensor) -> Result<Tensor> {
        let [_, c, h, w] = crate::ops::dims4("vae-encode", "sample", sample)?;
        let f = 1usize << (self.config.block_out_channels.len() - 1);
        if c != self.config.in_channels || !h.is_multiple_of(f) || !w.is_multiple_of(f) {
            return shape_err(
                "vae-encode",
                format!("sample must have {} channels and H, W multiples of {f}, got {:?}", self.config.in_channels, sample.shape()),
            );
        }
        let moments = match self.tiling {
            Some(t) if h > t.sample || w > t.sample => tiled(sample, t.sample, t.sample / f, t.overlap, |x| self.moments(p, x))?,
            _ => self.moments(p, sample)?,
        };
        // The first half of the channels is the mean, the second the log-variance.
        moments.slice(1, 0, self.config.latent_channels as i64, 1)
    }

    /// The encoder and quant_conv: (B, 2 latent_channels, h, w).
    fn moments(&self, p: &Params, sample: &Tensor) -> Result<Tensor> {
        let mut x = self.enc_in.forward(p, sample)?;
        for (res, down) in &self.enc_down {
            for r in res {
                x = r.forward(p, &x, None)?;
            }
            if let Some(d) = down {
                x = d.forward(p, &x)?;
            }
        }
        x = self.enc_mid.forward(p, &x)?;
        x = self.enc_out.forward(p, &self.enc_norm.forward(p, &x)?.silu()?)?;
        match &self.quant {
            Some(q) => q.forward(p, &x),
            None => Ok(x),
        }
    }

    /// The image of latents `z` (B, latent_channels, h, w), unscaled: (B, out_channels, h f, w f).
    pub fn decode(&self, p: &Params, z: &Tensor) -> Result<Tensor> {
        let [_, c, h, w] = crate::ops::dims4("vae-decode", "sample", z)?;
        if c != self.config.latent_channels {
            return shape_err("vae-decode", format!("latents must have {} channels, got {:?}", self.config.latent_channels, z.shape()));
        }
        let f = 1usize << (self.config.block_out_channels.len() - 1);
        match self.tiling {
            Some(t) if h > t.sample / f || w > t.sample / f => tiled(z, t.sample / f, t.sample, t.overlap, |x| self.decode_tile(p, x)),
            _ => self.decode_tile(p, z),
        }
    }

    fn decode_tile(&self, p: &Params, z: &Tensor) -> Result<Tensor> {
        let mut x = match &self.post_quant {
            Some(q) => q.forward(p, z)?,
            None => z.clone(),
        };
        x = self.dec_mid.forward(p, &self.dec_in.forward(p, &x)?)?;
        for (res, up) in &self.dec_up {
            for r in res {
                x = r.forward(p, &x, None)?;
            }
            if let Some(u) = up {
                x = u.forward(p, &x, None)?;
            }
        }
        self.dec_out.forward(p, &self.dec_norm.forward(p, &x)?.silu()?)
    }
}
