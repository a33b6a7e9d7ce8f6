//! The paper's networks, written with `crate::nn` on the graph executor: the stereo branches
//! (`stereo`). Later: the diffusion normal branch.
pub mod stereo;
