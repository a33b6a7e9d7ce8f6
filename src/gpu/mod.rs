//! The GPU layer: adapter choice and limits, the buffer pool, the pipeline cache, the profiler.
mod device;
mod pipeline;
mod pool;
mod profiler;
pub mod shaders;
mod wgsl_scan;
pub use shaders::{entries, Entry};

pub(crate) use device::DeviceInner;
pub use device::{AdapterReport, Device};
pub(crate) use pipeline::PipelineKey;
pub use pipeline::{TexBindings, STORAGE_TEXTURE_BINDING, TEXTURE_BINDING};
pub use pool::MemStats;
pub(crate) use pool::{BufKind, PooledBuffer, PooledTexture};
pub use profiler::{scope_table, KernelTiming, Profile, SCOPE_SEPARATOR};
