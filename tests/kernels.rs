//! Kernel-level regression tests: every op of `geostereo kernel`, forward and backward, against the
//! PyTorch fixtures in tests/fixtures/ops (made by tests/fixtures/generate.py), plus a
//! finite-difference check of every backward against the f64 CPU reference.
mod common;
use common::reference::{eval, RefTensor};
use common::{device, entries_run, load_fixtures, worst};
use geostereo::ops::registry::{self, resolve_attrs};
use std::collections::BTreeMap;

/// f32 parity with PyTorch (computed in f64), as the issue sets it.
const ABS: f64 = 1e-5;
const REL: f64 = 1e-4;

#[test]
fn every_op_matches_pytorch_forward_and_backward() {
    let dev = device();
    let mut failures = Vec::new();
    for fx in load_fixtures() {
        let got = match registry::run_op(&dev, &fx.op, &fx.inputs, &fx.attrs, Some(&fx.grad_output)) {
            Ok(g) => g,
            Err(e) => {
                failures.push(format!("{}: {e}", fx.name));
                continue;
            }
        };
        let out = &got["output"];
        if out.shape != fx.output.shape {
            failures.push(format!("{}: output shape {:?}, torch {:?}", fx.name, out.shape, fx.output.shape));
            continue;
        }
        if let Some((i, ex, g)) = worst(&out.data, &fx.output.data, ABS, REL) {
            failures.push(format!("{}: output[{i}] = {g}, torch {} (excess {ex:e})", fx.name, fx.output.data[i]));
        }
        for (n, want) in &fx.expected {
            match got.get(n) {
                Some(g) if g.shape == want.shape => {
                    if let Some((i, ex, v)) = worst(&g.data, &want.data, ABS, REL) {
                        failures.push(format!("{}: {n}[{i}] = {v}, torch {} (excess {ex:e})", fx.name, want.data[i]));
                    }
                }
                _ => failures.push(format!("{}: result {n} missing or mis-shaped", fx.name)),
            }
        }
        for (n, want) in &fx.grads {
            let g = &got[&format!("grad_{n}")];
            assert_eq!(g.shape, want.shape, "{}: grad_{n} shape", fx.name);
            if let Some((i, ex, v)) = worst(&g.data, &want.data, ABS, REL) {
                failures.push(format!("{}: grad_{n}[{i}] = {v}, torch {} (excess {ex:e})", fx.name, want.data[i]));
            }
        }
    }
    assert!(failures.is_empty(), "{} mismatches:\n{}", failures.len(), failures.join("\n"));
}

/// Runs every fixture of `ops` on `dev` (forward and backward against PyTorch); the names run.
fn fixtures_match_on(dev: &geostereo::Device, ops: &[&str]) -> Vec<String> {
    let mut names = Vec::new();
    for fx in load_fixtures().into_iter().filter(|f| ops.contains(&f.op.as_str())) {
        let got = registry::run_op(dev, &fx.op, &fx.inputs, &fx.attrs, Some(&fx.grad_output)).unwrap();
        assert!(worst(&got["output"].data, &fx.output.data, ABS, REL).is_none(), "{}", fx.name);
        for (k, want) in &fx.grads {
            assert!(worst(&got[&format!("grad_{k}")].data, &want.data, ABS, REL).is_none(), "{}: grad_{k}", fx.name);
        }
        names.push(fx.name);
    }
    names
}

/// The portable matmul and conv kernels (what GPUs run for shapes the tiled kernels leave, and
/// where those are off) against the same fixtures, on the CPU adapter too.
#[test]
fn portable_kernels_match_pytorch() {
    let dev = device();
    dev.set_simd_subgroups(false).unwrap();
    dev.set_tiled_kernels(false);
    assert!(fixtures_match_on(&dev, &["matmul", "linear", "conv2d", "conv_transpose2d"]).len() >= 20);
}

