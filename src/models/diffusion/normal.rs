//! GeoStereo's normal branch (paper section 3.4): a latent-diffusion U-Net with x0 prediction
//! conditioned on the latents of the left image, N_init (D2N of the stereo disparity) and the
//! right image warped into the left view, concatenated to the noisy normal latent (conv_in of
//! 4 x latent channels). Normals go through the VAE as 3-channel images in [-1, 1]; the decoded
//! map is L2-normalized.
use super::{Ddim, TinyVae, UNet, Vae};
use crate::error::{arg_err, shape_err, Result};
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
    /// The image-to-latent downscale (2 per down block after the first, in both autoencoders).
    pub fn downscale(&self) -> usize {
        let n = match self {
            Autoencoder::Kl(v) => v.config.block_out_channels.len(),
            Autoencoder::Tiny(v) => v.config.encoder_block_out_channels.len(),
        };
        1 << n.saturating_sub(1)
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
    x.normalize(2.0, 1, eps)
}

/// N_init: D2N of a disparity (B, 1, H, W) (clamped at 0) with the model's eps and 3x3 box.
pub fn n_init(disparity: &Tensor, max_disp: f32) -> Result<Tensor> {
    disparity.clamp(Some(0.0), None)?.d2n(max_disp, 1e-3, 3)
}

/// Standard normal noise of `shape` from a seeded generator (reproducible sampling and training).
pub fn gaussian(dev: &crate::Device, shape: &[usize], seed: u64) -> Result<Tensor> {
    let mut r = crate::data::texture::Rng::new(seed);
    let n: usize = shape.iter().product();
    Tensor::from_slice(dev, &(0..n).map(|_| r.normal()).collect::<Vec<_>>(), shape)
}

/// What the branch takes as N_init.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NInit {
    /// D2N of the disparity (the paper's; knows no camera).
    D2n,
    /// The calibrated normals of planes fitted to the disparity (`Tensor::plane_normals`).
    PlaneFit,
}

impl NInit {
    pub const ALL: [NInit; 2] = [NInit::D2n, NInit::PlaneFit];

    /// The kind called `name` in configs (`name()`'s inverse).
    pub fn named(name: &str) -> Option<NInit> {
        NInit::ALL.into_iter().find(|k| k.name() == name)
    }

    pub fn name(&self) -> &'static str {
        match self {
            NInit::D2n => "d2n",
            NInit::PlaneFit => "plane_fit",
        }
    }
}

/// How the branch turns its conditioning into a normal latent at inference.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Sampling {
    /// One x0 prediction from the zero latent at the last timestep: deterministic, no seed
    /// (the single-step fine-tunings of diffusion estimators: E2E-FT, Lotus). The default.
    OneStep,
    /// The paper's DDIM sampling over `steps` steps from noise seeded by `seed`.
    Ddim { steps: usize, seed: u64 },
}

