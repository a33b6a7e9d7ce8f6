//! `geostereo`: info (adapter, limits, features), kernel (run one op on safetensors files),
//! module (a diffusers-compatible U-Net, VAE or scheduler step), weights (the tensor list of a
//! stereo branch).
use geostereo::cli::runner;
use geostereo::io::safetensors as st;
use geostereo::{Device, Error};
use std::collections::BTreeMap;
use std::io::Write;
use std::process::ExitCode;

const USAGE: &str = "usage:
  geostereo info [--json]
  geostereo kernel --list
  geostereo kernel OP --in in.safetensors --out out.safetensors [--attr KEY=VALUE ...] [--grad-out g.safetensors]
  geostereo predict --left L.png --right R.png [--weights W] [--intrinsics K.txt|calib.txt] [--out DIR] [--z-far METRES] [--ascii] [--overview]
                    [--normal-steps N [--normal-seed S]] [--normal-downscale auto|1|2|4|8] [--max-disp PX] [--stereo-only]
      --max-disp beyond the stereo branch's range runs it on the pair downscaled by a power of 2 (at most 8);
      the normal branch predicts in one deterministic step; --normal-steps N samples the paper's DDIM over N steps from noise seeded by S;
      it runs on the pair downscaled by --normal-downscale (auto: to a larger side <= 400 px), its normals upsampled back
      disparity.pfm/.png, normals.pfm/.png (the normal branch of W's folder when it has one; normals_init.* = N_init),
      and with intrinsics depth.pfm and points.ply (bundled model by default); --overview: overview.png (left | disparity | normals | N_init)
  geostereo eval --data DIR|synthetic:N[:KIND] [--weights W] [--stereo-only] [--normal-downscale auto|1|2|4|8] [--max-disp PX] [--json] [--out DIR]
      EPE, D1, bad-2 (all / non-occluded) on Middlebury or KITTI folders or generated scenes (rendered up to --max-disp);
      --out DIR: per-scene error maps (disparity error, D1 outliers, normal angular errors) and summary.txt / summary.json
  geostereo synth --out DIR --count N [--kind scenes|easy|hard|dense|plane-box] [--height 256] [--width 384] [--max-disp 64] [--seed 0]
      writes N generated scenes (Middlebury layout plus normals0.pfm) for eval and other tools
  geostereo train --config train.json [--out DIR] [--resume]
      trains a stereo branch on seeded synthetic pairs; checkpoint.safetensors, stereo.safetensors, train.log in DIR
  geostereo module unet|vae-encode|vae-decode|tiny-vae-encode|tiny-vae-decode --model DIR --in in.safetensors --out out.safetensors [--tile N]
  geostereo module ddim --config scheduler_config.json --in in.safetensors --out out.safetensors [--steps N]
      runs one diffusers-compatible module (inputs and outputs named as diffusers' arguments)
  geostereo weights (--branch light|foundation --size tiny|small | --config FILE) [--config-out FILE]
      lists the tensors (name, shape, dtype) of a stereo branch's weights file";

/// A user mistake (exit 2) or an engine/device failure (exit 1).
enum Fail {
    Usage(String),
    Engine(Error),
}

impl From<Error> for Fail {
    fn from(e: Error) -> Fail {
        match e {
            Error::Device(_) => Fail::Engine(e),
            other => Fail::Usage(other.to_string()),
        }
    }
}

fn json_str(s: &str) -> String {
    let mut o = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => o += "\\\"",
            '\\' => o += "\\\\",
            '\n' => o += "\\n",
            c if (c as u32) < 0x20 => o += &format!("\\u{:04x}", c as u32),
            c => o.push(c),
        }
    }
    o + "\""
}

