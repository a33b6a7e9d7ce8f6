//! f64 CPU references of every op in the kernel runner, with the same argument names and
//! attributes. They define the finite-difference gradient checks (tests/kernels.rs) and are kept
//! deliberately naive: plain loops over coordinates, no sharing with the GPU path.
use geostereo::error::Result;
use geostereo::ops::registry::Attrs;
use geostereo::tensor::numel;
use std::collections::BTreeMap;

pub mod stereo;

#[derive(Debug, Clone, PartialEq)]
pub struct RefTensor {
    pub shape: Vec<usize>,
    pub data: Vec<f64>,
}

impl RefTensor {
    pub fn new(shape: Vec<usize>, data: Vec<f64>) -> RefTensor {
        assert_eq!(numel(&shape), data.len());
        RefTensor { shape, data }
    }
    fn map(&self, f: impl Fn(f64) -> f64) -> RefTensor {
        RefTensor::new(self.shape.clone(), self.data.iter().map(|&x| f(x)).collect())
    }
}

fn arg_err<T>(op: &str, msg: impl Into<String>) -> Result<T> {
    Err(geostereo::Error::Argument { op: op.into(), msg: msg.into() })
}

/// numpy's broadcasting, written again here (not the engine's) so that the references check it.
fn broadcast_shape(op: &str, a: &[usize], b: &[usize]) -> Result<Vec<usize>> {
    let r = a.len().max(b.len());
    let (a, b) = (aligned_shape(a, r), aligned_shape(b, r));
    a.iter()
        .zip(&b)
        .map(|(&x, &y)| match (x, y) {
            _ if x == y || y == 1 => Ok(x),
            (1, _) => Ok(y),
            _ => arg_err(op, format!("shapes {a:?} and {b:?} do not broadcast")),
        })
        .collect()
}

/// `shape` with leading 1s up to `rank`.
fn aligned_shape(shape: &[usize], rank: usize) -> Vec<usize> {
    std::iter::repeat_n(1, rank - shape.len()).chain(shape.iter().copied()).collect()
}

fn unravel(mut i: usize, shape: &[usize]) -> Vec<usize> {
    let mut c = vec![0; shape.len()];
    for k in (0..shape.len()).rev() {
        c[k] = i % shape[k];
        i /= shape[k];
    }
    c
}

fn ravel(c: &[usize], shape: &[usize]) -> usize {
    c.iter().zip(shape).fold(0, |acc, (&x, &d)| acc * d + x)
}

fn norm(op: &str, d: i64, r: usize) -> Result<usize> {
    geostereo::tensor::norm_dim(op, d, r)
}

/// An int or an N-tuple attribute (PyTorch's _pair / _triple).
fn tuple<const N: usize>(a: &Attrs, name: &str) -> Result<[usize; N]> {
    let v = a.ints(name)?;
    let mut out = [0; N];
    for (i, o) in out.iter_mut().enumerate() {
        *o = if v.len() == 1 { v[0] } else { v[i] } as usize;
    }
    Ok(out)
}

/// erf to ~1e-13: Taylor series below 4, asymptotic erfc above.
pub fn erf(x: f64) -> f64 {
    let z = x.abs();
    let r = if z < 4.0 {
        let mut term = z;
        let mut sum = z;
        let mut n = 0.0;
        while term.abs() > 1e-17 * sum.abs() {
            n += 1.0;
            term *= -z * z / n;
            sum += term / (2.0 * n + 1.0);
        }
        sum * 2.0 / std::f64::consts::PI.sqrt()
    } else {
        let x2 = z * z;
        1.0 - (-x2).exp() / (z * std::f64::consts::PI.sqrt())
            * (1.0 - 1.0 / (2.0 * x2) + 3.0 / (4.0 * x2 * x2) - 15.0 / (8.0 * x2 * x2 * x2))
    };
    r.copysign(x)
}

fn sigmoid(x: f64) -> f64 {
    1.0 / (1.0 + (-x).exp())
}

fn broadcast(a: &RefTensor, b: &RefTensor, f: impl Fn(f64, f64) -> f64) -> Result<RefTensor> {
    let out = broadcast_shape("reference", &a.shape, &b.shape)?;
    let r = out.len();
    let al = aligned_shape(&a.shape, r);
    let bl = aligned_shape(&b.shape, r);
    let data = (0..numel(&out))
        .map(|i| {
            let c = unravel(i, &out);
            let ca: Vec<usize> = c.iter().zip(&al).map(|(&x, &d)| if d == 1 { 0 } else { x }).collect();
            let cb: Vec<usize> = c.iter().zip(&bl).map(|(&x, &d)| if d == 1 { 0 } else { x }).collect();
            f(a.data[ravel(&ca, &al)], b.data[ravel(&cb, &bl)])
        })
        .collect();
    Ok(RefTensor::new(out, data))
}

fn reduce(x: &RefTensor, dims: &[i64], keepdim: bool, init: f64, f: impl Fn(f64, f64) -> f64, mean: bool) -> Result<RefTensor> {
    let r = x.shape.len();
    let mut ds: Vec<usize> =
        if dims.is_empty() { (0..r).collect() } else { dims.iter().map(|&d| norm("reduce", d, r)).collect::<Result<_>>()? };
    ds.sort();
    let keep: Vec<usize> = (0..r).map(|i| if ds.contains(&i) { 1 } else { x.shape[i] }).collect();
    let mut out = vec![init; numel(&keep)];
    for (i, &v) in x.data.iter().enumerate() {
        let mut c = unravel(i, &x.shape);
        for &d in &ds {
            c[d] = 0;
        }
        let o = ravel(&c, &keep);
        out[o] = f(out[o], v);
    }
    if mean {
        let n: usize = ds.iter().map(|&d| x.shape[d]).product();
        out.iter_mut().for_each(|v| *v /= n as f64);
    }
    let shape = if keepdim { keep } else { (0..r).filter(|i| !ds.contains(i)).map(|i| x.shape[i]).collect() };
    Ok(RefTensor::new(shape, out))
}

