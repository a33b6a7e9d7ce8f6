//! GeoStereo's normal branch (paper section 3.4): a latent-diffusion U-Net with x0 prediction
//! conditioned on the latents of the left image, N_init (D2N of the stereo disparity) and the
//! right image warped into the left view, concatenated to the noisy normal latent (conv_in of
//! 4 x latent channels). Normals go through the VAE as 3-channel images in [-1, 1]; the decoded
//! map is L2-normalized.
use super::{Ddim, TinyVae, UNet, Vae};
use crate::error::{shape_err, Result};
use crate::nn::{loss, Params};
use crate::tensor::Tensor;

/// The autoencoder of the branch: SD's VAE or the tiny one.
pub enum Autoencoder {
    Kl(Box<Vae>),
    Tiny(Box<TinyVae>),
}

impl Autoencoder {
    /// Latents of an image in [-1, 1], scaled for the U-Net (the VAE's mean times scaling_factor;
    /// TAESD's latents as they are, its scaling_factor being 1).
    pub fn encode(&self, p: &Params, x: &Tensor) -> Result<Tensor> {
        match self {
            Autoencoder::Kl(v) => v.encode(p, x)?.mul_scalar(v.config.scaling_factor as f32),
            Autoencoder::Tiny(v) => v.encode(p, x)?.mul_scalar(v.config.scaling_factor as f32),
        }
    }
    pub fn decode(&self, p: &Params, z: &Tensor) -> Result<Tensor> {
        match self {
            Autoencoder::Kl(v) => v.decode(p, &z.mul_scalar(1.0 / v.config.scaling_factor as f32)?),
            Autoencoder::Tiny(v) => v.decode(p, &z.mul_scalar(1.0 / v.config.scaling_factor as f32)?),
        }
    }
    pub fn latent_channels(&self) -> usize {
        match self {
            Autoencoder::Kl(v) => v.config.latent_channels,
            Autoencoder::Tiny(v) => v.config.latent_channels,
        }
    }
}

/// x / max(||x||_2 over dim 1, eps) (F.normalize(x, dim=1)).
pub fn l2_normalize(x: &Tensor, eps: f32) -> Result<Tensor> {
    let n = x.pow_scalar(2.0)?.sum_dims(&[1], true)?.sqrt()?.clamp(Some(eps), None)?;
    x.div(&n)
}

/// The geometric inputs of the normal branch from a disparity (B, 1, H, W) (clamped at 0): N_init,
/// D2N of the disparity, and the right image warped into the left view. Differentiable in the
/// disparity, which is how the normal loss reaches the stereo branch in the joint stage.
pub fn geometry(right: &Tensor, disparity: &Tensor, max_disp: f32) -> Result<(Tensor, Tensor)> {
    let d = disparity.clamp(Some(0.0), None)?;
    Ok((d.d2n(max_disp, 1e-3, 3)?, right.warp_right_to_left(&d)?.0))
}

/// Standard normal noise of `shape` from a seeded generator (reproducible sampling and training).
pub fn gaussian(dev: &crate::Device, shape: &[usize], seed: u64) -> Result<Tensor> {
    let mut r = crate::data::texture::Rng::new(seed);
    let n: usize = shape.iter().product();
    Tensor::from_slice(dev, &(0..n).map(|_| r.normal()).collect::<Vec<_>>(), shape)
}

pub struct NormalBranch {
    pub unet: UNet,
    pub vae: Autoencoder,
    pub scheduler: Ddim,
}

/// Parameters of the branch: the U-Net's and the autoencoder's, each under their own names.
pub struct NormalParams {
    pub unet: Params,
    pub vae: Params,
}

impl NormalBranch {
    pub fn new(unet: UNet, vae: Autoencoder, scheduler: Ddim) -> Result<NormalBranch> {
        let c = vae.latent_channels();
        if unet.config.in_channels != 4 * c || unet.config.out_channels != c {
            return shape_err(
                "normal branch",
                format!(
                    "the U-Net must take 4 x {c} latent channels and give {c} (widen conv_in), got {} -> {}",
                    unet.config.in_channels, unet.config.out_channels
                ),
            );
        }
        Ok(NormalBranch { unet, vae, scheduler })
    }

