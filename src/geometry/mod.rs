//! Host-side geometry: camera intrinsics (FoundationStereo's K.txt, Middlebury's calib.txt), depth
//! from disparity and coloured point clouds. Conventions (also in weights-format/README.md):
//! the OpenCV camera frame, x right, y down, z forward, metres; disparity in pixels of the left
//! view with x_right = x_left - d.
mod intrinsics;
mod points;

pub use intrinsics::Intrinsics;
pub use points::{depth_from_disparity, point_cloud, PointCloud};