fn softmax(x: &RefTensor, dim: i64, log: bool) -> Result<RefTensor> {
    let d = norm("softmax", dim, x.shape.len())?;
    let (outer, n, inner) = (numel(&x.shape[..d]), x.shape[d], numel(&x.shape[d + 1..]));
    let mut out = x.data.clone();
    for o in 0..outer {
        for i in 0..inner {
            let idx = |k: usize| (o * n + k) * inner + i;
            let m = (0..n).map(|k| x.data[idx(k)]).fold(f64::NEG_INFINITY, f64::max);
            let s: f64 = (0..n).map(|k| (x.data[idx(k)] - m).exp()).sum();
            for k in 0..n {
                let v = x.data[idx(k)] - m;
                out[idx(k)] = if log { v - s.ln() } else { v.exp() / s };
            }
        }
    }
    Ok(RefTensor::new(x.shape.clone(), out))
}

/// F.normalize with p = 2: x / max(||x||, eps) along `dim`.
fn normalize(x: &RefTensor, dim: i64, eps: f64) -> Result<RefTensor> {
    if x.shape.is_empty() {
        let v = x.data[0];
        return Ok(RefTensor::new(vec![], vec![v / v.abs().max(eps)]));
    }
    let d = norm("normalize", dim, x.shape.len())?;
    let (outer, n, inner) = (numel(&x.shape[..d]), x.shape[d], numel(&x.shape[d + 1..]));
    let mut out = x.data.clone();
    for o in 0..outer {
        for i in 0..inner {
            let idx = |k: usize| (o * n + k) * inner + i;
            let norm = (0..n).map(|k| x.data[idx(k)] * x.data[idx(k)]).sum::<f64>().sqrt().max(eps);
            for k in 0..n {
                out[idx(k)] = x.data[idx(k)] / norm;
            }
        }
    }
    Ok(RefTensor::new(x.shape.clone(), out))
}

fn matmul(a: &RefTensor, b: &RefTensor) -> Result<RefTensor> {
    let a2 = if a.shape.len() == 1 { RefTensor::new(vec![1, a.shape[0]], a.data.clone()) } else { a.clone() };
    let b2 = if b.shape.len() == 1 { RefTensor::new(vec![b.shape[0], 1], b.data.clone()) } else { b.clone() };
    let (ra, rb) = (a2.shape.len(), b2.shape.len());
    let (m, k, n) = (a2.shape[ra - 2], a2.shape[ra - 1], b2.shape[rb - 1]);
    if b2.shape[rb - 2] != k {
        return arg_err("matmul", "inner dims differ");
    }
    let batch = broadcast_shape("matmul", &a2.shape[..ra - 2], &b2.shape[..rb - 2])?;
    let al = aligned_shape(&a2.shape[..ra - 2], batch.len());
    let bl = aligned_shape(&b2.shape[..rb - 2], batch.len());
    let nb = numel(&batch);
    let mut out = vec![0.0; nb * m * n];
    for z in 0..nb {
        let c = unravel(z, &batch);
        let za = ravel(&c.iter().zip(&al).map(|(&x, &d)| if d == 1 { 0 } else { x }).collect::<Vec<_>>(), &al);
        let zb = ravel(&c.iter().zip(&bl).map(|(&x, &d)| if d == 1 { 0 } else { x }).collect::<Vec<_>>(), &bl);
        for i in 0..m {
            for j in 0..n {
                out[(z * m + i) * n + j] = (0..k).map(|t| a2.data[(za * m + i) * k + t] * b2.data[(zb * k + t) * n + j]).sum();
            }
        }
    }
    let mut shape = batch;
    if a.shape.len() > 1 {
        shape.push(m);
    }
    if b.shape.len() > 1 {
        shape.push(n);
    }
    Ok(RefTensor::new(shape, out))
}

fn gather(x: &RefTensor, out_shape: Vec<usize>, src: impl Fn(&[usize]) -> Option<Vec<usize>>, fill: f64) -> RefTensor {
    let data = (0..numel(&out_shape))
        .map(|i| match src(&unravel(i, &out_shape)) {
            Some(c) => x.data[ravel(&c, &x.shape)],
            None => fill,
        })
        .collect();
    RefTensor::new(out_shape, data)
}

fn pad(x: &RefTensor, pad: &[i64], mode: &str, value: f64) -> Result<RefTensor> {
    let r = x.shape.len();
    let mut lo = vec![0i64; r];
    let mut out = x.shape.clone();
    for (i, p) in pad.chunks(2).enumerate() {
        let d = r - 1 - i;
        lo[d] = p[0];
        out[d] = (x.shape[d] as i64 + p[0] + p[1]) as usize;
    }
    let shape = x.shape.clone();
    let mode = mode.to_string();
    Ok(gather(
        x,
        out,
        |c| {
            let mut s = Vec::with_capacity(r);
            for d in 0..r {
                let n = shape[d] as i64;
                let mut v = c[d] as i64 - lo[d];
                match mode.as_str() {
                    "replicate" => v = v.clamp(0, n - 1),
                    "reflect" => {
                        if v < 0 {
                            v = -v;
                        }
                        if v >= n {
                            v = 2 * (n - 1) - v;
                        }
                    }
                    _ => {
                        if v < 0 || v >= n {
                            return None;
                        }
                    }
                }
                s.push(v as usize);
            }
            Some(s)
        },
        value,
    ))
}

