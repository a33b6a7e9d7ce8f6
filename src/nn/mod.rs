//! Building blocks for models: named parameters (`params`), PyTorch-shaped layers (`layers`),
//! losses (`loss`) and activation checkpointing (`checkpoint`). Models in `crate::models` use these.
pub mod checkpoint;
pub mod layers;
pub mod loss;
pub mod params;

pub use checkpoint::{checkpoint, checkpoint_block};
pub use layers::{Act, Conv2d, Conv3d, Conv3dBlock, ConvBlock, Linear, Norm};
pub use params::{Init, ParamSpec, Params, Specs};
