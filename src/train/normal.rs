//! The normal branch's stages: `vae` (autoencoder from scratch: L1 reconstruction of normal maps
//! and, weighted by `image_weight`, of left images), `normal` (the U-Net, with the stereo branch
//! and the encoder frozen) and `joint` (stereo branch and U-Net together: L = L_disp +
//! lambda_norm L_norm, the conditioning computed from the stereo branch's D_final with its
//! gradient, so the normal loss reaches the stereo branch through D2N and the warp).
//! L_norm is either the paper's latent x0 loss (eq. 9) at a random timestep, or (`one_step`) the
//! deterministic one-step objective that inference runs: the zero latent at the last timestep,
//! an angular loss after the decoder plus the latent x0 term; with `train_decoder` the decoder
//! trains too, so the branch is not bounded by the autoencoder's reconstruction. The encoder
//! stays frozen after its stage, as SD's VAE does in latent diffusion.
use super::checkpoint::{self, Group};
use super::dist::Comm;
use super::{tensors, val_pair, Stage, TrainArgs, TrainConfig, Trainer};
use crate::data::synthetic::Pair;
use crate::data::texture::Rng;
use crate::error::{Error, Result};
use crate::eval::metrics;
use crate::models::diffusion::normal::{gaussian, NInit, NormalBranch, NormalParams, Sampling};
use crate::models::geostereo::{self, NormalSpec};
use crate::models::stereo::StereoBranch;
use crate::nn::{loss, Params};
use crate::ops::stereo::coupling::PlaneFits;
use crate::tensor::Tensor;
use crate::Device;
use std::path::{Path, PathBuf};

struct NormalStage {
    stage: Stage,
    /// None only in the vae stage without an init folder (it does not need one).
    stereo: Option<StereoBranch>,
    branch: NormalBranch,
    spec: NormalSpec,
    /// The parts not trained in this stage (frozen copies); the trained ones are in `groups`.
    frozen: [Params; 3],
    groups: Vec<Group>,
    /// The stereo weights this stage started from (copied into its model folder).
    init_stereo: Option<PathBuf>,
}

const PARTS: [&str; 3] = ["stereo.", "unet.", "vae."];

impl NormalStage {
    /// The current parameters of part `prefix`: the frozen copy with the trained group's tensors
    /// over it (a whole part, or only the decoder of the autoencoder with `train_decoder`).
    fn part(&self, prefix: &str) -> Params {
        let i = PARTS.iter().position(|p| *p == prefix).expect("a part");
        let mut p = self.frozen[i].clone();
        for (k, t) in self.groups.iter().filter(|g| g.prefix == prefix).flat_map(|g| g.params.iter()) {
            p.set(k, t.clone());
        }
        p
    }

    fn normal_params(&self) -> NormalParams {
        NormalParams { unet: self.part("unet."), vae: self.part("vae.") }
    }

    /// How validation samples: as inference does for the stage's objective.
    fn sampling(&self, c: &TrainConfig, k: usize) -> Sampling {
        if c.one_step {
            Sampling::OneStep
        } else {
            Sampling::Ddim { steps: c.sample_steps, seed: 0x5a3d + k as u64 }
        }
    }

    /// The disparity the normal branch takes: D_final, after the matching step over the stereo
    /// branch's range where `c.subpixel`.
    fn stepped(&self, c: &TrainConfig, left: &Tensor, right: &Tensor, d: Tensor) -> Result<Tensor> {
        if c.subpixel {
            crate::models::stereo::subpixel::refine(left, right, &d, self.max_disp())
        } else {
            Ok(d)
        }
    }

    /// The plane-fit normals the branch takes at its downscale `k` when its N_init is theirs: of
    /// the disparity at the pair's size with the pair's camera, pooled by k (as predict does).
    fn plane(&self, d: &Tensor, s: &Pair, k: usize) -> Result<Option<Tensor>> {
        let Some(fits) = self.plane_fits(d, s)? else { return Ok(None) };
        Ok(Some(if k == 1 { fits.normals } else { crate::pipeline::pool_normals(&fits.normals, k)? }))
    }

