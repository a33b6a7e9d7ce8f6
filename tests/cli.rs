//! The binaries as a user calls them, bad input included: every mistake is one line on stderr,
//! exit code 2, and no output file.
use geostereo::io::safetensors::{self as st, HostTensor};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

fn bin() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_geostereo"));
    c.env("NODEVICE_SELECT", "1");
    c
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("geostereo-cli-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn write(path: &Path, tensors: &[(&str, Vec<usize>, Vec<f32>)]) {
    let m: BTreeMap<String, HostTensor> =
        tensors.iter().map(|(n, s, d)| (n.to_string(), HostTensor { shape: s.clone(), data: d.clone() })).collect();
    st::write(path, &m, None).unwrap();
}

/// Runs the kernel runner; returns (exit code, stderr).
fn kernel(args: &[&str]) -> (i32, String) {
    let out = bin().arg("kernel").args(args).output().unwrap();
    (out.status.code().unwrap(), String::from_utf8_lossy(&out.stderr).into_owned())
}

#[test]
fn info_prints_the_adapter_as_text_and_json() {
    let out = bin().arg("info").output().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("adapter:") && text.contains("max_storage_buffer_binding_size"), "{text}");
    let out = bin().args(["info", "--json"]).output().unwrap();
    let json = String::from_utf8_lossy(&out.stdout);
    assert!(json.trim_start().starts_with('{') && json.trim_end().ends_with('}'), "{json}");
    assert!(json.contains("\"limits\"") && json.contains("\"features\"") && json.contains("\"backend\""), "{json}");
}

#[test]
fn kernel_list_names_every_op() {
    let out = bin().args(["kernel", "--list"]).output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    for op in geostereo::ops::registry::OPS {
        assert!(text.lines().any(|l| l.starts_with(op.name)), "{} missing from --list", op.name);
    }
}

