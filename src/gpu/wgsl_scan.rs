//! Line-level scans of WGSL sources, shared by build.rs (the typed entry constants) and
//! src/gpu/shaders.rs (composing the modules): the compute entry points of a source, and a source
//! without some of them. Entry functions are written with the closing brace alone at column 0.

/// (entry name, inside a `// #ifdef SUBGROUPS` section) of each `@compute` function, in order.
pub fn compute_entries(src: &str) -> Vec<(String, bool)> {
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
            if let Some(name) = fn_name(t) {
                out.push((name, in_sg));
                pending = false;
            }
        }
    }
    out
}

/// `src` without its compute entry points other than `keep` (all of them for None); every other
/// line (declarations, helper functions, section markers) stays.
pub fn without_entries(src: &str, keep: Option<&str>) -> String {
    let mut out = String::new();
    let mut attrs: Vec<&str> = Vec::new();
    let mut skipping = false;
    for line in src.lines() {
        let t = line.trim();
        if skipping {
            skipping = line != "}";
            continue;
        }
        if !attrs.is_empty() || (t.contains("@compute") && !t.starts_with("//")) {
            attrs.push(line);
            if let Some(name) = fn_name(t) {
                if keep == Some(name.as_str()) {
                    attrs.iter().for_each(|l| {
                        out += l;
                        out.push('\n');
                    });
                } else {
                    skipping = !line.ends_with('}');
                }
                attrs.clear();
            }
            continue;
        }
        out += line;
        out.push('\n');
    }
    out
}

fn fn_name(t: &str) -> Option<String> {
    let i = t.find("fn ")?;
    Some(t[i + 3..].chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    const SRC: &str = "@group(0) @binding(1) var<storage, read_write> b1: array<f32>;
fn helper(x: f32) -> f32 {
    return x;
}
// #ifdef SUBGROUPS
@compute @workgroup_size(8)
fn a(@builtin(global_invocation_id) gid: vec3<u32>) {
    if (gid.x > 0u) {
        b1[0] = helper(1.0);
    }
}
// #endif
@compute @workgroup_size(64) fn b(@builtin(global_invocation_id) gid: vec3<u32>) {
    b1[1] = 2.0;
}
";

    #[test]
    fn entries_and_their_sections() {
        assert_eq!(compute_entries(SRC), [("a".to_string(), true), ("b".to_string(), false)]);
    }

    #[test]
    fn without_entries_keeps_declarations_helpers_markers_and_the_kept_entry() {
        let only_b = without_entries(SRC, Some("b"));
        assert!(only_b.contains("fn helper") && only_b.contains("var<storage") && only_b.contains("// #ifdef SUBGROUPS"));
        assert!(!only_b.contains("fn a(") && !only_b.contains("helper(1.0)") && only_b.contains("b1[1] = 2.0;"));
        assert_eq!(compute_entries(&only_b), [("b".to_string(), false)]);
        let none = without_entries(SRC, None);
        assert!(compute_entries(&none).is_empty() && none.contains("fn helper") && none.contains("// #endif"), "{none}");
        assert_eq!(without_entries(SRC, Some("a")).matches("@compute").count(), 1);
    }
}
