//! Data-parallel training over MPI (`--features mpi`, Open MPI's mpirun on PATH): two ranks on
//! lavapipe, one core each, against one process with the same global batch; resume from one rank
//! onto two; a failing rank (an error in its step, a crash, a hang) ends the job with an error
//! within a bounded time.
#![cfg(feature = "mpi")]
use geostereo::io::safetensors as st;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("geostereo-dist-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A tiny stereo run of `steps` steps of `batch` pairs, a checkpoint every step.
fn config(dir: &Path, name: &str, steps: usize, batch: usize, extra: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(
        &p,
        format!(
            r#"{{"format": "geostereo-train", "version": 1, "model": {{"branch": "light", "size": "tiny"}}, "height": 32, "width": 64,
               "steps": {steps}, "batch": {batch}, "lr": 0.002, "seed": 5, "val_every": 100, "val_pairs": 1, "checkpoint_every": 1,
               "sync_check_every": 1, "jitter": 0.1, "crop": 0.25, "erase": 0.5 {extra}}}"#
        ),
    )
    .unwrap();
    p
}

/// `geostereo train` on `ranks` MPI ranks (1: without mpirun).
fn train(ranks: usize, cfg: &Path, out: &Path, resume: bool, env: &[(&str, &str)]) -> Output {
    let bin = env!("CARGO_BIN_EXE_geostereo");
    let mut cmd = if ranks == 1 {
        Command::new(bin)
    } else {
        let mut c = Command::new("mpirun");
        c.args(["-n", &ranks.to_string(), "--oversubscribe", "--bind-to", "none"]);
        for (k, _) in env {
            c.args(["-x", k]);
        }
        c.arg(bin);
        c
    };
    cmd.arg("train").arg("--config").arg(cfg).arg("--out").arg(out);
    if resume {
        cmd.arg("--resume");
    }
    // Containers run CI as root; lavapipe gets one thread per rank.
    cmd.envs([("OMPI_ALLOW_RUN_AS_ROOT", "1"), ("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1"), ("LP_NUM_THREADS", "1")]);
    cmd.envs(env.iter().copied());
    cmd.output().unwrap_or_else(|e| panic!("cannot start {} (is Open MPI's mpirun on PATH?): {e}", if ranks == 1 { bin } else { "mpirun" }))
}

fn ok(o: &Output) -> String {
    let err = String::from_utf8_lossy(&o.stderr).to_string();
    assert!(o.status.success(), "training failed: {err}");
    err
}

/// The largest relative difference between two weights files (every tensor of `a` must be in `b`).
fn max_rel_diff(a: &Path, b: &Path) -> f64 {
    let ((a, _), (b, _)) = (st::read(a).unwrap(), st::read(b).unwrap());
    assert_eq!(a.keys().collect::<Vec<_>>(), b.keys().collect::<Vec<_>>());
    let mut worst = 0f64;
    for (k, x) in &a {
        let y = &b[k];
        assert_eq!(x.shape, y.shape, "{k}");
        for (p, q) in x.data.iter().zip(&y.data) {
            worst = worst.max((*p as f64 - *q as f64).abs() / (*p as f64).abs().max(1e-6));
        }
    }
    worst
}

#[test]
fn two_ranks_train_the_weights_of_one_process_with_the_same_global_batch_and_resume_from_one() {
    let d = tmp("equal");
    let cfg = config(&d, "three.json", 3, 2, "");
    let one = train(1, &cfg, &d.join("one"), false, &[]);
    ok(&one);
    let two = train(2, &cfg, &d.join("two"), false, &[]);
    let log = ok(&two);
    assert!(log.contains("batch 2, 2 ranks"), "{log}");
    // One pair per rank: the rank-ordered sum is the one process's accumulation, bit for bit.
    let diff = max_rel_diff(&d.join("one/stereo.safetensors"), &d.join("two/stereo.safetensors"));
    assert!(diff == 0.0, "two ranks differ from one process by {diff:e} (relative)");
    // Only rank 0 writes: one log line per validation, not one per rank.
    let text = std::fs::read_to_string(d.join("two/train.log")).unwrap();
    assert_eq!(text.matches("val_epe").count(), 1, "{text}");

    // One rank for a step, then two to the end: the weights of the straight run.
    let first = config(&d, "one-step.json", 1, 2, "");
    ok(&train(1, &first, &d.join("resumed"), false, &[]));
    ok(&train(2, &cfg, &d.join("resumed"), true, &[]));
    let text = std::fs::read_to_string(d.join("resumed/train.log")).unwrap();
    assert!(text.contains("from step 1, batch 2, 2 ranks"), "{text}");
    let diff = max_rel_diff(&d.join("one/stereo.safetensors"), &d.join("resumed/stereo.safetensors"));
    assert!(diff == 0.0, "resuming on two ranks differs by {diff:e}");

    // A global batch that does not split over the ranks is refused by name.
    let odd = config(&d, "odd.json", 1, 3, "");
    let o = train(2, &odd, &d.join("odd"), false, &[]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && err.contains("global batch (3) must be a positive multiple of the number of ranks (2)"), "{err}");
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn a_failing_rank_ends_the_job_with_an_error_within_a_bounded_time() {
    let d = tmp("fail");
    let cfg = config(&d, "four.json", 4, 2, r#", "dist_timeout": 5"#);
    for (kind, expect) in [
        ("error", "rank 1 failed at step 2: GEOSTEREO_FAULT: injected fault"),
        ("hang", "rank 0 waited 5 s for the other ranks in the outcome of step 2"),
        ("abort", "exited on signal 6"), // mpirun's report of the rank that died
    ] {
        let t0 = Instant::now();
        let o = train(2, &cfg, &d.join(kind), false, &[("GEOSTEREO_FAULT", &format!("1:2:{kind}"))]);
        let (err, took) = (String::from_utf8_lossy(&o.stderr).to_string(), t0.elapsed());
        assert!(!o.status.success(), "{kind}: the job succeeded: {err}");
        assert!(err.contains(expect), "{kind}: {err}");
        assert!(took < Duration::from_secs(90), "{kind}: took {took:?}");
        // The checkpoint of step 2 (the last complete one) is there to resume from.
        let (_, meta) = st::read(d.join(kind).join("checkpoint.safetensors")).unwrap();
        assert_eq!(meta["geostereo.step"], "2", "{kind}");
    }
    std::fs::remove_dir_all(&d).unwrap();
}
