//! The stereo branches end to end: parameter declarations and weight loading, forward and
//! backward through the graph executor, and overfitting one synthetic pair.
mod common;
use common::device;
use geostereo::data::synthetic;
use geostereo::eval::metrics;
use geostereo::io::safetensors as st;
use geostereo::models::diffusion::{self, normal};
use geostereo::models::stereo::{StereoBranch, StereoConfig};
use geostereo::models::textureless;
use geostereo::nn::{loss, Params};
use geostereo::optim::{clip_grad_norm, AdamW};
use geostereo::train;
use geostereo::{Device, Error, Tensor};
use std::path::PathBuf;

fn pair_tensors(dev: &Device, p: &synthetic::Pair) -> (Tensor, Tensor, Tensor) {
    let (h, w) = (p.height, p.width);
    (
        Tensor::from_slice(dev, &p.left, &[1, 3, h, w]).unwrap(),
        Tensor::from_slice(dev, &p.right, &[1, 3, h, w]).unwrap(),
        Tensor::from_slice(dev, &p.disparity, &[1, 1, h, w]).unwrap(),
    )
}

/// Trains `branch` on one pair with AdamW; returns the EPE of D_final over the visible pixels
/// after each evaluation.
fn overfit(branch: &str, steps: usize, lr: f32) -> (f32, f32) {
    let dev = device();
    let cfg = StereoConfig::named(branch, "tiny").unwrap();
    let net = StereoBranch::new(&cfg);
    let mut params = Params::init(&dev, net.specs(), 1).unwrap();
    let pair = synthetic::plane_and_box(48, 96, cfg.max_disp() as f32, 3);
    let (l, r, gt) = pair_tensors(&dev, &pair);
    let mut opt = AdamW::new(lr);
    opt.weight_decay = 0.0;
    let epe = |o: &Tensor| metrics::disparity(&o.to_vec().unwrap(), &pair.disparity, Some(&pair.visible)).epe as f32;
    let first = epe(&dev.no_grad(|| net.forward(&params.frozen(), &l, &r)).unwrap().d_final);
    let t0 = std::time::Instant::now();
    for step in 0..steps {
        let total = train::step(&net, &mut params, &mut opt, [&l, &r, &gt], 1.0, 0.9, 1.0).unwrap();
        let v = train::realize(&dev, &[&params], &total).unwrap();
        if step % 25 == 0 || step + 1 == steps {
            eprintln!("{branch} step {step}: loss {:.4} ({:.2} s)", v, t0.elapsed().as_secs_f32());
        }
    }
    let last = epe(&dev.no_grad(|| net.forward(&params.frozen(), &l, &r)).unwrap().d_final);
    (first, last)
}

fn steps(default: usize) -> usize {
    std::env::var("GEOSTEREO_OVERFIT_STEPS").ok().and_then(|s| s.parse().ok()).unwrap_or(default)
}

#[test]
fn tiny_light_overfits_one_synthetic_pair() {
    let (first, last) = overfit("light", steps(100), 3e-3);
    eprintln!("light EPE {first:.3} -> {last:.3} px");
    assert!(last < 0.5, "light EPE {first} -> {last} px, want < 0.5");
}

#[test]
fn tiny_foundation_overfits_one_synthetic_pair() {
    let (first, last) = overfit("foundation", steps(120), 3e-3);
    eprintln!("foundation EPE {first:.3} -> {last:.3} px");
    assert!(last < 0.5, "foundation EPE {first} -> {last} px, want < 0.5");
}

fn repo(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(rel)
}

#[test]
fn adamw_and_clip_grad_norm_match_pytorch() {
    let dev = device();
    let (f, meta) = st::read(repo("tests/fixtures/optim/adamw.safetensors")).unwrap();
    assert_eq!(meta["weight_decay"], "0.1");
    let t = |n: &str| f[n].clone();
    let mut params = Params::default();
    params.set("p", Tensor::from_slice(&dev, &t("p").data, &t("p").shape).unwrap().requires_grad_(true));
    params.set("q", Tensor::from_slice(&dev, &t("q").data, &t("q").shape).unwrap().requires_grad_(true));
    let mut opt = AdamW::new(1e-2);
    opt.betas = (0.9, 0.99);
    opt.weight_decay = 0.1;
    for step in 0..3 {
        let (np, nq) = (21, 5);
        let gp = Tensor::from_slice(&dev, &t("grads_p").data[step * np..(step + 1) * np], &[7, 3]).unwrap();
        let gq = Tensor::from_slice(&dev, &t("grads_q").data[step * nq..(step + 1) * nq], &[5]).unwrap();
        // sum(p * g) has gradient g.
        let loss = params
            .get("p")
            .unwrap()
            .mul(&gp)
            .unwrap()
            .sum()
            .unwrap()
            .add(&params.get("q").unwrap().mul(&gq).unwrap().sum().unwrap())
            .unwrap();
        loss.backward().unwrap();
        let (norm, scale) = clip_grad_norm(&params, 1.0).unwrap().unwrap();
        opt.step(&mut params, Some(&scale)).unwrap();
        let v = dev.read(&[params.get("p").unwrap(), params.get("q").unwrap(), &norm]).unwrap();
        let close = |got: &[f32], want: &[f32], what: &str| {
            for (i, (g, w)) in got.iter().zip(want).enumerate() {
                assert!((g - w).abs() <= 1e-5 + 1e-5 * w.abs(), "step {step} {what}[{i}]: {g} vs PyTorch {w}");
            }
        };
        close(&v[0], &t("after_p").data[step * np..(step + 1) * np], "p");
        close(&v[1], &t("after_q").data[step * nq..(step + 1) * nq], "q");
        close(&v[2], &t("total_norm").data[step..step + 1], "total_norm");
    }
}

