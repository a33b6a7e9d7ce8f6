//! Data movement (shaders/layout.wgsl): reshape (no copy), permute/transpose, expand, slice,
//! concat, pad. All but reshape materialize a contiguous result with the strided `gather` kernel
//! or a region copy; each backward is the matching inverse movement.
use super::{check_rank, pack8};
use crate::error::{arg_err, shape_err, Result};
use crate::gpu::{entries, Entry};
use crate::graph::{grid, Alias, BufView, EncodeCtx, Kernel};
use crate::tensor::{norm_dim, numel, strides, Tensor};
use std::rc::Rc;

#[repr(C)]
#[derive(Clone, Copy, Default, bytemuck::Pod, bytemuck::Zeroable)]
struct Params {
    n: u32,
    rank: u32,
    base: u32,
    mode: u32,
    s0: [u32; 8],
    s1: [u32; 8],
    s2: [u32; 8],
    s3: [u32; 8],
    outer: u32,
    len_in: u32,
    len_out: u32,
    inner: u32,
    offset: i32,
    pad_lo: i32,
    pad_hi: i32,
    value: f32,
}

/// Drops size-1 dims and merges neighbours that are contiguous in the source too, so that a
/// permute or slice becomes at most a few (size, stride) pairs.
pub(crate) fn coalesce_strided(shape: &[usize], strides: &[usize]) -> (Vec<usize>, Vec<usize>) {
    let (mut s, mut t): (Vec<usize>, Vec<usize>) = (Vec::new(), Vec::new());
    for (&d, &st) in shape.iter().zip(strides) {
        if d == 1 {
            continue;
        }
        if let (Some(ls), Some(lt)) = (s.last_mut(), t.last_mut()) {
            if *lt == st * d {
                *ls *= d;
                *lt = st;
                continue;
            }
        }
        s.push(d);
        t.push(st);
    }
    (s, t)
}

/// Dispatch of an (outer, len, inner) kernel: a 3-D grid when it fits, else a folded 1-D one.
fn dispatch_oli(ctx: &mut EncodeCtx, label: &'static str, entry: Entry, p: &Params, len: u32, bufs: &[&BufView]) -> Result<()> {
    let (outer, inner) = (p.outer, p.inner);
    if inner == 1 && len <= 65535 * 64 {
        let yz = grid(outer as u64, 1);
        return ctx.dispatch(label, entry, &[("GRID3", 2.0)], bufs, p, [len.div_ceil(64), yz[0], yz[1]]);
    }
    if (16..=65535 * 64).contains(&inner) && len <= 65535 && outer <= 65535 {
        ctx.dispatch(label, entry, &[("GRID3", 1.0)], bufs, p, [inner.div_ceil(64), len, outer])
    } else {
        ctx.dispatch(label, entry, &[("GRID3", 0.0)], bufs, p, grid(p.n as u64, 64))
    }
}

/// Whether the 3-D grid kernels (gather_t or gather3) take shape `s` with source strides `t`.
fn grid3_fits(s: &[usize], t: &[usize]) -> bool {
    s[0] <= 65535 && ((t[1] == 1 && t[2] > 1 && s[1] <= 65535 * 256 && s[2] <= 65535 * 4) || (s[1] <= 65535 && s[2] <= 65535 * 64))
}

/// A gather over exactly 3 dims (s0 outermost) on the grid kernels; `grid3_fits` must hold.
/// The output is written from element `out_off` on.
#[allow(clippy::too_many_arguments)]
fn encode_gather3(
    ctx: &mut EncodeCtx,
    label: &'static str,
    s: &[usize],
    t: &[usize],
    base: usize,
    out_off: usize,
    src: &BufView,
    dst: &BufView,
) -> Result<()> {
    let p =
        Params { n: numel(s) as u32, rank: 3, base: base as u32, s0: pack8(s), s1: pack8(t), offset: out_off as i32, ..Default::default() };
    if t[1] == 1 && t[2] > 1 && s[1] <= 65535 * 256 && s[2] <= 65535 * 4 {
        let groups = [(s[1] as u32).div_ceil(256), (s[2] as u32).div_ceil(4), s[0] as u32];
        // Whole 4 x 4 blocks of vec4s: the wide entry.
        let fours = (s[0] == 1 || t[0].is_multiple_of(4)) && [s[1], s[2], t[2], base, out_off].iter().all(|v| v.is_multiple_of(4));
        if fours && src.offset.is_multiple_of(16) && dst.offset.is_multiple_of(16) {
            let (vs, vd) = (src.padded16(), dst.padded16());
            return ctx.dispatch(label, entries::layout::GATHER_T4, &[], &[&vs, &vd], &p, groups);
        }
        return ctx.dispatch(label, entries::layout::GATHER_T, &[], &[src, dst], &p, groups);
    }
    let groups = [(s[2] as u32).div_ceil(64), s[1] as u32, s[0] as u32];
    ctx.dispatch(label, entries::layout::GATHER3, &[], &[src, dst], &p, groups)
}