/// The workgroup-memory tiled matmul, implicit-GEMM conv2d and flash-style attention (what
/// discrete and integrated GPUs run) forced on the CPU adapter, against every matmul, linear,
/// conv and attention fixture: odd shapes, 1-D operands, broadcast batches, a product spanning
/// many 64 x 64 tiles (257 x 129 @ 129 x 300), convs with partial channel and pixel tiles,
/// groups and strides, attention over several query and key blocks with causal and float masks,
/// forward and backward.
#[test]
fn tiled_kernels_match_pytorch() {
    let dev = device();
    dev.set_simd_subgroups(false).unwrap();
    dev.set_tiled_kernels(true);
    let names = fixtures_match_on(&dev, &["matmul", "linear"]);
    assert!(names.iter().any(|n| n.contains("many_tiles")) && names.len() >= 10, "{names:?}");
    let names = fixtures_match_on(&dev, &["conv2d", "conv_transpose2d"]);
    assert!(names.iter().any(|n| n.contains("conv2d_tiled_groups")) && names.len() >= 20, "{names:?}");
    let names = fixtures_match_on(&dev, &["scaled_dot_product_attention"]);
    assert!(names.iter().filter(|n| n.contains("sdpa_tiled")).count() == 2 && names.len() >= 10, "{names:?}");
}

/// The device where it runs the subgroup kernels (the 8-lane CPU adapter); None, said, elsewhere
/// (the matrix's portable, 4- and 16-lane rows).
fn subgroup_device() -> Option<geostereo::Device> {
    let dev = device();
    if !dev.simd_subgroups() {
        eprintln!("skipped: {} runs no subgroup kernels", dev.adapter_name());
        return None;
    }
    Some(dev)
}

/// On CPU adapters with 8-lane subgroups conv2d packs its operands into textures and runs
/// forward_tex (lavapipe fetches texels vectorized, buffer elements lane by lane): every conv
/// fixture (groups, strides, dilation, odd channel counts the packs zero-pad, transposed convs
/// through it) against PyTorch on that path, and again on the buffer kernel forward_sg it replaces.
#[test]
fn texture_and_buffer_subgroup_convs_match_pytorch() {
    let Some(dev) = subgroup_device() else { return };
    for textures in [true, false] {
        dev.set_texture_kernels(textures);
        let mut names = Vec::new();
        let ran = entries_run(&dev, || names = fixtures_match_on(&dev, &["conv2d", "conv_transpose2d"]));
        assert!(names.len() >= 20, "{names:?}");
        let has = |e: &str| ran.iter().any(|l| l == e);
        assert_eq!(has("conv2d:forward_tex") && has("conv2d:pack_input") && has("conv2d:pack_weight"), textures, "{ran:?}");
        assert!(has("conv2d:forward_sg") || textures, "{ran:?}");
    }
    dev.set_texture_kernels(true);
}

/// conv2d on the subgroup device with the engine's entry points that ran, against the f64 reference.
fn conv_against_reference(dev: &geostereo::Device, x: (Vec<usize>, usize), w: (Vec<usize>, usize), attrs: &[(&str, &str)]) -> Vec<String> {
    let host = |(shape, seed): (Vec<usize>, usize)| {
        let n: usize = shape.iter().product();
        geostereo::io::safetensors::HostTensor { shape, data: (0..n).map(|i| (((i + seed) * 37 % 101) as f32 - 50.0) / 50.0).collect() }
    };
    let inputs: BTreeMap<String, _> = [("input".to_string(), host(x)), ("weight".to_string(), host(w))].into_iter().collect();
    let attrs: BTreeMap<String, String> = attrs.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect();
    let mut got = BTreeMap::new();
    let ran = entries_run(dev, || got = registry::run_op(dev, "conv2d", &inputs, &attrs, None).unwrap());
    let ins: BTreeMap<String, RefTensor> = inputs.iter().map(|(k, v)| (k.clone(), to_ref(v))).collect();
    let want = eval("conv2d", &ins, &resolve_attrs(registry::find("conv2d").unwrap(), &attrs).unwrap()).unwrap();
    assert_eq!(got["output"].shape, want.shape);
    let want: Vec<f32> = want.data.iter().map(|&v| v as f32).collect();
    assert!(worst(&got["output"].data, &want, ABS, REL).is_none(), "{:?} vs {want:?}", got["output"].data);
    ran
}

