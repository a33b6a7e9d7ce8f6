//! Batched matmul with broadcasting (torch.matmul for operands of rank >= 2) and linear
//! (shaders/matmul.wgsl). Backward: dA = dC @ B^T and dB = A^T @ dC through the same forward kernel
//! on materialized transposes, summed over broadcast batch dims; a small broadcast A's gradient
//! over a long N has its own kernel (`GradA`).
use super::binary::{aligned_shape, broadcast_shape, broadcast_strides};
use super::{check_rank, pack8};
use crate::error::{shape_err, Result};
use crate::gpu::entries;
use crate::graph::{BufView, EncodeCtx, Kernel};
use crate::tensor::{numel, DType, Tensor};
use std::rc::Rc;

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct Params {
    m: u32,
    n: u32,
    k: u32,
    rank_b: u32,
    bshape: [u32; 8],
    sa: [u32; 8],
    sb: [u32; 8],
}

struct Matmul {
    a: Vec<usize>,
    b: Vec<usize>,
    batch: Vec<usize>,
    bias: bool,
    /// Both operands in f16 storage (only with the subgroup kernel; see `matmul_bias`).
    f16: bool,
}

impl Matmul {
    fn mnk(&self) -> (usize, usize, usize) {
        let r = self.a.len();
        (self.a[r - 2], self.b[self.b.len() - 1], self.a[r - 1])
    }
}

impl Kernel for Matmul {
    fn name(&self) -> &'static str {
        if self.bias {
            "linear"
        } else {
            "matmul"
        }
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let (m, n, k) = self.mnk();
        let nb = numel(&self.batch);
        let mat = |s: &[usize]| s[..s.len() - 2].to_vec();
        let sa: Vec<usize> = broadcast_strides(&mat(&self.a), &self.batch).iter().map(|s| s * m * k).collect();
        let sb: Vec<usize> = broadcast_strides(&mat(&self.b), &self.batch).iter().map(|s| s * k * n).collect();
        let p = Params {
            m: m as u32,
            n: n as u32,
            k: k as u32,
            rank_b: self.batch.len() as u32,
            bshape: pack8(&self.batch),
            sa: pack8(&sa),
            sb: pack8(&sb),
        };
        let dummy;
        let bias = if self.bias {
            ins[2].padded16()
        } else {
            dummy = ctx.temp(16);
            dummy
        };
        let c = [("HAS_BIAS", if self.bias { 1.0 } else { 0.0 })];
        let bufs = [&ins[0].padded16(), &ins[1].padded16(), &out.padded16(), &bias];
        if self.f16 {
            let bufs = [&ins[0].padded16(), &ins[1].padded16(), &out.padded16(), &bias, &ins[0].padded16(), &ins[1].padded16()];
            let groups = [m.div_ceil(32) as u32, n.div_ceil(64) as u32, nb as u32];
            return ctx.dispatch(self.name(), entries::matmul::FORWARD_SG_F16, &c, &bufs, &p, groups);
        }
        if k % 4 == 0 && n % 4 == 0 && ctx.simd_subgroups() {
            // The tile of forward_sg (shaders/gen/matmul_sg.py): 32 rows x 64 columns; rows vary fastest.
            let groups = [m.div_ceil(32) as u32, n.div_ceil(64) as u32, nb as u32];
            ctx.dispatch(self.name(), entries::matmul::FORWARD_SG, &c, &bufs, &p, groups)
        } else if ctx.tiled_kernels() {
            let groups = [n.div_ceil(64) as u32, m.div_ceil(64) as u32, nb as u32];
            ctx.dispatch(self.name(), entries::matmul::FORWARD_TILED, &c, &bufs, &p, groups)
        } else if k % 4 == 0 && n % 4 == 0 {
            let groups = [(n.div_ceil(8) as u32).div_ceil(8), (m.div_ceil(8) as u32).div_ceil(8), nb as u32];
            ctx.dispatch(self.name(), entries::matmul::FORWARD_VEC4, &c, &bufs, &p, groups)
        } else {
            let groups = [(n.div_ceil(4) as u32).div_ceil(8), (m.div_ceil(4) as u32).div_ceil(8), nb as u32];
            ctx.dispatch(self.name(), entries::matmul::FORWARD, &c, &bufs, &p, groups)
        }
    }
    fn accepts_f16(&self) -> bool {
        self.f16
    }
    fn backward(&self, inputs: &[Tensor], _: &Tensor, grad: &Tensor) -> Result<Vec<Option<Tensor>>> {
        // Gradients are f32; f16 operands are widened for the transposes.
        let (a, b) = (&inputs[0].to_dtype(DType::F32)?, &inputs[1].to_dtype(DType::F32)?);
        let ga = if !inputs[0].requires_grad() {
            None
        } else if let Some(k) = GradA::applies(self) {
            Some(k.record(grad, b)?.reshape(a.shape())?)
        } else {
            Some(grad.matmul(&b.transpose(-1, -2)?)?.sum_to_shape(a.shape())?)
        };
        let gb = if inputs[1].requires_grad() { Some(a.transpose(-1, -2)?.matmul(grad)?.sum_to_shape(b.shape())?) } else { None };
        let mut out = vec![ga, gb];
        if self.bias {
            let g = &inputs[2];
            out.push(if g.requires_grad() { Some(grad.sum_to_shape(g.shape())?) } else { None });
        }
        Ok(out)
    }
}

