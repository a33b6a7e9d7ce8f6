//! geostereo-bench: times each kernel family after warm-up (GPU timestamps where the adapter has
//! them, else wall clock around submit + wait) and prints ms, GFLOP/s or GB/s, and the share of
//! the device's measured peak (an FMA probe and a copy probe run first).
//!
//!   geostereo-bench [--json] [--filter SUBSTR] [--iters N] [--warmup N] [--quick] [--profile] [--weights FILE]
//!
//! `--weights` (a model folder's stereo.safetensors) replaces the bundled model in the
//! `geostereo_bundled` case (the whole model as predict runs it, at the example pair's size).
//!
//! `--profile` prints each case's per-kernel breakdown (GPU timestamps per dispatch).
use geostereo::ops::{peak, PadMode};
use geostereo::{Device, Result, Tensor};
use std::time::Instant;

mod diffusion;
mod models;

/// What a case records from its inputs: the tensors to realize.
type RunFn = dyn Fn(&[Tensor]) -> Result<Vec<Tensor>>;

struct Case {
    name: &'static str,
    shape: String,
    flops: f64,
    bytes: f64,
    inputs: Vec<Tensor>,
    run: Box<RunFn>,
}

struct Row {
    name: &'static str,
    shape: String,
    ms: f64,
    gflops: f64,
    gbs: f64,
    pct: f64,
    /// Highest device memory held by tensors during the case (inputs and weights included).
    peak_mib: f64,
}

fn rand(dev: &Device, shape: &[usize], seed: u64, grad: bool) -> Tensor {
    let n: usize = shape.iter().product();
    let mut s = seed.wrapping_mul(0x9E3779B97F4A7C15) | 1;
    let v: Vec<f32> = (0..n)
        .map(|_| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            ((s >> 40) as f32 / (1u64 << 24) as f32) - 0.5
        })
        .collect();
    Tensor::from_slice(dev, &v, shape).unwrap().requires_grad_(grad)
}

/// Backward of `y` with upstream gradient `g`: the gradients of `params`, which are then cleared so
/// that the next iteration does not accumulate onto them.
/// `t` (uniform in [-0.5, 0.5)) mapped to [mid - span / 2, mid + span / 2), realized so that the
/// mapping is not part of the timed run.
fn scaled(t: Tensor, span: f32, mid: f32) -> Tensor {
    let s = t.mul_scalar(span).and_then(|s| s.add_scalar(mid)).expect("scaling a benchmark input");
    s.device().clone().run(&[&s]).expect("realizing a benchmark input");
    s
}

fn grads(y: Tensor, g: &Tensor, params: &[Tensor]) -> Result<Vec<Tensor>> {
    y.backward_with(g)?;
    let out = params.iter().map(|p| p.grad().expect("a benchmark parameter got no gradient")).collect();
    params.iter().for_each(|p| p.zero_grad());
    Ok(out)
}

/// Best time of `iters` iterations in ms (GPU timestamps if available, else wall clock) and the
/// per-kernel profile of that iteration (empty without timestamps). The best, not the median: on a
/// shared CPU the median mixes in other tenants' load.
fn measure(dev: &Device, c: &Case, iters: usize, warmup: usize, (wall, profile): (bool, bool)) -> Result<(f64, geostereo::gpu::Profile)> {
    let run = || -> Result<()> {
        let outs = (c.run)(&c.inputs)?;
        dev.run(&outs.iter().collect::<Vec<_>>())?;
        dev.wait()
    };
    for _ in 0..warmup {
        run()?; // compile + warm up
    }
    let mut best = (f64::INFINITY, geostereo::gpu::Profile::default());
    for _ in 0..iters {
        if dev.has_timestamps() && !wall {
            dev.set_profiling(true)?;
            run()?;
            let p = dev.take_profile();
            dev.set_profiling(false)?;
            if p.total_ms() < best.0 {
                best = (p.total_ms(), p);
            }
        } else {
            let t0 = Instant::now();
            run()?;
            best.0 = best.0.min(t0.elapsed().as_secs_f64() * 1e3);
        }
    }
    if wall && profile {
        // One more run for the breakdown: each dispatch submitted alone, so not the timed runs.
        dev.set_profiling_wall_clock(true);
        run()?;
        best.1 = dev.take_profile();
        dev.set_profiling_wall_clock(false);
    }
    Ok(best)
}