/// Depthwise convs over rows of whole vec4s: strips run forward_dw4 and backward_weight_dw4,
/// 3x3s with padding 1 forward_dw3 and backward_weight_dw3 (input gradients too, as convs with
/// the flipped taps), strided 3x3s forward_dw3s2, against PyTorch (and the f64 reference); a 3x3
/// over rows of 4 k + 2 floats keeps forward_dw, a strided one the general forward.
#[test]
fn depthwise_convs_on_vec4_rows() {
    let dev = device();
    let dw3 = ["conv2d:forward_dw3", "conv2d_backward_weight:backward_weight_dw3"];
    let dw4 = ["conv2d:forward_dw4", "conv2d_backward_weight:backward_weight_dw4"];
    let dw3s2 = ["conv2d:forward_dw3s2"];
    for (prefix, want, count) in [("conv2d_dw4_", &dw4[..], 5), ("conv2d_dw3_", &dw3[..], 3), ("conv2d_dw3s2_", &dw3s2[..], 2)] {
        let mut names = Vec::new();
        let ran = entries_run(&dev, || {
            for fx in load_fixtures().into_iter().filter(|f| f.name.starts_with(prefix)) {
                let got = registry::run_op(&dev, &fx.op, &fx.inputs, &fx.attrs, Some(&fx.grad_output)).unwrap();
                assert!(worst(&got["output"].data, &fx.output.data, ABS, REL).is_none(), "{}", fx.name);
                for (k, want) in &fx.grads {
                    assert!(worst(&got[&format!("grad_{k}")].data, &want.data, ABS, REL).is_none(), "{}: grad_{k}", fx.name);
                }
                names.push(fx.name);
            }
        });
        assert_eq!(names.len(), count, "{names:?}");
        let has = |e: &str| ran.iter().any(|l| l == e);
        assert!(want.iter().all(|e| has(e)) && !has("conv2d:forward_dw"), "{ran:?}");
    }
    let odd = conv_against_reference(&dev, (vec![1, 3, 6, 10], 2), (vec![3, 1, 3, 3], 4), &[("padding", "1"), ("groups", "3")]);
    let vec4_kernel = |l: &String| l == "conv2d:forward_dw3" || l == "conv2d:forward_dw4" || l == "conv2d:forward_dw3s2";
    assert!(odd.iter().any(|l| l == "conv2d:forward_dw") && !odd.iter().any(vec4_kernel), "{odd:?}");
    // Stride 2: odd heights (the last output row's taps past the map), one and several
    // workgroups of columns, two rows in all; rows of 4 k + 2 outputs keep the general kernel.
    let s2 = [("padding", "1"), ("stride", "2")];
    for (x, c) in [(vec![1, 3, 9, 16], 3), (vec![2, 5, 7, 72], 5), (vec![1, 2, 2, 8], 2)] {
        let groups = c.to_string();
        let ran = conv_against_reference(&dev, (x, 3), (vec![c, 1, 3, 3], 1), &[s2[0], s2[1], ("groups", &groups)]);
        assert!(ran.iter().any(|l| l == "conv2d:forward_dw3s2") && !ran.iter().any(|l| l == "conv2d:forward"), "{ran:?}");
    }
    let ran = conv_against_reference(&dev, (vec![1, 2, 6, 12], 3), (vec![2, 1, 3, 3], 1), &[s2[0], s2[1], ("groups", "2")]);
    assert!(ran.iter().any(|l| l == "conv2d:forward") && !ran.iter().any(vec4_kernel), "{ran:?}");
}