/// dA of an A broadcast over the batch when M x K is small and N long (a pointwise conv's weight
/// gradient): `backward_a` (shaders/gen/matmul_backward_a.py: 8 x 8 blocks) reads dC and B along
/// N, so neither is transposed, in chunks of N that fill the device; the chunks' partials are
/// summed in order.
struct GradA {
    m: usize,
    n: usize,
    k: usize,
    nb: usize,
    chunk4: usize,
    nchunks: usize,
}

impl GradA {
    fn applies(mm: &Matmul) -> Option<GradA> {
        let (m, n, k) = mm.mnk();
        let nb = numel(&mm.batch);
        let a_batch = numel(&mm.a[..mm.a.len() - 2]);
        let b_batch = numel(&mm.b[..mm.b.len() - 2]);
        let fits = m * k <= 64 * 64 && nb * n >= 1024 && k % 4 == 0 && n % 4 == 0;
        if !(fits && a_batch == 1 && b_batch == nb) {
            return None;
        }
        // Enough invocations for every core (>= 512), chunks of at least 16 vec4s.
        let (tiles, n4) = (m.div_ceil(8) * k.div_ceil(8) * nb, n / 4);
        let want = 512usize.div_ceil(tiles).clamp(1, n4.div_ceil(16).max(1));
        let chunk4 = n4.div_ceil(want);
        Some(GradA { m, n, k, nb, chunk4, nchunks: n4.div_ceil(chunk4) })
    }
    fn record(self, grad: &Tensor, b: &Tensor) -> Result<Tensor> {
        let shape = vec![self.nb * self.nchunks, self.m, self.k];
        Tensor::record(Rc::new(self), vec![grad.clone(), b.clone()], shape)?.sum_dims(&[0], false)
    }
}

impl Kernel for GradA {
    fn name(&self) -> &'static str {
        "matmul_backward_a"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let mut bshape = [0u32; 8];
        bshape[..3].copy_from_slice(&[self.nb as u32, self.chunk4 as u32, self.nchunks as u32]);
        let p = Params { m: self.m as u32, n: self.n as u32, k: self.k as u32, rank_b: 0, bshape, sa: [0; 8], sb: [0; 8] };
        let dummy = ctx.temp(16);
        let n = (self.m.div_ceil(8) * self.k.div_ceil(8) * self.nb * self.nchunks) as u64;
        let bufs = [&ins[0].padded16(), &ins[1].padded16(), &out.padded16(), &dummy];
        ctx.dispatch(self.name(), entries::matmul::BACKWARD_A, &[], &bufs, &p, crate::graph::grid(n, 64))
    }
}

