//! Building blocks for models: named parameters (`params`), PyTorch-shaped layers (`layers`),
//! losses (`loss`) and activation checkpointing (`activation_checkpoint`). Models in `crate::models` use these.
pub mod activation_checkpoint;
pub mod layers;
pub mod loss;
pub mod params;

pub use activation_checkpoint::{checkpoint, checkpoint_block};
pub use layers::{Act, Conv2d, Conv3d, Conv3dBlock, ConvBlock, Linear, Norm};
pub use params::{Init, ParamSpec, Params, Specs};