/// out[i] = in[base + sum_k coord_k(i) * istrides[k]] over `out_shape`.
fn encode_gather(
    ctx: &mut EncodeCtx,
    label: &'static str,
    out_shape: &[usize],
    istrides: &[usize],
    base: usize,
    src: &BufView,
    dst: &BufView,
) -> Result<()> {
    let n = numel(out_shape);
    let (mut s, mut t) = coalesce_strided(out_shape, istrides);
    // A run too long for one grid dim (a contiguous copy, say) is split in two by a divisor, so
    // that it still gets the 3-D kernels: the folded 1-D one pays a division per dim per element.
    if s.len() < 3 && s.last().is_some_and(|&l| l > 65535 * 64) {
        let (l, st) = (s.pop().unwrap_or(1), t.pop().unwrap_or(1));
        match (l.div_ceil(65535 * 64)..=65535).find(|r| l % r == 0) {
            Some(r) => {
                s.extend([r, l / r]);
                t.extend([st * (l / r), st]);
            }
            None => {
                s.push(l);
                t.push(st);
            }
        }
    }
    while s.len() < 3 {
        s.insert(0, 1);
        t.insert(0, 0);
    }
    // More than 3 dims: one 3-D grid dispatch per index of the leading dims (a few, typically),
    // each from its own base offset, rather than the per-element division of the folded kernel.
    let r = s.len();
    let lead: usize = s[..r - 3].iter().product();
    if lead <= 64 && n <= i32::MAX as usize && grid3_fits(&s[r - 3..], &t[r - 3..]) {
        let (inner_n, lead_shape) = (numel(&s[r - 3..]), &s[..r - 3]);
        for i in 0..lead {
            let mut rem = i;
            let mut off = base;
            for k in (0..r - 3).rev() {
                off += (rem % lead_shape[k]) * t[k];
                rem /= lead_shape[k];
            }
            encode_gather3(ctx, label, &s[r - 3..], &t[r - 3..], off, i * inner_n, src, dst)?;
        }
        return Ok(());
    }
    let p = Params { n: n as u32, rank: s.len() as u32, base: base as u32, s0: pack8(&s), s1: pack8(&t), ..Default::default() };
    // Many leading indices: the n-D grid kernel (the last two dims folded into x when the innermost
    // is too short to fill a workgroup).
    let fold = s[r - 1] < 32;
    let (x, y) = if fold { (s[r - 1] * s[r - 2], s[r - 3]) } else { (s[r - 1], s[r - 2]) };
    let z: usize = s[..r - 2 - fold as usize].iter().product();
    if r <= 8 && x <= 65535 * 64 && y <= 65535 && z <= 65535 && n <= u32::MAX as usize {
        let groups = [(x as u32).div_ceil(64), y as u32, z as u32];
        return ctx.dispatch(
            label,
            entries::layout::GATHER_ND,
            &[("FOLD", fold as u32 as f64), ("RANK", r as f64)],
            &[src, dst],
            &p,
            groups,
        );
    }
    ctx.dispatch(label, entries::layout::GATHER, &[("RANK", r as f64)], &[src, dst], &p, grid(n as u64, 256))
}

// ---------------------------------------------------------------- permute

struct Permute {
    dims: Vec<usize>,
    in_shape: Vec<usize>,
}

impl Kernel for Permute {
    fn name(&self) -> &'static str {
        "permute"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let s = strides(&self.in_shape);
        let out_shape: Vec<usize> = self.dims.iter().map(|&d| self.in_shape[d]).collect();
        let ist: Vec<usize> = self.dims.iter().map(|&d| s[d]).collect();
        encode_gather(ctx, "permute", &out_shape, &ist, 0, &ins[0], out)
    }
    fn backward(&self, _: &[Tensor], _: &Tensor, grad: &Tensor) -> Result<Vec<Option<Tensor>>> {
        let mut inv = vec![0i64; self.dims.len()];
        for (i, &d) in self.dims.iter().enumerate() {
            inv[d] = i as i64;
        }
        Ok(vec![Some(grad.permute(&inv)?)])
    }
}