fn cases(dev: &Device, quick: bool) -> Vec<Case> {
    let q = |full: usize, small: usize| if quick { small } else { full };
    let mut v = Vec::new();
    let mm = q(1024, 128);
    v.push(Case {
        name: "matmul",
        shape: format!("{mm}x{mm}x{mm}"),
        flops: 2.0 * (mm * mm * mm) as f64,
        bytes: 12.0 * (mm * mm) as f64,
        inputs: vec![rand(dev, &[mm, mm], 1, false), rand(dev, &[mm, mm], 2, false)],
        run: Box::new(|x| Ok(vec![x[0].matmul(&x[1])?])),
    });
    v.push(Case {
        name: "matmul_f16",
        shape: format!("{mm}x{mm}x{mm} f16 storage"),
        flops: 2.0 * (mm * mm * mm) as f64,
        bytes: 8.0 * (mm * mm) as f64,
        inputs: vec![
            rand(dev, &[mm, mm], 1, false).to_dtype(geostereo::DType::F16).unwrap(),
            rand(dev, &[mm, mm], 2, false).to_dtype(geostereo::DType::F16).unwrap(),
        ],
        run: Box::new(|x| Ok(vec![x[0].matmul(&x[1])?])),
    });
    let (b, s) = (8, q(256, 32));
    v.push(Case {
        name: "matmul_batched",
        shape: format!("{b}x{s}x{s}x{s}"),
        flops: 2.0 * (b * s * s * s) as f64,
        bytes: 12.0 * (b * s * s) as f64,
        inputs: vec![rand(dev, &[b, s, s], 3, false), rand(dev, &[b, s, s], 4, false)],
        run: Box::new(|x| Ok(vec![x[0].matmul(&x[1])?])),
    });
    let (m, k, n) = (q(4096, 256), q(320, 64), q(1280, 64));
    v.push(Case {
        name: "linear",
        shape: format!("({m},{k})->({m},{n})"),
        flops: 2.0 * (m * k * n) as f64,
        bytes: 4.0 * (m * k + k * n + m * n) as f64,
        inputs: vec![rand(dev, &[m, k], 5, false), rand(dev, &[n, k], 6, false), rand(dev, &[n], 7, false)],
        run: Box::new(|x| Ok(vec![x[0].linear(&x[1], Some(&x[2]))?])),
    });
    v.push(Case {
        name: "matmul_backward",
        shape: format!("{mm}x{mm}x{mm}"),
        flops: 4.0 * (mm * mm * mm) as f64,
        bytes: 28.0 * (mm * mm) as f64,
        inputs: vec![rand(dev, &[mm, mm], 8, true), rand(dev, &[mm, mm], 9, true), rand(dev, &[mm, mm], 10, false)],
        run: Box::new(|x| {
            let y = x[0].matmul(&x[1])?;
            grads(y, &x[2], &x[..2])
        }),
    });
    // Depthwise (the light branch's inverted residuals and MSCA strips): bandwidth-bound.
    let dw_cases = [
        ([3, 3], q(96, 8), q(120, 16), q(160, 16)),
        ([1, 21], q(48, 8), q(120, 16), q(160, 32)),
        ([1, 11], q(48, 8), q(120, 16), q(160, 16)),
        ([11, 1], q(48, 8), q(120, 16), q(160, 16)),
    ];
    for (k, c, h, w) in dw_cases {
        v.push(Case {
            name: "conv2d_depthwise",
            shape: format!("(1,{c},{h},{w}) {}x{}", k[0], k[1]),
            flops: 2.0 * (c * h * w * k[0] * k[1]) as f64,
            bytes: 8.0 * (c * h * w) as f64,
            inputs: vec![rand(dev, &[1, c, h, w], 33, false), rand(dev, &[c, 1, k[0], k[1]], 34, false)],
            run: Box::new(move |x| {
                let pad = geostereo::ops::conv::Padding::Explicit([k[0] / 2, k[1] / 2]);
                Ok(vec![x[0].conv2d(&x[1], None, [1, 1], pad, [1, 1], c)?])
            }),
        });
    }
    // The tiny autoencoder's full-resolution convs (24 channels at 256 x 384 in the bundled model).
    let (tc, th, tw) = (q(24, 8), q(256, 16), q(384, 16));
    v.push(Case {
        name: "conv2d_3x3",
        shape: format!("(1,{tc},{th},{tw})->{tc}"),
        flops: 2.0 * (tc * tc * 9 * th * tw) as f64,
        bytes: 4.0 * (2 * tc * th * tw + tc * tc * 9) as f64,
        inputs: vec![rand(dev, &[1, tc, th, tw], 30, false), rand(dev, &[tc, tc, 3, 3], 31, false), rand(dev, &[tc], 32, false)],
        run: Box::new(|x| Ok(vec![x[0].conv2d(&x[1], Some(&x[2]), [1, 1], geostereo::ops::conv::Padding::Explicit([1, 1]), [1, 1], 1)?])),
    });
    for (c, hw) in [(q(64, 8), q(128, 16)), (q(320, 16), q(64, 8))] {
        let flops = 2.0 * (c * c * 9 * hw * hw) as f64;
        let bytes = 4.0 * (2 * c * hw * hw + c * c * 9) as f64;
        v.push(Case {
            name: "conv2d_3x3",
            shape: format!("(1,{c},{hw},{hw})->{c}"),
            flops,
            bytes,
            inputs: vec![rand(dev, &[1, c, hw, hw], 30, false), rand(dev, &[c, c, 3, 3], 31, false), rand(dev, &[c], 32, false)],
            run: Box::new(|x| {
                Ok(vec![x[0].conv2d(&x[1], Some(&x[2]), [1, 1], geostereo::ops::conv::Padding::Explicit([1, 1]), [1, 1], 1)?])
            }),
        });
        v.push(Case {
            name: "conv2d_3x3_f16",
            shape: format!("(1,{c},{hw},{hw})->{c} f16 storage"),
            flops,
            bytes: bytes / 2.0,
            inputs: vec![
                rand(dev, &[1, c, hw, hw], 30, false).to_dtype(geostereo::DType::F16).unwrap(),
                rand(dev, &[c, c, 3, 3], 31, false).to_dtype(geostereo::DType::F16).unwrap(),
                rand(dev, &[c], 32, false),
            ],
            run: Box::new(|x| {
                Ok(vec![x[0].conv2d(&x[1], Some(&x[2]), [1, 1], geostereo::ops::conv::Padding::Explicit([1, 1]), [1, 1], 1)?])
            }),
        });
        v.push(Case {
            name: "conv2d_3x3_bwd",
            shape: format!("(1,{c},{hw},{hw})->{c}"),
            flops: 2.0 * flops,
            bytes: 2.0 * bytes,
            inputs: vec![rand(dev, &[1, c, hw, hw], 33, true), rand(dev, &[c, c, 3, 3], 34, true), rand(dev, &[1, c, hw, hw], 35, false)],
            run: Box::new(|x| {
                let y = x[0].conv2d(&x[1], None, [1, 1], geostereo::ops::conv::Padding::Explicit([1, 1]), [1, 1], 1)?;
                grads(y, &x[2], &x[..2])
            }),
        });
    }
    let (c3, d3, h3, w3) = (q(32, 8), q(48, 6), q(60, 8), q(80, 8));
    v.push(Case {
        name: "conv3d_3x3x3",
        shape: format!("(1,{c3},{d3},{h3},{w3})->{c3}"),
        flops: 2.0 * (c3 * c3 * 27 * d3 * h3 * w3) as f64,
        bytes: 4.0 * (2 * c3 * d3 * h3 * w3) as f64,
        inputs: vec![rand(dev, &[1, c3, d3, h3, w3], 52, false), rand(dev, &[c3, c3, 3, 3, 3], 53, false)],
        run: Box::new(|x| Ok(vec![x[0].conv3d(&x[1], None, [1, 1, 1], [1, 1, 1], [1, 1, 1], 1)?])),
    });
    let (c1, hw1) = (q(320, 16), q(64, 8));
    v.push(Case {
        name: "conv2d_1x1",
        shape: format!("(1,{c1},{hw1},{hw1})->{c1}"),
        flops: 2.0 * (c1 * c1 * hw1 * hw1) as f64,
        bytes: 4.0 * (2 * c1 * hw1 * hw1 + c1 * c1) as f64,
        inputs: vec![rand(dev, &[1, c1, hw1, hw1], 36, false), rand(dev, &[c1, c1, 1, 1], 37, false), rand(dev, &[c1], 38, false)],
        run: Box::new(|x| Ok(vec![x[0].conv2d(&x[1], Some(&x[2]), [1, 1], geostereo::ops::conv::Padding::Explicit([0, 0]), [1, 1], 1)?])),
    });
    let (gc, ghw) = (q(320, 32), q(64, 8));
    v.push(Case {
        name: "group_norm",
        shape: format!("(1,{gc},{ghw},{ghw}) G=32"),
        flops: 0.0,
        bytes: 12.0 * (gc * ghw * ghw) as f64, // stats pass reads x, the normalize pass reads x and writes y
        inputs: vec![rand(dev, &[1, gc, ghw, ghw], 39, false), rand(dev, &[gc], 40, false), rand(dev, &[gc], 41, false)],
        run: Box::new(|x| Ok(vec![x[0].group_norm(32, Some(&x[1]), Some(&x[2]), 1e-5)?])),
    });
    v.push(Case {
        name: "layer_norm",
        shape: format!("({},{}) over last", q(4096, 64), q(1024, 64)),
        flops: 0.0,
        bytes: 12.0 * (q(4096, 64) * q(1024, 64)) as f64,
        inputs: vec![
            rand(dev, &[q(4096, 64), q(1024, 64)], 42, false),
            rand(dev, &[q(1024, 64)], 43, false),
            rand(dev, &[q(1024, 64)], 44, false),
        ],
        run: Box::new(move |x| Ok(vec![x[0].layer_norm(&[x[0].shape()[1]], Some(&x[1]), Some(&x[2]), 1e-5)?])),
    });
    let (ah, al, ad) = (8, q(1024, 64), 40);
    v.push(Case {
        name: "sdpa",
        shape: format!("(1,{ah},{al},{ad})"),
        flops: 4.0 * (ah * al * al * ad) as f64,
        bytes: 16.0 * (ah * al * ad) as f64,
        inputs: vec![
            rand(dev, &[1, ah, al, ad], 45, false),
            rand(dev, &[1, ah, al, ad], 46, false),
            rand(dev, &[1, ah, al, ad], 47, false),
        ],
        run: Box::new(|x| Ok(vec![x[0].scaled_dot_product_attention(&x[1], &x[2], None, false, None)?])),
    });
    v.push(Case {
        name: "sdpa_f16",
        shape: format!("(1,{ah},{al},{ad}) f16 storage"),
        flops: 4.0 * (ah * al * al * ad) as f64,
        bytes: 8.0 * (ah * al * ad) as f64,
        inputs: (45..48).map(|s| rand(dev, &[1, ah, al, ad], s, false).to_dtype(geostereo::DType::F16).unwrap()).collect(),
        run: Box::new(|x| Ok(vec![x[0].scaled_dot_product_attention(&x[1], &x[2], None, false, None)?])),
    });
    v.push(Case {
        name: "sdpa_backward",
        shape: format!("(1,{ah},{al},{ad})"),
        flops: 10.0 * (ah * al * al * ad) as f64,
        bytes: 32.0 * (ah * al * ad) as f64,
        inputs: vec![
            rand(dev, &[1, ah, al, ad], 48, true),
            rand(dev, &[1, ah, al, ad], 49, true),
            rand(dev, &[1, ah, al, ad], 50, true),
            rand(dev, &[1, ah, al, ad], 51, false),
        ],
        run: Box::new(|x| {
            let y = x[0].scaled_dot_product_attention(&x[1], &x[2], None, false, None)?;
            grads(y, &x[3], &x[..3])
        }),
    });
    // Stereo kernels at the 1/4 resolution of a 640x480 pair (FoundationStereo's sizes: 8 groups
    // of 28 channels, 48 disparities at 1/4 = 192 px), and the couplings at full resolution.
    let (sc, sh, sw, sd) = (q(224, 32), q(120, 24), q(160, 32), q(48, 12));
    let (fh, fw) = (q(480, 96), q(640, 128));
    let feat = |seed| rand(dev, &[1, sc, sh, sw], seed, false);
    let featg = |seed| rand(dev, &[1, sc, sh, sw], seed, true);
    let vol = (8 * sd * sh * sw) as f64;
    v.push(Case {
        name: "group_corr",
        shape: format!("(1,{sc},{sh},{sw}) G=8 D={sd}"),
        flops: 2.0 * vol * (sc / 8) as f64,
        bytes: 4.0 * vol + 8.0 * (sc * sh * sw) as f64,
        inputs: vec![feat(60), feat(61)],
        run: Box::new(move |x| Ok(vec![x[0].group_corr(&x[1], 8, sd, true)?])),
    });
    // The light branch's volume (one group of 32 channels, 16 disparities at 1/4): rows longer
    // than 4 x D take the direct kernel, not the matmul route.
    let (lc, ld) = (q(32, 8), q(16, 4));
    let lvol = (ld * sh * sw) as f64;
    v.push(Case {
        name: "group_corr_direct",
        shape: format!("(1,{lc},{sh},{sw}) G=1 D={ld}"),
        flops: 2.0 * lvol * lc as f64,
        bytes: 4.0 * lvol + 8.0 * (lc * sh * sw) as f64,
        inputs: vec![rand(dev, &[1, lc, sh, sw], 65, false), rand(dev, &[1, lc, sh, sw], 66, false)],
        run: Box::new(move |x| Ok(vec![x[0].group_corr(&x[1], 1, ld, false)?])),
    });
    v.push(Case {
        name: "group_corr_bwd",
        shape: format!("(1,{sc},{sh},{sw}) G=8 D={sd}"),
        flops: 4.0 * vol * (sc / 8) as f64,
        bytes: 8.0 * vol + 16.0 * (sc * sh * sw) as f64,
        inputs: vec![featg(62), featg(63), rand(dev, &[1, 8, sd, sh, sw], 64, false)],
        run: Box::new(move |x| grads(x[0].group_corr(&x[1], 8, sd, true)?, &x[2], &x[..2])),
    });
    let cc = q(12, 4);
    v.push(Case {
        name: "concat_volume",
        shape: format!("(1,{cc},{sh},{sw}) D={sd}"),
        flops: 0.0,
        bytes: 4.0 * (2 * cc * sd * sh * sw) as f64,
        inputs: vec![rand(dev, &[1, cc, sh, sw], 65, false), rand(dev, &[1, cc, sh, sw], 66, false)],
        run: Box::new(move |x| Ok(vec![x[0].concat_volume(&x[1], sd)?])),
    });
    v.push(Case {
        name: "soft_argmin",
        shape: format!("(1,{sd},{sh},{sw})"),
        flops: 0.0,
        bytes: 4.0 * (sd * sh * sw + sh * sw) as f64,
        inputs: vec![rand(dev, &[1, sd, sh, sw], 67, false)],
        run: Box::new(|x| Ok(vec![x[0].soft_argmin()?])),
    });
    v.push(Case {
        name: "soft_argmin_bwd",
        shape: format!("(1,{sd},{sh},{sw})"),
        flops: 0.0,
        bytes: 4.0 * (2 * sd * sh * sw + 2 * sh * sw) as f64,
        inputs: vec![rand(dev, &[1, sd, sh, sw], 83, true), rand(dev, &[1, 1, sh, sw], 84, false)],
        run: Box::new(|x| grads(x[0].soft_argmin()?, &x[1], &x[..1])),
    });
    v.push(Case {
        name: "corr_lookup",
        shape: format!("(1,{sh},{sw},{sw}) r=4"),
        flops: 0.0,
        bytes: 4.0 * (9 * 2 + 1) as f64 * (sh * sw) as f64,
        inputs: vec![rand(dev, &[1, sh, sw, sw], 68, false), scaled(rand(dev, &[1, 1, sh, sw], 69, false), 40.0, 40.0)],
        run: Box::new(|x| Ok(vec![x[0].corr_lookup(&x[1], 4)?])),
    });
    let gc = q(128, 16);
    v.push(Case {
        name: "conv_gru",
        shape: format!("(1,{gc},{sh},{sw})"),
        flops: 0.0,
        bytes: 16.0 * (gc * sh * sw) as f64,
        inputs: (70..73).map(|s| rand(dev, &[1, gc, sh, sw], s, false)).collect(),
        run: Box::new(|x| Ok(vec![x[0].conv_gru(&x[1], &x[2])?])),
    });
    v.push(Case {
        name: "context_upsample",
        shape: format!("(1,1,{sh},{sw}) x4"),
        flops: 0.0,
        bytes: 4.0 * (10 * fh * fw) as f64,
        inputs: vec![rand(dev, &[1, 1, sh, sw], 73, false), rand(dev, &[1, 9, sh * 4, sw * 4], 74, false)],
        run: Box::new(|x| Ok(vec![x[0].context_upsample(&x[1])?])),
    });
    v.push(Case {
        name: "context_upsample_bwd",
        shape: format!("(1,1,{sh},{sw}) x4"),
        flops: 0.0,
        bytes: 4.0 * (20 * fh * fw) as f64,
        inputs: vec![
            rand(dev, &[1, 1, sh, sw], 78, true),
            rand(dev, &[1, 9, sh * 4, sw * 4], 79, true),
            rand(dev, &[1, 1, sh * 4, sw * 4], 80, false),
        ],
        run: Box::new(|x| grads(x[0].context_upsample(&x[1])?, &x[2], &x[..2])),
    });
    // Full-size disparities of 0-40 px against a right view of 19-21 px (a twentieth of the pixels
    // consistent, so long runs): the scan's cost is one interpolated lookup of the right disparity
    // per pixel (two at the runs' ends).
    v.push(Case {
        name: "lr_consistency_fill",
        shape: format!("(1,1,{fh},{fw}) max_diff=1"),
        flops: 0.0,
        bytes: 4.0 * (4 * fh * fw) as f64,
        inputs: vec![scaled(rand(dev, &[1, 1, fh, fw], 95, false), 40.0, 20.0), scaled(rand(dev, &[1, 1, fh, fw], 96, false), 2.0, 20.0)],
        run: Box::new(|x| Ok(vec![x[0].lr_consistency_fill(&x[1], 1.0)?])),
    });
    // SGM's four paths (the vertex in the last) as predict's matching step runs them: the fine
    // level's 11-candidate band around a scene's disparity (a slanted plane and a box in front:
    // bases that mostly change by at most 1 from pixel to pixel, with jumps at the box's edges),
    // and the coarse level's 33 candidates at a quarter of the pixels (one band for all). About 8
    // operations per candidate and path; each pass reads the costs and the running sum and writes
    // the sum.
    for (k, h, w) in [(11, fh, fw), (33, fh / 2, fw / 2)] {
        let scene: Vec<f32> = (0..h * w)
            .map(|i| {
                let (y, x) = ((i / w) as f32, (i % w) as f32);
                let inside = (y - h as f32 / 2.0).abs() < h as f32 / 5.0 && (x - w as f32 / 2.0).abs() < w as f32 / 5.0;
                20.0 + 12.0 * x / w as f32 + 6.0 * y / h as f32 + if inside { 15.0 } else { 0.0 }
            })
            .collect();
        let disp =
            if k == 11 { Tensor::from_slice(dev, &scene, &[1, 1, h, w]).unwrap() } else { Tensor::full(dev, &[1, 1, h, w], 16.0).unwrap() };
        v.push(Case {
            name: if k == 11 { "sgm_disparity_band11" } else { "sgm_disparity_band33" },
            shape: format!("(1,{k},{h},{w}) paths=4"),
            flops: (4 * 8 * k * h * w) as f64,
            bytes: (4 * (4 * k + 3 * 2 * k) * h * w) as f64,
            inputs: vec![rand(dev, &[1, k, h, w], 100 + k as u64, false), disp],
            run: Box::new(|x| Ok(vec![x[0].sgm_disparity(&x[1], 0.04, 0.8)?])),
        });
    }
    // The fine level's census alone: both grey views' 48-bit census (48 comparisons a pixel,
    // CENSUS_RUN pixels of a row sharing each window row's loads; two words written a pixel),
    // then 11 Hamming distances a pixel (two words of the left, 22 of the right, one write each).
    v.push(Case {
        name: "census_costs",
        shape: format!("(1,1,{fh},{fw}) band=5 census=7"),
        flops: ((2 * 48 + 11 * 4) * fh * fw) as f64,
        bytes: (4 * (2 * (1 + 2) + 2 + 22 + 1 + 11) * fh * fw) as f64,
        inputs: vec![
            rand(dev, &[1, 1, fh, fw], 91, false),
            rand(dev, &[1, 1, fh, fw], 92, false),
            scaled(rand(dev, &[1, 1, fh, fw], 93, false), 40.0, 20.0),
        ],
        run: Box::new(|x| Ok(vec![x[0].census_costs(&x[1], &x[2], 5, 3)?])),
    });
    // predict's smoothing of the normals where the view has no texture: at full size the grey
    // (3 reads), the noise's two second differences (9 operations), g^2, the cell means of g, g^2 and the normals, the
    // upsampling of the confidence and of the smoothed normals (4 taps a channel), the blend and
    // two renormalizations; the boxes run on a sixteenth of the pixels (about 40 reads a pixel).
    v.push(Case {
        name: "smooth_textureless",
        shape: format!("(1,3,{fh},{fw}) texture=33 smooth=65 scale=1/4"),
        flops: (3 + 18 + 2 + 1 + 5 + 4 * 8 + 9 + 18) as f64 * (fh * fw) as f64,
        bytes: (4 * (3 + 1 + 2 + 2 + 1 + 5 + 4 * 4 + 3 * 3 + 2 * 6 + 3) * fh * fw) as f64,
        inputs: vec![rand(dev, &[1, 3, fh, fw], 94, false), rand(dev, &[1, 3, fh, fw], 95, false)],
        run: Box::new(|x| Ok(vec![geostereo::models::textureless::smooth_textureless(&x[0], &x[1], None)?])),
    });
    // predict's matching step on a full-size pair. Fine level: the census of both grey views (48
    // comparisons a pixel each), the band's 11 Hamming distances, SGM's four paths (about 8
    // operations per candidate and path; each pass reads the costs and the running sum and writes
    // the sum), the vertex and the separable median (45 compare-exchanges a pixel each). Coarse
    // level at a quarter of the pixels: 24-bit census, 33 distances, the prior (5 operations a
    // candidate, one read and write of the costs), four paths over 33 candidates, a 5-tap median.
    let coarse_flops = (2 * 24 + 33 * 4 + 33 * 5 + 4 * 33 * 8 + 2 * 20) * fh * fw / 4;
    let coarse_bytes = 4 * (6 + 33 + 2 * 33 + 4 * 67 + 4) * fh * fw / 4;
    v.push(Case {
        name: "subpixel_refine",
        shape: format!("(1,3,{fh},{fw}) coarse=1/2 band=5 census=7 paths=4"),
        flops: ((2 * 48 + 11 * 4 + 4 * 11 * 8 + 8 + 2 * 90) * fh * fw + coarse_flops) as f64,
        bytes: (4 * (6 + 4 + 16 + 4 * 34 + 12 + 4) * fh * fw + coarse_bytes) as f64,
        inputs: vec![
            rand(dev, &[1, 3, fh, fw], 97, false),
            rand(dev, &[1, 3, fh, fw], 98, false),
            scaled(rand(dev, &[1, 1, fh, fw], 99, false), 40.0, 20.0),
        ],
        run: Box::new(|x| Ok(vec![geostereo::models::stereo::subpixel::refine(&x[0], &x[1], &x[2], 64.0)?])),
    });
    v.push(Case {
        name: "d2n_bwd",
        shape: format!("(1,1,{fh},{fw}) k=3"),
        flops: 0.0,
        bytes: 4.0 * (8 * fh * fw) as f64,
        inputs: vec![scaled(rand(dev, &[1, 1, fh, fw], 81, false), 40.0, 60.0).requires_grad_(true), rand(dev, &[1, 3, fh, fw], 82, false)],
        run: Box::new(|x| grads(x[0].d2n(192.0, 1e-3, 3)?, &x[1], &x[..1])),
    });
    v.push(Case {
        name: "d2n",
        shape: format!("(1,1,{fh},{fw}) k=3"),
        flops: 0.0,
        bytes: 4.0 * (4 * fh * fw) as f64,
        inputs: vec![scaled(rand(dev, &[1, 1, fh, fw], 75, false), 40.0, 60.0)],
        run: Box::new(|x| Ok(vec![x[0].d2n(192.0, 1e-3, 3)?])),
    });
    let camera =
        geostereo::ops::stereo::coupling::Camera { fx: fw as f32, fy: fw as f32, cx: fw as f32 / 2.0, cy: fh as f32 / 2.0, doffs: 0.0 };
    let window = geostereo::geometry::PLANE_WINDOW;
    v.push(Case {
        name: "plane_normals",
        shape: format!("(1,1,{fh},{fw}) w={window}"),
        // The moments' two passes (4 channels, `window` taps each) dominate.
        flops: (2 * 2 * 4 * window * fh * fw) as f64,
        bytes: 4.0 * (16 * fh * fw) as f64,
        inputs: vec![scaled(rand(dev, &[1, 1, fh, fw], 78, false), 40.0, 30.0)],
        run: Box::new(move |x| Ok(vec![x[0].plane_normals(camera, window, geostereo::geometry::PLANE_TEMPERATURE)?])),
    });
    v.push(Case {
        name: "plane_normals_bwd",
        shape: format!("(1,1,{fh},{fw}) w={window}"),
        flops: (3 * 2 * 2 * 4 * window * fh * fw) as f64,
        bytes: 4.0 * (40 * fh * fw) as f64,
        inputs: vec![scaled(rand(dev, &[1, 1, fh, fw], 79, false), 40.0, 30.0).requires_grad_(true), rand(dev, &[1, 3, fh, fw], 80, false)],
        run: Box::new(move |x| grads(x[0].plane_normals(camera, window, geostereo::geometry::PLANE_TEMPERATURE)?, &x[1], &x[..1])),
    });
    v.push(Case {
        name: "warp_right_to_left",
        shape: format!("(1,3,{fh},{fw})"),
        flops: 0.0,
        bytes: 4.0 * (7 * fh * fw) as f64,
        inputs: vec![rand(dev, &[1, 3, fh, fw], 76, false), scaled(rand(dev, &[1, 1, fh, fw], 77, false), 80.0, 40.0)],
        run: Box::new(|x| {
            let (y, m) = x[0].warp_right_to_left(&x[1])?;
            Ok(vec![y, m])
        }),
    });
    let e = q(16 << 20, 1 << 16);
    v.push(Case {
        name: "gelu",
        shape: format!("{e}"),
        flops: 0.0,
        bytes: 8.0 * e as f64,
        inputs: vec![rand(dev, &[e], 11, false)],
        run: Box::new(|x| Ok(vec![x[0].gelu("none")?])),
    });
    v.push(Case {
        name: "gelu_backward",
        shape: format!("{e}"),
        flops: 0.0,
        bytes: 12.0 * e as f64,
        inputs: vec![rand(dev, &[e], 12, true), rand(dev, &[e], 13, false)],
        run: Box::new(|x| grads(x[0].gelu("none")?, &x[1], &x[..1])),
    });
    v.push(Case {
        name: "add",
        shape: format!("{e} + {e}"),
        flops: 0.0,
        bytes: 12.0 * e as f64,
        inputs: vec![rand(dev, &[e], 14, false), rand(dev, &[e], 15, false)],
        run: Box::new(|x| Ok(vec![x[0].add(&x[1])?])),
    });
    let (c, hw) = (q(320, 32), q(64 * 64, 256));
    v.push(Case {
        name: "add_broadcast",
        shape: format!("(1,{c},{hw}) + ({c},1)"),
        flops: 0.0,
        bytes: 8.0 * (c * hw) as f64,
        inputs: vec![rand(dev, &[1, c, hw], 16, false), rand(dev, &[c, 1], 17, false)],
        run: Box::new(|x| Ok(vec![x[0].add(&x[1])?])),
    });
    let (r, cc) = (q(4096, 256), q(4096, 256));
    v.push(Case {
        name: "sum_last_dim",
        shape: format!("({r},{cc}) dim=-1"),
        flops: 0.0,
        bytes: 4.0 * (r * cc) as f64,
        inputs: vec![rand(dev, &[r, cc], 18, false)],
        run: Box::new(|x| Ok(vec![x[0].sum_dims(&[-1], false)?])),
    });
    // Channel means over few channels and many pixels (3: what the grey views took before
    // `models::stereo::grey`, one invocation per pixel) and over many (64: the ZNCC's window means).
    for (c, h, w) in [(3, fh, fw), (64, fh / 4, fw / 4)] {
        v.push(Case {
            name: if c == 3 { "mean_channels_3" } else { "mean_channels_64" },
            shape: format!("(1,{c},{h},{w}) dim=1"),
            flops: 0.0,
            bytes: 4.0 * ((c + 1) * h * w) as f64,
            inputs: vec![rand(dev, &[1, c, h, w], 20 + c as u64, false)],
            run: Box::new(|x| Ok(vec![x[0].mean_dims(&[1], true)?])),
        });
    }
    // The ZNCC's windows: 8 x 8 of the grey view on the 1/4 grid.
    v.push(Case {
        name: "unfold",
        shape: format!("(1,1,{fh},{fw}) k=8 s=4 p=2"),
        flops: 0.0,
        bytes: 4.0 * (65 * fh * fw / 16) as f64,
        inputs: vec![rand(dev, &[1, 1, fh, fw], 30, false)],
        run: Box::new(|x| Ok(vec![x[0].unfold([8, 8], [1, 1], [2, 2], [4, 4])?])),
    });
    v.push(Case {
        name: "sum_all",
        shape: format!("({r},{cc})"),
        flops: 0.0,
        bytes: 4.0 * (r * cc) as f64,
        inputs: vec![rand(dev, &[r, cc], 19, false)],
        run: Box::new(|x| Ok(vec![x[0].sum()?])),
    });
    let (sr, sd) = (q(4096, 256), q(1024, 128));
    v.push(Case {
        name: "softmax",
        shape: format!("({sr},{sd}) dim=-1"),
        flops: 0.0,
        bytes: 8.0 * (sr * sd) as f64,
        inputs: vec![rand(dev, &[sr, sd], 20, false)],
        run: Box::new(|x| Ok(vec![x[0].softmax(-1)?])),
    });
    let (pc, ph) = (q(64, 8), q(256, 32));
    v.push(Case {
        name: "permute",
        shape: format!("(1,{pc},{ph},{ph}) -> (0,2,3,1)"),
        flops: 0.0,
        bytes: 8.0 * (pc * ph * ph) as f64,
        inputs: vec![rand(dev, &[1, pc, ph, ph], 21, false)],
        run: Box::new(|x| Ok(vec![x[0].permute(&[0, 2, 3, 1])?])),
    });
    v.push(Case {
        name: "pad_reflect",
        shape: format!("(1,{pc},{ph},{ph}) pad=1,1,1,1"),
        flops: 0.0,
        bytes: 4.0 * (pc * ph * ph) as f64 + 4.0 * (pc * (ph + 2) * (ph + 2)) as f64,
        inputs: vec![rand(dev, &[1, pc, ph, ph], 22, false)],
        run: Box::new(|x| Ok(vec![x[0].pad(&[1, 1, 1, 1], PadMode::Reflect, 0.0)?])),
    });
    v.push(Case {
        name: "cat",
        shape: format!("2 x (1,{pc},{ph},{ph}) dim=1"),
        flops: 0.0,
        bytes: 16.0 * (pc * ph * ph) as f64,
        inputs: vec![rand(dev, &[1, pc, ph, ph], 23, false), rand(dev, &[1, pc, ph, ph], 24, false)],
        run: Box::new(|x| Ok(vec![Tensor::cat(&[x[0].clone(), x[1].clone()], 1)?])),
    });
    v
}

