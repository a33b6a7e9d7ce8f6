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

impl Intrinsics {
    /// The camera of `plane_normals`.
    pub fn camera(&self) -> crate::ops::stereo::coupling::Camera {
        crate::ops::stereo::coupling::Camera {
            fx: self.fx as f32,
            fy: self.fy as f32,
            cx: self.cx as f32,
            cy: self.cy as f32,
            doffs: self.doffs as f32,
        }
    }

    /// The camera assumed for an (h, w) pair without intrinsics: focal length w (a 53 degree
    /// horizontal field of view, between KITTI's 81 and Middlebury's 41), centred, doffs 0.
    /// Normals depend on it only through the field of view; depth needs the real one.
    pub fn assumed(h: usize, w: usize) -> Intrinsics {
        let f = w as f64;
        Intrinsics { fx: f, fy: f, cx: (w as f64 - 1.0) / 2.0, cy: (h as f64 - 1.0) / 2.0, baseline: 1.0, doffs: 0.0 }
    }
}
pub use points::{depth_from_disparity, point_cloud, PointCloud};
