//! Embeds the shaders: every `shaders/<family>.wgsl` (prelude.wgsl aside) is a kernel family, and
//! each `shaders/generated/<family>_<part>.wgsl` (written by shaders/gen/) is appended to its
//! family. Writes `$OUT_DIR/shaders.rs` with the family table and one typed constant per compute
//! entry point (`entries::<family>::<ENTRY>`), so a misspelt shader or entry name is a compile
//! error, not a failure at run time. Entry points inside `// #ifdef SUBGROUPS` sections belong
//! to the `<family>+subgroups` module, each generated one to a module of its own,
//! `<family>[+subgroups]:<entry>` (src/gpu/shaders.rs).
use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};

fn wgsl_files(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.expect("a directory entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "wgsl"))
        .collect();
    v.sort();
    v
}

fn stem(p: &Path) -> String {
    p.file_stem().expect("a file name").to_string_lossy().into_owned()
}

#[allow(dead_code)] // without_entries is for src/gpu/shaders.rs
#[path = "src/gpu/wgsl_scan.rs"]
mod wgsl_scan;

fn main() {
    let root = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("CARGO_MANIFEST_DIR"));
    let shaders = root.join("shaders");
    println!("cargo:rerun-if-changed=shaders");
    let hand: Vec<PathBuf> = wgsl_files(&shaders).into_iter().filter(|p| stem(p) != "prelude").collect();
    let generated = wgsl_files(&shaders.join("generated"));
    let families: Vec<String> = hand.iter().map(|p| stem(p)).collect();
    let mut table = String::from("/// (family, its source files in order: the hand-written one, then its generated parts).\n");
    table += "pub const FAMILIES: &[(&str, &[&str])] = &[\n";
    let mut consts = String::from("/// One constant per compute entry point, named after it.\npub mod entries {\n");
    let mut all = String::from("/// Every entry point of `entries`.\npub const ENTRIES: &[Entry] = &[\n");
    for (fam, path) in families.iter().zip(&hand) {
        // A generated file belongs to the longest family name it starts with (then '_').
        let parts: Vec<&PathBuf> = generated
            .iter()
            .filter(|g| {
                let s = stem(g);
                let owner = families.iter().filter(|f| s.starts_with(&format!("{f}_"))).max_by_key(|f| f.len());
                owner == Some(fam)
            })
            .collect();
        let files: Vec<&PathBuf> = std::iter::once(path).chain(parts).collect();
        let includes: Vec<String> = files.iter().map(|p| format!("include_str!({:?})", p.display().to_string())).collect();
        writeln!(table, "    ({fam:?}, &[{}]),", includes.join(", ")).unwrap();
        writeln!(consts, "    pub mod {fam} {{\n        use crate::gpu::Entry;").unwrap();
        let mut names = Vec::new();
        for (i, file) in files.iter().enumerate() {
            let src = fs::read_to_string(file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
            for (name, sg) in wgsl_scan::compute_entries(&src) {
                let family = if sg { format!("{fam}+subgroups") } else { fam.clone() };
                // A generated entry is a module of its own (src/gpu/shaders.rs).
                let module = if i == 0 { family } else { format!("{family}:{name}") };
                let c = name.to_uppercase();
                writeln!(consts, "        pub const {c}: Entry = Entry {{ module: {module:?}, name: {name:?} }};").unwrap();
                writeln!(all, "    entries::{fam}::{c},").unwrap();
                names.push(c);
            }
        }
        writeln!(consts, "        pub const ALL: &[Entry] = &[{}];", names.join(", ")).unwrap();
        consts += "        /// The entry called `name`, found at compile time in a const context (a misspelt name\n";
        consts += "        /// does not compile there).\n";
        consts += "        pub const fn named(name: &str) -> Entry {\n            crate::gpu::shaders::find(ALL, name)\n        }\n";
        consts += "    }\n";
    }
    table += "];\n";
    consts += "}\n";
    all += "];\n";
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("OUT_DIR")).join("shaders.rs");
    fs::write(&out, table + &consts + &all).unwrap_or_else(|e| panic!("{}: {e}", out.display()));
}
