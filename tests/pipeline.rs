//! The user-facing pipeline: `predict` on a pair of any size (outputs, sizes, errors without
//! half-written files) and `train` (resuming from a checkpoint gives the same weights as not
//! stopping).
mod common;
use common::{device, uniform};
use geostereo::cli::predict::{predict, PredictArgs};
use geostereo::data::synthetic;
use geostereo::io::pfm::{self, FloatImage};
use geostereo::io::{image as img, safetensors as st};
use geostereo::models::stereo::{StereoBranch, StereoConfig};
use geostereo::nn::Params;
use geostereo::ops::registry::Attrs;
use geostereo::pipeline::{Options, Sampling};
use geostereo::train::{train, TrainArgs};
use geostereo::Error;
use std::path::PathBuf;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("geostereo-pipe-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn predict_writes_every_output_for_an_odd_sized_pair_and_refuses_bad_input() {
    let dev = device();
    let d = tmp("predict");
    let net = StereoBranch::new(&StereoConfig::named("light", "tiny").unwrap());
    net.save(&Params::init(&dev, net.specs(), 3).unwrap(), d.join("w.safetensors")).unwrap();
    let p = synthetic::plane_and_box(37, 53, 32.0, 5); // not a multiple of the stride: padded inside
    let im = |data: &[f32]| FloatImage { channels: 3, height: 37, width: 53, data: data.to_vec() };
    img::write_rgb(d.join("l.png"), &im(&p.left)).unwrap();
    img::write_rgb(d.join("r.png"), &im(&p.right)).unwrap();
    std::fs::write(d.join("K.txt"), "500 0 26 0 500 18 0 0 1\n0.1\n").unwrap();
    let args = |out: &str| PredictArgs {
        left: d.join("l.png"),
        right: d.join("r.png"),
        weights: Some(d.join("w.safetensors")),
        intrinsics: Some(d.join("K.txt")),
        out: d.join(out),
        ascii_ply: true,
        overview: false,
        options: Options { z_far: 100.0, ..Default::default() },
        argmin_radius: None,
    };
    let r = predict(&dev, &args("out")).unwrap();
    let stages: Vec<&str> = r.stages.iter().map(|s| s.0).collect();
    assert_eq!(stages, ["read inputs and model", "stereo branch and D2N", "depth and point cloud", "write outputs"]);
    for f in ["disparity.pfm", "disparity.png", "normals.pfm", "normals.png", "depth.pfm", "points.ply"] {
        assert!(d.join("out").join(f).is_file(), "{f} missing");
    }
    let disp = pfm::read(d.join("out/disparity.pfm")).unwrap();
    assert_eq!((disp.channels, disp.height, disp.width), (1, 37, 53));
    let n = pfm::read(d.join("out/normals.pfm")).unwrap();
    assert_eq!((n.channels, n.height, n.width), (3, 37, 53));
    let ply = std::fs::read_to_string(d.join("out/points.ply")).unwrap();
    assert!(ply.starts_with("ply\nformat ascii"));
    // The content, computed here from disparity.pfm and K.txt (f 500, baseline 0.1 m, no doffs):
    // depth = f B / d where d > 0; one vertex per pixel with a finite depth within z_far, at
    // ((u - cx) z / f, (v - cy) z / f, z), in row-major order.
    let depth = pfm::read(d.join("out/depth.pfm")).unwrap();
    let mut want_vertices = Vec::new();
    for (i, (&dv, &z)) in disp.data.iter().zip(&depth.data).enumerate() {
        if dv > 0.0 {
            let want = 500.0 * 0.1 / dv as f64;
            assert!((z as f64 - want).abs() <= 1e-5 * want, "depth[{i}] = {z}, f B / d = {want}");
            if want <= 100.0 {
                let (u, v) = ((i % 53) as f64, (i / 53) as f64);
                want_vertices.push([(u - 26.0) * want / 500.0, (v - 18.0) * want / 500.0, want]);
            }
        } else {
            assert!(z.is_infinite(), "depth[{i}] = {z} where the disparity is {dv}");
        }
    }
    let count: usize = ply.lines().find_map(|l| l.strip_prefix("element vertex ")).unwrap().trim().parse().unwrap();
    assert_eq!(count, want_vertices.len(), "PLY vertices vs pixels with a depth within z_far");
    let body: Vec<&str> = ply.lines().skip_while(|l| *l != "end_header").skip(1).collect();
    assert_eq!(body.len(), count);
    for (line, want) in body.iter().zip(&want_vertices).step_by(97) {
        let xyz: Vec<f64> = line.split_whitespace().take(3).map(|t| t.parse().unwrap()).collect();
        for c in 0..3 {
            assert!((xyz[c] - want[c]).abs() <= 1e-4 * want[2].abs().max(1.0), "vertex {line} vs {want:?}");
        }
    }

    // Mismatched sizes, a missing image, a missing weights file: errors, no output folder.
    img::write_rgb(d.join("small.png"), &FloatImage { channels: 3, height: 30, width: 53, data: vec![0.5; 3 * 30 * 53] }).unwrap();
    let mut a = args("bad1");
    a.right = d.join("small.png");
    assert!(matches!(predict(&dev, &a), Err(Error::Shape { msg, .. }) if msg.contains("small.png")));
    let mut a = args("bad2");
    a.left = d.join("nope.png");
    assert!(matches!(predict(&dev, &a), Err(Error::Io { path, .. }) if path.ends_with("nope.png")));
    let mut a = args("bad3");
    a.weights = Some(d.join("absent.safetensors"));
    assert!(matches!(predict(&dev, &a), Err(Error::Io { path, .. }) if path.ends_with("absent.safetensors")));
    for o in ["bad1", "bad2", "bad3"] {
        assert!(!d.join(o).exists(), "{o}: an output folder was made for a failed run");
    }
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn training_resumes_to_the_same_weights() {
    let dev = device();
    let d = tmp("train");
    let cfg = |steps: usize| {
        format!(
            r#"{{"format": "geostereo-train", "version": 1, "model": {{"branch": "light", "size": "tiny"}}, "height": 32, "width": 64,
               "steps": {steps}, "lr": 0.002, "seed": 3, "val_every": 2, "val_pairs": 1, "checkpoint_every": 2, "jitter": 0.1}}"#
        )
    };
    std::fs::write(d.join("six.json"), cfg(6)).unwrap();
    std::fs::write(d.join("three.json"), cfg(3)).unwrap();
    let run = |c: &str, out: &str, resume: bool| train(&dev, &TrainArgs { config: d.join(c), out: d.join(out), resume }).unwrap();
    run("six.json", "straight", false);
    run("three.json", "split", false);
    run("six.json", "split", true);
    let (a, _) = st::read(d.join("straight/stereo.safetensors")).unwrap();
    let (b, _) = st::read(d.join("split/stereo.safetensors")).unwrap();
    assert_eq!(a, b, "resuming at step 3 changed the weights of step 6");
    let log = std::fs::read_to_string(d.join("split/train.log")).unwrap();
    assert!(log.contains("from step 3") && log.contains("val_epe"), "{log}");
    // A bad config is an error naming the file.
    std::fs::write(d.join("bad.json"), r#"{"format": "geostereo-train", "version": 2}"#).unwrap();
    match train(&dev, &TrainArgs { config: d.join("bad.json"), out: d.join("x"), resume: false }) {
        Err(Error::Format { path, .. }) => assert!(path.ends_with("bad.json")),
        other => panic!("{:?}", other.map(|_| ())),
    }
    std::fs::remove_dir_all(&d).unwrap();
}

/// The f64 reference D2N (tests/common/reference) of a disparity (H, W) with the model's eps and
/// 3x3 box, at `max_disp`.
fn reference_d2n(disparity: &[f32], height: usize, width: usize, max_disp: f64) -> Vec<f64> {
    let attrs = Attrs {
        op: "d2n",
        values: [("max_disp", max_disp.to_string()), ("eps", "0.001".into()), ("kernel_size", "3".into())]
            .map(|(a, b)| (a.to_string(), b))
            .into(),
    };
    let x = common::reference::RefTensor::new(vec![1, 1, height, width], disparity.iter().map(|&v| v as f64).collect());
    common::reference::eval("d2n", &[("disparity".to_string(), x)].into(), &attrs).unwrap().data
}