fn info(args: &[String]) -> Result<(), Fail> {
    let json = match args {
        [] => false,
        [j] if j == "--json" => true,
        _ => return Err(Fail::Usage(format!("info: unexpected arguments {args:?}\n{USAGE}"))),
    };
    let dev = Device::new()?;
    let r = dev.report();
    if json {
        let limits: Vec<String> = r.limits.iter().map(|(k, v)| format!("{}: {v}", json_str(k))).collect();
        let feats: Vec<String> = r.features.iter().map(|f| json_str(f)).collect();
        println!(
            "{{\"adapter\": {}, \"backend\": {}, \"device_type\": {}, \"driver\": {}, \"driver_info\": {}, \"limits\": {{{}}}, \"features\": [{}]}}",
            json_str(&r.name), json_str(&r.backend), json_str(&r.device_type), json_str(&r.driver), json_str(&r.driver_info),
            limits.join(", "), feats.join(", ")
        );
    } else {
        println!("adapter:     {}", r.name);
        println!("backend:     {}", r.backend);
        println!("device type: {}", r.device_type);
        println!("driver:      {} ({})", r.driver, r.driver_info);
        println!("limits:");
        for (k, v) in &r.limits {
            println!("  {k:<40} {v}");
        }
        println!("features:    {}", if r.features.is_empty() { "-".into() } else { r.features.join(", ") });
    }
    Ok(())
}

fn kernel(args: &[String]) -> Result<(), Fail> {
    if args.first().map(|s| s.as_str()) == Some("--list") {
        print!("{}", runner::list());
        return Ok(());
    }
    let Some(op) = args.first().filter(|a| !a.starts_with("--")) else {
        return Err(Fail::Usage(format!("kernel: missing OP\n{USAGE}")));
    };
    let (mut input, mut output, mut grad) = (None, None, None);
    let mut attrs = BTreeMap::new();
    let mut it = args[1..].iter();
    while let Some(flag) = it.next() {
        let mut val = || it.next().cloned().ok_or_else(|| Fail::Usage(format!("kernel: {flag} needs a value")));
        match flag.as_str() {
            "--in" => input = Some(val()?),
            "--out" => output = Some(val()?),
            "--grad-out" => grad = Some(val()?),
            "--attr" => {
                let kv = val()?;
                let (k, v) = kv.split_once('=').ok_or_else(|| Fail::Usage(format!("kernel: --attr {kv} is not KEY=VALUE")))?;
                attrs.insert(k.to_string(), v.to_string());
            }
            other => return Err(Fail::Usage(format!("kernel: unknown flag {other}\n{USAGE}"))),
        }
    }
    let input = input.ok_or_else(|| Fail::Usage("kernel: --in is required".into()))?;
    let output = output.ok_or_else(|| Fail::Usage("kernel: --out is required".into()))?;
    if runner::find(op).is_none() {
        return Err(Fail::Usage(format!("kernel: unknown op '{op}' (see `geostereo kernel --list`)")));
    }
    let (ins, _) = st::read(&input)?;
    let g = match &grad {
        Some(path) => {
            let (mut gs, _) = st::read(path)?;
            let out = gs.remove("output").ok_or_else(|| Fail::Usage(format!("{path}: no tensor named 'output'")))?;
            if let Some(extra) = gs.keys().next() {
                return Err(Fail::Usage(format!("{path}: unexpected tensor '{extra}' (only 'output')")));
            }
            Some(out)
        }
        None => None,
    };
    let dev = Device::new()?;
    let result = runner::run_op(&dev, op, &ins, &attrs, g.as_ref())?;
    st::write(&output, &result, None)?;
    Ok(())
}

/// `--normal-downscale auto|1|2|4|8`: None is auto.
fn downscale(cmd: &str, v: &str) -> Result<Option<usize>, Fail> {
    match v {
        "auto" => Ok(None),
        _ => v
            .parse::<usize>()
            .ok()
            .filter(|k| [1, 2, 4, 8].contains(k))
            .map(Some)
            .ok_or_else(|| Fail::Usage(format!("{cmd}: --normal-downscale {v} is not auto, 1, 2, 4 or 8"))),
    }
}

/// `--max-disp N`: a positive number of pixels.
fn max_disp(cmd: &str, v: &str) -> Result<usize, Fail> {
    v.parse::<usize>().ok().filter(|n| *n > 0).ok_or_else(|| Fail::Usage(format!("{cmd}: --max-disp {v} is not a positive integer")))
}