// ---------------------------------------------------------------- flip

struct Flip {
    dims: Vec<usize>,
    in_shape: Vec<usize>,
}

impl Kernel for Flip {
    fn name(&self) -> &'static str {
        "flip"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        // Negative strides in wrapping u32 arithmetic: base points at the last element of each
        // flipped dim, and the sum wraps back into range.
        let s = strides(&self.in_shape);
        let mut base = 0i64;
        let ist: Vec<usize> = (0..s.len())
            .map(|k| {
                if self.dims.contains(&k) {
                    base += ((self.in_shape[k] as i64) - 1) * s[k] as i64;
                    (-(s[k] as i64)) as u32 as usize
                } else {
                    s[k]
                }
            })
            .collect();
        let n = numel(&self.in_shape);
        let p = Params {
            n: n as u32,
            rank: s.len() as u32,
            base: base as u32,
            s0: pack8(&self.in_shape),
            s1: pack8(&ist),
            ..Default::default()
        };
        ctx.dispatch("flip", entries::layout::GATHER, &[("RANK", s.len() as f64)], &[&ins[0], out], &p, grid(n as u64, 256))
    }
    fn backward(&self, _: &[Tensor], _: &Tensor, grad: &Tensor) -> Result<Vec<Option<Tensor>>> {
        Ok(vec![Some(grad.flip(&self.dims.iter().map(|&d| d as i64).collect::<Vec<_>>())?)])
    }
}

// ---------------------------------------------------------------- expand

struct Expand {
    in_shape: Vec<usize>,
    out_shape: Vec<usize>,
}

impl Kernel for Expand {
    fn name(&self) -> &'static str {
        "expand"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let ist = super::binary::broadcast_strides(&self.in_shape, &self.out_shape);
        encode_gather(ctx, "expand", &self.out_shape, &ist, 0, &ins[0], out)
    }
    fn backward(&self, _: &[Tensor], _: &Tensor, grad: &Tensor) -> Result<Vec<Option<Tensor>>> {
        Ok(vec![Some(grad.sum_to_shape(&self.in_shape)?)])
    }
}

// ---------------------------------------------------------------- slice

struct Slice {
    in_shape: Vec<usize>,
    dim: usize,
    start: usize,
    step: usize,
    len: usize,
}

impl Slice {
    fn out_shape(&self) -> Vec<usize> {
        let mut s = self.in_shape.clone();
        s[self.dim] = self.len;
        s
    }
}

impl Kernel for Slice {
    fn name(&self) -> &'static str {
        "slice"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let mut ist = strides(&self.in_shape);
        let base = self.start * ist[self.dim];
        ist[self.dim] *= self.step;
        encode_gather(ctx, "slice", &self.out_shape(), &ist, base, &ins[0], out)
    }
    fn backward(&self, _: &[Tensor], _: &Tensor, grad: &Tensor) -> Result<Vec<Option<Tensor>>> {
        let k = Rc::new(SliceBackward { fwd: Slice { in_shape: self.in_shape.clone(), ..*self } });
        Ok(vec![Some(Tensor::record(k, vec![grad.clone()], self.in_shape.clone())?)])
    }
}

/// A slice that is a contiguous block of its input: an alias at a byte offset.
struct SliceView {
    slice: Slice,
    offset: u64,
}

impl Kernel for SliceView {
    fn name(&self) -> &'static str {
        "slice"
    }
    fn encode(&self, _: &mut EncodeCtx, _: &[BufView], _: &BufView) -> Result<()> {
        Ok(())
    }
    fn backward(&self, inputs: &[Tensor], output: &Tensor, grad: &Tensor) -> Result<Vec<Option<Tensor>>> {
        self.slice.backward(inputs, output, grad)
    }
    fn is_alias(&self) -> bool {
        true
    }
    fn alias_offset(&self) -> u64 {
        self.offset
    }
}

struct SliceBackward {
    fwd: Slice,
}