impl Tensor {
    /// torch.matmul for operands of rank >= 2 (1-D operands are promoted as in PyTorch).
    pub fn matmul(&self, other: &Tensor) -> Result<Tensor> {
        if self.rank() == 0 || other.rank() == 0 {
            return shape_err("matmul", "both arguments need at least one dim");
        }
        // Two vectors: their dot product, a 0-d tensor (torch.dot).
        if self.rank() == 1 && other.rank() == 1 {
            let (n, m) = (self.numel(), other.numel());
            if n != m {
                return shape_err("matmul", format!("inconsistent tensor size: vectors of {n} and {m} elements"));
            }
            return self.reshape(&[1, n])?.matmul(&other.reshape(&[n, 1])?)?.reshape(&[]);
        }
        // 1-D promotion, as torch.matmul does, then squeeze the added dim.
        if self.rank() == 1 {
            let r = self.reshape(&[1, self.numel()])?.matmul(other)?;
            let mut s = r.shape().to_vec();
            s.remove(s.len() - 2);
            return r.reshape(&s);
        }
        if other.rank() == 1 {
            let r = self.matmul(&other.reshape(&[other.numel(), 1])?)?;
            let mut s = r.shape().to_vec();
            s.pop();
            return r.reshape(&s);
        }
        self.matmul_bias(other, None, "matmul")
    }

    fn matmul_bias(&self, other: &Tensor, bias: Option<&Tensor>, op: &str) -> Result<Tensor> {
        check_rank(op, self.shape())?;
        check_rank(op, other.shape())?;
        let (a, b) = (self.shape(), other.shape());
        // f16 storage runs on its own kernel when both operands are f16 and the subgroup tile
        // applies; otherwise f16 operands are widened to f32 first.
        let (k0, n0) = (a[a.len() - 1], b[b.len() - 1]);
        let f16 = self.dtype() == DType::F16 && other.dtype() == DType::F16 && self.device().simd_subgroups() && k0 % 4 == 0 && n0 % 4 == 0;
        if !f16 && (self.dtype() != DType::F32 || other.dtype() != DType::F32) {
            return self.to_dtype(DType::F32)?.matmul_bias(&other.to_dtype(DType::F32)?, bias, op);
        }
        let (m, k) = (a[a.len() - 2], a[a.len() - 1]);
        let (k2, n) = (b[b.len() - 2], b[b.len() - 1]);
        if k != k2 {
            return shape_err(op, format!("mat1 and mat2 shapes cannot be multiplied ({m}x{k} and {k2}x{n}); shapes {a:?} and {b:?}"));
        }
        let batch = broadcast_shape(op, &a[..a.len() - 2], &b[..b.len() - 2])?;
        let rank = batch.len();
        let a_full = [aligned_shape(&a[..a.len() - 2], rank), vec![m, k]].concat();
        let b_full = [aligned_shape(&b[..b.len() - 2], rank), vec![k, n]].concat();
        let mut out = batch.clone();
        out.extend([m, n]);
        let mut inputs = vec![self.reshape(&a_full)?, other.reshape(&b_full)?];
        if let Some(bias) = bias {
            if bias.shape() != [n] {
                return shape_err(op, format!("bias of shape {:?} for {n} output features", bias.shape()));
            }
            inputs.push(bias.clone());
        }
        self.device().count_flops(2.0 * (numel(&batch) * m * n * k) as f64);
        let kern = Matmul { a: a_full, b: b_full, batch, bias: bias.is_some(), f16 };
        Tensor::record(Rc::new(kern), inputs, out)
    }

    /// torch.nn.functional.linear(input, weight, bias): input (..., in), weight (out, in), bias (out).
    pub fn linear(&self, weight: &Tensor, bias: Option<&Tensor>) -> Result<Tensor> {
        if weight.rank() != 2 {
            return shape_err("linear", format!("weight must be 2-D (out_features, in_features), got {:?}", weight.shape()));
        }
        if self.rank() == 0 || self.shape()[self.rank() - 1] != weight.shape()[1] {
            return shape_err("linear", format!("input {:?} does not end in in_features = {}", self.shape(), weight.shape()[1]));
        }
        // Transposes move 32-bit elements: an f16 weight is widened first.
        let weight = &weight.to_dtype(DType::F32)?;
        let lead = &self.shape()[..self.rank() - 1];
        let x2 = self.reshape(&[numel(lead), weight.shape()[1]])?;
        let y = x2.matmul_bias(&weight.transpose(0, 1)?, bias, "linear")?;
        let mut s = lead.to_vec();
        s.push(weight.shape()[0]);
        y.reshape(&s)
    }
}