    /// The plane fits of the disparity at the pair's size (what predict gives `pipeline::branch_at`).
    fn plane_fits(&self, d: &Tensor, s: &Pair) -> Result<Option<PlaneFits>> {
        if self.branch.n_init != NInit::PlaneFit {
            return Ok(None);
        }
        let fits = d.clamp(Some(0.0), None)?.plane_fits(
            s.intrinsics.camera(),
            crate::geometry::PLANE_WINDOW,
            crate::geometry::PLANE_TEMPERATURE,
        )?;
        Ok(Some(fits))
    }

    fn stereo(&self) -> &StereoBranch {
        self.stereo.as_ref().expect("the normal and joint stages load a stereo branch")
    }
}

impl Trainer for NormalStage {
    fn groups(&mut self) -> &mut [Group] {
        &mut self.groups
    }

    /// The disparity range of the scenes: the stereo branch's (64 without one).
    fn max_disp(&self) -> f32 {
        self.stereo.as_ref().map_or(64.0, |s| s.config().max_disp() as f32)
    }

    fn loss(&mut self, dev: &Device, c: &TrainConfig, s: &Pair, i: usize) -> Result<Tensor> {
        let [l, r, gt, nrm] = tensors(dev, s, &c.augment(), i)?;
        let np = self.normal_params();
        let total = match self.stage {
            Stage::Vae => {
                let rec = |x: &Tensor| self.branch.vae.decode(&np.vae, &self.branch.vae.encode(&np.vae, x)?);
                let normals = loss::l1_loss(&rec(&nrm)?, &nrm)?;
                if c.image_weight > 0.0 {
                    let img = l.mul_scalar(2.0)?.add_scalar(-1.0)?;
                    normals.add(&loss::l1_loss(&rec(&img)?, &img)?.mul_scalar(c.image_weight)?)?
                } else {
                    normals
                }
            }
            Stage::Normal | Stage::Joint => {
                let joint = self.stage == Stage::Joint;
                let sp = self.part("stereo.");
                let (d, l_disp) = if joint {
                    let out = self.stereo().forward(&sp, &l, &r)?;
                    let ld = out.loss(&gt, c.lambda_init, c.gamma)?;
                    (self.stepped(c, &l, &r, out.d_final)?, Some(ld))
                } else {
                    (dev.no_grad(|| self.stepped(c, &l, &r, self.stereo().forward(&sp.frozen(), &l, &r)?.d_final))?, None)
                };
                // The normal branch's view of the scene (`normal_downscale`), as predict's.
                let k = c.normal_downscale;
                let plane = if joint { self.plane(&d, s, k)? } else { dev.no_grad(|| self.plane(&d, s, k))? };
                let (l, r, d, nrm) = if k == 1 {
                    (l, r, d, nrm)
                } else {
                    let [l, r, d] = crate::pipeline::downscale_for_normals([&l, &r, &d], k)?;
                    (l, r, d, crate::pipeline::pool_normals(&nrm, k)?)
                };
                let max_disp = self.max_disp() / k as f32;
                let (n_init, cond) = {
                    let mk = || -> Result<(Tensor, Tensor)> {
                        let (n_init, warped) = self.branch.geometry(&r, &d, max_disp, plane.as_ref())?;
                        let cond = self.branch.condition(&np, &l, &n_init, &warped)?;
                        Ok((n_init, cond))
                    };
                    if joint {
                        mk()?
                    } else {
                        dev.no_grad(mk)?
                    }
                };
                let x0 = dev.no_grad(|| self.branch.vae.encode(&np.vae, &nrm))?;
                let ctx = self.branch.context(dev, 1)?;
                let l_norm = if c.one_step {
                    self.branch.one_step_loss(&np, [&nrm, &x0, &n_init], &cond, &ctx, [c.pixel_weight, c.latent_weight])?
                } else {
                    let t = Rng::new(c.seed ^ (i as u64).wrapping_mul(31) ^ 0x7157).below(self.branch.scheduler.num_train_timesteps);
                    let eps = gaussian(dev, x0.shape(), c.seed.wrapping_mul(7919) ^ i as u64)?;
                    self.branch.x0_loss(&np, &x0, &eps, t, &cond, &ctx)?
                };
                match l_disp {
                    Some(ld) => ld.add(&l_norm.mul_scalar(c.lambda_norm)?)?,
                    None => l_norm,
                }
            }
            Stage::Stereo => unreachable!("the stereo stage has its own trainer"),
        };
        Ok(total)
    }

