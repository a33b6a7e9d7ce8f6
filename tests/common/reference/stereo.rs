//! f64 references of the stereo kernels (src/ops/stereo), plain loops as the rest of reference/.
use super::RefTensor;
use geostereo::error::Result;
use geostereo::ops::registry::Attrs;

fn d4(t: &RefTensor) -> [usize; 4] {
    [t.shape[0], t.shape[1], t.shape[2], t.shape[3]]
}

pub(super) fn group_corr(l: &RefTensor, r: &RefTensor, a: &Attrs) -> Result<RefTensor> {
    let [b, c, h, w] = d4(l);
    let (g, d, norm) = (a.positive("groups")?, a.positive("max_disp")?, a.b("normalize")?);
    let cpg = c / g;
    let at = |t: &RefTensor, bb: usize, ch: usize, y: usize, x: usize| t.data[((bb * c + ch) * h + y) * w + x];
    let gnorm = |t: &RefTensor, bb: usize, gi: usize, y: usize, x: usize| {
        (0..cpg).map(|j| at(t, bb, gi * cpg + j, y, x).powi(2)).sum::<f64>().sqrt().max(1e-12)
    };
    let mut out = vec![0.0; b * g * d * h * w];
    for bb in 0..b {
        for gi in 0..g {
            for dd in 0..d {
                for y in 0..h {
                    for x in dd..w {
                        let dot: f64 = (0..cpg).map(|j| at(l, bb, gi * cpg + j, y, x) * at(r, bb, gi * cpg + j, y, x - dd)).sum();
                        let v = if norm { dot / (gnorm(l, bb, gi, y, x) * gnorm(r, bb, gi, y, x - dd)) } else { dot / cpg as f64 };
                        out[(((bb * g + gi) * d + dd) * h + y) * w + x] = v;
                    }
                }
            }
        }
    }
    Ok(RefTensor::new(vec![b, g, d, h, w], out))
}

pub(super) fn concat_volume(l: &RefTensor, r: &RefTensor, a: &Attrs) -> Result<RefTensor> {
    let [b, c, h, w] = d4(l);
    let d = a.positive("max_disp")?;
    let mut out = vec![0.0; b * 2 * c * d * h * w];
    for bb in 0..b {
        for ch in 0..2 * c {
            for dd in 0..d {
                for y in 0..h {
                    for x in 0..w {
                        let v = if ch < c {
                            l.data[((bb * c + ch) * h + y) * w + x]
                        } else if x >= dd {
                            r.data[((bb * c + ch - c) * h + y) * w + x - dd]
                        } else {
                            0.0
                        };
                        out[(((bb * 2 * c + ch) * d + dd) * h + y) * w + x] = v;
                    }
                }
            }
        }
    }
    Ok(RefTensor::new(vec![b, 2 * c, d, h, w], out))
}

pub(super) fn corr_volume_1d(l: &RefTensor, r: &RefTensor) -> RefTensor {
    let [b, c, h, w] = d4(l);
    let mut out = vec![0.0; b * h * w * w];
    for bb in 0..b {
        for y in 0..h {
            for x1 in 0..w {
                for x2 in 0..w {
                    let dot: f64 =
                        (0..c).map(|ch| l.data[((bb * c + ch) * h + y) * w + x1] * r.data[((bb * c + ch) * h + y) * w + x2]).sum();
                    out[((bb * h + y) * w + x1) * w + x2] = dot / (c as f64).sqrt();
                }
            }
        }
    }
    RefTensor::new(vec![b, h, w, w], out)
}

/// Linear interpolation of `row` at x, zero outside.
fn lerp_row(row: &[f64], x: f64) -> f64 {
    let x0 = x.floor();
    let a = x - x0;
    let at = |i: f64| if i >= 0.0 && (i as usize) < row.len() { row[i as usize] } else { 0.0 };
    at(x0) * (1.0 - a) + at(x0 + 1.0) * a
}

