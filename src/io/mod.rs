//! File formats: safetensors (tensors in and out of the engine).
pub mod safetensors;