    fn validate(&mut self, dev: &Device, c: &TrainConfig) -> Result<Vec<(&'static str, f64)>> {
        let np = NormalParams { unet: self.part("unet.").frozen(), vae: self.part("vae.").frozen() };
        let sp = self.part("stereo.").frozen();
        let n = c.val_pairs.max(1);
        let (mut epe, mut init_err, mut err, mut rec_err) = (0.0, 0.0, 0.0, 0.0);
        for k in 0..n {
            let s = val_pair(c, self.max_disp(), k);
            let [l, r, _, nrm] = tensors(dev, &s, &Default::default(), 0)?;
            // The autoencoder's own reconstruction of the ground truth: the bound of the branch
            // while the decoder is the autoencoder's.
            let rec = dev.no_grad(|| self.branch.decode_normals(&np, &self.branch.vae.encode(&np.vae, &nrm)?))?;
            rec_err += metrics::normals(&rec.to_vec()?, &s.normals, None).mean;
            if self.stage == Stage::Vae {
                continue;
            }
            let (pred, n_init, d) = dev.no_grad(|| -> Result<(Tensor, Tensor, Tensor)> {
                let d = self.stepped(c, &l, &r, self.stereo().forward(&sp, &l, &r)?.d_final)?;
                let plane = self.plane_fits(&d, &s)?;
                let (pred, n_init) = crate::pipeline::branch_at(
                    &self.branch,
                    &np,
                    [&l, &r, &d],
                    plane.as_ref(),
                    self.max_disp(),
                    c.normal_downscale,
                    self.sampling(c, k),
                )?;
                Ok((pred, n_init, d))
            })?;
            let v = dev.read(&[&pred, &n_init, &d])?;
            err += metrics::normals(&v[0], &s.normals, None).mean;
            init_err += metrics::normals(&v[1], &s.normals, None).mean;
            epe += metrics::disparity(&v[2], &s.disparity, Some(&s.visible)).epe;
        }
        let f = n as f64;
        Ok(match self.stage {
            Stage::Vae => vec![("val_normal_reconstruction_deg", rec_err / f)],
            _ => vec![
                ("val_epe", epe / f),
                ("val_n_init_deg", init_err / f),
                ("val_normal_deg", err / f),
                ("val_vae_reconstruction_deg", rec_err / f),
            ],
        })
    }

    fn export(&mut self, out: &Path) -> Result<()> {
        let dir = out.join("normal");
        if self.stage == Stage::Joint {
            checkpoint::export_stereo(&out.join("checkpoint.safetensors"), "stereo.", &out.join("stereo.safetensors"))?;
        } else if let Some(src) = self.init_stereo.as_ref().filter(|w| w.is_file()) {
            if *src != out.join("stereo.safetensors") {
                // Also turns a stereo stage's checkpoint into a weights file.
                checkpoint::export_stereo(src, "", &out.join("stereo.safetensors"))?;
            }
        }
        geostereo::save_part(&dir, "vae", &self.spec.vae, &self.part("vae."))?;
        if self.stage != Stage::Vae {
            geostereo::save_part(&dir, "unet", &self.spec.unet, &self.part("unet."))?;
            geostereo::save_normal(&dir, &self.spec, &self.normal_params())?;
        }
        Ok(())
    }
}

/// The U-Net's output layer set to zero (trainable).
fn zero_output(dev: &Device, u: &mut Params) -> Result<()> {
    for k in ["conv_out.weight", "conv_out.bias"] {
        let z = Tensor::zeros(dev, u.get(k)?.shape())?.requires_grad_(true);
        u.set(k, z);
    }
    Ok(())
}

