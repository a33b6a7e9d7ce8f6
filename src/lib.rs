//! GeoStereo: a hand-written wgpu compute-shader engine for stereo geometry.
//!
//! Layers, bottom up (see ARCHITECTURE.md): `gpu` (adapter, pool, pipelines, profiler) ->
//! `tensor` and `graph` (lazy recording, batched execution, autodiff) -> `ops` (one file per
//! kernel family, WGSL in shaders/) -> `io`, and the CLI runner in `cli`.
pub mod cli;
pub mod error;
pub mod gpu;
pub mod graph;
pub mod io;
pub mod ops;
pub mod tensor;

pub use error::{Error, Result};
pub use gpu::{Device, MemStats};
pub use tensor::{DType, Tensor};