/// Reductions over one contiguous run per output in whole vec4s (a full sum, long chunked ones,
/// long rows) read vec4s (forward_vec4), against PyTorch; a strided one keeps forward.
#[test]
fn contiguous_reductions_read_vec4s() {
    let dev = device();
    for (names, entry) in [
        (&["sum_all_4x6", "sum_long_5000", "sum_long_rows_2x4500", "mean_long_5000", "amax_long_rows_2x4500"][..], "forward_vec4"),
        (&["sum_d1_3x5x7", "mean_d02_keep_3x5x7"][..], "forward"),
    ] {
        let fixtures: Vec<_> = load_fixtures().into_iter().filter(|f| names.contains(&f.name.as_str())).collect();
        assert_eq!(fixtures.len(), names.len());
        for fx in fixtures {
            let ran = entries_run(&dev, || {
                let got = registry::run_op(&dev, &fx.op, &fx.inputs, &fx.attrs, None).unwrap();
                assert!(worst(&got["output"].data, &fx.output.data, ABS, REL).is_none(), "{}", fx.name);
            });
            // (A chunked reduction's second pass adds the chunks' results on `forward`.)
            let vec4 = ran.iter().any(|l| l.ends_with(":forward_vec4"));
            assert_eq!(vec4, entry == "forward_vec4", "{}: {ran:?}", fx.name);
        }
    }
}

/// Inputs whose rows are whole 256-byte copy rows (W % 64 == 0) are copied into a texture as
/// they lie and packed texture to texture (pack_input_tex): grouped, with channels per group
/// not a multiple of 4 (the pack's zero padding), a batch of 2, strided and dilated, against the
/// f64 reference.
#[test]
fn copied_conv_inputs_pack_like_buffered_ones() {
    let Some(dev) = subgroup_device() else { return };
    type Attrs<'a> = &'a [(&'a str, &'a str)];
    let cases: [(Vec<usize>, Vec<usize>, Attrs); 2] = [
        (vec![2, 6, 5, 64], vec![16, 3, 3, 3], &[("padding", "1"), ("groups", "2")]),
        (vec![1, 9, 4, 128], vec![16, 9, 3, 3], &[("padding", "2"), ("dilation", "2"), ("stride", "1,2")]),
    ];
    for (x, w, attrs) in cases {
        let ran = conv_against_reference(&dev, (x, 1), (w, 5), attrs);
        assert!(ran.iter().any(|l| l == "conv2d:pack_input_tex") && ran.iter().any(|l| l == "conv2d:forward_tex"), "{ran:?}");
    }
}

/// A conv whose packed input would need more texture layers than the device has (input channels
/// / 4 past max_texture_array_layers) runs on the buffer kernel, with the f64 reference's result.
#[test]
fn convs_past_the_texture_limits_run_on_buffers() {
    let Some(dev) = subgroup_device() else { return };
    let cin = 4 * dev.limits().max_texture_array_layers as usize + 4;
    let ran = conv_against_reference(&dev, (vec![1, cin, 3, 2], 0), (vec![2, cin, 3, 3], 3), &[("padding", "1")]);
    assert!(ran.iter().any(|l| l == "conv2d:forward_sg") && !ran.iter().any(|l| l.contains("tex")), "{ran:?}");
}

#[test]
fn every_op_in_the_runner_has_fixtures() {
    let ops: std::collections::BTreeSet<String> = load_fixtures().into_iter().map(|f| f.op).collect();
    let missing: Vec<&str> = registry::OPS.iter().map(|o| o.name).filter(|n| !ops.contains(*n)).collect();
    assert!(missing.is_empty(), "ops without PyTorch fixtures: {missing:?}");
}

fn to_ref(h: &geostereo::io::safetensors::HostTensor) -> RefTensor {
    RefTensor::new(h.shape.clone(), h.data.iter().map(|&v| v as f64).collect())
}

