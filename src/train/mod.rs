//! `geostereo train --config FILE`: the stereo stage of the paper's training on seeded synthetic
//! pairs (the normal branch and the joint stage build on the same loop). Smooth-L1 on D_init and
//! gamma-weighted on each GRU iterate, AdamW, constant learning rate then x0.1 at 80 % of the
//! steps, gradient clipping, colour jitter (asymmetric on the right image), periodic validation
//! EPE on held-out scenes, atomic checkpoints (weights + AdamW moments + step) that resume
//! exactly: the data of step i depends only on (seed, i).
use crate::data::synthetic;
use crate::error::{Error, Result};
use crate::io::safetensors::{self, HostTensor};
use crate::models::stereo::{StereoBranch, StereoConfig};
use crate::nn::Params;
use crate::optim::{clip_grad_norm, AdamW};
use crate::tensor::Tensor;
use crate::Device;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrainConfig {
    /// "geostereo-train", version 1.
    pub format: String,
    pub version: u32,
    /// A stereo config: {"branch": "light", "config": {...}} or {"branch": "light", "size": "tiny"}.
    pub model: serde_json::Value,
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
}

fn one() -> f32 {
    1.0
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

impl TrainConfig {
    pub fn load(path: &Path) -> Result<TrainConfig> {
        let what = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| Error::Io { path: what.clone(), msg: e.to_string() })?;
        let c: TrainConfig =
            serde_json::from_str(&text).map_err(|e| Error::Format { path: what.clone(), msg: format!("bad training config: {e}") })?;
        if c.format != "geostereo-train" || c.version != 1 {
            return Err(Error::Format {
                path: what,
                msg: format!("format must be geostereo-train version 1, got {} version {}", c.format, c.version),
            });
        }
        if c.steps == 0 || c.lr.is_nan() || c.lr <= 0.0 || c.height == 0 || c.width == 0 || c.val_every == 0 || c.checkpoint_every == 0 {
            return Err(Error::Format {
                path: what,
                msg: "steps, lr, height, width, val_every and checkpoint_every must be positive".into(),
            });
        }
        Ok(c)
    }

    pub fn stereo(&self, what: &str) -> Result<StereoConfig> {
        match (self.model.get("branch").and_then(|b| b.as_str()), self.model.get("size").and_then(|s| s.as_str())) {
            (Some(b), Some(s)) => StereoConfig::named(b, s),
            _ => {
                let mut v = self.model.clone();
                v["format"] = "geostereo-stereo".into();
                v["version"] = 1.into();
                StereoConfig::from_json(what, &v.to_string())
            }
        }
    }
}

/// The learning rate at `step`: constant, then a tenth from 80 % of the steps on.
pub fn lr_at(c: &TrainConfig, step: usize) -> f32 {
    if step * 5 >= c.steps * 4 {
        c.lr * 0.1
    } else {
        c.lr
    }
}

fn jitter(img: &[f32], amp: f32, seed: u64) -> Vec<f32> {
    if amp == 0.0 {
        return img.to_vec();
    }
    let mut s = seed.wrapping_mul(0x9e3779b97f4a7c15) | 1;
    let mut r = || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 40) as f32 / (1u64 << 24) as f32 * 2.0 - 1.0
    };
    let (b, c) = (r() * amp, 1.0 + r() * amp);
    img.iter().map(|v| ((v - 0.5) * c + 0.5 + b).clamp(0.0, 1.0)).collect()
}

/// Training pair `i` (the same for a given seed whatever the resume point).
fn pair(c: &TrainConfig, max_disp: f32, i: u64) -> synthetic::Pair {
    synthetic::plane_and_box(c.height, c.width, max_disp, c.seed.wrapping_mul(1_000_003).wrapping_add(i))
}

/// Mean EPE of D_final over the visible pixels of `n` held-out scenes.
pub fn validate(dev: &Device, net: &StereoBranch, p: &Params, c: &TrainConfig, n: usize) -> Result<f64> {
    let frozen = p.frozen();
    let mut total = 0.0;
    for k in 0..n {
        let s = pair(c, net.config().max_disp() as f32, u64::MAX - k as u64);
        let (h, w) = (s.height, s.width);
        let l = Tensor::from_slice(dev, &s.left, &[1, 3, h, w])?;
        let r = Tensor::from_slice(dev, &s.right, &[1, 3, h, w])?;
        let d = dev.no_grad(|| net.forward(&frozen, &l, &r))?.d_final.to_vec()?;
        total += crate::eval::metrics::disparity(&d, &s.disparity, Some(&s.visible)).epe;
    }
    Ok(total / n.max(1) as f64)
}

/// Writes weights, AdamW moments and the step atomically (`<path>`), with the model config.
fn save_checkpoint(path: &Path, net: &StereoBranch, p: &Params, opt: &AdamW) -> Result<()> {
    let dev = p.iter().next().map(|(_, t)| t.device().clone()).expect("a parameter");
    let mut names = Vec::new();
    let mut ts = Vec::new();
    for (k, t) in p.iter() {
        names.push(k.clone());
        ts.push(t.clone());
    }
    for (k, t) in opt.state() {
        names.push(format!("adamw.{k}"));
        ts.push(t.clone());
    }
    let vals = dev.read(&ts.iter().collect::<Vec<_>>())?;
    let host: BTreeMap<String, HostTensor> =
        names.into_iter().zip(ts.iter().zip(vals)).map(|(n, (t, d))| (n, HostTensor { shape: t.shape().to_vec(), data: d })).collect();
    let meta = [("geostereo.config".to_string(), net.config().to_json()), ("geostereo.step".to_string(), opt.step.to_string())]
        .into_iter()
        .collect();
    safetensors::write(path, &host, Some(meta))
}