impl Kernel for SliceBackward {
    fn name(&self) -> &'static str {
        "slice_backward"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let f = &self.fwd;
        let r = f.in_shape.len();
        let (mut start, mut step) = (vec![0; r], vec![1; r]);
        start[f.dim] = f.start;
        step[f.dim] = f.step;
        let n = numel(&f.in_shape);
        let p = Params {
            n: n as u32,
            rank: r as u32,
            s0: pack8(&f.in_shape),
            s1: pack8(&start),
            s2: pack8(&step),
            s3: pack8(&f.out_shape()),
            ..Default::default()
        };
        ctx.dispatch("slice_backward", entries::layout::SLICE_BACKWARD, &[("RANK", r as f64)], &[&ins[0], out], &p, grid(n as u64, 256))
    }
    fn backward(&self, _: &[Tensor], _: &Tensor, grad: &Tensor) -> Result<Vec<Option<Tensor>>> {
        let f = &self.fwd;
        let end = f.start + f.len * f.step;
        Ok(vec![Some(grad.slice(f.dim as i64, f.start as i64, end as i64, f.step)?)])
    }
}

// ---------------------------------------------------------------- concat

/// (outer, len, inner) of a tensor around `dim`.
fn around(shape: &[usize], dim: usize) -> (usize, usize, usize) {
    (numel(&shape[..dim]), shape[dim], numel(&shape[dim + 1..]))
}

struct Concat {
    shapes: Vec<Vec<usize>>,
    dim: usize,
}

impl Kernel for Concat {
    fn name(&self) -> &'static str {
        "cat"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let total: usize = self.shapes.iter().map(|s| s[self.dim]).sum();
        let mut off = 0;
        for (s, b) in self.shapes.iter().zip(ins) {
            let (outer, len, inner) = around(s, self.dim);
            let n = outer * len * inner;
            let p = Params {
                n: n as u32,
                outer: outer as u32,
                len_in: len as u32,
                len_out: total as u32,
                inner: inner as u32,
                offset: off as i32,
                ..Default::default()
            };
            dispatch_oli(ctx, "cat", entries::layout::COPY_INTO, &p, len as u32, &[b, out])?;
            off += len;
        }
        Ok(())
    }
    fn backward(&self, inputs: &[Tensor], _: &Tensor, grad: &Tensor) -> Result<Vec<Option<Tensor>>> {
        let mut off = 0;
        let mut out = Vec::new();
        for (s, t) in self.shapes.iter().zip(inputs) {
            let len = s[self.dim];
            out.push(if t.requires_grad() { Some(grad.slice(self.dim as i64, off as i64, (off + len) as i64, 1)?) } else { None });
            off += len;
        }
        Ok(out)
    }
}

// ---------------------------------------------------------------- pad

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PadMode {
    Constant,
    Replicate,
    Reflect,
}

impl PadMode {
    pub fn parse(s: &str) -> Result<PadMode> {
        match s {
            "constant" => Ok(PadMode::Constant),
            "replicate" => Ok(PadMode::Replicate),
            "reflect" => Ok(PadMode::Reflect),
            other => arg_err("pad", format!("mode must be constant, replicate or reflect, got '{other}'")),
        }
    }
}

/// Padding of one dim; `pad` composes one of these per padded dim (the op is separable).
struct Pad1d {
    in_shape: Vec<usize>,
    dim: usize,
    lo: i64,
    hi: i64,
    mode: PadMode,
    value: f32,
}

impl Pad1d {
    fn params(&self, backward: bool) -> Params {
        let (outer, len, inner) = around(&self.in_shape, self.dim);
        let len_out = (len as i64 + self.lo + self.hi) as usize;
        let n = outer * inner * if backward { len } else { len_out };
        Params {
            n: n as u32,
            mode: self.mode as u32,
            outer: outer as u32,
            len_in: len as u32,
            len_out: len_out as u32,
            inner: inner as u32,
            pad_lo: self.lo as i32,
            pad_hi: self.hi as i32,
            value: self.value,
            ..Default::default()
        }
    }
}

impl Kernel for Pad1d {
    fn name(&self) -> &'static str {
        "pad"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let p = self.params(false);
        dispatch_oli(ctx, "pad", entries::layout::PAD_FORWARD, &p, p.len_out, &[&ins[0], out])
    }
    fn backward(&self, _: &[Tensor], _: &Tensor, grad: &Tensor) -> Result<Vec<Option<Tensor>>> {
        let k = Rc::new(Pad1dBackward(Pad1d { in_shape: self.in_shape.clone(), ..*self }));
        Ok(vec![Some(Tensor::record(k, vec![grad.clone()], self.in_shape.clone())?)])
    }
}

