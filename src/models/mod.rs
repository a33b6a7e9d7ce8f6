//! The paper's networks, written with `crate::nn` on the graph executor: the stereo branches
//! (`stereo`), the diffusion normal branch's U-Net, VAEs and scheduler (`diffusion`), and the
//! whole model as a folder (`geostereo`), and predict's smoothing of the normals where the view
//! has no texture (`textureless`).
pub mod diffusion;
pub mod geostereo;
pub mod stereo;
pub mod textureless;
