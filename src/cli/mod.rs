pub mod eval;
pub mod module;
pub mod predict;