#[test]
fn f64_reference_matches_pytorch() {
    let mut failures = Vec::new();
    for fx in load_fixtures() {
        let spec = registry::find(&fx.op).unwrap();
        let attrs = resolve_attrs(spec, &fx.attrs).unwrap();
        let ins: BTreeMap<String, RefTensor> = fx.inputs.iter().map(|(k, v)| (k.clone(), to_ref(v))).collect();
        let out = eval(&fx.op, &ins, &attrs).unwrap();
        assert_eq!(out.shape, fx.output.shape, "{}", fx.name);
        let got: Vec<f32> = out.data.iter().map(|&v| v as f32).collect();
        if let Some((i, ex, g)) = worst(&got, &fx.output.data, 1e-7, 1e-6) {
            failures.push(format!("{}: reference[{i}] = {g}, torch {} (excess {ex:e})", fx.name, fx.output.data[i]));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Inputs larger than this are checked on an evenly spread sample of this many elements (the
/// first and the last included); the parity test checks every element against PyTorch.
const MAX_FD_ELEMENTS: usize = 512;

/// Central differences of L(x) = sum(reference(x) * grad_output) in f64, against the GPU's
/// backward kernels. The tolerance is looser than parity: the GPU side is f32.
#[test]
fn every_backward_matches_finite_differences() {
    let dev = device();
    let h = 1e-5;
    let mut failures = Vec::new();
    let mut checked = 0usize;
    for fx in load_fixtures() {
        // Tied maxima are a kink: central differences see one side only. PyTorch's tie rule
        // (the gradient split evenly) is checked by the parity test instead.
        if fx.name.contains("ties") {
            continue;
        }
        // Rounding to f16 is piecewise constant; PyTorch (and we) pass the gradient straight
        // through, which the parity test checks.
        if fx.op == "to" {
            continue;
        }
        let spec = registry::find(&fx.op).unwrap();
        let attrs = resolve_attrs(spec, &fx.attrs).unwrap();
        let gout: Vec<f64> = fx.grad_output.data.iter().map(|&v| v as f64).collect();
        let base: BTreeMap<String, RefTensor> = fx.inputs.iter().map(|(k, v)| (k.clone(), to_ref(v))).collect();
        let loss = |ins: &BTreeMap<String, RefTensor>| -> f64 {
            eval(&fx.op, ins, &attrs).unwrap().data.iter().zip(&gout).map(|(a, b)| a * b).sum()
        };
        let gpu = registry::run_op(&dev, &fx.op, &fx.inputs, &fx.attrs, Some(&fx.grad_output)).unwrap();
        for name in fx.inputs.keys().filter(|n| !fx.nograd.contains(n)) {
            let mut ins = base.clone();
            let n = ins[name].data.len();
            // Large inputs (the many-tile matmul) get an evenly spread sample of their elements:
            // each difference costs two reference evaluations.
            let picks: Vec<usize> = if n <= MAX_FD_ELEMENTS {
                (0..n).collect()
            } else {
                (0..MAX_FD_ELEMENTS).map(|j| j * (n - 1) / (MAX_FD_ELEMENTS - 1)).collect()
            };
            let mut fd = Vec::with_capacity(picks.len());
            for &i in &picks {
                let x0 = base[name].data[i];
                ins.get_mut(name).unwrap().data[i] = x0 + h;
                let lp = loss(&ins);
                ins.get_mut(name).unwrap().data[i] = x0 - h;
                let lm = loss(&ins);
                ins.get_mut(name).unwrap().data[i] = x0;
                fd.push(((lp - lm) / (2.0 * h)) as f32);
            }
            checked += picks.len();
            let g = &gpu[&format!("grad_{name}")];
            let got: Vec<f32> = picks.iter().map(|&i| g.data[i]).collect();
            if let Some((j, ex, v)) = worst(&got, &fd, 1e-4, 1e-3) {
                failures.push(format!("{}: grad_{name}[{}] = {v}, finite difference {} (excess {ex:e})", fx.name, picks[j], fd[j]));
            }
        }
    }
    assert!(checked > 1000);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Head dims between the unrolled ones (12, 24: 96 channels over 4 heads) run zero-padded on the
/// next unrolled kernel; forward and gradients against the f64 reference and its central
/// differences, causal and not.
#[test]
fn attention_with_padded_head_dims_matches_the_f64_reference() {
    use geostereo::io::safetensors::HostTensor;
    let dev = device();
    let mut z = 0x243f6a8885a308d3u64;
    let mut rnd = |n: usize| -> Vec<f32> {
        (0..n)
            .map(|_| {
                z ^= z << 13;
                z ^= z >> 7;
                z ^= z << 17;
                ((z >> 40) as f32 / (1u64 << 24) as f32 * 2.0 - 1.0) * 0.8
            })
            .collect()
    };
    for (d, causal) in [(24usize, false), (12, true), (28, false)] {
        let (b, h, l, s) = (1usize, 2usize, 7usize, if causal { 7 } else { 9 });
        let mut ins = BTreeMap::new();
        for (name, rows) in [("query", l), ("key", s), ("value", s)] {
            ins.insert(name.to_string(), HostTensor { shape: vec![b, h, rows, d], data: rnd(b * h * rows * d) });
        }
        let mut attrs = BTreeMap::new();
        if causal {
            attrs.insert("is_causal".to_string(), "true".to_string());
        }
        let gout = HostTensor { shape: vec![b, h, l, d], data: rnd(b * h * l * d) };
        let gpu = registry::run_op(&dev, "scaled_dot_product_attention", &ins, &attrs, Some(&gout)).unwrap();
        let spec = registry::find("scaled_dot_product_attention").unwrap();
        let ra = resolve_attrs(spec, &attrs).unwrap();
        let base: BTreeMap<String, RefTensor> = ins.iter().map(|(k, v)| (k.clone(), to_ref(v))).collect();
        let want = eval("scaled_dot_product_attention", &base, &ra).unwrap();
        let got = &gpu["output"];
        assert_eq!(got.shape, want.shape);
        let want32: Vec<f32> = want.data.iter().map(|&v| v as f32).collect();
        assert!(worst(&got.data, &want32, ABS, REL).is_none(), "D = {d}: forward off the reference");
        let loss = |ins: &BTreeMap<String, RefTensor>| -> f64 {
            let o = eval("scaled_dot_product_attention", ins, &ra).unwrap();
            o.data.iter().zip(&gout.data).map(|(a, g)| a * *g as f64).sum()
        };
        for name in ["query", "key", "value"] {
            let mut x = base.clone();
            let fd: Vec<f32> = (0..x[name].data.len())
                .map(|i| {
                    let x0 = base[name].data[i];
                    x.get_mut(name).unwrap().data[i] = x0 + 1e-5;
                    let lp = loss(&x);
                    x.get_mut(name).unwrap().data[i] = x0 - 1e-5;
                    let lm = loss(&x);
                    x.get_mut(name).unwrap().data[i] = x0;
                    ((lp - lm) / 2e-5) as f32
                })
                .collect();
            let g = &gpu[&format!("grad_{name}")];
            assert!(worst(&g.data, &fd, 1e-4, 1e-3).is_none(), "D = {d}: grad_{name} off the finite differences");
        }
    }
}

/// An activation recorded on a pending norm output where no gradient is tracked runs inside the
/// norm's kernel (`Kernel::with_epilogue`): PyTorch's norm outputs with each activation applied in
/// f64, on channel blocks of whole vec4s (forward_blocks4, one and two workgroups per block),
/// ragged ones (forward_blocks) and layer norm's rows (forward); with a gradient to track, the
/// activation stays its own kernel.
#[test]
fn norm_epilogues_fuse_activations_where_no_gradient_is_tracked() {
    use geostereo::Tensor;
    let dev = device();
    let names = ["group_norm_instance_2x5x6x8", "group_norm_pieces_2x4x17x19", "group_norm_long_1x2x80x80", "layer_norm_3x5x8"];
    let fixtures: Vec<_> = load_fixtures().into_iter().filter(|f| names.contains(&f.name.as_str())).collect();
    assert_eq!(fixtures.len(), names.len());
    type Act = (&'static str, fn(f64) -> f64);
    let acts: [Act; 4] = [
        ("relu", |v| v.max(0.0)),
        ("relu6", |v| v.clamp(0.0, 6.0)),
        ("leaky_relu", |v| if v > 0.0 { v } else { 0.2 * v }),
        ("silu", |v| v / (1.0 + (-v).exp())),
    ];
    for fx in &fixtures {
        let t = |k: &str| fx.inputs.get(k).map(|h| Tensor::from_slice(&dev, &h.data, &h.shape).unwrap());
        let (x, w, b) = (t("input").unwrap(), t("weight"), t("bias"));
        let norm = |x: &Tensor| -> Tensor {
            if fx.op == "layer_norm" {
                x.layer_norm(&x.shape()[2..], w.as_ref(), b.as_ref(), 1e-5).unwrap()
            } else {
                x.group_norm(fx.attrs["num_groups"].parse().unwrap(), w.as_ref(), b.as_ref(), 1e-5).unwrap()
            }
        };
        for (name, f) in acts {
            let apply = |y: Tensor| match name {
                "relu" => y.relu(),
                "relu6" => y.relu6(),
                "leaky_relu" => y.leaky_relu(0.2),
                _ => y.silu(),
            };
            let want: Vec<f32> = fx.output.data.iter().map(|&v| f(v as f64) as f32).collect();
            let mut got = Vec::new();
            let ran = entries_run(&dev, || got = dev.no_grad(|| apply(norm(&x))).unwrap().to_vec().unwrap());
            assert!(worst(&got, &want, ABS, REL).is_none(), "{} {name}: {got:?} vs {want:?}", fx.name);
            assert!(!ran.iter().any(|l| l.starts_with(&format!("{name}:"))), "{} {name}: {ran:?}", fx.name);
            let entry = match (fx.op.as_str(), x.numel() / x.shape()[..2].iter().product::<usize>()) {
                ("layer_norm", _) => "forward",
                (_, s) if s % 4 == 0 => "forward_blocks4",
                _ => "forward_blocks",
            };
            assert!(ran.iter().any(|l| l == &format!("{}:{entry}", fx.op.replace("instance_norm", "group_norm"))), "{ran:?}");
            // Tracked: the activation's own kernel, and the same values.
            let xg = x.detach().requires_grad_(true);
            let ran = entries_run(&dev, || got = apply(norm(&xg)).unwrap().to_vec().unwrap());
            assert!(worst(&got, &want, ABS, REL).is_none(), "{} {name} tracked", fx.name);
            assert!(ran.iter().any(|l| l.starts_with(&format!("{name}:"))), "{} {name}: {ran:?}", fx.name);
        }
    }
}

/// F.normalize and softmax over columns of 4 k neighbours read vec4s (forward4), others one float
/// at a time.
#[test]
fn column_ops_read_vec4s() {
    let dev = device();
    for (name, entry) in [
        ("normalize_dim1_2x5x3x4", "normalize:forward4"),
        ("normalize_last_3x7", "normalize:forward"),
        ("softmax_vec4_2x3x8", "softmax:forward4"),
        ("log_softmax_vec4_1x5x2x6", "log_softmax:forward4"),
        ("softmax_d1_3x5x7", "softmax:forward"),
    ] {
        let fx = load_fixtures().into_iter().find(|f| f.name == name).unwrap();
        let ran = entries_run(&dev, || {
            let got = registry::run_op(&dev, &fx.op, &fx.inputs, &fx.attrs, None).unwrap();
            assert!(worst(&got["output"].data, &fx.output.data, ABS, REL).is_none(), "{}", fx.name);
        });
        assert_eq!(ran, [entry], "{name}");
    }
}

/// Where no gradient is tracked, context_upsample takes the mask's softmax inside its kernel
/// (one pass): the PyTorch fixtures' outputs on that path, and the softmax op's path otherwise.
#[test]
fn untracked_context_upsample_takes_the_softmax_inline() {
    use geostereo::Tensor;
    let dev = device();
    let fixtures: Vec<_> = load_fixtures().into_iter().filter(|f| f.op == "context_upsample").collect();
    assert_eq!(fixtures.len(), 3);
    for fx in fixtures {
        let t = |k: &str| Tensor::from_slice(&dev, &fx.inputs[k].data, &fx.inputs[k].shape).unwrap();
        let (disp, mask) = (t("disparity"), t("mask"));
        for tracked in [false, true] {
            let mask = if tracked { mask.detach().requires_grad_(true) } else { mask.clone() };
            let mut got = Vec::new();
            let ran = entries_run(&dev, || got = disp.context_upsample(&mask).unwrap().to_vec().unwrap());
            assert!(worst(&got, &fx.output.data, ABS, REL).is_none(), "{} tracked {tracked}", fx.name);
            let inline = ran.iter().any(|l| l == "context_upsample:context_upsample_logits_forward");
            assert_eq!(inline, !tracked, "{}: {ran:?}", fx.name);
            assert_eq!(ran.iter().any(|l| l.starts_with("softmax:")), tracked, "{}: {ran:?}", fx.name);
        }
    }
}

/// `Tensor::ramp` is the clamped line through (start, 0) and (end, height), rising or falling,
/// in one affine and one clamp dispatch; start = end and non-finite arguments are errors.
#[test]
fn ramp_is_the_clamped_line_through_its_two_points() {
    use geostereo::Tensor;
    let dev = device();
    let xs = [-3.0f32, 0.04, 0.05, 0.1, 0.125, 0.2, 0.35, 2.0, 4.0, 5.0, 6.0, 7.5];
    let x = Tensor::from_slice(&dev, &xs, &[2, 6]).unwrap();
    for (start, end, height) in [(0.05, 0.2, 1.0), (0.2, 0.05, 1.0), (6.0, 2.0, 0.3), (4.0, 5.0, -2.0)] {
        let mut got = Vec::new();
        let ran = entries_run(&dev, || got = x.ramp(start, end, height).unwrap().to_vec().unwrap());
        assert_eq!(ran.len(), 2, "{ran:?}");
        for (&v, &g) in xs.iter().zip(&got) {
            let t = ((v as f64 - start as f64) / (end as f64 - start as f64)).clamp(0.0, 1.0) * height as f64;
            assert!((g as f64 - t).abs() < 1e-6, "ramp({start}, {end}, {height}) at {v}: {g} against {t}");
        }
    }
    for (start, end, height) in [(1.0, 1.0, 1.0), (f32::NAN, 1.0, 1.0), (0.0, f32::INFINITY, 1.0), (0.0, 1.0, f32::NAN)] {
        let err = x.ramp(start, end, height).unwrap_err().to_string();
        assert!(err.contains("ramp"), "{err}");
    }
}

/// `Tensor::lerp` is torch.lerp with a tensor weight, broadcast: input + weight (end - input).
#[test]
fn lerp_is_torch_lerp_with_a_broadcast_weight() {
    use geostereo::Tensor;
    let dev = device();
    let mut u = common::uniform(31);
    let (a, b): (Vec<f32>, Vec<f32>) = ((0..2 * 3 * 5).map(|_| u() - 0.5).collect(), (0..2 * 3 * 5).map(|_| 2.0 * u()).collect());
    let wt: Vec<f32> = (0..2 * 5).map(|_| 1.5 * u() - 0.25).collect();
    let t = |d: &[f32], s: &[usize]| Tensor::from_slice(&dev, d, s).unwrap();
    let got = t(&a, &[2, 3, 5]).lerp(&t(&b, &[2, 3, 5]), &t(&wt, &[2, 1, 5])).unwrap().to_vec().unwrap();
    for i in 0..30 {
        let k = (i / 15) * 5 + i % 5;
        let want = a[i] as f64 + wt[k] as f64 * (b[i] as f64 - a[i] as f64);
        assert!((got[i] as f64 - want).abs() < 1e-6, "element {i}: {} against {want}", got[i]);
    }
    assert!(t(&a, &[2, 3, 5]).lerp(&t(&b, &[2, 3, 5]), &t(&wt[..6], &[2, 3, 1, 1])).is_err());
}
