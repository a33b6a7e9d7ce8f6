//! GeoStereo: a hand-written wgpu compute-shader engine for stereo geometry.
//!
//! Layers, bottom up (see ARCHITECTURE.md): `gpu` (adapter, pool, pipelines, profiler) ->
//! `tensor` and `graph` (lazy recording, batched execution, autodiff) -> `ops` (one file per
//! kernel family, WGSL in shaders/) -> `nn`, `models` (the two branches) -> `train` and
//! `pipeline` (`GeoStereo::load(dir)?.predict(&left, &right, &Options::default())`), with `io`
//! beside them; `cli` only parses files and flags around them.
//!
//! ```
//! use geostereo::{Device, Tensor};
//! # fn main() -> geostereo::Result<()> {
//! let dev = Device::new()?;
//! let x = Tensor::from_slice(&dev, &[1.0, -2.0, 3.0], &[3])?.requires_grad_(true);
//! let w = Tensor::from_slice(&dev, &[0.5; 6], &[2, 3])?.requires_grad_(true);
//! let loss = x.linear(&w, None)?.gelu("tanh")?.sum()?;
//! loss.backward()?;
//! let l = loss.item()?;
//! let g = w.grad().unwrap().to_vec()?;
//! assert!(l.is_finite() && g.len() == 6);
//! let y = dev.no_grad(|| x.exp())?; // inference mode: no backward state
//! assert!(!y.requires_grad());
//! # Ok(())
//! # }
//! ```
pub mod cli;
pub mod data;
pub mod error;
pub mod eval;
pub mod geometry;
pub mod gpu;
pub mod graph;
pub mod io;
pub mod models;
pub mod nn;
pub mod ops;
pub mod optim;
mod parallel;
pub mod pipeline;
pub mod progress;
pub mod tensor;
pub mod train;

pub use error::{Error, Result};
pub use gpu::{Device, MemStats};
pub use pipeline::{GeoStereo, Options, Prediction};
pub use tensor::{DType, Tensor};
