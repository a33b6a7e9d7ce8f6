//! AutoencoderTiny (TAESD): convs, ReLU and nearest upsampling, ~1 M parameters per side.
//! Layer names follow diffusers' nn.Sequential indices (`encoder.layers.<i>`), activations and
//! upsampling included in the count.
use super::config::TinyVaeConfig;
use crate::error::{shape_err, Result};
use crate::nn::{Conv2d, Params, Specs};
use crate::tensor::Tensor;

/// AutoencoderTinyBlock: relu(conv(relu(conv(relu(conv(x))))) + skip(x)).
struct TinyBlock {
    convs: [Conv2d; 3],
    skip: Option<Conv2d>,
}

impl TinyBlock {
    fn new(s: &mut Specs, name: &str, cin: usize, cout: usize) -> TinyBlock {
        let convs = [
            Conv2d::new(s, &format!("{name}.conv.0"), cin, cout, 3, 1),
            Conv2d::new(s, &format!("{name}.conv.2"), cout, cout, 3, 1),
            Conv2d::new(s, &format!("{name}.conv.4"), cout, cout, 3, 1),
        ];
        let skip = (cin != cout).then(|| Conv2d::with(s, &format!("{name}.skip"), cin, cout, [1, 1], 1, 1, false));
        TinyBlock { convs, skip }
    }
    fn forward(&self, p: &Params, x: &Tensor) -> Result<Tensor> {
        let [a, b, c] = &self.convs;
        let y = c.forward(p, &b.forward(p, &a.forward(p, x)?.relu()?)?.relu()?)?;
        let s = match &self.skip {
            Some(k) => k.forward(p, x)?,
            None => x.clone(),
        };
        y.add(&s)?.relu()
    }
}

enum Layer {
    Conv(Conv2d),
    Block(Box<TinyBlock>),
    Relu,
    Upsample(usize),
}

fn run(layers: &[Layer], p: &Params, mut x: Tensor) -> Result<Tensor> {
    for l in layers {
        x = match l {
            Layer::Conv(c) => c.forward(p, &x)?,
            Layer::Block(b) => b.forward(p, &x)?,
            Layer::Relu => x.relu()?,
            Layer::Upsample(f) => x.interpolate(None, Some(&[*f as f64, *f as f64]), "nearest", None)?,
        };
    }
    Ok(x)
}

pub struct TinyVae {
    pub config: TinyVaeConfig,
    pub specs: Specs,
    encoder: Vec<Layer>,
    decoder: Vec<Layer>,
}

impl TinyVae {
    pub fn new(config: TinyVaeConfig) -> TinyVae {
        let mut s = Specs::default();
        let c = &config;
        let mut encoder = Vec::new();
        let name = |i: usize| format!("encoder.layers.{i}");
        for (i, &nb) in c.num_encoder_blocks.iter().enumerate() {
            let ch = c.encoder_block_out_channels[i];
            let conv = match i {
                0 => Conv2d::new(&mut s, &name(encoder.len()), c.in_channels, ch, 3, 1),
                _ => Conv2d::with(&mut s, &name(encoder.len()), ch, ch, [3, 3], 2, 1, false),
            };
            encoder.push(Layer::Conv(conv));
            for _ in 0..nb {
                encoder.push(Layer::Block(Box::new(TinyBlock::new(&mut s, &name(encoder.len()), ch, ch))));
            }
        }
        let last = *c.encoder_block_out_channels.last().expect("checked non-empty");
        encoder.push(Layer::Conv(Conv2d::new(&mut s, &name(encoder.len()), last, c.latent_channels, 3, 1)));

        let name = |i: usize| format!("decoder.layers.{i}");
        let d = &c.decoder_block_out_channels;
        let mut decoder = vec![Layer::Conv(Conv2d::new(&mut s, &name(0), c.latent_channels, d[0], 3, 1)), Layer::Relu];
        let n = c.num_decoder_blocks.len();
        for (i, &nb) in c.num_decoder_blocks.iter().enumerate() {
            let ch = d[i];
            for _ in 0..nb {
                decoder.push(Layer::Block(Box::new(TinyBlock::new(&mut s, &name(decoder.len()), ch, ch))));
            }
            let last = i + 1 == n;
            if !last {
                decoder.push(Layer::Upsample(c.upsampling_scaling_factor));
            }
            let cout = if last { c.out_channels } else { ch };
            decoder.push(Layer::Conv(Conv2d::with(&mut s, &name(decoder.len()), ch, cout, [3, 3], 1, 1, last)));
        }
        TinyVae { config, specs: s, encoder, decoder }
    }

    /// Latents of `sample` (B, in_channels, H, W) in [-1, 1] (the encoder sees (x + 1) / 2).
    pub fn encode(&self, p: &Params, sample: &Tensor) -> Result<Tensor> {
        let [_, c, _, _] = crate::ops::dims4("tiny-vae-encode", "sample", sample)?;
        if c != self.config.in_channels {
            return shape_err(
                "tiny-vae-encode",
                format!("sample must have {} channels, got {:?}", self.config.in_channels, sample.shape()),
            );
        }
        run(&self.encoder, p, sample.add_scalar(1.0)?.mul_scalar(0.5)?)
    }

    /// The image of `latents` in [-1, 1]: latents soft-clamped by 3 tanh(z / 3), decoded, 2 y - 1.
    pub fn decode(&self, p: &Params, latents: &Tensor) -> Result<Tensor> {
        let [_, c, _, _] = crate::ops::dims4("tiny-vae-decode", "sample", latents)?;
        if c != self.config.latent_channels {
            return shape_err(
                "tiny-vae-decode",
                format!("latents must have {} channels, got {:?}", self.config.latent_channels, latents.shape()),
            );
        }
        let z = latents.mul_scalar(1.0 / 3.0)?.tanh()?.mul_scalar(3.0)?;
        run(&self.decoder, p, z)?.mul_scalar(2.0)?.add_scalar(-1.0)
    }
}
