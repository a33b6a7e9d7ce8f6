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
    // A family's entries over its modules: plain, `+subgroups`, and one per generated entry.
    let mut families: std::collections::BTreeMap<&str, Vec<String>> = Default::default();
    for (name, src) in shaders::all() {
        let module = naga::front::wgsl::parse_str(src).unwrap();
        let family = name.split(':').next().unwrap_or(name).trim_end_matches("+subgroups");
        families.entry(family).or_default().extend(module.entry_points.iter().map(|e| e.name.clone()));
    }
    for (name, entries) in &families {
        let entries: Vec<&str> = entries.iter().map(|e| e.as_str()).collect();
        if name.starts_with("peak") {
            continue; // device probes for the benchmark, not a layer
        }
        if *name == "optim" {
            // An optimizer step is not differentiated: its passes are the update and clipping's sum.
            assert!(entries.contains(&"adamw") && entries.contains(&"grad_sq_sum"), "optim: {entries:?}");
            continue;
        }
        let fwd = entries.iter().any(|e| e.contains("forward") || *e == "gather");
        // matmul and reduce backward through other ops; a cast's backward is the opposite cast.
        let bwd = entries.iter().any(|e| e.contains("backward")) || name.starts_with("matmul") || *name == "reduce" || *name == "cast";
        assert!(fwd && bwd, "{name}: entry points {entries:?}");
    }
}

/// What Metal, DX12 and Vulkan drivers get: every module translates with naga to MSL (2.4),
/// HLSL (SM 6.2) and SPIR-V (1.3), and the plain modules (the ones created on devices without
/// the SUBGROUP feature) validate without the subgroup capabilities.
#[test]
fn every_shader_translates_to_msl_hlsl_and_spirv() {
    use naga::valid::{Capabilities, ValidationFlags, Validator};
    let subgroup_caps = Capabilities::SUBGROUP | Capabilities::SUBGROUP_BARRIER | Capabilities::SUBGROUP_VERTEX_STAGE;
    let mut failures = Vec::new();
    for (name, src) in shaders::all() {
        let module = naga::front::wgsl::parse_str(src).unwrap();
        let plain = !name.contains("+subgroups");
        let caps = if plain { Capabilities::all() - subgroup_caps } else { Capabilities::all() };
        let info = match Validator::new(ValidationFlags::all(), caps).validate(&module) {
            Ok(i) => i,
            Err(e) => {
                failures.push(format!("{name} (capabilities {caps:?}): {}", e.emit_to_string(src)));
                continue;
            }
        };
        // The overrides at their defaults, as wgpu resolves them at pipeline creation.
        let (module, info) = naga::back::pipeline_constants::process_overrides(&module, &info, None, &Default::default()).unwrap();
        let (module, info) = (module.as_ref(), info.as_ref());
        let msl = naga::back::msl::Options { lang_version: (2, 4), ..Default::default() };
        if let Err(e) = naga::back::msl::write_string(module, info, &msl, &Default::default()) {
            failures.push(format!("{name} to MSL: {e}"));
        }
        let hlsl = naga::back::hlsl::Options { shader_model: naga::back::hlsl::ShaderModel::V6_2, ..Default::default() };
        let mut out = String::new();
        if let Err(e) = naga::back::hlsl::Writer::new(&mut out, &hlsl, &Default::default()).write(module, info, None) {
            failures.push(format!("{name} to HLSL: {e}"));
        }
        let spv = naga::back::spv::Options { lang_version: (1, 3), ..Default::default() };
        if let Err(e) = naga::back::spv::write_vec(module, info, &spv, None) {
            failures.push(format!("{name} to SPIR-V: {e}"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

/// The typed entry constants that build.rs writes (what every dispatch names) are exactly the
/// compute entry points naga finds: each constant names a compute entry of its module, and each
/// compute entry of a module has a constant (a SUBGROUPS-section entry only in `<family>+subgroups`,
/// a generated one only in its own module, `<family>[+subgroups]:<entry>`).
#[test]
fn the_typed_entry_constants_are_the_modules_entry_points() {
    use std::collections::BTreeSet;
    let mut found = BTreeSet::new();
    for (name, src) in shaders::all() {
        let module = naga::front::wgsl::parse_str(src).unwrap();
        let family_of = |m: &'static str| m.split(':').next().unwrap_or(m).trim_end_matches("+subgroups");
        let family = family_of(name);
        if name.contains(':') {
            assert_eq!(module.entry_points.len(), 1, "{name}: one generated entry per module");
        }
        for e in module.entry_points.iter().filter(|e| e.stage == naga::ShaderStage::Compute) {
            let here = shaders::ENTRIES.iter().find(|c| c.name == e.name && family_of(c.module) == family);
            let c = here.unwrap_or_else(|| panic!("{name}: entry point {} has no constant in gpu::entries", e.name));
            assert!(c.module == name || c.module == family, "{name}: {} is declared in module {}", e.name, c.module);
            found.insert((c.module, c.name));
        }
    }
    let constants: BTreeSet<(&str, &str)> = shaders::ENTRIES.iter().map(|c| (c.module, c.name)).collect();
    assert_eq!(constants.len(), shaders::ENTRIES.len(), "a constant is listed twice");
    let missing: Vec<_> = constants.difference(&found).collect();
    assert!(missing.is_empty(), "constants without a compute entry point: {missing:?}");
    assert_eq!(shaders::entries::matmul::FORWARD_SG.module, "matmul+subgroups:forward_sg");
    assert_eq!(shaders::entries::conv2d::FORWARD_DW3S2.module, "conv2d");
    assert_eq!(shaders::entries::matmul::FORWARD.module, "matmul");
    assert_eq!(shaders::entries::attention::named("forward_lanes_8"), shaders::entries::attention::FORWARD_LANES_8);
}