pub struct NormalBranch {
    pub unet: UNet,
    pub vae: Autoencoder,
    pub scheduler: Ddim,
    /// The U-Net predicts x0 as a residual over the N_init latent (x0 = E(N_init) + U-Net output),
    /// so a branch whose U-Net outputs zero is the autoencoder's reconstruction of N_init and
    /// training refines N_init instead of learning normals from nothing. Stored as
    /// `normal/geostereo.json` in a model folder.
    pub residual: bool,
    /// D2N's d_max is this times the disparity range (1: the paper's d_max = max_disp). The log
    /// depth -ln(D / d_max) nears 0 as D nears d_max, where D2N's surface folds and its normals
    /// flip: on a ground plane whose near rows reach the range's end, headroom keeps them right.
    /// Stored beside `residual`.
    pub d2n_headroom: f32,
    /// What N_init is (stored beside `residual` as `"n_init"`; D2N when absent).
    pub n_init: NInit,
    /// The normals are N_init plus the decoded latent's change over N_init's own decoding,
    /// normalized: decode(x0) - decode(E(N_init)) added in pixel space, so a `residual` U-Net
    /// that outputs zero gives N_init itself, not its reconstruction (the autoencoder's error
    /// no longer bounds the branch), and predict adds the change, upsampled, to N_init at the
    /// input's size. Stored beside `residual`.
    pub pixel_residual: bool,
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
        Ok(NormalBranch { unet, vae, scheduler, residual: false, d2n_headroom: 1.0, n_init: NInit::D2n, pixel_residual: false })
    }

    /// N_init and the warped right image the branch is conditioned on (both differentiable in the
    /// disparity, which is how the normal loss reaches the stereo branch in the joint stage), for disparities up to
    /// `max_disp`: D2N with the branch's headroom, or `plane`, the plane-fit normals of the
    /// disparity at this size (the caller's: predict computes them at the input's size and pools
    /// them for a downscaled branch), as `n_init` says.
    pub fn geometry(&self, right: &Tensor, disparity: &Tensor, max_disp: f32, plane: Option<&Tensor>) -> Result<(Tensor, Tensor)> {
        let warped = right.warp_right_to_left(&disparity.clamp(Some(0.0), None)?)?.0;
        Ok((self.init_normals(disparity, max_disp, plane)?, warped))
    }

    /// N_init alone (`geometry` without the warp).
    pub fn init_normals(&self, disparity: &Tensor, max_disp: f32, plane: Option<&Tensor>) -> Result<Tensor> {
        match (self.n_init, plane) {
            (NInit::D2n, _) => n_init(disparity, max_disp * self.d2n_headroom),
            (NInit::PlaneFit, Some(n)) => Ok(n.clone()),
            (NInit::PlaneFit, None) => arg_err("normal branch", "a plane-fit N_init needs the plane-fit normals"),
        }
    }

    /// The multiple of the image size the branch needs: the autoencoder's downscale times the
    /// U-Net's (2 per down block after the first).
    pub fn size_multiple(&self) -> usize {
        self.vae.downscale() << self.unet.config.block_out_channels.len().saturating_sub(1)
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

    /// The x0 prediction for the noisy normal latent `x_t` at `t` under `cond`: the U-Net's output,
    /// plus the N_init latent (the middle third of `cond`) when the branch is `residual`.
    pub fn denoise(&self, p: &NormalParams, x_t: &Tensor, t: f32, cond: &Tensor, context: &Tensor) -> Result<Tensor> {
        let out = self.unet.forward(&p.unet, &Tensor::cat(&[x_t.clone(), cond.clone()], 1)?, &[t], context)?;
        if !self.residual {
            return Ok(out);
        }
        let c = self.vae.latent_channels() as i64;
        out.add(&cond.slice(1, c, 2 * c, 1)?)
    }

    /// The latent x0 loss of the paper (eq. 9): || x0 - mu(x_t, t, cond) ||^2 with
    /// x_t = sqrt(a_t) x0 + sqrt(1 - a_t) noise, for a U-Net that predicts x0 (prediction_type sample).
    pub fn x0_loss(&self, p: &NormalParams, x0: &Tensor, noise: &Tensor, t: usize, cond: &Tensor, context: &Tensor) -> Result<Tensor> {
        let a = self.scheduler.alphas_cumprod[t.min(self.scheduler.num_train_timesteps - 1)];
        let x_t = x0.mul_scalar(a.sqrt())?.add(&noise.mul_scalar((1.0 - a).sqrt())?)?;
        loss::mse_loss(&self.denoise(p, &x_t, t as f32, cond, context)?, x0)
    }

    /// The timestep of the one-step mode: the first of a 1-step trailing schedule (T - 1, where
    /// zero terminal SNR makes x_T pure noise, so its mean, the zero latent, is the input).
    pub fn one_step_timestep(&self) -> Result<usize> {
        Ok(self.scheduler.timesteps(1)?[0])
    }

    /// The one-step x0 prediction: the U-Net's output for the zero latent at `one_step_timestep`.
    /// Deterministic: what inference runs by default and what the one-step objective trains.
    pub fn one_step_latent(&self, p: &NormalParams, cond: &Tensor, context: &Tensor) -> Result<Tensor> {
        let [b, c, h, w] = crate::ops::dims4("normal branch", "conditioning latents", cond)?;
        let zero = Tensor::zeros(cond.device(), &[b, c / 3, h, w])?;
        self.denoise(p, &zero, self.one_step_timestep()? as f32, cond, context)
    }

    /// The one-step objective: `pixel_weight` x the angular loss (1 - cos) of the decoded unit
    /// normals against `normals` (B, 3, H, W), plus `latent_weight` x the latent x0 term of eq. 9
    /// against `x0`, the encoding of the ground truth. The pixel term reaches the decoder, so a
    /// decoder trained with it is no longer bounded by the autoencoder's reconstruction.
    pub fn one_step_loss(
        &self,
        p: &NormalParams,
        [normals, x0, n_init]: [&Tensor; 3],
        cond: &Tensor,
        context: &Tensor,
        [pixel_weight, latent_weight]: [f32; 2],
    ) -> Result<Tensor> {
        let z = self.one_step_latent(p, cond, context)?;
        let latent = || loss::mse_loss(&z, x0)?.mul_scalar(latent_weight);
        if pixel_weight == 0.0 {
            return latent();
        }
        let pixel = loss::angular_loss(&self.decode_over(p, &z, n_init, cond)?, normals)?.mul_scalar(pixel_weight)?;
        if latent_weight == 0.0 {
            return Ok(pixel);
        }
        pixel.add(&latent()?)
    }

    /// The branch at inference: N_init and the warp from `disparity` (`geometry`, `plane` the
    /// plane-fit normals at this size), the conditioning latents, then the normal latent as
    /// `sampling` says, decoded. Returns (normals, N_init).
    pub fn predict(
        &self,
        p: &NormalParams,
        [left, right, disparity]: [&Tensor; 3],
        plane: Option<&Tensor>,
        max_disp: f32,
        sampling: Sampling,
    ) -> Result<(Tensor, Tensor)> {
        let dev = left.device();
        let (n_init, warped) = dev.scope("D2N and warp", || self.geometry(right, disparity, max_disp, plane))?;
        let cond = dev.scope("encoder", || self.condition(p, left, &n_init, &warped))?;
        let [b, c, h, w] = crate::ops::dims4("normal branch", "conditioning latents", &cond)?;
        let ctx = self.context(cond.device(), b)?;
        let z = dev.scope("U-Net", || match sampling {
            Sampling::OneStep => self.one_step_latent(p, &cond, &ctx),
            Sampling::Ddim { steps, seed } => self.sample(p, &gaussian(dev, &[b, c / 3, h, w], seed)?, &cond, &ctx, steps),
        })?;
        let normals = dev.scope("decoder", || l2_normalize(&self.decode_over(p, &z, &n_init, &cond)?, 1e-6))?;
        Ok((normals, n_init))
    }

    /// DDIM sampling from `x_t` over `steps` steps: the clean normal latent.
    pub fn sample(&self, p: &NormalParams, x_t: &Tensor, cond: &Tensor, context: &Tensor, steps: usize) -> Result<Tensor> {
        let mut x = x_t.clone();
        for t in self.scheduler.timesteps(steps)? {
            let out = self.denoise(p, &x, t as f32, cond, context)?;
            x = self.scheduler.step(&out, t, &x, steps)?.0;
        }
        Ok(x)
    }

    /// The decoded normal latent `z` (not normalized): decode(z), or with `pixel_residual`
    /// N_init + decode(z) - decode(E(N_init)) (E(N_init) the middle third of `cond`, its decoding
    /// a constant of the branch's output).
    fn decode_over(&self, p: &NormalParams, z: &Tensor, n_init: &Tensor, cond: &Tensor) -> Result<Tensor> {
        let out = self.vae.decode(&p.vae, z)?;
        if !self.pixel_residual {
            return Ok(out);
        }
        let c = self.vae.latent_channels() as i64;
        let base = cond.device().no_grad(|| self.vae.decode(&p.vae, &cond.slice(1, c, 2 * c, 1)?))?;
        n_init.add(&out.sub(&base)?)
    }

    /// Unit normals (B, 3, H, W) from a normal latent: decoded and L2-normalized (not clamped
    /// first, so inference sees exactly what the pixel loss trained).
    pub fn decode_normals(&self, p: &NormalParams, z: &Tensor) -> Result<Tensor> {
        l2_normalize(&self.vae.decode(&p.vae, z)?, 1e-6)
    }
}
