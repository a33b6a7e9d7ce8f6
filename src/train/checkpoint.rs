//! Training checkpoints: one safetensors file with every trained group's weights (`<prefix><name>`)
//! and AdamW moments (`adamw.<prefix><name>`), the step and the stereo config in the metadata;
//! written atomically, so an interrupted run resumes from the last complete checkpoint.
use super::TrainConfig;
use crate::error::{Error, Result};
use crate::io::safetensors::{self, HostTensor};
use crate::nn::Params;
use crate::optim::AdamW;
use crate::tensor::Tensor;
use crate::Device;
use std::collections::BTreeMap;
use std::path::Path;

/// Parameters trained together under one optimizer (and one gradient clip).
pub struct Group {
    pub prefix: &'static str,
    pub params: Params,
    pub opt: AdamW,
    /// This group's learning rate relative to the config's.
    pub lr_scale: f32,
    /// The stereo config JSON, stored as `geostereo.config`.
    pub config: Option<String>,
}

impl Group {
    pub fn new(prefix: &'static str, params: Params, c: &TrainConfig, config: Option<String>) -> Group {
        let mut opt = AdamW::new(c.lr);
        opt.weight_decay = c.weight_decay;
        Group { prefix, params, opt, lr_scale: 1.0, config }
    }
}

pub fn save(path: &Path, groups: &[Group]) -> Result<()> {
    let Some(dev) = groups.iter().flat_map(|g| g.params.iter()).next().map(|(_, t)| t.device().clone()) else {
        return Ok(());
    };
    let (mut names, mut ts) = (Vec::new(), Vec::new());
    let mut meta = BTreeMap::new();
    for g in groups {
        for (k, t) in g.params.iter() {
            names.push(format!("{}{k}", g.prefix));
            ts.push(t.clone());
        }
        for (k, t) in g.opt.state() {
            names.push(format!("adamw.{}{k}", g.prefix));
            ts.push(t.clone());
        }
        if let Some(cfg) = &g.config {
            meta.insert("geostereo.config".to_string(), cfg.clone());
        }
    }
    meta.insert("geostereo.step".to_string(), groups[0].opt.step.to_string());
    let vals = dev.read(&ts.iter().collect::<Vec<_>>())?;
    let host: BTreeMap<String, HostTensor> =
        names.into_iter().zip(ts.iter().zip(vals)).map(|(n, (t, d))| (n, HostTensor { shape: t.shape().to_vec(), data: d })).collect();
    safetensors::write(path, &host, Some(meta))
}

/// Restores every group's weights, moments and step from `path`; every missing or mis-shaped
/// tensor is an error naming it.
pub fn load(dev: &Device, path: &Path, groups: &mut [Group]) -> Result<()> {
    let what = path.display().to_string();
    let (mut host, meta) = safetensors::read(path)?;
    let step: u64 = meta
        .get("geostereo.step")
        .and_then(|s| s.parse().ok())
        .ok_or_else(|| Error::Format { path: what.clone(), msg: "no geostereo.step in the metadata (not a training checkpoint)".into() })?;
    for g in groups.iter_mut() {
        let names: Vec<(String, Vec<usize>)> = g.params.iter().map(|(k, t)| (k.clone(), t.shape().to_vec())).collect();
        for (name, shape) in names {
            let key = format!("{}{name}", g.prefix);
            let h = host.remove(&key).ok_or_else(|| Error::Format { path: what.clone(), msg: format!("no tensor '{key}'") })?;
            if h.shape != shape {
                return Err(Error::Format { path: what.clone(), msg: format!("'{key}' is {:?}, expected {shape:?}", h.shape) });
            }
            g.params.set(&name, Tensor::from_slice(dev, &h.data, &h.shape)?.requires_grad_(true));
            if let Some(m) = host.remove(&format!("adamw.{key}")) {
                g.opt.set_state(&name, Tensor::from_slice(dev, &m.data, &m.shape)?);
            }
        }
        g.opt.step = step;
    }
    Ok(())
}

/// The stereo weights of a checkpoint (the group under `prefix`, without optimizer state), with
/// the stereo config: what `predict` loads.
pub fn export_stereo(checkpoint: &Path, prefix: &str, out: &Path) -> Result<()> {
    let (host, meta) = safetensors::read(checkpoint)?;
    let host =
        host.into_iter().filter(|(k, _)| !k.starts_with("adamw.")).filter_map(|(k, v)| Some((k.strip_prefix(prefix)?.to_string(), v)));
    let keep = meta.into_iter().filter(|(k, _)| k == "geostereo.config").collect();
    safetensors::write(out, &host.collect(), Some(keep))
}

/// Copies a folder tree (a model folder's `normal/` carried into the next stage's output).
pub fn copy_dir(from: &Path, to: &Path) -> Result<()> {
    let io = |p: &Path, e: std::io::Error| Error::Io { path: p.display().to_string(), msg: e.to_string() };
    std::fs::create_dir_all(to).map_err(|e| io(to, e))?;
    for e in std::fs::read_dir(from).map_err(|e| io(from, e))? {
        let e = e.map_err(|e| io(from, e))?;
        let (src, dst) = (e.path(), to.join(e.file_name()));
        if src.is_dir() {
            copy_dir(&src, &dst)?;
        } else if src != dst {
            std::fs::copy(&src, &dst).map_err(|e| io(&src, e))?;
        }
    }
    Ok(())
}
