//! Every WGSL module, embedded at build time from shaders/. Each module is the shared prelude
//! (bindings, indexing helpers) followed by one kernel family's forward and backward entry points.
use std::sync::OnceLock;

const PRELUDE: &str = include_str!("../../shaders/prelude.wgsl");

/// (name, source without prelude) of each kernel family.
pub const FAMILIES: &[(&str, &str)] = &[
    ("unary", include_str!("../../shaders/unary.wgsl")),
    ("attention", include_str!("../../shaders/attention.wgsl")),
    ("binary", include_str!("../../shaders/binary.wgsl")),
    ("cast", include_str!("../../shaders/cast.wgsl")),
    ("conv2d", include_str!("../../shaders/conv2d.wgsl")),
    ("reduce", include_str!("../../shaders/reduce.wgsl")),
    ("softmax", include_str!("../../shaders/softmax.wgsl")),
    ("matmul", include_str!("../../shaders/matmul.wgsl")),
    ("norm", include_str!("../../shaders/norm.wgsl")),
    ("grid_sample", include_str!("../../shaders/grid_sample.wgsl")),
    ("layout", include_str!("../../shaders/layout.wgsl")),
    ("resample", include_str!("../../shaders/resample.wgsl")),
    ("cost_volume", include_str!("../../shaders/cost_volume.wgsl")),
    ("disparity", include_str!("../../shaders/disparity.wgsl")),
    ("gru", include_str!("../../shaders/gru.wgsl")),
    ("geometry", include_str!("../../shaders/geometry.wgsl")),
    ("window", include_str!("../../shaders/window.wgsl")),
    ("peak", include_str!("../../shaders/peak.wgsl")),
    ("optim", include_str!("../../shaders/optim.wgsl")),
];

/// Families with a section between `// #ifdef SUBGROUPS` and `// #endif` get a second module,
/// `<name>+subgroups`, that keeps it; the plain module drops it, so that devices without the
/// SUBGROUP feature can still create it.
fn composed() -> &'static Vec<(&'static str, String)> {
    static ALL: OnceLock<Vec<(&'static str, String)>> = OnceLock::new();
    ALL.get_or_init(|| {
        let mut v = Vec::new();
        for (n, s) in FAMILIES {
            v.push((*n, compose(&section(s, false))));
            if s.contains("// #ifdef SUBGROUPS") {
                let name: &'static str = Box::leak(format!("{n}+subgroups").into_boxed_str());
                v.push((name, compose(&section(s, true))));
            }
        }
        v
    })
}

fn section(src: &str, subgroups: bool) -> String {
    let mut keep = true;
    let mut out = String::new();
    for line in src.lines() {
        match line.trim() {
            "// #ifdef SUBGROUPS" => keep = subgroups,
            "// #endif" => keep = true,
            _ if keep => {
                out += line;
                out.push('\n');
            }
            _ => {}
        }
    }
    out
}

/// Prelude + family, with the family's `enable` directives hoisted to the top (WGSL wants them
/// before any declaration).
fn compose(family: &str) -> String {
    let (directives, body): (Vec<&str>, Vec<&str>) = family.lines().partition(|l| l.trim_start().starts_with("enable "));
    format!("{}\n{PRELUDE}\n{}", directives.join("\n"), body.join("\n"))
}

/// The full source (prelude + family) of a module.
pub fn source(name: &str) -> Option<&'static str> {
    composed().iter().find(|(n, _)| *n == name).map(|(_, s)| s.as_str())
}

/// All modules as (name, full source), for validation.
pub fn all() -> impl Iterator<Item = (&'static str, &'static str)> {
    composed().iter().map(|(n, s)| (*n, s.as_str()))
}
