//! Reductions over chosen dims (shaders/reduce.wgsl): sum, mean, max (torch.amax semantics: the
//! gradient is split evenly among tied maxima). Deterministic: each output is summed in a fixed
//! order by one invocation; long reductions with few outputs go through a chunked second pass.
use super::{check_rank, pack8};
use crate::error::{arg_err, Result};
use crate::gpu::entries;
use crate::graph::{grid, BufView, EncodeCtx, Kernel};
use crate::tensor::{norm_dim, strides, Tensor};
use std::rc::Rc;

#[derive(Debug, Clone, Copy, PartialEq)]
enum RedOp {
    Sum,
    Max,
}

#[repr(C)]
#[derive(Clone, Copy, Default, bytemuck::Pod, bytemuck::Zeroable)]
struct Params {
    n: u32,
    rank_k: u32,
    rank_r: u32,
    count: u32,
    chunk: u32,
    nchunks: u32,
    scale: f32,
    pad: u32,
    kshape: [u32; 8],
    kstride: [u32; 8],
    rshape: [u32; 8],
    rstride: [u32; 8],
}

/// Merges neighbouring dims that are contiguous in memory: (shape, stride) lists, outer first.
fn coalesce(dims: &[(usize, usize)]) -> Vec<(usize, usize)> {
    let mut out: Vec<(usize, usize)> = Vec::new();
    for &(d, s) in dims.iter().filter(|(d, _)| *d != 1) {
        if let Some(last) = out.last_mut() {
            if last.1 == s * d {
                *last = (last.0 * d, s);
                continue;
            }
        }
        out.push((d, s));
    }
    out
}

struct Reduce {
    op: RedOp,
    in_shape: Vec<usize>,
    /// Sorted, unique reduced dims.
    dims: Vec<usize>,
    scale: f32,
}

impl Reduce {
    fn keep_shape(&self) -> Vec<usize> {
        self.in_shape.iter().enumerate().map(|(i, &d)| if self.dims.contains(&i) { 1 } else { d }).collect()
    }
}

fn split(v: &[(usize, usize)]) -> ([u32; 8], [u32; 8]) {
    let s: Vec<usize> = v.iter().map(|x| x.0).collect();
    let t: Vec<usize> = v.iter().map(|x| x.1).collect();
    (pack8(&s), pack8(&t))
}

impl Kernel for Reduce {
    fn name(&self) -> &'static str {
        match self.op {
            RedOp::Sum => "sum",
            RedOp::Max => "amax",
        }
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let st = strides(&self.in_shape);
        let kept: Vec<(usize, usize)> =
            (0..self.in_shape.len()).filter(|i| !self.dims.contains(i)).map(|i| (self.in_shape[i], st[i])).collect();
        let red: Vec<(usize, usize)> = self.dims.iter().map(|&i| (self.in_shape[i], st[i])).collect();
        let (kept, red) = (coalesce(&kept), coalesce(&red));
        let n_out: usize = kept.iter().map(|x| x.0).product();
        let count: usize = red.iter().map(|x| x.0).product();
        let opc = [("OP", if self.op == RedOp::Max { 1.0 } else { 0.0 })];
        let (ks, kt) = split(&kept);
        let (rs, rt) = split(&red);
        // Few outputs and a long reduction: split each output's range into chunks first.
        let chunk = if n_out < 1024 && count > 4096 { 1024 } else { count.max(1) };
        let nchunks = count.div_ceil(chunk).max(1);
        let base = Params {
            rank_k: kept.len() as u32,
            rank_r: red.len() as u32,
            count: count as u32,
            kshape: ks,
            kstride: kt,
            rshape: rs,
            rstride: rt,
            ..Default::default()
        };
        // One contiguous run per output, in whole vec4s: forward_vec4 reads the input's vec4 view.
        let vec4 = red.len() == 1
            && red[0].1 == 1
            && count.is_multiple_of(4)
            && kept.iter().all(|k| k.1.is_multiple_of(4))
            && ins[0].offset.is_multiple_of(16);
        let first = |ctx: &mut EncodeCtx, p: &Params, dst: &BufView| {
            let g = grid(p.n as u64, 64);
            if vec4 {
                let v = ins[0].padded16();
                ctx.dispatch(self.name(), entries::reduce::FORWARD_VEC4, &opc, &[&ins[0], dst, &v], p, g)
            } else {
                ctx.dispatch(self.name(), entries::reduce::FORWARD, &opc, &[&ins[0], dst], p, g)
            }
        };
        if nchunks == 1 {
            let p = Params { n: n_out as u32, chunk: chunk as u32, nchunks: 1, scale: self.scale, ..base };
            return first(ctx, &p, out);
        }
        let partial = ctx.temp((n_out * nchunks * 4) as u64);
        let p1 = Params { n: (n_out * nchunks) as u32, chunk: chunk as u32, nchunks: nchunks as u32, scale: 1.0, ..base };
        first(ctx, &p1, &partial)?;
        let (ks2, kt2) = split(&[(n_out, nchunks)]);
        let (rs2, rt2) = split(&[(nchunks, 1)]);
        let p2 = Params {
            n: n_out as u32,
            rank_k: 1,
            rank_r: 1,
            count: nchunks as u32,
            chunk: nchunks as u32,
            nchunks: 1,
            scale: self.scale,
            pad: 0,
            kshape: ks2,
            kstride: kt2,
            rshape: rs2,
            rstride: rt2,
        };
        ctx.dispatch(self.name(), entries::reduce::FORWARD, &opc, &[&partial, out], &p2, grid(n_out as u64, 64))
    }
    fn backward(&self, inputs: &[Tensor], output: &Tensor, grad: &Tensor) -> Result<Vec<Option<Tensor>>> {
        let x = &inputs[0];
        let g = grad.expand(&self.in_shape)?;
        Ok(vec![Some(match self.op {
            RedOp::Sum => {
                if self.scale == 1.0 {
                    g
                } else {
                    g.mul_scalar(self.scale)?
                }
            }
            RedOp::Max => {
                let mask = x.eq_mask(&output.expand(&self.in_shape)?)?;
                let count = mask.sum_dims(&self.dims.iter().map(|&d| d as i64).collect::<Vec<_>>(), true)?;
                g.mul(&mask)?.div(&count)?
            }
        })])
    }
}