fn fmt_row(r: &Row) -> String {
    let gf = if r.gflops > 0.0 { format!("{:.1}", r.gflops) } else { "-".into() };
    let (gb, pct) =
        if r.gflops > 0.0 || r.gbs > 0.0 { (format!("{:.1}", r.gbs), format!("{:.1}%", r.pct)) } else { ("-".into(), "-".into()) };
    format!("{:<16} {:<32} {:>10.3} {:>10} {:>10} {:>8} {:>9.1}", r.name, r.shape, r.ms, gf, gb, pct, r.peak_mib)
}

/// geostereo-bench: each case's time, GFLOP/s, GB/s and share of this device's measured peak.
#[derive(clap::Parser)]
#[command(name = "geostereo-bench", version)]
struct BenchArgs {
    /// One JSON object instead of the table.
    #[arg(long)]
    json: bool,
    /// A per-kernel profile (GPU timestamps) of each whole-model case.
    #[arg(long)]
    profile: bool,
    /// Small shapes (CI).
    #[arg(long)]
    quick: bool,
    /// Only the cases whose name contains this (the diffusion cases run only when named).
    #[arg(long, value_name = "TEXT")]
    filter: Option<String>,
    /// Untimed runs before the timed ones (GPU timestamps do not include pipeline compilation,
    /// so whole-model cases can take --warmup 0).
    #[arg(long, value_name = "N", default_value_t = 2)]
    warmup: usize,
    /// Timed runs per case.
    #[arg(long, value_name = "N", default_value_t = 5, value_parser = clap::builder::RangedU64ValueParser::<usize>::new().range(1..))]
    iters: usize,
    /// The model of the whole-model cases (default: the bundled model).
    #[arg(long, value_name = "PATH")]
    weights: Option<std::path::PathBuf>,
    /// Time by the wall clock, each dispatch submitted alone and waited for (the per-kernel
    /// profile too), not by GPU timestamps, which a driver may write before its work is done
    /// (lavapipe does once textures are bound). Includes the host's recording of the graph.
    #[arg(long)]
    wall_clock: bool,
}

