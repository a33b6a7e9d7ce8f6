//! Evaluation: disparity and normal metrics as the stereo and normal-estimation benchmarks
//! define them (`metrics`), and pseudo ground-truth normals of real pairs from their disparity
//! (`pseudo_normals`).
pub mod metrics;
pub mod pseudo_normals;
