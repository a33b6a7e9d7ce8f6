//! Every WGSL module, embedded at build time from shaders/. Each module is the shared prelude
//! (bindings, indexing helpers) followed by one kernel family's forward and backward entry points.
use std::sync::OnceLock;

const PRELUDE: &str = include_str!("../../shaders/prelude.wgsl");

/// (name, source without prelude) of each kernel family.
pub const FAMILIES: &[(&str, &str)] = &[
    ("unary", include_str!("../../shaders/unary.wgsl")),
    ("binary", include_str!("../../shaders/binary.wgsl")),
    ("reduce", include_str!("../../shaders/reduce.wgsl")),
    ("softmax", include_str!("../../shaders/softmax.wgsl")),
    ("matmul", include_str!("../../shaders/matmul.wgsl")),
    ("layout", include_str!("../../shaders/layout.wgsl")),
];

fn composed() -> &'static Vec<(&'static str, String)> {
    static ALL: OnceLock<Vec<(&'static str, String)>> = OnceLock::new();
    ALL.get_or_init(|| FAMILIES.iter().map(|(n, s)| (*n, format!("{PRELUDE}\n{s}"))).collect())
}

/// The full source (prelude + family) of a module.
pub fn source(name: &str) -> Option<&'static str> {
    composed().iter().find(|(n, _)| *n == name).map(|(_, s)| s.as_str())
}

/// All modules as (name, full source), for validation.
pub fn all() -> impl Iterator<Item = (&'static str, &'static str)> {
    composed().iter().map(|(n, s)| (*n, s.as_str()))
}
