//! Parity of the diffusion modules with diffusers (fixtures from tests/fixtures/generate_diffusion.py:
//! tiny random configurations, outputs computed by diffusers in float64), the U-Net backward
//! (every parameter gradient against PyTorch autograd, plus central differences), and bad input.
mod common;
use common::device;
use geostereo::cli::module;
use geostereo::io::safetensors::{self as st, HostTensor};
use geostereo::models::diffusion::{self, Ddim};
use geostereo::{Error, Tensor};
use std::collections::BTreeMap;
use std::path::PathBuf;

fn case(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/diffusion").join(name)
}

fn io(name: &str) -> BTreeMap<String, HostTensor> {
    st::read(case(name).join("io.safetensors")).unwrap().0
}

/// max |got - want| relative to max |want| (the output's scale), as the 1e-3 is meant.
fn rel_err(got: &HostTensor, want: &HostTensor) -> f32 {
    rel_err_floor(got, want, 1e-12)
}

/// `rel_err` with the scale at least `floor` (gradients that are zero in exact arithmetic, such as
/// an attention key bias's, are rounding noise on both sides).
fn rel_err_floor(got: &HostTensor, want: &HostTensor, floor: f32) -> f32 {
    assert_eq!(got.shape, want.shape, "shape");
    let scale = want.data.iter().fold(0f32, |m, v| m.max(v.abs())).max(floor);
    got.data.iter().zip(&want.data).fold(0f32, |m, (a, b)| m.max((a - b).abs())) / scale
}

fn subset(all: &BTreeMap<String, HostTensor>, names: &[(&str, &str)]) -> BTreeMap<String, HostTensor> {
    names.iter().map(|(to, from)| (to.to_string(), all[*from].clone())).collect()
}

#[test]
fn unet_matches_diffusers() {
    let dev = device();
    for name in ["unet_sd2_shaped", "unet_sd1_shaped_fp16"] {
        let f = io(name);
        let ins = subset(&f, &[("sample", "sample"), ("timestep", "timestep"), ("encoder_hidden_states", "encoder_hidden_states")]);
        let out = module::run(&dev, "unet", &case(name), &ins, module::Options::default()).unwrap();
        let e = rel_err(&out["sample"], &f["expected.sample"]);
        eprintln!("{name}: relative error {e:.2e}");
        assert!(e <= 1e-3, "{name}: relative error {e}");
    }
}

#[test]
fn vae_and_tiny_vae_match_diffusers() {
    let dev = device();
    for (name, prefix) in [("vae", "vae"), ("tiny_vae", "tiny-vae")] {
        let f = io(name);
        for dir in ["encode", "decode"] {
            let ins = subset(&f, &[("sample", &format!("{dir}.sample"))]);
            let out = module::run(&dev, &format!("{prefix}-{dir}"), &case(name), &ins, module::Options::default()).unwrap();
            let e = rel_err(&out["sample"], &f[&format!("{dir}.expected")]);
            eprintln!("{name} {dir}: relative error {e:.2e}");
            assert!(e <= 1e-3, "{name} {dir}: relative error {e}");
        }
    }
}

#[test]
fn tiled_vae_matches_diffusers_tiling() {
    let dev = device();
    let (f, meta) = st::read(case("vae").join("io_tiled.safetensors")).unwrap();
    let tile: usize = meta["tile_sample_min_size"].parse().unwrap();
    for dir in ["encode", "decode"] {
        let ins = subset(&f, &[("sample", &format!("{dir}.sample"))]);
        let out = module::run(&dev, &format!("vae-{dir}"), &case("vae"), &ins, module::Options { tile: Some(tile), ..Default::default() })
            .unwrap();
        let e = rel_err(&out["sample"], &f[&format!("{dir}.expected")]);
        eprintln!("tiled vae {dir}: relative error {e:.2e}");
        assert!(e <= 1e-3, "tiled vae {dir}: relative error {e}");
    }
}

#[test]
fn ddim_steps_and_timesteps_match_diffusers() {
    let dev = device();
    for name in [
        "ddim_sd2_leading_epsilon",
        "ddim_marigold_trailing_sample",
        "ddim_trailing_v_zero_snr",
        "ddim_linspace_clip_cosine",
        "ddim_linear_last_step",
    ] {
        let f = io(name);
        let ins = subset(
            &f,
            &[
                ("model_output", "model_output"),
                ("timestep", "timestep"),
                ("sample", "sample"),
                ("num_inference_steps", "num_inference_steps"),
            ],
        );
        let cfg = case(name).join("scheduler_config.json");
        let out = module::run(&dev, "ddim", &cfg, &ins, module::Options::default()).unwrap();
        for k in ["prev_sample", "pred_original_sample"] {
            let e = rel_err(&out[k], &f[&format!("expected.{k}")]);
            eprintln!("{name} {k}: relative error {e:.2e}");
            assert!(e <= 1e-3, "{name} {k}: relative error {e}");
        }
        let sched = Ddim::load(&cfg).unwrap();
        let want: Vec<usize> = f["expected.timesteps"].data.iter().map(|&t| t as usize).collect();
        assert_eq!(sched.timesteps(f["num_inference_steps"].data[0] as usize).unwrap(), want, "{name} timesteps");
    }
}