    /// The cross-attention context: GeoStereo has no text, so one zero token (as Marigold's empty
    /// prompt is one fixed embedding).
    pub fn context(&self, dev: &crate::Device, batch: usize) -> Result<Tensor> {
        Tensor::zeros(dev, &[batch, 1, self.unet.config.cross_attention_dim[0]])
    }

    /// The conditioning latents [left, N_init, I_{r->l}] of the left image and the warped right
    /// image ((B, 3, H, W) in [0, 1]) and N_init ((B, 3, H, W) unit normals).
    pub fn condition(&self, p: &NormalParams, left: &Tensor, n_init: &Tensor, warped: &Tensor) -> Result<Tensor> {
        let img = |x: &Tensor| x.mul_scalar(2.0)?.add_scalar(-1.0);
        let l = self.vae.encode(&p.vae, &img(left)?)?;
        let n = self.vae.encode(&p.vae, n_init)?;
        let w = self.vae.encode(&p.vae, &img(warped)?)?;
        Tensor::cat(&[l, n, w], 1)
    }

    /// The U-Net's output for the noisy normal latent `x_t` at `t` under `cond`.
    pub fn denoise(&self, p: &NormalParams, x_t: &Tensor, t: f32, cond: &Tensor, context: &Tensor) -> Result<Tensor> {
        self.unet.forward(&p.unet, &Tensor::cat(&[x_t.clone(), cond.clone()], 1)?, &[t], context)
    }

    /// The latent x0 loss of the paper (eq. 9): || x0 - mu(x_t, t, cond) ||^2 with
    /// x_t = sqrt(a_t) x0 + sqrt(1 - a_t) noise, for a U-Net that predicts x0 (prediction_type sample).
    pub fn x0_loss(&self, p: &NormalParams, x0: &Tensor, noise: &Tensor, t: usize, cond: &Tensor, context: &Tensor) -> Result<Tensor> {
        let a = self.scheduler.alphas_cumprod[t.min(self.scheduler.num_train_timesteps - 1)];
        let x_t = x0.mul_scalar(a.sqrt())?.add(&noise.mul_scalar((1.0 - a).sqrt())?)?;
        loss::mse_loss(&self.denoise(p, &x_t, t as f32, cond, context)?, x0)
    }

    /// The branch at inference: N_init and the warp from `disparity`, the conditioning latents,
    /// DDIM sampling from noise seeded by `seed` over `steps` steps. Returns (normals, N_init).
    pub fn predict(
        &self,
        p: &NormalParams,
        [left, right, disparity]: [&Tensor; 3],
        max_disp: f32,
        steps: usize,
        seed: u64,
    ) -> Result<(Tensor, Tensor)> {
        let (n_init, warped) = geometry(right, disparity, max_disp)?;
        let cond = self.condition(p, left, &n_init, &warped)?;
        let [b, c, h, w] = crate::ops::dims4("normal branch", "conditioning latents", &cond)?;
        let x_t = gaussian(cond.device(), &[b, c / 3, h, w], seed)?;
        Ok((self.sample(p, &x_t, &cond, &self.context(cond.device(), b)?, steps)?, n_init))
    }

    /// DDIM sampling from `x_t` (noise, or zeros for the single x0 step of E2E-FT) over `steps`
    /// steps, then decoding: unit normals (B, 3, H, W).
    pub fn sample(&self, p: &NormalParams, x_t: &Tensor, cond: &Tensor, context: &Tensor, steps: usize) -> Result<Tensor> {
        let mut x = x_t.clone();
        for t in self.scheduler.timesteps(steps)? {
            let out = self.denoise(p, &x, t as f32, cond, context)?;
            x = self.scheduler.step(&out, t, &x, steps)?.0;
        }
        l2_normalize(&self.vae.decode(&p.vae, &x)?.clamp(Some(-1.0), Some(1.0))?, 1e-6)
    }
}
