//! Helpers shared by the integration tests.
#![allow(dead_code)]
pub mod reference;
use geostereo::io::safetensors::{self as st, HostTensor};
use geostereo::Device;
use std::collections::BTreeMap;
use std::path::PathBuf;

/// The device, or a failing test: CI must not silently skip when it finds no adapter.
pub fn device() -> Device {
    Device::new().unwrap_or_else(|e| panic!("no GPU adapter (CI installs mesa-vulkan-drivers for lavapipe): {e}"))
}

/// Kernel entry points that ran while `f` did (wall-clock profiling records every dispatch).
pub fn entries_run(dev: &Device, f: impl FnOnce()) -> Vec<String> {
    dev.set_profiling_wall_clock(true);
    f();
    let names = dev.take_profile().kernels.into_iter().map(|k| k.label).collect();
    dev.set_profiling_wall_clock(false);
    names
}

/// A seeded stream of values in [0, 1) on a 2^-24 grid (an LCG: test inputs without a rand crate).
pub fn uniform(seed: u64) -> impl FnMut() -> f32 {
    let mut state = seed;
    move || {
        state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (state >> 40) as f32 / (1u64 << 24) as f32
    }
}

pub struct Fixture {
    pub name: String,
    pub op: String,
    pub attrs: BTreeMap<String, String>,
    pub inputs: BTreeMap<String, HostTensor>,
    pub output: HostTensor,
    pub grad_output: HostTensor,
    pub grads: BTreeMap<String, HostTensor>,
    /// Inputs PyTorch did not differentiate (e.g. an attention mask): their gradient is zero.
    pub nograd: Vec<String>,
    /// Extra results (`expected.<name>`), e.g. batch_norm's updated running statistics.
    pub expected: BTreeMap<String, HostTensor>,
}

pub fn fixtures_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/ops")
}

/// Parses the flat JSON object of string values that generate.py writes.
fn parse_attrs(json: &str) -> BTreeMap<String, String> {
    let body = json.trim().trim_start_matches('{').trim_end_matches('}');
    let mut out = BTreeMap::new();
    let mut parts = Vec::new();
    let mut cur = String::new();
    let mut in_str = false;
    for c in body.chars() {
        match c {
            '"' => {
                in_str = !in_str;
                if !in_str {
                    parts.push(std::mem::take(&mut cur));
                }
            }
            _ if in_str => cur.push(c),
            _ => {}
        }
    }
    for kv in parts.chunks(2) {
        out.insert(kv[0].clone(), kv[1].clone());
    }
    out
}

pub fn load_fixtures() -> Vec<Fixture> {
    let mut paths: Vec<PathBuf> = std::fs::read_dir(fixtures_dir())
        .expect("tests/fixtures/ops exists")
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "safetensors"))
        .collect();
    paths.sort();
    assert!(!paths.is_empty(), "no fixtures found");
    paths
        .into_iter()
        .map(|p| {
            let (mut t, meta) = st::read(&p).unwrap();
            let list = |s: &str| -> Vec<String> {
                parse_attrs(&format!(
                    "{{{}}}",
                    s.trim_start_matches('[')
                        .trim_end_matches(']')
                        .split(',')
                        .map(|x| format!("{0}: {0}", x.trim()))
                        .collect::<Vec<_>>()
                        .join(", ")
                ))
                .into_keys()
                .collect()
            };
            let names = list(&meta["inputs"]);
            let nograd = meta.get("nograd").map(|s| list(s)).unwrap_or_default();
            let inputs = names.iter().map(|n| (n.clone(), t.remove(n).unwrap())).collect();
            let grads = names.iter().map(|n| (n.clone(), t.remove(&format!("grad_{n}")).unwrap())).collect();
            let expected: BTreeMap<String, HostTensor> = t
                .keys()
                .filter_map(|k| k.strip_prefix("expected.").map(|n| n.to_string()))
                .collect::<Vec<_>>()
                .into_iter()
                .map(|n| {
                    let v = t.remove(&format!("expected.{n}")).unwrap();
                    (n, v)
                })
                .collect();
            Fixture {
                name: p.file_stem().unwrap().to_string_lossy().into_owned(),
                op: meta["op"].clone(),
                attrs: parse_attrs(&meta["attrs"]),
                inputs,
                output: t.remove("output").unwrap(),
                grad_output: t.remove("grad_output").unwrap(),
                grads,
                nograd,
                expected,
            }
        })
        .collect()
}

/// Largest violation of |got - want| <= abs + rel * |want| (0 if all pass), with its index.
pub fn worst(got: &[f32], want: &[f32], abs: f64, rel: f64) -> Option<(usize, f64, f64)> {
    assert_eq!(got.len(), want.len());
    let mut w: Option<(usize, f64, f64)> = None;
    for (i, (&g, &e)) in got.iter().zip(want).enumerate() {
        let (g, e) = (g as f64, e as f64);
        let excess = (g - e).abs() - (abs + rel * e.abs());
        if (excess > 0.0 || g.is_nan() != e.is_nan()) && w.is_none_or(|(_, x, _)| excess > x) {
            w = Some((i, excess, g));
        }
    }
    w
}
