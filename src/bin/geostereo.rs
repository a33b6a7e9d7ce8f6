//! `geostereo`: the command-line tool. Each subcommand reads its files, calls the library and
//! writes its outputs; parsing is clap's (typed values, `--help` everywhere), and every error is
//! one line on stderr: exit 2 for a user's mistake, 1 for an engine or device failure.
use clap::builder::{PossibleValuesParser, TypedValueParser};
use clap::{Args, Parser, Subcommand};
use geostereo::cli::{eval, module, predict as predict_cli};
use geostereo::data::scene::Generator;
use geostereo::io::safetensors as st;
use geostereo::ops::registry;
use geostereo::{Device, Error};
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(name = "geostereo", version, about = "GeoStereo: stereo disparity, surface normals, depth and point clouds on wgpu")]
struct Cli {
    #[command(subcommand)]
    cmd: Cmd,
}

#[derive(Subcommand)]
enum Cmd {
    /// Prints the adapter, its backend, limits and features.
    Info {
        /// As one JSON object.
        #[arg(long)]
        json: bool,
    },
    /// Runs one kernel (forward, and backward with --grad-out) on tensors in a safetensors file.
    Kernel(KernelCmd),
    /// Predicts disparity, normals, depth and a point cloud from a rectified stereo pair.
    Predict(PredictCmd),
    /// EPE, D1 and bad-2 (all / non-occluded) and normal angular errors on a dataset.
    Eval(EvalCmd),
    /// Writes generated scenes (Middlebury layout plus normals0.pfm) for eval and other tools.
    Synth(SynthCmd),
    /// Trains a model stage from a JSON config (checkpoint.safetensors, train.log and the model in --out).
    Train(TrainCmd),
    /// Runs one diffusers-compatible module (inputs and outputs named as diffusers' arguments).
    Module(ModuleCmd),
    /// Lists the tensors (name, shape, dtype) of a stereo branch's weights file.
    Weights(WeightsCmd),
}

#[derive(Args)]
struct KernelCmd {
    /// The op, with PyTorch's name (see --list).
    #[arg(required_unless_present = "list")]
    op: Option<String>,
    /// Lists every op with its inputs and attributes.
    #[arg(long, exclusive = true)]
    list: bool,
    /// Input tensors, named as PyTorch's arguments (input, other, weight, ...).
    #[arg(long = "in", value_name = "FILE", required_unless_present = "list")]
    input: Option<PathBuf>,
    /// Where the outputs go (`output`, and the gradients `grad_<input>` with --grad-out).
    #[arg(long, value_name = "FILE", required_unless_present = "list")]
    out: Option<PathBuf>,
    /// A keyword argument, as PyTorch spells it (dim=1, stride=2,2, ...).
    #[arg(long = "attr", value_name = "KEY=VALUE", value_parser = key_value)]
    attrs: Vec<(String, String)>,
    /// The gradient of the output (one tensor named `output`): runs the backward pass too.
    #[arg(long, value_name = "FILE")]
    grad_out: Option<PathBuf>,
}

/// The normal branch's and the stereo branch's options shared by predict and eval.
#[derive(Args)]
struct ModelOpts {
    /// A model folder, a stereo weights file or a training checkpoint (default: the bundled model).
    #[arg(long, value_name = "PATH")]
    weights: Option<PathBuf>,
    /// The stereo branch alone (normals: N_init, the normals of the disparity).
    #[arg(long)]
    stereo_only: bool,
    /// The normal branch runs on the pair downscaled by this factor (auto: to a larger side <= 200 px),
    /// its normals upsampled back.
    #[arg(long, value_name = "auto|1|2|4|8", default_value = "auto", value_parser = downscale)]
    normal_downscale: Downscale,
    /// The largest disparity; beyond the stereo branch's range the pair is downscaled by a power of 2 (at most 8).
    #[arg(long, value_name = "PX", value_parser = positive)]
    max_disp: Option<usize>,
    /// The light branch's D_init over R candidates either side of the most likely one (0: all of
    /// them; default: the weights' config).
    #[arg(long, value_name = "R")]
    argmin_radius: Option<usize>,
    /// The left-right consistency check: the stereo branch also runs on the mirrored pair, and
    /// pixels whose disparity differs from the right view's by more than PX (default 3) take the
    /// smaller of the consistent disparities beside them in their row (twice the stereo time).
    #[arg(long, value_name = "PX", num_args = 0..=1, default_missing_value = "3", value_parser = non_negative)]
    lr_check: Option<f32>,
    /// The stereo branch's disparity as it comes, without the matching step (census costs and SGM
    /// over the whole range at half size with the branch's disparity as a prior, then within 5 px
    /// of that at full size, the vertex of an equiangular fit, a median).
    #[arg(long)]
    no_subpixel: bool,
    /// The normal branch's normals as they come, also where the left view has no texture above
    /// its noise (by default a wide box mean of them there, weighted by a texture confidence).
    #[arg(long)]
    no_textureless_smoothing: bool,
}

