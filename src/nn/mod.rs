//! Building blocks for models: named parameters (`params`), PyTorch-shaped layers (`layers`) and
//! losses (`loss`). Models in `crate::models` are written with these.
pub mod layers;
pub mod loss;
pub mod params;

pub use layers::{Act, Conv2d, Conv3d, Conv3dBlock, ConvBlock, Linear, Norm, Up3d};
pub use params::{Init, ParamSpec, Params, Specs};
