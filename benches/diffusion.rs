//! Diffusion cases with the SD 2.1 shapes (weights-format/diffusion/*.json, random weights): one
//! U-Net step, VAE encode and decode (tiled: one SD VAE activation at 512 x 512 is 256 MiB, over
//! lavapipe's 128 MiB binding limit), TAESD; f32, and f16 storage for the conv weights.
use super::{models::LazyCase, rand, Case};
use geostereo::models::diffusion::{vae::Tiling, TinyVae, TinyVaeConfig, UNet, UNetConfig, Vae, VaeConfig};
use geostereo::nn::Params;
use geostereo::{DType, Device};
use std::rc::Rc;

fn config(name: &str) -> serde_json::Value {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("weights-format/diffusion").join(name);
    serde_json::from_str(&std::fs::read_to_string(&p).expect("a bundled config")).expect("valid JSON")
}

/// Random weights (PyTorch's default init) with 4-D conv weights optionally stored as f16.
fn weights(dev: &Device, specs: &geostereo::nn::Specs, f16: bool) -> Params {
    let p = Params::init(dev, specs, 1).expect("initializing the weights").frozen();
    if !f16 {
        return p;
    }
    let mut h = Params::default();
    for (k, t) in p.iter() {
        h.set(k, if t.rank() == 4 { t.to_dtype(DType::F16).expect("f16 weights") } else { t.clone() });
    }
    let all: Vec<_> = h.iter().map(|(_, t)| t).collect();
    dev.run(&all).expect("realizing the f16 weights");
    h
}

fn unet(dev: &Device, lat: (usize, usize), f16: bool) -> Case {
    let net = Rc::new(UNet::new(UNetConfig::from_json("sd21-unet.json", &config("sd21-unet.json")).expect("the SD 2.1 config")));
    let p = Rc::new(weights(dev, &net.specs, f16));
    Case {
        name: if f16 { "unet_sd21_f16" } else { "unet_sd21" },
        shape: format!("latent {}x{} (1,77,1024) ctx{}", lat.0, lat.1, if f16 { " f16 conv weights" } else { "" }),
        flops: 0.0,
        bytes: 0.0,
        inputs: vec![rand(dev, &[1, 4, lat.0, lat.1], 1, false), rand(dev, &[1, 77, 1024], 2, false)],
        run: Box::new(move |x| Ok(vec![x[0].device().no_grad(|| net.forward(&p, &x[0], &[999.0], &x[1]))?])),
    }
}

fn vae(dev: &Device, lat: (usize, usize), encode: bool, tile: usize) -> Case {
    let mut v = Vae::new(VaeConfig::from_json("sd21-vae.json", &config("sd21-vae.json")).expect("the SD 2.1 VAE config"));
    v.tiling = Some(Tiling { sample: tile, overlap: 0.25 });
    let p = Rc::new(weights(dev, &v.specs, false));
    let net = Rc::new(v);
    let input = if encode { rand(dev, &[1, 3, 8 * lat.0, 8 * lat.1], 3, false) } else { rand(dev, &[1, 4, lat.0, lat.1], 4, false) };
    Case {
        name: if encode { "vae_sd21_encode" } else { "vae_sd21_decode" },
        shape: format!("{}x{} image, {tile} px tiles", 8 * lat.0, 8 * lat.1),
        flops: 0.0,
        bytes: 0.0,
        inputs: vec![input],
        run: Box::new(move |x| Ok(vec![x[0].device().no_grad(|| if encode { net.encode(&p, &x[0]) } else { net.decode(&p, &x[0]) })?])),
    }
}

fn taesd(dev: &Device, lat: (usize, usize), encode: bool) -> Case {
    let net = Rc::new(TinyVae::new(TinyVaeConfig::from_json("taesd.json", &config("taesd.json")).expect("the TAESD config")));
    let p = Rc::new(weights(dev, &net.specs, false));
    let input = if encode { rand(dev, &[1, 3, 8 * lat.0, 8 * lat.1], 5, false) } else { rand(dev, &[1, 4, lat.0, lat.1], 6, false) };
    Case {
        name: if encode { "taesd_encode" } else { "taesd_decode" },
        shape: format!("{}x{} image", 8 * lat.0, 8 * lat.1),
        flops: 0.0,
        bytes: 0.0,
        inputs: vec![input],
        run: Box::new(move |x| Ok(vec![x[0].device().no_grad(|| if encode { net.encode(&p, &x[0]) } else { net.decode(&p, &x[0]) })?])),
    }
}

pub fn cases(dev: &Device, quick: bool) -> Vec<LazyCase<'_>> {
    let sizes: Vec<(usize, usize)> = if quick { vec![(8, 8)] } else { vec![(64, 64), (96, 128)] };
    let mut v: Vec<LazyCase> = Vec::new();
    for &lat in &sizes {
        v.push(("unet_sd21", Box::new(move || unet(dev, lat, false))));
        v.push(("vae_sd21_encode", Box::new(move || vae(dev, lat, true, if quick { 32 } else { 384 }))));
        v.push(("vae_sd21_decode", Box::new(move || vae(dev, lat, false, if quick { 32 } else { 352 }))));
    }
    let small = sizes[0];
    v.push(("unet_sd21_f16", Box::new(move || unet(dev, small, true))));
    // TAESD's last decoder stage is 64 x H x W: at 768 x 1024 that is 192 MiB, over one binding.
    v.push(("taesd_encode", Box::new(move || taesd(dev, small, true))));
    v.push(("taesd_decode", Box::new(move || taesd(dev, small, false))));
    v
}