/// The weights of a checkpoint without the optimizer state (what `predict` loads).
pub fn export_weights(checkpoint: &Path, out: &Path) -> Result<()> {
    let (mut host, meta) = safetensors::read(checkpoint)?;
    host.retain(|k, _| !k.starts_with("adamw."));
    let keep = meta.into_iter().filter(|(k, _)| k == "geostereo.config").collect();
    safetensors::write(out, &host, Some(keep))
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
    let scale = clip_grad_norm(params, clip)?.map(|(_, s)| s);
    opt.step(params, scale.as_ref())?;
    Ok(total)
}

/// Computes the updated parameters and the loss in one submission; reads back only the loss.
pub fn realize(dev: &Device, params: &Params, loss: &Tensor) -> Result<f32> {
    let all: Vec<&Tensor> = params.iter().map(|(_, t)| t).collect();
    Ok(dev.run_and_read(&all, &[loss])?[0][0])
}

pub struct TrainArgs {
    pub config: PathBuf,
    pub out: PathBuf,
    pub resume: bool,
}

/// Trains; writes `<out>/checkpoint.safetensors`, `<out>/stereo.safetensors` and appends to
/// `<out>/train.log`.
pub fn train(dev: &Device, a: &TrainArgs) -> Result<()> {
    let c = TrainConfig::load(&a.config)?;
    let cfg = c.stereo(&a.config.display().to_string())?;
    let net = StereoBranch::new(&cfg);
    std::fs::create_dir_all(&a.out).map_err(|e| Error::Io { path: a.out.display().to_string(), msg: e.to_string() })?;
    let ckpt = a.out.join("checkpoint.safetensors");
    let mut opt = AdamW::new(c.lr);
    opt.weight_decay = c.weight_decay;
    let mut params = if a.resume && ckpt.is_file() {
        let (mut host, meta) = safetensors::read(&ckpt)?;
        let moments: BTreeMap<String, HostTensor> =
            host.iter().filter(|(k, _)| k.starts_with("adamw.")).map(|(k, v)| (k["adamw.".len()..].to_string(), v.clone())).collect();
        host.retain(|k, _| !k.starts_with("adamw."));
        let p = Params::from_host(dev, &ckpt.display().to_string(), host, net.specs())?;
        opt.step = meta.get("geostereo.step").and_then(|s| s.parse().ok()).unwrap_or(0);
        for (k, m) in moments {
            opt.set_state(&k, Tensor::from_slice(dev, &m.data, &m.shape)?);
        }
        p
    } else {
        Params::init(dev, net.specs(), c.seed)?
    };
    let mut log = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(a.out.join("train.log"))
        .map_err(|e| Error::Io { path: a.out.join("train.log").display().to_string(), msg: e.to_string() })?;
    let mut logln = |s: String| {
        eprintln!("{s}");
        let _ = writeln!(log, "{s}");
    };
    logln(format!("train: {} params, {} steps from step {}, config {}", params.num_elements(), c.steps, opt.step, a.config.display()));
    let max_disp = cfg.max_disp() as f32;
    let t0 = Instant::now();
    let first = opt.step as usize;
    let mut ema = None;
    while (opt.step as usize) < c.steps {
        let step = opt.step as usize;
        opt.lr = lr_at(&c, step);
        let s = pair(&c, max_disp, step as u64);
        let (h, w) = (s.height, s.width);
        let l = Tensor::from_slice(dev, &jitter(&s.left, c.jitter, 2 * step as u64), &[1, 3, h, w])?;
        let r = Tensor::from_slice(dev, &jitter(&s.right, c.jitter, 2 * step as u64 + 1), &[1, 3, h, w])?;
        let gt = Tensor::from_slice(dev, &s.disparity, &[1, 1, h, w])?;
        let total = self::step(&net, &mut params, &mut opt, [&l, &r, &gt], c.lambda_init, c.gamma, c.clip)?;
        let v = realize(dev, &params, &total)?;
        if !v.is_finite() {
            return Err(Error::NonFinite { what: format!("the training loss at step {step}") });
        }
        ema = Some(ema.map_or(v, |e: f32| 0.98 * e + 0.02 * v));
        let done = opt.step as usize;
        let rate = (done - first) as f64 / t0.elapsed().as_secs_f64().max(1e-9);
        let eta = (c.steps - done) as f64 / rate.max(1e-9);
        eprint!("\rstep {done}/{} loss {:.4} {:.2} it/s ETA {:.0} s   ", c.steps, ema.unwrap_or(v), rate, eta);
        if done.is_multiple_of(c.val_every) || done == c.steps {
            let epe = validate(dev, &net, &params, &c, c.val_pairs)?;
            eprintln!();
            logln(format!(
                "step {done} loss {:.4} lr {:.2e} val_epe {epe:.3} ({:.1} s)",
                ema.unwrap_or(v),
                opt.lr,
                t0.elapsed().as_secs_f64()
            ));
        }
        if done.is_multiple_of(c.checkpoint_every) || done == c.steps {
            save_checkpoint(&ckpt, &net, &params, &opt)?;
        }
    }
    export_weights(&ckpt, &a.out.join("stereo.safetensors"))?;
    logln(format!("done: {}", a.out.join("stereo.safetensors").display()));
    Ok(())
}