fn predict(args: &[String]) -> Result<(), Fail> {
    use geostereo::cli::predict::{self, PredictArgs};
    let mut a = PredictArgs {
        left: "".into(),
        right: "".into(),
        weights: None,
        intrinsics: None,
        out: "out".into(),
        ascii_ply: false,
        overview: false,
        options: Default::default(),
    };
    let (mut steps, mut seed) = (None, None);
    let (mut left, mut right) = (None, None);
    let mut it = args.iter();
    while let Some(flag) = it.next() {
        if flag == "--stereo-only" {
            a.options.stereo_only = true;
            continue;
        }
        if flag == "--ascii" {
            a.ascii_ply = true;
            continue;
        }
        if flag == "--overview" {
            a.overview = true;
            continue;
        }
        let v = it.next().cloned().ok_or_else(|| Fail::Usage(format!("predict: {flag} needs a value")))?;
        match flag.as_str() {
            "--left" => left = Some(v),
            "--right" => right = Some(v),
            "--weights" => a.weights = Some(v.into()),
            "--intrinsics" => a.intrinsics = Some(v.into()),
            "--normal-steps" => {
                steps = Some(
                    v.parse::<usize>()
                        .ok()
                        .filter(|n| *n > 0)
                        .ok_or_else(|| Fail::Usage(format!("predict: --normal-steps {v} is not a positive integer")))?,
                )
            }
            "--normal-downscale" => a.options.normal_downscale = downscale("predict", &v)?,
            "--max-disp" => a.options.max_disp = Some(max_disp("predict", &v)?),
            "--normal-seed" => {
                seed = Some(v.parse::<u64>().map_err(|_| Fail::Usage(format!("predict: --normal-seed {v} is not a non-negative integer")))?)
            }
            "--out" => a.out = v.into(),
            "--z-far" => {
                a.options.z_far = v
                    .parse()
                    .ok()
                    .filter(|z: &f32| *z > 0.0)
                    .ok_or_else(|| Fail::Usage(format!("predict: --z-far {v} is not a positive number")))?
            }
            other => return Err(Fail::Usage(format!("predict: unknown flag {other}\n{USAGE}"))),
        }
    }
    a.options.sampling = match (steps, seed) {
        (Some(steps), seed) => predict::Sampling::Ddim { steps, seed: seed.unwrap_or(predict::NOISE_SEED) },
        (None, Some(_)) => {
            return Err(Fail::Usage("predict: --normal-seed needs --normal-steps (the default one-step mode uses no noise)".into()))
        }
        (None, None) => predict::Sampling::OneStep,
    };
    a.left = left.ok_or_else(|| Fail::Usage("predict: --left is required".into()))?.into();
    a.right = right.ok_or_else(|| Fail::Usage("predict: --right is required".into()))?.into();
    let dev = Device::new()?;
    let r = predict::predict(&dev, &a)?;
    for (stage, s) in &r.stages {
        println!("{stage:<28} {:>8.3} s", s);
    }
    for f in &r.files {
        println!("wrote {}", f.display());
    }
    Ok(())
}

fn eval(args: &[String]) -> Result<(), Fail> {
    use geostereo::cli::eval;
    let mut a = eval::EvalArgs::default();
    let mut as_json = false;
    let mut it = args.iter();
    while let Some(flag) = it.next() {
        if flag == "--stereo-only" {
            a.stereo_only = true;
            continue;
        }
        if flag == "--json" {
            as_json = true;
            continue;
        }
        let v = it.next().cloned().ok_or_else(|| Fail::Usage(format!("eval: {flag} needs a value")))?;
        match flag.as_str() {
            "--data" => a.data = v,
            "--weights" => a.weights = Some(v.into()),
            "--normal-downscale" => a.normal_downscale = downscale("eval", &v)?,
            "--max-disp" => a.max_disp = Some(max_disp("eval", &v)?),
            "--out" => a.out = Some(v.into()),
            other => return Err(Fail::Usage(format!("eval: unknown flag {other}\n{USAGE}"))),
        }
    }
    if a.data.is_empty() {
        return Err(Fail::Usage("eval: --data is required".into()));
    }
    let dev = Device::new()?;
    let r = eval::eval(&dev, &a)?;
    print!("{}", if as_json { eval::json(&r) + "\n" } else { eval::table(&r) });
    Ok(())
}