pub(super) fn corr_lookup(v: &RefTensor, coords: &RefTensor, a: &Attrs) -> Result<RefTensor> {
    let [b, h, w, w2] = d4(v);
    let r = a.count("radius")?;
    let nk = 2 * r + 1;
    let mut out = vec![0.0; b * nk * h * w];
    for bb in 0..b {
        for y in 0..h {
            for x in 0..w {
                let row = ((bb * h + y) * w + x) * w2;
                let c = coords.data[(bb * h + y) * w + x];
                for k in 0..nk {
                    out[((bb * nk + k) * h + y) * w + x] = lerp_row(&v.data[row..row + w2], c + k as f64 - r as f64);
                }
            }
        }
    }
    Ok(RefTensor::new(vec![b, nk, h, w], out))
}

/// soft_argmin over dim 1; with a radius r > 0, over [k - r, k + r] around the first maximum k.
pub(super) fn soft_argmin(x: &RefTensor, a: &Attrs) -> Result<RefTensor> {
    let [b, d, h, w] = d4(x);
    let r = a.count("radius")?;
    let hw = h * w;
    let mut out = vec![0.0; b * hw];
    for bb in 0..b {
        for q in 0..hw {
            let v: Vec<f64> = (0..d).map(|k| x.data[(bb * d + k) * hw + q]).collect();
            let m = v.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
            let k = v.iter().position(|&t| t == m).unwrap();
            let (lo, hi) = if r == 0 { (0, d - 1) } else { (k.saturating_sub(r), (k + r).min(d - 1)) };
            let s: f64 = (lo..=hi).map(|j| (v[j] - m).exp()).sum();
            out[bb * hw + q] = (lo..=hi).map(|j| j as f64 * (v[j] - m).exp() / s).sum();
        }
    }
    Ok(RefTensor::new(vec![b, 1, h, w], out))
}

pub(super) fn conv_gru(hh: &RefTensor, z: &RefTensor, q: &RefTensor) -> RefTensor {
    let data = (0..hh.data.len())
        .map(|i| {
            let s = 1.0 / (1.0 + (-z.data[i]).exp());
            (1.0 - s) * hh.data[i] + s * q.data[i].tanh()
        })
        .collect();
    RefTensor::new(hh.shape.clone(), data)
}

pub(super) fn context_upsample(disp: &RefTensor, mask: &RefTensor) -> RefTensor {
    let [b, _, h2, w2] = d4(disp);
    let [_, _, h, w] = d4(mask);
    let s = h / h2;
    let mut out = vec![0.0; b * h * w];
    for bb in 0..b {
        for y in 0..h {
            for x in 0..w {
                let m: Vec<f64> = (0..9).map(|k| mask.data[((bb * 9 + k) * h + y) * w + x]).collect();
                let mx = m.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
                let sum: f64 = m.iter().map(|&t| (t - mx).exp()).sum();
                let (cy, cx) = ((y / s) as i64, (x / s) as i64);
                let mut acc = 0.0;
                for (k, &mk) in m.iter().enumerate() {
                    let (ny, nx) = (cy + k as i64 / 3 - 1, cx + k as i64 % 3 - 1);
                    if ny >= 0 && nx >= 0 && (ny as usize) < h2 && (nx as usize) < w2 {
                        acc += (mk - mx).exp() / sum * disp.data[(bb * h2 + ny as usize) * w2 + nx as usize];
                    }
                }
                out[(bb * h + y) * w + x] = acc * s as f64;
            }
        }
    }
    RefTensor::new(vec![b, 1, h, w], out)
}

