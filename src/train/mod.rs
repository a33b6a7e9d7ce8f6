//! `geostereo train --config FILE`: the paper's training on seeded synthetic scenes, in stages:
//! `stereo` (the stereo branch: smooth-L1 on D_init and gamma-weighted on each GRU iterate),
//! `vae` (the normal branch's autoencoder: L1 reconstruction of normal maps and images),
//! `normal` (the U-Net's latent x0 loss, conditioned on the frozen stereo branch's N_init and
//! warped right view) and `joint` (L = L_disp + lambda_norm L_norm, the normal loss reaching the
//! stereo branch through D2N and the warp). Each stage: AdamW, a step or one-cycle learning-rate
//! schedule, gradient clipping, random crops and the augmentations of `augment` (drawn per
//! image), periodic validation on held-out scenes, atomic checkpoints (weights + AdamW moments +
//! step) that resume exactly (the data of step i depends only on (seed, i)), and a
//! model folder (see `models::geostereo`) at the end, which the next stage starts from.
pub mod augment;
pub mod checkpoint;
pub mod dist;
pub mod normal;
pub mod plot;

use crate::data::scene::{Generator, SceneConfig};
use crate::data::synthetic::Pair;
use crate::data::texture::Rng;
use crate::error::{Error, Result};
use crate::models::geostereo::NormalSpec;
use crate::models::stereo::{StereoBranch, StereoConfig};
use crate::nn::Params;
use crate::optim::{clip_grad_norm, AdamW};
use crate::tensor::Tensor;
use crate::Device;
use checkpoint::Group;
use dist::Comm;
use serde::Deserialize;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Stage {
    Stereo,
    Vae,
    Normal,
    Joint,
}

/// The diffusers configs of a normal branch to build (stages `vae` and `normal`).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NormalJson {
    pub unet: serde_json::Value,
    pub vae: serde_json::Value,
    pub scheduler: serde_json::Value,
    /// The U-Net predicts x0 over the N_init latent (its conv_out starts at zero, so the
    /// untrained branch is the autoencoder's reconstruction of N_init).
    #[serde(default)]
    pub residual: bool,
    /// D2N's d_max over the disparity range (`NormalBranch::d2n_headroom`).
    #[serde(default = "one")]
    pub d2n_headroom: f32,
}