struct Pad1dBackward(Pad1d);

impl Kernel for Pad1dBackward {
    fn name(&self) -> &'static str {
        "pad_backward"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let p = self.0.params(true);
        dispatch_oli(ctx, "pad_backward", entries::layout::PAD_BACKWARD, &p, p.len_in, &[&ins[0], out])
    }
}

// ---------------------------------------------------------------- the API

impl Tensor {
    /// A view with a new shape (no copy). One entry may be -1 (inferred).
    pub fn reshape_infer(&self, shape: &[i64]) -> Result<Tensor> {
        let known: i64 = shape.iter().filter(|&&d| d != -1).product();
        let infer = shape.iter().filter(|&&d| d == -1).count();
        if infer > 1 || shape.iter().any(|&d| d < -1) {
            return arg_err("reshape", format!("invalid shape {shape:?}"));
        }
        let s: Vec<usize> = shape
            .iter()
            .map(|&d| {
                if d == -1 {
                    if known == 0 {
                        0
                    } else {
                        self.numel() / known as usize
                    }
                } else {
                    d as usize
                }
            })
            .collect();
        self.reshape(&s)
    }

    /// A leading dim of 1 (torch's `unsqueeze(0)`), a view.
    pub fn unsqueeze0(&self) -> Result<Tensor> {
        self.reshape(&[&[1], self.shape()].concat())
    }

    pub fn reshape(&self, shape: &[usize]) -> Result<Tensor> {
        if numel(shape) != self.numel() {
            return shape_err("reshape", format!("shape {shape:?} is invalid for input of size {}", self.numel()));
        }
        check_rank("reshape", shape)?;
        Tensor::record(Rc::new(Alias), vec![self.clone()], shape.to_vec())
    }

    /// torch.permute(input, dims)
    pub fn permute(&self, dims: &[i64]) -> Result<Tensor> {
        let r = self.rank();
        if dims.len() != r {
            return shape_err("permute", format!("dims {dims:?} do not match rank {r}"));
        }
        let d: Vec<usize> = dims.iter().map(|&x| norm_dim("permute", x, r)).collect::<Result<_>>()?;
        let mut seen = vec![false; r];
        for &x in &d {
            if seen[x] {
                return arg_err("permute", format!("dim {x} repeats in {dims:?}"));
            }
            seen[x] = true;
        }
        check_rank("permute", self.shape())?;
        let out: Vec<usize> = d.iter().map(|&x| self.shape()[x]).collect();
        Tensor::record(Rc::new(Permute { dims: d, in_shape: self.shape().to_vec() }), vec![self.clone()], out)
    }

    /// torch.flip(input, dims)
    pub fn flip(&self, dims: &[i64]) -> Result<Tensor> {
        let mut d: Vec<usize> = dims.iter().map(|&x| norm_dim("flip", x, self.rank())).collect::<Result<_>>()?;
        d.sort();
        d.dedup();
        if d.len() != dims.len() {
            return arg_err("flip", format!("dims {dims:?} repeat a dim"));
        }
        check_rank("flip", self.shape())?;
        Tensor::record(Rc::new(Flip { dims: d, in_shape: self.shape().to_vec() }), vec![self.clone()], self.shape().to_vec())
    }

    /// torch.transpose(input, dim0, dim1)
    pub fn transpose(&self, dim0: i64, dim1: i64) -> Result<Tensor> {
        let r = self.rank();
        let (a, b) = (norm_dim("transpose", dim0, r)?, norm_dim("transpose", dim1, r)?);
        let mut dims: Vec<i64> = (0..r as i64).collect();
        dims.swap(a, b);
        self.permute(&dims)
    }

    /// Broadcasts to `shape` (torch.Tensor.expand / broadcast_to), materialized.
    pub fn expand(&self, shape: &[usize]) -> Result<Tensor> {
        let b = super::binary::broadcast_shape("expand", self.shape(), shape)?;
        if b != shape {
            return shape_err("expand", format!("cannot expand {:?} to {shape:?}", self.shape()));
        }
        check_rank("expand", shape)?;
        Tensor::record(Rc::new(Expand { in_shape: self.shape().to_vec(), out_shape: shape.to_vec() }), vec![self.clone()], shape.to_vec())
    }