/// The U-Net's gradient of sum(output * grad_output) w.r.t. every parameter against PyTorch's
/// (float64 autograd), and a few elements against central differences of our own forward.
#[test]
fn unet_backward_matches_autograd_and_finite_differences() {
    let dev = device();
    let name = "unet_sd2_shaped";
    let f = io(name);
    let (net, mut params) = diffusion::load_unet(&dev, case(name)).unwrap();
    let up = |k: &str| Tensor::from_slice(&dev, &f[k].data, &f[k].shape).unwrap();
    let (x, ctx, g) = (up("sample"), up("encoder_hidden_states"), up("grad_output"));
    let t = [f["timestep"].data[0]];
    let loss = net.forward(&params, &x, &t, &ctx).unwrap().mul(&g).unwrap().sum().unwrap();
    loss.backward().unwrap();
    let names: Vec<String> = params.iter().map(|(k, _)| k.clone()).collect();
    let grads: Vec<Tensor> = params.iter().map(|(k, p)| p.grad().unwrap_or_else(|| panic!("{k}: no gradient"))).collect();
    let vals = dev.read(&grads.iter().collect::<Vec<_>>()).unwrap();
    let mut worst = (0f32, String::new());
    for (k, v) in names.iter().zip(&vals) {
        let want = &f[&format!("grad.{k}")];
        let e = rel_err(&HostTensor { shape: want.shape.clone(), data: v.clone() }, want);
        if e > worst.0 {
            worst = (e, k.clone());
        }
    }
    eprintln!("{name} backward: worst parameter gradient {} relative error {:.2e}", worst.1, worst.0);
    assert!(worst.0 <= 1e-3, "worst parameter gradient: {} relative error {}", worst.1, worst.0);

    // Central differences on the largest-gradient element of a few parameters.
    let loss_at = |p: &geostereo::nn::Params| -> f64 {
        dev.no_grad(|| net.forward(&p.frozen(), &x, &t, &ctx).unwrap().mul(&g).unwrap().sum().unwrap().item().unwrap()) as f64
    };
    for k in [
        "conv_in.weight",
        "down_blocks.0.attentions.0.transformer_blocks.0.attn2.to_k.weight",
        "mid_block.resnets.1.norm2.weight",
        "time_embedding.linear_1.bias",
    ] {
        let i = names.iter().position(|n| n == k).unwrap_or_else(|| panic!("no parameter {k}"));
        let (j, gj) = vals[i].iter().enumerate().fold((0, 0f32), |b, (j, v)| if v.abs() > b.1.abs() { (j, *v) } else { b });
        let base = params.get(k).unwrap().to_vec().unwrap();
        let shape = params.get(k).unwrap().shape().to_vec();
        let eps = 1e-2f32;
        let mut at = |d: f32| {
            let mut v = base.clone();
            v[j] += d;
            params.set(k, Tensor::from_slice(&dev, &v, &shape).unwrap());
            loss_at(&params)
        };
        let fd = (at(eps) - at(-eps)) / (2.0 * eps as f64);
        params.set(k, Tensor::from_slice(&dev, &base, &shape).unwrap());
        let err = (fd - gj as f64).abs() / (gj.abs() as f64).max(1e-3);
        eprintln!("{k}[{j}]: analytic {gj:.5} central difference {fd:.5}");
        assert!(err < 2e-2, "{k}[{j}]: analytic {gj} vs central difference {fd}");
    }
}

#[test]
fn conv_in_widening_keeps_the_response_to_repeated_inputs() {
    let dev = device();
    let name = "unet_sd2_shaped";
    let f = io(name);
    let dir = case(name);
    let mut cfg = diffusion::UNetConfig::from_json(
        "config.json",
        &serde_json::from_str(&std::fs::read_to_string(dir.join("config.json")).unwrap()).unwrap(),
    )
    .unwrap();
    let (mut host, _) = st::read(dir.join("diffusion_pytorch_model.safetensors")).unwrap();
    diffusion::widen_conv_in(&mut host, &mut cfg, 4).unwrap();
    assert_eq!(host["conv_in.weight"].shape, [16, 16, 3, 3]);
    let net = diffusion::UNet::new(cfg);
    let p = geostereo::nn::Params::from_host(&dev, "widened", host, &net.specs).unwrap().frozen();
    let s = &f["sample"];
    let x = Tensor::from_slice(&dev, &s.data, &s.shape).unwrap();
    let x4 = Tensor::cat(&[x.clone(), x.clone(), x.clone(), x], 1).unwrap();
    let ctx = Tensor::from_slice(&dev, &f["encoder_hidden_states"].data, &f["encoder_hidden_states"].shape).unwrap();
    let y = dev.no_grad(|| net.forward(&p, &x4, &[f["timestep"].data[0]], &ctx)).unwrap();
    let got = HostTensor { shape: y.shape().to_vec(), data: y.to_vec().unwrap() };
    let e = rel_err(&got, &f["expected.sample"]);
    assert!(e <= 1e-3, "widened conv_in on 4 copies of the input: relative error {e}");
}