#[derive(Args)]
struct PredictCmd {
    /// The left image (PNG 8/16 bit or JPEG; grey and RGBA are read as RGB).
    #[arg(long, value_name = "FILE")]
    left: PathBuf,
    /// The right image, the same size as the left.
    #[arg(long, value_name = "FILE")]
    right: PathBuf,
    /// Camera intrinsics (K.txt or Middlebury's calib.txt): adds depth.pfm and points.ply.
    #[arg(long, value_name = "FILE")]
    intrinsics: Option<PathBuf>,
    /// The output folder: disparity.pfm/.png, normals.pfm/.png, normals_init.pfm/.png, normals_plane.pfm/.png (plane fits of the disparity), depth.pfm, points.ply.
    #[arg(long, value_name = "DIR", default_value = "out")]
    out: PathBuf,
    /// Points farther than this are left out of points.ply.
    #[arg(long, value_name = "METRES", value_parser = positive_f32)]
    z_far: Option<f32>,
    /// points.ply as text instead of binary.
    #[arg(long = "ascii")]
    ascii_ply: bool,
    /// Also writes overview.png (left | disparity | normals | N_init).
    #[arg(long)]
    overview: bool,
    /// Samples the paper's DDIM over N steps from seeded noise (default: one deterministic x0 step).
    #[arg(long, value_name = "N", value_parser = positive)]
    normal_steps: Option<usize>,
    /// The noise seed of --normal-steps.
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    normal_seed: Option<u64>,
    #[command(flatten)]
    model: ModelOpts,
}

#[derive(Args)]
struct EvalCmd {
    /// A Middlebury scene folder, a folder of them, a KITTI root (image_2 / image_3), or
    /// synthetic:N[:KIND] for N held-out generated scenes.
    #[arg(long, value_name = "DIR|synthetic:N[:KIND]")]
    data: String,
    /// Prints the summary as JSON.
    #[arg(long)]
    json: bool,
    /// Writes per-scene error maps (disparity error, D1 outliers, normal angular errors) and summary.txt / .json.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    #[command(flatten)]
    model: ModelOpts,
}

#[derive(Args)]
struct SynthCmd {
    /// The output folder (one Middlebury-style folder per scene).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// How many scenes.
    #[arg(long, value_name = "N")]
    count: usize,
    /// The scene generator.
    #[arg(long, default_value = "scenes", value_parser = PossibleValuesParser::new(Generator::NAMES)
        .map(|name| Generator::named(&name).expect("every listed name has a generator")))]
    kind: Generator,
    #[arg(long, default_value_t = 256, value_parser = at_least_8)]
    height: usize,
    #[arg(long, default_value_t = 384, value_parser = at_least_8)]
    width: usize,
    /// The largest disparity rendered, in pixels.
    #[arg(long, value_name = "PX", default_value_t = 64, value_parser = at_least_8)]
    max_disp: usize,
    #[arg(long, default_value_t = 0)]
    seed: u64,
}

