//! The graph executor and autodiff: training, pooling, batching, inference mode, device limits,
//! and the errors that bad shapes get.
mod common;
use common::device;
use geostereo::{Error, Tensor};

fn lcg(seed: &mut u64) -> f32 {
    *seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
    ((*seed >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0
}

fn randn(dev: &geostereo::Device, shape: &[usize], scale: f32, seed: &mut u64) -> Tensor {
    let n: usize = shape.iter().product();
    let v: Vec<f32> = (0..n).map(|_| lcg(seed) * scale).collect();
    Tensor::from_slice(dev, &v, shape).unwrap()
}

#[test]
fn mlp_trains_and_the_pool_stops_allocating_after_the_first_step() {
    let dev = device();
    let mut seed = 7;
    // Regress y = sin(3 x0) + x1^2 with a 2-16-1 MLP (GELU), full-batch SGD.
    let n = 64;
    let xs: Vec<f32> = (0..n * 2).map(|_| lcg(&mut seed)).collect();
    let ys: Vec<f32> = (0..n).map(|i| (3.0 * xs[2 * i]).sin() + xs[2 * i + 1] * xs[2 * i + 1]).collect();
    let x = Tensor::from_slice(&dev, &xs, &[n, 2]).unwrap();
    let y = Tensor::from_slice(&dev, &ys, &[n, 1]).unwrap();
    let mut params = vec![
        randn(&dev, &[16, 2], 0.7, &mut seed).requires_grad_(true),
        Tensor::zeros(&dev, &[16]).unwrap().requires_grad_(true),
        randn(&dev, &[1, 16], 0.25, &mut seed).requires_grad_(true),
        Tensor::zeros(&dev, &[1]).unwrap().requires_grad_(true),
    ];
    let mut losses = Vec::new();
    let mut created_after_first = 0;
    let submissions_before = dev.submissions();
    let steps = 150;
    for step in 0..steps {
        let h = x.linear(&params[0], Some(&params[1])).unwrap().gelu("none").unwrap();
        let pred = h.linear(&params[2], Some(&params[3])).unwrap();
        let loss = pred.sub(&y).unwrap().pow_scalar(2.0).unwrap().mean().unwrap();
        loss.backward().unwrap();
        // Functional SGD: new parameter tensors; the recorded graph keeps the values it saw.
        params = dev.no_grad(|| {
            params
                .iter()
                .map(|p| p.binary(&p.grad().unwrap(), geostereo::ops::BinaryOp::Sub { alpha: 0.2 }).unwrap().requires_grad_(true))
                .collect()
        });
        // One submission realizes the loss and every updated parameter.
        let mut all: Vec<&Tensor> = params.iter().collect();
        all.push(&loss);
        let vals = dev.read(&all).unwrap();
        losses.push(vals[4][0]);
        if step == 0 {
            created_after_first = dev.mem_stats().buffers_created;
        }
    }
    assert_eq!(dev.submissions() - submissions_before, steps as u64, "one submission per training step");
    let (first, last) = (losses[0], *losses.last().unwrap());
    assert!(last < first * 0.3, "loss did not fall enough: {first} -> {last}");
    assert!(losses.iter().all(|l| l.is_finite()));
    assert_eq!(dev.mem_stats().buffers_created, created_after_first, "the pool created buffers after the first step");
}

#[test]
fn a_long_chain_runs_in_one_submission_and_pipelines_are_cached() {
    let dev = device();
    let x = Tensor::from_slice(&dev, &[0.5, -1.0, 2.0], &[3]).unwrap();
    let mut y = x.clone();
    for _ in 0..50 {
        y = y.mul_scalar(1.01).unwrap().tanh().unwrap();
    }
    let before = dev.submissions();
    let v = y.to_vec().unwrap();
    assert_eq!(dev.submissions() - before, 1);
    let mut want = [0.5f32, -1.0, 2.0];
    for _ in 0..50 {
        want = want.map(|w| (w * 1.01).tanh());
    }
    for (a, b) in v.iter().zip(want) {
        assert!((a - b).abs() < 1e-5, "{a} vs {b}");
    }
    let compiled = dev.pipelines_compiled();
    y.add_scalar(1.0).unwrap().tanh().unwrap().to_vec().unwrap();
    assert_eq!(dev.pipelines_compiled(), compiled, "tanh was compiled again, or affine with new values was");
}

#[test]
fn inference_mode_keeps_no_backward_state() {
    let dev = device();
    let x = Tensor::from_slice(&dev, &vec![1.0; 1 << 16], &[1 << 16]).unwrap().requires_grad_(true);
    let chain = |x: &Tensor| x.exp().unwrap().mul_scalar(0.5).unwrap().relu().unwrap().sqrt().unwrap();
    let y = chain(&x);
    y.to_vec().unwrap();
    let with_grad = dev.mem_stats().in_use_bytes;
    assert!(y.requires_grad() && !y.is_leaf());
    drop(y);
    let z = dev.no_grad(|| chain(&x));
    assert!(!z.requires_grad() && z.is_leaf());
    z.to_vec().unwrap();
    let no_grad = dev.mem_stats().in_use_bytes;
    // With grad: x, y and the three saved intermediates; without: x and z only.
    assert!(no_grad + 3 * (1 << 18) <= with_grad, "no_grad {no_grad} vs grad {with_grad}");
    assert!(matches!(z.backward(), Err(Error::Shape { .. }) | Err(Error::Argument { .. })));
}

#[test]
fn gradients_accumulate_over_uses_and_calls() {
    let dev = device();
    let x = Tensor::from_slice(&dev, &[1.5, -2.0], &[2]).unwrap().requires_grad_(true);
    let y = x.mul(&x).unwrap().sum().unwrap();
    y.backward().unwrap();
    assert_eq!(x.grad().unwrap().to_vec().unwrap(), vec![3.0, -4.0]);
    let y2 = x.mul_scalar(2.0).unwrap().sum().unwrap();
    y2.backward().unwrap();
    assert_eq!(x.grad().unwrap().to_vec().unwrap(), vec![5.0, -2.0]);
}

#[test]
fn elementwise_ops_work_past_the_storage_binding_limit() {
    let dev = device();
    let limit = dev.limits().max_storage_buffer_binding_size as usize / 4;
    let n = limit + limit / 4 + 37;
    let data: Vec<f32> = (0..n).map(|i| ((i % 1000) as f32) - 500.0).collect();
    let x = Tensor::from_slice(&dev, &data, &[n]).unwrap();
    let y = x.relu().unwrap().add(&x).unwrap();
    let v = y.to_vec().unwrap();
    for i in [0, 1, 499, 500, 501, limit - 1, limit, limit + 1, n - 1] {
        let e = data[i].max(0.0) + data[i];
        assert_eq!(v[i], e, "element {i}");
    }
}

#[test]
fn ops_past_the_binding_limit_without_windows_fail_naming_the_op_and_limit() {
    let dev = device();
    let limit = dev.limits().max_storage_buffer_binding_size as usize / 4;
    let rows = limit / 256 + 1;
    let a = Tensor::zeros(&dev, &[rows, 256]).unwrap();
    let b = Tensor::zeros(&dev, &[256, 1]).unwrap();
    match a.matmul(&b).unwrap().to_vec() {
        Err(Error::Limit { op, limit, .. }) => {
            assert_eq!(op, "matmul");
            assert_eq!(limit, "max_storage_buffer_binding_size");
        }
        other => panic!("expected a limit error, got {other:?}"),
    }
    let huge = dev.limits().max_buffer_size as usize / 4 + 1;
    let big = [huge];
    match Tensor::zeros(&dev, &[1]).unwrap().expand(&big) {
        Err(Error::Limit { op, limit, .. }) => assert_eq!((op.as_str(), limit), ("expand", "max_buffer_size")),
        other => panic!("expected a limit error, got {other:?}"),
    }
}

#[test]
fn bad_shapes_give_errors_that_name_the_op() {
    let dev = device();
    let a = Tensor::zeros(&dev, &[2, 3]).unwrap();
    let b = Tensor::zeros(&dev, &[4, 3]).unwrap();
    let msg = |r: geostereo::Result<Tensor>| r.unwrap_err().to_string();
    assert!(msg(a.add(&b)).starts_with("add: shape error"), "{}", msg(a.add(&b)));
    assert!(msg(a.matmul(&b)).contains("cannot be multiplied"));
    assert!(msg(a.reshape(&[5])).starts_with("reshape"));
    assert!(msg(Tensor::cat(&[a.clone(), Tensor::zeros(&dev, &[2, 3, 1]).unwrap()], 0)).starts_with("cat"));
    assert!(msg(a.permute(&[0, 0])).starts_with("permute"));
    assert!(msg(a.softmax(2)).contains("out of range"));
    assert!(msg(a.pad(&[3, 3], geostereo::ops::PadMode::Reflect, 0.0)).starts_with("pad"));
    assert!(msg(a.linear(&Tensor::zeros(&dev, &[4, 5]).unwrap(), None)).starts_with("linear"));
    assert!(Tensor::from_slice(&dev, &[1.0, 2.0], &[3]).is_err());
}

#[test]
fn f16_storage_halves_memory_and_ops_ask_for_f32() {
    let dev = device();
    let v: Vec<f32> = (0..1001).map(|i| i as f32 * 0.37 - 100.0).collect();
    let h = Tensor::from_slice_as(&dev, &v, &[7, 11, 13], geostereo::DType::F16).unwrap();
    assert_eq!(h.nbytes(), 1001u64.div_ceil(2) * 4);
    let back = h.to_vec().unwrap();
    for (a, b) in back.iter().zip(&v) {
        assert_eq!(*a, half::f16::from_f32(*b).to_f32());
    }
    let e = h.relu().unwrap_err().to_string();
    assert!(e.starts_with("relu: takes f32 tensors") && e.contains("to_dtype"), "{e}");
    let y = h.to_dtype(geostereo::DType::F32).unwrap().relu().unwrap().to_dtype(geostereo::DType::F16).unwrap();
    assert_eq!(y.dtype(), geostereo::DType::F16);
    assert_eq!(y.reshape(&[1001]).unwrap().dtype(), geostereo::DType::F16);
    let r = y.to_vec().unwrap();
    assert_eq!(r[0], 0.0);
    assert_eq!(r[1000], half::f16::from_f32(v[1000]).to_f32());
}

#[test]
fn safetensors_f16_weights_can_stay_f16_on_the_device() {
    let dev = device();
    let dir = std::env::temp_dir().join(format!("geostereo-f16-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("w.safetensors");
    let data: Vec<half::f16> = (0..6).map(|i| half::f16::from_f32(i as f32 * 0.5)).collect();
    let bytes: &[u8] = bytemuck::cast_slice(&data);
    let view = safetensors::tensor::TensorView::new(safetensors::Dtype::F16, vec![2, 3], bytes).unwrap();
    std::fs::write(&path, safetensors::serialize([("w", view)], None).unwrap()).unwrap();
    let kept = geostereo::io::safetensors::load_with(&dev, &path, true).unwrap();
    assert_eq!(kept["w"].dtype(), geostereo::DType::F16);
    assert_eq!(kept["w"].to_vec().unwrap(), vec![0.0, 0.5, 1.0, 1.5, 2.0, 2.5]);
    let f = geostereo::io::safetensors::load(&dev, &path).unwrap();
    assert_eq!(f["w"].dtype(), geostereo::DType::F32);
}

/// Gradients are f32 whatever the tensor's dtype: an f16 leaf used through `to_dtype` twice and
/// over two backward calls accumulates an f32 gradient (before, the cast's backward handed back f16,
/// which the accumulating add refused).
#[test]
fn gradients_of_f16_tensors_are_f32_and_accumulate() {
    let dev = device();
    let h = Tensor::from_slice_as(&dev, &[0.5, -1.25, 3.0], &[3], geostereo::DType::F16).unwrap().requires_grad_(true);
    for _ in 0..2 {
        let w = h.to_dtype(geostereo::DType::F32).unwrap();
        w.mul(&w).unwrap().add(&w).unwrap().sum().unwrap().backward().unwrap();
    }
    let g = h.grad().unwrap();
    assert_eq!(g.dtype(), geostereo::DType::F32);
    assert_eq!(g.to_vec().unwrap(), vec![4.0, -3.0, 14.0]); // 2 (2 x + 1)
}

/// f16 storage for conv2d and attention: the inputs are rounded to f16 (relative error <= 2^-11
/// each), everything after the load is f32. On the subgroup kernels (f16 read directly) and on the
/// portable path (f16 widened first) alike, the result must match the f32 kernels run on the
/// f16-rounded inputs to f32 accuracy (rel 1e-4, abs 1e-5), gradients included; and the f32
/// kernels on the unrounded inputs within the bound that the input rounding implies: a conv output
/// moves by at most 2^-10 sum |x| |w| (each product carries two roundings), an attention output by
/// at most 2^-11 max|v| + 2 max|v| max|ds|, with |ds| <= 2^-10 scale sum_d |q| |k| per score.
#[test]
fn f16_conv2d_and_attention_match_f32_on_rounded_inputs() {
    let dev = device();
    let modes: &[bool] = if dev.simd_subgroups() { &[true, false] } else { &[false] };
    for &simd in modes {
        dev.set_simd_subgroups(simd).unwrap();
        f16_conv2d_and_attention(&dev);
    }
    dev.set_simd_subgroups(modes[0]).unwrap();
}

fn f16_conv2d_and_attention(dev: &geostereo::Device) {
    let mut seed = 5;
    let mut vals = |n: usize| (0..n).map(|_| lcg(&mut seed)).collect::<Vec<f32>>();
    let round = |v: &[f32]| v.iter().map(|&x| half::f16::from_f32(x).to_f32()).collect::<Vec<f32>>();
    let f16 = geostereo::DType::F16;
    let up = |v: &[f32], s: &[usize], half: bool| {
        let t = if half { Tensor::from_slice_as(dev, v, s, f16) } else { Tensor::from_slice(dev, v, s) };
        t.unwrap().requires_grad_(true)
    };
    let check = |got: &[f32], want: &[f32], bound: &dyn Fn(usize) -> f32, what: &str| {
        assert_eq!(got.len(), want.len());
        for (i, (g, w)) in got.iter().zip(want).enumerate() {
            assert!((g - w).abs() <= bound(i), "{what}[{i}]: {g} vs {w} (bound {})", bound(i));
        }
    };
    let f32_tol = |want: &[f32]| {
        let w = want.to_vec();
        move |i: usize| 1e-5 + 1e-4 * w[i].abs()
    };
    // conv2d: odd spatial size, 12 input channels (K = 108), a partial output-channel tile.
    let (xs, ws) = ([2, 12, 9, 7], [20, 12, 3, 3]);
    let (xv, wv) = (vals(xs.iter().product()), vals(ws.iter().product()));
    let conv = |x: &Tensor, w: &Tensor| x.conv2d(w, None, [1, 1], geostereo::ops::conv::Padding::Explicit([1, 1]), [1, 1], 1).unwrap();
    let run = |x: Tensor, w: Tensor| {
        let y = conv(&x, &w);
        y.sum().unwrap().backward().unwrap();
        (y.to_vec().unwrap(), x.grad().unwrap().to_vec().unwrap())
    };
    let (got, got_gx) = run(up(&xv, &xs, true), up(&wv, &ws, true));
    let (rounded, rounded_gx) = run(up(&round(&xv), &xs, false), up(&round(&wv), &ws, false));
    check(&got, &rounded, &f32_tol(&rounded), "conv2d f16 vs rounded");
    check(&got_gx, &rounded_gx, &f32_tol(&rounded_gx), "conv2d f16 input gradient vs rounded");
    let exact = conv(&up(&xv, &xs, false), &up(&wv, &ws, false)).to_vec().unwrap();
    let abs = |v: &[f32], s: &[usize]| Tensor::from_slice(dev, &v.iter().map(|x| x.abs()).collect::<Vec<f32>>(), s).unwrap();
    let mag = conv(&abs(&xv, &xs), &abs(&wv, &ws)).to_vec().unwrap();
    check(&got, &exact, &|i| 1e-5 + mag[i] / 1024.0, "conv2d f16 vs f32");
    // attention: L and S not multiples of the 32-row / 8-key blocks, head dim 40.
    let (qs, ks, d) = ([1, 2, 37, 40], [1, 2, 45, 40], 40);
    let (qv, kv, vv) = (vals(qs.iter().product()), vals(ks.iter().product()), vals(ks.iter().product()));
    let sdpa = |half: bool, r: bool| {
        let t = |v: &[f32], s: &[usize]| up(&if r { round(v) } else { v.to_vec() }, s, half);
        let y = t(&qv, &qs).scaled_dot_product_attention(&t(&kv, &ks), &t(&vv, &ks), None, false, None).unwrap();
        assert_eq!(y.dtype(), geostereo::DType::F32);
        y.to_vec().unwrap()
    };
    let got = sdpa(true, false);
    let rounded = sdpa(false, true);
    check(&got, &rounded, &f32_tol(&rounded), "sdpa f16 vs rounded");
    let vmax = vv.iter().fold(0f32, |m, x| m.max(x.abs()));
    let mut ds: f32 = 0.0;
    for hq in 0..2 * 37 {
        for hk in 0..45 {
            let (h, i) = (hq / 37, hq % 37);
            let qk: f32 = (0..d).map(|j| (qv[(h * 37 + i) * d + j] * kv[(h * 45 + hk) * d + j]).abs()).sum();
            ds = ds.max(qk / (d as f32).sqrt() / 1024.0);
        }
    }
    let bound = vmax / 2048.0 + 2.0 * vmax * ds + 1e-5;
    check(&got, &sdpa(false, false), &|_| bound, "sdpa f16 vs f32");
}

/// f16 storage with f32 accumulation: the products of two halves are exact in f32, so the result
/// matches an f64 product of the rounded inputs to f32 accumulation accuracy (rel 1e-4, abs 1e-5).
#[test]
fn f16_matmul_accumulates_in_f32() {
    let dev = device();
    let mut seed = 11;
    let (m, k, n) = (37, 44, 72);
    let av: Vec<f32> = (0..m * k).map(|_| lcg(&mut seed)).collect();
    let bv: Vec<f32> = (0..k * n).map(|_| lcg(&mut seed)).collect();
    let r = |v: &[f32]| v.iter().map(|&x| half::f16::from_f32(x).to_f32() as f64).collect::<Vec<f64>>();
    let (ar, br) = (r(&av), r(&bv));
    let a = Tensor::from_slice_as(&dev, &av, &[m, k], geostereo::DType::F16).unwrap().requires_grad_(true);
    let b = Tensor::from_slice_as(&dev, &bv, &[k, n], geostereo::DType::F16).unwrap();
    let c = a.matmul(&b).unwrap();
    assert_eq!(c.dtype(), geostereo::DType::F32);
    let got = c.to_vec().unwrap();
    for i in 0..m {
        for j in 0..n {
            let want: f64 = (0..k).map(|t| ar[i * k + t] * br[t * n + j]).sum();
            let g = got[i * n + j] as f64;
            assert!((g - want).abs() <= 1e-5 + 1e-4 * want.abs(), "({i}, {j}): {g} vs {want}");
        }
    }
    // The gradient to an f16 operand is f32 and equals grad @ B^T.
    c.sum().unwrap().backward().unwrap();
    let ga = a.grad().unwrap().to_vec().unwrap();
    for i in [0, m * k / 2, m * k - 1] {
        let row_sum: f64 = (0..n).map(|j| br[(i % k) * n + j]).sum();
        assert!((ga[i] as f64 - row_sum).abs() <= 1e-4 * (1.0 + row_sum.abs()), "{} vs {row_sum}", ga[i]);
    }
}

/// Permutes with many leading indices take the n-D grid gather (innermost long, or short and folded
/// into x); both must match a host permute.
#[test]
fn permutes_of_many_dims_match_the_host() {
    let dev = device();
    let mut seed = 11;
    for (shape, perm) in [
        (vec![3usize, 70, 2, 5, 3, 40], vec![1i64, 0, 3, 2, 5, 4]), // innermost 3 after the permute: folded
        (vec![1, 9, 4, 4, 30, 40], vec![0, 1, 4, 2, 5, 3]),         // pixel_shuffle's permute
        (vec![50, 7, 3, 2, 66], vec![1, 0, 3, 2, 4]),               // innermost 66: not folded
    ] {
        let x = randn(&dev, &shape, 1.0, &mut seed);
        let host = x.to_vec().unwrap();
        let got = x.permute(&perm).unwrap().to_vec().unwrap();
        let out_shape: Vec<usize> = perm.iter().map(|&p| shape[p as usize]).collect();
        let strides: Vec<usize> = (0..shape.len()).map(|i| shape[i + 1..].iter().product()).collect();
        let n = host.len();
        for (i, g) in got.iter().enumerate().take(n) {
            let (mut rem, mut src) = (i, 0);
            for k in (0..out_shape.len()).rev() {
                src += (rem % out_shape[k]) * strides[perm[k] as usize];
                rem /= out_shape[k];
            }
            assert_eq!(*g, host[src], "permute {shape:?} by {perm:?}: element {i}");
        }
    }
}

/// Transposes of the last two dims (the SGM's and pixel-shuffle's): whole 4 x 4 blocks take the
/// vec4 kernel, odd sizes the scalar one; both must match a host transpose, and so must a
/// transpose of a view 4 bytes into its buffer (whichever kernel it takes).
#[test]
fn transposes_take_the_vec4_blocks_where_they_fit_and_match_the_host() {
    let dev = device();
    let mut seed = 23;
    for (shape, offset, wide) in [
        (vec![2usize, 3, 8, 12], 0, Some(true)),
        (vec![1, 1, 4, 4], 0, Some(true)),
        (vec![1, 2, 12, 4], 0, Some(true)),
        (vec![2, 3, 8, 10], 0, Some(false)),
        (vec![1, 5, 7, 9], 0, Some(false)),
        (vec![1, 2, 8, 12], 1, None),
    ] {
        let numel: usize = shape.iter().product();
        let flat = randn(&dev, &[numel + offset], 1.0, &mut seed);
        let x = flat.slice(0, offset as i64, (numel + offset) as i64, 1).unwrap().reshape(&shape).unwrap();
        let host = x.to_vec().unwrap();
        let mut got = Vec::new();
        let ran = common::entries_run(&dev, || got = x.transpose(2, 3).unwrap().to_vec().unwrap());
        let (h, w) = (shape[2], shape[3]);
        for (i, g) in got.iter().enumerate() {
            let (plane, yx) = (i / (h * w), i % (h * w));
            let (xo, yo) = (yx / h, yx % h);
            assert_eq!(*g, host[plane * h * w + yo * w + xo], "transpose of {shape:?} (offset {offset}): element {i}");
        }
        if let Some(wide) = wide {
            assert_eq!(ran.iter().any(|e| e == "permute:gather_t4"), wide, "{shape:?}: {ran:?}");
            assert!(ran.iter().any(|e| e.starts_with("permute:gather_t")), "{shape:?}: {ran:?}");
        }
    }
}

/// unfold takes a 3-D grid (the tap and channel from the workgroup id) up to the grid's 65535
/// rows of (C kh kw), and its per-element kernel beyond: both match a host unfold (the fixtures
/// check the first against PyTorch).
#[test]
fn unfold_matches_the_host_on_both_grids() {
    let dev = device();
    let mut seed = 31;
    for (c, h, w, k, pad, wide) in [(3usize, 7usize, 9usize, 3usize, 1usize, true), (7282, 3, 3, 3, 0, false)] {
        let x = randn(&dev, &[1, c, h, w], 1.0, &mut seed);
        let host = x.to_vec().unwrap();
        let mut got = Vec::new();
        let ran = common::entries_run(&dev, || got = x.unfold([k, k], [1, 1], [pad, pad], [1, 1]).unwrap().to_vec().unwrap());
        assert_eq!(ran.iter().any(|e| e == "unfold:unfold_forward3"), wide, "C = {c}: {ran:?}");
        let (oh, ow) = (h + 2 * pad + 1 - k, w + 2 * pad + 1 - k);
        assert_eq!(got.len(), c * k * k * oh * ow);
        for (i, g) in got.iter().enumerate() {
            let (row, l) = (i / (oh * ow), i % (oh * ow));
            let (ci, ky, kx) = (row / (k * k), row / k % k, row % k);
            let (y, xx) = ((l / ow + ky) as i64 - pad as i64, (l % ow + kx) as i64 - pad as i64);
            let inside = (0..h as i64).contains(&y) && (0..w as i64).contains(&xx);
            let want = if inside { host[(ci * h + y as usize) * w + xx as usize] } else { 0.0 };
            assert_eq!(*g, want, "C = {c}: element {i}");
        }
    }
}

/// A slice that is a contiguous block of its input is a view into the same buffer: its values,
/// a view of a view, ops on it and its gradient must be those of the copying slice.
#[test]
fn contiguous_slices_are_views_with_the_same_values_and_gradients() {
    let dev = device();
    let mut seed = 5;
    let x = randn(&dev, &[1, 6, 64], 1.0, &mut seed).requires_grad_(true);
    let host = x.to_vec().unwrap();
    let buffers = dev.mem_stats().buffers_created;
    let a = x.slice(1, 2, 6, 1).unwrap(); // rows 2..6: 512 bytes in
    let b = a.slice(1, 1, 3, 1).unwrap(); // rows 3..5 of x
    let (va, vb) = (a.to_vec().unwrap(), b.to_vec().unwrap());
    // One staging buffer: the second (512-byte) read reuses the first's (1 KiB) once it is free.
    assert_eq!(dev.mem_stats().buffers_created, buffers + 1, "the views allocated buffers (only the staging reads may)");
    assert_eq!(va, host[2 * 64..6 * 64]);
    assert_eq!(vb, host[3 * 64..5 * 64]);
    // Unaligned starts (3 floats per row) still copy, with the same result.
    let y = randn(&dev, &[5, 3], 1.0, &mut seed);
    assert_eq!(y.slice(0, 1, 4, 1).unwrap().to_vec().unwrap(), y.to_vec().unwrap()[3..12]);
    // Gradient through a view and an op on it.
    let loss = b.mul_scalar(3.0).unwrap().sum().unwrap();
    loss.backward().unwrap();
    let g = x.grad().unwrap().to_vec().unwrap();
    for (i, v) in g.iter().enumerate() {
        let want = if (3 * 64..5 * 64).contains(&i) { 3.0 } else { 0.0 };
        assert_eq!(*v, want, "gradient element {i}");
    }
}

/// Inside one submission an intermediate's buffer goes back to the pool once its last consumer is
/// encoded: a chain of 40 elementwise ops on a 4 MiB tensor holds a few buffers, not 40.
#[test]
fn a_long_chain_reuses_buffers_within_one_submission() {
    let dev = device();
    let n = 1 << 20;
    let x = Tensor::from_slice(&dev, &vec![0.5f32; n], &[n]).unwrap();
    dev.trim_pool();
    dev.reset_peak();
    let before = dev.mem_stats().in_use_bytes;
    let mut y = x.clone();
    for i in 0..40 {
        y = if i % 2 == 0 { y.mul_scalar(1.01).unwrap() } else { y.add_scalar(0.01).unwrap() };
    }
    let s = y.sum().unwrap().item().unwrap();
    assert!(s.is_finite());
    let held = dev.mem_stats().peak_in_use_bytes - before;
    assert!(held <= 4 * 4 * n as u64, "the chain held {} MiB at its peak (4 MiB per intermediate)", held >> 20);
}

/// A request takes a free buffer of a larger bucket (up to twice its own) before the pool makes
/// one: a model's phases, each with its own tensor sizes, share memory. A chain on a 1 MiB tensor,
/// then the same chain on a 0.75 MiB one (another bucket), creates no buffer the second time.
#[test]
fn a_smaller_request_reuses_a_larger_free_buffer() {
    let dev = device();
    let run = |n: usize| {
        let x = Tensor::from_slice(&dev, &vec![0.5f32; n], &[n]).unwrap();
        let mut y = x.clone();
        for i in 0..6 {
            y = if i % 2 == 0 { y.mul_scalar(1.01).unwrap() } else { y.add_scalar(0.01).unwrap() };
        }
        y.to_vec().unwrap()
    };
    dev.trim_pool();
    let big = run(1 << 18);
    let created = dev.mem_stats().buffers_created;
    let small = run(3 << 16);
    assert_eq!(dev.mem_stats().buffers_created, created, "the 0.75 MiB chain made buffers although 1 MiB ones were free");
    assert_eq!(small.len(), 3 << 16);
    assert_eq!(small[..], big[..3 << 16], "a reused larger buffer changed the values");
}

/// Scratch textures (the packed operands of conv2d's texture kernel) are pooled like buffers: a
/// second identical conv allocates nothing, where it used to make three textures per conv.
#[test]
fn a_repeated_conv_allocates_no_scratch_textures() {
    let dev = device();
    dev.set_texture_kernels(true);
    let mut seed = 11;
    let x = randn(&dev, &[1, 8, 24, 32], 1.0, &mut seed);
    let w = randn(&dev, &[16, 8, 3, 3], 0.2, &mut seed);
    let conv = || x.conv2d(&w, None, [1, 1], geostereo::ops::conv::Padding::Explicit([1, 1]), [1, 1], 1).unwrap().to_vec().unwrap();
    let first = conv();
    let allocated = dev.mem_stats().allocated_bytes;
    let second = conv();
    assert_eq!(dev.mem_stats().allocated_bytes, allocated, "the second conv allocated device memory");
    assert_eq!(first, second);
}

/// The subgroup-tiled kernels are written for exactly 8 lanes: on any other adapter (lavapipe
/// with LP_NATIVE_VECTOR_WIDTH=128 has 4, GPUs 16 to 64) they are off by default and turning
/// them on is refused with the reason; where they apply, both settings work.
#[test]
fn subgroup_kernels_are_refused_where_the_subgroup_size_is_not_8() {
    let dev = device();
    let (lo, hi) = dev.subgroup_sizes();
    let fits = lo == 8 && hi == 8 && dev.features().contains(wgpu::Features::SUBGROUP);
    eprintln!("{}: subgroups of {lo} to {hi} lanes, tiled kernels {}", dev.adapter_name(), if fits { "allowed" } else { "refused" });
    if fits {
        dev.set_simd_subgroups(true).unwrap();
        dev.set_simd_subgroups(false).unwrap();
        dev.set_simd_subgroups(std::env::var_os("GEOSTEREO_NO_SUBGROUPS").is_none() && dev.is_cpu()).unwrap();
    } else {
        assert!(!dev.simd_subgroups(), "the tiled kernels must be off by default on this adapter");
        let e = dev.set_simd_subgroups(true).unwrap_err().to_string();
        assert!(e.contains("cannot run on") && (e.contains("exactly 8") || e.contains("SUBGROUP")), "{e}");
        dev.set_simd_subgroups(false).unwrap();
    }
}

/// `Device::scope` labels the nodes recorded inside it: the profile totals each scope path with
/// the scopes inside it, as a tree in the order the scopes ran; ops outside every scope count
/// only per kernel, and the scope ends with its closure.
#[test]
fn profile_scopes_total_the_dispatches_recorded_inside_them() {
    let dev = device();
    let mut seed = 3;
    let x = randn(&dev, &[4, 5], 1.0, &mut seed);
    dev.set_profiling_wall_clock(true);
    let y = x.add_scalar(1.0).unwrap();
    let z = dev.scope("outer", || {
        let a = y.mul_scalar(2.0).unwrap();
        let b = dev.scope("inner", || {
            assert_eq!(dev.current_scope().as_deref(), Some("outer/inner"));
            a.relu().unwrap().add(&a).unwrap()
        });
        b.sub(&y).unwrap()
    });
    let w = dev.scope("last", || z.abs().unwrap());
    assert_eq!(dev.current_scope(), None, "the scope ends with its closure");
    w.to_vec().unwrap();
    let p = dev.take_profile();
    dev.set_profiling_wall_clock(false);
    let got: Vec<(&str, u64)> = p.scopes.iter().map(|s| (s.label.as_str(), s.calls)).collect();
    assert_eq!(got, [("outer", 4), ("outer/inner", 2), ("last", 1)]);
    let kernels: u64 = p.kernels.iter().map(|k| k.calls).sum();
    assert_eq!(kernels, 6, "add_scalar outside every scope counts per kernel: {:?}", p.kernels);
    let ms = |label: &str| p.scopes.iter().find(|s| s.label == label).unwrap().total_ms;
    assert!(ms("outer") >= ms("outer/inner") && ms("outer/inner") > 0.0);
    let table = geostereo::gpu::scope_table(&p, "");
    assert!(table.lines().nth(2).is_some_and(|l| l.trim_start().starts_with("inner")), "{table}");
}

/// A scope ends with its closure, a panic inside it included: later nodes are not labelled with it.
#[test]
fn a_scope_is_left_when_its_closure_panics() {
    let dev = device();
    let caught = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| dev.scope("outer", || dev.scope("inner", || panic!("inside")))));
    assert!(caught.is_err());
    assert_eq!(dev.current_scope(), None);
    dev.scope("outer", || assert_eq!(dev.current_scope().as_deref(), Some("outer")));
}