pub(super) fn d2n(disp: &RefTensor, a: &Attrs) -> Result<RefTensor> {
    let [b, _, h, w] = d4(disp);
    let (md, eps, k) = (a.f("max_disp")? as f64, a.f("eps")? as f64, a.positive("kernel_size")?);
    let z0: Vec<f64> = disp.data.iter().map(|&v| -(v / md).clamp(eps, 1.0).ln()).collect();
    let r = (k / 2) as i64;
    let at = |bb: usize, y: i64, x: i64| z0[(bb * h + y.clamp(0, h as i64 - 1) as usize) * w + x.clamp(0, w as i64 - 1) as usize];
    let mut z = vec![0.0; b * h * w];
    for bb in 0..b {
        for y in 0..h as i64 {
            for x in 0..w as i64 {
                let mut s = 0.0;
                for dy in -r..=r {
                    for dx in -r..=r {
                        s += at(bb, y + dy, x + dx);
                    }
                }
                z[(bb * h + y as usize) * w + x as usize] = s / (k * k) as f64;
            }
        }
    }
    let nc = |i: usize, n: usize| if n < 2 { 0.0 } else { 2.0 * i as f64 / (n - 1) as f64 - 1.0 };
    let pt = |bb: usize, y: usize, x: usize| {
        let zz = z[(bb * h + y) * w + x];
        [nc(x, w) * zz, nc(y, h) * zz, zz]
    };
    let sub = |p: [f64; 3], q: [f64; 3], f: f64| [(p[0] - q[0]) * f, (p[1] - q[1]) * f, (p[2] - q[2]) * f];
    let mut out = vec![0.0; b * 3 * h * w];
    for bb in 0..b {
        for y in 0..h {
            for x in 0..w {
                let tx = match (w, x) {
                    (1, _) => [0.0; 3],
                    (_, 0) => sub(pt(bb, y, 1), pt(bb, y, 0), 1.0),
                    (_, x) if x == w - 1 => sub(pt(bb, y, x), pt(bb, y, x - 1), 1.0),
                    _ => sub(pt(bb, y, x + 1), pt(bb, y, x - 1), 0.5),
                };
                let ty = match (h, y) {
                    (1, _) => [0.0; 3],
                    (_, 0) => sub(pt(bb, 1, x), pt(bb, 0, x), 1.0),
                    (_, y) if y == h - 1 => sub(pt(bb, y, x), pt(bb, y - 1, x), 1.0),
                    _ => sub(pt(bb, y + 1, x), pt(bb, y - 1, x), 0.5),
                };
                let n = [tx[1] * ty[2] - tx[2] * ty[1], tx[2] * ty[0] - tx[0] * ty[2], tx[0] * ty[1] - tx[1] * ty[0]];
                let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt().max(1e-12);
                let s = if n[2] > 0.0 { -1.0 } else { 1.0 };
                for (ci, v) in n.iter().enumerate() {
                    out[((bb * 3 + ci) * h + y) * w + x] = s * v / len;
                }
            }
        }
    }
    Ok(RefTensor::new(vec![b, 3, h, w], out))
}

/// The least-squares plane of the window of half size r centred at (y, x) of batch bb (replicated
/// borders), by the 3 x 3 normal equations: (its calibrated unit normal, its RMS residual).
fn window_fit(disp: &RefTensor, bb: usize, y: i64, x: i64, r: i64, cam: [f64; 5]) -> ([f64; 3], f64) {
    let [_, _, h, w] = d4(disp);
    let [fx, fy, cx, cy, doffs] = cam;
    let at = |y: i64, x: i64| disp.data[(bb * h + y.clamp(0, h as i64 - 1) as usize) * w + x.clamp(0, w as i64 - 1) as usize];
    let (mut m, mut rhs) = ([[0f64; 3]; 3], [0f64; 3]);
    for dy in -r..=r {
        for dx in -r..=r {
            let f = [dx as f64, dy as f64, 1.0];
            let d = at(y + dy, x + dx);
            for i in 0..3 {
                rhs[i] += f[i] * d;
                for j in 0..3 {
                    m[i][j] += f[i] * f[j];
                }
            }
        }
    }
    let [ga, gb, gc] = solve3(m, rhs);
    let mut res = 0.0;
    for dy in -r..=r {
        for dx in -r..=r {
            res += (at(y + dy, x + dx) - ga * dx as f64 - gb * dy as f64 - gc).powi(2);
        }
    }
    let side = (2 * r + 1) as f64;
    let rms = (res / (side * side) + 1e-6).sqrt();
    let n = [ga * fx, gb * fy, gc + doffs + ga * (cx - x as f64) + gb * (cy - y as f64)];
    let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt().max(1e-12);
    (n.map(|v| v / len), rms)
}