    /// input[..., start:end:step, ...] along `dim` (negative and out-of-range bounds clamp as in Python).
    pub fn slice(&self, dim: i64, start: i64, end: i64, step: usize) -> Result<Tensor> {
        let d = norm_dim("slice", dim, self.rank())?;
        if step == 0 {
            return arg_err("slice", "step must be positive");
        }
        let n = self.shape()[d] as i64;
        let clampi = |x: i64| if x < 0 { (x + n).max(0) } else { x.min(n) };
        let (s, e) = (clampi(start), clampi(end));
        let len = if e > s { ((e - s) as usize).div_ceil(step) } else { 0 };
        let k = Slice { in_shape: self.shape().to_vec(), dim: d, start: s as usize, step, len };
        let out = k.out_shape();
        // A contiguous block (nothing but size-1 dims before `dim`, step 1) whose start is aligned
        // for a storage binding is a view: it shares the buffer, no copy.
        if (step == 1 || len <= 1) && self.shape()[..d].iter().all(|&x| x == 1) && self.dtype() == crate::DType::F32 {
            let offset = 4 * (s as usize * strides(self.shape())[d]) as u64;
            if offset.is_multiple_of(self.device().limits().min_storage_buffer_offset_alignment as u64) {
                return Tensor::record(Rc::new(SliceView { slice: k, offset }), vec![self.clone()], out);
            }
        }
        Tensor::record(Rc::new(k), vec![self.clone()], out)
    }

    /// torch.cat(tensors, dim)
    pub fn cat(tensors: &[Tensor], dim: i64) -> Result<Tensor> {
        let Some(first) = tensors.first() else { return arg_err("cat", "expected a non-empty list of tensors") };
        let d = norm_dim("cat", dim, first.rank())?;
        let mut out = first.shape().to_vec();
        out[d] = 0;
        for (i, t) in tensors.iter().enumerate() {
            let s = t.shape();
            if s.len() != out.len() || s.iter().enumerate().any(|(k, &x)| k != d && x != out[k]) {
                return shape_err("cat", format!("tensor {i} has shape {s:?}, expected {:?} except in dim {d}", first.shape()));
            }
            out[d] += s[d];
        }
        let k = Concat { shapes: tensors.iter().map(|t| t.shape().to_vec()).collect(), dim: d };
        Tensor::record(Rc::new(k), tensors.to_vec(), out)
    }

    /// torch.nn.functional.pad(input, pad, mode, value): `pad` lists (left, right) pairs from the
    /// last dim backward. Negative pads crop (constant mode only).
    pub fn pad(&self, pad: &[i64], mode: PadMode, value: f32) -> Result<Tensor> {
        if !pad.len().is_multiple_of(2) || pad.len() / 2 > self.rank() {
            return arg_err("pad", format!("pad {pad:?} must have an even length of at most 2 x rank ({})", self.rank()));
        }
        let mut t = self.clone();
        for (i, pair) in pad.chunks(2).enumerate() {
            let dim = self.rank() - 1 - i;
            let (lo, hi) = (pair[0], pair[1]);
            if lo == 0 && hi == 0 {
                continue;
            }
            let n = t.shape()[dim] as i64;
            match mode {
                PadMode::Constant => {
                    if n + lo + hi < 0 {
                        return shape_err("pad", format!("padding {pair:?} makes dim {dim} of size {n} negative"));
                    }
                }
                PadMode::Replicate | PadMode::Reflect => {
                    if lo < 0 || hi < 0 {
                        return arg_err("pad", format!("negative padding {pair:?} needs mode constant"));
                    }
                    if n == 0 {
                        return shape_err("pad", format!("cannot {mode:?}-pad an empty dim {dim}"));
                    }
                    if mode == PadMode::Reflect && (lo >= n || hi >= n) {
                        return arg_err("pad", format!("reflect padding {pair:?} must be smaller than dim {dim} of size {n}"));
                    }
                }
            }
            let mut out = t.shape().to_vec();
            out[dim] = (n + lo + hi) as usize;
            let k = Pad1d { in_shape: t.shape().to_vec(), dim, lo, hi, mode, value };
            t = Tensor::record(Rc::new(k), vec![t], out)?;
        }
        if Rc::ptr_eq(&t.0, &self.0) {
            return self.reshape(self.shape());
        }
        Ok(t)
    }
}
