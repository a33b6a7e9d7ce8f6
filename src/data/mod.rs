//! Training and evaluation data: `synthetic` (seeded scenes with exact disparity), `middlebury`
//! (Middlebury 2014 and KITTI 2015 folders), `write` (generated scenes to disk).
pub mod middlebury;
pub mod synthetic;
pub mod write;