pub fn train(dev: &Device, comm: &Comm, c: &TrainConfig, a: &TrainArgs) -> Result<()> {
    let what = a.config.display().to_string();
    // The stereo branch: from the init folder (any stage that has one), else from the model config.
    let (stereo, sp) = match (c.stereo_weights().filter(|w| c.stage != Stage::Vae || w.is_file()), &c.model) {
        (Some(w), _) => {
            let (n, p) = geostereo::load_stereo(dev, &w)?;
            (Some(n), p)
        }
        (None, Some(_)) => {
            let net = StereoBranch::new(&c.stereo(&what)?);
            let p = Params::init(dev, net.specs(), c.seed)?;
            (Some(net), p)
        }
        (None, None) => (None, Params::default()),
    };
    let cfg_json = stereo.as_ref().map(|s| s.config().to_json()).unwrap_or_default();
    let init_normal = c.init.as_ref().map(|d| d.join("normal"));
    let (mut spec, mut branch, unet, vae) = match (c.stage, c.normal_spec()) {
        // The vae and normal stages build from the config's specs; the normal stage reads the vae.
        (Stage::Vae, Some(mut spec)) => {
            // Continues the init folder's autoencoder when it has one, else starts from scratch.
            let from = init_normal.as_ref().map(|d| d.join("vae")).filter(|d| d.join("config.json").is_file());
            if let Some(dir) = &from {
                spec.vae = crate::models::diffusion::config::read_json(&dir.join("config.json"))?;
            }
            let b = spec.build(&what)?;
            let v = match &from {
                Some(dir) => geostereo::load_params(dev, dir, geostereo::vae_specs(&b))?,
                None => Params::init(dev, geostereo::vae_specs(&b), c.seed ^ 1)?,
            };
            {
                let u = Params::init(dev, &b.unet.specs, c.seed)?;
                (spec, b, u, v)
            }
        }
        (Stage::Normal, Some(mut spec)) => {
            let dir = init_normal.clone().expect("checked at load");
            spec.vae = crate::models::diffusion::config::read_json(&dir.join("vae/config.json"))?;
            let b = spec.build(&what)?;
            let v = geostereo::load_params(dev, &dir.join("vae"), geostereo::vae_specs(&b))?;
            let mut u = Params::init(dev, &b.unet.specs, c.seed)?;
            if b.residual {
                // A zero output layer: the untrained residual branch is E(N_init) decoded.
                zero_output(dev, &mut u)?;
            }
            (spec, b, u, v)
        }
        // The joint stage, and the normal stage without normal configs: the init folder's branch.
        _ => {
            let dir = init_normal
                .clone()
                .ok_or_else(|| Error::Format { path: what.clone(), msg: "the joint stage needs an init folder".into() })?;
            let (spec, b, mut p) = geostereo::load_normal(dev, &dir)?;
            if c.reset_output {
                zero_output(dev, &mut p.unet)?;
            }
            (spec, b, p.unet, p.vae)
        }
    };
    if let Some(h) = c.d2n_headroom {
        (spec.d2n_headroom, branch.d2n_headroom) = (h, h);
    }
    if let Some(n) = c.n_init {
        (spec.n_init, branch.n_init) = (n, n);
    }
    if let Some(r) = c.pixel_residual {
        (spec.pixel_residual, branch.pixel_residual) = (r, r);
    }
    let mut groups = Vec::new();
    let mut frozen = [Params::default(), Params::default(), Params::default()];
    let trained: &[&str] = match (c.stage, c.train_decoder) {
        (Stage::Vae, _) => &["vae."],
        (Stage::Normal, false) => &["unet."],
        (Stage::Normal, true) => &["unet.", "vae."],
        (_, false) => &["stereo.", "unet."],
        (_, true) => &["stereo.", "unet.", "vae."],
    };
    for (i, p) in [sp, unet, vae].into_iter().enumerate() {
        let prefix = PARTS[i];
        if !trained.contains(&prefix) {
            frozen[i] = p.frozen();
            continue;
        }
        let p = if prefix == "vae." && c.stage != Stage::Vae {
            // Only the decoder trains; the encoder (conditioning, latent targets) stays frozen.
            frozen[i] = p.frozen();
            let mut dec = Params::default();
            for (k, t) in p.iter().filter(|(k, _)| k.starts_with("decoder.")) {
                dec.set(k, t.clone());
            }
            dec
        } else {
            p
        };
        let mut g = Group::new(prefix, p, c, (prefix == "stereo.").then(|| cfg_json.clone()));
        if prefix == "stereo." {
            g.lr_scale = c.stereo_lr_scale;
        }
        groups.push(g);
    }
    let mut s = NormalStage { stage: c.stage, stereo, branch, spec, frozen, groups, init_stereo: c.stereo_weights() };
    super::run(dev, comm, c, a, &mut s)
}