#[derive(Args)]
struct TrainCmd {
    /// The training config (JSON; see assets/training/*/train.json).
    #[arg(long, value_name = "FILE")]
    config: PathBuf,
    /// The run folder.
    #[arg(long, value_name = "DIR", default_value = "train-out")]
    out: PathBuf,
    /// Continues from --out's checkpoint.safetensors.
    #[arg(long)]
    resume: bool,
}

#[derive(Args)]
struct ModuleCmd {
    /// The module.
    #[arg(value_parser = PossibleValuesParser::new(module::MODULES))]
    name: String,
    /// The diffusers folder (config.json and weights); for ddim, its scheduler_config.json.
    #[arg(long, visible_alias = "config", value_name = "PATH")]
    model: PathBuf,
    #[arg(long = "in", value_name = "FILE")]
    input: PathBuf,
    #[arg(long, value_name = "FILE")]
    out: PathBuf,
    /// ddim's num_inference_steps when the inputs do not carry it.
    #[arg(long, value_name = "N", value_parser = positive)]
    steps: Option<usize>,
    /// VAE tiling with tiles of N image pixels (diffusers' enable_tiling, overlap 0.25).
    #[arg(long, value_name = "N", value_parser = positive)]
    tile: Option<usize>,
}

#[derive(Args)]
struct WeightsCmd {
    /// A named branch (with --size).
    #[arg(long, requires = "size", conflicts_with = "config", value_parser = ["light", "foundation"])]
    branch: Option<String>,
    #[arg(long, requires = "branch", value_parser = ["tiny", "small"])]
    size: Option<String>,
    /// A stereo config (JSON).
    #[arg(long, value_name = "FILE", required_unless_present = "branch")]
    config: Option<PathBuf>,
    /// Writes the resolved config here.
    #[arg(long, value_name = "FILE")]
    config_out: Option<PathBuf>,
}

/// `--normal-downscale`: None is auto.
#[derive(Clone, Copy)]
struct Downscale(Option<usize>);

fn downscale(v: &str) -> Result<Downscale, String> {
    match v {
        "auto" => Ok(Downscale(None)),
        _ => v.parse().ok().filter(|k| [1, 2, 4, 8].contains(k)).map(|k| Downscale(Some(k))).ok_or_else(|| "not auto, 1, 2, 4 or 8".into()),
    }
}

fn positive(v: &str) -> Result<usize, String> {
    v.parse().ok().filter(|n| *n > 0).ok_or_else(|| "not a positive integer".into())
}

fn at_least_8(v: &str) -> Result<usize, String> {
    v.parse().ok().filter(|n| *n >= 8).ok_or_else(|| "not an integer >= 8".into())
}

fn positive_f32(v: &str) -> Result<f32, String> {
    v.parse().ok().filter(|z: &f32| *z > 0.0 && z.is_finite()).ok_or_else(|| "not a positive number".into())
}

fn non_negative(v: &str) -> Result<f32, String> {
    v.parse().ok().filter(|z: &f32| *z >= 0.0 && z.is_finite()).ok_or_else(|| "not a number >= 0".into())
}

fn key_value(v: &str) -> Result<(String, String), String> {
    v.split_once('=').map(|(k, v)| (k.to_string(), v.to_string())).ok_or_else(|| "not KEY=VALUE".into())
}

/// A user mistake (exit 2) or an engine/device failure (exit 1).
enum Fail {
    Usage(String),
    Engine(Error),
    /// Reported already (by this or another rank of a data-parallel run): exit 1 without a message.
    Quiet,
}

impl From<Error> for Fail {
    fn from(e: Error) -> Fail {
        match e {
            Error::Device(_) | Error::Distributed(_) => Fail::Engine(e),
            other => Fail::Usage(other.to_string()),
        }
    }
}

