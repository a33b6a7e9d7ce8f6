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

/// f16 storage for conv2d and attention: the inputs are rounded to f16 (relative error <= 2^-11
/// each), everything after the load is f32. So the f16 kernels must match the f32 kernels run on
/// the f16-rounded inputs to f32 accuracy (rel 1e-4, abs 1e-5), and the f32 kernels on the
/// unrounded inputs to the rounding error those inputs carry: a conv output sums K = 108 products
/// each off by up to 2^-10 relative (abs 1e-2 for |x|, |w| < 1); an attention output is a convex
/// combination of rounded values with rounded weights (abs 2e-3).
#[test]
fn f16_conv2d_and_attention_match_f32_on_rounded_inputs() {
    let dev = device();
    if !dev.simd_subgroups() {
        return; // the f16 kernels are the subgroup ones; other devices widen f16 to f32 first
    }
    let mut seed = 5;
    let mut vals = |n: usize| (0..n).map(|_| lcg(&mut seed)).collect::<Vec<f32>>();
    let round = |v: &[f32]| v.iter().map(|&x| half::f16::from_f32(x).to_f32()).collect::<Vec<f32>>();
    let f16 = geostereo::DType::F16;
    let check = |got: &[f32], want: &[f32], abs: f32, rel: f32, what: &str| {
        assert_eq!(got.len(), want.len());
        for (i, (g, w)) in got.iter().zip(want).enumerate() {
            assert!((g - w).abs() <= abs + rel * w.abs(), "{what}[{i}]: {g} vs {w}");
        }
    };
    // conv2d: odd spatial size, 12 input channels (K = 108), a partial output-channel tile.
    let (xs, ws) = ([2, 12, 9, 7], [20, 12, 3, 3]);
    let (xv, wv) = (vals(xs.iter().product()), vals(ws.iter().product()));
    let conv = |x: &Tensor, w: &Tensor| {
        x.conv2d(w, None, [1, 1], geostereo::ops::conv::Padding::Explicit([1, 1]), [1, 1], 1).unwrap().to_vec().unwrap()
    };
    let got = conv(&Tensor::from_slice_as(&dev, &xv, &xs, f16).unwrap(), &Tensor::from_slice_as(&dev, &wv, &ws, f16).unwrap());
    let rounded = conv(&Tensor::from_slice(&dev, &round(&xv), &xs).unwrap(), &Tensor::from_slice(&dev, &round(&wv), &ws).unwrap());
    let exact = conv(&Tensor::from_slice(&dev, &xv, &xs).unwrap(), &Tensor::from_slice(&dev, &wv, &ws).unwrap());
    check(&got, &rounded, 1e-5, 1e-4, "conv2d f16 vs rounded");
    check(&got, &exact, 1e-2, 1e-2, "conv2d f16 vs f32");
    // attention: L and S not multiples of the 32-row / 8-key blocks, head dim 40.
    let (qs, ks) = ([1, 2, 37, 40], [1, 2, 45, 40]);
    let (qv, kv, vv) = (vals(qs.iter().product()), vals(ks.iter().product()), vals(ks.iter().product()));
    let sdpa = |dt: Option<geostereo::DType>, r: bool| {
        let t = |v: &[f32], s: &[usize]| {
            let v = if r { round(v) } else { v.to_vec() };
            match dt {
                Some(d) => Tensor::from_slice_as(&dev, &v, s, d).unwrap(),
                None => Tensor::from_slice(&dev, &v, s).unwrap(),
            }
        };
        let y = t(&qv, &qs).scaled_dot_product_attention(&t(&kv, &ks), &t(&vv, &ks), None, false, None).unwrap();
        assert_eq!(y.dtype(), geostereo::DType::F32);
        y.to_vec().unwrap()
    };
    let got = sdpa(Some(f16), false);
    check(&got, &sdpa(None, true), 1e-5, 1e-4, "sdpa f16 vs rounded");
    check(&got, &sdpa(None, false), 2e-3, 1e-2, "sdpa f16 vs f32");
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
