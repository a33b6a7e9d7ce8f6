//! The whole GeoStereo model as a folder: the stereo branch and, optionally, the diffusion normal
//! branch as diffusers-layout subfolders (so diffusers reads them too):
//!
//! ```text
//! stereo.safetensors                        the stereo branch (its config in the metadata)
//! normal/unet/config.json                   UNet2DConditionModel, in_channels = 4 x latent
//! normal/unet/diffusion_pytorch_model.safetensors
//! normal/vae/config.json                    AutoencoderTiny or AutoencoderKL
//! normal/vae/diffusion_pytorch_model.safetensors
//! normal/scheduler/scheduler_config.json    DDIMScheduler (prediction_type "sample")
//! normal/geostereo.json                     optional: {"residual": true (x0 over the N_init latent),
//!                                            "d2n_headroom": 1.5 (D2N's d_max over the range),
//!                                            "n_init": "d2n" | "plane_fit" (what N_init is),
//!                                            "pixel_residual": true (normals over N_init in pixels)}
//! ```
use super::diffusion::normal::{Autoencoder, NInit, NormalBranch, NormalParams};
use super::diffusion::{config, Ddim, TinyVae, TinyVaeConfig, UNet, UNetConfig, Vae, VaeConfig};
use super::stereo::{StereoBranch, StereoConfig};
use crate::error::{Error, Result};
use crate::io::safetensors;
use crate::nn::{Params, Specs};
use crate::Device;
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::Path;

/// The diffusers configs of a normal branch (what its folder stores).
#[derive(Debug, Clone)]
pub struct NormalSpec {
    pub unet: Value,
    pub vae: Value,
    pub scheduler: Value,
    /// x0 is predicted as a residual over the N_init latent (`NormalBranch::residual`).
    pub residual: bool,
    /// D2N's d_max over the disparity range (`NormalBranch::d2n_headroom`).
    pub d2n_headroom: f32,
    /// What N_init is (`NormalBranch::n_init`).
    pub n_init: NInit,
    /// `NormalBranch::pixel_residual`.
    pub pixel_residual: bool,
}

/// `normal/geostereo.json`: what the diffusers configs cannot say.
const OPTIONS: &str = "geostereo.json";

impl NormalSpec {
    /// Builds the networks; `what` names the source in errors.
    pub fn build(&self, what: &str) -> Result<NormalBranch> {
        let unet = UNet::new(UNetConfig::from_json(&format!("{what}: unet"), &self.unet)?);
        let vae = match self.vae.get("_class_name").and_then(|c| c.as_str()) {
            Some("AutoencoderKL") => Autoencoder::Kl(Box::new(Vae::new(VaeConfig::from_json(&format!("{what}: vae"), &self.vae)?))),
            _ => Autoencoder::Tiny(Box::new(TinyVae::new(TinyVaeConfig::from_json(&format!("{what}: vae"), &self.vae)?))),
        };
        let mut b = NormalBranch::new(unet, vae, Ddim::from_json(&format!("{what}: scheduler"), &self.scheduler)?)?;
        b.residual = self.residual;
        b.d2n_headroom = self.d2n_headroom;
        b.n_init = self.n_init;
        b.pixel_residual = self.pixel_residual;
        Ok(b)
    }

    pub fn read(dir: &Path) -> Result<NormalSpec> {
        let options = dir.join(OPTIONS);
        let (residual, d2n_headroom, n_init, pixel_residual) = match options.is_file() {
            true => {
                let v = config::read_json(&options)?;
                let what = options.display().to_string();
                let j = config::Json { what: &what, v: &v };
                let name = j.str("n_init", NInit::D2n.name())?;
                let Some(n_init) = NInit::named(&name) else {
                    return Err(Error::Format {
                        path: what,
                        msg: format!("n_init must be one of {:?}, got \"{name}\"", NInit::ALL.map(|k| k.name())),
                    });
                };
                (
                    j.bool("residual", false)?,
                    check_headroom(&what, j.f64("d2n_headroom", 1.0)? as f32)?,
                    n_init,
                    j.bool("pixel_residual", false)?,
                )
            }
            false => (false, 1.0, NInit::D2n, false),
        };
        Ok(NormalSpec {
            unet: config::read_json(&dir.join("unet/config.json"))?,
            vae: config::read_json(&dir.join("vae/config.json"))?,
            scheduler: config::read_json(&dir.join("scheduler/scheduler_config.json"))?,
            residual,
            d2n_headroom,
            n_init,
            pixel_residual,
        })
    }
}