fn synth(args: &[String]) -> Result<(), Fail> {
    let (mut out, mut count, mut h, mut w, mut md, mut seed) = (None, None, 256usize, 384usize, 64usize, 0u64);
    let mut gen = geostereo::data::scene::Generator::named("scenes").expect("a named generator");
    let mut it = args.iter();
    while let Some(flag) = it.next() {
        let v = it.next().cloned().ok_or_else(|| Fail::Usage(format!("synth: {flag} needs a value")))?;
        let num = || v.parse::<u64>().map_err(|_| Fail::Usage(format!("synth: {flag} {v} is not a non-negative integer")));
        match flag.as_str() {
            "--out" => out = Some(v.clone()),
            "--count" => count = Some(num()? as usize),
            "--height" => h = num()? as usize,
            "--width" => w = num()? as usize,
            "--max-disp" => md = num()? as usize,
            "--seed" => seed = num()?,
            "--kind" => {
                gen = geostereo::data::scene::Generator::named(&v).ok_or_else(|| {
                    Fail::Usage(format!("synth: unknown kind {v} (kinds: {})", geostereo::data::scene::Generator::NAMES.join(", ")))
                })?
            }
            other => return Err(Fail::Usage(format!("synth: unknown flag {other}\n{USAGE}"))),
        }
    }
    let out = out.ok_or_else(|| Fail::Usage("synth: --out is required".into()))?;
    let count = count.ok_or_else(|| Fail::Usage("synth: --count is required".into()))?;
    if h < 8 || w < 8 || md < 8 {
        return Err(Fail::Usage("synth: height, width and max-disp must be at least 8".into()));
    }
    geostereo::data::write::write_synthetic(std::path::Path::new(&out), &gen, count, h, w, md as f32, seed)?;
    println!("wrote {count} scenes to {out}");
    Ok(())
}

fn train(args: &[String]) -> Result<(), Fail> {
    let mut a = geostereo::train::TrainArgs { config: "".into(), out: "train-out".into(), resume: false };
    let mut config = None;
    let mut it = args.iter();
    while let Some(flag) = it.next() {
        if flag == "--resume" {
            a.resume = true;
            continue;
        }
        let v = it.next().cloned().ok_or_else(|| Fail::Usage(format!("train: {flag} needs a value")))?;
        match flag.as_str() {
            "--config" => config = Some(v),
            "--out" => a.out = v.into(),
            other => return Err(Fail::Usage(format!("train: unknown flag {other}\n{USAGE}"))),
        }
    }
    a.config = config.ok_or_else(|| Fail::Usage("train: --config is required".into()))?.into();
    let dev = Device::new()?;
    geostereo::train::train(&dev, &a)?;
    Ok(())
}

fn module(args: &[String]) -> Result<(), Fail> {
    use geostereo::cli::module;
    let Some(name) = args.first().filter(|a| !a.starts_with("--")) else {
        return Err(Fail::Usage(format!("module: missing the module name\n{USAGE}")));
    };
    if !module::MODULES.contains(&name.as_str()) {
        return Err(Fail::Usage(format!("module: unknown module '{name}' (modules: {})", module::MODULES.join(", "))));
    }
    let (mut model, mut input, mut output) = (None, None, None);
    let mut opt = module::Options::default();
    let mut it = args[1..].iter();
    while let Some(flag) = it.next() {
        let mut val = || it.next().cloned().ok_or_else(|| Fail::Usage(format!("module: {flag} needs a value")));
        match flag.as_str() {
            "--model" | "--config" => model = Some(val()?),
            "--in" => input = Some(val()?),
            "--out" => output = Some(val()?),
            "--steps" | "--tile" => {
                let v = val()?;
                let n = v
                    .parse::<usize>()
                    .ok()
                    .filter(|n| *n > 0)
                    .ok_or_else(|| Fail::Usage(format!("module: {flag} {v} is not a positive integer")))?;
                if flag == "--steps" {
                    opt.steps = Some(n);
                } else {
                    opt.tile = Some(n);
                }
            }
            other => return Err(Fail::Usage(format!("module: unknown flag {other}\n{USAGE}"))),
        }
    }
    let want = if name == "ddim" { "--config" } else { "--model" };
    let model = model.ok_or_else(|| Fail::Usage(format!("module: {want} is required")))?;
    let input = input.ok_or_else(|| Fail::Usage("module: --in is required".into()))?;
    let output = output.ok_or_else(|| Fail::Usage("module: --out is required".into()))?;
    let (ins, _) = st::read(&input)?;
    let dev = Device::new()?;
    let result = module::run(&dev, name, std::path::Path::new(&model), &ins, opt)?;
    st::write(&output, &result, None)?;
    Ok(())
}

