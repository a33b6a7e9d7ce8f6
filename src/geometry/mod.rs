//! Host-side geometry: camera intrinsics (FoundationStereo's K.txt, Middlebury's calib.txt), depth
//! from disparity and coloured point clouds. Conventions (also in weights-format/README.md):
//! the OpenCV camera frame, x right, y down, z forward, metres; disparity in pixels of the left
//! view with x_right = x_left - d.
mod intrinsics;
mod points;

pub use intrinsics::Intrinsics;

/// The plane fits' window for the calibrated normals of a disparity (`Tensor::plane_normals`)
/// and the temperature of their vote: chosen on 32 held-out generated scenes (seed 770001, the
/// four generators; assets/training/README.md, "Normals of plane fits").
pub const PLANE_WINDOW: usize = 25;
pub const PLANE_TEMPERATURE: f32 = 0.2;

pub use points::{depth_from_disparity, point_cloud, PointCloud};
