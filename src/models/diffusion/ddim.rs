//! DDIMScheduler with eta = 0: betas (linear, scaled_linear, squaredcos_cap_v2), optional rescale
//! to zero terminal SNR, timestep spacings leading / trailing / linspace, prediction types
//! epsilon / v_prediction / sample, clip_sample. The schedule is computed on the host in f32 as
//! PyTorch does; a step is a few elementwise ops on the device.
use super::config::{read_json, Json};
use crate::error::{arg_err, Error, Result};
use crate::tensor::Tensor;
use serde_json::Value;
use std::path::Path;

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Prediction {
    Epsilon,
    VPrediction,
    Sample,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Spacing {
    Leading,
    Trailing,
    Linspace,
}

#[derive(Debug, Clone)]
pub struct Ddim {
    pub num_train_timesteps: usize,
    pub alphas_cumprod: Vec<f32>,
    pub final_alpha_cumprod: f32,
    pub prediction: Prediction,
    pub spacing: Spacing,
    pub steps_offset: usize,
    pub clip_sample: Option<f32>,
}

impl Ddim {
    pub fn load(path: impl AsRef<Path>) -> Result<Ddim> {
        let path = path.as_ref();
        Self::from_json(&path.display().to_string(), &read_json(path)?)
    }

    pub fn from_json(what: &str, v: &Value) -> Result<Ddim> {
        let j = Json { what, v };
        // No class check: diffusers builds a DDIMScheduler from another scheduler's config too.
        let bad = |msg: String| Error::Format { path: what.to_string(), msg };
        let t = j.usize("num_train_timesteps", 1000)?;
        if t == 0 {
            return Err(bad("num_train_timesteps must be positive".into()));
        }
        if j.has("trained_betas") {
            return Err(bad("trained_betas is not supported".into()));
        }
        j.only("thresholding", &Value::Bool(false))?;
        let (start, end) = (j.f64("beta_start", 0.0001)?, j.f64("beta_end", 0.02)?);
        let linspace = |a: f32, b: f32| -> Vec<f32> {
            // torch.linspace in f32: start + i * step, the second half computed from the end.
            let step = (b - a) / (t.max(2) - 1) as f32;
            (0..t).map(|i| if i < t / 2 { a + step * i as f32 } else { b - step * (t - 1 - i) as f32 }).collect()
        };
        let mut betas = match j.str("beta_schedule", "linear")?.as_str() {
            "linear" => linspace(start as f32, end as f32),
            // The square roots are Python floats (f64) before torch.linspace.
            "scaled_linear" => linspace(start.sqrt() as f32, end.sqrt() as f32).into_iter().map(|b| b * b).collect(),
            "squaredcos_cap_v2" => {
                let ab = |x: f64| ((x + 0.008) / 1.008 * std::f64::consts::FRAC_PI_2).cos().powi(2);
                (0..t).map(|i| (1.0 - ab((i + 1) as f64 / t as f64) / ab(i as f64 / t as f64)).min(0.999) as f32).collect()
            }
            other => return Err(bad(format!("beta_schedule {other} is not supported (linear, scaled_linear, squaredcos_cap_v2)"))),
        };
        if j.bool("rescale_betas_zero_snr", false)? {
            betas = rescale_zero_terminal_snr(&betas);
        }
        let mut alphas_cumprod = Vec::with_capacity(t);
        let mut acc = 1.0f32;
        for b in &betas {
            acc *= 1.0 - b;
            alphas_cumprod.push(acc);
        }
        let final_alpha_cumprod = if j.bool("set_alpha_to_one", true)? { 1.0 } else { alphas_cumprod[0] };
        let prediction = match j.str("prediction_type", "epsilon")?.as_str() {
            "epsilon" => Prediction::Epsilon,
            "v_prediction" => Prediction::VPrediction,
            "sample" => Prediction::Sample,
            other => return Err(bad(format!("prediction_type {other} is not supported (epsilon, v_prediction, sample)"))),
        };
        let spacing = match j.str("timestep_spacing", "leading")?.as_str() {
            "leading" => Spacing::Leading,
            "trailing" => Spacing::Trailing,
            "linspace" => Spacing::Linspace,
            other => return Err(bad(format!("timestep_spacing {other} is not supported (leading, trailing, linspace)"))),
        };
        let clip_sample = j.bool("clip_sample", true)?.then_some(j.f64("clip_sample_range", 1.0)? as f32);
        Ok(Ddim {
            num_train_timesteps: t,
            alphas_cumprod,
            final_alpha_cumprod,
            prediction,
            spacing,
            steps_offset: j.usize("steps_offset", 0)?,
            clip_sample,
        })
    }

    /// The timesteps of `n` inference steps, first to last (diffusers' set_timesteps).
    pub fn timesteps(&self, n: usize) -> Result<Vec<usize>> {
        let t = self.num_train_timesteps;
        if n == 0 || n > t {
            return arg_err("ddim", format!("num_inference_steps must be in 1..={t}, got {n}"));
        }
        let ts: Vec<i64> = match self.spacing {
            Spacing::Linspace => {
                let step = (t - 1) as f64 / (n.max(2) - 1) as f64;
                (0..n).rev().map(|i| (if n == 1 { 0.0 } else { i as f64 * step }).round_ties_even() as i64).collect()
            }
            Spacing::Leading => (0..n).rev().map(|i| (i * (t / n)) as i64 + self.steps_offset as i64).collect(),
            Spacing::Trailing => {
                // np.round(np.arange(T, 0, -T / n)) - 1
                let ratio = t as f64 / n as f64;
                let len = (t as f64 / ratio).ceil() as usize;
                (0..len).map(|k| (t as f64 - k as f64 * ratio).round_ties_even() as i64 - 1).collect()
            }
        };
        Ok(ts.into_iter().map(|x| x.clamp(0, t as i64 - 1) as usize).collect())
    }

    /// One deterministic step (eta = 0) at `timestep` of a run with `num_inference_steps`: returns
    /// (prev_sample, pred_original_sample).
    pub fn step(&self, model_output: &Tensor, timestep: usize, sample: &Tensor, num_inference_steps: usize) -> Result<(Tensor, Tensor)> {
        let t = self.num_train_timesteps;
        if timestep >= t || num_inference_steps == 0 {
            return arg_err("ddim", format!("timestep {timestep} must be below num_train_timesteps {t}, with num_inference_steps > 0"));
        }
        if model_output.shape() != sample.shape() {
            return Err(Error::Shape {
                op: "ddim".into(),
                msg: format!("model_output {:?} and sample {:?} must have one shape", model_output.shape(), sample.shape()),
            });
        }
        let prev = timestep as i64 - (t / num_inference_steps) as i64;
        let a_t = self.alphas_cumprod[timestep];
        let a_prev = if prev >= 0 { self.alphas_cumprod[prev as usize] } else { self.final_alpha_cumprod };
        let b_t = 1.0 - a_t;
        let (sa, sb) = (a_t.sqrt(), b_t.sqrt());
        let (mut x0, eps) = match self.prediction {
            Prediction::Epsilon => (sample.sub(&model_output.mul_scalar(sb)?)?.mul_scalar(1.0 / sa)?, model_output.clone()),
            Prediction::Sample => (model_output.clone(), sample.sub(&model_output.mul_scalar(sa)?)?.mul_scalar(1.0 / sb)?),
            Prediction::VPrediction => {
                (sample.mul_scalar(sa)?.sub(&model_output.mul_scalar(sb)?)?, model_output.mul_scalar(sa)?.add(&sample.mul_scalar(sb)?)?)
            }
        };
        if let Some(r) = self.clip_sample {
            x0 = x0.clamp(Some(-r), Some(r))?;
        }
        let prev_sample = x0.mul_scalar(a_prev.sqrt())?.add(&eps.mul_scalar((1.0 - a_prev).sqrt())?)?;
        Ok((prev_sample, x0))
    }
}

/// diffusers' rescale_zero_terminal_snr: shift and scale sqrt(alphas_cumprod) so that the last is
/// 0 and the first unchanged, then back to betas.
fn rescale_zero_terminal_snr(betas: &[f32]) -> Vec<f32> {
    let mut acc = 1.0f32;
    let mut sq: Vec<f32> = betas
        .iter()
        .map(|b| {
            acc *= 1.0 - b;
            acc.sqrt()
        })
        .collect();
    let (s0, sl) = (sq[0], *sq.last().expect("at least one beta"));
    let scale = s0 / (s0 - sl);
    for v in sq.iter_mut() {
        *v = (*v - sl) * scale;
    }
    let bar: Vec<f32> = sq.iter().map(|v| v * v).collect();
    let mut out = Vec::with_capacity(bar.len());
    out.push(1.0 - bar[0]);
    for i in 1..bar.len() {
        out.push(1.0 - bar[i] / bar[i - 1]);
    }
    out
}