fn norm_dims(op: &str, dims: &[i64], rank: usize) -> Result<Vec<usize>> {
    if dims.is_empty() {
        return Ok((0..rank).collect());
    }
    let mut d: Vec<usize> = dims.iter().map(|&x| norm_dim(op, x, rank)).collect::<Result<_>>()?;
    d.sort();
    let before = d.len();
    d.dedup();
    if d.len() != before {
        return arg_err(op, format!("dim {dims:?} repeats a dim"));
    }
    Ok(d)
}

impl Tensor {
    fn reduce(&self, op: RedOp, dims: &[i64], keepdim: bool, mean: bool) -> Result<Tensor> {
        let name = match (op, mean) {
            (RedOp::Max, _) => "amax",
            (_, true) => "mean",
            _ => "sum",
        };
        check_rank(name, self.shape())?;
        if self.rank() == 0 {
            return self.reshape(&[]);
        }
        let d = norm_dims(name, dims, self.rank())?;
        let count: usize = d.iter().map(|&i| self.shape()[i]).product();
        if op == RedOp::Max && count == 0 {
            return arg_err("amax", "cannot take the max over an empty dim");
        }
        let scale = if mean { 1.0 / count as f32 } else { 1.0 };
        let k = Reduce { op, in_shape: self.shape().to_vec(), dims: d.clone(), scale };
        let keep = k.keep_shape();
        let t = Tensor::record(Rc::new(k), vec![self.clone()], keep.clone())?;
        if keepdim {
            return Ok(t);
        }
        let squeezed: Vec<usize> = keep.iter().enumerate().filter(|(i, _)| !d.contains(i)).map(|(_, &x)| x).collect();
        t.reshape(&squeezed)
    }

    /// torch.sum(input, dim, keepdim); an empty `dim` reduces everything.
    pub fn sum_dims(&self, dim: &[i64], keepdim: bool) -> Result<Tensor> {
        self.reduce(RedOp::Sum, dim, keepdim, false)
    }
    pub fn mean_dims(&self, dim: &[i64], keepdim: bool) -> Result<Tensor> {
        self.reduce(RedOp::Sum, dim, keepdim, true)
    }
    /// torch.amax(input, dim, keepdim)
    pub fn max_dims(&self, dim: &[i64], keepdim: bool) -> Result<Tensor> {
        self.reduce(RedOp::Max, dim, keepdim, false)
    }
    pub fn sum(&self) -> Result<Tensor> {
        self.sum_dims(&[], false)
    }
    pub fn mean(&self) -> Result<Tensor> {
        self.mean_dims(&[], false)
    }

    /// Sums a broadcast result back to `shape` (the backward of broadcasting).
    pub fn sum_to_shape(&self, shape: &[usize]) -> Result<Tensor> {
        if self.shape() == shape {
            return Ok(self.clone());
        }
        if shape.len() > self.rank() {
            return crate::error::shape_err("sum_to_shape", format!("{:?} cannot sum to {shape:?}", self.shape()));
        }
        let aligned = super::binary::aligned_shape(shape, self.rank());
        let dims: Vec<i64> = (0..self.rank()).filter(|&i| aligned[i] == 1 && self.shape()[i] != 1).map(|i| i as i64).collect();
        let s = if dims.is_empty() { self.clone() } else { self.sum_dims(&dims, true)? };
        s.reshape(shape)
    }
}

#[cfg(test)]
mod tests {
    use super::coalesce;
    #[test]
    fn coalesce_merges_contiguous_dims() {
        assert_eq!(coalesce(&[(2, 12), (3, 4), (4, 1)]), vec![(24, 1)]);
        assert_eq!(coalesce(&[(2, 12), (4, 1)]), vec![(2, 12), (4, 1)]);
        assert_eq!(coalesce(&[(1, 5), (3, 1)]), vec![(3, 1)]);
    }
}