/// The fits of the windows that vote at (y, x): its own and those centred r away (rows and
/// columns) that lie inside the image.
fn vote_fits(disp: &RefTensor, bb: usize, y: i64, x: i64, r: i64, cam: [f64; 5]) -> Vec<([f64; 3], f64)> {
    let [_, _, h, w] = d4(disp);
    (-1..=1)
        .flat_map(|sy| (-1..=1).map(move |sx| (y + sy * r, x + sx * r)))
        .filter(|&(qy, qx)| (qy, qx) == (y, x) || (qy >= r && qx >= r && qy + r < h as i64 && qx + r < w as i64))
        .map(|(qy, qx)| window_fit(disp, bb, qy, qx, r, cam))
        .collect()
}

/// Plane-fit normals, written directly: each window's values (replicated borders) fitted by the
/// 3 x 3 normal equations, the mean squared residual summed out, the nine candidates' unit
/// normals weighted by exp(-rms / T) over the pixel's own and those lying inside the image.
pub(super) fn plane_normals(disp: &RefTensor, a: &Attrs) -> Result<RefTensor> {
    let [b, _, h, w] = d4(disp);
    let cam = [a.f("fx")? as f64, a.f("fy")? as f64, a.f("cx")? as f64, a.f("cy")? as f64, a.f("doffs")? as f64];
    let (win, t) = (a.positive("window")?, a.f("temperature")? as f64);
    let r = (win / 2) as i64;
    let mut out = vec![0.0; b * 3 * h * w];
    for bb in 0..b {
        for y in 0..h as i64 {
            for x in 0..w as i64 {
                let mut s = [0.0; 3];
                for (n, rms) in &vote_fits(disp, bb, y, x, r, cam) {
                    for k in 0..3 {
                        s[k] += (-rms / t).exp() * n[k];
                    }
                }
                let len = (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]).sqrt();
                for k in 0..3 {
                    out[((bb * 3 + k) * h + y as usize) * w + x as usize] = -s[k] / len;
                }
            }
        }
    }
    Ok(RefTensor::new(vec![b, 3, h, w], out))
}

/// `Tensor::plane_fits`' residual, written directly: the smallest RMS residual among the windows
/// that vote at each pixel (the residual does not depend on the camera).
pub fn plane_residual(disp: &RefTensor, window: usize) -> RefTensor {
    let [b, _, h, w] = d4(disp);
    let r = (window / 2) as i64;
    let mut out = vec![0.0; b * h * w];
    for bb in 0..b {
        for y in 0..h as i64 {
            for x in 0..w as i64 {
                let best = vote_fits(disp, bb, y, x, r, [1.0, 1.0, 0.0, 0.0, 0.0]).iter().map(|f| f.1).fold(f64::INFINITY, f64::min);
                out[(bb * h + y as usize) * w + x as usize] = best;
            }
        }
    }
    RefTensor::new(vec![b, 1, h, w], out)
}

