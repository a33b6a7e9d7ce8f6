//! Embeds the shaders: every `shaders/<family>.wgsl` (prelude.wgsl aside) is a kernel family, and
//! each `shaders/generated/<family>_<part>.wgsl` (written by shaders/gen/) is appended to its
//! family. Writes `$OUT_DIR/shaders.rs` with the family table and one typed constant per compute
//! entry point (`entries::<family>::<ENTRY>`), so a misspelt shader or entry name is a compile
//! error, not a failure at run time. Entry points inside `// #ifdef SUBGROUPS` sections belong
//! to the `<family>+subgroups` module (src/gpu/shaders.rs).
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

/// (entry name, inside a SUBGROUPS section) of each `@compute` function, in order.
fn compute_entries(src: &str) -> Vec<(String, bool)> {
    let (mut out, mut in_sg, mut pending) = (Vec::new(), false, false);
    for line in src.lines() {
        let t = line.trim();
        match t {
            "// #ifdef SUBGROUPS" => in_sg = true,
            "// #endif" => in_sg = false,
            _ => {}
        }
        if t.starts_with("//") {
            continue;
        }
        if t.contains("@compute") {
            pending = true;
        }
        if pending {
            if let Some(i) = t.find("fn ") {
                let name: String = t[i + 3..].chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
                out.push((name, in_sg));
                pending = false;
            }
        }
    }
    out
}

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
        let src: String = files.iter().map(|p| fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))).collect();
        writeln!(consts, "    pub mod {fam} {{\n        use crate::gpu::Entry;").unwrap();
        let mut names = Vec::new();
        for (name, sg) in compute_entries(&src) {
            let module = if sg { format!("{fam}+subgroups") } else { fam.clone() };
            let c = name.to_uppercase();
            writeln!(consts, "        pub const {c}: Entry = Entry {{ module: {module:?}, name: {name:?} }};").unwrap();
            writeln!(all, "    entries::{fam}::{c},").unwrap();
            names.push(c);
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
