//! `geostereo module`: runs one diffusers-compatible module on safetensors inputs, for parity
//! checks against diffusers (tensor names as diffusers' arguments and outputs).
use crate::error::{Error, Result};
use crate::io::safetensors::HostTensor;
use crate::models::diffusion::{self, Ddim};
use crate::nn::Params;
use crate::tensor::Tensor;
use crate::Device;
use std::collections::BTreeMap;
use std::path::Path;

pub const MODULES: &[&str] = &["unet", "vae-encode", "vae-decode", "tiny-vae-encode", "tiny-vae-decode", "ddim"];

fn take<'a>(ins: &'a BTreeMap<String, HostTensor>, module: &str, name: &str) -> Result<&'a HostTensor> {
    ins.get(name).ok_or_else(|| Error::Argument { op: module.into(), msg: format!("missing input tensor '{name}'") })
}

fn finite(module: &str, name: &str, h: &HostTensor) -> Result<()> {
    if h.data.iter().any(|v| !v.is_finite()) {
        return Err(Error::NonFinite { what: format!("{module} input '{name}'") });
    }
    Ok(())
}

fn upload(dev: &Device, module: &str, ins: &BTreeMap<String, HostTensor>, name: &str) -> Result<Tensor> {
    let h = take(ins, module, name)?;
    finite(module, name, h)?;
    Tensor::from_slice(dev, &h.data, &h.shape)
}

/// A 1-element tensor (float or int in the file) as a number.
fn scalar(module: &str, ins: &BTreeMap<String, HostTensor>, name: &str) -> Result<f32> {
    let h = take(ins, module, name)?;
    finite(module, name, h)?;
    match h.data[..] {
        [v] => Ok(v),
        _ => Err(Error::Shape { op: module.into(), msg: format!("'{name}' must have one element, got shape {:?}", h.shape) }),
    }
}

fn unexpected(module: &str, ins: &BTreeMap<String, HostTensor>, allowed: &[&str]) -> Result<()> {
    match ins.keys().find(|k| !allowed.contains(&k.as_str())) {
        Some(k) => {
            Err(Error::Argument { op: module.into(), msg: format!("unexpected input tensor '{k}' (inputs: {})", allowed.join(", ")) })
        }
        None => Ok(()),
    }
}

fn host(t: &Tensor) -> Result<HostTensor> {
    Ok(HostTensor { shape: t.shape().to_vec(), data: t.to_vec()? })
}

/// Options of `geostereo module`.
#[derive(Debug, Clone, Copy, Default)]
pub struct Options {
    /// ddim's num_inference_steps when the inputs do not carry it.
    pub steps: Option<usize>,
    /// VAE tiling with tiles of this many image pixels (diffusers' enable_tiling with
    /// tile_sample_min_size = N, overlap 0.25).
    pub tile: Option<usize>,
}

/// Runs `module` with the model folder (or, for ddim, the scheduler config file) at `model`.
pub fn run(
    dev: &Device,
    module: &str,
    model: &Path,
    ins: &BTreeMap<String, HostTensor>,
    opt: Options,
) -> Result<BTreeMap<String, HostTensor>> {
    let steps = opt.steps;
    let mut out = BTreeMap::new();
    let infer = |p: &Params| p.frozen();
    match module {
        "unet" => {
            unexpected(module, ins, &["sample", "timestep", "encoder_hidden_states"])?;
            let (net, p) = diffusion::load_unet(dev, model)?;
            let t = scalar(module, ins, "timestep")?;
            let (x, ctx) = (upload(dev, module, ins, "sample")?, upload(dev, module, ins, "encoder_hidden_states")?);
            let y = dev.no_grad(|| net.forward(&infer(&p), &x, &[t], &ctx))?;
            out.insert("sample".into(), host(&y)?);
        }
        "vae-encode" | "vae-decode" | "tiny-vae-encode" | "tiny-vae-decode" => {
            unexpected(module, ins, &["sample"])?;
            let x = upload(dev, module, ins, "sample")?;
            let encode = module.ends_with("encode");
            let y = if module.starts_with("tiny") {
                let (net, p) = diffusion::load_tiny_vae(dev, model)?;
                dev.no_grad(|| if encode { net.encode(&infer(&p), &x) } else { net.decode(&infer(&p), &x) })?
            } else {
                let (mut net, p) = diffusion::load_vae(dev, model)?;
                net.tiling = opt.tile.map(|sample| diffusion::vae::Tiling { sample, overlap: 0.25 });
                dev.no_grad(|| if encode { net.encode(&infer(&p), &x) } else { net.decode(&infer(&p), &x) })?
            };
            out.insert("sample".into(), host(&y)?);
        }
        "ddim" => {
            unexpected(module, ins, &["model_output", "timestep", "sample", "num_inference_steps"])?;
            let sched = Ddim::load(model)?;
            let n = match (ins.contains_key("num_inference_steps"), steps) {
                (true, _) => scalar(module, ins, "num_inference_steps")? as usize,
                (false, Some(n)) => n,
                (false, None) => {
                    return Err(Error::Argument {
                        op: module.into(),
                        msg: "give num_inference_steps (an input tensor or --steps N)".into(),
                    })
                }
            };
            let t = scalar(module, ins, "timestep")?;
            if t < 0.0 || t.fract() != 0.0 {
                return Err(Error::Argument { op: module.into(), msg: format!("timestep must be a non-negative integer, got {t}") });
            }
            let (m, x) = (upload(dev, module, ins, "model_output")?, upload(dev, module, ins, "sample")?);
            let (prev, x0) = dev.no_grad(|| sched.step(&m, t as usize, &x, n))?;
            out.insert("prev_sample".into(), host(&prev)?);
            out.insert("pred_original_sample".into(), host(&x0)?);
        }
        other => {
            return Err(Error::Argument { op: "module".into(), msg: format!("unknown module '{other}' (modules: {})", MODULES.join(", ")) })
        }
    }
    Ok(out)
}
