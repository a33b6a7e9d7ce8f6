//! Evaluation: disparity and normal metrics as the stereo and normal-estimation benchmarks
//! define them (`metrics`).
pub mod metrics;
