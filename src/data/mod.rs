//! Training and evaluation data: `synthetic` (seeded scenes with exact disparity), `middlebury`
//! (Middlebury 2014 and KITTI 2015 folders).
pub mod middlebury;
pub mod synthetic;