fn info(json: bool) -> Result<(), Fail> {
    let r = Device::new()?.report();
    if json {
        let limits: serde_json::Map<String, serde_json::Value> = r.limits.iter().map(|(k, v)| (k.to_string(), (*v).into())).collect();
        let o = serde_json::json!({
            "adapter": r.name, "backend": r.backend, "device_type": r.device_type,
            "driver": r.driver, "driver_info": r.driver_info, "limits": limits, "features": r.features,
        });
        println!("{o}");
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

fn kernel(a: KernelCmd) -> Result<(), Fail> {
    if a.list {
        print!("{}", registry::list());
        return Ok(());
    }
    // clap guarantees op, --in and --out without --list.
    let (op, input, output) = (a.op.unwrap_or_default(), a.input.unwrap_or_default(), a.out.unwrap_or_default());
    if registry::find(&op).is_none() {
        return Err(Fail::Usage(format!("kernel: unknown op '{op}' (see `geostereo kernel --list`)")));
    }
    let attrs: BTreeMap<String, String> = a.attrs.into_iter().collect();
    let (ins, _) = st::read(&input)?;
    let g = match &a.grad_out {
        Some(path) => {
            let (mut gs, _) = st::read(path)?;
            let p = path.display();
            let out = gs.remove("output").ok_or_else(|| Fail::Usage(format!("{p}: no tensor named 'output'")))?;
            if let Some(extra) = gs.keys().next() {
                return Err(Fail::Usage(format!("{p}: unexpected tensor '{extra}' (only 'output')")));
            }
            Some(out)
        }
        None => None,
    };
    let dev = Device::new()?;
    let result = registry::run_op(&dev, &op, &ins, &attrs, g.as_ref())?;
    st::write(&output, &result, None)?;
    Ok(())
}

fn predict(a: PredictCmd) -> Result<(), Fail> {
    let sampling = match (a.normal_steps, a.normal_seed) {
        (Some(steps), seed) => predict_cli::Sampling::Ddim { steps, seed: seed.unwrap_or(predict_cli::NOISE_SEED) },
        (None, Some(_)) => {
            return Err(Fail::Usage("predict: --normal-seed needs --normal-steps (the default one-step mode uses no noise)".into()))
        }
        (None, None) => predict_cli::Sampling::OneStep,
    };
    let mut options = geostereo::Options {
        stereo_only: a.model.stereo_only,
        normal_downscale: a.model.normal_downscale.0,
        max_disp: a.model.max_disp,
        lr_check: a.model.lr_check,
        subpixel: !a.model.no_subpixel,
        smooth_textureless: !a.model.no_textureless_smoothing,
        sampling,
        ..Default::default()
    };
    if let Some(z) = a.z_far {
        options.z_far = z;
    }
    let args = predict_cli::PredictArgs {
        left: a.left,
        right: a.right,
        weights: a.model.weights,
        intrinsics: a.intrinsics,
        out: a.out,
        ascii_ply: a.ascii_ply,
        overview: a.overview,
        options,
        argmin_radius: a.model.argmin_radius,
    };
    let t = std::time::Instant::now();
    let dev = Device::new()?;
    let device_s = t.elapsed().as_secs_f64();
    let r = predict_cli::predict(&dev, &args)?;
    println!("{:<28} {device_s:>8.3} s", "open the device");
    for (stage, s) in &r.stages {
        println!("{stage:<28} {s:>8.3} s");
    }
    println!(
        "{:<28} {:>8.3} s ({} pipelines; inside the stages above)",
        "of which kernel compiles",
        dev.pipeline_compile_seconds(),
        dev.pipelines_compiled()
    );
    for f in &r.files {
        println!("wrote {}", f.display());
    }
    Ok(())
}

fn eval(a: EvalCmd) -> Result<(), Fail> {
    let args = eval::EvalArgs {
        data: a.data,
        weights: a.model.weights,
        stereo_only: a.model.stereo_only,
        normal_downscale: a.model.normal_downscale.0,
        max_disp: a.model.max_disp,
        argmin_radius: a.model.argmin_radius,
        lr_check: a.model.lr_check,
        no_subpixel: a.model.no_subpixel,
        no_textureless_smoothing: a.model.no_textureless_smoothing,
        out: a.out,
    };
    let dev = Device::new()?;
    let r = eval::eval(&dev, &args)?;
    print!("{}", if a.json { eval::json(&r) + "\n" } else { eval::table(&r) });
    Ok(())
}

fn synth(a: SynthCmd) -> Result<(), Fail> {
    geostereo::data::write::write_synthetic(&a.out, &a.kind, a.count, a.height, a.width, a.max_disp as f32, a.seed)?;
    println!("wrote {} scenes to {}", a.count, a.out.display());
    Ok(())
}

/// One process, or one rank of `mpirun -n N geostereo train` (each on its node's local-rank-th
/// adapter). A rank's error that the others cannot learn of collectively ends the whole job.
fn train(a: TrainCmd) -> Result<(), Fail> {
    let comm = geostereo::train::dist::Comm::from_env()?;
    let run = || -> Result<(), geostereo::Error> {
        let dev = Device::for_local_rank(comm.local_rank())?;
        geostereo::train::train_on(&dev, &comm, &geostereo::train::TrainArgs { config: a.config, out: a.out, resume: a.resume })
    };
    match run() {
        Err(e) if comm.size() > 1 => match e {
            // Every rank has the collective errors (a failed step, diverged replicas): rank 0
            // reports, and the others wait for that before they exit (mpirun ends the job at the
            // first non-zero exit, which could cut rank 0 off before it wrote the report).
            Error::Distributed(_) => {
                if comm.is_root() {
                    eprintln!("error: {e}");
                }
                comm.barrier();
                Err(Fail::Quiet)
            }
            _ => {
                eprintln!("error: rank {} of {}: {e}", comm.rank(), comm.size());
                comm.abort(1);
                Err(Fail::Quiet)
            }
        },
        r => Ok(r?),
    }
}

fn run_module(a: ModuleCmd) -> Result<(), Fail> {
    let (ins, _) = st::read(&a.input)?;
    let dev = Device::new()?;
    let result = module::run(&dev, &a.name, &a.model, &ins, module::Options { steps: a.steps, tile: a.tile })?;
    st::write(&a.out, &result, None)?;
    Ok(())
}

fn weights(a: WeightsCmd) -> Result<(), Fail> {
    use geostereo::models::stereo::{StereoBranch, StereoConfig};
    let cfg = match (&a.config, &a.branch, &a.size) {
        (Some(path), _, _) => {
            let text = std::fs::read_to_string(path).map_err(|e| Fail::Usage(format!("{}: {e}", path.display())))?;
            StereoConfig::from_json(&path.display().to_string(), &text)?
        }
        (None, Some(b), Some(s)) => StereoConfig::named(b, s)?,
        _ => return Err(Fail::Usage("weights: give --config FILE, or --branch and --size".into())),
    };
    if let Some(path) = &a.config_out {
        st::write_atomic(path, (cfg.to_json() + "\n").as_bytes())?;
    }
    print!("{}", StereoBranch::new(&cfg).listing());
    Ok(())
}

/// clap's usage errors span several lines (the message, the usage, a hint); ours are one line.
fn one_line(e: &clap::Error) -> String {
    let text = e.render().to_string();
    let msg: Vec<&str> = text
        .lines()
        .map(str::trim)
        .take_while(|l| !l.starts_with("Usage:"))
        .filter(|l| !l.is_empty() && !l.starts_with("For more information") && !l.starts_with("tip:"))
        .collect();
    let msg = msg.join(" ");
    let msg = msg.strip_prefix("error: ").unwrap_or(&msg);
    format!("{msg} (see --help)")
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) if !e.use_stderr() => {
            let _ = e.print(); // --help, --version; a closed pipe (| head) is not an error
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            eprintln!("error: {}", one_line(&e));
            return ExitCode::from(2);
        }
    };
    let r = match cli.cmd {
        Cmd::Info { json } => info(json),
        Cmd::Kernel(a) => kernel(a),
        Cmd::Predict(a) => predict(a),
        Cmd::Eval(a) => eval(a),
        Cmd::Synth(a) => synth(a),
        Cmd::Train(a) => train(a),
        Cmd::Module(a) => run_module(a),
        Cmd::Weights(a) => weights(a),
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
        Err(Fail::Quiet) => ExitCode::from(1),
    }
}