/// x of m x = rhs (Cramer's rule; m symmetric positive definite here).
fn solve3(m: [[f64; 3]; 3], rhs: [f64; 3]) -> [f64; 3] {
    let det = |m: [[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det(m);
    let col = |i: usize| {
        let mut c = m;
        for (row, v) in c.iter_mut().zip(rhs) {
            row[i] = v;
        }
        det(c) / d
    };
    [col(0), col(1), col(2)]
}

pub(super) fn warp(img: &RefTensor, disp: &RefTensor) -> RefTensor {
    let [b, c, h, w] = d4(img);
    let mut out = vec![0.0; b * c * h * w];
    for bb in 0..b {
        for ch in 0..c {
            for y in 0..h {
                let row = ((bb * c + ch) * h + y) * w;
                for x in 0..w {
                    let sx = x as f64 - disp.data[(bb * h + y) * w + x];
                    out[row + x] = lerp_row(&img.data[row..row + w], sx);
                }
            }
        }
    }
    RefTensor::new(vec![b, c, h, w], out)
}

/// The left-right consistency fill, written from its definition rather than the kernel's scan:
/// flag every pixel, then give each flagged pixel the smaller of its nearest unflagged
/// neighbours' disparities in the row (one of them at a row's end; its own where the row has none).
pub(super) fn lr_consistency_fill(l: &RefTensor, r: &RefTensor, a: &Attrs) -> Result<RefTensor> {
    let [b, _, h, w] = d4(l);
    let max_diff = a.f("max_diff")? as f64;
    let mut out = l.data.clone();
    for row in 0..b * h {
        let (dl, dr) = (&l.data[row * w..(row + 1) * w], &r.data[row * w..(row + 1) * w]);
        let bad: Vec<bool> = (0..w)
            .map(|u| {
                let x = u as f64 - dl[u];
                if !(x >= 0.0 && x <= (w - 1) as f64) {
                    return true;
                }
                let (i0, f) = (x.floor() as usize, x - x.floor());
                let v = dr[i0] * (1.0 - f) + dr[(i0 + 1).min(w - 1)] * f;
                (dl[u] - v).abs() > max_diff
            })
            .collect();
        for u in (0..w).filter(|&u| bad[u]) {
            let left = (0..u).rev().find(|&j| !bad[j]).map(|j| dl[j]);
            let right = (u + 1..w).find(|&j| !bad[j]).map(|j| dl[j]);
            out[row * w + u] = match (left, right) {
                (Some(p), Some(q)) => p.min(q),
                (Some(v), None) | (None, Some(v)) => v,
                (None, None) => dl[u],
            };
        }
    }
    Ok(RefTensor { shape: l.shape.clone(), data: out })
}

/// The sub-pixel step from its definition: at each pixel the first minimum of the K costs,
/// moved inward to have two neighbours, plus the crossing of the two lines of opposite slopes
/// through the three, the steeper side's slope (0 where neither side rises), clipped to half a step.
pub(super) fn subpixel_argmin(c: &RefTensor) -> RefTensor {
    let [b, k, h, w] = d4(c);
    let hw = h * w;
    let mut out = vec![0.0; b * hw];
    for bb in 0..b {
        for q in 0..hw {
            let at = |i: usize| c.data[(bb * k + i) * hw + q];
            let first_min = (1..k).fold(0, |m, i| if at(i) < at(m) { i } else { m });
            let i = first_min.clamp(1, k - 2);
            let (a, m, z) = (at(i - 1), at(i), at(i + 1));
            let slope = (a - m).max(z - m);
            let vertex = if slope > 0.0 { ((a - z) / (2.0 * slope)).clamp(-0.5, 0.5) } else { 0.0 };
            out[bb * hw + q] = i as f64 - ((k - 1) / 2) as f64 + vertex;
        }
    }
    RefTensor { shape: vec![b, 1, h, w], data: out }
}

/// The median filter from its definition: each plane's pixel takes the middle of its window's
/// values sorted, the coordinates clamped into the plane (replicated borders).
pub(super) fn median_blur(x: &RefTensor, [kh, kw]: [usize; 2]) -> RefTensor {
    let [n, c, h, w] = d4(x);
    let (r, s) = ((kh / 2) as i64, (kw / 2) as i64);
    let mut out = vec![0.0; x.data.len()];
    for plane in 0..n * c {
        for y in 0..h as i64 {
            for u in 0..w as i64 {
                let mut v: Vec<f64> = (-r..=r)
                    .flat_map(|dy| (-s..=s).map(move |dx| (dy, dx)))
                    .map(|(dy, dx)| {
                        let (sy, sx) = ((y + dy).clamp(0, h as i64 - 1) as usize, (u + dx).clamp(0, w as i64 - 1) as usize);
                        x.data[(plane * h + sy) * w + sx]
                    })
                    .collect();
                v.sort_by(f64::total_cmp);
                out[(plane * h + y as usize) * w + u as usize] = v[v.len() / 2];
            }
        }
    }
    RefTensor { shape: x.shape.clone(), data: out }
}

/// The joint weighted median from its definition: each window position (`dilation` pixels
/// apart, clamped into the plane) weighs exp(-|J_q - J_p|^2 / (2 sigma^2)); the values sorted, the first whose running
/// weight reaches half the window's; with max_diff > 0 the pixel keeps its own value where that
/// median is in (x - max_diff, x + max_diff].
pub(super) fn weighted_median_filter(x: &RefTensor, joint: &RefTensor, a: &Attrs) -> Result<RefTensor> {
    let [n, c, h, w] = d4(x);
    let g = joint.shape[1];
    let (r, sigma, dl) = (a.count("r")? as i64, a.f("sigma")? as f64, a.count("dilation")? as i64);
    let max_diff = a.f("max_diff")? as f64;
    let mut out = vec![0.0; x.data.len()];
    let at = |plane: usize, y: i64, u: i64| (plane * h + y.clamp(0, h as i64 - 1) as usize) * w + u.clamp(0, w as i64 - 1) as usize;
    for plane in 0..n * c {
        let jp = plane / c * g;
        for y in 0..h as i64 {
            for u in 0..w as i64 {
                let mut vw: Vec<(f64, f64)> = (-r..=r)
                    .flat_map(|dy| (-r..=r).map(move |dx| (dy * dl, dx * dl)))
                    .map(|(dy, dx)| {
                        let d2: f64 = (0..g).map(|k| (joint.data[at(jp + k, y + dy, u + dx)] - joint.data[at(jp + k, y, u)]).powi(2)).sum();
                        (x.data[at(plane, y + dy, u + dx)], (-d2 / (2.0 * sigma * sigma)).exp())
                    })
                    .collect();
                vw.sort_by(|p, q| p.0.total_cmp(&q.0));
                let half = vw.iter().map(|p| p.1).sum::<f64>() / 2.0;
                let mut run = 0.0;
                let m = vw.iter().find(|p| {
                    run += p.1;
                    run >= half
                });
                let (m, own) = (m.unwrap_or(&vw[vw.len() - 1]).0, x.data[at(plane, y, u)]);
                let keep = max_diff > 0.0 && m > own - max_diff && m <= own + max_diff;
                out[at(plane, y, u)] = if keep { own } else { m };
            }
        }
    }
    Ok(RefTensor { shape: x.shape.clone(), data: out })
}

/// The whole disparity at the middle of a pixel's matching band: round(max(d, 0)), halves to even.
fn band_base(d: f64) -> i64 {
    d.max(0.0).round_ties_even() as i64
}

/// Census costs from their definition: each pixel's census as the list of its window's
/// comparisons with the centre (replicated borders), and the share of them that differ between
/// the left pixel and the right pixel at each whole disparity of its band (1 outside the view).
pub(super) fn census_costs(l: &RefTensor, r: &RefTensor, disp: &RefTensor, a: &Attrs) -> Result<RefTensor> {
    let [b, _, h, w] = d4(l);
    let (radius, s) = (a.i("radius")?, a.i("census_radius")?);
    let census = |img: &RefTensor, bb: usize, y: i64, x: i64| -> Vec<bool> {
        let at = |yy: i64, xx: i64| img.data[(bb * h + yy.clamp(0, h as i64 - 1) as usize) * w + xx.clamp(0, w as i64 - 1) as usize];
        let c = at(y, x);
        (-s..=s).flat_map(|dy| (-s..=s).map(move |dx| (dy, dx))).filter(|&o| o != (0, 0)).map(|(dy, dx)| at(y + dy, x + dx) < c).collect()
    };
    let n = (2 * radius + 1) as usize;
    let mut out = vec![0.0; b * n * h * w];
    for bb in 0..b {
        for y in 0..h {
            for x in 0..w {
                let cl = census(l, bb, y as i64, x as i64);
                let base = band_base(disp.data[(bb * h + y) * w + x]);
                for k in 0..n {
                    let xr = x as i64 - (base + k as i64 - radius);
                    out[((bb * n + k) * h + y) * w + x] = if (0..w as i64).contains(&xr) {
                        let cr = census(r, bb, y as i64, xr);
                        cl.iter().zip(&cr).filter(|(p, q)| p != q).count() as f64 / cl.len() as f64
                    } else {
                        1.0
                    };
                }
            }
        }
    }
    Ok(RefTensor::new(vec![b, n, h, w], out))
}

/// The truncated L1 prior added to whole-range costs, candidate k at disparity k, weighted per
/// pixel where `weights` are given.
pub(super) fn disparity_prior(c: &RefTensor, disp: &RefTensor, weights: Option<&RefTensor>, a: &Attrs) -> Result<RefTensor> {
    let [b, k, h, w] = d4(c);
    let (weight, trunc) = (a.f("weight")? as f64, a.f("truncation")? as f64);
    let mut out = c.data.clone();
    for (i, v) in out.iter_mut().enumerate() {
        let (q, kk, bb) = (i % (h * w), i / (h * w) % k, i / (h * w * k));
        let p = bb * h * w + q;
        *v += weight * weights.map_or(1.0, |wt| wt.data[p]) * ((kk as f64 - disp.data[p]).abs() / trunc).min(1.0);
    }
    Ok(RefTensor::new(vec![b, k, h, w], out))
}

/// SGM's path costs from the recurrence, one line at a time in the path's order: the previous
/// pixel's costs looked up by whole disparity (absent outside its band).
pub(super) fn sgm_path(c: &RefTensor, disp: &RefTensor, a: &Attrs) -> Result<RefTensor> {
    let [b, k, h, w] = d4(c);
    let dir = a.i("direction")?;
    let (p1, p2) = (a.f("p1")? as f64, a.f("p2")? as f64);
    let (lines, len) = if dir >= 2 { (w, h) } else { (h, w) };
    let pixel = |line: usize, t: usize| -> (usize, usize) {
        let t = if dir == 1 || dir == 3 { len - 1 - t } else { t };
        if dir >= 2 {
            (t, line)
        } else {
            (line, t)
        }
    };
    let mut out = vec![0.0; c.data.len()];
    for bb in 0..b {
        let idx = |i: usize, (y, x): (usize, usize)| ((bb * k + i) * h + y) * w + x;
        for line in 0..lines {
            let mut prev: Option<(Vec<f64>, i64)> = None;
            for t in 0..len {
                let yx = pixel(line, t);
                let base = band_base(disp.data[(bb * h + yx.0) * w + yx.1]);
                let cur: Vec<f64> = (0..k)
                    .map(|i| {
                        let cost = c.data[idx(i, yx)];
                        let Some((lp, pb)) = &prev else { return cost };
                        let m = lp.iter().cloned().fold(f64::INFINITY, f64::min);
                        let at = |d: i64| -> f64 {
                            let j = d - (pb - (k as i64 - 1) / 2);
                            if (0..k as i64).contains(&j) {
                                lp[j as usize]
                            } else {
                                f64::INFINITY
                            }
                        };
                        let d = base + i as i64 - (k as i64 - 1) / 2;
                        cost + at(d).min(at(d - 1) + p1).min(at(d + 1) + p1).min(m + p2) - m
                    })
                    .collect();
                for (i, v) in cur.iter().enumerate() {
                    out[idx(i, yx)] = *v;
                }
                prev = Some((cur, base));
            }
        }
    }
    Ok(RefTensor::new(vec![b, k, h, w], out))
}

/// The fusion of normals with plane fits from its formula: w = exp((n . p - 1) / scale), the
/// mix n + w (p - n) divided by max(|mix|, eps).
pub(super) fn fuse_plane_fits(n: &RefTensor, pl: &RefTensor, a: &Attrs) -> Result<RefTensor> {
    let [b, _, h, w] = d4(n);
    let (scale, eps) = (a.f("scale")? as f64, a.f("eps")? as f64);
    let hw = h * w;
    let mut out = vec![0.0; n.data.len()];
    for bb in 0..b {
        for q in 0..hw {
            let at = |c: usize| bb * 3 * hw + c * hw + q;
            let dot: f64 = (0..3).map(|c| n.data[at(c)] * pl.data[at(c)]).sum();
            let wt = ((dot - 1.0) / scale).exp();
            let m: Vec<f64> = (0..3).map(|c| n.data[at(c)] + wt * (pl.data[at(c)] - n.data[at(c)])).collect();
            let len = m.iter().map(|v| v * v).sum::<f64>().sqrt().max(eps);
            for c in 0..3 {
                out[at(c)] = m[c] / len;
            }
        }
    }
    Ok(RefTensor::new(n.shape.clone(), out))
}
