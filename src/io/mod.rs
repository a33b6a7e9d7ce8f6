//! File formats: safetensors (tensors in and out of the engine), PFM float maps, NumPy arrays,
//! and images (RGB in, KITTI disparity PNGs in, visualizations out). Every write is atomic.
pub mod image;
pub mod npy;
pub mod pfm;
pub mod safetensors;
