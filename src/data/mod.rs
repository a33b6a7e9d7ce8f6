//! Training and evaluation data: `synthetic` (the pair type and the closed-form plane-and-box
//! scene), `scene` (ray-traced scenes of many shapes and the hard cases), `texture` (their
//! surface colours), `middlebury` (Middlebury 2014 and KITTI 2015 folders), `write` (generated
//! scenes to disk).
pub mod middlebury;
pub mod scene;
pub mod synthetic;
pub mod texture;
pub mod write;