fn weights(args: &[String]) -> Result<(), Fail> {
    use geostereo::models::stereo::{StereoBranch, StereoConfig};
    let (mut branch, mut size, mut config, mut config_out) = (None, None, None, None);
    let mut it = args.iter();
    while let Some(flag) = it.next() {
        let mut val = || it.next().cloned().ok_or_else(|| Fail::Usage(format!("weights: {flag} needs a value")));
        match flag.as_str() {
            "--branch" => branch = Some(val()?),
            "--size" => size = Some(val()?),
            "--config" => config = Some(val()?),
            "--config-out" => config_out = Some(val()?),
            other => return Err(Fail::Usage(format!("weights: unknown flag {other}\n{USAGE}"))),
        }
    }
    let cfg = match (config, branch, size) {
        (Some(path), None, None) => {
            let text = std::fs::read_to_string(&path).map_err(|e| Fail::Usage(format!("{path}: {e}")))?;
            StereoConfig::from_json(&path, &text)?
        }
        (None, Some(b), Some(s)) => StereoConfig::named(&b, &s)?,
        _ => return Err(Fail::Usage(format!("weights: give --config FILE, or --branch and --size\n{USAGE}"))),
    };
    if let Some(path) = config_out {
        st::write_atomic(std::path::Path::new(&path), (cfg.to_json() + "\n").as_bytes())?;
    }
    print!("{}", StereoBranch::new(&cfg).listing());
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    // `geostereo CMD --help` (or -h) anywhere: the usage, on stdout, exit 0 (the flag parsers
    // would read it as a flag missing its value).
    if args.len() > 1 && args[1..].iter().any(|a| a == "--help" || a == "-h") {
        let cmd = format!("geostereo {}", args[0]);
        let lines: Vec<&str> = USAGE.lines().skip_while(|l| !l.trim_start().starts_with(&cmd)).collect();
        let mut shown: Vec<&str> = lines.iter().take(1).copied().collect();
        shown.extend(lines.iter().skip(1).take_while(|l| !l.trim_start().starts_with("geostereo ")));
        let text = if shown.is_empty() { USAGE.to_string() } else { format!("usage:\n{}", shown.join("\n")) };
        let _ = writeln!(std::io::stdout(), "{text}"); // a closed pipe (| head) is not an error
        return ExitCode::SUCCESS;
    }
    let r = match args.first().map(|s| s.as_str()) {
        Some("info") => info(&args[1..]),
        Some("kernel") => kernel(&args[1..]),
        Some("weights") => weights(&args[1..]),
        Some("module") => module(&args[1..]),
        Some("predict") => predict(&args[1..]),
        Some("train") => train(&args[1..]),
        Some("eval") => eval(&args[1..]),
        Some("synth") => synth(&args[1..]),
        Some("--help") | Some("-h") | Some("help") => {
            println!("{USAGE}");
            Ok(())
        }
        _ => Err(Fail::Usage(USAGE.into())),
    };
    match r {
        Ok(()) => ExitCode::SUCCESS,
        Err(Fail::Usage(m)) => {
            eprintln!("error: {m}");
            ExitCode::from(2)
        }
        Err(Fail::Engine(e)) => {
            eprintln!("error: {e}");
            ExitCode::from(1)
        }
    }
}
