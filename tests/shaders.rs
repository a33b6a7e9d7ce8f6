//! Every embedded WGSL module parses and validates with naga (the same front end wgpu uses).
use geostereo::gpu::shaders;

#[test]
fn every_shader_validates_with_naga() {
    let mut failures = Vec::new();
    let mut count = 0;
    for (name, src) in shaders::all() {
        count += 1;
        let module = match naga::front::wgsl::parse_str(src) {
            Ok(m) => m,
            Err(e) => {
                failures.push(format!("{name}: {}", e.emit_to_string(src)));
                continue;
            }
        };
        let mut v = naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::all());
        if let Err(e) = v.validate(&module) {
            failures.push(format!("{name}: {}", e.emit_to_string(src)));
        }
        assert!(!module.entry_points.is_empty(), "{name} has no entry point");
    }
    assert!(count > shaders::FAMILIES.len(), "the subgroup variants are validated too");
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

#[test]
fn every_family_has_forward_and_backward_entry_points() {
    for (name, src) in shaders::all() {
        let module = naga::front::wgsl::parse_str(src).unwrap();
        let entries: Vec<&str> = module.entry_points.iter().map(|e| e.name.as_str()).collect();
        if name.starts_with("peak") {
            continue; // device probes for the benchmark, not a layer
        }
        if name == "optim" {
            // An optimizer step is not differentiated: its passes are the moments and the update.
            assert!(entries.contains(&"adamw_moments") && entries.contains(&"adamw_param"), "optim: {entries:?}");
            continue;
        }
        let fwd = entries.iter().any(|e| e.contains("forward") || *e == "gather");
        // matmul and reduce backward through other ops; a cast's backward is the opposite cast.
        let bwd = entries.iter().any(|e| e.contains("backward")) || name.starts_with("matmul") || name == "reduce" || name == "cast";
        assert!(fwd && bwd, "{name}: entry points {entries:?}");
    }
}