/// clip_grad_norm over gradients longer than its kernel's 64 lanes (and not a multiple of them)
/// and shorter, against the f64 norm of the same values.
#[test]
fn clip_grad_norm_sums_long_gradients() {
    // Six gradients: a full dispatch of four (one longer than the 64 lanes, ragged ones) and one
    // with two unused slots.
    let dev = device();
    let vals = |n: usize, k: usize| (0..n).map(|i| ((i * 37 + k) % 101) as f32 / 25.0 - 2.0).collect::<Vec<f32>>();
    let lens = [1000, 3, 64, 65, 1, 130];
    let mut params = Params::default();
    let mut loss: Option<Tensor> = None;
    let mut want = 0.0f64;
    for (k, &n) in lens.iter().enumerate() {
        let g = vals(n, k + 1);
        want += g.iter().map(|&x| x as f64 * x as f64).sum::<f64>();
        let name = format!("p{k}");
        params.set(&name, Tensor::zeros(&dev, &[n]).unwrap().requires_grad_(true));
        // sum(p * g) has gradient g.
        let l = params.get(&name).unwrap().mul(&Tensor::from_slice(&dev, &g, &[n]).unwrap()).unwrap().sum().unwrap();
        loss = Some(match loss {
            Some(a) => a.add(&l).unwrap(),
            None => l,
        });
    }
    loss.unwrap().backward().unwrap();
    let (norm, scale) = clip_grad_norm(&params, 1.0).unwrap().unwrap();
    let v = dev.read(&[&norm, &scale]).unwrap();
    let want = want.sqrt();
    assert!((v[0][0] as f64 - want).abs() <= 1e-5 * want, "norm {} vs {want}", v[0][0]);
    assert!((v[1][0] as f64 - 1.0 / (want + 1e-6)).abs() <= 1e-5 / want, "scale {} vs {}", v[1][0], 1.0 / want);
}

#[test]
fn the_weights_format_lists_and_configs_match_the_code() {
    for branch in ["light", "foundation"] {
        for size in ["tiny", "small"] {
            let cfg = StereoConfig::named(branch, size).unwrap();
            let base = format!("weights-format/stereo/{branch}-{size}");
            let listed = std::fs::read_to_string(repo(&format!("{base}.tsv"))).unwrap();
            assert_eq!(
                listed,
                StereoBranch::new(&cfg).listing(),
                "{base}.tsv is stale: rerun `geostereo weights --branch {branch} --size {size}`"
            );
            let path = format!("{base}.json");
            let parsed = StereoConfig::from_json(&path, &std::fs::read_to_string(repo(&path)).unwrap()).unwrap();
            assert_eq!(parsed, cfg, "{path}");
            assert_eq!(StereoConfig::from_json("x", &cfg.to_json()).unwrap(), cfg);
        }
    }
}

#[test]
fn bad_configs_are_errors_that_say_what_is_wrong() {
    let good = StereoConfig::named("light", "tiny").unwrap().to_json();
    let cases = [
        (good.replace("\"version\": 1", "\"version\": 7"), "version"),
        (good.replace("geostereo-stereo", "something-else"), "format"),
        (good.replace("\"expand\"", "\"expnad\""), "expnad"),
        (good.replace("\"max_disp\": 32", "\"max_disp\": 30"), "max_disp"),
        (good.replace("\"light\"", "\"heavy\""), "heavy"),
        ("{not json".to_string(), "JSON"),
    ];
    for (text, word) in cases {
        match StereoConfig::from_json("cfg.json", &text) {
            Err(Error::Format { path, msg }) => {
                assert_eq!(path, "cfg.json");
                assert!(msg.contains(word), "error for a bad {word} does not name it: {msg}");
            }
            other => panic!("config with a bad {word} gave {:?}", other.map(|_| ())),
        }
    }
}