fn conv2d(x: &RefTensor, w: &RefTensor, b: Option<&RefTensor>, a: &Attrs) -> Result<RefTensor> {
    let pair = |n: &str| tuple::<2>(a, n);
    let (s, d, g) = (pair("stride")?, pair("dilation")?, a.i("groups")? as usize);
    let (n, cin, h, wd) = (x.shape[0], x.shape[1], x.shape[2], x.shape[3]);
    let (cout, cig, kh, kw) = (w.shape[0], w.shape[1], w.shape[2], w.shape[3]);
    // (top, left) padding and the padded extent, as PyTorch computes "same".
    let (pt, pl, he, we) = match a.s("padding")?.as_str() {
        "valid" => (0, 0, h, wd),
        "same" => {
            let (th, tw) = (d[0] * (kh - 1), d[1] * (kw - 1));
            (th / 2, tw / 2, h + th, wd + tw)
        }
        _ => {
            let p = pair("padding")?;
            (p[0], p[1], h + 2 * p[0], wd + 2 * p[1])
        }
    };
    let oh = (he - (d[0] * (kh - 1) + 1)) / s[0] + 1;
    let ow = (we - (d[1] * (kw - 1) + 1)) / s[1] + 1;
    let cog = cout / g;
    let mut out = vec![0.0; n * cout * oh * ow];
    for ni in 0..n {
        for co in 0..cout {
            let gi = co / cog;
            for y in 0..oh {
                for xo in 0..ow {
                    let mut acc = b.map_or(0.0, |b| b.data[co]);
                    for cl in 0..cig {
                        let ci = gi * cig + cl;
                        for ky in 0..kh {
                            for kx in 0..kw {
                                let iy = (y * s[0] + ky * d[0]) as i64 - pt as i64;
                                let ix = (xo * s[1] + kx * d[1]) as i64 - pl as i64;
                                if iy >= 0 && iy < h as i64 && ix >= 0 && ix < wd as i64 {
                                    acc += w.data[((co * cig + cl) * kh + ky) * kw + kx]
                                        * x.data[((ni * cin + ci) * h + iy as usize) * wd + ix as usize];
                                }
                            }
                        }
                    }
                    out[((ni * cout + co) * oh + y) * ow + xo] = acc;
                }
            }
        }
    }
    Ok(RefTensor::new(vec![n, cout, oh, ow], out))
}

fn conv3d(x: &RefTensor, w: &RefTensor, b: Option<&RefTensor>, a: &Attrs) -> Result<RefTensor> {
    let tri = |n: &str| tuple::<3>(a, n);
    let (s, p, d, g) = (tri("stride")?, tri("padding")?, tri("dilation")?, a.i("groups")? as usize);
    let (n, cin) = (x.shape[0], x.shape[1]);
    let xin = [x.shape[2], x.shape[3], x.shape[4]];
    let (cout, cig) = (w.shape[0], w.shape[1]);
    let k = [w.shape[2], w.shape[3], w.shape[4]];
    let o: Vec<usize> = (0..3).map(|i| (xin[i] + 2 * p[i] - d[i] * (k[i] - 1) - 1) / s[i] + 1).collect();
    let cog = cout / g;
    let mut out = vec![0.0; n * cout * o[0] * o[1] * o[2]];
    for ni in 0..n {
        for co in 0..cout {
            for oz in 0..o[0] {
                for oy in 0..o[1] {
                    for ox in 0..o[2] {
                        let mut acc = b.map_or(0.0, |b| b.data[co]);
                        for cl in 0..cig {
                            let ci = (co / cog) * cig + cl;
                            for kz in 0..k[0] {
                                for ky in 0..k[1] {
                                    for kx in 0..k[2] {
                                        let iz = (oz * s[0] + kz * d[0]) as i64 - p[0] as i64;
                                        let iy = (oy * s[1] + ky * d[1]) as i64 - p[1] as i64;
                                        let ix = (ox * s[2] + kx * d[2]) as i64 - p[2] as i64;
                                        if iz < 0 || iy < 0 || ix < 0 || iz >= xin[0] as i64 || iy >= xin[1] as i64 || ix >= xin[2] as i64 {
                                            continue;
                                        }
                                        let xi = (((ni * cin + ci) * xin[0] + iz as usize) * xin[1] + iy as usize) * xin[2] + ix as usize;
                                        let wi = (((co * cig + cl) * k[0] + kz) * k[1] + ky) * k[2] + kx;
                                        acc += x.data[xi] * w.data[wi];
                                    }
                                }
                            }
                        }
                        out[(((ni * cout + co) * o[0] + oz) * o[1] + oy) * o[2] + ox] = acc;
                    }
                }
            }
        }
    }
    Ok(RefTensor::new(vec![n, cout, o[0], o[1], o[2]], out))
}

/// avg_pool3d (count_include_pad, floor mode) by its definition.
fn avg_pool3d(x: &RefTensor, a: &Attrs) -> Result<RefTensor> {
    let tri = |n: &str| tuple::<3>(a, n);
    let k = tri("kernel_size")?;
    let s = if a.is_none("stride") { k } else { tri("stride")? };
    let p = tri("padding")?;
    let (nc, xi) = (x.shape[0] * x.shape[1], [x.shape[2], x.shape[3], x.shape[4]]);
    let o: Vec<usize> = (0..3).map(|i| (xi[i] + 2 * p[i] - k[i]) / s[i] + 1).collect();
    let mut out = vec![0.0; nc * o[0] * o[1] * o[2]];
    for q in 0..nc {
        for oz in 0..o[0] {
            for oy in 0..o[1] {
                for ox in 0..o[2] {
                    let mut acc = 0.0;
                    for kz in 0..k[0] {
                        for ky in 0..k[1] {
                            for kx in 0..k[2] {
                                let (z, y, xx) = (
                                    (oz * s[0] + kz) as i64 - p[0] as i64,
                                    (oy * s[1] + ky) as i64 - p[1] as i64,
                                    (ox * s[2] + kx) as i64 - p[2] as i64,
                                );
                                if z >= 0 && y >= 0 && xx >= 0 && z < xi[0] as i64 && y < xi[1] as i64 && xx < xi[2] as i64 {
                                    acc += x.data[((q * xi[0] + z as usize) * xi[1] + y as usize) * xi[2] + xx as usize];
                                }
                            }
                        }
                    }
                    out[((q * o[0] + oz) * o[1] + oy) * o[2] + ox] = acc / (k[0] * k[1] * k[2]) as f64;
                }
            }
        }
    }
    Ok(RefTensor::new(vec![x.shape[0], x.shape[1], o[0], o[1], o[2]], out))
}