#[test]
fn kernel_runs_forward_and_backward() {
    let d = tmp("ok");
    let (i, g, o) = (d.join("in.safetensors"), d.join("g.safetensors"), d.join("out.safetensors"));
    write(&i, &[("input", vec![2, 2], vec![-1.0, 2.0, -3.0, 4.0])]);
    write(&g, &[("output", vec![2, 2], vec![1.0, 1.0, 1.0, 1.0])]);
    let (code, err) = kernel(&[
        "leaky_relu",
        "--in",
        i.to_str().unwrap(),
        "--out",
        o.to_str().unwrap(),
        "--attr",
        "negative_slope=0.5",
        "--grad-out",
        g.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let (t, _) = st::read(&o).unwrap();
    assert_eq!(t["output"].data, vec![-0.5, 2.0, -1.5, 4.0]);
    assert_eq!(t["grad_input"].data, vec![0.5, 1.0, 0.5, 1.0]);
}

fn expect_usage_error(args: &[&str], out: &Path, needle: &str) {
    let _ = std::fs::remove_file(out);
    let (code, err) = kernel(args);
    assert_eq!(code, 2, "args {args:?}: {err}");
    assert!(err.contains(needle), "args {args:?}: stderr {err:?} does not name {needle:?}");
    assert_eq!(err.trim().lines().count(), 1, "one line: {err:?}");
    assert!(!out.exists(), "an output file was written for {args:?}");
}

#[test]
fn kernel_rejects_bad_input_with_one_line_and_exit_2() {
    let d = tmp("bad");
    let o = d.join("out.safetensors");
    let os = o.to_str().unwrap();
    let good = d.join("good.safetensors");
    write(&good, &[("input", vec![3], vec![1.0, 2.0, 3.0])]);
    let gs = good.to_str().unwrap();
    expect_usage_error(&["nosuchop", "--in", gs, "--out", os], &o, "nosuchop");
    let wrong = d.join("wrong.safetensors");
    write(&wrong, &[("x", vec![3], vec![1.0, 2.0, 3.0])]);
    expect_usage_error(&["relu", "--in", wrong.to_str().unwrap(), "--out", os], &o, "'input'");
    let extra = d.join("extra.safetensors");
    write(&extra, &[("input", vec![3], vec![1.0; 3]), ("other", vec![3], vec![1.0; 3])]);
    expect_usage_error(&["relu", "--in", extra.to_str().unwrap(), "--out", os], &o, "'other'");
    let mm = d.join("mm.safetensors");
    write(&mm, &[("input", vec![2, 3], vec![1.0; 6]), ("other", vec![2, 3], vec![1.0; 6])]);
    expect_usage_error(&["matmul", "--in", mm.to_str().unwrap(), "--out", os], &o, "cannot be multiplied");
    expect_usage_error(&["leaky_relu", "--in", gs, "--out", os, "--attr", "negative_slope=abc"], &o, "negative_slope");
    expect_usage_error(&["relu", "--in", gs, "--out", os, "--attr", "alpha=1"], &o, "unknown attribute 'alpha'");
    expect_usage_error(&["softmax", "--in", gs, "--out", os], &o, "missing attribute 'dim'");
    expect_usage_error(&["softmax", "--in", gs, "--out", os, "--attr", "dim=3"], &o, "out of range");
    let corrupt = d.join("corrupt.safetensors");
    std::fs::write(&corrupt, b"\x10\x00\x00\x00\x00\x00\x00\x00{not json").unwrap();
    expect_usage_error(&["relu", "--in", corrupt.to_str().unwrap(), "--out", os], &o, "corrupt.safetensors");
    expect_usage_error(&["relu", "--in", d.join("missing.safetensors").to_str().unwrap(), "--out", os], &o, "missing.safetensors");
    let nan = d.join("nan.safetensors");
    write(&nan, &[("input", vec![2], vec![1.0, f32::NAN])]);
    expect_usage_error(&["relu", "--in", nan.to_str().unwrap(), "--out", os], &o, "non-finite");
    let g = d.join("g.safetensors");
    write(&g, &[("output", vec![4], vec![1.0; 4])]);
    expect_usage_error(&["relu", "--in", gs, "--out", os, "--grad-out", g.to_str().unwrap()], &o, "grad output");
    expect_usage_error(&["relu", "--in", gs], &o, "--out");
}

#[test]
fn bench_runs_and_prints_json() {
    let out = Command::new(env!("CARGO_BIN_EXE_geostereo-bench"))
        .env("NODEVICE_SELECT", "1")
        .args(["--quick", "--iters", "1", "--filter", "add", "--json"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let json = String::from_utf8_lossy(&out.stdout);
    assert!(json.contains("\"peak_gflops\"") && json.contains("\"name\": \"add\""), "{json}");
}

/// `geostereo module` on a diffusers fixture folder writes `sample`; a bad call writes nothing.
#[test]
fn module_runs_a_diffusers_folder_and_refuses_bad_calls() {
    let fx = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/diffusion/tiny_vae");
    let (io, _) = st::read(fx.join("io.safetensors")).unwrap();
    let d = tmp("module");
    let (inp, out) = (d.join("in.safetensors"), d.join("out.safetensors"));
    let mut m = BTreeMap::new();
    m.insert("sample".to_string(), io["decode.sample"].clone());
    st::write(&inp, &m, None).unwrap();
    let run = |args: &[&str]| {
        let o = bin().arg("module").args(args).output().unwrap();
        (o.status.code().unwrap(), String::from_utf8_lossy(&o.stderr).into_owned())
    };
    let (i, o, f) = (inp.to_str().unwrap(), out.to_str().unwrap(), fx.to_str().unwrap());
    let (code, err) = run(&["tiny-vae-decode", "--model", f, "--in", i, "--out", o]);
    assert_eq!(code, 0, "{err}");
    let (res, _) = st::read(&out).unwrap();
    assert_eq!(res["sample"].shape, io["decode.expected"].shape);
    std::fs::remove_file(&out).unwrap();
    for (args, word) in [
        (vec!["unet-xl", "--model", f, "--in", i, "--out", o], "invalid value 'unet-xl'"),
        (vec!["vae-decode", "--in", i, "--out", o], "--model"),
        (vec!["unet", "--model", f, "--in", i, "--out", o], "config of a AutoencoderTiny, not of a UNet2DConditionModel"),
        (vec!["tiny-vae-encode", "--model", f, "--in", i, "--out", o], "channels"),
    ] {
        let (code, err) = run(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(word) && err.lines().count() == 1, "{args:?}: {err}");
        assert!(!out.exists(), "{args:?} left an output file");
    }
    std::fs::remove_dir_all(&d).unwrap();
}

/// predict's sampling flags: the default one-step mode takes no seed; DDIM's step count and seed
/// are checked before anything runs (one line, exit 2, no output folder).
#[test]
fn predict_refuses_bad_sampling_flags() {
    let d = tmp("sampling");
    let out = d.join("out");
    let _ = std::fs::remove_dir_all(&out);
    let o = out.to_str().unwrap();
    let pair = ["predict", "--left", "assets/example/motorcycle/im0.png", "--right", "assets/example/motorcycle/im1.png", "--out", o];
    for (extra, needle) in [
        (&["--normal-seed", "3"][..], "--normal-seed needs --normal-steps"),
        (&["--normal-steps", "0"][..], "'0' for '--normal-steps <N>': not a positive integer"),
        (&["--normal-steps", "2", "--normal-seed", "-1"][..], "'-1' for '--normal-seed"),
    ] {
        let r = bin().args(pair).args(extra).output().unwrap();
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{extra:?}: {err}");
        assert!(err.contains(needle) && err.trim().lines().count() == 1, "{extra:?}: {err:?}");
        assert!(!out.exists(), "{extra:?} wrote {o}");
    }
    std::fs::remove_dir_all(&d).unwrap();
}

/// `geostereo CMD --help` prints that command's usage on stdout and exits 0 (it used to be read
/// as a flag without a value).
#[test]
fn help_prints_each_commands_usage() {
    for cmd in ["predict", "eval", "train", "synth", "kernel"] {
        for flag in ["--help", "-h"] {
            let o = bin().args([cmd, flag]).output().unwrap();
            let out = String::from_utf8_lossy(&o.stdout);
            assert!(o.status.success(), "{cmd} {flag}: {:?}", o.status);
            assert!(out.contains(&format!("Usage: geostereo {cmd}")), "{cmd} {flag}: {out}");
        }
    }
    let o = bin().args(["predict", "--left", "a.png", "--help"]).output().unwrap();
    assert!(o.status.success() && String::from_utf8_lossy(&o.stdout).contains("--max-disp"));
}

/// predict, train, eval and synth as processes: bad input is exit code 2, one line on stderr
/// naming the problem, and no output written.
#[test]
fn commands_refuse_bad_input_as_processes() {
    let d = tmp("procs");
    let out = d.join("out");
    let o = out.to_str().unwrap().to_string();
    std::fs::write(d.join("bad.json"), r#"{"format": "geostereo-train", "version": 1, "height": 8}"#).unwrap();
    std::fs::write(d.join("not.png"), b"not an image").unwrap();
    let (bad, notpng) = (d.join("bad.json").display().to_string(), d.join("not.png").display().to_string());
    let im0 = "assets/example/motorcycle/im0.png";
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["predict", "--left", "absent.png", "--right", im0, "--out", &o], "absent.png"),
        (vec!["predict", "--left", &notpng, "--right", im0, "--out", &o], "not a readable image"),
        (vec!["predict", "--left", im0, "--right", im0, "--out", &o, "--max-disp", "0"], "'0' for '--max-disp <PX>'"),
        (vec!["predict", "--left", im0, "--right", im0, "--out", &o, "--lr-check=-1"], "'-1' for '--lr-check [<PX>]'"),
        (vec!["train", "--config", &bad, "--out", &o], "bad.json"),
        (vec!["train", "--config", "absent.json", "--out", &o], "absent.json"),
        (vec!["eval", "--data", "synthetic:x"], "synthetic:x needs a count"),
        (vec!["eval", "--data", "absent-folder"], "absent-folder"),
        (vec!["synth", "--out", &o, "--count", "2", "--kind", "clouds"], "'clouds' for '--kind"),
        (vec!["synth", "--out", &o, "--count", "two"], "'two' for '--count"),
    ];
    for (args, needle) in cases {
        let r = bin().args(&args).output().unwrap();
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(needle) && err.trim().lines().count() == 1, "{args:?}: {err:?}");
        assert!(!out.exists(), "{args:?} wrote {o}");
    }
    std::fs::remove_dir_all(&d).unwrap();
}

/// Progress off a terminal (CI logs, a redirected stderr): plain lines, the first and the last,
/// no carriage returns; GEOSTEREO_PROGRESS=off silences them.
#[test]
fn progress_is_plain_lines_off_a_terminal() {
    let d = tmp("progress");
    let synth = |progress: Option<&str>| {
        let mut c = bin();
        c.args(["synth", "--out", d.join("s").to_str().unwrap(), "--count", "3", "--height", "32", "--width", "48"]);
        // The default is what runs without the variable, whatever the caller's shell sets.
        match progress {
            Some(p) => c.env("GEOSTEREO_PROGRESS", p),
            None => c.env_remove("GEOSTEREO_PROGRESS"),
        };
        let o = c.output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        String::from_utf8(o.stderr).unwrap()
    };
    let err = synth(None);
    assert!(err.contains("synth 0/3 scene-0000\n") && err.contains("synth 3/3 done\n"), "{err}");
    assert!(!err.contains('\r'), "{err:?}");
    let quiet = synth(Some("off"));
    assert!(!quiet.contains("synth"), "{quiet}");
    let o =
        bin().args(["eval", "--data", d.join("s").to_str().unwrap(), "--stereo-only"]).env_remove("GEOSTEREO_PROGRESS").output().unwrap();
    let err = String::from_utf8(o.stderr).unwrap();
    assert!(o.status.success() && err.contains("eval 3/3 done\n") && !err.contains('\r'), "{err}");
}

/// predict's outputs are all or nothing: with one output's name taken by a folder it fails before
/// renaming any into place (one line naming it, exit 2, no other file, no temporary file left);
/// with the folder gone the same run writes them all.
#[test]
fn predict_writes_all_outputs_or_none() {
    let d = tmp("staged");
    let data = d.join("data");
    let s = bin().args(["synth", "--out", data.to_str().unwrap(), "--count", "1", "--height", "64", "--width", "96"]).output().unwrap();
    assert!(s.status.success(), "{}", String::from_utf8_lossy(&s.stderr));
    let scene = data.join("scene-0000");
    let out = d.join("out");
    let _ = std::fs::remove_dir_all(&out);
    std::fs::create_dir_all(out.join("normals.png")).unwrap();
    let run = || {
        let (l, r, k) = (scene.join("im0.png"), scene.join("im1.png"), scene.join("calib.txt"));
        let args = ["predict", "--stereo-only", "--left", l.to_str().unwrap(), "--right", r.to_str().unwrap()];
        bin().args(args).args(["--intrinsics", k.to_str().unwrap(), "--out", out.to_str().unwrap()]).output().unwrap()
    };
    let listing = || {
        let mut v: Vec<String> = std::fs::read_dir(&out).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
        v.sort();
        v
    };
    let r = run();
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(2), "{err}");
    assert!(err.contains("normals.png") && err.trim().lines().count() == 1, "{err:?}");
    assert_eq!(listing(), ["normals.png"], "a failed predict left files");
    std::fs::remove_dir(out.join("normals.png")).unwrap();
    let r = run();
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let names = [
        "depth.pfm",
        "disparity.pfm",
        "disparity.png",
        "normals.pfm",
        "normals.png",
        "normals_plane.pfm",
        "normals_plane.png",
        "points.ply",
    ];
    assert_eq!(listing(), names);
    std::fs::remove_dir_all(&d).unwrap();
}
