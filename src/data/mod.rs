//! Training and evaluation data. `synthetic`: seeded scenes with exact disparity.
pub mod synthetic;
