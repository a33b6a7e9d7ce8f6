//! The diffusion normal branch (paper section 3.4). Its networks are numerically diffusers': the
//! SD 1.x / 2.x U-Net (`unet`), AutoencoderKL (`vae`), AutoencoderTiny (`tiny_vae`) and the DDIM
//! scheduler (`ddim`), loaded from diffusers model folders (config.json +
//! diffusion_pytorch_model[.fp16].safetensors) with diffusers' parameter names; `normal` puts them
//! together as GeoStereo's conditioned normal branch.
pub mod blocks;
pub mod config;
pub mod ddim;
pub mod normal;
pub mod tiny_vae;
pub mod unet;
pub mod vae;

pub use config::{TinyVaeConfig, UNetConfig, VaeConfig};
pub use ddim::Ddim;
pub use tiny_vae::TinyVae;
pub use unet::UNet;
pub use vae::Vae;

use crate::error::{Error, Result};
use crate::io::safetensors::{self, HostTensor};
use crate::nn::Params;
use crate::Device;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The weights file of a diffusers model folder: the fp32 file, else the fp16 variant.
pub fn weights_file(dir: &Path) -> Result<PathBuf> {
    for name in ["diffusion_pytorch_model.safetensors", "diffusion_pytorch_model.fp16.safetensors"] {
        let p = dir.join(name);
        if p.is_file() {
            return Ok(p);
        }
    }
    Err(Error::Io {
        path: dir.display().to_string(),
        msg: "no diffusion_pytorch_model.safetensors (or .fp16.safetensors) in this model folder".into(),
    })
}

/// Reads a diffusers folder: the config builds the model, whose declarations check the weights.
fn load<M>(
    dev: &Device,
    dir: &Path,
    build: impl FnOnce(&str, &serde_json::Value) -> Result<M>,
    specs: impl Fn(&M) -> &crate::nn::Specs,
) -> Result<(M, Params)> {
    let cfg = dir.join("config.json");
    let net = build(&cfg.display().to_string(), &config::read_json(&cfg)?)?;
    let p = load_params(dev, dir, specs(&net))?;
    Ok((net, p))
}

/// The weights of a diffusers model folder, checked against `specs` by name and shape.
pub fn load_params(dev: &Device, dir: &Path, specs: &crate::nn::Specs) -> Result<Params> {
    let w = weights_file(dir)?;
    let (host, _) = safetensors::read(&w)?;
    Params::from_host(dev, &w.display().to_string(), host, specs)
}

/// A U-Net from a diffusers folder, its weights checked against the config by name and shape.
pub fn load_unet(dev: &Device, dir: impl AsRef<Path>) -> Result<(UNet, Params)> {
    load(dev, dir.as_ref(), |w, v| Ok(UNet::new(UNetConfig::from_json(w, v)?)), |m| &m.specs)
}

pub fn load_vae(dev: &Device, dir: impl AsRef<Path>) -> Result<(Vae, Params)> {
    load(dev, dir.as_ref(), |w, v| Ok(Vae::new(VaeConfig::from_json(w, v)?)), |m| &m.specs)
}

pub fn load_tiny_vae(dev: &Device, dir: impl AsRef<Path>) -> Result<(TinyVae, Params)> {
    load(dev, dir.as_ref(), |w, v| Ok(TinyVae::new(TinyVaeConfig::from_json(w, v)?)), |m| &m.specs)
}

/// Widens conv_in to `copies` x its input channels, Marigold's way: the weight repeated along the
/// input channels and divided by `copies`, so that equal inputs give the original response.
/// GeoStereo uses 4 copies: [noisy normal latent, left-image latent, N_init latent, warped-right
/// latent].
pub fn widen_conv_in(weights: &mut BTreeMap<String, HostTensor>, config: &mut UNetConfig, copies: usize) -> Result<()> {
    let w = weights
        .get_mut("conv_in.weight")
        .ok_or_else(|| Error::Format { path: "unet weights".into(), msg: "no conv_in.weight to widen".into() })?;
    let [co, ci, kh, kw] = match w.shape[..] {
        [a, b, c, d] => [a, b, c, d],
        _ => return Err(Error::Format { path: "unet weights".into(), msg: format!("conv_in.weight is {:?}, expected 4-D", w.shape) }),
    };
    let k = kh * kw;
    let mut data = Vec::with_capacity(co * ci * copies * k);
    for o in 0..co {
        for _ in 0..copies {
            data.extend(w.data[o * ci * k..(o + 1) * ci * k].iter().map(|v| v / copies as f32));
        }
    }
    *w = HostTensor { shape: vec![co, ci * copies, kh, kw], data };
    config.in_channels = ci * copies;
    Ok(())
}