#[test]
fn loading_weights_reports_every_missing_unexpected_and_misshaped_tensor() {
    let dev = device();
    let net = StereoBranch::new(&StereoConfig::named("light", "tiny").unwrap());
    let params = Params::init(&dev, net.specs(), 5).unwrap();
    let dir = std::env::temp_dir().join(format!("geostereo-weights-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("light.safetensors");
    net.save(&params, &path).unwrap();
    let (mut host, meta) = st::read(&path).unwrap();
    assert!(StereoConfig::from_json("metadata", &meta["geostereo.config"]).is_ok());

    // Round trip: the loaded weights give the same disparity.
    let loaded = net.load(&dev, &path).unwrap();
    let pair = synthetic::plane_and_box(32, 64, 32.0, 1);
    let (l, r, _) = pair_tensors(&dev, &pair);
    let a = dev.no_grad(|| net.forward(&params.frozen(), &l, &r)).unwrap().d_final.to_vec().unwrap();
    let b = dev.no_grad(|| net.forward(&loaded.frozen(), &l, &r)).unwrap().d_final.to_vec().unwrap();
    assert_eq!(a, b);

    host.remove("spx.conv.weight");
    host.remove("fpn.smooth.norm.bias");
    host.get_mut("aggregation.head.bias").unwrap().shape = vec![4, 2];
    host.insert("extra.weight".into(), st::HostTensor { shape: vec![1], data: vec![0.0] });
    let broken = dir.join("broken.safetensors");
    st::write(&broken, &host, None).unwrap();
    let msg = match net.load(&dev, &broken) {
        Err(Error::Format { path, msg }) => {
            assert!(path.ends_with("broken.safetensors"));
            msg
        }
        other => panic!("expected a format error, got {:?}", other.map(|_| ())),
    };
    for word in [
        "2 missing",
        "spx.conv.weight [144, 16, 3, 3]",
        "fpn.smooth.norm.bias",
        "1 unexpected: extra.weight",
        "aggregation.head.bias is [4, 2], expected [8]",
    ] {
        assert!(msg.contains(word), "the load error does not say '{word}': {msg}");
    }
    let truncated = dir.join("truncated.safetensors");
    let bytes = std::fs::read(&path).unwrap();
    std::fs::write(&truncated, &bytes[..bytes.len() / 2]).unwrap();
    assert!(matches!(net.load(&dev, &truncated), Err(Error::Format { .. })));
    assert!(matches!(net.load(&dev, dir.join("absent.safetensors")), Err(Error::Io { .. })));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_stereo_inputs_are_errors_naming_the_problem() {
    let dev = device();
    let net = StereoBranch::new(&StereoConfig::named("foundation", "tiny").unwrap());
    let params = Params::init(&dev, net.specs(), 5).unwrap();
    let img = |c: usize, h: usize, w: usize| Tensor::zeros(&dev, &[1, c, h, w]).unwrap();
    for (l, r, word) in [
        (img(3, 32, 64), img(3, 32, 48), "same shape"),
        (img(3, 40, 64), img(3, 40, 64), "multiples of 16"),
        (img(1, 32, 64), img(1, 32, 64), "3 channels"),
    ] {
        match net.forward(&params, &l, &r) {
            Err(Error::Shape { op, msg }) => assert!(op == "stereo" && msg.contains(word), "{op}: {msg}"),
            other => panic!("expected a shape error ({word}), got {:?}", other.map(|_| ())),
        }
    }
}

#[test]
fn every_parameter_of_both_branches_gets_a_gradient() {
    let dev = device();
    let pair = synthetic::plane_and_box(32, 64, 32.0, 2);
    let (l, r, gt) = pair_tensors(&dev, &pair);
    for branch in ["light", "foundation"] {
        let net = StereoBranch::new(&StereoConfig::named(branch, "tiny").unwrap());
        let params = Params::init(&dev, net.specs(), 9).unwrap();
        let out = net.forward(&params, &l, &r).unwrap();
        assert_eq!(out.d_init_low.shape(), [1, 1, 8, 16]);
        assert_eq!(out.d_init.shape(), [1, 1, 32, 64]);
        assert_eq!(out.d_final.shape(), [1, 1, 32, 64]);
        let mut total = loss::l1_loss(&out.d_init, &gt).unwrap();
        for it in &out.iterates {
            total = total.add(&loss::l1_loss(it, &gt).unwrap()).unwrap();
        }
        total.backward().unwrap();
        let names: Vec<&String> = params.iter().map(|(k, _)| k).collect();
        let grads: Vec<Tensor> = params.iter().map(|(k, t)| t.grad().unwrap_or_else(|| panic!("{branch}: {k} got no gradient"))).collect();
        let vals = dev.read(&grads.iter().collect::<Vec<_>>()).unwrap();
        for (name, g) in names.iter().zip(&vals) {
            assert!(g.iter().all(|v| v.is_finite()), "{branch}: {name} has a non-finite gradient");
            assert!(g.iter().any(|v| *v != 0.0), "{branch}: {name} has an all-zero gradient");
        }
    }
}

/// A small normal branch: the tiny autoencoder of `vae_dir` (frozen) and a random 2-level U-Net.
fn tiny_normal_branch(dev: &Device, vae_dir: PathBuf) -> (normal::NormalBranch, normal::NormalParams) {
    let (tiny, vae_p) = diffusion::load_tiny_vae(dev, vae_dir).unwrap();
    let unet_cfg = serde_json::json!({"_class_name": "UNet2DConditionModel", "in_channels": 16, "out_channels": 4,
        "block_out_channels": [16, 32], "down_block_types": ["CrossAttnDownBlock2D", "DownBlock2D"],
        "up_block_types": ["UpBlock2D", "CrossAttnUpBlock2D"], "layers_per_block": 1, "cross_attention_dim": 8,
        "attention_head_dim": [2, 4], "use_linear_projection": true, "norm_num_groups": 4});
    let unet = diffusion::UNet::new(diffusion::UNetConfig::from_json("unet", &unet_cfg).unwrap());
    let sched = diffusion::Ddim::from_json(
        "scheduler",
        &serde_json::json!({"beta_schedule": "scaled_linear", "beta_start": 0.00085,
        "beta_end": 0.012, "prediction_type": "sample", "timestep_spacing": "trailing", "rescale_betas_zero_snr": true}),
    )
    .unwrap();
    let unet_p = Params::init(dev, &unet.specs, 4).unwrap();
    let branch = normal::NormalBranch::new(unet, normal::Autoencoder::Tiny(Box::new(tiny)), sched).unwrap();
    let np = normal::NormalParams { unet: unet_p, vae: vae_p.frozen() };
    (branch, np)
}

/// The paper's coupling: the normal branch's latent x0 loss, conditioned on N_init = D2N(D_init) and
/// I_{r->l} = warp(I_r, D_init), sends gradients into the stereo branch's parameters.
#[test]
fn the_normal_loss_reaches_the_stereo_branch_through_d2n_and_the_warp() {
    let dev = device();
    let (branch, np) = tiny_normal_branch(&dev, repo("tests/fixtures/diffusion/tiny_vae"));

    let net = StereoBranch::new(&StereoConfig::named("light", "tiny").unwrap());
    let sp = Params::init(&dev, net.specs(), 2).unwrap();
    let pair = synthetic::plane_and_box(32, 64, 32.0, 4);
    let (l, r, _) = pair_tensors(&dev, &pair);
    let d = net.forward(&sp, &l, &r).unwrap().d_init;
    let n_init = d.d2n(32.0, 1e-3, 3).unwrap();
    let (warped, _) = r.warp_right_to_left(&d).unwrap();
    let cond = branch.condition(&np, &l, &n_init, &warped).unwrap();
    assert_eq!(cond.shape(), [1, 12, 4, 8]);
    let target = normal::l2_normalize(&Tensor::full(&dev, &[1, 3, 32, 64], 0.5).unwrap().add(&n_init.detach()).unwrap(), 1e-6).unwrap();
    let x0 = branch.vae.encode(&np.vae, &target).unwrap().detach();
    let noise = Tensor::full(&dev, x0.shape(), 0.1).unwrap();
    let ctx = Tensor::zeros(&dev, &[1, 2, 8]).unwrap();
    let loss = branch.x0_loss(&np, &x0, &noise, 999, &cond, &ctx).unwrap();
    loss.backward().unwrap();
    assert_reaches_every_parameter(&dev, &sp, "the x0 loss");
    // And sampling gives unit normals.
    let n = dev
        .no_grad(|| {
            let p = normal::NormalParams { unet: np.unet.frozen(), vae: np.vae.clone() };
            branch.decode_normals(&p, &branch.sample(&p, &Tensor::zeros(&dev, x0.shape()).unwrap(), &cond.detach(), &ctx, 1)?)
        })
        .unwrap();
    let v = n.to_vec().unwrap();
    let hw = 32 * 64;
    for i in (0..hw).step_by(97) {
        let len = (v[i].powi(2) + v[hw + i].powi(2) + v[2 * hw + i].powi(2)).sqrt();
        assert!((len - 1.0).abs() < 1e-4, "normal {i} has length {len}");
    }
    // The one-step objective (the angular loss after the decoder, plus the latent term) reaches
    // every stereo parameter the same way.
    let sp2 = Params::init(&dev, net.specs(), 3).unwrap();
    let d = net.forward(&sp2, &l, &r).unwrap().d_init;
    let (warped, _) = r.warp_right_to_left(&d).unwrap();
    let cond = branch.condition(&np, &l, &d.d2n(32.0, 1e-3, 3).unwrap(), &warped).unwrap();
    let loss = branch.one_step_loss(&np, [&target, &x0, &d.d2n(32.0, 1e-3, 3).unwrap()], &cond, &ctx, [1.0, 0.1]).unwrap();
    loss.backward().unwrap();
    assert_reaches_every_parameter(&dev, &sp2, "the one-step loss");
}

/// The residual parameterization: x0 = E(N_init) + U-Net output. With a zero output layer the
/// one-step branch is exactly the autoencoder's reconstruction of N_init (what a residual normal
/// stage starts from), where the plain branch gives the decoded zero latent.
#[test]
fn a_residual_branch_with_a_zero_output_layer_reconstructs_n_init() {
    let dev = device();
    // The bundled model's autoencoder: trained, so its reconstruction of N_init is not a constant.
    let (mut branch, mut np) = tiny_normal_branch(&dev, repo("assets/model/normal/vae"));
    let pair = synthetic::plane_and_box(32, 64, 32.0, 6);
    let (l, r, gt) = pair_tensors(&dev, &pair);
    let n_init = gt.d2n(32.0, 1e-3, 3).unwrap();
    let (warped, _) = r.warp_right_to_left(&gt).unwrap();
    let run = |branch: &normal::NormalBranch, np: &normal::NormalParams| {
        dev.no_grad(|| {
            let cond = branch.condition(np, &l, &n_init, &warped)?;
            let ctx = branch.context(&dev, 1)?;
            branch.decode_normals(np, &branch.one_step_latent(np, &cond, &ctx)?)?.to_vec()
        })
        .unwrap()
    };
    let reconstruction = dev.no_grad(|| branch.decode_normals(&np, &branch.vae.encode(&np.vae, &n_init)?)?.to_vec()).unwrap();
    let max_diff = |a: &[f32], b: &[f32]| a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0f32, f32::max);
    branch.residual = true;
    let random = run(&branch, &np);
    assert!(max_diff(&random, &reconstruction) > 5e-3, "the U-Net's output should move the residual branch");
    for k in ["conv_out.weight", "conv_out.bias"] {
        let z = Tensor::zeros(&dev, np.unet.get(k).unwrap().shape()).unwrap();
        np.unet.set(k, z);
    }
    let zero = run(&branch, &np);
    assert!(max_diff(&zero, &reconstruction) < 1e-5, "zero output layer: {}", max_diff(&zero, &reconstruction));
    // The plain branch with the same zero output decodes the zero latent.
    branch.residual = false;
    let plain = run(&branch, &np);
    assert!(max_diff(&plain, &reconstruction) > 0.1, "the plain branch should not reconstruct N_init");
    let zero_latent = dev.no_grad(|| branch.decode_normals(&np, &Tensor::zeros(&dev, &[1, 4, 8, 16])?)?.to_vec()).unwrap();
    assert!(max_diff(&plain, &zero_latent) < 1e-5, "plain: {}", max_diff(&plain, &zero_latent));
}

/// The pixel residual: with a zero output layer a `pixel_residual` branch gives its plane-fit
/// N_init itself (not the autoencoder's reconstruction of it), a trained output moves it, and its
/// one-step loss reaches the stereo branch through the plane fits and the warp.
#[test]
fn a_pixel_residual_branch_with_a_zero_output_layer_is_its_plane_fit_n_init() {
    let dev = device();
    let (mut branch, mut np) = tiny_normal_branch(&dev, repo("assets/model/normal/vae"));
    (branch.residual, branch.pixel_residual, branch.n_init) = (true, true, normal::NInit::PlaneFit);
    let net = StereoBranch::new(&StereoConfig::named("light", "tiny").unwrap());
    let sp = Params::init(&dev, net.specs(), 5).unwrap();
    let pair = synthetic::plane_and_box(32, 64, 32.0, 7);
    let (l, r, gt) = pair_tensors(&dev, &pair);
    let cam = pair.intrinsics.camera();
    let plane = gt.plane_normals(cam, 5, 0.2).unwrap();
    let run = |np: &normal::NormalParams| {
        dev.no_grad(|| branch.predict(np, [&l, &r, &gt], Some(&plane), 32.0, normal::Sampling::OneStep)?.0.to_vec()).unwrap()
    };
    let max_diff = |a: &[f32], b: &[f32]| a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0f32, f32::max);
    let want = plane.to_vec().unwrap();
    assert!(max_diff(&run(&np), &want) > 5e-3, "a random output layer should move the branch");
    for k in ["conv_out.weight", "conv_out.bias"] {
        np.unet.set(k, Tensor::zeros(&dev, np.unet.get(k).unwrap().shape()).unwrap());
    }
    assert!(max_diff(&run(&np), &want) < 1e-5, "zero output layer: {}", max_diff(&run(&np), &want));
    // Without the plane-fit normals a plane-fit branch is an error, not D2N in disguise.
    let e = branch.geometry(&r, &gt, 32.0, None).unwrap_err().to_string();
    assert!(e.contains("plane-fit"), "{e}");
    // The joint stage's path: the loss on the branch's normals reaches every stereo parameter.
    let np = normal::NormalParams { unet: Params::init(&dev, &branch.unet.specs, 6).unwrap(), vae: np.vae };
    let d = net.forward(&sp, &l, &r).unwrap().d_init;
    let n_init = d.clamp(Some(0.0), None).unwrap().plane_normals(cam, 5, 0.2).unwrap();
    let (_, warped) = branch.geometry(&r, &d, 32.0, Some(&n_init)).unwrap();
    let cond = branch.condition(&np, &l, &n_init, &warped).unwrap();
    let ctx = branch.context(&dev, 1).unwrap();
    let x0 = branch.vae.encode(&np.vae, &plane).unwrap().detach();
    branch.one_step_loss(&np, [&plane, &x0, &n_init], &cond, &ctx, [1.0, 0.1]).unwrap().backward().unwrap();
    assert_reaches_every_parameter(&dev, &sp, "the pixel-residual one-step loss");
}

/// After a backward: every parameter has a gradient and at least 90 % of them are non-zero.
fn assert_reaches_every_parameter(dev: &Device, p: &Params, what: &str) {
    let grads: Vec<Tensor> = p.iter().filter_map(|(_, t)| t.grad()).collect();
    assert_eq!(grads.len(), p.len(), "{what} does not reach every stereo parameter");
    let vals = dev.read(&grads.iter().collect::<Vec<_>>()).unwrap();
    let nonzero = vals.iter().filter(|g| g.iter().any(|v| *v != 0.0 && v.is_finite())).count();
    assert!(nonzero * 10 >= vals.len() * 9, "{what}: only {nonzero} of {} stereo gradients are non-zero", vals.len());
}

/// F.cosine_similarity over dim 1 and the angular loss 1 - mean cos: forward against an f64
/// reference and the gradient against central differences of it, on odd shapes with size-1 dims.
#[test]
fn angular_loss_matches_an_f64_reference_and_its_differences() {
    let dev = device();
    let reference = |x: &[f64], y: &[f64], [n, c, hw]: [usize; 3]| -> f64 {
        let mut total = 0.0;
        for b in 0..n {
            for i in 0..hw {
                let at = |v: &[f64], k: usize| v[(b * c + k) * hw + i];
                let dot: f64 = (0..c).map(|k| at(x, k) * at(y, k)).sum();
                let nx = (0..c).map(|k| at(x, k).powi(2)).sum::<f64>().sqrt().max(1e-8);
                let ny = (0..c).map(|k| at(y, k).powi(2)).sum::<f64>().sqrt().max(1e-8);
                total += 1.0 - dot / (nx * ny);
            }
        }
        total / (n * hw) as f64
    };
    for shape in [[2usize, 3, 5, 7], [1, 3, 1, 4], [3, 1, 2, 1]] {
        let [n, c, h, w] = shape;
        let len = n * c * h * w;
        let val = |seed: u64| -> Vec<f64> {
            // A fixed pseudo-random sequence (splitmix-like), centred on 0.
            let mut z = seed.wrapping_mul(0x9e3779b97f4a7c15);
            (0..len)
                .map(|_| {
                    z = z.wrapping_add(0x9e3779b97f4a7c15);
                    let v = (z ^ (z >> 31)).wrapping_mul(0xbf58476d1ce4e5b9);
                    (v >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
                })
                .collect()
        };
        let (x, y) = (val(1), val(2));
        let f32s = |v: &[f64]| v.iter().map(|a| *a as f32).collect::<Vec<_>>();
        let xt = Tensor::from_slice(&dev, &f32s(&x), &shape).unwrap().requires_grad_(true);
        let yt = Tensor::from_slice(&dev, &f32s(&y), &shape).unwrap();
        let cos = loss::cosine_similarity(&xt, &yt, 1e-8).unwrap();
        assert_eq!(cos.shape(), [n, h, w]);
        let l = loss::angular_loss(&xt, &yt).unwrap();
        let want = reference(&x, &y, [n, c, h * w]);
        let got = l.item().unwrap() as f64;
        assert!((got - want).abs() < 1e-5, "{shape:?}: loss {got}, reference {want}");
        l.backward().unwrap();
        let g = xt.grad().unwrap().to_vec().unwrap();
        for i in (0..len).step_by(3) {
            let (mut a, mut b) = (x.clone(), x.clone());
            a[i] += 1e-5;
            b[i] -= 1e-5;
            let fd = (reference(&a, &y, [n, c, h * w]) - reference(&b, &y, [n, c, h * w])) / 2e-5;
            assert!((g[i] as f64 - fd).abs() < 1e-4 + 1e-3 * fd.abs(), "{shape:?}: d/dx[{i}] {} vs {fd}", g[i]);
        }
    }
    let bad = loss::angular_loss(&Tensor::zeros(&dev, &[1, 3, 2, 2]).unwrap(), &Tensor::zeros(&dev, &[1, 3, 2, 3]).unwrap());
    assert!(matches!(bad, Err(Error::Shape { .. })));
}

/// Why training from scratch sat at the mean disparity, pinned at a small size: an untrained
/// aggregation's soft-argmin predicts about the mean whatever the features, and the loss's
/// gradient towards matching is weak there; the cost skip (the correlation and the ZNCC group
/// added to the logits) makes the branch follow the matching cost from the first step. The same
/// short run from scratch on fresh ray-traced scenes: with the skip the held-out EPE falls well
/// below the best constant's, without it it does not get there.
#[test]
fn the_cost_skip_lets_a_branch_train_from_scratch() {
    use geostereo::data::scene::{scene, SceneConfig};
    use geostereo::models::stereo::LightConfig;
    let dev = device();
    let steps = steps(100);
    let (h, w) = (48, 96);
    let held_out: Vec<_> = (0..3).map(|k| scene(h, w, 32.0, 1000 + k, &SceneConfig::easy())).collect();
    let run = |cfg: LightConfig| -> (f64, f64) {
        let net = StereoBranch::new(&StereoConfig::Light(cfg));
        let mut params = Params::init(&dev, net.specs(), 11).unwrap();
        let mut opt = AdamW::new(2e-3);
        for step in 0..steps {
            let (l, r, gt) = pair_tensors(&dev, &scene(h, w, 32.0, step as u64, &SceneConfig::easy()));
            let total = train::step(&net, &mut params, &mut opt, [&l, &r, &gt], 1.0, 0.9, 1.0).unwrap();
            train::realize(&dev, &[&params], &total).unwrap();
        }
        let (mut epe, mut constant) = (0.0, 0.0);
        for p in &held_out {
            let (l, r, _) = pair_tensors(&dev, p);
            let d = dev.no_grad(|| net.forward(&params.frozen(), &l, &r)).unwrap().d_final.to_vec().unwrap();
            epe += metrics::disparity(&d, &p.disparity, Some(&p.visible)).epe / 3.0;
            let mut v: Vec<f32> = p.disparity.iter().zip(&p.visible).filter(|(_, m)| **m > 0.5).map(|(d, _)| *d).collect();
            v.sort_by(|a, b| a.total_cmp(b));
            constant += metrics::disparity(&vec![v[v.len() / 2]; d.len()], &p.disparity, Some(&p.visible)).epe / 3.0;
        }
        (epe, constant)
    };
    let base = LightConfig::tiny();
    let (plain, constant) = run(base.clone());
    let (skip, _) = run(LightConfig { cost_skip: true, zncc_window: 8, instance_features: true, ..base });
    eprintln!(
        "after {steps} steps from scratch: held-out EPE plain {plain:.2}, with the cost skip {skip:.2}, best constant {constant:.2} px"
    );
    // 100 steps from scratch at a constant lr are chaotic: kernels that only reorder float sums
    // (depthwise and reduction variants, toggled one by one) moved `skip` over 2.10-2.46 px and
    // `plain` over 4.07-4.31 against the constant's 3.10, so the bounds sit outside that spread.
    assert!(skip < 0.85 * constant, "with the cost skip {skip} px, want < 0.85 x the best constant's {constant}");
    assert!(skip < 0.7 * plain, "with the cost skip {skip} px, want < 0.7 x the plain branch's {plain}");
}

#[test]
fn the_stereo_downscale_covers_the_asked_disparity_range() {
    use geostereo::pipeline::stereo_downscale;
    for (branch, want, k) in [(64, 64, 1), (64, 1, 1), (64, 65, 2), (64, 192, 4), (64, 256, 4), (64, 257, 8), (192, 192, 1)] {
        assert_eq!(stereo_downscale(branch, want).unwrap(), k, "branch {branch}, --max-disp {want}");
    }
    let e = stereo_downscale(64, 600).unwrap_err().to_string();
    assert!(e.contains("--max-disp 600") && e.contains("64"), "{e}");
}

#[test]
fn the_light_branch_takes_d_init_over_the_argmin_window_its_config_names() {
    let dev = device();
    let pair = synthetic::plane_and_box(32, 64, 32.0, 3);
    let (l, r, _) = pair_tensors(&dev, &pair);
    let StereoConfig::Light(base) = StereoConfig::named("light", "tiny").unwrap() else { unreachable!() };
    // A config without the field (every one written before it) reads as the full soft-argmin, and
    // a radius of 0 is not written, so older binaries keep reading such configs.
    let json = serde_json::to_string(&base).unwrap();
    assert!(!json.contains("argmin_radius"), "{json}");
    let windowed = geostereo::models::stereo::LightConfig { argmin_radius: 1, ..base.clone() };
    let back: geostereo::models::stereo::LightConfig = serde_json::from_str(&serde_json::to_string(&windowed).unwrap()).unwrap();
    assert_eq!(back.argmin_radius, 1);
    let d = base.max_disp / 4;
    let run = |radius: usize| {
        let cfg = StereoConfig::Light(geostereo::models::stereo::LightConfig { argmin_radius: radius, ..base.clone() });
        let net = StereoBranch::new(&cfg);
        let params = Params::init(&dev, net.specs(), 4).unwrap();
        dev.read(&[&net.forward(&params, &l, &r).unwrap().d_init_low]).unwrap().remove(0)
    };
    let (full, win, past) = (run(0), run(1), run(d));
    assert_eq!(full, past, "a radius past D is the full soft-argmin");
    assert!(win.iter().all(|&v| (0.0..=(d - 1) as f32).contains(&v)), "windowed D_init within the candidates");
    let moved = full.iter().zip(&win).filter(|(a, b)| (*a - *b).abs() > 1e-4).count();
    assert!(moved > full.len() / 10, "the window changed only {moved} of {} pixels", full.len());
}

#[test]
fn the_refinement_stage_extends_trained_weights_as_the_identity_and_trains_end_to_end() {
    use geostereo::models::stereo::{LightConfig, RefineConfig};
    let dev = device();
    let pair = synthetic::plane_and_box(32, 64, 32.0, 5);
    let (l, r, gt) = pair_tensors(&dev, &pair);
    let StereoConfig::Light(base) = StereoConfig::named("light", "tiny").unwrap() else { unreachable!() };
    let refine = RefineConfig { width: 8, dilations: vec![1, 2], radius: 1 };
    let with = |c: LightConfig| StereoBranch::new(&StereoConfig::Light(c));
    let (plain, refined) = (with(base.clone()), with(LightConfig { refine: Some(refine.clone()), ..base.clone() }));
    let dir = std::env::temp_dir().join(format!("geostereo-refine-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("stereo.safetensors");
    let p0 = Params::init(&dev, plain.specs(), 4).unwrap();
    plain.save(&p0, &file).unwrap();

    // Extended from the plain weights, the refined branch starts where the plain one is.
    let p1 = geostereo::models::geostereo::load_stereo_into(&dev, &file, refined.specs(), 7).unwrap();
    let want = plain.forward(&p0, &l, &r).unwrap().d_final.to_vec().unwrap();
    let out = refined.forward(&p1, &l, &r).unwrap();
    assert_eq!(out.d_final.to_vec().unwrap(), want, "a zero residual at the start");
    assert_eq!(out.iterates.len(), 1, "D_final is trained as the last iterate");

    // With a non-zero output layer every parameter, old and new, gets a gradient.
    let mut p2 = p1;
    let w = p2.get("refine.output.weight").unwrap();
    let noise: Vec<f32> = (0..w.numel()).map(|i| ((i * 37 % 11) as f32 - 5.0) * 0.01).collect();
    p2.set("refine.output.weight", Tensor::from_slice(&dev, &noise, w.shape()).unwrap().requires_grad_(true));
    let out = refined.forward(&p2, &l, &r).unwrap();
    assert_ne!(out.d_final.to_vec().unwrap(), want);
    out.loss(&gt, 1.0, 0.9).unwrap().backward().unwrap();
    for (name, t) in p2.iter() {
        let g = t.grad().unwrap_or_else(|| panic!("{name} got no gradient")).to_vec().unwrap();
        assert!(g.iter().all(|v| v.is_finite()) && g.iter().any(|v| *v != 0.0), "{name}: gradient zero or non-finite");
    }

    // Weights that do not fit the larger branch are refused, naming the tensor.
    let other = with(LightConfig { fpn: 8, refine: Some(refine), ..base.clone() });
    let Err(e) = geostereo::models::geostereo::load_stereo_into(&dev, &file, other.specs(), 7) else { panic!("loaded") };
    let e = e.to_string();
    assert!(e.contains("mis-shaped") && e.contains("fpn.lateral1.weight"), "{e}");
    let bad = r#"{"format": "geostereo-stereo", "version": 1, "branch": "light", "config": {"max_disp": 32,
        "backbone": [8, 12], "expand": 2, "fpn": 8, "aggregation": [8], "strips": [], "norm_groups": 4,
        "refine": {"width": 0, "dilations": [1]}}}"#;
    let e = StereoConfig::from_json("cfg", bad).unwrap_err().to_string();
    assert!(e.contains("refine needs width > 0"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `normal/geostereo.json` says what N_init is; the bundled folder's plane-fit branch reads back as
/// one, and a value that is neither kind is a clear error naming the file.
#[test]
fn the_branch_options_read_n_init_and_refuse_unknown_kinds() {
    use geostereo::models::geostereo::NormalSpec;
    let spec = NormalSpec::read(&repo("assets/model/normal")).unwrap();
    assert_eq!((spec.n_init, spec.pixel_residual), (normal::NInit::PlaneFit, true));
    let d = std::env::temp_dir().join(format!("geostereo-models-{}-options", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    for part in ["unet", "vae", "scheduler"] {
        std::fs::create_dir_all(d.join(part)).unwrap();
    }
    for f in ["unet/config.json", "vae/config.json", "scheduler/scheduler_config.json"] {
        std::fs::copy(repo("assets/model/normal").join(f), d.join(f)).unwrap();
    }
    std::fs::write(d.join("geostereo.json"), r#"{"residual": true, "n_init": "depth"}"#).unwrap();
    let e = NormalSpec::read(&d).unwrap_err().to_string();
    assert!(e.contains("geostereo.json") && e.contains("n_init must be") && e.contains("depth"), "{e}");
    std::fs::write(d.join("geostereo.json"), r#"{"residual": true}"#).unwrap();
    assert_eq!(NormalSpec::read(&d).unwrap().n_init, normal::NInit::D2n, "absent: the paper's D2N");
    std::fs::remove_dir_all(&d).unwrap();
}

/// Gaussian samples N(0, sigma) from the tests' uniform stream (Box-Muller).
fn gaussian(seed: u64, sigma: f64) -> impl FnMut() -> f64 {
    let mut u = common::uniform(seed);
    move || {
        let (a, b) = (u() as f64 + 1e-9, u() as f64);
        sigma * (-2.0 * a.ln()).sqrt() * (2.0 * std::f64::consts::PI * b).cos()
    }
}

/// Immerkaer's estimator in f64 on a grey (h, w) image.
fn immerkaer(g: &[f64], h: usize, w: usize) -> f64 {
    let m = [1.0, -2.0, 1.0, -2.0, 4.0, -2.0, 1.0, -2.0, 1.0];
    let mut sum = 0.0;
    for y in 1..h - 1 {
        for x in 1..w - 1 {
            let r: f64 = (0..9).map(|k| m[k] * g[(y + k / 3 - 1) * w + x + k % 3 - 1]).sum();
            sum += r.abs();
        }
    }
    (std::f64::consts::PI / 2.0).sqrt() / 6.0 * sum / ((h - 2) * (w - 2)) as f64
}

#[test]
fn noise_sigma_is_immerkaers_estimate_of_white_noise_per_image() {
    let dev = device();
    let (h, w) = (41, 57);
    // Two images: planes (which the mask cancels) with white noise of 0.03 and of 0.01.
    let mut grey = Vec::new();
    for (seed, sigma) in [(5, 0.03), (6, 0.01)] {
        let mut n = gaussian(seed, sigma);
        grey.push((0..h * w).map(|i| 0.3 + 0.002 * (i % w) as f64 + 0.001 * (i / w) as f64 + n()).collect::<Vec<f64>>());
    }
    let data: Vec<f32> = grey.concat().iter().map(|&v| v as f32).collect();
    let got = textureless::noise_sigma(&Tensor::from_slice(&dev, &data, &[2, 1, h, w]).unwrap()).unwrap();
    assert_eq!(got.shape(), &[2, 1, 1, 1]);
    let got = got.to_vec().unwrap();
    for (k, want_sigma) in [0.03, 0.01].into_iter().enumerate() {
        let want = immerkaer(&grey[k], h, w);
        assert!((got[k] as f64 - want).abs() < 1e-5 * want.max(1e-3) + 1e-7, "image {k}: {} vs the f64 estimator's {want}", got[k]);
        // 2 000 pixels estimate the noise to a few per cent.
        assert!((want / want_sigma - 1.0).abs() < 0.1, "image {k}: estimated {want}, the noise is {want_sigma}");
    }
}

/// How far from a pixel `textureless::box_mean` of window f reaches: half its low-resolution
/// box, its own cell and the bilinear interpolation's neighbour cell.
fn reach(f: usize) -> usize {
    let k = textureless::BOX_SCALE;
    ((f / k) | 1) / 2 * k + 2 * k
}

/// A grey image (1, 3, h, w) textured left of `x_tex` (a vertical sine of period 16 and
/// amplitude 0.1, which Immerkaer's mask cancels), flat right of it, with white noise of 0.01.
fn half_textured(dev: &Device, h: usize, w: usize, x_tex: usize) -> Tensor {
    let mut n = gaussian(11, 0.01);
    let grey: Vec<f32> = (0..h * w)
        .map(|i| {
            let x = i % w;
            let t = if x < x_tex { 0.1 * (2.0 * std::f64::consts::PI * x as f64 / 16.0).sin() } else { 0.0 };
            (0.4 + t + n()) as f32
        })
        .collect();
    Tensor::from_slice(dev, &grey.repeat(3), &[1, 3, h, w]).unwrap()
}

#[test]
fn texture_confidence_is_one_on_texture_and_zero_on_noise() {
    let dev = device();
    let (h, w, x_tex) = (48, 160, 64);
    let c = textureless::texture_confidence(&half_textured(&dev, h, w, x_tex)).unwrap();
    assert_eq!(c.shape(), &[1, 1, h, w]);
    let c = c.to_vec().unwrap();
    let r = reach(textureless::TEXTURE_WINDOW);
    for y in 0..h {
        for x in 0..w {
            let v = c[y * w + x];
            // Texture of ~7 times the noise wherever a window reaches far enough into the sine;
            // pure noise (a texture measure near 0) wherever a window sees none of it.
            if x + r < x_tex - 16 {
                assert_eq!(v, 1.0, "textured pixel ({y}, {x})");
            } else if x > x_tex + r {
                assert_eq!(v, 0.0, "flat pixel ({y}, {x})");
            }
        }
    }
}

#[test]
fn smooth_textureless_keeps_textured_normals_and_boxes_the_rest() {
    let dev = device();
    let (h, w, x_tex) = (42, 150, 60);
    let image = half_textured(&dev, h, w, x_tex);
    let mut u = common::uniform(21);
    let mut normals = vec![0f32; 3 * h * w];
    for i in 0..h * w {
        let v = [u() - 0.5, u() - 0.5, -1.0 - u()];
        let len = v.iter().map(|a| a * a).sum::<f32>().sqrt();
        (0..3).for_each(|c| normals[c * h * w + i] = v[c] / len);
    }
    let n = Tensor::from_slice(&dev, &normals, &[1, 3, h, w]).unwrap();
    let got = textureless::smooth_textureless(&image, &n, None).unwrap().to_vec().unwrap();
    // In f64: the cell means, their box mean over the cells inside the image, PyTorch's bilinear
    // upsampling (align_corners=False), renormalized.
    let k = textureless::BOX_SCALE;
    let (ch, cw) = (h.div_ceil(k), w.div_ceil(k));
    let plane = |c: usize| -> Vec<f64> {
        let mut cells = vec![0f64; ch * cw];
        for cy in 0..ch {
            for cx in 0..cw {
                let (ys, xs) = (cy * k..(cy * k + k).min(h), cx * k..(cx * k + k).min(w));
                let n = (ys.len() * xs.len()) as f64;
                cells[cy * cw + cx] =
                    ys.flat_map(|y| xs.clone().map(move |x| (y, x))).map(|(y, x)| normals[c * h * w + y * w + x] as f64).sum::<f64>() / n;
            }
        }
        let r = ((textureless::SMOOTH_WINDOW / k) | 1) as i64 / 2;
        let mut boxed = vec![0f64; ch * cw];
        for cy in 0..ch as i64 {
            for cx in 0..cw as i64 {
                let (mut s, mut n) = (0.0, 0.0);
                for yy in (cy - r).max(0)..(cy + r + 1).min(ch as i64) {
                    for xx in (cx - r).max(0)..(cx + r + 1).min(cw as i64) {
                        s += cells[yy as usize * cw + xx as usize];
                        n += 1.0;
                    }
                }
                boxed[cy as usize * cw + cx as usize] = s / n;
            }
        }
        let axis = |i: usize, n_in: usize, n_out: usize| {
            let src = (((i as f64 + 0.5) * n_in as f64 / n_out as f64) - 0.5).max(0.0);
            let i0 = (src.floor() as usize).min(n_in - 1);
            (i0, (i0 + 1).min(n_in - 1), src - i0 as f64)
        };
        (0..h * w)
            .map(|i| {
                let ((y0, y1, ly), (x0, x1, lx)) = (axis(i / w, ch, h), axis(i % w, cw, w));
                let at = |y: usize, x: usize| boxed[y * cw + x];
                (1.0 - ly) * ((1.0 - lx) * at(y0, x0) + lx * at(y0, x1)) + ly * ((1.0 - lx) * at(y1, x0) + lx * at(y1, x1))
            })
            .collect()
    };
    let smooth: Vec<Vec<f64>> = (0..3).map(plane).collect();
    let boxed = |y: usize, x: usize| {
        let s = [0, 1, 2].map(|c| smooth[c][y * w + x]);
        let len = s.iter().map(|a| a * a).sum::<f64>().sqrt();
        s.map(|a| a / len)
    };
    let tr = reach(textureless::TEXTURE_WINDOW);
    for y in (0..h).step_by(3) {
        for x in 0..w {
            let g = [0, 1, 2].map(|c| got[c * h * w + y * w + x] as f64);
            let want = if x + tr < x_tex - 16 {
                [0, 1, 2].map(|c| normals[c * h * w + y * w + x] as f64)
            } else if x > x_tex + tr {
                boxed(y, x)
            } else {
                continue;
            };
            let err = (0..3).map(|c| (g[c] - want[c]).abs()).fold(0.0, f64::max);
            assert!(err < 2e-5, "pixel ({y}, {x}): {g:?} vs {want:?}");
        }
    }
}

#[test]
fn smooth_textureless_names_mismatched_shapes() {
    let dev = device();
    let image = half_textured(&dev, 20, 40, 20);
    let n = Tensor::from_slice(&dev, &vec![0.0; 3 * 20 * 39], &[1, 3, 20, 39]).unwrap();
    let e = textureless::smooth_textureless(&image, &n, None).unwrap_err();
    assert!(matches!(e, Error::Shape { .. }), "{e}");
}

/// With a valid region the rule sees those pixels alone: whatever the padding holds, the valid
/// corner is the unpadded pair's result and the padding repeats its edge. A region outside the
/// image is an error naming the op.
#[test]
fn smooth_textureless_sees_only_the_valid_region() {
    let dev = device();
    let (h, w, ph, pw) = (37, 90, 48, 96);
    let image = half_textured(&dev, h, w, 40).to_vec().unwrap();
    let mut u = common::uniform(41);
    let normals: Vec<f32> = (0..3 * h * w).map(|i| if i < 2 * h * w { u() - 0.5 } else { -1.0 }).collect();
    // Padded with junk (a bright, noisy image and other normals), not with replicated edges.
    let pad = |x: &[f32], fill: &mut dyn FnMut() -> f32| -> Vec<f32> {
        (0..3 * ph * pw)
            .map(|i| (i / (ph * pw), i / pw % ph, i % pw))
            .map(|(c, y, x0)| if y < h && x0 < w { x[(c * h + y) * w + x0] } else { fill() })
            .collect()
    };
    let t = |d: &[f32], hh, ww| Tensor::from_slice(&dev, d, &[1, 3, hh, ww]).unwrap();
    let (pi, pn) = (pad(&image, &mut || 0.9 + 0.1 * u()), pad(&normals, &mut || 0.5));
    let want = textureless::smooth_textureless(&t(&image, h, w), &t(&normals, h, w), None).unwrap().to_vec().unwrap();
    let got = textureless::smooth_textureless(&t(&pi, ph, pw), &t(&pn, ph, pw), Some([h, w])).unwrap().to_vec().unwrap();
    for c in 0..3 {
        for y in 0..ph {
            for x in 0..pw {
                let v = got[(c * ph + y) * pw + x];
                assert_eq!(v, want[(c * h + y.min(h - 1)) * w + x.min(w - 1)], "channel {c} pixel ({y}, {x})");
            }
        }
    }
    for valid in [[h, pw + 1], [0, w]] {
        let e = textureless::smooth_textureless(&t(&pi, ph, pw), &t(&pn, ph, pw), Some(valid)).unwrap_err();
        assert!(matches!(e, Error::Shape { .. }) && e.to_string().contains("smooth_textureless"), "{e}");
    }
}
