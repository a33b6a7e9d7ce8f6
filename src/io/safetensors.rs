//! Reading and writing safetensors files. Reading converts F32/F16/BF16/F64/I64/I32 to f32 on the
//! host; writing is atomic (temporary file, then rename), so no half-written file is left behind.
use crate::error::{Error, Result};
use crate::tensor::Tensor;
use crate::Device;
use safetensors::{Dtype, SafeTensors};
use std::collections::BTreeMap;
use std::path::Path;

/// Host-side tensor: shape and f32 values (and whether the file stored it as 16-bit floats).
#[derive(Debug, Clone, PartialEq)]
pub struct HostTensor {
    pub shape: Vec<usize>,
    pub data: Vec<f32>,
}

/// The dtype a tensor had in its file, for loaders that keep f16 weights as f16 on the device.
fn was_half(dtype: Dtype) -> bool {
    matches!(dtype, Dtype::F16 | Dtype::BF16)
}

fn to_f32(path: &str, name: &str, dtype: Dtype, bytes: &[u8]) -> Result<Vec<f32>> {
    let chunks = |w: usize| bytes.chunks_exact(w);
    Ok(match dtype {
        Dtype::F32 => chunks(4).map(|c| f32::from_le_bytes(c.try_into().unwrap())).collect(),
        Dtype::F16 => chunks(2).map(|c| half::f16::from_le_bytes(c.try_into().unwrap()).to_f32()).collect(),
        Dtype::BF16 => chunks(2).map(|c| half::bf16::from_le_bytes(c.try_into().unwrap()).to_f32()).collect(),
        Dtype::F64 => chunks(8).map(|c| f64::from_le_bytes(c.try_into().unwrap()) as f32).collect(),
        Dtype::I64 => chunks(8).map(|c| i64::from_le_bytes(c.try_into().unwrap()) as f32).collect(),
        Dtype::I32 => chunks(4).map(|c| i32::from_le_bytes(c.try_into().unwrap()) as f32).collect(),
        other => {
            return Err(Error::Format { path: path.into(), msg: format!("tensor '{name}' has unsupported dtype {other:?}") });
        }
    })
}

/// Reads every tensor of a safetensors file (names sorted) plus its metadata.
pub fn read(path: impl AsRef<Path>) -> Result<(BTreeMap<String, HostTensor>, BTreeMap<String, String>)> {
    read_typed(path).map(|(t, m)| (t.into_iter().map(|(k, (h, _))| (k, h)).collect(), m))
}

type Typed = BTreeMap<String, (HostTensor, bool)>;

fn read_typed(path: impl AsRef<Path>) -> Result<(Typed, BTreeMap<String, String>)> {
    let p = path.as_ref();
    let ps = p.display().to_string();
    let bytes = std::fs::read(p).map_err(|e| Error::Io { path: ps.clone(), msg: e.to_string() })?;
    parse_typed(&ps, &bytes)
}

/// Every tensor and the metadata of safetensors bytes; `ps` names them in errors. The safetensors
/// crate checks the header (its length, offsets within the data, shapes against the sizes).
pub fn parse(ps: &str, bytes: &[u8]) -> Result<(BTreeMap<String, HostTensor>, BTreeMap<String, String>)> {
    parse_typed(ps, bytes).map(|(t, m)| (t.into_iter().map(|(k, (h, _))| (k, h)).collect(), m))
}

fn parse_typed(ps: &str, bytes: &[u8]) -> Result<(Typed, BTreeMap<String, String>)> {
    let ps = ps.to_string();
    let (_, meta) = SafeTensors::read_metadata(bytes)
        .map_err(|e| Error::Format { path: ps.clone(), msg: format!("not a valid safetensors file: {e}") })?;
    let st = SafeTensors::deserialize(bytes)
        .map_err(|e| Error::Format { path: ps.clone(), msg: format!("not a valid safetensors file: {e}") })?;
    let mut out = BTreeMap::new();
    for (name, view) in st.tensors() {
        let data = to_f32(&ps, &name, view.dtype(), view.data())?;
        out.insert(name, (HostTensor { shape: view.shape().to_vec(), data }, was_half(view.dtype())));
    }
    let metadata = meta.metadata().clone().unwrap_or_default().into_iter().collect();
    Ok((out, metadata))
}

/// Reads a file and uploads every tensor as f32.
pub fn load(dev: &Device, path: impl AsRef<Path>) -> Result<BTreeMap<String, Tensor>> {
    load_with(dev, path, false)
}

/// Reads a file and uploads every tensor; with `keep_f16`, F16/BF16 tensors stay 16-bit on the
/// device (f16 storage: half the memory; convert with `to_dtype` where an op needs f32).
pub fn load_with(dev: &Device, path: impl AsRef<Path>, keep_f16: bool) -> Result<BTreeMap<String, Tensor>> {
    let (host, _) = read_typed(path)?;
    host.into_iter()
        .map(|(k, (h, half))| {
            let dt = if keep_f16 && half { crate::DType::F16 } else { crate::DType::F32 };
            Ok((k, Tensor::from_slice_as(dev, &h.data, &h.shape, dt)?))
        })
        .collect()
}

/// Writes f32 host tensors atomically.
pub fn write(path: impl AsRef<Path>, tensors: &BTreeMap<String, HostTensor>, metadata: Option<BTreeMap<String, String>>) -> Result<()> {
    let p = path.as_ref();
    let ps = p.display().to_string();
    let bytes: Vec<(String, Vec<u8>, Vec<usize>)> =
        tensors.iter().map(|(k, t)| (k.clone(), bytemuck::cast_slice(&t.data).to_vec(), t.shape.clone())).collect();
    let views = bytes
        .iter()
        .map(|(k, b, s)| {
            safetensors::tensor::TensorView::new(Dtype::F32, s.clone(), b)
                .map(|v| (k.clone(), v))
                .map_err(|e| Error::Format { path: ps.clone(), msg: format!("tensor '{k}': {e}") })
        })
        .collect::<Result<Vec<_>>>()?;
    let meta = metadata.map(|m| m.into_iter().collect());
    let data = safetensors::serialize(views, meta).map_err(|e| Error::Format { path: ps.clone(), msg: e.to_string() })?;
    write_atomic(p, &data)
}

/// Downloads device tensors (one submission) and writes them atomically.
pub fn save(path: impl AsRef<Path>, tensors: &[(&str, &Tensor)]) -> Result<()> {
    let Some((_, first)) = tensors.first() else {
        return write(path, &BTreeMap::new(), None);
    };
    let refs: Vec<&Tensor> = tensors.iter().map(|(_, t)| *t).collect();
    let vals = first.device().read(&refs)?;
    let map = tensors.iter().zip(vals).map(|((n, t), data)| (n.to_string(), HostTensor { shape: t.shape().to_vec(), data })).collect();
    write(path, &map, None)
}

/// Writes `data` to `path` through a temporary file in the same folder and a rename.
pub fn write_atomic(path: &Path, data: &[u8]) -> Result<()> {
    let ps = path.display().to_string();
    let dir = path.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let name = path.file_name().ok_or_else(|| Error::Io { path: ps.clone(), msg: "not a file path".into() })?;
    let tmp = dir.join(format!(".{}.tmp{}", name.to_string_lossy(), std::process::id()));
    std::fs::write(&tmp, data).map_err(|e| Error::Io { path: ps.clone(), msg: e.to_string() })?;
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        Error::Io { path: ps.clone(), msg: e.to_string() }
    })
}