#[test]
fn bad_module_inputs_are_errors_that_name_the_problem() {
    let dev = device();
    let f = io("unet_sd2_shaped");
    let good = subset(&f, &[("sample", "sample"), ("timestep", "timestep"), ("encoder_hidden_states", "encoder_hidden_states")]);
    let run = |ins: &BTreeMap<String, HostTensor>, dir: PathBuf| {
        module::run(&dev, "unet", &dir, ins, module::Options::default()).map(|_| ()).unwrap_err().to_string()
    };
    let mut missing = good.clone();
    missing.remove("timestep");
    assert!(run(&missing, case("unet_sd2_shaped")).contains("'timestep'"));
    let mut extra = good.clone();
    extra.insert("noise".into(), f["sample"].clone());
    assert!(run(&extra, case("unet_sd2_shaped")).contains("'noise'"));
    let mut wrong = good.clone();
    wrong.insert("sample".into(), HostTensor { shape: vec![1, 3, 8, 12], data: vec![0.0; 288] });
    assert!(run(&wrong, case("unet_sd2_shaped")).contains("channels"));
    let mut nan = good.clone();
    nan.get_mut("sample").unwrap().data[5] = f32::NAN;
    assert!(run(&nan, case("unet_sd2_shaped")).contains("non-finite"));
    assert!(run(&good, case("no_such_model")).contains("config.json"));
    // A VAE folder is not a U-Net: its config says so.
    assert!(run(&good, case("vae")).contains("not of a UNet2DConditionModel"));
    // The U-Net config with another U-Net's weights: every missing, unexpected and mis-shaped tensor by name.
    let dir = std::env::temp_dir().join(format!("geostereo-unet-mix-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::copy(case("unet_sd2_shaped").join("config.json"), dir.join("config.json")).unwrap();
    std::fs::copy(
        case("unet_sd1_shaped_fp16").join("diffusion_pytorch_model.fp16.safetensors"),
        dir.join("diffusion_pytorch_model.fp16.safetensors"),
    )
    .unwrap();
    let e = run(&good, dir.clone());
    assert!(
        e.contains("missing")
            && e.contains("unexpected")
            && e.contains("mis-shaped")
            && e.contains("conv_in.weight is [16, 5, 3, 3], expected [16, 4, 3, 3]"),
        "{e}"
    );
    std::fs::remove_file(dir.join("diffusion_pytorch_model.fp16.safetensors")).unwrap();
    assert!(run(&good, dir.clone()).contains("no diffusion_pytorch_model.safetensors"));
    std::fs::remove_dir_all(&dir).unwrap();
    match module::run(
        &dev,
        "ddim",
        &case("ddim_linear_last_step").join("scheduler_config.json"),
        &subset(&io("ddim_linear_last_step"), &[("model_output", "model_output"), ("timestep", "timestep"), ("sample", "sample")]),
        module::Options::default(),
    ) {
        Err(Error::Argument { msg, .. }) => assert!(msg.contains("num_inference_steps"), "{msg}"),
        other => panic!("ddim without num_inference_steps: {:?}", other.map(|_| ())),
    }
}

/// The SD 2.1 U-Net and VAE and TAESD configs (weights-format/diffusion/) build with diffusers'
/// parameter and tensor counts (diffusers 0.43: 865,910,724 / 686; 83,653,863 / 248; 2,445,063 / 134).
#[test]
fn sd21_and_taesd_configs_have_diffusers_parameter_counts() {
    let cfg = |n: &str| -> serde_json::Value {
        let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("weights-format/diffusion").join(n);
        serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
    };
    let unet = diffusion::UNet::new(diffusion::UNetConfig::from_json("sd21-unet.json", &cfg("sd21-unet.json")).unwrap());
    assert_eq!((unet.specs.num_elements(), unet.specs.0.len()), (865_910_724, 686));
    let vae = diffusion::Vae::new(diffusion::VaeConfig::from_json("sd21-vae.json", &cfg("sd21-vae.json")).unwrap());
    assert_eq!((vae.specs.num_elements(), vae.specs.0.len()), (83_653_863, 248));
    let taesd = diffusion::TinyVae::new(diffusion::TinyVaeConfig::from_json("taesd.json", &cfg("taesd.json")).unwrap());
    assert_eq!((taesd.specs.num_elements(), taesd.specs.0.len()), (2_445_063, 134));
}

/// Gradient checkpointing gives the same parameter gradients with less peak memory.
#[test]
fn checkpointed_unet_backward_matches_and_holds_less() {
    let dev = device();
    let (mut net, params) = diffusion::load_unet(&dev, case("unet_sd2_shaped")).unwrap();
    let mut seed = 3u64;
    let mut rnd = |shape: &[usize]| {
        let n: usize = shape.iter().product();
        let v: Vec<f32> = (0..n)
            .map(|_| {
                seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                (seed >> 40) as f32 / (1u64 << 24) as f32 - 0.5
            })
            .collect();
        Tensor::from_slice(&dev, &v, shape).unwrap()
    };
    let (x, ctx) = (rnd(&[1, 4, 48, 64]), rnd(&[1, 3, 24]));
    let mut run = |ckpt: bool| -> (Vec<Vec<f32>>, u64) {
        net.checkpoint = ckpt;
        let p = params.frozen();
        let p = {
            let mut q = geostereo::nn::Params::default();
            for (k, t) in p.iter() {
                q.set(k, t.clone().requires_grad_(true));
            }
            q
        };
        dev.trim_pool();
        dev.reset_peak();
        let loss = net.forward(&p, &x, &[500.0], &ctx).unwrap().pow_scalar(2.0).unwrap().mean().unwrap();
        loss.backward().unwrap();
        let grads: Vec<Tensor> = p.iter().map(|(_, t)| t.grad().unwrap()).collect();
        let v = dev.read(&grads.iter().collect::<Vec<_>>()).unwrap();
        (v, dev.mem_stats().peak_in_use_bytes)
    };
    let (plain, plain_peak) = run(false);
    let (ckpt, ckpt_peak) = run(true);
    for (a, b) in plain.iter().zip(&ckpt) {
        let scale = a.iter().fold(1e-12f32, |m, v| m.max(v.abs()));
        let diff = a.iter().zip(b).fold(0f32, |m, (x, y)| m.max((x - y).abs()));
        assert!(diff <= 1e-5 * scale, "checkpointed gradient differs: {diff} (scale {scale})");
    }
    eprintln!("peak memory: {:.1} MiB plain, {:.1} MiB checkpointed", plain_peak as f64 / 1048576.0, ckpt_peak as f64 / 1048576.0);
    assert!(ckpt_peak < plain_peak * 7 / 10, "checkpointing did not cut the peak: {plain_peak} -> {ckpt_peak} bytes");
}

/// The VAE encoder's backward (the normal branch trains through it): gradients of
/// sum(mean * grad_output) w.r.t. the image and every encoder parameter against PyTorch autograd.
#[test]
fn vae_encoder_backward_matches_autograd() {
    let dev = device();
    let (f, _) = st::read(case("vae").join("io_encode_grad.safetensors")).unwrap();
    let (net, params) = diffusion::load_vae(&dev, case("vae")).unwrap();
    let x = Tensor::from_slice(&dev, &f["sample"].data, &f["sample"].shape).unwrap().requires_grad_(true);
    let g = Tensor::from_slice(&dev, &f["grad_output"].data, &f["grad_output"].shape).unwrap();
    net.encode(&params, &x).unwrap().mul(&g).unwrap().sum().unwrap().backward().unwrap();
    let mut checked = 0;
    let mut worst = (0f32, String::new());
    let floor = 1e-3 * f.iter().filter(|(k, _)| k.starts_with("grad.")).flat_map(|(_, t)| t.data.iter()).fold(0f32, |m, v| m.max(v.abs()));
    for (k, p) in params.iter().chain([(&"sample".to_string(), &x)]) {
        let Some(want) = f.get(&format!("grad.{k}")) else {
            assert!(!k.starts_with("encoder.") && k != "quant_conv.weight", "{k}: PyTorch has no gradient");
            continue;
        };
        let got = HostTensor { shape: want.shape.clone(), data: p.grad().unwrap_or_else(|| panic!("{k}: no gradient")).to_vec().unwrap() };
        let e = rel_err_floor(&got, want, floor);
        if e > worst.0 {
            worst = (e, k.clone());
        }
        checked += 1;
    }
    eprintln!("vae encoder backward: {checked} gradients, worst {} {:.2e}", worst.1, worst.0);
    assert!(checked > 30 && worst.0 <= 1e-3, "worst gradient {} relative error {}", worst.1, worst.0);
}