#[test]
fn eval_reports_metrics_on_synthetic_scenes_and_middlebury_folders() {
    use geostereo::cli::eval::{eval, json, table, EvalArgs};
    let dev = device();
    let d = tmp("eval");
    let net = StereoBranch::new(&StereoConfig::named("light", "tiny").unwrap());
    net.save(&Params::init(&dev, net.specs(), 3).unwrap(), d.join("w.safetensors")).unwrap();
    let w = Some(d.join("w.safetensors"));
    let r =
        eval(&dev, &EvalArgs { data: "synthetic:2".into(), weights: w.clone(), out: Some(d.join("maps")), ..Default::default() }).unwrap();
    assert_eq!(r.len(), 2);
    assert!(r.iter().all(|s| s.all.pixels == 256 * 384 && s.noc.is_some_and(|n| n.pixels < s.all.pixels)));
    assert!(table(&r).contains("synthetic-1") && json(&r).starts_with("[{\"scene\": \"synthetic-0\""));
    // --out: the summary as printed, and each scene's maps at the scene's size.
    assert_eq!(std::fs::read_to_string(d.join("maps/summary.txt")).unwrap(), table(&r));
    assert_eq!(std::fs::read_to_string(d.join("maps/summary.json")).unwrap(), json(&r) + "\n");
    for f in ["disparity", "disparity_error", "bad_pixels", "normal_init_error"] {
        let m = img::read_rgb(d.join(format!("maps/synthetic-1/{f}.png"))).unwrap();
        assert_eq!((m.height, m.width), (256, 384), "{f}");
    }
    // The D1 outliers are red exactly where the metric counts them (an untrained branch has many).
    let bad = img::read_rgb(d.join("maps/synthetic-0/bad_pixels.png")).unwrap();
    let hw = 256 * 384;
    let red = (0..hw).filter(|&i| bad.data[i] == 1.0 && bad.data[2 * hw + i] < 0.5).count();
    assert_eq!(red as f64, (r[0].all.d1 / 100.0 * r[0].all.pixels as f64).round(), "red pixels vs D1 all");
    // The bundled Motorcycle scene reads as a Middlebury folder; it has no mask0nocc.png, so the
    // non-occluded pixels come from the disparity's z-buffer (most of them, not all).
    let mb = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets/example/motorcycle");
    let r = eval(&dev, &EvalArgs { data: mb.display().to_string(), weights: w.clone(), ..Default::default() }).unwrap();
    assert_eq!(r[0].name, "motorcycle");
    assert!(r[0].noc.is_some_and(|n| n.pixels < r[0].all.pixels && n.pixels > r[0].all.pixels * 3 / 4));
    assert!(r[0].all.pixels > 300_000 && r[0].all.epe.is_finite());
    // The D2N ceiling: the f64 reference D2N of the ground-truth disparity at the model's range,
    // scored on the pseudo ground truth's planar pixels, is what eval reports (the paper's D2N
    // knows no intrinsics: on Motorcycle even a perfect disparity gives N_init far from the true
    // normals).
    let mut gt = pfm::read(mb.join("disp0.pfm")).unwrap();
    let k = geostereo::geometry::Intrinsics::load(mb.join("calib.txt")).unwrap();
    let (pseudo, mask) = geostereo::eval::pseudo_normals::from_disparity(&gt.data, gt.height, gt.width, &k);
    gt.data.iter_mut().filter(|v| !v.is_finite()).for_each(|v| *v = 0.0);
    let n = reference_d2n(&gt.data, gt.height, gt.width, net.config().max_disp() as f64);
    let n: Vec<f32> = n.iter().map(|&v| v as f32).collect();
    let want = geostereo::eval::metrics::normals(&n, &pseudo, Some(&mask)).mean;
    let got = r[0].n_init_of_gt.expect("Motorcycle has pseudo ground truth").mean;
    assert!((got - want).abs() < 0.05 && got > 45.0, "N_init of the ground truth: {got} vs the reference's {want}");
    assert!(matches!(eval(&dev, &EvalArgs { data: d.display().to_string(), weights: w, ..Default::default() }), Err(Error::Format { .. })));
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn generated_scenes_on_disk_read_back_and_evaluate_with_normals() {
    use geostereo::cli::eval::{eval, EvalArgs};
    let dev = device();
    let d = tmp("synth");
    geostereo::data::write::write_synthetic(&d.join("set"), &geostereo::data::scene::Generator::PlaneAndBox, 2, 48, 96, 32.0, 11).unwrap();
    let s = geostereo::data::middlebury::read_middlebury(d.join("set/scene-0001")).unwrap();
    let p = synthetic::plane_and_box(48, 96, 32.0, 12);
    assert_eq!(s.disparity.unwrap().data, p.disparity);
    assert_eq!(s.normals.unwrap().data, p.normals);
    assert_eq!(s.nonoccluded.unwrap(), p.visible);
    let k = s.intrinsics.unwrap();
    assert!((k.fx - p.intrinsics.fx).abs() < 1e-9 && (k.baseline - p.intrinsics.baseline).abs() < 1e-12);
    let net = StereoBranch::new(&StereoConfig::named("light", "tiny").unwrap());
    net.save(&Params::init(&dev, net.specs(), 3).unwrap(), d.join("w.safetensors")).unwrap();
    let r =
        eval(&dev, &EvalArgs { data: d.join("set").display().to_string(), weights: Some(d.join("w.safetensors")), ..Default::default() })
            .unwrap();
    assert_eq!(r.len(), 2);
    assert!(r
        .iter()
        .all(|s| s.n_init.is_some_and(|n| n.pixels == 48 * 96 && n.mean.is_finite()) && s.noc.is_some() && s.normals.is_none()));
    // Normal maps read back from PNG and NPY as well.
    let n = FloatImage { channels: 3, height: 48, width: 96, data: p.normals.clone() };
    img::write_normals_png(d.join("n.png"), &n).unwrap();
    let back = img::read_normals(d.join("n.png")).unwrap();
    let worst = back.data.iter().zip(&n.data).fold(0f32, |m, (a, b)| m.max((a - b).abs()));
    assert!(worst < 0.01, "PNG normals off by {worst}");
    assert!(matches!(img::read_normals(d.join("set/scene-0000/calib.txt")), Err(Error::Format { .. })));
    std::fs::remove_dir_all(&d).unwrap();
}

/// The bundled model loads by default (both branches) and is the one its logs describe: on
/// held-out synthetic scenes its disparity stays near the validation EPE its training reached, and
/// the normal branch's normals are better than N_init's.
#[test]
fn the_bundled_model_is_used_by_default_and_matches_synthetic_disparity() {
    use geostereo::cli::eval::{eval, EvalArgs};
    let dev = device();
    let r = eval(&dev, &EvalArgs { data: "synthetic:3".into(), ..Default::default() }).unwrap();
    let mean = |f: &dyn Fn(&geostereo::cli::eval::SceneResult) -> f64| r.iter().map(f).sum::<f64>() / r.len() as f64;
    let epe = mean(&|s| s.noc.unwrap().epe);
    assert!(epe < 1.0, "the bundled model's non-occluded EPE on synthetic scenes is {epe} px");
    let (n_init, n) = (mean(&|s| s.n_init.unwrap().mean), mean(&|s| s.normals.expect("the normal branch ran").mean));
    // Two baselines the branch must beat: N_init (what it refines) and the camera-facing constant.
    let samples: Vec<_> = geostereo::cli::eval::Scenes::open("synthetic:3", 64.0).unwrap().iter().map(Result::unwrap).collect();
    let facing = samples
        .iter()
        .map(|s| {
            let g = s.normals.as_ref().unwrap();
            let hw = g.height * g.width;
            let c: Vec<f32> = (0..3 * hw).map(|i| if i >= 2 * hw { -1.0 } else { 0.0 }).collect();
            geostereo::eval::metrics::normals(&c, &g.data, None).mean
        })
        .sum::<f64>()
        / samples.len() as f64;
    assert!(n < n_init && n < facing, "normal branch {n} degrees, N_init {n_init}, the camera-facing constant {facing}");
}

/// The paper's stages end to end on a tiny model: stereo -> vae -> normal -> joint, each
/// writing a model folder the next starts from, the normal and joint stages with the one-step
/// objective and the decoder trained (the encoder frozen); the joint stage resumes exactly;
/// predict uses the folder's normal branch (normals.* from it, normals_init.* = N_init):
/// deterministic in the default one-step mode, seeded in DDIM mode.
#[test]
fn stages_chain_into_a_model_folder_that_predict_uses() {
    let dev = device();
    let d = tmp("stages");
    let normal = r#""normal": {
        "unet": {"_class_name": "UNet2DConditionModel", "in_channels": 16, "out_channels": 4,
                 "down_block_types": ["CrossAttnDownBlock2D", "DownBlock2D"], "up_block_types": ["UpBlock2D", "CrossAttnUpBlock2D"],
                 "block_out_channels": [8, 16], "layers_per_block": 1, "norm_num_groups": 4, "cross_attention_dim": 8,
                 "attention_head_dim": [1, 2], "use_linear_projection": true},
        "vae": {"_class_name": "AutoencoderTiny", "encoder_block_out_channels": [8, 8, 8], "decoder_block_out_channels": [8, 8, 8],
                "num_encoder_blocks": [1, 1, 1], "num_decoder_blocks": [1, 1, 1], "latent_channels": 4},
        "scheduler": {"_class_name": "DDIMScheduler", "prediction_type": "sample", "timestep_spacing": "trailing",
                      "rescale_betas_zero_snr": true, "beta_schedule": "scaled_linear", "clip_sample": false}}"#;
    let cfg = |stage: &str, init: &str, extra: &str, steps: usize| {
        format!(
            r#"{{"format": "geostereo-train", "version": 1, "stage": "{stage}", {init} {extra} "height": 32, "width": 64, "steps": {steps},
               "lr": 0.001, "seed": 5, "val_every": 2, "val_pairs": 1, "checkpoint_every": 2, "crop": 0.3, "jitter": 0.1}}"#
        )
    };
    let write = |name: &str, text: String| std::fs::write(d.join(name), text).unwrap();
    write("stereo.json", cfg("stereo", "", r#""model": {"branch": "light", "size": "tiny"},"#, 2));
    write("vae.json", cfg("vae", r#""init": "stereo","#, &format!("{normal},"), 2));
    let one_step = r#""one_step": true, "train_decoder": true, "latent_weight": 0.1,"#;
    // The normal stage's U-Net predicts x0 over the N_init latent; the joint stage keeps that.
    let residual = normal.replace(r#""scheduler":"#, r#""residual": true, "scheduler":"#);
    write("normal.json", cfg("normal", r#""init": "vae","#, &format!("{residual}, {one_step}"), 2));
    write("joint4.json", cfg("joint", r#""init": "normal","#, one_step, 4));
    write("joint2.json", cfg("joint", r#""init": "normal","#, one_step, 2));
    let run = |c: &str, out: &str, resume: bool| train(&dev, &TrainArgs { config: d.join(c), out: d.join(out), resume }).unwrap();
    run("stereo.json", "stereo", false);
    // A stereo stage's checkpoint loads as stereo weights (AdamW's moments skipped): the same
    // weights as the exported file at the end of the stage.
    let (_, ck) = geostereo::models::geostereo::load_stereo(&dev, &d.join("stereo/checkpoint.safetensors")).unwrap();
    let (_, w) = geostereo::models::geostereo::load_stereo(&dev, &d.join("stereo/stereo.safetensors")).unwrap();
    assert_eq!(ck.len(), w.len());
    for (k, t) in w.iter() {
        assert_eq!(ck.get(k).unwrap().to_vec().unwrap(), t.to_vec().unwrap(), "checkpoint vs weights: {k}");
    }
    run("vae.json", "vae", false);
    assert!(d.join("vae/stereo.safetensors").is_file() && d.join("vae/normal/vae/config.json").is_file());
    run("normal.json", "normal", false);
    for f in [
        "stereo.safetensors",
        "normal/unet/config.json",
        "normal/unet/diffusion_pytorch_model.safetensors",
        "normal/scheduler/scheduler_config.json",
    ] {
        assert!(d.join("normal").join(f).is_file(), "normal stage: {f} missing");
    }
    // The residual stage's zero output layer trains (a zero-initialized parameter stays a leaf).
    let (u, _) = st::read(d.join("normal/normal/unet/diffusion_pytorch_model.safetensors")).unwrap();
    assert!(u["conv_out.weight"].data.iter().any(|v| *v != 0.0), "the residual U-Net's conv_out did not train");
    let log = std::fs::read_to_string(d.join("normal/train.log")).unwrap();
    // The learning curves beside the log: one 180-px panel per series (loss and 4 validation metrics).
    let series = geostereo::train::plot::series(&log);
    let names: Vec<&str> = series.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(names, ["loss", "val_epe", "val_n_init_deg", "val_normal_deg", "val_vae_reconstruction_deg"]);
    assert!(series.iter().all(|(_, s)| s.iter().map(|p| p.0).collect::<Vec<_>>() == [2.0]), "{series:?}");
    let curves = img::read_rgb(d.join("normal/learning_curves.png")).unwrap();
    assert_eq!((curves.height, curves.width), (5 * 180, 720));
    assert!(log.contains("val_normal_deg") && log.contains("val_n_init_deg") && log.contains("val_vae_reconstruction_deg"), "{log}");
    // The normal stage trained the decoder and left the encoder as the vae stage wrote it.
    let vae_file = "normal/vae/diffusion_pytorch_model.safetensors";
    let (v0, _) = st::read(d.join("vae").join(vae_file)).unwrap();
    let (v1, _) = st::read(d.join("normal").join(vae_file)).unwrap();
    assert_eq!(v0.keys().collect::<Vec<_>>(), v1.keys().collect::<Vec<_>>());
    for (k, t) in &v0 {
        if k.starts_with("encoder.") {
            assert_eq!(t, &v1[k], "the normal stage changed the encoder's {k}");
        }
    }
    assert!(v0.iter().any(|(k, t)| k.starts_with("decoder.") && t != &v1[k]), "the normal stage did not train the decoder");
    // The normal branch on the scene at half size, after the sub-pixel step, as predict runs it on
    // larger pairs: it trains (another loss than at full size) and validates at the full size.
    let at = |extra: &str| cfg("normal", r#""init": "vae","#, &format!("{residual}, {one_step} {extra}"), 2);
    write("normal-half.json", at(r#""subpixel": true, "normal_downscale": 2,"#));
    run("normal-half.json", "normal-half", false);
    let losses = |out: &str| -> Vec<f64> {
        let log = std::fs::read_to_string(d.join(out).join("train.log")).unwrap();
        geostereo::train::plot::series(&log)
            .into_iter()
            .filter(|(n, _)| n == "loss" || n == "val_normal_deg")
            .map(|(_, s)| s[0].1)
            .collect()
    };
    let (full, half) = (losses("normal"), losses("normal-half"));
    assert!(half.len() == 2 && half.iter().all(|v| v.is_finite()) && half[0] != full[0], "{full:?} vs {half:?}");
    write("normal-bad.json", at(r#""normal_downscale": 3,"#));
    let e = train(&dev, &TrainArgs { config: d.join("normal-bad.json"), out: d.join("normal-bad"), resume: false }).err();
    assert!(e.as_ref().is_some_and(|e| e.to_string().contains("normal_downscale must be a power of 2")), "{e:?}");
    run("joint4.json", "joint", false);
    for stage in ["normal", "joint"] {
        let options = std::fs::read_to_string(d.join(stage).join("normal/geostereo.json")).unwrap();
        assert!(options.contains(r#""residual": true"#), "{stage}: {options}");
    }
    run("joint2.json", "split", false);
    run("joint4.json", "split", true);
    for f in ["stereo.safetensors", "normal/unet/diffusion_pytorch_model.safetensors"] {
        let (a, _) = st::read(d.join("joint").join(f)).unwrap();
        let (b, _) = st::read(d.join("split").join(f)).unwrap();
        assert_eq!(a, b, "joint stage: resuming at step 2 changed {f}");
    }
    // The joint stage trained the stereo branch (the normal stage did not).
    let (s0, _) = st::read(d.join("normal/stereo.safetensors")).unwrap();
    let (s1, _) = st::read(d.join("joint/stereo.safetensors")).unwrap();
    assert_eq!(s0, st::read(d.join("stereo/stereo.safetensors")).unwrap().0);
    assert_ne!(s0, s1);

    let p = synthetic::plane_and_box(37, 53, 32.0, 5);
    let im = |data: &[f32]| FloatImage { channels: 3, height: 37, width: 53, data: data.to_vec() };
    img::write_rgb(d.join("l.png"), &im(&p.left)).unwrap();
    img::write_rgb(d.join("r.png"), &im(&p.right)).unwrap();
    let a = PredictArgs {
        left: d.join("l.png"),
        right: d.join("r.png"),
        weights: Some(d.join("joint/stereo.safetensors")),
        intrinsics: None,
        out: d.join("out"),
        ascii_ply: false,
        overview: false,
        options: Options { z_far: 100.0, ..Default::default() },
        argmin_radius: None,
    };
    let normals_at = |sampling: Sampling, normal_downscale: Option<usize>, out: &str| {
        let options = Options { sampling, normal_downscale, ..a.options.clone() };
        predict(&dev, &PredictArgs { options, out: d.join(out), ..a.clone() }).unwrap();
        let n = pfm::read(d.join(out).join("normals.pfm")).unwrap();
        let n0 = pfm::read(d.join(out).join("normals_init.pfm")).unwrap();
        assert_eq!((n.channels, n.height, n.width), (3, 37, 53));
        assert_ne!(n.data, n0.data, "normals.pfm should be the normal branch's, not N_init");
        // The plane fits of the same disparity: unit normals, neither of the other two.
        let fit = pfm::read(d.join(out).join("normals_plane.pfm")).unwrap();
        assert!(fit.data != n.data && fit.data != n0.data);
        for i in 0..37 * 53 {
            let len = (0..3).map(|c| n.data[c * 37 * 53 + i].powi(2)).sum::<f32>().sqrt();
            assert!((len - 1.0).abs() < 1e-3, "normal {i} has length {len}");
            let len = (0..3).map(|c| fit.data[c * 37 * 53 + i].powi(2)).sum::<f32>().sqrt();
            assert!((len - 1.0).abs() < 1e-3, "plane-fit normal {i}: length {len}");
        }
        n.data
    };
    let normals = |sampling: Sampling, out: &str| normals_at(sampling, None, out);
    // The default mode has no noise: two runs (on a device that has run other work in between)
    // give the same bits; DDIM's output depends on its seed.
    let one = normals(Sampling::OneStep, "one-a");
    let ddim7 = normals(Sampling::Ddim { steps: 2, seed: 7 }, "ddim7");
    let ddim8 = normals(Sampling::Ddim { steps: 2, seed: 8 }, "ddim8");
    assert_eq!(one, normals(Sampling::OneStep, "one-b"), "the one-step mode is not deterministic");
    assert_ne!(ddim7, ddim8, "DDIM sampling ignored its seed");
    assert_ne!(one, ddim7);
    // The branch on the pair at half size (its normals upsampled back): full-size unit normals.
    assert_ne!(one, normals_at(Sampling::OneStep, Some(2), "half"));

    // A normal stage without normal configs continues the init folder's branch; a D2N headroom
    // is stored with it, and predict's N_init is D2N at that multiple of the range (the f64
    // reference on predict's own disparity).
    write("headroom.json", cfg("normal", r#""init": "joint","#, r#""d2n_headroom": 1.5,"#, 1));
    run("headroom.json", "headroom", false);
    let options = std::fs::read_to_string(d.join("headroom/normal/geostereo.json")).unwrap();
    assert!(options.contains(r#""residual": true"#) && options.contains(r#""d2n_headroom": 1.5"#), "{options}");
    // (A pair of the model's size multiple: predict pads others, and D2N's coordinates span the padded view.)
    let range = StereoConfig::named("light", "tiny").unwrap().max_disp() as f64;
    let p = synthetic::plane_and_box(64, 96, 32.0, 6);
    let im = |data: &[f32]| FloatImage { channels: 3, height: 64, width: 96, data: data.to_vec() };
    img::write_rgb(d.join("l64.png"), &im(&p.left)).unwrap();
    img::write_rgb(d.join("r64.png"), &im(&p.right)).unwrap();
    // N_init is D2N of the disparity predict writes (after the sub-pixel step).
    assert!(a.options.subpixel);
    for (weights, headroom) in [("joint", 1.0), ("headroom", 1.5)] {
        let out = d.join(format!("{weights}-init"));
        let w = Some(d.join(weights).join("stereo.safetensors"));
        predict(&dev, &PredictArgs { left: d.join("l64.png"), right: d.join("r64.png"), weights: w, out: out.clone(), ..a.clone() })
            .unwrap();
        let disp = pfm::read(out.join("disparity.pfm")).unwrap();
        let got = pfm::read(out.join("normals_init.pfm")).unwrap();
        let want = reference_d2n(&disp.data, 64, 96, range * headroom);
        let worst = got.data.iter().zip(&want).map(|(g, w)| (*g as f64 - w).abs()).fold(0.0, f64::max);
        assert!(worst < 1e-4, "{weights}: N_init differs from D2N at {headroom} x the range by {worst}");
    }
    std::fs::remove_dir_all(&d).unwrap();
}

/// The stereo stage's geometry term adds the angular loss of D2N(D_final) against D2N of the
/// ground truth: the first step's loss (same weights, same pair) is larger by it.
#[test]
fn the_geometry_term_adds_to_the_stereo_loss() {
    let dev = device();
    let d = tmp("geometry-term");
    let first_loss = |weight: f32| {
        let name = format!("w{weight}");
        let cfg = format!(
            r#"{{"format": "geostereo-train", "version": 1, "stage": "stereo", "model": {{"branch": "light", "size": "tiny"}},
               "height": 32, "width": 64, "steps": 1, "lr": 0.001, "seed": 3, "val_every": 1, "val_pairs": 1, "d2n_weight": {weight}}}"#
        );
        std::fs::write(d.join(format!("{name}.json")), cfg).unwrap();
        train(&dev, &TrainArgs { config: d.join(format!("{name}.json")), out: d.join(&name), resume: false }).unwrap();
        let log = std::fs::read_to_string(d.join(&name).join("train.log")).unwrap();
        let line = log.lines().find(|l| l.starts_with("step 1 ")).expect("a step-1 line");
        line.split_whitespace().nth(3).unwrap().parse::<f32>().unwrap()
    };
    let (plain, with) = (first_loss(0.0), first_loss(2.0));
    assert!(plain.is_finite() && with.is_finite());
    // 2 x (1 - cos) is in (0, 4]: untrained disparity is far from the ground truth's shape.
    assert!(with > plain + 1e-3 && with <= plain + 4.0 + 1e-3, "{plain} -> {with}");
    std::fs::remove_dir_all(&d).unwrap();
}

/// A stage without what it needs, an unknown generator or a bad crop is an error naming the file.
#[test]
fn training_configs_name_what_is_missing() {
    use geostereo::train::TrainConfig;
    let d = tmp("configs");
    let base = r#""format": "geostereo-train", "version": 1, "height": 32, "width": 64, "steps": 2, "lr": 0.001"#;
    for (name, extra, want) in [
        ("normal", r#""stage": "normal""#, "needs an init folder"),
        ("headroom", r#""model": {"branch": "light", "size": "tiny"}, "d2n_headroom": 0.5"#, "d2n_headroom must be finite and >= 1"),
        ("joint", r#""stage": "joint""#, "needs an init folder"),
        ("stereo", r#""stage": "stereo""#, "needs a model"),
        ("data", r#""model": {"branch": "light", "size": "tiny"}, "data": "clouds""#, "unknown data 'clouds'"),
        ("crop", r#""model": {"branch": "light", "size": "tiny"}, "crop": -1"#, "crop must be within"),
        ("erase", r#""model": {"branch": "light", "size": "tiny"}, "erase": 1.5"#, "erase must be within [0, 1]"),
        ("schedule", r#""model": {"branch": "light", "size": "tiny"}, "schedule": "cosine""#, "unknown variant `cosine`"),
        ("d2n", r#""model": {"branch": "light", "size": "tiny"}, "d2n_weight": -1"#, "d2n_weight must be finite and >= 0"),
    ] {
        let p = d.join(format!("{name}.json"));
        std::fs::write(&p, format!("{{{base}, {extra}}}")).unwrap();
        match TrainConfig::load(&p) {
            Err(Error::Format { path, msg }) => assert!(path.ends_with(&format!("{name}.json")) && msg.contains(want), "{name}: {msg}"),
            other => panic!("{name}: {:?}", other.map(|_| ())),
        }
    }
    use geostereo::cli::eval::{eval, EvalArgs};
    let e = eval(&device(), &EvalArgs { data: "synthetic:2:clouds".into(), stereo_only: true, ..Default::default() });
    assert!(matches!(e, Err(Error::Argument { msg, .. }) if msg.contains("clouds")));
    std::fs::remove_dir_all(&d).unwrap();
}

/// The one-cycle schedule is PyTorch's OneCycleLR (linear, div_factor 25, final_div_factor 1e4):
/// values worked out from its formula for 100 steps, pct_start 0.1, max_lr 1.
#[test]
fn the_one_cycle_schedule_is_pytorchs_one_cycle_lr() {
    use geostereo::train::one_cycle;
    // Phase 1 ends at pct_start * total - 1 = 9: 0.04 -> 1; phase 2 from 9 to 99: 1 -> 4e-6.
    for (step, want) in [(0, 0.04), (3, 0.04 + 0.96 / 3.0), (9, 1.0), (54, 0.500002), (99, 4e-6)] {
        let got = one_cycle(1.0, 100, 0.1, step) as f64;
        assert!((got - want).abs() <= 1e-6 * want.max(1.0), "step {step}: {got} vs {want}");
    }
}

/// The augmentations do what they say: no-op at zero, jitter drawn per image, erased patches
/// filled with the image's mean colour, rows shifted by whole and half pixels.
#[test]
fn augmentations_change_only_what_they_should() {
    use geostereo::train::augment::{erase, jitter, shift_rows, Augment};
    let (h, w) = (20, 30);
    let img: Vec<f32> = (0..3 * h * w).map(|i| ((i * 37) % 101) as f32 / 100.0).collect();
    let (l, r) = Augment::default().apply(&img, &img, h, w, 5);
    assert!(l == img && r == img, "all-zero augmentation changed the images");
    let a = Augment { jitter: 0.2, colour: 0.2, ..Default::default() };
    let (l, r) = a.apply(&img, &img, h, w, 5);
    assert!(l != r, "jitter must differ between the views of a pair");
    assert_eq!(a.apply(&img, &img, h, w, 5), (l.clone(), r), "the same step must give the same draws");
    assert!(l.iter().all(|v| (0.0..=1.0).contains(v)));
    // Colour 0 is brightness and contrast only: one affine map for all three channels.
    let j = jitter(&img, 0.3, 0.0, 9);
    let (x0, x1) = ((img[1], j[1]), (img[2], j[2]));
    let slope = (x1.1 - x0.1) / (x1.0 - x0.0);
    for (c, i) in [(0, 5), (1, h * w + 7), (2, 2 * h * w + 11)] {
        let (a, b) = (img[i], j[i]);
        if (0.05..0.95).contains(&b) && (0.05..0.95).contains(&x0.1) {
            assert!((b - x0.1 - slope * (a - x0.0)).abs() < 1e-4, "channel {c}: not the same affine map");
        }
    }
    // Erasing: probability 1 fills at least one rectangle with the mean colour, the rest is kept.
    let mut e = img.clone();
    erase(&mut e, h, w, 1.0, 3);
    let n = h * w;
    let mean: Vec<f32> = (0..3).map(|k| img[k * n..(k + 1) * n].iter().sum::<f32>() / n as f32).collect();
    let changed: Vec<usize> = (0..3 * n).filter(|&i| e[i] != img[i]).collect();
    assert!(!changed.is_empty(), "erase with p = 1 changed nothing");
    assert!(changed.iter().all(|&i| e[i] == mean[i / n]), "erased pixels must hold the mean colour");
    let mut kept = img.clone();
    erase(&mut kept, h, w, 0.0, 3);
    assert_eq!(kept, img);
    // Shifts: by 2 rows exactly (edge rows repeated), by half a row the average of two rows.
    let s = shift_rows(&img, h, w, 2.0);
    for k in 0..3 {
        for y in 0..h {
            for x in 0..w {
                let src = y.saturating_sub(2);
                assert_eq!(s[k * n + y * w + x], img[k * n + src * w + x], "shift 2 at ({k}, {y}, {x})");
            }
        }
    }
    let half = shift_rows(&img, h, w, -0.5);
    let i = 4 * w + 3;
    assert!((half[i] - 0.5 * (img[i] + img[i + w])).abs() < 1e-6);
}

/// Disparities beyond the stereo branch's range (the bundled one covers 64 px): with --max-disp
/// the branch runs on the pair downscaled by a power of 2 and the disparity is scaled back, so
/// pairs with disparities up to 120 px are far better than without.
#[test]
fn max_disp_beyond_the_branch_range_runs_it_on_a_downscaled_pair() {
    use geostereo::cli::eval::{eval, EvalArgs};
    use geostereo::data::scene::Generator;
    let d = tmp("maxdisp");
    // The plane-and-box scene: a box at 84-120 px in front of a plane of up to 72 px.
    let gen = Generator::named("plane-box").unwrap();
    geostereo::data::write::write_synthetic(&d, &gen, 3, 128, 256, 124.0, 5).unwrap();
    let dev = device();
    let mean_epe = |max_disp: Option<usize>| {
        let r = eval(&dev, &EvalArgs { data: d.display().to_string(), stereo_only: true, max_disp, ..Default::default() }).unwrap();
        r.iter().map(|s| s.noc.as_ref().unwrap().epe).sum::<f64>() / r.len() as f64
    };
    let (native, scaled) = (mean_epe(None), mean_epe(Some(128)));
    eprintln!("disparities up to 120 px: EPE noc {native:.2} px at the branch's range, {scaled:.2} px with --max-disp 128");
    assert!(scaled < 0.5 * native, "--max-disp 128 gave {scaled} px, the branch's own range {native} px");
    let e = eval(&dev, &EvalArgs { data: d.display().to_string(), stereo_only: true, max_disp: Some(4096), ..Default::default() });
    assert!(matches!(e, Err(Error::Argument { msg, .. }) if msg.contains("--max-disp 4096")));
    std::fs::remove_dir_all(&d).unwrap();
}

/// The library API: `GeoStereo` on the bundled model predicts what the CLI writes (the same
/// disparity, normals, N_init, depth and points), and refuses bad arrays with errors that name
/// them, as the Python package's callers get them.
#[test]
fn the_library_api_predicts_what_the_cli_writes_and_names_bad_input() {
    use geostereo::geometry::Intrinsics;
    use geostereo::{GeoStereo, Options};
    let dev = device();
    let d = tmp("api");
    let p = synthetic::plane_and_box(45, 70, 32.0, 8);
    let im = |data: &[f32]| FloatImage { channels: 3, height: 45, width: 70, data: data.to_vec() };
    // Through PNG, so that both paths see the same 8-bit images.
    img::write_rgb(d.join("l.png"), &im(&p.left)).unwrap();
    img::write_rgb(d.join("r.png"), &im(&p.right)).unwrap();
    std::fs::write(d.join("K.txt"), "500 0 35 0 500 22 0 0 1\n0.1\n").unwrap();
    let a = PredictArgs {
        left: d.join("l.png"),
        right: d.join("r.png"),
        weights: None,
        intrinsics: Some(d.join("K.txt")),
        out: d.join("out"),
        ascii_ply: false,
        overview: true,
        options: Options::default(),
        argmin_radius: None,
    };
    predict(&dev, &a).unwrap();
    // The overview: left | disparity | normals | N_init, the left image first.
    let ov = img::read_rgb(d.join("out/overview.png")).unwrap();
    assert_eq!((ov.height, ov.width), (45, 4 * 70));
    let l8 = img::read_rgb(d.join("l.png")).unwrap();
    assert_eq!(ov.data[..70], l8.data[..70]);
    let model = GeoStereo::load_on(&dev, geostereo::pipeline::BUNDLED).unwrap();
    let (l, r) = (img::read_rgb(d.join("l.png")).unwrap(), img::read_rgb(d.join("r.png")).unwrap());
    let o = Options { intrinsics: Some(Intrinsics::load(d.join("K.txt")).unwrap()), ..Default::default() };
    let got = model.predict(&l, &r, &o).unwrap();
    assert!(got.from_normal_branch);
    for (name, mine) in [("disparity", &got.disparity), ("normals", &got.normals), ("normals_init", &got.normals_init)] {
        assert_eq!(pfm::read(d.join("out").join(format!("{name}.pfm"))).unwrap().data, mine.data, "{name}");
    }
    assert_eq!(pfm::read(d.join("out/depth.pfm")).unwrap().data, got.depth.as_ref().unwrap().data);
    let ply = std::fs::read(d.join("out/points.ply")).unwrap();
    let header = String::from_utf8_lossy(&ply[..ply.len().min(400)]).to_string();
    let points = got.points.as_ref().unwrap();
    assert!(header.contains(&format!("element vertex {}\n", points.xyz.len())), "{header}");
    assert!(!points.xyz.is_empty());

    let err = |left: &FloatImage, right: &FloatImage| model.predict(left, right, &Options::default()).unwrap_err().to_string();
    let mut nan = l.clone();
    nan.data[7] = f32::NAN;
    let e = err(&nan, &r);
    assert!(e.contains("the left image") && e.contains("value 7") && e.contains("non-finite"), "{e}");
    let small = FloatImage { channels: 3, height: 40, width: 70, data: vec![0.5; 3 * 40 * 70] };
    let e = err(&l, &small);
    assert!(e.contains("the left image is 70x45 but the right image is 70x40"), "{e}");
    let grey = FloatImage { channels: 1, height: 45, width: 70, data: vec![0.5; 45 * 70] };
    let e = err(&l, &grey);
    assert!(e.contains("the right image must be 3 x H x W"), "{e}");
    let short = FloatImage { data: vec![0.5; 10], ..l.clone() };
    let e = err(&short, &r);
    assert!(e.contains("the left image must be 3 x H x W") && e.contains("got 3 x 45 x 70 (10 values)"), "{e}");
    let e = GeoStereo::load_on(&dev, d.join("nowhere")).err().unwrap().to_string();
    assert!(e.contains("nowhere") && e.contains("no such weights file"), "{e}");
}

/// `--argmin-radius` (eval's and predict's): it changes a light branch's disparities without
/// touching its weights, and a foundation branch, which has no argmin window, refuses it by name.
#[test]
fn eval_takes_the_argmin_radius_and_refuses_it_for_the_foundation_branch() {
    use geostereo::cli::eval::{eval, EvalArgs};
    let dev = device();
    let d = tmp("argmin");
    for branch in ["light", "foundation"] {
        let net = StereoBranch::new(&StereoConfig::named(branch, "tiny").unwrap());
        net.save(&Params::init(&dev, net.specs(), 6).unwrap(), d.join(format!("{branch}.safetensors"))).unwrap();
    }
    let run = |branch: &str, argmin_radius: Option<usize>| {
        let args = EvalArgs {
            data: "synthetic:1".into(),
            weights: Some(d.join(format!("{branch}.safetensors"))),
            stereo_only: true,
            argmin_radius,
            ..Default::default()
        };
        eval(&dev, &args)
    };
    let full = run("light", None).unwrap()[0].all.epe;
    assert_eq!(run("light", Some(0)).unwrap()[0].all.epe, full, "radius 0 is the full soft-argmin");
    let windowed = run("light", Some(1)).unwrap()[0].all.epe;
    assert!(windowed.is_finite() && (windowed - full).abs() > 1e-3, "radius 1 left EPE {full} at {windowed}");
    let e = run("foundation", Some(1));
    assert!(matches!(&e, Err(Error::Argument { msg, .. }) if msg.contains("light branch")), "{:?}", e.err());
    std::fs::remove_dir_all(&d).unwrap();
}

/// `Options::lr_check` (predict's `--lr-check`): the disparity is the consistency fill of the left
/// view's disparity against the right view's, which is the mirrored pair's disparity mirrored back
/// (composed here from two plain predictions and the op, itself checked against PyTorch); the
/// op names bad shapes and thresholds.
#[test]
fn the_lr_check_fills_the_disparity_against_the_mirrored_pairs() {
    use geostereo::{GeoStereo, Options, Tensor};
    let dev = device();
    // 64 x 128 needs no padding, so the mirrored pair is exactly what the pipeline runs.
    let (h, w) = (64, 128);
    let p = synthetic::plane_and_box(h, w, 40.0, 21);
    let im = |data: &[f32]| FloatImage { channels: 3, height: h, width: w, data: data.to_vec() };
    let mirror = |x: &FloatImage| {
        let mut m = x.clone();
        for row in m.data.chunks_mut(w) {
            row.reverse();
        }
        m
    };
    let (l, r) = (im(&p.left), im(&p.right));
    let model = GeoStereo::load_on(&dev, geostereo::pipeline::BUNDLED).unwrap();
    let plain = Options { stereo_only: true, subpixel: false, ..Default::default() };
    let left_view = model.predict(&l, &r, &plain).unwrap().disparity;
    let right_view = mirror(&model.predict(&mirror(&r), &mirror(&l), &plain).unwrap().disparity);
    let t = |x: &FloatImage| Tensor::from_slice(&dev, &x.data, &[1, 1, h, w]).unwrap();
    let want = t(&left_view).lr_consistency_fill(&t(&right_view), 3.0).unwrap().to_vec().unwrap();
    let got = model.predict(&l, &r, &Options { lr_check: Some(3.0), ..plain.clone() }).unwrap().disparity;
    let changed = got.data.iter().zip(&left_view.data).filter(|(a, b)| (*a - *b).abs() > 1e-3).count();
    assert!(changed > w, "the check changed only {changed} pixels (at least the occluded left border)");
    // The same kernels on the same inputs: bit for bit.
    assert_eq!(got.data, want);
    let e = model.predict(&l, &r, &Options { lr_check: Some(-1.0), ..plain.clone() }).err().unwrap().to_string();
    assert!(e.contains("lr_check must be a number >= 0, got -1"), "{e}");
    let e = t(&left_view).lr_consistency_fill(&Tensor::from_slice(&dev, &right_view.data[..w], &[1, 1, 1, w]).unwrap(), 3.0);
    assert!(matches!(&e, Err(Error::Shape { msg, .. }) if msg.contains("right_disparity")), "{:?}", e.err());
    let e = t(&left_view).lr_consistency_fill(&t(&right_view), -1.0);
    assert!(matches!(&e, Err(Error::Argument { msg, .. }) if msg.contains("max_diff")), "{:?}", e.err());
}

/// A smooth random texture (3, h, w) and its copy shifted by `shift` px (left u matches right
/// u - shift), smoothed along the rows (a 5-tap box) so that linear interpolation is close to exact.
fn shifted_pair(h: usize, w: usize, shift: f32) -> (Vec<f32>, Vec<f32>) {
    let mut rnd = uniform(5);
    let noise: Vec<f32> = (0..3 * h * w).map(|_| rnd() * 2.0 - 1.0).collect();
    let tex = |c: usize, y: usize, x: f32| -> f32 {
        let at =
            |xi: i64| (-2..=2).map(|k| noise[(c * h + y) * w + (xi + k).clamp(0, w as i64 - 1) as usize]).sum::<f32>() / 5.0 * 0.3 + 0.5;
        let x0 = x.floor();
        at(x0 as i64) * (1.0 - (x - x0)) + at(x0 as i64 + 1) * (x - x0)
    };
    let img = |off: f32| -> Vec<f32> { (0..3 * h * w).map(|i| tex(i / (h * w), i / w % h, (i % w) as f32 + off)).collect() };
    (img(0.0), img(shift))
}

/// The matching step (`Options::subpixel`, on by default) on a pair whose disparity is known by
/// construction: a smooth random texture and its copy shifted by 10.3 px; from a network
/// disparity of 10 everywhere, of 14 (3.7 px off, inside the band) and of 30 (19.7 px off: only
/// the coarse level's search over the whole range reaches it), the step lands within 0.15 px of
/// 10.3 inside the image: it at least halves the 0.3 px that the nearest whole disparity is off.
/// (Inside: from 10 columns past the start's own match at the right view's edge; nearer the border
/// the band stays around the network's disparity, `subpixel::BORDER`.)
#[test]
fn the_subpixel_step_finds_a_fractional_shift() {
    use geostereo::models::stereo::subpixel;
    use geostereo::Tensor;
    let dev = device();
    let (h, w, shift) = (24, 96, 10.3f32);
    let (l, r) = shifted_pair(h, w, shift);
    let t = |d: &[f32], c| Tensor::from_slice(&dev, d, &[1, c, h, w]).unwrap();
    let start = vec![10.0; h * w];
    for from in [10.0f32, 14.0, 30.0] {
        let got = subpixel::refine(&t(&l, 3), &t(&r, 3), &t(&vec![from; h * w], 1), 64.0).unwrap().to_vec().unwrap();
        let inner: Vec<f32> = (0..h * w)
            .filter(|i| (from as usize + 10..w - 8).contains(&(i % w)) && (4..h - 4).contains(&(i / w)))
            .map(|i| got[i])
            .collect();
        let err = inner.iter().map(|d| (d - shift).abs()).sum::<f32>() / inner.len() as f32;
        assert!(err < 0.15, "the step left a mean error of {err} px from {shift} (it started at {from})");
    }
    let e = subpixel::refine(&t(&l, 3), &t(&r, 3), &t(&start, 1), 0.0);
    assert!(matches!(&e, Err(geostereo::Error::Argument { msg, .. }) if msg.contains("max_disp must be > 0")), "{:?}", e.err());
    let e = t(&start, 1).median_blur([2, 3]);
    assert!(matches!(&e, Err(geostereo::Error::Argument { msg, .. }) if msg.contains("kernel_size must be odd")), "{:?}", e.err());
    let e = t(&start, 1).median_blur([17, 15]);
    assert!(matches!(&e, Err(geostereo::Error::Argument { msg, .. }) if msg.contains("at most 225")), "{:?}", e.err());
}

/// Where the images alone do not decide, the network does: on a texture that repeats every 16
/// px, shifted by 6 px, the disparities 6, 22 and 38 match equally well; the coarse level's prior
/// picks the one nearest the network's disparity (7, 21 or 37 everywhere), and the band keeps it.
#[test]
fn the_matching_step_takes_the_network_s_side_where_matches_repeat() {
    use geostereo::models::stereo::subpixel;
    use geostereo::Tensor;
    let dev = device();
    let (h, w, period) = (24, 128, 16);
    let mut rnd = uniform(13);
    let tile: Vec<f32> = (0..h * period).map(|_| 0.1 + 0.8 * rnd()).collect();
    let img = |off: usize| -> Vec<f32> {
        let plane: Vec<f32> = (0..h * w).map(|i| tile[(i / w) * period + (i % w + off) % period]).collect();
        plane.iter().chain(&plane).chain(&plane).copied().collect()
    };
    let (l, r) = (img(0), img(6));
    let t = |d: &[f32], c| Tensor::from_slice(&dev, d, &[1, c, h, w]).unwrap();
    for (from, want) in [(7.0f32, 6.0f32), (21.0, 22.0), (37.0, 38.0)] {
        let got = subpixel::refine(&t(&l, 3), &t(&r, 3), &t(&vec![from; h * w], 1), 64.0).unwrap().to_vec().unwrap();
        let inner: Vec<f32> =
            (0..h * w).filter(|i| (44..w - 8).contains(&(i % w)) && (4..h - 4).contains(&(i / w))).map(|i| got[i]).collect();
        let err = inner.iter().map(|d| (d - want).abs()).sum::<f32>() / inner.len() as f32;
        assert!(err < 0.25, "from {from}: mean error {err} px from the repeat at {want}");
    }
}

/// The coarse level's prior weakens next to the network's own depth edges
/// (`subpixel::prior_weight`): on random disparities (two batches of 7 x 10) with jumps
/// of every size, each pixel's weight is `PRIOR_WEIGHT` x (1 - (jump - `JUMP_LOW`) / (`JUMP_HIGH` -
/// `JUMP_LOW`)) clamped to [0, 1], the jump being max - min over the `JUMP_WINDOW` window inside
/// the image (an f64 reference here); a flat disparity keeps the whole weight.
#[test]
fn the_coarse_prior_gives_way_next_to_the_network_s_depth_edges() {
    use geostereo::models::stereo::subpixel::{prior_weight, JUMP_HIGH, JUMP_LOW, JUMP_WINDOW, PRIOR_WEIGHT};
    use geostereo::Tensor;
    let dev = device();
    let (b, h, w) = (2, 7, 10);
    let mut rnd = uniform(31);
    // Steps of 0 ..= 8 px between random plateaus, so every part of the ramp is crossed.
    let d: Vec<f32> = (0..b * h * w).map(|_| (rnd() * 9.0).floor() * if rnd() < 0.5 { 1.0 } else { 0.0 } + 10.0).collect();
    let got = prior_weight(&Tensor::from_slice(&dev, &d, &[b, 1, h, w]).unwrap()).unwrap();
    assert_eq!(got.shape(), &[b, 1, h, w]);
    let got = got.to_vec().unwrap();
    let r = (JUMP_WINDOW / 2) as i64;
    let (mut ramped, mut gone) = (0, 0);
    for n in 0..b {
        for y in 0..h as i64 {
            for x in 0..w as i64 {
                let (mut lo, mut hi) = (f64::MAX, f64::MIN);
                for v in y - r..=y + r {
                    for u in x - r..=x + r {
                        if (0..h as i64).contains(&v) && (0..w as i64).contains(&u) {
                            let q = d[n * h * w + v as usize * w + u as usize] as f64;
                            (lo, hi) = (lo.min(q), hi.max(q));
                        }
                    }
                }
                let t = ((hi - lo - JUMP_LOW as f64) / (JUMP_HIGH - JUMP_LOW) as f64).clamp(0.0, 1.0);
                let want = PRIOR_WEIGHT as f64 * (1.0 - t);
                let i = n * h * w + y as usize * w + x as usize;
                assert!((got[i] as f64 - want).abs() < 1e-6, "pixel {i}: weight {} against {want} (jump {})", got[i], hi - lo);
                ramped += (t > 0.0 && t < 1.0) as usize;
                gone += (t == 1.0) as usize;
            }
        }
    }
    assert!(ramped > 0 && gone > 0, "the disparities crossed the ramp at {ramped} and passed it at {gone} pixels");
    let flat = prior_weight(&Tensor::full(&dev, &[1, 1, 3, 4], 12.5).unwrap()).unwrap().to_vec().unwrap();
    assert!(flat.iter().all(|&v| v == PRIOR_WEIGHT), "a flat disparity: {flat:?}");
}

/// A pair taller than its strips (what a device's binding limit forces on full-size pairs)
/// runs the step strip by strip: each strip's rows with their context, put back in order. From
/// 10 everywhere it still lands within 0.15 px of a known 10.3 px shift, row after row, and off
/// the strips' borders it is the one-pass step.
#[test]
fn the_matching_step_runs_in_strips_where_the_pair_is_taller_than_they_are() {
    use geostereo::models::stereo::subpixel;
    use geostereo::Tensor;
    let dev = device();
    let (h, w, shift) = (150, 80, 10.3f32);
    let (l, r) = shifted_pair(h, w, shift);
    let t = |d: &[f32], c| Tensor::from_slice(&dev, d, &[1, c, h, w]).unwrap();
    let start = t(&vec![10.0; h * w], 1);
    let max_rows = 2 * subpixel::STRIP_OVERLAP + 20;
    let strips = subpixel::refine_in_strips(&t(&l, 3), &t(&r, 3), &start, 64.0, max_rows).unwrap();
    assert_eq!(strips.shape(), &[1, 1, h, w]);
    let strips = strips.to_vec().unwrap();
    for y in (0..h).step_by(10) {
        let row = &strips[y * w + 16..y * w + w - 8];
        let err = row.iter().map(|d| (d - shift).abs()).sum::<f32>() / row.len() as f32;
        assert!(err < 0.15, "row {y}: mean error {err} px from {shift}");
    }
    let whole = subpixel::refine(&t(&l, 3), &t(&r, 3), &start, 64.0).unwrap().to_vec().unwrap();
    let close = strips.iter().zip(&whole).filter(|(a, b)| (*a - *b).abs() <= 0.05).count();
    assert!(close as f32 > 0.95 * (h * w) as f32, "only {close} of {} pixels as the one-pass step", h * w);
}

/// The matching step compares census bit strings, which depend on the order of intensities
/// only: a right view under another gain, offset and gamma (any increasing map, as between two
/// real cameras) gives the same disparity, where absolute differences would be thrown off.
#[test]
fn the_matching_step_ignores_gain_and_gamma_of_the_right_view() {
    use geostereo::models::stereo::subpixel;
    use geostereo::Tensor;
    let dev = device();
    let (h, w) = (20, 64);
    let mut rnd = uniform(9);
    // A random texture and its copy shifted by 6 px; the grey of a pixel is the mean of its channels, so
    // the three channels are equal (a grey image) and the map applies to the grey itself.
    let tex: Vec<f32> = (0..h * (w + 8)).map(|_| 0.1 + 0.8 * rnd()).collect();
    let img = |off: usize, f: &dyn Fn(f32) -> f32| -> Vec<f32> {
        let plane: Vec<f32> = (0..h * w).map(|i| f(tex[(i / w) * (w + 8) + i % w + off])).collect();
        plane.iter().chain(&plane).chain(&plane).copied().collect()
    };
    // Left pixel u shows tex(u) and the right view's pixel u - 6 shows the same.
    let (l, r) = (img(0, &|v| v), img(6, &|v| v));
    let r_other = img(6, &|v| 0.05 + 0.6 * v.powf(2.2));
    let t = |d: &[f32], c| Tensor::from_slice(&dev, d, &[1, c, h, w]).unwrap();
    let start = t(&vec![7.4; h * w], 1);
    let same = subpixel::refine(&t(&l, 3), &t(&r, 3), &start, 64.0).unwrap().to_vec().unwrap();
    let other = subpixel::refine(&t(&l, 3), &t(&r_other, 3), &start, 64.0).unwrap().to_vec().unwrap();
    assert_eq!(same, other, "the disparity changed with the right view's gain and gamma");
    let inner: Vec<f32> = (0..h * w).filter(|i| (12..w - 4).contains(&(i % w))).map(|i| same[i]).collect();
    let err = inner.iter().map(|d| (d - 6.0).abs()).sum::<f32>() / inner.len() as f32;
    assert!(err < 0.25, "mean error {err} px from the true 6 px (started 1.4 off)");
}

/// predict's default disparity is the sub-pixel step on the stereo branch's (the composition, bit
/// for bit), and N_init is D2N of it (the f64 reference), not of the branch's own.
#[test]
fn predict_applies_the_subpixel_step_after_the_stereo_branch() {
    use geostereo::{GeoStereo, Options, Tensor};
    let dev = device();
    let (h, w) = (64, 128);
    let p = synthetic::plane_and_box(h, w, 40.0, 23);
    let im = |data: &[f32]| FloatImage { channels: 3, height: h, width: w, data: data.to_vec() };
    let (l, r) = (im(&p.left), im(&p.right));
    let model = GeoStereo::load_on(&dev, geostereo::pipeline::BUNDLED).unwrap();
    let raw = Options { stereo_only: true, subpixel: false, ..Default::default() };
    let (before, after) =
        (model.predict(&l, &r, &raw).unwrap(), model.predict(&l, &r, &Options { subpixel: true, ..raw.clone() }).unwrap());
    let t = |d: &[f32], c| Tensor::from_slice(&dev, d, &[1, c, h, w]).unwrap();
    let want = geostereo::models::stereo::subpixel::refine(&t(&p.left, 3), &t(&p.right, 3), &t(&before.disparity.data, 1), before.max_disp)
        .unwrap()
        .to_vec()
        .unwrap();
    assert_eq!(after.disparity.data, want);
    assert_ne!(after.disparity.data, before.disparity.data);
    for (p, what) in [(&before, "without the step"), (&after, "with the step")] {
        // Stereo only: D2N over the branch's range, without the normal branch's headroom.
        let want = reference_d2n(&p.disparity.data, h, w, p.max_disp as f64);
        let worst = p.normals_init.data.iter().zip(&want).map(|(g, w)| (*g as f64 - w).abs()).fold(0.0, f64::max);
        assert!(worst < 1e-4, "{what}: N_init differs from D2N of the disparity by {worst}");
    }
    assert!(Options::default().subpixel, "on by default");
}

/// predict's planar gate: the plane fits' normals where the fit residual is at most
/// `PLANAR_RESIDUAL[0]`, the branch's from `PLANAR_RESIDUAL[1]` on, and in between the normalized
/// mix whose weight falls linearly (half way: the bisector of the two).
#[test]
fn the_upsampled_normals_take_the_plane_fits_where_the_disparity_is_planar() {
    let dev = device();
    let [lo, hi] = geostereo::pipeline::PLANAR_RESIDUAL;
    let residuals = [0.0, lo, 0.5 * (lo + hi), hi, 2.0 * hi];
    let m = residuals.len();
    let (n, p) = ([0.0f32, 0.6, -0.8], [0.6f32, 0.0, -0.8]);
    let planar = |v: [f32; 3]| (0..3).flat_map(|c| std::iter::repeat_n(v[c], m)).collect::<Vec<f32>>();
    let branch = geostereo::Tensor::from_slice(&dev, &planar(n), &[1, 3, 1, m]).unwrap();
    let fits = geostereo::ops::stereo::coupling::PlaneFits {
        normals: geostereo::Tensor::from_slice(&dev, &planar(p), &[1, 3, 1, m]).unwrap(),
        residual: geostereo::Tensor::from_slice(&dev, &residuals, &[1, 1, 1, m]).unwrap(),
    };
    let got = geostereo::pipeline::trust_planar(&branch, &fits).unwrap().to_vec().unwrap();
    let px = |i: usize| [got[i], got[m + i], got[2 * m + i]];
    let half = {
        let s = [0.5 * (n[0] + p[0]), 0.5 * (n[1] + p[1]), 0.5 * (n[2] + p[2])];
        let l = s.iter().map(|x| x * x).sum::<f32>().sqrt();
        s.map(|x| x / l)
    };
    for (i, want) in [p, p, half, n, n].iter().enumerate() {
        let e = (0..3).map(|c| (px(i)[c] - want[c]).abs()).fold(0.0, f32::max);
        assert!(e < 1e-6, "residual {}: {:?}, want {want:?}", residuals[i], px(i));
    }
}

/// The fusion at `PLANE_FUSION_SCALE` (GEOSTEREO_PLANE_FUSION's rule before the planar gate; the
/// op's formula is checked against PyTorch and the f64 reference in tests/kernels.rs): where the
/// branch's normals and the plane fits agree it gives
/// the plane fits, where they are orthogonal the branch's normals, and in between a direction
/// between the two, nearer the plane fits the closer they agree.
#[test]
fn the_upsampled_normals_take_the_plane_fits_where_they_agree() {
    let dev = device();
    let unit = |v: [f32; 3]| {
        let n = v.iter().map(|x| x * x).sum::<f32>().sqrt();
        v.map(|x| x / n)
    };
    // In f64 and through atan2 (acos loses precision at small angles).
    let angle = |a: &[f32; 3], b: &[f32; 3]| {
        let (a, b) = (a.map(|x| x as f64), b.map(|x| x as f64));
        let dot: f64 = (0..3).map(|c| a[c] * b[c]).sum();
        let cross = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
        (cross.iter().map(|v| v * v).sum::<f64>().sqrt().atan2(dot).to_degrees()) as f32
    };
    let n = unit([0.1, -0.2, -1.0]);
    // Plane fits turned 0, 5, 10, 20 and 90 degrees about x from the branch's normal.
    let tilts = [0.0f32, 5.0, 10.0, 20.0, 90.0];
    let planes: Vec<[f32; 3]> = tilts
        .iter()
        .map(|t| {
            let (s, c) = t.to_radians().sin_cos();
            [n[0], c * n[1] - s * n[2], s * n[1] + c * n[2]]
        })
        .collect();
    let planar = |v: &[[f32; 3]]| (0..3).flat_map(|c| v.iter().map(move |x| x[c])).collect::<Vec<f32>>();
    let m = tilts.len();
    let branch = geostereo::Tensor::from_slice(&dev, &planar(&vec![n; m]), &[1, 3, 1, m]).unwrap();
    let plane = geostereo::Tensor::from_slice(&dev, &planar(&planes), &[1, 3, 1, m]).unwrap();
    let got = branch.fuse_plane_fits(&plane, geostereo::pipeline::PLANE_FUSION_SCALE, 1e-6).unwrap().to_vec().unwrap();
    let px = |i: usize| [got[i], got[m + i], got[2 * m + i]];
    assert!(angle(&px(0), &planes[0]) < 1e-3, "agreeing normals changed");
    assert!(angle(&px(4), &n) < 1e-3, "orthogonal plane fits leaked in: {:?}", px(4));
    let mut share = f32::INFINITY;
    for (i, pl) in planes.iter().enumerate().take(4).skip(1) {
        let (to_plane, to_branch, apart) = (angle(&px(i), pl), angle(&px(i), &n), angle(pl, &n));
        assert!((to_plane + to_branch - apart).abs() < 1e-3, "pixel {i} is not between the two");
        // The plane fits' share of the way shrinks as the two part.
        let s = to_branch / apart;
        assert!(s < share, "pixel {i}: the plane fits' share {s} did not fall from {share}");
        share = s;
    }
    // ~10 degrees is where the say passes (w = exp(-(angle / 10)^2)): mostly the plane fits at 5,
    // mostly the branch at 20.
    assert!(angle(&px(1), &planes[1]) < 0.3 * angle(&planes[1], &n), "5 degrees apart: the plane fits should win");
    assert!(angle(&px(3), &n) < 0.1 * angle(&planes[3], &n), "20 degrees apart: the branch should win");
}

/// Predict's textureless smoothing sees the pair as given, not its padding: on a size that the
/// model pads (45 x 70), predict's normals are `smooth_textureless` of its normals without the
/// smoothing, on the unpadded left view. (On the padded view the replicated rows and columns
/// would lower the noise estimate and enter the box means.)
#[test]
fn predict_smooths_textureless_normals_on_the_unpadded_pair() {
    use geostereo::{GeoStereo, Options, Tensor};
    let dev = device();
    let (h, w) = (45, 70);
    let p = synthetic::plane_and_box(h, w, 20.0, 5);
    // A darker, noisier copy, so that the confidence is neither 0 nor 1 everywhere.
    let mut u = uniform(9);
    let mut dim = |d: &[f32]| FloatImage { channels: 3, height: h, width: w, data: d.iter().map(|v| 0.2 * v + 0.02 * u()).collect() };
    let (l, r) = (dim(&p.left), dim(&p.right));
    let model = GeoStereo::load_on(&dev, geostereo::pipeline::BUNDLED).unwrap();
    let on = model.predict(&l, &r, &Options::default()).unwrap();
    let off = model.predict(&l, &r, &Options { smooth_textureless: false, ..Default::default() }).unwrap();
    let t = |d: &[f32]| Tensor::from_slice(&dev, d, &[1, 3, h, w]).unwrap();
    let c = geostereo::models::textureless::texture_confidence(&t(&l.data)).unwrap().to_vec().unwrap();
    assert!(c.iter().any(|&v| v < 0.99) && c.iter().any(|&v| v > 0.01), "the confidence must vary for the test to mean anything");
    let want = geostereo::models::textureless::smooth_textureless(&t(&l.data), &t(&off.normals.data), None).unwrap().to_vec().unwrap();
    assert_eq!(off.disparity.data, on.disparity.data);
    let worst = want.iter().zip(&on.normals.data).map(|(a, b)| (a - b).abs()).fold(0.0f32, f32::max);
    assert!(worst < 1e-6, "predict's normals differ from the smoothing of the unpadded pair by {worst}");
}
