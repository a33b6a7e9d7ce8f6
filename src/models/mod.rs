//! The paper's networks, written with `crate::nn` on the graph executor: the stereo branches
//! (`stereo`) and the diffusion normal branch's U-Net, VAEs and scheduler (`diffusion`).
pub mod diffusion;
pub mod stereo;