fn d2n() -> crate::models::diffusion::normal::NInit {
    crate::models::diffusion::normal::NInit::D2n
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrainConfig {
    /// "geostereo-train", version 1.
    pub format: String,
    pub version: u32,
    #[serde(default = "stereo_stage")]
    pub stage: Stage,
    /// A stereo config, {"branch": "light", "config": {...}} or {"branch": "light", "size": "tiny"}:
    /// the stereo stage's network when it does not start from `init`.
    #[serde(default)]
    pub model: Option<serde_json::Value>,
    /// The normal branch's diffusers configs (stages `vae` and `normal`).
    #[serde(default)]
    pub normal: Option<NormalJson>,
    /// A model folder to start from (relative to the config file), e.g. the previous stage's output.
    #[serde(default)]
    pub init: Option<PathBuf>,
    /// Stereo weights to use instead of the init folder's (relative to the config file): e.g. the
    /// joint stage starting from the normal stage's folder and the longer-trained stereo branch.
    #[serde(default)]
    pub init_stereo: Option<PathBuf>,
    pub height: usize,
    pub width: usize,
    pub steps: usize,
    pub lr: f32,
    #[serde(default)]
    pub weight_decay: f32,
    #[serde(default = "one")]
    pub clip: f32,
    #[serde(default = "gamma")]
    pub gamma: f32,
    #[serde(default = "one")]
    pub lambda_init: f32,
    /// The stereo stage: the weight of a geometry term, the angular loss between D2N of D_final
    /// and D2N of the ground truth (what the normal branch gets as N_init), so that the
    /// disparity's local shape and not only its values is trained. 0 (the default) leaves it out.
    #[serde(default)]
    pub d2n_weight: f32,
    /// The normal and joint stages: D2N's d_max over the disparity range for the branch being
    /// trained, replacing its config's or init folder's (`NormalBranch::d2n_headroom`).
    #[serde(default)]
    pub d2n_headroom: Option<f32>,
    /// The normal and joint stages: what the branch being trained takes as N_init ("d2n" or
    /// "plane_fit"), replacing its init folder's (`NormalBranch::n_init`).
    #[serde(default)]
    pub n_init: Option<crate::models::diffusion::normal::NInit>,
    /// The normal and joint stages: the branch's normals over N_init in pixel space
    /// (`NormalBranch::pixel_residual`), replacing its init folder's.
    #[serde(default)]
    pub pixel_residual: Option<bool>,
    /// The normal stage continuing an init folder's residual U-Net: its output layer set to
    /// zero first, so the branch starts as N_init itself (with `pixel_residual`) and keeps what
    /// the U-Net learned of the scenes as features (a new N_init makes the old output wrong).
    #[serde(default)]
    pub reset_output: bool,
    /// The normal and joint stages: the normal branch takes the disparity after the sub-pixel
    /// step (`models::stereo::subpixel`), as predict gives it by default. Off in configs before
    /// it, which trained on the stereo branch's own disparity.
    #[serde(default)]
    pub subpixel: bool,
    /// The normal and joint stages: the normal branch trains on the scene downscaled by this
    /// power of 2 (`pipeline::downscale_for_normals`: the stereo branch, the sub-pixel step and
    /// N_init at the full size, the normal branch on the pooled views, disparity and ground-truth
    /// normals), as predict runs it on pairs larger than `pipeline::AUTO_MAX_SIDE`. Validation
    /// upsamples its normals back, as predict does.
    #[serde(default = "full_size")]
    pub normal_downscale: usize,
    /// The vae stage: the weight of the image reconstruction next to the normal maps' (the
    /// normal branch decodes only normals; images are only encoded, as conditioning).
    #[serde(default = "one")]
    pub image_weight: f32,
    /// The weight of the normal loss in the joint stage.
    #[serde(default = "one")]
    pub lambda_norm: f32,
    #[serde(default)]
    pub seed: u64,
    #[serde(default = "hundred")]
    pub val_every: usize,
    #[serde(default = "eight")]
    pub val_pairs: usize,
    #[serde(default = "hundred")]
    pub checkpoint_every: usize,
    /// Colour jitter amplitude (brightness and contrast, per image).
    #[serde(default)]
    pub jitter: f32,
    /// Per-channel gain and gamma amplitude, per image (`augment::jitter`).
    #[serde(default)]
    pub colour: f32,
    /// Probability of erasing one or two patches of the right view (`augment::erase`).
    #[serde(default)]
    pub erase: f32,
    /// The right view's vertical shift, at most this many pixels (imperfect rectification).
    #[serde(default)]
    pub y_shift: f32,
    /// The learning-rate schedule: `step` (constant, a tenth from 80 % of the steps) or
    /// `one-cycle` (PyTorch's OneCycleLR, linear: `warmup` of the steps from lr / 25 up to lr,
    /// then down to lr / 25e4).
    #[serde(default)]
    pub schedule: Schedule,
    /// The one-cycle schedule's warm-up, a fraction of the steps (OneCycleLR's pct_start).
    #[serde(default = "warmup")]
    pub warmup: f32,
    /// The scene generator: scenes | easy | hard | plane-box.
    #[serde(default = "scenes")]
    pub data: String,
    /// The validation scenes' generator (default: `data`'s), so runs on different data compare.
    #[serde(default)]
    pub val_data: Option<String>,
    /// Real pairs (Middlebury-layout folders, relative to the config file) whose non-occluded
    /// EPE and D1 the stereo stage reports at each validation: reported only, never a criterion.
    #[serde(default)]
    pub report: Vec<PathBuf>,
    /// Overrides the generator's mix (for `scenes`).
    #[serde(default)]
    pub scene: Option<SceneConfig>,
    /// Random crops: the scene is rendered up to (1 + crop) times larger and a window taken.
    #[serde(default)]
    pub crop: f32,
    /// DDIM steps when validating the normal branch (the DDPM objective; the one-step objective
    /// validates its one step).
    #[serde(default = "one_step")]
    pub sample_steps: usize,
    /// The normal and joint stages train the deterministic one-step prediction (zero latent at
    /// the last timestep) with `pixel_weight` x the angular loss after the decoder plus
    /// `latent_weight` x the latent x0 term; false: eq. 9 at a random timestep on noised latents.
    #[serde(default)]
    pub one_step: bool,
    #[serde(default = "one")]
    pub pixel_weight: f32,
    #[serde(default = "one")]
    pub latent_weight: f32,
    /// The normal and joint stages also train the autoencoder's decoder (the encoder, which
    /// makes the conditioning and the latent targets, stays frozen). Needs `one_step`.
    #[serde(default)]
    pub train_decoder: bool,
    /// The joint stage: the stereo branch's learning rate relative to `lr` (the U-Net's).
    #[serde(default = "one")]
    pub stereo_lr_scale: f32,
    /// Pairs per step (the global batch): the gradient is their mean. Step i trains on pairs
    /// i * batch .. (i + 1) * batch, split evenly over the ranks of a data-parallel run.
    #[serde(default = "one_pair")]
    pub batch: usize,
    /// Data-parallel runs compare a checksum of every rank's parameters and AdamW moments every
    /// this many steps (and at the start and the end).
    #[serde(default = "hundred")]
    pub sync_check_every: usize,
    /// Data-parallel runs: seconds a rank waits for the others in a collective before it ends the
    /// job as failed.
    #[serde(default = "dist_timeout")]
    pub dist_timeout: f32,
    /// The number of distinct training pairs (pair i is pair i mod `pairs`, augmentation drawn
    /// per step as always); 0, the default, renders a new pair every time. A small set is the
    /// "overfit a few samples" check of a model's capacity and of its gradients.
    #[serde(default)]
    pub pairs: usize,
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Schedule {
    #[default]
    Step,
    OneCycle,
}

fn warmup() -> f32 {
    0.05
}
fn stereo_stage() -> Stage {
    Stage::Stereo
}
fn one() -> f32 {
    1.0
}
fn one_step() -> usize {
    1
}
fn full_size() -> usize {
    1
}
fn gamma() -> f32 {
    0.9
}
fn hundred() -> usize {
    100
}
fn eight() -> usize {
    8
}
fn one_pair() -> usize {
    1
}
fn dist_timeout() -> f32 {
    900.0
}
fn scenes() -> String {
    "scenes".into()
}

impl TrainConfig {
    pub fn load(path: &Path) -> Result<TrainConfig> {
        let what = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| Error::Io { path: what.clone(), msg: e.to_string() })?;
        let mut c: TrainConfig =
            serde_json::from_str(&text).map_err(|e| Error::Format { path: what.clone(), msg: format!("bad training config: {e}") })?;
        let bad = |msg: String| Err(Error::Format { path: what.clone(), msg });
        if c.format != "geostereo-train" || c.version != 1 {
            return bad(format!("format must be geostereo-train version 1, got {} version {}", c.format, c.version));
        }
        if c.steps == 0
            || c.lr.is_nan()
            || c.lr <= 0.0
            || c.stereo_lr_scale.is_nan()
            || c.stereo_lr_scale <= 0.0
            || c.height == 0
            || c.width == 0
            || c.val_every == 0
            || c.checkpoint_every == 0
            || c.batch == 0
            || c.sync_check_every == 0
            || c.dist_timeout.is_nan()
            || c.dist_timeout <= 0.0
        {
            return bad(
                "steps, lr, stereo_lr_scale, height, width, val_every, checkpoint_every, batch, sync_check_every and dist_timeout \
                 must be positive"
                    .into(),
            );
        }
        if !(0.0..=4.0).contains(&c.crop) || c.sample_steps == 0 {
            return bad(format!("crop must be within [0, 4] and sample_steps positive, got {} and {}", c.crop, c.sample_steps));
        }
        let fraction = |v: f32| (0.0..=1.0).contains(&v);
        if !(fraction(c.warmup) && fraction(c.erase) && c.colour >= 0.0 && c.jitter >= 0.0 && (0.0..=16.0).contains(&c.y_shift)) {
            return bad(format!(
                "warmup and erase must be within [0, 1], colour and jitter >= 0, y_shift within [0, 16]; got {}, {}, {}, {}, {}",
                c.warmup, c.erase, c.colour, c.jitter, c.y_shift
            ));
        }
        let k = c.normal_downscale;
        if !(k.is_power_of_two() && k <= 8 && c.height.is_multiple_of(k) && c.width.is_multiple_of(k)) {
            return bad(format!(
                "normal_downscale must be a power of 2 up to 8 that divides height and width ({} x {}), got {k}",
                c.height, c.width
            ));
        }
        if c.train_decoder && !c.one_step {
            return bad("train_decoder needs one_step (only the pixel loss reaches the decoder)".into());
        }
        if !(c.pixel_weight >= 0.0 && c.latent_weight >= 0.0 && c.pixel_weight + c.latent_weight > 0.0) {
            return bad(format!("pixel_weight and latent_weight must be >= 0, not both 0, got {} and {}", c.pixel_weight, c.latent_weight));
        }
        if !(c.d2n_weight >= 0.0 && c.d2n_weight.is_finite()) {
            return bad(format!("d2n_weight must be finite and >= 0, got {}", c.d2n_weight));
        }
        for h in c.d2n_headroom.iter().chain(c.normal.as_ref().map(|n| &n.d2n_headroom)) {
            crate::models::geostereo::check_headroom(&path.display().to_string(), *h)?;
        }
        for d in std::iter::once(&c.data).chain(&c.val_data) {
            if Generator::named(d).is_none() {
                return bad(format!("unknown data '{d}' (generators: {})", Generator::NAMES.join(", ")));
            }
        }
        let needs = match c.stage {
            Stage::Stereo => (c.model.is_none() && c.init.is_none()).then_some("a model (or an init folder)"),
            Stage::Vae => c.normal.is_none().then_some("normal configs"),
            // Without normal configs the normal stage continues the init folder's branch.
            Stage::Normal => c.init.is_none().then_some("an init folder (stereo and vae, or a whole model)"),
            Stage::Joint => c.init.is_none().then_some("an init folder (a whole model)"),
        };
        if let Some(n) = needs {
            return bad(format!("the {:?} stage needs {n}", c.stage).to_lowercase());
        }
        let base = path.parent().unwrap_or(Path::new("."));
        for p in [&mut c.init, &mut c.init_stereo].into_iter().flatten().chain(c.report.iter_mut()) {
            if p.is_relative() {
                *p = base.join(&*p);
            }
        }
        Ok(c)
    }

    /// The stereo weights to start from: `init_stereo`, else the init folder's, else none.
    pub fn stereo_weights(&self) -> Option<PathBuf> {
        self.init_stereo.clone().or_else(|| self.init.as_ref().map(|d| d.join("stereo.safetensors")))
    }

    pub fn stereo(&self, what: &str) -> Result<StereoConfig> {
        let model = self.model.clone().ok_or_else(|| Error::Format { path: what.into(), msg: "no model config".into() })?;
        match (model.get("branch").and_then(|b| b.as_str()), model.get("size").and_then(|s| s.as_str())) {
            (Some(b), Some(s)) => StereoConfig::named(b, s),
            _ => {
                let mut v = model;
                v["format"] = "geostereo-stereo".into();
                v["version"] = 1.into();
                StereoConfig::from_json(what, &v.to_string())
            }
        }
    }

    pub fn normal_spec(&self) -> Option<NormalSpec> {
        self.normal.as_ref().map(|n| NormalSpec {
            unet: n.unet.clone(),
            vae: n.vae.clone(),
            scheduler: n.scheduler.clone(),
            residual: n.residual,
            d2n_headroom: n.d2n_headroom,
            n_init: d2n(),
            pixel_residual: false,
        })
    }

    fn generator(&self) -> Generator {
        match (Generator::named(&self.data).expect("checked at load"), &self.scene) {
            (Generator::Scenes(_), Some(s)) => Generator::Scenes(s.clone()),
            (g, _) => g,
        }
    }
}

/// The learning rate at `step` (from 0) under the config's schedule.
pub fn lr_at(c: &TrainConfig, step: usize) -> f32 {
    match c.schedule {
        Schedule::Step if step * 5 >= c.steps * 4 => c.lr * 0.1,
        Schedule::Step => c.lr,
        Schedule::OneCycle => one_cycle(c.lr, c.steps, c.warmup, step),
    }
}

/// torch.optim.lr_scheduler.OneCycleLR(max_lr, total_steps, pct_start, anneal_strategy='linear',
/// div_factor=25, final_div_factor=1e4, three_phase=False) at `step`.
pub fn one_cycle(max_lr: f32, total_steps: usize, pct_start: f32, step: usize) -> f32 {
    let (initial, max) = (max_lr as f64 / 25.0, max_lr as f64);
    let min = initial / 1e4;
    let warm_end = pct_start as f64 * total_steps as f64 - 1.0;
    let last = total_steps as f64 - 1.0;
    let s = step as f64;
    let anneal = |a: f64, b: f64, pct: f64| (b - a) * pct + a;
    let lr = if s <= warm_end { anneal(initial, max, s / warm_end) } else { anneal(max, min, (s - warm_end) / (last - warm_end)) };
    lr as f32
}

impl TrainConfig {
    /// The training augmentation of this config.
    pub fn augment(&self) -> augment::Augment {
        augment::Augment { jitter: self.jitter, colour: self.colour, erase: self.erase, y_shift: self.y_shift }
    }
}

/// Training pair `i` (the same for a given seed whatever the resume point): rendered up to
/// (1 + crop) times larger, a random window of the training size.
fn pair(c: &TrainConfig, max_disp: f32, i: u64) -> Pair {
    let i = if c.pairs > 0 { i % c.pairs as u64 } else { i };
    let seed = c.seed.wrapping_mul(1_000_003).wrapping_add(i);
    let gen = c.generator();
    if c.crop == 0.0 {
        return gen.pair(c.height, c.width, max_disp, seed);
    }
    let mut r = Rng::new(seed ^ 0xc409);
    let s = 1.0 + c.crop * r.next();
    let (h, w) = ((c.height as f32 * s) as usize, (c.width as f32 * s) as usize);
    let (h, w) = (h.max(c.height), w.max(c.width));
    let (x0, y0) = (r.below(w - c.width + 1), r.below(h - c.height + 1));
    gen.pair_window((h, w), max_disp, seed, [x0, y0, c.height, c.width])
}

/// Training pairs rendered ahead on a worker thread while the device runs the step: pair i is a
/// function of (seed, i) only, so the data is the same as rendering it in the step. The worker
/// renders this rank's pairs in order (`pairs` of every step of `batch`); a request out of order
/// (a resume) restarts it there.
pub(crate) struct Prefetch {
    batch: usize,
    pairs: std::ops::Range<usize>,
    next: usize,
    rx: Option<std::sync::mpsc::Receiver<Pair>>,
}

impl Prefetch {
    /// Pairs rendered ahead of the one in use.
    const AHEAD: usize = 2;

    /// Pairs `pairs` (within a step) of every step of `batch` pairs.
    pub(crate) fn new(batch: usize, pairs: std::ops::Range<usize>) -> Prefetch {
        Prefetch { batch, pairs, next: usize::MAX, rx: None }
    }

    /// The pair this rank trains on after pair `i`.
    fn after(batch: usize, pairs: &std::ops::Range<usize>, i: usize) -> usize {
        if i % batch + 1 < pairs.end {
            i + 1
        } else {
            (i / batch + 1) * batch + pairs.start
        }
    }

    /// Training pair `i` (as `pair(c, max_disp, i)`).
    pub(crate) fn get(&mut self, c: &TrainConfig, max_disp: f32, i: usize) -> Result<Pair> {
        if self.rx.is_none() || self.next != i {
            let (tx, rx) = std::sync::mpsc::sync_channel(Self::AHEAD);
            let (c, batch, pairs) = (c.clone(), self.batch, self.pairs.clone());
            // The worker stops when its receiver is dropped (the send fails).
            std::thread::spawn(move || {
                std::iter::successors(Some(i), |&k| Some(Self::after(batch, &pairs, k)))
                    .all(|k| tx.send(pair(&c, max_disp, k as u64)).is_ok())
            });
            self.rx = Some(rx);
        }
        self.next = Self::after(self.batch, &self.pairs, i);
        let rx = self.rx.as_ref().expect("started above");
        rx.recv().map_err(|_| Error::Argument {
            op: "train data".into(),
            msg: format!("the worker rendering the pairs stopped before pair {i}"),
        })
    }
}

/// A held-out validation scene (never a training seed), whole, at the training size.
fn val_pair(c: &TrainConfig, max_disp: f32, k: usize) -> Pair {
    let gen = match &c.val_data {
        Some(d) => Generator::named(d).expect("checked at load"),
        None => c.generator(),
    };
    gen.pair(c.height, c.width, max_disp, u64::MAX - k as u64)
}

/// The pair's tensors: augmented left and right (1, 3, H, W), disparity (1, 1, H, W), normals
/// (1, 3, H, W). The augmentation is drawn from the pair's index.
fn tensors(dev: &Device, s: &Pair, aug: &augment::Augment, index: usize) -> Result<[Tensor; 4]> {
    let (h, w) = (s.height, s.width);
    let (l, r) = aug.apply(&s.left, &s.right, h, w, index);
    Ok([
        Tensor::from_slice(dev, &l, &[1, 3, h, w])?,
        Tensor::from_slice(dev, &r, &[1, 3, h, w])?,
        Tensor::from_slice(dev, &s.disparity, &[1, 1, h, w])?,
        Tensor::from_slice(dev, &s.normals, &[1, 3, h, w])?,
    ])
}

/// Mean EPE of D_final over the visible pixels of `n` held-out scenes.
pub fn validate(dev: &Device, net: &StereoBranch, p: &Params, c: &TrainConfig, n: usize) -> Result<f64> {
    let frozen = p.frozen();
    let mut total = 0.0;
    for k in 0..n {
        let s = val_pair(c, net.config().max_disp() as f32, k);
        let (h, w) = (s.height, s.width);
        let l = Tensor::from_slice(dev, &s.left, &[1, 3, h, w])?;
        let r = Tensor::from_slice(dev, &s.right, &[1, 3, h, w])?;
        let d = dev.no_grad(|| net.forward(&frozen, &l, &r))?.d_final.to_vec()?;
        total += crate::eval::metrics::disparity(&d, &s.disparity, Some(&s.visible)).epe;
    }
    Ok(total / n.max(1) as f64)
}

/// Mean non-occluded EPE and D1 (%) of the stereo branch over real pairs, as `geostereo eval
/// --no-subpixel` computes them (the pair padded to the branch's stride, the result cropped
/// back): the branch's own disparity, as the validation's, comparable with every earlier log.
pub fn report(dev: &Device, net: &StereoBranch, p: &Params, folders: &[PathBuf]) -> Result<(f64, f64)> {
    let model = crate::pipeline::Model::stereo_only(StereoBranch::new(&net.config()), p);
    let (mut epe, mut d1) = (0.0, 0.0);
    for f in folders {
        let s = crate::data::middlebury::read_middlebury(f)?;
        let gt =
            s.disparity.as_ref().ok_or_else(|| Error::Format { path: f.display().to_string(), msg: "no ground-truth disparity".into() })?;
        let raw = crate::pipeline::Options { subpixel: false, ..Default::default() };
        let inf = crate::pipeline::infer(dev, &model, &s.left, &s.right, &raw)?;
        let m = crate::eval::metrics::disparity(&inf.disparity, &gt.data, s.nonoccluded.as_deref());
        (epe, d1) = (epe + m.epe / folders.len() as f64, d1 + m.d1 / folders.len() as f64);
    }
    Ok((epe, d1))
}

/// One training step of a stereo branch, recorded (nothing runs): forward, `StereoOutput::loss`,
/// backward, gradient clipping at `clip`, AdamW. Returns the loss; `realize` runs it all.
pub fn step(
    net: &StereoBranch,
    params: &mut Params,
    opt: &mut AdamW,
    [l, r, gt]: [&Tensor; 3],
    lambda_init: f32,
    gamma: f32,
    clip: f32,
) -> Result<Tensor> {
    let total = net.forward(params, l, r)?.loss(gt, lambda_init, gamma)?;
    total.backward()?;
    clip_and_update(params, opt, clip)?;
    Ok(total)
}

/// torch.nn.utils.clip_grad_norm_ then AdamW's step, recorded.
fn clip_and_update(params: &mut Params, opt: &mut AdamW, clip: f32) -> Result<()> {
    let scale = clip_grad_norm(params, clip)?.map(|(_, s)| s);
    opt.step(params, scale.as_ref())
}

/// Computes the updated parameters (of every group) and the loss in one submission; reads back
/// only the loss.
pub fn realize(dev: &Device, params: &[&Params], loss: &Tensor) -> Result<f32> {
    let all: Vec<&Tensor> = params.iter().flat_map(|p| p.iter().map(|(_, t)| t)).collect();
    Ok(dev.run_and_read(&all, &[loss])?[0][0])
}

pub struct TrainArgs {
    pub config: PathBuf,
    pub out: PathBuf,
    pub resume: bool,
}

/// The training log: printed and appended to `<out>/train.log`.
pub(crate) struct Log(std::fs::File);

impl Log {
    fn open(out: &Path) -> Result<Log> {
        let path = out.join("train.log");
        let f = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(&path)
            .map_err(|e| Error::Io { path: path.display().to_string(), msg: e.to_string() })?;
        Ok(Log(f))
    }
    /// Appends `s` to train.log and prints it (above the progress bar when there is one).
    pub(crate) fn line(&mut self, s: String, progress: Option<&crate::progress::Progress>) {
        match progress {
            Some(p) => p.println(&s),
            None => eprintln!("{s}"),
        }
        let _ = writeln!(self.0, "{s}");
    }
}

/// What a stage does each step, around the shared loop: the loss of one training pair.
pub(crate) trait Trainer {
    fn groups(&mut self) -> &mut [Group];
    /// The disparity range the training scenes are rendered with.
    fn max_disp(&self) -> f32;
    /// Records the loss of training pair `index` (forward only; the loop runs the rest).
    fn loss(&mut self, dev: &Device, c: &TrainConfig, pair: &Pair, index: usize) -> Result<Tensor>;
    /// Validation metrics, printed as `name value`.
    fn validate(&mut self, dev: &Device, c: &TrainConfig) -> Result<Vec<(&'static str, f64)>>;
    /// Writes the model folder.
    fn export(&mut self, out: &Path) -> Result<()>;
}

/// Every trained tensor of the stage (weights and AdamW moments, by group and name) for the
/// checksum that data-parallel ranks compare.
fn state_checksum(dev: &Device, groups: &[Group]) -> Result<u64> {
    let ts: Vec<&Tensor> = groups.iter().flat_map(|g| g.params.iter().map(|(_, t)| t).chain(g.opt.state().values())).collect();
    let step = groups[0].opt.step as f32;
    Ok(dev.read(&ts)?.iter().fold(dist::fnv1a(dist::FNV_OFFSET, &[step]), |h, v| dist::fnv1a(h, v)))
}

/// Data-parallel runs: every rank's weights, moments and step must equal rank 0's.
fn check_replicas(dev: &Device, comm: &Comm, groups: &[Group], when: &str) -> Result<()> {
    if comm.size() == 1 {
        return Ok(());
    }
    let sums = comm.all_gather_u64(state_checksum(dev, groups)?, &format!("the parameter checksum {when}"))?;
    let differ: Vec<String> = sums.iter().enumerate().filter(|(_, &h)| h != sums[0]).map(|(r, _)| r.to_string()).collect();
    if differ.is_empty() {
        return Ok(());
    }
    Err(Error::Distributed(format!(
        "the parameters of rank(s) {} differ from rank 0's {when} (each rank must read the same init weights and checkpoint: \
         is --out on a file system every rank sees?)",
        differ.join(", ")
    )))
}

/// One step of `batch` pairs, this rank's `pairs` of them: per pair forward, loss / batch and
/// backward (the gradients accumulate, realized pair by pair so memory stays that of one pair),
/// then the gradients summed over the ranks, per group clipping and AdamW. Returns the mean loss.
/// One pair on one rank records it all and realizes once, as before batching.
fn train_step(
    dev: &Device,
    comm: &Comm,
    c: &TrainConfig,
    stage: &mut dyn Trainer,
    data: &mut Prefetch,
    pairs: std::ops::Range<usize>,
    step: usize,
) -> Result<f32> {
    let last = pairs.end - 1;
    let mut local = 0.0f32;
    let mut pending = None;
    // Data-parallel: this rank's gradients (then its loss), read with the last pair's realization.
    let mut flat = Vec::new();
    let mut accumulate = || -> Result<()> {
        dist::injected_fault(comm.rank(), step)?;
        for j in pairs.clone() {
            let index = step * c.batch + j;
            let pair = data.get(c, stage.max_disp(), index)?;
            let loss = stage.loss(dev, c, &pair, index)?;
            let loss = if c.batch > 1 { loss.mul_scalar(1.0 / c.batch as f32)? } else { loss };
            loss.backward()?;
            let grads: Vec<Tensor> = stage.groups().iter().flat_map(|g| g.params.iter().filter_map(|(_, t)| t.grad())).collect();
            let grads: Vec<&Tensor> = grads.iter().collect();
            match (j == last, comm.size() == 1) {
                (true, true) => pending = Some(loss),
                (true, false) => {
                    flat = dev.read(&grads.iter().copied().chain([&loss]).collect::<Vec<_>>())?.concat();
                    local += flat.pop().expect("the loss");
                    flat.push(local);
                }
                (false, _) => local += dev.run_and_read(&grads, &[&loss])?[0][0],
            }
        }
        Ok(())
    };
    let outcome = accumulate();
    comm.agree(outcome, step)?;
    if comm.size() > 1 {
        // The gradients (and the loss) summed over the ranks in rank order.
        comm.all_reduce_sum(&mut flat, &format!("the gradients of step {step}"))?;
        local = flat.pop().expect("the loss");
        let mut at = 0;
        for t in stage.groups().iter().flat_map(|g| g.params.iter().map(|(_, t)| t)).filter(|t| t.grad().is_some()) {
            let n = t.numel();
            t.set_grad(Some(Tensor::from_slice(dev, &flat[at..at + n], t.shape())?));
            at += n;
        }
    }
    for g in stage.groups().iter_mut() {
        clip_and_update(&mut g.params, &mut g.opt, c.clip)?;
    }
    let groups = stage.groups();
    let params: Vec<&Params> = groups.iter().map(|g| &g.params).collect();
    match pending {
        Some(loss) => Ok(local + realize(dev, &params, &loss)?),
        None => {
            dev.run(&params.iter().flat_map(|p| p.iter().map(|(_, t)| t)).collect::<Vec<_>>())?;
            Ok(local)
        }
    }
}

/// The loop shared by every stage: learning rate, step, realize, progress line (loss, it/s,
/// ETA), validation, checkpoints, resume. In a data-parallel run every rank steps; rank 0 alone
/// validates and writes the log, the checkpoints and the model folder.
pub(crate) fn run(dev: &Device, comm: &Comm, c: &TrainConfig, a: &TrainArgs, stage: &mut dyn Trainer) -> Result<()> {
    let root = comm.is_root();
    comm.set_timeout(std::time::Duration::from_secs_f32(c.dist_timeout));
    let (lo, hi) = comm.shard(c.batch)?;
    if root {
        std::fs::create_dir_all(&a.out).map_err(|e| Error::Io { path: a.out.display().to_string(), msg: e.to_string() })?;
    }
    let ckpt = a.out.join("checkpoint.safetensors");
    if a.resume && ckpt.is_file() {
        checkpoint::load(dev, &ckpt, stage.groups())?;
    }
    let mut log = if root { Some(Log::open(&a.out)?) } else { None };
    let count: usize = stage.groups().iter().map(|g| g.params.num_elements()).sum();
    let first = stage.groups()[0].opt.step as usize;
    let ranks = if comm.size() > 1 { format!(", {} ranks", comm.size()) } else { String::new() };
    if let Some(log) = &mut log {
        log.line(
            format!(
                "train {:?}: {count} trained params, {} steps from step {first}, batch {}{ranks}, config {}",
                c.stage,
                c.steps,
                c.batch,
                a.config.display()
            ),
            None,
        );
    }
    check_replicas(dev, comm, stage.groups(), &format!("at the start (step {first})"))?;
    let mut progress = root.then(|| crate::progress::Progress::new("step", c.steps as u64, first as u64));
    let mut data = Prefetch::new(c.batch, lo..hi);
    let t0 = Instant::now();
    let mut ema = None;
    let mut timing = (0.0f64, (0.0f64, 0u64));
    let profile_step: Option<usize> = std::env::var("GEOSTEREO_PROFILE_STEP").ok().and_then(|v| v.parse().ok());
    while (stage.groups()[0].opt.step as usize) < c.steps {
        let step = stage.groups()[0].opt.step as usize;
        for g in stage.groups().iter_mut() {
            g.opt.lr = lr_at(c, step) * g.lr_scale;
        }
        // GEOSTEREO_PROFILE_STEP=k: the per-kernel profile of the k-th step of this run (from 0;
        // 1 skips the pipeline compilation of the first), printed to stderr.
        let profiled = profile_step == Some(step - first) && dev.has_timestamps();
        if profiled {
            dev.set_profiling(true)?;
        }
        let ts = Instant::now();
        let v = train_step(dev, comm, c, stage, &mut data, lo..hi, step)?;
        // Step times from the second step of this process on (the first compiles the pipelines).
        if step == first {
            timing = (0.0, comm.reduced());
        } else {
            timing.0 += ts.elapsed().as_secs_f64();
        }
        if profiled {
            let p = dev.take_profile();
            dev.set_profiling(false)?;
            eprintln!("\nprofile of step {step}: {:.1} ms of kernels", p.total_ms());
            let rows = if std::env::var_os("GEOSTEREO_PROFILE_GRID").is_some() { usize::MAX } else { 25 };
            for k in p.kernels.iter().take(rows) {
                eprintln!(
                    "    {:<40} {:>5} calls {:>10.3} ms {:>5.1}%",
                    k.label,
                    k.calls,
                    k.total_ms,
                    100.0 * k.total_ms / p.total_ms().max(1e-9)
                );
            }
            eprint!("{}", crate::gpu::scope_table(&p, "    "));
        }
        if !v.is_finite() {
            return Err(Error::NonFinite { what: format!("the training loss at step {step}") });
        }
        ema = Some(ema.map_or(v, |e: f32| 0.98 * e + 0.02 * v));
        let done = step + 1;
        let rate = (done - first) as f64 / t0.elapsed().as_secs_f64().max(1e-9);
        let eta = (c.steps - done) as f64 / rate.max(1e-9);
        if let Some(p) = &mut progress {
            p.set(done as u64, &format!("loss {:.4} {rate:.2} it/s ETA {eta:.0} s", ema.unwrap_or(v)));
        }
        let validating = done.is_multiple_of(c.val_every) || done == c.steps;
        if let (true, Some(log)) = (validating, &mut log) {
            let m = stage.validate(dev, c)?;
            let metrics: Vec<String> = m.iter().map(|(k, v)| format!("{k} {v:.3}")).collect();
            log.line(
                format!(
                    "step {done} loss {:.4} lr {:.2e} {} ({:.1} s)",
                    ema.unwrap_or(v),
                    lr_at(c, step),
                    metrics.join(" "),
                    t0.elapsed().as_secs_f64()
                ),
                progress.as_ref(),
            );
            plot::write(&a.out)?;
        }
        let saving = done.is_multiple_of(c.checkpoint_every) || done == c.steps;
        if saving && root {
            checkpoint::save(&ckpt, stage.groups())?;
        }
        if validating || saving {
            // The other ranks wait here, outside the watched collectives, while rank 0 works.
            comm.barrier();
        }
        if done.is_multiple_of(c.sync_check_every) || done == c.steps {
            check_replicas(dev, comm, stage.groups(), &format!("after step {done}"))?;
        }
    }
    if let Some(p) = &progress {
        p.finish();
    }
    if let Some(log) = &mut log {
        stage.export(&a.out)?;
        if c.steps > first + 1 {
            let ((secs, bytes), (secs0, bytes0)) = (comm.reduced(), timing.1);
            let (steps, wall) = ((c.steps - first - 1) as f64, timing.0);
            let mut line = format!("step time {:.1} ms (the steps after the first, validation not counted)", 1e3 * wall / steps);
            if comm.size() > 1 {
                line += &format!(
                    "; {} ranks: all-reduce {:.1} ms per step ({:.1} %), {} bytes sent per rank per step",
                    comm.size(),
                    1e3 * (secs - secs0) / steps,
                    100.0 * (secs - secs0) / wall.max(1e-9),
                    (bytes - bytes0) / steps as u64
                );
            }
            log.line(line, None);
        }
        log.line(format!("done: model folder {}", a.out.display()), None);
    }
    comm.barrier();
    Ok(())
}

/// The stereo stage.
struct StereoStage {
    net: StereoBranch,
    groups: Vec<Group>,
    /// The normal branch of the init folder, carried into the output folder unchanged.
    carry: Option<PathBuf>,
}

impl Trainer for StereoStage {
    fn groups(&mut self) -> &mut [Group] {
        &mut self.groups
    }
    fn max_disp(&self) -> f32 {
        self.net.config().max_disp() as f32
    }
    fn loss(&mut self, dev: &Device, c: &TrainConfig, s: &Pair, i: usize) -> Result<Tensor> {
        let [l, r, gt, _] = tensors(dev, s, &c.augment(), i)?;
        let out = self.net.forward(&self.groups[0].params, &l, &r)?;
        let total = out.loss(&gt, c.lambda_init, c.gamma)?;
        if c.d2n_weight == 0.0 {
            return Ok(total);
        }
        let n_init = |d: &Tensor| crate::models::diffusion::normal::n_init(d, self.max_disp());
        let geometry = crate::nn::loss::angular_loss(&n_init(&out.d_final)?, &n_init(&gt)?)?;
        total.add(&geometry.mul_scalar(c.d2n_weight)?)
    }
    fn validate(&mut self, dev: &Device, c: &TrainConfig) -> Result<Vec<(&'static str, f64)>> {
        let mut m = vec![("val_epe", validate(dev, &self.net, &self.groups[0].params, c, c.val_pairs)?)];
        if !c.report.is_empty() {
            let (epe, d1) = report(dev, &self.net, &self.groups[0].params, &c.report)?;
            m.extend([("report_noc_epe", epe), ("report_noc_d1", d1)]);
        }
        Ok(m)
    }
    fn export(&mut self, out: &Path) -> Result<()> {
        checkpoint::export_stereo(&out.join("checkpoint.safetensors"), "", &out.join("stereo.safetensors"))?;
        if let Some(n) = &self.carry {
            checkpoint::copy_dir(n, &out.join("normal"))?;
        }
        Ok(())
    }
}

/// Trains the configured stage; writes `<out>/checkpoint.safetensors`, the model folder
/// (`<out>/stereo.safetensors`, `<out>/normal/...`) and appends to `<out>/train.log`.
pub fn train(dev: &Device, a: &TrainArgs) -> Result<()> {
    train_on(dev, &Comm::single(), a)
}

/// `train` as one rank of a data-parallel run (`dist::Comm::from_env` under mpirun).
pub fn train_on(dev: &Device, comm: &Comm, a: &TrainArgs) -> Result<()> {
    let c = TrainConfig::load(&a.config)?;
    match c.stage {
        Stage::Stereo => {
            let (net, params, carry) = match c.stereo_weights() {
                // A model config beside the weights extends them (a new refinement stage): the
                // weights' tensors must all fit it, the rest starts from its init.
                Some(w) if c.model.is_some() => {
                    let net = StereoBranch::new(&c.stereo(&a.config.display().to_string())?);
                    let p = crate::models::geostereo::load_stereo_into(dev, &w, net.specs(), c.seed)?;
                    (net, p, None)
                }
                Some(w) => {
                    let (net, p) = crate::models::geostereo::load_stereo(dev, &w)?;
                    let n = c.init.as_ref().map(|d| d.join("normal"));
                    (net, p, n.filter(|n| n.is_dir()))
                }
                None => {
                    let net = StereoBranch::new(&c.stereo(&a.config.display().to_string())?);
                    let p = Params::init(dev, net.specs(), c.seed)?;
                    (net, p, None)
                }
            };
            let group = Group::new("", params, &c, Some(net.config().to_json()));
            run(dev, comm, &c, a, &mut StereoStage { net, groups: vec![group], carry })
        }
        Stage::Vae | Stage::Normal | Stage::Joint => normal::train(dev, comm, &c, a),
    }
}

#[cfg(test)]
mod tests {
    use super::Prefetch;

    #[test]
    fn each_rank_renders_its_shard_of_every_step_in_order() {
        let seq = |batch, pairs: std::ops::Range<usize>, from| {
            std::iter::successors(Some(from), |&i| Some(Prefetch::after(batch, &pairs, i))).take(5).collect::<Vec<_>>()
        };
        assert_eq!(seq(1, 0..1, 7), [7, 8, 9, 10, 11]);
        assert_eq!(seq(4, 2..4, 2), [2, 3, 6, 7, 10]);
        assert_eq!(seq(4, 0..2, 4), [4, 5, 8, 9, 12]);
        assert_eq!(seq(3, 1..2, 1), [1, 4, 7, 10, 13]);
    }

    #[test]
    fn a_small_training_set_repeats_its_pairs() {
        let cfg = |pairs: usize| -> super::TrainConfig {
            let text = format!(
                r#"{{"format": "geostereo-train", "version": 1, "height": 16, "width": 32, "steps": 1, "lr": 0.001, "crop": 0.5, "pairs": {pairs}}}"#
            );
            serde_json::from_str(&text).unwrap()
        };
        let left = |c: &super::TrainConfig, i| super::pair(c, 8.0, i).left;
        let two = cfg(2);
        assert_eq!(left(&two, 0), left(&two, 2));
        assert_eq!(left(&two, 1), left(&two, 5));
        assert_ne!(left(&two, 0), left(&two, 1));
        // 0: every pair new, as before the option.
        let all = cfg(0);
        assert_eq!(left(&all, 1), left(&two, 1));
        assert_ne!(left(&all, 0), left(&all, 2));
    }
}