/// A D2N headroom must be finite and at least 1 (`what` names its source in the error).
pub fn check_headroom(what: &str, h: f32) -> Result<f32> {
    if h.is_finite() && h >= 1.0 {
        return Ok(h);
    }
    Err(Error::Format { path: what.into(), msg: format!("d2n_headroom must be finite and >= 1, got {h}") })
}

/// The autoencoder's parameter declarations.
pub fn vae_specs(b: &NormalBranch) -> &Specs {
    match &b.vae {
        Autoencoder::Kl(v) => &v.specs,
        Autoencoder::Tiny(v) => &v.specs,
    }
}

/// A stereo branch from a weights file whose metadata carries its config, or from a stereo
/// stage's training checkpoint (its AdamW moments skipped), so a run can be evaluated mid-way.
/// A stereo weights file's tensors and metadata; of a stereo stage's training checkpoint, the
/// weights without AdamW's moments.
fn read_weights(path: &Path) -> Result<(BTreeMap<String, safetensors::HostTensor>, BTreeMap<String, String>)> {
    let (mut host, meta) = safetensors::read(path)?;
    if meta.contains_key("geostereo.step") {
        host.retain(|k, _| !k.starts_with("adamw."));
    }
    Ok((host, meta))
}

pub fn load_stereo(dev: &Device, path: &Path) -> Result<(StereoBranch, Params)> {
    let what = path.display().to_string();
    let (host, meta) = read_weights(path)?;
    let cfg = meta.get("geostereo.config").ok_or_else(|| Error::Format {
        path: what.clone(),
        msg: "no geostereo.config in the metadata (not a stereo weights file written by this engine)".into(),
    })?;
    let net = StereoBranch::new(&StereoConfig::from_json(&what, cfg)?);
    let p = Params::from_host(dev, &what, host, net.specs())?;
    Ok((net, p))
}

/// A stereo weights file (or checkpoint) loaded into a larger branch's `specs`: every tensor of
/// the file must be one of the specs, with its shape; the specs the file lacks start from their
/// init (seeded).
pub fn load_stereo_into(dev: &Device, path: &Path, specs: &Specs, seed: u64) -> Result<Params> {
    let what = path.display().to_string();
    let (host, _) = read_weights(path)?;
    let known = Specs(specs.0.iter().filter(|s| host.contains_key(&s.name)).cloned().collect());
    let loaded = Params::from_host(dev, &what, host, &known)?;
    let mut p = Params::init(dev, specs, seed)?;
    for (name, t) in loaded.iter() {
        p.set(name, t.clone());
    }
    Ok(p)
}

pub use super::diffusion::load_params;

/// The normal branch of a model folder (`<dir>/normal`), checked by name and shape.
pub fn load_normal(dev: &Device, dir: &Path) -> Result<(NormalSpec, NormalBranch, NormalParams)> {
    let spec = NormalSpec::read(dir)?;
    let b = spec.build(&dir.display().to_string())?;
    let unet = load_params(dev, &dir.join("unet"), &b.unet.specs)?;
    let vae = load_params(dev, &dir.join("vae"), vae_specs(&b))?;
    Ok((spec, b, NormalParams { unet, vae }))
}

fn write_json(path: &Path, v: &Value) -> Result<()> {
    let dir = path.parent().expect("a file in a folder");
    std::fs::create_dir_all(dir).map_err(|e| Error::Io { path: dir.display().to_string(), msg: e.to_string() })?;
    let text = serde_json::to_string_pretty(v).expect("JSON values serialize") + "\n";
    safetensors::write_atomic(path, text.as_bytes())
}

/// Writes one part of the normal branch (`unet` or `vae`) into `<dir>/<part>/`.
pub fn save_part(dir: &Path, part: &str, config: &Value, p: &Params) -> Result<()> {
    write_json(&dir.join(part).join("config.json"), config)?;
    p.save(dir.join(part).join("diffusion_pytorch_model.safetensors"), Default::default())
}

/// Writes the whole normal branch into `dir` (a model folder's `normal/`).
pub fn save_normal(dir: &Path, spec: &NormalSpec, p: &NormalParams) -> Result<()> {
    save_part(dir, "unet", &spec.unet, &p.unet)?;
    save_part(dir, "vae", &spec.vae, &p.vae)?;
    write_json(&dir.join("scheduler/scheduler_config.json"), &spec.scheduler)?;
    write_json(
        &dir.join(OPTIONS),
        &serde_json::json!({ "residual": spec.residual, "d2n_headroom": spec.d2n_headroom, "n_init": spec.n_init.name(), "pixel_residual": spec.pixel_residual }),
    )
}
