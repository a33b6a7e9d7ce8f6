pub mod module;
pub mod runner;