/// conv_transpose3d as a scatter, like conv_transpose2d below.
fn conv_transpose3d(x: &RefTensor, w: &RefTensor, b: Option<&RefTensor>, a: &Attrs) -> Result<RefTensor> {
    let tri = |n: &str| tuple::<3>(a, n);
    let (s, p, op, d, g) = (tri("stride")?, tri("padding")?, tri("output_padding")?, tri("dilation")?, a.i("groups")? as usize);
    let (n, cin) = (x.shape[0], x.shape[1]);
    let xi = [x.shape[2], x.shape[3], x.shape[4]];
    let (cog, k) = (w.shape[1], [w.shape[2], w.shape[3], w.shape[4]]);
    let cout = cog * g;
    let o: Vec<usize> = (0..3).map(|i| (xi[i] - 1) * s[i] + d[i] * (k[i] - 1) + op[i] + 1 - 2 * p[i]).collect();
    let cig = cin / g;
    let mut out = vec![0.0; n * cout * o[0] * o[1] * o[2]];
    for ni in 0..n {
        for ci in 0..cin {
            for z in 0..xi[0] {
                for y in 0..xi[1] {
                    for xx in 0..xi[2] {
                        let v = x.data[(((ni * cin + ci) * xi[0] + z) * xi[1] + y) * xi[2] + xx];
                        for cl in 0..cog {
                            let co = (ci / cig) * cog + cl;
                            for kz in 0..k[0] {
                                for ky in 0..k[1] {
                                    for kx in 0..k[2] {
                                        let oz = (z * s[0] + kz * d[0]) as i64 - p[0] as i64;
                                        let oy = (y * s[1] + ky * d[1]) as i64 - p[1] as i64;
                                        let ox = (xx * s[2] + kx * d[2]) as i64 - p[2] as i64;
                                        if oz < 0 || oy < 0 || ox < 0 || oz >= o[0] as i64 || oy >= o[1] as i64 || ox >= o[2] as i64 {
                                            continue;
                                        }
                                        let oi = (((ni * cout + co) * o[0] + oz as usize) * o[1] + oy as usize) * o[2] + ox as usize;
                                        out[oi] += v * w.data[(((ci * cog + cl) * k[0] + kz) * k[1] + ky) * k[2] + kx];
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
    }
    if let Some(b) = b {
        let sp = o[0] * o[1] * o[2];
        for (i, v) in out.iter_mut().enumerate() {
            *v += b.data[(i / sp) % cout];
        }
    }
    Ok(RefTensor::new(vec![n, cout, o[0], o[1], o[2]], out))
}

/// conv_transpose2d as the scatter it is: every input element adds w x to the outputs it reaches.
fn conv_transpose2d(x: &RefTensor, w: &RefTensor, b: Option<&RefTensor>, a: &Attrs) -> Result<RefTensor> {
    let pair = |n: &str| tuple::<2>(a, n);
    let (s, p, op, d, g) = (pair("stride")?, pair("padding")?, pair("output_padding")?, pair("dilation")?, a.i("groups")? as usize);
    let (n, cin, h, wd) = (x.shape[0], x.shape[1], x.shape[2], x.shape[3]);
    let (cog, kh, kw) = (w.shape[1], w.shape[2], w.shape[3]);
    let cout = cog * g;
    let oh = (h - 1) * s[0] + d[0] * (kh - 1) + op[0] + 1 - 2 * p[0];
    let ow = (wd - 1) * s[1] + d[1] * (kw - 1) + op[1] + 1 - 2 * p[1];
    let cig = cin / g;
    let mut out = vec![0.0; n * cout * oh * ow];
    for ni in 0..n {
        for ci in 0..cin {
            let gi = ci / cig;
            for y in 0..h {
                for xx in 0..wd {
                    let v = x.data[((ni * cin + ci) * h + y) * wd + xx];
                    for cl in 0..cog {
                        let co = gi * cog + cl;
                        for ky in 0..kh {
                            for kx in 0..kw {
                                let oy = (y * s[0] + ky * d[0]) as i64 - p[0] as i64;
                                let ox = (xx * s[1] + kx * d[1]) as i64 - p[1] as i64;
                                if oy >= 0 && (oy as usize) < oh && ox >= 0 && (ox as usize) < ow {
                                    out[((ni * cout + co) * oh + oy as usize) * ow + ox as usize] +=
                                        v * w.data[((ci * cog + cl) * kh + ky) * kw + kx];
                                }
                            }
                        }
                    }
                }
            }
        }
    }
    if let Some(b) = b {
        for (i, o) in out.iter_mut().enumerate() {
            *o += b.data[(i / (oh * ow)) % cout];
        }
    }
    Ok(RefTensor::new(vec![n, cout, oh, ow], out))
}

/// One separable interpolate pass along `dim` in f64, with PyTorch's coordinate rules.
fn resample_dim(x: &RefTensor, dim: usize, lout: usize, mode: &str, align: bool, factor: Option<f64>) -> RefTensor {
    let lin = x.shape[dim];
    let scale = if align && mode != "nearest" {
        if lout > 1 {
            (lin - 1) as f64 / (lout - 1) as f64
        } else {
            0.0
        }
    } else {
        factor.map_or(lin as f64 / lout as f64, |f| 1.0 / f)
    };
    let n = lin as i64;
    let taps = |j: usize| -> Vec<(usize, f64)> {
        if mode == "nearest" {
            return vec![(((j as f64 * scale).floor() as usize).min(lin - 1), 1.0)];
        }
        let mut src = if align { scale * j as f64 } else { scale * (j as f64 + 0.5) - 0.5 };
        if mode == "bicubic" {
            let f = src.floor();
            let t = src - f;
            let a = -0.75;
            let c1 = |x: f64| ((a + 2.0) * x - (a + 3.0)) * x * x + 1.0;
            let c2 = |x: f64| ((a * x - 5.0 * a) * x + 8.0 * a) * x - 4.0 * a;
            let w = [c2(t + 1.0), c1(t), c1(1.0 - t), c2(2.0 - t)];
            return (0..4).map(|k| ((f as i64 - 1 + k as i64).clamp(0, n - 1) as usize, w[k])).collect();
        }
        src = src.max(0.0);
        let i0 = (src.floor() as usize).min(lin - 1);
        let l = src - i0 as f64;
        vec![(i0, 1.0 - l), ((i0 + 1).min(lin - 1), l)]
    };
    let mut shape = x.shape.clone();
    shape[dim] = lout;
    let (outer, inner) = (numel(&x.shape[..dim]), numel(&x.shape[dim + 1..]));
    let mut out = vec![0.0; outer * lout * inner];
    for o in 0..outer {
        for j in 0..lout {
            for (t, w) in taps(j) {
                for i in 0..inner {
                    out[(o * lout + j) * inner + i] += w * x.data[(o * lin + t) * inner + i];
                }
            }
        }
    }
    RefTensor::new(shape, out)
}

fn out_len(n: usize, k: usize, s: usize, p: usize, d: usize, ceil: bool) -> usize {
    let span = n as i64 + 2 * p as i64 - (d * (k - 1)) as i64 - 1;
    let mut o = (span + if ceil { s as i64 - 1 } else { 0 }) / s as i64 + 1;
    if ceil && (o - 1) * s as i64 >= (n + p) as i64 {
        o -= 1;
    }
    o as usize
}

/// avg_pool2d, max_pool2d, adaptive_avg_pool2d and unfold in f64 by their definitions.
fn window_op(op: &str, x: &RefTensor, a: &Attrs) -> Result<RefTensor> {
    let pair = |n: &str| tuple::<2>(a, n);
    let (n, c, h, w) = (x.shape[0], x.shape[1], x.shape[2], x.shape[3]);
    let at = |nc: usize, y: i64, xx: i64| -> Option<f64> {
        (y >= 0 && y < h as i64 && xx >= 0 && xx < w as i64).then(|| x.data[(nc * h + y as usize) * w + xx as usize])
    };
    if op == "adaptive_avg_pool2d" {
        let o = pair("output_size")?;
        let mut out = vec![0.0; n * c * o[0] * o[1]];
        for nc in 0..n * c {
            for oy in 0..o[0] {
                for ox in 0..o[1] {
                    let (y0, y1) = (oy * h / o[0], ((oy + 1) * h).div_ceil(o[0]));
                    let (x0, x1) = (ox * w / o[1], ((ox + 1) * w).div_ceil(o[1]));
                    let mut acc = 0.0;
                    for y in y0..y1 {
                        for xx in x0..x1 {
                            acc += x.data[(nc * h + y) * w + xx];
                        }
                    }
                    out[(nc * o[0] + oy) * o[1] + ox] = acc / ((y1 - y0) * (x1 - x0)) as f64;
                }
            }
        }
        return Ok(RefTensor::new(vec![n, c, o[0], o[1]], out));
    }
    let k = pair("kernel_size")?;
    let s = if a.is_none("stride") { k } else { pair("stride")? };
    let p = pair("padding")?;
    let d = if op == "avg_pool2d" { [1, 1] } else { pair("dilation")? };
    let ceil = op != "unfold" && a.b("ceil_mode")?;
    let (oh, ow) = (out_len(h, k[0], s[0], p[0], d[0], ceil), out_len(w, k[1], s[1], p[1], d[1], ceil));
    if op == "unfold" {
        let mut out = vec![0.0; n * c * k[0] * k[1] * oh * ow];
        for nc in 0..n * c {
            for ky in 0..k[0] {
                for kx in 0..k[1] {
                    for oy in 0..oh {
                        for ox in 0..ow {
                            let y = (oy * s[0] + ky * d[0]) as i64 - p[0] as i64;
                            let xx = (ox * s[1] + kx * d[1]) as i64 - p[1] as i64;
                            out[((nc * k[0] + ky) * k[1] + kx) * oh * ow + oy * ow + ox] = at(nc, y, xx).unwrap_or(0.0);
                        }
                    }
                }
            }
        }
        return Ok(RefTensor::new(vec![n, c * k[0] * k[1], oh * ow], out));
    }
    let mut out = vec![0.0; n * c * oh * ow];
    for nc in 0..n * c {
        for oy in 0..oh {
            for ox in 0..ow {
                let (hs, ws) = ((oy * s[0]) as i64 - p[0] as i64, (ox * s[1]) as i64 - p[1] as i64);
                let v = if op == "max_pool2d" {
                    let mut m = f64::NEG_INFINITY;
                    for ky in 0..k[0] {
                        for kx in 0..k[1] {
                            if let Some(v) = at(nc, hs + (ky * d[0]) as i64, ws + (kx * d[1]) as i64) {
                                m = m.max(v);
                            }
                        }
                    }
                    m
                } else {
                    let mut acc = 0.0;
                    let mut cnt = 0usize;
                    for ky in 0..k[0] as i64 {
                        for kx in 0..k[1] as i64 {
                            if let Some(v) = at(nc, hs + ky, ws + kx) {
                                acc += v;
                                cnt += 1;
                            }
                        }
                    }
                    let he = (hs + k[0] as i64).min((h + p[0]) as i64);
                    let we = (ws + k[1] as i64).min((w + p[1]) as i64);
                    let div = if !a.is_none("divisor_override") {
                        a.i("divisor_override")? as f64
                    } else if a.b("count_include_pad")? {
                        ((he - hs) * (we - ws)) as f64
                    } else {
                        cnt as f64
                    };
                    acc / div
                };
                out[(nc * oh + oy) * ow + ox] = v;
            }
        }
    }
    Ok(RefTensor::new(vec![n, c, oh, ow], out))
}

fn grid_sample(x: &RefTensor, g: &RefTensor, a: &Attrs) -> Result<RefTensor> {
    let (n, c, h, w) = (x.shape[0], x.shape[1], x.shape[2], x.shape[3]);
    let (ho, wo) = (g.shape[1], g.shape[2]);
    let (nearest, border, align) = (a.s("mode")? == "nearest", a.s("padding_mode")? == "border", a.b("align_corners")?);
    let un = |v: f64, size: usize| {
        let s = size as f64;
        let c = if align { (v + 1.0) / 2.0 * (s - 1.0) } else { ((v + 1.0) * s - 1.0) / 2.0 };
        if border {
            c.clamp(0.0, s - 1.0)
        } else {
            c
        }
    };
    let mut out = vec![0.0; n * c * ho * wo];
    for ni in 0..n {
        for pix in 0..ho * wo {
            let gi = (ni * ho * wo + pix) * 2;
            let (ix, iy) = (un(g.data[gi], w), un(g.data[gi + 1], h));
            for ci in 0..c {
                let at = |y: i64, xx: i64| {
                    if y < 0 || y >= h as i64 || xx < 0 || xx >= w as i64 {
                        0.0
                    } else {
                        x.data[((ni * c + ci) * h + y as usize) * w + xx as usize]
                    }
                };
                out[(ni * c + ci) * ho * wo + pix] = if nearest {
                    at(iy.round_ties_even() as i64, ix.round_ties_even() as i64)
                } else {
                    let (x0, y0) = (ix.floor(), iy.floor());
                    let (fx, fy) = (ix - x0, iy - y0);
                    let (xi, yi) = (x0 as i64, y0 as i64);
                    at(yi, xi) * (1.0 - fx) * (1.0 - fy)
                        + at(yi, xi + 1) * fx * (1.0 - fy)
                        + at(yi + 1, xi) * (1.0 - fx) * fy
                        + at(yi + 1, xi + 1) * fx * fy
                };
            }
        }
    }
    Ok(RefTensor::new(vec![n, c, ho, wo], out))
}

/// Normalization over rows of m elements; affine index (r % g) * (m / s) + j / s.
#[allow(clippy::too_many_arguments)]
fn norm_rows(
    x: &RefTensor,
    rows: usize,
    m: usize,
    s: usize,
    g: usize,
    w: Option<&RefTensor>,
    b: Option<&RefTensor>,
    eps: f64,
) -> RefTensor {
    let mut out = x.data.clone();
    for r in 0..rows {
        let row = &x.data[r * m..(r + 1) * m];
        let mean = row.iter().sum::<f64>() / m as f64;
        let var = row.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / m as f64;
        let rstd = 1.0 / (var + eps).sqrt();
        for j in 0..m {
            let a = (r % g) * (m / s) + j / s;
            let mut v = (row[j] - mean) * rstd;
            if let Some(w) = w {
                v *= w.data[a];
            }
            if let Some(b) = b {
                v += b.data[a];
            }
            out[r * m + j] = v;
        }
    }
    RefTensor::new(x.shape.clone(), out)
}

fn sdpa(q: &RefTensor, k: &RefTensor, v: &RefTensor, mask: Option<&RefTensor>, causal: bool, scale: Option<f64>) -> RefTensor {
    let (b, h, l, d) = (q.shape[0], q.shape[1], q.shape[2], q.shape[3]);
    let (s, dv) = (k.shape[2], v.shape[3]);
    let scale = scale.unwrap_or(1.0 / (d as f64).sqrt());
    let ml = mask.map(|m| aligned_shape(&m.shape, 4));
    let mut out = vec![0.0; b * h * l * dv];
    for bh in 0..b * h {
        for i in 0..l {
            let mut sc: Vec<f64> = (0..s)
                .map(|j| {
                    if causal && j > i {
                        return f64::NEG_INFINITY;
                    }
                    let dot: f64 = (0..d).map(|t| q.data[(bh * l + i) * d + t] * k.data[(bh * s + j) * d + t]).sum();
                    let add = match (mask, &ml) {
                        (Some(m), Some(ms)) => {
                            let c = [bh / h, bh % h, i, j];
                            let cc: Vec<usize> = c.iter().zip(ms).map(|(&x, &dd)| if dd == 1 { 0 } else { x }).collect();
                            m.data[ravel(&cc, ms)]
                        }
                        _ => 0.0,
                    };
                    dot * scale + add
                })
                .collect();
            let mx = sc.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
            sc.iter_mut().for_each(|x| *x = (*x - mx).exp());
            let z: f64 = sc.iter().sum();
            for t in 0..dv {
                out[(bh * l + i) * dv + t] = (0..s).map(|j| sc[j] / z * v.data[(bh * s + j) * dv + t]).sum();
            }
        }
    }
    RefTensor::new(vec![b, h, l, dv], out)
}

/// Evaluates `op` in f64. `inputs` are named as in the kernel runner.
pub fn eval(op: &str, x: &BTreeMap<String, RefTensor>, a: &Attrs) -> Result<RefTensor> {
    // PyTorch's unbatched forms: the input one dim short runs as a batch of one; a 0-d softmax
    // runs on one element.
    let batched = match op {
        "conv2d" | "conv_transpose2d" | "avg_pool2d" | "max_pool2d" | "adaptive_avg_pool2d" => Some(4),
        "conv3d" | "conv_transpose3d" | "avg_pool3d" => Some(5),
        "softmax" | "log_softmax" => Some(1),
        _ => None,
    };
    if let (Some(r), Some(inp)) = (batched, x.get("input")) {
        if inp.shape.len() + 1 == r {
            let mut y = x.clone();
            let lead = if r == 1 { vec![1] } else { [&[1][..], &inp.shape[..]].concat() };
            y.insert("input".into(), RefTensor::new(lead, inp.data.clone()));
            let out = eval(op, &y, a)?;
            return Ok(RefTensor::new(out.shape[1..].to_vec(), out.data));
        }
    }
    let t = |n: &str| x.get(n).ok_or_else(|| geostereo::Error::Argument { op: op.into(), msg: format!("missing {n}") });
    let input = || t("input");
    Ok(match op {
        "neg" => input()?.map(|v| -v),
        "relu" => input()?.map(|v| v.max(0.0)),
        "relu6" => input()?.map(|v| v.clamp(0.0, 6.0)),
        "leaky_relu" => {
            let s = a.f("negative_slope")? as f64;
            input()?.map(|v| if v > 0.0 { v } else { v * s })
        }
        "gelu" => {
            if a.s("approximate")? == "tanh" {
                let c = (2.0 / std::f64::consts::PI).sqrt();
                input()?.map(|v| 0.5 * v * (1.0 + (c * (v + 0.044715 * v * v * v)).tanh()))
            } else {
                input()?.map(|v| 0.5 * v * (1.0 + erf(v / std::f64::consts::SQRT_2)))
            }
        }
        "silu" => input()?.map(|v| v * sigmoid(v)),
        "sigmoid" => input()?.map(sigmoid),
        "tanh" => input()?.map(f64::tanh),
        "exp" => input()?.map(f64::exp),
        "log" => input()?.map(f64::ln),
        "sqrt" => input()?.map(f64::sqrt),
        "abs" => input()?.map(f64::abs),
        "round" => input()?.map(f64::round_ties_even),
        "clamp" => {
            let (lo, hi) = (a.opt_f("min")?.map(|v| v as f64), a.opt_f("max")?.map(|v| v as f64));
            input()?.map(|v| {
                let v = lo.map_or(v, |l| v.max(l));
                hi.map_or(v, |h| v.min(h))
            })
        }
        "pow" => match x.get("exponent") {
            Some(e) => broadcast(input()?, e, f64::powf)?,
            None => {
                let e = a.f("exponent")? as f64;
                input()?.map(|v| v.powf(e))
            }
        },
        "add" | "sub" => {
            let al = a.f("alpha")? as f64 * if op == "sub" { -1.0 } else { 1.0 };
            broadcast(input()?, t("other")?, |p, q| p + al * q)?
        }
        "mul" => broadcast(input()?, t("other")?, |p, q| p * q)?,
        "div" => broadcast(input()?, t("other")?, |p, q| p / q)?,
        "smooth_l1_loss" => {
            let (x, y, beta) = (input()?, t("target")?, a.f("beta")? as f64);
            let n = x.data.len().max(1) as f64;
            let sum: f64 = x
                .data
                .iter()
                .zip(&y.data)
                .map(|(p, q)| {
                    let d = (p - q).abs();
                    if d < beta {
                        0.5 * d * d / beta
                    } else {
                        d - 0.5 * beta
                    }
                })
                .sum();
            RefTensor::new(vec![], vec![sum / n])
        }
        "maximum" => broadcast(input()?, t("other")?, f64::max)?,
        "minimum" => broadcast(input()?, t("other")?, f64::min)?,
        "sum" => reduce(input()?, &a.ints("dim")?, a.b("keepdim")?, 0.0, |p, q| p + q, false)?,
        "mean" => reduce(input()?, &a.ints("dim")?, a.b("keepdim")?, 0.0, |p, q| p + q, true)?,
        "amax" => reduce(input()?, &a.ints("dim")?, a.b("keepdim")?, f64::NEG_INFINITY, f64::max, false)?,
        "softmax" => softmax(input()?, a.i("dim")?, false)?,
        "normalize" => normalize(input()?, a.i("dim")?, a.f("eps")? as f64)?,
        "log_softmax" => softmax(input()?, a.i("dim")?, true)?,
        "matmul" => matmul(input()?, t("other")?)?,
        "linear" => {
            let w = t("weight")?;
            let wt = RefTensor::new(
                vec![w.shape[1], w.shape[0]],
                (0..w.data.len()).map(|i| w.data[(i % w.shape[0]) * w.shape[1] + i / w.shape[0]]).collect(),
            );
            let y = matmul(input()?, &wt)?;
            match x.get("bias") {
                Some(b) => broadcast(&y, b, |p, q| p + q)?,
                None => y,
            }
        }
        "permute" | "transpose" => {
            let i = input()?;
            let r = i.shape.len();
            let dims: Vec<usize> = if op == "permute" {
                a.ints("dims")?.iter().map(|&d| norm(op, d, r)).collect::<Result<_>>()?
            } else {
                let mut d: Vec<usize> = (0..r).collect();
                d.swap(norm(op, a.i("dim0")?, r)?, norm(op, a.i("dim1")?, r)?);
                d
            };
            let out: Vec<usize> = dims.iter().map(|&d| i.shape[d]).collect();
            gather(
                i,
                out,
                |c| {
                    let mut s = vec![0; r];
                    for (k, &d) in dims.iter().enumerate() {
                        s[d] = c[k];
                    }
                    Some(s)
                },
                0.0,
            )
        }
        "flip" => {
            let i = input()?;
            let r = i.shape.len();
            let dims: Vec<usize> = a.ints("dims")?.iter().map(|&d| norm(op, d, r)).collect::<Result<_>>()?;
            let sh = i.shape.clone();
            gather(i, sh.clone(), |c| Some((0..r).map(|k| if dims.contains(&k) { sh[k] - 1 - c[k] } else { c[k] }).collect()), 0.0)
        }
        "reshape" => {
            let i = input()?;
            let sh = a.ints("shape")?;
            let known: i64 = sh.iter().filter(|&&d| d != -1).product();
            RefTensor::new(sh.iter().map(|&d| if d == -1 { i.data.len() / known as usize } else { d as usize }).collect(), i.data.clone())
        }
        "expand" => {
            let i = input()?;
            let out: Vec<usize> = a.ints("size")?.iter().map(|&d| d as usize).collect();
            let al = aligned_shape(&i.shape, out.len());
            let lead = out.len() - i.shape.len();
            gather(i, out, |c| Some((lead..c.len()).map(|k| if al[k] == 1 { 0 } else { c[k] }).collect()), 0.0)
        }
        "cat" => {
            let parts: Vec<&RefTensor> = (0..).map_while(|k| x.get(&format!("tensors.{k}"))).collect();
            let d = norm(op, a.i("dim")?, parts[0].shape.len())?;
            let mut out = parts[0].shape.clone();
            out[d] = parts.iter().map(|p| p.shape[d]).sum();
            let data = (0..numel(&out))
                .map(|i| {
                    let mut c = unravel(i, &out);
                    for p in &parts {
                        if c[d] < p.shape[d] {
                            return p.data[ravel(&c, &p.shape)];
                        }
                        c[d] -= p.shape[d];
                    }
                    unreachable!()
                })
                .collect();
            RefTensor::new(out, data)
        }
        "slice" => {
            let i = input()?;
            let d = norm(op, a.i("dim")?, i.shape.len())?;
            let n = i.shape[d] as i64;
            let cl = |v: i64| if v < 0 { (v + n).max(0) } else { v.min(n) };
            let (s, e, st) = (cl(a.i("start")?), cl(a.i("end")?), a.i("step")? as usize);
            let len = if e > s { ((e - s) as usize).div_ceil(st) } else { 0 };
            let mut out = i.shape.clone();
            out[d] = len;
            gather(
                i,
                out,
                |c| {
                    let mut c = c.to_vec();
                    c[d] = s as usize + c[d] * st;
                    Some(c)
                },
                0.0,
            )
        }
        "avg_pool2d" | "max_pool2d" | "adaptive_avg_pool2d" | "unfold" => window_op(op, input()?, a)?,
        "pixel_shuffle" | "pixel_unshuffle" => {
            let i = input()?;
            let (n, c, h, w) = (i.shape[0], i.shape[1], i.shape[2], i.shape[3]);
            if op == "pixel_shuffle" {
                let r = a.i("upscale_factor")? as usize;
                let co = c / (r * r);
                gather(
                    i,
                    vec![n, co, h * r, w * r],
                    |q| Some(vec![q[0], q[1] * r * r + (q[2] % r) * r + q[3] % r, q[2] / r, q[3] / r]),
                    0.0,
                )
            } else {
                let r = a.i("downscale_factor")? as usize;
                gather(
                    i,
                    vec![n, c * r * r, h / r, w / r],
                    |q| Some(vec![q[0], q[1] / (r * r), q[2] * r + (q[1] % (r * r)) / r, q[3] * r + q[1] % r]),
                    0.0,
                )
            }
        }
        "grid_sample" => grid_sample(input()?, t("grid")?, a)?,
        "interpolate" => {
            let mut cur = input()?.clone();
            let sp = cur.shape.len() - 2;
            let mode = a.s("mode")?;
            let align = !a.is_none("align_corners") && a.b("align_corners")?;
            let factors: Option<Vec<f64>> = if a.is_none("scale_factor") {
                None
            } else {
                let f = a.floats("scale_factor")?;
                Some(if f.len() == 1 { vec![f[0]; sp] } else { f })
            };
            let sizes: Vec<usize> = match &factors {
                Some(f) => (0..sp).map(|d| (cur.shape[2 + d] as f64 * f[d]).floor() as usize).collect(),
                None => {
                    let s = a.ints("size")?;
                    (0..sp).map(|d| if s.len() == 1 { s[0] as usize } else { s[d] as usize }).collect()
                }
            };
            for d in 0..sp {
                cur = resample_dim(&cur, 2 + d, sizes[d], &mode, align, factors.as_ref().map(|f| f[d]));
            }
            cur
        }
        "conv_transpose3d" => conv_transpose3d(input()?, t("weight")?, x.get("bias"), a)?,
        "avg_pool3d" => avg_pool3d(input()?, a)?,
        "conv3d" => conv3d(input()?, t("weight")?, x.get("bias"), a)?,
        "conv_transpose2d" => conv_transpose2d(input()?, t("weight")?, x.get("bias"), a)?,
        "conv2d" => conv2d(input()?, t("weight")?, x.get("bias"), a)?,
        "batch_norm" => {
            let i = input()?;
            let c = i.shape[1];
            let sp: usize = i.shape[2..].iter().product();
            let n = i.shape[0];
            let (mean, var): (Vec<f64>, Vec<f64>) = if a.b("training")? {
                (0..c)
                    .map(|ch| {
                        let vals: Vec<f64> =
                            (0..n).flat_map(|b| (0..sp).map(move |q| (b, q))).map(|(b, q)| i.data[(b * c + ch) * sp + q]).collect();
                        let m = vals.iter().sum::<f64>() / vals.len() as f64;
                        (m, vals.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / vals.len() as f64)
                    })
                    .unzip()
            } else {
                (t("running_mean")?.data.clone(), t("running_var")?.data.clone())
            };
            let eps = a.f("eps")? as f64;
            let mut out = i.data.clone();
            for (k, o) in out.iter_mut().enumerate() {
                let ch = (k / sp) % c;
                let mut v = (*o - mean[ch]) / (var[ch] + eps).sqrt();
                if let Some(w) = x.get("weight") {
                    v *= w.data[ch];
                }
                if let Some(b) = x.get("bias") {
                    v += b.data[ch];
                }
                *o = v;
            }
            RefTensor::new(i.shape.clone(), out)
        }
        "group_norm" | "instance_norm" => {
            let i = input()?;
            let c = i.shape[1];
            let g = if op == "group_norm" { a.i("num_groups")? as usize } else { c };
            let sp: usize = i.shape[2..].iter().product();
            norm_rows(i, i.shape[0] * g, c / g * sp, sp, g, x.get("weight"), x.get("bias"), a.f("eps")? as f64)
        }
        "layer_norm" => {
            let i = input()?;
            let m: usize = a.ints("normalized_shape")?.iter().map(|&d| d as usize).product();
            norm_rows(i, i.data.len() / m, m, 1, 1, x.get("weight"), x.get("bias"), a.f("eps")? as f64)
        }
        "scaled_dot_product_attention" => {
            sdpa(t("query")?, t("key")?, t("value")?, x.get("attn_mask"), a.b("is_causal")?, a.opt_f("scale")?.map(|v| v as f64))
        }
        "to" => match a.s("dtype")?.as_str() {
            "float16" | "torch.float16" | "half" => input()?.map(|v| half::f16::from_f64(v).to_f64()),
            _ => input()?.clone(),
        },
        "pad" => pad(input()?, &a.ints("pad")?, &a.s("mode")?, a.f("value")? as f64)?,
        "group_corr" => stereo::group_corr(t("left")?, t("right")?, a)?,
        "concat_volume" => stereo::concat_volume(t("left")?, t("right")?, a)?,
        "corr_volume_1d" => stereo::corr_volume_1d(t("left")?, t("right")?),
        "corr_lookup" => stereo::corr_lookup(t("volume")?, t("coords")?, a)?,
        "soft_argmin" => stereo::soft_argmin(input()?, a)?,
        "lr_consistency_fill" => stereo::lr_consistency_fill(t("disparity")?, t("right_disparity")?, a)?,
        "subpixel_argmin" => stereo::subpixel_argmin(t("costs")?),
        "median_blur" => stereo::median_blur(input()?, a.pair("kernel_size")?),
        "weighted_median_filter" => stereo::weighted_median_filter(input()?, t("joint")?, a)?,
        "census_costs" => stereo::census_costs(t("left")?, t("right")?, t("disparity")?, a)?,
        "sgm_path" => stereo::sgm_path(t("costs")?, t("disparity")?, a)?,
        "disparity_prior" => stereo::disparity_prior(t("costs")?, t("disparity")?, x.get("weights"), a)?,
        "conv_gru" => stereo::conv_gru(t("h")?, t("z")?, t("q")?),
        "context_upsample" => stereo::context_upsample(t("disparity")?, t("mask")?),
        "d2n" => stereo::d2n(t("disparity")?, a)?,
        "plane_normals" => stereo::plane_normals(t("disparity")?, a)?,
        "warp_right_to_left" => stereo::warp(t("image")?, t("disparity")?),
        "fuse_plane_fits" => stereo::fuse_plane_fits(t("normals")?, t("plane")?, a)?,
        other => return arg_err(other, "no f64 reference for this op"),
    })
}