fn main() {
    let BenchArgs { json, profile, quick, filter, warmup, iters, weights, wall_clock } = <BenchArgs as clap::Parser>::parse();
    let dev = match Device::new() {
        Ok(d) => d,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(1);
        }
    };
    let fail = |e: geostereo::Error| -> ! {
        eprintln!("error: {e}");
        std::process::exit(1)
    };
    // Peaks: FMA throughput and copy bandwidth of this device.
    let seed = rand(&dev, &[256], 99, false);
    let inv = if quick { 1 << 12 } else { 1 << 16 };
    let (fl, flops) = {
        let (_, f) = peak::fma_probe(&seed, inv, 256).unwrap_or_else(|e| fail(e));
        let c = Case {
            name: "peak_fma",
            shape: String::new(),
            flops: f,
            bytes: 0.0,
            inputs: vec![seed.clone()],
            run: Box::new(move |x| Ok(vec![peak::fma_probe(&x[0], inv, 256)?.0])),
        };
        (measure(&dev, &c, iters, warmup, (wall_clock, profile)).unwrap_or_else(|e| fail(e)).0, f)
    };
    let peak_gflops = flops / fl / 1e6;
    let cn = if quick { 1 << 18 } else { 16 << 20 };
    let big = rand(&dev, &[cn], 98, false);
    let c = Case {
        name: "peak_copy",
        shape: String::new(),
        flops: 0.0,
        bytes: 8.0 * cn as f64,
        inputs: vec![big],
        run: Box::new(|x| Ok(vec![peak::copy_probe(&x[0])?])),
    };
    let peak_gbs = c.bytes / measure(&dev, &c, iters, warmup, (wall_clock, profile)).unwrap_or_else(|e| fail(e)).0 / 1e6;
    drop(c);
    let mut rows = Vec::new();
    let wanted = |name: &str| filter.as_ref().is_none_or(|f| name.contains(f.as_str()));
    // Kernel cases hold their inputs from the start; whole-branch cases are built one at a time.
    let kernels = cases(&dev, quick).into_iter().filter(|c| wanted(c.name)).map(|c| Box::new(move || c) as Box<dyn FnOnce() -> Case>);
    // The diffusion cases hold SD-sized weights (3.5 GB): only when asked for by --filter.
    let asked = |n: &str| filter.as_ref().is_some_and(|f| n.contains(f.as_str()));
    let diffusion = diffusion::cases(&dev, quick).into_iter().filter(|(n, _)| asked(n));
    let branches = models::cases(&dev, quick, weights.as_deref())
        .into_iter()
        .filter(|(n, _)| wanted(n))
        .chain(diffusion)
        .map(|(_, f)| Box::new(f) as Box<dyn FnOnce() -> Case>);
    for make in kernels.collect::<Vec<_>>().into_iter().chain(branches) {
        dev.trim_pool();
        let resident = dev.mem_stats().in_use_bytes;
        let c = make();
        dev.reset_peak();
        let flops_before = dev.flops();
        let (ms, prof) = measure(&dev, &c, iters, warmup, (wall_clock, profile)).unwrap_or_else(|e| fail(e));
        // Whole models count their conv / matmul / attention FLOPs as they record (measure runs
        // the case iters + warmup times).
        let counted = (dev.flops() - flops_before) / (iters + warmup) as f64;
        let flops = if c.flops > 0.0 { c.flops } else { counted };
        // This case's inputs (and weights) plus what it allocates, without the other cases' inputs.
        let own: u64 = c.inputs.iter().map(|t| t.nbytes()).sum();
        let held = resident.saturating_sub(if c.name.starts_with("stereo") { 0 } else { own });
        let peak_mib = dev.mem_stats().peak_in_use_bytes.saturating_sub(held) as f64 / (1 << 20) as f64;
        if profile && !json {
            println!("{} {}:", c.name, c.shape);
            let total = prof.total_ms().max(1e-9);
            // GEOSTEREO_PROFILE_ROWS=N: more (or fewer) rows than 15.
            let rows = std::env::var("GEOSTEREO_PROFILE_ROWS").ok().and_then(|v| v.parse().ok()).unwrap_or(15);
            for k in prof.kernels.iter().take(rows) {
                println!("    {:<28} {:>5} calls {:>10.3} ms {:>5.1}%", k.label, k.calls, k.total_ms, 100.0 * k.total_ms / total);
            }
            if prof.kernels.len() > rows {
                let rest: f64 = prof.kernels[rows..].iter().map(|k| k.total_ms).sum();
                println!("    ({} more kernels: {rest:.3} ms)", prof.kernels.len() - rows);
            }
            print!("{}", geostereo::gpu::scope_table(&prof, "    "));
        }
        let gflops = flops / ms / 1e6;
        let gbs = c.bytes / ms / 1e6;
        let pct = if flops > 0.0 { 100.0 * gflops / peak_gflops } else { 100.0 * gbs / peak_gbs };
        let row = Row { name: c.name, shape: c.shape.clone(), ms, gflops, gbs, pct, peak_mib };
        if !json {
            // Also as it completes (the summary table follows at the end): long runs show progress.
            eprintln!("done: {}", fmt_row(&row));
        }
        rows.push(row);
    }
    let mem = dev.mem_stats();
    let timer = if dev.has_timestamps() && !wall_clock { "gpu-timestamps" } else { "wall-clock" };
    if json {
        let items: Vec<String> = rows
            .iter()
            .map(|r| {
                format!(
                    "{{\"name\": \"{}\", \"shape\": \"{}\", \"ms\": {:.4}, \"gflops\": {:.3}, \"gbs\": {:.3}, \"pct_of_peak\": {:.2}, \"peak_memory_mib\": {:.1}}}",
                    r.name, r.shape, r.ms, r.gflops, r.gbs, r.pct, r.peak_mib
                )
            })
            .collect();
        println!(
            "{{\"adapter\": \"{}\", \"timer\": \"{timer}\", \"peak_gflops\": {peak_gflops:.3}, \"peak_copy_gbs\": {peak_gbs:.3}, \"peak_memory_bytes\": {}, \"kernels\": [{}]}}",
            dev.adapter_name(),
            mem.peak_allocated_bytes,
            items.join(", ")
        );
    } else {
        println!("adapter: {}   timer: {timer}   iterations: {iters} (best)", dev.adapter_name());
        println!("measured peak: {peak_gflops:.1} GFLOP/s (FMA probe), {peak_gbs:.1} GB/s (copy probe)");
        println!("{:<16} {:<32} {:>10} {:>10} {:>10} {:>8} {:>9}", "kernel", "shape", "ms", "GFLOP/s", "GB/s", "% peak", "peak MiB");
        for r in &rows {
            println!("{}", fmt_row(r));
        }
        println!("peak device memory: {:.1} MiB", mem.peak_allocated_bytes as f64 / (1 << 20) as f64);
    }
}
